"""The campaign's table, ``runs.parquet``, written as the runs finish: rows in index order, a row
group per ``kGroupRows`` consecutive indices (so the file does not depend on the order the runs
finished in), into a temporary file that becomes ``runs.parquet`` only when every run is in.

Columns: ``index``, ``status``, ``error``, ``warnings`` (a list of texts), every dispersed value
(its dotted key), then the outputs by name in the order they first appear (index order): a failed
run's outputs are null, never NaN. The writer fixes the output columns with its first row group;
should a later run have outputs the first group's runs did not, the table is rebuilt from the
manifest at the end (:func:`output_names` gives the union), so the columns are a function of the
runs alone.
"""
from __future__ import annotations

from pathlib import Path
from typing import Iterable

from .mc_manifest import Row

__all__ = ["TableWriter", "output_names", "kGroupRows"]

kGroupRows = 8192  # runs per row group (memory: this many rows are held before writing)


def output_names(rows: Iterable[Row]) -> tuple[str, ...]:
    """Every output name of the rows, in order of first appearance."""
    seen: dict[str, None] = {}
    last: tuple[str, ...] | None = None
    for r in rows:
        if r.names is not last:  # rows of one session share one tuple
            seen.update(dict.fromkeys(r.names))
            last = r.names
    return tuple(seen)


class TableWriter:
    """Rows in index order into a Parquet file, a row group at a time."""

    def __init__(self, path: Path, value_columns: tuple[str, ...],
                 names: tuple[str, ...] | None = None, group_rows: int | None = None) -> None:
        self.path, self.values, self.names = path, value_columns, names
        self.group_rows = group_rows or kGroupRows
        self.pending: list[Row] = []
        self.next = 0
        self.complete = True  #: False: a row had outputs the columns lack (rebuild the table)
        self.writer = None

    def add(self, row: Row) -> None:
        if row.index != self.next:
            raise RuntimeError(f"internal error: table row {row.index} written at {self.next}")
        self.pending.append(row)
        self.next += 1
        if self.next % self.group_rows == 0:
            self._flush()

    def _arrow(self, rows: list[Row]):
        import pyarrow as pa

        cols = {"index": pa.array([r.index for r in rows], pa.int64()),
                "status": pa.array([r.status for r in rows], pa.string()),
                "error": pa.array([r.error for r in rows], pa.string()),
                "warnings": pa.array([list(r.warnings) for r in rows], pa.list_(pa.string()))}
        for k, name in enumerate(self.values):
            cols[name] = pa.array([r.values[k] for r in rows], pa.float64())
        for name, column in zip(self.names, self._outputs(rows)):
            cols[name] = pa.array(column, pa.float64())
        return pa.table(cols)

    def _outputs(self, rows: list[Row]) -> list[list[float | None]]:
        """One list per output column, None where a row has no such output."""
        cols: list[list[float | None]] = [[None] * len(rows) for _ in self.names]
        where: dict[tuple[str, ...], list[tuple[int, int]]] = {}
        for k, r in enumerate(rows):
            pairs = where.get(r.names)
            if pairs is None:
                pos = {n: p for p, n in enumerate(r.names)}
                pairs = where[r.names] = [(j, pos[n]) for j, n in enumerate(self.names)
                                          if n in pos]
            for j, p in pairs:
                cols[j][k] = r.outputs[p]
        return cols

    def _flush(self) -> None:
        import pyarrow.parquet as pq

        if not self.pending:
            return
        if self.names is None:
            self.names = output_names(self.pending)
        have = set(self.names)
        if any(not have.issuperset(r.names) for r in self.pending):
            self.complete = False
        table = self._arrow(self.pending)
        if self.writer is None:
            self.writer = pq.ParquetWriter(self.path, table.schema)
        self.writer.write_table(table, row_group_size=len(self.pending))
        self.pending = []

    def close(self) -> bool:
        """Write what is pending and close the file; False when the table must be rebuilt."""
        self._flush()
        if self.writer is not None:
            self.writer.close()
            self.writer = None
        return self.complete

    def abort(self) -> None:
        if self.writer is not None:
            self.writer.close()
            self.writer = None
        self.pending = []
