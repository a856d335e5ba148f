"""The reference semantics: one pure, deterministic, discrete-time evaluator.

:class:`Evaluator` runs a task at a fixed ``dt``. Each call of :meth:`step`
is one tick: given that tick's sensor inputs it returns a :class:`Step` with
the effector commands, the events that occurred, the task's status or result,
the active configuration (which task and subtask is running, with its spec
line) and any effector conflicts. Nothing else in the project defines what a
spec does: the runtime feeds this evaluator from physics, the tests from
scripted streams, and the checker is tested against it.

One tick, in order:

1. inputs are set; messages sent on the previous tick are delivered;
2. ``check``: the active task tree looks at its terminating events top-down
   (outer terminations first, left branches first); ended tasks hand their
   results on and successors start at once (instantaneous chains settle here:
   at most ``max_instant`` tasks may start and end within one tick);
3. ``collect``: the active primitive tasks' controllers are sampled; two
   writers in different parallel branches that drive one actuator resource are
   a conflict (resolved by ``conflict_policy``: the first writer, the last, or
   an error);
4. monitors (the spec's ``always`` / ``never`` predicates) are sampled.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

from frob_spec._instances import Inst, Root, parallel, show_branch, start_instance
from frob_spec._signals import Ctx, Instantiation
from frob_spec.behavior import Behavior
from frob_spec.capabilities import Robot, capability_of_sensor, event_input_names
from frob_spec.contract import ContractBreak
from frob_spec.errors import FrobError, InstantaneousLoopError, SpecError
from frob_spec.event import occurs
from frob_spec.limits import dt_problem
from frob_spec.source import SourceLoc, caller_loc
from frob_spec.task import Task, as_task

__all__ = ["Evaluator", "Step", "ActiveTask", "Conflict", "ConflictError", "Monitor",
           "ConflictPolicy"]

ConflictPolicy = Literal["first", "last", "error"]


@dataclass(frozen=True, slots=True)
class ActiveTask:
    """One active leaf of the task tree: its path from the root, its spec line, and the
    tick it started (so a task that ends and starts again on one tick is seen to)."""

    path: str
    task: str
    file: str
    line: int
    branch: str
    since: int = 0

    def to_json(self) -> dict[str, Any]:
        return {"path": self.path, "task": self.task, "file": self.file, "line": self.line,
                "branch": self.branch, "since": self.since}


@dataclass(frozen=True, slots=True)
class Conflict:
    """Two or more unarbitrated writers drove one effector's actuator in one tick."""

    effector: str
    writers: tuple[str, ...]
    chosen: Any

    def to_json(self) -> dict[str, Any]:
        return {"effector": self.effector, "writers": list(self.writers), "chosen": self.chosen}


class ConflictError(FrobError, RuntimeError):
    """Raised under ``conflict_policy="error"`` when two writers hit one effector."""


@dataclass(frozen=True, slots=True)
class Monitor:
    """A boolean behavior that must hold at every tick (``always``); ``never`` negates."""

    name: str
    predicate: Behavior
    loc: SourceLoc


@dataclass(frozen=True, slots=True)
class Step:
    """What happened at one tick."""

    tick: int
    time: float
    inputs: Mapping[str, Any]
    outputs: dict[str, Any]
    events: dict[str, Any]
    active: tuple[ActiveTask, ...]
    conflicts: tuple[Conflict, ...]
    status: str
    result: Any
    violations: tuple[str, ...] = field(default=())

    def to_record(self) -> dict[str, Any]:
        """The tick record of the trace format (values not yet JSON-converted)."""
        rec = {"type": "tick", "tick": self.tick, "time": self.time, "inputs": dict(self.inputs),
               "outputs": self.outputs, "events": self.events,
               "active": [a.to_json() for a in self.active],
               "conflicts": [c.to_json() for c in self.conflicts], "status": self.status,
               "result": self.result}
        if self.violations:
            rec["violations"] = list(self.violations)
        return rec


