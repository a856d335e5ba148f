"""Lowering: frob_spec tasks to the timed IR (:mod:`checker.ir`).

Task generators are replayed, as the evaluator would run them, but with each
yielded task standing for every way it can go: its alternatives (which branch
of a race won, which tag ended a task) are enumerated and the generator is
replayed once per combination. Finite results are enumerated exactly; a result
the checker does not track (a sensor snapshot) becomes a stand-in, and a
Python branch on it forks both ways, marking the alternative *data-dependent*
(its counterexamples are confirmed by the reference semantics before they are
reported). Loops are unrolled while an enclosing time bound (``time_limit``, a
timed ``till``) can still be running; an unbounded loop is refused.

The task state is followed exactly along the run's one thread
(``LowerCtx.state_now``): from the run's start through task functions, ``then``
and named tasks nothing addresses, each ``set_state`` applied to the one value
the state has there and each ``get_state`` reading it. Every other construct
lowers its parts with the state not followed (a read takes any value the
run's writers make: :mod:`checker.task_state`), since what it runs may run
beside others or be cut off at a time not known; after it the state is the
same if nothing inside wrote it (:func:`_writes`), else not followed. The
state is part of a generator's loop state and of a tail call's, so a loop is
one only where the state comes back too.

A construct that cannot be lowered raises :class:`Unsupported` naming it and
its spec line; nothing is dropped silently.
"""

from __future__ import annotations

import dataclasses
import dis
import enum
import functools
import inspect
import math
import operator
import types
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace
from typing import Any

from checker import task_state
from checker.bounds import reading_interval
from checker.contracts import PLANT_ACCEL, PLANT_TURN_ACCEL, contract_of
from checker.ir import (
    ANY_TOPIC,
    Alt,
    Both,
    EndSource,
    Instant,
    Iter,
    Loop,
    Maintain,
    Named,
    Phase,
    Race,
    Scope,
    Seq,
    Signal,
    Spawn,
    Terminate,
    distinct_spawns,
    ends,
    min_ticks,
    nodes,
    spawns_in,
)
from frob_spec import primitives
from frob_spec.behavior import Behavior
from frob_spec.capabilities import none_free_input
from frob_spec.contract import Declared
from frob_spec.controller import Controller
from frob_spec.errors import FrobError, UntrackedValueError
from frob_spec.event import Event, _const
from frob_spec.explore import Unknown, refusals, requirements
from frob_spec.explore import _Abandon as _Refused
from frob_spec.generator_state import NotComparable, state_key
from frob_spec.node import Node
from frob_spec.source import SourceLoc, attribute_to, is_internal, is_stdlib, is_tool
from frob_spec.task import TIMED_OUT, Task, TaskException
from frob_spec.ticks import first_tick_at_or_after, last_tick_at_or_before, ticks_for

__all__ = ["Unsupported", "Timelock", "WriterFailsHere", "Raised", "LowerCtx", "lower",
           "heard_topics"]


class Unsupported(FrobError, ValueError):
    """A construct the checker cannot lower (yet); names it and its line."""


class WriterFailsHere(Unsupported):
    """A ``set_state``'s function raises on the one value the state has where it runs (the
    lowering follows the state there): a run stops with the error."""


class _Unstable(Unsupported):
    """A generator ran ``max_yields`` steps without coming back to a state it was in: the
    locals named in ``changed`` took a new value at every return to some code position."""

    def __init__(self, message: str, loc: SourceLoc | None, hint: str | None,
                 changed: frozenset[str]) -> None:
        super().__init__(message, loc, hint)
        self.changed = changed


class _TooManyWays(Unsupported):
    """More ways a task can go than ``max_paths``."""


class Timelock(Unsupported):
    """A loop that takes no time: time cannot advance past it."""


@dataclass
class LowerCtx:
    dt: float
    horizon: int | None = None  # ticks this subtree can be active at most (an enclosing bound)
    depth: int = 0
    max_paths: int = 512
    max_depth: int = 40
    max_yields: int = 500
    env_never: frozenset[str] = frozenset()  # events assumed never to occur
    env_bounded: frozenset[str] = frozenset()  # events assumed to occur at most k >= 1 times
    # names of named tasks a ``terminate`` in the run may end (found by an earlier pass)
    terminable: frozenset[str] = frozenset()
    # names of the spawned and named tasks of the run (found by an earlier pass): a
    # terminate, interrupt or resume whose name the checker does not track may be any one's
    task_names: frozenset[str] = frozenset()
    xform: Any = None  # bmap's controller transformation, applied to every primitive
    notes: dict[str, Any] = field(default_factory=dict)  # shared: what lowering noticed
    chain: tuple[Task, ...] = ()  # the task-function calls whose result this one's result is
    # the task state (get_state): whether anything in the run writes it (an earlier pass
    # finds out), and whether a set_state surely ran before this point (in sequence)
    state_written: bool = True
    state_set: bool = False
    # the values the task state may hold (checker.task_state, found by earlier passes);
    # None: it is not tracked, and a get_state reads a stand-in for any value
    states: tuple[Any, ...] | None = None
    # the topics some receive or message event of the run listens on (an earlier pass finds
    # them); None: every topic may be heard. A send on a topic nobody hears changes nothing
    # a run can observe, so a loop may send on it for ever (one round stands for all)
    heard: frozenset[str] | None = None
    # the task state here, as ``(value,)``, where the lowering follows it exactly: on the run's
    # one thread from its start, through task functions, ``then`` and named tasks nothing
    # interrupts, resumes or terminates; None past anything that may run beside it or cut
    # it off at a time not known (a parallel branch, a spawn, a till, a loop), where a
    # get_state reads any value the writers may make (``states``)
    state_now: tuple[Any] | None = None
    # the state each call of ``chain`` was entered with: a tail call of one of them is the
    # same loop again only if it comes back with the same state
    chain_states: tuple[tuple[Any] | None, ...] = ()
    # the names some interrupt or resume of the run addresses (an earlier pass finds them);
    # None: any. A named task none of them, nor a terminate, addresses runs as its body does
    signalled: frozenset[str] | None = None

    def within(self, horizon: int | None) -> LowerCtx:
        h = self.horizon if horizon is None else (
            horizon if self.horizon is None else min(self.horizon, horizon))
        return replace(self, horizon=h)

    def deeper(self) -> LowerCtx:
        """Into a task function's body: only these can recurse, so only these count."""
        return replace(self, depth=self.depth + 1)

    def after(self, spent: int) -> LowerCtx:
        return replace(self, horizon=None if self.horizon is None else self.horizon - spent)


@dataclass(frozen=True)
class Raised:
    """The result of a task that ended by raising ``exc`` (TDL's exceptions)."""

    exc: TaskException


def _is_unknown(x: Any) -> bool:
    return isinstance(x, Unknown)


class _Decider:
    """Choices for one replay: follow a prefix, then take option 0, noting the forks."""

    def __init__(self, prefix: list[int]) -> None:
        self.prefix = prefix
        self.taken: list[tuple[int, int]] = []
        self.data = False
        self.none_fork = False  # derived stand-ins may also be None (the replay tests is None)
        # once its replay is done and its forks are taken: a stand-in of it that reaches
        # another replay unrebound (in an object) may not branch there, as if it were this one
        self.closed = False

    def maybe_none(self) -> bool:
        """For a stand-in derived while ``none_fork``: whether this fork makes it None."""
        if task_state.writer_running():
            raise task_state.WriterBranched
        if self.closed:
            raise _Abandon
        return self.none_fork and self.choose(2) == 1

    def choose(self, n: int) -> int:
        i = len(self.taken)
        c = self.prefix[i] if i < len(self.prefix) else 0
        self.taken.append((c, n))
        return c

    def decide(self) -> bool:  # a Python branch on an untracked result
        if task_state.writer_running():  # a set_state's function, applied to the states
            raise task_state.WriterBranched
        if self.closed:
            raise _Abandon
        self.data = True
        return self.choose(2) == 1

    def forks(self) -> Iterator[list[int]]:
        for i in range(len(self.prefix), len(self.taken)):
            _, n = self.taken[i]
            for c in range(1, n):
                yield [*(t for t, _ in self.taken[:i]), c]


# -- events: how a primitive can end ------------------------------------------------------

def _sources(e: Event, ctx: LowerCtx) -> list[EndSource]:
    op = e.op
    if op == "never":
        return []
    if op == "after":
        if _is_unknown(e.data):  # a duration read from data: its positive interval
            b = e.data.bounds
            return [EndSource(ticks_for(b.lo, ctx.dt), ticks_for(b.hi, ctx.dt), (), None,
                              f"after(a value in [{b.lo:g}, {b.hi:g}] s)")]
        n = ticks_for(e.data, ctx.dt)
        return [EndSource(n, n, (), None, f"after({e.data:g})")]
    if op == "every":
        n = ticks_for(e.data, ctx.dt)
        return [EndSource(n, n, 1, None, f"every({e.data:g})")]
    if op == "sensor":
        if e.data in ctx.env_never:
            return []
        return [EndSource(1, None, untracked(ctx, e.loc, f"the value of event {e.data!r}", True,
                                             none_free_input(e.data)),
                          e.data, f"event {e.data}")]
    if op in ("when", "holds"):
        where = f"{op} at {e.loc.file.rsplit('/', 1)[-1]}:{e.loc.line}"
        return [EndSource(1, None, (), f"condition@{e.loc.line}", where,
                          driven=_driven(e.args[0]), guard=e.args[0])]
    if op == "message":
        # tied to the sends of the run by the encoding (or to outside messages)
        if e.data is not None:
            _known_name(e.loc, e.data, "the topic of a message event")
        return [EndSource(1, None, untracked(ctx, e.loc, "a message's payload"),
                          f"message:{e.data}", "a message",
                          listens=(e.data,))]
    if op == "map":
        f = e.data[0]
        out = []
        for s in _sources(e.args[0], ctx):
            if isinstance(f, _const):
                v = f.value
            elif _is_unknown(s.value):  # what a function makes of data may be a task
                v = untracked(ctx, e.loc, "what an event's map makes of an untracked value")
            else:
                mark = refusals()
                try:
                    v = f(s.value)
                except Exception:
                    v = untracked(ctx, e.loc, "what an event's map makes of its value")
                if refusals() != mark:  # it computed with a refusal it caught
                    v = untracked(ctx, e.loc, "what an event's map makes of its value")
            out.append(replace(s, value=v))
        return out
    if op in ("merge", "merge_with"):
        return [s for a in e.args for s in _sources(a, ctx)]
    if op == "snapshot":
        keep = e.data
        taken = _reading(e.args[1], ctx, e.loc, "a snapshot an event takes")
        return [replace(s, value=(s.value, taken(s.guard)) if keep else taken(s.guard))
                for s in _sources(e.args[0], ctx)]
    if op in ("filter", "once"):
        # only some occurrences count: an assumption that the event occurs says nothing of
        # these (not_before and at_most(0) still hold for them)
        return [replace(s, hi=None, exact=False) for s in _sources(e.args[0], ctx)]
    if op in ("clock_sample", "lift_e"):
        return [EndSource(1, None, untracked(ctx, e.loc, "a clocked event's value"),
                          f"clock@{e.loc.line}", "a clocked event")]
    raise Unsupported(f"the checker cannot lower the event construct {op!r}", e.loc)


