"""Physics accessors on a compiled seat model (named quantities, SI, deck axes)."""
from __future__ import annotations

import mujoco
import numpy as np

from sms_mj.engine import native


class SeatPhysics:
    """Named access to a seat's state.  ``model``: :class:`SeatModel`; ``m``, ``d``: MuJoCo."""

    def __init__(self, model, m, d=None):
        native.install()
        self.model = model
        self.m = m
        self.d = d if d is not None else mujoco.MjData(m)
        self._sensor = {m.sensor(i).name: (m.sensor_adr[i], m.sensor_dim[i]) for i in range(m.nsensor)}
        self.tendon_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, e.name) for e in model.elements]
        self.seat_site_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, model.seat_site)

    def sensor(self, name, data=None):
        adr, dim = self._sensor[name]
        src = self.d.sensordata if data is None else data
        return src[..., adr:adr + dim]

    def sensor_slice(self, name):
        """Column of a scalar sensor in a sensordata row (an int index)."""
        adr, dim = self._sensor[name]
        if dim != 1:
            raise KeyError(f"sensor {name!r} has {dim} components")
        return int(adr)

    def element_lengths(self):
        """Element lengths, m, shape (n_elements,)."""
        return self.d.ten_length[self.tendon_ids].copy()

    def element_rates(self):
        return self.d.ten_velocity[self.tendon_ids].copy()

    def element_forces(self):
        """Element forces, N (positive pushes the ends apart), shape (n_elements,)."""
        L, V = self.element_lengths(), self.element_rates()
        return np.array([float(e.force(L[i], V[i])) for i, e in enumerate(self.model.elements)])

    def seat_position(self):
        return self.d.site_xpos[self.seat_site_id].copy()

    def seat_relative_acceleration(self):
        """Seat acceleration relative to the deck, m/s², deck axes (x, y, z)."""
        return self.sensor("seat_acc").copy()

    def angle(self):
        """θ of the model's angle joint (rad, including its reference offset), or None."""
        if self.model.angle_joint is None:
            return None
        j = self.m.joint(self.model.angle_joint)
        return float(self.d.qpos[j.qposadr[0]]) + self.model.angle_offset

    def apply_loads(self, on=True):
        """Set the model's static loads (``SeatModel.loads``) on ``xfrc_applied``."""
        self.d.xfrc_applied[:] = 0.0
        if on:
            for body, f in self.model.loads.items():
                self.d.xfrc_applied[self.m.body(body).id, :3] = f

    def effective_masses(self):
        """Mass seen along each element, 1/(J M⁻¹ Jᵀ), kg, shape (n_elements,)."""
        mujoco.mj_forward(self.m, self.d)
        J = np.zeros((self.m.ntendon, self.m.nv))
        mujoco.mju_sparse2dense(J, self.d.ten_J, self.m.ten_J_rownnz, self.m.ten_J_rowadr, self.m.ten_J_colind)
        out = []
        for tid in self.tendon_ids:
            x = np.zeros((1, self.m.nv))
            mujoco.mj_solveM(self.m, self.d, x, J[tid:tid + 1])
            inv = float(J[tid] @ x[0])
            out.append(1.0 / inv if inv > 0 else np.inf)
        return np.array(out)

    def seat_acceleration(self, deck_state, rel_pos, rel_vel, rel_acc):
        """Absolute seat acceleration in deck axes, m/s², shape (n, 3).

        a = a_O + Ω̇×r + Ω×(Ω×r) + 2Ω×v + a_rel with Ω = (0, pitch_rate, 0); r, v, a_rel the
        seat site's position, velocity and acceleration relative to the deck (shape (n, 3)).
        """
        return absolute_acceleration(deck_state, rel_pos, rel_vel, rel_acc)


def absolute_acceleration(deck_state, r, v, a_rel):
    om = deck_state["pitch_rate"][:, None]
    al = deck_state["pitch_acc"][:, None]
    Om = np.zeros_like(r)
    Om[:, 1] = om[:, 0]
    Al = np.zeros_like(r)
    Al[:, 1] = al[:, 0]
    aO = np.zeros_like(r)
    aO[:, 0] = deck_state["ax"]
    aO[:, 2] = deck_state["az"]
    return aO + np.cross(Al, r) + np.cross(Om, np.cross(Om, r)) + 2 * np.cross(Om, v) + a_rel
