"""The config tree (issue 13): [[body]] and [[thruster]] entries, the shorthand as body 0, every
bad tree a ConfigError naming the file, line and key, and the resolved file reading back to the
same tree."""
from dataclasses import replace
from pathlib import Path

import pytest

from gimbalkit.config import (BodyConfig, ConfigError, ThrusterConfig, load_config, parse_config,
                              resolved_toml)

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
PAPER = SCENARIOS / "gimbalThrusterPointing.toml"
EXAMPLE = SCENARIOS / "twoArraysAndGimbaledBoom.toml"
kTolUnit = 1e-15  # a normalised vector's length, round-off

INERTIA = "inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n"


def fixed(name, parent="hub", extra=""):
    return (f'[[body]]\nname = "{name}"\nparent = "{parent}"\nmass_kg = 2.0\n{INERTIA}'
            f'drive = "fixed"\n{extra}')


def single(name, parent="hub", extra='axis_M = [1.0, 0.0, 0.0]\n'):
    return (f'[[body]]\nname = "{name}"\nparent = "{parent}"\nmass_kg = 2.0\n{INERTIA}'
            f'drive = "single_axis"\n{extra}')


GIMBAL_SUBTABLES = "[body.motors]\n[body.command]\nsteps = [1, 1]\n[body.gimbal]\n"


def gimbal(name, parent="hub", subtables=GIMBAL_SUBTABLES):
    return (f'[[body]]\nname = "{name}"\nparent = "{parent}"\nmass_kg = 2.0\n{INERTIA}'
            f'drive = "gimbal"\n{subtables}')