# Functions whose result is data when their arguments are: what behaviors computed from
# readings are made of (the operators of frob_spec.behavior, common builtins and math)
_DATA_FUNCTIONS = frozenset({
    len, abs, min, max, round, sum, bool, int, float, str, tuple, sorted, any, all,
    *(getattr(operator, n) for n in ("add", "sub", "mul", "truediv", "floordiv", "mod", "pow",
                                     "neg", "pos", "lt", "le", "gt", "ge", "eq", "ne",
                                     "not_", "and_", "or_", "xor", "invert", "abs")),
    *(f for f in vars(math).values() if callable(f)),
})
_DATA_OPS = frozenset({"sensor", "time", "local_time", "integral", "derivative", "status",
                       "commanded", "commanding"})


def _data_function(f: Any) -> bool:
    """Whether a lifted function makes data of data (and no None of what holds none): one of
    :data:`_DATA_FUNCTIONS`, an item or attribute getter, the DSL's own tuple and status."""
    return f in _DATA_FUNCTIONS or isinstance(f, (operator.itemgetter, operator.attrgetter)) \
        or getattr(f, "__qualname__", "") in ("_tuple", "_is_running")


def _data_valued(b: Any, depth: int = 0) -> bool:
    """Whether behavior ``b``'s value is data (never a task, nor holds one): built from
    readings (the environment's values are data), constants that are not tasks, and the
    functions of :data:`_DATA_FUNCTIONS` (an item or attribute of data is data). Anything
    else (a lambda, the task state, db) may be a task, as far as the checker can tell."""
    if depth > 64 or not isinstance(b, Behavior):
        return False
    if b.op in _DATA_OPS:
        return True
    if b.op == "const":
        return _plain(b.data)
    if b.op == "lift":
        return _data_function(b.data[0]) and all(_data_valued(a, depth + 1) for a in b.args)
    if b.op == "if":
        return all(_data_valued(a, depth + 1) for a in b.args[1:])
    return False


def _plain(v: Any, depth: int = 0) -> bool:
    """Whether ``v`` is plain data: numbers, text, None, and tuples, lists, dicts of them."""
    if depth > 8:
        return False
    if v is None or isinstance(v, (bool, int, float, str, bytes)):
        return True
    if isinstance(v, (tuple, list)):
        return all(_plain(x, depth + 1) for x in v)
    if isinstance(v, dict):
        return all(_plain(x, depth + 1) for x in (*v.keys(), *v.values()))
    return False


def untracked(ctx: LowerCtx, loc: SourceLoc | None, what: str,
              never_a_task: bool = False, none_free: bool = False) -> Unknown:
    """A stand-in for a value the checker does not track, noted (``ctx.notes["untracked"]``,
    by where and what) for ``explain`` to list."""
    if loc is not None:
        ctx.notes.setdefault("untracked", {})[(loc.file, loc.line, what)] = never_a_task
    return Unknown(_NO_DECIDER, never_a_task=never_a_task, none_free=none_free)


def _none_free_valued(b: Any, depth: int = 0) -> bool:
    """Whether behavior ``b``'s value is never None and holds no None: a capability's
    reading that says so (:func:`~frob_spec.capabilities.none_free_input`, which the
    evaluator holds every reading to), the time, an integral or derivative, a constant
    without None, and the functions of :data:`_DATA_FUNCTIONS` of such."""
    if depth > 64 or not isinstance(b, Behavior):
        return False
    if b.op == "sensor":
        return none_free_input(b.data)
    if b.op in ("time", "local_time", "integral", "derivative"):
        return True
    if b.op == "const":
        return _plain(b.data) and not _holds_none_deep(b.data)
    if b.op == "lift":
        return _data_function(b.data[0]) and all(_none_free_valued(a, depth + 1)
                                                 for a in b.args)
    if b.op == "if":
        return all(_none_free_valued(a, depth + 1) for a in b.args[1:])
    return False


def _holds_none_deep(v: Any) -> bool:
    if isinstance(v, dict):
        return any(_holds_none_deep(x) for x in (*v.keys(), *v.values()))
    if isinstance(v, (tuple, list)):
        return any(_holds_none_deep(x) for x in v)
    return v is None


def _reading(b: Any, ctx: LowerCtx, loc: SourceLoc, what: str
             ) -> Callable[[Any], Unknown]:
    """A maker of stand-ins for the value of behavior ``b`` taken at some tick, given the
    condition that surely held on that tick (``None``: none), which with ``b``'s declared
    range may bound it (:mod:`checker.bounds`)."""
    data, free = _data_valued(b), _none_free_valued(b)

    def taken(guard: Any = None) -> Unknown:
        u = untracked(ctx, loc, what, data, free)
        u.bounds = reading_interval(b, guard)
        return u
    return taken


# what a condition may read that no environment sets: the run's own state
_INTERNAL = frozenset({"status", "db", "state", "commanded", "commanding", "observe", "message"})


def _driven(b: Any) -> bool:
    """Whether the environment can be relied on to make condition ``b`` hold: it reads a
    sensor and nothing of the run's own state (a condition over readings is taken to hold
    for some readings; one over a task's status, db, or no reading at all may never)."""
    from frob_spec.walk import iter_nodes

    ops = {n.op for n in iter_nodes(b)}
    return "sensor" in ops and not ops & _INTERNAL


def _sensor_names(e: Event) -> set[str]:
    from frob_spec.walk import iter_nodes

    return {n.data for n in iter_nodes(e) if n.op == "sensor" and isinstance(n, Event)}


class _Never:
    """The decider of stand-ins that must not be branched on (an event's raw value)."""

    def decide(self) -> bool:
        raise _Abandon


class _Abandon(_Refused):
    """The replay branched on a value it cannot fork on: this path cannot be lowered."""


def _kept(mark: int) -> None:
    """Refuse again if a refusal was made since ``mark`` (:func:`frob_spec.explore.refusals`)
    and the user's code caught it: what it did next is no way a run goes."""
    if refusals() != mark:
        raise _Refused


_NO_DECIDER = _Never()


# -- tasks ----------------------------------------------------------------------------------------

def _effects(c: Controller | None) -> tuple[frozenset[str], tuple[str, ...]]:
    if c is None:
        return frozenset(), ()
    res: set[str] = set()
    for eff in c.writes:
        res |= eff.resources
    return frozenset(res), tuple(sorted(e.name for e in c.writes))


def _prim(t: Task, ctx: LowerCtx) -> list[Alt]:
    alts = _prim_ways(t, ctx)
    if len(t.args) < 3:
        return alts
    return _within_contract(t, t.args[2], alts, ctx)


def _within_contract(t: Task, d: Declared, alts: list[Alt], ctx: LowerCtx) -> list[Alt]:
    """The ways a task with a declared contract goes, each held to the contract's window
    (the checker trusts it, and every run is held to it). The window is the encoding's to
    state (``checker.encode``, its phases): the task, unless cut off first, ends by
    itself within it; so a way that never ends must be cut off by the window's end."""
    lo, hi = d.window(ctx.dt)
    if not any(not a.node.ends or _meets(a.node, lo, hi) for a in alts):
        raise Unsupported(f"{t.name} cannot end by itself within its declared contract "
                          f"({d})", t.loc, "widen the contract, or check what ends the task")
    return [replace(a, node=replace(a.node, why=f"{a.node.why}; {d}", contract=str(d),
                                    declared=(lo, hi))) for a in alts]


def _meets(p: Phase, lo: int, hi: int | None) -> bool:
    """Whether phase ``p``'s own end may fall in ``[lo, hi]`` ticks."""
    return (hi is None or p.lo <= hi) and (p.hi is None or lo <= p.hi)


