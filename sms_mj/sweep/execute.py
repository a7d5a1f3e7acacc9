"""Running a sweep's missing runs on any :class:`concurrent.futures.Executor`: in this
process (workers = 1), a process pool, or a Dask cluster (``client.get_executor()``).

One loop for all three: a run is simulated in parts (:func:`sms_mj.sweep.run.run_parts`, its
windows by span of sea) and then finished (its exposure metrics and its files), each a task;
at most ``2 × workers`` tasks are in flight, and a finish goes before any part of a later
run.  Each run writes its own rows (:func:`write_run`), and a run is done when its JSON
exists, so a killed sweep restarted with the same command runs only the missing ones (a
killed run's parts are simulated again).  Results do not depend on the executor: each run
carries its own seed (:mod:`sms_mj.sweep.spec`), and its parts share no state.
"""
from __future__ import annotations

import dataclasses
import json
import os
import sys
import time
from collections import deque
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, Future, wait
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from sms_mj.records import atomic_write, dumps
from sms_mj.sweep.results import SweepSummary, gather
from sms_mj.sweep.run import ImpactRow, PartOutput, RunRow, finish_run, run_parts, simulate_part
from sms_mj.sweep.spec import Run, Stepping, SweepSpec


class SerialExecutor(Executor):
    """Runs each call in this process when it is submitted."""

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        f: Future[Any] = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as e:  # handed to the caller through the future, as a pool would
            f.set_exception(e)
        return f


def write_run(out: str | Path, rows: list[ImpactRow], run_row: RunRow) -> None:
    """Write one run's impact rows (``runs/run-NNNNN.parquet``) and then its run row
    (``runs/run-NNNNN.json``, the marker that the run is done), each atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    d = Path(out) / "runs"
    name = f"run-{run_row.run:05d}"
    table = pa.Table.from_pylist([r.to_dict() for r in rows]) if rows else pa.table({"run": pa.array([], pa.int64())})
    atomic_write(d / f"{name}.parquet", lambda p: pq.write_table(table, p))
    row = dumps({k: v for k, v in run_row.to_dict().items() if k != "wall_s"}, sort_keys=True)
    atomic_write(d / f"{name}.json", lambda p: p.write_text(row))


def _finish(spec: SweepSpec, run: Run, parts: list[PartOutput], out: str) -> tuple[int, int, float]:
    o = finish_run(spec, run, parts)
    write_run(out, o.impacts, o.run)
    return o.run.run, len(o.impacts), o.run.wall_s


def done_runs(out: str | Path) -> set[int]:
    """Run numbers whose results are complete in ``out``."""
    d = Path(out) / "runs"
    return {int(p.stem.split("-")[1]) for p in d.glob("run-*.json")} if d.exists() else set()


def _check_done(spec: SweepSpec, out: Path, done: set[int]) -> None:
    """InputError where a finished run in ``out`` is not this sweep's run of that number (other
    parameters or another seed): the folder holds another sweep's results, which a resume
    would mix into this one's."""
    from sms_mj.errors import InputError

    for r in spec.runs:
        if r.run not in done:
            continue
        path = out / "runs" / f"run-{r.run:05d}.json"
        try:
            row = json.loads(path.read_text())
        except (OSError, ValueError):
            raise InputError(f"{path}: not a finished run's record; remove the folder {out} or give another "
                             "--out") from None
        stored = {k[len("param_"):]: v for k, v in row.items() if k.startswith("param_")}
        want = dict(r.params)
        if stored != want or row.get("seed") != r.seed:
            def show(v: Any) -> str:
                return "none" if v is None else repr(v)

            keys = sorted(k for k in set(stored) | set(want) if stored.get(k) != want.get(k))
            # the run record's own column names (param_<key>), as runs.parquet spells them
            what = "; ".join(f"param_{k}: {show(stored.get(k))} there, {show(want.get(k))} here" for k in keys) \
                or f"seed: {row.get('seed')} there, {r.seed} here"
            raise InputError(f"--out {out}: run {r.run} there belongs to another sweep ({what}); give a new --out, "
                             "or remove the folder to run this sweep afresh")


