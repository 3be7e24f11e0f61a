"""Rule numba_forced_kernels: compile the forced (irregular-sea) kernels into the numba cache once."""
import json
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.forced import compile_forced_kernels  # noqa: E402
from roll.io import atomic_text  # noqa: E402

record = compile_forced_kernels()
print(f"cache {record['cache_dir']}; {record['seconds']} s")
atomic_text(snakemake.output[0], json.dumps(record, indent=1) + "\n")  # noqa: F821
