"""The oracle of the differential harness: check one drawn spec, run it, judge the verdicts.

:func:`judge` builds a :class:`~checker.difftest.grammar.SpecTerm` into a spec module,
checks it (:func:`checker.check.check_spec`, every property within its time budget), runs
the reference evaluator (:class:`frob_spec.Evaluator`) on environments within the
assumptions and on some that break one on purpose, for :data:`~grammar.BOUND` ticks each,
and reports a :class:`Finding` for every disagreement:

* ``proven-broken``: a run within the assumptions breaks a PROVEN property: a conflict
  (a tick with ``conflicts``), a deadline (still running at it), a deadlock (a wait that
  can never end: see :func:`deadlock`), a timelock (``InstantaneousLoopError``), an
  ``always`` / ``never_`` monitor (a tick with ``violations``);
* ``non-member``: the cross-check (:func:`checker.crosscheck.crosscheck`, its membership
  test and phase windows) raises a soundness alarm on a run;
* ``worst-case``: a run lasts longer than the worst case a deadline result states;
* ``proven-refused``: the evaluator stops a run within the assumptions with an error of the
  spec (a task started under a name another one holds) while a property is PROVEN;
* ``counterexample``: a VIOLATED verdict's counterexample, its inputs fed back to the
  evaluator, does not show the violation;
* ``assumption-alarm``: a run within the assumptions gets an assumption alarm, or one that
  visibly breaks an assumption gets none (the cross-check and the harness disagree on
  what a run's environment is);
* ``crash``: the checker, the cross-check or the evaluator raised where it must not.

A run judges only what a finite run shows: a deadlock is seen only when every active task
is a wait nothing can end any more (or one wait can never end and nothing can cut it off).
"""

from __future__ import annotations

import math
import tempfile
import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from checker.check import CheckOptions, check_spec
from checker.difftest.environment import Env, break_env, classify, draw_env, input_name
from checker.difftest.grammar import BOUND, DT, SENSORS, Chooser, SpecTerm
from checker.difftest.render import build, render
from checker.result import Result
from frob_spec.contract import ContractBreak
from frob_spec.errors import FrobError, InstantaneousLoopError, SpecError
from frob_spec.evaluator import Evaluator, Step
from frob_spec.properties import AtMost, Deadline, Spec

__all__ = ["Finding", "Run", "Judgement", "judge", "run_env", "deadlock", "SOUNDNESS"]

SOUNDNESS = ("proven-broken", "non-member", "worst-case", "proven-refused")
"""The kinds of finding that are wrong verdicts (a proof a run refutes)."""


@dataclass(frozen=True)
class Finding:
    """One disagreement between the checker and the reference semantics."""

    kind: str
    prop: str | None  # the property's name, when the finding is about one
    message: str
    env: int | None = None

    @property
    def soundness(self) -> bool:
        return self.kind in SOUNDNESS

    def signature(self) -> str:
        """What kind of wrong it is, without the run's particulars (for grouping)."""
        return f"{self.kind}:{_prop_kind(self.prop)}"

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "property": self.prop, "message": self.message,
                "env": self.env}


def _prop_kind(p: str | None) -> str:
    if p is None:
        return "-"
    if p.startswith("d") and p[1:].isdigit():
        return "deadline"
    if p.startswith("p") and p[1:].isdigit():
        return "monitor"
    return p.replace("no ", "").replace("effector ", "")


@dataclass
class Run:
    """One evaluator run: its steps, how it stopped, and what it shows."""

    env: Env
    steps: list[Step]
    timelock: str | None = None  # the InstantaneousLoopError, if the run raised one
    refused: str | None = None  # another error of the spec the evaluator raised
    crashed: str | None = None  # a Python error inside the spec's own functions
    deadlock: str | None = None  # why the run can never end, if a finite run shows it
    breaks: list[ContractBreak] = field(default_factory=list)  # declared contracts it broke

    @property
    def done_at(self) -> int | None:
        if self.steps and self.steps[-1].status in ("done", "failed"):
            return self.steps[-1].tick
        return None

    @property
    def complete(self) -> bool:
        """Ran its whole window (or ended) without an error."""
        return self.timelock is None and self.refused is None and self.crashed is None


