"""The scenario configuration: one typed schema from which parsing, defaults, the resolved file,
error messages and the dispersible keys all follow.

Each ``[section]`` of a scenario TOML is a frozen dataclass of gimbalkit.config_schema; each of
its keys is a field whose metadata (a :class:`Spec`) says what the key accepts. :func:`parse_config` walks the schema:
unknown sections and keys, wrong types and values out of range raise :class:`ConfigError` naming
the file and line, the key, the value *as written in the file* and what is allowed. Checks that
the C++ core also makes (inertias, step parameters, tip/tilt limits, directions, time rounding)
are the C++ validators, called here once. Times of the scheduler are integer nanoseconds: the
three rates are stored as the nanoseconds they round to and compared as integers.
"""
from __future__ import annotations

import copy
import math
import re
import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from . import _core as gk
from .config_schema import (DEFAULT_STEPS, SECTIONS, STOP_MARGIN_S, CommandConfig, ConfigError,
                            GimbalConfig, GravityConfig, HubConfig, MotorsConfig, PlatformConfig,
                            SimulationConfig, Spec, ThrusterConfig, kMaxOutputRows,
                            kMaxStopTime_s, kMinInertia_kg_m2, keys_of)

__all__ = ["ConfigError", "Spec", "ScenarioConfig", "SimulationConfig", "MotorsConfig",
           "CommandConfig", "GimbalConfig", "HubConfig", "PlatformConfig", "ThrusterConfig",
           "GravityConfig", "SECTIONS", "load_config", "parse_config", "dump_toml", "resolved_toml",
           "resolved_values", "read_toml", "keys_of", "split_key", "explain_run_error", "STOP_MARGIN_S", "DEFAULT_STEPS",
           "kMaxStopTime_s", "kMaxOutputRows"]


@dataclass(frozen=True)
class ScenarioConfig:
    """A validated scenario: one typed section per TOML table, plus where it came from."""

    simulation: SimulationConfig = SimulationConfig()
    motors: MotorsConfig = MotorsConfig()
    command: CommandConfig = CommandConfig(steps=DEFAULT_STEPS)
    gimbal: GimbalConfig = GimbalConfig()
    hub: HubConfig = HubConfig()
    platform: PlatformConfig = PlatformConfig()
    thruster: ThrusterConfig = ThrusterConfig()
    gravity: GravityConfig = GravityConfig()
    base_dir: Path = field(default=Path("."), compare=False)  # relative table paths
    source: str = field(default="<defaults>", compare=False)  # file name or "<defaults>"
    text: str = field(default="", compare=False, repr=False)  # the file's text
    data: dict = field(default_factory=dict, compare=False, repr=False)  # the parsed TOML

    def where(self, section: str, key_name: str | None = None) -> str:
        """'file:line' of a key (or section) given in the file, else the file name."""
        return _Locator(self.source, self.text).where(section, key_name)

    def value(self, dotted: str) -> Any:
        """The value of 'section.key' or an element 'section.key[i]' / 'section.key[i][j]'."""
        s, k, idx = split_key(dotted)
        v = getattr(getattr(self, s), k)
        for i in idx:
            v = v[i]
        return v

    def dispersible(self) -> dict[str, float]:
        """Every real-valued key this config has a value for, element by element, dotted
        ('hub.mass_kg', 'platform.r_PcP_P_m[2]', 'hub.inertia_kg_m2[0][1]'), with its value."""
        out: dict[str, float] = {}
        for s, cls in SECTIONS.items():
            for k, spec in keys_of(cls).items():
                v = getattr(getattr(self, s), k)
                if not spec.numeric or v is None:
                    continue
                for suffix, x in _elements(v):
                    out[f"{s}.{k}{suffix}"] = float(x)
        return out

    def with_values(self, values: dict[str, float]) -> "ScenarioConfig":
        """This config with some dispersible values replaced, validated again like a file.
        Errors name the key and say the value was dispersed."""
        data = copy.deepcopy(self.data)
        changed: set[tuple[str, str]] = set()
        for dotted, x in values.items():
            s, k, idx = split_key(dotted)
            spec = keys_of(SECTIONS[s]).get(k)
            if spec is None or not spec.numeric:
                raise ConfigError(f"{dotted}: not a real-valued scenario key")
            current = data[s][k] if (s, k) in changed else _to_lists(
                getattr(getattr(self, s), k))
            if idx:
                target = current
                for i in idx[:-1]:
                    target = target[i]
                target[idx[-1]] = x
            else:
                current = x
            data.setdefault(s, {})[k] = current
            changed.add((s, k))
        return _parse(data, source=self.source, text=self.text, base_dir=self.base_dir,
                      dispersed=changed)


