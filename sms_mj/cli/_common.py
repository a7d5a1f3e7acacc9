"""Arguments and helpers shared by the commands: model and seat options, deck input, exposure, output."""
from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from sms_mj.errors import InputError

if TYPE_CHECKING:
    import argparse

    from sms_mj.engine.deck import DeckExcitation, HalfSine
    from sms_mj.injury import Exposure
    from sms_mj.models.base import SeatModel


def finite(text: str) -> float:
    """argparse type: a finite float (NaN and ±inf are refused here, before any work)."""
    import argparse
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number (got {text!r})") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be a finite number (got {text!r})")
    return v


def path_arg(text: str) -> Path:
    """argparse type: a path, not the empty text (which Path would read as ".")."""
    import argparse

    if not text.strip():
        raise argparse.ArgumentTypeError("must be a file or directory name (got '')")
    return Path(text)


path_arg.__name__ = "path"


def whole(lo: int, hi: int) -> Callable[[str], int]:
    """argparse type factory: a whole number in [lo, hi]."""
    import argparse

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a whole number {lo}–{hi} (got {text!r})") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be a whole number {lo}–{hi} (got {text!r})")
        return v

    parse.__name__ = "whole number"
    return parse


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout, nothing else")
    p.add_argument("--out", type=path_arg, help="directory for output files")


