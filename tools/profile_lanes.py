"""Where the lane kernel's time goes: a perf sample profile of `run_batch(kernel="lanes")`
on the basin workload of `python -m roll.bench`, by function and by address range.

    python tools/profile_lanes.py [--model elastic] [--n 150] [--periods 100] [--repeat 3]

numba registers no JIT listener for perf, so perf alone cannot name the samples in
compiled kernels.  This script compiles the lane kernel in its own process (into an
empty numba cache), emits each of the kernel's LLVM modules as an object file for the
functions' names and sizes, writes the perf map /tmp/perf-PID.map from them, samples
the process with ``perf record -e cpu-clock`` while the workload runs (one thread)
and prints the share of samples per function (libm's sine included) and, for the
block loop ``run_block`` (disassembled from memory: the objects' copies are not
always the code that runs), the share on vector (zmm/ymm) instructions, overall and
per 512-byte address range; the disassembly and the samples per instruction stay in
the work folder it names.  A measuring tool beside the library (it reads numba
internals: the code library's final module and target machine), not part of it.
Needs perf and binutils (nm, objdump, objcopy); with no perf it says so and stops.
"""
from __future__ import annotations

import argparse
import collections
import ctypes
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def _libraries(dispatchers):
    seen, out = set(), []

    def walk(lib):
        if id(lib) in seen:
            return
        seen.add(id(lib))
        out.append(lib)
        for sub in getattr(lib, "_linking_libraries", ()):
            walk(sub)

    for disp in dispatchers:
        for cres in disp.overloads.values():
            walk(cres.library)
    return out


def _symbols(libs, work):
    """[(address, size, name, object file, offset in .text)] of every defined function."""
    syms = []
    for k, lib in enumerate(libs):
        obj = os.path.join(work, f"lib{k}.o")
        with open(obj, "wb") as f:
            f.write(lib._codegen._tm.emit_object(lib._final_module))
        text = os.path.join(work, f"lib{k}.text")  # numba's large code model: .ltext
        subprocess.run(["objcopy", "-O", "binary", "--only-section=.ltext",
                        "--only-section=.text", obj, text], check=True)
        nm = subprocess.run(["nm", "-S", "--defined-only", obj], capture_output=True,
                            text=True, check=True).stdout
        for line in nm.splitlines():
            parts = line.split()
            if len(parts) == 4 and parts[2] in "tTwW":
                addr = lib.get_pointer_to_function(parts[3])
                if addr:
                    syms.append((addr, int(parts[1], 16), parts[3], k, int(parts[0], 16)))
    return sorted(set(syms))


