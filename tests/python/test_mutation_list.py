"""The mutation check's list (scripts/mutation_check.py) cannot rot silently: every mutant's
original snippet occurs exactly once in its file. The check itself is too slow for the tests."""
import importlib.util
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent


def load():
    spec = importlib.util.spec_from_file_location("mutation_check",
                                                  ROOT / "scripts" / "mutation_check.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def test_every_snippet_occurs_exactly_once():
    mc = load()
    assert mc.check_snippets() == []
    assert len(mc.MUTANTS) >= 15
    dirs = {Path(m.path).parts[1] for m in mc.MUTANTS}
    assert {"dynamics", "math", "modules", "profiles"} <= dirs


def test_a_stale_snippet_is_reported(tmp_path):
    mc = load()
    m = mc.MUTANTS[0]
    copy = tmp_path / m.path
    copy.parent.mkdir(parents=True)
    shutil.copy(ROOT / m.path, copy)
    copy.write_text(copy.read_text().replace(m.original, m.original + "\n" + m.original))
    problems = mc.check_snippets(tmp_path)
    assert f"{m.name}: the snippet occurs 2 times in {m.path}, expected once" in problems[0]
    assert any("does not exist" in p for p in problems[1:])  # the other files are not there
