"""Sweep files, schema ``sms-mj-sweep/1``: the frozen spec, its one validating loader and the
run list.

The schema (every key, its type, unit and default) is in ``docs/formats.md``.  :func:`load`
(a file, or its parsed TOML) and :func:`parse` (the parsed TOML) check every key before any
run and return a :class:`SweepSpec`: frozen dataclasses all the way down, its mappings
read-only (``types.MappingProxyType``).  A bad key is refused with :class:`InputError`
naming the file, the table, the key and what is accepted.  Each run gets its own seed from
``numpy.random.SeedSequence(seed).spawn`` in design order, so its results do not depend on
the number of workers or the scheduler.
"""
from __future__ import annotations

import dataclasses
import itertools
import math
import tomllib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, Literal, NoReturn, TypeVar, cast

import numpy as np

from sms_mj.errors import InputError

SCHEMA = "sms-mj-sweep/1"
DEFAULT_SWEEP = Path(__file__).resolve().parents[1] / "data" / "default-sweep.toml"  # the main job, embedded
TOP = {"schema", "model", "duration_s", "seed", "design", "samples", "repeats", "params", "sea", "exposure",
       "occupant", "equipment_kg", "belted", "crn", "criteria"}
SEA_KEYS = {"craft", "speed_kn", "hs_m", "tp_s", "p_slam", "threshold_g", "a_mean_g", "lift_g", "lift_s", "station_m",
            "record", "units", "mode"}
MAX_RUNS = 10_000  # runs of one sweep file, unless allow_large
MAX_SEA_S = 1.0e6  # s: total simulated sea time of one sweep file (runs × duration_s), unless allow_large
SEA_NUMBERS = ("speed_kn", "hs_m", "tp_s", "p_slam", "threshold_g", "a_mean_g", "lift_g", "lift_s", "station_m")
SEAT_PARAMS = ("setting_pct", "occupant_kg", "occupant", "equipment_kg", "belted")
# The occupant of a seat sweep that names none: the published seated-human model
# (sms_mj.occupants.DEFAULT), unbelted unless ``belted = true``.  ``occupant = "rigid"`` takes
# the thesis' welded mass, about a fifth of the run time (docs/occupant.md, "Cost").
SWEEP_OCCUPANT = "boileau-rakheja"

Design = Literal["grid", "random"]
Stepping = Literal["reference", "adaptive"]
Units = Literal["si", "g"]
RecordMode = Literal["replay", "bootstrap"]
Value = float | int | str  # a parameter's value: a number (SI) or a name
Err = Callable[[str, str, str], InputError]  # err(table, key, message): the error naming file, table and key
K = TypeVar("K")
V = TypeVar("V")


class _ReadOnly:
    """Pickles a frozen dataclass whose read-only mappings (``MappingProxyType``, which
    pickle refuses) are carried as dicts and made read-only again on arrival, so a spec
    travels to a process pool or a Dask worker."""

    def __getstate__(self) -> dict:
        return {k: dict(v) if isinstance(v, MappingProxyType) else v for k, v in self.__dict__.items()}

    def __setstate__(self, state: dict) -> None:
        for k, v in state.items():
            object.__setattr__(self, k, MappingProxyType(v) if isinstance(v, dict) else v)


def read_only(d: Mapping[K, V] | Iterable[tuple[K, V]]) -> Mapping[K, V]:
    """A read-only copy of ``d`` (a mapping or (key, value) pairs): ``types.MappingProxyType``
    over a new dict, in its order."""
    return MappingProxyType(dict(d))


def plain(v: Any) -> Any:
    """``v`` as plain JSON-able data: dataclasses and mappings as dicts (in field or key
    order), tuples and lists as lists; other values as they are."""
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
    if isinstance(v, Mapping):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, (tuple, list)):
        return [plain(x) for x in v]
    return v


@dataclass(frozen=True)
class Range:
    """A random design's range of one parameter, ``{min = a, max = b}``: each draw uniform on
    [min, max] (the parameter's SI unit)."""

    min: float
    max: float


