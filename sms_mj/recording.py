"""Per-run traces in the rerun viewer (``logs/<name>.rrd`` by default).

Logged entities (timeline ``time``, seconds):
  deck/accel/{ax,az} (m/s²), deck/pitch_acc (rad/s²), seat/accel/{x,z} (m/s², absolute, deck
  axes), seat/accel_g/z (g, for reading), elements/<name>/{length,rate,force} (m, m/s, N),
  events/bottoming (scalar 1 at each hard-zone entry, 0.5 at each transition-zone entry),
  world/bodies (body origins, 3D points), world/tendons/<name> (line per tendon).
The default blueprint puts the 3D view beside the time-series panels.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb


def _blueprint(res):
    series = [rrb.TimeSeriesView(origin="/deck", name="deck"), rrb.TimeSeriesView(origin="/seat", name="seat")]
    series += [rrb.TimeSeriesView(origin=f"/elements/{n}", name=n) for n in res.element_names]
    series.append(rrb.TimeSeriesView(origin="/events", name="bottoming"))
    return rrb.Blueprint(rrb.Horizontal(rrb.Spatial3DView(origin="/world", name="model"), rrb.Vertical(*series),
                                        column_shares=[1, 1]), collapse_panels=True)


def write_recording(res, path, *, tendon_points=None):
    """Write ``res`` (a :class:`sms_mj.engine.simulate.Result`) to ``path`` (.rrd), atomically.

    tendon_points: optional (n, n_elements, 2, 3) end points of each element (m).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    rec = rr.RecordingStream("sms_mj", recording_id=path.stem)
    rec.save(str(tmp), default_blueprint=_blueprint(res))
    times = rr.TimeColumn("time", duration=res.t)

    def scalars(entity, values):
        rec.send_columns(entity, indexes=[times], columns=rr.Scalars.columns(scalars=np.asarray(values, float)))

    scalars("deck/accel/ax", res.deck["ax"])
    scalars("deck/accel/az", res.deck["az"])
    scalars("deck/pitch_acc", res.deck["pitch_acc"])
    scalars("seat/accel/x", res.seat_acc[:, 0])
    scalars("seat/accel/z", res.seat_acc[:, 2])
    scalars("seat/accel_g/z", res.seat_acc[:, 2] / 9.80665)
    for i, name in enumerate(res.element_names):
        scalars(f"elements/{name}/length", res.lengths[:, i])
        scalars(f"elements/{name}/rate", res.rates[:, i])
        scalars(f"elements/{name}/force", res.forces[:, i])
    ev_t = np.array([e["t"] for e in res.events], float)
    if ev_t.size:
        ev_v = np.array([1.0 if e["kind"] == "hard" else 0.5 for e in res.events])
        rec.send_columns("events/bottoming", indexes=[rr.TimeColumn("time", duration=ev_t)],
                         columns=rr.Scalars.columns(scalars=ev_v))
        rec.log("events/bottoming", rr.SeriesPoints(markers="diamond", marker_sizes=6.0), static=True)
    if res.body_pos.shape[0] == res.t.size:
        nb = res.body_pos.shape[1]
        rec.send_columns("world/bodies", indexes=[times],
                         columns=rr.Points3D.columns(positions=res.body_pos.reshape(-1, 3)).partition([nb] * res.t.size))
    if tendon_points is not None:
        for i, name in enumerate(res.element_names):
            strips = tendon_points[:, i]
            rec.send_columns(f"world/tendons/{name}", indexes=[times],
                             columns=rr.LineStrips3D.columns(strips=list(strips)).partition([1] * res.t.size))
    rec.flush()
    rec.disconnect()
    os.replace(tmp, path)
    return path


def tendon_points(model, res):
    """End points of every element over time, shape (n, n_elements, 2, 3), m."""
    import mujoco

    m = model.compile()
    d = mujoco.MjData(m)
    out = np.zeros((res.t.size, len(model.elements), 2, 3))
    ids = [(m.site(e.site_a).id, m.site(e.site_b).id) for e in model.elements]
    for k in range(res.t.size):
        d.qpos[:] = res.qpos[k]
        mujoco.mj_kinematics(m, d)
        for i, (sa, sb) in enumerate(ids):
            out[k, i, 0] = d.site_xpos[sa]
            out[k, i, 1] = d.site_xpos[sb]
    return out
