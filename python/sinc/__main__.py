"""python3 -m sinc: the command line (see sinc.cli)."""
import sys

from .cli import main

sys.exit(main())
