"""Cross-checking a recorded run against the lowered automaton and the proofs.

A proof says: no run of the lowered automaton (within the controller contracts and
the assumptions) breaks the property. It covers a physics run only if that run *is*
a run of the automaton. So a trace is checked in three layers, each tick mapped to
the automaton by the tasks active on it (a task's source line names its phase):

1. **the world** — the environment events of the trace against the spec's
   assumptions (``at_most``, ``not_before``, ``min_separation``, ``occurs_within``);
2. **each phase** — every stretch of ticks a task was active is a dwell in its
   phase's location, and must lie within the phase's window ``[lo, hi]`` (one tick
   of sampling slack each way; a phase that something may cut off may end early);
3. **the whole run** — the observed start and end ticks, laid on the encoding's
   start and end variables, and the tick the task ended on (a tick record ``done``), on
   the alternative's end, must satisfy some alternative's constraints (z3): the order,
   the races, the parallel starts, the assumptions together;

and then every PROVEN property is evaluated on every tick (a conflict, still running
past a deadline, a broken ``always`` / ``never``), and its certificate is re-checked.

A finding is an :class:`Alarm` with one of three causes. ``assumption``: the world broke
an assumption, so from that tick on the proofs say nothing about the run. ``contract``:
a controller took longer (or shorter) than its contract allows, so again the proof does
not cover the run; the alarm says which contract and by how much. ``soundness``: the run
stayed within the assumptions and contracts and still left the automaton, or broke a
proven property — the lowering or the proof is wrong, a bug to report.
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import z3

from checker.certificate import forget as forget_answers
from checker.certificate import recheck
from checker.encode import Active, Encoding
from checker.ir import Iter, Loop, Phase, Seq, min_ticks, nodes
from checker.lower import Unsupported
from checker.lowering import automaton
from checker.lowering import forget as forget_lowerings
from checker.result import Result
from frob_spec.errors import FrobError
from frob_spec.event import occurs
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.properties import (
    Deadline,
    Spec,
)
from frob_spec.ticks import last_tick_at_or_before, tick_at
from frob_spec.trace import Trace

__all__ = ["Cause", "Alarm", "CrossCheck", "Stay", "ForeignTrace", "refuse_foreign", "crosscheck",
           "stays", "membership", "forget"]

Cause = Literal["assumption", "contract", "soundness"]

SLACK = 1
"""Ticks of sampling slack allowed at each phase boundary."""


@dataclass(frozen=True)
class Alarm:
    """One way the run is not covered by, or contradicts, the proofs."""

    cause: Cause
    tick: int
    property: str | None
    message: str
    details: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {"cause": self.cause, "tick": self.tick, "property": self.property,
                "message": self.message, "details": self.details}


@dataclass
class CrossCheck:
    """The outcome of cross-checking one trace."""

    spec: str
    ticks: int
    alarms: list[Alarm] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)  # what was checked, for the report
    notes: list[str] = field(default_factory=list)  # what could not be, and why

    @property
    def ok(self) -> bool:
        return not self.alarms

    def first(self, cause: Cause) -> Alarm | None:
        found = [a for a in self.alarms if a.cause == cause]
        return min(found, key=lambda a: a.tick) if found else None

    def to_json(self) -> dict[str, Any]:
        return {"spec": self.spec, "ticks": self.ticks, "ok": self.ok,
                "alarms": [a.to_json() for a in self.alarms], "checked": self.checked,
                "notes": self.notes}


@dataclass(frozen=True)
class Stay:
    """A stretch of ticks ``first..last`` on which one task (by source line) was active;
    ``open``: it was still active on the trace's last tick."""

    task: str
    file: str
    line: int
    path: str
    first: int
    last: int
    open: bool
    since: int | None = None  # the tick the trace says the task started (older traces: None)

    @property
    def where(self) -> tuple[str, int]:
        return os.path.basename(self.file), self.line

    @property
    def ticks(self) -> int:
        return self.last - self.first + 1


