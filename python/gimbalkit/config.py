"""The scenario configuration: one typed schema from which parsing, defaults, the resolved file,
error messages and the dispersible keys all follow.

Each ``[section]`` of a scenario TOML is a frozen dataclass of gimbalkit.config_schema; each of
its keys is a field whose metadata (a :class:`Spec`) says what the key accepts.
:func:`parse_config` walks the schema: unknown sections and keys, wrong types and values out of
range raise :class:`ConfigError` naming the file and line, the key, the value *as written in the
file* and what is allowed. Checks that the C++ core also makes (inertias, step parameters,
tip/tilt limits, directions, axes, time rounding) are the C++ validators, called here once. Times
of the scheduler are integer nanoseconds: the three rates are stored as the nanoseconds they
round to and compared as integers.

The tree of bodies (``[[body]]`` entries, the shorthand tables as body 0 "platform") and the
thrusters (``[[thruster]]`` entries or the ``[thruster]`` table) parse into
``ScenarioConfig.bodies`` and ``.thrusters``; docs/config.md describes the rules. Where a key is
in the text, and writing TOML, are gimbalkit.toml_text.
"""
from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import _core as gk
from .config_schema import (DEFAULT_STEPS, DRIVE_KEYS, GIMBAL_TABLES, HUB, PLATFORM, SECTIONS,
                            STOP_MARGIN_S, BodyConfig, CommandConfig, ConfigError, GimbalConfig,
                            GravityConfig, HubConfig, MarginsConfig, MotorsConfig,
                            MOTOR_MODEL_KEYS, PlatformConfig,
                            SimulationConfig, SingleAxisConfig, Spec, ThrusterConfig,
                            kMaxOutputRows, kMaxStopTime_s, kMaxTableColumn, kMinInertia_kg_m2,
                            keys_of)
from .toml_text import (_ADDRESS_RE, _Locator, _Verbatim, _ns_text, _toml_value, _writable,
                        dump_toml, read_toml)

__all__ = ["ConfigError", "Spec", "ScenarioConfig", "SimulationConfig", "MotorsConfig",
           "CommandConfig", "GimbalConfig", "HubConfig", "PlatformConfig", "ThrusterConfig",
           "GravityConfig", "SingleAxisConfig", "BodyConfig", "SECTIONS", "load_config",
           "parse_config", "dump_toml", "resolved_toml", "resolved_values", "read_toml", "keys_of",
           "split_key", "explain_run_error", "STOP_MARGIN_S", "DEFAULT_STEPS", "kMaxStopTime_s",
           "kMaxOutputRows"]

#: The top-level tables that are the shorthand for one gimbal body "platform" on the hub.
SHORTHAND_SECTIONS = ("platform", "motors", "command", "gimbal")


def shorthand_body(platform: PlatformConfig, motors: MotorsConfig, command: CommandConfig,
                   gimbal: GimbalConfig) -> BodyConfig:
    """The body the shorthand tables stand for: "platform", a gimbal drive on the hub."""
    return BodyConfig(name=PLATFORM, parent=HUB, mass_kg=platform.mass_kg,
                      inertia_kg_m2=platform.inertia_kg_m2, r_PcP_P_m=platform.r_PcP_P_m,
                      mount_position_m=platform.r_MB_B_m, mount_sigma=platform.sigma_MB,
                      drive="gimbal", motors=motors, command=command, gimbal=gimbal,
                      parent_index=-1)


_DEFAULT_COMMAND = CommandConfig(steps=DEFAULT_STEPS)
_DEFAULT_BODIES = (shorthand_body(PlatformConfig(), MotorsConfig(), _DEFAULT_COMMAND,
                                  GimbalConfig()),)
_DEFAULT_THRUSTERS = (ThrusterConfig(),)


