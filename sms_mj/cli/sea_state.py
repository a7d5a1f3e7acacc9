"""`sms-mj sea-state`: a seeded synthetic impact sequence and deck record."""
from __future__ import annotations

from sms_mj import G
from sms_mj.cli._common import _common, _emit
from sms_mj.errors import InputError


def register(sub):
    ss = sub.add_parser("sea-state", help="seeded synthetic impact sequence and deck record (Savitsky & Brown)")
    ss.add_argument("--craft", default="frisc", help="frisc (default) or knrm")
    ss.add_argument("--speed-kn", type=float, required=True)
    ss.add_argument("--hs-m", type=float, required=True, help="significant wave height H1/3, m")
    ss.add_argument("--tp-s", type=float, help="modal period, s (default 4√Hs + 2)")
    ss.add_argument("--heading-deg", type=float, default=180.0, help="wave heading, 180 = head seas")
    ss.add_argument("--p-slam", type=float, default=0.5, help="probability of a slam per encounter")
    ss.add_argument("--spectrum", choices=("pm", "jonswap"), default="pm")
    ss.add_argument("--duration-s", type=float, required=True)
    ss.add_argument("--seed", type=int, required=True)
    ss.add_argument("--format", choices=("csv", "parquet"), default="csv",
                    help="deck record file under --out: deck.csv (default) or deck.parquet (t s, az m/s²)")
    _common(ss)
    ss.set_defaults(func=run)


def run(a):
    from sms_mj.io import write_csv, write_json
    from sms_mj.waves import seastate

    if a.craft not in seastate.CRAFTS:
        raise InputError(f"--craft {a.craft!r}: accepted {', '.join(seastate.CRAFTS)}")
    if a.duration_s > 86400:
        raise InputError(f"--duration-s {a.duration_s}: accepted up to 86400 s")
    if a.tp_s is not None and a.tp_s <= 0:
        raise InputError(f"--tp-s {a.tp_s}: accepted > 0")
    times, peaks, durations, st = seastate.impact_sequence(
        seastate.CRAFTS[a.craft], speed_kn=a.speed_kn, hs_m=a.hs_m, tp_s=a.tp_s, duration_s=a.duration_s,
        seed=a.seed, heading_deg=a.heading_deg, p_slam=a.p_slam, spectrum=a.spectrum)
    out = dict(st, speed_kn=a.speed_kn, hs_m=a.hs_m, duration_s=a.duration_s, seed=a.seed)
    if a.out:
        t, az = seastate.deck_record(times, peaks, durations, a.duration_s)
        if a.format == "parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq

            from sms_mj.io import atomic_write
            atomic_write(a.out / "deck.parquet", lambda p: pq.write_table(pa.table({"t": t, "az": az}), p))
            rec = a.out / "deck.parquet"
        else:
            write_csv(a.out / "deck.csv", ["t", "az"], [t, az])
            rec = a.out / "deck.csv"
        write_csv(a.out / "impacts.csv", ["t_impact_s", "peak_g", "duration_ms"], [times, peaks / G, durations * 1000])
        write_json(a.out / "sea_state.json", out)
        out["record"] = str(rec)
    text = (f"{a.craft} at {a.speed_kn:g} kn in H1/3 = {a.hs_m:g} m: {st['impacts']} impacts in {a.duration_s:g} s "
            f"({st['impact_rate_per_min']:.1f}/min), mean peak {st['mean_peak_g']:.2f} g, A1/10 {st['a1_10_g']:.2f} g "
            f"(Savitsky–Brown {st['savitsky_brown_a1_10_g']:.2f} g)")
    for w in st["warnings"]:
        text += f"\n  warning: {w}"
    _emit(a, out, text)
