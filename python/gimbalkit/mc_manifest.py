"""The manifest of a campaign, ``DIR/manifest.jsonl``: the durable record of every finished run,
from which a campaign resumes and from which its table is built in index order.

One JSON object a line:

    {"campaign": FINGERPRINT, "runs": N, "settings": DIGEST, "inputs": {PATH: SHA256, ...}}
                                      line 1, the header: the fingerprint of the campaign
                                      (its resolved file, DIGEST, and the content of every
                                      input file)
    {"session": K, "span": S}         each run of the campaign (a start or a resume) that
                                      records something begins with one
    {"outputs": [NAME, ...]}          the output names of the records that follow (in this
                                      session), written when they change
    {"index": I, "status": "ok" or "error", "error": TEXT, "warnings": [TEXT, ...],
     "values": [X, ...], "outputs": [Y, ...]}                            one finished run

A session appends its records as they finish (out of index order), but never more than ``span``
runs out of it: a record of index ``j`` is followed only by records of index > ``j - span``
(the campaign submits run ``i`` only while ``i`` < the first unwritten index + ``span``). So each
session is read back in index order with a heap of at most ``span`` records, and the sessions
are merged: memory does not grow with the number of runs.

Nothing is created before the first run finishes, so a campaign that ran nothing leaves nothing
behind. Every line is checked when read: a damaged or edited manifest is an error naming its
line, never a wrong table.
"""
from __future__ import annotations

import heapq
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, NamedTuple

from .campaign import Campaign, CampaignError

__all__ = ["MANIFEST", "Row", "ManifestWriter", "ManifestScan", "scan_manifest",
           "ordered_rows", "check_manifest_path"]

MANIFEST = "manifest.jsonl"
kMaxLineBytes = 1 << 22  # a line longer than this (4 MB) is not one gimbalkit wrote
_RECORD_KEYS = ("index", "status", "error", "warnings", "values", "outputs")
_RECORD_FORM = ('{"index": I, "status": "ok" or "error", "error": TEXT, "warnings": [TEXT, ...], '
                '"values": [X, ...], "outputs": [Y, ...]}')


class Row(NamedTuple):
    """One finished run, as the manifest and the table hold it."""

    index: int
    status: str
    error: str
    warnings: tuple[str, ...]
    values: tuple[float, ...]  #: in Campaign.columns order
    names: tuple[str, ...]  #: the output names (empty for a failed run)
    outputs: tuple[float, ...]


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number a run records")


def _loads(raw: bytes) -> Any:
    return json.loads(raw, parse_constant=_reject_constant)


# ---- writing -----------------------------------------------------------------------------------

class ManifestWriter:
    """Appends a session's records; the file (and its header) is created by the first one."""

    def __init__(self, path: Path, camp: Campaign, session: int, span: int) -> None:
        self.path, self.camp, self.session, self.span = path, camp, session, span
        self.f = None
        self.names: tuple[str, ...] | None = None
        self.written = 0

    def _open(self) -> list[dict]:
        self.f = open(self.path, "ab")
        head = []
        if self.f.tell() == 0:
            head.append({"campaign": self.camp.fingerprint(), "runs": self.camp.runs,
                         "settings": self.camp.settings_digest(),
                         "inputs": dict(self.camp.inputs)})
        head.append({"session": self.session, "span": self.span})
        return head

    def append(self, rows: list[Row]) -> None:
        """Append whole lines, then fsync: a crash leaves at most a torn last line."""
        lines = self._open() if self.f is None else []
        for r in rows:
            if r.status == "ok" and r.names != self.names:
                lines.append({"outputs": list(r.names)})
                self.names = r.names
            lines.append({"index": r.index, "status": r.status, "error": r.error,
                          "warnings": list(r.warnings), "values": list(r.values),
                          "outputs": list(r.outputs)})
        self.f.write("".join(json.dumps(x, allow_nan=False) + "\n" for x in lines).encode())
        self.f.flush()
        os.fsync(self.f.fileno())
        self.written += len(rows)

    def close(self) -> None:
        if self.f is not None:
            self.f.close()


# ---- checking a line ---------------------------------------------------------------------------

class _Damaged(CampaignError):
    pass


def _damaged(path: Path, n: int, what: str) -> _Damaged:
    return _Damaged(f"{path}:{n}: {what}; the manifest is damaged or was edited: restore it, or "
                    "start the campaign again in a new folder (--out)")


def _finite_list(x: Any, n: int | None) -> bool:
    """A list of n finite numbers (JSON's: float or int, not true/false)."""
    return (isinstance(x, list) and (n is None or len(x) == n)
            and all(type(v) is float or type(v) is int for v in x)
            and all(map(math.isfinite, x)))


