"""`sms-mj recommend`: the setting with the lowest modified risk that never bottoms."""
from __future__ import annotations

from pathlib import Path

from sms_mj.cli._common import _emit


def register(sub):
    rc = sub.add_parser("recommend", help="the setting that minimises the modified risk without bottoming")
    rc.add_argument("file", type=Path, help="sweep file (run, or resumed, into --out)")
    rc.add_argument("--out", type=Path, required=True)
    rc.add_argument("--param", required=True, help="the swept setting to choose (e.g. the gas pressure setting)")
    rc.add_argument("--workers", type=int)
    rc.add_argument("--json", action="store_true")
    rc.set_defaults(func=run)


def run(a):
    from sms_mj import sweep

    spec = sweep.load(a.file)
    s = sweep.run_sweep(spec, a.out, workers=a.workers, progress=not a.json)
    recs = sweep.recommend(spec, s, a.param)
    out = {"sweep": spec["source"], "param": a.param, "recommendations": recs}
    lines = []
    for r in recs:
        where = ", ".join(f"{k.split('_', 1)[1]}={v}" for k, v in r.items() if k.startswith(("param_", "sea_")))
        if r["setting"] is None:
            lines.append(f"{where}: no setting avoids bottoming")
        else:
            m = r["risk_margin"]
            lines.append(f"{where}: {a.param} = {r['setting']} (R_mod {r['R_modified']:.3f}, P {100 * r['probability_modified']:.1f} %"
                         + (f", margin ΔR {m:.3f})" if m is not None else ")"))
    _emit(a, out, "\n".join(lines))