@contextmanager
def executor_for(*, workers: int | None = None, scheduler: str | None = None) -> Iterator[tuple[Executor, int]]:
    """The executor for a sweep: Dask's at ``scheduler``, else a process pool of ``workers``
    (default: all cores), else (workers = 1) this process."""
    if scheduler:
        with _client(scheduler) as client:
            yield client.get_executor(pure=False), len(client.scheduler_info().get("workers", {})) or 1
        return
    workers = workers or os.cpu_count() or 1
    if workers == 1:
        yield SerialExecutor(), 1
        return
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=workers) as ex:
        yield ex, workers


def _client(address: str) -> Any:
    """A Dask client of the scheduler at ``address``, or InputError naming the address and the
    connect timeout (Dask's ``distributed.comm.timeouts.connect``) where it is malformed or
    no scheduler answers there in time."""
    import dask
    from distributed import Client

    from sms_mj.errors import InputError

    timeout = dask.config.get("distributed.comm.timeouts.connect")
    try:
        return Client(address, timeout=timeout)
    except ValueError as e:  # Dask's address parser: an unknown scheme, no port
        raise InputError(f"scheduler {address!r} is not a scheduler address ({e}); accepted e.g. tcp://host:8786") \
            from None
    except OSError as e:  # nothing answered within the timeout
        raise InputError(f"scheduler {address!r}: no Dask scheduler could be reached within the connect timeout "
                         f"of {timeout} ({e}); accepted the address of a running scheduler, e.g. tcp://host:8786 (the "
                         "timeout is Dask's distributed.comm.timeouts.connect)") from None


def execute(spec: SweepSpec, out: str | Path, todo: Sequence[Run], executor: Executor, *, in_flight: int,
            progress: Callable[[int], None] | None = None) -> int:
    """Run ``todo`` (runs of ``spec``) on ``executor``, their parts and then their finishes
    (module docstring), with at most ``in_flight`` tasks at once; ``progress(impacts)`` is
    called as each run finishes.  Returns the impacts simulated.  With one task in flight
    a run is one part: there is no idle worker for smaller tasks to fill."""
    task_spec = dataclasses.replace(spec, runs=())  # each task carries its own run
    counts = [(run, run_parts(spec, run) if in_flight > 1 else 1) for run in todo]
    # (run, part or None for its finish, the run's parts)
    queue: deque[tuple[Run, int | None, int]] = deque((run, p, n) for run, n in counts for p in range(n))
    pending: dict[Future[Any], tuple[Run, int | None, int]] = {}
    got: dict[int, list[PartOutput]] = {}
    n_imp = 0
    while queue or pending:
        while queue and len(pending) < in_flight:
            run, p, n = task = queue.popleft()
            if p is None:  # all of the run's parts are in: its finish
                pending[executor.submit(_finish, task_spec, run, got.pop(run.run), str(out))] = task
            else:
                pending[executor.submit(simulate_part, task_spec, run, p, n)] = task
        finished, _ = wait(pending, return_when=FIRST_COMPLETED)
        for f in finished:
            run, p, n = pending.pop(f)
            if p is None:
                _, n_rows, _ = f.result()
                n_imp += n_rows
                if progress is not None:
                    progress(n_rows)
                continue
            parts = got.setdefault(run.run, [])
            parts.append(f.result())
            if len(parts) == n:
                queue.appendleft((run, None, n))
    return n_imp