@dataclass(frozen=True)
class SeaAxes:
    """``[sea]`` of a synthetic sea state (:mod:`sms_mj.waves.seastate`): each key an axis, the
    tuple of its values (one value: an axis of one), the defaults filled in.  Units: speed kn,
    heights m, periods and lift length s, accelerations g, station m forward of the LCG;
    ``tp_s`` and ``a_mean_g`` None: the law's own (5.00·√H1/3, Savitsky–Brown)."""

    craft: tuple[str, ...]
    speed_kn: tuple[float, ...]
    hs_m: tuple[float, ...]
    tp_s: tuple[float | None, ...]
    p_slam: tuple[float, ...]
    threshold_g: tuple[float, ...]
    a_mean_g: tuple[float | None, ...]
    lift_g: tuple[float, ...]
    lift_s: tuple[float, ...]
    station_m: tuple[float, ...]

    def size(self) -> int:
        """The number of sea points (:meth:`points`), without building them."""
        return math.prod(len(getattr(self, f.name)) for f in dataclasses.fields(self))

    def points(self) -> tuple[Mapping[str, Any], ...]:
        """Every combination of the axes (the last key varying fastest), each a read-only
        {key: value} in the keys' order."""
        names = [f.name for f in dataclasses.fields(self)]
        return tuple(read_only(zip(names, c)) for c in itertools.product(*(getattr(self, n) for n in names)))


@dataclass(frozen=True)
class RecordSea:
    """``[sea]`` of a deck record: its path (a relative one taken from the sweep file's
    folder), its units (``"si"``: m/s², ``"g"``) and ``mode``: ``"replay"`` (as it is) or
    ``"bootstrap"`` (its impact cycles drawn with replacement, :mod:`sms_mj.sweep.sources`)."""

    record: str
    units: Units = "si"
    mode: RecordMode = "replay"

    def size(self) -> int:
        """The number of sea points: one."""
        return 1

    def points(self) -> tuple[Mapping[str, Any], ...]:
        """The one sea point, {record, units, mode}."""
        return (read_only({"record": self.record, "units": self.units, "mode": self.mode}),)


@dataclass(frozen=True)
class Run(_ReadOnly):
    """One run of a sweep: its number (design order), seed, repeat, the model parameters of its
    design point (``model`` among them where the sweep compares seats) and its sea point."""

    run: int
    seed: int
    repeat: int
    params: Mapping[str, Value]
    sea: Mapping[str, Any]


@dataclass(frozen=True)
class SweepSpec(_ReadOnly):
    """A checked sweep file (schema ``sms-mj-sweep/1``, ``docs/formats.md``) and its run list.

    ``source``: the file (or the name given to :func:`parse`); ``model``: the model, or the
    seats compared joined by ``+`` (``models``: each); ``duration_s``: sea time per run, s;
    ``seed``, ``design``, ``samples``, ``repeats``, ``crn``: as in the file; ``params``: the
    ``[params]`` axes without ``model`` (a tuple of values, or a :class:`Range` in a random
    design); ``sea``: :class:`SeaAxes` or :class:`RecordSea`; ``exposure``: the ``[exposure]``
    keys given; ``criteria``: every limit of the recommendation (defaults and the file's, in
    that order); ``occupant``, ``equipment_kg`` (kg), ``belted``: the top-level keys (None:
    not given); ``runs``: every :class:`Run`; ``stepping``: the engine's time-step path
    (:func:`sms_mj.engine.simulate.simulate`), set by the caller, not by the file."""

    source: str
    model: str
    models: tuple[str, ...]
    duration_s: float
    seed: int
    design: Design
    samples: int
    repeats: int
    crn: bool
    params: Mapping[str, tuple[Value, ...] | Range]
    sea: SeaAxes | RecordSea
    exposure: Mapping[str, Any]  # checked by Exposure, whose keywords they are
    criteria: Mapping[str, float]
    occupant: str | None
    equipment_kg: float | None
    belted: bool | None
    runs: tuple[Run, ...]
    stepping: Stepping = "adaptive"

    def to_dict(self) -> dict:
        """The spec as plain JSON-able data (:func:`plain`)."""
        return plain(self)


