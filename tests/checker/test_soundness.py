"""Soundness of the checker: the lowered IR over-approximates the reference evaluator.

Random task terms (controllers under timed ``till``, waits for environment
events, ``race``, ``both``, ``then``, ``time_limit``, ``till`` an event,
``repeat`` and generators branching on a tagged event) are run in the
evaluator against random event streams that satisfy random assumptions. The
checker must never prove what the run refutes, its worst case must cover the
run, the run must be a model of one of the encoded alternatives, every
VIOLATED verdict must come with a trace that shows the violation, and checking
must be deterministic.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import z3
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from checker.certificate import recheck
from checker.check import CheckOptions, check_spec
from checker.encode import Encoding, encode, overlap, parallel
from checker.ir import Phase
from checker.lower import LowerCtx, Unsupported, lower
from checker.result import Result
from checker.trust import Rebuilt, refutation_problem
from frob_spec import (
    HEADING,
    SPEED,
    WHEELS,
    Controller,
    Evaluator,
    Task,
    after,
    at_most,
    both,
    command,
    deadline,
    lift_t,
    never,
    not_before,
    occurs_within,
    race,
    repeat,
    sensor_event,
    spec,
    task,
    time_limit,
    wait,
)
from frob_spec.explore import requirements
from frob_spec.properties import AtMost, Spec
from frob_spec.trace import read_trace

DT = 0.01
BOUND = 120  # ticks each evaluator run is observed for
EVENTS = ("e1", "e2")
CONFLICT = "no effector conflict"

CONTROLLERS = {
    "WHEELS": Controller({WHEELS: (0.2, 0.2)}, name="wheels"),
    "SPEED": Controller({SPEED: 0.3}, name="speed"),
    "HEADING": Controller({HEADING: (90.0, 30.0)}, name="heading"),
    "none": Controller({}, name="idle"),
}

SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


# -- terms: plain tuples (so a failing example prints readably), built into tasks -----------

@task
def branch_on(first: str, second: str, if_first: Task, if_second: Task):  # type: ignore[no-untyped-def]
    """Wait for either event, then go on differently depending on which came."""
    which = yield wait(sensor_event(first).tag("a") | sensor_event(second).tag("b"))
    if which == "a":
        rest = yield if_first
    else:
        rest = yield if_second
    return which, rest


def build(term: tuple[Any, ...]) -> Task:
    op = term[0]
    if op == "drive":
        return lift_t(CONTROLLERS[term[1]]).till(after(term[2] * DT))
    if op == "wait":
        return wait(sensor_event(term[1]))
    if op == "race":
        return race(build(term[1]), build(term[2]))
    if op == "both":
        return both(build(term[1]), build(term[2]))
    if op == "then":
        nxt = build(term[2])
        return build(term[1]).then(lambda _: nxt)
    if op == "limit":
        return time_limit(term[1] * DT, build(term[2]))
    if op == "till":
        return build(term[1]).till(sensor_event(term[2]))
    if op == "repeat":
        return repeat(term[1], build(term[2]))
    if op == "branch":
        return branch_on(term[1], term[2], build(term[3]), build(term[4]))
    raise AssertionError(term)


def _terms() -> st.SearchStrategy[tuple[Any, ...]]:
    event = st.sampled_from(EVENTS)
    leaf = st.one_of(
        st.tuples(st.just("drive"), st.sampled_from(sorted(CONTROLLERS)), st.integers(1, 8)),
        st.tuples(st.just("wait"), event))
    return st.recursive(leaf, lambda sub: st.one_of(
        st.tuples(st.just("race"), sub, sub),
        st.tuples(st.just("both"), sub, sub),
        st.tuples(st.just("then"), sub, sub),
        st.tuples(st.just("limit"), st.integers(1, 25), sub),
        st.tuples(st.just("till"), sub, event),
        st.tuples(st.just("repeat"), st.integers(1, 3), sub),
        st.builds(lambda p, a, b: ("branch", p[0], p[1], a, b),
                  st.permutations(EVENTS), sub, sub)), max_leaves=5)


# -- environments: assumptions, and streams generated to satisfy them ----------------------

@dataclass(frozen=True)
class Scenario:
    term: tuple[Any, ...]
    assume: tuple[tuple[Any, ...], ...]  # (kind, event, ticks...) per assumed event
    streams: dict[str, tuple[int, ...]]  # event -> the ticks it occurs at

    def task(self) -> Task:
        return build(self.term)

    def assumptions(self) -> list[Any]:
        out: list[Any] = []
        for a in self.assume:
            if a[0] == "not_before":
                out.append(not_before(sensor_event(a[1]), a[2] * DT))
            elif a[0] == "occurs_within":
                out.append(occurs_within(sensor_event(a[1]), a[2] * DT, a[3] * DT))
            else:
                out.append(at_most(sensor_event(a[1]), 0))
        return out

    def spec(self, deadlines: list[tuple[int, str]] = ()) -> Spec:  # type: ignore[assignment]
        t = self.task()
        reads = requirements(t).sensors  # the checker refuses assumptions on unread events
        return spec(t, name="gen", assumptions=[a for a in self.assumptions() if a.event in reads],
                    properties=[deadline(n * DT, name) for n, name in deadlines])


@st.composite
def scenarios(draw: Any) -> Scenario:
    term = draw(_terms())
    assume = []
    streams: dict[str, tuple[int, ...]] = {}
    for e in EVENTS:
        ticks = set(draw(st.lists(st.integers(0, BOUND - 1), max_size=4)))
        kind = draw(st.sampled_from(["none", "none", "not_before", "occurs_within", "at_most"]))
        if kind == "not_before":
            s = draw(st.integers(0, 60))
            assume.append(("not_before", e, s))
            ticks = {k for k in ticks if k >= s}
        elif kind == "occurs_within":
            lo = draw(st.integers(0, 50))
            hi = draw(st.integers(lo, lo + 30))
            assume.append(("occurs_within", e, lo, hi))
            ticks.add(draw(st.integers(lo, hi)))
        elif kind == "at_most":
            assume.append(("at_most", e))
            ticks = set()
        streams[e] = tuple(sorted(ticks))
    return Scenario(term, tuple(assume), streams)


# -- the reference run -----------------------------------------------------------------------

@dataclass
class Run:
    done_at: int | None  # the tick the task ended at; None: still running after BOUND ticks
    conflict_ticks: list[int]

    @property
    def at_least(self) -> int:
        """A lower bound on the run's duration in ticks (exact when it ended)."""
        return BOUND if self.done_at is None else self.done_at