def run_sweep(spec: SweepSpec | str | Path, out: str | Path, *, workers: int | None = None,
              scheduler: str | None = None, progress: bool = True, stepping: Stepping = "adaptive",
              rerun_worst: int = 0, logs: str | Path = "logs", rerun_full_rate: bool = False) -> SweepSummary:
    """Run the missing runs of ``spec`` (a :class:`~sms_mj.sweep.spec.SweepSpec`, or a sweep
    file's path, :func:`sms_mj.sweep.load`) into directory ``out``; returns the
    :class:`~sms_mj.sweep.results.SweepSummary`.  ``stepping``: the engine's time-step path
    (:func:`sms_mj.engine.simulate.simulate`).

    After the runs are gathered: the recommendation for the swept parameter (key
    ``recommendations``, and ``recommendation_param``; only when a model parameter takes
    several values), the rerun traces of the ``rerun_worst`` worst impacts in folder ``logs``
    (key ``reruns``; ``rerun_full_rate``: every solver step) and the one-page report
    ``out/report.html`` (:mod:`sms_mj.sweep.report`; key ``report``)."""
    from sms_mj.engine.simulate import STEPPING
    from sms_mj.errors import InputError
    from sms_mj.sweep.report import write_report
    from sms_mj.sweep.results import recommend
    from sms_mj.sweep.run import rerun_worst as _rerun_worst
    from sms_mj.sweep.run import worst_impacts
    from sms_mj.sweep.spec import load

    if isinstance(spec, (str, Path)):
        spec = load(spec)
    if not isinstance(spec, SweepSpec):
        raise InputError(f"spec: a SweepSpec (sms_mj.sweep.load) or a sweep file's path, not {type(spec).__name__}")
    if stepping not in STEPPING:
        raise InputError(f"stepping {stepping!r}: accepted {', '.join(STEPPING)}")
    if not isinstance(rerun_worst, int) or rerun_worst < 0:
        raise InputError(f"rerun_worst {rerun_worst!r}: accepted an integer ≥ 0")
    spec = dataclasses.replace(spec, stepping=stepping)
    out = Path(out)
    done = done_runs(out)
    _check_done(spec, out, done)
    todo = [r for r in spec.runs if r.run not in done]
    t0 = time.perf_counter()
    n_imp = 0
    if todo:
        with _progress(len(todo), enabled=progress and sys.stderr.isatty()) as bar, \
                executor_for(workers=workers, scheduler=scheduler) as (ex, n_workers):
            n_imp = execute(spec, out, todo, ex, in_flight=2 * n_workers if n_workers > 1 else 1, progress=bar)
    wall = time.perf_counter() - t0
    s = gather(spec, out, wall, len(todo), n_imp)
    param = recommended_param(s.table)
    if param is not None:
        s = dataclasses.replace(s, recommendations=tuple(recommend(spec, s, param)), recommendation_param=param)
    if rerun_worst and s.impacts:
        s = dataclasses.replace(s, reruns=tuple(_rerun_worst(spec, out, rerun_worst, logs, full_rate=rerun_full_rate)))
    runs = [json.loads((out / "runs" / f"run-{r.run:05d}.json").read_text()) for r in spec.runs]
    traces = [(p, f"run {r['run']} impact {r['impact']} at {r['t_s']:.1f} s: seat peak {r['seat_peak_g']:.2f} g, "
                  f"deck {r['deck_peak_g']:.2f} g, {r['bottoming_events']} bottoming")
              for p, r in zip(s.reruns or (), worst_impacts(out, rerun_worst))]
    report = write_report(spec, s, runs, out, recommendations=s.recommendations, param=param, traces=traces)
    return dataclasses.replace(s, report=str(report))


def recommended_param(table: Sequence[Mapping[str, Any]]) -> str | None:
    """The parameter a sweep's recommendation is for: the plots' x-axis key
    (:func:`sms_mj.sweep.plots.swept_axes`) without ``param_``, when it is a model parameter
    with more than one value in ``table``; else None."""
    from sms_mj.sweep.plots import swept_axes

    x, _ = swept_axes(table) if table else (None, [])
    if x is not None and x.startswith("param_") and len({str(r[x]) for r in table}) > 1:
        return x[6:]
    return None


@contextmanager
def _progress(total: int, *, enabled: bool) -> Iterator[Callable[[int], None]]:
    """A tqdm bar over runs, with the impacts and impacts/s beside it; ``bar(impacts)``."""
    from tqdm import tqdm

    t0, imp = time.perf_counter(), [0]
    with tqdm(total=total, unit="run", disable=not enabled, file=sys.stderr, dynamic_ncols=True) as bar:
        def step(n: int) -> None:
            imp[0] += n
            el = time.perf_counter() - t0
            bar.set_postfix_str(f"{imp[0]} impacts, {imp[0] / el if el > 0 else 0.0:.1f} impacts/s", refresh=False)
            bar.update(1)
        yield step