def stays(ticks: Sequence[dict[str, Any]]) -> list[Stay]:
    """Every maximal stretch of ticks on which one run of an active task stayed: a task
    that ended and started again on one tick (its entry's ``since`` changed) is two."""
    out: list[Stay] = []
    running: dict[tuple[str, int, str, str, int], int] = {}
    last = ticks[-1]["tick"] if ticks else -1
    prev: dict[tuple[str, int, str, str, int], dict[str, Any]] = {}
    for rec in ticks:
        k = rec["tick"]
        now = {(a["file"], a["line"], a["path"], a["branch"], a.get("since", -1)): a
               for a in rec["active"]}
        for key in [x for x in running if x not in now]:
            a = prev[key]
            out.append(Stay(a["task"], a["file"], a["line"], a["path"], running.pop(key), k - 1,
                            False, a.get("since")))
        for key, a in now.items():
            running.setdefault(key, k)
            prev[key] = a
    for key, start in running.items():
        a = prev[key]
        out.append(Stay(a["task"], a["file"], a["line"], a["path"], start, last, True,
                        a.get("since")))
    return sorted(out, key=lambda s: (s.first, s.line, s.path))


def _before(seen: list[Stay], tick: int) -> list[Stay]:
    """The stays as the run had them before ``tick``: what goes on from ``tick`` (where the
    world broke an assumption, which may end a task early or late) is not covered, so a
    stay that lasts until then is still open there, and a later one is not there at all."""
    out = []
    for s in seen:
        if s.first >= tick:
            continue
        if s.open or s.last + 1 >= tick:
            s = dataclasses.replace(s, open=True, last=min(s.last, tick - 1))
        out.append(s)
    return out


def _events(ticks: Sequence[dict[str, Any]], names: set[str]) -> dict[str, list[int]]:
    """The ticks each event occurred at: the tick's ``events``, and for the ``names`` the
    assumptions are about, an input present on the tick (an event input is there only on
    the tick it occurs, which is how an event of the spec's own making shows), by the
    evaluator's rule of what an occurrence is (:func:`frob_spec.event.occurs`: a value of
    ``0`` or ``False``, a bump straight ahead, is one)."""
    out: dict[str, list[int]] = {}
    for rec in ticks:
        inputs = rec.get("inputs", {})
        seen = set(rec.get("events", {}))
        seen |= {n for n in names if occurs(inputs.get(n))}
        for name in seen:
            out.setdefault(name, []).append(rec["tick"])
    return out


def _assumption_alarms(spec: Spec, events: dict[str, list[int]], dt: float,
                       last: int) -> list[Alarm]:
    out = []
    for a in spec.assumptions:
        tick = a.broken_at(events.get(a.event, []), dt, horizon=last)  # the trace ends there
        if tick is not None:
            out.append(Alarm("assumption", tick, None,
                             f"the world broke the assumption '{a.describe()}' at "
                             f"{tick * dt:g} s (tick {tick}): from here the proofs do not "
                             "cover this run", {"assumption": a.to_json()}))
    return out


def _phases_by_line(encs: list[Encoding]) -> dict[tuple[str, int], list[tuple[int, Active]]]:
    out: dict[tuple[str, int], list[tuple[int, Active]]] = {}
    for i, e in enumerate(encs):
        for a in e.actives:
            if isinstance(a.item, Phase):
                key = (os.path.basename(a.item.loc.file), a.item.loc.line)
                out.setdefault(key, []).append((i, a))
    return out


