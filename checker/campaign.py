"""Falsification campaigns against the proofs: many randomised runs of a spec, each
cross-checked, and the files of every run worth replaying.

For each spec, the campaign first checks it (so it knows which properties are PROVEN),
then makes ``N`` runs, each in a randomly perturbed world with environment events at
random ticks within the spec's assumptions and a random noise seed
(:mod:`runtime.randomize`), and cross-checks every trace against the proofs
(:func:`checker.crosscheck.crosscheck`). Any alarm (an assumption the world broke, a
contract a controller broke, or a run that contradicts a proof) is a finding, and so is an
effector conflict (runs go on under the policy ``first`` to see what follows, but two
writers on one actuator is a fault of the spec whether or not a proof claimed otherwise)
and a run that crashed: the run's world, scenario and trace are written under ``out``
with the commands that replay it (:func:`replay_commands`). Runs without a finding write
nothing.

One code path, three back ends. A run is a pure function of plain data,
:func:`run_one` of a :class:`RunJob` (the spec file and task name, the run index and
campaign seed, the options, the check's results), giving a plain-data
:class:`RunOutcome`; specs do not pickle, so the function loads the spec file itself
(as :mod:`checker.batch` does). It is called in this process (``jobs=1``), in a
``ProcessPoolExecutor`` (``jobs=J``) or as a Ray task (``ray=ADDRESS``, ``auto`` or
``local``); both pickle it by reference, so it stays a module-level function of this
module. The back ends are :func:`backend`, which maps any such function (the
differential soak, :mod:`checker.difftest.soak`, uses them too). Outcomes come back in
run order and the random choices of run ``i`` depend only on the campaign seed and ``i``,
so :func:`report_json` is the same on every back end. The command is :mod:`checker.fuzz`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import shlex
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import frob_spec
from checker.result import Result
from frob_spec.errors import FrobError, SpecError
from frob_spec.properties import Spec
from runtime.randomize import (
    DEFAULT_JITTER,
    FREE_EVENTS,
    Jitter,
    environment_events,
    random_scenario,
    random_seed,
    random_world,
    rng_for,
)

if TYPE_CHECKING:
    from frob_spec.loader import SpecModule
    from frob_spec.trace import Trace
    from runtime.world import World

__all__ = [
    "CrossCheckFn",
    "CAUSES",
    "DEFAULT_DURATION",
    "DEFAULT_OUT",
    "OPEN_FLOOR",
    "Target",
    "RunJob",
    "RunOutcome",
    "SpecCampaign",
    "world_for",
    "targets",
    "run_dir",
    "run_one",
    "backend",
    "campaign",
    "replay_commands",
    "report_json",
    "exit_code",
]

CrossCheckFn = Callable[[Spec, "Trace", Sequence[Result]], Any]
"""``crosscheck(spec, trace, results)`` returning an object with ``alarms``, each with
``to_json()`` giving ``cause``, ``tick``, ``property``, ``message``, ``details``
(:func:`checker.crosscheck.crosscheck`)."""

CAUSES = ("assumption", "contract", "soundness")
"""The causes of an alarm, in the order the report shows them."""

DEFAULT_DURATION = 60.0
"""Simulated seconds a run lasts at most unless ``--duration`` says otherwise."""

DEFAULT_OUT = Path("out/fuzz")

OPEN_FLOOR = Path(__file__).resolve().parent.parent / "worlds" / "open_floor.toml"
"""The world of a spec with none of its own when ``--world`` gives none."""

EXIT_OK = 0
EXIT_ALARM = 1

REPORT_FORMAT = "frob-fuzz-report"
REPORT_VERSION = 1


# --------------------------------------------------------------------------- plain data


@dataclass(frozen=True)
class Target:
    """One spec a campaign runs: its module, the spec, and the world its runs start from."""

    module: SpecModule
    spec: Spec
    world: Path


@dataclass(frozen=True)
class RunJob:
    """Everything one run depends on, as plain data (it crosses process boundaries).

    ``spec_file`` and ``world_file`` are absolute, so a worker in another folder (a Ray
    node) finds them; ``run_dir`` is where the run's files go if it raises an alarm (the
    trace names its world and scenario files there).
    """

    spec_file: str
    module: str
    task: str
    index: int
    campaign_seed: int
    world_file: str
    duration: float
    dt: float
    run_dir: str
    results: tuple[Result, ...]
    jitter: Jitter = DEFAULT_JITTER
    free: int = FREE_EVENTS


@dataclass(frozen=True)
class RunOutcome:
    """What one run gave: how it ended, the alarms (as JSON) and what it ran in.

    ``trace`` is kept only when the run has a finding (it is written to replay it);
    ``error`` says why a run could not be made or cross-checked (then it has no trace);
    ``conflicts`` counts the ticks two writers drove one effector, the first of them
    ``first_conflict`` (``tick``, ``effector``, ``writers``).
    """

    index: int
    seed: int
    ending: str
    reason: str
    ticks: int
    duration: float
    alarms: tuple[dict[str, Any], ...]
    error: str | None
    world: dict[str, Any]
    scenario: dict[str, Any]
    trace: Trace | None = None
    wall_seconds: float = 0.0
    conflicts: int = 0
    first_conflict: dict[str, Any] | None = None

    @property
    def finding(self) -> bool:
        """Whether the run is worth replaying: an alarm, an effector conflict, or a crash."""
        return bool(self.alarms) or self.error is not None or self.conflicts > 0


@dataclass
class SpecCampaign:
    """The campaign over one spec: its check results and every run's outcome, in order."""

    target: Target
    results: list[Result]
    outcomes: list[RunOutcome]
    out: Path
    duration: float
    dt: float
    seed: int
    wall_seconds: float = 0.0
    files: dict[int, dict[str, str]] = field(default_factory=dict)

    @property
    def module(self) -> str:
        return self.target.module.name

    @property
    def task(self) -> str:
        return self.target.spec.name

    def run_dir(self, index: int) -> Path:
        return run_dir(self.out, self.module, self.task, index)

    def alarms_by_cause(self) -> dict[str, int]:
        return {c: sum(a["cause"] == c for o in self.outcomes for a in o.alarms) for c in CAUSES}

    @property
    def errors(self) -> int:
        return sum(o.error is not None for o in self.outcomes)

    @property
    def conflicted(self) -> int:
        """Runs with an effector conflict."""
        return sum(o.conflicts > 0 for o in self.outcomes)

    @property
    def runs_per_second(self) -> float:
        return len(self.outcomes) / self.wall_seconds if self.wall_seconds > 0 else math.inf


