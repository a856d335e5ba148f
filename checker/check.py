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
import math
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import z3

from checker.certificate import recheck, script
from checker.encode import NEVER, Active, Encoding, encode, overlap, parallel
from checker.ir import Alt, Phase
from checker.lower import LowerCtx, Timelock, Unsupported, lower
from checker.predicate import Translation, translate
from checker.result import Result
from checker.witness import replay, write_counterexample
from frob_spec.atomic import write_atomically
from frob_spec.errors import InstantaneousLoopError, SpecError
from frob_spec.evaluator import Evaluator, Step
from frob_spec.explore import requirements
from frob_spec.limits import StageTimeout, dt_problem, time_limit
from frob_spec.properties import (
    Always,
    AtMost,
    Deadline,
    MinSeparation,
    Never,
    NotBefore,
    OccursWithin,
    Spec,
)
from frob_spec.source import SourceLoc
from frob_spec.task import Task

__all__ = ["CheckOptions", "check_spec", "checked_properties", "automaton"]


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
        self.until = time.perf_counter() + opts.timeout  # each property gets --timeout seconds
        self._vacuity: str | None = None
        self.dir = opts.out / _slug(module) / _slug(spec.name)

    def result(self, prop: str, kind: str, verdict: str, reason: str, t0: float,
               source: Any, **kw: Any) -> Result:
        return Result(self.module, self.spec.name, prop, kind, verdict,  # type: ignore[arg-type]
                      reason, time.perf_counter() - t0, source.to_json(), **kw)

    def vacuity(self, encs: list[Encoding]) -> str:
        """Whether any run at all satisfies the contracts and assumptions (once per spec)."""
        if self._vacuity is None:
            self._vacuity = self.solve(z3.Or(*[e.formula() for e in encs]))[0]
        return self._vacuity

    def left(self) -> float:
        """Seconds left of the current property's budget."""
        return self.until - time.perf_counter()

    # -- solving --------------------------------------------------------------------------------
    def solve(self, formula: z3.BoolRef) -> tuple[str, _Model | None, str]:
        # a fresh context each time: the answer (and the model) must not depend on what
        # else this process has built, so the same spec always gets the same verdict
        ctx = z3.Context()
        s = z3.Solver(ctx=ctx)
        left = self.left()
        if left <= 0:
            return "unknown", None, f"timeout: the property's {self.opts.timeout:g} s ran out"
        s.set("timeout", max(1, int(left * 1000)))
        s.add(formula.translate(ctx))
        try:
            r = s.check()
        except z3.Z3Exception as e:
            return "unknown", None, f"solver failure: {e}"
        if r == z3.sat:
            return "sat", _Model(s.model(), ctx), ""
        if r == z3.unsat:
            return "unsat", None, ""
        why = s.reason_unknown()
        if "timeout" in why or "canceled" in why:
            return "unknown", None, f"timeout: the property's {self.opts.timeout:g} s ran out"
        return "unknown", None, f"solver gave up: {why}"

    def prove(self, name: str, kind: str, formula: z3.BoolRef, comment: str, t0: float,
              source: Any, encs: list[Encoding]) -> Result | _Model:
        """PROVEN with a re-checked certificate if ``formula`` (the violation) is unsat;
        otherwise the solver's model of a candidate violation, for confirmation."""
        verdict, model, why = self.solve(formula)
        if verdict == "unknown":
            return self.result(name, kind, "UNKNOWN", why, t0, source, engine="z3-structural")
        if verdict == "sat":
            assert model is not None
            return model
        vac = self.vacuity(encs)
        text = script(formula, comment)
        path = self.dir / f"{_slug(name)}.smt2"
        write_atomically(path, text)
        ok, said = recheck(text, max(1.0, self.left()))
        if not ok:
            return self.result(name, kind, "UNKNOWN", f"certificate re-check failed: {said}", t0,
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
        rep = replay(self.spec, events, horizon, self.opts.dt, violated, readings)
        if rep.reproduced:
            path = self.dir / f"{_slug(name)}.cex.jsonl"
            refutes = {"property": name, "kind": kind, "tick": rep.tick, "what": what,
                       "events": events,
                       "readings": {str(k): v for k, v in sorted((readings or {}).items())}}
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
    def conflicts(self, encs: list[Encoding]) -> Result:
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        name = "no effector conflict"
        cases: list[z3.BoolRef] = []
        pairs: list[tuple[Encoding, Active, Active]] = []
        for e in encs:
            acts = e.actives
            ov = []
            for i, a in enumerate(acts):
                for b in acts[i + 1:]:
                    if a.item.resources & b.item.resources and parallel(a, b):
                        ov.append(overlap(a, b))
                        pairs.append((e, a, b))
            if ov:
                cases.append(z3.And(e.formula(), z3.Or(*ov)))
        formula = z3.Or(*cases) if cases else z3.BoolVal(False)
        n_pairs = len(pairs)
        comment = (f"{self.spec.name}: no two phases in different parallel branches that drive "
                   f"one actuator are active on a common tick ({n_pairs} candidate pair(s) over "
                   f"{len(encs)} alternative(s))")
        model = self.prove(name, "conflict", formula, comment, t0, self.spec.loc, encs)
        if isinstance(model, Result):
            return model
        for e, a, b in pairs:
            if z3.is_true(model.eval(z3.And(e.formula(), overlap(a, b)))):
                horizon = max(_eval(model, a.start), _eval(model, b.start)) + 2
                what = (f"{a.item.name} ({a.item.loc.line}) and {b.item.name} "
                        f"({b.item.loc.line}) both drive "
                        f"{'+'.join(sorted(a.item.resources & b.item.resources))}")
                return self.confirm(name, "conflict", model, e, horizon,
                                    lambda s: bool(s.conflicts), t0, self.spec.loc, what)
        return self.result(name, "conflict", "UNKNOWN", "the solver's model matched no pair", t0,
                           self.spec.loc)

    def deadlock(self, encs: list[Encoding], external: bool) -> Result:
        """No reachable wait that can never end: a message nobody is left to send, an
        event the assumptions exclude."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        name = "no deadlock"
        cases: list[tuple[Encoding, Active, z3.BoolRef]] = []
        for e in encs:
            for a in e.actives:
                p = a.item
                if not isinstance(p, Phase) or p.blocked is None:
                    continue  # not a wait that can block
                if p.topic is not None and external:
                    continue  # a message may always come from outside
                # the encoding already says no message is left for a receive that waits;
                # one that something cuts off (a bound, a terminate) is no deadlock
                uncut = z3.BoolVal(True) if a.stop is None else a.stop >= NEVER
                cases.append((e, a, z3.And(e.formula(), uncut)))
        formula = z3.Or(*[f for _, _, f in cases]) if cases else z3.BoolVal(False)
        comment = (f"{self.spec.name}: no alternative reaches a wait that can never end "
                   f"({len(cases)} candidate wait(s) over {len(encs)} alternative(s)); a receive "
                   "blocks only if every message on its topic was taken by another")
        model = self.prove(name, "deadlock", formula, comment, t0, self.spec.loc, encs)
        if isinstance(model, Result):
            return model
        cases.sort(key=lambda c: not getattr(c[1].item, "confirmable", True))  # confirmable first
        for e, a, f in cases:
            if z3.is_true(model.eval(f)):
                assert isinstance(a.item, Phase)
                if not a.item.confirmable:
                    return self.result(name, "deadlock", "UNKNOWN", f"{a.item.name} (line "
                                       f"{a.item.loc.line}) {a.item.blocked}: not confirmed",
                                       t0, a.item.loc, engine="z3-structural")
                label = a.item.name
                since: list[int] = []

                def stuck(s: Step, label: str = label, since: list[int] = since) -> bool:
                    # reached, and still waiting 50 ticks later (why it waits for ever is the
                    # structural argument above: nothing is left that could end it)
                    if not any(x.task == label for x in s.active):
                        since.clear()
                        return False
                    since.append(s.tick)
                    return len(since) > 50

                at = max(_eval(model, a.start) + 51, int(60 / self.opts.dt))
                assert isinstance(a.item, Phase)
                return self.confirm(name, "deadlock", model, e, at, stuck, t0, a.item.loc,
                                    f"{label} (line {a.item.loc.line}) {a.item.blocked}; still "
                                    "waiting")
        return self.result(name, "deadlock", "UNKNOWN", "the solver's model matched no case", t0,
                           self.spec.loc)

    def timelock(self, encs: list[Encoding]) -> Result:
        """Time can always advance: every phase takes at least a tick, and the lowering
        found every chain of instantaneous tasks finite."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        # every phase takes at least its lower bound, which the lowering makes >= 1 tick:
        # that alone (each phase's own window) rules out a phase ending where it starts
        cases = [z3.And(a.end >= a.start + a.item.lo, a.end <= a.start)
                 for e in encs for a in e.actives
                 if isinstance(a.item, Phase) and a.end is not None]
        comment = (f"{self.spec.name}: every chain of instantaneous tasks is finite (the lowering "
                   "terminated on every alternative) and no phase ends on the tick it starts")
        r = self.prove("no timelock", "timelock", z3.Or(*cases) if cases else z3.BoolVal(False),
                       comment, t0, self.spec.loc, encs)
        return r if isinstance(r, Result) else self.result(
            "no timelock", "timelock", "UNKNOWN", "a phase can end on its start tick", t0,
            self.spec.loc)

    def timelocked(self, err: Unsupported) -> Result:
        """The lowering found a loop that takes no time: confirm it in the evaluator."""
        t0 = time.perf_counter()
        try:
            Evaluator(self.spec.task, dt=self.opts.dt).step(_AnyInputs())
        except InstantaneousLoopError as e:
            path = self.dir / "no_timelock.cex.jsonl"
            write_counterexample(path, self.spec, self.opts.dt, [], e.render(),
                                 {"property": "no timelock", "kind": "timelock", "tick": None,
                                  "what": e.message, "events": {}, "readings": {}})
            return self.result("no timelock", "timelock", "VIOLATED",
                               f"time cannot advance: {e.message} ({e.loc})", t0,
                               err.loc or self.spec.loc, engine="lowering+replay",
                               counterexample=str(path))
        except Exception as e:  # the replay could not get there: do not claim it
            return self.result("no timelock", "timelock", "UNKNOWN",
                               f"{err.render()}; not confirmed: {e}", t0, self.spec.loc)
        return self.result("no timelock", "timelock", "UNKNOWN",
                           f"{err.render()}; not confirmed on the first tick", t0, self.spec.loc)

    def deadline(self, p: Deadline, encs: list[Encoding]) -> Result:
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        n = math.floor(p.seconds / self.opts.dt + 1e-9)
        cases = [z3.And(e.formula(), e.end > n) if e.end is not None else e.formula()
                 for e in encs]
        comment = f"{self.spec.name}: every way the task can go ends by tick {n} ({p.seconds:g} s)"
        wcet = self.wcet(encs)
        model = self.prove(p.name, "deadline", z3.Or(*cases), comment, t0, p.loc, encs)
        if isinstance(model, Result):
            model.details["worst_case_seconds"] = wcet
            return model
        for e, c in zip(encs, cases, strict=True):
            if z3.is_true(model.eval(c)):
                r = self.confirm(p.name, "deadline", model, e, n,
                                 lambda s: s.tick >= n and s.status == "running", t0, p.loc,
                                 f"still running at the deadline {p.seconds:g} s")
                r.details["worst_case_seconds"] = wcet
                return r
        return self.result(p.name, "deadline", "UNKNOWN", "the solver's model matched no case",
                           t0, p.loc)

    def state_property(self, p: Always | Never, encs: list[Encoding]) -> Result:
        """``always`` / ``never_``: no tick of any run (from the start to the task's end)
        on which the predicate is false / true."""
        t0 = time.perf_counter()
        self.until = t0 + self.opts.timeout
        cases: list[tuple[Encoding, z3.ArithRef, Translation, z3.BoolRef]] = []
        for e in encs:
            at = z3.Int(f"at!{e.index}")
            tr = translate(p.predicate, e, at, f"p{e.index}")
            bad = tr.formula if isinstance(p, Never) else z3.Not(tr.formula)
            within = [at >= 0] + ([at <= e.end] if e.end is not None else [])
            cases.append((e, at, tr, z3.And(e.formula(), *within, bad)))
        free = sorted({f for _, _, tr, _ in cases for f in tr.free})
        hedge = f" (taking {', '.join(free)} as any value)" if free else ""
        comment = (f"{self.spec.name}: on no tick of any run is {p.describe()!r} broken{hedge}")
        model = self.prove(p.name, p.kind, z3.Or(*[c for *_, c in cases]), comment, t0, p.loc,
                           encs)
        if isinstance(model, Result):
            if free:
                model.details["free"] = free
            return model
        for e, at, tr, c in cases:
            if z3.is_true(model.eval(c)):
                k = _eval(model, at)
                readings = {k: {name: _real_value(model, r) for name, r in tr.sensors.items()}}
                why = (f" (the predicate reads {', '.join(free)}, which the checker does not "
                       "track)") if free else ""
                broken = "its predicate holds" if isinstance(p, Never) else \
                    "its predicate is false"
                return self.confirm(p.name, p.kind, model, e, k + 1,
                                    lambda s: p.name in s.violations, t0, p.loc,
                                    f"{p.kind} {p.name!r} is broken: {broken}", readings, why)
        return self.result(p.name, p.kind, "UNKNOWN", "the solver's model matched no case",
                           t0, p.loc)

    def idle_limits(self, encs: list[Encoding], limits: dict[Any, list[Phase]]
                    ) -> list[dict[str, Any]]:
        """Time limits that can never fire: in no possible run does the limit end its race."""
        out = []
        for (file, line), phases in sorted(limits.items()):
            ids = {id(p) for p in phases}
            fires = [e for e in encs if any(id(w) in ids for w in e.winners)]
            self.until = time.perf_counter() + self.opts.timeout
            if any(self.solve(e.formula())[0] != "unsat" for e in fires):
                continue  # it can fire (or we cannot tell): no warning
            out.append({"message": f"{phases[0].name} can never fire: the task inside always "
                        "ends first", "source": {"file": file, "line": line}})
        return out

    def wcet(self, encs: list[Encoding]) -> float | None:
        """The exact worst-case duration in seconds (None: unbounded or never ends)."""
        worst = 0
        for e in encs:
            if e.end is None:
                return None
            o = z3.Optimize()
            if self.left() <= 0:
                return None
            o.set("timeout", max(1, int(self.left() * 1000)))
            o.add(e.formula())
            h = o.maximize(e.end)
            r = o.check()
            if r != z3.sat:
                if r == z3.unsat:
                    continue
                return None
            v = h.upper()
            if not z3.is_int_value(v):
                return None
            worst = max(worst, v.as_long())
        return worst * self.opts.dt


class _AnyInputs(dict):  # type: ignore[type-arg]
    """Inputs for a one-tick replay: every sensor reads 0."""

    def __missing__(self, key: str) -> float:
        return 0.0

    def get(self, key: str, default: Any = None) -> Any:
        return default


class _Model:
    """A model of a formula solved in its own context; evaluates terms of ours in it."""

    def __init__(self, model: z3.ModelRef, ctx: z3.Context) -> None:
        self.model, self.ctx = model, ctx

    def eval(self, x: z3.ExprRef) -> z3.ExprRef:
        return self.model.eval(x.translate(self.ctx), model_completion=True)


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
            if a.stop is None or end <= _eval(model, a.stop):  # it really ended (not cut off)
                out.setdefault(a.item.env, []).append(end)
    for event, o in enc.occurrences:  # what the assumptions say occurs
        out.setdefault(event, []).append(_eval(model, o))
    return {k: sorted(set(v)) for k, v in out.items()}


def _breaks(events: dict[str, list[int]], assumptions: Any, dt: float) -> str | None:
    """The assumption a witness's event schedule breaks, if any (then it is no
    counterexample: the proof is relative to the assumptions)."""
    for a in assumptions:
        ticks = events.get(a.event, [])
        if isinstance(a, AtMost) and len(ticks) > a.times:
            return a.describe()
        if isinstance(a, NotBefore) and any(t * dt < a.seconds - 1e-9 for t in ticks):
            return a.describe()
        if isinstance(a, MinSeparation) and any((b - t) * dt < a.seconds - 1e-9
                                                for t, b in itertools.pairwise(ticks)):
            return a.describe()
        if isinstance(a, OccursWithin) and not any(a.lo - 1e-9 <= t * dt <= a.hi + 1e-9
                                                   for t in ticks):
            return a.describe()
    return None


def _witness(model: _Model, enc: Encoding, dt: float) -> list[dict[str, Any]]:
    rows = []
    for a in enc.actives:
        rows.append({"phase": a.item.name, "line": a.item.loc.line,
                     "start": _eval(model, a.start) * dt,
                     "end": None if a.end is None else _eval(model, a.end) * dt,
                     "branch": ".".join(str(c) for _, c in a.branch) or "main"})
    return rows


def _check_names(spec: Spec) -> None:
    """An assumption about an event the task never looks at is a spec error (a typo, or a
    stale assumption): refuse it with its line, when the task could be explored whole."""
    req = requirements(spec.task)
    if not req.complete:
        return
    for a in spec.assumptions:
        if a.event not in req.sensors and a.event != "messages":
            known = ", ".join(sorted(req.sensors)) or "none"
            raise SpecError(f"the assumption '{a.describe()}' is about {a.event!r}, which the "
                            f"task {spec.name!r} never reads", a.loc,
                            f"the events and inputs it reads: {known}")


def checked_properties(spec: Spec) -> list[tuple[str, str, SourceLoc]]:
    """``(name, kind, where)`` of every property :func:`check_spec` reports, in its order:
    the three it always checks, then the declared ones."""
    return [("no effector conflict", "conflict", spec.loc), ("no deadlock", "deadlock", spec.loc),
            ("no timelock", "timelock", spec.loc)] + [(p.name, p.kind, p.loc)
                                                      for p in spec.properties]


def automaton(spec: Spec, dt: float) -> tuple[list[Encoding], LowerCtx]:
    """The spec lowered (the run is a scope) and encoded, one encoding per alternative.
    Raises :class:`~checker.lower.Unsupported` (or its :class:`~checker.lower.Timelock`)."""
    never = frozenset(a.event for a in spec.assumptions if isinstance(a, AtMost) and a.times == 0)
    external = spec.robot is not None and spec.robot.has("Messages")
    top = Task("scope", (spec.task,), None, spec.task.loc)
    lctx = LowerCtx(dt, env_never=never)
    alts: list[Alt] = lower(top, lctx)
    return [encode(a, i, list(spec.assumptions), dt, external)
            for i, a in enumerate(alts)], lctx


def check_spec(spec: Spec, module: str, opts: CheckOptions) -> list[Result]:
    """Check every property of ``spec`` (conflict freedom always; declared deadlines)."""
    c = _Checker(spec, module, opts)
    t0 = time.perf_counter()
    external = spec.robot is not None and spec.robot.has("Messages")
    props = checked_properties(spec)
    try:
        with time_limit(opts.timeout, stage="lowering"):  # a task generator that never yields
            _check_names(spec)
            encs, lctx = automaton(spec, opts.dt)
    except StageTimeout as e:
        where = f" (it was running {e.where[0]}:{e.where[1]})" if e.where else ""
        return [c.result(name, kind, "UNKNOWN", f"timeout: {e.message}{where}", t0, loc,
                         engine="lowering") for name, kind, loc in props]
    except Timelock as e:
        return [c.timelocked(e) if kind == "timelock" else c.result(
            name, kind, "UNKNOWN", f"cannot be lowered: {e.render()}", t0, loc,
            engine="lowering") for name, kind, loc in props]
    except Unsupported as e:
        return [c.result(name, kind, "UNKNOWN", f"cannot be lowered: {e.render()}", t0, loc,
                         engine="lowering") for name, kind, loc in props]
    out = [c.conflicts(encs), c.deadlock(encs, external), c.timelock(encs)]
    warnings = [{"message": m, "source": loc.to_json()}
                for loc, m in lctx.notes.get("warnings", [])]
    warnings += c.idle_limits(encs, lctx.notes.get("limits", {}))
    if warnings:
        out[0].details["warnings"] = warnings
    for p in spec.properties:
        if isinstance(p, Deadline):
            out.append(c.deadline(p, encs))
        elif isinstance(p, (Always, Never)):
            out.append(c.state_property(p, encs))
        else:
            out.append(c.result(p.name, p.kind, "UNKNOWN", f"{p.kind} properties are not checked",
                                t0, p.loc))
    return out

