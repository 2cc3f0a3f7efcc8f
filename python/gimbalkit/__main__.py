"""``python -m gimbalkit``."""
import sys

from .cli import main

sys.exit(main())
