"""Checking a spec: lower it, encode each property, solve, certify or confirm.

Properties checked now: effector-conflict freedom, deadlock freedom (no reached
wait that can never end), timelock freedom (time always advances), and every
declared deadline (with the worst-case duration computed by Z3 optimisation). Each ends PROVEN
only with a certificate that a fresh solver re-checked, VIOLATED only with a
counterexample the reference semantics reproduced, and otherwise UNKNOWN with
the reason. Declared properties of other kinds are reported UNKNOWN ("not
checked yet"), never dropped.
"""

from __future__ import annotations

import itertools
import json
import os
import re
import time
from collections.abc import Collection
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import z3

from checker import obligation
from checker.certificate import recheck
from checker.encode import NEVER, Encoding, executed, overlap
from checker.ir import Phase
from checker.lower import Timelock, Unsupported
from checker.lowering import automaton, external_messages
from checker.obligation import Obligation
from checker.result import Note, Result, SpecCheck, failed
from checker.solver_limit import interrupt_after
from checker.witness import Replay, replay, write_counterexample
from frob_spec.atomic import write_atomically
from frob_spec.errors import FrobError, InstantaneousLoopError, SpecError
from frob_spec.evaluator import Evaluator, Step
from frob_spec.limits import StageTimeout, dt_problem, time_limit
from frob_spec.properties import (
    Always,
    Deadline,
    Never,
    Spec,
    first_broken,
)
from frob_spec.source import SourceLoc
from frob_spec.ticks import last_tick_at_or_before
from frob_spec.validation import validate_spec

__all__ = ["CheckOptions", "check", "check_spec", "checked_properties", "obligations",
           "order_of"]


@dataclass
class CheckOptions:
    dt: float = 0.01
    timeout: float = 30.0  # seconds per solver call
    out: Path = Path("out/check")

    def __post_init__(self) -> None:  # a tick no stage can work at (1e-9 s) is refused here
        why = dt_problem(self.dt)
        if why is not None:
            raise SpecError(f"--dt: {why}", None, "the limits are frob_spec.limits.MIN_DT and "
                            "MAX_DT")


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", s).strip("_") or "x"


