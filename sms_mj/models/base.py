"""Model description: MuJoCo specs built from parameters, with element metadata.

A :class:`SeatModel` is the description only (bodies, joints, tendons carrying element laws,
the seat measurement site, static loads).  :meth:`SeatModel.compile` turns it into an
``MjModel`` for one deck excitation; the physics accessors live in :mod:`sms_mj.engine.physics`
and the scenario (what drives it, for how long) in :mod:`sms_mj.engine.simulate`.

Frame: world = deck frame; x forward, z up, the plane of motion is x–z, hinges turn about y.
MuJoCo's gravity is off; gravity and the deck's inertial loads come from the native passive
callback (:mod:`sms_mj.engine.native`).
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from types import ModuleType
from typing import Any, Literal, cast

import numbers
from dataclasses import dataclass, field

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from sms_mj.engine import deck as _deck
from sms_mj.engine import passive as _passive
from sms_mj.engine import messages as _messages  # noqa: F401  (MuJoCo's warnings kept, no MUJOCO_LOG.TXT)
from sms_mj.elements import LAWS, NUSER_TENDON, LawName
from sms_mj.elements._common import Value
from sms_mj.errors import InputError

HINGE = mujoco.mjtJoint.mjJNT_HINGE
SLIDE = mujoco.mjtJoint.mjJNT_SLIDE
SPHERE = mujoco.mjtGeom.mjGEOM_SPHERE
CAPSULE = mujoco.mjtGeom.mjGEOM_CAPSULE
SENS = mujoco.mjtSensor
OBJ = mujoco.mjtObj
# MuJoCo's integrators by the names of mjtIntegrator's mjINT_<NAME> (any case)
Integrator = Literal["RK4", "EULER", "IMPLICITFAST", "IMPLICIT", "rk4", "euler", "implicitfast", "implicit"]


@dataclass
class Element:
    """One tendon element: a force law between two sites."""

    name: str
    law: LawName
    params: dict[str, float | str]
    site_a: str
    site_b: str

    @property
    def module(self) -> ModuleType:
        """The law's module (:data:`sms_mj.elements.LAWS`)."""
        return LAWS[self.law]

    def param_tuple(self) -> tuple[float, ...]:
        """The law's parameters in its kernel's order (its ``PARAMS``), optional ones defaulted."""
        mod = self.module
        if self.law == "gas_spring":
            return mod.params_tuple(**self.params)
        optional: Mapping[str, float] = getattr(mod, "OPTIONAL_DEFAULTS", {})
        missing = [p for p in mod.PARAMS if p not in self.params and p not in optional]
        if missing:
            raise InputError(f"element {self.name!r} ({self.law}) misses parameter(s) {missing}")
        extra = sorted(set(self.params) - set(mod.PARAMS))
        if extra:
            raise InputError(f"element {self.name!r} ({self.law}) has unknown parameter(s) {extra}")
        return tuple(float(self.params[p] if p in self.params else optional[p]) for p in mod.PARAMS)

    def validate(self) -> None:
        """InputError naming the parameter the law refuses."""
        self.module.validate(*self.param_tuple())

    def userdata(self) -> list[float]:
        """The tendon's user data for the native callback: law id, parameters, zero padding."""
        vals = [float(self.module.LAW_ID), *self.param_tuple()]
        return vals + [0.0] * (NUSER_TENDON - len(vals))

    def force(self, length: ArrayLike, rate: ArrayLike) -> Value:
        """Element force, N (positive pushes apart), arrays of shape (n,)."""
        return self.module._force(length, rate, *self.param_tuple())

    def zone(self, length: ArrayLike) -> Value:
        """The law's zone code at ``length`` (m); zeros for a law without zones."""
        mod = self.module
        if hasattr(mod, "_zone"):
            return mod._zone(length, *self.param_tuple())
        return np.zeros_like(np.asarray(length, dtype=float))

    def energy(self, length: ArrayLike) -> Value:
        """Stored energy at ``length`` (m), J; zeros for a law without a potential (the damper)."""
        mod = self.module
        if hasattr(mod, "_energy"):
            return mod._energy(length, *self.param_tuple())
        return np.zeros_like(np.asarray(length, dtype=float))

    def max_stiffness(self) -> float:
        """Largest tangent stiffness of the law, N/m (0 for a damper; the time-step rule)."""
        if self.law == "damper":
            return 0.0
        return self.module.max_stiffness(*self.param_tuple())

    @property
    def is_spring(self) -> bool:
        """Whether the element has a stiffness (every law but the damper)."""
        return self.law != "damper"