def load(source: str | Path | Mapping[str, Any], *, allow_large: bool = False, occupant: str | None = None,
         equipment_kg: float | None = None, belted: bool | None = None) -> SweepSpec:
    """The checked, frozen spec of a sweep file (a path, UTF-8 TOML) or of its parsed TOML (a
    mapping, named ``<sweep>`` in messages), with its run list (:func:`parse`).
    ``occupant``, ``equipment_kg``, ``belted``: the file's top-level keys of those names,
    replaced where given (the command line's ``--occupant`` …)."""
    if isinstance(source, Mapping):
        d, name = dict(source), "<sweep>"
    else:
        path = Path(source)
        if not path.is_file():
            raise InputError(f"sweep file {path}: no such file")
        try:
            d = tomllib.loads(path.read_bytes().decode("utf-8-sig"))
        except UnicodeDecodeError as e:
            raise InputError(f"sweep file {path}: byte {e.start} is not UTF-8 text") from None
        except tomllib.TOMLDecodeError as e:
            raise InputError(f"sweep file {path}: not valid TOML ({e})") from None
        name = str(path)
    d.update({k: v for k, v in (("occupant", occupant), ("equipment_kg", equipment_kg), ("belted", belted))
              if v is not None})
    return parse(d, name, allow_large=allow_large)


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def parse(d: Any, source: str = "<sweep>", *, allow_large: bool = False) -> SweepSpec:
    """Check a parsed sweep TOML (a dict) completely, before any run, and build the run list.

    Every key is checked for its type (a number is finite and not a boolean; an axis is a
    value or a non-empty list of values), then its range: the sea points through
    :func:`sms_mj.sweep.sources.sea_state_of`, the exposure through
    :class:`~sms_mj.injury.iso2631_5.Exposure`, the parameters by building each distinct
    model.  The number of runs and the total sea time are bounded (MAX_RUNS, MAX_SEA_S)
    before the run list is built; ``allow_large=True`` lifts the bound.  Raises
    :class:`InputError` naming the file, table and key."""
    from sms_mj import seats

    def err(table: str, key: str, msg: str) -> InputError:
        return InputError(f"{source}, {table}, key {key!r}: {msg}")

    if not isinstance(d, dict):
        raise InputError(f"{source}: a sweep is a TOML table, not {type(d).__name__}")
    top = _top_level(d, err)
    for table in ("params", "sea", "exposure", "criteria"):
        _table(d, table, err)
    sea = _sea(d.get("sea", {}), source, err)
    exposure = _exposure(d.get("exposure", {}), source, err)
    params = {k: v for k, v in d.get("params", {}).items() if k != "model"}
    is_seat = [m in seats.SEATS for m in top["models"]]
    body = _occupant_keys(d, params, all(is_seat), any(is_seat), err)
    grid = _grid(params, top["design"], err)
    design, samples, repeats, duration = top["design"], top["samples"], top["repeats"], top["duration_s"]
    # the size of the job, before anything is built
    n_sea = sea.size()
    grid_points = math.prod(len(v) for v in grid.values() if isinstance(v, tuple))  # a grid design has no Range
    n_points = (samples if design == "random" else grid_points) * len(top["models"])
    n_runs = n_points * n_sea * repeats
    if not allow_large and (n_runs > MAX_RUNS or n_runs * duration > MAX_SEA_S):
        raise InputError(f"{source}: {n_points} design points × {n_sea} sea points × {repeats} repeats = {n_runs} "
                         f"runs, {n_runs * duration / 3600:.3g} h of sea: the limits are {MAX_RUNS} runs and "
                         f"{MAX_SEA_S / 3600:.3g} h; make the sweep smaller, or pass --allow-large "
                         "(allow_large=True) if you mean it")
    sea_points = sea.points()
    if isinstance(sea, SeaAxes):  # every sea point is checked now, before any run
        from sms_mj.sweep.sources import sea_state_of

        for pt in sea_points:
            try:
                sea_state_of(pt, duration_s=float(duration), seed=0)
            except InputError as e:
                raise InputError(f"{source}, [sea]: {e}") from None
    points = _design_points(grid, body, top["models"], design, samples, top["seed"], set(seats.SEATS))
    runs = _run_list(points, sea_points, repeats, top["seed"], top["crn"])
    _check_models(points, top["model"], source)
    given = {k: d.get(k) for k in ("occupant", "equipment_kg", "belted")}
    return SweepSpec(source=source, model=top["model"], models=tuple(top["models"]), duration_s=float(duration),
                     seed=top["seed"], design=design, samples=samples, repeats=repeats, crn=top["crn"],
                     params=read_only(grid), sea=sea, exposure=read_only(exposure), criteria=top["criteria"],
                     occupant=given["occupant"],
                     equipment_kg=None if given["equipment_kg"] is None else float(given["equipment_kg"]),
                     belted=given["belted"], runs=runs)