def observe(sc: Scenario) -> Run:
    ev = Evaluator(sc.task(), dt=DT)
    conflicts = []
    for k in range(BOUND):
        s = ev.step({e: True for e in EVENTS if k in sc.streams[e]})
        assert s.tick == k
        if s.conflicts:
            conflicts.append(k)
        if ev.done:
            return Run(k, conflicts)
    return Run(None, conflicts)


def check(s: Spec, out: Path) -> dict[str, Result]:
    return {r.property: r for r in check_spec(s, "gen", CheckOptions(dt=DT, timeout=10, out=out))}


# -- 1. the checker never proves what a run refutes ----------------------------------------

@SETTINGS
@given(scenarios(), st.integers(1, BOUND + 20))
def test_no_proof_contradicts_an_evaluator_run(sc: Scenario, extra: int) -> None:
    run = observe(sc)
    n = run.at_least
    deadlines = [(extra, "random")] + ([(n - 1, "just short")] if n >= 2 else [])
    if run.done_at is not None:
        deadlines.append((n, "exact"))
    with tempfile.TemporaryDirectory() as d:
        rs = check(sc.spec(deadlines), Path(d))
    if run.conflict_ticks:
        assert rs[CONFLICT].verdict != "PROVEN", (run, rs[CONFLICT].reason)
    if "just short" in rs:
        assert rs["just short"].verdict != "PROVEN", (run, rs["just short"].reason)
    for ticks, name in deadlines:
        if rs[name].verdict == "PROVEN":
            assert run.done_at is not None and run.done_at <= ticks, (run, name)
        wc = rs[name].details.get("worst_case_seconds")
        if wc is not None and _encodings(sc) != []:  # no alternatives: refused
            assert round(wc / DT) >= n, (run, wc)