def split_key(dotted: str) -> tuple[str, str, tuple[int, ...]]:
    """'hub.inertia_kg_m2[0][1]' -> ('hub', 'inertia_kg_m2', (0, 1)); ConfigError if the key is
    not a scenario key or the indices do not fit its shape."""
    m = re.fullmatch(r"([A-Za-z_]\w*)\.([A-Za-z_]\w*)((?:\[\d+\])*)", dotted)
    if not m:
        raise ConfigError(f"{dotted!r} is not a dotted key: expected 'section.key', "
                          "'section.key[i]' or 'section.key[i][j]'")
    s, k = m.group(1), m.group(2)
    idx = tuple(int(i) for i in re.findall(r"\[(\d+)\]", m.group(3)))
    if s not in SECTIONS:
        raise ConfigError(f"{dotted!r}: no section [{s}]: expected one of "
                          + ", ".join(SECTIONS))
    specs = keys_of(SECTIONS[s])
    if k not in specs:
        raise ConfigError(f"{dotted!r}: [{s}] has no key {k}: expected one of "
                          + ", ".join(specs))
    spec = specs[k]
    shape = {"float": (), "vector": (spec.n,), "matrix": (3, 3), "interval": (2,)}.get(spec.kind)
    if shape is None:
        raise ConfigError(f"{dotted!r}: [{s}] {k} is not a real-valued key ({spec.allowed()})")
    if idx and (len(idx) != len(shape) or any(i >= n for i, n in zip(idx, shape))):
        dims = "".join(f"[0..{n - 1}]" for n in shape) or "no index"
        raise ConfigError(f"{dotted!r}: [{s}] {k} takes {dims}")
    return s, k, idx


def _elements(v: Any, suffix: str = "") -> Iterator[tuple[str, float]]:
    if isinstance(v, (tuple, list)):
        for i, x in enumerate(v):
            yield from _elements(x, f"{suffix}[{i}]")
    else:
        yield suffix, v


def _to_lists(v: Any) -> Any:
    return [_to_lists(x) for x in v] if isinstance(v, (tuple, list)) else v


# ---- locating keys and their text in the file -----------------------------------------------

