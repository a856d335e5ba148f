"""Encodings broken on purpose, to measure the harness: each mutant is a context manager
that patches the lowering or the encoding while it is open, and :func:`kill` looks for the
first soak seed on which the harness reports something the mutant gives and the real
checker does not (a wrong verdict, or a run that is not in the automaton).

Three mutants are the textbook slips (a window off by one tick, a race's cut dropped, a
receive decoupled from its send); the numbered ones put back the classes of wrong PROVEN
this harness was built against (the five of its issue, five found since, and one added with
the code it guards), so that it must find each again without being pointed at it.
``tests/checker/test_harness_mutants.py`` holds the ones killed within a test's budget;
``bench/bench_mutants.py`` gives every one a larger budget and reports the seed that kills
it.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import AbstractContextManager, contextmanager
from typing import Any
from unittest import mock

import checker.lower as lowering
from checker.crosscheck import forget
from checker.difftest.grammar import RandomChooser, SpecTerm
from checker.difftest.oracle import Judgement, judge
from checker.difftest.shrink import shrink
from checker.difftest.soak import spec_of
from checker.encode import _Encoder
from checker.ir import Race

__all__ = ["MUTANTS", "Kill", "kill", "judge_seed", "smallest"]


@contextmanager
def _off_by_one() -> Iterator[None]:
    """Every phase window a tick early: ``[lo - 1, hi - 1]``."""
    real = _Encoder.phase

    def phase(self: Any, p: Any, s: Any, cuts: Any, branch: Any) -> Any:
        lo = max(1, p.lo - 1)
        hi = None if p.hi is None else max(lo, p.hi - 1)
        return real(self, dataclasses.replace(p, lo=lo, hi=hi), s, cuts, branch)

    with mock.patch.object(_Encoder, "phase", phase):
        yield


@contextmanager
def _no_race_cut() -> Iterator[None]:
    """A race's losers are not cut at its end: they run on to their own end."""
    real = _Encoder.walk

    def walk(self: Any, n: Any, s: Any, cuts: Any, branch: Any) -> Any:
        if not isinstance(n, Race) or n.winner < 0:
            return real(self, n, s, cuts, branch)
        self.par += 1
        pid = self.par
        end = self.var("race_end")
        ends = [self.walk(c, s, cuts, (*branch, (pid, i))) for i, c in enumerate(n.children)]
        self.add(end == ends[n.winner])
        self.enc.winners.append(n.children[n.winner])
        for i, e in enumerate(ends):
            if i != n.winner and e is not None and n.ordered:
                self.add(e > end if i < n.winner else e >= end)
        return end

    with mock.patch.object(_Encoder, "walk", walk):
        yield


def _op(name: str, change: Callable[[list[Any]], list[Any]]) -> Callable[[], Any]:
    """A mutant that changes what the lowering's handler for ``name`` returns."""

    @contextmanager
    def mutant() -> Iterator[None]:
        real = lowering._OPS[name]
        with mock.patch.dict(lowering._OPS, {name: lambda t, ctx: change(real(t, ctx))}):
            yield

    return mutant


def _each_source(change: Callable[[Any], Any]) -> Callable[[], Any]:
    """A mutant that changes every way an event can end a wait."""

    @contextmanager
    def mutant() -> Iterator[None]:
        real = lowering._sources
        with mock.patch.object(lowering, "_sources",
                               lambda e, ctx: [change(s) for s in real(e, ctx)]):
            yield

    return mutant


def _node(**changes: Any) -> Callable[[Any], Any]:
    return lambda a: dataclasses.replace(a, node=dataclasses.replace(a.node, **changes))


@contextmanager
def _forever_all_ways() -> Iterator[None]:
    """(5) ``forever(t)`` is a timelock only when *every* way of ``t`` takes no time."""

    def forever(t: Any, ctx: Any) -> Any:
        body = lowering.lower(t.args[0], ctx.within(None))
        if all(lowering.ends(a.node) and lowering.min_ticks(a.node, spin=True) == 0
               for a in body):
            raise lowering.Timelock("forever(...) of a task that takes no time", t.loc, "")
        if ctx.horizon is None:
            return lowering._summary(t, body, ctx)
        return lowering._loop(t, ctx, None)

    with mock.patch.dict(lowering._OPS, {"forever": forever}):
        yield


@contextmanager
def _name_as_text() -> Iterator[None]:
    """(6) A task name or topic read from data is taken as the stand-in's text."""
    from checker.ir import Signal, Terminate

    def signal(kind: str) -> Callable[[Any, Any], Any]:
        return lambda t, ctx: [lowering.Alt(Signal(kind, str(t.data), t.loc), None)]

    ops = {"terminate": lambda t, ctx: [lowering.Alt(Terminate(str(t.data), t.loc), None)],
           "interrupt": signal("interrupt"), "resume": signal("resume")}
    with mock.patch.dict(lowering._OPS, ops), \
            mock.patch.object(lowering, "_known_name", lambda loc, name, what: str(name)):
        yield


@contextmanager
def _stand_in_read_as_value() -> Iterator[None]:
    """(8) The user's code reads a stand-in's class or text (``isinstance``, ``str``, an
    f-string, ``type() is``) and gets the placeholder's, as no real value would give."""
    import frob_spec.explore as explore

    with mock.patch.object(explore, "_asked_by_user", lambda frame, depth=32: False), \
            mock.patch.object(lowering, "_asks_identity", lambda fn, depth=3: False):
        yield