# -- the observed run is a model of one of the encoded alternatives --------------------------

def _follows_stream(enc: Encoding, streams: dict[str, tuple[int, ...]]) -> list[z3.BoolRef]:
    """Every phase waiting for an environment event ends at its first occurrence after
    its start (or after the observed window, if none follows in it)."""
    out: list[z3.BoolRef] = []
    for a in enc.actives:
        if not (isinstance(a.item, Phase) and a.item.env in streams and a.end is not None):
            continue
        occ = streams[a.item.env]
        out.append(z3.Or(a.end > BOUND, *[a.end == o for o in occ]))
        out += [z3.Implies(a.start < o, a.end <= o) for o in occ]
    return out


def _encodings(sc: Scenario) -> list[Encoding] | None:
    never = frozenset(a.event for a in sc.assumptions() if isinstance(a, AtMost) and a.times == 0)
    try:
        alts = lower(sc.task(), LowerCtx(DT, env_never=never))
    except Unsupported:
        return None
    return [encode(a, i, sc.assumptions(), DT) for i, a in enumerate(alts)]


def _model_of(enc: Encoding, sc: Scenario, run: Run) -> bool:
    s = z3.Solver()
    s.set("timeout", 5000)
    s.add(enc.formula(), *_follows_stream(enc, sc.streams))
    if run.done_at is not None:
        if enc.end is None:
            return False
        s.add(enc.end == run.done_at)
    elif enc.end is not None:
        s.add(enc.end >= BOUND)
    if run.conflict_ticks:  # some pair of rival phases is active at the first conflict tick
        k = run.conflict_ticks[0]
        acts = enc.actives
        pairs = [z3.And(overlap(a, b), *[z3.And(x.start <= k, *([k < x.stop] if x.stop is not
                                                                  None else []))
                                           for x in (a, b)])
                 for i, a in enumerate(acts) for b in acts[i + 1:]
                 if a.item.resources & b.item.resources and parallel(a, b)]
        s.add(z3.Or(*pairs) if pairs else z3.BoolVal(False))
    return s.check() == z3.sat


@SETTINGS
@given(scenarios())
def test_every_evaluator_run_is_a_model_of_some_alternative(sc: Scenario) -> None:
    encs = _encodings(sc)
    if not encs:  # refused by the lowering
        return
    run = observe(sc)
    assert any(_model_of(e, sc, run) for e in encs), run


# -- 2. a VIOLATED verdict's counterexample shows the violation ------------------------------

def _assert_counterexample_shows(r: Result, deadline_tick: int) -> None:
    assert r.counterexample is not None
    trace = read_trace(r.counterexample)
    if r.kind == "conflict":
        assert any(k["conflicts"] for k in trace.ticks)
    elif r.kind == "deadline":
        at = [k for k in trace.ticks if k["tick"] == deadline_tick]
        assert at and at[0]["status"] == "running", (deadline_tick, trace.ticks[-1])
    elif r.kind == "deadlock":  # still waiting when the replay stopped
        assert trace.ticks and trace.ticks[-1]["status"] == "running"


@SETTINGS
@given(scenarios(), st.integers(1, 60))
def test_violations_come_with_a_trace_that_shows_them(sc: Scenario, limit: int) -> None:
    s = sc.spec([(limit, "d")])
    rebuilt = Rebuilt(s, DT)
    with tempfile.TemporaryDirectory() as d:
        rs = check(s, Path(d))
        for r in rs.values():
            if r.verdict == "VIOLATED":
                _assert_counterexample_shows(r, limit)
                assert r.counterexample is not None
                trace = read_trace(r.counterexample)  # and it is judged to be the property's
                assert refutation_problem(s, trace.header["counterexample"], trace.ticks,
                                          DT) is None
            if r.verdict == "PROVEN":
                assert r.certificate is not None and Path(r.certificate).is_file()
                # the certificate is what verify-proofs and the cache rebuild from the spec
                text = Path(r.certificate).read_text()
                assert rebuilt.problems(r.property, r.kind, text, 10) == []