@dataclass
class Judgement:
    """What :func:`judge` found for one spec."""

    term: SpecTerm
    source: str
    verdicts: dict[str, str] = field(default_factory=dict)
    reasons: dict[str, str] = field(default_factory=dict)
    findings: list[Finding] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    envs: list[Env] = field(default_factory=list)
    runs: int = 0
    seconds: float = 0.0
    skipped: bool = False  # too big to judge (see ``notes``)

    @property
    def ok(self) -> bool:
        return not self.findings

    @property
    def soundness(self) -> list[Finding]:
        return [f for f in self.findings if f.soundness]

    def to_json(self) -> dict[str, Any]:
        return {"term": repr(self.term), "source": self.source, "verdicts": self.verdicts,
                "reasons": self.reasons, "findings": [f.to_json() for f in self.findings],
                "notes": self.notes, "envs": [e.to_json() for e in self.envs],
                "runs": self.runs, "seconds": round(self.seconds, 3), "skipped": self.skipped}


# -- running ----------------------------------------------------------------------------------

def run_env(spec: Spec, env: Env, ticks: int = BOUND) -> Run:
    """Run ``spec`` in the evaluator on ``env`` for ``ticks`` ticks (or until it ends)."""
    ev = Evaluator(spec.task, dt=DT, robot=spec.robot, monitors=spec.monitors())
    run = Run(env, [], breaks=ev.contract_breaks)  # the evaluator's own list, as it grows
    # messages come from outside only on a robot with Messages (as the checker has it)
    outside = spec.robot is not None and spec.robot.has("Messages")
    for k in range(ticks):
        inputs = env.inputs(k)
        if not outside:
            inputs.pop("messages", None)
        try:
            s = ev.step(inputs)
        except InstantaneousLoopError as e:
            run.timelock = e.render()
            return run
        except FrobError as e:
            run.refused = e.render()
            return run
        except Exception as e:
            run.crashed = f"{type(e).__name__}: {e}"
            return run
        run.steps.append(s)
        if ev.done:
            return run
    run.deadlock = deadlock(ev, spec, env)
    return run


_CUTTERS = ("RaceInst", "TillInst", "TillBInst", "TimeLimitInst", "NamedInst", "_SpawnParent",
            "_HandlerParent", "_RestoreParent")
"""Instances that may end a task below them from outside (a race partner, a bound, an
interrupt or terminate, a scope's end): a wait below one of them may still be cut."""


def deadlock(ev: Evaluator, spec: Spec, env: Env) -> str | None:
    """Why the run can never end, if the evaluator's state shows it: every active task is
    a wait nothing can end any more (no task is left to send, resume or time out), or one
    is a wait for an event that can never occur (``never()``, or one the assumptions allow
    no more of) with nothing above it that could cut it off."""
    if ev.status != "running" or ev.top is None or ev.outbox or ev.impulses:
        return None
    leaves: list[tuple[tuple[str, ...], Any]] = []
    ev.top.active((), leaves)
    if not leaves:
        return None
    last = ev.ctx.tick
    spent = {e: sum(1 for t, _ in occ if t <= last) for e, occ in env.events.items()}
    exhausted = {input_name(a.event) for a in spec.assumptions
                 if isinstance(a, AtMost) and spent.get(a.event, 0) >= a.times}
    external = spec.robot is not None and spec.robot.has("Messages")
    why: list[str] = []
    for _, inst in leaves:
        kind = type(inst).__name__
        if _watched(inst, exhausted, external):
            return None  # a bound or a termination above it is not a leaf: it may still end
        if kind == "PrimInst" and inst.node.args[0] is None:
            if _dead(inst.node.args[1], exhausted):
                w = f"{inst.label} (line {inst.node.loc.line}) waits for an event that can " \
                    "never occur"
                if not _cuttable(inst):
                    return w
                why.append(w)
            elif _quiet(inst.node.args[1]) and not external:
                why.append(f"{inst.label} (line {inst.node.loc.line}) waits for a message")
            elif _frozen(inst.node.args[1]) and inst.started < last:
                # checked since it started and not met: what it reads changes only when
                # some task moves, and none can
                why.append(f"{inst.label} (line {inst.node.loc.line}) waits for a condition "
                           "nothing can change any more")
            else:
                return None
        elif kind == "ReceiveInst" and not external:
            why.append(f"{inst.label} (line {inst.node.loc.line}) waits for a message")
        elif kind == "NamedInst":
            why.append(f"{inst.label} is suspended")
        else:
            return None
    return "nothing can move any more: " + "; ".join(why)