class _Locator:
    """Finds the line of `[section]` / `key = ...` in the TOML text, and the value's text."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.lines = text.splitlines()

    def line(self, section: str, key_name: str | None = None) -> int | None:
        in_section = False
        header = re.compile(r"^\s*\[\s*" + re.escape(section) + r"\s*\]\s*(#.*)?$")
        any_header = re.compile(r"^\s*\[")
        key_re = re.compile(r"^\s*" + re.escape(key_name) + r"\s*=") if key_name else None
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

    def where(self, section: str, key_name: str | None = None) -> str:
        line = self.line(section, key_name)
        return f"{self.path}:{line}" if line else self.path

    def text_of(self, section: str, key_name: str) -> str | None:
        """The value of `key = value` as written (comments dropped, lines joined)."""
        line = self.line(section, key_name)
        if line is None:
            return None
        rest = self.lines[line - 1].split("=", 1)[1]
        out: list[str] = []
        depth, quote = 0, ""
        k = line
        while True:
            for ch in rest:
                if quote:
                    out.append(ch)
                    if ch == quote:
                        quote = ""
                    continue
                if ch == "#":
                    break
                if ch in "\"'":
                    quote = ch
                elif ch in "[{":
                    depth += 1
                elif ch in "]}":
                    depth -= 1
                out.append(ch)
            if depth <= 0 or k >= len(self.lines):
                break
            rest = self.lines[k]
            out.append(" ")
            k += 1
        return re.sub(r"\s+", " ", "".join(out)).strip() or None


# ---- parsing -----------------------------------------------------------------------------------

class _Context:
    """Error messages of one parse: file, line, key, the value as written and what is allowed."""

    def __init__(self, loc: _Locator, data: dict, dispersed: set[tuple[str, str]]) -> None:
        self.loc = loc
        self.data = data
        self.dispersed = dispersed

    def written(self, section: str, key_name: str, value: Any) -> str:
        if (section, key_name) not in self.dispersed:
            text = self.loc.text_of(section, key_name)
            if text is not None:
                return text
        return _toml_value(value) if _writable(value) else repr(value)

    def fail(self, section: str, key_name: str, value: Any, allowed: str) -> ConfigError:
        note = " (as dispersed)" if (section, key_name) in self.dispersed else ""
        return ConfigError(
            f"{self.loc.where(section, key_name)}: [{section}] {key_name} = "
            f"{self.written(section, key_name, value)}{note} is invalid: expected {allowed}")

    def given(self, section: str, key_name: str) -> bool:
        return key_name in self.data.get(section, {})


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _convert(ctx: _Context, s: str, k: str, spec: Spec, v: Any) -> Any:
    """A TOML value checked against its spec and converted to the schema's type."""
    if v is None:
        return None
    seq = (list, tuple)

    def bad() -> ConfigError:
        return ctx.fail(s, k, v, spec.allowed())

    def real(x: Any) -> float:
        if not _is_number(x):
            raise bad()
        try:
            f = float(x)
        except OverflowError:  # a TOML integer beyond double range
            raise bad() from None
        if not math.isfinite(f):
            raise bad()
        if spec.lo is not None and (f < spec.lo or (spec.lo_open and f == spec.lo)):
            raise bad()
        if spec.hi is not None and f > spec.hi:
            raise bad()
        return f

    if spec.kind == "float":
        return real(v)
    if spec.kind in ("vector", "interval"):
        if spec.kind == "interval" and isinstance(v, seq) and len(v) == 0:
            return None
        n = 2 if spec.kind == "interval" else spec.n
        if not isinstance(v, seq) or len(v) != n:
            raise bad()
        return tuple(real(x) for x in v)
    if spec.kind == "matrix":
        if not isinstance(v, seq) or len(v) != 3 or any(
                not isinstance(r, seq) or len(r) != 3 for r in v):
            raise bad()
        return tuple(tuple(real(x) for x in row) for row in v)
    if spec.kind == "order" and v == "simultaneous":
        return v
    if spec.kind in ("int_pair", "order"):
        if (not isinstance(v, seq) or len(v) != 2
                or any(isinstance(x, bool) or not isinstance(x, int) for x in v)):
            raise bad()
        if spec.options and any(x not in spec.options for x in v):
            raise bad()
        if spec.hi is not None and any(abs(x) > spec.hi for x in v):
            raise bad()
        return (int(v[0]), int(v[1]))
    if spec.kind == "choice":
        if not isinstance(v, str) or v not in spec.options:
            raise bad()
        return v
    if not isinstance(v, str) or not v:
        raise bad()
    return v


def _section(ctx: _Context, s: str, cls: type) -> Any:
    body = ctx.data.get(s, {})
    values = {}
    for f in fields(cls):
        spec = f.metadata.get("spec")
        if spec is None:
            continue
        values[f.name] = _convert(ctx, s, f.name, spec, body.get(f.name, f.default))
    return cls(**values)


def _cxx(ctx: _Context, s: str, k: str, value: Any, allowed: str, check: Any, *,
         detail: bool = True) -> Any:
    """Run a C++ validator; its ValueError becomes a ConfigError naming the key (with the C++
    reason when ``detail``: only where that reason speaks of the config's own quantities)."""
    try:
        return check()
    except ValueError as exc:
        raise ctx.fail(s, k, value, f"{allowed}: {exc}" if detail else allowed) from None