# -- 3. checking is deterministic ------------------------------------------------------------

def _canonical(smt2: str) -> tuple[list[str], list[str]]:
    """What of a certificate does not depend on the Z3 context's history: its comment and
    its declarations (its let-structure may differ between contexts)."""
    lines = smt2.splitlines()
    return ([x for x in lines if x.startswith(";")],
            sorted(x for x in lines if x.startswith("(declare-fun")))


def _verdicts(s: Spec, keep: Any = None) -> dict[str, tuple[Any, ...]]:
    with tempfile.TemporaryDirectory() as d:
        rs = check(s, Path(d))
        return {p: (r.verdict, r.reason, r.details.get("worst_case_seconds"),
                    None if r.certificate is None else Path(r.certificate).read_text())
                for p, r in rs.items()}


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenarios(), st.integers(1, 60))
def test_checking_twice_gives_the_same_verdicts_and_certificates(sc: Scenario,
                                                                 limit: int) -> None:
    first, second = _verdicts(sc.spec([(limit, "d")])), _verdicts(sc.spec([(limit, "d")]))
    for v in (*first.values(), *second.values()):
        if v[3] is not None:
            assert recheck(v[3], 10) == (True, "unsat")
    # PROVEN (unsat) and the worst case cannot depend on the model the solver picks; a
    # VIOLATED / UNKNOWN choice may (the candidate model differs); one spec checked again in
    # one way gets one verdict, which the tests below pin down
    assert {p: (v[0] == "PROVEN", v[2], v[3] and _canonical(v[3])) for p, v in first.items()} \
        == {p: (v[0] == "PROVEN", v[2], v[3] and _canonical(v[3])) for p, v in second.items()}


def test_certificate_text_is_identical_when_checked_again() -> None:
    s = spec(wait(sensor_event("e1")), name="w")
    first = _verdicts(s)
    held = [z3.Int(f"held{i}") + i for i in range(500)]  # other terms alive in the process
    second = _verdicts(s)
    assert held and first == second


def test_the_same_spec_gets_the_same_verdict_every_time() -> None:
    sc = Scenario(("race", ("till", ("wait", "e1"), "e1"),
                   ("branch", "e1", "e2", ("wait", "e1"), ("wait", "e1"))),
                  (), {"e1": (), "e2": ()})
    assert len({_verdicts(sc.spec([(1, "d")]))["d"][0] for _ in range(8)}) == 1


# -- known unsoundness -----------------------------------------------------------------------

def test_a_command_issued_as_a_right_sibling_wins_the_race_is_still_emitted(
        tmp_path: Path) -> None:
    left = wait(after(0.1)).then(lambda _: command(WHEELS, (1, 1))).then(
        lambda _: wait(after(1)))
    t = both(race(left, wait(after(0.1))), lift_t(CONTROLLERS["WHEELS"]).till(after(0.2)))
    sc = spec(t, name="impulse")
    ev = Evaluator(t, dt=DT)
    seen = [s.tick for s in (ev.step({}) for _ in range(25)) if s.conflicts]
    assert seen == [10]  # the reference semantics: a conflict at tick 10
    assert check(sc, tmp_path)[CONFLICT].verdict != "PROVEN"


def test_the_instant_bound_itself_is_exact_when_the_race_is_won_on_the_left(
        tmp_path: Path) -> None:
    # the same command in the race's right branch is never issued: the left branch ended the
    # race first; here the checker's PROVEN is right
    right = wait(after(0.1)).then(lambda _: command(WHEELS, (1, 1))).then(
        lambda _: wait(after(1)))
    t = both(race(wait(after(0.1)), right), lift_t(CONTROLLERS["WHEELS"]).till(after(0.2)))
    ev = Evaluator(t, dt=DT)
    assert not any(s.conflicts for s in (ev.step({}) for _ in range(25)))
    assert check(spec(t, name="impulse_right"), tmp_path)[CONFLICT].verdict == "PROVEN"



