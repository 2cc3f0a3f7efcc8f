"""docs/config.md lists every key of the schema under its table, so the reference cannot drift
from python/gimbalkit/config_schema.py (issue 28, item 10)."""
import re
from pathlib import Path

import pytest

from gimbalkit.config_schema import (DRIVE_KEYS, SECTIONS, BodyConfig, ThrusterConfig,
                                     keys_of)

DOC = (Path(__file__).resolve().parents[2] / "docs" / "config.md").read_text()


def _keys_under(heading: str) -> set[str]:
    """The keys of the table rows (`| \\`key\\` | ...`) after a heading, up to the next one."""
    start = DOC.index(heading + "\n")
    end = DOC.find("\n#", start + len(heading))
    body = DOC[start:] if end < 0 else DOC[start:end]
    return set(re.findall(r"^\| `(\w+)` \|", body, flags=re.M))


@pytest.mark.parametrize("section", sorted(SECTIONS))
def test_every_key_of_a_top_level_table_is_listed_under_it(section):
    assert _keys_under(f"### `[{section}]`") == set(keys_of(SECTIONS[section]))


def test_every_body_and_drive_key_is_listed():
    listed = _keys_under("## `[[body]]` entries")
    assert set(keys_of(BodyConfig)) | set(DRIVE_KEYS["single_axis"]) <= listed


def test_every_thruster_entry_key_is_named():
    text = DOC[DOC.index("## `[[thruster]]` entries"):]
    text = text[:text.index("\n## ", 5)]
    for k in keys_of(ThrusterConfig, entry=True):
        assert f"`{k}`" in text, k