def _kind(obj: Any, path: Path, n: int) -> str:
    """'session', 'outputs' or 'record' (checked for its keys), else a _Damaged error."""
    if not isinstance(obj, dict):
        raise _damaged(path, n, f"a JSON {type(obj).__name__}, not a record: expected "
                                + _RECORD_FORM)
    if set(obj) == {"session", "span"}:
        if not (isinstance(obj["span"], int) and obj["span"] >= 1):
            raise _damaged(path, n, f"span = {obj['span']!r}: expected a whole number >= 1")
        return "session"
    if set(obj) == {"outputs"}:
        if not (isinstance(obj["outputs"], list)
                and all(isinstance(x, str) for x in obj["outputs"])):
            raise _damaged(path, n, "an outputs line without a list of names")
        return "outputs"
    missing = [k for k in _RECORD_KEYS if k not in obj]
    extra = [k for k in obj if k not in _RECORD_KEYS]
    if missing or extra:
        what = (f"a record without {', '.join(missing)}" if missing else
                f"a record with the unknown field(s) {', '.join(extra)}")
        raise _damaged(path, n, f"{what}: expected {_RECORD_FORM}")
    return "record"


def _row(obj: dict, names: tuple[str, ...], camp: Campaign, path: Path, n: int,
         check_values: bool) -> Row:
    """A record's Row, every field checked as a fresh run's would be."""
    i, status = obj["index"], obj["status"]
    if not (isinstance(i, int) and not isinstance(i, bool) and 0 <= i < camp.runs):
        raise _damaged(path, n, f"index = {i!r}: expected a run index in [0, {camp.runs})")
    if status not in ("ok", "error") or not isinstance(obj["error"], str):
        raise _damaged(path, n, f"run {i}: status = {status!r}, error = {obj['error']!r}: "
                                'expected status "ok" or "error" and an error text')
    w = obj["warnings"]
    if not (isinstance(w, list) and all(isinstance(x, str) for x in w)):
        raise _damaged(path, n, f"run {i}: warnings = {w!r}: expected a list of texts")
    if not _finite_list(obj["values"], len(camp.columns)):
        raise _damaged(path, n, f"run {i}: values = {obj['values']!r}: expected "
                                f"{len(camp.columns)} finite numbers ({', '.join(camp.columns)})")
    outputs = obj["outputs"]
    expected = len(names) if status == "ok" else 0
    if not _finite_list(outputs, expected):
        raise _damaged(path, n, f"run {i}: outputs of {status!r} run are not {expected} finite "
                                "numbers (one per name of the last outputs line)")
    values = tuple(float(x) for x in obj["values"])
    if check_values and values != tuple(camp.values(i).values()):
        raise _damaged(path, n, f"run {i}: values {list(values)} are not what seed "
                                f"{camp.seed} draws for run {i}")
    return Row(i, status, obj["error"], tuple(w), values, names if status == "ok" else (),
               tuple(float(x) for x in outputs))


def _check_header(obj: Any, path: Path, camp: Campaign) -> None:
    if not isinstance(obj, dict) or set(obj) != {"campaign", "runs", "settings", "inputs"}:
        raise _damaged(path, 1, 'not a manifest header: expected {"campaign": FINGERPRINT, '
                                '"runs": N, "settings": DIGEST, "inputs": {PATH: SHA256, ...}}')
    if obj["campaign"] == camp.fingerprint():
        return
    same = obj["settings"] == camp.settings_digest() and isinstance(obj["inputs"], dict)
    changed = camp.changed_inputs(obj["inputs"]) if same else []
    if changed:
        raise CampaignError(f"{path}:1: the campaign's input files changed since it was "
                            f"started: {'; '.join(changed)}: a resume would mix runs of "
                            "different inputs: restore them, or choose a new --out")
    raise CampaignError(f"{path}:1: written by a different campaign (fingerprint "
                        f"{obj['campaign']!r}, this one is {camp.fingerprint()!r}): resume "
                        "only the campaign that wrote it, or choose a new --out")


# ---- reading -----------------------------------------------------------------------------------

def check_manifest_path(path: Path) -> None:
    """A manifest must be a regular file (not a link, a device, a FIFO or a folder)."""
    if path.is_symlink():
        raise CampaignError(f"{path}: the manifest is a symbolic link (to "
                            f"{os.readlink(path)!r}), not the file gimbalkit mc writes: a "
                            "campaign never reads or writes its record through a link; remove "
                            "it, or choose a new --out")
    if path.exists() and not path.is_file():
        kind = "a folder" if path.is_dir() else "not a regular file (a FIFO, socket or device)"
        raise CampaignError(f"{path}: the manifest is {kind}: expected the regular file "
                            "gimbalkit mc writes; remove it, or choose a new --out")


