"""`python -m bandlimit.cli`: the same command as the `bandlimit` console script."""

import sys

from bandlimit.cli import main

sys.exit(main())