def write(tmp_path, text, name="tree.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def line_of(text, fragment, nth=1):
    """The 1-based line of the nth line of text starting with fragment."""
    hits = [i for i, t in enumerate(text.splitlines(), start=1) if t.startswith(fragment)]
    return hits[nth - 1]


# (text, (fragment of the line the error names, nth such line), fragment of the message)
BAD_TREES = [
    (fixed("a", "nosuch"), ('parent = "nosuch"', 1),
     '[[body]] "a" parent = "nosuch" is invalid: expected "hub" or the name of an earlier body '
     '(there is none): there is no body "nosuch"'),
    (fixed("a") + fixed("b", "zzz"), ('parent = "zzz"', 1),
     'expected "hub" or the name of an earlier body ("a"): there is no body "zzz"'),
    (fixed("a", "b") + fixed("b"), ('parent = "b"', 1),
     '[[body]] "a" parent = "b" is invalid: expected "hub" or the name of an earlier body '
     '(there is none): "b" is declared later, at {p}:{name2} (declare every parent before its '
     'children)'),
    (fixed("a", "b") + fixed("b", "a"), ('parent = "b"', 1),
     'the parents "a" -> "b" -> "a" are a cycle'),
    (fixed("x") + fixed("a", "c") + fixed("b", "a") + fixed("c", "b"), ('parent = "c"', 1),
     '[[body]] "a" parent = "c" is invalid: expected "hub" or the name of an earlier body '
     '("x"): the parents "a" -> "c" -> "b" -> "a" are a cycle'),
    (fixed("a", "a"), ('parent = "a"', 1), "a body is not its own parent"),
    (fixed("a") + fixed("a"), ('name = "a"', 2),
     '[[body]] "a" name = "a" is invalid: expected a name no other body has: the body at '
     '{p}:{name1} has it'),
    (fixed("hub"), ('name = "hub"', 1),
     '[[body]] "hub" name = "hub" is invalid: expected a name other than "hub"'),
    ("[platform]\nmass_kg = 50.0\n" + fixed("platform"), ('name = "platform"', 1),
     'expected a name no other body has: the shorthand\'s "platform"'),
    (fixed("solar-array"), ('name = "solar-array"', 1),
     '[[body]] #1 name = "solar-array" is invalid: expected a name of letters, digits and _'),
    (single("a", extra="axis_M = [0.0, 0.0, 0.0]\n"), ("axis_M", 1),
     '[[body]] "a" axis_M = [0.0, 0.0, 0.0] is invalid: expected a nonzero axis'),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\ngear_ratio = 0.0\n"), ("gear_ratio", 1),
     '[[body]] "a" gear_ratio = 0.0 is invalid: expected a number > 0'),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\ngear_ratio = -50\n"), ("gear_ratio", 1),
     "gear_ratio = -50 is invalid: expected a number > 0"),
    (single("a", extra=""), ("[[body]]", 1),
     '[[body]] "a" has no axis_M: expected axis_M = a list of 3 numbers'),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\nstep_time_s = 0.2\nmax_accel_deg_s2 = 5.0\n"),
     ("step_time_s", 1), "either step_time_s or max_accel_deg_s2, not both"),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\nsteps = 2.5\n"), ("steps", 1),
     '[[body]] "a" steps = 2.5 is invalid: expected a whole number within +-10000000'),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\nstep_angle_deg = 0\n"),
     ("step_angle_deg", 1), "step_angle_deg = 0 is invalid: expected a number > 0"),
    (gimbal("p", subtables=""), ("drive", 1),
     '[[body]] "p" drive = "gimbal" needs its sub-tables [body.motors], [body.command] and '
     '[body.gimbal] after the entry (their keys as in the top-level [motors], [command] and '
     '[gimbal], each optional); missing: [body.motors], [body.command], [body.gimbal]'),
    (gimbal("p", subtables="[body.motors]\n[body.gimbal]\n"), ("drive", 1),
     "missing: [body.command]"),
    (gimbal("p", subtables="[body.motors]\nstep_angle_deg = 0\n[body.command]\n[body.gimbal]\n"),
     ("step_angle_deg", 1),
     '[[body]] "p" [body.motors] step_angle_deg = 0 is invalid: expected a number > 0'),
    (gimbal("p", subtables="[body.motors]\nfoo = 1\n[body.command]\n[body.gimbal]\n"),
     ("foo", 1), 'unknown key [[body]] "p" [body.motors] foo: expected one of step_angle_deg'),
    (gimbal("p", subtables="[body.motors]\norder = \"simultaneous\"\n[body.command]\n"
                           "[body.gimbal]\n"), ("order", 1),
     '"simultaneous" needs [body.gimbal] kinematics = "table"'),
    (gimbal("p", subtables="[body.motors]\n[body.command]\nsteps = [1, 2]\n"
                           "tip_tilt_deg = [0.0, 0.0]\n[body.gimbal]\n"), ("tip_tilt_deg", 1),
     '[[body]] "p" [body.command] tip_tilt_deg = [0.0, 0.0] is invalid: expected exactly one'),
    (gimbal("p", subtables="[body.motors]\n[body.command]\n[body.gimbal]\n"
                           "euler_sequence = [2, 2]\n"), ("euler_sequence", 1),
     "two different axes"),
    (gimbal("p", subtables="motors = {step_angle_deg = -1.0}\n[body.command]\n[body.gimbal]\n"),
     ("motors = ", 1), '[[body]] "p" [body.motors] step_angle_deg = -1.0 is invalid'),
    (gimbal("p", subtables="motors = 3\n[body.command]\n[body.gimbal]\n"), ("motors = ", 1),
     '[[body]] "p" motors = 3 is invalid: expected a sub-table [body.motors]'),
    (fixed("a", extra="axis_M = [1.0, 0.0, 0.0]\n"), ("axis_M", 1),
     '[[body]] "a" axis_M is for drive = "single_axis", and this body has drive = "fixed": '
     "expected its drive's keys besides name, parent"),
    (single("a", extra="axis_M = [1.0, 0.0, 0.0]\n[body.motors]\n"), ("[body.motors]", 1),
     '[[body]] "a" [body.motors] is for drive = "gimbal", and this body has drive = '
     '"single_axis"'),
    (fixed("a", extra="foo = 1\n"), ("foo", 1),
     'unknown key [[body]] "a" foo: expected one of name, parent, mass_kg'),
    (fixed("a").replace("mass_kg = 2.0\n", ""), ("[[body]]", 1),
     '[[body]] "a" has no mass_kg: expected mass_kg = a number in [1e-06, 1e+12]'),
    (fixed("a").replace('name = "a"\n', ""), ("[[body]]", 1),
     "[[body]] #1 has no name: expected name = a name of letters"),
    (fixed("a").replace('drive = "fixed"\n', ""), ("[[body]]", 1), "has no drive"),
    (fixed("a").replace('"fixed"', '"hinged"'), ("drive", 1),
     "drive = \"hinged\" is invalid: expected 'single_axis' or 'fixed' or 'gimbal'"),
    (fixed("a").replace(INERTIA, "inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], "
                                 "[0.0, 0.0, 1.0]]\n"), ("inertia_kg_m2", 1),
     '[[body]] "a" inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]] is '
     "invalid: expected a physical inertia"),
    (fixed("a").replace(INERTIA, "inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], "
                                 "[0.0, 0.0, 3.0]]\n"), ("inertia_kg_m2", 1),
     "physically possible"),
    (fixed("a", extra="mount_sigma = [0.0, nan, 0.0]\n"), ("mount_sigma", 1),
     "mount_sigma = [0.0, nan, 0.0] is invalid: expected a list of 3 numbers"),
    (fixed("a") + '[[thruster]]\nbody = "nosuch"\nthrust_N = 1.0\n'
     "location_P_m = [0.0, 0.0, 0.0]\ndirection_P = [0.0, 0.0, 1.0]\n", ('body = "nosuch"', 1),
     '[[thruster]] #1 body = "nosuch" is invalid: expected "hub" or the name of a body '
     '("hub", "a")'),
    (fixed("a") + '[[thruster]]\nbody = "a"\nthrust_N = 1.0\nlocation_P_m = [0.0, 0.0, 0.0]\n',
     ("[[thruster]]", 1), "[[thruster]] #1 has no direction_P: expected direction_P = a list"),
    (fixed("a") + '[[thruster]]\nbody = "hub"\nthrust_N = 1.0\nlocation_P_m = [0.0, 0.0, 0.0]\n'
     "direction_P = [0.0, 0.0, 0.0]\n", ("direction_P", 1),
     "[[thruster]] #1 direction_P = [0.0, 0.0, 0.0] is invalid: expected a nonzero direction"),
    (fixed("a") + "[thruster]\nthrust_N = 1.0\n", ("[thruster]", 1),
     '[thruster] is the thruster of the body "platform", and this config has none'),
    ("[thruster]\nbody = \"hub\"\n", ("body", 1),
     '[thruster] body: the [thruster] table is the thruster of the shorthand\'s "platform"'),
    ("[body]\nname = \"a\"\n", ("[body]", 1), "[body] must be [[body]] entries"),
]