class _Checker:
    def __init__(self, spec: Spec, module: str, opts: CheckOptions) -> None:
        self.spec, self.module, self.opts = spec, module, opts
        self._ctx: z3.Context | None = None
        self.until = time.perf_counter() + opts.timeout  # each property gets --timeout seconds
        self._vacuity: str | None = None
        self.dir = opts.out / _slug(module) / _slug(spec.name)
        # replays that did not confirm, by property and environment: candidates that differ
        # only in what a replay does not read (the order of phases, data it cannot stage)
        # run the same deterministic run, which is not asked twice
        self._unconfirmed: dict[str, Replay] = {}

    @property
    def until(self) -> float:
        """The ``time.perf_counter()`` instant the current property's budget runs out."""
        return self._until

    @until.setter
    def until(self, t: float) -> None:
        # a new budget is a new property: its solves get a context of their own (see solve)
        self._until = t
        self._ctx = None

    def context(self) -> z3.Context:
        """The current property's z3 context, made on its first solve."""
        if self._ctx is None:
            self._ctx = z3.Context()
        return self._ctx

    def result(self, prop: str, kind: str, verdict: str, reason: str, t0: float,
               source: Any, **kw: Any) -> Result:
        return Result(self.module, self.spec.name, prop, kind, verdict,  # type: ignore[arg-type]
                      reason, time.perf_counter() - t0, source.to_json(), **kw)

    def vacuity(self, encs: list[Encoding]) -> str:
        """Whether any run at all satisfies the contracts and assumptions (once per spec)."""
        if self._vacuity is None:
            # one alternative at a time: a run of any one will do, and z3 takes far longer
            # over the disjunction of hundreds than over each (51 s against 8 ms, mail_round)
            said = "unsat"
            for e in encs:
                # a run that gets to every task with a declared contract on this way (one
                # that never gets there keeps it for nothing: a loop's round at NEVER)
                reach = [a.start < NEVER for a in e.actives
                         if isinstance(a.item, Phase) and a.item.declared is not None]
                verdict = self.solve(z3.And(e.formula(), *reach))[0]
                if verdict == "sat":
                    said = "sat"
                    break
                if verdict == "unknown":
                    said = "unknown"
            self._vacuity = said
        return self._vacuity

    def left(self) -> float:
        """Seconds left of the current property's budget."""
        return self.until - time.perf_counter()

    # -- solving --------------------------------------------------------------------------------
    def solve(self, formula: z3.BoolRef) -> tuple[str, _Model | None, str]:
        # a context of the property's own: its answers (and models) must not depend on what
        # else this process has built, so a property always gets the same verdict; one per
        # property, not per solve, because making a context costs more than most solves
        ctx = self.context()
        # the plain solver, without the default one's preprocessing: that can run for
        # seconds on a big disjunction where neither the timeout nor an interrupt reaches
        # it (9 s for one of 0.5 s, soak seed 18938; the plain one answers in 0.25 s)
        s = z3.SimpleSolver(ctx=ctx)
        left = self.left()
        if left <= 0:
            return "unknown", None, f"timeout: the property's {self.opts.timeout:g} s ran out"
        s.set("timeout", max(1, int(left * 1000)))
        s.add(formula.translate(ctx))
        try:
            with interrupt_after(ctx, left) as limit:
                r = s.check()
        except z3.Z3Exception as e:
            return "unknown", None, f"solver failure: {e}"
        if limit.fired:  # an interrupted context answers nothing, now or later
            self._ctx = None
            return "unknown", None, f"timeout: the property's {self.opts.timeout:g} s ran out"
        if r == z3.sat:
            return "sat", _Model(s.model(), ctx), ""
        if r == z3.unsat:
            return "unsat", None, ""
        why = s.reason_unknown()
        if "timeout" in why or "canceled" in why:
            return "unknown", None, f"timeout: the property's {self.opts.timeout:g} s ran out"
        return "unknown", None, f"solver gave up: {why}"

    def prove(self, name: str, kind: str, ob: Obligation, t0: float,
              source: Any, encs: list[Encoding]) -> Result | _Model:
        """PROVEN with a re-checked certificate if the obligation's violation is unsat;
        otherwise the solver's model of a candidate violation, for confirmation."""
        if ob.evident:  # unsat case by case: the re-check alone decides it
            got = self._certified(name, kind, ob, t0, source, encs)
            if not got.reason.startswith(_RECHECK_FAILED):
                return got  # (a failed re-check: search, for a counterexample or why)
        # one alternative at a time (the violation is their disjunction): unsat iff each is
        verdict, model, why = "unsat", None, ""
        for part in ob.per_alternative():
            v, m, w = self.solve(part)
            if v == "sat":
                verdict, model, why = v, m, w
                break
            if v == "unknown":
                verdict, why = v, w
                break
        if verdict == "unknown":
            return self.result(name, kind, "UNKNOWN", why, t0, source, engine="z3-structural")
        if verdict == "sat":
            assert model is not None
            return model
        return self._certified(name, kind, ob, t0, source, encs)

    def _certified(self, name: str, kind: str, ob: Obligation, t0: float, source: Any,
                   encs: list[Encoding]) -> Result:
        """The verdict of an obligation believed unsat: PROVEN once its certificate is
        written and re-checked by a fresh solver and the contracts allow some run."""
        vac = self.vacuity(encs)
        printed = z3.Context()  # no solver of the proof's runs in it
        text = ob.text(printed)
        path = self.dir / f"{_slug(name)}.smt2"
        write_atomically(path, text)
        ok, said = recheck(text, max(1.0, self.left()), printed)
        if not ok:
            return self.result(name, kind, "UNKNOWN", f"{_RECHECK_FAILED}: {said}", t0,
                               source, engine="z3-structural", certificate=str(path))
        if vac == "unknown":
            return self.result(name, kind, "UNKNOWN", "the solver could not show that any run "
                               "satisfies the contracts and assumptions, so the proof may be "
                               "vacuous", t0, source, engine="z3-structural",
                               certificate=str(path))
        if vac == "unsat":
            return self.result(name, kind, "UNKNOWN", "vacuous: the contracts and assumptions "
                               "allow no run at all, so the proof says nothing", t0, source,
                               engine="z3-structural", certificate=str(path))
        return self.result(name, kind, "PROVEN", "certificate re-checked by a fresh solver "
                           "(relative to the controller contracts and the assumptions)", t0,
                           source, engine="z3-structural", certificate=str(path))

    def search(self, name: str, kind: str, formula: z3.BoolRef, encs: list[Encoding],
               attempt: Any, t0: float, source: Any) -> Result:
        """Candidate counterexamples of ``formula`` (the violation, known satisfiable), each
        tried by ``attempt(model) -> (Result, Encoding | None, terms)`` until one is confirmed: a
        refuted one is blocked (its environment events, readings and the order of its
        phases) and the solver asked again, up to :data:`CANDIDATES` within the budget.
        Candidates are looked for within :data:`CONFIRM_TICKS`, so that no replay runs
        to a tick the solver made up."""
        f = z3.And(formula, *[a.start <= CONFIRM_TICKS for e in encs for a in e.actives])
        first: Result | None = None
        tried = 0
        why = ""
        while tried < CANDIDATES:
            verdict, model, why = self.solve(f)
            if verdict != "sat":
                break
            assert model is not None
            clash = self.clash(model, encs)
            if clash is not None:
                return self.result(name, kind, "UNKNOWN", clash, t0, source,
                                   engine="z3-structural")
            tried += 1
            r, enc, extra = attempt(model)
            if r.verdict == "VIOLATED":
                return r
            first = first or r
            blocked = None if enc is None else _blocking(model, enc, extra)
            if blocked is None:
                break
            f = z3.And(f, z3.Not(blocked))
        if first is None:
            if verdict == "unsat":
                why = (f"every candidate counterexample needs more than {CONFIRM_TICKS} ticks, "
                       "beyond what a replay confirms")
            return self.result(name, kind, "UNKNOWN", why, t0, source, engine="z3-structural")
        if tried > 1:
            first.reason += f" ({tried} candidate counterexamples tried, none confirmed)"
        return first

    @staticmethod
    def clash(model: _Model, encs: list[Encoding]) -> str | None:
        """Why ``model`` proves nothing (None: it may be a counterexample): in it a task
        starts under a name another one holds, and the evaluator stops that run there."""
        for e in encs:
            if not e.clashes or not z3.is_true(model.eval(e.formula())):
                continue  # (a model of another alternative leaves this one's ticks free)
            for c in e.clashes:
                if z3.is_true(model.eval(c.formula)):
                    return (f"{c.describe()}; give tasks that may run at once distinct "
                            "names, or end the first before the second starts")
        return None

    def confirm(self, name: str, kind: str, model: _Model, enc: Encoding, horizon: int,
                violated: Any, t0: float, source: Any, what: str,
                readings: dict[int, dict[str, Any]] | None = None, why: str = "") -> Result:
        events = _events(model, enc)
        witness = _witness(model, enc, self.opts.dt)
        broken = _breaks(events, self.spec.assumptions, self.opts.dt)
        if broken is not None:
            return self.result(name, kind, "UNKNOWN", "a candidate counterexample needs an "
                               f"environment the assumptions exclude ({broken})", t0, source,
                               engine="z3-structural", details={"witness": witness,
                                                                "events": events})
        ticks = min(horizon, CONFIRM_TICKS + 60 * 100)
        key = json.dumps([name, kind, what, ticks, events, {str(k): v for k, v in
                                                             (readings or {}).items()}],
                         sort_keys=True, default=repr)
        rep = self._unconfirmed.get(key) or replay(self.spec, events, ticks, self.opts.dt,
                                                   violated, readings, until=self.until)
        if not rep.reproduced and not rep.timed_out:
            self._unconfirmed[key] = rep
        if rep.reproduced:
            path = self.dir / f"{_slug(name)}.cex.jsonl"
            fed = {k: dict(v) for k, v in (readings or {}).items()}
            for k, v in rep.filled.items():
                fed.setdefault(k, {}).update(v)
            refutes = {"property": name, "kind": kind, "tick": rep.tick, "what": what,
                       "events": events,
                       "readings": {str(k): v for k, v in sorted(fed.items())}}
            write_counterexample(path, self.spec, self.opts.dt, rep.steps, what, refutes)
            when = (rep.tick or 0) * self.opts.dt
            at = rep.steps[-1]
            active = [{"branch": a.branch, "task": a.path, "file": a.file, "line": a.line}
                      for a in at.active]
            return self.result(name, kind, "VIOLATED", f"{what} at {when:g} s (tick {rep.tick})",
                               t0, source, engine="z3-structural+replay", counterexample=str(path),
                               details={"witness": witness, "events": events, "active": active,
                                        "conflicts": [c.to_json() for c in at.conflicts]})
        data = " (the alternative depends on data the checker does not track)" if enc.alt.data \
            else ""
        return self.result(name, kind, "UNKNOWN", f"a candidate counterexample was not confirmed"
                           f"{data}{why}: {rep.why}", t0, source, engine="z3-structural+replay",
                           details={"witness": witness, "events": events})

    # -- properties -------------------------------------------------------------------------------
    def conflicts(self, encs: list[Encoding], ob: Obligation) -> Result:
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        name = "no effector conflict"
        pairs = [(c.enc, c.a, c.b) for c in ob.cases if c.live and c.a and c.b]
        model = self.prove(name, "conflict", ob, t0, self.spec.loc, encs)
        if isinstance(model, Result):
            return model

        def attempt(model: _Model) -> Attempt:
            for e, a, b in pairs:
                if z3.is_true(model.eval(z3.And(e.formula(), overlap(a, b)))):
                    horizon = max(_eval(model, a.start), _eval(model, b.start)) + 2
                    what = (f"{a.item.name} ({a.item.loc.line}) and {b.item.name} "
                            f"({b.item.loc.line}) both drive "
                            f"{'+'.join(sorted(a.item.resources & b.item.resources))}")
                    return self.confirm(name, "conflict", model, e, horizon,
                                        lambda s: bool(s.conflicts), t0, self.spec.loc,
                                        what), e, []
            return self.result(name, "conflict", "UNKNOWN", "the solver's model matched no pair",
                               t0, self.spec.loc), None, []

        return self.search(name, "conflict", ob.formula(), encs, attempt, t0, self.spec.loc)

    def deadlock(self, encs: list[Encoding], ob: Obligation) -> Result:
        """No reachable wait that can never end: a message nobody is left to send, an
        event the assumptions exclude."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        name = "no deadlock"
        cases = [(c.enc, c.a, c.formula) for c in ob.cases if c.live and c.a]
        model = self.prove(name, "deadlock", ob, t0, self.spec.loc, encs)
        if isinstance(model, Result):
            return model
        cases.sort(key=lambda c: not getattr(c[1].item, "confirmable", True))  # confirmable first

        def attempt(model: _Model) -> Attempt:
            for e, a, f in cases:
                if not z3.is_true(model.eval(f)):
                    continue
                assert isinstance(a.item, Phase)
                if not a.item.confirmable:
                    return self.result(name, "deadlock", "UNKNOWN", f"{a.item.name} (line "
                                       f"{a.item.loc.line}) {a.item.blocked}: not confirmed",
                                       t0, a.item.loc, engine="z3-structural"), e, []
                label = a.item.name
                since: list[int] = []
                where = (os.path.basename(a.item.loc.file), a.item.loc.line)

                def stuck(s: Step, label: str = label, since: list[int] = since,
                          where: tuple[str, int] = where) -> bool:
                    # reached, and still waiting 50 ticks later (why it waits for ever is the
                    # structural argument above: nothing is left that could end it); that
                    # wait itself, by its line: another of its name may wait for an event
                    # that can still come (soak seed 7920 before its fix)
                    if not any(x.task == label and (os.path.basename(x.file), x.line) == where
                               for x in s.active):
                        since.clear()
                        return False
                    since.append(s.tick)
                    return len(since) > 50

                at = max(_eval(model, a.start) + 51, last_tick_at_or_before(60, self.opts.dt))
                return self.confirm(name, "deadlock", model, e, at, stuck, t0, a.item.loc,
                                    f"{label} (line {a.item.loc.line}) {a.item.blocked}; still "
                                    "waiting"), e, []
            return self.result(name, "deadlock", "UNKNOWN", "the solver's model matched no case",
                               t0, self.spec.loc), None, []

        return self.search(name, "deadlock", ob.formula(), encs, attempt, t0, self.spec.loc)

    def timelock(self, encs: list[Encoding], ob: Obligation) -> Result:
        """Time can always advance: every phase takes at least a tick, and the lowering
        found every chain of instantaneous tasks finite."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        # every phase takes at least its lower bound, which the lowering makes >= 1 tick:
        # that alone (each phase's own window) rules out a phase ending where it starts
        r = self.prove("no timelock", "timelock", ob, t0, self.spec.loc, encs)
        return r if isinstance(r, Result) else self.result(
            "no timelock", "timelock", "UNKNOWN",
            self.clash(r, encs) or "a phase can end on its start tick", t0, self.spec.loc)

    def timelocked(self, err: Unsupported) -> Result:
        """The lowering found a loop that may take no time: confirm it in the evaluator, run
        with each of a few sensor readings held for up to :data:`TIMELOCK_TICKS` ticks (a
        loop reached late, or instantaneous only on some readings, shows up too)."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        tried = []
        for value in TIMELOCK_READINGS:
            inputs = _AnyInputs(value)
            ev = Evaluator(self.spec.task, dt=self.opts.dt)
            steps: list[Step] = []
            try:
                for _ in range(TIMELOCK_TICKS):
                    if self.left() <= 0:
                        break
                    steps.append(ev.step(inputs))
                    if ev.done:
                        break
            except InstantaneousLoopError as e:
                path = self.dir / "no_timelock.cex.jsonl"
                tick = len(steps)  # the tick that never ends
                # the readings the run asked for, on every tick up to it, so that a replay
                # feeds the same
                held = {name: value for name in sorted(inputs.asked)}
                write_counterexample(path, self.spec, self.opts.dt, steps, e.render(),
                                     {"property": "no timelock", "kind": "timelock",
                                      "tick": tick or None, "what": e.message, "events": {},
                                      "readings": {str(k): dict(held)
                                                   for k in range(tick + 1)} if held else {}})
                return self.result("no timelock", "timelock", "VIOLATED",
                                   f"time cannot advance: {e.message} ({e.loc}), with every "
                                   f"sensor reading {value:g}", t0, err.loc or self.spec.loc,
                                   engine="lowering+replay", counterexample=str(path))
            except Exception as e:  # the replay could not get there: do not claim it
                tried.append(f"readings {value:g}: {type(e).__name__}: {e}")
                continue
            tried.append(f"readings {value:g}: {len(steps)} ticks")
        return self.result("no timelock", "timelock", "UNKNOWN",
                           f"{err.render()}; not confirmed ({'; '.join(tried)})", t0,
                           self.spec.loc)

    def deadline(self, p: Deadline, encs: list[Encoding], ob: Obligation) -> Result:
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        n = obligation.deadline_tick(p.seconds, self.opts.dt)
        cases = [c.formula for c in ob.cases if c.clash is None]
        wcet = self.wcet(encs)
        model = self.prove(p.name, "deadline", ob, t0, p.loc, encs)
        if isinstance(model, Result):
            model.details["worst_case_seconds"] = wcet
            return model

        def attempt(model: _Model) -> Attempt:
            for e, c in zip(encs, cases, strict=True):
                if z3.is_true(model.eval(c)):
                    return self.confirm(p.name, "deadline", model, e, n,
                                        lambda s: s.tick >= n and s.status == "running", t0,
                                        p.loc, f"still running at the deadline {p.seconds:g} s"), \
                        e, []
            return self.result(p.name, "deadline", "UNKNOWN",
                               "the solver's model matched no case", t0, p.loc), None, []

        r = self.search(p.name, "deadline", z3.Or(*cases, *_clashes(ob)), encs, attempt, t0,
                        p.loc)
        r.details["worst_case_seconds"] = wcet
        return r

    def state_property(self, p: Always | Never, encs: list[Encoding], ob: Obligation
                       ) -> Result:
        """``always`` / ``never_``: no tick of any run (from the start to the task's end)
        on which the predicate is false / true."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        cases = [(c.enc, c.at, c.translation, c.formula) for c in ob.cases
                 if c.at is not None and c.translation is not None]
        free = sorted({f for _, _, tr, _ in cases for f in tr.free})
        model = self.prove(p.name, p.kind, ob, t0, p.loc, encs)
        if isinstance(model, Result):
            if free:
                model.details["free"] = free
            return model

        def attempt(model: _Model) -> Attempt:
            for e, at, tr, c in cases:
                if not z3.is_true(model.eval(c)):
                    continue
                k = _eval(model, at)
                readings = {k: {name: _real_value(model, r) for name, r in tr.sensors.items()}}
                why = (f" (the predicate reads {', '.join(free)}, which the checker does not "
                       "track)") if free else ""
                broken = "its predicate holds" if isinstance(p, Never) else \
                    "its predicate is false"
                return self.confirm(p.name, p.kind, model, e, k + 1,
                                    lambda s: p.name in s.violations, t0, p.loc,
                                    f"{p.kind} {p.name!r} is broken: {broken}", readings,
                                    why), e, [at, *tr.sensors.values()]
            return self.result(p.name, p.kind, "UNKNOWN", "the solver's model matched no case",
                               t0, p.loc), None, []

        return self.search(p.name, p.kind, z3.Or(*[c for *_, c in cases], *_clashes(ob)), encs,
                           attempt, t0, p.loc)

    def idle_limits(self, encs: list[Encoding], limits: dict[Any, list[Phase]]) -> list[Note]:
        """Time limits that can never fire: in no possible run does the limit end its race."""
        out = []
        for (file, line), phases in sorted(limits.items()):
            ids = {id(p) for p in phases}
            fires = [e for e in encs if any(id(w) in ids for w in e.winners)]
            self.until = time.perf_counter() + self.opts.timeout
            if any(self.solve(e.formula())[0] != "unsat" for e in fires):
                continue  # it can fire (or we cannot tell): no warning
            out.append(Note(f"{phases[0].name} can never fire: the task inside always ends "
                            "first", {"file": file, "line": line}))
        return out

    def wcet(self, encs: list[Encoding]) -> float | None:
        """The exact worst-case duration in seconds (None: unbounded or never ends)."""
        worst = 0
        for e in encs:
            if e.end is None:
                return None
            if self.left() <= 0:
                return None
            ctx = self.context()
            o = z3.Optimize(ctx=ctx)
            o.set("timeout", max(1, int(self.left() * 1000)))
            o.add(e.formula().translate(ctx))
            h = o.maximize(e.end.translate(ctx))
            with interrupt_after(ctx, self.left()) as limit:
                r = o.check()
            if limit.fired:  # an interrupted context answers nothing, now or later
                self._ctx = None
                return None
            if r != z3.sat:
                if r == z3.unsat:
                    continue
                return None
            v = h.upper()
            if not z3.is_int_value(v):
                return None
            worst = max(worst, v.as_long())
        return worst * self.opts.dt


