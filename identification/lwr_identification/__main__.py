"""python3 -m lwr_identification: the same as scripts/identify."""

import sys

from .identify import main

sys.exit(main())