@pytest.mark.parametrize("text, at, fragment", BAD_TREES)
def test_bad_trees_name_file_line_and_key(tmp_path, text, at, fragment):
    p = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load_config(p)
    msg = str(info.value)
    line = line_of(text, *at)
    assert msg.startswith(f"{p}:{line}: "), msg
    names = [i for i, t in enumerate(text.splitlines(), start=1) if t.startswith("name = ")]
    fragment = fragment.format(p=p, name1=names[0] if names else 0,
                               name2=names[1] if len(names) > 1 else 0)
    assert fragment in msg, msg


def test_the_error_names_the_earlier_body_by_its_line(tmp_path):
    text = fixed("a") + fixed("a")
    p = write(tmp_path, text)
    with pytest.raises(ConfigError, match=rf"the body at {p}:2 has it"):
        load_config(p)


def test_the_example_parses_into_its_tree():
    c = load_config(EXAMPLE)
    assert [b.name for b in c.bodies] == ["array_plus_y", "array_minus_y", "boom", "platform"]
    assert [b.drive for b in c.bodies] == ["single_axis", "single_axis", "fixed", "gimbal"]
    assert [b.parent_index for b in c.bodies] == [-1, -1, -1, 2]
    assert not c.shorthand and c.platform is None and c.motors is None and c.thruster is None
    arr = c.bodies[0].single_axis
    assert arr.gear_ratio == 50.0 and arr.steps == 500 and arr.axis_M == (0.0, 1.0, 0.0)
    assert arr.step_nanos == round(2e9 * (1.8 / 100.0) ** 0.5)  # 2 sqrt(step / accel)
    assert c.bodies[1].single_axis.steps == -500
    assert c.bodies[2].single_axis is None and c.bodies[2].motors is None
    plat = c.bodies[3]
    assert plat.motors.step_nanos == 1_000_000_000 and plat.command.steps == (256, 256)
    assert plat.gimbal.table == "default" and plat.single_axis is None
    assert c.thrusters == (ThrusterConfig(thrust_N=0.5, location_P_m=(0.0, 0.0, 0.5),
                                          direction_P=(0.0, 0.0, 1.0), body="platform"),)
    assert c.where(c.body_address(3), "mount_position_m") == \
        f"{EXAMPLE}:{line_of(EXAMPLE.read_text(), 'mount_position_m', 4)}"
    assert c.where(c.body_address(3) + ".motors", "order") == \
        f"{EXAMPLE}:{line_of(EXAMPLE.read_text(), 'order = ')}"


