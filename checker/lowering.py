"""A spec as the checker sees it: lowered (and encoded) the one way every command does.

``check`` proves properties of this automaton, ``explain`` and ``graph`` show it, the
fingerprint hashes it and the cross-check lays runs on it, so all of them must get the
same one: the spec's task run as a scope (tasks it spawns end with it), with the events
the assumptions say never occur (``at_most(e, 0)``) lowered as never occurring, and
messages from outside when the robot has ``Messages``.

Lowering replays the spec's task generators and is the costly part, so a result is kept
for the process's life, by spec object and tick (the spec is kept with it, so its id is
not reused while the entry lives): one ``frob-check run`` lowers its spec once for the
fingerprint, the check and the cross-check together. :func:`forget` drops what is kept
(after the lowering code itself was changed, as tests that mutate it do).
"""

from __future__ import annotations

import functools
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

from checker import task_state
from checker.encode import Encoding, encode
from checker.ir import Alt, Named, Signal, Spawn, Terminate, nodes
from checker.lower import (
    LowerCtx,
    Unsupported,
    WriterFailsHere,
    heard_topics,
    lower,
    untracked,
)
from frob_spec.properties import AtMost, Spec
from frob_spec.task import Task

__all__ = ["Lowered", "lowered", "alternatives", "automaton", "external_messages", "forget"]

KEEP = 16
"""Specs whose lowering is kept at a time (a campaign works on one spec at a time)."""

MAX_STATE_PASSES = 16
"""Passes of the lowering in which the task state's values may grow; past them the state is
not tracked (a get_state reads any value)."""


@dataclass(frozen=True)
class Lowered:
    """A spec's alternatives and what the lowering noticed (``ctx.notes``: warnings, time
    limits), and their encodings, one per alternative: made when first asked for (the
    fingerprint reads the alternatives only, and a spec of many ways takes long to encode)."""

    alts: list[Alt]
    ctx: LowerCtx
    spec: Spec
    dt: float

    @functools.cached_property
    def encodings(self) -> list[Encoding]:
        return [encode(a, i, list(self.spec.assumptions), self.dt, external_messages(self.spec))
                for i, a in enumerate(self.alts)]


_KEPT: OrderedDict[tuple[int, float], tuple[Spec, Lowered | BaseException]] = OrderedDict()


def external_messages(spec: Spec) -> bool:
    """Whether messages may come from outside the task (its robot has ``Messages``)."""
    return spec.robot is not None and spec.robot.has("Messages")


def lowered(spec: Spec, dt: float) -> Lowered:
    """``spec`` lowered and encoded at tick ``dt``, as every command lowers it.

    Raises :class:`~checker.lower.Unsupported` (or its :class:`~checker.lower.Timelock`),
    or the spec's own error, the same every time it is asked.
    """
    key = (id(spec), float(dt))
    hit = _KEPT.get(key)
    if hit is None or hit[0] is not spec:
        got: Lowered | BaseException
        try:
            got = _lower(spec, dt)
        except Exception as e:  # kept too: a spec that cannot be lowered is not tried again
            got = e
        _KEPT[key] = hit = (spec, got)
        while len(_KEPT) > KEEP:
            _KEPT.popitem(last=False)
    _KEPT.move_to_end(key)
    if isinstance(hit[1], BaseException):
        raise hit[1]
    return hit[1]


def _lower(spec: Spec, dt: float) -> Lowered:
    alts, ctx = _alternatives(spec, dt)
    return Lowered(alts, ctx, spec, dt)


def alternatives(spec: Spec, dt: float, max_paths: int | None = None
                 ) -> tuple[list[Alt], LowerCtx]:
    """The spec's alternatives, lowered as every command lowers them (not kept), with at most
    ``max_paths`` ways (:class:`~checker.lower.Unsupported` past it) if given."""
    return _alternatives(spec, dt, max_paths)


