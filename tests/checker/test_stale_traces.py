"""A trace that is not a run of the spec as it is now — of another spec, recorded before the
spec was edited, by another version of the tool, or with a header that does not fit its
ticks — is a stale or foreign trace: ``crosscheck`` says so and exits 3, before any
alarm is computed, and never blames the lowering (issue 11)."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.check import CheckOptions, check_spec
from checker.cli import main
from checker.crosscheck import ForeignTrace, crosscheck
from frob_spec.loader import load_path
from frob_spec.recording import record_run
from frob_spec.trace import read_trace
from tests.trace_edits import edit_trace, without_import_notes

CLICKS = '''
"""A press within 2 s."""
from frob_spec import Keyboard, Robot, deadline, spec, time_limit, wait

clicks = spec(time_limit(2.0, wait(Keyboard.lbp)), name="clicks",
              robot=Robot("mouse", [Keyboard]), properties=[deadline(3, "within 3 s")])
'''

# spec B: another file with a spec of the same name that does something else
OTHER = CLICKS.replace("time_limit(2.0, wait(Keyboard.lbp))", "wait(Keyboard.rbp)").replace(
    'properties=[deadline(3, "within 3 s")]', "properties=[]")


def record(spec_file: Path, trace: Path) -> Path:
    [s] = load_path(spec_file).specs
    record_run(s, trace, ticks=300, lbp=[None] * 50 + [True])
    return trace


@pytest.fixture
def clicks(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, Path]:
    monkeypatch.chdir(tmp_path)  # a trace's spec file is imported only inside the working folder
    spec_file = tmp_path / "a" / "clicks.py"
    spec_file.parent.mkdir()
    spec_file.write_text(CLICKS)
    return spec_file, record(spec_file, tmp_path / "clicks.jsonl")


def crosscheck_cli(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                   *argv: str) -> tuple[int, str, str]:
    code = main(["crosscheck", *argv, "--out", str(tmp_path / "out"),
                 "--cache", str(tmp_path / "cache")])
    out, err = capsys.readouterr()
    err = without_import_notes(err)
    return code, out, err


def stale(result: tuple[int, str, str], *words: str) -> None:
    code, out, err = result
    assert code == 3, (out, err)
    assert "BUG" not in out + err and "lowering is wrong" not in out + err
    assert "Traceback" not in out + err and err.startswith("error: ")
    for w in words:
        assert w in err, (w, err)
    assert "alarm" not in out  # stopped at the entrance: nothing was cross-checked


def test_a_fresh_trace_is_cross_checked(clicks: tuple[Path, Path], tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    _, trace = clicks
    code, out, err = crosscheck_cli(capsys, tmp_path, str(trace))
    assert code == 0, (out, err)
    assert "no alarm" in out


def test_a_trace_of_spec_a_checked_against_spec_b_is_foreign(
        clicks: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, trace = clicks
    other = tmp_path / "b" / "clicks.py"
    other.parent.mkdir()
    other.write_text(OTHER)
    stale(crosscheck_cli(capsys, tmp_path, str(trace), "--spec", str(other)),
          str(trace), "stale (or foreign) trace", str(other))


def test_a_trace_of_another_task_is_foreign(clicks: tuple[Path, Path], tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    spec_file, trace = clicks
    [s] = load_path(spec_file).specs
    renamed = read_trace(trace)
    renamed.header["spec"]["task"] = "other"
    with pytest.raises(ForeignTrace, match="a foreign trace: a run of 'other'"):
        crosscheck(s, renamed, [])


def test_a_trace_recorded_then_the_spec_edited_is_stale(
        clicks: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec_file, trace = clicks
    spec_file.write_text(CLICKS.replace("time_limit(2.0,", "time_limit(1.0,"))
    stale(crosscheck_cli(capsys, tmp_path, str(trace)), str(trace), "stale",
          "has changed since", "record the run again")


def test_a_trace_whose_header_dt_was_changed_is_refused(
        clicks: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, trace = clicks
    bad = edit_trace(trace, tmp_path / "dt.jsonl", lambda r: r[0].update(dt=0.02))
    stale(crosscheck_cli(capsys, tmp_path, str(bad)), str(bad),
          "tick 1 is at 0.01 s, but the header's dt = 0.02 s puts it at 0.02 s")


def test_a_trace_of_another_tool_version_is_stale(
        clicks: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, trace = clicks
    bad = edit_trace(trace, tmp_path / "old.jsonl", lambda r: r[0].update(tool_version="0.0.1"))
    stale(crosscheck_cli(capsys, tmp_path, str(bad)), str(bad), "recorded by version '0.0.1'")


def test_the_library_refuses_it_before_any_alarm(clicks: tuple[Path, Path],
                                                 tmp_path: Path) -> None:
    spec_file, trace = clicks
    [s] = load_path(spec_file).specs
    results = check_spec(s, "clicks", CheckOptions(out=tmp_path / "out"))
    t = read_trace(trace)
    assert crosscheck(s, t, results).ok
    spec_file.write_text(CLICKS + "\n# edited\n")
    with pytest.raises(ForeignTrace, match="stale"):
        crosscheck(s, t, results)