def _prim_ways(t: Task, ctx: LowerCtx) -> list[Alt]:
    c, until = t.args[:2]
    if c is not None and ctx.xform is not None:
        try:
            c = ctx.xform(c)
        except Exception as e:
            raise Unsupported(f"bmap's function could not be applied for checking: {e}",
                              t.loc) from e
        if not isinstance(c, Controller):
            raise Unsupported("bmap's function must return a Controller", t.loc)
    res, effs = _effects(c)
    srcs = _sources(until, ctx)
    if not srcs:
        blocked = None
        if c is None:  # a wait, not a controller meant to run for ever
            excluded = sorted(_sensor_names(until) & ctx.env_never)
            blocked = (f"waits for {', '.join(excluded)}, which the assumptions say never "
                       "occur(s)") if excluded else "waits for an event that never occurs"
        return [Alt(Phase(t.name, t.loc, res, effs, 1, None, False, None, "never ends",
                          blocked=blocked), None)]
    bounded = [s.hi for s in srcs if s.hi is not None]
    cap = min(bounded) if bounded else None
    out = []
    # the assumed occurrences of these events end it (a filtered one's need not)
    envs = frozenset(x.env for x in srcs if x.env is not None and x.exact)
    for s in srcs:
        hi = s.hi if cap is None else (cap if s.hi is None else min(s.hi, cap))
        lo = max(1, s.lo)
        if hi is not None and hi < lo:
            continue  # another source always ends it first
        out.append(Alt(Phase(t.name, t.loc, res, effs, lo, hi, True, s.env, s.why,
                             waits_on=envs, listens=s.listens), s.value, guard=s.guard))
    bounded_env = [s.env for s in srcs if s.env in ctx.env_bounded]
    if cap is None and c is None and t.data != "till" and srcs and \
            len(bounded_env) == len(srcs):
        # every event that would end it may have used up what the assumptions allow of it
        shown = ", ".join(sorted({str(x) for x in bounded_env}))
        out.append(Alt(Phase(t.name, t.loc, res, effs, 1, None, False, None,
                             "no occurrence left", blocked=f"waits for {shown}, of which the "
                             "assumptions allow no more once its last occurrence has come"),
                       None))
    if cap is None and c is None and t.data != "till" and any(not s.driven for s in srcs) and \
            all(s.listens or not s.driven for s in srcs):
        # every way it ends is a condition no environment can be relied on to make hold (or
        # a message): it may wait for ever, which the checker, not tracking what the
        # condition reads, can neither rule out nor show
        out.append(Alt(Phase(t.name, t.loc, res, effs, 1, None, False, None,
                             "the condition may never hold",
                             blocked="waits for a condition on values the checker does not "
                             "track (a task's status, db, state), which may never hold",
                             confirmable=False), None))
    if cap is None and all(s.listens for s in srcs):
        # only messages end it: if none is sent after it starts, it waits for ever; a
        # filtered one may wait for ever whatever is sent (each message may be let through
        # or not), so then the sends do not rule it out
        topics = tuple(x for s in srcs for x in s.listens)
        exact = all(s.exact for s in srcs)
        shown = ", ".join("any topic" if x is None else repr(x) for x in topics)
        never = "that never comes" if exact else "that never comes or is filtered out"
        out.append(Alt(Phase(t.name, t.loc, res, effs, 1, None, False, None, "no message comes",
                             blocked=None if c is not None else
                             f"waits for a message on {shown} {never}",
                             listens=topics if exact else ()), None))
    return out


def _has_unknown(x: Any) -> bool:
    if _is_unknown(x):
        return True
    if isinstance(x, (tuple, list)):
        return any(_has_unknown(y) for y in x)
    if isinstance(x, dict):
        return any(_has_unknown(y) for y in x.values())
    return False


def _all_bounded(x: Any) -> bool:
    """Whether every stand-in in ``x`` carries a finite interval (checker.bounds)."""
    if _is_unknown(x):
        return x.bounds is not None and x.bounds.bounded
    if isinstance(x, (tuple, list)):
        return all(_all_bounded(y) for y in x)
    if isinstance(x, dict):
        return all(_all_bounded(y) for y in x.values())
    return True


def _primitive(t: Task, ctx: LowerCtx) -> list[Alt] | None:
    """A call of a known primitive (turn_to, move ...) becomes one phase with its contract."""
    fn, args, kwargs = t.data[0], t.data[1], t.data[2]
    if fn not in _PRIMITIVES or ctx.xform is not None:
        return None  # under bmap its controllers change: lower its body instead
    data = _has_unknown(args) or _has_unknown(kwargs)
    contract = None
    if not data or _all_bounded((args, kwargs)):  # a size in a known interval is a window
        contract = contract_of(t, ctx.dt, accel=PLANT_ACCEL, turn_accel=PLANT_TURN_ACCEL)
        if data and contract is not None and contract.hi is None:
            contract = None  # no bound from it: the window depends on untracked data
    # what it drives does not depend on its size: explore it with every untracked argument a
    # number (a stand-in refuses float(), so exploring it as it is would find no effector)
    probe = t if not data else Task(t.op, t.args, (fn, _numbers(args), _numbers(kwargs),
                                                   *t.data[3:]), t.loc)
    req = requirements(probe)
    if not req.complete or not req.effectors:
        raise Unsupported(f"{t.name}: what it drives could not be found for checking", t.loc)
    res: set[str] = set()
    for eff in req.effectors:
        res |= eff.resources
    effs = tuple(sorted(e.name for e in req.effectors))
    if contract is None:
        why = f"{t.name}: its size depends on a value the checker does not track"
        return [Alt(Phase(t.data[3], t.loc, frozenset(res), effs, 1, None, True, None, why,
                          data=True), None, data=True)]
    lo = max(1, last_tick_at_or_before(contract.lo, ctx.dt))
    hi = None if contract.hi is None else first_tick_at_or_after(contract.hi, ctx.dt)
    return [Alt(Phase(_call_name(t), t.loc, frozenset(res), effs, lo, hi, True, None,
                      contract.source, contract=contract.source), None)]


def _numbers(x: Any) -> Any:
    """``x`` with every stand-in in it replaced by the number 1.0."""
    if _is_unknown(x):
        return 1.0
    if isinstance(x, tuple):
        return tuple(_numbers(y) for y in x)
    if isinstance(x, list):
        return [_numbers(y) for y in x]
    if isinstance(x, dict):
        return {k: _numbers(v) for k, v in x.items()}
    return x


_PRIMITIVES = frozenset(getattr(p, "fn", p) for p in (primitives.turn_to, primitives.turn,
                                                      primitives.move, primitives.goto_point))


def _call_name(t: Task) -> str:
    args, kwargs, name = t.data[1], t.data[2], t.data[3]
    shown = [f"{a:g}" if isinstance(a, float) else repr(a) for a in args]
    shown += [f"{k}={v!r}" for k, v in kwargs.items()]
    return f"{name}({', '.join(shown)})"


def _product(groups: list[list[Alt]], ctx: LowerCtx, loc: SourceLoc) -> list[list[Alt]]:
    out: list[list[Alt]] = [[]]
    for g in groups:
        out = [[*p, a] for p in out for a in g]
        if len(out) > ctx.max_paths:
            raise _TooManyWays(f"more than {ctx.max_paths} ways this task can go", loc,
                               "split the spec, or bound its loops with time_limit")
    return out


def _merge_data(alts: list[Alt]) -> bool:
    return any(a.data for a in alts)


def lower(t: Any, ctx: LowerCtx) -> list[Alt]:
    """Every way task ``t`` can go, as IR alternatives."""
    if not isinstance(t, Task):
        raise Unsupported(f"not a task: {t!r}", None)
    if ctx.depth > ctx.max_depth:
        raise Unsupported(f"task functions call each other more than {ctx.max_depth} deep",
                          t.loc,
                          "unbounded recursion cannot be lowered; use a loop under a time bound")
    if ctx.horizon is not None and ctx.horizon <= 0:
        return [Alt(Seq((), cut=True), None)]
    op = t.op
    if op != "do" and ctx.chain:
        ctx = replace(ctx, chain=(), chain_states=())  # only a tail call continues a chain
    handler = _OPS.get(op)
    if handler is None:
        raise Unsupported(f"the checker cannot lower {op!r} yet", t.loc,
                          "this construct runs in the evaluator; its properties are UNKNOWN")
    now = ctx.state_now
    if now is not None and _state_inside(op, now) is None:
        ctx = replace(ctx, state_now=None)  # what it runs may run beside others, or be cut
    before = _writes(ctx)
    alts: list[Alt] = handler(t, ctx)
    if not alts:  # every run must be represented; an empty lowering would drop some
        raise Unsupported(f"the checker found no way {t.name} can go", t.loc)
    if now is not None and op not in _FOLLOWS_STATE and _writes(ctx) == before:
        # nothing in it writes the state: it is the same after it, whichever way it went
        alts = [a if a.state_after is not None else replace(a, state_after=now) for a in alts]
    return alts


# ops that follow the task state exactly through what they run (the rest lower their parts
# with the state not known: checker.lower.LowerCtx.state_now)
_FOLLOWS_STATE = frozenset({"do", "then", "get_state", "set_state", "named", "scope"})


def _state_inside(op: str, now: tuple[Any] | None) -> tuple[Any] | None:
    """The task state an ``op`` task's parts are lowered with, where it is ``now`` before
    it: followed into the ops of :data:`_FOLLOWS_STATE` only."""
    return now if op in _FOLLOWS_STATE else None


def _writes(ctx: LowerCtx) -> int:
    """How many set_state the lowering has met so far (those of remembered lowerings too,
    each time one is used again: :func:`_lower_yielded`)."""
    return int(ctx.notes.get("state_writes", 0))


def _do(t: Task, ctx: LowerCtx) -> list[Alt]:
    prim = _primitive(t, ctx)
    if prim is not None:  # a primitive writes no state
        return [replace(a, state_after=ctx.state_now) for a in prim]
    fn, args, kwargs, _, is_gen, def_loc = t.data
    attrib = t.loc if is_internal(def_loc.file) else None
    ctx = ctx.deeper()
    if not is_gen:
        mark = refusals()
        try:
            with attribute_to(attrib):
                made = fn(*args, **kwargs)
        except TaskException as e:
            made = Raised(e)
        if refusals() != mark:
            raise Unsupported(f"{t.name} computes with a task result the checker does not "
                              "track", t.loc)
        if isinstance(made, Raised):
            return [Alt(Seq(()), made, state_after=ctx.state_now)]
        return _finish([], made, False, ctx, t, ctx.state_now) if isinstance(made, Task) else \
            lower(made, ctx)
    try:
        alts = _replays(t, fn, args, kwargs, ctx, attrib)
    except _Unstable as e:
        # a loop whose counter never comes back (``while n != 0: n -= 1`` from n = -1): the
        # call again with that argument any number, one round of which stands for them all
        wide = _widened_params(t, e.changed, ctx) if ctx.horizon is None else None
        if wide is None:
            raise
        t = wide
        alts = _replays(t, fn, t.data[1], t.data[2], ctx, attrib)
        for a in alts:
            a.data = True
    alts = _generator_loops(t, alts, ctx)
    backs = [a for a in alts if isinstance(a.result, _LoopBack) and a.result.target is t]
    if not backs:
        return alts
    return _self_loop(t, backs, [a for a in alts if a not in backs], ctx)


