"""gimbalkit: stepper motors, a lookup-table two-axis gimbal and prescribed-body spacecraft dynamics.

The compiled core lives in the private extension ``gimbalkit._core``; everything public is
re-exported here.
"""
import os as _os

# Development builds: GIMBALKIT_BUILD_DIR=<cmake build dir> finds <dir>/gimbalkit/_core*.so.
_build_dir = _os.environ.get("GIMBALKIT_BUILD_DIR")
if _build_dir:
    __path__.insert(0, _os.path.join(_build_dir, "gimbalkit"))  # noqa: F821

from ._core import *  # noqa: E402,F401,F403
from . import _core  # noqa: E402
from . import macros  # noqa: E402,F401
from .tables import defaultTable, defaultTablePath  # noqa: E402,F401

__version__ = "0.1.0"