TIMELOCK_READINGS = (0.0, 1.0, -1.0, 10.0, 0.5, 1000.0)  # held by every sensor, in turn
TIMELOCK_TICKS = 2_000  # ticks each replay of a timelock candidate runs at most


class _AnyInputs(dict):  # type: ignore[type-arg]
    """Inputs for a timelock replay: every sensor reads ``value``, no event occurs."""

    def __init__(self, value: float = 0.0) -> None:
        super().__init__()
        self.value = value
        self.asked: set[str] = set()  # the sensors read (events are looked up with get)

    def __missing__(self, key: str) -> float:
        self.asked.add(key)
        return self.value

    def get(self, key: str, default: Any = None) -> Any:
        return default


def _clashes(ob: Obligation) -> list[z3.BoolRef]:
    """The cases of ``ob`` where two tasks of one name run at once (with their alternative)."""
    return [c.formula for c in ob.cases if c.clash is not None]


class _Model:
    """A model of a formula solved in its own context; evaluates terms of ours in it."""

    def __init__(self, model: z3.ModelRef, ctx: z3.Context) -> None:
        self.model, self.ctx = model, ctx

    def eval(self, x: z3.ExprRef) -> z3.ExprRef:
        return self.model.eval(x.translate(self.ctx), model_completion=True)