def _replays(t: Task, fn: Any, args: Any, kwargs: Any, ctx: LowerCtx,
             attrib: SourceLoc | None) -> list[Alt]:
    """Every way a generator's replay can go (one replay per combination of choices)."""
    name = t.data[3]
    alts: list[Alt] = []
    pending: list[list[int]] = [[]]
    while pending:
        dec = _Decider(pending.pop())
        alts.extend(_replay(t, fn, args, kwargs, dec, ctx, attrib))
        if len(alts) > ctx.max_paths:
            raise _TooManyWays(f"more than {ctx.max_paths} ways {name} can go", t.loc,
                               "split the task, or bound its loops with time_limit")
        pending.extend(dec.forks())
        dec.closed = True
    return alts


def _widened_params(t: Task, changed: frozenset[str], ctx: LowerCtx) -> Task | None:
    """Call ``t`` with every numeric argument whose parameter is among ``changed`` a
    stand-in for any number; ``None`` when none is (the loop's counter is not an argument)."""
    bound = _bound(t)
    counters = [k for k, v in (bound or {}).items() if k in changed and _num_like(v)]
    if bound is None or not counters:
        return None
    wide = _called_with(t, {k: Unknown(_NO_DECIDER) if k in counters else v
                            for k, v in bound.items()})
    for k in counters if wide is not None else ():
        untracked(ctx, t.loc, f"{t.data[3]}'s argument {k}, widened: a loop counter that "
                  "never comes back")
    return wide