def _repeatable(encs: list[Encoding]) -> set[tuple[str, int]]:
    """Source lines whose phase may follow itself with no tick between — a loop's body whose
    other parts take no time, or one line run twice in a row with only instant steps
    between: a trace without ``since`` shows such back-to-back runs as one stay."""
    out: set[tuple[str, int]] = set()

    def key(p: Phase) -> tuple[str, int]:
        return os.path.basename(p.loc.file), p.loc.line

    for e in encs:
        for n in nodes(e.alt.node):
            if isinstance(n, (Loop, Iter)):
                rest = min_ticks(n.body)
                out |= {key(p) for p in nodes(n.body) if isinstance(p, Phase) and rest <= p.lo}
            elif isinstance(n, Seq):
                last: dict[tuple[str, int, str], int] = {}
                gap = 0  # ticks at least, since the start of the sequence
                for item in n.items:
                    gap += min_ticks(item)
                    if isinstance(item, Phase):
                        k = (*key(item), item.name)
                        if last.get(k) == gap - min_ticks(item):
                            out.add(k[:2])  # only instant steps since its last run
                        last[k] = gap
    return out


def _cuttable(a: Active) -> bool:
    """Whether something other than its own end may stop the phase (a lost race, a time
    bound, the end of the scope that spawned it): then it may end before ``lo``."""
    return a.stop is not None and (a.end is None or not a.stop.eq(a.end))


def _window_alarm(s: Stay, cands: list[tuple[int, Active]], dt: float,
                  slack: int = SLACK) -> Alarm | None:
    """The stay against its phase's windows: fine if some candidate phase allows it. A
    phase's window is its own end's (of a derived contract, or of the events that end it)
    and, with a declared contract, that contract's too: a stay that keeps the first and
    breaks the second broke the contract; one that breaks the first, the lowering."""
    own: list[tuple[Phase, str, int]] = []  # (phase, "long" / "short", the bound in ticks)
    declared: list[tuple[Phase, str, int]] = []
    for _, a in cands:
        p = a.item
        assert isinstance(p, Phase)
        cut = not s.open and not _cuttable(a) and p.ends
        if p.hi is not None and not a.frozen and s.ticks > p.hi + slack:
            own.append((p, "long", p.hi))
        elif cut and s.ticks < p.lo - slack:
            own.append((p, "short", p.lo))
        elif p.declared is None:
            return None
        elif p.declared[1] is not None and not a.frozen and s.ticks > p.declared[1] + slack:
            declared.append((p, "long", p.declared[1]))
        elif cut and s.ticks < p.declared[0] - slack:
            declared.append((p, "short", p.declared[0]))
        else:
            return None
    p, how, limit = (declared or own)[0]
    by = abs(s.ticks - limit) * dt
    took = f"{s.task} ({s.file.rsplit('/', 1)[-1]}:{s.line}) was active {s.ticks * dt:g} s " \
           f"from {s.first * dt:g} s (tick {s.first})"
    bound = f"{'at most' if how == 'long' else 'at least'} {limit * dt:g} s"
    details = {"task": s.task, "line": s.line, "first": s.first, "last": s.last,
               "seconds": round(s.ticks * dt, 6), "bound": bound, "by_seconds": round(by, 6)}
    # the first tick the window no longer allows: one past the bound (and its slack)
    tick = s.first + (limit + slack + 1 if how == "long" else s.ticks)
    if declared or (p.contract is not None and p.declared is None):  # a derived contract
        details["contract"] = p.contract
        if declared:
            # an automaton held to a declared contract may have no run of anything that
            # leads up to breaking it (nothing can end the task in time, so every prefix
            # bound for it is already outside): whether the run is a run of the automaton
            # says nothing then, from its first tick
            details["dooms"] = True
        pct = f" ({100 * by / max(dt, limit * dt):.0f} %)"
        cover = "this run" if declared else "this run from here"
        return Alarm("contract", tick, None,
                     f"a controller broke its contract: {took}; its contract ({p.contract}) "
                     f"allows {bound}: {'over' if how == 'long' else 'under'} by {by:g} s{pct}. "
                     f"The proofs do not cover {cover}.", details)
    why = p.why or "its timing"
    return Alarm("soundness", tick, None,
                 f"BUG: {took}, but the lowered automaton allows {bound} for it ({why}); the "
                 "lowering is wrong — please report this trace", details)


