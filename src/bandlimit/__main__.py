"""`python -m bandlimit`: the `bandlimit` command (as `python -m bandlimit.cli`)."""

import sys

from bandlimit.cli import main

sys.exit(main())