def run_dir(out: Path, module: str, task: str, index: int) -> Path:
    """Where the files of run ``index`` of ``module``'s ``task`` go."""
    return out / module / task / f"run-{index}"


# --------------------------------------------------------------------------- one run

_SPECS: dict[tuple[str, int, str, str], Spec] = {}
_WORLDS: dict[tuple[str, int], World] = {}


def _spec(path: str, task: str, module: str) -> Spec:
    """The spec ``task`` of the file, loaded once per process (and again if it changed)."""
    from frob_spec.loader import find_spec, load_path

    key = (path, os.stat(path).st_mtime_ns, task, module)
    if key not in _SPECS:
        found = find_spec(load_path(Path(path)), task)
        # named as the campaign names it, whatever folder this worker runs in
        _SPECS[key] = dataclasses.replace(found, module=module)
    return _SPECS[key]


def _world(path: str) -> World:
    from runtime.world import load_world

    key = (path, os.stat(path).st_mtime_ns)
    if key not in _WORLDS:
        _WORLDS[key] = load_world(path)
    return _WORLDS[key]


def _default_crosscheck(spec: Spec, trace: Trace, results: Sequence[Result]) -> Any:
    from checker.crosscheck import crosscheck

    return crosscheck(spec, trace, results)


def _json_bytes(data: Any) -> bytes:
    return (json.dumps(data, indent=2, sort_keys=True) + "\n").encode()