CANDIDATES = 8  # candidate counterexamples tried per property before UNKNOWN
_RECHECK_FAILED = "certificate re-check failed"
CONFIRM_TICKS = 20_000  # the latest tick a candidate's phases may start at to be replayed

Attempt = tuple[Result, Encoding | None, list[z3.ArithRef]]


def _blocking(model: _Model, enc: Encoding, extra: list[z3.ArithRef]) -> z3.BoolRef | None:
    """What a refuted candidate was: the ticks of its environment events (each waiting
    phase's end, each assumed occurrence), the order of its phases' starts and ends, and
    ``extra`` (the tick and readings a state property's candidate chose). The next candidate
    must differ in one of them."""
    terms: list[z3.ArithRef] = list(extra)
    for a in enc.actives:
        if isinstance(a.item, Phase) and a.item.env and a.end is not None:
            terms.append(a.end)
    terms += [o for _, o in enc.occurrences]
    same = [t == model.eval(t).translate(t.ctx) for t in terms]
    points = [x for a in enc.actives[:40] for x in (a.start, a.end) if x is not None]
    same += order_of(points, [_eval(model, x) for x in points])
    return z3.And(*same) if same else None


def order_of(points: list[z3.ArithRef], at: list[int]) -> list[z3.BoolRef]:
    """The order of ``points`` whose values are ``at``: each against the next in that order
    (by transitivity the same as every pair against every other, in n terms for n^2 / 2)."""
    order = sorted(range(len(points)), key=lambda i: at[i])
    return [points[i] == points[j] if at[i] == at[j] else points[i] < points[j]
            for i, j in itertools.pairwise(order)]