def _step_ns(ctx: _Context, k: str, value: float) -> int:
    return _cxx(ctx, "simulation", k, value, "a step of at least 1 ns",
                lambda: gk.sec2nano(value), detail=False)


def _check_simulation(ctx: _Context, c: SimulationConfig) -> SimulationConfig:
    dyn = _step_ns(ctx, "dynamics_step_s", c.dynamics_step_s)
    prof = _step_ns(ctx, "profiler_step_s", c.profiler_step_s)
    out = _step_ns(ctx, "output_step_s", c.output_step_s)
    w = ctx.written
    if prof % dyn:
        raise ctx.fail("simulation", "profiler_step_s", c.profiler_step_s,
                       f"a whole multiple of dynamics_step_s = "
                       f"{w('simulation', 'dynamics_step_s', c.dynamics_step_s)} ({dyn} ns); "
                       f"it is {prof} ns")
    if out % dyn or out % prof:
        raise ctx.fail("simulation", "output_step_s", c.output_step_s,
                       f"a multiple of both dynamics_step_s = "
                       f"{w('simulation', 'dynamics_step_s', c.dynamics_step_s)} ({dyn} ns) and "
                       f"profiler_step_s = {w('simulation', 'profiler_step_s', c.profiler_step_s)}"
                       f" ({prof} ns); it is {out} ns")
    stop_ns = None if c.stop_time_s is None else gk.sec2nano(c.stop_time_s)
    if stop_ns is not None and stop_ns // out + 1 > kMaxOutputRows:
        raise ctx.fail("simulation", "stop_time_s", c.stop_time_s,
                       f"at most {kMaxOutputRows} rows of output: stop_time_s / output_step_s "
                       f"= {stop_ns // out} with output_step_s = "
                       f"{w('simulation', 'output_step_s', c.output_step_s)}")
    # Stored as the nanoseconds they round to.
    return replace(c, dynamics_step_s=gk.nano2sec(dyn), profiler_step_s=gk.nano2sec(prof),
                   output_step_s=gk.nano2sec(out), dynamics_step_ns=dyn, profiler_step_ns=prof,
                   output_step_ns=out)


def _check_motors(ctx: _Context, c: MotorsConfig) -> MotorsConfig:
    if ctx.given("motors", "step_time_s") and ctx.given("motors", "max_accel_deg_s2"):
        raise ctx.fail("motors", "step_time_s", c.step_time_s,
                       "either step_time_s or max_accel_deg_s2, not both")
    if not c.simultaneous and sorted(c.order) != [1, 2]:
        raise ctx.fail("motors", "order", c.order, '[1, 2], [2, 1] or "simultaneous"')
    angle = math.radians(c.step_angle_deg)
    if c.step_time_s is not None:
        p = _cxx(ctx, "motors", "step_time_s", c.step_time_s, "a step time of at least 1 ns",
                 lambda: gk.StepperParams.fromStepTime(angle, c.step_time_s), detail=False)
        return replace(c, max_accel_deg_s2=None, step_nanos=p.stepNanos)
    p = _cxx(ctx, "motors", "max_accel_deg_s2", c.max_accel_deg_s2,
             "an acceleration whose step time 2 sqrt(step_angle_deg / max_accel_deg_s2) is "
             f"between 1 ns and 9.2e9 s (step_angle_deg = "
             f"{ctx.written('motors', 'step_angle_deg', c.step_angle_deg)})",
             lambda: gk.StepperParams.fromMaxAcceleration(angle, math.radians(c.max_accel_deg_s2)),
             detail=False)
    return replace(c, step_nanos=p.stepNanos)


def _check_command(ctx: _Context, c: CommandConfig) -> CommandConfig:
    if c.steps is not None and c.tip_tilt_deg is not None:
        raise ctx.fail("command", "tip_tilt_deg", c.tip_tilt_deg,
                       "exactly one of steps and tip_tilt_deg")
    if c.steps is None and c.tip_tilt_deg is None:
        return replace(c, steps=DEFAULT_STEPS)
    return c


