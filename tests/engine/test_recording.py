"""A recording read back from the .rrd file holds exactly the simulated arrays."""
import numpy as np
from rerun.chunk import RrdReader

from sms_mj import G
from sms_mj.recording import tendon_points as _tendon_points
from sms_mj.engine.deck import half_sine_deck
from sms_mj.models import build
from sms_mj.recording import write_recording
from sms_mj.engine.simulate import simulate


def read_scalars(path):
    out = {}
    for ch in RrdReader(str(path)).store().stream():
        rb = ch.to_record_batch()
        names = rb.schema.names
        col = [n for n in names if n.endswith("scalars")]
        if not col or "time" not in names:
            continue
        t = np.asarray(rb.column("time").cast("int64"), dtype=float) * 1e-9
        v = np.array([x[0] for x in rb.column(col[0]).to_pylist()])
        e = out.setdefault(ch.entity_path, [[], []])
        e[0].append(t)
        e[1].append(v)
    return {k: (np.concatenate(a), np.concatenate(b)) for k, (a, b) in out.items()}


def test_recording_round_trip(tmp_path):
    model = build("sdof")
    res = simulate(model, half_sine_deck(peak=4 * G, duration=0.2), duration=0.6)
    path = write_recording(res, tmp_path / "sdof.rrd", tendon_points=_tendon_points(model, res))
    got = read_scalars(path)
    for entity, ref in (("/seat/accel/z", res.seat_acc[:, 2]), ("/deck/accel/az", res.deck["az"]),
                        ("/elements/spring/length", res.lengths[:, 0]), ("/elements/damper/force", res.forces[:, 1])):
        t, v = got[entity]
        order = np.argsort(t)
        np.testing.assert_allclose(t[order], res.t, atol=1e-9)
        np.testing.assert_array_equal(v[order], ref)
    summary = RrdReader(str(path)).store().summary()
    assert "/world/bodies" in summary and "/world/tendons/spring" in summary