def test_the_paper_config_is_the_shorthand_unchanged():
    c = load_config(PAPER)
    assert c == parse_config({})  # every key of the paper's file is its default
    assert c.shorthand and len(c.bodies) == 1 and len(c.thrusters) == 1
    b = c.bodies[0]
    assert b == BodyConfig(name="platform", parent="hub", mass_kg=50.0,
                           inertia_kg_m2=c.platform.inertia_kg_m2, r_PcP_P_m=(0.0, 0.0, 0.3),
                           mount_position_m=(0.0, 0.0, -1.0), mount_sigma=(0.0, 0.0, 0.0),
                           drive="gimbal", motors=c.motors, command=c.command, gimbal=c.gimbal,
                           parent_index=-1)
    assert c.thrusters[0] is c.thruster and c.thruster.body == "platform"
    assert c.body_address(0) == "platform" and c.thruster_address(0) == "thruster"
    text = resolved_toml(c, 520.0, "unused")
    assert "[[body]]" not in text and "[[thruster]]" not in text and "body =" not in text
    assert "[platform]" in text and "[thruster]" in text


EXPLICIT_PAPER = (
    '[[body]]\nname = "platform"\nparent = "hub"\nmass_kg = 50.0\n'
    "inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 5.0]]\n"
    "r_PcP_P_m = [0.0, 0.0, 0.3]\nmount_position_m = [0.0, 0.0, -1.0]\n"
    "mount_sigma = [0.0, 0.0, 0.0]\ndrive = \"gimbal\"\n"
    "[body.motors]\n[body.command]\n[body.gimbal]\n"
    '[[thruster]]\nbody = "platform"\nthrust_N = 0.0\nlocation_P_m = [0.0, 0.0, 0.5]\n'
    "direction_P = [0.0, 0.0, 1.0]\n")


def test_shorthand_equals_the_explicit_single_gimbal_body(tmp_path):
    short = load_config(PAPER)
    explicit = load_config(write(tmp_path, EXPLICIT_PAPER))
    assert explicit.bodies == short.bodies
    assert explicit.thrusters == short.thrusters
    assert (explicit.simulation, explicit.hub, explicit.gravity) == \
        (short.simulation, short.hub, short.gravity)
    assert not explicit.shorthand and explicit.body_address(0) == "body[0]"
    assert explicit.thruster_address(0) == "thruster[0]"


def test_the_shorthand_beside_entries_is_body_0(tmp_path):
    text = ("[platform]\nmass_kg = 40.0\n[thruster]\nthrust_N = 2.0\n"
            + single("arm", "platform", 'axis_M = [0.0, 0.0, 2.0]\nsteps = 10\n')
            + fixed("tip", "arm"))
    c = load_config(write(tmp_path, text))
    assert [b.name for b in c.bodies] == ["platform", "arm", "tip"]
    assert [b.parent_index for b in c.bodies] == [-1, 0, 1]
    assert c.bodies[0].mass_kg == 40.0 and c.bodies[0].command.steps == (256, 256)
    assert c.bodies[1].single_axis.axis_M == (0.0, 0.0, 1.0)  # normalised
    assert c.thrusters == (c.thruster,) and c.thruster.thrust_N == 2.0
    assert c.body_address(1) == "body[0]"
    assert c.where(c.body_address(1), "steps") == f"{tmp_path / 'tree.toml'}:" \
        f"{line_of(text, 'steps')}"


def test_a_tree_without_the_shorthand_has_no_platform_sections(tmp_path):
    c = load_config(write(tmp_path, fixed("a") + single("b", "a")))
    assert c.platform is None and c.motors is None and c.command is None and c.gimbal is None
    assert c.thruster is None and c.thrusters == ()
    keys = c.dispersible()
    assert "hub.mass_kg" in keys and not any(k.startswith(("platform.", "thruster.", "motors."))
                                             for k in keys)
    with pytest.raises(ConfigError, match=r"platform\.mass_kg: this config has no \[platform\]"):
        c.with_values({"platform.mass_kg": 1.0})
    assert c.with_values({"hub.mass_kg": 900.0}).bodies == c.bodies


def test_hub_thrusters_and_several(tmp_path):
    text = fixed("a") + "".join(
        f'[[thruster]]\nbody = "{b}"\nthrust_N = {f}\nlocation_P_m = [0.0, 0.0, 1.0]\n'
        f"direction_P = [0.0, 3.0, 4.0]\n" for b, f in (("hub", 1.0), ("a", 0.25), ("a", 0.0)))
    c = load_config(write(tmp_path, text))
    assert [(t.body, t.thrust_N) for t in c.thrusters] == [("hub", 1.0), ("a", 0.25), ("a", 0.0)]
    for t in c.thrusters:
        assert abs(sum(x * x for x in t.direction_P) - 1.0) < kTolUnit
    assert c.thruster is None and c.thruster_address(2) == "thruster[2]"


