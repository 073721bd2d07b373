import sys

from ikcordic.tools.cli import main

sys.exit(main())