def _watched(inst: Any, exhausted: set[str], external: bool) -> bool:
    """Whether an instance above ``inst`` watches a termination of its own that may still
    come (a time limit; a ``till`` on an event that can occur, or on a message someone may
    still send: none, when every task waits)."""
    p = getattr(inst, "parent", None)
    while p is not None:
        kind = type(p).__name__
        if kind in ("TimeLimitInst", "TillBInst"):
            return True
        if kind == "TillInst":
            e = p.node.args[1]
            if not (_dead(e, exhausted) or (_quiet(e) and not external)):
                return True
        p = getattr(p, "parent", None)
    return False


def _cuttable(inst: Any) -> bool:
    p = getattr(inst, "parent", None)
    while p is not None:
        if type(p).__name__ in _CUTTERS:
            return True
        p = getattr(p, "parent", None)
    return False


def _dead(e: Any, exhausted: set[str]) -> bool:
    """Whether event ``e`` can never occur again."""
    op = e.op
    if op == "never":
        return True
    if op == "sensor":
        return str(e.data) in exhausted
    if op in ("filter", "map", "once", "snapshot"):
        return _dead(e.args[0], exhausted)
    if op in ("merge", "merge_with"):
        return all(_dead(a, exhausted) for a in e.args)
    return False


# what a condition may read and still not change while every task waits
_FROZEN = frozenset({"const", "lift", "if", "status", "db", "state", "commanded", "commanding"})


def _frozen(e: Any) -> bool:
    """Whether ``e`` is a condition (``when`` / ``holds``) over nothing but the run's own
    state and constants: no reading, no clock."""
    from frob_spec.walk import iter_nodes

    return e.op in ("when", "holds") and {n.op for n in iter_nodes(e.args[0])} <= _FROZEN


def _quiet(e: Any) -> bool:
    """Whether ``e`` occurs only when a message arrives (and nothing else moves it)."""
    op = e.op
    if op == "message":
        return True
    if op in ("filter", "map", "once", "snapshot"):
        return _quiet(e.args[0])
    if op in ("merge", "merge_with"):
        return all(_quiet(a) for a in e.args)
    return False


# -- traces -----------------------------------------------------------------------------------

def _trace(spec: Spec, steps: Sequence[Step]) -> Any:
    from frob_spec.recording import trace_header
    from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, to_json_value

    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **trace_header(spec, DT)})
    return Trace(header=head, ticks=[to_json_value(s.to_record()) for s in steps],  # type: ignore[arg-type,misc]
                 end=None)


# -- judging ------------------------------------------------------------------------------------