def run_one(job: RunJob, crosscheck: CrossCheckFn | None = None) -> RunOutcome:
    """Make run ``job.index`` of a campaign and cross-check it.

    A pure function of ``job`` (and the spec and world files it names): the world,
    the scenario and the noise seed are drawn from :func:`runtime.randomize.rng_for`
    of the campaign seed and the index. A failure to make the run or to cross-check
    it is reported in :attr:`RunOutcome.error`, never raised, so one bad run cannot
    stop a campaign.
    """
    from runtime.executor import run as execute
    from runtime.scenario import parse_scenario

    check = _default_crosscheck if crosscheck is None else crosscheck
    where = Path(job.run_dir)
    world_file, scenario_file = str(where / "world.json"), str(where / "scenario.json")
    seed = random_seed(rng_for(job.campaign_seed, job.index, "seed"))
    world_data: dict[str, Any] = {}
    scenario_data: dict[str, Any] = {}
    t0 = time.perf_counter()

    def failed(stage: str, e: BaseException) -> RunOutcome:
        return RunOutcome(job.index, seed, "error", f"{stage} failed", 0, 0.0, (),
                          f"{stage}: {type(e).__name__}: {e}", world_data, scenario_data,
                          None, time.perf_counter() - t0)

    try:
        # a worker reads the files itself; one that changed or vanished since the
        # campaign began fails this run only
        spec = _spec(job.spec_file, job.task, job.module)
        world = random_world(_world(job.world_file),
                             rng_for(job.campaign_seed, job.index, "world"), job.jitter,
                             source=world_file)
        world_data = world.to_json()
        scenario_data = random_scenario(spec, rng_for(job.campaign_seed, job.index, "scenario"),
                                        dt=job.dt, duration=job.duration, free=job.free)
        scenario = parse_scenario(scenario_data, path=scenario_file, dt=job.dt,
                                  events=environment_events(spec))
        r = execute(spec, world, scenario, dt=job.dt, duration=job.duration, seed=seed,
                    keep_steps=True, conflict_policy="first")
    except Exception as e:  # the spec failing on a scenario within its assumptions
        return failed("the run", e)
    assert r.trace is not None
    # the header names the scenario file as it will be written (the run had it in memory)
    digest = hashlib.sha256(_json_bytes(scenario_data)).hexdigest()
    header = {**r.trace.header, "scenario": {"name": scenario_data["description"],
                                             "file": scenario_file, "sha256": digest}}
    trace = dataclasses.replace(r.trace, header=header)
    try:
        alarms = tuple(a.to_json() for a in check(spec, trace, job.results).alarms)
    except Exception as e:
        return failed("the cross-check", e)
    first = None
    if r.first_conflict is not None:
        tick, c = r.first_conflict
        first = {"tick": tick, "effector": c.effector, "writers": list(c.writers)}
    return RunOutcome(job.index, seed, r.ending, r.reason, r.ticks, r.duration, alarms, None,
                      world_data, scenario_data, trace if alarms or r.conflicts else None,
                      time.perf_counter() - t0, r.conflicts, first)


def _run_job(job: RunJob, crosscheck: CrossCheckFn | None) -> RunOutcome:
    """:func:`run_one` with the cross-check as a keyword (what the back ends map)."""
    return run_one(job, crosscheck)


# --------------------------------------------------------------------------- back ends

J = TypeVar("J")
R = TypeVar("R")


