"""`python -m ldsample`: the command line."""

from .cli import main

raise SystemExit(main())
