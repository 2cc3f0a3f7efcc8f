"""Motor models and torque margins (docs/motors.md): whether each stepper can supply the torque
its prescribed motion needs.

A motor turns a coordinate q (a gimbal motor: the table's motor angle; a single-axis drive: the
hinge angle) through a gear of ratio N (shaft angle = N q) and efficiency eta. Its required
torque at the shaft, with the [margins] factors f,

    required = f_load |tau_q| / (N eta) + f_inertial J N |q''| + f_friction (T_c + c N |q'|
               + T_detent while stepping),

tau_q the joint torque the hub dynamics reports for q; available = the pull-out torque at the
shaft speed N |q'| while stepping, the holding torque at rest; margin = available / required
(inf where nothing is required). Pull-out curves are read here: two columns, speed (rad/s or
steps/s, said by the header) and torque [N m], with file:line errors.
"""
from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .config_schema import ConfigError, kMaxMotorSpeed_rad_s, kMaxTorque_Nm

__all__ = ["PulloutCurve", "MotorModel", "read_pullout_curve", "motor_models",
           "motor_kinematics", "margin_columns", "MARGIN_STEMS", "kMaxCurveBytes", "MarginError",
           "MarginLow", "MarginTracker", "Seen", "curve_files"]

kMaxCurveBytes = 16 << 20  #: a pull-out curve file larger than this is refused
kMaxCurvePoints = 100_000
#: The columns of a motor with a model, after its prefix ("motor1_", "arm_motor_", ...).
MARGIN_STEMS = ("required_torque_Nm", "available_torque_Nm", "torque_margin")



@dataclass(frozen=True)
class PulloutCurve:
    """Pull-out torque [N m] against shaft speed [rad/s], linear between the points, the
    first torque below the first speed, nothing beyond the last."""

    speeds_rad_s: tuple[float, ...]
    torques_Nm: tuple[float, ...]
    #: (path, sha256) of the file it was read from (a campaign's input), None for a constant
    file: tuple[str, str] | None = field(default=None, compare=False)

    @staticmethod
    def constant(torque_Nm: float) -> PulloutCurve:
        return PulloutCurve((0.0, math.inf), (torque_Nm, torque_Nm))

    @property
    def max_speed_rad_s(self) -> float:
        return self.speeds_rad_s[-1]

    def at(self, speed_rad_s: np.ndarray) -> np.ndarray:
        s = np.asarray(speed_rad_s, dtype=float)
        if math.isinf(self.speeds_rad_s[-1]):
            return np.full_like(s, self.torques_Nm[0])
        out = np.interp(s, self.speeds_rad_s, self.torques_Nm)
        return np.where(s > self.speeds_rad_s[-1], 0.0, out)


def _speed_unit(header: str, where: str) -> str:
    h = header.strip().strip("\"'").lower().replace(" ", "").rstrip("])")
    h = h.replace("[", "_").replace("(", "_")
    if h.endswith(("rad/s", "rad_s")):
        return "rad_s"
    if h.endswith(("steps/s", "steps_s", "step/s", "step_s", "pps")):
        return "steps_s"
    raise ConfigError(f"{where}: the speed column's header {header!r} names no unit: expected "
                      "one ending in rad/s (rad_s) or steps/s (steps_s), e.g. "
                      "speed_rad_s,torque_Nm")


def _check_torque_unit(header: str, where: str) -> None:
    words = [w for w in re.split(r"[_\s\[\]()]+", header.strip().strip("\"'").lower()) if w]
    if not (words[-1:] in (["nm"], ["n*m"], ["n.m"], ["n·m"]) or words[-2:] == ["n", "m"]):
        raise ConfigError(f"{where}: the torque column's header {header!r} names no unit: "
                          "expected one ending in N m (Nm, N_m), e.g. speed_rad_s,torque_Nm")


def _split(line: str) -> list[str]:
    if "," in line:
        return [c.strip() for c in line.split(",")]
    if ";" in line:
        return [c.strip() for c in line.split(";")]
    return line.split()


def _number(text: str, where: str, what: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise ConfigError(f"{where}: {what} {text!r} is not a number") from None
    if not math.isfinite(x):
        raise ConfigError(f"{where}: {what} {text!r} is not finite")
    return x


def _lines(path: Path, source: str) -> tuple[list[tuple[int, str]], str]:
    """(line number, text) of the data and header lines (comments and blank lines dropped)
    and the file's sha256."""
    try:
        if not path.is_file():
            raise ConfigError(f"{source}: {str(path)!r} is not a file: expected a CSV of "
                              "pull-out torque against speed")
        size = path.stat().st_size
        if size > kMaxCurveBytes:
            raise ConfigError(f"{source}: {str(path)!r} has {size} bytes: expected a "
                              f"pull-out curve of at most {kMaxCurveBytes}")
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"{source}: {str(path)!r} cannot be read: "
                          f"{exc.strerror}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise ConfigError(f"{path}:{line}: a byte that is not UTF-8: expected a UTF-8 "
                          "CSV text") from None
    out = []
    for i, line in enumerate(text.replace("\r\n", "\n").replace("\r", "\n").split("\n"), 1):
        line = line.split("#", 1)[0].strip()
        if line:
            out.append((i, line))
    return out, hashlib.sha256(raw).hexdigest()


