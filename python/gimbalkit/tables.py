"""Lookup tables shipped with gimbalkit."""
import os as _os

_DATA_DIR = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "data")


def defaultTablePath():
    """Path of the default lookup table (a synthetic two-motor tip/tilt mechanism, 2 deg grid over
    0..128 deg per motor; model and generator in docs/gimbal.md and scripts/make_default_table.py).
    """
    return _os.path.join(_DATA_DIR, "default_gimbal_table.csv")


def defaultTable(**options):
    """The default table as a LookupTable (options as for LookupTable.fromFile)."""
    from ._core import LookupTable

    return LookupTable.fromFile(defaultTablePath(), **options)
