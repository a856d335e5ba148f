"""Tasks (FROB's task monad): a controller paired with a terminating event.

A :class:`Task` is an inert description; the evaluator runs it. Tasks are
sequenced with generator functions decorated by :func:`~frob_spec.do.task`
(``x = yield t`` binds the result of ``t``) or with :meth:`Task.then`.

Timing, shared by every combinator (see also :mod:`frob_spec.switching`):

* A task started at tick k drives the effectors from tick k on.
* Its terminating event is first looked at on tick k + 1; so an occurrence at
  tick k ends at most the task that was running at k, never its successor too.
* When a task ends at tick k its successor starts at tick k (no gap).
* Instantaneous tasks (``pure``, ``snapshot_now``, ``get_state``, ``set_state``,
  ``send``, ``interrupt`` ...) take no time: any number of them run within one
  tick, up to the evaluator's bound (1,000 tasks that start and end in one tick,
  by default); a chain that does not settle is an
  :class:`~frob_spec.errors.InstantaneousLoopError`.
* A termination added from outside (``till``, ``time_limit``, ``race``'s other
  branch) takes precedence over one inside at the same tick; in ``race`` and
  ``both`` the left branch is looked at first.
* Observing another task's output (``par_obs``, ``till_b``) sees the value it
  commanded on the previous tick, which keeps feedback between tasks causal.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

from frob_spec.behavior import Behavior, BehaviorLike, as_behavior
from frob_spec.capabilities import BUZZER, CAMERA, GRIPPER, SPEAKER, Effector
from frob_spec.contract import Declared
from frob_spec.controller import Controller
from frob_spec.errors import (
    SpecError,
    SpecTypeError,
    SymbolicBranchError,
    Untracked,
    refuse_untracked,
)
from frob_spec.event import Event, never
from frob_spec.node import Node
from frob_spec.source import SourceLoc, caller_loc

__all__ = [
    "Task",
    "TimedOut",
    "TIMED_OUT",
    "TaskException",
    "mk_task",
    "lift_t",
    "wait",
    "pure",
    "snapshot_now",
    "time_limit",
    "time_limit_",
    "race",
    "both",
    "parallel",
    "par_obs",
    "repeat",
    "forever",
    "periodic",
    "get_state",
    "set_state",
    "state",
    "send",
    "receive",
    "named",
    "interrupt",
    "resume",
    "status",
    "is_running",
    "spawn",
    "terminate",
    "scope",
    "fail",
    "catch",
    "db",
    "db_set",
    "db_update",
    "maintain",
    "command",
    "camera",
    "grasp",
    "ungrasp",
    "say",
    "beep",
    "as_task",
]


class TimedOut:
    """The result of :func:`time_limit` when the limit fired first (FROB's ``Nothing``)."""

    _instance: TimedOut | None = None

    def __new__(cls) -> TimedOut:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "TIMED_OUT"

    def to_json(self) -> str:
        return "TIMED_OUT"


TIMED_OUT = TimedOut()


class TaskException(Exception):
    """Base of exceptions a task raises for an ancestor to handle (TDL's exceptions).

    Subclass it; raise it inside a task generator (``raise LostObject()``) or
    with :func:`fail`, and handle it with ``try``/``except`` around a ``yield``
    in an ancestor generator, or with :func:`catch`.
    """

    def to_json(self) -> dict[str, Any]:
        return {"exception": type(self).__name__, "args": [repr(a) for a in self.args]}


class _TaskType(type):
    """The class of :class:`Task`: whether a checker's stand-in is a task is the stand-in's
    to answer (:meth:`~frob_spec.errors.Untracked.is_a_task`): one for data read from the
    environment is none, one for any value refuses the user's code (it cannot pick)."""

    def __instancecheck__(cls, obj: Any) -> bool:
        if isinstance(obj, Untracked):
            return obj.is_a_task(sys._getframe(1))
        return type.__instancecheck__(cls, obj)


class Task(Node, metaclass=_TaskType):
    """A robot task: runs, drives effectors, and ends with a result value (or never)."""

    __slots__ = ()

    # -- monad -------------------------------------------------------------------
    def then(self, k: Callable[[Any], Task]) -> Task:
        """Monadic bind: run this task, then the task ``k(result)``."""
        loc = caller_loc()
        if not callable(k):
            raise SpecTypeError(f"then() needs a function from result to task, got {k!r}", loc)
        return Task("then", (self,), k, loc)

    def map(self, f: Callable[[Any], Any]) -> Task:
        """FROB's ``fmap``: the same task with its result passed through ``f``."""
        loc = caller_loc()
        if not callable(f):
            raise SpecTypeError(f"Task.map needs a function, got {f!r}", loc)
        return Task("map", (self,), f, loc)

    def bmap(self, f: Callable[[Controller], Controller]) -> Task:
        """FROB's ``bmapT``: the same task with each primitive controller passed through ``f``."""
        loc = caller_loc()
        if not callable(f):
            raise SpecTypeError(f"Task.bmap needs a function, got {f!r}", loc)
        return Task("bmap", (self,), f, loc)

    # -- termination -------------------------------------------------------------------
    def till(self, e: Event) -> Task:
        """FROB's ``tillT_``: also end when ``e`` occurs, with ``e``'s value as result."""
        loc = caller_loc()
        if not isinstance(e, Event):
            raise SpecTypeError(f"till() needs an event, got {type(e).__name__}", loc,
                                "turn a boolean behavior into an event with when(b)")
        return Task("till", (self, e), None, loc)

    def till_b(self, f: Callable[[Behavior], Event]) -> Task:
        """FROB's ``tillT``: ``f`` gets this task's output behavior and gives the ending event."""
        loc = caller_loc()
        if not callable(f):
            raise SpecTypeError(f"till_b() needs a function from behavior to event, got {f!r}",
                                loc)
        return Task("till_b", (self,), f, loc)

    def time_limit(self, seconds: float) -> Task:
        """``time_limit(seconds, self)``."""
        return _time_limit(seconds, self, False, caller_loc())

    def snapshot(self, b: BehaviorLike) -> Task:
        """FROB's ``snapshotT``: result ``(result, b's value at the ending tick)``."""
        loc = caller_loc()
        return Task("snapshot", (self, as_behavior(b, loc)), None, loc)

    # -- parallel ----------------------------------------------------------------------
    def __or__(self, other: Task) -> Task:
        """FROB's ``|.|``: run both; the first to end ends both (see :func:`race`)."""
        return race(self, other)

    def __and__(self, other: Task) -> Task:
        """Run both until both end (see :func:`both`)."""
        return both(self, other)

    def __bool__(self) -> bool:
        raise SymbolicBranchError(
            "a task has no truth value; its result exists only once it has run", caller_loc(),
            "run it and branch on the result: 'x = yield t' then 'if x: ...'")

    def __iter__(self) -> Any:
        raise SpecTypeError("a task cannot be iterated", caller_loc(),
                            "inside a task generator, 'yield t' runs t")

    @property
    def name(self) -> str:
        if self.op == "do":
            return str(self.data[3])
        if self.op == "prim":
            return str(self.data)
        if self.op == "named":
            return str(self.data[0])
        if self.op == "receive":
            return f"receive({self.data})"
        return self.op

    def __repr__(self) -> str:
        return f"Task({self.name})"


def as_task(x: Any, loc: SourceLoc | None = None, what: str = "a task") -> Task:
    """``x`` if it is a task; a controller becomes ``lift_t`` of it; else an error."""
    if isinstance(x, Task):
        return x
    if isinstance(x, Controller):
        return Task("prim", (x, never()), x.name, loc or caller_loc())
    hint = "wrap a controller with lift_t(c) or mk_task(c, event); a value with pure(v)"
    if isinstance(x, Behavior):
        hint = ("a behavior is not a task: drive an effector with it (e.g. "
                "WheelControl.set_wheel_speeds(b)) and wrap that with mk_task(c, event)")
    raise SpecTypeError(f"expected {what}, got {type(x).__name__} {x!r:.60}", loc or caller_loc(),
                        hint)


def mk_task(c: Controller | None, until: Event, name: str | None = None, *,
            contract: Declared | None = None) -> Task:
    """FROB's ``mkTask``: drive ``c`` until ``until`` occurs; the result is its value.

    ``c`` may be ``None`` for a task that only waits. ``contract``: the author's claim of
    how long it runs before ``until`` ends it (:func:`~frob_spec.contract.declared`),
    which the checker trusts and every run is held to.
    """
    loc = caller_loc()
    if contract is not None and not isinstance(contract, Declared):
        raise SpecTypeError(f"mk_task's contract is a declared(lo, hi, why), got "
                            f"{type(contract).__name__}", loc,
                            "contract=declared(0.5, 3.0, 'closes within 3 s (datasheet)')")
    if c is not None and not isinstance(c, Controller):
        raise SpecTypeError(f"mk_task needs a Controller, got {type(c).__name__}", loc,
                            "build one with an effector function such as "
                            "HeadingControl.set_heading(b)")
    if not isinstance(until, Event):
        raise SpecTypeError(f"mk_task needs a terminating event, got {type(until).__name__}", loc,
                            "turn a boolean behavior into an event with when(b)")
    args = (c, until) if contract is None else (c, until, contract)
    return Task("prim", args, name or (c.name if c is not None else "wait"), loc)


def lift_t(c: Controller) -> Task:
    """FROB's ``liftT``: drive ``c`` forever (end it from outside with ``till``)."""
    loc = caller_loc()
    if not isinstance(c, Controller):
        raise SpecTypeError(f"lift_t needs a Controller, got {type(c).__name__}", loc)
    return Task("prim", (c, never()), c.name, loc)


def wait(e: Event) -> Task:
    """Drive nothing until ``e`` occurs; the result is its value."""
    loc = caller_loc()
    if not isinstance(e, Event):
        raise SpecTypeError(f"wait needs an event, got {type(e).__name__}", loc,
                            "turn a boolean behavior into an event with when(b)")
    return Task("prim", (None, e), "wait", loc)


def pure(value: Any) -> Task:
    """FROB's ``return``: the instantaneous task that ends at once with ``value``."""
    return Task("return", (), value, caller_loc())


def snapshot_now(b: BehaviorLike) -> Task:
    """FROB's ``snapshotNowT``: end at once with ``b``'s current value."""
    loc = caller_loc()
    return Task("snapshot_now", (as_behavior(b, loc),), None, loc)


def _time_limit(seconds: Any, t: Any, unit: bool, loc: SourceLoc, what: str = "a time limit"
                ) -> Task:
    refuse_untracked(seconds, f"{what}'s seconds", loc)
    if not isinstance(seconds, (int, float)) or isinstance(seconds, bool) or not seconds > 0 \
            or seconds == float("inf"):
        raise SpecError(f"{what} is a positive finite number of seconds, got {seconds!r}", loc)
    return Task("time_limit", (as_task(t, loc),), (float(seconds), unit), loc)


def time_limit(seconds: float, t: Task) -> Task:
    """FROB's ``timeLimitT``: ``t``'s result if it ends before ``seconds``, else ``TIMED_OUT``.

    "Before" is strict: a task that would end at the very tick the limit is
    reached has timed out.
    """
    return _time_limit(seconds, t, False, caller_loc())


def time_limit_(seconds: float, t: Task) -> Task:
    """FROB's ``timeLimitT_``: like :func:`time_limit` but the result is ``None`` either way."""
    return _time_limit(seconds, t, True, caller_loc())


def race(*ts: Task) -> Task:
    """FROB's ``|.|``: run in parallel; the first to end ends all, with its result.

    On a tie the leftmost wins.
    """
    loc = caller_loc()
    if len(ts) < 2:
        raise SpecError("race needs at least two tasks", loc)
    # one flat node: nesting binary races would make a long race exceed the depth bound
    return Task("race", tuple(as_task(t, loc) for t in ts), None, loc)


def both(t1: Task, t2: Task) -> Task:
    """Run in parallel until both end; the result is the pair of results (Lyons' ``P | Q``)."""
    loc = caller_loc()
    return Task("both", (as_task(t1, loc), as_task(t2, loc)), None, loc)


def parallel(*ts: Task) -> Task:
    """Run all in parallel until all end; the result is the tuple of their results.

    ``parallel(a, b)`` is ``both(a, b)``; the first to raise ends all. The checker
    lowers it as one node however many tasks it has (``parallel(*[worker(i) for i in
    range(n)])``), where nested ``both`` would be ``n`` levels deep.
    """
    loc = caller_loc()
    if not ts:
        raise SpecError("parallel needs at least one task", loc,
                        "give it the tasks to run: parallel(a, b, ...)")
    return Task("both", tuple(as_task(t, loc) for t in ts), None, loc)


def par_obs(f: Callable[[Behavior], Task], g: Callable[[Behavior], Task]) -> Task:
    """FROB's ``|||``: ``f`` and ``g`` each get the other's output behavior and give a task.

    The observed behavior is the other task's effector commands (a dict from
    effector name to value) as of the previous tick. Both run until both end;
    the result is the pair of results.
    """
    loc = caller_loc()
    for h in (f, g):
        if not callable(h):
            raise SpecTypeError(f"par_obs needs functions from behavior to task, got {h!r}", loc)
    return Task("par_obs", (), (f, g), loc)


def repeat(n: int, t: Task) -> Task:
    """FROB's ``repeatT``: run ``t`` ``n`` times; the result is the list of results."""
    loc = caller_loc()
    refuse_untracked(n, "repeat's count", loc)
    if not isinstance(n, int) or isinstance(n, bool) or n < 0:
        raise SpecError(f"repeat needs a whole number >= 0, got {n!r}", loc)
    return Task("repeat", (as_task(t, loc),), n, loc)


def forever(t: Task) -> Task:
    """FROB's ``foreverT``: run ``t`` again each time it ends; never ends by itself."""
    loc = caller_loc()
    return Task("forever", (as_task(t, loc),), None, loc)


def periodic(seconds: float, t: Task) -> Task:
    """Start ``t`` every ``seconds`` seconds, for ever: at 0, ``seconds``, 2 ``seconds`` ...

    The period is not stretched by ``t``: a ``t`` that ends early leaves the rest of its
    period idle, and one still running when its period ends is cut off there, as a
    :func:`time_limit` cuts it, and started afresh. For a period that waits for ``t`` to
    end, write ``forever(both(t, wait(after(seconds))))``.
    """
    loc = caller_loc()
    body = as_task(t, loc)

    def idle(_: Any) -> Task:  # the rest of the period, after t has ended
        return Task("prim", (None, Event("never", (), None, loc)), "wait", loc)

    period = _time_limit(seconds, Task("then", (body,), idle, loc), True, loc, "a period")
    return Task("forever", (period,), None, loc)


def get_state() -> Task:
    """FROB's ``getState``: end at once with the run's task state."""
    return Task("get_state", (), None, caller_loc())


def set_state(f: Callable[[Any], Any]) -> Task:
    """FROB's ``setState``: replace the state ``s`` by ``f(s)``; ends at once with ``None``."""
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(f"set_state takes a function of the old state, got {f!r}", loc,
                            f"for a constant write set_state(lambda _: {f!r})")
    return Task("set_state", (), f, loc)


def state() -> Behavior:
    """The behavior of the run's task state."""
    return Behavior("state", (), None, caller_loc())


def send(topic: str, payload: Any = None) -> Task:
    """FROB's ``sendT``: send a message (received from the next tick on); ends at once."""
    return Task("send", (), (topic, payload), caller_loc())


def receive(topic: str | None = None) -> Task:
    """Wait for a message on ``topic`` (or any); the result is its payload."""
    return Task("receive", (), topic, caller_loc())


def named(name: str, t: Task, on_interrupt: Task | None = None, on_resume: Task | None = None,
          restart: bool = True) -> Task:
    """A task others can :func:`interrupt` and :func:`resume` by name (Colbert's activities).

    On interrupt, the body stops (``restart=True``: it is abandoned; ``False``:
    it is frozen where it is, its clocks stopped), ``on_interrupt`` runs, and the
    task is then suspended: it drives nothing and waits. On resume,
    ``on_resume`` runs, then the body starts again from its beginning
    (``restart=True``, Colbert's ``goto start``) or continues (``False``).
    Interrupting a task that is not running, or resuming one that is not
    suspended, does nothing.
    """
    loc = caller_loc()
    if not isinstance(name, str) or not name:
        raise SpecError(f"a task name is a non-empty string, got {name!r}", loc)
    return Task("named", (as_task(t, loc),
                          None if on_interrupt is None else as_task(on_interrupt, loc),
                          None if on_resume is None else as_task(on_resume, loc)),
                (name, bool(restart)), loc)


def interrupt(name: str) -> Task:
    """Interrupt the running named task ``name``; ends at once."""
    return Task("interrupt", (), name, caller_loc())


def resume(name: str) -> Task:
    """Resume the suspended named task ``name``; ends at once."""
    return Task("resume", (), name, caller_loc())


def status(name: str) -> Behavior:
    """The status of the named or spawned task ``name``: one of ``"idle"`` (not
    started), ``"running"``, ``"interrupted"`` (its handler runs), ``"suspended"``,
    ``"done"``, ``"failed"``, ``"terminated"``."""
    return Behavior("status", (), name, caller_loc())


def is_running(name: str) -> Behavior:
    """Whether the named or spawned task ``name`` is running (RAP's ``context``)."""
    loc = caller_loc()
    return Behavior("lift", (Behavior("status", (), name, loc),),
                    (_is_running, "is_running"), loc)


def _is_running(s: str) -> bool:
    return s == "running"


def spawn(name: str, t: Task) -> Task:
    """Start ``t`` in the background under ``name`` (RAP's ``spawn``); ends at once.

    The spawned task belongs to the nearest enclosing :func:`scope` (or the
    whole run) and lives until it ends, is terminated, or its scope ends. An
    exception it raises is raised at its scope.
    """
    loc = caller_loc()
    return Task("spawn", (as_task(t, loc),), name, loc)


def terminate(name: str) -> Task:
    """End the spawned (or named) task ``name`` now; ends at once. No-op if not running."""
    return Task("terminate", (), name, caller_loc())


def scope(t: Task) -> Task:
    """Run ``t``; tasks spawned inside it end when it ends."""
    loc = caller_loc()
    return Task("scope", (as_task(t, loc),), None, loc)


def fail(exc: TaskException) -> Task:
    """Raise ``exc`` for an ancestor to handle (TDL's exceptions)."""
    loc = caller_loc()
    if not isinstance(exc, TaskException):
        raise SpecTypeError(f"fail() takes a TaskException, got {type(exc).__name__}", loc,
                            "subclass frob_spec.TaskException")
    return Task("fail", (), exc, loc)


def catch(t: Task, exc_type: type[TaskException] | tuple[type[TaskException], ...],
          handler: Callable[[TaskException], Task]) -> Task:
    """Run ``t``; if it raises ``exc_type``, run ``handler(exc)`` in its place."""
    loc = caller_loc()
    types = exc_type if isinstance(exc_type, tuple) else (exc_type,)
    for ty in types:
        if not (isinstance(ty, type) and issubclass(ty, TaskException)):
            raise SpecTypeError(f"catch() takes TaskException classes, got {ty!r}", loc)
    if not callable(handler):
        raise SpecTypeError(f"catch() needs a handler function, got {handler!r}", loc)
    return Task("catch", (as_task(t, loc),), (types, handler), loc)


def db(key: str, default: Any = None) -> Behavior:
    """The behavior of entry ``key`` of the run's shared database (PRS / Colbert)."""
    return Behavior("db", (), (key, default), caller_loc())


def db_set(key: str, value: Any) -> Task:
    """Set database entry ``key`` to ``value``; ends at once."""
    return Task("db_set", (), (key, _Const(value)), caller_loc())


def db_update(key: str, f: Callable[[Any], Any], default: Any = None) -> Task:
    """Set database entry ``key`` to ``f(old)`` (``old`` is ``default`` if unset); ends at once."""
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(f"db_update needs a function, got {f!r}", loc)
    return Task("db_set", (), (key, _Update(f, default)), loc)


class _Const:
    __slots__ = ("value",)

    def __init__(self, value: Any) -> None:
        self.value = value

    def __call__(self, _: Any) -> Any:
        return self.value


class _Update:
    __slots__ = ("f", "default")

    def __init__(self, f: Callable[[Any], Any], default: Any) -> None:
        self.f = f
        self.default = default

    def __call__(self, old: Any) -> Any:
        return self.f(self.default if old is None else old)


def maintain(cond: BehaviorLike, restore: Task, t: Task) -> Task:
    """PRS's ``maintain``: run ``t``; whenever ``cond`` fails, freeze ``t``, run
    ``restore`` until it ends, then let ``t`` continue. Ends when ``t`` ends."""
    loc = caller_loc()
    return Task("maintain", (as_behavior(cond, loc), as_task(restore, loc), as_task(t, loc)),
                None, loc)


def command(effector: Effector, value: Any) -> Task:
    """Send one command to an effector (a camera switch, a grasp); ends at once."""
    loc = caller_loc()
    if not isinstance(effector, Effector):
        raise SpecTypeError(f"command() needs an effector, got {effector!r}", loc)
    return Task("command", (), (effector, value), loc)


def camera(on: bool) -> Task:
    """Switch the camera on or off; ends at once."""
    return Task("command", (), (CAMERA, bool(on)), caller_loc())


def grasp() -> Task:
    """Close the gripper; ends at once."""
    return Task("command", (), (GRIPPER, "grasp"), caller_loc())


def ungrasp() -> Task:
    """Open the gripper; ends at once."""
    return Task("command", (), (GRIPPER, "release"), caller_loc())


def say(text: str) -> Task:
    """Say ``text`` on the speaker; ends at once."""
    return Task("command", (), (SPEAKER, str(text)), caller_loc())


def beep(frequency: float = 440.0, duration: float = 0.2) -> Task:
    """One beep of the buzzer; ends at once."""
    return Task("command", (), (BUZZER, (float(frequency), float(duration))), caller_loc())