def _check_gimbal(ctx: _Context, c: GimbalConfig) -> GimbalConfig:
    if c.euler_sequence[0] == c.euler_sequence[1]:
        raise ctx.fail("gimbal", "euler_sequence", c.euler_sequence,
                       "two different axes from {1, 2, 3}")
    for k in ("tip_limits_deg", "tilt_limits_deg"):
        lim = getattr(c, k)
        if lim is None:
            continue
        t = gk.TipTiltLimits()
        if k == "tip_limits_deg":
            t.tipMin, t.tipMax = (math.radians(a) for a in lim)
        else:
            t.tiltMin, t.tiltMax = (math.radians(a) for a in lim)
        try:
            t.validate()
        except ValueError:
            raise ctx.fail("gimbal", k, lim, "[lower, upper] with lower <= upper, "
                                             "or [] for no limit") from None
    return c


def _check_body(ctx: _Context, s: str, c: Any) -> Any:
    _cxx(ctx, s, "inertia_kg_m2", c.inertia_kg_m2, "a physical inertia",
         lambda: gk.requireInertia("the inertia", np.array(c.inertia_kg_m2)))
    if any(c.inertia_kg_m2[i][i] < kMinInertia_kg_m2 for i in range(3)):
        raise ctx.fail(s, "inertia_kg_m2", c.inertia_kg_m2,
                       f"diagonal entries (moments about the body axes) >= {kMinInertia_kg_m2:g}")
    return c


def _check_thruster(ctx: _Context, c: ThrusterConfig) -> ThrusterConfig:
    d = _cxx(ctx, "thruster", "direction_P", c.direction_P, "a nonzero direction",
             lambda: gk.normalizedAxis("direction_P", np.array(c.direction_P)))
    return replace(c, direction_P=tuple(float(x) for x in d))


def parse_config(data: dict[str, Any], *, source: str = "<defaults>", text: str = "",
                 base_dir: Path | None = None) -> ScenarioConfig:
    """Validate a parsed TOML document against the schema; fill in defaults."""
    return _parse(data, source=source, text=text, base_dir=base_dir, dispersed=set())


def _parse(data: dict[str, Any], *, source: str, text: str, base_dir: Path | None,
           dispersed: set[tuple[str, str]]) -> ScenarioConfig:
    loc = _Locator(source, text)
    for s, body in data.items():
        if s not in SECTIONS:
            raise ConfigError(f"{loc.where(s)}: unknown section [{s}]: expected one of "
                              + ", ".join(f"[{x}]" for x in SECTIONS))
        if not isinstance(body, dict):
            raise ConfigError(f"{loc.where(s)}: [{s}] must be a table, got {body!r}")
        specs = keys_of(SECTIONS[s])
        for k in body:
            if k not in specs:
                raise ConfigError(f"{loc.where(s, k)}: unknown key [{s}] {k}: expected one of "
                                  + ", ".join(specs))
    ctx = _Context(loc, data, dispersed)
    sec = {s: _section(ctx, s, cls) for s, cls in SECTIONS.items()}
    if ctx.given("motors", "step_time_s") and not ctx.given("motors", "max_accel_deg_s2"):
        sec["motors"] = replace(sec["motors"], max_accel_deg_s2=None)
    sec["motors"] = _check_motors(ctx, sec["motors"])
    sec["command"] = _check_command(ctx, sec["command"])
    sec["gimbal"] = _check_gimbal(ctx, sec["gimbal"])
    if sec["motors"].simultaneous and sec["gimbal"].kinematics != "table":
        raise ctx.fail("motors", "order", "simultaneous",
                       '[1, 2] or [2, 1] with [gimbal] kinematics = '
                       f'{ctx.written("gimbal", "kinematics", sec["gimbal"].kinematics)}: '
                       '"simultaneous" needs [gimbal] kinematics = "table" (the paper\'s step '
                       'geodesic moves one motor at a time)')
    for body in ("hub", "platform"):
        sec[body] = _check_body(ctx, body, sec[body])
    sec["thruster"] = _check_thruster(ctx, sec["thruster"])
    if sec["gravity"].mu_m3_s2 > 0.0 and not any(sec["hub"].r_BN_N_m):
        raise ctx.fail("hub", "r_BN_N_m", sec["hub"].r_BN_N_m,
                       "a position away from the central body when [gravity] mu_m3_s2 > 0")
    sec["simulation"] = _check_simulation(ctx, sec["simulation"])
    return ScenarioConfig(**sec, base_dir=base_dir or Path.cwd(), source=source, text=text,
                          data=data)


