"""TOML text without the schema: where a table or key is in a file (its line, its value as
written), reading a file (every failure naming it), and writing values as TOML text. The config
(gimbalkit.config) and campaign files use it."""
from __future__ import annotations

import math
import re
import tomllib
from pathlib import Path
from typing import Any

__all__ = ["read_toml", "dump_toml"]


# ---- locating keys and their text in the file -----------------------------------------------

_HEADER_RE = re.compile(r"""^\s*(\[\[?)\s*([A-Za-z_"'][\w\s."'-]*?)\s*\]\]?\s*(#.*)?$""")
_ADDRESS_RE = re.compile(r"([A-Za-z0-9_-]+)(?:\[(\d+)\])?(?:\.([A-Za-z_]\w*))?")


class _Locator:
    """Finds the line of a table's header and of its `key = ...` in the TOML text, and the
    value's text. A table is addressed as "motors" (a [motors] table), "body[2]" (the third
    [[body]] entry), "body[2].motors" (that entry's [body.motors]) or "thruster[0]"."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.lines = text.splitlines()
        self.headers: list[tuple[int, bool, str]] = []  # (line, array of tables?, name)
        for number, line in enumerate(self.lines, start=1):
            m = _HEADER_RE.match(line)
            if m:
                name = re.sub(r"""[\s"']""", "", m.group(2))
                self.headers.append((number, m.group(1) == "[[", name))

    def _block(self, address: str) -> tuple[int, int] | None:
        """(header line, last line) of a table, or None when its header is not in the text."""
        m = _ADDRESS_RE.fullmatch(address)
        if not m:
            return None
        top, k, sub = m.group(1), m.group(2), m.group(3)
        hs = self.headers
        if k is None:
            found = [i for i, (_, arr, name) in enumerate(hs) if not arr and name == top]
            i = found[0] if found else None
        else:
            entries = [i for i, (_, arr, name) in enumerate(hs) if arr and name == top]
            i = entries[int(k)] if int(k) < len(entries) else None
            if i is not None and sub is not None:
                nxt = next((j for j in entries if j > i), len(hs))
                i = next((j for j in range(i + 1, nxt) if not hs[j][1]
                          and hs[j][2] == f"{top}.{sub}"), None)
        if i is None:
            return None
        end = hs[i + 1][0] - 1 if i + 1 < len(hs) else len(self.lines)
        return hs[i][0], end

    def _key_line(self, block: tuple[int, int], key_name: str) -> int | None:
        key_re = re.compile(r"""^\s*["']?""" + re.escape(key_name) + r"""["']?\s*=""")
        for number in range(block[0] + 1, block[1] + 1):
            if key_re.match(self.lines[number - 1]):
                return number
        return None

    def line(self, section: str, key_name: str | None = None) -> int | None:
        """The line of `key_name` in the table `section` (its header line when key_name is
        None), or None when it is not written there."""
        block = self._block(section)
        if block is None:
            m = _ADDRESS_RE.fullmatch(section)
            if m and m.group(2) is not None and m.group(3) is not None:
                # An inline sub-table (motors = {...}) in its entry: its own line.
                parent = self._block(f"{m.group(1)}[{m.group(2)}]")
                return self._key_line(parent, m.group(3)) if parent else None
            return None
        return block[0] if key_name is None else self._key_line(block, key_name)

    def where(self, section: str, key_name: str | None = None) -> str:
        line = self.line(section, key_name)
        return f"{self.path}:{line}" if line else self.path

    def text_of(self, section: str, key_name: str) -> str | None:
        """The value of `key = value` as written (comments dropped, lines joined); None when
        it is not on a line of its own (not given, or inside an inline table)."""
        line = self.line(section, key_name) if self._block(section) else None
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


# ---- reading ---------------------------------------------------------------------------------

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
    if isinstance(x, dict):  # an inline table; keys are bare names
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in x.items()) + "}"
    raise TypeError(f"cannot write {x!r} as TOML")


def _ns_text(ns: int) -> str:
    """The exact decimal of ns nanoseconds in seconds, as a TOML float ('0.01', '2.0')."""
    whole, frac = divmod(ns, 1_000_000_000)
    return f"{whole}.{frac:09d}".rstrip("0").rstrip(".") + ("" if frac else ".0")


def dump_toml(values: dict[str, Any], header: str = "",
              comments: dict[tuple[str, str], str] | None = None) -> str:
    """TOML text of tables: a dict value is a [section]; a list of dicts is [[section]] entries,
    a dict inside an entry its sub-table [section.sub]. None values are written as comments.
    ``comments`` are keyed (table, key), the table as "section", "section[i]" or
    "section[i].sub"."""
    comments = comments or {}
    out = [f"# {line}" for line in header.splitlines()] if header else []

    def table(title: str, path: str, body: dict[str, Any]) -> None:
        if out:
            out.append("")
        out.append(title)
        for k, val in body.items():
            if isinstance(val, dict):
                continue
            note = comments.get((path, k))
            if val is None:
                out.append(f"# {k} is not set" + (f" ({note})" if note else ""))
            else:
                text = val if isinstance(val, _Verbatim) else _toml_value(val)
                out.append(f"{k} = {text}" + (f"  # {note}" if note else ""))

    for section, body in values.items():
        if isinstance(body, list):
            for i, entry in enumerate(body):
                table(f"[[{section}]]", f"{section}[{i}]", entry)
                for sub, sub_body in entry.items():
                    if isinstance(sub_body, dict):
                        table(f"[{section}.{sub}]", f"{section}[{i}].{sub}", sub_body)
        else:
            table(f"[{section}]", section, body)
    return "\n".join(out) + "\n"


class _Verbatim(str):
    """TOML text written as is."""