def judge(term: SpecTerm, folder: Path | None = None, *, env_chooser: Chooser | None = None,
          envs: Sequence[Env] | None = None, inside_runs: int = 3, outside_runs: int = 1,
          timeout: float = 1.0, crosscheck_timeout: float = 2.0,
          max_ways: int = 64) -> Judgement:
    """Check ``term``'s spec, run it on environments and report every disagreement.

    ``envs``: the environments to run (as drawn before); otherwise ``inside_runs`` within
    the assumptions and ``outside_runs`` breaking one, drawn from ``env_chooser``.
    ``timeout``: seconds per property of the check; a spec that lowers to more than
    ``max_ways`` alternatives is not judged (``skipped``).
    """
    if folder is None:
        with tempfile.TemporaryDirectory() as d:
            return judge(term, Path(d), env_chooser=env_chooser, envs=envs,
                         inside_runs=inside_runs, outside_runs=outside_runs, timeout=timeout,
                         crosscheck_timeout=crosscheck_timeout, max_ways=max_ways)
    t0 = time.perf_counter()
    term = _drop_unread(term, folder)
    j = Judgement(term, render(term))
    try:
        spec, _ = build(term, folder)
    except Exception as e:  # the grammar made a module that does not load: its bug
        j.findings.append(Finding("crash", None, f"the drawn spec does not load: {e}"))
        return j
    if _too_big(spec, max_ways):
        # encoding that many ways takes long, with no budget of its own: not judged here
        j.notes.append(f"too big: more than {max_ways} ways to go")
        j.skipped = True
        j.seconds = time.perf_counter() - t0
        return j
    try:
        results = check_spec(spec, "difftest", CheckOptions(dt=DT, timeout=timeout,
                                                             out=folder / "check"))
    except SpecError as e:
        j.notes.append(f"the checker refused the spec: {e.render()}")
        j.seconds = time.perf_counter() - t0
        return j
    except Exception:
        j.findings.append(Finding("crash", None, "the checker raised:\n" +
                                  traceback.format_exc(limit=6)))
        j.seconds = time.perf_counter() - t0
        return j
    by = {r.property: r for r in results}
    j.verdicts = {r.property: r.verdict for r in results}
    j.reasons = {r.property: r.reason for r in results}
    for r in results:
        if r.verdict == "VIOLATED":
            j.findings += _counterexample(spec, r)
    if envs is None:
        from checker.difftest.grammar import RandomChooser

        ch = env_chooser or RandomChooser(repr(term))
        drawn: list[Env] = []
        for _ in range(inside_runs):
            env = draw_env(ch, term, spec)
            if env is None:
                j.notes.append("no environment meets the assumptions")
                break
            drawn.append(env)
        for i in range(outside_runs):
            if drawn:
                out = break_env(ch, term, spec, drawn[i % len(drawn)])
                if out is not None:
                    drawn.append(out)
        envs = drawn
    j.envs = [classify(spec, e) for e in envs]  # within the assumptions, or which one not
    for i, env in enumerate(j.envs):
        run = run_env(spec, env)
        j.runs += 1
        j.findings += _judge_run(spec, by, run, i, crosscheck_timeout)
    j.seconds = time.perf_counter() - t0
    return j


def _too_big(spec: Spec, limit: int) -> bool:
    """Whether the spec's task lowers to more than ``limit`` ways (an estimate: lowered
    with no assumption, which can only add ways)."""
    from checker.lower import Unsupported
    from checker.lowering import alternatives

    try:
        alternatives(spec, DT, max_paths=limit)
    except Unsupported as e:
        return "ways" in e.message and "more than" in e.message
    except Exception:
        return False
    return False


def _drop_unread(term: SpecTerm, folder: Path) -> SpecTerm:
    """``term`` without assumptions on events its task never reads (``check`` refuses an
    assumption about an event the task never looks at, as a spec error)."""
    if not term.assumptions:
        return term
    from frob_spec.explore import requirements

    try:
        spec, _ = build(replace(term, assumptions=()), folder, "probe")
        req = requirements(spec.task)
    except Exception:
        return term
    if not req.complete:
        return term
    keep = tuple(a for a in term.assumptions if input_name(a[1]) in req.sensors)
    return term if keep == term.assumptions else replace(term, assumptions=keep)