def _model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", default="sdof", help="registered model: sdof, drop, linkage-f3 (default sdof)")
    p.add_argument("--fn-hz", type=finite, help="sdof: natural frequency, Hz (default 2)")
    p.add_argument("--zeta", type=finite, help="sdof: damping ratio (default 1)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="any model parameter (SI units), repeatable")
    p.add_argument("--seat", help="a library seat (sms-mj seats) or a seat structure TOML (with a [seat] table)")
    p.add_argument("--setting", type=finite, help="with --seat: spring setting, %% of the occupant's weight (0–200)")
    p.add_argument("--occupant-kg", type=finite,
                   help="with --seat: the occupant's seated mass, carried by the seat pan (not the body mass: the "
                        "feet carry the rest), kg (30–200)")
    occupant_args(p, where="with --seat: ")


def occupant_args(p: argparse.ArgumentParser, *, where: str = "") -> None:
    """--occupant, --equipment-kg and --belted / --no-belted (the seat commands, sweep and
    recommend).  ``where``: the seat commands' prefix ("with --seat: "); without it the
    options replace a sweep file's keys."""
    sweep_file = not where
    default = "the sweep file's, else boileau-rakheja" if sweep_file else "rigid"
    p.add_argument("--occupant", help=f"{where}the person on the seat: rigid (the seat's welded mass) or a published "
                                      f"seated-human model, boileau-rakheja (docs/occupant.md); default {default}")
    p.add_argument("--equipment-kg", type=finite, help=f"{where}carried equipment (helmet, armour, lifejacket), "
                                                       "kg (0–60)")
    belt = p.add_mutually_exclusive_group()
    belt.add_argument("--belted", action="store_true", default=None,
                      help=f"{where}a lap belt (a segmented occupant only)")
    belt.add_argument("--no-belted", dest="belted", action="store_false", default=None,
                      help=f"{where}no lap belt" + (" (over the sweep file's belted = true)" if sweep_file else
                                                    " (the default)"))


def occupant_options(a: argparse.Namespace) -> dict[str, Any]:
    """The sweep's occupant keys given by --occupant, --equipment-kg and --belted (the file's
    hold for the others)."""
    given = {"occupant": a.occupant, "equipment_kg": a.equipment_kg, "belted": a.belted}
    return {k: v for k, v in given.items() if v is not None}


def _load_seat(a: argparse.Namespace) -> Any:
    """The --seat structure with --setting/--occupant-kg applied (one structure for both solvers)."""
    from sms_mj import seats

    return seats.load(a.seat, setting_pct=a.setting, occupant_kg=a.occupant_kg, occupant=a.occupant,
                      equipment_kg=a.equipment_kg, belted=bool(a.belted))


def _build_model(a: argparse.Namespace, *, extra: dict[str, Any] | None = None) -> SeatModel:
    from sms_mj.models import MODELS, build

    if getattr(a, "seat", None) is not None:
        from sms_mj.models import seat_model

        if a.param or a.fn_hz is not None or a.zeta is not None:
            raise InputError("--seat takes its parameters from the file; --param/--fn-hz/--zeta do not apply")
        return seat_model(_load_seat(a))
    if getattr(a, "setting", None) is not None or getattr(a, "occupant_kg", None) is not None:
        raise InputError("--setting and --occupant-kg need --seat (a seat with a [seat] table)")
    if getattr(a, "occupant", None) is not None or getattr(a, "equipment_kg", None) is not None \
            or getattr(a, "belted", False):
        raise InputError(f"--occupant, --equipment-kg and --belted need --seat: model {a.model!r} cannot carry an "
                         "occupant (seats: sms-mj seats)")

    if a.model not in MODELS:
        raise InputError(f"--model {a.model!r} is unknown: accepted {', '.join(sorted(MODELS))}")
    params = {}
    for item in a.param:
        if "=" not in item:
            raise InputError(f"--param {item!r}: expected NAME=VALUE")
        k, v = item.split("=", 1)
        try:
            params[k.strip()] = float(v)
        except ValueError:
            params[k.strip()] = v.strip()
    if a.model == "sdof":
        params.setdefault("fn_hz", a.fn_hz)
        params.setdefault("zeta", a.zeta)
    elif a.fn_hz is not None or a.zeta is not None:
        raise InputError(f"--fn-hz/--zeta apply to the sdof model only; use --param for {a.model}")
    params.update(extra or {})
    try:
        return build(a.model, **params)
    except InputError:
        raise
    except ValueError as e:
        raise InputError(f"model {a.model}: {e}") from None


from sms_mj.waves.pulses import PULSE_CHANNELS  # noqa: E402,F401  (the one channel table)


def _check_pulse(a: argparse.Namespace) -> None:
    """--peak-g and --duration-ms must be finite and positive (the API's check)."""
    from sms_mj.api import PULSE_DURATION_MS, PULSE_PEAK_MAX_G, check_positive

    check_positive("peak_g", a.peak_g, "g", hi=PULSE_PEAK_MAX_G)
    check_positive("duration_ms", a.duration_ms, "ms", lo=PULSE_DURATION_MS[0], hi=PULSE_DURATION_MS[1])


def _deck(a: argparse.Namespace, model: SeatModel) -> DeckExcitation:
    from sms_mj.api import half_sine
    from sms_mj.engine.deck import DeckExcitation, drop_test_deck
    from sms_mj.engine.deck import read_record

    if a.record is not None and a.pulse is not None:
        raise InputError("give either --pulse or --record, not both")
    if a.record is not None:
        return read_record(a.record, units=a.units)
    pulse = a.pulse
    if pulse is None and model.default_pulse is not None:
        pulse = "half-sine"
    if pulse is None:
        return DeckExcitation()
    if pulse != "half-sine":
        raise InputError(f"--pulse {pulse!r}: accepted half-sine")
    if a.drop:  # the rig falls and the heave pulse stops it
        pulse_az = cast("HalfSine", half_sine(peak_g=a.peak_g, duration_ms=a.duration_ms).az)  # a heave pulse's channel
        return drop_test_deck(pulse_az)
    return half_sine(peak_g=a.peak_g, duration_ms=a.duration_ms, channel=a.channel)  # pitch: --peak-g in rad/s²


def _emit(a: argparse.Namespace, obj: Any, text: str) -> None:
    if a.json:
        from sms_mj.records import dumps

        sys.stdout.write(dumps(obj) + "\n")
    else:
        sys.stdout.write(text + "\n")


def _exposure_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("exposure (ISO 2631-5, EU directive); defaults: the chapter-5 case study")
    g.add_argument("--age", type=finite, default=24.0, help="age at first exposure, years (default 24)")
    g.add_argument("--sex", choices=("male", "female"), default="male", help="default male")
    g.add_argument("--hours-per-day", type=finite, default=0.5, help="daily exposure, h (default 0.5)")
    g.add_argument("--days-per-year", type=finite, default=30.0, help="exposure days per year (default 30)")
    g.add_argument("--years", type=finite, default=2, help="years of exposure (default 2)")
    g.add_argument("--iso2631-5", dest="iso2631_5", choices=("2004", "2018"), default="2004",
                   help="ISO 2631-5 edition (default 2004, with the modified age/sex method)")


def _exposure(a: argparse.Namespace) -> Exposure:
    from sms_mj.injury import Exposure

    return Exposure(age=a.age, sex=a.sex, hours_per_day=a.hours_per_day, days_per_year=a.days_per_year,
                    years=a.years)


# library parameter → command-line flag: the one place the CLI's spelling of a parameter lives
FLAGS = {
    "setting_pct": "--setting", "occupant_kg": "--occupant-kg", "peak_g": "--peak-g", "duration_ms": "--duration-ms",
    "seat": "--seat", "iso2631_5": "--iso2631-5", "hours_per_day": "--hours-per-day", "sex": "--sex", "age": "--age",
    "days_per_year": "--days-per-year", "years": "--years", "dt": "--dt", "units": "--units", "param": "--param",
    "study": "--study", "moving_average": "--moving-average", "lowpass_hz": "--lowpass-hz", "end": "--end",
    "impacts": "--impacts", "speed_kn": "--speed-kn", "hs_m": "--hs-m", "tp_s": "--tp-s", "duration_s": "--duration-s",
    "threshold_g": "--threshold-g", "heading_deg": "--heading-deg", "p_slam": "--p-slam", "a_mean_g": "--a-mean-g",
    "lift_g": "--lift-g", "lift_s": "--lift-s", "duration": "--duration", "craft": "--craft", "seed": "--seed",
    "allow_large": "--allow-large", "only": "--only", "scheduler": "--scheduler",
    "occupant": "--occupant", "equipment_kg": "--equipment-kg", "belted": "--belted", "station_m": "--station-m",
    "case": "--case", "load_n": "--load-n",
}
_FLAG_RE = None


def flag_message(err: BaseException, args: argparse.Namespace | None = None) -> str:
    """The message of a library error with its parameter names spelled as the flags the user
    typed (``age 130: …`` → ``--age 130: …``; a switch ``allow_large=True`` → ``--allow-large``):
    a name is replaced where it starts the message or a clause (after ``, ``, ``; ``,
    ``with ``, ``use ``, ``and ``, ``pass ``, ``at ``) and is followed by its value."""
    import re

    global _FLAG_RE
    if _FLAG_RE is None:
        names = "|".join(sorted(map(re.escape, FLAGS), key=len, reverse=True))
        value = r"(?=[-+\d.'\"\[]|nan|inf|None|True|False|<)"  # a value follows: a number, a quoted text, …
        # a switch (``name=True``) becomes its bare flag; a parameter before its value, the flag and the value
        _FLAG_RE = re.compile(rf"(^|, |; |with |use |and |pass |at )({names})(?:(=True\b)|(?: = |=| ){value})")
    return _FLAG_RE.sub(lambda m: f"{m.group(1)}{FLAGS[m.group(2)]}" + ("" if m.group(3) else " "), str(err))
