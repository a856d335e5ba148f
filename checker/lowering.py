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

from collections import OrderedDict
from dataclasses import dataclass

from checker.encode import Encoding, encode
from checker.ir import Alt, Named, Spawn, Terminate, nodes
from checker.lower import LowerCtx, Unsupported, lower
from frob_spec.properties import AtMost, Spec
from frob_spec.task import Task

__all__ = ["Lowered", "lowered", "alternatives", "automaton", "external_messages", "forget"]

KEEP = 16
"""Specs whose lowering is kept at a time (a campaign works on one spec at a time)."""


@dataclass(frozen=True)
class Lowered:
    """A spec's alternatives and what the lowering noticed (``ctx.notes``: warnings, time
    limits), and their encodings, one per alternative."""

    alts: list[Alt]
    ctx: LowerCtx
    encodings: list[Encoding]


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
    encs = [encode(a, i, list(spec.assumptions), dt, external_messages(spec))
            for i, a in enumerate(alts)]
    return Lowered(alts, ctx, encs)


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
    and names are finitely many). The task state is None until a set_state is found."""
    never = frozenset(a.event for a in spec.assumptions if isinstance(a, AtMost) and a.times == 0)
    bounded = frozenset(a.event for a in spec.assumptions
                        if isinstance(a, AtMost) and a.times > 0) - never
    top = Task("scope", (spec.task,), None, spec.task.loc)
    terminable: frozenset[str] = frozenset()
    names: frozenset[str] = frozenset()
    written = False  # a set_state anywhere in the run (until one is found: get_state is None)
    while True:
        ctx = LowerCtx(dt, env_never=never, env_bounded=bounded, terminable=terminable,
                       task_names=names, state_written=written)
        if max_paths is not None:
            ctx.max_paths = max_paths
        try:
            alts = lower(top, ctx)
        except Unsupported:
            if written or not ctx.notes.get("state_written"):
                raise
            written = True  # it may have read None where a set_state came first: again
            continue
        found = frozenset(x.name for a in alts for x in nodes(a.node) if isinstance(x, Terminate))
        tasks = frozenset(x.name for a in alts for x in nodes(a.node)
                          if isinstance(x, (Spawn, Named)))
        wrote = bool(ctx.notes.get("state_written"))
        if found <= terminable and tasks <= names and wrote <= written:
            return alts, ctx
        terminable |= found
        names |= tasks
        written = written or wrote


def automaton(spec: Spec, dt: float) -> tuple[list[Encoding], LowerCtx]:
    """The encodings of :func:`lowered` and its context (what ``check`` works on)."""
    low = lowered(spec, dt)
    return low.encodings, low.ctx


def forget() -> None:
    """Drop every kept lowering: the next request lowers afresh."""
    _KEPT.clear()
