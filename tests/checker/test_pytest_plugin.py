"""The pytest plugin: ``pytest --frob PATH`` turns each spec property into a test item."""

from __future__ import annotations

import importlib.metadata
import re
import textwrap
from pathlib import Path

import pytest

import checker.batch  # noqa: F401  (imported before pytester's runs, see below)
from checker.check import CheckOptions, check_spec
from checker.pytest_plugin import judge, property_names
from checker.result import Result
from frob_spec.loader import load_path

pytest_plugins = ["pytester"]
# pytester runs pytest in this process and afterwards drops the modules the run imported;
# numpy cannot be imported twice, so the checker (and numpy with it) is imported up here

REPO = Path(__file__).resolve().parents[2]

SPECS = textwrap.dedent('''\
    """Small specs: one that holds, one whose two wheel controllers conflict."""
    from frob_spec import WHEELS, Controller, after, both, deadline, lift_t, spec


    def wheels(v):
        return Controller({WHEELS: (v, v)}, name="wheels")


    calm = spec(lift_t(wheels(0.2)).till(after(0.5)), name="calm",
                properties=[deadline(2.0)])
    clash = spec(both(lift_t(wheels(0.2)).till(after(0.5)),
                      lift_t(wheels(0.1)).till(after(0.5))), name="clash")
    ''')

ALL_RECORDED = textwrap.dedent('''
    EXPECTED = {
        ("calm", "no effector conflict"): "PROVEN",
        ("calm", "no deadlock"): "PROVEN",
        ("calm", "no timelock"): "PROVEN",
        ("calm", "deadline 2s"): "PROVEN",
        ("clash", "no effector conflict"): "VIOLATED",
        ("clash", "no deadlock"): "PROVEN",
        ("clash", "no timelock"): "PROVEN",
    }
    ''')


def plugin() -> list[str]:
    """``-p checker.pytest_plugin`` unless the installed entry point loads it already
    (loading it twice would add its options twice)."""
    eps = importlib.metadata.entry_points(group="pytest11")
    return [] if any(ep.value == "checker.pytest_plugin" for ep in eps) else [
        "-p", "checker.pytest_plugin"]


def run(pytester: pytest.Pytester, *args: str) -> pytest.RunResult:
    return pytester.runpytest(*plugin(), *args)


def test_each_property_is_an_item_with_a_path_spec_property_id(
        pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS)
    res = run(pytester, "--frob", "--collect-only", "-q", "specs.py")
    ids = [line for line in res.stdout.lines if line.startswith("specs.py::")]
    assert ids == ["specs.py::calm::no effector conflict", "specs.py::calm::no deadlock",
                   "specs.py::calm::no timelock", "specs.py::calm::deadline 2s",
                   "specs.py::clash::no effector conflict", "specs.py::clash::no deadlock",
                   "specs.py::clash::no timelock"]
    # collecting does not check: no solver ran, nothing was written
    assert not (pytester.path / ".pytest_cache" / "d" / "frob-check").exists()


def test_proven_passes_and_violated_fails_with_its_counterexample(
        pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS)
    res = run(pytester, "--frob", "specs.py")
    res.assert_outcomes(passed=6, failed=1)
    res.stdout.fnmatch_lines(["*clash::no effector conflict*", "VIOLATED: *both drive*",
                              "  conflict property of spec clash at *specs.py:*",
                              "  counterexample: *.cex.jsonl"])
    cex = next(m.group(1) for line in res.stdout.lines
               if (m := re.match(r"\s+counterexample: (\S+)$", line)))
    assert Path(cex).is_file()
    assert (pytester.path / ".pytest_cache" / "d" / "frob-check") in Path(cex).parents
    assert "Traceback" not in res.stdout.str()


def test_unknown_is_skipped_with_the_reason_and_fails_when_strict(
        pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS)
    # no time at all for the solver: every property ends UNKNOWN (a timeout)
    res = run(pytester, "--frob", "--frob-timeout", "1e-9", "-rs", "specs.py")
    res.assert_outcomes(skipped=7)
    res.stdout.fnmatch_lines(["SKIPPED*UNKNOWN: timeout*"])
    res = run(pytester, "--frob", "--frob-timeout", "1e-9", "--frob-strict", "specs.py")
    res.assert_outcomes(failed=7)


def test_expected_verdicts_decide_by_default(pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS + ALL_RECORDED)
    run(pytester, "--frob", "specs.py").assert_outcomes(passed=7)
    res = run(pytester, "--frob", "--frob-no-expected", "specs.py")
    res.assert_outcomes(passed=6, failed=1)


def test_a_verdict_other_than_the_expected_one_fails(pytester: pytest.Pytester) -> None:
    wrong = ALL_RECORDED.replace('("calm", "deadline 2s"): "PROVEN"',
                                 '("calm", "deadline 2s"): "VIOLATED"')
    unrecorded = ALL_RECORDED.replace('    ("clash", "no timelock"): "PROVEN",\n', "")
    assert wrong != ALL_RECORDED and unrecorded != ALL_RECORDED
    pytester.makepyfile(specs=SPECS + wrong)
    res = run(pytester, "--frob", "specs.py")
    res.assert_outcomes(passed=6, failed=1)
    res.stdout.fnmatch_lines(["expected VIOLATED (EXPECTED), got PROVEN: *"])
    pytester.makepyfile(specs=SPECS + unrecorded)
    res = run(pytester, "--frob", "specs.py")
    res.assert_outcomes(passed=6, failed=1)
    res.stdout.fnmatch_lines(["not recorded in the module's EXPECTED; got PROVEN: *"])


