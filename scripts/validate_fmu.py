#!/usr/bin/python3
"""Validates the arm FMU against a recording, open loop (identification/lwr_identification/open_loop.py):
    scripts/validate_fmu.py [RECORDING.csv] [--fmu build/fmus/LwrArm] [--segments held_out] ...
scripts/validate_fmu.py --help lists every option; docs/identification.md says more."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "identification"))
from lwr_identification.open_loop import main  # noqa: E402

sys.exit(main())