@contextmanager
def _names_unchecked() -> Iterator[None]:
    """(9) Two tasks of one name at once are not a case of any property (the evaluator
    stops such a run with an error)."""
    import checker.encode as encoding

    with mock.patch.object(encoding, "_clashes", lambda uses, nested: []):
        yield


@contextmanager
def _state_without_the_yield() -> Iterator[None]:
    """(10) A generator's loop state is its code position and locals at the pause, without
    the task it yields: ``yield t if xs.pop() else u`` leaves the locals of round 1 in
    round 2 too, and round 2's other task is never lowered."""
    def key(gen: Any, keep: list[Any], y: Any) -> Any:
        return lowering.state_key(gen, lambda v: lowering._freeze(v, keep))

    with mock.patch.object(lowering, "_state_key", key):
        yield


@contextmanager
def _state_followed_into_branches() -> Iterator[None]:
    """(11) The task state is followed exactly into parallel branches and cut-off tasks, as
    if each ran alone: a read in one branch takes the value the state had when the branches
    began, and misses what the other branch wrote meanwhile."""
    with mock.patch.object(lowering, "_state_inside", lambda op, now: now):
        yield


MUTANTS: dict[str, Callable[[], AbstractContextManager[None]]] = {
    "a phase window off by one tick": _off_by_one,
    "a race's cut dropped": _no_race_cut,
    # a receive ends whenever, whoever sent what
    "a receive decoupled from its send": _op(
        "receive", lambda alts: [_node(topic=None)(a) for a in alts if a.node.ends]),
    # (1) a terminate of a named task does not end it: its body runs on
    "(1) a terminate does not end a named task": _op(
        "named", lambda alts: [_node(killed=None)(a) for a in alts if not a.node.killed]),
    # (2) a message already waiting is taken a tick after the receive starts
    "(2) a waiting message taken a tick late": _op(
        "receive", lambda alts: [dataclasses.replace(a, node=dataclasses.replace(
            a.node, lo=max(1, a.node.lo))) for a in alts]),
    # (3) wait(message(topic)) is a free event, tied to no send
    "(3) a wait for a message tied to no send": _each_source(
        lambda s: dataclasses.replace(s, listens=())),
    # (4) an assumption on an event bounds a wait on a filtered (or once) form of it
    "(4) an assumption kept through a filter": _each_source(
        lambda s: dataclasses.replace(s, exact=True)),
    "(5) forever refused only if every way takes no time": _forever_all_ways,
    "(6) a name or topic read from data taken as its text": _name_as_text,
    # (7) a condition on the run's own state (a status, db) left to the environment
    "(7) a condition no environment drives taken to hold some time": _each_source(
        lambda s: dataclasses.replace(s, driven=True)),
    "(8) a stand-in's class or text read as a value": _stand_in_read_as_value,
    "(9) two tasks of one name at once not stated": _names_unchecked,
    "(10) a loop's state without the task it yields": _state_without_the_yield,
    "(11) the task state followed into parallel branches": _state_followed_into_branches,
}


def judge_seed(seed: int, term: SpecTerm | None = None) -> Judgement:
    """Soak seed ``seed`` (or ``term`` with the seed's environments) judged as the soak
    judges it, at a test's budget."""
    return judge(spec_of(seed) if term is None else term, env_chooser=RandomChooser(f"env:{seed}"),
                 inside_runs=2, outside_runs=1, timeout=2.0)


@dataclasses.dataclass(frozen=True)
class Kill:
    """Where a mutant died (``seed`` None: it survived ``tried`` seeds)."""

    mutant: str
    seed: int | None
    tried: int
    seconds: float
    found: tuple[str, ...] = ()


def kill(name: str, seeds: Iterable[int], frozen: Mapping[int, SpecTerm] | None = None) -> Kill:
    """The first of ``seeds`` on which mutant ``name`` gives a finding the real checker does
    not (lowerings are kept per spec, so each side is lowered afresh); a seed in ``frozen``
    is judged on the spec given there, not on its draw."""
    start = time.perf_counter()
    tried = 0
    for seed in seeds:
        tried += 1
        with MUTANTS[name]():
            forget()
            mutant = judge_seed(seed, (frozen or {}).get(seed))
        forget()
        if not mutant.findings:
            continue
        real = judge_seed(seed, (frozen or {}).get(seed))
        fresh = {f.signature() for f in mutant.findings} - {f.signature() for f in
                                                              real.findings}
        if fresh:
            return Kill(name, seed, tried, time.perf_counter() - start, tuple(sorted(fresh)))
    return Kill(name, None, tried, time.perf_counter() - start)


def smallest(k: Kill, budget: float = 60.0, term: SpecTerm | None = None) -> SpecTerm:
    """The spec of ``k``'s seed (or ``term``, the spec it was killed on) shrunk (within
    ``budget`` seconds) to a small one on which the mutant still gives one of the findings
    that killed it and the real checker does not: the minimal spec the harness finds for
    that class."""
    assert k.seed is not None
    start = spec_of(k.seed) if term is None else term
    env = RandomChooser(f"env:{k.seed}")
    envs = judge(start, env_chooser=env, inside_runs=2, outside_runs=1,
                 timeout=2.0).envs

    def findings(t: SpecTerm) -> set[str]:
        forget()
        return {f.signature() for f in judge(t, envs=envs, timeout=2.0).findings}

    def fails(t: SpecTerm) -> bool:
        with MUTANTS[k.mutant]():
            got = findings(t) & set(k.found)
        return bool(got) and not got <= findings(t)

    try:
        return shrink(start, fails, budget=budget)
    finally:
        forget()
