"""`[gimbal] columns` maps a table's own header to the four roles, and a header the reader
cannot map is an error that offers that key, naming the config's line (issue 28, item 7)."""
import numpy as np
import pytest

from gimbalkit.chain import chain_view
from gimbalkit.cli import main
from gimbalkit.config import ConfigError, load_config, parse_config, resolved_toml
from gimbalkit.tables import load_gimbal_table

#: A 2 x 2 grid under a header of names the reader does not know for the motors.
TABLE = "alpha,beta,tip,tilt\n0,0,0,0\n0,2,0,2\n2,0,2,0\n2,2,2,2\n"
KNOWN = "motor1,motor2,tip,tilt\n0,0,0,0\n0,2,0,2\n2,0,2,0\n2,2,2,2\n"


def config(tmp_path, columns=None, table=TABLE, body=False):
    (tmp_path / "t.csv").write_text(table)
    head = ('[[body]]\nname = "g"\nmass_kg = 1.0\ninertia_kg_m2 = [[1.0, 0.0, 0.0], '
            '[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\ndrive = "gimbal"\n[body.motors]\n'
            '[body.command]\nsteps = [1, 1]\n[body.gimbal]\n' if body else "[gimbal]\n")
    text = head + 'table = "t.csv"\n' + (f"columns = {columns}\n" if columns else "")
    p = tmp_path / "c.toml"
    p.write_text(text)
    return p


def table_of(path):
    cfg = load_config(path)
    return load_gimbal_table(chain_view(cfg, 0))


def test_an_unknown_header_offers_the_config_key_at_the_table_line(tmp_path):
    with pytest.raises(ConfigError) as e:
        table_of(config(tmp_path))
    msg = str(e.value)
    assert msg.startswith(f"{tmp_path / 'c.toml'}:2: [gimbal] table: {tmp_path / 't.csv'}:1: "
                          "no header column is a known name for motor1 (columns: 'alpha', "
                          "'beta', 'tip', 'tilt'; known names: 'm1'")
    assert msg.endswith('; give its column with [gimbal] columns = {motor1 = "<header name>"} '
                        "(or a 0-based column index)")
    assert "LookupTableOptions" not in msg


def test_the_cli_prints_that_error_with_the_file_and_line(tmp_path, capsys):
    assert main(["run", str(config(tmp_path)), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert f"gimbalkit: error: {tmp_path / 'c.toml'}:2: [gimbal] table: " in err
    assert "[gimbal] columns = {motor1 = " in err and "LookupTableOptions" not in err


@pytest.mark.parametrize("columns", ['{motor1 = "alpha", motor2 = "Beta"}',
                                     "{motor1 = 0, motor2 = 1}",
                                     '{motor1 = "ALPHA", motor2 = 1, tip = "tip", tilt = 3}'])
def test_columns_by_name_or_index_read_the_same_table(tmp_path, columns):
    t = table_of(config(tmp_path, columns))
    (tmp_path / "k").mkdir()
    ref = table_of(config(tmp_path / "k", table=KNOWN))
    np.testing.assert_array_equal(t.motor1Nodes, ref.motor1Nodes)
    np.testing.assert_array_equal(t.motor2Nodes, ref.motor2Nodes)
    assert t.tipTilt(0.01, 0.02) == pytest.approx(ref.tipTilt(0.01, 0.02), abs=1e-15)


def test_a_gimbal_body_takes_columns_too(tmp_path):
    cfg = load_config(config(tmp_path, '{motor1 = "alpha", motor2 = "beta"}', body=True))
    assert cfg.bodies[0].gimbal.columns == (("motor1", "alpha"), ("motor2", "beta"))
    assert load_gimbal_table(chain_view(cfg, 0)).motor1Nodes.size == 2


@pytest.mark.parametrize("columns", ["{motor7 = 1}", "{motor1 = -1}", '{motor1 = ""}',
                                     "{motor1 = 1.5}", "{motor1 = true}", '"alpha"', "[0, 1]",
                                     "{motor1 = 1000001}"])
def test_a_bad_columns_value_names_its_line_and_what_is_allowed(tmp_path, columns):
    with pytest.raises(ConfigError) as e:
        load_config(config(tmp_path, columns))
    assert str(e.value) == (
        f"{tmp_path / 'c.toml'}:3: [gimbal] columns = {columns} is invalid: expected an inline "
        "table of some of motor1, motor2, tip, tilt, each a header name (a string) or a 0-based "
        'column index, e.g. {motor1 = "Alpha", tip = 2}')


def test_two_roles_on_one_column_are_refused(tmp_path):
    with pytest.raises(ConfigError, match=r"c\.toml:3: \[gimbal\] columns = \{motor1 = 1, "
                                          r"motor2 = 1\} is invalid: expected a different "
                                          r"column for each role"):
        load_config(config(tmp_path, "{motor1 = 1, motor2 = 1}"))


def test_a_named_column_missing_from_the_header_names_the_columns_line(tmp_path):
    with pytest.raises(ConfigError) as e:
        table_of(config(tmp_path, '{motor1 = "gamma", motor2 = "beta"}'))
    assert str(e.value) == (
        f'{tmp_path / "c.toml"}:3: [gimbal] columns = {{motor1 = "gamma", motor2 = "beta"}}: '
        f"{tmp_path / 't.csv'}:1: the motor1 column 'gamma' is not in the header (columns: "
        "'alpha', 'beta', 'tip', 'tilt')")


def test_the_resolved_file_writes_columns_back_as_an_inline_table(tmp_path):
    import tomllib

    cfg = load_config(config(tmp_path, '{motor2 = "beta", motor1 = "alpha"}'))
    text = resolved_toml(cfg, 1.0, str(tmp_path / "t.csv"))
    assert 'columns = {motor1 = "alpha", motor2 = "beta"}' in text
    back = parse_config(tomllib.loads(text), base_dir=tmp_path)
    assert back.gimbal.columns == cfg.gimbal.columns
    assert "# columns is not set" in resolved_toml(parse_config({}), 1.0, "unused")