# -- the reference semantics reports conflicts between writers that are not parallel ---------

def test_a_command_then_a_racing_writer_is_not_a_conflict(tmp_path: Path) -> None:
    t = command(WHEELS, (1, 1)).then(
        lambda _: race(lift_t(CONTROLLERS["HEADING"]).till(after(DT)), wait(after(1))))
    assert check(spec(t, name="seq"), tmp_path)[CONFLICT].verdict == "PROVEN"
    ev = Evaluator(t, dt=DT)
    assert not any(s.conflicts for s in (ev.step({}) for _ in range(3)))


def test_writers_in_two_races_in_sequence_are_not_a_conflict(tmp_path: Path) -> None:
    first = race(wait(after(DT)).then(lambda _: command(WHEELS, (1, 1))),
                 wait(sensor_event("e1")))
    t = first.then(lambda _: race(wait(sensor_event("e1")),
                                  lift_t(CONTROLLERS["HEADING"]).till(after(DT))))
    assert check(spec(t, name="seq2"), tmp_path)[CONFLICT].verdict == "PROVEN"
    ev = Evaluator(t, dt=DT)
    assert not any(s.conflicts for s in (ev.step({}) for _ in range(4)))


def test_a_till_that_never_ends_is_not_dropped(tmp_path: Path) -> None:
    e1, e2 = sensor_event("e1"), sensor_event("e2")
    wheels = lift_t(CONTROLLERS["WHEELS"])
    t = wait(e1.tag("a") | e2.tag("b")).then(
        lambda x: wait(after(DT)) if x == "a" else both(wheels, wheels).till(never()))
    assumptions = [occurs_within(e1, 0.1, 0.5), occurs_within(e2, 0.1, 0.5)]
    ev = Evaluator(t, dt=DT)
    # an event input occurs when its key is present (whatever its value)
    steps = [ev.step({"e2": True} if k == 15 else {"e1": True} if k == 30 else {})
             for k in range(150)]
    assert steps[-1].status == "running" and any(s.conflicts for s in steps)
    rs = check(spec(t, name="dropped", assumptions=assumptions, properties=[deadline(1, "d")]),
               tmp_path)
    assert rs["d"].verdict != "PROVEN"
    assert rs[CONFLICT].verdict != "PROVEN"


def test_the_worst_case_of_a_task_that_never_ends_is_not_zero(tmp_path: Path) -> None:
    e = sensor_event("e")
    r = check(spec(wait(e).till(e), name="never", assumptions=[at_most(e, 0)],
                   properties=[deadline(1, "d")]), tmp_path)["d"]
    assert r.verdict != "PROVEN"
    assert r.details.get("worst_case_seconds") is None


# -- the cross-check raises no alarm on any evaluator run ------------------------------------

@SETTINGS
@given(scenarios())
def test_the_cross_check_finds_every_evaluator_run_covered(sc: Scenario) -> None:
    # the event streams respect the assumptions, so every run is covered by the proofs: a
    # stay outside its phase's window, a run no alternative has, or a proven property the
    # run breaks would each be a bug in the lowering (or a false alarm of the cross-check)
    from checker.crosscheck import crosscheck
    from frob_spec.recording import trace_header
    from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, to_json_value

    s = sc.spec([(60, "within 0.6 s")])
    ev = Evaluator(s.task, dt=DT)
    ticks = []
    for k in range(BOUND):
        ticks.append(to_json_value(ev.step({e: True for e in EVENTS
                                            if k in sc.streams[e]}).to_record()))
        if ev.done:
            break
    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **trace_header(s, DT)})
    with tempfile.TemporaryDirectory() as d:
        results = list(check(s, Path(d)).values())
        x = crosscheck(s, Trace(header=head, ticks=ticks, end=None), results)  # type: ignore[arg-type]
    assert x.ok, (sc, [a.message for a in x.alarms])
