"""The native ``mjcb_passive`` callback: element forces along tendons and deck loading.

A numba ``cfunc`` reads the model and data through raw pointers, so it costs no Python time
and runs in every ``mujoco.rollout`` thread.  The callback is process-global; each model
carries its own parameters:

* ``tendon_user`` row of each tendon: ``[law_id, p1, p2, ...]`` (law ids in
  :mod:`sms_mj.elements`); law 0 means "MuJoCo's own tendon spring only";
* the first numeric field, ``sms_mj``: a magic number, the deck excitation (see
  :mod:`sms_mj.engine.deck`) and gravity.  A model without it is left untouched.

Deck motion is applied in the deck frame (world = deck, ``opt.gravity`` = 0): every body gets
the force m[g_deck − a_O − Ω̇×r − Ω×(Ω×r) − 2Ω×v] at its centre of mass and the torque
−[IΩ̇ + I(Ω×ω) + Ω×IΩ + Ω×Iω + ω×IΩ] (ω: its angular velocity relative to the deck), all
evaluated at ``d.time``, i.e. at every Runge–Kutta stage.  Ω = (0, pitch_rate, 0).

Struct offsets come from MuJoCo's own introspection tables (:mod:`sms_mj.engine._layout`) and each
one is checked on a probe model against the bindings, so a layout change is detected, not
guessed.
"""
from __future__ import annotations

import ctypes
import math

import mujoco
import numpy as np
from numba import carray, cfunc, njit, types
from numba.core import cgutils
from numba.extending import intrinsic

from sms_mj import _jit, _kernels
from sms_mj.elements import bottoming_spring, contact, damper, gas_spring, legacy_bottoming, linear_spring
from sms_mj.engine import deck as _deck

for _module in (linear_spring, bottoming_spring, legacy_bottoming, damper, gas_spring, contact, _deck):
    _kernels.compile_module(_module)  # the kernels the callback calls, compiled (sms_mj._kernels)


_MODEL_SIZES = ("nv", "nbody", "ntendon", "nnumeric", "nuser_tendon")
_MODEL_PTRS = ("tendon_user", "numeric_data", "ten_J_rownnz", "ten_J_rowadr", "ten_J_colind",
               "body_parentid", "body_rootid", "body_dofnum", "body_dofadr", "dof_parentid",
               "body_mass", "body_inertia")
_DATA_PTRS = ("qvel", "xipos", "ximat", "subtree_com", "cdof", "ten_J", "ten_length",
              "ten_velocity", "qfrc_passive")


def _probe():
    spec = mujoco.MjSpec()
    spec.nuser_tendon = 3
    spec.add_numeric(name="probe", data=[1.0, 2.0])
    b = spec.worldbody.add_body(name="a", pos=[0, 0, 1])
    b.add_joint(type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
    b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.1, 0, 0], mass=1)
    b.add_site(name="s1", pos=[0.1, 0, 0])
    c = b.add_body(name="c", pos=[0.5, 0, 0])
    c.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    c.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.1, 0, 0], mass=2)
    c.add_site(name="s2")
    spec.worldbody.add_site(name="s0")
    t = spec.add_tendon(name="t")
    t.wrap_site("s0")
    t.wrap_site("s2")
    t.userdata = [1.0, 2.0, 3.0]
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d


def _struct_words(address, nbytes):
    raw = ctypes.string_at(address, nbytes)
    return np.frombuffer(raw, dtype=np.int64)


def _find_offsets():
    """Byte offsets of the fields the callback reads, each verified on a probe model."""
    from sms_mj.engine._layout import struct_offsets

    m, d = _probe()
    offs = {}
    checks = [("m_", m, "mjModel", _MODEL_SIZES, "size"), ("m_", m, "mjModel", _MODEL_PTRS, "ptr"),
              ("d_", d, "mjData", _DATA_PTRS, "ptr")]
    for prefix, obj, sname, names, kind in checks:
        table, size = struct_offsets(sname)
        for name in names:
            off = table[name]
            word = int(_struct_words(obj._address + off, 8)[0])
            want = int(getattr(obj, name)) if kind == "size" else getattr(obj, name).ctypes.data
            if word != want:
                raise RuntimeError(
                    f"MuJoCo {mujoco.__version__}: {sname}.{name} is not at byte offset {off}; "
                    "this sms-mj release does not support that MuJoCo build")
            offs[prefix + name] = off
    table, _ = struct_offsets("mjData")
    d.time = 12345.678901234567
    got = np.frombuffer(ctypes.string_at(d._address + table["time"], 8), dtype=np.float64)[0]
    if got != d.time:
        raise RuntimeError(f"MuJoCo {mujoco.__version__}: mjData.time is not at byte offset {table['time']}")
    offs["d_time"] = table["time"]
    return offs


