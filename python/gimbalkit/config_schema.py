"""The scenario schema: one frozen dataclass per ``[section]`` of a scenario TOML, each key a
field whose metadata (a :class:`Spec`) says what it accepts, and the bounds that keep every
value, and every product the simulation forms from them, finite. gimbalkit.config parses and
writes files against it."""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from . import _core as gk

__all__ = ["ConfigError", "Spec", "key", "derived", "SimulationConfig", "MotorsConfig",
           "CommandConfig", "GimbalConfig", "HubConfig", "PlatformConfig", "ThrusterConfig",
           "GravityConfig", "SingleAxisConfig", "BodyConfig", "SECTIONS", "DRIVE_KEYS",
           "GIMBAL_TABLES", "HUB", "PLATFORM", "keys_of", "STOP_MARGIN_S", "DEFAULT_STEPS",
           "kMaxSteps", "kMaxStopTime_s", "kMaxOutputRows", "kMinInertia_kg_m2", "kMaxGearRatio",
           "TABLE_ROLES", "kMaxTableColumn", "MarginsConfig", "MOTOR_MODEL_KEYS",
           "kMaxTorque_Nm", "kMaxMotorSpeed_rad_s"]


class ConfigError(ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


STOP_MARGIN_S = 8.0  # default stop time: end of the commanded motion + this
DEFAULT_STEPS = (256, 256)  # the command when neither steps nor tip_tilt_deg is given
kMaxSteps = 10_000_000  # [steps] per motor and command
kMaxStopTime_s = 1.0e9  # [s] about 31.7 years; 1e18 ns, well inside uint64
kMaxOutputRows = 10_000_000  # rows of states.csv (held in memory while the run lasts)
# Magnitude bounds keep every product the dynamics forms (m r v, I omega^2, ...) finite.
kMinMass_kg = 1.0e-6  # below this, thrust / mass and the mount force overflow
kMaxMass_kg = 1.0e12
kMinInertia_kg_m2 = 1.0e-9  # smallest diagonal entry (moment about a body axis)
kMaxInertia_kg_m2 = 1.0e15
kMaxLength_m = 1.0e12
kMaxOffset_m = 1.0e6
kMaxSpeed_m_s = 1.0e9
kMaxRate_rad_s = 1.0e3
kMaxMrp = 1.0e6
kMaxAngle_deg = 1.0e6
kMaxThrust_N = 1.0e9
kMaxMu_m3_s2 = 1.0e22  # the Sun is 1.3e20
kMinStep_s = 1.0e-9
kMaxStep_s = 1.0e6
kMaxAccel_deg_s2 = 1.0e12
kMaxGearRatio = 1.0e6  # motor angle / joint angle
kMaxTorque_Nm = 1.0e9  # [N m] a motor's torques and friction
kMaxMotorSpeed_rad_s = 1.0e9  # [rad/s] a pull-out curve's speeds
kMaxFactor = 1.0e6  # a margin factor
kMaxTableSigma_deg = 180.0  # [deg] a table's tip/tilt noise (the C++ check bounds it by the table)


@dataclass(frozen=True)
class Spec:
    """What one key accepts.

    kind: "float" (a number), "vector" (n numbers), "matrix" (3x3 numbers), "int" (a whole
    number within +-hi), "int_pair", "str", "name" (letters, digits and _, not starting with a
    digit: a body name, also a states.csv column prefix), "choice" (one of options), "interval"
    ([lower, upper] or [] for none), "order" (an int_pair from options or the string
    "simultaneous").
    Numbers must be finite and within [lo, hi] (lo excluded when lo_open); ints within options or
    [lo, hi]. A key whose type admits None may be left unset; a required key may not.
    """

    kind: str
    n: int = 0
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    options: tuple = ()
    doc: str = ""
    expect: str = ""  # what the key accepts in words, when the kind's wording does not fit
    required: bool = False  # no default: the key must be given
    entry_only: bool = False  # a key of the [[section]] entries only, not of the [section] table

    @property
    def numeric(self) -> bool:
        """Whether the key holds real numbers (the keys a Monte Carlo campaign may disperse)."""
        return self.kind in ("float", "vector", "matrix", "interval")

    def allowed(self) -> str:
        """What the key accepts, in words."""
        if self.expect:
            return self.expect
        rng = self._range()
        if self.kind == "float":
            if self.lo == 0.0:
                return ("a number > 0" if self.lo_open else "a number >= 0") + \
                    f" and <= {_num(self.hi)}"
            return "a number" + rng
        if self.kind == "vector":
            return f"a list of {self.n} numbers" + (", each" + rng if rng else "")
        if self.kind == "matrix":
            return "a 3x3 list of lists of numbers" + (", each" + rng if rng else "")
        if self.kind == "interval":
            return "[lower, upper] in degrees" + (", each" + rng if rng else "") + \
                ", or [] for no limit"
        if self.kind == "int_pair":
            if self.options:
                return "two whole numbers from {" + ", ".join(map(str, self.options)) + "}"
            return f"two whole numbers within +-{_num(self.hi)}"
        if self.kind == "int":
            return f"a whole number within +-{int(self.hi)}"
        if self.kind == "choice":
            return " or ".join(repr(o) for o in self.options)
        if self.kind == "name":
            return "a name of letters, digits and _ (not starting with a digit)"
        return "a non-empty string"

    def _range(self) -> str:
        if self.lo is None and self.hi is None:
            return ""
        if self.lo is not None and self.hi is not None and self.lo == -self.hi:
            return f" within +-{_num(self.hi)}"
        left = "(" if self.lo_open else "["
        return f" in {left}{_num(self.lo)}, {_num(self.hi)}]"


def _num(x: float | None) -> str:
    return "inf" if x is None else (str(int(x)) if float(x).is_integer() and abs(x) < 1e6
                                    else f"{x:g}")


def key(default: Any, kind: str, *, doc: str, **kw: Any) -> Any:
    """A schema field: a TOML key with its default and what it accepts."""
    return field(default=default, metadata={"spec": Spec(kind, doc=doc, **kw)})


def derived(default: Any, doc: str) -> Any:
    """A field computed from the keys (not a key; never read from or written to a file)."""
    return field(default=default, metadata={"derived": doc})


@dataclass(frozen=True)
class SimulationConfig:
    stop_time_s: float | None = key(None, "float", lo=0.0, lo_open=True, hi=kMaxStopTime_s,
                                    doc="[s] default: end of the commanded motion + 8 s")
    dynamics_step_s: float = key(0.01, "float", lo=kMinStep_s, hi=kMaxStep_s,
                                 doc="[s] RK4 step, whole nanoseconds")
    profiler_step_s: float = key(0.1, "float", lo=kMinStep_s, hi=kMaxStep_s,
                                 doc="[s] controller, motors and profiler period, a multiple "
                                     "of dynamics_step_s")
    output_step_s: float = key(0.1, "float", lo=kMinStep_s, hi=kMaxStep_s,
                               doc="[s] spacing of the rows of states.csv, a multiple of both "
                                   "steps")
    coupling: str = key("exact", "choice", options=("exact", "sampled"),
                        doc="exact (analytic prescribed motion at every RK4 stage) or sampled")
    dynamics_step_ns: int = derived(10_000_000, "[ns] dynamics_step_s rounded")
    profiler_step_ns: int = derived(100_000_000, "[ns] profiler_step_s rounded")
    output_step_ns: int = derived(100_000_000, "[ns] output_step_s rounded")


# The keys of one stepper motor's steps, shared by [motors] and a single-axis drive.
def _step_angle() -> Any:
    return key(0.5, "float", lo=0.0, lo_open=True, hi=360.0, doc="[deg]")


def _max_accel() -> Any:
    return key(2.0, "float", lo=0.0, lo_open=True, hi=kMaxAccel_deg_s2,
               doc="[deg/s^2] or step_time_s (not both)")


def _step_time() -> Any:
    return key(None, "float", lo=kMinStep_s, hi=kMaxStep_s,
               doc="[s] alternative to max_accel_deg_s2")


def _step_nanos() -> Any:
    return derived(1_000_000_000, "[ns] the step time, rounded by the C++ core")


# The keys of one stepper's motor model (docs/motors.md), shared by [motors] (n = 2: one value
# per motor, [motor 1, motor 2]) and a single-axis drive (n = 1: a number).
def _motor_key(n: int, default: float | None, hi: float, doc: str, *, lo_open: bool = False
               ) -> Any:
    if n == 1:
        return key(default, "float", lo=0.0, lo_open=lo_open, hi=hi, doc=doc)
    return key(None if default is None else (default,) * n, "vector", n=n, lo=0.0,
               lo_open=lo_open, hi=hi, doc=doc + ", [motor 1, motor 2]")


def _efficiency(n: int) -> Any:
    return _motor_key(n, 1.0, 1.0, "[-] the gear's efficiency, in (0, 1]", lo_open=True)


def _rotor_inertia(n: int) -> Any:
    return _motor_key(n, 0.0, kMaxInertia_kg_m2, "[kg m^2] rotor inertia about the shaft")


def _coulomb(n: int) -> Any:
    return _motor_key(n, 0.0, kMaxTorque_Nm, "[N m] Coulomb friction at the shaft")


def _viscous(n: int) -> Any:
    return _motor_key(n, 0.0, kMaxTorque_Nm, "[N m s/rad] viscous friction at the shaft")


def _holding(n: int) -> Any:
    return _motor_key(n, None, kMaxTorque_Nm, "[N m] powered holding torque at rest; unset: "
                                              "the pull-out torque at zero speed")


def _detent(n: int) -> Any:
    return _motor_key(n, 0.0, kMaxTorque_Nm, "[N m] detent torque, overcome while stepping")


def _pullout_torque(n: int) -> Any:
    return _motor_key(n, None, kMaxTorque_Nm, "[N m] constant pull-out torque (or "
                                              "pullout_curve)", lo_open=True)


def _pullout_curve(n: int) -> Any:
    if n == 1:
        return key(None, "str", expect="a CSV path", doc="a CSV of pull-out torque against "
                                                         "speed, relative to the config")
    return key(None, "paths", n=n, expect="a CSV path, or a list of two (motor 1, motor 2)",
               doc="CSV(s) of pull-out torque against speed, relative to the config")


def _curves() -> Any:
    return derived((), "per motor: (speeds [rad/s], torques [N m]) of the pull-out curve, or "
                       "None")


#: The motor-model keys of a stepper (MotorsConfig, SingleAxisConfig), gear_ratio aside.
MOTOR_MODEL_KEYS = ("gear_efficiency", "rotor_inertia_kg_m2", "coulomb_friction_Nm",
                    "viscous_friction_Nm_s_rad", "holding_torque_Nm", "detent_torque_Nm",
                    "pullout_torque_Nm", "pullout_curve")


@dataclass(frozen=True)
class MotorsConfig:
    step_angle_deg: float = _step_angle()
    max_accel_deg_s2: float | None = _max_accel()
    step_time_s: float | None = _step_time()
    initial_angles_deg: tuple[float, float] = key((0.0, 0.0), "vector", n=2, lo=-kMaxAngle_deg,
                                                  hi=kMaxAngle_deg, doc="[deg]")
    order: tuple[int, int] | str = key((1, 2), "order", options=(1, 2),
                                       expect='[1, 2], [2, 1] or "simultaneous"',
                                       doc='[1, 2]: motor 1 moves first; [2, 1]; or '
                                           '"simultaneous" (both at t = 0; needs [gimbal] '
                                           'kinematics = "table")')
    gear_ratio: tuple[float, float] = key((1.0, 1.0), "vector", n=2, lo=0.0, lo_open=True,
                                          hi=kMaxGearRatio,
                                          doc="[-] motor shaft angle / the table's motor angle "
                                              "(1: the table is in shaft angles), [motor 1, "
                                              "motor 2]")
    gear_efficiency: tuple = _efficiency(2)
    rotor_inertia_kg_m2: tuple = _rotor_inertia(2)
    coulomb_friction_Nm: tuple = _coulomb(2)
    viscous_friction_Nm_s_rad: tuple = _viscous(2)
    holding_torque_Nm: tuple | None = _holding(2)
    detent_torque_Nm: tuple = _detent(2)
    pullout_torque_Nm: tuple | None = _pullout_torque(2)
    pullout_curve: tuple | None = _pullout_curve(2)
    pullout_curves: tuple = _curves()

    @property
    def simultaneous(self) -> bool:
        """Both motors start their commands at once."""
        return self.order == "simultaneous"
    step_nanos: int = _step_nanos()

    @property
    def step_time_used_s(self) -> float:
        """[s] the step time the motors use (step_nanos), whichever key gave it."""
        return gk.nano2sec(self.step_nanos)


@dataclass(frozen=True)
class CommandConfig:
    steps: tuple[int, int] | None = key(None, "int_pair", hi=kMaxSteps,
                                        expect=f"two whole step counts within +-{kMaxSteps}",
                                        doc="[steps] motor 1, motor 2; [256, 256] by default")
    tip_tilt_deg: tuple[float, float] | None = key(None, "vector", n=2, lo=-kMaxAngle_deg,
                                                   hi=kMaxAngle_deg,
                                                   doc="[deg] reference; exactly one of the two")


TABLE_ROLES = ("motor1", "motor2", "tip", "tilt")  # the columns of a lookup table
kMaxTableColumn = 1_000_000  # a column index beyond any table's row


@dataclass(frozen=True)
class GimbalConfig:
    table: str = key("default", "str", expect='"default" or a CSV path',
                     doc='"default" or a CSV path relative to the config')
    euler_sequence: tuple[int, int] = key((1, 2), "int_pair", options=(1, 2, 3),
                                          expect="two different axes from {1, 2, 3}",
                                          doc="(i-j) sequence of tip and tilt")
    tip_limits_deg: tuple[float, float] | None = key(None, "interval", lo=-kMaxAngle_deg,
                                                     hi=kMaxAngle_deg,
                                                     doc="[deg] [] for no limit (the default)")
    tilt_limits_deg: tuple[float, float] | None = key(None, "interval", lo=-kMaxAngle_deg,
                                                      hi=kMaxAngle_deg,
                                                      doc="[deg] [] for no limit (the default)")
    limit_action: str = key("reject", "choice", options=("reject", "flag"), doc="")
    kinematics: str = key("step_geodesic", "choice", options=("step_geodesic", "table"),
                          doc="step_geodesic: the paper's per-step geodesic, one motor at a "
                              "time; table: the table's interpolated attitude at the "
                              "instantaneous motor angles, exact rates, both motors at once")
    interpolation: str = key("slerp", "choice", options=("slerp", "cubic"),
                             doc="slerp: the paper's two-stage slerp of the node attitudes; "
                                 "cubic: a C2 spline of tip and tilt (rates and accelerations "
                                 "continuous across the nodes: no velocity jumps)")
    columns: tuple[tuple[str, str | int], ...] | None = key(
        None, "columns", options=TABLE_ROLES,
        expect="an inline table of some of motor1, motor2, tip, tilt, each a header name "
               "(a string) or a 0-based column index, e.g. {motor1 = \"Alpha\", tip = 2}",
        doc="the table's columns by header name or 0-based index, e.g. {motor1 = \"Alpha\", "
            "tip = 2}; unset: found by their known names (docs/gimbal.md)")
    table_sigma_deg: float | None = key(None, "float", lo=0.0, lo_open=True,
                                        hi=kMaxTableSigma_deg,
                                        doc="[deg] tip/tilt noise of a measured table: the cubic "
                                            "spline smooths it (residual sum of squares N "
                                            "sigma^2 over the N nodes); interpolation = "
                                            "\"cubic\" only; unset: interpolate")


_I_HUB = ((900.0, 0.0, 0.0), (0.0, 800.0, 0.0), (0.0, 0.0, 600.0))
_I_PLATFORM = ((10.0, 0.0, 0.0), (0.0, 10.0, 0.0), (0.0, 0.0, 5.0))
_ZERO3 = (0.0, 0.0, 0.0)


def _mass(default: float) -> Any:
    return key(default, "float", lo=kMinMass_kg, hi=kMaxMass_kg, doc="[kg]")


def _inertia(default: Any, doc: str) -> Any:
    return key(default, "matrix", lo=-kMaxInertia_kg_m2, hi=kMaxInertia_kg_m2, doc=doc)


def _vec3(default: Any, bound: float, doc: str) -> Any:
    return key(default, "vector", n=3, lo=-bound, hi=bound, doc=doc)


@dataclass(frozen=True)
class HubConfig:
    mass_kg: float = _mass(800.0)
    inertia_kg_m2: tuple = _inertia(_I_HUB, "[kg m^2] about the hub CM, B frame")
    r_BcB_B_m: tuple = _vec3(_ZERO3, kMaxOffset_m, "[m]")
    r_BN_N_m: tuple = _vec3(_ZERO3, kMaxLength_m, "[m]")
    v_BN_N_m_s: tuple = _vec3(_ZERO3, kMaxSpeed_m_s, "[m/s]")
    sigma_BN: tuple = _vec3(_ZERO3, kMaxMrp, "[-] MRP")
    omega_BN_B_rad_s: tuple = _vec3(_ZERO3, kMaxRate_rad_s, "[rad/s]")


@dataclass(frozen=True)
class PlatformConfig:
    mass_kg: float = _mass(50.0)
    inertia_kg_m2: tuple = _inertia(_I_PLATFORM, "[kg m^2] about its CM, P frame")
    r_PcP_P_m: tuple = _vec3((0.0, 0.0, 0.3), kMaxOffset_m, "[m]")
    r_MB_B_m: tuple = _vec3((0.0, 0.0, -1.0), kMaxOffset_m, "[m]")
    sigma_MB: tuple = _vec3(_ZERO3, kMaxMrp, "[-] MRP")


@dataclass(frozen=True)
class ThrusterConfig:
    """A thruster fixed in a body. The [thruster] table is the shorthand's one thruster on
    "platform", with the defaults below (thrust_N = 0: none); in a [[thruster]] entry every key
    is required (no default geometry fits an arbitrary body)."""

    thrust_N: float = key(0.0, "float", lo=0.0, hi=kMaxThrust_N, doc="[N] 0: no thruster")
    location_P_m: tuple = _vec3((0.0, 0.0, 0.5), kMaxOffset_m,
                                "[m] in the body's frame P, relative to its origin")
    direction_P: tuple = _vec3((0.0, 0.0, 1.0), kMaxLength_m,
                               "[-] direction of the force on the spacecraft (normalised)")
    body: str = key("platform", "name", expect='"hub" or a body\'s name', entry_only=True,
                    doc='[[thruster]] entries only: "hub" or the name of the body carrying it')


HUB = "hub"  # the root of every tree: a parent and a thruster body, never a body's name
PLATFORM = "platform"  # the shorthand's gimbal body


@dataclass(frozen=True)
class SingleAxisConfig:
    """A single-axis stepper drive (drive = "single_axis"): one stepper motor turning the body
    about the fixed hinge axis axis_M of its mount frame through gear_ratio (joint angle = motor
    angle / gear_ratio). Its keys are written in the [[body]] entry itself."""

    axis_M: tuple = key(None, "vector", n=3, lo=-kMaxLength_m, hi=kMaxLength_m, required=True,
                        doc="[-] hinge axis, mount-frame components (normalised)")
    gear_ratio: float = key(1.0, "float", lo=0.0, lo_open=True, hi=kMaxGearRatio,
                            doc="[-] motor angle / joint angle")
    step_angle_deg: float = _step_angle()
    max_accel_deg_s2: float | None = _max_accel()
    step_time_s: float | None = _step_time()
    steps: int = key(0, "int", hi=kMaxSteps, doc="[steps] of the motor, signed; 0: no motion")
    start_time_s: float = key(0.0, "float", lo=0.0, hi=kMaxStopTime_s,
                              doc="[s] when the motor starts its steps, whole nanoseconds")
    gear_efficiency: float = _efficiency(1)
    rotor_inertia_kg_m2: float = _rotor_inertia(1)
    coulomb_friction_Nm: float = _coulomb(1)
    viscous_friction_Nm_s_rad: float = _viscous(1)
    holding_torque_Nm: float | None = _holding(1)
    detent_torque_Nm: float = _detent(1)
    pullout_torque_Nm: float | None = _pullout_torque(1)
    pullout_curve: str | None = _pullout_curve(1)
    pullout_curves: tuple = _curves()
    step_nanos: int = _step_nanos()
    start_time_ns: int = derived(0, "[ns] start_time_s rounded")

    @property
    def step_time_used_s(self) -> float:
        """[s] the step time the motor uses (step_nanos), whichever key gave it."""
        return gk.nano2sec(self.step_nanos)


def _sub(doc: str) -> Any:
    """A field of a body holding a sub-table's section (None when its drive has none)."""
    return field(default=None, metadata={"sub": doc})


@dataclass(frozen=True)
class BodyConfig:
    """One body of the tree (a [[body]] entry, or the shorthand's "platform"): its mass
    properties, its mount frame M fixed in the parent's frame, and its drive (the motion of its
    frame P relative to M). bodies are in declaration order, every parent before its children."""

    name: str = key(None, "name", required=True, doc="unique; not \"hub\"")
    parent: str = key(HUB, "name", expect='"hub" or the name of an earlier body',
                      doc='"hub" or the name of an earlier body')
    mass_kg: float = key(None, "float", lo=kMinMass_kg, hi=kMaxMass_kg, required=True,
                         doc="[kg]")
    inertia_kg_m2: tuple = key(None, "matrix", lo=-kMaxInertia_kg_m2, hi=kMaxInertia_kg_m2,
                               required=True, doc="[kg m^2] about its CM, P frame")
    r_PcP_P_m: tuple = _vec3(_ZERO3, kMaxOffset_m, "[m] its CM relative to its origin")
    mount_position_m: tuple = _vec3(_ZERO3, kMaxOffset_m,
                                    "[m] mount origin relative to the parent's origin, parent "
                                    "components")
    mount_sigma: tuple = _vec3(_ZERO3, kMaxMrp, "[-] MRP of the mount frame relative to the "
                                                "parent's frame")
    drive: str = key(None, "choice", options=("single_axis", "fixed", "gimbal"), required=True,
                     doc='single_axis (keys of SingleAxisConfig in the entry), fixed (P = M), '
                         'or gimbal (the sub-tables [body.motors], [body.command], '
                         '[body.gimbal])')
    single_axis: SingleAxisConfig | None = _sub('drive = "single_axis"')
    motors: MotorsConfig | None = _sub('drive = "gimbal": [body.motors]')
    command: CommandConfig | None = _sub('drive = "gimbal": [body.command]')
    gimbal: GimbalConfig | None = _sub('drive = "gimbal": [body.gimbal]')
    parent_index: int = derived(-1, "index of the parent in the bodies; -1: the hub")


@dataclass(frozen=True)
class GravityConfig:
    mu_m3_s2: float = key(0.0, "float", lo=0.0, hi=kMaxMu_m3_s2, doc="[m^3/s^2] 0: free space")


def _factor(default: float, doc: str) -> Any:
    return key(default, "float", lo=0.0, hi=kMaxFactor, doc=doc)


@dataclass(frozen=True)
class MarginsConfig:
    """Torque margins of the motors that have a model (docs/motors.md): the factors on each
    term of the required torque, the minimum margin, and what a run does below it. Defaults
    after ECSS-E-ST-33-01C Rev.2 (docs/motors.md)."""

    load_factor: float = _factor(1.1, "[-] on the load torque |tau_load| / (N eta)")
    inertial_factor: float = _factor(1.1, "[-] on the rotor's inertial torque J |theta''|")
    friction_factor: float = _factor(3.0, "[-] on the Coulomb, viscous and detent terms")
    min_margin: float = key(2.0, "float", lo=0.0, lo_open=True, hi=kMaxFactor,
                            doc="[-] available / required below this fails")
    margin_action: str = key("report", "choice", options=("report", "warn", "reject"),
                             doc="report: columns and summary; warn: also a warning per "
                                 "motor; reject: the run stops with an error")
    impulse_window_s: float = key(1.0e-3, "float", lo=kMinStep_s, hi=kMaxStep_s,
                                  doc="[s] the time over which a velocity jump's impulse is "
                                      "delivered")


SECTIONS: dict[str, type] = {
    "simulation": SimulationConfig, "motors": MotorsConfig, "command": CommandConfig,
    "gimbal": GimbalConfig, "hub": HubConfig, "platform": PlatformConfig,
    "thruster": ThrusterConfig, "gravity": GravityConfig, "margins": MarginsConfig,
}


# The sub-tables of a gimbal drive: the sections of the same names, the same checks.
GIMBAL_TABLES: dict[str, type] = {"motors": MotorsConfig, "command": CommandConfig,
                                  "gimbal": GimbalConfig}
# Per drive, the keys (flat) or sub-tables its [[body]] entry takes besides BodyConfig's.
DRIVE_KEYS: dict[str, tuple[str, ...]] = {
    "single_axis": tuple(f.name for f in fields(SingleAxisConfig) if "spec" in f.metadata),
    "fixed": (),
    "gimbal": tuple(GIMBAL_TABLES),
}


def keys_of(section_type: type, *, entry: bool = False) -> dict[str, Spec]:
    """The keys of a section and their specs, in schema order; ``entry``: of a [[section]]
    entry (with the keys only entries have, such as a thruster's body)."""
    return {f.name: f.metadata["spec"] for f in fields(section_type)
            if "spec" in f.metadata and (entry or not f.metadata["spec"].entry_only)}
