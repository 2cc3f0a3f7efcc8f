"""Unit helpers in the manner of Basilisk's ``utilities.macros``.

Time conversions are exact: ``sec2nano(x)`` is the exact value of ``x * 1e9`` rounded to the
nearest integer nanosecond (ties to even), and ``nano2sec(n)`` the float nearest to
``n / 1e9``. Python integers are converted without going through a float. Negative, NaN,
infinite or too large inputs raise ``ValueError``.
"""
import math as _math
import operator as _operator

from . import _core

__all__ = [
    "sec2nano", "nano2sec", "min2nano", "nano2min", "hour2nano", "nano2hour",
    "day2nano", "nano2day", "NANO2SEC", "SEC2NANO", "NANO2MIN", "NANO2HOUR", "D2R", "R2D",
    "RPM",
]

NANO2SEC = 1e-9
SEC2NANO = 1e9
NANO2MIN = 1e-9 / 60.0
NANO2HOUR = 1e-9 / 3600.0
D2R = _math.pi / 180.0
R2D = 180.0 / _math.pi
RPM = 2.0 * _math.pi / 60.0  # [rad/s] per revolution per minute

_U64_MAX = 2**64 - 1


def _exact_int(value, nanos_per_unit, name):
    """Integer inputs (int, numpy integers) convert exactly; floats go to the C++ rounding."""
    if isinstance(value, float):
        return None
    try:
        i = _operator.index(value)
    except TypeError:
        return None
    if i < 0:
        raise ValueError(f"{name} = {i}: expected a finite value >= 0")
    nanos = i * nanos_per_unit
    if nanos > _U64_MAX:
        raise ValueError(f"{name} = {i}: too large, the result exceeds 2^64 - 1 ns")
    return nanos


def sec2nano(seconds):
    """[s] -> [ns] (int), exactly rounded."""
    exact = _exact_int(seconds, 10**9, "seconds")
    return _core.sec2nano(seconds) if exact is None else exact


def min2nano(minutes):
    """[min] -> [ns] (int), exactly rounded."""
    exact = _exact_int(minutes, 60 * 10**9, "minutes")
    return _core.min2nano(minutes) if exact is None else exact


def hour2nano(hours):
    """[h] -> [ns] (int), exactly rounded."""
    exact = _exact_int(hours, 3600 * 10**9, "hours")
    return _core.hour2nano(hours) if exact is None else exact


def day2nano(days):
    """[day] -> [ns] (int), exactly rounded."""
    exact = _exact_int(days, 86400 * 10**9, "days")
    return _core.day2nano(days) if exact is None else exact


def _nanos(nanos):
    """An integer number of nanoseconds in [0, 2^64 - 1], or ValueError/TypeError."""
    if isinstance(nanos, float):
        raise TypeError(f"nanos = {nanos!r}: expected integer nanoseconds")
    i = _operator.index(nanos)
    if not 0 <= i <= _U64_MAX:
        raise ValueError(f"nanos = {i}: expected 0 <= nanos <= 2^64 - 1")
    return i


def nano2sec(nanos):
    """[ns] -> [s] (float), correctly rounded."""
    return _core.nano2sec(_nanos(nanos))


def nano2min(nanos):
    """[ns] -> [min] (float), correctly rounded."""
    return _core.nano2min(_nanos(nanos))


def nano2hour(nanos):
    """[ns] -> [h] (float), correctly rounded."""
    return _core.nano2hour(_nanos(nanos))


def nano2day(nanos):
    """[ns] -> [day] (float), correctly rounded."""
    return _core.nano2day(_nanos(nanos))
