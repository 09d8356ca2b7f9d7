"""``python -m robotics_i``: the command line."""

from .cli import main

raise SystemExit(main())
