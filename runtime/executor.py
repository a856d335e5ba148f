"""The executor: a spec run on a simulated plant at a fixed tick, recorded as a trace.

One tick ``k`` (time ``k * dt``), in order:

1. the scenario's world actions for tick ``k`` are performed (``plant.act``);
2. the plant's physical state is snapshotted for the trace;
3. ``inputs = plant.inputs()``, with the scenario's events and overrides laid over it;
4. ``step = evaluator.step(inputs)`` — the one reference semantics;
5. the tick is recorded; the run stops if the task ended (``done`` / ``failed``) or,
   under the conflict policy ``"error"``, if two writers hit one effector;
6. ``plant.apply(step.outputs)``, ``plant.advance()``; the run stops on a plant fault
   (NaN in the state, the robot outside the world) or at the duration limit.

So a tick record holds what the robot read, what it commanded and where it was at
that moment. Nothing in the loop reads the wall clock or iterates a set, so the same
spec, world, scenario and seed give a byte-identical trace in any process. The trace
is streamed to disk and appears under its final name only when the run has ended
(an exception or Ctrl-C leaves nothing there); without a file the trace is kept in
memory and returned.

The endings, in :attr:`RunResult.ending` and in the end record's reason:

==========  =============================================================
done        the task ended with a result
failed      the task failed (its exception is the result)
duration    the duration limit was reached with the task still running
fault       the plant reported a fault (NaN, the robot left the world)
conflict    two writers hit one effector under the policy ``"error"``
==========  =============================================================
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time as wallclock
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, Protocol

from frob_spec.errors import SpecError
from frob_spec.evaluator import Conflict, ConflictPolicy, Evaluator, Step
from frob_spec.limits import MAX_RUN_TICKS, dt_problem
from frob_spec.properties import Spec
from frob_spec.recording import trace_header
from frob_spec.task import Task, as_task
from frob_spec.ticks import nearest_tick
from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, TraceWriter, to_json_value
from frob_spec.validation import validate_spec
from runtime.scenario import Scenario, load_scenario, scriptable_events

if TYPE_CHECKING:
    from runtime.world import World

__all__ = ["Ending", "ENDINGS", "Plant", "RunResult", "run", "task_and_robot"]

Ending = Literal["done", "failed", "duration", "fault", "conflict"]
ENDINGS: tuple[Ending, ...] = ("done", "failed", "duration", "fault", "conflict")

LiveView = Callable[[Step, Mapping[str, Any]], None]
"""Called after each recorded tick with the step and the plant's snapshot."""


class Plant(Protocol):
    """What the executor drives: :class:`runtime.plant.PhysicsPlant`'s interface."""

    dt: float
    time: float

    def inputs(self) -> dict[str, Any]: ...

    def apply(self, outputs: Mapping[str, Any]) -> None: ...

    def advance(self) -> None: ...

    def act(self, action: str, **args: Any) -> None: ...

    def snapshot(self) -> dict[str, Any]: ...

    def fault(self) -> str | None: ...


@dataclass(frozen=True)
class RunResult:
    """How a run went.

    Attributes
    ----------
    ending:
        Why it stopped: one of :data:`ENDINGS`.
    reason:
        The same for a person (the end record's reason).
    status:
        The task's status at the end: ``done``, ``failed`` or ``running``.
    result:
        The task's result (``None`` unless it ended).
    duration:
        Simulated seconds: the time of the last tick for a task that ended, else the
        time the plant reached.
    ticks:
        Tick records written.
    conflicts:
        Ticks with an effector conflict.
    first_conflict:
        The first of them, ``(tick, conflict)``, or ``None``.
    violations:
        For each ``always`` / ``never`` monitor that was false at some tick, the first
        such tick.
    trace_path:
        The trace file, or ``None`` when it was kept in memory.
    wall_seconds:
        Wall-clock seconds the run took.
    steps:
        Every evaluator step, when the trace was kept in memory (else ``None``).
    trace:
        The trace as its file would hold it (header, tick records, end record), when
        kept in memory (else ``None``; read the file with :func:`frob_spec.trace.read_trace`).
    """

    ending: Ending
    reason: str
    status: str
    result: Any
    duration: float
    ticks: int
    conflicts: int
    first_conflict: tuple[int, Conflict] | None
    violations: Mapping[str, int]
    trace_path: str | None
    wall_seconds: float
    steps: tuple[Step, ...] | None = None
    trace: Trace | None = None

    @property
    def realtime_factor(self) -> float:
        """Simulated seconds per wall-clock second (``inf`` for an instant run)."""
        return self.duration / self.wall_seconds if self.wall_seconds > 0 else math.inf

    @property
    def ok(self) -> bool:
        """Whether the task ended done."""
        return self.ending == "done"


