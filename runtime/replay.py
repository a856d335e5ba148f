"""Counterexample replay: a checker's counterexample staged, run and judged in physics.

The checker confirms a counterexample on a kinematic robot (the reference semantics
fed the solver's events and readings); this module asks whether the same violation
happens on the physics robot. Four steps, each a function so they can be timed and
tested apart:

1. :func:`runtime.counterexample.load_counterexample` reads the ``*.cex.jsonl`` trace
   and checks everything in it that the replay relies on (it is data from disk: never
   trusted);
2. :func:`runtime.staging.stage` turns it into a world and a scenario (readings the
   world can produce are placed in it, the others injected);
3. :func:`run_staged` runs the spec in that world with the conflict policy ``"first"``
   (a conflict is recorded and the run goes on), long enough to cover the violation
   plus the slack;
4. :func:`judge` says REPRODUCED when the physics trace shows the same violation near
   the same tick (within the slack), else NOT REPRODUCED with the first tick at which
   the physics run left the counterexample's path (the active tasks or the status
   differ) and why.

:func:`write_inputs` writes the scenario (and a synthesised world), :func:`write_outputs`
the pictures, the HTML player and ``report.json``; :func:`replay_counterexample` does
it all. Times in ticks are the counterexample's ``dt``.
"""

from __future__ import annotations

import json
import math
import os
import time as wallclock
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from frob_spec.atomic import write_atomically
from frob_spec.errors import FrobError, SpecError
from frob_spec.properties import Spec
from frob_spec.recording import trace_header
from frob_spec.stdio import STDIN_NAME
from frob_spec.ticks import last_tick_at_or_before
from frob_spec.trace import Trace, TraceWriter, read_trace
from runtime.counterexample import (
    Counterexample,
    Pose,
    ReplayError,
    TaskKey,
    active_tasks,
    load_counterexample,
    load_spec,
)
from runtime.executor import RunResult, run
from runtime.scenario import scriptable_events
from runtime.staging import Staged, stage
from runtime.world import World

__all__ = [
    "PhysicsRun",
    "Divergence",
    "Verdict",
    "ReplayReport",
    "run_staged",
    "judge",
    "divergence",
    "write_inputs",
    "write_outputs",
    "replay_counterexample",
]


# ---------------------------------------------------------------------------
# Running


@dataclass
class PhysicsRun:
    """The physics run of a staged counterexample.

    Attributes
    ----------
    result:
        The run's outcome, or ``None`` if the spec raised (``error``).
    error:
        The spec's error (an instantaneous loop, a missing capability), or ``None``.
    error_tick:
        The tick the error came at (the ticks recorded before it).
    trace:
        The physics trace as written (without ticks after an error).
    """

    result: RunResult | None
    error: FrobError | None
    error_tick: int
    trace: Trace
    trace_path: str

    @property
    def violations(self) -> dict[str, list[int]]:
        """Each ``always`` / ``never`` monitor's ticks of violation, from the trace."""
        out: dict[str, list[int]] = {}
        for rec in self.trace.ticks:
            for name in rec.get("violations", ()):
                out.setdefault(name, []).append(rec["tick"])
        return out


def run_staged(spec: Spec, cex: Counterexample, staged: Staged, trace_path: str | os.PathLike[str],
               *, seed: int = 0) -> PhysicsRun:
    """Run ``spec`` in the staged world and scenario, recording the trace to ``trace_path``."""
    path = os.fspath(trace_path)
    seen = [0]

    def watch(step: Any, snapshot: Mapping[str, Any]) -> None:
        seen[0] = step.tick + 1  # the ticks recorded, should the spec raise

    try:
        result = run(spec, staged.world, staged.scenario, dt=cex.dt, duration=staged.duration,
                     seed=seed, trace=path, conflict_policy="first", live=watch)
    except SpecError as e:
        # the spec itself stopped the run (the timelock's instantaneous loop): its trace
        # holds no ticks then, but says why
        header = {**trace_header(spec, cex.dt), "seed": seed}
        with TraceWriter(path, header) as w:
            w.close("stopped", None, f"the spec raised at tick {seen[0]}: {e.message}")
        return PhysicsRun(None, e, seen[0], read_trace(path), path)
    return PhysicsRun(result, None, 0, read_trace(path), path)