def read_pullout_curve(path: Path, step_angle_rad: float, source: str) -> PulloutCurve:
    """A pull-out curve file: a header naming the units, then rows speed, torque.
    ``step_angle_rad``: the shaft's step, converting steps/s; ``source``: the config key
    ('file:line: [motors] pullout_curve') for errors about the file as a whole."""
    lines, digest = _lines(path, source)
    if not lines:
        raise ConfigError(f"{source}: {str(path)!r} has no header and no rows: expected a "
                          "header (e.g. speed_rad_s,torque_Nm) and at least two rows")
    n0, head = lines[0]
    cols = _split(head)
    if len(cols) != 2:
        raise ConfigError(f"{path}:{n0}: expected a header of two columns (speed, torque), "
                          f"got {len(cols)}: {head!r}")
    unit = _speed_unit(cols[0], f"{path}:{n0}")
    _check_torque_unit(cols[1], f"{path}:{n0}")
    scale, label = (step_angle_rad, "steps/s") if unit == "steps_s" else (1.0, "rad/s")
    raw: list[float] = []
    torques: list[float] = []
    for n, line in lines[1:]:
        cells = _split(line)
        where = f"{path}:{n}"
        if len(cells) != 2:
            raise ConfigError(f"{where}: expected two values (speed, torque), got "
                              f"{len(cells)}: {line!r}")
        x, t = _number(cells[0], where, "speed"), _number(cells[1], where, "torque")
        _check_point(where, (x, label, scale), t, raw)
        raw.append(x)
        torques.append(t)
        if len(raw) > kMaxCurvePoints:
            raise ConfigError(f"{where}: more than {kMaxCurvePoints} points: expected fewer")
    if len(raw) < 2:
        raise ConfigError(f"{source}: {str(path)!r} has {len(raw)} point(s): expected at "
                          "least 2 (a constant torque is pullout_torque_Nm)")
    return PulloutCurve(tuple(x * scale for x in raw), tuple(torques), (str(path), digest))


def _check_point(where: str, speed: tuple[float, str, float], t: float,
                 earlier: list[float]) -> None:
    """One row: speed (as written, its unit, the factor to rad/s at the shaft), torque."""
    x, label, scale = speed
    if not 0.0 <= x * scale <= kMaxMotorSpeed_rad_s:
        shaft = f" ({x * scale:g} rad/s at the shaft)" if scale != 1.0 else ""
        raise ConfigError(f"{where}: speed {x:g} {label}{shaft}: expected a speed in [0, "
                          f"{kMaxMotorSpeed_rad_s:g}] rad/s")
    if not 0.0 <= t <= kMaxTorque_Nm:
        raise ConfigError(f"{where}: torque {t:g} N m: expected a torque in [0, "
                          f"{kMaxTorque_Nm:g}] N m")
    if earlier and x <= earlier[-1]:
        raise ConfigError(f"{where}: speed {x:g} {label} after {earlier[-1]:g} {label}: "
                          "expected speeds strictly increasing")


def curve_files(cfg: Any) -> list[tuple[str, str]]:
    """(path, sha256) of every pull-out curve file a config read."""
    out = []
    for b in cfg.bodies:
        c = b.motors if b.drive == "gimbal" else b.single_axis
        out += [k.file for k in (c.pullout_curves if c is not None else ()) if k.file]
    return list(dict.fromkeys(out))


@dataclass(frozen=True)
class MotorModel:
    """One motor with a model: its column prefix, where its config is, and its parameters."""

    prefix: str  #: of its states.csv columns, e.g. "motor1_", "arm_motor_"
    label: str  #: in messages, e.g. 'motor 1 of "platform"'
    address: str  #: its config table ("motors", "body[2].motors", "body[3]"), for messages
    body: int  #: index of its body
    rec: str  #: the chain's recorder of its StepperMotorMsg
    torque: str  #: the body record's field of tau_q
    shaft_record: bool  #: the recorder's angle is the shaft's (q = angle / N), else q's
    gear_ratio: float
    efficiency: float
    rotor_inertia: float
    coulomb: float
    viscous: float
    detent: float
    holding: float
    curve: PulloutCurve

    def required(self, tau: np.ndarray, rate: np.ndarray, accel: np.ndarray,
                 stepping: np.ndarray, f: Any) -> np.ndarray:
        """[N m] at the shaft, from the joint torque tau_q, q' and q'' (rad/s, rad/s^2)."""
        n = self.gear_ratio
        friction = self.coulomb + self.viscous * n * np.abs(rate) + self.detent * stepping
        return (f.load_factor * np.abs(tau) / (n * self.efficiency)
                + f.inertial_factor * self.rotor_inertia * n * np.abs(accel)
                + f.friction_factor * friction)

    def available(self, rate: np.ndarray, stepping: np.ndarray) -> np.ndarray:
        return np.where(stepping, self.curve.at(self.gear_ratio * np.abs(rate)), self.holding)


