"""The scenario configuration: TOML in, validated values out, every error naming file, line and key.

Every key is optional. Unknown keys, wrong types and out-of-range values raise
:class:`ConfigError` naming the file and line, the key, the value and what is allowed.
"""
from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

__all__ = ["ConfigError", "ScenarioConfig", "load_config", "parse_config", "DEFAULTS", "dump_toml",
           "STOP_MARGIN_S"]


class ConfigError(ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


_IDENTITY3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]

# Section -> key -> default (None: optional, no default; computed ones are filled in later).
DEFAULTS: dict[str, dict[str, Any]] = {
    "simulation": {
        "stop_time_s": None,  # default: end of the commanded motion + 8 s
        "dynamics_step_s": 0.01,
        "profiler_step_s": 0.1,
        "output_step_s": 0.1,
        "coupling": "exact",
    },
    "motors": {
        "step_angle_deg": 0.5,
        "max_accel_deg_s2": 2.0,
        "step_time_s": None,  # alternative to max_accel_deg_s2
        "initial_angles_deg": [0.0, 0.0],
        "order": [1, 2],
    },
    "command": {
        "steps": None,  # exactly one of steps and tip_tilt_deg; [256, 256] when neither is given
        "tip_tilt_deg": None,
    },
    "gimbal": {
        "table": "default",
        "euler_sequence": [1, 2],
        "tip_limits_deg": [-25.0, 25.0],
        "tilt_limits_deg": [-30.0, 30.0],
        "limit_action": "reject",
        "kinematics": "step_geodesic",
    },
    "hub": {
        "mass_kg": 800.0,
        "inertia_kg_m2": [[900.0, 0.0, 0.0], [0.0, 800.0, 0.0], [0.0, 0.0, 600.0]],
        "r_BcB_B_m": [0.0, 0.0, 0.0],
        "r_BN_N_m": [0.0, 0.0, 0.0],
        "v_BN_N_m_s": [0.0, 0.0, 0.0],
        "sigma_BN": [0.0, 0.0, 0.0],
        "omega_BN_B_rad_s": [0.0, 0.0, 0.0],
    },
    "platform": {
        "mass_kg": 50.0,
        "inertia_kg_m2": [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 5.0]],
        "r_PcP_P_m": [0.0, 0.0, 0.3],
        "r_MB_B_m": [0.0, 0.0, -1.0],
        "sigma_MB": [0.0, 0.0, 0.0],
    },
    "thruster": {
        "thrust_N": 0.0,
        "location_P_m": [0.0, 0.0, 0.5],
        "direction_P": [0.0, 0.0, 1.0],
    },
    "gravity": {
        "mu_m3_s2": 0.0,
    },
}

_DEFAULT_STEPS = [256, 256]
STOP_MARGIN_S = 8.0  # default stop time: end of the commanded motion + this
_MAX_STEPS = 10_000_000


