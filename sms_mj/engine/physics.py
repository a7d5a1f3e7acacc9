"""Physics accessors on a compiled seat model (named quantities, SI, deck axes)."""
from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from sms_mj.engine import passive

if TYPE_CHECKING:
    from sms_mj.models.base import SeatModel


class SeatPhysics:
    """Named access to a seat's state.  ``model``: :class:`SeatModel`; ``m``, ``d``: MuJoCo;
    ``python_passive``: install the Python passive callback (True) or the native one (False);
    None (default) keeps the Python one where a run installed it (:func:`passive.install`)."""

    def __init__(self, model: SeatModel, m: Any, d: Any = None, *, python_passive: bool | None = None) -> None:
        passive.install(python=python_passive)
        self.model = model
        self.m = m
        self.d = d if d is not None else mujoco.MjData(m)
        self._sensor = {m.sensor(i).name: (m.sensor_adr[i], m.sensor_dim[i]) for i in range(m.nsensor)}
        self.tendon_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, e.name) for e in model.elements]
        self.seat_site_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, model.seat_site)

    def sensor(self, name: str, data: np.ndarray | None = None) -> np.ndarray:
        """Sensor ``name``'s columns (..., dim) of ``data`` (sensordata rows; default the current
        ``d.sensordata``), a view."""
        adr, dim = self._sensor[name]
        src = self.d.sensordata if data is None else data
        return src[..., adr:adr + dim]

    def sensor_span(self, name: str) -> tuple[int, int]:
        """(first column, components) of sensor ``name`` in a sensordata row."""
        adr, dim = self._sensor[name]
        return int(adr), int(dim)

    def sensor_slice(self, name: str) -> int:
        """Column of a scalar sensor in a sensordata row (an int index)."""
        adr, dim = self._sensor[name]
        if dim != 1:
            raise KeyError(f"sensor {name!r} has {dim} components")
        return int(adr)

    def element_lengths(self) -> np.ndarray:
        """Element lengths, m, shape (n_elements,)."""
        return self.d.ten_length[self.tendon_ids].copy()

    def element_rates(self) -> np.ndarray:
        """Element length rates, m/s, shape (n_elements,)."""
        return self.d.ten_velocity[self.tendon_ids].copy()

    def element_forces(self) -> np.ndarray:
        """Element forces, N (positive pushes the ends apart), shape (n_elements,)."""
        L, V = self.element_lengths(), self.element_rates()
        return np.array([float(e.force(L[i], V[i])) for i, e in enumerate(self.model.elements)])

    def seat_position(self) -> np.ndarray:
        """The seat site's position, m, deck axes (3,)."""
        return self.d.site_xpos[self.seat_site_id].copy()

    def seat_relative_acceleration(self) -> np.ndarray:
        """Seat acceleration relative to the deck, m/s², deck axes (x, y, z)."""
        return self.sensor("seat_acc").copy()

    def angle(self) -> float | None:
        """θ of the model's angle joint (rad, including its reference offset), or None."""
        if self.model.angle_joint is None:
            return None
        j = self.m.joint(self.model.angle_joint)
        return float(self.d.qpos[j.qposadr[0]]) + self.model.angle_offset

    def apply_loads(self, on: bool = True) -> None:
        """Set the model's static loads (``SeatModel.loads``) on ``xfrc_applied``."""
        self.d.xfrc_applied[:] = 0.0
        if on:
            for body, f in self.model.loads.items():
                self.d.xfrc_applied[self.m.body(body).id, :3] = f

    def effective_masses(self, *, constrained: bool = False) -> np.ndarray:
        """Mass seen along each element, kg, shape (n_elements,): 1/(J M⁻¹ Jᵀ), J the element's
        length Jacobian (1, nv) and M the joint-space mass matrix, at the current state.

        constrained: the mass along the motions the equality constraints (the linkage's
        closures) allow instead, 1/(J N (Nᵀ M N)⁻¹ Nᵀ Jᵀ), N (nv, nv − rank) an orthonormal
        basis of the null space of the equality rows of the constraint Jacobian.  On a
        closed linkage this is the mass that the element's stiffness k actually acts on:
        for one remaining degree of freedom √(k/m) is the linearised mode's frequency
        exactly, where the unconstrained mass (a lower bound, every link free) can be
        two orders of magnitude smaller.  inf where the closures hold the element's length
        fixed (J N = 0) or where it moves nothing."""
        mujoco.mj_forward(self.m, self.d)
        J = np.zeros((self.m.ntendon, self.m.nv))
        mujoco.mju_sparse2dense(J, self.d.ten_J, self.m.ten_J_rownnz, self.m.ten_J_rowadr, self.m.ten_J_colind)
        Je = J[self.tendon_ids]  # (n_elements, nv)
        x = np.zeros_like(Je)
        mujoco.mj_solveM(self.m, self.d, x, Je)
        inv = np.einsum("ij,ij->i", Je, x)  # J M⁻¹ Jᵀ per element
        if constrained:
            from sms_mj.engine.timestep import equality_null_space

            N = equality_null_space(self.m, self.d, forward=False)
            M = np.zeros((self.m.nv, self.m.nv))
            mujoco.mj_fullM(self.m, self.d, M)
            JN = Je @ N  # (n_elements, nv − rank)
            inv_c = np.einsum("ij,ji->i", JN, np.linalg.solve(N.T @ M @ N, JN.T)) if N.shape[1] else np.zeros(len(inv))
            # a length the closures fix (J N = 0 to rounding) moves no mass along the allowed motions
            inv = np.where(inv_c > 1e-12 * inv, inv_c, 0.0)
        with np.errstate(divide="ignore"):
            return np.where(inv > 0, 1.0 / np.where(inv > 0, inv, 1.0), np.inf)

    def seat_acceleration(self, deck_state: Mapping[str, np.ndarray], rel_pos: np.ndarray, rel_vel: np.ndarray,
                          rel_acc: np.ndarray) -> np.ndarray:
        """Absolute seat acceleration in deck axes, m/s², shape (n, 3).

        a = a_O + Ω̇×r + Ω×(Ω×r) + 2Ω×v + a_rel with Ω = (0, pitch_rate, 0); r, v, a_rel the
        seat site's position, velocity and acceleration relative to the deck (shape (n, 3)).
        """
        return absolute_acceleration(deck_state, rel_pos, rel_vel, rel_acc)


def absolute_acceleration(deck_state: Mapping[str, np.ndarray], r: np.ndarray, v: np.ndarray,
                          a_rel: np.ndarray) -> np.ndarray:
    """a = a_O + Ω̇×r + Ω×(Ω×r) + 2Ω×v + a_rel with Ω = (0, ω, 0), Ω̇ = (0, α, 0) (pitch about
    the deck's y axis), written out by component (the cross products' y parts vanish):
    a_x = a_Ox + α r_z − ω² r_x + 2ω v_z + a_rel,x,  a_y = a_rel,y,
    a_z = a_Oz − α r_x − ω² r_z − 2ω v_x + a_rel,z.  Shapes (n, 3), m/s²."""
    om, al = deck_state["pitch_rate"], deck_state["pitch_acc"]
    out = np.empty(np.shape(a_rel))
    out[:, 0] = deck_state["ax"] + al * r[:, 2] - om * (om * r[:, 0]) + 2 * (om * v[:, 2]) + a_rel[:, 0]
    out[:, 1] = a_rel[:, 1]
    out[:, 2] = deck_state["az"] - al * r[:, 0] - om * (om * r[:, 2]) - 2 * (om * v[:, 0]) + a_rel[:, 2]
    return out
