"""Trusting a stored verdict: it must belong to its spec's property, as ``check`` sees it now.

``verify-proofs``, the verdict cache and ``replay`` read verdicts from disk, where anyone
can write them. None is taken at its word:

* a **certificate** (a PROVEN) is trusted only when the obligation that ``check`` states
  for that property, rebuilt from the spec as ``check`` lowers it
  (:func:`checker.check.obligations`), is exactly its text; when some run satisfies the
  contracts and assumptions (``check`` calls a proof of a vacuous spec UNKNOWN); and
  when a fresh z3, and cvc5 where it is installed, answer unsat (:func:`recheck_both`);
* a **counterexample** (a VIOLATED) is trusted only when its header names a property of
  the spec with that property's kind (a deadline's tick is the deadline's own tick) and
  its own trace shows that property broken at that tick (:func:`refutation_problem`).

A stored UNKNOWN carries no evidence to match; the cache checks its property afresh
(:mod:`checker.cache`).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import z3

from checker.certificate import recheck
from checker.check import checked_properties, obligations
from checker.ir import Phase
from checker.lower import Timelock
from checker.lowering import automaton
from checker.obligation import Obligation, deadline_tick
from frob_spec.errors import FrobError
from frob_spec.properties import Deadline, Spec

__all__ = ["Rebuilt", "Rechecked", "recheck_both", "refutation_problem"]


class Rebuilt:
    """The obligations ``check`` states for one spec's properties, rebuilt from the spec
    once (lowering and encoding are cheap next to solving)."""

    def __init__(self, spec: Spec, dt: float) -> None:
        self.spec, self.dt = spec, dt
        self.error: str | None = None
        self.obligations: dict[tuple[str, str], Obligation] = {}
        try:
            self.obligations = obligations(spec, dt)
        except FrobError as e:  # refused or not lowered: check proves nothing of it
            self.error = e.render()
        self._texts: dict[tuple[str, str], str] = {}
        self._vacuity: str | None = None
        self._vacuity_known = False

    def text(self, name: str, kind: str) -> str | None:
        """The certificate ``check`` writes for the property, or None if it proves none."""
        ob = self.obligations.get((name, kind))
        if ob is None:
            return None
        if (name, kind) not in self._texts:
            self._texts[name, kind] = ob.text()
        return self._texts[name, kind]

    def mismatch(self, name: str, kind: str, text: str) -> str | None:
        """Why ``text`` is not the certificate of the property ``name`` (None: it is)."""
        if self.error is not None:
            return f"check proves nothing of {self.spec.name!r}: {self.error}"
        kinds = {n: k for n, k, _ in checked_properties(self.spec)}
        if name not in kinds:
            return (f"{self.spec.name!r} has no property {name!r} (its properties: "
                    f"{', '.join(repr(n) for n in kinds)})")
        if kinds[name] != kind:
            return f"{name!r} is a {kinds[name]} property of {self.spec.name!r}, not a {kind} one"
        want = self.text(name, kind)
        if want is None:
            return f"check proves no {kind} property: {name!r} has no certificate"
        if text != want:
            return (f"it is not the obligation check states for {name!r} (rebuilt from the "
                    f"spec as check lowers it, they differ {_first_difference(text, want)})")
        return None

    def vacuity(self, timeout_s: float) -> str | None:
        """Why a proof of this spec says nothing (no run satisfies the contracts and
        assumptions, or that could not be shown), as ``check`` says it; None: not vacuous."""
        if self._vacuity_known:
            return self._vacuity
        if not self.obligations:
            return None  # nothing to prove: mismatch says why
        ob = next(iter(self.obligations.values()))
        ctx = z3.Context()
        s = z3.SimpleSolver(ctx=ctx)
        s.set("timeout", max(1, int(timeout_s * 1000)))
        s.add(ob.any_run().translate(ctx))
        r = s.check()
        if r == z3.unsat:
            self._vacuity = ("vacuous: the contracts and assumptions allow no run at all, so "
                             "check proves nothing here (its verdict is UNKNOWN)")
        elif r != z3.sat:
            self._vacuity = ("the solver could not show that any run satisfies the contracts "
                             "and assumptions, so the proof may be vacuous")
        self._vacuity_known = r != z3.unknown  # an undecided one may be decided next time
        return self._vacuity

    def problems(self, name: str, kind: str, text: str, timeout_s: float) -> list[str]:
        """Everything that keeps ``text`` from being trusted as the property's certificate
        before it is solved: not the rebuilt obligation, or a vacuous spec."""
        why = self.mismatch(name, kind, text)
        if why is not None:
            return [why]
        vac = self.vacuity(timeout_s)
        return [] if vac is None else [vac]


@dataclass(frozen=True)
class Rechecked:
    """What z3 and cvc5 said of a certificate, and how long each took."""

    z3_ok: bool
    z3_said: str
    z3_seconds: float
    cvc5_ok: bool
    cvc5_said: str  # "not asked" / "not installed" when it was not run
    cvc5_seconds: float

    @property
    def ok(self) -> bool:
        return self.z3_ok and self.cvc5_ok

    def problems(self) -> list[str]:
        return ([] if self.z3_ok else [f"z3: {self.z3_said}"]) + \
            ([] if self.cvc5_ok else [f"cvc5: {self.cvc5_said}"])


def recheck_both(text: str, timeout_s: float, cvc5: bool = True, name: str = "certificate"
                 ) -> Rechecked:
    """Re-check a certificate with a fresh z3 and, with ``cvc5`` and where it is installed,
    with cvc5 (an independent solver); a text that states no obligation fails both."""
    from checker.cvc5_recheck import available, recheck_cvc5
    from checker.obligation import stated

    t0 = time.perf_counter()
    ok, said = recheck(text, timeout_s)
    t1 = time.perf_counter()
    if not cvc5:
        return Rechecked(ok, said, t1 - t0, True, "not asked", 0.0)
    if not available():
        return Rechecked(ok, said, t1 - t0, True, "not installed", 0.0)
    why = stated(text)
    if why is not None:
        good, c_said = False, f"the certificate states no obligation: {why}"
    else:
        good, c_said = recheck_cvc5(text, timeout_s, name)
    return Rechecked(ok, said, t1 - t0, good, c_said, time.perf_counter() - t1)


def refutation_problem(spec: Spec, refutes: Mapping[str, Any],
                       ticks: Sequence[Mapping[str, Any]], dt: float) -> str | None:
    """Why a counterexample (its header's ``counterexample`` field ``refutes`` and its
    tick records) is not one of ``spec``'s property, as ``check`` refutes it (None: it is).

    The property must be the spec's, with its kind; a deadline's tick must be the
    deadline's own (its seconds in ticks, as ``check`` counts them); and the trace must
    show that property broken on that tick: a conflict, the monitor's violation, the
    task still running, a wait that the lowering says can block, or (a timelock) a loop
    the lowering finds takes no time.
    """
    name, kind, tick = refutes.get("property"), refutes.get("kind"), refutes.get("tick")
    props = {n: (k, loc) for n, k, loc in checked_properties(spec)}
    if name not in props:
        return (f"it refutes {name!r}, which is not a property of {spec.name!r} (its "
                f"properties: {', '.join(repr(n) for n in props)})")
    if props[name][0] != kind:
        return (f"it says {name!r} is a {kind} property; in {spec.name!r} it is a "
                f"{props[name][0]} one")
    if kind == "timelock":
        try:
            automaton(spec, dt)
        except Timelock:
            return None
        except FrobError as e:
            return f"check cannot lower {spec.name!r} ({e.message}), so it refutes nothing"
        return (f"the lowering of {spec.name!r} finds no loop that takes no time: check does "
                "not refute 'no timelock'")
    if not isinstance(tick, int) or not 0 <= tick < len(ticks):
        return f"its tick {tick!r} is not a tick of its trace"
    rec = ticks[tick]
    if kind == "deadline":
        p = {q.name: q for q in spec.properties}[name]
        assert isinstance(p, Deadline)
        n = deadline_tick(p.seconds, dt)
        if tick != n:
            return (f"its tick {tick} is not the deadline of {name!r}: {p.seconds:g} s is tick "
                    f"{n} at dt = {dt:g} s")
        if rec.get("status") != "running":
            return f"its trace is not running at the deadline's tick {tick}"
        return None
    if kind == "conflict":
        return None if rec.get("conflicts") else f"its trace shows no conflict at its tick {tick}"
    if kind in ("always", "never"):
        return None if name in rec.get("violations", ()) else (
            f"its trace does not show {name!r} broken at its tick {tick}")
    return _deadlock_problem(spec, refutes, rec, dt)


def _deadlock_problem(spec: Spec, refutes: Mapping[str, Any], rec: Mapping[str, Any],
                      dt: float) -> str | None:
    """A deadlock's wait must be one the lowering says can block, active at the tick."""
    try:
        encs, _ = automaton(spec, dt)
    except FrobError as err:
        return f"check cannot lower {spec.name!r} ({err.message}), so it refutes nothing"
    what = str(refutes.get("what", ""))
    active = {(str(a.get("task")), a.get("line")) for a in rec.get("active", ())}
    for enc in encs:
        for a in enc.actives:
            p = a.item
            if isinstance(p, Phase) and p.blocked is not None and \
                    f"{p.name} (line {p.loc.line})" in what and (p.name, p.loc.line) in active:
                return None
    return (f"it names no wait that the lowering of {spec.name!r} says can block, active at "
            f"its tick {refutes.get('tick')} ({what!r})")


def _first_difference(a: str, b: str) -> str:
    la, lb = a.split("\n"), b.split("\n")
    for i, (x, y) in enumerate(zip(la, lb, strict=False), 1):
        if x != y:
            return f"from line {i}: {x[:60]!r} instead of {y[:60]!r}"
    return f"in length: {len(la)} lines instead of {len(lb)}"