def _proven(by: dict[str, Result], name: str) -> bool:
    r = by.get(name)
    return r is not None and r.verdict == "PROVEN"


def _judge_run(spec: Spec, by: dict[str, Result], run: Run, i: int,
               xtimeout: float) -> list[Finding]:
    out: list[Finding] = []
    env = run.env
    if run.crashed is not None:
        return [Finding("crash", None, f"the evaluator run raised {run.crashed}", i)]
    if run.refused is not None:
        # the evaluator stopped the run with an error of the spec (a name spawned twice
        # ...): there is no run to compare, but a proof of a spec whose run stops with an
        # error within the assumptions is wrong (check and run must agree on what it is)
        proven = sorted(p for p, r in by.items() if r.verdict == "PROVEN")
        if env.broken is None and proven:
            return [Finding("proven-refused", None, f"the evaluator stopped the run with an "
                            f"error ({run.refused.splitlines()[0]}) while the checker proved "
                            f"{', '.join(proven)}", i)]
        return []
    # a run that broke a declared contract is outside what the proofs assume: whether it is
    # a run of the automaton, or keeps the properties, says nothing (the cross-check's rule,
    # checker.crosscheck._window_alarm); a stay outside its own window still does
    broke = min((b.tick for b in run.breaks), default=None)
    within = env.broken is None and broke is None
    if within:
        out += _properties(spec, by, run, i)
    try:
        from checker.crosscheck import crosscheck, membership

        # an evaluator run on scripted inputs has no sampling slack: the encoding claims it
        # to the tick
        x = crosscheck(spec, _trace(spec, run.steps), list(by.values()), timeout=xtimeout,
                       slack=0)
    except FrobError as e:
        return [*out, Finding("crash", None, f"the cross-check refused the run: {e.render()}",
                              i)]
    except Exception:
        return [*out, Finding("crash", None, "the cross-check raised:\n" +
                              traceback.format_exc(limit=6), i)]
    for a in x.alarms:
        if a.cause == "soundness" and (broke is None or (a.tick < broke and not membership(a))):
            out.append(Finding("non-member", a.property, a.message, i))
        elif a.cause == "assumption" and env.broken is None:
            out.append(Finding("assumption-alarm", None, "a run within the assumptions got an "
                               f"assumption alarm: {a.message}", i))
        elif a.cause == "contract" and broke is None:
            out.append(Finding("non-member", None, "a contract alarm on a run that kept every "
                               f"declared contract: {a.message}", i))
    if env.broken is not None and run.steps:
        what, at = env.broken
        if at <= run.steps[-1].tick and not any(a.cause == "assumption" for a in x.alarms):
            out.append(Finding("assumption-alarm", None, f"the run breaks {what} at tick {at} "
                               "but the cross-check raised no assumption alarm", i))
    return out