def _matching(syms, work):
    """One entry per address (a name linked into several libraries resolves to one
    address, numba's one JIT engine): the copy whose bytes are most like those in
    memory, for its size.  The copies need not be the code that runs, so run_block
    is disassembled from memory."""
    texts = {}
    best = {}
    for addr, size, name, k, off in syms:
        if k not in texts:
            with open(os.path.join(work, f"lib{k}.text"), "rb") as f:
                texts[k] = f.read()
        obj = texts[k][off:off + size]
        same = sum(x == y for x, y in zip(ctypes.string_at(addr, size), obj)) / max(size, 1)
        if addr not in best or same > best[addr][0]:
            best[addr] = (same, (addr, size, name, k, off))
    return sorted(b[1] for b in best.values())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default="elastic")
    ap.add_argument("--n", type=int, default=150, help="grid points per axis (default 150)")
    ap.add_argument("--periods", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3, help="workload runs under perf")
    args = ap.parse_args(argv)
    for tool in ("perf", "nm", "objdump", "objcopy"):
        if shutil.which(tool) is None:
            print(f"profile_lanes.py: {tool} not found on PATH; it is needed", file=sys.stderr)
            return 2
    work = tempfile.mkdtemp(prefix="roll-profile-")
    os.environ["NUMBA_CACHE_DIR"] = os.path.join(work, "cache")  # compile in this process
    os.environ["NUMBA_NUM_THREADS"] = "1"
    import numpy as np  # noqa: PLC0415

    import roll.integrate.lanes as lanes  # noqa: PLC0415
    from roll.bench import rk4_steps  # noqa: PLC0415
    from roll.integrate.batch import run_batch  # noqa: PLC0415
    from roll.mapping.basins import basin_grid  # noqa: PLC0415
    from roll.params import Numerics, RollParams  # noqa: PLC0415

    P = RollParams(model=args.model, nu=0.88, a=0.10, e=1.0 if args.model == "elastic" else 0.8)
    z0, dz0, inside = basin_grid(P, args.n)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + P.qi, dz0[iv]
    num = Numerics(128)
    run_batch(P, q0[:8], dq0[:8], 2, num, 1, kernel="lanes")  # compile
    syms = _matching(_symbols(_libraries((lanes.lanes_kernel, lanes.run_block)), work), work)
    with open(f"/tmp/perf-{os.getpid()}.map", "w") as f:
        for addr, size, name, _, _ in syms:
            f.write(f"{addr:x} {size:x} {name}\n")

    t0 = time.perf_counter()
    res = run_batch(P, q0, dq0, args.periods, num, 1, kernel="lanes")
    dt = time.perf_counter() - t0
    steps = rk4_steps(res, P, num.effective_steps(P), args.periods)
    print(f"{args.model}: {q0.size} trajectories x {args.periods} periods, one thread: "
          f"{dt:.2f} s, {steps / dt:.3e} RK4 steps/s (no perf)")
    data = os.path.join(work, "perf.data")
    rec = subprocess.Popen(["perf", "record", "-e", "cpu-clock", "-F", "4000", "-p",
                            str(os.getpid()), "-o", data],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.0)
    for _ in range(args.repeat):
        run_batch(P, q0, dq0, args.periods, num, 1, kernel="lanes")
    rec.send_signal(signal.SIGINT)
    rec.wait()
    rows = subprocess.run(["perf", "script", "-i", data, "-F", "ip,sym,dso"],
                          capture_output=True, text=True).stdout.splitlines()
    os.unlink(f"/tmp/perf-{os.getpid()}.map")  # perf script has read it
    by_fn = collections.Counter()
    ips = []
    for row in rows:
        parts = row.split(None, 1)
        if not parts:
            continue
        ips.append(int(parts[0], 16))
        by_fn[parts[1].split(" (")[0] if len(parts) > 1 else "?"] += 1
    total = max(len(ips), 1)
    print(f"{len(ips)} samples; share per function:")
    for name, c in by_fn.most_common(10):
        print(f"  {100 * c / total:5.1f} %  {name[:100]}")
    # run_block: vector share and address ranges
    blocks = [s[:2] for s in syms if "run_block" in s[2]]  # (address, size)
    counts = collections.Counter()  # (block, offset in it): samples
    for ip in ips:
        for b, (addr, size) in enumerate(blocks):
            if addr <= ip < addr + size:
                counts[(b, ip - addr)] += 1
    per_block = collections.Counter()
    for (b, _), c in counts.items():
        per_block[b] += c
    if per_block:
        hot = per_block.most_common(1)[0][0]
        addr, size = blocks[hot]
        # disassemble the code in memory (the object's copy may differ from it)
        raw = os.path.join(work, "run_block.bin")
        with open(raw, "wb") as f:
            f.write(ctypes.string_at(addr, size))
        dis = subprocess.run(["objdump", "-D", "-b", "binary", "-m", "i386:x86-64",
                              "--no-show-raw-insn", raw], capture_output=True, text=True).stdout
        with open(os.path.join(work, "run_block.s"), "w") as f:
            f.write(dis)
        vector = set()
        for line in dis.splitlines():
            head, _, body = line.partition(":")
            if ("zmm" in body or "ymm" in body) and head.strip():
                try:
                    vector.add(int(head.strip(), 16))
                except ValueError:
                    pass
        mine = {rel: c for (b, rel), c in counts.items() if b == hot}
        n = sum(mine.values())
        vec = sum(c for rel, c in mine.items() if rel in vector)
        print(f"run_block ({size} bytes): {n} samples, {100 * vec / max(n, 1):.1f} % of them on "
              f"zmm/ymm instructions; per 512-byte range (offset: share of run_block's samples):")
        ranges = collections.Counter()
        vranges = collections.Counter()
        for rel, c in mine.items():
            ranges[rel // 512] += c
            vranges[rel // 512] += c if rel in vector else 0
        for r in sorted(ranges):
            if ranges[r] / n >= 0.01:
                print(f"  {r * 512:#07x}: {100 * ranges[r] / n:5.1f} % ({100 * vranges[r] / ranges[r]:.0f} % "
                      "of it on vector instructions)")
        with open(os.path.join(work, "run_block.samples"), "w") as f:
            for rel, c in sorted(mine.items()):
                f.write(f"{rel:#x} {c}\n")
    print(f"objects, perf data: {work}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
