"""Rule panel_search: find the initial condition of a panel with a target regime."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.search import search_arguments, search_initial_condition  # noqa: E402

case = dict(snakemake.params.case)  # noqa: F821
ds = search_initial_condition(**search_arguments(case), threads=set_threads(snakemake.threads))  # noqa: F821
print(f"{ds.attrs['target_text']}: found {ds.attrs['found']} ({ds.attrs['n_found']} of "
      f"{ds.attrs['n_ic']}); chosen {ds.attrs['chosen']}: {ds.attrs['chosen_regime']}")
write_netcdf(ds, snakemake.output[0], inputs=case)  # noqa: F821