def _covers(a: Active, s: Stay, slack: int = SLACK) -> z3.BoolRef:
    """The encoding's occurrence ``a`` is active exactly on the stay's ticks (± slack)."""
    terms = [a.start >= s.first - slack, a.start <= s.first + slack]
    if s.open:
        if a.stop is not None:
            terms.append(a.stop >= s.last + 1 - slack)
    elif a.stop is None:
        return z3.BoolVal(False)  # it never stops in the automaton, but it did stop
    else:
        terms += [a.stop >= s.last + 1 - slack, a.stop <= s.last + 1 + slack]
    return z3.And(*terms)


def _member(encs: list[Encoding], by_line: dict[tuple[str, int], list[tuple[int, Active]]],
            pinned: list[Stay], until: float, slack: int = SLACK,
            done: int | None = None) -> str:
    """``sat`` if some alternative has a run through every pinned stay (and, ``done`` given,
    ends on that tick), ``unsat`` if none, ``unknown`` if the solver could not tell by
    ``until`` (a ``perf_counter`` time)."""
    lines = {s.where for s in pinned}
    answer = "unsat"
    ctx: z3.Context | None = None  # one per question (making a context costs more than a query)
    for i, e in enumerate(encs):
        mine = {key: [a for j, a in by_line.get(key, []) if j == i] for key in lines}
        if any(not v for v in mine.values()):
            continue  # a task ran that this alternative does not have
        if done is not None and e.end is None:
            continue  # the run ended, and this alternative never does
        left = until - time.perf_counter()
        if left <= 0:
            return "unknown"
        ctx = ctx or z3.Context()
        solver = z3.SimpleSolver(ctx=ctx)
        solver.set("timeout", max(1, int(left * 1000)))
        f = z3.And(e.formula(), *[z3.Or(*[_covers(a, s, slack) for a in mine[s.where]])
                                  for s in pinned])
        if done is not None and e.end is not None:
            f = z3.And(f, e.end >= done - slack, e.end <= done + slack)
        solver.add(f.translate(ctx))
        r = solver.check()
        if r == z3.sat:
            return "sat"
        if r == z3.unknown:
            answer = "unknown"
    return answer


def _property_alarms(spec: Spec, ticks: Sequence[dict[str, Any]], dt: float,
                     proven: list[Result], slack: int = SLACK) -> list[tuple[Result, int, str]]:
    """(result, tick, what) for each PROVEN property the run visibly breaks."""
    deadlines = {p.name: p for p in spec.properties if isinstance(p, Deadline)}
    out = []
    for r in proven:
        hit: tuple[int, str] | None = None
        if r.kind == "conflict":
            for rec in ticks:
                if rec["conflicts"]:
                    c = rec["conflicts"][0]
                    hit = rec["tick"], f"{c['effector']} written by {' and '.join(c['writers'])}"
                    break
        elif r.kind == "deadline" and r.property in deadlines:
            n = last_tick_at_or_before(deadlines[r.property].seconds, dt)
            for rec in ticks:
                if rec["tick"] >= n + slack and rec["status"] == "running":
                    hit = rec["tick"], f"still running at {rec['tick'] * dt:g} s"
                    break
        elif r.kind in ("always", "never"):
            for rec in ticks:
                if r.property in rec.get("violations", ()):
                    hit = rec["tick"], "its predicate is broken on this tick"
                    break
        if hit is not None:
            out.append((r, *hit))
    return out


class ForeignTrace(FrobError, ValueError):
    """The trace is not a run of the spec as it is now: of another spec (*foreign*), of an
    older version of it or of the tool (*stale*), or with a header that does not fit its
    ticks. Nothing it shows is about the proofs, so no alarm is computed."""


