"""Which ``mjcb_passive`` a run installs: the native callback, or its Python twin for a short run.

The native callback (:mod:`sms_mj.engine.native`) costs nothing per step, but loading numba
and its cached code costs about 1 s of CPU in a fresh process: more than a short run of a
small model takes in Python.  :func:`python_passive` applies the same forces with the same
kernels, run uncompiled:

* each tendon's law (``tendon_user`` row ``[law_id, p…]``), F along the tendon,
  qfrc += J_tendonᵀ F;
* the deck loading in the deck frame, read from the model's first numeric field (the deck
  block, :mod:`sms_mj.engine.deck`): every body that moves gets the force
  m[g_deck − a_O − Ω̇×r − Ω×(Ω×r) − 2Ω×v] at its centre of mass and the torque
  −[IΩ̇ + I(Ω×ω) + Ω×IΩ + Ω×Iω + ω×IΩ], Ω = (0, pitch rate, 0), mapped to joint space by
  the body's centre-of-mass Jacobians (``mj_jacBodyCom``) where the native callback walks
  ``cdof``: the same forces to rounding (a test compares both).

:func:`choose` is the rule: the Python callback where :data:`MODE` is ``"python"``, or, for
``"auto"``, where numba is not loaded in the process and the run's work (callback calls ×
(tendons + bodies)) is at most :data:`sms_mj._kernels.LIGHT_WORK`.
"""
from __future__ import annotations

import contextlib
import math
import sys
from collections.abc import Iterator
from typing import Any, Literal

import mujoco
import numpy as np

from sms_mj import _kernels
from sms_mj.elements import LAW_BY_ID
from sms_mj.engine import deck as _deck

Mode = Literal["auto", "native", "python"]
#: which callback :func:`install` puts in: "auto" (:func:`choose`), or one of them always (tests)
MODE: Mode = "auto"
STAGES = {"RK4": 4}  # callback calls per step (one for the other integrators)


def choose(m: Any, n_steps: float, integrator: str) -> bool:
    """Whether a run of ``n_steps`` steps of ``m`` takes the Python callback (module docstring)."""
    if MODE != "auto":
        return MODE == "python"
    work = n_steps * STAGES.get(integrator, 1) * (m.ntendon + m.nbody)
    return not _kernels.numba_loaded() and work <= _kernels.LIGHT_WORK


def install(*, python: bool | None = False) -> None:
    """Install the Python callback (``python`` True) or the native one (False) as
    ``mjcb_passive``; None keeps the Python one where it is installed (a rest solve inside a
    run that chose it), else installs the native one."""
    if python is None:
        python = mujoco.get_mjcb_passive() is python_passive
    if python:
        if mujoco.get_mjcb_passive() is not python_passive:
            if "sms_mj.engine.native" in sys.modules:  # its idempotence flag cleared
                from sms_mj.engine import native

                native.uninstall()
            mujoco.set_mjcb_passive(python_passive)
        return
    if mujoco.get_mjcb_passive() is python_passive:
        mujoco.set_mjcb_passive(None)  # off before native's import compiles its probe model
    from sms_mj.engine import native

    native.install()


def release() -> None:
    """Take the Python callback out where it is installed (none left behind: MuJoCo's bindings
    cannot compile a model while a Python callback is installed); the native one stays."""
    if mujoco.get_mjcb_passive() is python_passive:
        mujoco.set_mjcb_passive(None)


@contextlib.contextmanager
def compiling() -> Iterator[None]:
    """Hold the Python callback off while a spec compiles (MuJoCo's bindings cannot hand a
    model under compilation to Python; the compiled model does not depend on the callback)."""
    if mujoco.get_mjcb_passive() is not python_passive:
        yield
        return
    mujoco.set_mjcb_passive(None)
    try:
        yield
    finally:
        mujoco.set_mjcb_passive(python_passive)


class _Plan:
    """What the Python callback reads of one compiled model: the tendons with a law (kernel,
    parameters, Jacobian slice) and the bodies that move (id, mass, inertia)."""

    def __init__(self, m: Any) -> None:
        self.m = m
        self.tendons = []
        nuser = m.nuser_tendon
        for t in range(m.ntendon if nuser else 0):
            law = int(m.tendon_user[t, 0])
            if law == 0:
                continue
            mod = LAW_BY_ID[law]
            params = [float(v) for v in m.tendon_user[t, 1:1 + len(mod.PARAMS)]]
            adr, nnz = int(m.ten_J_rowadr[t]), int(m.ten_J_rownnz[t])
            self.tendons.append((t, mod, params, slice(adr, adr + nnz), m.ten_J_colind[adr:adr + nnz].copy()))
        self.bodies = []
        for b in range(1, m.nbody):
            bb = b
            while bb > 0 and m.body_dofnum[bb] == 0:
                bb = m.body_parentid[bb]
            if m.body_mass[b] > 0.0 and bb != 0:  # a body welded to the deck gets no force
                self.bodies.append((b, float(m.body_mass[b]), m.body_inertia[b].copy()))
        self.jacp = np.zeros((3, m.nv))
        self.jacr = np.zeros((3, m.nv))


_PLAN: list[_Plan] = []


def _plan(m: Any) -> _Plan:
    if not _PLAN or _PLAN[0].m is not m:
        _PLAN[:] = [_Plan(m)]
    return _PLAN[0]


def python_passive(m: Any, d: Any) -> None:
    """The callback in Python (module docstring); a model without the deck block is left as it is."""
    if m.nnumeric < 1 or m.numeric_data[0] != _deck.MAGIC:
        return
    p = _plan(m)
    qfrc = d.qfrc_passive
    for t, mod, params, sl, cols in p.tendons:
        f = mod.force_kernel(float(d.ten_length[t]), float(d.ten_velocity[t]), *params)
        qfrc[cols] += d.ten_J[sl] * f
    num = m.numeric_data
    if num[2] == 0.0:
        return
    ax, az, alpha, omega, phi = (float(v) for v in _deck.deck_state(num, float(d.time)))
    g = float(num[3])
    gd = np.array([g * math.sin(phi), 0.0, -g * math.cos(phi)])  # gravity in deck axes
    spin = omega != 0.0 or alpha != 0.0
    for b, mb, inertia in p.bodies:
        mujoco.mj_jacBodyCom(m, d, p.jacp, p.jacr, b)
        r = d.xipos[b]
        acc = np.array([ax + alpha * r[2] - omega * omega * r[0], 0.0, az - alpha * r[0] - omega * omega * r[2]])
        if spin:
            v = p.jacp @ d.qvel
            acc += (2.0 * omega * v[2], 0.0, -2.0 * omega * v[0])
        qfrc += p.jacp.T @ (mb * (gd - acc))
        if spin:
            R = d.ximat[b].reshape(3, 3)
            big_i = (R * inertia) @ R.T
            w = p.jacr @ d.qvel
            om = np.array([0.0, omega, 0.0])
            i_om, i_w = big_i @ om, big_i @ w
            torque = -(big_i @ np.array([0.0, alpha, 0.0]) + big_i @ np.cross(om, w) + np.cross(om, i_om + i_w)
                       + np.cross(w, i_om))
            qfrc += p.jacr.T @ torque
