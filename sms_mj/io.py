"""File input and output: deck records (CSV) and atomic writes."""
from __future__ import annotations

import csv
import json
import os
from pathlib import Path

import numpy as np

from . import G
from .deck import CHANNELS, DeckExcitation
from .errors import InputError


def read_record(path, *, units="si"):
    """Read a deck record CSV: header line, column ``t`` (s) and any of ``ax``, ``az``
    (m/s², or g with ``units="g"``), ``pitch_acc`` (rad/s², never scaled).

    Returns a :class:`DeckExcitation`.  Raises :class:`InputError` naming the file, line and
    column for unknown columns, non-numbers, NaN/inf and non-increasing time.
    """
    path = Path(path)
    if units not in ("si", "g"):
        raise InputError(f"--units {units!r}: accepted 'si' or 'g'")
    if not path.is_file():
        raise InputError(f"record {path}: no such file")
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    if not rows:
        raise InputError(f"record {path}: empty file (expected a header line with t and any of {CHANNELS})")
    header = [h.strip() for h in rows[0]]
    unknown = [h for h in header if h not in ("t",) + CHANNELS]
    if unknown:
        raise InputError(f"record {path}, line 1: unknown column {unknown[0]!r}; accepted t, {', '.join(CHANNELS)}")
    if "t" not in header:
        raise InputError(f"record {path}, line 1: no time column 't'")
    if len(set(header)) != len(header):
        raise InputError(f"record {path}, line 1: repeated column in {header}")
    data = []
    for ln, row in enumerate(rows[1:], start=2):
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise InputError(f"record {path}, line {ln}: {len(row)} values, the header has {len(header)}")
        vals = []
        for name, c in zip(header, row):
            try:
                v = float(c)
            except ValueError:
                raise InputError(f"record {path}, line {ln}, column {name}: {c!r} is not a number") from None
            if not np.isfinite(v):
                raise InputError(f"record {path}, line {ln}, column {name}: {c.strip()} is not finite")
            vals.append(v)
        if data and vals[header.index("t")] <= data[-1][header.index("t")]:
            raise InputError(f"record {path}, line {ln}: time {vals[header.index('t')]!r} is not after the previous line's")
        data.append(vals)
    if len(data) < 2:
        raise InputError(f"record {path}: needs at least two samples")
    arr = np.array(data)
    cols = {name: arr[:, i] for i, name in enumerate(header)}
    scale = G if units == "g" else 1.0
    kw = {c: cols[c] * (scale if c != "pitch_acc" else 1.0) for c in CHANNELS if c in cols}
    return DeckExcitation(t=cols["t"], label=path.stem, **kw)


def atomic_write(path, write):
    """Call ``write(tmp_path)`` and rename the result to ``path`` (no partial file left)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def write_json(path, obj):
    return atomic_write(path, lambda p: p.write_text(json.dumps(obj, indent=2, default=_jsonable)))


def write_csv(path, header, columns):
    """Columns: sequence of 1-D arrays of equal length."""
    def w(p):
        with p.open("w", newline="") as fh:
            wr = csv.writer(fh)
            wr.writerow(header)
            for row in zip(*columns):
                wr.writerow([f"{v:.10g}" if isinstance(v, (float, np.floating)) else v for v in row])
    return atomic_write(path, w)


def _jsonable(o):
    if isinstance(o, (np.floating,)):
        return float(o)
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o))