# ---------------------------------------------------------------------------
# Judging


@dataclass(frozen=True)
class Divergence:
    """The first tick where the physics run left the counterexample's path."""

    tick: int
    time: float
    cex_pose: Pose | None
    physics_pose: Pose | None
    cex_active: tuple[str, ...]
    physics_active: tuple[str, ...]
    cex_status: str | None
    physics_status: str | None
    reason: str

    def to_json(self) -> dict[str, Any]:
        return {"tick": self.tick, "time": self.time,
                "cex_pose": None if self.cex_pose is None else list(self.cex_pose),
                "physics_pose": None if self.physics_pose is None else list(self.physics_pose),
                "cex_active": list(self.cex_active), "physics_active": list(self.physics_active),
                "cex_status": self.cex_status, "physics_status": self.physics_status,
                "reason": self.reason}


@dataclass(frozen=True)
class Verdict:
    """REPRODUCED or not, why, the physics tick that shows it, or where the run diverged."""

    reproduced: bool
    reason: str
    tick: int | None = None
    divergence: Divergence | None = None

    @property
    def word(self) -> str:
        return "REPRODUCED" if self.reproduced else "NOT REPRODUCED"


def _conflict_effectors(rec: Mapping[str, Any]) -> set[str]:
    return {str(c["effector"]) for c in rec["conflicts"]}


def _near(ticks: Sequence[int], target: int, within: int) -> int | None:
    """The tick of ``ticks`` nearest ``target`` within ``within`` (the earlier on a tie)."""
    close = [t for t in ticks if abs(t - target) <= within]
    return min(close, key=lambda t: (abs(t - target), t)) if close else None


def judge(cex: Counterexample, phys: PhysicsRun, slack: float) -> Verdict:
    """Whether the physics run shows the counterexample's violation within ``slack`` s."""
    dt = cex.dt
    within = last_tick_at_or_before(slack, dt)
    ticks = phys.trace.ticks
    if cex.kind == "timelock":
        from frob_spec.errors import InstantaneousLoopError

        when = cex.tick or 0
        if isinstance(phys.error, InstantaneousLoopError) and phys.error_tick == when:
            return Verdict(True, f"tick {when} raised the instantaneous loop: "
                                 f"{phys.error.message}", when)
        return _not(cex, phys, f"the physics run's tick {when} did not raise the "
                               "instantaneous-loop error" + _stopped(phys))
    assert cex.tick is not None
    k = cex.tick
    if cex.kind == "conflict":
        want = _conflict_effectors(cex.trace.ticks[k])
        hits = [r["tick"] for r in ticks if r["conflicts"] and want <= _conflict_effectors(r)]
        at = _near(hits, k, within)
        if at is not None:
            return Verdict(True, f"{' and '.join(sorted(want))} written by two tasks at "
                                 f"t = {at * dt:g} s (tick {at}; the counterexample: tick {k})",
                           at)
        other = [r["tick"] for r in ticks if r["conflicts"]]
        more = f"; the physics run conflicts at tick {other[0]}" if other else \
            "; the physics run has no conflict"
        return _not(cex, phys, f"no conflict on {' and '.join(sorted(want))} within "
                               f"{slack:g} s of t = {k * dt:g} s{more}")
    if cex.kind in ("always", "never"):
        hits = phys.violations.get(cex.property_name, [])
        at = _near(hits, k, within)
        if at is not None:
            return Verdict(True, f"{cex.kind} {cex.property_name!r} broken at t = {at * dt:g} s "
                                 f"(tick {at}; the counterexample: tick {k})", at)
        more = f"; the physics run breaks it first at tick {hits[0]}" if hits else ""
        return _not(cex, phys, f"{cex.property_name!r} is not broken within {slack:g} s of "
                               f"t = {k * dt:g} s{more}")
    if cex.kind == "deadline":
        if k < len(ticks) and ticks[k]["status"] == "running":
            return Verdict(True, f"still running at the deadline t = {k * dt:g} s (tick {k})", k)
        return _not(cex, phys, f"the task was not running at the deadline t = {k * dt:g} s"
                               + _stopped(phys))
    wait = cex.deadlock_wait()
    assert wait is not None, "a deadlock counterexample whose tick has no active task"
    key, reached, length = wait
    run_start: int | None = None
    for r in ticks:
        if key in active_tasks(r):
            run_start = r["tick"] if run_start is None else run_start
            if r["tick"] - run_start + 1 >= length and abs(run_start - reached) <= within:
                return Verdict(True, f"{key[0]} ({Path(key[1]).name}:{key[2]}) reached at "
                                     f"t = {run_start * dt:g} s (the counterexample: "
                                     f"{reached * dt:g} s) and still waiting {length} ticks "
                                     f"later, at tick {r['tick']}", r["tick"])
        else:
            run_start = None
    return _not(cex, phys, f"{key[0]} ({Path(key[1]).name}:{key[2]}) was not reached within "
                           f"{slack:g} s of t = {reached * dt:g} s and kept waiting "
                           f"{length} ticks")