def task_and_robot(target: Spec | Task | Any) -> tuple[Task, Any, tuple[Any, ...]]:
    """The task, robot (or ``None``) and monitors a run of ``target`` uses."""
    if isinstance(target, Spec):
        return target.task, target.robot, tuple(target.monitors())
    return as_task(target), None, ()


def _refuse_wrong_spec(target: Spec | Task) -> None:
    """Refuse, before the first tick, a spec ``check`` refuses too (one that needs what its
    robot lacks, :func:`frob_spec.validation.validate_spec`). What exploration cannot see
    (a branch it could not take) the evaluator still checks when that part starts."""
    if isinstance(target, Spec):
        validate_spec(target)


def _file_ref(name: str, file: str, data: bytes) -> dict[str, str]:
    return {"name": name, "file": file, "sha256": hashlib.sha256(data).hexdigest()}


def _world_ref(world: World) -> dict[str, str]:
    """The world as the header names it: its file, and the hash of what was loaded
    (the canonical JSON, so a world built in code is named as exactly)."""
    canonical = json.dumps(world.to_json(), sort_keys=True, separators=(",", ":"))
    return _file_ref(world.name, world.source, canonical.encode())


def _scenario_ref(scenario: Scenario | None) -> dict[str, str] | None:
    if scenario is None:
        return None
    try:
        data = Path(scenario.path).read_bytes()
    except OSError:
        data = repr(scenario).encode()
    return _file_ref(scenario.description, scenario.path, data)


