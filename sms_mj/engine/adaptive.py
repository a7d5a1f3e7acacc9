"""State-following time steps: a large step where no element is near a stiff zone, smaller
ones where one is (the rule is in :mod:`sms_mj.engine.timestep`; measurements and reasons in
``docs/engine.md``, "Adaptive stepping").

The run is stepped in chunks with ``mujoco.rollout`` (no Python per step).  A chunk is
taken optimistically at the current step h (first the large step h_L); its tendon lengths
and rates (sensors) are then checked sample by sample by the rule of :func:`needed_step`,
the step each sample's springs allow (one compiled scan over the chunk's sensor rows through
the laws' own scalar kernels, which stops at the first sample that needs less).  If a
sample allows less than h, the chunk is cut one sample before it (the step before the
zone), the state is rewound to there and the run goes on at the largest level h_L/2^k that
sample allows (at least the reference step h_S; h_S itself where a force jump of the law, or
its own limit, is within reach); no chunk runs across a breakpoint of the deck input (it
ends on it, with one short step where needed); after a cut the chunks start at FIRST_CHUNK
steps and grow GROWTH-fold, so a wrong guess costs little, and each accepted chunk's last
sample sets how far the step goes back up.  Samples come out at non-uniform times;
:func:`resample` puts them on the uniform grid of h_S with a cubic spline (its error on a mode
of frequency f is about (2π f h)⁴/384 of the amplitude, against up to (2π f h)²/8 at a peak
for linear interpolation: 1.1 % where h·ω = 0.3).
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj._jit import generated
from sms_mj._kernels import kernel
from sms_mj.engine import timestep as _timestep
from sms_mj.engine.timestep import tangent_stiffness  # noqa: F401  (part of this module's API)
from sms_mj.engine.plan import EQ_TC_SMALL

if TYPE_CHECKING:
    from sms_mj.engine.physics import SeatPhysics
    from sms_mj.models.base import SeatModel

LARGE_CHUNK_S = 0.25  # s: the optimistic chunk at the large step
STOP_EVERY_S = 0.05  # s: the cadence of the stop check (on the samples within a chunk)
SMALL_CHUNK_S = 0.02  # s: the chunk at the small step before the state is checked again
PROBES = (-1.0, -0.5, 0.0, 0.5, 1.0)  # where within ±2|V|h of a sample the stiffness is probed (share of the reach)
_PROBES = np.asarray(PROBES)
TC_SPAN = 1 / 64  # the closures' time constant follows the step down to this share of the run's (see step)
GROWTH = 2  # the chunk grows by this factor per accepted chunk
REST_DRIFT = 1e-9  # m or rad: the largest drift of a state taken as at rest (step's rest_until)
FIRST_CHUNK = 8  # steps of the first chunk after a cut
RESCALE_RTOL = 1e-6  # rescale_closures: the violations' relative miss it stops at
RESCALE_ITER = 4  # rescale_closures: at most this many Newton steps on the positions


def _level(h: float, h_small: float, h_large: float) -> float:
    """The largest of h_L, h_L/2, h_L/4, … not above h (at least h_small)."""
    if h >= h_large * (1 - 1e-9):
        return h_large
    k = math.ceil(math.log2(h_large / h) - 1e-9)
    return max(h_small, h_large / 2 ** k)


_ALLOW: dict[tuple[Any, Any, int, bool], Callable[..., float]] = {}


def _allow_kernel(kernel: Callable[..., float], zone_kernel: Callable[..., float] | None,
                  nparams: int) -> Callable[..., float]:
    """A compiled scalar function allow(x, v, h, acc, me, h_small, probes, eps, *params): the
    step one spring allows at length x (m) and rate v (m/s) on a step h (the rule of
    :func:`needed_step`, over the law's own scalar kernels), at least h_small; with a
    ``zone_kernel`` (given for a law whose force jumps) any zone change within the reach
    allows only h_small."""
    key = (kernel, zone_kernel, nparams, _kernels.numba_loaded())
    if key not in _ALLOW:
        ps = ", ".join(f"p{i}" for i in range(nparams))
        zone = zone_kernel is not None
        src = (f"def allow(x0, v, h, acc, me, h_small, probes, eps, {ps}):\n"
               f"    reach = 2.0 * abs(v) * h\n"
               f"    kmax = 0.0\n"
               f"    crossed = False\n"
               + (f"    z0 = zone(x0, {ps})\n" if zone else "")
               + f"    for q in probes:\n"
               f"        x = x0 + q * reach\n"
               f"        e = eps * max(1.0, abs(x))\n"
               f"        k = abs(kernel(x + e, v, {ps}) - kernel(x - e, v, {ps})) / (2.0 * e)\n"
               "        if k != k:\n"  # past the law's own limit (a zero gas column): not smooth
               "            crossed = True\n"
               "        elif k > kmax:\n"
               f"            kmax = k\n"
               + (f"        z = zone(x, {ps})\n"
                  f"        if z != z0:\n"
                  f"            crossed = True\n" if zone else "")
               + "    s = acc * math.sqrt(me / kmax) if kmax > 0.0 else math.inf\n"
               "    if crossed or s < h_small:\n"
               "        s = h_small\n"
               "    return s\n")
        ns = {"kernel": kernel, "math": math, **({"zone": zone_kernel} if zone else {})}
        _ALLOW[key] = generated("allow", src, ns)
    return _ALLOW[key]


_SCANS: dict[tuple[tuple[Any, ...], tuple[int, ...], bool], Callable[..., tuple[int, float, float]]] = {}


def _scan_kernel(allows: Sequence[Callable[..., float]],
                 nparams: Sequence[int]) -> Callable[..., tuple[int, float, float]]:
    """A compiled scan over a chunk's sensor rows for the springs of one model, each through
    its :func:`_allow_kernel` ``allows[k]`` with ``nparams[k]`` parameters:
    scan(sens, il, ir, me, h, top, top_new, h_small, full, acc, probes, eps, params...) →
    (j, need_j, up): the first row j whose allowed step (the smallest over the springs, at
    most ``top``) is below h (j = −1 where none is, or where ``full`` is False), that step,
    and the step the last row allows at the reach of ``top_new`` and at most ``top_new``.
    sens: (n, nsensordata); il, ir: (n_springs,) the columns of their lengths and rates; me:
    (n_springs,) their constrained masses, kg."""
    key = (tuple(allows), tuple(nparams), _kernels.numba_loaded())
    if key not in _SCANS:
        args = [", ".join(f"p{k}_{i}" for i in range(n)) for k, n in enumerate(nparams)]
        head = "".join(f", {a}" for a in args if a)

        def calls(row: str, hh: str, ceil: str, indent: str) -> str:
            out = f"{indent}s = {ceil}\n"
            for k, a in enumerate(args):
                out += (f"{indent}a = allow{k}(sens[{row}, il[{k}]], sens[{row}, ir[{k}]], {hh}, acc, me[{k}], h_small, "
                        f"probes, eps{', ' + a if a else ''})\n"
                        f"{indent}if a < s:\n{indent}    s = a\n")
            return out

        src = (f"def scan(sens, il, ir, me, h, top, top_new, h_small, full, acc, probes, eps{head}):\n"
               "    n = sens.shape[0]\n"
               "    if full:\n"
               "        for i in range(n):\n"
               + calls("i", "h", "top", "            ")
               + "            if s < h * (1 - 1e-9):\n"
               "                return i, s, 0.0\n"
               + calls("n - 1", "top_new", "top_new", "    ")
               + "    return -1, top, s\n")
        _SCANS[key] = generated("scan", src, {f"allow{k}": f for k, f in enumerate(allows)})
    return _SCANS[key]


class _Checked:
    """The springs a run must check, prepared once: (index, compiled allow function,
    parameters, m_eff); springs without zones whose largest stiffness allows h_large
    everywhere (at HOT; an occupant's linear link at LINEAR_HOT), and dampers, are left out (a law with zones can stiffen past its
    ``max_stiffness``: a gas spring beyond 10 % of its stroke)."""

    def __init__(self, model: SeatModel, meff: np.ndarray, h_large: float) -> None:
        acc = _timestep.HOT
        self.items: list[tuple[int, Callable[..., float], tuple[float, ...], float]] = []
        for i, el in enumerate(model.elements):
            if not el.is_spring or not np.isfinite(meff[i]):
                continue
            jumps = getattr(el.module, "force_jump", None) is not None
            zoned = getattr(el.module, "zone_kernel", None)
            # only a law without zones is bounded by its max_stiffness (a gas spring stiffens
            # without bound past its bottoming zone)
            rated = getattr(el.module, "RATE_STIFFENED", False)  # stiffer with the rate: probe it always
            # an occupant's linear link: LINEAR_HOT, its bound exact by construction (rounding slack)
            linear = _timestep.is_linear(model, el)
            bound, slack = (_timestep.LINEAR_HOT, 1 + 1e-9) if linear else (acc, 1.0)
            if not (jumps or zoned or rated) and el.max_stiffness() <= meff[i] * (bound / h_large) ** 2 * slack:
                continue
            zk = zoned if jumps else None  # zone crossings force h_small only where the force jumps
            p = el.param_tuple()
            self.items.append((i, _allow_kernel(el.module.force_kernel, zk, len(p)), p, float(meff[i])))

    def scanner(self, ilen: np.ndarray, irate: np.ndarray) -> Callable[..., tuple[int, float, float]]:
        """scan(sens, h, top, top_new, h_small, full) → (j, need_j, up) over these springs
        (:func:`_scan_kernel`), ``ilen``/``irate`` the sensor columns of every element."""
        if not self.items:
            return lambda sens, h, top, top_new, h_small, full: (-1, top, top_new)
        f = _scan_kernel([a for _, a, _, _ in self.items], [len(p) for _, _, p, _ in self.items])
        il = np.array([ilen[i] for i, _, _, _ in self.items], dtype=np.int64)
        ir = np.array([irate[i] for i, _, _, _ in self.items], dtype=np.int64)
        me = np.array([m for _, _, _, m in self.items])
        flat = tuple(float(x) for _, _, p, _ in self.items for x in p)
        acc = _timestep.HOT

        def scan(sens: np.ndarray, h: float, top: float, top_new: float, h_small: float,
                 full: bool) -> tuple[int, float, float]:
            return f(sens, il, ir, me, float(h), float(top), float(top_new), float(h_small), full, acc, _PROBES, 1e-7,
                     *flat)
        return scan


def needed_step(model: SeatModel, L: np.ndarray, V: np.ndarray, meff: np.ndarray, h: float, *, h_small: float,
                h_large: float, checked: _Checked | None = None) -> np.ndarray:
    """The largest accurate step at each sample, s, shape (n,), clipped to [h_small, h_large].

    L, V: (n, n_elements) element lengths (m) and rates (m/s); h: the step being taken (it sets
    the reach ±2|V|h probed around each length).  For each spring e: HOT·√(m_eff,e/k_e), k_e
    the largest tangent stiffness at five probes within the reach
    (:data:`~sms_mj.engine.timestep.HOT`), m_eff the constrained effective mass; h_small
    (the reference step, which resolves the jumps) where the reach crosses any zone boundary
    of a law with a force jump, or where a probe lies past the law's own limit (no finite
    force there).  Springs without zones whose largest stiffness allows h_large everywhere
    are skipped."""
    out = np.full(L.shape[0], float(h_large))
    checked = checked or _Checked(model, meff, h_large)
    for i, allow, p, me in checked.items:
        out = np.minimum(out, [allow(float(x), float(v), float(h), _timestep.HOT, me, float(h_small), _PROBES, 1e-7, *p)
                               for x, v in zip(L[:, i], V[:, i])])
    return out


def hot(model: SeatModel, L: np.ndarray, V: np.ndarray, meff: np.ndarray, h_large: float, *,
        h_small: float = 0.0) -> np.ndarray:
    """Boolean (n,): the samples at which the large step h_L would be inaccurate
    (:func:`needed_step` < h_L)."""
    return needed_step(model, L, V, meff, h_large, h_small=h_small, h_large=h_large) < h_large * (1 - 1e-9)


StopRule = Callable[["SeatPhysics", np.ndarray], bool]  # stop(physics, sensordata row) → True: the run ends there


def step(m: Any, d: Any, model: SeatModel, ph: SeatPhysics, *, duration: float, h_small: float, h_large: float,
         meff: np.ndarray, stop: StopRule | None = None, stop_after: float = 0.0, breaks: ArrayLike | None = None,
         rest_until: float = 0.0, quiet_from: float = math.inf,
         h_quiet: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, int]:
    """Step ``m``/``d`` (a compiled model and its data, MuJoCo) for ``duration`` s, on until a
    step starts at or after it, the step following the state (the rule in the module
    docstring; measurements and reasons: ``docs/engine.md``, "Adaptive stepping").

    Each chunk is taken at the current step h (:meth:`_Stepping.chunk`); the first sample whose
    :func:`needed_step` is below h cuts it one sample before, and the run goes on from there at
    the step that sample needs (at least h_small, where nothing is rejected); after an
    accepted chunk the step becomes what its last sample allows (:func:`_step_change`).  The
    closures' (equality constraints') time constant τ_L, as the caller set it on ``m``
    (τ_L = h_large/2), follows the step: h/2, within [max(h_small, TC_SPAN·τ_L), τ_L], the
    state rescaled at each change (:func:`rescale_closures`).

    h_small, h_large: the reference and the large step, s; meff: the elements' constrained
    masses, kg, (n_elements,).  breaks: sorted times (s, on the run's clock ``d.time``) that no
    step crosses (:meth:`~sms_mj.engine.deck.DeckExcitation.breakpoints`): a chunk ends on the
    next one, with one short step where less than one step of h is left; a run of breaks
    spaced equally closer than h is stepped at their spacing.  stop: asked on the samples
    every STOP_EVERY_S from max(stop_after, STOP_EVERY_S) s.  rest_until (s): the caller's
    statement that the run starts from its static equilibrium and that the deck input is zero
    until then (:meth:`~sms_mj.engine.deck.DeckExcitation.rest_until`): the large steps wholly
    inside it are not taken, their samples the starting state, counted as large steps (only
    where the state has no speed, its acceleration would move it by less than REST_DRIFT, and
    the stop is not asked before it).  quiet_from (s), h_quiet: from ``quiet_from`` the deck
    input is zero for good and the steps may grow past h_large up to h_quiet (h_large·2^j,
    :func:`~sms_mj.engine.timestep.quiet_step`) by the same rule, the closures' time constant
    following up to h_quiet/2.

    Returns (t (N,) s, sensordata (N, nsensordata), qpos (N, nq), small_steps, large_steps):
    the sensors of the state each step starts from, at that state's time; small steps are all
    those below h_large."""
    run = _Stepping(m, d, model, ph, duration=duration, h_small=h_small, h_large=h_large, meff=meff, stop=stop,
                    stop_after=stop_after, breaks=breaks, quiet_from=quiet_from, h_quiet=h_quiet)
    run.skip_rest(rest_until, duration)
    while run.chunk():
        pass
    return run.outputs()


def _step_change(j: int, need_j: float, up: float, h: float, nstep: int, n_chunk: int, *, h_small: float,
                 top: float, top_new: float) -> tuple[int, float, int]:
    """The step-level change after a chunk of ``nstep`` steps at h, from its scan (j, need_j,
    up: :func:`_scan_kernel`): (samples kept, the next step, the next chunk's steps).  A hot
    sample j cuts the chunk one sample before it, the run goes on at the level it needs
    (:func:`_level`, under the ceiling ``top``) in short chunks (FIRST_CHUNK); else the chunk
    is kept whole, the next chunk GROWTH times longer, and the step goes up as far as the last
    sample allows under the next ceiling ``top_new`` (never down)."""
    keep = nstep
    n_chunk = min(GROWTH * n_chunk, 1 << 16)
    if j >= 0:
        keep = max(j - 1, 0)  # cut one sample before the first that needs a smaller step
        # on at the step that sample needs (or the reference step)
        h_next = _level(need_j, h_small, top)
        n_chunk = FIRST_CHUNK  # feel the way back up in short chunks
    elif h >= top_new:
        h_next = h
    else:  # up again as far as the last sample allows at the ceiling's reach
        h_next = max(_level(up, h_small, top_new), h)
    return keep, h_next, n_chunk


class _Stepping:
    """One :func:`step` run: its fixed bounds and what changes chunk by chunk (the state, the
    step h, the chunk length, the next breakpoint and stop check, the step and closures' time
    constant the model is set for, and the kept samples).  Times in s on the run's clock."""

    def __init__(self, m: Any, d: Any, model: SeatModel, ph: SeatPhysics, *, duration: float, h_small: float,
                 h_large: float, meff: np.ndarray, stop: StopRule | None, stop_after: float,
                 breaks: ArrayLike | None, quiet_from: float, h_quiet: float | None) -> None:
        self.m, self.d, self.ph, self.stop = m, d, ph, stop
        self.spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        self.state = np.empty(mujoco.mj_stateSize(m, self.spec))
        mujoco.mj_getState(m, d, self.state, self.spec)
        self.t0 = t0 = float(self.state[0])
        ilen = np.array([ph.sensor_slice(f"{e.name}_length") for e in model.elements])
        irate = np.array([ph.sensor_slice(f"{e.name}_rate") for e in model.elements])
        # the kept samples, chunk by chunk: (the state the chunk started from, its states, the
        # number kept) and its sensor rows; the states each kept step starts from are the chunk's
        # start and then its first keep − 1 states
        self.pieces: list[tuple[np.ndarray, np.ndarray, int]] = []
        self.sds: list[np.ndarray] = []
        self.rest_rows: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.counts = {"small": 0, "large": 0}
        self.h_small, self.h_large = h_small, h_large
        self.h_quiet = max(h_large, h_quiet or h_large)
        self.scan = _Checked(model, meff, self.h_quiet).scanner(ilen, irate)
        self.h = h_large
        self.n_chunk = max(1, int(round(LARGE_CHUNK_S / h_large)))
        self.end = t0 + (duration + h_large) * (1 + 1e-12)  # the last step then starts at or after ``duration``
        self.tiny = 1e-6 * h_small  # s: a breakpoint closer than this to the current time is reached
        self.breaks = np.asarray(breaks if breaks is not None else (), dtype=float)
        self.b = 0  # the first break after the current time (time only moves on)
        self.next_check = t0 + max(stop_after, STOP_EVERY_S)  # s: the next sample the stop is asked about
        self.tc_large = m.eq_solref[:, 0].copy()  # τ_L of each closure, the run's (simulate sets it)
        self.t_quiet = t0 + quiet_from - self.tiny if self.h_quiet > h_large else math.inf
        self.set_h: float | None = None  # the step the model is set for
        self.set_tc: tuple[float, float] | None = None  # the (level, ceiling) its closures are set for

    def ceiling(self, t: float) -> float:
        """The largest step at time t: h_quiet once the deck is quiet for good, else h_large."""
        return self.h_quiet if t >= self.t_quiet else self.h_large

    def skip_rest(self, rest_until: float, duration: float) -> None:
        """Take the large steps wholly inside ``rest_until`` as the starting state (:func:`step`)."""
        m, d, h_large, t0 = self.m, self.d, self.h_large, self.t0
        k_rest = int(math.floor(min(rest_until, duration) / h_large + 1e-9))
        if self.stop is not None and self.next_check < t0 + rest_until:
            k_rest = 0  # a stop is asked inside the rest: those samples are stepped, as the stop sees them
        if k_rest >= 1:
            mujoco.mj_forward(m, d)  # the sensors of the starting state, as the first step would give them
            # at rest indeed: no speed, and the acceleration left would move it less than REST_DRIFT
            still = (not np.any(d.qvel)
                     and 0.5 * float(np.max(np.abs(d.qacc), initial=0.0)) * (k_rest * h_large) ** 2 <= REST_DRIFT)
            k_rest = k_rest if still else 0
        if k_rest >= 1:
            self.rest_rows = (t0 + h_large * np.arange(k_rest), np.tile(d.sensordata, (k_rest, 1)),
                              np.tile(d.qpos, (k_rest, 1)))
            self.counts["large"] += k_rest
            self.state[0] = t0 + k_rest * h_large

    def _chunk_steps(self, now: float, left: float, h: float) -> tuple[int, float]:
        """(steps, their step) of the next chunk from ``now``, ``left`` s before the end, at h:
        about as many steps at any large level, and none across the next breakpoint (the chunk
        ends on it: a short step onto it, or a run of equally spaced breaks at their spacing)."""
        chunk = LARGE_CHUNK_S * h / self.h_large if h >= self.h_large else SMALL_CHUNK_S
        nstep = max(1, min(self.n_chunk, int(round(chunk / h)), int(math.floor(left / h + 0.5))))
        h_take = h
        breaks, nb, tiny = self.breaks, self.breaks.size, self.tiny
        while self.b < nb and breaks[self.b] <= now + tiny:
            self.b += 1
        b = self.b
        if b < nb and now + nstep * h > breaks[b] + tiny:  # no step across a breakpoint: the chunk ends on it
            k = int(math.floor((breaks[b] - now) / h + 1e-9))
            if k >= 1:
                nstep = k
            else:  # one short step onto it, or a run of equally spaced breaks at their spacing
                gap = float(breaks[b] - now)
                run = 1
                while (b + run < nb and run < max(1, int(round(chunk / gap)))
                       and abs(breaks[b + run] - breaks[b + run - 1] - gap) < tiny):
                    run += 1
                nstep, h_take = run, gap
        return nstep, h_take

    def _set_model(self, now: float, h: float, h_take: float) -> float:
        """Set the model's step to ``h_take`` and its closures' time constant to h/2 of the level
        h (not of a short step onto a break), within [max(h_S/EQ_TC_SMALL, TC_SPAN·τ_L),
        τ_L·top/h_L], each only where it changes, the state rescaled to the new time constant
        (:func:`rescale_closures`); returns the ceiling ``top`` at ``now``."""
        m = self.m
        if h_take != self.set_h:
            m.opt.timestep = self.set_h = h_take
        top = self.ceiling(now)
        if m.neq and (h, top) != self.set_tc:
            tc_large = self.tc_large
            tc_old = m.eq_solref[:, 0].copy()
            m.eq_solref[:, 0] = np.maximum(self.h_small / EQ_TC_SMALL, np.maximum(TC_SPAN * tc_large,
                                                                          np.minimum(tc_large * (top / self.h_large),
                                                                                     h / 2.0)))
            self.set_tc = (h, top)
            if np.any(m.eq_solref[:, 0] != tc_old):
                self.state = rescale_closures(m, self.d, self.state, self.spec, tc_old, m.eq_solref[:, 0].copy())
        return top

    def chunk(self) -> bool:
        """One chunk's stepping: the steps from the current state, the hot-sample check of its
        samples (the compiled scan), the step-level change, and the samples kept; False once
        the run is over (its end reached, a state not finite, or the stop)."""
        now = float(self.state[0])
        left = self.end - now
        if left < 0.5 * self.h:
            if left < 0.5 * self.h_small:
                return False
            self.h = max(self.h_small, left)
        h = self.h
        nstep, h_take = self._chunk_steps(now, left, h)
        top = self._set_model(now, h, h_take)
        st, sens = _roll(self.m, self.d, self.state, nstep)
        top_new = self.ceiling(float(st[nstep - 1, 0]))  # the ceiling where the next chunk starts
        # the first sample that needs a smaller step than h (none checked at h_small), and
        # what the last sample allows at the next ceiling's reach
        j, need_j, up = self.scan(sens, h, top, top_new, self.h_small, h > self.h_small)
        keep, self.h, self.n_chunk = _step_change(j, need_j, up, h, nstep, self.n_chunk, h_small=self.h_small,
                                                  top=top, top_new=top_new)
        if not keep:
            return True
        return self._keep(st, sens, keep, h_take)

    def _keep(self, st: np.ndarray, sens: np.ndarray, keep: int, h_take: float) -> bool:
        """Keep the chunk's first ``keep`` samples and move the state on to the last; then the
        stop, on the kept samples, every STOP_EVERY_S from stop_after.  False where the run ends."""
        kind = "large" if h_take >= self.h_large else "small"
        self.pieces.append((self.state, st, keep))
        self.sds.append(sens[:keep])
        self.counts[kind] += keep
        start, self.state = self.state, st[keep - 1]
        if not math.isfinite(float(self.state.sum())) and not np.all(np.isfinite(self.state)):
            return False
        # the times of the states sens[:keep] belong to are the chunk's start and st[:keep − 1]
        if self.stop is None or not (st[keep - 2, 0] if keep > 1 else start[0]) >= self.next_check - self.tiny:
            return True
        i = self._stopped_at(start, st, sens, keep)
        if i < keep:  # stopped at sample i: drop the samples after it
            self.counts[kind] -= keep - (i + 1)
            self.pieces[-1], self.sds[-1] = (start, st, i + 1), sens[:i + 1]
            self.state = st[i]
            return False
        return True

    def _stopped_at(self, start: np.ndarray, st: np.ndarray, sens: np.ndarray, keep: int) -> int:
        """The first kept sample at or past each stop check at which the stop says True, or
        ``keep`` where none does (the next check moved on past each sample asked)."""
        assert self.stop is not None
        tiny = self.tiny
        t_row = np.concatenate([start[:1], st[:keep - 1, 0]])
        i = int(np.searchsorted(t_row, self.next_check - tiny))  # the first sample at or past the check
        while i < keep:
            if self.stop(self.ph, sens[i]):
                break
            self.next_check = float(t_row[i]) + STOP_EVERY_S
            i = int(np.searchsorted(t_row, self.next_check - tiny))
        return i

    def outputs(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, int]:
        """Leave ``d`` at the last state and the closures at τ_L; :func:`step`'s outputs."""
        m = self.m
        mujoco.mj_setState(m, self.d, np.ascontiguousarray(self.state), self.spec)
        m.eq_solref[:, 0] = self.tc_large
        rest_rows, pieces, sds = self.rest_rows, self.pieces, self.sds
        if rest_rows is None and not pieces:
            return np.zeros(0), np.zeros((0, m.nsensordata)), np.zeros((0, m.nq)), 0, 0
        rows = np.concatenate([x for p0, st, keep in pieces for x in (p0[None, :1 + m.nq], st[:keep - 1, :1 + m.nq])]
                              or [np.zeros((0, 1 + m.nq))])
        t_out, qp_out, sd_out = rows[:, 0], rows[:, 1:], np.concatenate(sds or [np.zeros((0, m.nsensordata))])
        if rest_rows is not None:
            t_out = np.concatenate([rest_rows[0], t_out])
            sd_out = np.concatenate([rest_rows[1], sd_out])
            qp_out = np.concatenate([rest_rows[2], qp_out])
        return t_out - self.t0, sd_out, qp_out, self.counts["small"], self.counts["large"]


def rescale_closures(m: Any, d: Any, state: np.ndarray, spec: Any, tc_old: np.ndarray,
                     tc_new: np.ndarray) -> np.ndarray:
    """The state ``state`` (``spec``, MuJoCo's state vector) with each closure's (equality
    constraint's) violation r scaled by (τ₂/τ₁)² and its rate ṙ by τ₂/τ₁, for a change of its
    time constant from ``tc_old`` τ₁ to ``tc_new`` τ₂ (s, (neq,)); a fresh array.

    MuJoCo drives a soft equality row (impedance d constant: solimp's d0 = d_width) to the
    reference acceleration a_ref = −b ṙ − k r, b = 2/(d τ), k = 1/(d τ ζ)²; so k ∝ 1/τ² and
    b ∝ 1/τ, and the scaled (r, ṙ) give the same a_ref under τ₂ as (r, ṙ) gave under τ₁.
    Without it, a change of time constant while a closure is violated changes its restoring
    acceleration by r(1/τ₂² − 1/τ₁²) at once, a kick to the linkage that the seat's
    accelerometer reads (5 g on the identified coil seat A where the step fell from 8 ms to
    0.5 ms, which the output spline rang into 22 g).  The changes of position and velocity are
    the least-kinetic-energy ones, δ = M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁺ Δ (J the equality rows' Jacobian, M
    the mass matrix): Newton steps on the positions until the violations are within
    RESCALE_RTOL of their targets (at most RESCALE_ITER), then one linear step on the
    velocities with J at the new positions (ṙ is small against J's change times the speed)."""
    mujoco.mj_setState(m, d, np.ascontiguousarray(state), spec)
    mujoco.mj_fwdPosition(m, d)
    rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    if not rows.size:
        return state.copy()
    ratio = (np.asarray(tc_new, float) / np.asarray(tc_old, float))[d.efc_id[rows]]
    J = _timestep.equality_rows_jacobian(m, d, rows)
    r_goal, rdot_goal = ratio ** 2 * d.efc_pos[rows], ratio * (J @ d.qvel)
    for _ in range(RESCALE_ITER):
        miss = r_goal - d.efc_pos[rows]
        if np.all(np.abs(miss) <= RESCALE_RTOL * np.abs(r_goal) + 1e-15):
            break
        mujoco.mj_integratePos(m, d.qpos, _least_energy(m, d, J, miss), 1.0)
        mujoco.mj_fwdPosition(m, d)
        J = _timestep.equality_rows_jacobian(m, d, rows)
    d.qvel[:] += _least_energy(m, d, J, rdot_goal - J @ d.qvel)
    out = np.empty_like(state)
    mujoco.mj_getState(m, d, out, spec)
    return out


def _least_energy(m: Any, d: Any, J: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The joint velocity (or position step) δ of least kinetic energy with J δ = target:
    M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ target (M factorised by MuJoCo at d's positions; the pseudo-inverse
    where closures are redundant)."""
    JMi = np.empty(J.shape)
    mujoco.mj_solveM(m, d, JMi, np.ascontiguousarray(J))  # rows M⁻¹ J_i (M symmetric): J M⁻¹
    MiJt = JMi.T
    A = J @ MiJt
    try:
        x = np.linalg.solve(A, target)
    except np.linalg.LinAlgError:
        x = np.linalg.lstsq(A, target, rcond=1e-12)[0]
    return MiJt @ x


_ROLL: dict[str, Any] = {}
_CTRL = mujoco.mjtState.mjSTATE_CTRL.value


def _roll(m: Any, d: Any, state: np.ndarray, nstep: int) -> tuple[np.ndarray, np.ndarray]:
    """``nstep`` steps of ``m``/``d`` from ``state`` on this thread with ``mujoco.rollout``
    (one pool-less ``Rollout`` per process, outputs preallocated, shape checks skipped: the
    shapes are this function's own).  Returns (states (nstep, nstate), sensordata (nstep,
    nsensordata)), fresh arrays."""
    from mujoco import rollout

    r = _ROLL.get("r")
    if r is None:
        r = _ROLL["r"] = rollout.Rollout(nthread=0)
    st = np.empty((1, nstep, state.size))
    sens = np.empty((1, nstep, m.nsensordata))
    r.rollout([m], [d], np.ascontiguousarray(state[None, :]), None, control_spec=_CTRL, skip_checks=True, nstep=nstep,
              state=st, sensordata=sens)
    return st[0], sens[0]


def resample(t: ArrayLike, columns: np.ndarray, h: float, *,
             breaks: Sequence[float] | np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``columns`` (N, k) at increasing times ``t`` (N,) on the uniform grid 0, h, 2h, … up to
    t[-1]: returns (grid (n,), (n, k) column-major), a not-a-knot cubic spline through the
    samples (:class:`Spline`, every column evaluated)."""
    sp = Spline(t, columns, h, breaks=breaks)
    return np.arange(sp.n) * h, sp.columns(0, columns.shape[1])


class Spline:
    """The not-a-knot cubic spline through ``columns`` (N, k) at increasing times ``t`` (N,),
    for the uniform grid 0, h, 2h, … up to t[-1] (``n`` samples); :meth:`columns` evaluates
    a range of its columns there, :meth:`rows` some grid samples of them.  Its error on a mode
    of frequency ω sampled at step h is about (hω)⁴/384 of its amplitude (linear
    interpolation would lose up to (hω)²/8 at a peak).

    breaks: optional times (s) where the signals may have a kink (the deck input's
    breakpoints, which :func:`step` lands a sample on): the spline is then taken piecewise,
    one per stretch between the breaks that are sample times, so that no piece smooths
    over a kink (one spline through a kink rings on both sides of it: 0.02 g of seat
    acceleration 10 ms before a sea state's free fall, where the seat is at rest).  A piece
    of 2 or 3 samples is a line or a parabola.  The pieces are built at construction by
    :func:`_pieces` (scipy ``CubicSpline``'s equations: the work of N samples); a column's
    evaluation is the work of n grid samples (:func:`_eval_uniform`), done only for the
    columns asked for."""

    def __init__(self, t: ArrayLike, columns: ArrayLike, h: float, *,
                 breaks: Sequence[float] | np.ndarray | None = None) -> None:
        t = np.ascontiguousarray(t, dtype=float)
        y = np.ascontiguousarray(columns, dtype=float)
        self.h, self.k = float(h), y.shape[1]
        self.n = int(math.floor(t[-1] / h * (1 + 1e-12))) + 1
        self._t, self._first = t, (y[:1] if t.size < 2 else None)
        self._piece: np.ndarray | None = None
        self._dx: np.ndarray | None = None
        if t.size < 2:
            return
        cuts = [0]
        if breaks is not None and len(breaks):
            b = np.asarray(breaks, dtype=float)
            i = np.clip(np.searchsorted(t, b), 0, t.size - 1)
            near = np.abs(t[i] - b) <= 1e-9 * max(1.0, float(t[-1]))
            cuts += sorted({int(j) for j in i[near] if 0 < j < t.size - 1})
        cuts.append(t.size - 1)
        self._c = np.empty((self.k, t.size - 1, 4))
        _kernels.fast(_pieces, 8 * y.size)(t, y, np.asarray(cuts, dtype=np.int64), self._c)

    def _located(self) -> tuple[np.ndarray, np.ndarray]:
        if self._piece is None or self._dx is None:
            self._piece, self._dx = np.empty(self.n, dtype=np.int64), np.empty(self.n)
            _kernels.fast(_locate, self.n)(self._t, self.h, self._piece, self._dx)
        return self._piece, self._dx

    def columns(self, lo: int, hi: int, n: int | None = None) -> np.ndarray:
        """Columns lo … hi−1 on the grid's first ``n`` samples (default: all): (n, hi − lo),
        column-major."""
        n = self.n if n is None else min(int(n), self.n)
        out = np.empty((n, hi - lo), order="F")  # column-major: each signal contiguous
        if self._first is not None:
            out[:] = self._first[:, lo:hi]
            return out
        piece, dx = self._located()
        _kernels.fast(_eval_uniform, out.size)(self._c[lo:hi], piece[:n], dx[:n], out)
        return out

    def rows(self, lo: int, hi: int, idx: ArrayLike) -> np.ndarray:
        """Columns lo … hi−1 at grid samples ``idx`` (m,): (m, hi − lo)."""
        idx = np.asarray(idx, dtype=np.int64)
        if self._first is not None:
            return np.repeat(self._first[:, lo:hi], idx.size, axis=0)
        piece, dx = self._located()
        out = np.empty((idx.size, hi - lo), order="F")
        _kernels.fast(_eval_uniform, out.size)(self._c[lo:hi], piece[idx], dx[idx], out)
        return out


@kernel
def _pieces(t, y, cuts, c):
    """Fill ``c`` (k, N−1, 4) with the ``PPoly`` coefficients (per column and piece, highest
    power first) of the not-a-knot cubic spline through (t, y) on each stretch
    t[cuts[i]] … t[cuts[i+1]] (scipy ``CubicSpline``'s equations for the slopes, a
    tridiagonal system solved by elimination; 2 samples: the line, 3: the parabola)."""
    k = y.shape[1]
    for p in range(cuts.size - 1):
        a, z = cuts[p], cuts[p + 1]
        n = z - a + 1
        s = np.empty((n, k))  # the slopes at the samples
        if n == 2:
            for j in range(k):
                d = (y[z, j] - y[a, j]) / (t[z] - t[a])
                s[0, j] = d
                s[1, j] = d
        elif n == 3:
            h0, h1 = t[a + 1] - t[a], t[a + 2] - t[a + 1]
            for j in range(k):
                d0 = (y[a + 1, j] - y[a, j]) / h0
                d1 = (y[a + 2, j] - y[a + 1, j]) / h1
                q = (d1 - d0) / (h0 + h1)  # the parabola's half second derivative
                s[0, j] = d0 - q * h0
                s[1, j] = d0 + q * h0
                s[2, j] = d1 + q * h1
        else:
            lo = np.empty(n)
            di = np.empty(n)
            up = np.empty(n)
            rhs = np.empty((n, k))
            dx0, dx1 = t[a + 1] - t[a], t[a + 2] - t[a + 1]
            w = t[a + 2] - t[a]
            lo[0], di[0], up[0] = 0.0, dx1, w
            for j in range(k):
                d0 = (y[a + 1, j] - y[a, j]) / dx0
                d1 = (y[a + 2, j] - y[a + 1, j]) / dx1
                rhs[0, j] = ((dx0 + 2.0 * w) * dx1 * d0 + dx0 * dx0 * d1) / w
            for i in range(1, n - 1):
                hl, hr = t[a + i] - t[a + i - 1], t[a + i + 1] - t[a + i]
                lo[i], di[i], up[i] = hr, 2.0 * (hl + hr), hl
                for j in range(k):
                    dl = (y[a + i, j] - y[a + i - 1, j]) / hl
                    dr = (y[a + i + 1, j] - y[a + i, j]) / hr
                    rhs[i, j] = 3.0 * (hr * dl + hl * dr)
            dxm, dxl = t[z - 1] - t[z - 2], t[z] - t[z - 1]
            w = t[z] - t[z - 2]
            lo[n - 1], di[n - 1], up[n - 1] = w, dxm, 0.0
            for j in range(k):
                dm = (y[z - 1, j] - y[z - 2, j]) / dxm
                dl = (y[z, j] - y[z - 1, j]) / dxl
                rhs[n - 1, j] = (dxl * dxl * dm + (2.0 * w + dxl) * dxm * dl) / w
            for i in range(1, n):  # forward elimination
                m = lo[i] / di[i - 1]
                di[i] -= m * up[i - 1]
                for j in range(k):
                    rhs[i, j] -= m * rhs[i - 1, j]
            for j in range(k):
                s[n - 1, j] = rhs[n - 1, j] / di[n - 1]
            for i in range(n - 2, -1, -1):
                for j in range(k):
                    s[i, j] = (rhs[i, j] - up[i] * s[i + 1, j]) / di[i]
        for i in range(n - 1):  # the Hermite pieces, as scipy's CubicHermiteSpline
            hi = t[a + i + 1] - t[a + i]
            for j in range(k):
                d = (y[a + i + 1, j] - y[a + i, j]) / hi
                t1 = (s[i, j] + s[i + 1, j] - 2.0 * d) / hi
                c[j, a + i, 0] = t1 / hi
                c[j, a + i, 1] = (d - s[i, j]) / hi - t1
                c[j, a + i, 2] = s[i, j]
                c[j, a + i, 3] = y[a + i, j]


@kernel
def _locate(x, h, piece, dx):
    """For the grid g = i·h, i = 0 … len(piece)−1: the piece j of breakpoints ``x`` (N,) that
    holds g (x_j ≤ g < x_{j+1}; points past x[-1] in the last piece, as ``PPoly`` does), into
    ``piece``, and g − x_j into ``dx``."""
    j = 0
    last = x.size - 2
    for i in range(piece.size):
        g = i * h
        while j < last and g >= x[j + 1]:
            j += 1
        piece[i] = j
        dx[i] = g - x[j]


@kernel
def _eval_uniform(c, piece, dxs, out):
    """out[i] = the piecewise cubic (coefficients ``c`` (k, N−1, 4), scipy's ``PPoly``
    coefficients per column: on piece j column q is Σ_m c[q, j, m]·dx^(3−m)) at the point
    ``dxs[i]`` into piece ``piece[i]`` (:func:`_locate`)."""
    for col in range(out.shape[1]):  # column by column: ``out`` is column-major
        for i in range(out.shape[0]):
            j = piece[i]
            dx = dxs[i]
            out[i, col] = ((c[col, j, 0] * dx + c[col, j, 1]) * dx + c[col, j, 2]) * dx + c[col, j, 3]