def refuse_foreign(spec: Spec, trace: Trace, name: str = "the trace") -> None:
    """Raise :class:`ForeignTrace` unless ``trace`` (read from ``name``) is a run of
    ``spec`` as its file is now, recorded by this version of the tool from its first tick,
    with ticks at the times its ``dt`` says: the entrance of the cross-check, before any
    alarm, so that a trace that does not belong is never blamed on the lowering."""
    from frob_spec.recording import TOOL_VERSION, spec_hash

    head = trace.header
    ran, file = head["spec"]["task"], head["spec"]["file"]
    again = "record the run again (frob-check run ... --trace FILE)"
    if ran != spec.name or os.path.basename(file) != os.path.basename(spec.loc.file):
        raise ForeignTrace(f"{name} is a foreign trace: a run of {ran!r} ({file}), not of "
                           f"{spec.name!r} ({spec.loc.file})",
                           hint="cross-check a trace against the spec it was recorded from")
    if head["spec_hash"] != spec_hash(spec.loc.file, spec.name, spec.params):
        raise ForeignTrace(f"{name} is a stale (or foreign) trace: {spec.loc.file} is not the "
                           f"file {spec.name!r} was run from (it has changed since, or it is "
                           "another file of that name), so the automaton the proofs are "
                           "about is not the one that ran", hint=again)
    if head["tool_version"] != TOOL_VERSION:
        raise ForeignTrace(f"{name} is a stale trace: recorded by version "
                           f"{head['tool_version']!r} of the tool, this is {TOOL_VERSION!r}, "
                           "whose lowering may differ", hint=again)
    dt = float(head["dt"])
    ticks = trace.ticks
    if ticks and ticks[0]["tick"] != 0:
        raise ForeignTrace(f"{name} starts at tick {ticks[0]['tick']}, not 0: it is cut, and "
                           "a cross-check follows a run from its start", hint=again)
    for rec in ticks:
        k, t = rec["tick"], rec["time"]
        if tick_at(t, dt) != k:
            raise ForeignTrace(f"{name}: tick {k} is at {t:g} s, but the header's dt = {dt:g} "
                               f"s puts it at {k * dt:g} s: the header was changed or the "
                               "trace damaged", hint=again)


def crosscheck(spec: Spec, trace: Trace, results: Sequence[Result], *,
               timeout: float = 10.0, slack: int = SLACK) -> CrossCheck:
    """Cross-check ``trace`` (a run of ``spec``) against ``results`` (its check).

    ``slack``: ticks allowed at each phase boundary (:data:`SLACK` for a physics run;
    ``0`` for a run of the reference evaluator on scripted inputs, which the encoding
    claims exactly).

    Raises :class:`ForeignTrace` (see :func:`refuse_foreign`) if the trace is not a run of
    the spec as it is now.
    """
    refuse_foreign(spec, trace)
    head = trace.header
    dt = float(head["dt"])
    ticks = trace.ticks
    out = CrossCheck(spec.name, len(ticks))
    if not ticks:
        out.notes.append("the trace has no ticks")
        return out
    last = ticks[-1]["tick"]
    events = _events(ticks, {a.event for a in spec.assumptions})
    out.alarms += _assumption_alarms(spec, events, dt, last)
    out.checked.append(f"{len(spec.assumptions)} assumption(s) on the environment events")
    proven = [r for r in results if r.task == spec.name and r.verdict == "PROVEN"]
    try:
        with time_limit(timeout, stage="lowering"):
            encs, _ = automaton(spec, dt)
    except (Unsupported, StageTimeout) as e:
        out.notes.append(f"the spec cannot be lowered ({e.message}): its run is not compared "
                         "with an automaton")
        encs = []
    if encs:
        broken = min((a.tick for a in out.alarms), default=None)
        seen = stays(ticks) if broken is None else _before(stays(ticks), broken)
        if broken is not None:
            out.notes.append(f"the run is compared with the automaton up to tick {broken}, "
                             "where the world broke an assumption")
        # the tick the task ended on, if it ended while the run was still covered
        done = next((t["tick"] for t in ticks if t["status"] == "done"), None)
        if broken is not None and done is not None and done >= broken:
            done = None
        _conformance(out, encs, seen, dt, timeout, slack, done)
        if any(isinstance(a.item, Phase) and a.item.declared is not None
               for e in encs for a in e.actives):
            # held to declared contracts too, the automaton may have no run of a prefix
            # whose every way on breaks an assumption or a contract (nothing else can end a
            # task in time): a run that broke an assumption is no run of it as a whole
            for a in out.alarms:
                if a.cause == "assumption":
                    a.details["dooms"] = True
    for r, tick, what in _property_alarms(spec, ticks, dt, proven, slack):
        out.alarms.append(Alarm("soundness", tick, r.property,
                                f"BUG: {r.property!r} was PROVEN but this run breaks it at "
                                f"{tick * dt:g} s (tick {tick}): {what}, within the "
                                "assumptions and contracts; the lowering or the proof is "
                                "wrong — please report this trace"))
    out.alarms = _not_covered(out.alarms)
    out.checked.append(f"{len(proven)} PROVEN propert(y/ies) on every tick")
    for r in proven:
        if r.certificate is None or not Path(r.certificate).is_file():
            out.notes.append(f"{r.property!r}: no certificate file to re-check")
            continue
        ok, said = recheck(Path(r.certificate).read_text(), timeout)
        if not ok and "inconclusive" in said:  # a slow solver proves nothing either way
            out.notes.append(f"{r.property!r}: the certificate's re-check was {said}")
        elif not ok:
            out.alarms.append(Alarm("soundness", 0, r.property,
                                    f"BUG: the certificate of {r.property!r} "
                                    f"({r.certificate}) does not re-check: {said}"))
    out.alarms.sort(key=lambda a: (a.tick, a.cause, a.property or ""))
    return out


