"""The differential harness (checker.difftest) on a fixed slice, and the wrong verdicts it
found as named regressions.

Each spec of the grammar is checked, run in the reference evaluator within its assumptions
and outside them, and judged (:func:`checker.difftest.oracle.judge`): no PROVEN property
broken by a run, every run a member of the automaton, every VIOLATED counterexample
reproduced, the worst case covering every run, assumption alarms (never soundness ones)
for runs outside the assumptions. The slice is an explicit list of soak seeds, so it is
the same on every machine; a seed that hits a wrong verdict not fixed yet is listed with
its class (``xfail``, strict: the fix flips it), as is each regression. The soak
(``bench/soak_differential.py``) runs the same oracle on tens of thousands of seeds.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings

from checker.difftest.environment import Env, draw_env
from checker.difftest.grammar import RandomChooser, SpecTerm
from checker.difftest.oracle import Finding, judge, run_env
from checker.difftest.render import build, render
from checker.difftest.soak import SoakJob, soak_one, spec_of
from checker.difftest.strategies import specs
from tests.checker.soak_findings import FROZEN

TIMEOUT = 5.0  # per property: generous, so a loaded machine gives the same verdicts


def _no_findings(findings: list[Finding]) -> None:
    assert not findings, "\n".join(f"[{f.kind}] env {f.env}, {f.prop}: {f.message}"
                                   for f in findings)


# -- the fixed slice -------------------------------------------------------------------------

# known wrong verdicts in the slice, by the class of FINDINGS (fixed by the lowering's
# fixes; remove the mark when the seed passes)
KNOWN: dict[int, str] = {}

SLICE = [pytest.param(s, marks=pytest.mark.xfail(strict=True, reason=KNOWN[s]))
         if s in KNOWN else s for s in range(40)]


@pytest.mark.parametrize("seed", SLICE)
def test_a_drawn_spec_agrees_with_the_reference_semantics(seed: int) -> None:
    o = soak_one(SoakJob(seed, timeout=TIMEOUT, wall=120.0))
    assert o.error is None, o.error
    assert not o.signatures, (render(spec_of(seed)), o.judgement and o.judgement["findings"])


# soak seeds that found something, fixed: each stays as a regression (one not fixed yet
# goes in KNOWN's way: an xfail, strict, with what it found)
FIXED = {
    21662: "maintain(false_b(), spawn(s1, ...), ...): the restore runs each tick the condition "
           "fails and spawns s1 again while it runs (the run stops); one copy of the restore "
           "in the encoding, no clash, every property PROVEN",
    15419: "a named task whose body interrupts it on its first tick: the evaluator left the "
           "body running beside the handler (a run no lowering holds); now it is abandoned",
    19523: "both(): a terminate on one side ends the named task the other side waits on, "
           "which then raises on that tick; the raise's race cut the terminate (vacuous)",
    7982: "max(get_state(), 2) with nothing writing the state: every run stops with a "
          "TypeError on None, while the stand-in was a number and everything was PROVEN",
    655: "repeat(2, spawn(s1, ...)): the first s1, cut on its spawn tick by the body's end, "
         "was taken to hold no name, so the second spawn's clash was missed (PROVEN)",
    3342: "217 named tasks of two names in the copies an interrupt makes: 17,334 pairs, each "
          "a case of every property (the judge ran past its 30 s); now one case per name",
    98: "a named task inside a named task of the same name, beside a terminate of it: every "
        "run stops with an error on the inner start, while every property was PROVEN (the "
        "oracle took a run the evaluator refused for no run at all)",
    8072: "a task function called twice that spawns a task which fails: one Spawn object "
          "twice in the body, so the scope took both for the one that raises and found no "
          "run at all (every property UNKNOWN, vacuous; the evaluator ends on the first)",
    7920: "a spawn under time_limit(0.01) whose tasks wait for a message one of them sends "
          "after 0.05 s: the spawned task was lowered within the time limit, its send cut "
          "off, and the run that receives it was in no way (conflict, timelock PROVEN)",
    10622: "the same, smaller: spawn(s1, wait then send).time_limit(0.01) & receive()",
    40022: "a named task with a declared contract of 0.09 s on a key the assumptions keep "
           "from coming before 0.2 s, interrupted at 0.05 s: the contract was stated of its "
           "own end, so the automaton had no run where it is cut in time (worst case 0 s)",
    40405: "a declared contract of 0.08 s on a wait for a message nobody sends: the real run "
           "breaks it at 0.08 s, but the automaton, which has no run at all (vacuous), was "
           "left from tick 0, a soundness alarm before the contract alarm",
    50046: "the same after a wait of 0.05 s: the wait, before the task that breaks the "
           "contract starts, is already no run of the automaton (nothing can keep it)",
    50385: "a declared 0.2-0.3 s on a wait for a bump the assumptions keep back until 0.45 s "
           "(or a message nobody sends): a run whose bump came early kept the contract by "
           "breaking the assumption, and was no run of the (vacuous) automaton from tick 0",
    61616: "time_limit_(0.3, g0(2)) where g0 raises: the lowering ended time_limit_ with () "
           "whenever its task ended first, a raise too, so the run that fails at once was in "
           "no way (and a handler of the raise could never run: PROVEN where runs conflict)",
    62296: "a wait for an event that may never come, then a task whose declared contract "
           "nothing can keep: the contract was stated of the task at whatever tick it starts, "
           "so no run was left, not even those that wait for ever and never get to it",
    70848: "forever of a task whose declared contract no round can keep, beside a spawned "
           "command: the loop's round was placed out of reach, the spec was not vacuous, and "
           "the conflict on the first tick was PROVEN absent (every run breaks the contract)",
    104515: "a task spawned by a spawned task raises on its spawn tick, 0.05 s in: the raise "
            "cut the spawning task off before its step that spawns the raiser, so there was "
            "no run at all (every property UNKNOWN, vacuous)",
    210119: "parallel(set_state(dict), set_state((s or 0) + 1)): whichever writes second may "
            "get the other's value, and the number's writer raises on the dict, so a run stops "
            "with a TypeError, while the tracked state's writer failing there was passed over "
            "and every property was PROVEN",
    231453: "a spawned task with a declared contract of at least 0.1 s, waiting for an event "
            "assumed at 0.06 s, cut off at once by its scope's end: the window was stated of "
            "its own end even though it never gets there, so no run was left (vacuous, and "
            "the cross-check found every run outside the automaton)",
    311059: "race(named n1, both(x, terminate n1)) where the terminate comes on tick 0: the "
            "race's loser to the right of its winner was cut on the end tick, the terminate "
            "that ends the winner with it, so the run that ends on tick 0 was in no way",
    330034: "wait(after(x)) on an unbounded reading inside try / except Exception: the "
            "refusal of the untracked seconds was caught by the spec, and the lowering went "
            "down the handler's way, which no run takes (a deadline PROVEN the run breaks)",
}


@pytest.mark.parametrize("seed", sorted(FIXED))
def test_a_soak_finding(seed: int) -> None:
    term = FROZEN[seed]  # the spec the seed drew when it was found
    o = soak_one(SoakJob(seed, timeout=TIMEOUT, wall=120.0, term=term))
    assert o.error is None, o.error
    assert not o.signatures, (render(term), o.judgement and o.judgement["findings"])


def test_every_soak_finding_is_frozen() -> None:
    # a finding is kept as the spec it drew: a later grammar draws another spec for its seed
    assert set(FIXED) <= set(FROZEN)


# -- the grammar -----------------------------------------------------------------------------

@settings(max_examples=30, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(term=specs())
def test_every_drawn_spec_loads_and_runs_without_a_python_error(term: SpecTerm,
                                                                tmp_path_factory: Any) -> None:
    # the Python drawn around untracked values (arithmetic, int(), range(), is None ...)
    # must run in the evaluator: a type error there is the grammar's fault, not a finding
    spec, _ = build(term, tmp_path_factory.mktemp("g"))
    env = draw_env(RandomChooser(repr(term)), term, spec)
    if env is not None:
        run = run_env(spec, env)
        assert run.crashed is None, (render(term), run.crashed)


# -- the oracle's own judgements ---------------------------------------------------------------

def _term(task: Any, **kw: Any) -> SpecTerm:
    return SpecTerm(task, **kw)


def _env(events: dict[str, tuple[tuple[int, Any], ...]] | None = None) -> Env:
    return Env(events or {}, {"x": ((0, 1),)})


def test_a_run_stuck_for_ever_in_a_wait_is_a_deadlock_and_a_live_one_is_not(
        tmp_path: Path) -> None:
    spec, _ = build(_term(("wait", ("msg", "t1"))), tmp_path, "stuck")
    assert "waits for a message" in (run_env(spec, _env()).deadlock or "")
    spec, _ = build(_term(("both", "both", ("wait", ("msg", "t1")),
                           ("run", ("wheels", None)))), tmp_path, "live")
    assert run_env(spec, _env()).deadlock is None  # the other branch still runs
    spec, _ = build(_term(("wait", ("ev", "e1"))), tmp_path, "free")
    assert run_env(spec, _env()).deadlock is None  # e1 may come any time


def test_a_wait_for_an_event_the_assumptions_allow_no_more_of_is_a_deadlock(
        tmp_path: Path) -> None:
    spec, _ = build(_term(("then", ("wait", ("ev", "e2")), ("wait", ("ev", "e2"))),
                          assumptions=(("at_most", "e2", 1),)), tmp_path, "used_up")
    assert "can never occur" in (run_env(spec, _env({"e2": ((29, 3),)})).deadlock or "")
    assert run_env(spec, _env()).deadlock is None  # its one occurrence may still come


def test_a_violated_verdict_is_replayed_from_its_counterexample() -> None:
    # two writers of the wheels side by side: VIOLATED, and the counterexample fed back to
    # the evaluator shows the conflict (the oracle checks it for every VIOLATED)
    term = _term(("both", "both", ("drive", ("wheels", None), 5, "lift_t"),
                  ("drive", ("wheels", None), 5, "lift_t")), properties=(("deadline", 3),))
    j = judge(term, envs=[_env()], timeout=TIMEOUT)
    assert j.verdicts["no effector conflict"] == "VIOLATED"
    assert j.verdicts["d0"] == "VIOLATED"
    _no_findings(j.findings)


def test_a_run_outside_the_assumptions_gets_an_assumption_alarm_not_a_soundness_one() -> None:
    term = _term(("wait", ("ev", "e1")), assumptions=(("not_before", "e1", 20),),
                 properties=(("deadline", 40),))
    early = _env({"e1": ((5, 2),)})
    j = judge(term, envs=[early], timeout=TIMEOUT)
    assert j.envs[0].broken is not None and j.envs[0].broken[1] == 5
    assert j.verdicts["d0"] == "VIOLATED"  # e1 may never come
    _no_findings(j.findings)


def _judged_as_proven(term: SpecTerm, props: set[str] | None = None) -> Any:
    """``judge(term)`` by a checker that is wrong on purpose: the properties ``props`` (all
    if None) are given as PROVEN whatever the real checker says."""
    from checker.difftest import oracle

    real = oracle.check_spec

    def lying(*a: Any, **k: Any) -> list[Any]:
        out = real(*a, **k)
        for r in out:
            if props is None or r.property in props:
                r.verdict = "PROVEN"
        return out

    oracle.check_spec = lying  # type: ignore[assignment]
    try:
        return judge(term, envs=[_env()], timeout=TIMEOUT)
    finally:
        oracle.check_spec = real


def test_the_oracle_reports_a_proof_a_run_refutes() -> None:
    # a deadline the run exceeds, given as PROVEN by a checker that is wrong on purpose
    term = _term(("drive", ("none",), 20, "lift_t"), properties=(("deadline", 10),))
    j = _judged_as_proven(term, {"d0"})
    assert any(f.kind == "proven-broken" and f.prop == "d0" for f in j.findings), j.findings


def test_the_oracle_reports_a_proof_of_a_spec_whose_run_stops_with_an_error() -> None:
    # two named tasks of one name side by side: the evaluator stops the run on tick 0
    term = _term(("both", "both", ("named", "n1", ("drive", ("none",), 5, "lift_t"), None,
                                   None, 1),
                  ("named", "n1", ("drive", ("none",), 5, "lift_t"), None, None, 1)),
                 properties=(("deadline", 30),))
    honest = judge(term, envs=[_env()], timeout=TIMEOUT)
    assert honest.verdicts["d0"] == "UNKNOWN" and "distinct names" in honest.reasons["d0"]
    _no_findings(honest.findings)
    j = _judged_as_proven(term)
    assert [f.kind for f in j.findings] == ["proven-refused"], j.findings
    assert "already running" in j.findings[0].message


# -- named regressions: what the harness found ----------------------------------------------
#
# Each is the minimal spec the harness shrank a finding to (checker/difftest, FINDINGS),
# with the environment that shows it. Those not fixed on this branch are xfail (strict),
# with their class; the lowering's fixes flip them.

def _regression(term: SpecTerm, *envs: Env) -> None:
    _no_findings(judge(term, envs=list(envs) or [_env()], timeout=TIMEOUT).findings)


def test_an_occurrence_valued_0_is_one_for_the_assumptions() -> None:
    # F0 (the cross-check dropped occurrences valued 0 or False): an early e2 = 0 breaks
    # not_before, and that is an assumption alarm, never a soundness one
    _regression(_term(("wait", ("emap", ("filter", ("ev", "e2"), "lambda v: v % 2 == 0"),
                                "lambda v: v + 1")),
                      assumptions=(("not_before", "e2", 5),), properties=(("deadline", 5),)),
                _env({"e2": ((3, 0),)}))


def test_a_run_that_leaves_the_automaton_after_a_broken_assumption_is_covered_by_it() -> None:
    # F7 (the cross-check placed the soundness alarm before the assumption alarm)
    seq = ("gen_seq", (("send", "t2", 1), ("drive", ("none",), 10, "lift_t")))
    _regression(_term(("till", ("both", "both", ("recv", "t2"), seq),
                       ("emap", ("ev", "e1"), "lambda v: v * 2")),
                      assumptions=(("not_before", "e1", 8),),
                      properties=(("deadline", 57), ("deadline", 5))),
                _env({"e1": ((5, 2),)}))


def test_a_wait_for_a_message_nobody_sends_is_a_deadlock() -> None:
    _regression(_term(("wait", ("msg", "t1"))))


def test_forever_of_a_task_that_can_take_no_time_is_a_timelock() -> None:
    _regression(_term(("forever", ("limit", "method", 1, ("pure", 0)))))


def test_a_race_of_two_receives_nobody_sends_to_is_a_run_of_the_automaton() -> None:
    _regression(_term(("race", "or", (("recv", "t2"), ("call", "g0", 0))),
                      defs=(("def", "g0", (("bind", "v0", ("recv", "t1")),)),)))


def test_a_terminate_before_the_spawn_on_one_tick_does_not_end_it() -> None:
    seq = ("gen_seq", (("spawn", "s2", ("wait", ("after", 5))), ("wait", ("after", 50))))
    _regression(_term(("both", "both", ("signal", "terminate", "s2"), seq),
                      properties=(("deadline", 123),)))


def test_a_command_of_a_spawned_task_before_its_terminate_is_a_conflict() -> None:
    left = ("gen_seq", (("spawn", "s2", ("cmd", "speed")),
                        ("drive", ("wheels", None), 3, "as_task")))
    right = ("gen_seq", (("signal", "terminate", "s2"),))
    _regression(_term(("both", "both", left, right), properties=(("deadline", 35),)))


def test_a_spawn_inside_a_spawned_task_is_checked() -> None:
    _regression(_term(("spawn", "s1", ("spawn", "s1", ("pure", 0)))))


def test_a_maintain_whose_restore_cannot_go_some_way_still_has_runs() -> None:
    _regression(_term(("maintain", ("true",), ("recv", "t1"),
                       ("drive", ("none",), 5, "lift_t")), properties=(("deadline", 83),)))


def test_a_body_frozen_by_maintain_is_a_run_of_the_automaton() -> None:
    _regression(_term(("maintain", ("cmding", "SPEAKER"), ("pure", 0),
                       ("drive", ("none",), 5, "lift_t")), properties=(("deadline", 45),)))


def test_a_wait_for_an_event_used_up_by_the_assumptions_is_a_deadlock() -> None:
    _regression(_term(("then", ("wait", ("ev", "e2")), ("wait", ("ev", "e2"))),
                      assumptions=(("at_most", "e2", 1),)),
                _env({"e2": ((29, 3),)}))



def test_a_wait_a_time_limit_or_a_till_will_end_is_no_deadlock() -> None:
    """A bound above a wait is not a leaf of the run, but it still moves: the oracle must
    not call the run stuck (soak seed 11706: a receive under time_limit, judged while the
    limit still ran)."""
    from checker.difftest.oracle import deadlock
    from frob_spec import Evaluator, after, message, receive, spec, time_limit

    cases = {"bounded": (time_limit(0.5, receive("t2")), False),
             "till a timer": (receive("t2").till(after(0.5)), False),
             "till a message": (receive("t2").till(message("t3")), True),
             "unbounded": (receive("t2"), True)}
    for name, (task_, stuck) in cases.items():
        s = spec(task_, name=name.replace(" ", "_"))
        ev = Evaluator(s.task, dt=0.01)
        for _ in range(10):
            ev.step({})
        said = deadlock(ev, s, _env())
        assert (said is not None) == stuck, (name, said)


def test_a_spec_whose_solving_the_default_solver_cannot_bound_is_judged_in_time() -> None:
    """Soak seed 18938: the default z3 solver's preprocessing of one property's disjunction
    ran 9 s past a 0.5 s budget, deaf to its timeout and to the interrupt, and the job hit
    its 30 s wall; the plain solver the checker uses answers in a fraction of a second."""
    o = soak_one(SoakJob(18938))
    assert o.error is None, o.error
    assert not o.signatures