def run(target: Spec | Task, world: World | str | os.PathLike[str],
        scenario: Scenario | str | os.PathLike[str] | None = None, *, dt: float = 0.01,
        duration: float | None = None, seed: int = 0, trace: str | os.PathLike[str] | None = None,
        conflict_policy: ConflictPolicy = "error", realtime: bool = False,
        live: LiveView | None = None, plant: Plant | None = None,
        keep_steps: bool = True) -> RunResult:
    """Run ``target`` in ``world`` until the task ends, the duration limit, a plant fault or
    (under policy ``"error"``) an effector conflict.

    Parameters
    ----------
    target:
        A :class:`~frob_spec.properties.Spec` (its task, robot and monitors are used) or a
        task.
    world:
        A :class:`~runtime.world.World` or a world file.
    scenario:
        A :class:`~runtime.scenario.Scenario` or a scenario file, or ``None``.
    dt:
        The tick length in seconds.
    duration:
        Stop after this many simulated seconds (``None``: when the task ends, or after
        :data:`frob_spec.limits.MAX_RUN_TICKS` ticks).
    seed:
        Seeds the plant's random numbers (sensor noise, odometry drift).
    trace:
        Stream the trace to this file (atomically). ``None``: keep it in memory and
        return it in :attr:`RunResult.trace`.
    conflict_policy:
        ``"error"`` (default): stop at the first tick where two writers hit one effector;
        ``"first"`` / ``"last"``: keep that writer's value, record the conflict, go on.
    realtime:
        Pace the ticks to the wall clock (for watching); by default the run goes as fast
        as it can.
    live:
        Called after each tick with the step and the plant's snapshot (a live view).
    plant:
        The plant to drive; by default a :class:`runtime.plant.PhysicsPlant` of ``world``
        at ``dt`` seeded with ``seed``.
    keep_steps:
        With ``trace=None``: keep the steps and the trace in memory (default). ``False``
        records nothing (the fastest run, for when only the outcome matters).

    Returns
    -------
    RunResult

    Raises
    ------
    CapabilityError, SpecError
        Before the first tick, if the spec is one ``check`` refuses too
        (:func:`frob_spec.validation.validate_spec`): it needs a capability its robot
        lacks, a property names an effector it cannot have, an assumption is about an
        event the task never reads.
    WorldError, ScenarioError
        If the world or scenario file is malformed or the scenario names something the
        world lacks.
    SpecError
        For a bad ``dt`` (outside :data:`frob_spec.limits.MIN_DT` ..
        :data:`~frob_spec.limits.MAX_DT`), a ``duration`` of more than
        :data:`~frob_spec.limits.MAX_RUN_TICKS` ticks, a bad ``conflict_policy``, or if
        the spec itself fails while running; a trace file is not written then.
    """
    if isinstance(dt, bool) or not isinstance(dt, int | float) or not (math.isfinite(dt)
                                                                       and dt > 0):
        raise SpecError(f"dt must be a positive number of seconds, got {dt!r}")
    if duration is not None and (isinstance(duration, bool)
                                 or not isinstance(duration, int | float)
                                 or not (math.isfinite(duration) and duration >= 0)):
        raise SpecError(f"duration must be a finite number of seconds >= 0, got {duration!r}")
    if conflict_policy not in ("error", "first", "last"):
        raise SpecError(f"conflict_policy is 'error', 'first' or 'last', got {conflict_policy!r}")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise SpecError(f"seed must be an int, got {seed!r}")
    why = dt_problem(dt)
    if why is not None:
        raise SpecError(why, None, "the limits are frob_spec.limits.MIN_DT and MAX_DT")
    if duration is not None and duration / dt >= MAX_RUN_TICKS + 0.5:  # no int of 1e308 / dt
        raise SpecError(f"a run of {duration:g} s at dt = {dt:g} s is {duration / dt:,.0f} "
                        f"ticks; a run lasts at most {MAX_RUN_TICKS:,} ticks "
                        f"({MAX_RUN_TICKS * dt:g} s at this dt)", None,
                        "give a shorter duration (the limit is frob_spec.limits.MAX_RUN_TICKS: "
                        "a run is kept in memory for its cross-check)")
    from runtime.world import World, load_world

    w = world if isinstance(world, World) else load_world(world)
    task, robot, monitors = task_and_robot(target)
    scen: Scenario | None
    if scenario is None or isinstance(scenario, Scenario):
        scen = None if scenario is None else scenario.with_dt(dt)
    else:
        scen = load_scenario(scenario, dt=dt, events=scriptable_events(task))
    if scen is not None:
        scen.check_world(w)
    _refuse_wrong_spec(target)
    # "error" is decided here, after the tick is recorded: the evaluator keeps the first
    # writer so the conflicting tick still has a complete record
    ev = Evaluator(task, dt=dt, robot=robot, monitors=monitors,
                   conflict_policy="first" if conflict_policy == "error" else conflict_policy)
    if plant is None:
        from runtime.plant import PhysicsPlant

        plant = PhysicsPlant(w, dt=dt, seed=seed)
    header = {**trace_header(target, dt, robot), "world": _world_ref(w),
              "scenario": _scenario_ref(scen), "seed": seed}
    limit = MAX_RUN_TICKS if duration is None else nearest_tick(duration, dt)
    loop = _Loop(ev, plant, scen, dt, conflict_policy, limit, realtime, live)
    t0 = wallclock.perf_counter()
    if trace is not None:
        path = os.fspath(trace)
        with TraceWriter(path, header) as writer:
            loop.go(writer.write_tick)
            writer.close(loop.end_status, loop.end_result, loop.reason)
        return loop.result(wallclock.perf_counter() - t0, path)
    if not keep_steps:
        loop.go(None)
        return loop.result(wallclock.perf_counter() - t0, None)
    records: list[dict[str, Any]] = []
    steps: list[Step] = []

    def keep(record: Mapping[str, Any]) -> None:
        records.append(to_json_value(record))  # type: ignore[arg-type]

    loop.go(keep, steps)
    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **header})
    end = to_json_value({"type": "end", "ticks": len(records), "status": loop.end_status,
                         "result": loop.end_result, "reason": loop.reason})
    mem = Trace(header=head, ticks=records, end=end)  # type: ignore[arg-type]
    return loop.result(wallclock.perf_counter() - t0, None, tuple(steps), mem)


