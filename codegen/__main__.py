"""``python -m marine_ph.codegen``: the same command line as ``marine-ph``."""

import sys

from marine_ph.codegen.cli import main

sys.exit(main())
