"""`python3 -m springblend`: the SpringBlend command-line tool."""
import sys

from .cli import main

sys.exit(main())