def _stopped(phys: PhysicsRun) -> str:
    if phys.error is not None:
        return f" (the spec raised at tick {phys.error_tick}: {phys.error.message})"
    end = phys.trace.end or {}
    return f" (the run ended: {end.get('reason', '')})"


def _label(key: TaskKey) -> str:
    return f"{key[0]} ({Path(key[1]).name}:{key[2]})"


def _not(cex: Counterexample, phys: PhysicsRun, why: str) -> Verdict:
    div = divergence(cex, phys)
    return Verdict(False, why if div is None else f"{why}; {div.reason}", None, div)


def divergence(cex: Counterexample, phys: PhysicsRun) -> Divergence | None:
    """The first tick where the active tasks (name, file, line) or the status differ
    between the counterexample and the physics run, or where the physics run ended
    before the counterexample did; ``None`` if it followed the counterexample to its end."""
    dt = cex.dt
    ct, pt = cex.trace.ticks, phys.trace.ticks
    for k in range(min(len(ct), len(pt))):
        a, b = ct[k], pt[k]
        ka, kb = active_tasks(a), active_tasks(b)
        if ka == kb and a["status"] == b["status"]:
            continue
        reasons = []
        for key in sorted(ka - kb):
            reasons.append(_left_early(key, k, ct, pt, dt))
        for key in sorted(kb - ka):
            reasons.append(_stayed(key, k, ct, pt, dt))
        if a["status"] != b["status"]:
            reasons.append(f"the task is {b['status']} in the physics run, {a['status']} in "
                           "the counterexample")
        cp, pp = cex.pose(k), _world_pose(b)
        where = ""
        if cp is not None and pp is not None:
            where = (f" (the physics robot at ({pp[0]:.2f}, {pp[1]:.2f}) heading {pp[2]:.0f} "
                     f"deg, the counterexample's at ({cp[0]:.2f}, {cp[1]:.2f}) heading "
                     f"{cp[2]:.0f} deg, {math.dist(cp[:2], pp[:2]):.3f} m apart)")
        return Divergence(k, k * dt, cp, pp, tuple(map(_label, sorted(ka))),
                          tuple(map(_label, sorted(kb))), a["status"], b["status"],
                          f"the runs part at t = {k * dt:g} s (tick {k}): "
                          + "; ".join(reasons) + where)
    if len(pt) < len(ct):
        k = len(pt)
        last = pt[-1] if pt else None
        end = phys.trace.end or {}
        why = (f"the spec raised at tick {phys.error_tick}: {phys.error.message}"
               if phys.error is not None else str(end.get("reason", "")))
        return Divergence(k, k * dt, cex.pose(k), None if last is None else
                          _world_pose(last), tuple(map(_label, sorted(active_tasks(ct[k])))), (),
                          ct[k]["status"], None if last is None else last["status"],
                          f"the physics run ended ({why}) before t = {k * dt:g} s (tick {k}), "
                          "where the counterexample goes on")
    return None


def _world_pose(rec: Mapping[str, Any]) -> Pose | None:
    pose = (rec.get("world") or {}).get("pose")
    return None if pose is None else (float(pose[0]), float(pose[1]), float(pose[2]))


def _span(key: TaskKey, k: int, ticks: Sequence[Mapping[str, Any]],
          forward: bool) -> int | None:
    """The tick after ``k`` at which ``key`` stops being active (forward) or starts (not
    forward: the first tick from ``k`` on where it is active), or ``None``."""
    for r in ticks[k:]:
        if (key in active_tasks(r)) != forward:
            return int(r["tick"])
    return None