# The profiler's rejection ends with its limitAction; the step controller's plan check has none.
_LIMITS_RE = re.compile(r"leaves the limits tip \[[^\]]*\] deg, tilt \[[^\]]*\] deg"
                        r"(?: \(config\.limitAction = kReject\))?")
_DIVERGED_RE = re.compile(r"hub dynamics(?: output)?:? (?:non-finite \S+|\S+ is not finite)"
                          r"(?: at t = (\S+) s)?")


def explain_run_error(cfg: ScenarioConfig, exc: Exception) -> Exception:
    """A simulation error in the config's terms: limits as the user wrote them and config keys
    in place of the C++ fields; other errors unchanged."""
    msg = str(exc)
    loc = _Locator(cfg.source, cfg.text)

    def written(k: str) -> str:
        v = getattr(cfg.gimbal, k)
        text = loc.text_of("gimbal", k)
        return text if text is not None else ("[]" if v is None else _toml_value(v))

    if _LIMITS_RE.search(msg):
        limits = (f"leaves the limits [gimbal] tip_limits_deg = {written('tip_limits_deg')}, "
                  f"tilt_limits_deg = {written('tilt_limits_deg')} ([gimbal] limit_action = "
                  '"reject")')
        return ConfigError(f"{loc.where('gimbal')}: " + _LIMITS_RE.sub(lambda _: limits, msg))
    m = _DIVERGED_RE.search(msg)
    if m:
        at = f" at t = {m.group(1)} s" if m.group(1) else " at the start"
        dyn = loc.text_of("simulation", "dynamics_step_s") or _toml_value(
            cfg.simulation.dynamics_step_s)
        return ConfigError(
            f"{cfg.source}: the hub dynamics diverged{at} (a state or acceleration overflowed): "
            "the [hub], [platform] and [thruster] values give accelerations too large for "
            f"[simulation] dynamics_step_s = {dyn}; expected physically consistent masses, "
            "inertias and thrust, or a shorter dynamics step")
    return exc


