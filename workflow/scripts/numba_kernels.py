"""Rule numba_kernels: compile the shared batch kernels into the numba cache once."""
import json
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import atomic_text  # noqa: E402
from roll.warmup import compile_kernels  # noqa: E402

record = compile_kernels()
print(f"cache {record['cache_dir']}; seconds {record['seconds']}")
atomic_text(snakemake.output[0], json.dumps(record, indent=1) + "\n")  # noqa: F821
