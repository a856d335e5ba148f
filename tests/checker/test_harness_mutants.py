"""The differential harness kills wrong encodings: each mutant below breaks the encoding on
purpose, and within a fixed budget of soak seeds the harness finds a spec on which the
mutant gives a wrong verdict or a run that is not in the automaton, while the real
encoding gives none there."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import pytest
import z3

import checker.lower as lowering
from checker.crosscheck import forget
from checker.difftest.grammar import RandomChooser
from checker.difftest.oracle import Judgement, judge
from checker.difftest.soak import spec_of
from checker.encode import _Encoder
from checker.ir import Race

BUDGET = range(60)  # soak seeds tried, in order, until the mutant is killed


def _judge(seed: int) -> Judgement:
    return judge(spec_of(seed), env_chooser=RandomChooser(f"env:{seed}"), inside_runs=2,
                 outside_runs=1, timeout=2.0)


@contextmanager
def _off_by_one(mp: pytest.MonkeyPatch) -> Iterator[None]:
    """(a) Every phase window a tick early: ``[lo - 1, hi - 1]``."""
    real = _Encoder.phase

    def phase(self: Any, p: Any, s: Any, cuts: Any, branch: Any) -> Any:
        lo = max(1, p.lo - 1)
        hi = None if p.hi is None else max(lo, p.hi - 1)
        return real(self, dataclasses.replace(p, lo=lo, hi=hi), s, cuts, branch)

    mp.setattr(_Encoder, "phase", phase)
    yield


@contextmanager
def _no_race_cut(mp: pytest.MonkeyPatch) -> Iterator[None]:
    """(b) A race's losers are not cut at its end: they run on to their own end."""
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

    mp.setattr(_Encoder, "walk", walk)
    yield


@contextmanager
def _free_receive(mp: pytest.MonkeyPatch) -> Iterator[None]:
    """(c) A receive decoupled from its send: it ends whenever, whoever sent what."""
    real = lowering._OPS["receive"]

    def receive(t: Any, ctx: Any) -> Any:
        return [dataclasses.replace(a, node=dataclasses.replace(a.node, topic=None))
                for a in real(t, ctx) if a.node.ends]

    mp.setitem(lowering._OPS, "receive", receive)
    yield


MUTANTS: dict[str, Callable[[pytest.MonkeyPatch], Any]] = {
    "a phase window off by one tick": _off_by_one,
    "a race's cut dropped": _no_race_cut,
    "a receive decoupled from its send": _free_receive,
}


@pytest.mark.parametrize("name", list(MUTANTS))
def test_the_harness_kills_the_mutant(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    for seed in BUDGET:
        with monkeypatch.context() as mp, MUTANTS[name](mp):
            forget()
            mutant = _judge(seed)
        forget()
        if not mutant.findings:
            continue
        real = _judge(seed)
        fresh = {f.signature() for f in mutant.findings} - {f.signature() for f in
                                                              real.findings}
        if fresh:  # a wrong verdict or a non-member run that only the mutant has
            print(f"killed on seed {seed}: {sorted(fresh)}")
            return
    pytest.fail(f"the mutant '{name}' survived {len(BUDGET)} seeds")


def test_the_mutants_change_the_encoding() -> None:
    # each mutant really changes what the checker sees (else surviving it proves nothing)
    from checker.lowering import automaton, forget
    from frob_spec import after, lift_t, race, receive, spec, wait
    from frob_spec.capabilities import WHEELS
    from frob_spec.controller import Controller

    wheels = Controller({WHEELS: (0.1, 0.1)})
    s = spec(race(lift_t(wheels).till(after(0.05)), wait(after(0.03))).then(
        lambda _: receive("t")), name="probe")

    def formulas() -> str:
        forget()  # lowerings are kept per spec: a mutant must be lowered afresh
        encs, _ = automaton(s, 0.01)
        return "\n".join(str(z3.simplify(e.formula())) for e in encs)

    base = formulas()
    for name, mutant in MUTANTS.items():
        with pytest.MonkeyPatch.context() as mp, mutant(mp):
            assert formulas() != base, name