def _model_of(c: Any, k: int | None, ident: tuple) -> MotorModel | None:
    """The model of motor k of a MotorsConfig (k None: a SingleAxisConfig), None without one;
    ident: the MotorModel's first seven fields."""
    def get(name: str) -> Any:
        v = getattr(c, name)
        return v if k is None or v is None else v[k]

    curve = c.pullout_curves[0 if k is None else k] if c.pullout_curves else None
    if curve is None:
        return None
    holding = get("holding_torque_Nm")
    return MotorModel(*ident, get("gear_ratio"), get("gear_efficiency"),
                      get("rotor_inertia_kg_m2"), get("coulomb_friction_Nm"),
                      get("viscous_friction_Nm_s_rad"), get("detent_torque_Nm"),
                      float(curve.at(np.array(0.0))) if holding is None else holding, curve)


def motor_models(cfg: Any, prefixes: list[str]) -> list[MotorModel]:
    """Every motor with a model, in body order (a gimbal's motor 1 before motor 2);
    ``prefixes``: each body's column prefix."""
    out = []
    for i, b in enumerate(cfg.bodies):
        address = cfg.body_address(i)
        if b.drive == "gimbal":
            address = "motors" if address == "platform" else address + ".motors"
            for k, field_name in ((0, "actuatorTorque"), (1, "actuatorTorque2")):
                ident = (f"{prefixes[i]}motor{k + 1}_", f"motor {k + 1} of {b.name!r}", address,
                         i, f"m{k + 1}_{i}", field_name, False)
                out.append(_model_of(b.motors, k, ident))
        elif b.drive == "single_axis":
            ident = (f"{prefixes[i]}motor_", f"the motor of {b.name!r}", address, i,
                     f"motor{i}", "actuatorTorque", True)
            out.append(_model_of(b.single_axis, None, ident))
    return [m for m in out if m is not None]


def motor_kinematics(model: MotorModel, rec: Any) -> tuple[np.ndarray, np.ndarray]:
    """q' and q'' [rad/s, rad/s^2] of a motor's recorder."""
    scale = 1.0 / model.gear_ratio if model.shaft_record else 1.0
    return np.asarray(rec.thetaDot) * scale, np.asarray(rec.thetaDDot) * scale


def margin_columns(model: MotorModel, tau: np.ndarray, rate: np.ndarray, accel: np.ndarray,
                   f: Any) -> dict[str, np.ndarray]:
    """The three columns of a motor (its prefix + MARGIN_STEMS) from q's joint torque, rate and
    acceleration (rad/s, rad/s^2). Stepping: the rate or the acceleration nonzero."""
    stepping = (rate != 0.0) | (accel != 0.0)
    req = model.required(tau, rate, accel, stepping, f)
    avail = model.available(rate, stepping)
    with np.errstate(divide="ignore", invalid="ignore"):
        margin = np.where(req > 0.0, avail / np.where(req > 0.0, req, 1.0), np.inf)
    p = model.prefix
    return {p + "required_torque_Nm": req, p + "available_torque_Nm": avail,
            p + "torque_margin": margin}


class MarginError(RuntimeError):
    """A motor fell below [margins] min_margin with margin_action = "reject"."""


@dataclass(frozen=True)
class Seen:
    """One margin: a sample's (step: of its command, 0 at rest before the first) or a velocity
    jump's impulse (step None)."""

    margin: float
    t_s: float
    step: int | None
    required_Nm: float
    available_Nm: float

    def what(self) -> str:
        if self.step is None:
            return "a velocity jump's impulse"
        return f"step {self.step}" if self.step else "at rest before its first step"