def _alternatives(spec: Spec, dt: float, max_paths: int | None = None
                  ) -> tuple[list[Alt], LowerCtx]:
    """The alternatives. A named task that some ``terminate`` of its name may end is lowered
    with that way too, and a terminate, interrupt or resume of a name the checker does not
    track may address any spawned or named task; the terminates and the tasks are found by
    lowering, so it is lowered again until no new name turns up (each pass only adds ways,
    and names are finitely many). The task state is None until a set_state is found; then
    it holds the values its writers make (checker.task_state), found pass by pass until
    they settle, or any value where it cannot be tracked."""
    never = frozenset(a.event for a in spec.assumptions if isinstance(a, AtMost) and a.times == 0)
    bounded = frozenset(a.event for a in spec.assumptions
                        if isinstance(a, AtMost) and a.times > 0) - never
    top = Task("scope", (spec.task,), None, spec.task.loc)
    terminable: frozenset[str] = frozenset()
    names: frozenset[str] = frozenset()
    written = False  # a set_state anywhere in the run (until one is found: get_state is None)
    # the values the task state may hold, as far as the passes so far found (task_state);
    # None once it cannot be tracked: get_state then reads a stand-in for any value
    states: tuple[Any, ...] | None = ()
    growths = 0  # passes the state's values grew in: bounded, then it is not tracked
    # the topics a receive or message event listens on (None: any may be heard); none until
    # a pass finds one that a loop's quiet send was taken not to be heard on
    heard: frozenset[str] | None = frozenset()
    # the names an interrupt or resume addresses (None until a pass found them): a named
    # task none addresses is followed as its body (the task state through it, exactly)
    signalled: frozenset[str] | None = None
    # whether the state is followed exactly where the run has one thread (LowerCtx.state_now):
    # until a pass that follows it cannot be lowered (a counter in the state that never
    # comes back, more ways than allowed); then it is lowered as before
    follow = True
    while True:
        ctx = LowerCtx(dt, env_never=never, env_bounded=bounded, terminable=terminable,
                       task_names=names, state_written=written, states=states, heard=heard,
                       # the state followed from the run's start (None there), while it
                       # is tracked: not once a task changed what it read in place
                       state_now=(None,) if follow and states is not None else None,
                       signalled=signalled)
        if max_paths is not None:
            ctx.max_paths = max_paths
        changed = task_state.mutations()
        try:
            alts = lower(top, ctx)
        except (_WriterFails, WriterFailsHere):
            raise  # a set_state's function raises on a value the state holds there
        except Unsupported:
            if states is not None and task_state.mutations() != changed:
                states = None  # a task changed what it read of the state in place
                continue
            if ctx.notes.get("state_written"):
                # the writers it met before it stopped may tell the values it read wrongly
                grown = _grown_states(states, ctx)
                if grown is not None and grown is not states:
                    written, states = True, grown
                    continue
            if follow and states is not None:
                follow = False  # the state followed exactly may keep changing: as before
                continue
            if states:  # tracking the state costs ways: lower as if it were not tracked
                states = None
                continue
            if written or not ctx.notes.get("state_written"):
                raise
            written = True  # it may have read None where a set_state came first: again
            continue
        found = frozenset(x.name for a in alts for x in nodes(a.node) if isinstance(x, Terminate))
        tasks = frozenset(x.name for a in alts for x in nodes(a.node)
                          if isinstance(x, (Spawn, Named)))
        wrote = bool(ctx.notes.get("state_written"))
        if states is not None and task_state.mutations() != changed:
            states = None  # a task changed what it read of the state in place
            continue
        grown = _grown_states(states, ctx)
        listened = heard_topics(alts)
        quiet = frozenset(ctx.notes.get("quiet_topics", ()))
        if quiet and heard is not None and (listened is None or quiet & listened):
            # a loop sent for ever on a topic that was taken as unheard, and is heard
            heard = None if listened is None else heard | (quiet & listened)
            continue
        sig = frozenset(x.name for a in alts for x in nodes(a.node) if isinstance(x, Signal))
        # (only a run that writes the state has anything to follow through named tasks)
        sig_new = wrote and (signalled is None or not sig <= signalled)
        if found <= terminable and tasks <= names and wrote <= written and grown is states \
                and not sig_new:
            return alts, ctx
        if sig_new:
            signalled = sig | (signalled or frozenset())  # grows: names are finitely many
        terminable |= found
        names |= tasks
        written = written or wrote
        if grown is not states:
            growths += 1
        states = grown if growths <= MAX_STATE_PASSES else None


class _WriterFails(Unsupported):
    """A ``set_state``'s function raises on a value the state may hold (the spec's
    properties are UNKNOWN: a run may stop with the error)."""


def _grown_states(states: tuple[Any, ...] | None, ctx: LowerCtx) -> tuple[Any, ...] | None:
    """The state's values once the writers of this pass are applied to ``states`` (the same
    tuple if nothing new turned up; None if the state cannot be tracked)."""
    if states is None:
        return None
    writers = ctx.notes.get("state_writers", [])
    if not writers:
        return states
    try:
        got = task_state.closure(states, writers, lambda none_free: untracked(
            ctx, None, "a part of the task state, widened", True, none_free))
    except task_state.Untrackable:
        return None
    except task_state.WriterFails as e:  # final: not tracking it would not make it hold
        raise _WriterFails(e.message, e.loc, "a run stops with the error there; make the "
                           "function take every value the state may hold (None first)") from e
    same = [task_state.shape(v) for v in got] == [task_state.shape(v) for v in states]
    return states if same else tuple(got)


def automaton(spec: Spec, dt: float) -> tuple[list[Encoding], LowerCtx]:
    """The encodings of :func:`lowered` and its context (what ``check`` works on)."""
    low = lowered(spec, dt)
    return low.encodings, low.ctx


def forget() -> None:
    """Drop every kept lowering: the next request lowers afresh."""
    _KEPT.clear()
