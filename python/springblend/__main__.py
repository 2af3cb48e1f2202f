# SPDX-License-Identifier: BSD-3-Clause
"""`python3 -m springblend`: the SpringBlend command-line tool."""
import sys

from .cli import main

sys.exit(main())