def _left_early(key: TaskKey, k: int, ct: Sequence[Mapping[str, Any]],
                pt: Sequence[Mapping[str, Any]], dt: float) -> str:
    """``key`` is active in the counterexample at ``k`` but not in the physics run."""
    if k > 0 and key in active_tasks(pt[k - 1]):
        end = _span(key, k, ct, True)
        then = "it runs to the end there" if end is None else f"there at t = {end * dt:g} s"
        return (f"{_label(key)} ended {((end or len(ct)) - k) * dt:.2f} s earlier in the "
                f"physics run (at t = {k * dt:g} s; in the counterexample {then})")
    later = _span(key, k, pt, False)
    if later is not None:
        return (f"{_label(key)} started {(later - k) * dt:.2f} s later in the physics run "
                f"(at t = {later * dt:g} s; in the counterexample at t = {k * dt:g} s)")
    return f"{_label(key)} is active in the counterexample, never from here in the physics run"


def _stayed(key: TaskKey, k: int, ct: Sequence[Mapping[str, Any]],
            pt: Sequence[Mapping[str, Any]], dt: float) -> str:
    """``key`` is active in the physics run at ``k`` but not in the counterexample."""
    if k > 0 and key in active_tasks(ct[k - 1]):
        end = _span(key, k, pt, True)
        if end is None:
            return (f"{_label(key)} lasted longer in the physics run: to its end, past "
                    f"t = {k * dt:g} s where it ended in the counterexample")
        return (f"{_label(key)} lasted {(end - k) * dt:.2f} s longer in the physics run "
                f"(to t = {end * dt:g} s; in the counterexample to t = {k * dt:g} s)")
    start = _span(key, k, ct, False)
    if start is not None:
        return (f"{_label(key)} started {(start - k) * dt:.2f} s earlier in the physics run "
                f"(at t = {k * dt:g} s; in the counterexample at t = {start * dt:g} s)")
    return f"{_label(key)} started in the physics run, never in the counterexample"


# ---------------------------------------------------------------------------
# Writing


@dataclass
class ReplayReport:
    """Everything a replay found, and where it wrote it.

    ``seconds`` holds the wall time of each step (``read``, ``stage``, ``run``, ``judge``,
    ``write``); it is not written to ``report.json``, which depends only on the inputs.
    """

    cex: Counterexample
    staged: Staged
    physics: PhysicsRun
    verdict: Verdict
    spec_changed: bool
    files: dict[str, str]
    seconds: dict[str, float] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        c, v = self.cex, self.verdict
        end = self.physics.trace.end or {}
        return {
            "verdict": v.word, "reason": v.reason,
            "counterexample": {"file": c.path, "property": c.property_name, "kind": c.kind,
                               "tick": c.tick, "time": None if c.tick is None else c.seconds,
                               "what": c.what, "spec": dict(c.spec_ref)},
            "physics": {"tick": v.tick, "time": None if v.tick is None else v.tick * c.dt,
                        "ticks": len(self.physics.trace.ticks), "ended": end.get("reason"),
                        "error": None if self.physics.error is None
                        else self.physics.error.message},
            "divergence": None if v.divergence is None else v.divergence.to_json(),
            "slack": self.staged.slack, "duration": self.staged.duration,
            "world": {"synthesised": self.staged.synthesised,
                      "file": self.files.get("world", self.staged.world.source)},
            "staged": [p.to_json() for p in self.staged.placements],
            "injected": [p.sensor for p in self.staged.injected],
            "events": {k: list(t) for k, t in sorted(c.events.items())},
            "spec_changed": self.spec_changed,
            "files": dict(sorted(self.files.items())),
        }


def _dumps(data: Any) -> str:
    return json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n"


def write_inputs(staged: Staged, out: Path) -> dict[str, str]:
    """Write the scenario (and a synthesised world) so ``frob-check run`` can re-run it."""
    files = {"scenario": str(out / "scenario.json")}
    write_atomically(out / "scenario.json", _dumps(staged.scenario_data))
    if staged.synthesised:
        files["world"] = str(out / "world.json")
        write_atomically(out / "world.json", _dumps(staged.world_data))
    return files


