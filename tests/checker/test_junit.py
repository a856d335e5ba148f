"""JUnit XML output: valid against the bundled XSD, one case per property, counts that add up."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lxml import etree  # type: ignore[import-untyped]

from checker.batch import check_modules
from checker.check import CheckOptions
from checker.junit import junit_xml, write_junit, xml_text
from checker.result import KINDS, Note, Result, SpecCheck, Verdict, results_of
from frob_spec.loader import load_paths

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = ["examples/wrong_conflict.py", "examples/wrong_never.py"]
XSD = etree.XMLSchema(etree.parse(str(REPO / "checker/schemas/junit.xsd")))


@pytest.fixture(scope="module")
def checks(tmp_path_factory: pytest.TempPathFactory) -> list[SpecCheck]:
    modules = load_paths([str(REPO / e) for e in EXAMPLES])
    return check_modules(modules, CheckOptions(out=tmp_path_factory.mktemp("junit")), jobs=1)


@pytest.fixture(scope="module")
def checked(checks: list[SpecCheck]) -> list[Result]:
    return results_of(checks)


def one(r: Result) -> SpecCheck:
    """``r`` as the check of a spec of its own."""
    return SpecCheck(r.spec, r.task, r.source, [r])


def parse(text: str) -> Any:
    doc = etree.fromstring(text.encode("ascii"))
    XSD.assertValid(doc)
    return doc


def test_a_real_check_validates_with_a_suite_per_module(checks: list[SpecCheck],
                                                        checked: list[Result]) -> None:
    doc = parse(junit_xml(checks, root=REPO))
    assert doc.tag == "testsuites"
    suites = doc.findall("testsuite")
    assert [s.get("name") for s in suites] == ["examples.wrong_conflict", "examples.wrong_never"]
    for suite in suites:
        mine = [r for r in checked if r.spec == suite.get("name")]
        assert suite.get("tests") == str(len(mine)) == str(len(suite.findall("testcase")))
        assert suite.get("failures") == str(sum(r.verdict == "VIOLATED" for r in mine)) == "1"
        assert suite.get("skipped") == "0" and suite.get("errors") == "0"
    assert doc.get("tests") == str(len(checked)) and doc.get("failures") == "2"


def test_cases_name_the_property_and_point_at_its_line(checks: list[SpecCheck],
                                                       checked: list[Result]) -> None:
    cases = parse(junit_xml(checks, root=REPO)).iter("testcase")
    for r, case in zip(checked, cases, strict=True):
        assert case.get("classname") == f"{r.spec}.{r.task}"
        assert case.get("name") == r.property
        assert (REPO / str(case.get("file"))).samefile(r.source["file"])
        assert int(case.get("line")) == r.source["line"]
        out = case.find("system-out").text
        if r.verdict == "PROVEN":
            assert case.find("failure") is None and case.find("skipped") is None
            assert r.certificate and f"certificate: {r.certificate}" in out
            assert Path(r.certificate).is_file()
        else:
            failure = case.find("failure")
            assert failure.get("type") == "VIOLATED" and failure.get("message") == r.reason
            assert r.counterexample and f"counterexample: {r.counterexample}" in failure.text
            assert Path(r.counterexample).is_file()


def test_unknown_is_skipped_with_its_reason() -> None:
    r = Result("m", "t", "no deadlock", "deadlock", "UNKNOWN", "timeout: 30 s ran out", 30.0,
               {"file": "/src/m.py", "line": 4})
    case = parse(junit_xml([one(r)], root=Path("/src"))).find("testsuite/testcase")
    assert case.find("skipped").get("message") == "timeout: 30 s ran out"
    assert case.find("failure") is None
    assert case.get("file") == "m.py"


def test_the_xsd_rejects_malformed_reports(checks: list[SpecCheck]) -> None:
    text = junit_xml(checks, root=REPO)
    for bad in (text.replace('failures="1"', 'failures="one"', 1),
                text.replace('<testcase classname=', '<testcase kind="x" classname=', 1),
                text.replace('time="', 'time="-', 1)):
        assert bad != text
        assert not XSD.validate(etree.fromstring(bad.encode()))


def test_control_characters_become_visible_escapes() -> None:
    assert xml_text("a\x00b\x1b\ud800\ufffe\tc\n") == "a\\x00b\\x1b\\ud800\\ufffe\tc\n"


def test_the_written_file_is_deterministic(checks: list[SpecCheck], tmp_path: Path) -> None:
    write_junit(tmp_path / "a.xml", checks, root=REPO)
    write_junit(tmp_path / "b.xml", checks, root=REPO)
    data = (tmp_path / "a.xml").read_bytes()
    assert data == (tmp_path / "b.xml").read_bytes()
    XSD.assertValid(etree.fromstring(data))


ODD = st.text(st.one_of(st.sampled_from(list("\"'<>&\x00\x07\x1b\t\n\ud800\ufffe]]>é漢🤖")),
                        st.characters()), max_size=30)


@st.composite
def results(draw: st.DrawFn) -> Result:
    verdict: Verdict = draw(st.sampled_from(["PROVEN", "VIOLATED", "UNKNOWN", "ERROR"]))
    cex = "/repo/out/x.cex.jsonl" if verdict == "VIOLATED" else None
    details: dict[str, Any] = {}
    if cex and draw(st.booleans()):
        details = {"events": {draw(ODD): [3]},
                   "active": [{"branch": "1", "task": draw(ODD), "file": "/repo/s.py",
                               "line": 2}]}
    return Result(draw(st.sampled_from(["mod.a", "mod.b", draw(ODD)])), draw(ODD), draw(ODD),
                  "error" if verdict == "ERROR" else draw(st.sampled_from(KINDS[:-1])), verdict,
                  draw(ODD), draw(st.floats()),
                  {"file": draw(st.sampled_from(["/repo/a b/s.py", "/x.py", "<unknown>"])),
                   "line": draw(st.integers(0, 999))},
                  engine=draw(ODD), counterexample=cex,
                  certificate="/repo/out/x.smt2" if verdict == "PROVEN" else None,
                  details=details)


@settings(max_examples=60, deadline=None)
@given(st.lists(results(), max_size=8))
def test_random_results_validate_and_count_right(rs: list[Result]) -> None:
    doc = parse(junit_xml([one(r) for r in rs], root=Path("/repo")))
    total = Counter(r.verdict for r in rs)
    assert doc.get("tests") == str(len(rs))
    assert doc.get("failures") == str(total["VIOLATED"])
    assert doc.get("errors") == str(total["ERROR"])
    assert doc.get("skipped") == str(total["UNKNOWN"])
    suites = doc.findall("testsuite")
    assert [s.get("name") for s in suites] == [xml_text(m) for m in dict.fromkeys(
        r.spec for r in rs)]
    cases = [c for s in suites for c in s.findall("testcase")]
    order = list(dict.fromkeys(r.spec for r in rs))
    by_suite = sorted(rs, key=lambda r: order.index(r.spec))  # sorted() is stable
    assert len(cases) == len(rs)
    for r, case in zip(by_suite, cases, strict=True):
        assert case.get("name") == xml_text(r.property)
        assert case.get("classname") == xml_text(f"{r.spec}.{r.task}")
        assert ("line" in case.attrib) == (r.source["line"] >= 1)
        if r.verdict == "VIOLATED":
            assert case.find("failure").get("message") == xml_text(r.reason)
        elif r.verdict == "UNKNOWN":
            assert case.find("skipped").get("message") == xml_text(r.reason)
        elif r.verdict == "ERROR":
            error = case.find("error")
            assert error.get("type") == "SpecError" and error.get("message") == xml_text(r.reason)
        else:
            assert case.find("failure") is None and case.find("skipped") is None


def test_a_spec_error_is_an_error_case_and_warnings_go_to_the_suite() -> None:
    err = Result("m", "bad", "spec error", "error", "ERROR", "needs Buzzer", 0.0,
                 {"file": "/src/m.py", "line": 6}, details={"hint": "give the robot Buzzer"})
    ok = Result("m", "w", "no deadlock", "deadlock", "PROVEN", "proven", 0.1,
                {"file": "/src/m.py", "line": 9}, certificate="/src/out/x.smt2")
    warned = SpecCheck("m", "w", ok.source, [ok],
                       [Note("time_limit(5) can never fire", {"file": "/src/m.py", "line": 8})])
    doc = parse(junit_xml([one(err), warned], root=Path("/src")))
    (suite,) = doc.findall("testsuite")
    assert suite.get("errors") == "1" and suite.get("tests") == "2"
    error = suite.find("testcase/error")
    assert error.get("message") == "needs Buzzer" and "hint: give the robot Buzzer" in error.text
    assert suite.find("system-err").text == "warning: w: time_limit(5) can never fire (m.py:8)"