def _table(d: dict, name: str, err: Err) -> dict:
    """Table ``name`` of the sweep ({} where absent), or the error that it is not a table."""
    t = d.get(name, {})
    if not isinstance(t, dict):
        raise err(f"[{name}]", name, f"must be a table [{name}] (got {type(t).__name__})")
    return t


def _top_level(d: dict, err: Err) -> dict:
    """The checked top-level keys: {model, models, crn, criteria, duration_s, design, samples,
    repeats, seed} (the occupant keys: :func:`_occupant_keys`)."""
    from sms_mj import seats
    from sms_mj.models import MODELS
    from sms_mj.sweep.decide import check_criteria

    for k in d:
        if k not in TOP:
            raise err("top level", k, f"unknown key; accepted {', '.join(sorted(TOP))}")
    if d.get("schema") != SCHEMA:
        raise err("top level", "schema", f"must be {SCHEMA!r}")
    known = [*MODELS, *seats.SEATS]
    params_table = d.get("params", {}) if isinstance(d.get("params", {}), dict) else {}
    if "model" in params_table:  # seats compared in one sweep: [params] model = ["seatA-gas", "seatB"]
        if "model" in d:
            raise err("[params]", "model", "given both at the top level and in [params]: give it in one place")
        listed = params_table["model"] if isinstance(params_table["model"], list) else [params_table["model"]]
        if not listed or any(not isinstance(m, str) or m not in known for m in listed):
            raise err("[params]", "model", f"accepted a name or a list of names of {', '.join(known)} "
                      f"(got {params_table['model']!r})")
        model = listed[0] if len(listed) == 1 else "+".join(listed)
        models = listed
    else:
        model = d.get("model", "sdof")
        if not isinstance(model, str) or model not in known:
            raise err("top level", "model", f"unknown model {model!r}; accepted {', '.join(known)}")
        models = [model]
    crn = d.get("crn", True)
    if not isinstance(crn, bool):
        raise err("top level", "crn", f"accepted true or false (got {crn!r})")
    criteria = check_criteria(_table(d, "criteria", err), lambda k, msg: err("[criteria]", k, msg))
    duration = d.get("duration_s", 60.0)
    if not _is_number(duration) or not 5.0 <= duration <= 86400:
        raise err("top level", "duration_s", f"accepted a number 5–86400 s (got {duration!r})")
    design = d.get("design", "grid")
    if design not in ("grid", "random"):
        raise err("top level", "design", f"accepted 'grid' or 'random' (got {design!r})")
    samples, repeats = d.get("samples", 10), d.get("repeats", 1)
    for k, v in (("samples", samples), ("repeats", repeats)):
        if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 100000:
            raise err("top level", k, f"accepted a whole number 1–100000 (got {v!r})")
    seed = d.get("seed", 1)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 63:
        raise err("top level", "seed", f"accepted a whole number 0 to 2^63 − 1 (got {seed!r})")
    return {"model": model, "models": models, "crn": crn, "criteria": read_only(criteria), "duration_s": duration,
            "design": design, "samples": samples, "repeats": repeats, "seed": seed}