OFFSETS = _find_offsets()
_O = OFFSETS
OM_NV, OM_NBODY, OM_NTENDON = _O["m_nv"], _O["m_nbody"], _O["m_ntendon"]
OM_NNUMERIC, OM_NUSER_TENDON = _O["m_nnumeric"], _O["m_nuser_tendon"]
OM_TENDON_USER, OM_NUMERIC_DATA = _O["m_tendon_user"], _O["m_numeric_data"]
OM_JROWNNZ, OM_JROWADR, OM_JCOLIND = _O["m_ten_J_rownnz"], _O["m_ten_J_rowadr"], _O["m_ten_J_colind"]
OM_PARENT, OM_ROOT, OM_DOFNUM, OM_DOFADR = (_O["m_body_parentid"], _O["m_body_rootid"],
                                            _O["m_body_dofnum"], _O["m_body_dofadr"])
OM_DOFPARENT, OM_MASS, OM_INERTIA = _O["m_dof_parentid"], _O["m_body_mass"], _O["m_body_inertia"]
OD_QVEL, OD_XIPOS, OD_XIMAT, OD_SUBCOM, OD_CDOF = (_O["d_qvel"], _O["d_xipos"], _O["d_ximat"],
                                                   _O["d_subtree_com"], _O["d_cdof"])
OD_TENJ, OD_TENL, OD_TENV, OD_QFRC, OD_TIME = (_O["d_ten_J"], _O["d_ten_length"], _O["d_ten_velocity"],
                                               _O["d_qfrc_passive"], _O["d_time"])
MAGIC = _deck.MAGIC


@intrinsic
def _addr(typingctx, ptr):
    sig = types.intp(types.voidptr)

    def codegen(context, builder, signature, args):
        return builder.ptrtoint(args[0], cgutils.intp_t)

    return sig, codegen


def _ptr_intrinsic(nbtype):
    @intrinsic
    def make(typingctx, address):
        sig = types.CPointer(nbtype)(types.intp)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

        return sig, codegen

    return make


_f64p = _ptr_intrinsic(types.float64)
_i64p = _ptr_intrinsic(types.int64)
_i32p = _ptr_intrinsic(types.int32)


@njit(inline="always")
def _field(base, off):
    """The pointer stored in a struct field."""
    return _i64p(base + off)[0]


@njit(inline="always")
def _size(base, off):
    return _i64p(base + off)[0]


@njit
def element_force(law, p, L, Ld):
    """Dispatch a tendon's law; p points at its parameters (tendon_user[t, 1:])."""
    if law == linear_spring.LAW_ID:
        return linear_spring.force_kernel(L, Ld, p[0], p[1])
    if law == bottoming_spring.LAW_ID:
        return bottoming_spring.force_kernel(L, Ld, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8])
    if law == legacy_bottoming.LAW_ID:
        return legacy_bottoming.force_kernel(L, Ld, p[0], p[1], p[2], p[3], p[4])
    if law == damper.LAW_ID:
        return damper.force_kernel(L, Ld, p[0])
    if law == gas_spring.LAW_ID:
        return gas_spring.force_kernel(L, Ld, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7],
                                       p[8], p[9], p[10], p[11], p[12], p[13], p[14], p[15], p[16])
    if law == contact.LAW_ID:
        return contact.force_kernel(L, Ld, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7])
    return math.nan