@dataclass
class SeatModel:
    """A seat (or test rig) description built from parameters.

    ``build`` is called with a fresh ``MjSpec`` and must add bodies, joints and sites; the
    elements are added as spatial tendons here.  ``seat_site``: where the seat acceleration
    is measured.  ``loads``: {body name: (fx, fy, fz) N} applied at the body's centre of mass
    during dynamic runs (a step load from t = 0), not in the unloaded static equilibrium.
    """

    name: str
    params: dict[str, Any]
    build: Callable[[Any, SeatModel], None]  # (mujoco.MjSpec, the model)
    elements: list[Element]
    seat_site: str
    loads: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    angle_joint: str | None = None
    angle_offset: float = 0.0
    description: str = ""
    # Equality constraints as hard as the step allows: at rest a soft constraint is violated by
    # r ≈ (1 − d)·tc²·a_c (d ≤ 0.9999, MuJoCo's cap), a_c the acceleration its force gives the
    # lighter side — large for a leaf spring's light end segment.  tc = 1e-6 s is clamped by
    # MuJoCo to 2·dt (its stability limit), so each run gets the stiffest safe constraint.
    equality_solref: tuple[float, float] = (1e-6, 1.0)
    equality_solimp: tuple[float, float, float, float, float] = (0.9999, 0.9999, 0.001, 0.5, 2.0)
    gravity: float = _deck.G
    main_spring: str | None = None  # the element whose extreme lengths the summary reports
    # scenario defaults of the model (dm_control style: on the model, not in the callers)
    default_duration: float | None = None  # s; None: the deck input's end + TAIL_S
    default_pulse: tuple[float, float] | None = None  # (peak g, duration ms) of a heave half-sine when no input is given
    structure: Any = None  # the structure file's description (fem_reference), for seats
    # the occupant (seats): {"name", "mass_kg", "pelvis", "head" (site names or None: the
    # seat site), "contact", "belt" (element names or None), "lumbar" (element names), "links"
    # (the springs of the occupant's linear links, element names)}
    occupant: dict[str, Any] | None = None

    TAIL_S = 2.0  # s simulated after the deck input ends, by default

    def run_duration(self, deck: _deck.DeckExcitation) -> float:
        """Default simulated time for ``deck``, s: the model's own, or the input's end + 2 s."""
        return self.default_duration if self.default_duration is not None else deck.duration + self.TAIL_S

    def __post_init__(self) -> None:
        for el in self.elements:
            el.validate()

    @property
    def springs(self) -> list[Element]:
        """The elements with a stiffness (all but the dampers)."""
        return [e for e in self.elements if e.is_spring]

    @property
    def body_sites(self) -> tuple:
        """The occupant's sites whose absolute acceleration a run reports (pelvis, head)."""
        occ = self.occupant or {}
        return tuple(dict.fromkeys(x for x in (occ.get("pelvis"), occ.get("head")) if x))

    def spec(self, *, deck: _deck.DeckExcitation | None = None, dt: float = 1e-3, integrator: Integrator = "RK4",
             numeric_size: int = 0) -> mujoco.MjSpec:
        """The model's ``MjSpec``; ``numeric_size``: the deck block's slots at least (zero
        padded, so that a longer deck can be written into the compiled model later)."""
        spec = mujoco.MjSpec()
        spec.modelname = self.name
        block = self.deck_block(deck)
        block = np.concatenate([block, np.zeros(max(0, int(numeric_size) - block.size))])
        spec.add_numeric(name="sms_mj", data=block.tolist())
        spec.nuser_tendon = NUSER_TENDON
        spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
        spec.option.gravity = [0.0, 0.0, 0.0]
        spec.option.timestep = float(dt)
        spec.option.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{integrator.upper()}")
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        self.build(spec, self)
        for el in self.elements:
            t = spec.add_tendon(name=el.name)
            t.wrap_site(el.site_a)
            t.wrap_site(el.site_b)
            t.userdata = el.userdata()
            t.rgba = [0.9, 0.5, 0.1, 1] if el.is_spring else [0.2, 0.4, 0.9, 1]
            t.width = 0.005
            spec.add_sensor(name=f"{el.name}_length", type=SENS.mjSENS_TENDONPOS, objtype=OBJ.mjOBJ_TENDON, objname=el.name)
            spec.add_sensor(name=f"{el.name}_rate", type=SENS.mjSENS_TENDONVEL, objtype=OBJ.mjOBJ_TENDON, objname=el.name)
        for kind, typ in (("pos", SENS.mjSENS_FRAMEPOS), ("vel", SENS.mjSENS_FRAMELINVEL), ("acc", SENS.mjSENS_FRAMELINACC)):
            spec.add_sensor(name=f"seat_{kind}", type=typ, objtype=OBJ.mjOBJ_SITE, objname=self.seat_site)
            for site in self.body_sites:
                spec.add_sensor(name=f"{site}_{kind}", type=typ, objtype=OBJ.mjOBJ_SITE, objname=site)
        if self.angle_joint is not None:
            spec.add_sensor(name="angle", type=SENS.mjSENS_JOINTPOS, objtype=OBJ.mjOBJ_JOINT, objname=self.angle_joint)
            spec.add_sensor(name="angle_rate", type=SENS.mjSENS_JOINTVEL, objtype=OBJ.mjOBJ_JOINT, objname=self.angle_joint)
        for eq in spec.equalities:
            eq.solref = list(self.equality_solref)
            eq.solimp = list(self.equality_solimp)
        return spec

    def compile(self, *, deck: _deck.DeckExcitation | None = None, dt: float = 1e-3, integrator: Integrator = "RK4",
                numeric_size: int = 0) -> mujoco.MjModel:
        """Compiled ``MjModel`` for this description and deck excitation."""
        spec = self.spec(deck=deck, dt=dt, integrator=integrator, numeric_size=numeric_size)
        with _passive.compiling():
            return spec.compile()

    def deck_block(self, deck: _deck.DeckExcitation | None = None) -> np.ndarray:
        """The ``sms_mj`` numeric block of ``deck`` for this model (its own gravity), (k,)."""
        block = (deck or _deck.DeckExcitation()).pack().copy()
        block[3] = self.gravity  # m/s², the model's own (a structure file states its gravity)
        return block

    def without_dampers(self) -> SeatModel:
        """The same model with its damper elements removed (for free-vibration analyses)."""
        import copy

        other = copy.copy(self)
        other.elements = [e for e in self.elements if e.is_spring]
        return other

    def to_xml(self) -> str:
        """The model's MJCF (no deck excitation)."""
        return self.spec().to_xml()