def _axis(err: Err, table: str, k: str, v: Any, *, kinds: tuple[Literal["number", "name", "bool"], ...]) -> tuple:
    """A value or a non-empty list of values, each a finite number ('number'), a name
    ('name') or true/false ('bool') as ``kinds`` allows; returns the values as a tuple."""
    vals = v if isinstance(v, list) else [v]
    if not vals:
        raise err(table, k, "an empty list: give at least one value")
    for x in vals:
        if not (("number" in kinds and _is_number(x)) or ("name" in kinds and isinstance(x, str) and x)
                or ("bool" in kinds and isinstance(x, bool))):
            want = " or ".join({"number": "a finite number", "name": "a name", "bool": "true or false"}[q]
                               for q in kinds)
            raise err(table, k, f"{x!r} is not {want}" + (" (nor a list of them)" if isinstance(v, list) else ""))
    return tuple(vals)


def _sea(sea: dict, source: str, err: Err) -> SeaAxes | RecordSea:
    """``[sea]`` checked for its keys and types: a deck record (its file read now, so a bad
    one is refused naming it) or the axes of a synthetic sea (their ranges: :func:`parse`)."""
    for k in sea:
        if k not in SEA_KEYS:
            raise err("[sea]", k, f"unknown key; accepted {', '.join(sorted(SEA_KEYS))}")
    if "record" in sea:
        extra = sorted(set(sea) - {"record", "units", "mode"})
        if extra:
            raise err("[sea]", extra[0], "a record drives the deck itself: with record = \"deck.csv\" only units "
                      "and mode apply")
        if not isinstance(sea["record"], str) or not sea["record"]:
            raise err("[sea]", "record", f"must be a file name (got {sea['record']!r})")
        if sea.get("units", "si") not in ("si", "g"):
            raise err("[sea]", "units", f"accepted 'si' or 'g' (got {sea['units']!r})")
        if sea.get("mode", "replay") not in ("replay", "bootstrap"):
            raise err("[sea]", "mode", f"accepted 'replay' or 'bootstrap' (got {sea['mode']!r})")
        rec = Path(sea["record"])
        if not rec.is_absolute():
            rec = Path(source).parent / rec
        from sms_mj.injury.records import read_seat_record

        read_seat_record(rec, units=sea.get("units", "si"))  # refuse a bad record now, naming it
        return RecordSea(record=str(rec), units=sea.get("units", "si"), mode=sea.get("mode", "replay"))
    for k in ("units", "mode"):
        if k in sea:
            raise err("[sea]", k, "only with record = \"deck.csv\"")
    from sms_mj.waves import pulses, seastate

    defaults = {"speed_kn": 35.0, "hs_m": 1.0, "tp_s": None, "p_slam": 1.0, "threshold_g": seastate.DEFAULT_THRESHOLD_G,
                "a_mean_g": None, "lift_g": pulses.LIFT_G, "lift_s": pulses.LIFT_S, "station_m": 0.0}
    axes = {"craft": _axis(err, "[sea]", "craft", sea.get("craft", "frisc"), kinds=("name",))}
    axes.update({k: _axis(err, "[sea]", k, sea[k], kinds=("number",)) if k in sea else (defaults[k],)
                 for k in SEA_NUMBERS})
    return SeaAxes(**axes)


def _exposure(exposure: dict, source: str, err: Err) -> dict:
    """``[exposure]`` checked by :class:`~sms_mj.injury.iso2631_5.Exposure` (its keys and
    ranges); returns the keys given."""
    from sms_mj.injury.iso2631_5 import Exposure

    fields = set(Exposure.__dataclass_fields__)
    for k in exposure:
        if k not in fields:
            raise err("[exposure]", k, f"unknown key; accepted {', '.join(sorted(fields))}")
    try:
        Exposure(**exposure)
    except InputError as e:
        raise InputError(f"{source}, [exposure]: {e}") from None
    return exposure


