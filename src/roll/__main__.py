"""``python -m roll``: the ``roll`` command line (:func:`roll.cli.main`)."""
import sys

from roll.cli import main

sys.exit(main())
