"""Co-rotational Euler–Bernoulli beam: past the thesis' limits (C.2.2–C.3), for any rotation.

The thesis' beams measure deformation in the element's *initial* frame, so rigid rotations
produce strain (small-angle beam, B.28) and, with linear u and cubic v, bending cannot be
inextensional (membrane locking: far too stiff for slender members until the mesh is very
fine).  Here the element's rigid motion is taken out first, as in the co-rotational
formulation of the portal-frame reference [105] (Crisfield):

    l = |x2 − x1|, β = angle of the current chord, α0 = that of the initial one,
    local deformations  ū = l − L0,  θ̄_i = θ_i − (β − α0)   (i = 1, 2; angle differences wrapped),
    local forces        N = (EA/L0) ū,  (M1, M2) = (EI/L0) [[4, 2], [2, 4]] (θ̄1, θ̄2),
    U = ½ p̄ᵀ k̄ p̄,  p̄ = (ū, θ̄1, θ̄2),  k̄ = diag(EA/L0, (EI/L0)[[4, 2], [2, 4]]),

with r = (−c, −s, 0, c, s, 0), z = (s, −c, 0, −s, c, 0) (c, s of β), δū = r δq,
δθ̄_i = δθ_i − z δq / l:

    f = Bᵀ (N, M1, M2),   B = [r; e3 − z/l; e6 − z/l]
    K = Bᵀ k̄ B + (N/l) z zᵀ + ((M1 + M2)/l²)(r zᵀ + z rᵀ).

Rigid motions of any size give zero force; the elastica is approached at second order in
the element length.  Mass: lumped (translations ρAL/2 per node, rotations ρAL³/24), which
is invariant under rotation, unlike the consistent matrix of the initial frame.
Parameters: E, A, I, optional rho.
"""
from __future__ import annotations

import numpy as np

from ._beam import lumped_beam_mass

DOFS = ("u", "v", "theta")
REQUIRED = {"E": "positive", "A": "positive", "I": "positive"}
OPTIONAL = {"rho": ("nonnegative", 0.0)}


def _kinematics(X, Q):
    dX = X[:, 2:4] - X[:, 0:2]
    L0 = np.hypot(dX[:, 0], dX[:, 1])
    d = dX + Q[:, 3:5] - Q[:, 0:2]
    l = np.hypot(d[:, 0], d[:, 1])
    c, s = d[:, 0] / l, d[:, 1] / l
    c0, s0 = dX[:, 0] / L0, dX[:, 1] / L0
    rot = np.arctan2(s * c0 - c * s0, c * c0 + s * s0)  # β − α0 in (−π, π]
    pl = np.stack([l - L0, Q[:, 2] - rot, Q[:, 5] - rot], axis=1)
    z0 = np.zeros_like(c)
    r = np.stack([-c, -s, z0, c, s, z0], axis=1)
    z = np.stack([s, -c, z0, -s, c, z0], axis=1)
    B = np.zeros((len(l), 3, 6))
    B[:, 0] = r
    B[:, 1] = -z / l[:, None]
    B[:, 2] = -z / l[:, None]
    B[:, 1, 2] += 1.0
    B[:, 2, 5] += 1.0
    return L0, l, pl, r, z, B


def _local_stiffness(p, L0):
    k = np.zeros((len(L0), 3, 3))
    ei = p["E"] * p["I"] / L0
    k[:, 0, 0] = p["E"] * p["A"] / L0
    k[:, 1, 1] = k[:, 2, 2] = 4 * ei
    k[:, 1, 2] = k[:, 2, 1] = 2 * ei
    return k


def internal(X, Q, p):
    L0, l, pl, r, z, B = _kinematics(X, Q)
    k = _local_stiffness(p, L0)
    fl = np.einsum("eij,ej->ei", k, pl)
    f = np.einsum("eij,ei->ej", B, fl)
    K = np.einsum("eai,eab,ebj->eij", B, k, B)
    K += (fl[:, 0] / l)[:, None, None] * z[:, :, None] * z[:, None, :]
    K += ((fl[:, 1] + fl[:, 2]) / l ** 2)[:, None, None] * (r[:, :, None] * z[:, None, :] + z[:, :, None] * r[:, None, :])
    return f, K


def energy(X, Q, p):
    L0, _, pl, *_ = _kinematics(X, Q)
    return 0.5 * np.einsum("ei,eij,ej->e", pl, _local_stiffness(p, L0), pl)


def mass(X, p, *, lumped=True):
    return lumped_beam_mass(X, p["rho"], p["A"])