def _grid(params: dict, design: Design, err: Err) -> dict[str, tuple[Value, ...] | Range]:
    """The ``[params]`` axes (without ``model``): a tuple of values each, or in a random design
    a :class:`Range` for ``{min = a, max = b}``."""
    grid: dict[str, tuple[Value, ...] | Range] = {}
    for k, v in params.items():
        if design == "random" and isinstance(v, dict):
            if set(v) != {"min", "max"} or not (_is_number(v["min"]) and _is_number(v["max"])) \
                    or not v["min"] <= v["max"]:
                raise err("[params]", k, "a random range is {min = a, max = b}, finite numbers with a ≤ b")
            grid[k] = Range(min=v["min"], max=v["max"])
        else:
            grid[k] = _axis(err, "[params]", k, v, kinds=("bool",) if k == "belted" else ("number", "name"))
    return grid


def _design_points(grid: dict, body: dict, models: list[str], design: Design, samples: int,
                   seed: int, seat_names: set[str]) -> list[dict[str, Value]]:
    """The design points in design order: the grid's every combination, or ``samples`` draws
    (a generator seeded with ``seed``: a range uniform, a list one of its values), each point
    of a seat (a model in ``seat_names``) with the occupant keys ``body`` (a top-level belt
    only on a segmented occupant: it belts those that can wear one); the models compared
    (``models``) outermost."""
    rng = np.random.default_rng(seed)
    points = []
    if design == "grid":
        for combo in itertools.product(*grid.values()):
            points.append(dict(zip(grid, combo)))
    else:
        for _ in range(samples):
            pt = {}
            for k, v in grid.items():
                if isinstance(v, Range):
                    pt[k] = float(rng.uniform(v.min, v.max))
                else:
                    pt[k] = v[int(rng.integers(len(v)))]
            points.append(pt)
    points = [{"model": m, **pt} for m in models for pt in points] if len(models) > 1 else points
    for pt in points:
        if str(pt.get("model", models[0])) not in seat_names:
            continue
        for k, v in body.items():
            if k == "belted" and pt.get("occupant", body.get("occupant", "rigid")) == "rigid":
                continue
            pt.setdefault(k, v)
    return points


def _run_list(points: list[dict], sea_points: tuple[Mapping, ...], repeats: int, seed: int,
              crn: bool) -> tuple[Run, ...]:
    """Every run (design point × sea point × repeat, in that order) with its seed: with common
    random numbers the seed of (sea point, repeat), the same for every design point; else one
    per run, both from ``SeedSequence(seed).spawn``."""
    order = [(pt, j, rep) for pt in points for j in range(len(sea_points)) for rep in range(repeats)]
    if crn:
        seeds = np.random.SeedSequence(seed).spawn(len(sea_points) * repeats)
        chosen = [seeds[j * repeats + rep] for _, j, rep in order]
    else:
        chosen = np.random.SeedSequence(seed).spawn(len(order))
    return tuple(Run(run=i, seed=int(s.generate_state(1, dtype=np.uint64)[0] % (2 ** 63)), repeat=rep,
                     params=read_only(pt), sea=sea_points[j]) for i, ((pt, j, rep), s) in enumerate(zip(order, chosen)))


def _check_models(points: list[dict], model: str, source: str) -> None:
    """Build one model per distinct parameter set now, so bad parameters fail before any run."""
    built = set()
    for pt in points:
        key = tuple(sorted(pt.items()))
        if key not in built:
            built.add(key)
            try:
                build_model(*model_of(model, pt))
            except InputError as e:
                raise InputError(f"{source}, [params]: {e}") from None


def model_of(default: str, params: Mapping[str, Value]) -> tuple[str, dict[str, Value]]:
    """(model name, parameters) of a design point: its ``model`` where the sweep compares
    seats, else ``default``; the parameters without ``model``."""
    params = dict(params)
    return str(params.pop("model", default)), params