def _properties(spec: Spec, by: dict[str, Result], run: Run, i: int) -> list[Finding]:
    """The PROVEN properties this run within the assumptions breaks, and the worst cases
    it exceeds."""
    out: list[Finding] = []
    steps = run.steps
    if run.timelock is not None and _proven(by, "no timelock"):
        out.append(Finding("proven-broken", "no timelock", "PROVEN, but the evaluator raised "
                           f"{run.timelock}", i))
    hit = next((s for s in steps if s.conflicts), None)
    if hit is not None and _proven(by, "no effector conflict"):
        c = hit.conflicts[0]
        out.append(Finding("proven-broken", "no effector conflict", f"PROVEN, but at tick "
                           f"{hit.tick} {c.effector} is written by {' and '.join(c.writers)}",
                           i))
    if run.deadlock is not None and _proven(by, "no deadlock"):
        out.append(Finding("proven-broken", "no deadlock", f"PROVEN, but after {BOUND} ticks "
                           f"{run.deadlock}", i))
    for p in spec.properties:
        if isinstance(p, Deadline):
            n = math.floor(p.seconds / DT + 1e-9)
            late = next((s for s in steps if s.tick >= n and s.status == "running"), None)
            if late is not None and _proven(by, p.name):
                out.append(Finding("proven-broken", p.name, f"PROVEN (ends within {n} ticks), "
                                   f"but the run is still running at tick {late.tick}", i))
            wc = by[p.name].details.get("worst_case_seconds") if p.name in by else None
            if wc is not None and run.complete:
                lasted = run.done_at if run.done_at is not None else BOUND
                if round(wc / DT) < lasted:
                    out.append(Finding("worst-case", p.name, f"the worst case is {wc:g} s "
                                       f"({round(wc / DT)} ticks), but the run "
                                       f"{'took' if run.done_at is not None else 'ran for'} "
                                       f"{lasted} ticks", i))
        elif p.kind in ("always", "never"):
            bad = next((s for s in steps if p.name in s.violations), None)
            if bad is not None and _proven(by, p.name):
                out.append(Finding("proven-broken", p.name, f"PROVEN, but its predicate is "
                                   f"broken at tick {bad.tick}", i))
    return out


def _counterexample(spec: Spec, r: Result) -> list[Finding]:
    """The counterexample of a VIOLATED ``r``, its inputs fed back to the evaluator, must
    show the violation."""
    from frob_spec.trace import read_trace

    if r.counterexample is None or not Path(r.counterexample).is_file():
        return [Finding("counterexample", r.property, "VIOLATED without a counterexample file")]
    try:
        trace = read_trace(r.counterexample)
    except FrobError as e:
        return [Finding("counterexample", r.property, f"its counterexample does not read: {e}")]
    ev = Evaluator(spec.task, dt=DT, monitors=spec.monitors())
    inputs = [rec.get("inputs", {}) for rec in trace.ticks]
    cex = trace.header.get("counterexample") or {}
    if r.kind == "timelock":  # the tick that never ends is not in the trace: its readings are
        k = cex.get("tick") or 0
        held = (cex.get("readings") or {}).get(str(k))
        # every sensor held at the one value the checker's replay gave them all
        v = next(iter(held.values()), 0.0) if held else 0.0
        base = {**dict.fromkeys(SENSORS, v), **(held or {})}
        inputs = [*({**base, **x} for x in inputs[:k]), base]
    steps: list[Step] = []
    try:
        for inp in inputs:
            steps.append(ev.step(inp))
            if ev.done:
                break
    except InstantaneousLoopError:
        if r.kind == "timelock":
            return []
        return [Finding("counterexample", r.property, "replaying its counterexample raised an "
                        "instantaneous loop error instead")]
    except Exception as e:
        return [Finding("counterexample", r.property, f"replaying its counterexample raised "
                        f"{type(e).__name__}: {e}")]
    shown = False
    if r.kind == "conflict":
        shown = any(s.conflicts for s in steps)
    elif r.kind == "deadline":
        p = next(p for p in spec.properties if p.name == r.property)
        assert isinstance(p, Deadline)
        n = math.floor(p.seconds / DT + 1e-9)
        shown = any(s.tick >= n and s.status == "running" for s in steps)
    elif r.kind in ("always", "never"):
        shown = any(r.property in s.violations for s in steps)
    elif r.kind == "deadlock":
        # a finite trace shows the wait it names still going on at its end; that it never
        # ends is the checker's structural argument
        line = r.source.get("line")
        shown = bool(steps) and steps[-1].status == "running" and any(
            a.line == line and Path(a.file).name == Path(str(r.source.get("file"))).name
            for a in steps[-1].active)
    elif r.kind == "timelock":
        shown = False
    if shown:
        return []
    return [Finding("counterexample", r.property, f"VIOLATED ({r.reason}), but its "
                    "counterexample fed back to the evaluator does not show it")]