@dataclass
class _Segment:
    start: int  #: byte offset of its first line after the session line
    end: int  #: byte offset after its last line
    line: int  #: line number of its first line
    span: int


@dataclass
class ManifestScan:
    """What a manifest holds: its sessions and how many runs they recorded."""

    path: Path
    segments: list[_Segment] = field(default_factory=list)
    done: int = 0
    sessions: int = 0  #: the next session's number


def _lines(path: Path, start: int, end: int, line: int) -> Iterator[tuple[int, bytes]]:
    with open(path, "rb") as f:
        f.seek(start)
        pos = start
        for raw in f:
            if pos >= end:
                return
            pos += len(raw)
            yield line, raw
            line += 1


def _cut_torn_tail(path: Path) -> int:
    """Cut a torn last line (no newline, or not JSON: a crash mid-write) so that run is redone;
    returns the file's length afterwards."""
    size = path.stat().st_size
    if size == 0:
        return 0
    with open(path, "r+b") as f:
        tail_from = max(0, size - kMaxLineBytes)
        f.seek(tail_from)
        tail = f.read()
        ended = tail.endswith(b"\n")
        start = tail.rfind(b"\n", 0, len(tail) - 1 if ended else len(tail)) + 1
        if start == 0 and tail_from > 0:
            raise _damaged(path, 0, f"its last line is longer than {kMaxLineBytes} bytes")
        try:
            if ended:
                _loads(tail[start:])
                return size
        except ValueError:
            pass
        cut = tail_from + start
        f.truncate(cut)
        f.flush()
        os.fsync(f.fileno())
    return cut


def scan_manifest(path: Path, camp: Campaign) -> ManifestScan:
    """Check every line of a manifest (its header against the campaign, each record as a fresh
    run's would be, the order each session guarantees), cut a torn last line; the sessions."""
    check_manifest_path(path)
    scan = ManifestScan(path)
    if not path.exists():
        return scan
    size = _cut_torn_tail(path)
    seg = None
    pos = 0
    for n, raw in _lines(path, 0, size, 1):
        pos += len(raw)
        try:
            obj = _loads(raw)
        except ValueError as exc:
            raise _damaged(path, n, f"not a JSON line ({exc})") from None
        if n == 1:
            _check_header(obj, path, camp)
            continue
        if _kind(obj, path, n) == "session":
            seg = _Segment(pos, pos, n + 1, obj["span"])
            scan.segments.append(seg)
            continue
        if seg is None:
            raise _damaged(path, n, "a line before the first session line")
        seg.end = pos
    for _ in ordered_rows(scan, camp, check_values=True):
        scan.done += 1
    scan.sessions = len(scan.segments)
    return scan


def _session_rows(path: Path, seg: _Segment, camp: Campaign, check_values: bool
                  ) -> Iterator[tuple[int, int, Row]]:
    """One session's rows in index order: (index, line, row)."""
    heap: list[tuple[int, int, Row]] = []
    names: tuple[str, ...] = ()
    last = -1
    for n, raw in _lines(path, seg.start, seg.end, seg.line):
        obj = _loads(raw)
        if _kind(obj, path, n) == "outputs":
            names = tuple(obj["outputs"])
            continue
        r = _row(obj, names, camp, path, n, check_values)
        if r.index <= last:
            raise _damaged(path, n, f"run {r.index} is out of the order its session (line "
                                    f"{seg.line - 1}, span {seg.span}) guarantees")
        heapq.heappush(heap, (r.index, n, r))
        while heap and heap[0][0] <= r.index - seg.span:
            last = heap[0][0]
            yield heapq.heappop(heap)
    while heap:
        yield heapq.heappop(heap)


def ordered_rows(scan: ManifestScan, camp: Campaign, check_values: bool = False
                 ) -> Iterator[Row]:
    """Every recorded run in index order (the sessions merged); a run recorded twice is an
    error naming both lines."""
    streams = [_session_rows(scan.path, s, camp, check_values) for s in scan.segments]
    prev: tuple[int, int] | None = None
    for i, n, r in heapq.merge(*streams, key=lambda t: (t[0], t[1])):
        if prev is not None and prev[0] == i:
            raise _damaged(scan.path, n, f"run {i} is recorded twice (also at line {prev[1]})")
        prev = (i, n)
        yield r