def _num_like(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _lower_yielded(y: Task, ctx: LowerCtx) -> list[Alt]:
    """``lower`` of a task a generator yields, remembered across the replays of one check:
    each replay of a generator yields the same subtasks again (equal, not identical), and
    re-lowering them made the replays quadratic in the ways the subtasks can go."""
    memo: dict[Any, tuple[list[Alt], int]] = ctx.notes.setdefault("memo", {})
    keep: list[Any] = ctx.notes.setdefault("memo_keep", [])
    try:
        frozen = _freeze(y, keep)
    except _NoKey:
        return lower(y, ctx)
    if _untracked_in(frozen):
        # a stand-in of this replay inside: lowering it may ask this replay's decider, so
        # the answer belongs to this replay only
        return lower(y, ctx)
    state = None if ctx.state_now is None else task_state.shape(ctx.state_now[0])
    key = (frozen, ctx.horizon, ctx.depth, ctx.env_never, id(ctx.xform), ctx.state_written,
           ctx.state_set, ctx.heard, state, ctx.signalled)
    if key not in memo:
        before = _writes(ctx)
        memo[key] = (lower(y, ctx), _writes(ctx) - before)
    alts, writes = memo[key]
    ctx.notes["state_writes"] = _writes(ctx) + writes  # as if lowered again
    return alts


def _untracked_in(k: Any) -> bool:
    if k is _UNTRACKED:
        return True
    return isinstance(k, tuple) and any(_untracked_in(x) for x in k)


def _visited(a: Alt, visits: dict[Any, int]) -> Alt:
    a.visits = visits
    return a


def _generator_loops(t: Task, alts: list[Alt], ctx: LowerCtx) -> list[Alt]:
    """A generator that came back to an earlier state (same place, equal locals, the same
    task yielded) loops: the items since then are one round. Every path through that state
    may go round any number of times there; a path that came back goes round for ever."""
    loops = [a for a in alts if isinstance(a.result, _LoopAt)]
    if not loops:
        return alts
    rounds: dict[Any, list[Seq]] = {}  # loop state -> the ways one round from it can go
    for a in loops:
        rounds.setdefault(a.result.key, []).append(Seq(a.node.items[a.result.index:]))
    for rs in rounds.values():
        for r in rs:
            if min_ticks(r, spin=True) == 0:
                raise Timelock(f"{t.name} loops without taking time: it never lets a tick pass",
                               t.loc, "make the loop wait for something (an event, a timer)")
            if _has_messages_or_spawns(r, ctx):
                raise Unsupported(f"{t.name} loops over sending, receiving or spawning with no "
                                  "bound on its time: one round cannot stand for all of them",
                                  t.loc, "bound it with time_limit(...) or a timed till(...)")
    out: list[Alt] = []
    for a in alts:
        if isinstance(a.result, _LoopAt):
            j = a.result.index
            out.extend(Alt(Seq((*a.node.items[:j], Loop(r))), None, a.data)
                       for r in rounds[a.result.key])
            continue
        out.append(a)
        if not isinstance(a.node, Seq):
            continue
        items = a.node.items
        # more rounds at one loop state per alternative: each phase of a run with more rounds
        # elsewhere too is still placed at its own time by some alternative (starts after a
        # round are free), and rounds share nothing with parallel branches but timing
        for key, at in (a.visits or {}).items():
            for r in rounds.get(key, ()):
                out.append(Alt(Seq((*items[:at], Iter(r), *items[at:]), a.node.cut), a.result,
                               a.data))
    return out


def _self_loop(t: Task, backs: list[Alt], exits: list[Alt], ctx: LowerCtx) -> list[Alt]:
    """A task that calls itself again: it goes on some way after any number of rounds
    (or none), or goes round for ever."""
    for b in backs:
        if min_ticks(b.node, spin=True) == 0:
            raise Timelock(f"{t.name} can call itself again without taking time", t.loc,
                           "make each round wait for something (an event, a timer)")
        if _has_messages_or_spawns(b.node, ctx):
            raise Unsupported(f"{t.name} calls itself again after sending, receiving or "
                              "spawning: one round cannot stand for all of them", t.loc,
                              "bound it with time_limit(...) or a timed till(...)")
    out = list(exits)
    for x in exits:
        for b in backs:
            out.append(Alt(Seq((Iter(b.node), x.node)), x.result, x.data or b.data))
    out.extend(Alt(Loop(b.node), None, b.data) for b in backs)
    return out


def _replay(t: Task, fn: Any, args: Any, kwargs: Any, dec: _Decider, ctx: LowerCtx,
            attrib: SourceLoc | None) -> list[Alt]:
    items: list[Any] = []
    data = False
    spent = 0
    sub = replace(ctx, chain=(), chain_states=())  # what it yields is not in tail position
    entry = cur = ctx.state_now  # the task state as it is followed (LowerCtx.state_now)
    try:
        with attribute_to(attrib):
            # a widened call's stand-in arguments fork this replay when it branches on them
            gen = fn(*_rebind(tuple(args), dec),
                     **{k: _rebind(v, dec) for k, v in kwargs.items()})
        value: Any = None
        thrown: TaskException | None = None
        visits: dict[Any, int] = {}
        keep: list[Any] = []
        seen_at: dict[int, Any] = {}  # code position -> the locals when last there
        changed: set[str] = set()  # locals that had a new value on coming back
        for _ in range(ctx.max_yields):
            mark = refusals()
            try:
                with attribute_to(attrib):
                    y = gen.throw(thrown) if thrown is not None else gen.send(value)
            except StopIteration as stop:
                _kept(mark)
                end_ctx = replace(ctx.after(spent), state_set=sub.state_set, state_now=cur)
                return [_visited(a, visits) for a in
                        _finish(items, stop.value, data or dec.data, end_ctx, t, entry)]
            except TaskException as e:  # raised here, or not caught: the task raises it
                _kept(mark)
                return [Alt(Seq(tuple(items)), Raised(e), data or dec.data, visits=visits,
                            state_after=cur)]
            _kept(mark)
            if not isinstance(y, Task):
                raise Unsupported(f"{t.name} yields {type(y).__name__}, not a task", t.loc)
            if ctx.horizon is None:
                key = _state_key(gen, keep, y)
                if key is not None and cur is not None:  # the same place in the same state
                    key = (*key, ("task state", task_state.shape(cur[0])))
                if key is not None and key in visits:  # back where it was: a loop
                    gen.close()
                    return [Alt(Seq(tuple(items)), _LoopAt(key, visits[key]), data or dec.data,
                                visits=visits)]
                if key is not None:
                    visits[key] = len(items)
                    before = seen_at.get(key[0])
                    if before is not None:
                        changed |= {k for (k, v), (k2, v2) in zip(key[1], before, strict=False)
                                    if k == k2 and v != v2}
                    seen_at[key[0]] = key[1]
            choices = _lower_yielded(y, replace(sub.after(spent), state_now=cur))
            if y.op == "set_state":  # what follows it in this generator reads a state
                sub = replace(sub, state_set=True)
            a = choices[dec.choose(len(choices))]
            cur = a.state_after
            items.append(a.node)
            data = data or a.data
            spent += min_ticks(a.node)
            if not ends(a.node):
                gen.close()
                return [Alt(Seq(tuple(items)), None, data or dec.data, visits=visits)]
            if ctx.horizon is not None and spent >= ctx.horizon:
                gen.close()
                return [Alt(Seq(tuple(items), cut=True), None, data or dec.data)]
            thrown = a.result.exc if isinstance(a.result, Raised) else None
            value = _identity_safe(_rebind(a.result, dec), fn, dec, t)
        if spent == 0:
            raise Timelock(f"{t.name} loops without taking time: it never lets a tick pass",
                           t.loc, "make the loop wait for something (an event, a timer)")
        raise _Unstable(f"{t.name} runs more than {ctx.max_yields} steps with no bound on "
                        "its time", t.loc, "bound the loop with time_limit(...) or till(...)",
                        frozenset(changed))
    except UntrackedValueError as e:  # a well-formed spec the checker cannot lower
        raise Unsupported(f"{t.name}: {e.message}", e.loc or t.loc, e.hint) from None
    except (Unsupported, FrobError):
        raise
    except (_Abandon, _Refused) as e:
        at = _user_line(e)
        how = str(e.args[0]) if e.args and isinstance(e.args[0], str) else ""
        said = (f": line {at} {how}" if at else f": the code {how}") if how else (
            f" (line {at})" if at else "")
        raise Unsupported(f"{t.name} computes with a task result the checker does not track"
                          + said, t.loc,
                          "the checker replays the task with stand-ins for such results, "
                          "and a stand-in is never read as one value (int(), float(), "
                          "isinstance, str, type, is)") from None
    except Exception as e:
        raise Unsupported(f"{t.name} could not be replayed for checking ({type(e).__name__}: "
                          f"{e})", t.loc) from e


def _user_line(e: BaseException) -> int | None:
    """The line of the user's code an exception was raised from (its innermost frame that
    is neither the tool's nor the standard library's), if any."""
    tb, line = e.__traceback__, None
    while tb is not None:
        f = tb.tb_frame.f_code.co_filename
        if not (is_tool(f) or is_stdlib(f)):
            line = tb.tb_lineno
        tb = tb.tb_next
    return line


def _identity_safe(value: Any, fn: Any, dec: _Decider, t: Task) -> Any:
    """A generator that tests ``is None`` (which no stand-in can answer) gets, for each
    stand-in it is sent or derives by indexing, attribute or call, a fork: any value, or
    None. (Arithmetic on a stand-in gives a number, never None.) One that asks a value's
    ``type()`` or ``id()``, or its identity with a constant other than None, is refused:
    no stand-in can answer those, and none may pick an answer."""
    if _has_unknown(value) and _asks_identity(fn):
        raise _Abandon
    if _has_unknown(value) and _tests_none(getattr(fn, "__code__", None)):
        dec.none_fork = True
        return _none_forks(value, dec)
    return value


def _none_forks(x: Any, dec: _Decider) -> Any:
    """``x`` with each stand-in in it (in its tuples, lists and dicts too) that may be None
    forked: any value, or None."""
    if _is_unknown(x):
        return None if not x.none_free and dec.choose(2) == 1 else x
    if isinstance(x, task_state.FrozenDict):
        return task_state.FrozenDict((k, _none_forks(v, dec)) for k, v in x.items())
    if isinstance(x, task_state.FrozenList):
        return task_state.FrozenList(_none_forks(y, dec) for y in x)
    if type(x) is tuple:
        return tuple(_none_forks(y, dec) for y in x)
    if type(x) is list:
        return [_none_forks(y, dec) for y in x]
    if type(x) is dict:
        return {k: _none_forks(v, dec) for k, v in x.items()}
    return x


def _asks_identity(fn: Any, depth: int = 3) -> bool:
    """Whether task function ``fn``, or a function of the user's it calls by a global name
    (``depth`` deep), calls ``type()`` or ``id()`` or tests ``is`` with a constant other
    than None."""
    code = getattr(fn, "__code__", None)
    if code is None or is_tool(code.co_filename):
        return False
    if _identity_in(code):
        return True
    if depth <= 0:
        return False
    scope = getattr(fn, "__globals__", {})
    return any(_asks_identity(scope[n], depth - 1) for n in _global_names(code)
               if n in scope and inspect.isfunction(scope[n]) and scope[n] is not fn)


@functools.cache
def _global_names(code: Any) -> frozenset[str]:
    names = {x.argval for x in dis.get_instructions(code)
             if x.opname in ("LOAD_GLOBAL", "LOAD_NAME")}
    for c in code.co_consts:
        if inspect.iscode(c):
            names |= _global_names(c)
    return frozenset(names)


@functools.cache
def _identity_in(code: Any) -> bool:
    ins = list(dis.get_instructions(code))
    caught = _caught_locals(ins)
    for i, x in enumerate(ins):
        if x.opname in ("LOAD_GLOBAL", "LOAD_NAME") and x.argval in ("type", "id"):
            if i + 2 < len(ins) and ins[i + 1].opname == "LOAD_FAST" and \
                    ins[i + 1].argval in caught and ins[i + 2].opname in ("PRECALL", "CALL") \
                    and ins[i + 2].arg == 1:
                continue  # type(e) of a caught exception: never a stand-in
            return True
        if x.opname == "IS_OP" and i and ins[i - 1].opname == "LOAD_CONST" \
                and ins[i - 1].argval is not None:
            return True
    return any(_identity_in(c) for c in code.co_consts if inspect.iscode(c))


def _caught_locals(ins: list[Any]) -> frozenset[str]:
    """The locals that only ever hold a caught exception (``except E as e``: stored right
    after the handler's match, cleared to None and deleted at its end)."""
    stores: dict[str, list[bool]] = {}
    for i, x in enumerate(ins):
        if x.opname != "STORE_FAST":
            continue
        caught = i >= 2 and ins[i - 1].opname.startswith("POP_JUMP") and \
            ins[i - 2].opname == "CHECK_EXC_MATCH"
        cleared = i >= 1 and ins[i - 1].opname == "LOAD_CONST" and ins[i - 1].argval is None \
            and i + 1 < len(ins) and ins[i + 1].opname == "DELETE_FAST"
        stores.setdefault(x.argval, []).append(caught or cleared)
    return frozenset(k for k, v in stores.items() if all(v))


@functools.cache
def _tests_none(code: Any) -> bool:
    """Whether ``code`` (or code nested in it) compares something with ``is None``."""
    if code is None:
        return False
    ins = list(dis.get_instructions(code))
    for i, x in enumerate(ins):
        if "IF_NONE" in x.opname or "IF_NOT_NONE" in x.opname:
            return True
        if x.opname == "IS_OP" and i and ins[i - 1].opname == "LOAD_CONST" \
                and ins[i - 1].argval is None:
            return True
    return any(_tests_none(c) for c in code.co_consts if inspect.iscode(c))


@dataclass(frozen=True, eq=False)
class _LoopAt:
    """A generator path that came back to a state it was in before ``index`` items ago."""

    key: Any
    index: int


class _NoKey(NotComparable):
    """A local the checker cannot compare: no loop is recognised."""


_UNTRACKED = ("untracked",)


def _freeze(v: Any, keep: list[Any], depth: int = 0, limit: int = 8) -> Any:
    """A value-comparable image of a local (or of a task, with a larger ``limit``). A
    function is its code, defaults and captured values (a lambda made anew each round is
    the same lambda; the DSL's functions are pure); a controller is what it writes. Other
    objects compared by identity are kept alive, so an id is never reused while the replay
    runs."""
    if depth > limit:
        raise _NoKey

    def sub(x: Any) -> Any:
        return _freeze(x, keep, depth + 1, limit)

    if v is None or isinstance(v, (bool, int, float, str, bytes)):
        return (type(v).__name__, v)
    if isinstance(v, Unknown):
        # any value its flags and bounds allow: both replays branch on it the same way
        return (_UNTRACKED, v.never_a_task, v.none_free, v.bounds)
    if isinstance(v, (tuple, list)):
        return (type(v).__name__, tuple(sub(x) for x in v))
    if isinstance(v, dict):
        return ("dict", tuple(sorted((repr(k), sub(x)) for k, x in v.items())))
    if isinstance(v, Node):
        return ("node", type(v).__name__, v.op, v.loc.file, v.loc.line, sub(v.args),
                sub(v.data))
    if isinstance(v, types.FunctionType):
        try:
            cells = tuple(c.cell_contents for c in v.__closure__ or ())
        except ValueError:  # a cell not filled yet: what it will hold is not known
            raise _NoKey from None
        return ("fn", v.__code__, sub(v.__defaults__), sub(v.__kwdefaults__), sub(cells))
    if isinstance(v, Controller):
        return ("controller", v.name, v.loc.file, v.loc.line,
                tuple(sorted((e.name, sub(c)) for e, c in v.writes.items())))
    if isinstance(v, types.MethodType):  # a bound method: its function and its object
        return ("method", sub(v.__func__), sub(v.__self__))
    if isinstance(v, functools.partial):
        return ("partial", sub(v.func), sub(v.args), sub(v.keywords))
    if isinstance(v, types.BuiltinFunctionType) and not isinstance(v.__self__, (
            types.ModuleType, type(None))):  # a builtin bound to an object: xs.append
        return ("builtin method", v.__name__, sub(v.__self__))
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        if not v.__dataclass_params__.frozen:  # type: ignore[attr-defined]
            raise _NoKey  # its fields may change while it is the same object
        return ("dataclass", _ident(type(v), keep),
                tuple(sub(getattr(v, f.name)) for f in dataclasses.fields(v)))
    if isinstance(v, (type, types.BuiltinFunctionType, operator.itemgetter,
                      operator.attrgetter, operator.methodcaller, enum.Enum, Raised)) or \
            v is TIMED_OUT:
        # what does not change while it is the same object (a class, a builtin, a getter,
        # an enum member, a caught exception's result, the time-out marker)
        return _ident(v, keep)
    raise _NoKey  # any other object may change while it is the same one


def _ident(v: Any, keep: list[Any]) -> Any:
    keep.append(v)
    return ("id", id(v))


def _state_key(gen: Any, keep: list[Any], y: Task) -> Any:
    """The paused generator's state with the task it yields: its locals no longer show what
    that task was made of (``yield t if xs.pop() else u`` leaves ``xs`` as it was after the
    pop), so two rounds with equal locals may still yield different tasks."""
    base = state_key(gen, lambda v: _freeze(v, keep))
    if base is None:
        return None
    try:
        return (*base, _freeze(y, keep, limit=64))
    except _NoKey:
        return None


def _rebind(x: Any, dec: _Decider) -> Any:
    """Stand-ins handed to a generator fork its replay when it branches on them."""
    if _is_unknown(x):
        return Unknown(dec, x.never_a_task, x.none_free, x.bounds)
    if isinstance(x, task_state.FrozenDict):  # read from the task state
        return task_state.FrozenDict((k, _rebind(v, dec)) for k, v in x.items())
    if isinstance(x, task_state.FrozenList):
        return task_state.FrozenList(_rebind(y, dec) for y in x)
    if isinstance(x, tuple):
        return tuple(_rebind(y, dec) for y in x)
    if isinstance(x, list):
        return [_rebind(y, dec) for y in x]
    if type(x) is dict:
        return {k: _rebind(v, dec) for k, v in x.items()}
    return x


@dataclass(frozen=True, eq=False)
class _LoopBack:
    """The result of a way a task goes that ends by calling ``target`` again, the same call
    it came from (``return t()``, directly or through other tail calls)."""

    target: Task


def _safe_eq(a: Any, b: Any) -> bool:
    try:
        return bool(a == b)
    except Exception:  # behaviors compare to behaviors, not to bools
        return a is b


def _same_arg(a: Any, b: Any) -> bool:
    """Equal, where a stand-in equals any stand-in (a widened argument is any value)."""
    if _is_unknown(a) or _is_unknown(b):
        return _is_unknown(a) and _is_unknown(b)
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return type(a) is type(b) and len(a) == len(b) and all(
            _same_arg(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same_arg(a[k], b[k]) for k in a)
    return _safe_eq(a, b)


def _bound(t: Task) -> dict[str, Any] | None:
    """A call's arguments by parameter name, defaults filled in (None: cannot bind)."""
    try:
        b = inspect.signature(t.data[0]).bind(*t.data[1], **t.data[2])
    except (TypeError, ValueError):
        return None
    b.apply_defaults()
    return dict(b.arguments)


def _same_call(ret: Task, t: Task) -> bool:
    if ret.op != "do" or ret.data[0] is not t.data[0]:
        return False
    a, b = _bound(ret), _bound(t)
    if a is None or b is None:
        return _same_arg(ret.data[1], t.data[1]) and _same_arg(ret.data[2], t.data[2])
    return _same_arg(a, b)


# A task function that calls itself in tail position with changing arguments (a counter, an
# accumulator) is widened: the arguments that changed become stand-ins for any value, so the
# next call is the same call again and the recursion is summarised as a loop. When whether it
# recurses depends on data the checker does not track, at once (the depth is unknown anyway);
# otherwise only this deep, so recursion with a fixed depth is unrolled exactly.
WIDEN_AFTER = 30


def _widened(ret: Task, chain: tuple[Task, ...], data: bool) -> Task | None:
    if ret.op != "do":
        return None
    same = [c for c in chain if c.op == "do" and c.data[0] is ret.data[0]]
    if len(same) < (1 if data else WIDEN_AFTER):
        return None
    now, before = _bound(ret), _bound(same[0])
    if now is None or before is None or now.keys() != before.keys() or _same_arg(now, before):
        return None
    return _called_with(ret, {k: v if _same_arg(v, before[k]) else Unknown(_NO_DECIDER)
                              for k, v in now.items()})


def _called_with(t: Task, by_name: dict[str, Any]) -> Task | None:
    """The call ``t`` again with its arguments given by parameter name (``None`` for a
    function taking ``*args`` or ``**kwargs``, whose arguments have no names to give)."""
    sig = inspect.signature(t.data[0])
    if any(p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) for p in sig.parameters.values()):
        return None
    args = tuple(by_name[p.name] for p in sig.parameters.values()
                 if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD))
    kwargs = {p.name: by_name[p.name] for p in sig.parameters.values()
              if p.kind == p.KEYWORD_ONLY}
    return Task("do", t.args, (t.data[0], args, kwargs, *t.data[3:]), t.loc)