def run_model(spec: SweepSpec, run: Run) -> tuple[str, dict[str, Value]]:
    """(model name, parameters) of one run of ``spec`` (:func:`model_of`)."""
    return model_of(spec.model, run.params)


def _occupant_keys(d: dict, params: dict, all_seats: bool, any_seat: bool, err: Err) -> dict[str, Value]:
    """The top-level occupant keys of a sweep, checked, as the parameters every design point of
    a seat gets ({"occupant": name, "equipment_kg": kg, "belted": bool}, each only where it
    applies; none for the rigid occupant the file's seat already carries).  A seat that names
    no occupant gets ``SWEEP_OCCUPANT``; a model that is not a seat takes none of them
    (``all_seats``/``any_seat``: whether all or any of the sweep's models are seats; occupant
    keys in ``[params]`` need all, top-level ones any; ``belted = false`` asks for nothing)."""
    from sms_mj import occupants

    keys = ("occupant", "equipment_kg", "belted")
    given = {k: d[k] for k in keys if k in d and not (k == "belted" and d[k] is False and not any_seat)}
    in_params = [k for k in keys if k in params]
    if not any_seat or (in_params and not all_seats):
        if given or in_params:
            k = next(iter(given), None) or in_params[0]
            return _refuse(err, k, "this model cannot carry an occupant: occupants ride on seats (sms-mj seats)"
                           if not any_seat else "a sweep over seats and other models takes occupant keys at the "
                           "top level only (they apply to its seats)")
        return {}
    for k in given:
        if k in params:
            _refuse(err, k, "given both at the top level and in [params]: give it in one place")
    if "belted" in given and not isinstance(given["belted"], bool):
        _refuse(err, "belted", f"accepted true or false (got {given['belted']!r})")
    for key in ("occupant", "equipment_kg"):
        if key in given:
            try:  # the one check of an occupant (sms_mj.occupants.check), named by its key here
                occupants.check(given["occupant"] if key == "occupant" else "rigid",
                                equipment_kg=given[key] if key == "equipment_kg" else None)
            except InputError as e:
                _refuse(err, key, str(e))
    occ = given.get("occupant", SWEEP_OCCUPANT)
    if given.get("belted") and "occupant" not in params:
        try:
            occupants.check(occ, belted=True)
        except InputError as e:
            _refuse(err, "belted", f"{e}, or drop the belt (belted = false; on the command line --no-belted)")
    out = {} if "occupant" in params or occ == "rigid" else {"occupant": occ}
    out.update({k: (float(v) if k == "equipment_kg" else v) for k, v in given.items() if k != "occupant"})
    return out


def _refuse(err: Err, key: str, msg: str) -> NoReturn:
    raise err("top level", key, msg)


def build_model(name: str, params: Mapping[str, Value]) -> tuple[Any, str]:
    """SeatModel of a registered model (parameters as keywords) or of a library seat (params
    setting_pct, occupant_kg, occupant, equipment_kg, belted only).  Returns (model, name of
    its main spring)."""
    from sms_mj import seats
    from sms_mj.models import MODELS, build

    if name in MODELS:
        model = build(name, **params)
        return model, model.springs[0].name if model.springs else model.elements[0].name
    bad = sorted(set(params) - set(SEAT_PARAMS))
    if bad:
        raise InputError(f"[params] {bad[0]!r}: a library seat takes {', '.join(SEAT_PARAMS)} (edit a copy of its "
                         "file for other parameters)")
    given = cast("Mapping[str, Any]", params)  # the values as the file gave them: seats.load checks each
    if not isinstance(given.get("belted", False), bool):
        raise InputError(f"[params] 'belted': accepted true or false (got {given['belted']!r})")
    st = seats.load(name, setting_pct=given.get("setting_pct"), occupant_kg=given.get("occupant_kg"),
                    occupant=given.get("occupant"), equipment_kg=given.get("equipment_kg"),
                    belted=given.get("belted", False))
    from sms_mj.models.from_structure import seat_from_structure

    return seat_from_structure(st), st.seat["spring"]
