"""All injury and exposure metrics of one seat record, as the ``sms-mj metrics`` JSON."""
from __future__ import annotations

from sms_mj import G
from sms_mj.errors import InputError
from sms_mj.injury import dri as dri_mod
from sms_mj.injury.iso2631_1 import health_metrics
from sms_mj.injury.iso2631_5 import Exposure, iso2631_5_2004, iso2631_5_2018
from sms_mj.injury.shock import find_impacts, peak_and_time, transmissibility_factor


def seat_metrics(record, exposure=None, *, iso2631_5="2004", windows=None, deck_peak=None, deck_impact_peaks=None):
    """Compute every metric of the injury issue on ``record``.

    record: :class:`~sms_mj.injury.records.SeatRecord` (m/s², kinematic).
    exposure: :class:`Exposure` (default: the case study's).  iso2631_5: ``"2004"`` or
    ``"2018"``.  windows: list of (i0, i1) impact windows (default: found from az).
    deck_peak: peak deck acceleration (m/s²) for the transmissibility factor;
    deck_impact_peaks: the same per impact window.
    Returns (metrics dict, lumbar responses (t, dict)).  Accelerations in the dict are
    labelled: ``*_g`` in g, everything else SI.
    """
    exposure = exposure or Exposure()
    if iso2631_5 not in ("2004", "2018"):
        raise InputError(f"iso2631_5 {iso2631_5!r}: accepted 2004 or 2018")
    if "az" not in record.channels:
        raise InputError(f"{record.label}: the vertical channel az is required (DRI, ISO 2631-5)")
    az = record.channels["az"]
    if windows is None:
        windows = find_impacts(az, record.fs)
    peak, t_peak = peak_and_time(az, record.t)
    impacts = []
    dri = dri_mod.dynamic_response_index(az, record.dt, windows=windows)
    for k, (i0, i1) in enumerate(windows):
        p, tp = peak_and_time(az[i0:i1], record.t[i0:i1])
        d_peak = deck_impact_peaks[k] if deck_impact_peaks is not None else None
        impacts.append({"t_start": float(record.t[i0]), "t_end": float(record.t[i1 - 1]),
                        "peak_g": p / G, "time_of_peak_s": tp,
                        "transmissibility": transmissibility_factor(p, d_peak),
                        "dri": dri["per_impact"][k]})
    prob = dri_mod.dri_injury_probability(dri["max"])
    cdrr, _ = dri_mod.combined_dynamic_response_ratio(record)
    irc = dri_mod.injury_risk_criterion(record)
    iso1 = health_metrics(record, hours_per_day=exposure.hours_per_day)
    if iso2631_5 == "2004":
        iso5, lumbar = iso2631_5_2004(record, exposure)
    else:
        iso5, lumbar = iso2631_5_2018(record, exposure)
    out = {
        "peak_g": peak / G,
        "time_of_peak_s": t_peak,
        "transmissibility": transmissibility_factor(peak, deck_peak),
        "impacts": impacts,
        "dri": {"max": dri["max"], "per_impact": dri["per_impact"],
                "injury_probability": prob, "risk": dri_mod.dri_risk(dri["max"])},
        "cdrr": cdrr,
        "irc": irc,
        "iso2631_1": iso1,
        "iso2631_5": iso5,
        "exposure": {"age": exposure.age, "sex": exposure.sex, "hours_per_day": exposure.hours_per_day,
                     "days_per_year": exposure.days_per_year, "years": exposure.years},
        "record": {"fs_hz": record.fs, "duration_s": record.duration, "axes": sorted(record.channels)},
    }
    return out, lumbar


def summary_text(m):
    """Human-readable lines for the metrics dict."""
    i1, i5 = m["iso2631_1"], m["iso2631_5"]
    lines = [
        f"peak {m['peak_g']:.3f} g at {m['time_of_peak_s']:.3f} s, {len(m['impacts'])} impacts",
        "DRI max {:.2f}, per impact {}".format(m["dri"]["max"], ", ".join(f"{v:.2f}" for v in m["dri"]["per_impact"])),
        f"CDRR {m['cdrr']:.3f}; IRC {m['irc']['value']:.3f} ({m['irc']['risk_level']})",
        "ISO 2631-1: " + "; ".join(f"{ax}: aw {i1[ax]['aw']:.3f} m/s², CF {i1[ax]['crest_factor']:.1f}, "
                                     f"MTVV {i1[ax]['mtvv']:.3f} m/s², VDV {i1[ax]['vdv']:.3f} m/s^1.75"
                                     for ax in ("x", "y", "z") if ax in i1),
        f"  A(8) {i1['a8']:.3f} m/s², daily VDV {i1['vdv_daily']:.3f} m/s^1.75, EU action exceeded "
        f"{i1['eu_action_exceeded']}, limit exceeded {i1['eu_limit_exceeded']}",
        f"{i5['method']}: Dz {i5['Dz']:.3f} m/s², Sed {i5['Sed_MPa']:.3f} MPa, R {i5['R']:.3f} ({i5['risk_band']})",
    ]
    if i5.get("R_modified") is not None:
        lo, hi = i5["probability_modified_bounds"]
        lines.append(f"  modified ({i5['sex']}): R {i5['R_modified']:.3f}, probability "
                     f"{100 * i5['probability_modified']:.1f} % (95 %: {100 * lo:.1f}–{100 * hi:.1f} %)")
    elif i5.get("probability") is not None:
        lines.append(f"  probability ({i5['sex']}) {100 * i5['probability']:.1f} %")
    return "\n".join(lines)
