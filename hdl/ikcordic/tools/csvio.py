"""CSV in and out for the CLI: strict reading with errors that name file, row and column,
and atomic writing (a temporary file renamed into place, so a failure leaves no output)."""

from __future__ import annotations

import csv
import io
import math
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["CsvError", "Table", "read_table", "write_table", "format_number"]


class CsvError(ValueError):
    """Malformed input; the message names the file, the row (file line) and the column."""

    def __init__(self, source: str, row: int | None, column: str | None, message: str):
        where = source + (f": row {row}" if row is not None else "")
        where += f", column {column!r}" if column is not None else ""
        super().__init__(f"{where}: {message}")


@dataclass
class Table:
    source: str
    header: list[str]
    rows: list[list[str]]
    lines: list[int]  # file line of each row (the header is line 1), for messages

    def column_index(self, name: str) -> int | None:
        return self.header.index(name) if name in self.header else None

    def numbers(self, names, *, allow_empty_rows: bool = False, finite: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """The named columns as an (N, len(names)) float array.

        With ``allow_empty_rows`` a row whose cells of these columns are all empty is allowed
        and reported in the returned mask (True = the row had values); partly empty rows are
        always an error. With ``finite``, nan/inf cells are an error too (otherwise they are
        read as numbers, and the IK gives such a pose the status ``invalid``).
        """
        idx = [self.header.index(n) for n in names]
        out = np.zeros((len(self.rows), len(names)))
        present = np.ones(len(self.rows), bool)
        for r, (row, line) in enumerate(zip(self.rows, self.lines)):
            cells = [row[i].strip() for i in idx]
            if allow_empty_rows and not any(cells):
                present[r] = False
                continue
            for c, (cell, name) in enumerate(zip(cells, names)):
                if cell == "":
                    raise CsvError(self.source, line, name, "empty cell, a number is needed")
                try:
                    out[r, c] = float(cell)
                except ValueError:
                    raise CsvError(self.source, line, name, f"{cell!r} is not a number") from None
                if finite and not math.isfinite(out[r, c]):
                    raise CsvError(self.source, line, name, f"{cell!r} is not a finite number")
        return out, present


def read_table(path: str, required=(), optional_groups=()) -> Table:
    """Read a CSV with a header. ``required``: columns that must be there. ``optional_groups``:
    tuples of columns that must be all present or all absent (such as q1..q6)."""
    source = "<stdin>" if path == "-" else str(path)
    try:
        if path == "-":
            text = sys.stdin.read()
        else:
            with open(path, newline="", encoding="utf-8") as f:
                text = f.read()
    except FileNotFoundError:
        raise CsvError(source, None, None, "no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise CsvError(source, None, None, f"cannot read: {e}") from None
    # Each record with the file line it starts on (a quoted cell may span lines).
    numbered = []
    try:
        reader = csv.reader(io.StringIO(text, newline=""), strict=True)
        start = 1
        for rec in reader:
            if any(c.strip() for c in rec):
                numbered.append((rec, start))
            start = reader.line_num + 1
    except csv.Error as e:
        raise CsvError(source, start, None, f"not valid CSV: {e}") from None
    if not numbered:
        raise CsvError(source, None, None, "empty file: a header row is needed")
    (header, _), body = numbered[0], numbered[1:]
    header = [h.strip() for h in header]
    seen = set()
    for h in header:
        if h == "":
            raise CsvError(source, 1, None, "header has an empty column name")
        if h in seen:
            raise CsvError(source, 1, h, "column appears twice in the header")
        seen.add(h)
    for col in required:
        if col not in seen:
            raise CsvError(source, 1, col, f"missing column (needed: {','.join(required)})")
    for group in optional_groups:
        have = [c for c in group if c in seen]
        if have and len(have) != len(group):
            missing = [c for c in group if c not in seen]
            raise CsvError(source, 1, missing[0],
                           f"missing column: give all of {','.join(group)} or none")
    rows, row_lines = [], []
    for rec, ln in body:
        if len(rec) != len(header):
            raise CsvError(source, ln, None,
                           f"has {len(rec)} cells but the header has {len(header)} columns")
        rows.append(rec)
        row_lines.append(ln)
    return Table(source, header, rows, row_lines)


def format_number(x: float) -> str:
    """Shortest text that reads back as the same float; empty for NaN (no value)."""
    x = float(x)
    if math.isnan(x):
        return ""
    return repr(x) if math.isfinite(x) else ("inf" if x > 0 else "-inf")


def _file_mode(target: Path) -> int:
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0o022)
        os.umask(umask)
        return 0o666 & ~umask


def write_table(path: str | None, header: list[str], rows: list[list[str]]) -> None:
    """Write the table to ``path`` atomically, or to stdout for ``None``/``-``."""
    buf = io.StringIO(newline="")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    text = buf.getvalue()
    if path in (None, "-"):
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    target = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp",
                                   dir=target.parent if str(target.parent) else ".")
    except OSError as e:   # name the file asked for, not the temporary one
        raise OSError(e.errno, e.strerror, str(target)) from None
    try:
        # mkstemp makes the file 0600; give it the mode a plain open() would have given it
        # (the existing file's, or 0666 less the umask).
        os.chmod(fd, _file_mode(target))
        with os.fdopen(fd, "w", newline="", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