def _finish(items: list[Any], ret: Any, data: bool, ctx: LowerCtx, t: Task,
            entry: tuple[Any] | None) -> list[Alt]:
    """The ways a task function's call goes once its body returned ``ret`` (``ctx.state_now``:
    the task state then; ``entry``: the one it was called with)."""
    wide = _widened(ret, (*ctx.chain, t), data) if isinstance(ret, Task) else None
    if wide is not None:
        untracked(ctx, ret.loc, f"{ret.name}'s changing arguments, widened: a recursion "
                  "summarised as a loop")
        ret, data = wide, True
    # under a time bound a loop is unrolled exactly, unless it had to be widened
    if isinstance(ret, Task) and (ctx.horizon is None or wide is not None):
        calls = list(zip((*ctx.chain, t), (*ctx.chain_states, entry), strict=True))
        if ctx.state_now is not None and \
                sum(_same_call(ret, c) for c, _ in calls) >= MAX_FOLLOWED_CALLS:
            raise Unsupported(f"{t.name} calls itself again, each time in another task state, "
                              f"more than {MAX_FOLLOWED_CALLS} times: the state is followed "
                              "no further", t.loc)
        for c, went_in in calls:
            if _same_call(ret, c) and _same_state(ctx.state_now, went_in):
                # the same call again, in tail position: it starts over in the same state (a
                # task function's behaviour depends on its arguments, the results it gets
                # and the task state it reads)
                return [Alt(Seq(tuple(items)), _LoopBack(c), data)]
    if isinstance(ret, Task):
        ctx = replace(ctx, chain=(*ctx.chain, t), chain_states=(*ctx.chain_states, entry))
        return [Alt(Seq((*items, a.node)), a.result, data or a.data, state_after=a.state_after)
                for a in lower(ret, ctx)]
    return [Alt(Seq(tuple(items)), ret, data, state_after=ctx.state_now)]


MAX_FOLLOWED_CALLS = 16
"""Tail calls of one task function, each in another task state, that the lowering follows
before it lowers the spec without following the state (a counter that never comes back)."""


def _same_state(a: tuple[Any] | None, b: tuple[Any] | None) -> bool:
    """Whether two points of a run have the same task state, as the lowering follows it:
    both not followed (any value the writers make), or both the same value."""
    if a is None or b is None:
        return a is b
    return task_state.shape(a[0]) == task_state.shape(b[0])


def _then(t: Task, ctx: LowerCtx) -> list[Alt]:
    out = []
    for a in lower(t.args[0], ctx.within(None)):
        if not ends(a.node) or isinstance(a.result, Raised):
            out.append(a)  # it never ends, or it raised: no continuation
            continue
        mark = refusals()
        try:
            nxt = t.data(a.result)
        except Exception as e:
            raise Unsupported(f"then()'s function could not be applied for checking: {e}",
                              t.loc) from e
        if refusals() != mark:
            raise Unsupported("then()'s function computes with a task result the checker "
                              "does not track", t.loc)
        after = replace(ctx.within(None).after(min_ticks(a.node)), state_now=a.state_after)
        if t.args[0].op == "set_state":
            after = replace(after, state_set=True)
        for b in lower(nxt, after):
            out.append(Alt(Seq((a.node, b.node)), b.result, a.data or b.data,
                           state_after=b.state_after))
    return out


def _race_of(children: list[list[Alt]], ctx: LowerCtx, loc: SourceLoc) -> list[Alt]:
    out = []
    for combo in _product(children, ctx, loc):
        nodes = tuple(a.node for a in combo)
        enders = [w for w, a in enumerate(combo) if ends(a.node)]
        for w in enders:
            out.append(Alt(Race(nodes, w), combo[w].result, _merge_data(combo),
                           guard=combo[w].guard))
        if not enders:  # on this way nobody ends: the race never ends
            out.append(Alt(Seq((Race(nodes, -1),), cut=True), None, _merge_data(combo)))
    return out


def _bound_of(srcs: list[EndSource]) -> int | None:
    his = [s.hi for s in srcs]
    return None if not his or any(h is None for h in his) else max(h for h in his if h)


def _till(t: Task, ctx: LowerCtx) -> list[Alt]:
    srcs = _sources(t.args[1], ctx)
    body = lower(t.args[0], ctx.within(_bound_of(srcs)))
    waits = _prim(Task("prim", (None, t.args[1]), "till", t.args[1].loc), ctx)
    return _outer_race(body, waits, ctx, t)


def _outer_race(body: list[Alt], waits: list[Alt], ctx: LowerCtx, t: Task,
                on_timeout: Any = None, unit: bool = False) -> list[Alt]:
    """``body`` raced against an added termination, which wins a tie (it is outer)."""
    out = []
    for b in body:
        for w in waits:
            w_ends = isinstance(w.node, Phase) and w.node.ends
            if w_ends:
                out.append(Alt(Race((w.node, b.node), 0),
                               on_timeout if on_timeout is not None else w.result,
                               b.data or w.data, guard=w.guard))
            if ends(b.node):
                # time_limit_ ends with None when its task ends first, unless that raised
                kept = None if unit and not isinstance(b.result, Raised) else b.result
                out.append(Alt(Race((w.node, b.node), 1), kept, b.data or w.data,
                               guard=b.guard))
            if not w_ends and not ends(b.node):
                # on this way neither can end: both run on for ever (a run not to drop, even
                # where another way of the termination ends: a message that never comes)
                out.append(Alt(Seq((Race((w.node, b.node), -1),), cut=True), None,
                               b.data or w.data))
        if not waits:
            out.append(b)
    if len(out) > ctx.max_paths:
        raise _TooManyWays(f"more than {ctx.max_paths} ways this task can go", t.loc)
    return out