class Evaluator:
    """Run ``task`` one tick at a time.

    Parameters
    ----------
    task:
        The task to run (a controller is run as ``lift_t`` of it).
    dt:
        The tick length in seconds.
    robot:
        If given, every sensor the task reads and every effector it commands must
        be one of its capabilities (checked when the part that needs it starts).
    state:
        The initial task state (``get_state`` / ``set_state``).
    db:
        The initial shared database.
    conflict_policy:
        ``"first"`` (default: the leftmost writer wins and the conflict is
        reported), ``"last"``, or ``"error"`` (raise :class:`ConflictError`).
    max_instant:
        The bound on tasks that start and end within one tick (instantaneous chains).
    monitors:
        ``always`` predicates sampled at every tick; a false one is reported in
        :attr:`Step.violations`.

    Examples
    --------
    >>> from frob_spec import Evaluator, HeadingControl, mk_task, sensor, when
    >>> t = mk_task(HeadingControl.set_speed(0.5), when(sensor("x") > 2))
    >>> ev = Evaluator(t, dt=0.1)
    >>> [ev.step({"x": x}).status for x in [0, 1, 3]]
    ['running', 'running', 'done']
    """

    def __init__(self, task: Task | Any, *, dt: float = 0.01, robot: Robot | None = None,
                 state: Any = None, db: Mapping[str, Any] | None = None,
                 conflict_policy: ConflictPolicy = "first", max_instant: int = 1000,
                 max_depth: int = 200, monitors: Iterable[Monitor] = ()) -> None:
        if not (isinstance(dt, (int, float)) and dt > 0 and dt == dt and dt != float("inf")):
            raise SpecError(f"dt must be a positive number of seconds, got {dt!r}", caller_loc())
        why = dt_problem(dt)
        if why is not None:
            raise SpecError(why, caller_loc(), "the limits are frob_spec.limits.MIN_DT and MAX_DT")
        if conflict_policy not in ("first", "last", "error"):
            raise SpecError(f"conflict_policy is 'first', 'last' or 'error', got "
                            f"{conflict_policy!r}", caller_loc())
        self.task = as_task(task)
        self.ctx = Ctx(float(dt))
        self.ctx.state = state
        self.ctx.db = dict(db or {})
        if robot is not None:
            self.ctx.sensor_check = self._sensor_check
        self.robot = robot
        self.conflict_policy = conflict_policy
        self.max_instant = max_instant
        self.max_depth = max_depth
        self.monitors = tuple(monitors)
        self._monitor_rt: list[tuple[Monitor, Any]] = []
        self.named: dict[str, Any] = {}
        self.spawned: dict[str, tuple[Any, Inst]] = {}
        self.outbox: list[tuple[str, Any]] = []
        self.mailbox: deque[tuple[str, Any]] = deque()
        self.impulses: list[tuple[Any, Any, Inst]] = []
        # every declared contract a task of this run broke (frob_spec.contract), in order
        self.contract_breaks: list[ContractBreak] = []
        self.status = "idle"
        self.result: Any = None
        self.top: Any = None
        self._instant = 0
        self._version = 0
        self._serial = 0
        self._config_version = -1
        self._config: tuple[ActiveTask, ...] = ()

    # -- services for the instances --------------------------------------------------
    def changed(self) -> None:
        self._version += 1

    def serial(self) -> int:
        """A fresh number naming one parallel construct's run (for branch paths)."""
        self._serial += 1
        return self._serial

    def count_instant(self, t: Task) -> None:
        self._instant += 1
        if self._instant > self.max_instant:
            raise InstantaneousLoopError(
                f"more than {self.max_instant} tasks started and ended within one tick "
                f"(tick {self.ctx.tick}): an instantaneous loop", t.loc,
                "make sure every loop contains a task that takes time (one that waits for an "
                "event), or raise max_instant if the chain is really that long")

    def end(self, status: str, result: Any) -> None:
        self.status = status
        self.result = result
        self.changed()

    def take_message(self, topic: str | None) -> tuple[bool, Any]:
        for i, (t, payload) in enumerate(self.mailbox):
            if topic is None or t == topic:
                del self.mailbox[i]
                return True, payload
        return False, None

    def check_effectors(self, effectors: Iterable[Any], loc: SourceLoc) -> None:
        """Refuse commands to an effector the robot does not have."""
        if self.robot is not None:
            self.robot.require((), {eff.capability for eff in effectors}, loc)

    def _sensor_check(self, name: str, loc: SourceLoc) -> None:
        owner = capability_of_sensor(name)
        if owner is not None and self.robot is not None and not self.robot.has(owner):
            self.robot.require({owner}, (), loc)

    # -- the tick ---------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        return self.status in ("done", "failed")

    def step(self, inputs: Mapping[str, Any]) -> Step:
        """Advance one tick with this tick's sensor inputs (event inputs: present iff
        they occur)."""
        ctx = self.ctx
        ctx.tick += 1
        ctx.time = ctx.tick * ctx.dt
        ctx.inputs = inputs  # type: ignore[assignment]
        self._instant = 0
        arrived = self._deliver(inputs)
        outputs: dict[str, Any] = {}
        conflicts: tuple[Conflict, ...] = ()
        if self.status == "idle":
            self.status = "running"
            self.top = start_instance(self, Root(self), Task("scope", (self.task,), None,
                                                             self.task.loc), (), 0, None)
            self._monitor_rt = [(m, Instantiation(ctx).behavior(m.predicate))
                                for m in self.monitors]
        elif self.status == "running":
            self.top.check()
        if self.status == "running" or self.impulses:
            outputs, conflicts = self._collect()
        ctx.outputs = outputs
        violations = tuple(m.name for m, r in self._monitor_rt if not r.get())
        events = self._events(inputs, arrived)
        step = Step(ctx.tick, ctx.time, inputs, outputs, events, self.configuration(), conflicts,
                    self.status, self.result if self.done else None, violations)
        return step

    def _deliver(self, inputs: Mapping[str, Any]) -> tuple[tuple[str, Any], ...]:
        external = inputs.get("messages")
        arrived: list[tuple[str, Any]] = list(self.outbox)
        self.outbox.clear()
        if external is not None:
            for m in external:
                topic, payload = (m, None) if isinstance(m, str) else (m[0], m[1])
                arrived.append((str(topic), payload))
        self.mailbox.extend(arrived)
        self.ctx.messages = tuple(arrived)
        return self.ctx.messages

    def _events(self, inputs: Mapping[str, Any], arrived: tuple[tuple[str, Any], ...]
                ) -> dict[str, Any]:
        ev: dict[str, Any] = {}
        for k, v in inputs.items():
            if k in _EVENT_INPUTS and occurs(v):
                ev[k] = v
        if arrived:
            ev["messages"] = [list(m) for m in arrived]
        if self.outbox:
            ev["sent"] = [list(m) for m in self.outbox]
        return ev

    def _collect(self) -> tuple[dict[str, Any], tuple[Conflict, ...]]:
        writes: list[tuple[Any, Any, Inst]] = []
        if self.status == "running":
            self.top.collect(writes)
        if self.impulses:
            writes.extend(self.impulses)
            self.impulses.clear()
        outputs: dict[str, Any] = {}
        branch0 = writes[0][2].branch if writes else ()
        if all(w[2].branch == branch0 for w in writes):
            # one branch: its writes are sequential (an impulse, then a controller), the
            # later stands; the common case, so it skips the conflict analysis
            for eff, v, _ in writes:
                outputs[eff.name] = v
            return outputs, ()
        conflicts: list[Conflict] = []
        by_resource: dict[str, list[tuple[Any, Any, Inst]]] = {}
        for w in writes:
            for r in w[0].resources:
                by_resource.setdefault(r, []).append(w)
        # one conflict per set of effectors clashing on a resource (WHEELS and HEADING
        # share the steering), listing every writer involved
        clashing: dict[str, list[tuple[Any, Any, Inst]]] = {}
        for ws in by_resource.values():
            if any(parallel(a[2].branch, b[2].branch) for i, a in enumerate(ws)
                   for b in ws[i + 1:]):
                group = clashing.setdefault("+".join(sorted({w[0].name for w in ws})), [])
                for w in ws:
                    if all(g is not w for g in group):
                        group.append(w)
        clashed = [w for ws in clashing.values() for w in ws]
        kept: list[tuple[Any, Any, Inst]] = []
        for w in writes:
            if any(c is w for c in clashed):
                rivals = [k for k in kept
                          if parallel(k[2].branch, w[2].branch)
                          and k[0].resources & w[0].resources]
                if rivals:
                    if self.conflict_policy != "last":
                        continue  # the first writer of the resource stands
                    kept = [k for k in kept if all(k is not r for r in rivals)]
            kept.append(w)
        for eff, v, _ in kept:
            outputs[eff.name] = v
        for label, ws in sorted(clashing.items()):
            writers = tuple(_writer(w[2]) for w in ws)
            names = label.split("+")
            chosen = (outputs.get(label) if len(names) == 1
                      else {n: outputs[n] for n in names if n in outputs})
            c = Conflict(label, writers, chosen)
            if self.conflict_policy == "error":
                raise ConflictError(
                    f"effector conflict at tick {self.ctx.tick}: {label} written by "
                    + " and ".join(writers), ws[1][2].node.loc,
                    "arbitrate the writers (subsumes, situation controllers, vote) or make "
                    "the tasks sequential")
            conflicts.append(c)
        return outputs, tuple(conflicts)

    def configuration(self) -> tuple[ActiveTask, ...]:
        """The active leaves of the task tree (cached until the tree changes)."""
        if self._config_version == self._version:
            return self._config
        self._config_version = self._version
        if self.top is None or self.top.done:
            self._config = ()
            return self._config
        leaves: list[tuple[tuple[str, ...], Inst]] = []
        self.top.active((), leaves)
        out = []
        for path, inst in leaves:
            parts = [p for p in path if p]
            loc = inst.loc()
            out.append(ActiveTask("/".join(parts), inst.label, loc.file, loc.line,
                                  show_branch(inst.branch), inst.started))
        self._config = tuple(out)
        return self._config

    def run(self, inputs: Iterable[Mapping[str, Any]]) -> list[Step]:
        """Step through ``inputs`` until they run out or the task ends."""
        steps = []
        for inp in inputs:
            s = self.step(inp)
            steps.append(s)
            if self.done:
                break
        return steps


def _writer(inst: Inst) -> str:
    loc = inst.loc()
    return f"{inst.label} ({loc.file}:{loc.line}, branch {show_branch(inst.branch)})"


_EVENT_INPUTS = event_input_names()
