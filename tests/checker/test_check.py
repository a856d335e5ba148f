"""The checker end to end: verdicts at timing boundaries, certificates, counterexamples."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.certificate import recheck
from checker.check import CheckOptions, check_spec
from checker.check import check as check_one
from checker.cli import main
from checker.report import load_schema
from frob_spec import (
    SPEED,
    WHEELS,
    Controller,
    Evaluator,
    after,
    both,
    deadline,
    lift_t,
    not_before,
    race,
    sensor_event,
    spec,
    wait,
)
from frob_spec.trace import read_trace

DT = 0.01


def wheels(v: float = 0.2) -> Controller:
    return Controller({WHEELS: (v, v)}, name="wheels")


def speed() -> Controller:
    return Controller({SPEED: 0.3}, name="speed")


def run_for(ticks: int) -> float:
    return ticks * DT


def check(s, tmp_path: Path):  # type: ignore[no-untyped-def]
    return {r.property: r for r in check_spec(s, "test", CheckOptions(out=tmp_path))}


@pytest.mark.parametrize(("lead", "hold", "conflict"), [
    (49, 50, True),   # the second writer starts one tick before the first stops
    (50, 50, False),  # exactly when it stops: the ticks [0, 50) and [50, ...) do not meet
    (51, 50, False),
])
def test_conflict_iff_the_wait_is_shorter_than_the_hold(tmp_path: Path, lead: int, hold: int,
                                                        conflict: bool) -> None:
    t = both(lift_t(wheels()).till(after(run_for(hold))),
             wait(after(run_for(lead))).then(lambda _: lift_t(wheels(0.1)).till(after(0.1))))
    r = check(spec(t, name="boundary"), tmp_path)["no effector conflict"]
    assert r.verdict == ("VIOLATED" if conflict else "PROVEN")
    if conflict:
        trace = read_trace(r.counterexample)
        hit = [k for k in trace.ticks if k["conflicts"]]
        assert hit and hit[0]["tick"] == lead
    else:
        ok, said = recheck(Path(r.certificate).read_text(), 10)
        assert ok, said


@pytest.mark.parametrize(("earliest", "conflict"), [(0.49, True), (0.50, False), (0.51, False)])
def test_conflict_boundary_with_an_environment_assumption(tmp_path: Path, earliest: float,
                                                          conflict: bool) -> None:
    go = sensor_event("go")
    t = both(lift_t(wheels()).till(after(0.5)),
             wait(go).then(lambda _: lift_t(wheels(0.1)).till(after(0.1))))
    r = check(spec(t, name="env", assumptions=[not_before(go, earliest)]),
              tmp_path)["no effector conflict"]
    assert r.verdict == ("VIOLATED" if conflict else "PROVEN")
    if conflict:
        assert r.details["events"] == {"go": [49]}


def test_heading_and_speed_writers_do_not_conflict(tmp_path: Path) -> None:
    t = race(lift_t(speed()).till(after(1)), lift_t(Controller({WHEELS: (0, 0)})).till(after(2)))
    assert check(spec(t, name="a"), tmp_path)["no effector conflict"].verdict == "VIOLATED"
    t2 = both(lift_t(speed()).till(after(1)), wait(after(2)))
    assert check(spec(t2, name="b"), tmp_path)["no effector conflict"].verdict == "PROVEN"


@pytest.mark.parametrize(("limit", "verdict"), [(1.0, "PROVEN"), (0.99, "VIOLATED")])
def test_deadline_at_its_boundary(tmp_path: Path, limit: float, verdict: str) -> None:
    t = lift_t(speed()).till(after(0.6)).then(lambda _: wait(after(0.4)))
    r = check(spec(t, name="d", properties=[deadline(limit, "d")]), tmp_path)["d"]
    assert r.verdict == verdict
    assert r.details["worst_case_seconds"] == pytest.approx(1.0)


def test_an_unbounded_wait_misses_any_deadline_with_a_real_counterexample(tmp_path: Path) -> None:
    t = wait(sensor_event("door_opens"))
    r = check(spec(t, name="w", properties=[deadline(2, "d")]), tmp_path)["d"]
    assert r.verdict == "VIOLATED"
    trace = read_trace(r.counterexample)
    assert trace.ticks[-1]["status"] == "running" and trace.ticks[-1]["tick"] == 200


# -- the lowering is exact for deterministic terms: the checker agrees with the evaluator -----

def _terms() -> st.SearchStrategy:  # type: ignore[type-arg]
    leaf = st.builds(lambda w, k: lift_t(w).till(after(k * DT)),
                     st.sampled_from([wheels(), speed(), Controller({})]),
                     st.integers(1, 6))
    return st.recursive(leaf, lambda sub: st.one_of(
        st.builds(lambda a, b: race(a, b), sub, sub),
        st.builds(lambda a, b: both(a, b), sub, sub),
        st.builds(lambda a, b: a.then(lambda _: b), sub, sub)), max_leaves=6)


@settings(max_examples=40, deadline=None)
@given(_terms())
def test_checker_agrees_with_the_evaluator_on_deterministic_terms(t) -> None:  # type: ignore[no-untyped-def]
    ev = Evaluator(t, dt=DT)
    steps = [ev.step({}) for _ in range(200) if not ev.done]
    seen_conflict = any(s.conflicts for s in steps)
    import tempfile

    end = steps[-1].time
    props = [deadline(end, "exact")] + ([deadline(end - DT, "short")] if end > DT * 1.5 else [])
    with tempfile.TemporaryDirectory() as d:
        rs = {r.property: r for r in check_spec(spec(t, name="gen", properties=props), "gen",
                                                CheckOptions(out=Path(d)))}
    assert rs["no effector conflict"].verdict == ("VIOLATED" if seen_conflict else "PROVEN")
    assert rs["exact"].verdict == "PROVEN"
    assert rs["exact"].details["worst_case_seconds"] == pytest.approx(end)
    if "short" in rs:
        assert rs["short"].verdict == "VIOLATED"


# -- the CLI -----------------------------------------------------------------------------------

def test_check_cli_on_the_examples_writes_a_valid_report(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["check", "examples/", "--json", str(tmp_path / "r.json"),
                 "--out", str(tmp_path / "out")])
    report = json.loads((tmp_path / "r.json").read_text())
    jsonschema.validate(report, load_schema())
    assert code == report["summary"]["exit_code"] == 1  # the wrong examples are violated
    out = capsys.readouterr().out
    assert "proven" in out and "violated" in out
    for r in report["results"]:
        if r["verdict"] == "PROVEN":
            assert Path(r["certificate"]).exists()
        if r["verdict"] == "VIOLATED":
            assert read_trace(r["counterexample"]).complete


def test_every_example_gives_its_recorded_verdicts(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["check", "examples/", "--expected", "--jobs", "2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0, out[-2000:]
    assert "every verdict as expected" in out


def test_expected_mismatch_exits_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "spec.py"
    f.write_text("from frob_spec import *\n"
                 "s = spec(wait(after(1)), name='w', properties=[deadline(2, 'd')])\n"
                 "EXPECTED = {('w', 'd'): 'VIOLATED', ('w', 'no effector conflict'): 'PROVEN'}\n")
    assert main(["check", str(f), "--expected", "--out", str(tmp_path / "o")]) == 1
    assert "MISMATCH" in capsys.readouterr().out


def test_an_assumption_about_an_event_the_task_never_reads_is_refused(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "typo.py"
    f.write_text("from frob_spec import *\n"
                 "t = wait(sensor_event('stuck'))\n"
                 "s = spec(t, name='t', assumptions=[at_most('stuk', 1)])\n")
    assert main(["check", str(f), "--out", str(tmp_path / "o")]) == 3
    err = capsys.readouterr().err
    assert f"{f}:3" in err and "'stuk'" in err and "stuck" in err and "Traceback" not in err


def test_a_timeout_is_unknown_never_proven(tmp_path: Path) -> None:
    t = both(lift_t(wheels()).till(after(0.5)), wait(after(0.6)).then(lambda _: lift_t(wheels())
                                                                        .till(after(0.1))))
    rs = check_spec(spec(t, name="t", properties=[deadline(1, "d")]), "t",
                    CheckOptions(out=tmp_path, timeout=1e-6))
    for r in rs:
        assert r.verdict == "UNKNOWN", r
        assert "timeout" in r.reason


def test_a_crashed_worker_is_contained(tmp_path: Path) -> None:
    from checker.batch import check_modules
    from frob_spec.loader import load_paths

    f = tmp_path / "crash.py"
    f.write_text("import os\nfrom frob_spec import *\n"
                 "@task\ndef dies():\n    os._exit(7)  # as a crashing solver would\n"
                 "a = spec(dies(), name='dies')\n"
                 "b = spec(wait(after(1)), name='fine', properties=[deadline(2, 'd')])\n")
    rs = check_modules(load_paths([str(f)]), CheckOptions(out=tmp_path / "o"), jobs=2)
    by = {(r.task, r.property): r for c in rs for r in c.results}
    assert by[("dies", "no effector conflict")].verdict == "UNKNOWN"
    assert "process failed" in by[("dies", "no effector conflict")].reason
    assert by[("fine", "d")].verdict == "PROVEN"  # the crash costs only its own verdicts


def test_limits_that_never_fire_and_handlers_that_never_run_are_warned_about(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from frob_spec import TaskException, catch, time_limit

    class Oops(TaskException):
        """Never raised."""

    t = catch(time_limit(5, wait(after(1))), Oops, lambda e: wait(after(1)))
    here = sys._getframe().f_lineno - 1
    got = check_one(spec(t, name="w"), "w", CheckOptions(out=tmp_path))
    assert {w.source["line"] for w in got.warnings} == {here}
    texts = " / ".join(w.message for w in got.warnings)
    assert "time_limit(5) can never fire" in texts and "Oops can never run" in texts
    assert not any("warnings" in r.details for r in got.results)  # the spec's, not a result's
    t2 = time_limit(1, wait(after(5)))
    assert check_one(spec(t2, name="f"), "f", CheckOptions(out=tmp_path)).warnings == []


def test_a_task_function_called_with_keywords_is_lowered_as_one_called_by_position(
        tmp_path: Path) -> None:
    """``goto_point(p, speed=v)`` from a task generator was UNKNOWN ("could not be
    replayed") only for the keyword; each call gets the same verdicts either way."""
    from frob_spec import HeadingControl, Odometry, Robot, task
    from frob_spec.primitives import goto_point

    robot = Robot("r", [Odometry, HeadingControl])

    @task
    def by_keyword():  # type: ignore[no-untyped-def]
        yield goto_point((1.0, 0.0), speed=0.02)

    @task
    def by_position():  # type: ignore[no-untyped-def]
        yield goto_point((1.0, 0.0), 0.02)

    got = {}
    for name, fn in (("kw", by_keyword), ("pos", by_position)):
        s = spec(fn(), name=name, robot=robot, properties=[deadline(8, "soon")])
        got[name] = {r.property: r.verdict for r in
                     check_spec(s, name, CheckOptions(out=tmp_path / name))}
    assert got["kw"] == got["pos"]
    assert got["kw"]["soon"] == "VIOLATED"  # 1 m at 2 cm/s: not within 8 s
    assert "UNKNOWN" not in got["kw"].values()
