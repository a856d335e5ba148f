"""What a spec is, decided once: every command refuses the same specs with the same error,
a spec error costs only its own spec's results, and warnings belong to their spec."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from checker.cli import main
from checker.report import load_schema
from checker.sarif import load_schema as sarif_schema

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "open_floor.toml")

HEAD = '''\
from frob_spec import *
from frob_spec.capabilities import Effector
'''

# each: (spec source after HEAD, its name, the line the error is at (after HEAD), words)
WRONG = {
    "beep_on_wheels": (
        "@task\n"
        "def t():\n"
        "    yield wait(after(1))\n"
        "    yield beep()\n"
        "s = spec(t(), name='s', robot=Robot('r', [WheelControl]))\n",
        4, ("needs effector capability Buzzer", "robot 'r' does not have", "give the robot")),
    "property_on_a_missing_effector": (
        "s = spec(wait(after(1)), name='s', robot=Robot('r', [WheelControl]),\n"
        "         properties=[never_(commanding(BUZZER), 'quiet')])\n",
        2, ("'quiet' is about the effector buzzer", "does not have", "drop the property")),
    "property_on_no_effector": (
        "LASER = Effector('laser', 'Laser', frozenset({'laser'}))\n"
        "s = spec(wait(after(1)), name='s',\n"
        "         properties=[never_(commanding(LASER), 'dark')])\n",
        3, ("'dark' is about the effector 'laser', which does not exist",)),
    "property_reads_a_missing_sensor": (
        "s = spec(wait(after(1)), name='s', robot=Robot('r', [WheelControl]),\n"
        "         properties=[always(RangeDetection.front > 0.1, 'clear')])\n",
        2, ("'clear' reads front", "RangeDetection")),
    "assumption_about_an_unread_event": (
        "s = spec(wait(after(1)), name='s', assumptions=[at_most('stuk', 1)])\n",
        1, ("'stuk'", "never reads")),
}


def _write(tmp_path: Path, name: str, body: str) -> Path:
    f = tmp_path / f"{name}.py"
    f.write_text(HEAD + body)
    return f


def _error(err: str) -> tuple[str, str]:
    """The ``error: file:line: message`` line and its hint, as a command printed them."""
    lines = err.strip().splitlines()
    head = next(i for i, x in enumerate(lines) if x.startswith("error: "))
    assert lines[head + 1].startswith("  hint: ")
    return lines[head], lines[head + 1]


@pytest.mark.parametrize("case", sorted(WRONG))
def test_check_run_prove_explain_graph_and_fuzz_refuse_a_wrong_spec_alike(
        case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    body, line, words = WRONG[case]
    f = _write(tmp_path, case, body)
    target = f"{f}:s"
    out = str(tmp_path / "out")
    commands = {
        "check": ["check", str(f), "--out", out, "--jobs", "1", "--no-cache"],
        "run": ["run", target, "--world", WORLD, "--duration", "2", "--no-cache"],
        "prove": ["prove", str(f), "--write", str(tmp_path / "proofs"), "--jobs", "1",
                  "--no-cache"],
        "explain": ["explain", target],
        "graph": ["graph", target, "--out", str(tmp_path / "g")],
        "fuzz": ["fuzz", target, "--runs", "1", "--out", out, "--no-cache"],
    }
    said = {}
    for name, argv in commands.items():
        capsys.readouterr()
        assert main(argv) == 3, name
        err = capsys.readouterr().err
        assert "Traceback" not in err
        said[name] = _error(err)
    first, hint = said["check"]
    assert first.startswith(f"error: {f}:{line + 2}: "), first  # + the two lines of HEAD
    assert all(w in first + hint for w in words), (first, hint)
    assert set(said.values()) == {(first, hint)}, said  # the very same error everywhere
    assert not (tmp_path / "proofs").exists() and not (tmp_path / "g").exists()


SPLIT = '''\
good = spec(wait(after(1)), name='good', properties=[deadline(2, 'in time')])
bad = spec(beep(), name='bad', robot=Robot('r', [WheelControl]))
limited = spec(time_limit(5, wait(after(1))), name='limited')
'''


def test_a_spec_error_costs_only_its_spec_and_every_format_reports_it(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from lxml import etree  # type: ignore[import-untyped]

    f = _write(tmp_path, "split", SPLIT)
    broken = tmp_path / "broken.py"
    broken.write_text("from frob_spec import *\nraise RuntimeError('half written')\n")
    other = _write(tmp_path, "other", "fine = spec(wait(after(1)), name='fine')\n")
    files = {k: tmp_path / f"r.{k}" for k in ("json", "sarif", "xml")}
    code = main(["check", str(broken), str(f), str(other), "--out", str(tmp_path / "o"),
                 "--jobs", "2", "--no-cache", "--json", str(files["json"]),
                 "--sarif", str(files["sarif"]), "--junit", str(files["xml"])])
    out, err = capsys.readouterr()
    assert code == 3
    # the report: everything else checked, the errors where they are
    report = json.loads(files["json"].read_text())
    jsonschema.Draft202012Validator(load_schema()).validate(report)
    assert report["summary"]["exit_code"] == 3 and report["summary"]["ERROR"] == 2
    by = {(r["task"], r["property"]): r for r in report["results"]}
    assert by[("good", "in time")]["verdict"] == "PROVEN"
    assert by[("fine", "no deadlock")]["verdict"] == "PROVEN"
    assert by[("limited", "no effector conflict")]["verdict"] == "PROVEN"
    bad = by[("bad", "spec error")]
    assert bad["verdict"] == "ERROR" and bad["kind"] == "error"
    assert bad["source"] == {"file": str(f), "line": 4}
    assert "needs effector capability Buzzer" in bad["reason"] and "Buzzer" in bad["details"][
        "hint"]
    assert not any(k[0] == "bad" and k[1] != "spec error" for k in by)  # no verdict for it
    module = by[("", "spec error")]
    assert module["spec"] == "broken" or module["spec"].endswith(".broken")
    assert module["source"] == {"file": str(broken), "line": 2}
    assert "RuntimeError: half written" in module["reason"]
    # the text: the rows, the error under its row, and on stderr as every command says it
    assert re.search(r"bad\s+spec error\s+ERROR", out) and "half written" in out
    assert f"error: {f}:4: " in err and f"error: {broken}:2: " in err
    # SARIF: an error result with the spec-error rule, at the line
    log = json.loads(files["sarif"].read_text())
    jsonschema.Draft7Validator(sarif_schema()).validate(log)
    run = log["runs"][0]
    errors = [r for r in run["results"] if r["ruleId"] == "frob/error"]
    assert [(r["level"], r["locations"][0]["physicalLocation"].get("region", {}).get(
        "startLine")) for r in errors] == [("error", 2), ("error", 4)]
    assert any(rule["id"] == "frob/error" and rule["name"] == "SpecError"
               for rule in run["tool"]["driver"]["rules"])
    # JUnit: an error case for each
    doc = etree.parse(str(files["xml"]))
    etree.XMLSchema(etree.parse(str(ROOT / "checker/schemas/junit.xsd"))).assertValid(doc)
    cases = doc.findall(".//testcase[error]")
    assert sorted((c.get("classname").rsplit(".", 1)[-1], c.get("name"), c.get("line"))
                  for c in cases) == [("", "spec error", "2"), ("bad", "spec error", "4")]
    assert all(c.find("error").get("type") == "SpecError" for c in cases)
    assert doc.getroot().get("errors") == "2"


def test_with_expected_a_spec_error_is_still_exit_3(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    f = _write(tmp_path, "exp", SPLIT + "EXPECTED = {('good', 'in time'): 'PROVEN'}\n")
    assert main(["check", str(f), "--expected", "--jobs", "1", "--no-cache",
                 "--out", str(tmp_path / "o")]) == 3
    out = capsys.readouterr().out
    assert "1 spec error(s)" in out


def test_warnings_belong_to_their_spec_at_their_line(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = _write(tmp_path, "split", SPLIT.replace("bad = spec(beep(), name='bad', robot=Robot('r',"
                                                " [WheelControl]))", "# no error here"))
    js, sarif = tmp_path / "r.json", tmp_path / "r.sarif"
    assert main(["check", str(f), "--out", str(tmp_path / "o"), "--jobs", "1", "--no-cache",
                 "--json", str(js), "--sarif", str(sarif)]) == 0
    out = capsys.readouterr().out
    report = json.loads(js.read_text())
    jsonschema.Draft202012Validator(load_schema()).validate(report)
    specs = {s["task"]: s for s in report["specs"]}
    assert specs["good"]["warnings"] == []
    (w,) = specs["limited"]["warnings"]
    assert w["source"] == {"file": str(f), "line": 5} and "time_limit(5) can never fire" in w[
        "message"]
    assert report["summary"]["warnings"] == 1
    assert not any("warnings" in r["details"] for r in report["results"])
    # the text prints it under the spec's rows
    lines = out.splitlines()
    at = next(i for i, x in enumerate(lines) if "time_limit(5) can never fire" in x)
    assert lines[at].startswith("    warning: ") and "split.py:5" in lines[at]
    assert "limited" in lines[at - 1] and "no timelock" in lines[at - 1]
    # SARIF: a warning-level result at the line
    results = json.loads(sarif.read_text())["runs"][0]["results"]
    (warned,) = [r for r in results if r["ruleId"] == "frob/warning"]
    assert warned["level"] == "warning"
    assert warned["locations"][0]["physicalLocation"]["region"]["startLine"] == 5


def test_run_loads_its_spec_once_and_lowers_it_once(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    import checker.lowering
    import frob_spec.loader

    counts = {"load": 0, "lower": 0}

    def counted(name: str, real: Any) -> Any:
        def f(*a: Any, **k: Any) -> Any:
            counts[name] += 1
            return real(*a, **k)
        return f

    monkeypatch.setattr(frob_spec.loader, "load_path", counted("load", frob_spec.loader.load_path))
    monkeypatch.setattr(checker.lowering, "lower", counted("lower", checker.lowering.lower))
    checker.lowering.forget()
    f = _write(tmp_path, "once", SPLIT.replace("bad = spec(beep(), name='bad', robot=Robot('r',"
                                               " [WheelControl]))", "# no error here"))
    code = main(["run", f"{f}:good", "--world", WORLD, "--cache", str(tmp_path / "cache"),
                 "--out", str(tmp_path / "o")])
    assert code == 0, capsys.readouterr()
    assert "no alarm" in capsys.readouterr().out  # the check and the cross-check did run
    assert counts == {"load": 1, "lower": 1}


def test_each_rule_has_one_home_in_the_sources() -> None:
    """A second copy of "lower as check does" or of "find a spec by name" is a rule that can
    drift from the first (explain once lowered without the run's scope)."""
    copies = {
        r"\bLowerCtx\(": {"checker/lowering.py"},  # lowering a spec: checker.lowering only
        r"\.name == (name|task)\b|\bs\.name == ": {"frob_spec/loader.py"},  # find_spec only
        r"\.rpartition\(\":\"\)": {"frob_spec/loader.py"},  # FILE:NAME: split_target only
    }
    for pattern, homes in copies.items():
        found = {f.relative_to(ROOT).as_posix()
                 for folder in ("frob_spec", "checker", "runtime", "bench")
                 for f in (ROOT / folder).rglob("*.py") if re.search(pattern, f.read_text())}
        assert found <= homes, (pattern, found - homes)


# a parameter read from data: (the line that reads it, the words of the refusal)
FROM_DATA = {
    "after": ("yield wait(after(x * 0.01))", "the seconds of after"),
    "every": ("yield wait(every(x * 0.01))", "the seconds of every"),
    "repeat": ("yield repeat(x, wait(after(0.01)))", "repeat's count"),
    "time_limit": ("yield time_limit(x * 0.01, wait(after(1)))", "a time limit's seconds"),
    "delay": ("yield snapshot_now(delay(sensor('a'), x * 0.01, initial=0))", "delay's seconds"),
}


@pytest.mark.parametrize("case", sorted(FROM_DATA))
def test_a_parameter_read_from_data_is_unknown_at_its_line_never_a_spec_error(
        case: str, tmp_path: Path) -> None:
    """The spec is well formed (the evaluator runs it); the checker, which stands in for
    the value read back, can give no verdict: UNKNOWN naming the line, not exit 3."""
    from checker.check import CheckOptions, check_spec
    from frob_spec import Evaluator
    from frob_spec.loader import load_path

    line, words = FROM_DATA[case]
    src = HEAD + ("@task\n"
                  "def t():\n"
                  "    yield db_set('n', 3)\n"
                  "    x = yield snapshot_now(db('n'))\n"
                  f"    {line}\n"
                  "s = spec(t(), name='s', properties=[deadline(5, 'soon')])\n")
    f = tmp_path / f"data_{case}.py"
    f.write_text(src)
    (s,) = load_path(f).specs
    ev = Evaluator(s.task, dt=0.01)
    for _ in range(200):  # it runs, and ends
        if ev.step({"a": 1.0}).status != "running":
            break
    results = check_spec(s, "s", CheckOptions(out=tmp_path / "out"))
    assert results and all(r.verdict == "UNKNOWN" for r in results)
    at = f"{f}:{src.count(chr(10), 0, src.index(line)) + 1}"
    assert all(words in r.reason and at in r.reason for r in results), results[0].reason
    assert main(["check", str(f), "--out", str(tmp_path / "cli")]) == 2  # UNKNOWN, not 3
