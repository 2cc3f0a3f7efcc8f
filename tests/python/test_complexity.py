"""Functions a person can hold: no function in src/ or python/gimbalkit/ above cyclomatic
complexity 25 (lizard, in the test extra)."""
from pathlib import Path

import lizard

ROOT = Path(__file__).resolve().parents[2]
LIMIT = 25


def test_no_function_is_above_the_complexity_limit():
    files = [p for d in ("src", "python/gimbalkit") for p in sorted((ROOT / d).rglob("*"))
             if p.suffix in (".cpp", ".h", ".py")]
    assert len(files) > 50
    over = [f"{info.filename}:{fn.start_line}: {fn.name} CCN {fn.cyclomatic_complexity}"
            for info in map(lambda p: lizard.analyze_file(str(p)), files)
            for fn in info.function_list if fn.cyclomatic_complexity > LIMIT]
    assert not over, "\n".join(over)