@njit
def _cross(a0, a1, a2, b0, b1, b2):
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(inline="always")
def _world_inertia(R, i0, i1, i2):
    """R diag(i) Rᵀ as a 9-tuple (row major), without allocating (this runs every stage)."""
    def e(r, q):
        return R[3 * r] * i0 * R[3 * q] + R[3 * r + 1] * i1 * R[3 * q + 1] + R[3 * r + 2] * i2 * R[3 * q + 2]
    return (e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1), e(2, 2))


@njit
def _apply_deck(m, d, num):
    nbody = _size(m, OM_NBODY)
    st = _deck.deck_state(num, _f64p(d + OD_TIME)[0])
    ax, az, alpha, omega, phi = st[0], st[1], st[2], st[3], st[4]
    g = num[3]
    s, c = math.sin(phi), math.cos(phi)
    gdx, gdz = g * s, -g * c  # inertial gravity (0, 0, −g) in deck axes (R_y(φ)ᵀ)
    parent = _i32p(_field(m, OM_PARENT))
    root = _i32p(_field(m, OM_ROOT))
    dofnum = _i32p(_field(m, OM_DOFNUM))
    dofadr = _i32p(_field(m, OM_DOFADR))
    dofpar = _i32p(_field(m, OM_DOFPARENT))
    mass = _f64p(_field(m, OM_MASS))
    inertia = _f64p(_field(m, OM_INERTIA))
    qvel = _f64p(_field(d, OD_QVEL))
    xipos = _f64p(_field(d, OD_XIPOS))
    subcom = _f64p(_field(d, OD_SUBCOM))
    cdof = _f64p(_field(d, OD_CDOF))
    qfrc = _f64p(_field(d, OD_QFRC))
    for b in range(1, nbody):
        mb = mass[b]
        if mb <= 0.0:
            continue
        bb = b
        while bb > 0 and dofnum[bb] == 0:
            bb = parent[bb]
        if bb == 0:
            continue  # welded to the deck
        rx, ry, rz = xipos[3 * b], xipos[3 * b + 1], xipos[3 * b + 2]
        rb = root[b]
        ox, oy, oz = rx - subcom[3 * rb], ry - subcom[3 * rb + 1], rz - subcom[3 * rb + 2]
        # velocity of the COM and angular velocity, relative to the deck
        vx = vy = vz = 0.0
        wx = wy = wz = 0.0
        j = dofadr[bb] + dofnum[bb] - 1
        while j >= 0:
            a0, a1, a2 = cdof[6 * j], cdof[6 * j + 1], cdof[6 * j + 2]
            cx, cy, cz = _cross(a0, a1, a2, ox, oy, oz)
            qd = qvel[j]
            vx += (cdof[6 * j + 3] + cx) * qd
            vy += (cdof[6 * j + 4] + cy) * qd
            vz += (cdof[6 * j + 5] + cz) * qd
            wx += a0 * qd
            wy += a1 * qd
            wz += a2 * qd
            j = dofpar[j]
        # Ω = (0, ω, 0): Ω̇×r, Ω×(Ω×r), 2Ω×v
        e1x, e1y, e1z = alpha * rz, 0.0, -alpha * rx
        e2x, e2y, e2z = -omega * omega * rx, 0.0, -omega * omega * rz
        e3x, e3y, e3z = 2.0 * omega * vz, 0.0, -2.0 * omega * vx
        fx = mb * (gdx - ax - e1x - e2x - e3x)
        fy = mb * (0.0 - e1y - e2y - e3y)
        fz = mb * (gdz - az - e1z - e2z - e3z)
        # world inertia I = R diag(i) Rᵀ
        R = carray(_f64p(_field(d, OD_XIMAT) + 72 * b), (9,))
        i0, i1, i2 = inertia[3 * b], inertia[3 * b + 1], inertia[3 * b + 2]
        I = _world_inertia(R, i0, i1, i2)
        # IΩ, Iω, IΩ̇
        IOx, IOy, IOz = I[1] * omega, I[4] * omega, I[7] * omega
        Iwx = I[0] * wx + I[1] * wy + I[2] * wz
        Iwy = I[3] * wx + I[4] * wy + I[5] * wz
        Iwz = I[6] * wx + I[7] * wy + I[8] * wz
        t1x, t1y, t1z = I[1] * alpha, I[4] * alpha, I[7] * alpha
        Oxw = _cross(0.0, omega, 0.0, wx, wy, wz)
        t2x = I[0] * Oxw[0] + I[1] * Oxw[1] + I[2] * Oxw[2]
        t2y = I[3] * Oxw[0] + I[4] * Oxw[1] + I[5] * Oxw[2]
        t2z = I[6] * Oxw[0] + I[7] * Oxw[1] + I[8] * Oxw[2]
        t3 = _cross(0.0, omega, 0.0, IOx + Iwx, IOy + Iwy, IOz + Iwz)
        t4 = _cross(wx, wy, wz, IOx, IOy, IOz)
        tx = -(t1x + t2x + t3[0] + t4[0])
        ty = -(t1y + t2y + t3[1] + t4[1])
        tz = -(t1z + t2z + t3[2] + t4[2])
        j = dofadr[bb] + dofnum[bb] - 1
        while j >= 0:
            a0, a1, a2 = cdof[6 * j], cdof[6 * j + 1], cdof[6 * j + 2]
            cx, cy, cz = _cross(a0, a1, a2, ox, oy, oz)
            qfrc[j] += ((cdof[6 * j + 3] + cx) * fx + (cdof[6 * j + 4] + cy) * fy
                        + (cdof[6 * j + 5] + cz) * fz + a0 * tx + a1 * ty + a2 * tz)
            j = dofpar[j]


