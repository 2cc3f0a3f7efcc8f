"""Lookup tables shipped with gimbalkit."""
import os as _os
import re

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
    sequence and columns, and [gimbal] interpolation and table_sigma_deg applied; a missing file or a table
    the interpolation refuses is a ConfigError naming the key's line; so is a header whose
    columns it cannot map ([gimbal] columns)."""
    from pathlib import Path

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
    return interpolated_table(cfg, read_table(path, i, j, cfg.gimbal.columns,
                                              lambda k: cfg.where("gimbal", k)))


# The C++ reader's advice on a column it cannot find (or finds twice), a config's key instead.
_COLUMN_ADVICE = re.compile(r"; (give its column|choose one) with the table's (\w+) column option$")
# The reader's refusals of the columns an option chose.
_CHOSEN_COLUMN = re.compile(r"the (motor1|motor2|tip|tilt) column|are both column")


def read_table(path: str, euler_i: int, euler_j: int, columns, where):
    """LookupTable.fromFile with a config's [gimbal] euler_sequence and columns. A column the
    reader cannot find is a ConfigError naming the [gimbal] key (``where(key)``: its file:line)
    and how to set [gimbal] columns; other refusals keep the table's own file:line."""
    from ._core import LookupTable
    from .config import ConfigError

    try:
        return LookupTable.fromFile(path, eulerI=euler_i, eulerJ=euler_j,
                                    columns=dict(columns) if columns else None)
    except ValueError as exc:
        msg = str(exc)
        advice = _COLUMN_ADVICE.search(msg)
        if advice is not None:
            msg = (msg[:advice.start()] + f"; {advice.group(1)} with [gimbal] columns = "
                   f"{{{advice.group(2)} = \"<header name>\"}} (or a 0-based column index)")
            raise ConfigError(f"{where('table')}: [gimbal] table: {msg}") from None
        if columns is not None and _CHOSEN_COLUMN.search(msg):
            from .toml_text import _toml_value

            raise ConfigError(f"{where('columns')}: [gimbal] columns = "
                              f"{_toml_value(dict(columns))}: {msg}") from None
        raise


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