@dataclass(frozen=True)
class ScenarioConfig:
    """A validated scenario: one typed section per TOML table, the tree of bodies and the
    thrusters, plus where it came from.

    ``bodies`` and ``thrusters`` are the one form every consumer reads: the shorthand tables
    ([platform], [motors], [command], [gimbal]) are body 0, "platform", a gimbal drive on the
    hub, followed by the [[body]] entries; the [thruster] table is one thruster on "platform",
    [[thruster]] entries are the list. The sections ``platform``, ``motors``, ``command`` and
    ``gimbal`` are the shorthand's (None when the file has [[body]] entries and none of those
    tables), ``thruster`` the [thruster] table's (None with [[thruster]] entries, or with
    neither a table nor the shorthand)."""

    simulation: SimulationConfig = SimulationConfig()
    motors: MotorsConfig | None = MotorsConfig()
    command: CommandConfig | None = _DEFAULT_COMMAND
    gimbal: GimbalConfig | None = GimbalConfig()
    hub: HubConfig = HubConfig()
    platform: PlatformConfig | None = PlatformConfig()
    thruster: ThrusterConfig | None = ThrusterConfig()
    gravity: GravityConfig = GravityConfig()
    margins: MarginsConfig = MarginsConfig()
    bodies: tuple[BodyConfig, ...] = _DEFAULT_BODIES  # declaration order, parents first
    thrusters: tuple[ThrusterConfig, ...] = _DEFAULT_THRUSTERS
    base_dir: Path = field(default=Path("."), compare=False)  # relative table paths
    source: str = field(default="<defaults>", compare=False)  # file name or "<defaults>"
    text: str = field(default="", compare=False, repr=False)  # the file's text
    data: dict = field(default_factory=dict, compare=False, repr=False)  # the parsed TOML
    #: (section, address) pairs for where(): a view of a tree's gimbal body as the top-level
    #: sections ("gimbal" -> "body[3].gimbal"), so errors name that body's lines
    aliases: tuple = field(default=(), compare=False, repr=False)

    @property
    def shorthand(self) -> bool:
        """Whether bodies[0] is the shorthand's "platform" (the top-level tables)."""
        return self.platform is not None

    def body_address(self, index: int) -> str:
        """The table of bodies[index] in the file, for :meth:`where`: "platform" (the
        shorthand) or "body[k]" (the k-th [[body]] entry)."""
        if index < 0 or index >= len(self.bodies):
            raise IndexError(f"body index {index} out of range [0, {len(self.bodies)})")
        k = index - (1 if self.shorthand else 0)
        return "platform" if k < 0 else f"body[{k}]"

    def thruster_address(self, index: int) -> str:
        """The table of thrusters[index]: "thruster" (the table) or "thruster[k]" (an entry)."""
        if index < 0 or index >= len(self.thrusters):
            raise IndexError(f"thruster index {index} out of range [0, {len(self.thrusters)})")
        return "thruster" if self.thruster is not None else f"thruster[{index}]"

    def where(self, section: str, key_name: str | None = None) -> str:
        """'file:line' of a key (or table) given in the file, else the file name. ``section``
        is a table's address: "motors", "body[2]" (the third [[body]] entry),
        "body[2].motors" (its sub-table) or "thruster[0]"."""
        section = dict(self.aliases).get(section, section)
        return _Locator(self.source, self.text).where(section, key_name)

    def value(self, dotted: str) -> Any:
        """The value of a dotted key (gimbalkit.config_keys): 'section.key', an element
        'section.key[i]' / 'section.key[i][j]', 'body.<name>.<key>', 'thruster.<index>.<key>'."""
        from .config_keys import key_address

        a = key_address(self, dotted)
        v = a.value
        for i in a.index:
            v = v[i]
        return v

    def dispersible(self) -> dict[str, float]:
        """Every real-valued key this config has a value for, element by element, dotted
        ('hub.mass_kg', 'platform.r_PcP_P_m[2]', 'hub.inertia_kg_m2[0][1]',
        'body.boom.mass_kg', 'thruster.0.thrust_N'), with its value."""
        from .config_keys import dispersible

        return dispersible(self)

    def with_values(self, values: dict[str, float]) -> "ScenarioConfig":
        """This config with some dispersible values (dotted names, as :meth:`value`)
        replaced, validated again like a file. Errors name the key and say the value was
        dispersed."""
        from .config_keys import dispersed_data

        data, changed = dispersed_data(self, values)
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


def _to_lists(v: Any) -> Any:
    return [_to_lists(x) for x in v] if isinstance(v, (tuple, list)) else v


# ---- parsing -----------------------------------------------------------------------------------

_NAME_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class _Context:
    """Error messages of one parse: file, line, key, the value as written and what is allowed.
    Tables are addressed as in _Locator: "motors", "body[2]", "body[2].motors", "thruster[0]"."""

    def __init__(self, loc: _Locator, data: dict, dispersed: set[tuple[str, str]],
                 base_dir: Path | None = None) -> None:
        self.loc = loc
        self.data = data
        self.dispersed = dispersed
        self.base_dir = base_dir or Path.cwd()  # of relative file paths (curves)

    def table(self, section: str) -> dict:
        """The parsed TOML table at an address ({} when it is not in the file)."""
        m = _ADDRESS_RE.fullmatch(section)
        top, k, sub = m.group(1), m.group(2), m.group(3)
        t: Any = self.data.get(top, {})
        if k is not None:
            t = t[int(k)] if isinstance(t, list) and int(k) < len(t) else {}
        if sub is not None:
            t = t.get(sub, {}) if isinstance(t, dict) else {}
        return t if isinstance(t, dict) else {}

    def label(self, section: str) -> str:
        """How a message names a table: '[motors]', '[[body]] "boom"' (or '[[body]] #3' when
        the entry has no valid name), '[[body]] "boom" [body.motors]', '[[thruster]] #1'."""
        m = _ADDRESS_RE.fullmatch(section)
        top, k, sub = m.group(1), m.group(2), m.group(3)
        if k is None:
            return f"[{top}]"
        name = self.table(f"{top}[{k}]").get("name")
        ident = f'"{name}"' if isinstance(name, str) and _NAME_RE.fullmatch(name) else \
            f"#{int(k) + 1}"
        return f"[[{top}]] {ident}" + (f" [{top}.{sub}]" if sub else "")

    def written(self, section: str, key_name: str, value: Any) -> str:
        if (section, key_name) not in self.dispersed:
            text = self.loc.text_of(section, key_name)
            if text is not None:
                return text
        return _toml_value(value) if _writable(value) else repr(value)

    def fail(self, section: str, key_name: str, value: Any, allowed: str) -> ConfigError:
        note = " (as dispersed)" if (section, key_name) in self.dispersed else ""
        return ConfigError(
            f"{self.loc.where(section, key_name)}: {self.label(section)} {key_name} = "
            f"{self.written(section, key_name, value)}{note} is invalid: expected {allowed}")

    def error(self, section: str, key_name: str | None, message: str) -> ConfigError:
        """A message about a table (or one of its keys) that is not about a value."""
        return ConfigError(f"{self.loc.where(section, key_name)}: {self.label(section)} "
                           f"{message}")

    def given(self, section: str, key_name: str) -> bool:
        return key_name in self.table(section)


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


