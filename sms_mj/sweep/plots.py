"""The sweep's plots (PNG): the modified risk and the bottoming rate against the first swept
parameter per sea state, and the exceedance curve of seat peaks per value of it."""
from __future__ import annotations

import numpy as np

from sms_mj.io import atomic_write


def plots(runs, impacts, out):
    """Risk and bottoming rate against the first swept parameter per sea state, and the
    exceedance curve of seat peaks per value of that parameter.  Returns the PNG names."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pkeys = sorted({k for r in runs for k in r if k.startswith("param_")})
    skeys = sorted({k for r in runs for k in r if k.startswith("sea_")})
    if not pkeys or not runs:
        return []
    x = pkeys[0]
    names = []
    from sms_mj.sweep.results import table as summary_table

    table = summary_table(runs)
    for metric, fname, label in (("R_modified", "risk_vs_setting.png", "modified ISO 2631-5 risk factor R"),
                                 ("bottoming_rate", "bottoming_rate.png", "share of impacts that bottom")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for sea in sorted({tuple(r.get(k) for k in skeys) for r in table}, key=str):
            pts = sorted((r[x], r[metric]) for r in table if tuple(r.get(k) for k in skeys) == sea
                         and r.get(metric) is not None)
            if pts:
                ax.plot(*zip(*pts), "o-", label=", ".join(f"{k[4:]}={v}" for k, v in zip(skeys, sea) if k != "sea_craft"))
        ax.set_xlabel(x[6:])
        ax.set_ylabel(label)
        ax.grid(True)
        ax.legend(fontsize=7)
        _save(fig, out / fname)
        names.append(fname)
    if impacts.num_rows:
        by_run = {r["run"]: r.get(x) for r in runs}
        peaks = np.array(impacts.column("seat_peak_g").to_pylist())
        vals = np.array([by_run[r] for r in impacts.column("run").to_pylist()], dtype=object)
        fig, ax = plt.subplots(figsize=(6, 4))
        for v in sorted(set(vals.tolist()), key=str):
            pk = np.sort(peaks[vals == v])[::-1]
            ax.semilogy(pk, np.arange(1, len(pk) + 1) / len(pk), label=f"{x[6:]}={v}")
        ax.set_xlabel("seat peak acceleration [g]")
        ax.set_ylabel("exceedance probability [-]")
        ax.grid(True, which="both")
        ax.legend(fontsize=7)
        _save(fig, out / "exceedance.png")
        names.append("exceedance.png")
    return names


def _save(fig, path):
    import matplotlib.pyplot as plt

    atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)
