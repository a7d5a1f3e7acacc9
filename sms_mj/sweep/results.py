"""Gathering a sweep's results: ``impacts.parquet``, ``runs.parquet``, the summary table (per
design point) and ``summary.json``; the recommendation of a setting."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sms_mj.errors import InputError
from sms_mj.io import atomic_write


def gather(spec, out, wall, ran, n_imp):
    """Gather the rows of every run of ``spec`` in ``out``; write and return the summary."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from sms_mj.sweep.plots import plots

    out = Path(out)
    runs = [json.loads((out / "runs" / f"run-{r['run']:05d}.json").read_text()) for r in spec["runs"]]
    tables = [pq.read_table(out / "runs" / f"run-{r['run']:05d}.parquet") for r in spec["runs"]]
    tables = [t for t in tables if t.num_rows]
    impacts = pa.concat_tables(tables) if tables else pa.table({"run": pa.array([], pa.int64())})
    atomic_write(out / "impacts.parquet", lambda p: pq.write_table(impacts, p))
    runs_table = pa.Table.from_pylist(runs)
    atomic_write(out / "runs.parquet", lambda p: pq.write_table(runs_table, p))
    summary = {"sweep": spec["source"], "model": spec["model"], "runs": len(runs), "impacts": int(impacts.num_rows),
               "simulated_s": float(sum(r.get("simulated_s", 0.0) for r in runs)),
               "runs_this_call": ran, "impacts_this_call": n_imp, "wall_s": wall,
               "impacts_per_s": n_imp / wall if wall > 0 and n_imp else 0.0,
               "warnings": sorted({w for r in runs for w in r.get("warnings", [])}),
               "table": table(runs), "plots": plots(runs, impacts, out)}
    text = json.dumps(summary, indent=2)
    atomic_write(out / "summary.json", lambda p: p.write_text(text))
    return summary


def recommend(spec, summary, param):
    """Per group of the other parameters and the sea state: the value of ``param`` with the
    lowest mean modified risk among those whose impacts never bottomed, and the margin (the
    risk of the next such value minus the best, and the best value's bottoming-free spread)."""
    key = f"param_{param}"
    tbl = summary["table"]
    if not tbl or key not in tbl[0]:
        raise InputError(f"param {param!r}: not a swept parameter of {spec['source']}; "
                         f"swept: {', '.join(k[6:] for k in (tbl[0] if tbl else {}) if k.startswith('param_'))}")
    others = [k for k in tbl[0] if (k.startswith("param_") and k != key) or k.startswith("sea_")]
    groups = {}
    for r in tbl:
        groups.setdefault(tuple(r.get(k) for k in others), []).append(r)
    out = []
    for g, rows in groups.items():
        ok = sorted((r for r in rows if r["bottoming_rate"] == 0 and r.get("R_modified") is not None),
                    key=lambda r: r["R_modified"])
        rec = {**dict(zip(others, g))}
        if not ok:
            rec.update({"setting": None, "reason": "every setting bottomed"})
        else:
            best = ok[0]
            rec.update({"setting": best[key], "R_modified": best["R_modified"],
                        "probability_modified": best["probability_modified"],
                        "risk_margin": (ok[1]["R_modified"] - best["R_modified"]) if len(ok) > 1 else None,
                        "bottoming_free_settings": [r[key] for r in ok]})
        out.append(rec)
    return out


def table(runs):
    """Mean of the run metrics per design point (parameters and sea state)."""
    keys = sorted({k for r in runs for k in r if k.startswith(("param_", "sea_"))})
    groups = {}
    for r in runs:
        groups.setdefault(tuple(r.get(k) for k in keys), []).append(r)
    rows = []
    for key, rs in groups.items():
        row = dict(zip(keys, key))
        for m in ("impacts", "max_seat_peak_g", "bottoming_rate", "R", "R_modified", "probability_modified"):
            vals = [r[m] for r in rs if r.get(m) is not None]
            row[m] = float(np.mean(vals)) if vals else None
        row["runs"] = len(rs)
        rows.append(row)
    return rows
