"""Modal analysis about the static equilibrium (appendix F.1, eq. F.11–F.16).

(K_T − ω² M) φ = 0 on the free dofs, K_T the tangent at the equilibrium under gravity (and
the loads, with ``about = "static"``; the geometric stiffness of the preload is included).
The equilibrium is :func:`fem_reference.static.rest`'s, the one a dynamic run starts from.
Free dofs without mass are condensed statically (exact for massless dofs):
K* = K_mm − K_m0 K_00⁻¹ K_0m.  Returns frequencies in Hz, ascending, and mode shapes.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

from .errors import ConvergenceError, StructureError
from .static import rest as static_rest


@dataclass
class ModalResult:
    """frequencies_hz (k,); shapes (k, ndof) mass-normalised; q_eq (ndof,) the equilibrium."""

    frequencies_hz: np.ndarray
    shapes: np.ndarray
    q_eq: np.ndarray


def modes(model, *, count=6, about="static"):
    """Lowest ``count`` natural frequencies.  Returns :class:`ModalResult`."""
    q = np.zeros(model.ndof)
    if about == "static":
        st = static_rest(model)  # the equilibrium a dynamic run starts from
        if not st.converged:
            raise ConvergenceError(f"{model.structure.path}: no static equilibrium for the modal analysis "
                                   f"({st.message})")
        q = st.q
    _, K = model.internal(q)
    f = model.free
    Kff, Mff = K[np.ix_(f, f)], model.M[np.ix_(f, f)]
    has_mass = np.abs(Mff).sum(axis=1) > 0
    m, z = np.flatnonzero(has_mass), np.flatnonzero(~has_mass)
    if m.size == 0:
        raise StructureError(f"{model.structure.path}: no free dof carries mass; nothing vibrates")
    Kmm = Kff[np.ix_(m, m)]
    if z.size:
        Kmm = Kmm - Kff[np.ix_(m, z)] @ np.linalg.solve(Kff[np.ix_(z, z)], Kff[np.ix_(z, m)])
    w2, phi = linalg.eigh(0.5 * (Kmm + Kmm.T), Mff[np.ix_(m, m)])
    k = min(count, len(w2))
    shapes = np.zeros((k, model.ndof))
    for i in range(k):
        full = np.zeros(len(f))
        full[m] = phi[:, i]
        if z.size:
            full[z] = -np.linalg.solve(Kff[np.ix_(z, z)], Kff[np.ix_(z, m)] @ phi[:, i])
        shapes[i, f] = full
    return ModalResult(np.sqrt(np.maximum(w2[:k], 0.0)) / (2 * np.pi), shapes, q)