def forget() -> None:
    """Drop the kept automata and certificate answers (after the lowering changed)."""
    forget_lowerings()
    forget_answers()


def _conformance(out: CrossCheck, encs: list[Encoding], seen: list[Stay], dt: float,
                 timeout: float, slack: int = SLACK, done: int | None = None) -> None:
    """The stays against their phases' windows, then the run as a whole: the stays of tasks
    seen once, and the tick the task ended on (``done``), on some alternative."""
    by_line = _phases_by_line(encs)
    # a trace that says when each task started splits back-to-back runs itself; an older
    # one cannot, so a task that may follow itself at once is not pinned or bounded there
    again = set() if all(s.since is not None for s in seen) else _repeatable(encs)
    windows = merged = 0
    for s in seen:
        cands = by_line.get(s.where)
        if not cands:
            out.alarms.append(Alarm(
                "soundness", s.first, None,
                f"BUG: {s.task} ({s.file.rsplit('/', 1)[-1]}:{s.line}) is active from "
                f"{s.first * dt:g} s (tick {s.first}), but no phase of the lowered automaton "
                "stands for it; the lowering is wrong — please report this trace",
                {"task": s.task, "line": s.line, "path": s.path}))
            continue
        windows += 1
        his = [a.item.hi for _, a in cands if isinstance(a.item, Phase)]
        if s.where in again and all(hi is not None and s.ticks > hi + slack for hi in his):
            merged += 1  # several runs back to back: their ends are not in the trace
            continue
        alarm = _window_alarm(s, cands, dt, slack)
        if alarm is not None:
            out.alarms.append(alarm)
    out.checked.append(f"{windows - merged} phase stay(s) against their windows")
    if merged:
        out.notes.append(f"{merged} stay(s) of a task that repeats back to back (a loop's body) "
                         "may be several runs; their upper bounds are not checked")
    count: dict[tuple[str, int], int] = {}
    for s in seen:
        count[s.where] = count.get(s.where, 0) + 1
    # a task seen once pins its phase's start and end; one seen again and again (a loop's
    # body) is some iteration each time, which the windows above have checked one by one
    pinned = [s for s in seen if count[s.where] == 1 and s.where in by_line
              and s.where not in again]
    if not pinned and done is None:
        return
    until = time.perf_counter() + timeout  # one budget for the whole search, not per query
    whole = _member(encs, by_line, pinned, until, slack, done)
    if whole == "sat":
        out.checked.append(f"the run ({len(pinned)} pinned stay(s)"
                           f"{'' if done is None else f', its end at tick {done}'}) is a run "
                           "of the automaton")
        return
    if done is not None:
        fits = _member(encs, by_line, pinned, until, slack) if pinned else "sat"
        if "unknown" in (whole, fits):
            out.notes.append("the solver could not decide whether the run is a run of the "
                             "automaton (timeout)")
            return
        if fits == "sat":  # every stay fits somewhere; the end does not
            out.alarms.append(Alarm(
                "soundness", done, None,
                f"BUG: at {done * dt:g} s (tick {done}) the run ends, which no alternative "
                "of the lowered automaton allows after what came before, within the "
                "contracts and assumptions; the lowering is wrong — please report this "
                "trace", {"end": done}))
            return
    # the first stay from which no alternative has the run: a shortest failing prefix
    firsts = sorted({s.first for s in pinned})
    lo, hi = 0, len(firsts) - 1
    verdicts: dict[int, str] = {}
    while lo < hi:
        mid = (lo + hi) // 2
        upto = [s for s in pinned if s.first <= firsts[mid]]
        verdicts[mid] = _member(encs, by_line, upto, until, slack)
        if verdicts[mid] == "sat":
            lo = mid + 1
        else:
            hi = mid
    if "unknown" in verdicts.values() or _member(
            encs, by_line, [s for s in pinned if s.first <= firsts[lo]], until,
            slack) == "unknown":
        out.notes.append("the solver could not decide whether the run is a run of the "
                         "automaton (timeout)")
        return
    at = [s for s in pinned if s.first == firsts[lo]]
    before = [s for s in pinned if s.first < firsts[lo]]
    starts = [dataclasses.replace(s, open=True, last=s.first) for s in at]
    # where the run leaves: at the stay's start if even that cannot be, else at its end
    tick = firsts[lo] if _member(encs, by_line, before + starts, until, slack) != "sat" else \
        min(s.last + 1 for s in at)
    what = ", ".join(f"{s.task} (line {s.line}, ticks {s.first}-{s.last})" for s in at)
    out.alarms.append(Alarm("soundness", tick, None,
                            f"BUG: at {tick * dt:g} s (tick {tick}) the run leaves the "
                            f"lowered automaton: no alternative has {what} after what "
                            "came before, within the contracts and assumptions; the "
                            "lowering is wrong — please report this trace",
                            {"stays": [dataclasses.asdict(s) for s in at]}))