def _time_limit(t: Task, ctx: LowerCtx) -> list[Alt]:
    seconds, unit = t.data
    n = ticks_for(seconds, ctx.dt)
    try:
        body = lower(t.args[0], ctx.within(n))
    except _TooManyWays:
        if ctx.within(n).horizon is None:
            raise
        # unrolled under the limit, its loops go too many ways: summarise them instead (one
        # round stands for any number, as with no limit), which the limit still cuts off
        body = lower(t.args[0], replace(ctx, horizon=None))
    limit = Phase(f"time_limit({seconds:g})", t.loc, frozenset(), (), n, n, True, None,
                  f"time limit {seconds:g} s")
    ctx.notes.setdefault("limits", {}).setdefault((t.loc.file, t.loc.line), []).append(limit)
    return _outer_race(body, [Alt(limit, None)], ctx, t, None if unit else TIMED_OUT, unit)


def _race(t: Task, ctx: LowerCtx) -> list[Alt]:
    return _race_of([lower(c, ctx.within(None)) for c in t.args], ctx, t.loc)


def _both(t: Task, ctx: LowerCtx) -> list[Alt]:
    out = []
    for combo in _product([lower(c, ctx.within(None)) for c in t.args], ctx, t.loc):
        nodes = tuple(a.node for a in combo)
        raising = [i for i, a in enumerate(combo) if isinstance(a.result, Raised)]
        if not raising:
            out.append(Alt(Both(nodes), tuple(a.result for a in combo), _merge_data(combo)))
        for i in raising:  # the first to raise ends both; the other may have ended before
            out.append(Alt(Race(nodes, i, ordered=False), combo[i].result, _merge_data(combo)))
    return out


def _bmap(t: Task, ctx: LowerCtx) -> list[Alt]:
    f, outer = t.data, ctx.xform
    xform = f if outer is None else (lambda c: outer(f(c)))
    return lower(t.args[0], replace(ctx, xform=xform))


def _observed(t: Task) -> Behavior:
    """What the observing side sees of the other's output: data the checker does not track."""
    return Behavior("observe", (), None, t.loc)


def _till_b(t: Task, ctx: LowerCtx) -> list[Alt]:
    try:
        e = t.data(_observed(t))
    except Exception as ex:
        raise Unsupported(f"till_b's function could not be applied for checking: {ex}",
                          t.loc) from ex
    if not isinstance(e, Event):
        raise Unsupported("till_b's function must return an event", t.loc)
    return _till(Task("till", (t.args[0], e), None, t.loc), ctx)


def _par_obs(t: Task, ctx: LowerCtx) -> list[Alt]:
    f, g = t.data
    try:
        tasks = (f(_observed(t)), g(_observed(t)))
    except Exception as ex:
        raise Unsupported(f"a par_obs function could not be applied for checking: {ex}",
                          t.loc) from ex
    return _both(Task("both", tasks, None, t.loc), ctx)


def _addressed(t: Task, ctx: LowerCtx, make: Any) -> list[Alt]:
    """A terminate, interrupt or resume: of the task its name names. A name the checker does
    not track (read from ``db``, a sensor, a message ...) may be any task's of the run, or
    none's: one way each (taking the name as some text would decide it silently)."""
    if not _has_unknown(t.data):
        return [Alt(make(str(t.data)), None)]
    return [Alt(make(n), None) for n in sorted(ctx.task_names)] + [Alt(Seq(()), None)]


def _known_name(loc: SourceLoc, name: Any, what: str) -> str:
    """A task's name or a message topic, which the encoding matches as text: one the
    checker does not track is refused (any text would decide the match silently)."""
    if _has_unknown(name):
        raise Unsupported(f"{what} depends on a value the checker does not track", loc,
                          "use a name or topic known when the spec is built")
    return str(name)


def _spawn(t: Task, ctx: LowerCtx) -> list[Alt]:
    name = _known_name(t.loc, t.data, "the name of a spawned task")
    out = []
    # a spawned task belongs to its scope, not to what surrounds the spawn: a time limit
    # around the spawn bounds neither it nor its lowering (soak seeds 7920 and 10622: its
    # send was cut off with the time limit, and a run that receives it was in no way)
    for a in lower(t.args[0], replace(ctx, horizon=None)):
        raises = a.result if isinstance(a.result, Raised) else None
        out.append(Alt(Spawn(name, t.loc, a.node, raises), None, a.data))
    return out


def _scope(t: Task, ctx: LowerCtx) -> list[Alt]:
    """The body's ways, and for each spawned task that can raise, the way where it raises
    before the body ends (the scope then raises it)."""
    out = []
    for a in lower(t.args[0], ctx.within(None)):
        body = distinct_spawns(a.node)  # each spawn that may raise is one way of its own
        out.append(Alt(Scope(body), a.result, a.data))
        for sp in spawns_in(body):
            if sp.raises is not None:
                out.append(Alt(Scope(body, sp), sp.raises, a.data))
    return out


def _named(t: Task, ctx: LowerCtx) -> list[Alt]:
    name, restart = _known_name(t.loc, t.data[0], "the name of a named task"), bool(t.data[1])
    handlers: list[Any] = []
    for h in t.args[1:]:
        if h is None:
            continue
        for a in lower(h, replace(ctx.within(None), state_now=None)):  # run at any time
            if isinstance(a.result, Raised):
                raise Unsupported(f"a handler of {name!r} can raise: not lowered yet", t.loc)
            handlers.append(a.node)
    out = []
    # addressed by no interrupt, resume or terminate of the run, it runs as its body does
    # (its handlers never run): the state is followed through it
    alone = ctx.signalled is not None and name not in ctx.signalled and \
        name not in ctx.terminable
    for a in lower(t.args[0], ctx.within(None) if alone else replace(ctx.within(None),
                                                                       state_now=None)):
        if name not in ctx.terminable:
            out.append(Alt(Named(name, t.loc, a.node, tuple(handlers), None, restart), a.result,
                           a.data, state_after=a.state_after if alone else None))
            continue
        # a terminate of this name may end it first (with no result), or none does (then it
        # ends by itself, or runs for ever)
        out.append(Alt(Named(name, t.loc, a.node, tuple(handlers), False, restart), a.result,
                       a.data))
        out.append(Alt(Named(name, t.loc, a.node, tuple(handlers), True, restart), None, a.data))
    return out


def _maintain(t: Task, ctx: LowerCtx) -> list[Alt]:
    restores = []
    for a in lower(t.args[1], ctx.within(None)):
        if isinstance(a.result, Raised):
            raise Unsupported("a maintain's restoring task can raise: not lowered yet", t.loc)
        if _has_messages_or_spawns(a.node, ctx):
            # it runs each time the condition fails (soak seed 21662: a restore that spawns
            # s1, run again while s1 still ran): one copy cannot stand for all of them
            raise Unsupported("a maintain's restoring task that sends, receives or spawns: it "
                              "runs any number of times, and one copy cannot stand for all "
                              "of them", t.loc, "restore with tasks that do not send, "
                              "receive or spawn")
        restores.append(a.node)
    return [Alt(Maintain(t.loc, a.node, tuple(restores)), a.result, a.data)
            for a in lower(t.args[2], ctx.within(None))]


def _fail(t: Task, ctx: LowerCtx) -> list[Alt]:
    return [Alt(Seq(()), Raised(t.data))]


def _catch(t: Task, ctx: LowerCtx) -> list[Alt]:
    types, handler = t.data
    out = []
    body = lower(t.args[0], ctx.within(None))
    if not any(isinstance(a.result, Raised) and isinstance(a.result.exc, types) for a in body):
        names = ", ".join(ty.__name__ for ty in types)
        ctx.notes.setdefault("warnings", []).append(
            (t.loc, f"the handler for {names} can never run: nothing inside raises it"))
    for a in body:
        if not (isinstance(a.result, Raised) and isinstance(a.result.exc, types)):
            out.append(a)
            continue
        try:
            h = handler(a.result.exc)
        except Exception as e:
            raise Unsupported(f"catch()'s handler could not be applied for checking: {e}",
                              t.loc) from e
        for b in lower(h, ctx.within(None).after(min_ticks(a.node))):
            out.append(Alt(Seq((a.node, b.node)), b.result, a.data or b.data))
    return out


def _map(t: Task, ctx: LowerCtx) -> list[Alt]:
    out = []
    for a in lower(t.args[0], ctx.within(None)):
        if isinstance(a.result, Raised):
            out.append(a)
            continue
        mark = refusals()
        try:  # stand-ins support arithmetic and indexing, so most functions apply
            v = t.data(a.result)
        except Exception:
            v = untracked(ctx, t.loc, "what a task's map makes of its result")
        if refusals() != mark:  # it computed with a refusal it caught
            v = untracked(ctx, t.loc, "what a task's map makes of its result")
        out.append(Alt(a.node, v, a.data, guard=a.guard))
    return out


def _snapshot(t: Task, ctx: LowerCtx) -> list[Alt]:
    # taken on the tick the task ends: what held then holds of it (checker.bounds)
    taken = _reading(t.args[1], ctx, t.loc, "a snapshot at the task's end")
    return [a if isinstance(a.result, Raised) else
            Alt(a.node, (a.result, taken(a.guard)), a.data, guard=a.guard)
            for a in lower(t.args[0], ctx.within(None))]


def _instant(value: Any) -> Any:
    def h(t: Task, ctx: LowerCtx) -> list[Alt]:
        return [Alt(Seq(()), value(t) if callable(value) else value)]
    return h