_SEQ = (list, tuple)


def _real(spec: Spec, x: Any, bad: Callable[[], ConfigError]) -> float:
    """A finite number within the spec's bounds."""
    if type(x) is float:  # the common case, first (10 000-body configs)
        f = x
    elif not _is_number(x):
        raise bad()
    else:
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


def _to_vector(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> Any:
    if spec.kind == "interval" and isinstance(v, _SEQ) and len(v) == 0:
        return None
    n = 2 if spec.kind == "interval" else spec.n
    if not isinstance(v, _SEQ) or len(v) != n:
        raise bad()
    return tuple(_real(spec, x, bad) for x in v)


def _to_matrix(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> Any:
    if not isinstance(v, _SEQ) or len(v) != 3 or any(
            not isinstance(r, _SEQ) or len(r) != 3 for r in v):
        raise bad()
    return tuple(tuple(_real(spec, x, bad) for x in row) for row in v)


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _to_pair(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> Any:
    if spec.kind == "order" and v == "simultaneous":
        return v
    if not isinstance(v, _SEQ) or len(v) != 2 or not all(_is_int(x) for x in v):
        raise bad()
    if spec.options and any(x not in spec.options for x in v):
        raise bad()
    if spec.hi is not None and any(abs(x) > spec.hi for x in v):
        raise bad()
    return (int(v[0]), int(v[1]))


def _to_int(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> int:
    if not _is_int(v) or (spec.hi is not None and abs(v) > spec.hi):
        raise bad()
    return int(v)


def _to_choice(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> str:
    if not isinstance(v, str) or v not in spec.options:
        raise bad()
    return v


def _to_name(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> str:
    if not isinstance(v, str) or not _NAME_RE.fullmatch(v):
        raise bad()
    return v


def _to_str(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> str:
    if not isinstance(v, str) or not v:
        raise bad()
    return v


def _to_columns(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> Any:
    """{role: name or index} -> ((role, name or index), ...) in the order of spec.options."""
    if not isinstance(v, dict) or not v or any(r not in spec.options for r in v):
        raise bad()
    for c in v.values():
        if isinstance(c, str) and c.strip():
            continue
        if not _is_int(c) or not 0 <= c <= kMaxTableColumn:
            raise bad()
    return tuple((r, v[r]) for r in spec.options if r in v)


def _to_paths(spec: Spec, v: Any, bad: Callable[[], ConfigError]) -> tuple[str, ...]:
    """A path for every one of spec.n motors, or a list of spec.n paths."""
    if isinstance(v, str) and v:
        return (v,) * spec.n
    if not isinstance(v, _SEQ) or len(v) != spec.n or any(
            not isinstance(x, str) or not x for x in v):
        raise bad()
    return tuple(v)


#: Spec.kind -> converter(spec, value, bad) of a TOML value to the schema's type.
_CONVERTERS: dict[str, Callable[[Spec, Any, Callable[[], ConfigError]], Any]] = {
    "float": _real, "vector": _to_vector, "interval": _to_vector, "matrix": _to_matrix,
    "order": _to_pair, "int_pair": _to_pair, "int": _to_int, "choice": _to_choice,
    "name": _to_name, "columns": _to_columns, "paths": _to_paths,
}


def _convert(ctx: _Context, s: str, k: str, spec: Spec, v: Any) -> Any:
    """A TOML value checked against its spec and converted to the schema's type."""
    if v is None:
        return None
    return _CONVERTERS.get(spec.kind, _to_str)(spec, v, lambda: ctx.fail(s, k, v, spec.allowed()))


def _section(ctx: _Context, s: str, cls: type, *, required: bool = False) -> Any:
    """The keys of ``cls`` in the table ``s``, converted; defaults for the others (every key
    required when ``required``, else those whose spec says so)."""
    body = ctx.table(s)
    values = {}
    for name, spec, default in _specs(cls):
        if name in body:
            v = body[name]
        elif required or spec.required:
            raise ctx.error(s, None, f"has no {name}: expected {name} = {spec.allowed()}")
        else:
            v = default
        values[name] = _convert(ctx, s, name, spec, v)
    return cls(**values)


@functools.lru_cache(maxsize=None)
def _specs(cls: type) -> tuple[tuple[str, Spec, Any], ...]:
    """(name, spec, default) of each schema field of a section class."""
    return tuple((f.name, f.metadata["spec"], f.default) for f in fields(cls)
                 if f.metadata.get("spec") is not None)


def _check_keys(ctx: _Context, s: str, allowed: Any) -> None:
    """Every key of the table ``s`` is one of ``allowed``."""
    for k in ctx.table(s):
        if k not in allowed:
            raise ConfigError(f"{ctx.loc.where(s, k)}: unknown key {ctx.label(s)} {k}: "
                              "expected one of " + ", ".join(allowed))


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


def _check_stepper(ctx: _Context, s: str, c: Any) -> Any:
    """The step time of a stepper's keys (MotorsConfig, SingleAxisConfig) in the table ``s``:
    step_time_s or max_accel_deg_s2, through the C++ StepperParams."""
    if ctx.given(s, "step_time_s") and ctx.given(s, "max_accel_deg_s2"):
        raise ctx.fail(s, "step_time_s", c.step_time_s,
                       "either step_time_s or max_accel_deg_s2, not both")
    angle = math.radians(c.step_angle_deg)
    if c.step_time_s is not None:
        p = _cxx(ctx, s, "step_time_s", c.step_time_s, "a step time of at least 1 ns",
                 lambda: gk.StepperParams.fromStepTime(angle, c.step_time_s), detail=False)
        return replace(c, max_accel_deg_s2=None, step_nanos=p.stepNanos)
    p = _cxx(ctx, s, "max_accel_deg_s2", c.max_accel_deg_s2,
             "an acceleration whose step time 2 sqrt(step_angle_deg / max_accel_deg_s2) is "
             f"between 1 ns and 9.2e9 s (step_angle_deg = "
             f"{ctx.written(s, 'step_angle_deg', c.step_angle_deg)})",
             lambda: gk.StepperParams.fromMaxAcceleration(angle, math.radians(c.max_accel_deg_s2)),
             detail=False)
    return replace(c, step_nanos=p.stepNanos)


def _check_motors(ctx: _Context, c: MotorsConfig, s: str = "motors") -> MotorsConfig:
    if not c.simultaneous and sorted(c.order) != [1, 2]:
        raise ctx.fail(s, "order", c.order, '[1, 2], [2, 1] or "simultaneous"')
    c = _check_stepper(ctx, s, c)
    shaft_steps = tuple(math.radians(c.step_angle_deg) * n for n in c.gear_ratio)
    return _check_motor_model(ctx, s, c, shaft_steps)


def _check_motor_model(ctx: _Context, s: str, c: Any, shaft_steps: tuple[float, ...]) -> Any:
    """A stepper's motor model (docs/motors.md): a pull-out torque or curve when any model key
    is given, the curves read (file:line errors) and covering the steps' peak speed."""
    from .motors import PulloutCurve

    defaults = {name: d for name, _, d in _specs(type(c))}
    keys = MOTOR_MODEL_KEYS + (("gear_ratio",) if isinstance(c, MotorsConfig) else ())
    given = [k for k in keys if getattr(c, k) != defaults[k]]  # the resolved file writes the
    if not given:  # defaults: it runs again
        return c
    if ctx.given(s, "pullout_torque_Nm") and ctx.given(s, "pullout_curve"):
        raise ctx.fail(s, "pullout_curve", c.pullout_curve,
                       "either pullout_torque_Nm or pullout_curve, not both")
    if c.pullout_torque_Nm is None and c.pullout_curve is None:
        k = given[0]
        raise ctx.error(s, k, f"{k} = {ctx.written(s, k, getattr(c, k))} is given, and neither "
                        "pullout_torque_Nm nor pullout_curve: a motor model needs the torque the "
                        "motor has (docs/motors.md)")
    n = len(shaft_steps)
    torque = c.pullout_torque_Nm if n > 1 or c.pullout_torque_Nm is None else (
        c.pullout_torque_Nm,)
    paths = c.pullout_curve if n > 1 or c.pullout_curve is None else (c.pullout_curve,)
    curves = tuple(PulloutCurve.constant(t) for t in torque) if torque is not None else \
        tuple(_curve(ctx, s, p, step) for p, step in zip(paths, shaft_steps))
    for k, (curve, step) in enumerate(zip(curves, shaft_steps)):
        _check_curve_speed(ctx, s, c, curve, step, k if n > 1 else None)
    return replace(c, pullout_curves=curves)


def _curve(ctx: _Context, s: str, path: str, shaft_step_rad: float) -> Any:
    from .motors import read_pullout_curve

    p = Path(path)
    p = p if p.is_absolute() else ctx.base_dir / p
    source = (f"{ctx.loc.where(s, 'pullout_curve')}: {ctx.label(s)} pullout_curve = "
              f"{ctx.written(s, 'pullout_curve', path)}")
    return read_pullout_curve(p, shaft_step_rad, source)


def _check_curve_speed(ctx: _Context, s: str, c: Any, curve: Any, shaft_step_rad: float,
                       k: int | None) -> None:
    """A bang-bang step peaks at twice its mean speed: beyond the curve nothing is left."""
    dt = gk.nano2sec(c.step_nanos)
    peak = 2.0 * shaft_step_rad / dt
    if peak <= curve.max_speed_rad_s:
        return
    who = f"motor {k + 1}'s" if k is not None else "the motor's"
    raise ctx.error(s, "pullout_curve", f"pullout_curve: {who} steps of {dt:g} s ({1.0 / dt:g} "
                    f"steps/s) peak at {peak:g} rad/s at the shaft, beyond the curve's range "
                    f"[{curve.speeds_rad_s[0]:g}, {curve.max_speed_rad_s:g}] rad/s: expected "
                    "a curve reaching the steps' peak speed, or slower steps")


def _check_command(ctx: _Context, c: CommandConfig, s: str = "command") -> CommandConfig:
    if c.steps is not None and c.tip_tilt_deg is not None:
        raise ctx.fail(s, "tip_tilt_deg", c.tip_tilt_deg,
                       "exactly one of steps and tip_tilt_deg")
    if c.steps is None and c.tip_tilt_deg is None:
        return replace(c, steps=DEFAULT_STEPS)
    return c


def _check_gimbal(ctx: _Context, c: GimbalConfig, s: str = "gimbal") -> GimbalConfig:
    if c.euler_sequence[0] == c.euler_sequence[1]:
        raise ctx.fail(s, "euler_sequence", c.euler_sequence,
                       "two different axes from {1, 2, 3}")
    cols = [v for _, v in c.columns or ()]
    if len(set(cols)) != len(cols):
        raise ctx.fail(s, "columns", dict(c.columns), "a different column for each role")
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
            raise ctx.fail(s, k, lim, "[lower, upper] with lower <= upper, "
                                      "or [] for no limit") from None
    if c.table_sigma_deg is not None and c.interpolation != "cubic":
        raise ctx.fail(s, "table_sigma_deg", c.table_sigma_deg,
                       f"no table_sigma_deg with interpolation = "
                       f"{ctx.written(s, 'interpolation', c.interpolation)}: the smoothing "
                       'spline needs interpolation = "cubic" (slerp interpolates the nodes '
                       "exactly)")
    return c


def _gimbal_chain(ctx: _Context, prefix: str = ""
                  ) -> tuple[MotorsConfig, CommandConfig, GimbalConfig]:
    """The motors, command and gimbal of a gimbal drive: the top-level tables (prefix "") or
    the sub-tables of a [[body]] entry (prefix "body[k]."), with the same checks."""
    m, c, g = (f"{prefix}{t}" for t in GIMBAL_TABLES)
    motors = _check_motors(ctx, _section(ctx, m, MotorsConfig), m)
    command = _check_command(ctx, _section(ctx, c, CommandConfig), c)
    gimbal = _check_gimbal(ctx, _section(ctx, g, GimbalConfig), g)
    table = "[body.gimbal]" if prefix else "[gimbal]"
    if motors.simultaneous and gimbal.kinematics != "table":
        raise ctx.fail(m, "order", "simultaneous",
                       f'[1, 2] or [2, 1] with {table} kinematics = '
                       f'{ctx.written(g, "kinematics", gimbal.kinematics)}: '
                       f'"simultaneous" needs {table} kinematics = "table" (the paper\'s step '
                       'geodesic moves one motor at a time)')
    return motors, command, gimbal


def _check_body(ctx: _Context, s: str, c: Any) -> Any:
    _cxx(ctx, s, "inertia_kg_m2", c.inertia_kg_m2, "a physical inertia",
         lambda: gk.requireInertia("the inertia", np.array(c.inertia_kg_m2)))
    if any(c.inertia_kg_m2[i][i] < kMinInertia_kg_m2 for i in range(3)):
        raise ctx.fail(s, "inertia_kg_m2", c.inertia_kg_m2,
                       f"diagonal entries (moments about the body axes) >= {kMinInertia_kg_m2:g}")
    return c


def _check_thruster(ctx: _Context, c: ThrusterConfig, s: str = "thruster") -> ThrusterConfig:
    d = _cxx(ctx, s, "direction_P", c.direction_P, "a nonzero direction",
             lambda: gk.normalizedAxis("direction_P", np.array(c.direction_P)))
    return replace(c, direction_P=tuple(float(x) for x in d))


# ---- the tree: [[body]] and [[thruster]] entries ----------------------------------------------

_BODY_KEYS = keys_of(BodyConfig)
_ANY_BODY_KEY = tuple(_BODY_KEYS) + tuple(k for d in DRIVE_KEYS.values() for k in d)


def _parse_body(ctx: _Context, k: int) -> BodyConfig:
    """The k-th [[body]] entry, its drive's keys included; its parent is resolved later."""
    s = f"body[{k}]"
    entry = ctx.table(s)
    _check_keys(ctx, s, _ANY_BODY_KEY)
    b = _check_body(ctx, s, _section(ctx, s, BodyConfig))
    own = DRIVE_KEYS[b.drive]
    for key_name in entry:
        if key_name in _BODY_KEYS or key_name in own:
            continue
        other = next(d for d, keys in DRIVE_KEYS.items() if key_name in keys)
        what = f"[body.{key_name}]" if key_name in GIMBAL_TABLES else key_name
        takes = (", ".join(own) if b.drive != "gimbal" else
                 ", ".join(f"[body.{t}]" for t in own)) or "none"
        at = ctx.loc.where(f"{s}.{key_name}" if key_name in GIMBAL_TABLES else s,
                           None if key_name in GIMBAL_TABLES else key_name)
        raise ConfigError(f"{at}: {ctx.label(s)} {what} is for drive = {_toml_value(other)}, "
                          f"and this body has drive = {ctx.written(s, 'drive', b.drive)}: "
                          f"expected its drive's keys besides {', '.join(_BODY_KEYS)} "
                          f"({takes})")
    if b.drive == "single_axis":
        a = _check_stepper(ctx, s, _section(ctx, s, SingleAxisConfig))
        a = _check_motor_model(ctx, s, a, (math.radians(a.step_angle_deg),))
        axis = _cxx(ctx, s, "axis_M", a.axis_M, "a nonzero axis",
                    lambda: gk.normalizedAxis("axis_M", np.array(a.axis_M)))
        start_ns = gk.sec2nano(a.start_time_s)  # in range: the spec bounds it by 1e9 s
        return replace(b, single_axis=replace(a, axis_M=tuple(float(x) for x in axis),
                                              start_time_s=gk.nano2sec(start_ns),
                                              start_time_ns=start_ns))
    if b.drive == "gimbal":
        missing = [f"[body.{t}]" for t in GIMBAL_TABLES if t not in entry]
        if missing:
            raise ctx.error(s, "drive", 'drive = "gimbal" needs its sub-tables [body.motors], '
                            "[body.command] and [body.gimbal] after the entry (their keys as "
                            "in the top-level [motors], [command] and [gimbal], each optional); "
                            "missing: " + ", ".join(missing))
        for t, cls in GIMBAL_TABLES.items():
            if not isinstance(entry[t], dict):
                raise ctx.error(s, t, f"{t} = {ctx.written(s, t, entry[t])} is invalid: "
                                f"expected a sub-table [body.{t}]")
            _check_keys(ctx, f"{s}.{t}", keys_of(cls))
        motors, command, gimbal = _gimbal_chain(ctx, f"{s}.")
        return replace(b, motors=motors, command=command, gimbal=gimbal)
    return b


def _resolve_tree(ctx: _Context, bodies: list[BodyConfig], shorthand: bool
                  ) -> tuple[BodyConfig, ...]:
    """Names unique, every parent "hub" or an earlier body; parent_index filled in.
    bodies[0] is the shorthand's platform when ``shorthand``, the rest the [[body]] entries."""
    first = 1 if shorthand else 0

    def at(i: int) -> str:
        return "platform" if i < first else f"body[{i - first}]"

    def named(i: int) -> str:
        if i < first:
            return 'the shorthand\'s "platform" (the [platform], [motors], [command] and ' \
                   '[gimbal] tables)'
        return f"the body at {ctx.loc.where(at(i), 'name')}"

    index: dict[str, int] = {}
    for i, b in enumerate(bodies):
        if b.name == HUB:
            raise ctx.fail(at(i), "name", b.name,
                           'a name other than "hub" (the root of every tree)')
        if b.name in index:
            raise ctx.fail(at(i), "name", b.name,
                           f"a name no other body has: {named(index[b.name])} has it")
        index[b.name] = i
    def expected_parent(i: int) -> str:  # built only for an error (linear loading)
        earlier = ", ".join(_toml_value(x.name) for x in bodies[:i])
        return '"hub" or the name of an earlier body' + (f" ({earlier})" if earlier else
                                                         " (there is none)")

    out = list(bodies[:first])
    for i in range(first, len(bodies)):
        b, s = bodies[i], at(i)
        p = b.parent
        if p == HUB:
            out.append(replace(b, parent_index=-1))
            continue
        if p in index and index[p] < i:
            out.append(replace(b, parent_index=index[p]))
            continue
        expected = expected_parent(i)
        if p == b.name:
            raise ctx.fail(s, "parent", p, expected + ": a body is not its own parent")
        if p not in index:
            raise ctx.fail(s, "parent", p, expected + f": there is no body {_toml_value(p)}")
        if index[p] > i:
            chain = [b.name, p]
            while chain[-1] in index:
                nxt = bodies[index[chain[-1]]].parent
                if nxt == b.name:
                    cycle = " -> ".join(_toml_value(x) for x in chain + [b.name])
                    raise ctx.fail(s, "parent", p, expected + f": the parents {cycle} are a "
                                   "cycle (each name followed by its parent)")
                if nxt == HUB or nxt in chain:
                    break
                chain.append(nxt)
            raise ctx.fail(s, "parent", p, expected + f": {_toml_value(p)} is declared later, "
                           f"at {ctx.loc.where(at(index[p]), 'name')} (declare every parent "
                           "before its children)")
    return tuple(out)


def _parse_thrusters(ctx: _Context, bodies: tuple[BodyConfig, ...]
                     ) -> tuple[ThrusterConfig, ...]:
    """The [[thruster]] entries: every key required, body "hub" or a body's name."""
    names = [b.name for b in bodies]
    out = []
    for k in range(len(ctx.data["thruster"])):
        s = f"thruster[{k}]"
        _check_keys(ctx, s, keys_of(ThrusterConfig, entry=True))
        t = _check_thruster(ctx, _section(ctx, s, ThrusterConfig, required=True), s)
        if t.body != HUB and t.body not in names:
            raise ctx.fail(s, "body", t.body, '"hub" or the name of a body ('
                           + ", ".join(_toml_value(x) for x in [HUB] + names) + ")")
        out.append(t)
    return tuple(out)


def parse_config(data: dict[str, Any], *, source: str = "<defaults>", text: str = "",
                 base_dir: Path | None = None) -> ScenarioConfig:
    """Validate a parsed TOML document against the schema; fill in defaults."""
    return _parse(data, source=source, text=text, base_dir=base_dir, dispersed=set())


_ARRAYS = ("body", "thruster")  # the tables that may be arrays of tables ([[body]], [[thruster]])


def _check_tables(ctx: _Context) -> None:
    """Known tables, arrays of tables where allowed, known keys in the top-level tables."""
    loc, data = ctx.loc, ctx.data
    for s, body in data.items():
        if s in _ARRAYS and isinstance(body, list):
            if not all(isinstance(e, dict) for e in body):
                raise ConfigError(f"{loc.where(s)}: {s} must be [[{s}]] entries (tables), got "
                                  f"{body!r}")
            continue
        if s == "body":
            raise ConfigError(f"{loc.where(s)}: [body] must be [[body]] entries (an array of "
                              "tables, one per body)")
        if s not in SECTIONS:
            raise ConfigError(f"{loc.where(s)}: unknown section [{s}]: expected one of "
                              + ", ".join(f"[{x}]" for x in SECTIONS)
                              + ", [[body]], [[thruster]]")
        if not isinstance(body, dict):
            raise ConfigError(f"{loc.where(s)}: [{s}] must be a table, got {body!r}")
        if s == "thruster" and "body" in body:
            raise ctx.error(s, "body", "body: the [thruster] table is the thruster of the "
                            'shorthand\'s "platform": expected no body key here, or [[thruster]] '
                            "entries (each with body = ...) for thrusters on other bodies")
        _check_keys(ctx, s, keys_of(SECTIONS[s]))


def _parse(data: dict[str, Any], *, source: str, text: str, base_dir: Path | None,
           dispersed: set[tuple[str, str]]) -> ScenarioConfig:
    loc = _Locator(source, text)
    ctx = _Context(loc, data, dispersed, base_dir)
    _check_tables(ctx)
    entries = data.get("body", [])
    # The shorthand: the paper's config (no [[body]]) or any of its tables beside [[body]].
    shorthand = not entries or any(s in data for s in SHORTHAND_SECTIONS)
    sec: dict[str, Any] = {s: None for s in SECTIONS}
    for s in ("simulation", "hub", "gravity", "margins"):
        sec[s] = _section(ctx, s, SECTIONS[s])
    bodies: list[BodyConfig] = []
    if shorthand:
        sec["motors"], sec["command"], sec["gimbal"] = _gimbal_chain(ctx)
        sec["platform"] = _check_body(ctx, "platform", _section(ctx, "platform", PlatformConfig))
        bodies.append(shorthand_body(sec["platform"], sec["motors"], sec["command"],
                                     sec["gimbal"]))
    sec["hub"] = _check_body(ctx, "hub", sec["hub"])
    bodies += [_parse_body(ctx, k) for k in range(len(entries))]
    tree = _resolve_tree(ctx, bodies, shorthand)
    if isinstance(data.get("thruster"), list):
        thrusters = _parse_thrusters(ctx, tree)
    elif "thruster" in data or shorthand:
        sec["thruster"] = _check_thruster(ctx, _section(ctx, "thruster", ThrusterConfig))
        if not any(b.name == PLATFORM for b in tree):
            raise ctx.error("thruster", None, 'is the thruster of the body "platform", and '
                            "this config has none: expected [[thruster]] entries, each with "
                            "body = \"hub\" or one of "
                            + ", ".join(_toml_value(b.name) for b in tree))
        thrusters = (sec["thruster"],)
    else:
        thrusters = ()
    if sec["gravity"].mu_m3_s2 > 0.0 and not any(sec["hub"].r_BN_N_m):
        raise ctx.fail("hub", "r_BN_N_m", sec["hub"].r_BN_N_m,
                       "a position away from the central body when [gravity] mu_m3_s2 > 0")
    sec["simulation"] = _check_simulation(ctx, sec["simulation"])
    return ScenarioConfig(**sec, bodies=tree, thrusters=thrusters,
                          base_dir=base_dir or Path.cwd(), source=source, text=text, data=data)


# The profiler's rejection ends with its limitAction; the step controller's plan check has none.
_LIMITS_RE = re.compile(r"leaves the limits tip \[[^\]]*\] deg, tilt \[[^\]]*\] deg"
                        r"(?: \(config\.limitAction = kReject\))?")
_DIVERGED_RE = re.compile(r"hub dynamics(?: output)?:? (?:non-finite \S+|\S+ is not finite)"
                          r"(?: at t = (\S+) s)?")


def explain_run_error(cfg: ScenarioConfig, exc: Exception, cause: str | None = None) -> Exception:
    """A simulation error in the config's terms: limits as the user wrote them and config keys
    in place of the C++ fields; other errors unchanged. ``cause``: a rotation per RK4 step above
    the accuracy bound (checks.rotations_per_step), named as the likely cause of a divergence."""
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
        head = f"{cfg.source}: the hub dynamics diverged{at} (a state or acceleration overflowed): "
        if cause is not None:
            return ConfigError(f"{head}the likely cause: {cause}")
        return ConfigError(
            f"{head}the [hub], [platform] and [thruster] values give accelerations too large for "
            f"[simulation] dynamics_step_s = {dyn}; expected physically consistent masses, "
            "inertias and thrust, or a shorter dynamics step")
    return exc


def load_config(path: str | Path | None) -> ScenarioConfig:
    """Read and validate a TOML file (None: all defaults)."""
    if path is None:
        return parse_config({})
    p = Path(path)
    text, data = read_toml(p, "config", ConfigError)
    return parse_config(data, source=str(p), text=text, base_dir=p.resolve().parent)


# ---- writing ---------------------------------------------------------------------------------

def _table_values(cls: type, obj: Any, path: str, notes: dict[tuple[str, str], str], *,
                  exact: bool, table_path: str | None = None, entry: bool = False,
                  base_dir: Path | None = None) -> dict[str, Any]:
    """Every key of one section (of a [[section]] entry when ``entry``) with the value a run
    uses; ``exact``: a step time as the exact decimal of its nanoseconds (TOML text).
    ``table_path``: a gimbal's table, absolute."""
    values: dict[str, Any] = {}
    for k, spec in keys_of(cls, entry=entry).items():
        v = getattr(obj, k)
        values[k] = _to_lists(v) if v is not None else ([] if spec.kind == "interval" else None)
    if cls in (MotorsConfig, SingleAxisConfig):
        if obj.pullout_curve is not None and base_dir is not None:  # absolute, as the table
            one = [obj.pullout_curve] if isinstance(obj.pullout_curve, str) else \
                list(obj.pullout_curve)
            full = [str(base_dir / c) if not Path(c).is_absolute() else c for c in one]
            values["pullout_curve"] = full[0] if isinstance(obj.pullout_curve, str) else full
        if obj.step_time_s is not None:
            values["step_time_s"] = (_Verbatim(_ns_text(obj.step_nanos)) if exact
                                     else gk.nano2sec(obj.step_nanos))
            values.pop("max_accel_deg_s2")
            notes[(path, "step_time_s")] = f"exactly {obj.step_nanos} ns"
        else:
            values.pop("step_time_s")
            notes[(path, "max_accel_deg_s2")] = f"step time {_ns_text(obj.step_nanos)} s"
    if cls is SingleAxisConfig:
        values["start_time_s"] = (_Verbatim(_ns_text(obj.start_time_ns)) if exact
                                  else gk.nano2sec(obj.start_time_ns))
        notes[(path, "start_time_s")] = f"exactly {obj.start_time_ns} ns"
    elif cls is CommandConfig:
        values.pop("steps" if obj.tip_tilt_deg is not None else "tip_tilt_deg")
    elif cls is GimbalConfig:
        if obj.table != "default" and table_path is not None:
            values["table"] = table_path  # absolute, so the file runs from any directory
        if obj.columns is not None:  # an inline table (a dict would be a [sub-table])
            values["columns"] = _Verbatim(_toml_value(dict(obj.columns)))
        for k in ("tip_limits_deg", "tilt_limits_deg"):
            if getattr(obj, k) is None:
                notes[(path, k)] = "no limit"
    return values


def _body_values(cfg: ScenarioConfig, b: BodyConfig, path: str,
                 notes: dict[tuple[str, str], str], exact: bool) -> dict[str, Any]:
    values = _table_values(BodyConfig, b, path, notes, exact=exact)
    if b.single_axis is not None:
        values.update(_table_values(SingleAxisConfig, b.single_axis, path, notes, exact=exact,
                                    base_dir=cfg.base_dir))
    if b.drive == "gimbal":
        for t, cls in GIMBAL_TABLES.items():
            sub = getattr(b, t)
            table = None
            if cls is GimbalConfig and sub.table != "default":
                table = str(Path(sub.table) if Path(sub.table).is_absolute()
                            else cfg.base_dir / sub.table)
            values[t] = _table_values(cls, sub, f"{path}.{t}", notes, exact=exact,
                                      table_path=table, base_dir=cfg.base_dir)
    return values


def _resolved(cfg: ScenarioConfig, stop_s: float, table_path: str, exact: bool
              ) -> tuple[dict[str, Any], dict[tuple[str, str], str]]:
    values: dict[str, Any] = {}
    notes: dict[tuple[str, str], str] = {}
    for s, cls in SECTIONS.items():
        body = getattr(cfg, s)
        if body is not None:
            values[s] = _table_values(cls, body, s, notes, exact=exact,
                                      table_path=table_path, base_dir=cfg.base_dir)
    sim = cfg.simulation
    values["simulation"]["stop_time_s"] = stop_s
    for k in ("dynamics_step", "profiler_step", "output_step"):
        ns = getattr(sim, f"{k}_ns")
        values["simulation"][f"{k}_s"] = _Verbatim(_ns_text(ns)) if exact else gk.nano2sec(ns)
        notes[("simulation", f"{k}_s")] = f"exactly {ns} ns"
    entries = cfg.bodies[1:] if cfg.shorthand else cfg.bodies
    if entries:
        values["body"] = [_body_values(cfg, b, f"body[{i}]", notes, exact)
                          for i, b in enumerate(entries)]
    if cfg.thruster is None and cfg.thrusters:
        values["thruster"] = [_table_values(ThrusterConfig, t, f"thruster[{i}]", notes,
                                            exact=exact, entry=True)
                              for i, t in enumerate(cfg.thrusters)]
    return values, notes


def resolved_values(cfg: ScenarioConfig, stop_s: float, table_path: str
                    ) -> tuple[dict[str, Any], dict[tuple[str, str], str]]:
    """Every key with the value a run used (the defaults filled in), and comments: a dict per
    table, and under "body" (and "thruster", for [[thruster]] entries) a list of dicts per
    entry, a gimbal body's sub-tables as dicts inside its entry. ``table_path``: the
    shorthand's gimbal table, absolute."""
    return _resolved(cfg, stop_s, table_path, exact=False)


def resolved_toml(cfg: ScenarioConfig, stop_s: float, table_path: str, header: str = "") -> str:
    """The resolved config as TOML text; it runs again as a config and gives the same run.
    The rates and step times are the exact decimals of their nanoseconds; the shorthand stays
    the shorthand, [[body]] and [[thruster]] entries stay entries."""
    values, notes = _resolved(cfg, stop_s, table_path, exact=True)
    return dump_toml(values, header=header, comments=notes)
