"""Static inspection of a task: which sensors it reads and effectors it writes.

Task generators are opaque until run, so this explorer *replays* them: each
yielded task gets a stand-in result (:class:`Unknown`) that supports
arithmetic and comparison, and a Python branch on it forks the exploration
(the generator is replayed with the other decision). Recursion and loops are
cut at a bound; the result says whether the exploration was complete.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from types import FrameType
from typing import Any, Protocol

from frob_spec.behavior import Behavior
from frob_spec.capabilities import Effector, capability_of_sensor
from frob_spec.controller import Controller
from frob_spec.errors import FrobError, Untracked, refusal_made, refusals_made
from frob_spec.event import Event
from frob_spec.generator_state import NotComparable, state_key
from frob_spec.interval import Interval, number_interval
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.node import Node
from frob_spec.source import SourceLoc, is_stdlib, is_tool
from frob_spec.task import Task
from frob_spec.walk import iter_nodes

__all__ = ["Unknown", "Decides", "Requirements", "requirements"]


class _Abandon(Exception):
    """This replay cannot go on (the stand-in was used in a way it cannot model).

    Every one made is counted (:func:`refusals`): the user's code may catch it (an
    ``except Exception`` around ``int(x)``) and go on down a way no run takes, so the
    replay asks the count, not only whether one reached it."""

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        refusal_made()


def refusals() -> int:
    """How many refusals stand-ins (and the lowering) have made in this process, an
    untracked parameter refused (:class:`~frob_spec.errors.UntrackedValueError`) too."""
    return refusals_made()


class Decides(Protocol):
    """What a stand-in asks when Python branches on it."""

    def decide(self) -> bool: ...


class Unknown(Untracked):
    """A stand-in for a task result during exploration. ``never_a_task``: it stands for
    data read from the environment (a sensor's reading, a snapshot of a behavior computed
    from readings), so ``isinstance(x, Task)`` is False of it (see :class:`~frob_spec.task.Task`);
    what is computed from it is data too. ``none_free``: the value is neither None nor holds
    a None (a capability's reading: :func:`~frob_spec.capabilities.none_free_input`), so no
    part of it forks to None. ``bounds``: a real interval the value surely lies in (a
    reading's declared range, narrowed by the guard that held when it was taken); the
    arithmetic below carries it, and a comparison it decides is answered without a fork."""

    def __init__(self, oracle: Decides, never_a_task: bool = False,
                 none_free: bool = False, bounds: Interval | None = None) -> None:
        self._oracle = oracle
        self.never_a_task = never_a_task
        self.none_free = none_free
        self.bounds = bounds

    def _same(self, *others: Any) -> Unknown:
        # arithmetic or a comparison: never None, and free of None where its operands are
        # (a tuple of readings plus a tuple holding None holds one)
        return Unknown(self._oracle, self.never_a_task,
                       self.none_free and all(_none_free(o) for o in others))

    def _part(self, *_: Any) -> Unknown | None:
        # a part of an untracked value (an item, an attribute, a call's result) may be None
        # where the replayed code can tell (it tests ``is None``): the oracle forks on it;
        # a part of a value that holds no None (a capability's reading) never is
        maybe = getattr(self._oracle, "maybe_none", None)
        if maybe is not None and not self.none_free and maybe():
            return None
        return Unknown(self._oracle, self.never_a_task, self.none_free)

    def _arith(self, o: Any, op: Callable[[Interval, Interval], Interval | None],
               mine_first: bool) -> Unknown:
        out = self._same(o)
        a, b = self.bounds, _bounds(o)
        if a is not None and b is not None:
            out.bounds = op(a, b) if mine_first else op(b, a)
        return out

    def __add__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__add__, True)

    def __radd__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__add__, False)

    def __sub__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__sub__, True)

    def __rsub__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__sub__, False)

    def __mul__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__mul__, True)

    def __rmul__(self, o: Any) -> Unknown:
        return self._arith(o, Interval.__mul__, False)

    def __truediv__(self, o: Any) -> Unknown:
        _divisor(o)
        return self._arith(o, Interval.__truediv__, True)

    def __rtruediv__(self, o: Any) -> Unknown:
        _divisor(self)
        return self._arith(o, Interval.__truediv__, False)

    def __floordiv__(self, o: Any) -> Unknown:
        _divisor(o)
        return self._same(o)

    def __rfloordiv__(self, o: Any) -> Unknown:
        _divisor(self)
        return self._same(o)

    __mod__, __rmod__ = __floordiv__, __rfloordiv__

    def _unary(self, op: Callable[[Interval], Interval]) -> Unknown:
        out = self._same()
        out.bounds = None if self.bounds is None else op(self.bounds)
        return out

    def __neg__(self) -> Unknown:
        return self._unary(Interval.__neg__)

    def __abs__(self) -> Unknown:
        return self._unary(Interval.__abs__)

    def __pos__(self) -> Unknown:
        return self._unary(lambda i: i)

    def _compare(self, o: Any, decided: Callable[[Interval, Interval], bool | None]
                 ) -> Unknown | bool:
        a, b = self.bounds, _bounds(o)
        if a is not None and b is not None:
            d = decided(a, b)
            if d is not None:  # every value it stands for answers alike
                return d
        return self._same(o)

    def __lt__(self, o: Any) -> Unknown | bool:
        return self._compare(o, Interval.lt)

    def __le__(self, o: Any) -> Unknown | bool:
        return self._compare(o, Interval.le)

    def __gt__(self, o: Any) -> Unknown | bool:
        return self._compare(o, lambda a, b: b.lt(a))

    def __ge__(self, o: Any) -> Unknown | bool:
        return self._compare(o, lambda a, b: b.le(a))

    def __eq__(self, o: object) -> Unknown | bool:  # type: ignore[override]
        return self._compare(o, Interval.eq)

    def __ne__(self, o: object) -> Unknown | bool:  # type: ignore[override]
        return self._compare(o, lambda a, b: None if (d := a.eq(b)) is None else not d)

    __pow__ = _same
    __getitem__ = __call__ = _part

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):  # protocol look-ups (copy, pickle ...) are not data
            raise AttributeError(name)
        return self._part()

    def __hash__(self) -> int:
        # as a dict key or in a set it would be found by identity: a silent "not there"
        raise _Abandon("uses it as a dict key or a set member")

    def __bool__(self) -> bool:
        return self._oracle.decide()

    # a stand-in never picks a value: int(), float(), range() and indexing by it refuse
    # (the lowering then reports the line as one it cannot replay)
    def __float__(self) -> float:
        raise _Abandon("reads it as one number (float())")

    def __int__(self) -> int:
        raise _Abandon("reads it as one whole number (int(), range(), an index)")

    __index__ = __int__

    def __iter__(self) -> Any:
        raise _Abandon("unpacks or iterates it, and how many items it has is not known")

    def __len__(self) -> int:
        raise _Abandon("asks its length, which is not known")

    # what the user's code would read off a stand-in as if it were the value — its class
    # (isinstance, match), its text (str, repr, an f-string) — refuses; the tool's own code
    # (a message, a label) still sees a placeholder
    @property  # type: ignore[misc]
    def __class__(self) -> type:
        if _asked_by_user(sys._getframe(1)):
            raise _Abandon("asks its class (isinstance, type(), match)")
        return Unknown

    def __repr__(self) -> str:
        if _asked_by_user(sys._getframe(1)):
            raise _Abandon("reads it as text (str(), repr())")
        if self.bounds is None:
            return "<result>"
        return f"<result in [{self.bounds.lo:g}, {self.bounds.hi:g}]>"

    __str__ = __repr__

    def __format__(self, spec: str) -> str:
        if _asked_by_user(sys._getframe(1)):
            raise _Abandon("formats it as text (an f-string, format())")
        return "?"

    def __round__(self, ndigits: int | None = None) -> Unknown:
        return Unknown(self._oracle, self.never_a_task, self.none_free)

    def is_a_task(self, asker: FrameType | None) -> bool:
        # data read from the environment never is; any value may be, which the user's code
        # may not be told (the tool's own code sees no task, as it sees the class Unknown)
        if not self.never_a_task and _asked_by_user(asker):
            raise _Abandon("asks whether it is a task")
        return False


def _resumed(gen: Any, value: Any) -> Any:
    """The state a paused generator goes on from: where it is, its locals and the value it
    is sent (``None``: it cannot be compared)."""
    base = state_key(gen, _comparable)
    if base is None:
        return None
    try:
        return (*base, _comparable(value))
    except NotComparable:
        return None


def _comparable(v: Any, depth: int = 0) -> Any:
    """A local as :func:`~frob_spec.generator_state.state_key` compares it: plain values by
    value, a stand-in as any value (every way a branch on it goes is explored), containers
    of those; anything else cannot be compared (a task built anew each round)."""
    if depth > 8:
        raise NotComparable
    if v is None or isinstance(v, (bool, int, float, str, bytes)):
        return (type(v).__name__, v)
    if isinstance(v, Unknown):
        return ("stand-in", v.never_a_task, v.none_free, v.bounds)
    if isinstance(v, (tuple, list)):
        return (type(v).__name__, tuple(_comparable(x, depth + 1) for x in v))
    raise NotComparable


def _divisor(d: Any) -> None:
    """Division by ``d``: by a number that is 0 it raises, as it does in the run. By a
    stand-in that may be 0 (its interval, if any, holds 0) whose decider asks for it
    (``forks_on_zero``: the checker's application of a set_state's function), it forks,
    and the way where it is 0 raises too (a run with that value stops there)."""
    if isinstance(d, Unknown):
        if getattr(d._oracle, "forks_on_zero", False) and \
                (d.bounds is None or d.bounds.contains(0.0)) and d._oracle.decide():
            raise ZeroDivisionError("division by a value the checker does not track, which "
                                    "may be 0")
    elif (isinstance(d, (int, float)) and not isinstance(d, bool) and d == 0) or d is False:
        raise ZeroDivisionError("division by zero")


def _bounds(x: Any) -> Interval | None:
    """The interval of a stand-in that carries one, or of a plain number."""
    if isinstance(x, Unknown):
        return x.bounds
    return number_interval(x)


def _none_free(v: Any, depth: int = 0) -> bool:
    """Whether ``v`` surely is not None and holds no None: a stand-in that says so, plain
    numbers and text, and tuples or lists of such."""
    if isinstance(v, Unknown):
        return v.none_free
    if isinstance(v, (bool, int, float, str)):
        return True
    if isinstance(v, (tuple, list)) and depth < 16:
        return all(_none_free(x, depth + 1) for x in v)
    return False


def _asked_by_user(frame: FrameType | None, depth: int = 32) -> bool:
    """Whether the code asking, through any standard-library frames, is the user's (a spec,
    a task function, a helper or package of theirs), not this tool's."""
    while frame is not None and depth > 0:
        f = frame.f_code.co_filename
        if not is_stdlib(f):
            return not is_tool(f)
        frame, depth = frame.f_back, depth - 1
    return True  # no answer picked when the asker cannot be told


class _Oracle:
    """Decisions for one replay: a prefix to follow, then False, noting branch points."""

    def __init__(self, prefix: list[bool]) -> None:
        self.prefix = prefix
        self.taken: list[bool] = []

    def decide(self) -> bool:
        i = len(self.taken)
        d = self.prefix[i] if i < len(self.prefix) else False
        self.taken.append(d)
        return d


@dataclass
class Requirements:
    """What a task needs, as far as exploration could see."""

    sensors: set[str] = field(default_factory=set)
    events: set[str] = field(default_factory=set)  # the sensors read as events (sensor_event)
    effectors: set[Effector] = field(default_factory=set)
    tasks: dict[str, SourceLoc] = field(default_factory=dict)
    complete: bool = True
    notes: list[str] = field(default_factory=list)
    # where each sensor input / effector (by name) is first used: the task that reads it
    # or writes it, so an error about it can point at that line
    used_at: dict[str, SourceLoc] = field(default_factory=dict)

    @property
    def sensor_capabilities(self) -> set[str]:
        return {c for c in (capability_of_sensor(s) for s in self.sensors) if c is not None}

    @property
    def effector_capabilities(self) -> set[str]:
        return {e.capability for e in self.effectors}

    def incomplete(self, why: str) -> None:
        self.complete = False
        if why not in self.notes:
            self.notes.append(why)


def requirements(t: Task, max_runs: int = 64, max_yields: int = 400,
                 max_depth: int = 12, seconds: float | None = None) -> Requirements:
    """Explore ``t`` and collect its sensors, effectors and subtasks.

    With ``seconds``, exploration stops after that long (a task function that loops
    without yielding) and the result is incomplete, saying so: for a listing, never for
    what a verdict stands on (the checker bounds its own lowering instead).
    """
    req = Requirements()
    try:
        with time_limit(seconds, stage="exploring the task"):
            _Explorer(req, max_runs, max_yields, max_depth).task(t, 0)
    except StageTimeout as e:
        where = f" (in {e.where[0]}:{e.where[1]})" if e.where else ""
        req.incomplete(f"{e.message}{where}")
    return req


class _Explorer:
    def __init__(self, req: Requirements, max_runs: int, max_yields: int, max_depth: int) -> None:
        self.req = req
        self.max_runs, self.max_yields, self.max_depth = max_runs, max_yields, max_depth
        # keyed by id, holding the objects: ids of freed objects are reused, and a task
        # built during one replay must not be mistaken for another built later
        self.seen_calls: dict[tuple[int, str], Any] = {}
        self.seen_nodes: dict[int, Task] = {}

    def signals(self, *roots: Any, at: SourceLoc) -> None:
        for n in iter_nodes(*roots):
            if n.op == "sensor" and isinstance(n, (Behavior, Event)):
                self.req.sensors.add(n.data)
                if isinstance(n, Event):
                    self.req.events.add(n.data)
                self.req.used_at.setdefault(f"sensor:{n.data}", at)

    def effectors(self, effectors: Any, at: SourceLoc) -> None:
        for e in effectors:
            self.req.effectors.add(e)
            self.req.used_at.setdefault(f"effector:{e.name}", at)

    def controller(self, c: Controller | None, at: SourceLoc) -> None:
        if c is None:
            return
        self.effectors(c.writes, at)
        self.signals(*c.writes.values(), at=at)

    def call(self, f: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        try:
            return f(*args, **kwargs)
        except (_Abandon, FrobError, Exception):
            self.req.incomplete("a function building a subtask could not be explored")
            return None

    def task(self, t: Any, depth: int) -> None:
        if not isinstance(t, Task):
            return
        if id(t) in self.seen_nodes:
            return
        self.seen_nodes[id(t)] = t
        if depth > self.max_depth:
            self.req.incomplete(f"nesting deeper than {self.max_depth} was not explored")
            return
        op = t.op
        if op == "prim":
            self.req.tasks.setdefault(t.name, t.loc)
            self.controller(t.args[0], t.loc)
            self.signals(t.args[1], at=t.loc)
            return
        if op == "command":
            self.effectors((t.data[0],), t.loc)
            return
        if op == "do":
            self.do(t, depth)
            return
        for a in t.args:
            if isinstance(a, Task):
                self.task(a, depth + 1)
            elif isinstance(a, Node):
                self.signals(a, at=t.loc)
        if op == "named":
            self.req.tasks.setdefault(t.data[0], t.loc)
        elif op == "spawn":
            self.req.tasks.setdefault(t.data, t.loc)
        elif op == "then":
            self.task(self.call(t.data, Unknown(_Oracle([]))), depth + 1)
        elif op == "till_b":
            self.signals(self.call(t.data, Behavior("observe", (), None, t.loc)), at=t.loc)
        elif op == "par_obs":
            for h in t.data:
                self.task(self.call(h, Behavior("observe", (), None, t.loc)), depth + 1)
        elif op == "catch":
            types, handler = t.data
            try:
                exc = types[0]()
            except Exception:
                self.req.incomplete("an exception handler could not be explored")
            else:
                self.task(self.call(handler, exc), depth + 1)

    def do(self, t: Task, depth: int) -> None:
        fn, args, kwargs, name, is_gen, def_loc = t.data
        self.req.tasks.setdefault(name, def_loc)
        key = (id(fn), repr((args, sorted(kwargs.items()))))
        if key in self.seen_calls:
            return
        self.seen_calls[key] = fn
        if not is_gen:
            self.task(self.call(fn, *args, **kwargs), depth + 1)
            return
        pending: list[list[bool]] = [[]]
        runs = 0
        while pending:
            if runs >= self.max_runs:
                self.req.incomplete(f"{name}: more than {self.max_runs} paths")
                return
            runs += 1
            prefix = pending.pop()
            oracle = _Oracle(prefix)
            self.replay(fn, args, kwargs, name, oracle, depth)
            for i in range(len(prefix), len(oracle.taken)):
                pending.append([*oracle.taken[:i], True])

    def replay(self, fn: Callable[..., Any], args: Any, kwargs: Any, name: str, oracle: _Oracle,
               depth: int) -> None:
        try:
            gen = fn(*args, **kwargs)
            value: Any = None
            states: set[Any] = set()
            for _ in range(self.max_yields):
                y = gen.send(value)
                self.task(y, depth + 1)
                value = y.data if isinstance(y, Task) and y.op == "return" else Unknown(oracle)
                key = _resumed(gen, value)
                if key is not None and key in states:
                    # about to go on from where it was, with equal locals and an equal value:
                    # what follows was (or is being) explored from there, each way its
                    # branches go
                    gen.close()
                    return
                if key is not None:
                    states.add(key)
            else:
                self.req.incomplete(f"{name} loops: its first {self.max_yields} steps were "
                                    "explored")
            gen.close()
        except StopIteration as stop:
            self.task(stop.value, depth + 1)
        except (_Abandon, FrobError, Exception):
            self.req.incomplete(f"{name}: a path could not be explored without running it")
