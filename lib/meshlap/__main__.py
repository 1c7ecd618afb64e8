"""``python -m meshlap``: see :mod:`meshlap.cli`."""

from meshlap.cli import main

raise SystemExit(main())