def test_without_frob_normal_collection_is_untouched(pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS, test_plain="def test_one():\n    assert 1 + 1 == 2\n",
                        helper="import frob_spec\n")
    run(pytester).assert_outcomes(passed=1)
    res = run(pytester, "--frob", "--collect-only", "-q")
    ids = [line for line in res.stdout.lines if "::" in line]
    assert "test_plain.py::test_one" in ids  # the plain test is still collected beside the specs
    assert sum(i.startswith("specs.py::") for i in ids) == 7
    assert not any(i.startswith("helper.py::") for i in ids)  # a file without specs: no items


def test_a_spec_file_that_fails_to_load_is_a_collection_error_naming_it(
        pytester: pytest.Pytester) -> None:
    pytester.makepyfile(broken="from frob_spec import spec\n\nraise RuntimeError('boom')\n")
    res = run(pytester, "--frob", "broken.py")
    assert res.ret != 0
    res.stdout.fnmatch_lines(["*ERROR collecting broken.py*",
                              "error: *broken.py:3: loading the spec failed: RuntimeError: boom"])


def test_the_wrong_conflict_example(pytester: pytest.Pytester) -> None:
    (pytester.path / "wrong_conflict.py").write_text(
        (REPO / "examples" / "wrong_conflict.py").read_text())
    res = run(pytester, "--frob", "-v", "wrong_conflict.py")
    res.assert_outcomes(passed=6)  # its EXPECTED records the conflict of goto_with_nudge
    res.stdout.fnmatch_lines(["*wrong_conflict.py::goto_with_nudge::no effector conflict PASSED*"])
    res = run(pytester, "--frob", "--frob-no-expected", "wrong_conflict.py")
    res.assert_outcomes(passed=5, failed=1)
    res.stdout.fnmatch_lines(["*goto_with_nudge::no effector conflict*",
                              "VIOLATED: goto_point*both drive*"])


def test_property_names_match_what_the_checker_reports(tmp_path: Path) -> None:
    for example in ("wrong_conflict", "wrong_never", "wrong_deadline"):
        m = load_path(REPO / "examples" / f"{example}.py")
        for s in m.specs:
            got = [(r.property, r.kind) for r in check_spec(s, m.name, CheckOptions(
                out=tmp_path))]
            assert got == [(n, k) for n, k, _ in property_names(s)]


@pytest.mark.parametrize(("verdict", "expected", "use", "strict", "outcome"), [
    ("PROVEN", None, False, False, "passed"),
    ("VIOLATED", None, False, False, "failed"),
    ("UNKNOWN", None, False, False, "skipped"),
    ("UNKNOWN", None, False, True, "failed"),
    ("VIOLATED", "VIOLATED", True, False, "passed"),
    ("UNKNOWN", "UNKNOWN", True, False, "passed"),
    ("UNKNOWN", "UNKNOWN", True, True, "failed"),  # strict fails an UNKNOWN, recorded or not
    ("UNKNOWN", None, True, True, "failed"),
    ("VIOLATED", "VIOLATED", True, True, "passed"),
    ("PROVEN", "VIOLATED", True, False, "failed"),
    ("PROVEN", None, True, False, "failed"),
])
def test_judge(verdict: str, expected: str | None, use: bool, strict: bool,
               outcome: str) -> None:
    r = Result("m", "t", "p", "deadlock", verdict, "why", 0.0, {})  # type: ignore[arg-type]
    assert judge(r, expected, use, strict)[0] == outcome
    assert judge(None, expected, use, strict)[0] == "failed"  # no verdict never passes


def test_the_items_of_a_wrong_spec_fail_with_its_error_and_the_others_are_checked(
        pytester: pytest.Pytester) -> None:
    pytester.makepyfile(specs=SPECS + textwrap.dedent('''
        from frob_spec import Robot, WheelControl, beep
        loud = spec(beep(), name="loud", robot=Robot("r", [WheelControl]))
        '''))
    res = run(pytester, "--frob", "specs.py", "-rA")
    outcomes = res.parseoutcomes()
    assert outcomes["failed"] == 1 + 3  # clash's conflict, and loud's three items
    text = res.stdout.str()
    assert text.count("spec error: ") >= 3 and "needs effector capability Buzzer" in text
    assert "PASSED specs.py::calm::deadline 2s" in text


def test_strict_fails_an_unknown_that_expected_records(pytester: pytest.Pytester) -> None:
    recorded = ALL_RECORDED
    for verdict in ("PROVEN", "VIOLATED"):
        recorded = recorded.replace(f'"{verdict}"', '"UNKNOWN"')
    pytester.makepyfile(specs=SPECS + recorded)
    # no time for the solver: every verdict is UNKNOWN, as EXPECTED now records
    run(pytester, "--frob", "--frob-timeout", "1e-9", "specs.py").assert_outcomes(passed=7)
    res = run(pytester, "--frob", "--frob-timeout", "1e-9", "--frob-strict", "specs.py")
    res.assert_outcomes(failed=7)
    assert "--frob-strict fails an UNKNOWN, recorded or not" in res.stdout.str()
