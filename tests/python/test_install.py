"""The install: the build-time figures setup.py prints are the ones the README states, and the
copies of the build requirements that let a later pip install reuse the build are keyed by
content (cmake/pip_build.py)."""
import ast
import importlib.util
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _full_build(setup_py: pathlib.Path) -> str:
    for node in ast.parse(setup_py.read_text()).body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "FULL_BUILD":
            return node.value.value
    raise AssertionError(f"{setup_py} has no FULL_BUILD")


def _readme_text() -> str:
    return re.sub(r"\s+", " ", (ROOT / "README.md").read_text())


def test_readme_states_the_build_figures_setup_py_prints():
    readme = _readme_text()
    for setup_py in (ROOT / "setup.py", ROOT / "swig" / "setup.py"):
        figure = _full_build(setup_py)
        assert figure in readme, f"README does not state {setup_py.name}'s figure {figure!r}"


def _pip_build():
    spec = importlib.util.spec_from_file_location("pip_build", ROOT / "cmake" / "pip_build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_stable_copy_is_reused_until_the_content_changes(tmp_path):
    pip_build = _pip_build()
    src = tmp_path / "src"
    (src / "include").mkdir(parents=True)
    (src / "include" / "a.h").write_text("int a;\n")
    (src / "version.txt").write_text("1\n")
    deps = tmp_path / "deps"
    first = pip_build.stable_copy("dep", src, ["include", "version.txt"], deps)
    assert (first / "include" / "a.h").read_text() == "int a;\n"
    assert (first / "version.txt").is_file()
    mtime = (first / "include" / "a.h").stat().st_mtime_ns
    (src / "include" / "a.h").touch()  # a new install of the same file: same copy
    assert pip_build.stable_copy("dep", src, ["include", "version.txt"], deps) == first
    assert (first / "include" / "a.h").stat().st_mtime_ns == mtime
    (src / "include" / "a.h").write_text("int b;\n")  # other content: a new copy, the old gone
    second = pip_build.stable_copy("dep", src, ["include", "version.txt"], deps)
    assert second != first and not first.exists()
    assert (second / "include" / "a.h").read_text() == "int b;\n"