@njit
def passive(m, d):
    """Body of the callback; ``m``, ``d`` are integer addresses of mjModel and mjData."""
    if _size(m, OM_NNUMERIC) < 1:
        return
    nump = _f64p(_field(m, OM_NUMERIC_DATA))
    if nump[0] != MAGIC:
        return
    num = carray(nump, (_deck.HEADER + 6 * int(nump[4]),))
    ntendon = _size(m, OM_NTENDON)
    nuser = _size(m, OM_NUSER_TENDON)
    if ntendon > 0 and nuser > 0:
        user = _f64p(_field(m, OM_TENDON_USER))
        rownnz = _i32p(_field(m, OM_JROWNNZ))
        rowadr = _i32p(_field(m, OM_JROWADR))
        colind = _i32p(_field(m, OM_JCOLIND))
        tenJ = _f64p(_field(d, OD_TENJ))
        tenL = _f64p(_field(d, OD_TENL))
        tenV = _f64p(_field(d, OD_TENV))
        qfrc = _f64p(_field(d, OD_QFRC))
        for t in range(ntendon):
            law = int(user[t * nuser])
            if law == 0:
                continue
            p = _f64p(_field(m, OM_TENDON_USER) + 8 * (t * nuser + 1))
            f = element_force(law, p, tenL[t], tenV[t])
            adr = rowadr[t]
            for k in range(rownnz[t]):
                qfrc[colind[adr + k]] += tenJ[adr + k] * f
    if num[2] != 0.0:
        _apply_deck(m, d, num)


def _make_callback(salt):
    """The ``cfunc``, cached by numba between processes under a key that holds ``salt`` (a
    closure cell): the struct offsets measured here and the sources it compiles in
    (:func:`sms_mj._jit.salt`), so that a layout or law change compiles it afresh."""

    @cfunc(types.void(types.voidptr, types.voidptr), cache=True)
    def _callback(m, d):
        if salt != 0:  # always: a salt is odd; the test ties the cell to the compiled code
            passive(_addr(m), _addr(d))

    return _callback


_callback = _make_callback(_jit.salt(tuple(sorted(OFFSETS.items()))))


_INSTALLED = False


def install() -> None:
    """Install the native callback as ``mjcb_passive`` (idempotent)."""
    global _INSTALLED
    if not _INSTALLED or mujoco.get_mjcb_passive() is None:
        mujoco.set_mjcb_passive(_callback.ctypes)
        _INSTALLED = True


def uninstall() -> None:
    """Remove the native callback (``mjcb_passive`` unset); :func:`install` sets it again."""
    global _INSTALLED
    mujoco.set_mjcb_passive(None)
    _INSTALLED = False