def reparsed(tmp_path, c, name="resolved.toml"):
    stop = c.simulation.stop_time_s or 123.0
    text = resolved_toml(c, stop, "unused")
    again = load_config(write(tmp_path, text, name))
    return replace(c, simulation=replace(c.simulation, stop_time_s=stop)), again, text


ROUND_TRIPS = [
    EXAMPLE.read_text(),
    PAPER.read_text(),
    EXPLICIT_PAPER,
    "[platform]\nmass_kg = 40.0\n[thruster]\nthrust_N = 2.0\n"
    + single("arm", "platform", 'axis_M = [0.0, 0.0, 2.0]\nsteps = -7\nstep_time_s = 0.1\n'
                                "gear_ratio = 3.5\nstart_time_s = 4.0\n") + fixed("tip", "arm"),
    gimbal("p", subtables="[body.motors]\nstep_time_s = 0.25\norder = \"simultaneous\"\n"
                          "initial_angles_deg = [1.0, -2.0]\n[body.command]\n"
                          "tip_tilt_deg = [-5.0, 3.0]\n[body.gimbal]\nkinematics = \"table\"\n"
                          "tip_limits_deg = [-30.0, 30.0]\neuler_sequence = [2, 1]\n"),
    fixed("a", extra="mount_sigma = [0.1, -0.2, 0.3]\nr_PcP_P_m = [1.0, 2.0, 3.0]\n")
    + '[[thruster]]\nbody = "hub"\nthrust_N = 1.0\nlocation_P_m = [0.0, 0.0, 1.0]\n'
      "direction_P = [0.0, 0.0, -2.0]\n",
]


@pytest.mark.parametrize("text", ROUND_TRIPS)
def test_resolved_reads_back_to_the_same_tree(tmp_path, text):
    c = load_config(write(tmp_path, text))
    expected, again, resolved = reparsed(tmp_path, c)
    assert again == expected, resolved
    assert again.bodies == expected.bodies and again.thrusters == expected.thrusters
    assert (again.platform, again.thruster) == (expected.platform, expected.thruster)
    # and it is a fixed point: resolving again writes the same text
    assert resolved_toml(again, again.simulation.stop_time_s, "unused") == resolved


def test_resolved_states_the_step_times_of_the_tree_exactly(tmp_path):
    c = load_config(write(tmp_path, single("a", extra='axis_M = [1.0, 0.0, 0.0]\n'
                                                      "step_time_s = 0.1234567891\n")))
    text = resolved_toml(c, 1.0, "unused")
    assert "step_time_s = 0.123456789  # exactly 123456789 ns" in text
    c2 = load_config(write(tmp_path, single("a")))
    assert "max_accel_deg_s2 = 2.0  # step time 1.0 s" in resolved_toml(c2, 1.0, "unused")
    # the start time is the whole nanoseconds it rounds to, like the rates
    c3 = load_config(write(tmp_path, single("a", extra='axis_M = [1.0, 0.0, 0.0]\n'
                                                       "start_time_s = 2.0000000004\n")))
    assert c3.bodies[0].single_axis.start_time_ns == 2_000_000_000
    assert c3.bodies[0].single_axis.start_time_s == 2.0
    assert "start_time_s = 2.0  # exactly 2000000000 ns" in resolved_toml(c3, 1.0, "unused")


def test_a_body_gimbal_table_path_is_written_absolute(tmp_path):
    c = load_config(write(tmp_path, gimbal("p", subtables="[body.motors]\n[body.command]\n"
                                                          "[body.gimbal]\ntable = \"t.csv\"\n")))
    assert c.bodies[0].gimbal.table == "t.csv"
    text = resolved_toml(c, 1.0, "unused")
    assert f'table = "{tmp_path / "t.csv"}"' in text


def test_a_valid_tree_loads_without_building_its_error_messages(tmp_path, monkeypatch):
    """Loading is linear in the bodies: the list of earlier names that a parent error quotes is
    built only for an error (it was built for every body: 10 000 bodies took 67 s;
    benchmarks/bench_config.py times it)."""
    import gimbalkit.config as config

    calls = []
    real = config._toml_value
    monkeypatch.setattr(config, "_toml_value", lambda v: calls.append(v) or real(v))
    body = ('[[body]]\nname = "b{i}"\nparent = "{p}"\nmass_kg = 1.0\n'
            'inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\ndrive = "fixed"\n')
    text = "\n".join(body.format(i=i, p="hub" if i == 0 else f"b{i - 1}") for i in range(300))
    (tmp_path / "big.toml").write_text(text)
    assert len(load_config(tmp_path / "big.toml").bodies) == 300
    assert len(calls) <= 300