class _Loop:
    """The tick loop and what it found; one per run."""

    def __init__(self, ev: Evaluator, plant: Plant, scenario: Scenario | None, dt: float,
                 policy: ConflictPolicy, limit: int | None, realtime: bool,
                 live: LiveView | None) -> None:
        self.ev, self.plant, self.scenario, self.dt = ev, plant, scenario, dt
        self.policy, self.limit, self.realtime, self.live = policy, limit, realtime, live
        self.ticks = 0
        self.advanced = 0
        self.conflicts = 0
        self.first_conflict: tuple[int, Conflict] | None = None
        self.violations: dict[str, int] = {}
        self.ending: Ending = "duration"
        self.reason = ""
        self.last: Step | None = None

    def go(self, record: Callable[[Mapping[str, Any]], None] | None,
           steps: list[Step] | None = None) -> None:
        ev, plant, scenario, dt = self.ev, self.plant, self.scenario, self.dt
        start = wallclock.perf_counter()
        k = 0
        while self.limit is None or k < self.limit:
            t = k * dt
            if scenario is not None:
                for a in scenario.actions_at(k, t):
                    plant.act(a.action, **a.kwargs)
            snap = plant.snapshot() if record is not None or self.live is not None else None
            inputs = plant.inputs()
            if scenario is not None:
                if k == 0:  # an override of the wrong kind is the scenario's fault, not the spec's
                    scenario.check_readings(inputs)
                inputs.update(scenario.inputs_at(k, t))
            step = ev.step(inputs)
            self.last = step
            if step.conflicts:
                self.conflicts += 1
                if self.first_conflict is None:
                    self.first_conflict = (k, step.conflicts[0])
            for name in step.violations:
                self.violations.setdefault(name, k)
            if record is not None:
                rec = step.to_record()
                rec["world"] = snap
                record(rec)
            if steps is not None:
                steps.append(step)
            self.ticks = k + 1
            if self.live is not None:
                self.live(step, snap or {})
            if ev.done:
                self.ending = "done" if ev.status == "done" else "failed"
                self.reason = (f"done: the task finished at t = {t:g} s" if ev.status == "done"
                               else f"failed: the task failed at t = {t:g} s")
                return
            if step.conflicts and self.policy == "error":
                c = step.conflicts[0]
                self.ending = "conflict"
                self.reason = (f"conflict: at t = {t:g} s {c.effector} was written by "
                               + " and ".join(c.writers))
                return
            plant.apply(step.outputs)
            plant.advance()
            self.advanced = k + 1
            fault = plant.fault()
            if fault is not None:
                self.ending = "fault"
                self.reason = f"fault: {fault} at t = {(k + 1) * dt:g} s"
                return
            if self.realtime:
                ahead = start + (k + 1) * dt - wallclock.perf_counter()
                if ahead > 0:
                    wallclock.sleep(ahead)
            k += 1
        self.reason = f"duration: the limit of {k * dt:g} s was reached"

    @property
    def end_status(self) -> str:
        return self.ending if self.ending in ("done", "failed") else "stopped"

    @property
    def end_result(self) -> Any:
        return self.ev.result if self.ev.done else None

    def result(self, wall: float, path: str | None, steps: tuple[Step, ...] | None = None,
               trace: Trace | None = None) -> RunResult:
        ev = self.ev
        done = self.ending in ("done", "failed")
        duration = (self.ticks - 1) * self.dt if done else self.advanced * self.dt
        return RunResult(self.ending, self.reason, ev.status if ev.status != "idle" else "running",
                         ev.result if ev.done else None, max(0.0, duration), self.ticks,
                         self.conflicts, self.first_conflict, dict(self.violations), path, wall,
                         steps, trace)