def write_outputs(report: ReplayReport, out: Path) -> None:
    """The trajectory and timeline PNGs with the violation (or divergence) marked, the
    HTML player and ``report.json``, into ``out``; their paths go into ``report.files``."""
    from runtime.player import write_player
    from runtime.plots import plot_timeline, plot_trajectory

    marks = _marks(report)
    trace = report.physics.trace
    files = report.files
    files["trajectory"] = str(out / "trajectory.png")
    files["timeline"] = str(out / "timeline.png")
    files["player"] = str(out / "player.html")
    files["report"] = str(out / "report.json")
    plot_trajectory(trace, report.staged.world, files["trajectory"], marks)
    plot_timeline(trace, files["timeline"], marks)
    write_player(Path(files["player"]), trace, report.staged.world, marks=marks,
                 title=f"{report.verdict.word}: {report.cex.property_name} "
                       f"({report.cex.spec_ref['task']})",
                 verdict=report.verdict.reason, cex=report.cex.trace)
    write_atomically(Path(files["report"]), _dumps(report.to_json()))


def _marks(report: ReplayReport) -> list[tuple[float, str]]:
    v, c = report.verdict, report.cex
    marks = []
    if v.tick is not None:
        marks.append((v.tick * c.dt, f"{c.kind} (physics)"))
    if c.tick is not None and c.tick != v.tick:
        marks.append((c.seconds, f"{c.kind} (counterexample)"))
    if v.divergence is not None:
        marks.append((v.divergence.time, "diverged"))
    return marks


def replay_counterexample(path: str | os.PathLike[str], *, world: World | None = None,
           out: str | os.PathLike[str] | None = None, seed: int = 0,
           slack: float | None = None, spec: Spec | None = None,
           belongs: Callable[[Counterexample, Spec], str | None] | None = None,
           spec_file: str | None = None) -> ReplayReport:
    """Replay the counterexample at ``path`` in physics and write what it shows.

    Parameters
    ----------
    path:
        The ``*.cex.jsonl`` file.
    world:
        The world to replay in (``None``: an open floor around the path).
    out:
        The folder to write into (default ``out/replay/<the file's stem>``).
    seed:
        The physics run's seed.
    slack:
        Seconds the violation may be away from the counterexample's time.
    spec:
        The spec, if already loaded (else from the header's file).
    spec_file:
        The spec file to load the spec from instead of the one the header names (which is
        imported only inside the project root, :mod:`frob_spec.import_policy`).
    belongs:
        Why the counterexample is not one of the spec's property (``None``: it is), asked
        before anything is staged; the checker passes its own judgement of the header
        against the spec's properties (``frob-check replay`` does), since the runtime
        cannot import the checker.

    Raises
    ------
    TraceError, ReplayError, SpecError, WorldError
        Bad input: named with the file and what is wrong (a counterexample that
        ``belongs`` refuses is a ReplayError).
    """
    t0 = wallclock.perf_counter()
    cex = load_counterexample(path)
    t_read = wallclock.perf_counter()
    changed = False
    if spec is None:
        spec, changed = load_spec(cex, spec_file)
    if belongs is not None:
        why = belongs(cex, spec)
        if why is not None:
            raise ReplayError(f"{cex.path}: this is no counterexample of {spec.name!r}: {why}",
                              None, "check the spec again (frob-check check) for a fresh "
                              "counterexample")
    stem = "stdin" if cex.path == STDIN_NAME else \
        Path(cex.path).name.removesuffix(".jsonl").removesuffix(".cex")
    folder = Path(out) if out is not None else Path("out") / "replay" / stem
    staged = stage(cex, world, slack=slack, scenario_path=str(folder / "scenario.json"),
                   world_path=str(folder / "world.json"), events=scriptable_events(spec.task))
    t1 = wallclock.perf_counter()
    files = write_inputs(staged, folder)
    files["trace"] = str(folder / "trace.jsonl")
    phys = run_staged(spec, cex, staged, files["trace"], seed=seed)
    t2 = wallclock.perf_counter()
    verdict = judge(cex, phys, staged.slack)
    t3 = wallclock.perf_counter()
    report = ReplayReport(cex, staged, phys, verdict, changed, files)
    write_outputs(report, folder)
    t4 = wallclock.perf_counter()
    report.seconds = {"read": t_read - t0, "stage": t1 - t_read, "run": t2 - t1,
                      "judge": t3 - t2, "write": t4 - t3}
    return report