def _get_state(t: Task, ctx: LowerCtx) -> list[Alt]:
    """The task state: None while nothing has written it (the evaluator's start), any value
    once a set_state surely has; otherwise either (one in a parallel branch may come first).
    Code that computes with it as if it were set raises on None, as the run does (soak seed
    7982: ``max(get_state(), 2)`` PROVEN while every run stops with a TypeError). Where the
    lowering follows the state (``ctx.state_now``), it is the one value the run has there."""
    if ctx.state_now is not None:
        ctx.notes.setdefault("state_followed", set()).add((t.loc.file, t.loc.line))
        return [Alt(Seq(()), task_state.frozen(ctx.state_now[0], lambda u: untracked(
            ctx, t.loc, "a part of the task state", u.never_a_task, u.none_free)),
            state_after=ctx.state_now)]
    if not ctx.state_written:
        return [Alt(Seq(()), None)]
    if ctx.states:  # tracked: any value a set_state may write (checker.task_state)
        def fresh(u: Unknown) -> Unknown:
            return untracked(ctx, t.loc, "a part of the task state", u.never_a_task,
                             u.none_free)

        values = ([] if ctx.state_set else [None]) + list(ctx.states)
        seen: set[Any] = set()
        out = []
        for v in values:
            k = task_state.shape(v)
            if k not in seen:
                seen.add(k)
                out.append(task_state.frozen(v, fresh))
        return [Alt(Seq(()), v, len(out) > 1) for v in out]
    state = untracked(ctx, t.loc, "the task state")
    if ctx.state_set:
        return [Alt(Seq(()), state)]
    return [Alt(Seq(()), None), Alt(Seq(()), state)]


def _set_state(t: Task, ctx: LowerCtx) -> list[Alt]:
    ctx.notes["state_written"] = True  # shared: the passes of _alternatives read it
    ctx.notes["state_writes"] = _writes(ctx) + 1
    # what it writes is found after the pass (task_state.closure): it may see None when no
    # set_state surely ran before it
    ctx.notes.setdefault("state_writers", []).append((t.data, not ctx.state_set, t.loc))
    if ctx.state_now is None:
        return [Alt(Seq(()), None)]
    # followed: what the function makes of the one value the state has here, each way its
    # branches on stand-ins in it go
    try:
        made = task_state.apply(t.data, ctx.state_now[0], t.loc)
    except task_state.Untrackable:
        return [Alt(Seq(()), None)]  # not followed from here on
    except task_state.WriterFails as e:
        raise WriterFailsHere(e.message, e.loc, "a run stops with the error there; make the "
                              "function take every value the state may hold") from e
    out: dict[Any, Alt] = {}
    for v in made:
        out.setdefault(task_state.shape(v), Alt(Seq(()), None, len(made) > 1, state_after=(v,)))
    return list(out.values())


def _command(t: Task, ctx: LowerCtx) -> list[Alt]:
    eff = t.data[0]
    return [Alt(Instant(f"{eff.name} := {t.data[1]!r}", t.loc, eff.resources, (eff.name,)), None)]


def _send(t: Task, ctx: LowerCtx) -> list[Alt]:
    topic = _known_name(t.loc, t.data[0], "the topic of a send")
    return [Alt(Instant(f"send({topic})", t.loc, frozenset(), (), topic), None)]


def _receive(t: Task, ctx: LowerCtx) -> list[Alt]:
    """It takes a message (sent earlier) or waits for ever: both ways are alternatives."""
    if t.data is not None:
        _known_name(t.loc, t.data, "the topic of a receive")
    topic = ANY_TOPIC if t.data is None else t.data
    name = f"receive({'' if t.data is None else t.data})"
    # a message already waiting is taken on the start tick: it may end at once
    on = "any topic" if t.data is None else repr(t.data)
    got = Phase(name, t.loc, frozenset(), (), 0, None, True, f"message:{t.data}",
                f"a message on {on}", topic=topic)
    stuck = Phase(name, t.loc, frozenset(), (), 1, None, False, None, "no message left for it",
                  blocked=f"waits for a message on {on} that never comes", topic=topic)
    return [Alt(got, untracked(ctx, t.loc, "a received message")), Alt(stuck, None)]


def _repeat(t: Task, ctx: LowerCtx) -> list[Alt]:
    return _loop(t, ctx, int(t.data))


def _forever(t: Task, ctx: LowerCtx) -> list[Alt]:
    body = lower(t.args[0], ctx.within(None))
    if all(ends(a.node) and min_ticks(a.node, spin=True) == 0 for a in body):
        raise Timelock("forever(...) of a task that takes no time: it never lets a tick pass",
                       t.loc, "make the loop wait for something (an event, a timer)")
    if any(ends(a.node) and not isinstance(a.result, Raised) and min_ticks(a.node, spin=True) == 0
           for a in body):
        # one way of the body takes no time: if the run keeps going that way (the same
        # readings), the loop never lets a tick pass
        raise Timelock("forever(...) of a task that can take no time (on some readings or "
                       "results): it may never let a tick pass", t.loc,
                       "make every way of the loop wait for something (an event, a timer)")
    if ctx.horizon is None:
        return _summary(t, body, ctx)
    return _loop(t, ctx, None)


def _summary(t: Task, body: list[Alt], ctx: LowerCtx) -> list[Alt]:
    """An unbounded ``forever``: one alternative per way an iteration can go."""
    out = []
    for a in body:
        if _has_messages_or_spawns(a.node, ctx):
            raise Unsupported("forever(...) whose body sends, receives or spawns, with no bound "
                              "on its time: one iteration cannot stand for all of them", t.loc,
                              "bound it with time_limit(...) or a timed till(...)")
        # an iteration that raises is the last one: the loop raises when it does
        final = isinstance(a.result, Raised)
        out.append(Alt(Loop(a.node, final), a.result if final else None, a.data))
    return out


def _has_messages_or_spawns(n: Any, ctx: LowerCtx) -> bool:
    """Whether anything inside ``n`` (a named task's body and handlers too: soak seed
    21662's kin, ``forever(named(n, spawn(s1, ...)))``, spawned s1 again while it ran)
    sends on a topic that may be heard, receives, spawns or terminates: what one copy of a
    task that runs any number of times cannot stand for. A send on a topic no receive or
    message event of the run listens on (``ctx.heard``) is noted, so the pass that finds a
    listener after all lowers again (:func:`checker.lowering.alternatives`)."""
    for x in nodes(n):
        if isinstance(x, (Spawn, Terminate, Scope, Maintain)):
            return True
        if isinstance(x, Phase) and x.topic is not None:
            return True
        if isinstance(x, Instant) and x.topic is not None:
            if ctx.heard is None or x.topic in ctx.heard:
                return True
            ctx.notes.setdefault("quiet_topics", set()).add(x.topic)
    return False


def heard_topics(alts: list[Alt]) -> frozenset[str] | None:
    """The topics some receive or message event in ``alts`` listens on; None when one
    listens on any topic."""
    out: set[str] = set()
    for a in alts:
        for x in nodes(a.node):
            if not isinstance(x, Phase):
                continue
            topics: list[str | None] = list(x.listens)
            if x.topic is not None:
                topics.append(None if x.topic == ANY_TOPIC else x.topic)
            if x.env is not None and x.env.startswith("message:"):
                said = x.env[len("message:"):]
                topics.append(None if said == "None" else said)
            for tp in topics:
                if tp is None:
                    return None
                out.add(tp)
    return frozenset(out)


def _loop(t: Task, ctx: LowerCtx, n: int | None) -> list[Alt]:
    paths: list[Alt] = [Alt(Seq(()), [])]
    done: list[Alt] = []
    k = 0
    while paths:
        if n is not None and k >= n:
            done.extend(paths)
            break
        nxt = []
        for p in paths:
            spent = min_ticks(p.node)
            if ctx.horizon is not None and spent >= ctx.horizon:
                done.append(Alt(Seq(p.node.items, cut=True), None, p.data))
                continue
            for a in lower(t.args[0], ctx.within(None).after(spent)):
                node = Seq((*p.node.items, a.node))
                if isinstance(a.result, Raised):
                    done.append(Alt(node, a.result, p.data or a.data))  # the loop raises
                elif not ends(a.node):
                    done.append(Alt(node, None, p.data or a.data))
                else:
                    nxt.append(Alt(node, [*p.result, a.result], p.data or a.data))
            if len(nxt) + len(done) > ctx.max_paths:
                raise Unsupported(f"more than {ctx.max_paths} ways this loop can go", t.loc)
        if n is None and nxt and all(min_ticks(a.node, spin=True) == min_ticks(p.node, spin=True)
                                     for a, p in zip(nxt, paths, strict=False)):
            raise Timelock("a loop whose body takes no time: it never lets a tick pass", t.loc,
                           "make the loop wait for something (an event, a timer)")
        paths = nxt
        k += 1
        if k > ctx.max_yields:
            raise Unsupported("a loop runs too many rounds to unroll", t.loc)
    return done


_OPS: dict[str, Any] = {
    "prim": _prim,
    "do": _do,
    "then": _then,
    "return": _instant(lambda t: t.data),
    "snapshot_now": lambda t, ctx: [Alt(Seq(()), _reading(t.args[0], ctx, t.loc,
                                                           "a snapshot (snapshot_now)")(None))],
    "get_state": _get_state,
    "set_state": _set_state,
    "db_set": _instant(None),
    "send": _send,
    "receive": _receive,
    "command": _command,
    "till": _till,
    "time_limit": _time_limit,
    "race": _race,
    "both": _both,
    "map": _map,
    "snapshot": _snapshot,
    "repeat": _repeat,
    "forever": _forever,
    "scope": _scope,
    "spawn": _spawn,
    "terminate": lambda t, ctx: _addressed(t, ctx, lambda n: Terminate(n, t.loc)),
    "fail": _fail,
    "named": _named,
    "maintain": _maintain,
    "interrupt": lambda t, ctx: _addressed(t, ctx, lambda n: Signal("interrupt", n, t.loc)),
    "resume": lambda t, ctx: _addressed(t, ctx, lambda n: Signal("resume", n, t.loc)),
    "catch": _catch,
    "bmap": _bmap,
    "till_b": _till_b,
    "par_obs": _par_obs,
}

