#!/usr/bin/env bash
# A one-node SLURM cluster on localhost, with accounting, for the opt-in
# integration test tests/workflow/test_slurm.py (pytest -m slurm tests/workflow/test_slurm.py).
#
# Usage (as root; Debian/Ubuntu):
#   bash tools/slurm_localhost.sh [start]   # install if missing, configure, start, wait
#   bash tools/slurm_localhost.sh stop      # stop the daemons this script started
#   bash tools/slurm_localhost.sh status    # sinfo and recent sacct lines
#   bash tools/slurm_localhost.sh env       # print the export line for the clients
#
# `start` is idempotent: it apt-installs slurm-wlm, slurmdbd, munge and
# mariadb-server only when missing, (re)writes the configs, starts only the
# daemons that are not running, registers cluster/account/user with sacctmgr
# only when absent, and waits until `sinfo` shows the node idle and `sacct`
# answers.  The Snakemake SLURM executor asks sacct for job states, hence the
# accounting daemon (slurmdbd) and its MariaDB server.
#
# Nothing is written into the repository or /etc/slurm: configs, logs, state and
# a private MariaDB instance (127.0.0.1:$ROLL_SLURM_DB_PORT) live under
# $ROLL_SLURM_DIR (default /tmp/roll-slurm); slurmd runs configless and keeps
# its copy of slurm.conf under /run/slurm/conf, which clients on this machine
# (sbatch, sacct, ...) also find when neither $SLURM_CONF nor
# /etc/slurm/slurm.conf is set; `env` prints the explicit
# SLURM_CONF=$ROLL_SLURM_DIR/etc/slurm.conf.  munged uses Debian's
# /etc/munge/munge.key and /run/munge; a munged that already answers is reused.
# Container-friendly: no systemd (daemons are started directly), no cgroups
# (proctrack/linuxproc, task/none); jobs run as the submitting user, daemons as
# root.
#
# Environment: ROLL_SLURM_DIR, ROLL_SLURM_CLUSTER (rolltest),
# ROLL_SLURM_PARTITION (debug), ROLL_SLURM_ACCOUNT (roll),
# ROLL_SLURM_DB_PORT (13306), ROLL_SLURM_TIMEOUT (seconds per wait, 120).
set -euo pipefail

DIR="${ROLL_SLURM_DIR:-/tmp/roll-slurm}"
CLUSTER="${ROLL_SLURM_CLUSTER:-rolltest}"
PARTITION="${ROLL_SLURM_PARTITION:-debug}"
ACCOUNT="${ROLL_SLURM_ACCOUNT:-roll}"
DB_PORT="${ROLL_SLURM_DB_PORT:-13306}"
TIMEOUT="${ROLL_SLURM_TIMEOUT:-120}"
DB_NAME=slurm_acct_db
DB_USER=slurm
NODE="$(hostname -s)"
JOB_USER="${SUDO_USER:-$(id -un)}"
PACKAGES=(slurm-wlm slurmdbd munge mariadb-server)

export SLURM_CONF="$DIR/etc/slurm.conf"
SLURM_CONF_CHANGED=0
SLURMDBD_CONF_CHANGED=0

log() { echo "slurm_localhost: $*" >&2; }
die() { log "ERROR: $*"; exit 1; }

