"""``python -m vpswim`` is the ``vpswim`` command."""

from vpswim.cli import main

raise SystemExit(main())