@dataclass
class MarginLow:
    """A motor's lowest margin so far and how many samples and jumps fell below min_margin."""

    model: MotorModel
    low: Seen | None = None
    below: int = 0

    @property
    def margin(self) -> float:
        return self.low.margin if self.low is not None else math.inf

    @property
    def impulse(self) -> bool:
        return self.low is not None and self.low.step is None

    def text(self) -> str:
        s = self.low
        if s is None or math.isinf(s.margin):
            return f"{self.model.label}: nothing required"
        return (f"{self.model.label}: minimum torque margin {s.margin:.4g} at t = {s.t_s:.15g} s "
                f"({s.what()}: required {s.required_Nm:.4g} N m, available "
                f"{s.available_Nm:.4g} N m)")


class MarginTracker:
    """The minimum margin of every motor with a model over a run, fed chunk by chunk (states
    columns, the motors' recorders, the jumps' events rows), and [margins] margin_action:
    "warn" warns once per motor, "reject" raises MarginError at the earliest sample or jump
    below min_margin (samples and jumps in time order). ``where(address)``: a config table's
    'file:line', looked up only for a message."""

    def __init__(self, models: list[MotorModel], margins: Any, warn: Any,
                 where: Any = str) -> None:
        self.lows = [MarginLow(m) for m in models]
        self.f, self.warn, self.where = margins, warn, where
        self._warned: set[str] = set()
        self._by_joint = {(m.body, 2 if m.torque == "actuatorTorque2" else 1): (i, low)
                          for i, (m, low) in enumerate(zip(models, self.lows))}

    def add(self, cols: dict[str, np.ndarray], recs: dict, rows: list,
            names: dict[str, int]) -> None:
        """A chunk: its states columns, the motors' recorders, its events rows and the body
        index of each body name."""
        failing: list[tuple[float, int, MarginLow, Seen]] = []
        for i, low in enumerate(self.lows):
            first = self._samples(low, cols, recs)
            if first is not None:
                failing.append((first.t_s, i, low, first))
        for r in rows:
            for joint in (1, 2):
                hit = self._by_joint.get((names[r[1]], joint))
                if hit is not None and r[1 + joint] != 0.0:
                    seen = self._impulse(hit[1], r[0], r[1 + joint])
                    if seen.margin < self.f.min_margin:
                        failing.append((seen.t_s, hit[0], hit[1], seen))
        if self.f.margin_action != "report":
            for _, _, low, seen in sorted(failing, key=lambda e: (e[0], e[1])):
                self._act(low, seen)

    def _samples(self, low: MarginLow, cols: dict, recs: dict) -> Seen | None:
        """The chunk's samples: the minimum kept, the first below min_margin returned."""
        p = low.model.prefix
        if p + "torque_margin" not in cols:
            return None
        m = cols[p + "torque_margin"]
        steps = _steps(recs[low.model.rec])

        def seen(k: int) -> Seen:
            return Seen(float(m[k]), float(cols["time_s"][k]), int(steps[k]),
                        float(cols[p + "required_torque_Nm"][k]),
                        float(cols[p + "available_torque_Nm"][k]))

        self._keep(low, seen(int(np.argmin(m))))
        below = np.flatnonzero(m < self.f.min_margin)
        low.below += below.size
        return seen(int(below[0])) if below.size else None

    def _impulse(self, low: MarginLow, t_s: float, impulse_Nms: float) -> Seen:
        """A jump's impulse on q delivered over impulse_window_s, against the most the motor
        has."""
        m = low.model
        req = self.f.load_factor * abs(impulse_Nms) / (
            m.gear_ratio * m.efficiency * self.f.impulse_window_s)
        most = max(m.holding, max(m.curve.torques_Nm))
        seen = Seen(most / req if req > 0.0 else math.inf, t_s, None, req, most)
        self._keep(low, seen)
        low.below += seen.margin < self.f.min_margin
        return seen

    @staticmethod
    def _keep(low: MarginLow, seen: Seen) -> None:
        if seen.margin < low.margin:
            low.low = seen

    def _act(self, low: MarginLow, s: Seen) -> None:
        m = low.model
        text = (f"{self.where(m.address)}: {m.label} falls below [margins] min_margin = "
                f"{self.f.min_margin:g}: margin {s.margin:.4g} at t = {s.t_s:.15g} s "
                f"({s.what()}: required {s.required_Nm:.4g} N m, available "
                f"{s.available_Nm:.4g} N m)")
        if self.f.margin_action == "reject":
            raise MarginError(text + '; [margins] margin_action = "reject" stops the run')
        if m.prefix not in self._warned:
            self._warned.add(m.prefix)
            self.warn(text + ' ([margins] margin_action = "warn": the run goes on)')


def _steps(rec: Any) -> np.ndarray:
    """At each sample, the step of its command a motor is in (1-based; at rest: its count)."""
    moving = (np.asarray(rec.thetaDot) != 0.0) | (np.asarray(rec.thetaDDot) != 0.0)
    return np.abs(np.asarray(rec.stepCount, dtype=np.int64)) + moving