# wait_for SECONDS DESCRIPTION COMMAND...: poll COMMAND every second.
wait_for() {
    local secs="$1" what="$2"
    shift 2
    local t=0
    until "$@" > /dev/null 2>&1; do
        t=$((t + 1))
        if ((t >= secs)); then
            log "timed out after ${secs}s waiting for $what; logs under $DIR/log:"
            tail -n 20 "$DIR"/log/*.log >&2 2> /dev/null || true
            return 1
        fi
        sleep 1
    done
}

# running PIDFILE NAME: the process in PIDFILE is alive and is NAME.
running() {
    local pid
    [[ -s "$1" ]] || return 1
    pid="$(cat "$1")"
    [[ -n "$pid" ]] && kill -0 "$pid" 2> /dev/null &&
        [[ "$(cat "/proc/$pid/comm" 2> /dev/null)" == "$2"* ]]
}

install_packages() {
    local missing=() p
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" ||
            missing+=("$p")
    done
    if ((${#missing[@]})); then
        command -v apt-get > /dev/null || die "apt-get not found; install ${missing[*]} by hand"
        log "installing ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -q
        apt-get install -y -q --no-install-recommends "${missing[@]}"
    fi
}

write_configs() {
    mkdir -p "$DIR"/{etc,log,run,spool/slurmctld,spool/slurmd}
    chmod 755 "$DIR"
    # The node as slurmd itself sees it (CPUs, sockets, cores, RealMemory).
    local node_line
    node_line="$(slurmd -C | sed -n 1p)"
    [[ "$node_line" == NodeName=* ]] || die "unexpected 'slurmd -C' output: $node_line"
    [[ "$node_line" == "NodeName=$NODE "* ]] || die "slurmd -C names node '${node_line%% *}', expected NodeName=$NODE"

    cat > "$DIR/etc/slurm.conf.new" << EOF
# Written by tools/slurm_localhost.sh: one-node test cluster on localhost.
ClusterName=$CLUSTER
# Configless: slurmd fetches this file from slurmctld and caches it under
# /run/slurm/conf, where clients inside jobs find it (see start_slurm).
SlurmctldParameters=enable_configless
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$DIR/spool/slurmctld
SlurmdSpoolDir=$DIR/spool/slurmd
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups (containers, gVisor): plain /proc process tracking, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=30
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=6819
# Keep the job comment (the Snakemake executor writes the rule name there).
AccountingStoreFlags=job_comment
JobCompType=jobcomp/none
ReturnToService=2
SlurmctldTimeout=60
SlurmdTimeout=60
InactiveLimit=0
MinJobAge=300
KillWait=30
Waittime=0
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=$PARTITION Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
    if ! cmp -s "$DIR/etc/slurm.conf.new" "$DIR/etc/slurm.conf"; then
        SLURM_CONF_CHANGED=1
    fi
    mv "$DIR/etc/slurm.conf.new" "$DIR/etc/slurm.conf"

    if [[ ! -s "$DIR/etc/db.pass" ]]; then
        (umask 077 && od -An -N16 -tx1 /dev/urandom | tr -d ' \n' > "$DIR/etc/db.pass")
    fi
    (
        umask 077
        cat > "$DIR/etc/slurmdbd.conf.new" << EOF
# Written by tools/slurm_localhost.sh.
AuthType=auth/munge
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=6819
SlurmUser=root
LogFile=$DIR/log/slurmdbd.log
PidFile=$DIR/run/slurmdbd.pid
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=$DB_USER
StoragePass=$(cat "$DIR/etc/db.pass")
StorageLoc=$DB_NAME
EOF
    )
    if ! cmp -s "$DIR/etc/slurmdbd.conf.new" "$DIR/etc/slurmdbd.conf"; then
        SLURMDBD_CONF_CHANGED=1
    fi
    mv "$DIR/etc/slurmdbd.conf.new" "$DIR/etc/slurmdbd.conf"
}

munge_ok() { munge -n 2> /dev/null | unmunge > /dev/null 2>&1; }

start_munge() {
    if munge_ok; then
        log "munged already answers"
        return
    fi
    [[ -s /etc/munge/munge.key ]] || runuser -u munge -- mungekey --create
    install -d -o munge -g munge -m 0755 /run/munge
    install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge
    log "starting munged"
    runuser -u munge -- /usr/sbin/munged
    touch "$DIR/run/munged.started-here"
    wait_for "$TIMEOUT" munged munge_ok
}

MYSQL_SOCK() { echo "$DIR/mysql/mysqld.sock"; }
mysql_root() { mariadb --no-defaults --socket="$(MYSQL_SOCK)" -u root "$@"; }

start_mariadb() {
    local data="$DIR/mysql"
    if ! running "$data/mariadbd.pid" mariadbd; then
        if [[ ! -d "$data/mysql" ]]; then
            log "initialising MariaDB data directory $data"
            install -d -o mysql -g mysql -m 0750 "$data"
            mariadb-install-db --no-defaults --datadir="$data" --user=mysql \
                --auth-root-authentication-method=socket --skip-test-db \
                > "$DIR/log/mariadb-install.log" 2>&1 ||
                { cat "$DIR/log/mariadb-install.log" >&2; die "mariadb-install-db failed"; }
        fi
        touch "$DIR/log/mariadb.log"
        chown mysql:mysql "$DIR/log/mariadb.log"
        log "starting mariadbd on 127.0.0.1:$DB_PORT"
        setsid mariadbd --no-defaults --datadir="$data" --user=mysql \
            --socket="$(MYSQL_SOCK)" --pid-file="$data/mariadbd.pid" \
            --port="$DB_PORT" --bind-address=127.0.0.1 --skip-name-resolve \
            --log-error="$DIR/log/mariadb.log" --innodb-lock-wait-timeout=900 \
            < /dev/null >> "$DIR/log/mariadb.log" 2>&1 &
    fi
    wait_for "$TIMEOUT" mariadbd mysql_root -e "SELECT 1"
    local pass
    pass="$(cat "$DIR/etc/db.pass")"
    mysql_root << EOF
CREATE DATABASE IF NOT EXISTS $DB_NAME;
CREATE USER IF NOT EXISTS '$DB_USER'@'127.0.0.1' IDENTIFIED BY '$pass';
ALTER USER '$DB_USER'@'127.0.0.1' IDENTIFIED BY '$pass';
GRANT ALL PRIVILEGES ON $DB_NAME.* TO '$DB_USER'@'127.0.0.1';
FLUSH PRIVILEGES;
EOF
}

start_slurmdbd() {
    if ((SLURMDBD_CONF_CHANGED)); then
        stop_pid "$DIR/run/slurmdbd.pid" slurmdbd # restarted below with the new config
    fi
    if ! running "$DIR/run/slurmdbd.pid" slurmdbd; then
        log "starting slurmdbd"
        slurmdbd # daemonises; finds slurmdbd.conf next to \$SLURM_CONF
    fi
    wait_for "$TIMEOUT" slurmdbd sacctmgr -n list cluster
}

register() {
    if [[ -z "$(sacctmgr -n -P list cluster "$CLUSTER" format=cluster)" ]]; then
        sacctmgr -i add cluster "$CLUSTER" >&2
    fi
    if [[ -z "$(sacctmgr -n -P list account "$ACCOUNT" format=account)" ]]; then
        sacctmgr -i add account "$ACCOUNT" cluster="$CLUSTER" \
            description="roll SLURM integration test" organization=roll >&2
    fi
    if [[ -z "$(sacctmgr -n -P list association cluster="$CLUSTER" account="$ACCOUNT" \
        user="$JOB_USER" format=user)" ]]; then
        sacctmgr -i add user "$JOB_USER" account="$ACCOUNT" cluster="$CLUSTER" >&2
    fi
    sacctmgr -i modify user "$JOB_USER" set defaultaccount="$ACCOUNT" > /dev/null || true
}

node_ready() {
    sinfo -h -n "$NODE" -o %T 2> /dev/null | grep -Eq '^(idle|mixed|allocated|completing)'
}

start_slurm() {
    if ((SLURM_CONF_CHANGED)); then
        # Restarted below with the new config (state and queue are kept).
        stop_pid "$DIR/run/slurmd.pid" slurmd
        stop_pid "$DIR/run/slurmctld.pid" slurmctld
    fi
    if ! running "$DIR/run/slurmctld.pid" slurmctld; then
        log "starting slurmctld"
        slurmctld
    fi
    wait_for "$TIMEOUT" slurmctld scontrol ping
    if ! running "$DIR/run/slurmd.pid" slurmd; then
        # Configless slurmd: the Snakemake jobstep executor strips SLURM_* (so
        # SLURM_CONF) from the environment of the srun it runs inside each job;
        # srun then finds the config the way it does on a real compute node,
        # through slurmd's cache /run/slurm/conf/slurm.conf.
        log "starting slurmd (configless, --conf-server 127.0.0.1:6817)"
        env -u SLURM_CONF slurmd --conf-server 127.0.0.1:6817
    fi
    if ! wait_for 30 "node $NODE" node_ready; then
        # A node left DOWN/DRAINED by an earlier run: resume it once.
        scontrol update nodename="$NODE" state=resume 2> /dev/null || true
        wait_for "$TIMEOUT" "node $NODE idle" node_ready
    fi
    wait_for "$TIMEOUT" "sacct" sacct -n -X -S now-1hours
}

start() {
    [[ "$(id -u)" == 0 ]] || die "run as root (installs packages and starts daemons)"
    install_packages
    write_configs
    start_munge
    start_mariadb
    start_slurmdbd
    register
    start_slurm
    log "cluster $CLUSTER is up: partition $PARTITION, node $NODE; for the clients:"
    echo "export SLURM_CONF=$SLURM_CONF"
    sinfo >&2
}

# stop_pid PIDFILE NAME: TERM the daemon, then wait for it to exit.
stop_pid() {
    if running "$1" "$2"; then
        local pid t=0
        pid="$(cat "$1")"
        log "stopping $2 ($pid)"
        kill "$pid"
        while kill -0 "$pid" 2> /dev/null && ((t < 60)); do
            sleep 1
            t=$((t + 1))
        done
        kill -0 "$pid" 2> /dev/null && kill -9 "$pid"
    fi
    return 0
}

stop() {
    stop_pid "$DIR/run/slurmd.pid" slurmd
    stop_pid "$DIR/run/slurmctld.pid" slurmctld
    stop_pid "$DIR/run/slurmdbd.pid" slurmdbd
    stop_pid "$DIR/mysql/mariadbd.pid" mariadbd
    # slurmd's configless cache link, if it points into $DIR.
    if [[ "$(readlink /run/slurm/conf 2> /dev/null)" == "$DIR"/* ]]; then
        rm -f /run/slurm/conf
    fi
    if [[ -e "$DIR/run/munged.started-here" ]]; then
        stop_pid /run/munge/munged.pid munged
        rm -f "$DIR/run/munged.started-here"
    fi
}

status() {
    sinfo
    sacct -X -S now-1days -o JobID,JobName%40,Partition,Account,State,ExitCode | tail -n 20
}

case "${1:-start}" in
    start) start ;;
    stop) stop ;;
    status) status ;;
    env) echo "export SLURM_CONF=$SLURM_CONF" ;;
    *) die "usage: $0 [start|stop|status|env]" ;;
esac