def _eval(model: _Model, x: z3.ArithRef) -> int:
    v = model.eval(x)
    return v.as_long() if z3.is_int_value(v) else 0


def _real_value(model: _Model, x: z3.ArithRef) -> float:
    v = model.eval(x)
    if z3.is_rational_value(v):
        return float(v.numerator_as_long()) / float(v.denominator_as_long())
    return 0.0  # unconstrained by the model: any reading does


def _events(model: _Model, enc: Encoding) -> dict[str, list[int]]:
    """Environment events the witness needs: each waiting phase's end tick."""
    out: dict[str, list[int]] = {}
    for a in enc.actives:
        if isinstance(a.item, Phase) and a.item.env and a.end is not None \
                and ":" not in a.item.env and "@" not in a.item.env:
            end = _eval(model, a.end)
            # it ran and really ended (not cut off, nor in a copy that does not run)
            if z3.is_true(model.eval(executed(a))) and \
                    (a.stop is None or end <= _eval(model, a.stop)):
                out.setdefault(a.item.env, []).append(end)
    for event, o in enc.occurrences:  # what the assumptions say occurs
        out.setdefault(event, []).append(_eval(model, o))
    return {k: sorted(set(v)) for k, v in out.items()}


def _breaks(events: dict[str, list[int]], assumptions: Any, dt: float) -> str | None:
    """The assumption a witness's event schedule breaks, if any (then it is no
    counterexample: the proof is relative to the assumptions). The schedule is complete:
    the model gives every occurrence the run has."""
    broken = first_broken(assumptions, events, dt)
    return None if broken is None else broken[0].describe()


