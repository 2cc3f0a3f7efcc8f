"""states.csv written as the run goes: each chunk of rows is checked (every value finite) and
appended with full precision (%.17g, the same text numpy.savetxt writes), so memory does not
grow with the run's length.

What stays in memory: every ``stride``-th row and the last one (``keep_all``: every row), the
running momentum drift over every row, the row count and the file's SHA-256 (without a file
no text is formatted: bytes and sha256 then cover the header only).
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Callable

import numpy as np

__all__ = ["StatesStream", "NonFiniteError"]


class NonFiniteError(FloatingPointError):
    """A recorded value is not finite (names the column and the time)."""


def _max_norm(d: np.ndarray) -> float:
    """Largest row norm of d, scaled so that finite rows near the double range do not overflow
    (a difference of two finite values may itself be inf: then inf is the honest answer)."""
    with np.errstate(over="ignore", invalid="ignore"):
        scale = float(np.max(np.abs(d)))
        if scale == 0.0 or not np.isfinite(scale):
            return scale
        return scale * float(np.max(np.sqrt(np.sum((d / scale) ** 2, axis=1))))


_INF_OK = ("_torque_margin",)


class StatesStream:
    def __init__(self, path: Path | None, names: list[str], *, stride: int = 1) -> None:
        self.names = list(names)
        self.stride = max(1, int(stride))
        self.rows = 0
        self.sha256 = hashlib.sha256()
        self.bytes = 0
        self._fmt = ",".join(["%.17g"] * len(self.names)) + "\n"
        self._kept: list[list[np.ndarray]] = []  # per kept chunk: its kept rows, by column
        self._last: np.ndarray | None = None
        self._last_kept = -1
        self._first: np.ndarray | None = None
        self._cols = {n: i for i, n in enumerate(self.names)}
        #: columns that are +inf where nothing is required (a motor's torque margin)
        self._inf_ok = {i for i, n in enumerate(self.names) if n.endswith(_INF_OK)}
        self.max_drift = {"P_N": 0.0, "H_N": 0.0}
        self._file = open(path, "wb") if path is not None else None
        self.path = path
        self._write((",".join(self.names) + "\n").encode("ascii"))

    def _write(self, data: bytes) -> None:
        self.sha256.update(data)
        self.bytes += len(data)
        if self._file is not None:
            self._file.write(data)

    def add(self, columns: dict[str, np.ndarray],
            on_bad: Callable[[str, float], Exception] | None = None) -> None:
        """Append the rows of `columns` (every name, equal lengths); a non-finite value raises
        on_bad(column, time_s) (default: NonFiniteError) before anything of the chunk is written.
        Column by column: a table of the rows is built only to format a file's text."""
        arrays = [np.asarray(columns[n], dtype=float) for n in self.names]
        rows = arrays[0].shape[0]
        if rows == 0:
            return
        bad = [(int(np.argmin(ok)), c) for c, ok in
               ((c, self._ok(c, a)) for c, a in enumerate(arrays)) if not ok.all()]
        if bad:  # the earliest row's, its first column's
            r, c = min(bad)
            name, t = self.names[c], float(arrays[self._cols["time_s"]][r])
            raise (on_bad(name, t) if on_bad else NonFiniteError(
                f"{name} is not finite at t = {t:.15g} s"))
        if self._first is None:
            self._first = np.array([a[0] for a in arrays])
        for stem in self.max_drift:
            idx = [self._cols[f"{stem}_{i}"] for i in (1, 2, 3)]
            d = np.column_stack([arrays[i] - self._first[i] for i in idx])
            self.max_drift[stem] = max(self.max_drift[stem], _max_norm(d))
        if self._file is not None:  # without a file only the kept rows matter: no text
            fmt = self._fmt
            table = np.column_stack(arrays)
            self._write("".join(fmt % tuple(row) for row in table.tolist()).encode("ascii"))
        first = -self.rows % self.stride  # the chunk's first row of a multiple of stride
        if first < rows:
            self._kept.append(arrays if self.stride == 1 else [a[first::self.stride] for a in arrays])
            self._last_kept = self.rows + first + (rows - 1 - first) // self.stride * self.stride
        self.rows += rows
        self._last = np.array([a[-1] for a in arrays])

    def _ok(self, c: int, a: np.ndarray) -> np.ndarray:
        ok = np.isfinite(a)
        return ok | (a == np.inf) if c in self._inf_ok else ok

    def close(self) -> None:
        """Flush and sync the file (durable before the output folder is renamed into place)."""
        if self._file is not None and not self._file.closed:
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()

    def abort(self) -> None:
        if self._file is not None and not self._file.closed:
            self._file.close()

    def data(self) -> dict[str, np.ndarray]:
        """The kept rows (every stride-th and the last) by column name (one chunk's own arrays,
        not copies)."""
        parts = list(self._kept)
        if self._last is not None and self._last_kept != self.rows - 1:
            parts.append([self._last[i:i + 1] for i in range(len(self.names))])
        if not parts:
            return {n: np.empty(0) for n in self.names}
        if len(parts) == 1:  # one chunk: its own columns
            return dict(zip(self.names, parts[0]))
        return {n: np.concatenate([p[i] for p in parts]) for i, n in enumerate(self.names)}