@contextmanager
def backend(fn: Callable[[J], R], jobs: int = 1, ray: str | None = None
            ) -> Iterator[Callable[[Sequence[J]], list[R]]]:
    """A function mapping jobs to ``fn``'s outcomes in job order: in this process
    (``jobs=1``), in ``jobs`` worker processes, or on Ray at ``ray``. ``fn`` must pickle by
    reference (a module-level function, or a ``functools.partial`` of one) and take and
    give plain data. Used by the fuzz campaign and the differential soak."""
    if ray is not None:
        with _ray(ray, jobs, fn) as mapper:
            yield mapper
        return
    if jobs <= 1:
        yield lambda js: [fn(j) for j in js]
        return
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        yield lambda js: list(pool.map(fn, js))


def _backend(jobs: int, ray: str | None, crosscheck: CrossCheckFn | None
             ) -> AbstractContextManager[Callable[[Sequence[RunJob]], list[RunOutcome]]]:
    """The campaign's runs on :func:`backend`."""
    return backend(partial(_run_job, crosscheck=crosscheck), jobs, ray)


def _call(fn: Callable[[Any], Any], job: Any) -> Any:
    """``fn(job)``, as a Ray task (Ray remotes a plain module-level function)."""
    return fn(job)


@contextmanager
def _ray(address: str, jobs: int, fn: Callable[[Any], Any]
         ) -> Iterator[Callable[[Sequence[Any]], list[Any]]]:
    try:
        import ray
    except ImportError:
        raise FrobError("--ray needs the ray package, which is not installed", None,
                        'install it with: pip install "ray>=2.40"') from None
    started = False
    if not ray.is_initialized():
        try:
            if address == "local":
                ray.init(num_cpus=max(1, jobs), include_dashboard=False)
            else:
                ray.init(address=address)
        except (ConnectionError, ValueError, RuntimeError) as e:
            raise FrobError(f"cannot connect to the Ray cluster at {address!r}: {e}", None,
                            "give the address of a running cluster (ray start --head), "
                            "'auto' for the one this machine belongs to, or 'local'") from None
        started = True
    remote = ray.remote(_call)
    try:
        yield lambda js: list(ray.get([remote.remote(fn, j) for j in js]))
    finally:
        if started:
            ray.shutdown()


# --------------------------------------------------------------------------- the campaign


def world_for(module_path: Path, given: Path | None) -> Path:
    """The world a spec file's runs start from: its own ``worlds/<stem>.toml`` (beside the
    file, or beside its folder, as ``examples/`` and ``worlds/`` are), else ``given``,
    else :data:`OPEN_FLOOR`."""
    stem = module_path.stem
    for folder in (module_path.parent, module_path.parent.parent):
        own = folder / "worlds" / f"{stem}.toml"
        if own.is_file():
            return own
    return given if given is not None else OPEN_FLOOR


def targets(paths: Sequence[str], world: Path | None = None) -> list[Target]:
    """The specs named by ``paths``: spec files or folders (every spec in them) or
    ``FILE:TASK`` (that one spec), with the world each starts from.

    Raises
    ------
    SpecError
        A path that does not exist, a file that does not load, an unknown task, or no
        spec at all.
    """
    from frob_spec.loader import find_spec, load_path, spec_files, split_target

    out: list[Target] = []
    for target in paths:
        p, task = split_target(target)
        for f in spec_files(p):
            m = load_path(f)
            specs = list(m.specs) if task is None else [find_spec(m, task)]
            out.extend(Target(m, s, world_for(m.path, world)) for s in specs)
    if not out:
        raise SpecError(f"no specs found in {', '.join(paths)}", None,
                        "give spec files (.py with module-level spec(...) objects) or folders")
    return out


def _check(t: Target, dt: float, out: Path, cache: Any) -> list[Result]:
    from checker.batch import check_modules
    from checker.check import CheckOptions

    one = dataclasses.replace(t.module, specs=(t.spec,))
    # absolute, so a worker elsewhere finds the certificates it re-checks
    (checked,) = check_modules([one], CheckOptions(dt=dt, out=(out / "check").resolve()),
                               jobs=1, cache=cache)
    checked.raise_error()
    return checked.results