def _witness(model: _Model, enc: Encoding, dt: float) -> list[dict[str, Any]]:
    rows = []
    for a in enc.actives:
        rows.append({"phase": a.item.name, "line": a.item.loc.line,
                     "start": _eval(model, a.start) * dt,
                     "end": None if a.end is None else _eval(model, a.end) * dt,
                     "branch": ".".join(str(c) for _, c in a.branch) or "main"})
    return rows


def checked_properties(spec: Spec) -> list[tuple[str, str, SourceLoc]]:
    """``(name, kind, where)`` of every property :func:`check_spec` reports, in its order:
    the three it always checks, then the declared ones."""
    return [("no effector conflict", "conflict", spec.loc), ("no deadlock", "deadlock", spec.loc),
            ("no timelock", "timelock", spec.loc)] + [(p.name, p.kind, p.loc)
                                                      for p in spec.properties]


def _obligations(spec: Spec, encs: list[Encoding], dt: float
                 ) -> dict[tuple[str, str], Obligation]:
    """The obligation of every property check proves with a certificate, by (name, kind)."""
    out = {("no effector conflict", "conflict"): obligation.conflicts(spec, encs),
           ("no deadlock", "deadlock"): obligation.deadlock(spec, encs, external_messages(spec)),
           ("no timelock", "timelock"): obligation.timelock(spec, encs)}
    for p in spec.properties:
        if isinstance(p, Deadline):
            out[p.name, p.kind] = obligation.deadline(spec, p, encs, dt)
        elif isinstance(p, (Always, Never)):
            out[p.name, p.kind] = obligation.state_property(spec, p, encs)
    return out


