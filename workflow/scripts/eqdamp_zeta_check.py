"""Rule eqdamp_zeta_check: eqs. 4.28-4.29 against a numerical energy balance."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.eqdamp.theory import zeta_eq_check  # noqa: E402

check = snakemake.params.check  # noqa: F821
ds = zeta_eq_check(check["e"], check["eps"])
print(abs(ds["zeta_eq_quadrature"] / ds["zeta_eq_formula"] - 1).max().item(), "max |quadrature/4.28 - 1|")
write_netcdf(ds, snakemake.output[0], inputs=dict(check))  # noqa: F821