def membership(a: Alarm) -> bool:
    """Whether a soundness alarm is about the run as a whole (it is no run of the automaton,
    or it breaks a PROVEN property) rather than one stay's window."""
    return a.cause == "soundness" and ("stays" in a.details or "end" in a.details
                                       or a.property is not None)


def _explains(cause: Alarm, a: Alarm) -> bool:
    """Whether assumption or contract alarm ``cause`` accounts for soundness alarm ``a``:
    it came first, or it may doom a prefix (``details["dooms"]``) and ``a`` is about the run
    as a whole."""
    return cause.tick <= a.tick or (bool(cause.details.get("dooms")) and membership(a))


def _not_covered(alarms: list[Alarm]) -> list[Alarm]:
    """A run that broke an assumption or a contract is not covered by the proofs from that
    tick on (one that broke a declared contract: not at all, see :func:`_window_alarm`): what
    goes wrong then is its consequence, not a bug, and is listed under that alarm
    (``details["then"]``) rather than raised again."""
    causes = sorted((a for a in alarms if a.cause != "soundness"), key=lambda a: a.tick)
    then: dict[int, list[str]] = {}
    out = []
    for a in alarms:
        first = next((b for b in causes if _explains(b, a)), None)
        if a.cause != "soundness" or first is None or not a.message.startswith("BUG: "):
            out.append(a)
            continue
        text = a.message.removeprefix("BUG: ").split("; the lowering", 1)[0]
        then.setdefault(id(first), []).append(text.split(" — please report", 1)[0])
    return [dataclasses.replace(a, details={**a.details, "then": then[id(a)]})
            if id(a) in then else a for a in out]