def _preflight(t: Target, dt: float, duration: float) -> None:
    """Refuse, before any run, what every run would refuse: a world that does not load,
    a robot without what the spec needs, assumptions no schedule meets."""
    from frob_spec.validation import validate_spec
    from runtime.world import load_world

    load_world(t.world)
    validate_spec(t.spec)
    random_scenario(t.spec, rng_for(0, 0, "scenario"), dt=dt, duration=duration)


def campaign(specs: Sequence[Target], *, runs: int, seed: int = 0,
             duration: float = DEFAULT_DURATION, dt: float = 0.01, out: Path = DEFAULT_OUT,
             jobs: int = 1, ray: str | None = None, cache: Any = None,
             crosscheck: CrossCheckFn | None = None, jitter: Jitter = DEFAULT_JITTER,
             progress: bool = False) -> list[SpecCampaign]:
    """Run ``runs`` randomised runs of each spec and cross-check each; write the files of
    every run with an alarm (or a crash) under ``out``.

    Parameters
    ----------
    specs:
        What to run (:func:`targets`).
    runs, seed, duration, dt:
        Runs per spec, the campaign seed, simulated seconds per run, the tick.
    out:
        Where certificates (``out/check``) and the files of findings go.
    jobs, ray:
        ``jobs`` worker processes (1: this process), or Ray at ``ray`` (an address,
        ``auto`` or ``local``, which starts a local instance of ``jobs`` CPUs).
    cache:
        A :class:`checker.cache.Cache` for the checks, or ``None``.
    crosscheck:
        The cross-check (default :func:`checker.crosscheck.crosscheck`); it must pickle
        by reference (a module-level function) to reach worker processes.

    Raises
    ------
    FrobError
        Bad arguments, or a spec, world or assumptions no run can be made of.
    """
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise FrobError(f"--runs must be a whole number >= 1, got {runs!r}")
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise FrobError(f"--jobs must be a whole number >= 1, got {jobs!r}")
    for name, v in (("duration", duration), ("dt", dt)):
        if not (math.isfinite(v) and v > 0):
            raise FrobError(f"--{name} must be a positive finite number of seconds, got {v:g}")
    for t in specs:
        _preflight(t, dt, duration)
    done: list[SpecCampaign] = []
    with _backend(jobs, ray, crosscheck) as mapper:
        for n, t in enumerate(specs, 1):
            if progress:
                print(f"[{n}/{len(specs)}] {t.module.name} {t.spec.name}: checking, then "
                      f"{runs} run(s)", file=sys.stderr, flush=True)
            results = _check(t, dt, out, cache)
            batch = [RunJob(str(t.module.path.resolve()), t.module.name, t.spec.name, i, seed,
                            str(t.world.resolve()), duration, dt,
                            str(run_dir(out, t.module.name, t.spec.name, i)), tuple(results),
                            jitter) for i in range(runs)]
            t0 = time.perf_counter()
            outcomes = mapper(batch)
            c = SpecCampaign(t, results, outcomes, out, duration, dt, seed,
                             time.perf_counter() - t0)
            for o in outcomes:
                if o.finding:
                    c.files[o.index] = _write_finding(c.run_dir(o.index), o)
            done.append(c)
    return done


def _write_finding(folder: Path, o: RunOutcome) -> dict[str, str]:
    """The world, scenario and (when there is one) trace of a run worth replaying."""
    from frob_spec.atomic import write_atomically
    from frob_spec.trace import TraceWriter

    files: dict[str, str] = {}
    for kind, data in (("world", o.world), ("scenario", o.scenario)):
        if data:  # a run that failed before drawing it has none
            files[kind] = str(folder / f"{kind}.json")
            write_atomically(Path(files[kind]), _json_bytes(data).decode())
    if o.trace is not None:
        files["trace"] = str(folder / "trace.jsonl")
        with TraceWriter(files["trace"], o.trace.header) as w:
            for rec in o.trace.ticks:
                w.write_tick(rec)
            end = o.trace.end or {}
            w.close(str(end.get("status", "stopped")), end.get("result"),
                    str(end.get("reason", "")))
    return files