def obligations(spec: Spec, dt: float) -> dict[tuple[str, str], Obligation]:
    """What :func:`check_spec` states in the certificate of each property it can prove, by
    (name, kind), built as it builds them: the spec validated, lowered and encoded by
    :func:`checker.lowering.automaton`. A stored certificate is one of these, or nobody's.

    Raises :class:`~frob_spec.errors.SpecError` (the spec is refused) or
    :class:`~checker.lower.Unsupported` (it cannot be lowered: nothing is proven).
    """
    validate_spec(spec)
    encs, _ = automaton(spec, dt)
    return _obligations(spec, encs, dt)


def check(spec: Spec, module: str, opts: CheckOptions) -> SpecCheck:
    """Check every property of ``spec`` (conflict, deadlock and timelock freedom always, then
    the declared ones), with the spec's warnings. A spec error (the spec is refused by
    :func:`~frob_spec.validation.validate_spec`, or fails while it is lowered or replayed)
    is not raised: it is the one result, ``ERROR`` at its line."""
    try:
        return _check(spec, module, opts)
    except FrobError as e:
        return failed(module, spec.name, spec.loc, e)


def wall_budget(spec: Spec, opts: CheckOptions) -> float:
    """Seconds a whole check of ``spec`` may take, every stage included: a worker past it is
    ended (its properties UNKNOWN). Each stage bounds itself by ``--timeout`` (a property's
    solving and confirming, the lowering); this is the backstop for code that never comes
    back to Python: twice what the stages may take together, and 10 s more."""
    return 2 * opts.timeout * (len(checked_properties(spec)) + 2) + 10.0