POSITIVE_MIN = 1e-6  # the smallest value of a positive model parameter (SI): below it, divisions overflow
PARAM_MAX = 1e15  # |value| of any numeric model parameter (SI): beyond it, products overflow a float


def merge_params(model_name: str, defaults: Mapping[str, Any], overrides: Mapping[str, Any],
                 positive: Iterable[str] = ()) -> dict[str, Any]:
    """Defaults updated by the non-None overrides; unknown names and non-positive values of
    the ``positive`` parameters raise InputError naming the parameter."""
    from sms_mj.elements._common import require, require_finite

    unknown = set(overrides) - set(defaults)
    if unknown:
        raise InputError(f"unknown {model_name} parameter(s) {sorted(unknown)}: accepted {sorted(defaults)}")
    for k, v in overrides.items():
        if v is None:
            continue
        default = defaults[k]
        if isinstance(default, str):
            if not isinstance(v, str):
                raise InputError(f"{model_name} parameter {k}={v!r}: must be a name (the default is {default!r})")
        elif isinstance(default, numbers.Real) and (isinstance(v, (bool, str)) or not isinstance(v, numbers.Real)
                                                    or not (v <= PARAM_MAX and not v < -PARAM_MAX)):  # |v| ≤ max
            raise InputError(f"{model_name} parameter {k}={v!r}: must be a finite number within ±{PARAM_MAX:g} (SI "
                             f"units; the default is {default!r})")
    p = dict(defaults)
    p.update({k: v for k, v in overrides.items() if v is not None})
    for name in positive:
        require_finite(**{name: p[name]})
        require(p[name] >= POSITIVE_MIN, name, p[name], f"{name} ≥ {POSITIVE_MIN:g} (SI; > 0)")
    return p


def inertial(body: mujoco.MjsBody, mass: float, pos: Sequence[float] = (0, 0, 0),
             inertia: float | Sequence[float] | None = None) -> None:
    """Explicit inertial properties: a point-like mass at ``pos`` (m, body frame)."""
    body.mass = float(mass)
    body.ipos = list(pos)
    if inertia is None:
        inertia = max(1e-9, 1e-6 * mass)
    body.inertia = [inertia] * 3 if np.isscalar(inertia) else list(cast(Sequence[float], inertia))


def visual_geom(body: mujoco.MjsBody, kind: mujoco.mjtGeom, size: Sequence[float], *,
                fromto: Sequence[float] | None = None, pos: Sequence[float] | None = None,
                rgba: Sequence[float] = (0.6, 0.6, 0.65, 1)) -> mujoco.MjsGeom:
    """A visual-only geom on ``body`` (no contact, no mass): ``size`` m, ``fromto``/``pos`` m."""
    g = body.add_geom(type=kind, size=list(size) + [0.0] * (3 - len(size)), rgba=list(rgba))
    g.contype = 0
    g.conaffinity = 0
    g.mass = 0.0
    if fromto is not None:
        g.fromto = list(fromto)
    if pos is not None:
        g.pos = list(pos)
    return g
