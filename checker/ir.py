"""The timed task IR: what the checker reasons about.

A task lowers to *alternatives*, one per way it can go (which branch of a race
wins, which result a finished task gave, which way a generator branched). Each
alternative is a series-parallel term over *phases* (a primitive task active
from its start to its end, with a dwell-time window in ticks and the actuator
resources it claims) and *instants* (effector commands that take no time).
This structure is what the encoding uses instead of interleaving unrolling: a
phase's start and end ticks are variables, sequencing chains them, parallel
composition shares a start.

Every phase keeps the spec line it came from.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from frob_spec.source import SourceLoc

__all__ = ["Phase", "Instant", "Seq", "Race", "Both", "Spawn", "Terminate", "Scope", "Loop",
           "Iter", "Named", "Maintain", "Signal", "Node",
           "Alt", "EndSource", "ANY_TOPIC",
           "min_ticks", "ends", "parts", "nodes", "spawns_in", "distinct_spawns"]


ANY_TOPIC = "\x00any topic"  # the topic of a ``receive()`` that takes a message of any topic


@dataclass(frozen=True)
class EndSource:
    """One way a phase can end: its window in ticks after the start, its result."""

    lo: int
    hi: int | None
    value: Any
    env: str | None = None  # the environment event (or condition) that ends it, if any
    why: str = ""
    listens: tuple[str | None, ...] = ()  # a message event: its topics (None: any topic)
    exact: bool = True  # False: only some occurrences of ``env`` end it (a filter, once)
    # False: a condition no environment can be relied on to make hold (it reads the run's
    # own state, a task's status, db, or no reading at all): it may never hold
    driven: bool = True
    # a condition (``holds`` / ``when``): the boolean behavior that is true on the tick
    # this source ends the phase (what a snapshot then taken is known to satisfy)
    guard: Any = field(default=None, compare=False)


@dataclass(frozen=True, eq=False)
class Phase:
    """A primitive task: active (claiming ``resources``) from its start tick until
    its end tick, which lies in ``[start + lo, start + hi]`` (``hi`` None: no bound;
    ``ends`` False: it never ends by itself)."""

    name: str
    loc: SourceLoc
    resources: frozenset[str]
    effectors: tuple[str, ...]
    lo: int
    hi: int | None
    ends: bool
    env: str | None = None
    why: str = ""
    data: bool = False  # the window depends on a data value the checker does not track
    blocked: str | None = None  # why a wait can never end (a deadlock if it is reached)
    waits_on: frozenset[str] = frozenset()  # every environment event that would end it
    confirmable: bool = True  # False: a blocked wait a replay cannot show (a suspension)
    topic: str | None = None  # for ``receive``: the topic it takes a message from
    contract: str | None = None  # the controller contract its window comes from, if any
    # a declared contract's own window in ticks (frob_spec.contract), which the window
    # above lies in: a run outside it broke the contract; one outside only the rest of the
    # window is the lowering's fault
    declared: tuple[int, int | None] | None = None
    listens: tuple[str | None, ...] = ()  # waits for a message event on these topics (None: any)


@dataclass(frozen=True, eq=False)
class Instant:
    """An effector command: claims ``resources`` for the one tick it happens in."""

    name: str
    loc: SourceLoc
    resources: frozenset[str]
    effectors: tuple[str, ...]
    topic: str | None = None  # for ``send``: the topic it sends on


@dataclass(frozen=True, eq=False)
class Seq:
    """One after the other. ``cut``: the sequence was cut off by an enclosing time
    bound before it ended (what follows can never be active)."""

    items: tuple[Any, ...]
    cut: bool = False


@dataclass(frozen=True, eq=False)
class Race:
    """FROB's ``|.|`` (and ``till`` / ``time_limit``): all start together; child
    ``winner`` ends first and its end ends the others (left wins a tie)."""

    children: tuple[Any, ...]
    winner: int
    ordered: bool = True  # False: the others may have ended before (an exception aborts them)


@dataclass(frozen=True, eq=False)
class Both:
    """All start together; the whole ends when the last one ends."""

    children: tuple[Any, ...]


@dataclass(frozen=True, eq=False)
class Spawn:
    """RAP's ``spawn``: starts ``node`` in the background, in parallel with the rest of
    its scope, until it ends, is terminated, or the scope ends. Takes no time."""

    name: str
    loc: SourceLoc
    node: Any
    raises: Any = None  # the Raised result if this way of the spawned task ends by raising


@dataclass(frozen=True, eq=False)
class Terminate:
    """Ends the spawned task ``name`` (if it runs). Takes no time."""

    name: str
    loc: SourceLoc


@dataclass(frozen=True, eq=False)
class Scope:
    """Tasks spawned inside ``body`` end when it ends. ``raised_by``: the spawn whose task
    raises before the body ends, ending the scope with that exception."""

    body: Any
    raised_by: Any = None


@dataclass(frozen=True, eq=False)
class Loop:
    """``forever(body)`` with no bound on its time: one iteration of ``body`` at a time no
    earlier than the loop's start, standing for every iteration (they follow one another,
    so they never overlap each other). Never ends, unless ``final``: this iteration is the
    last one (it raises), and the loop ends with it."""

    body: Any
    final: bool = False


@dataclass(frozen=True, eq=False)
class Iter:
    """Some iterations of a self-recursive task before it goes on: one iteration of
    ``body`` at any tick from the start on, and what follows starts any time after it
    ends (the other iterations fill the gap, one after the other)."""

    body: Any


@dataclass(frozen=True, eq=False)
class Named:
    """Colbert's named task: ``body``, which ``interrupt(name)`` may stop (its handlers
    run, it is suspended) and ``resume(name)`` may start again."""

    name: str
    loc: SourceLoc
    body: Any
    handlers: tuple[Any, ...]  # every way on_interrupt and on_resume can go
    # with a ``terminate`` of this name in the run: None, the body runs until it ends and no
    # terminate cuts it; True, a terminate ends it first (its result is None)
    killed: bool | None = None
    # False: a resume continues the body where it was frozen (True: starts it over)
    restart: bool = True


@dataclass(frozen=True, eq=False)
class Maintain:
    """PRS's ``maintain``: ``body`` runs, frozen whenever its condition fails while one way
    of ``restore`` runs; the freezes fall at times the checker does not know."""

    loc: SourceLoc
    body: Any
    restores: tuple[Any, ...]


@dataclass(frozen=True, eq=False)
class Signal:
    """``interrupt(name)`` or ``resume(name)``: takes no time."""

    kind: str
    name: str
    loc: SourceLoc


Node = (Phase | Instant | Seq | Race | Both | Spawn | Terminate | Scope | Loop | Iter | Named
        | Maintain | Signal)


@dataclass
class Alt:
    """One way a task can go: its IR, its result, and whether a data branch was taken."""

    node: Any
    result: Any
    data: bool = False
    notes: list[str] = field(default_factory=list)
    visits: dict[Any, int] | None = None  # a generator path: its loop states, by item index
    # a condition that is true on the tick this way ends (checker.bounds): a snapshot taken
    # at the end satisfies it
    guard: Any = None
    # the task state when this way ends, as ``(value,)`` where the lowering follows it along
    # one thread of the run (checker.lower: nothing else can write it meanwhile); None: not
    # known here (a get_state after it reads any value the run's writers may make)
    state_after: tuple[Any] | None = None


def parts(n: Any) -> tuple[Any, ...]:
    """The IR nodes directly inside ``n``, in order (none for a phase, instant or signal)."""
    if isinstance(n, Seq):
        return n.items
    if isinstance(n, (Race, Both)):
        return n.children
    if isinstance(n, (Scope, Loop, Iter)):
        return (n.body,)
    if isinstance(n, Spawn):
        return (n.node,)
    if isinstance(n, Named):
        return (n.body, *n.handlers)
    if isinstance(n, Maintain):
        return (n.body, *n.restores)
    return ()


def nodes(n: Any, into: Any = lambda x: True) -> Iterator[Any]:
    """``n`` and every node inside it, depth first in order; the parts of a node are
    visited only if ``into(node)``."""
    stack = [n]
    while stack:
        x = stack.pop()
        yield x
        if into(x):
            stack.extend(reversed(parts(x)))


def _with_parts(n: Any, ps: tuple[Any, ...]) -> Any:
    """``n`` with its parts (:func:`parts`) replaced by ``ps``."""
    if isinstance(n, Seq):
        return dataclasses.replace(n, items=ps)
    if isinstance(n, (Race, Both)):
        return dataclasses.replace(n, children=ps)
    if isinstance(n, (Scope, Loop, Iter)):
        return dataclasses.replace(n, body=ps[0])
    if isinstance(n, Spawn):
        return dataclasses.replace(n, node=ps[0])
    if isinstance(n, Named):
        return dataclasses.replace(n, body=ps[0], handlers=ps[1:])
    if isinstance(n, Maintain):
        return dataclasses.replace(n, body=ps[0], restores=ps[1:])
    raise TypeError(f"no parts to replace in {type(n).__name__}")


def distinct_spawns(n: Any) -> Any:
    """``n`` with each of its scope's spawns (:func:`spawns_in`) a distinct object.

    A scope names the spawn that raises by identity (:attr:`Scope.raised_by`), and a task
    lowered once and used twice (a task function called twice) holds one Spawn object twice:
    the scope would take both for the one that raises (soak seed 8072: no run at all)."""
    seen: set[int] = set()

    def go(x: Any) -> Any:
        if isinstance(x, Scope):
            return x  # an inner scope's spawns are its own
        if isinstance(x, Spawn):
            again = id(x) in seen
            seen.add(id(x))
            node = go(x.node)  # a task spawned by a spawned task belongs to this scope too
            return dataclasses.replace(x, node=node) if again or node is not x.node else x
        ps = parts(x)
        new = tuple(go(p) for p in ps)
        return x if all(a is b for a, b in zip(ps, new, strict=True)) else _with_parts(x, new)

    return go(n)


def spawns_in(n: Any) -> list[Spawn]:
    """The spawns that belong to a scope whose body is ``n``: those of spawned tasks too (a
    task spawned by a spawned task runs in the same scope), not those of inner scopes."""
    return [x for x in nodes(n, lambda x: not isinstance(x, Scope)) if isinstance(x, Spawn)]


def ends(n: Any) -> bool:
    """Whether ``n`` can end by itself."""
    if isinstance(n, Phase):
        return n.ends
    if isinstance(n, Instant):
        return True
    if isinstance(n, Seq):
        return not n.cut and all(ends(i) for i in n.items)
    if isinstance(n, Race):
        return ends(n.children[n.winner])
    if isinstance(n, Both):
        return all(ends(c) for c in n.children)
    if isinstance(n, (Spawn, Terminate)):
        return True
    if isinstance(n, Scope):
        return n.raised_by is not None or ends(n.body)
    if isinstance(n, Loop):
        return n.final
    if isinstance(n, (Iter, Signal)):
        return True
    if isinstance(n, Named):
        return n.killed is True or ends(n.body)
    if isinstance(n, Maintain):
        return ends(n.body)
    raise TypeError(n)


def min_ticks(n: Any, spin: bool = False) -> int:
    """A lower bound on the ticks ``n`` takes (for bounded unrolling). With ``spin``, a
    ``receive`` counts a tick: one that ends at once takes a message sent on an earlier tick,
    and there are finitely many, so only a round with no tick *and* no receive can repeat
    within one tick for ever."""
    if isinstance(n, Phase):
        return max(n.lo, 1) if spin and n.topic is not None else n.lo
    if isinstance(n, Instant):
        return 0
    if isinstance(n, Seq):
        return sum(min_ticks(i, spin) for i in n.items)
    if isinstance(n, Race):
        return min_ticks(n.children[n.winner], spin)
    if isinstance(n, Both):
        return max((min_ticks(c, spin) for c in n.children), default=0)
    if isinstance(n, (Spawn, Terminate)):
        return 0
    if isinstance(n, Scope):
        return 0 if n.raised_by is not None else min_ticks(n.body, spin)
    if isinstance(n, Named):
        return 0 if n.killed else min_ticks(n.body, spin)
    if isinstance(n, (Loop, Iter, Maintain)):
        return min_ticks(n.body, spin)
    if isinstance(n, Signal):
        return 0
    raise TypeError(n)