def read_toml(path: str | Path, what: str, error: type[Exception]) -> tuple[str, dict]:
    """(text, parsed TOML) of a file, every failure an `error` naming the file (and line and
    column where there is one): not a regular file (a FIFO would block), unreadable, not
    UTF-8, not valid TOML. `what` names the file in messages ("config", "campaign")."""
    p = Path(path)
    try:
        if p.exists() and not p.is_file():
            kind = "a folder" if p.is_dir() else "not a regular file (a FIFO, socket or device)"
            raise error(f"{p}: the {what} file is {kind}: expected a TOML file")
        raw = p.read_bytes()
    except OSError as exc:
        raise error(f"{p}: cannot read the {what} file: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        col = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
        raise error(f"{p}:{line}: not UTF-8 text: byte 0x{raw[exc.start]:02x} at column "
                    f"{col}: expected a UTF-8 encoded TOML file") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        m = re.search(r"at line (\d+)", str(exc))
        where = f"{p}:{m.group(1)}" if m else str(p)
        raise error(f"{where}: not valid TOML: {exc}") from None
    return text, data


def load_config(path: str | Path | None) -> ScenarioConfig:
    """Read and validate a TOML file (None: all defaults)."""
    if path is None:
        return parse_config({})
    p = Path(path)
    text, data = read_toml(p, "config", ConfigError)
    return parse_config(data, source=str(p), text=text, base_dir=p.resolve().parent)


# ---- writing ---------------------------------------------------------------------------------

def _writable(x: Any) -> bool:
    try:
        _toml_value(x)
        return True
    except TypeError:
        return False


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


def _ns_text(ns: int) -> str:
    """The exact decimal of ns nanoseconds in seconds, as a TOML float ('0.01', '2.0')."""
    whole, frac = divmod(ns, 1_000_000_000)
    return f"{whole}.{frac:09d}".rstrip("0").rstrip(".") + ("" if frac else ".0")


def dump_toml(values: dict[str, dict[str, Any]], header: str = "",
              comments: dict[tuple[str, str], str] | None = None) -> str:
    """TOML text of a two-level table (None values are written as comments)."""
    comments = comments or {}
    out = [f"# {line}" for line in header.splitlines()] if header else []
    for section, body in values.items():
        if out:
            out.append("")
        out.append(f"[{section}]")
        for k, val in body.items():
            note = comments.get((section, k))
            if val is None:
                out.append(f"# {k} is not set" + (f" ({note})" if note else ""))
            else:
                text = val if isinstance(val, _Verbatim) else _toml_value(val)
                out.append(f"{k} = {text}" + (f"  # {note}" if note else ""))
    return "\n".join(out) + "\n"


class _Verbatim(str):
    """TOML text written as is."""


def resolved_values(cfg: ScenarioConfig, stop_s: float, table_path: str
                    ) -> tuple[dict[str, dict[str, Any]], dict[tuple[str, str], str]]:
    """Every key with the value a run used (the defaults filled in), and comments."""
    values: dict[str, dict[str, Any]] = {}
    notes: dict[tuple[str, str], str] = {}
    for s, cls in SECTIONS.items():
        body = getattr(cfg, s)
        values[s] = {}
        for k, spec in keys_of(cls).items():
            v = getattr(body, k)
            values[s][k] = _to_lists(v) if v is not None else ([] if spec.kind == "interval"
                                                               else None)
    sim = cfg.simulation
    values["simulation"]["stop_time_s"] = stop_s
    for k in ("dynamics_step", "profiler_step", "output_step"):
        ns = getattr(sim, f"{k}_ns")
        values["simulation"][f"{k}_s"] = gk.nano2sec(ns)
        notes[("simulation", f"{k}_s")] = f"exactly {ns} ns"
    step_s = _ns_text(cfg.motors.step_nanos)
    if cfg.motors.step_time_s is not None:
        values["motors"]["step_time_s"] = gk.nano2sec(cfg.motors.step_nanos)
        values["motors"].pop("max_accel_deg_s2")
        notes[("motors", "step_time_s")] = f"exactly {cfg.motors.step_nanos} ns"
    else:
        values["motors"].pop("step_time_s")
        notes[("motors", "max_accel_deg_s2")] = f"step time {step_s} s"
    if cfg.command.tip_tilt_deg is not None:
        values["command"].pop("steps")
    else:
        values["command"].pop("tip_tilt_deg")
    if cfg.gimbal.table != "default":  # absolute, so the file runs from any directory
        values["gimbal"]["table"] = table_path
    for k in ("tip_limits_deg", "tilt_limits_deg"):
        if getattr(cfg.gimbal, k) is None:
            notes[("gimbal", k)] = "no limit"
    return values, notes


def resolved_toml(cfg: ScenarioConfig, stop_s: float, table_path: str, header: str = "") -> str:
    """The resolved config as TOML text; it runs again as a config and gives the same run."""
    values, notes = resolved_values(cfg, stop_s, table_path)
    # The rates and the step time as the exact decimal of their nanoseconds.
    for k in ("dynamics_step", "profiler_step", "output_step"):
        values["simulation"][f"{k}_s"] = _Verbatim(_ns_text(getattr(cfg.simulation, f"{k}_ns")))
    if "step_time_s" in values["motors"]:
        values["motors"]["step_time_s"] = _Verbatim(_ns_text(cfg.motors.step_nanos))
    return dump_toml(values, header=header, comments=notes)