class _Locator:
    """Finds the line of `[section]` / `key = ...` in the TOML text, for error messages."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.lines = text.splitlines()

    def line(self, section: str, key: str | None = None) -> int | None:
        in_section = False
        header = re.compile(r"^\s*\[\s*" + re.escape(section) + r"\s*\]\s*(#.*)?$")
        any_header = re.compile(r"^\s*\[")
        key_re = re.compile(r"^\s*" + re.escape(key) + r"\s*=") if key else None
        for number, text in enumerate(self.lines, start=1):
            if header.match(text):
                if key_re is None:
                    return number
                in_section = True
                continue
            if any_header.match(text):
                in_section = False
            elif in_section and key_re is not None and key_re.match(text):
                return number
        return None

    def where(self, section: str, key: str | None = None) -> str:
        line = self.line(section, key)
        return f"{self.path}:{line}" if line else self.path


@dataclass(frozen=True)
class ScenarioConfig:
    """Validated scenario values (SI units and radians are converted by the scenario)."""

    values: dict[str, dict[str, Any]]  # every section and key, defaults filled in
    base_dir: Path  # relative table paths resolve against this
    source: str  # file name, or "<defaults>"
    lines: dict[tuple[str, str], int] = field(default_factory=dict)  # (section, key) -> line

    def __getitem__(self, section: str) -> dict[str, Any]:
        return self.values[section]

    def where(self, section: str, key: str) -> str:
        """'file:line' of a key given in the file, else the file name."""
        line = self.lines.get((section, key))
        return f"{self.source}:{line}" if line else self.source


def _fmt(value: Any) -> str:
    return repr(value)


class _Checker:
    def __init__(self, loc: _Locator) -> None:
        self.loc = loc

    def fail(self, section: str, key: str, value: Any, allowed: str) -> ConfigError:
        return ConfigError(
            f"{self.loc.where(section, key)}: [{section}] {key} = {_fmt(value)} is invalid: "
            f"expected {allowed}"
        )

    def number(self, s: str, k: str, v: Any, *, positive: bool = False,
               nonnegative: bool = False) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(s, k, v, "a number")
        x = float(v)
        if not math.isfinite(x):
            raise self.fail(s, k, v, "a finite number")
        if positive and not x > 0.0:
            raise self.fail(s, k, v, "a number > 0")
        if nonnegative and not x >= 0.0:
            raise self.fail(s, k, v, "a number >= 0")
        return x

    def vector(self, s: str, k: str, v: Any, n: int) -> list[float]:
        if not isinstance(v, list) or len(v) != n:
            raise self.fail(s, k, v, f"a list of {n} numbers")
        out = []
        for x in v:
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise self.fail(s, k, v, f"a list of {n} finite numbers")
            out.append(float(x))
        return out

    def matrix3(self, s: str, k: str, v: Any) -> list[list[float]]:
        if not isinstance(v, list) or len(v) != 3:
            raise self.fail(s, k, v, "a 3x3 list of lists of numbers")
        return [self.vector(s, k, row, 3) for row in v]

    def int_pair(self, s: str, k: str, v: Any, allowed: str,
                 ok: Callable[[int], bool]) -> list[int]:
        if (not isinstance(v, list) or len(v) != 2
                or any(isinstance(x, bool) or not isinstance(x, int) or not ok(x) for x in v)):
            raise self.fail(s, k, v, allowed)
        return [int(x) for x in v]

    def interval(self, s: str, k: str, v: Any) -> list[float]:
        lo, hi = self.vector(s, k, v, 2)
        if not lo < hi:
            raise self.fail(s, k, v, "[lower, upper] with lower < upper")
        return [lo, hi]

    def choice(self, s: str, k: str, v: Any, options: tuple[str, ...]) -> str:
        if not isinstance(v, str) or v not in options:
            raise self.fail(s, k, v, " or ".join(repr(o) for o in options))
        return v


def _is_multiple(big: float, small: float) -> bool:
    ratio = big / small
    return abs(ratio - round(ratio)) <= 1e-9 * max(1.0, ratio) and round(ratio) >= 1


def parse_config(data: dict[str, Any], *, source: str = "<defaults>", text: str = "",
                 base_dir: Path | None = None) -> ScenarioConfig:
    """Validate a parsed TOML document; fill in defaults."""
    loc = _Locator(source, text)
    chk = _Checker(loc)
    for section, body in data.items():
        if section not in DEFAULTS:
            raise ConfigError(
                f"{loc.where(section)}: unknown section [{section}]: expected one of "
                + ", ".join(f"[{s}]" for s in DEFAULTS))
        if not isinstance(body, dict):
            raise ConfigError(f"{loc.where(section)}: [{section}] must be a table, got {body!r}")
        for key in body:
            if key not in DEFAULTS[section]:
                raise ConfigError(
                    f"{loc.where(section, key)}: unknown key [{section}] {key}: expected one of "
                    + ", ".join(DEFAULTS[section]))

    raw = {s: {**d, **data.get(s, {})} for s, d in DEFAULTS.items()}
    given = {s: set(data.get(s, {})) for s in DEFAULTS}
    v: dict[str, dict[str, Any]] = {s: {} for s in DEFAULTS}

    # [motors]
    m, mv = raw["motors"], v["motors"]
    mv["step_angle_deg"] = chk.number("motors", "step_angle_deg", m["step_angle_deg"],
                                      positive=True)
    if "step_time_s" in given["motors"] and "max_accel_deg_s2" in given["motors"]:
        raise chk.fail("motors", "step_time_s", m["step_time_s"],
                       "either step_time_s or max_accel_deg_s2, not both")
    if m["step_time_s"] is not None:
        mv["step_time_s"] = chk.number("motors", "step_time_s", m["step_time_s"], positive=True)
        mv["max_accel_deg_s2"] = 4.0 * mv["step_angle_deg"] / mv["step_time_s"] ** 2
    else:
        mv["max_accel_deg_s2"] = chk.number("motors", "max_accel_deg_s2", m["max_accel_deg_s2"],
                                            positive=True)
        mv["step_time_s"] = 2.0 * math.sqrt(mv["step_angle_deg"] / mv["max_accel_deg_s2"])
    mv["initial_angles_deg"] = chk.vector("motors", "initial_angles_deg",
                                          m["initial_angles_deg"], 2)
    order_allowed = '[1, 2], [2, 1] or "simultaneous"'
    if m["order"] == "simultaneous":
        mv["order"] = "simultaneous"
    else:
        mv["order"] = chk.int_pair("motors", "order", m["order"], order_allowed,
                                   lambda x: x in (1, 2))
        if sorted(mv["order"]) != [1, 2]:
            raise chk.fail("motors", "order", m["order"], order_allowed)

    # [command]
    c, cv = raw["command"], v["command"]
    if c["steps"] is not None and c["tip_tilt_deg"] is not None:
        raise chk.fail("command", "tip_tilt_deg", c["tip_tilt_deg"],
                       "exactly one of steps and tip_tilt_deg")
    if c["tip_tilt_deg"] is not None:
        cv["tip_tilt_deg"] = chk.vector("command", "tip_tilt_deg", c["tip_tilt_deg"], 2)
    else:
        steps = _DEFAULT_STEPS if c["steps"] is None else c["steps"]
        cv["steps"] = chk.int_pair("command", "steps", steps,
                                   f"two whole step counts within +-{_MAX_STEPS}",
                                   lambda x: abs(x) <= _MAX_STEPS)

    # [gimbal]
    g, gv = raw["gimbal"], v["gimbal"]
    if not isinstance(g["table"], str) or not g["table"]:
        raise chk.fail("gimbal", "table", g["table"], '"default" or a CSV path')
    gv["table"] = g["table"]
    seq = chk.int_pair("gimbal", "euler_sequence", g["euler_sequence"],
                       "two different axes from {1, 2, 3}", lambda x: x in (1, 2, 3))
    if seq[0] == seq[1]:
        raise chk.fail("gimbal", "euler_sequence", g["euler_sequence"],
                       "two different axes from {1, 2, 3}")
    gv["euler_sequence"] = seq
    for key in ("tip_limits_deg", "tilt_limits_deg"):  # [] means no limit
        gv[key] = None if g[key] == [] else chk.interval("gimbal", key, g[key])
    gv["limit_action"] = chk.choice("gimbal", "limit_action", g["limit_action"],
                                    ("reject", "flag"))
    gv["kinematics"] = chk.choice("gimbal", "kinematics", g["kinematics"],
                                  ("step_geodesic", "table"))
    if mv["order"] == "simultaneous" and gv["kinematics"] != "table":
        raise ConfigError(
            f"{chk.loc.where('motors', 'order')}: [motors] order = \"simultaneous\" needs "
            f"[gimbal] kinematics = \"table\" (got {_fmt(gv['kinematics'])}): the paper's step "
            "geodesic moves one motor at a time")

    # [hub], [platform]
    for body in ("hub", "platform"):
        b, bv = raw[body], v[body]
        bv["mass_kg"] = chk.number(body, "mass_kg", b["mass_kg"], positive=True)
        bv["inertia_kg_m2"] = chk.matrix3(body, "inertia_kg_m2", b["inertia_kg_m2"])
        for key, val in b.items():
            if key not in ("mass_kg", "inertia_kg_m2"):
                bv[key] = chk.vector(body, key, val, 3)
        _check_inertia(chk, body, bv["inertia_kg_m2"])

    # [thruster]
    t, tv = raw["thruster"], v["thruster"]
    tv["thrust_N"] = chk.number("thruster", "thrust_N", t["thrust_N"], nonnegative=True)
    tv["location_P_m"] = chk.vector("thruster", "location_P_m", t["location_P_m"], 3)
    tv["direction_P"] = chk.vector("thruster", "direction_P", t["direction_P"], 3)
    norm = math.sqrt(sum(x * x for x in tv["direction_P"]))
    if norm < 1e-9:
        raise chk.fail("thruster", "direction_P", t["direction_P"], "a nonzero direction")
    tv["direction_P"] = [x / norm for x in tv["direction_P"]]

    # [gravity]
    v["gravity"]["mu_m3_s2"] = chk.number("gravity", "mu_m3_s2", raw["gravity"]["mu_m3_s2"],
                                          nonnegative=True)
    if v["gravity"]["mu_m3_s2"] > 0.0 and sum(x * x for x in v["hub"]["r_BN_N_m"]) == 0.0:
        raise chk.fail("hub", "r_BN_N_m", v["hub"]["r_BN_N_m"],
                       "a position away from the central body when [gravity] mu_m3_s2 > 0")

    # [simulation]
    s, sv = raw["simulation"], v["simulation"]
    for key in ("dynamics_step_s", "profiler_step_s", "output_step_s"):
        sv[key] = chk.number("simulation", key, s[key], positive=True)
        if sv[key] < 1e-9:
            raise chk.fail("simulation", key, s[key], "a step of at least 1e-9 s")
    if not _is_multiple(sv["output_step_s"], sv["dynamics_step_s"]) or not _is_multiple(
            sv["output_step_s"], sv["profiler_step_s"]):
        raise chk.fail("simulation", "output_step_s", s["output_step_s"],
                       f"a multiple of both dynamics_step_s = {sv['dynamics_step_s']} and "
                       f"profiler_step_s = {sv['profiler_step_s']}")
    sv["coupling"] = chk.choice("simulation", "coupling", s["coupling"], ("exact", "sampled"))
    if s["stop_time_s"] is None:
        sv["stop_time_s"] = None  # filled in by the scenario once the step counts are known
    else:
        sv["stop_time_s"] = chk.number("simulation", "stop_time_s", s["stop_time_s"],
                                       positive=True)

    lines = {(sec, key): loc.line(sec, key) for sec, body in data.items() for key in body}
    return ScenarioConfig(values=v, base_dir=base_dir or Path.cwd(), source=source,
                          lines={k: n for k, n in lines.items() if n})


def _sym3_eigenvalues(a: list[list[float]]) -> list[float]:
    """Ascending eigenvalues of a symmetric 3x3 matrix (closed form; avoids waking BLAS threads,
    which would then compete with the simulation for the cores)."""
    p1 = a[0][1] ** 2 + a[0][2] ** 2 + a[1][2] ** 2
    q = (a[0][0] + a[1][1] + a[2][2]) / 3.0
    if p1 == 0.0:
        return sorted([a[0][0], a[1][1], a[2][2]])
    p2 = sum((a[i][i] - q) ** 2 for i in range(3)) + 2.0 * p1
    p = math.sqrt(p2 / 6.0)
    b = [[(a[i][j] - (q if i == j else 0.0)) / p for j in range(3)] for i in range(3)]
    det_b = (b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
             - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
             + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]))
    r = max(-1.0, min(1.0, det_b / 2.0))
    phi = math.acos(r) / 3.0
    e1 = q + 2.0 * p * math.cos(phi)
    e3 = q + 2.0 * p * math.cos(phi + 2.0 * math.pi / 3.0)
    return sorted([e1, 3.0 * q - e1 - e3, e3])


def _check_inertia(chk: _Checker, body: str, inertia: list[list[float]]) -> None:
    scale = max(1.0, max(abs(x) for row in inertia for x in row))
    if any(abs(inertia[i][j] - inertia[j][i]) > 1e-12 * scale for i in range(3) for j in range(3)):
        raise chk.fail(body, "inertia_kg_m2", inertia, "a symmetric matrix")
    w = _sym3_eigenvalues([[0.5 * (inertia[i][j] + inertia[j][i]) for j in range(3)]
                           for i in range(3)])
    if not all(x > 0.0 for x in w):
        raise chk.fail(body, "inertia_kg_m2", inertia,
                       f"a positive definite matrix (principal moments {w})")
    if w[2] > w[0] + w[1] + 1e-12 * w[2]:
        raise chk.fail(body, "inertia_kg_m2", inertia,
                       "physically possible principal moments (each at most the sum of the "
                       f"other two), got {w}")


def load_config(path: str | Path | None) -> ScenarioConfig:
    """Read and validate a TOML file (None: all defaults)."""
    if path is None:
        return parse_config({})
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise ConfigError(f"{p}: cannot read the config file: {exc.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{p}: not valid TOML: {exc}") from None
    return parse_config(data, source=str(p), text=text, base_dir=p.resolve().parent)


def _toml_value(x: Any) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return repr(x) if math.isfinite(x) else ("nan" if x != x else ("inf" if x > 0 else "-inf"))
    if isinstance(x, str):
        return '"' + x.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_toml_value(e) for e in x) + "]"
    raise TypeError(f"cannot write {x!r} as TOML")


def dump_toml(values: dict[str, dict[str, Any]], header: str = "") -> str:
    """TOML text of a two-level table (None values are written as comments)."""
    out = [f"# {line}" for line in header.splitlines()] if header else []
    for section, body in values.items():
        if out:
            out.append("")
        out.append(f"[{section}]")
        for key, val in body.items():
            if val is None:
                out.append(f"# {key} is not set")
            else:
                out.append(f"{key} = {_toml_value(val)}")
    return "\n".join(out) + "\n"