def check_spec(spec: Spec, module: str, opts: CheckOptions,
               only: Collection[str] | None = None) -> list[Result]:
    """The results of :func:`check` alone (with ``only``: just the properties of those
    names, in the same order), for callers that want only the verdicts; a spec error is
    raised (:class:`~frob_spec.errors.FrobError`)."""
    return _check(spec, module, opts, only).results


def _check(spec: Spec, module: str, opts: CheckOptions,
           only: Collection[str] | None = None) -> SpecCheck:
    c = _Checker(spec, module, opts)
    t0 = time.perf_counter()
    props = [p for p in checked_properties(spec) if only is None or p[0] in only]
    done = SpecCheck(module, spec.name, spec.loc.to_json(), [])
    try:
        with time_limit(opts.timeout, stage="lowering"):  # a task generator that never yields
            validate_spec(spec)
            encs, lctx = automaton(spec, opts.dt)
    except StageTimeout as e:
        where = f" (it was running {e.where[0]}:{e.where[1]})" if e.where else ""
        done.results = [c.result(name, kind, "UNKNOWN", f"timeout: {e.message}{where}", t0,
                                 loc, engine="lowering") for name, kind, loc in props]
        return done
    except Timelock as e:
        done.results = [c.timelocked(e) if kind == "timelock" else c.result(
            name, kind, "UNKNOWN", f"cannot be lowered: {e.render()}", t0, loc,
            engine="lowering") for name, kind, loc in props]
        return done
    except Unsupported as e:
        done.results = [c.result(name, kind, "UNKNOWN", f"cannot be lowered: {e.render()}", t0,
                                 loc, engine="lowering") for name, kind, loc in props]
        return done
    obs = _obligations(spec, encs, opts.dt)
    by_name = {p.name: p for p in spec.properties}
    out = done.results
    for name, kind, loc in props:
        ob = obs.get((name, kind))
        p = by_name.get(name)
        if kind == "conflict" and ob is not None:
            out.append(c.conflicts(encs, ob))
        elif kind == "deadlock" and ob is not None:
            out.append(c.deadlock(encs, ob))
        elif kind == "timelock" and ob is not None:
            out.append(c.timelock(encs, ob))
        elif isinstance(p, Deadline) and ob is not None:
            out.append(c.deadline(p, encs, ob))
        elif isinstance(p, (Always, Never)) and ob is not None:
            out.append(c.state_property(p, encs, ob))
        else:
            out.append(c.result(name, kind, "UNKNOWN", f"{kind} properties are not checked",
                                t0, loc))
    if only is None:
        done.warnings = [Note(m, w.to_json()) for w, m in lctx.notes.get("warnings", [])]
        done.warnings += c.idle_limits(encs, lctx.notes.get("limits", {}))
    return done
