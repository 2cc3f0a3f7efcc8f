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


def resolve_table_path(cfg) -> str:
    """The file of a gimbal chain's [gimbal] table (cfg: a ScenarioConfig or a chain's view of
    it): the default table, or the path relative to the config file."""
    from pathlib import Path

    name = cfg.gimbal.table
    if name == "default":
        return defaultTablePath()
    p = Path(name)
    if not p.is_absolute():
        p = cfg.base_dir / p
    return str(p)


def load_gimbal_table(cfg):
    """The LookupTable of a gimbal chain's [gimbal] section: its file read with its Euler
    sequence, and [gimbal] interpolation and table_sigma_deg applied; a missing file or a table
    the interpolation refuses is a ConfigError naming the key's line."""
    from pathlib import Path

    from ._core import LookupTable
    from .config import ConfigError

    path = resolve_table_path(cfg)
    i, j = cfg.gimbal.euler_sequence
    if not Path(path).is_file():
        what = ("no such file" if not Path(path).exists()
                else "a folder, not a file" if Path(path).is_dir()
                else "not a regular file (a FIFO, socket or device)")
        raise ConfigError(f"{cfg.where('gimbal', 'table')}: [gimbal] table = "
                          f"{cfg.gimbal.table!r}: {what}: {path!r}: expected "
                          "\"default\" or a CSV path relative to the config file")
    return interpolated_table(cfg, LookupTable.fromFile(path, eulerI=i, eulerJ=j))


def interpolated_table(cfg, table):
    """``table`` with [gimbal] interpolation and table_sigma_deg applied (a new table for
    "cubic"; a C++ refusal, e.g. a sigma too large for the table, names the key's line)."""
    import math

    from ._core import TableInterpolation
    from .config import ConfigError

    g = cfg.gimbal
    if g.interpolation == "slerp":
        return table
    sigma = math.radians(g.table_sigma_deg) if g.table_sigma_deg is not None else 0.0
    try:
        return table.withInterpolation(TableInterpolation.kCubic, sigma)
    except ValueError as exc:
        k = "table_sigma_deg" if g.table_sigma_deg is not None else "interpolation"
        raise ConfigError(f"{cfg.where('gimbal', k)}: [gimbal] {k} = "
                          f"{getattr(g, k)!r} with [gimbal] table = {g.table!r}: {exc}") from None
