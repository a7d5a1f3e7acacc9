"""Half-sine validity study: plumbing checks with records whose answer is known."""
import numpy as np
import pytest

from sms_mj import G
from sms_mj.studies import halfsine as validity
from sms_mj.waves.pulses import composite_pulse


def test_record_that_is_a_composite_pulse_is_reproduced():
    """If the record *is* a composite pulse, the study's composite input equals it: the
    composite closes the half-sine's gap completely and the cut-off record is the half-sine."""
    t = np.arange(0, 4.0, 1e-3)
    az, _ = composite_pulse(t, peak=3 * G, duration=0.2, a_lift=0.6 * G, t_lift=0.4, ff_fraction=1.0, t_ff=0.5,
                            start=1.5)
    out = validity.study(t, az, fn_hz=(2.0,))
    (row,) = out["rows"]
    assert abs(row["halfsine_vs_cutoff"]["peak_error_pct"]) < 0.2
    assert row["composite_gap_closure"] == pytest.approx(1.0, abs=0.02)
    assert abs(row["halfsine_vs_record_min_length_m"]) > 1e-3  # the half-sine alone misses the free fall and lift


def test_synthetic_record_study_runs():
    t, az = validity.synthetic_knrm_record()
    out = validity.study(t, az, fn_hz=(2.0,))
    assert [round(i["peak_g"], 3) for i in out["impacts"]] == [2.257, 1.831, 2.291]
    assert len(out["rows"]) == 3
    for r in out["rows"]:
        assert set(r["inputs"]) == {"record", "cutoff", "halfsine", "composite"}