# --------------------------------------------------------------------------- reports


def replay_commands(c: SpecCampaign, o: RunOutcome) -> list[str]:
    """The commands that make run ``o`` of ``c`` again and cross-check its trace."""
    files = c.files.get(o.index)
    if files is None or "world" not in files or "scenario" not in files:
        return []
    q = shlex.quote
    cmd = (f"frob-check run {q(f'{c.target.module.path}:{c.task}')} --world {q(files['world'])} "
           f"--scenario {q(files['scenario'])} --seed {o.seed} --duration {c.duration:g} "
           "--policy first")
    if c.dt != 0.01:
        cmd += f" --dt {c.dt:g}"
    if "trace" not in files:
        return [cmd]
    return [cmd, f"frob-check crosscheck {q(files['trace'])}"]


def _run_json(c: SpecCampaign, o: RunOutcome) -> dict[str, Any]:
    r = o.world.get("robot")
    return {"index": o.index, "seed": o.seed, "ending": o.ending, "reason": o.reason,
            "ticks": o.ticks, "duration": o.duration, "error": o.error,
            "start": None if r is None else [r["x"], r["y"], r["heading"]],
            "events": o.scenario.get("events", []), "alarms": list(o.alarms),
            "conflicts": o.conflicts, "first_conflict": o.first_conflict,
            "files": c.files.get(o.index), "replay": replay_commands(c, o)}


def report_json(campaigns: Sequence[SpecCampaign], *, backend: str = "") -> dict[str, Any]:
    """Everything a campaign found, as JSON-ready data.

    All but ``timing`` depends only on the specs, worlds and options, never on the back
    end or the number of workers (``timing`` holds the wall-clock figures)."""
    specs = []
    for c in campaigns:
        specs.append({
            "module": c.module, "task": c.task, "file": str(c.target.module.path),
            "world": str(c.target.world),
            "properties": [{"property": r.property, "kind": r.kind, "verdict": r.verdict}
                           for r in c.results],
            "runs": [_run_json(c, o) for o in c.outcomes],
            "alarms": c.alarms_by_cause(), "errors": c.errors, "conflicts": c.conflicted,
        })
    first = campaigns[0] if campaigns else None
    total = {cause: sum(c.alarms_by_cause()[cause] for c in campaigns) for cause in CAUSES}
    return {
        "format": REPORT_FORMAT, "version": REPORT_VERSION,
        "tool_version": frob_spec.__version__,
        "campaign": {"runs": len(first.outcomes) if first else 0,
                     "seed": first.seed if first else 0,
                     "duration": first.duration if first else DEFAULT_DURATION,
                     "dt": first.dt if first else 0.01},
        "specs": specs,
        "summary": {"specs": len(campaigns), "runs": sum(len(c.outcomes) for c in campaigns),
                    "alarms": total, "errors": sum(c.errors for c in campaigns),
                    "conflicts": sum(c.conflicted for c in campaigns),
                    "runs_with_findings": sum(o.finding for c in campaigns for o in c.outcomes),
                    "exit_code": exit_code(campaigns)},
        "timing": {"backend": backend,
                   "specs": [{"module": c.module, "task": c.task,
                              "wall_seconds": round(c.wall_seconds, 3),
                              "runs_per_second": round(c.runs_per_second, 3)
                              if math.isfinite(c.runs_per_second) else None}
                             for c in campaigns]},
    }


def exit_code(campaigns: Sequence[SpecCampaign]) -> int:
    """0 when no run has a finding (an alarm, an effector conflict, a crash), else 1."""
    return EXIT_ALARM if any(o.finding for c in campaigns for o in c.outcomes) else EXIT_OK

