"""``frob-check replay``: its output, exit codes and bad input files."""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from checker.cli import main
from frob_spec.loader import load_path

ROOT = Path(__file__).resolve().parents[2]


def never_cex(spec_file: Path, out: Path) -> Path:
    module = load_path(spec_file)
    spec = next(s for s in module.specs if s.name == "announce_early")
    r = next(r for r in check_spec(spec, module.name, CheckOptions(out=out))
             if r.property == "never talks while driving")
    assert r.verdict == "VIOLATED" and r.counterexample
    return Path(r.counterexample)


@pytest.fixture(scope="module")
def cex(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return never_cex(ROOT / "examples" / "wrong_never.py", tmp_path_factory.mktemp("check"))


def rewrite(src: Path, dst: Path, change: Callable[[list[Any]], None]) -> Path:
    """``src``'s records changed in place by ``change``, written to ``dst`` as JSON Lines."""
    records = [json.loads(line) for line in src.read_text().splitlines()]
    change(records)
    dst.write_text("".join(json.dumps(r) + "\n" for r in records))
    return dst


def replay(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """The exit code, stdout and stderr (without the note naming the spec file imported)."""
    code = main(["replay", *args])
    out, err = capsys.readouterr()
    return code, out, "".join(line for line in err.splitlines(keepends=True)
                              if not line.startswith("note: importing "))


def test_a_reproduced_counterexample_exits_0_and_names_its_files(
        cex: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = replay(capsys, str(cex), "--out", str(tmp_path), "--seed", "1")
    assert code == 0, err
    assert out.startswith("REPRODUCED: never talks while driving (never) of announce_early")
    for name in ("trace.jsonl", "scenario.json", "world.json", "trajectory.png",
                 "timeline.png", "player.html", "report.json"):
        assert str(tmp_path / name) in out and (tmp_path / name).is_file()
    assert json.loads((tmp_path / "report.json").read_text())["verdict"] == "REPRODUCED"


def test_a_violation_the_physics_does_not_show_exits_1(
        cex: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    def earlier(records: list[Any]) -> None:  # says it is broken on tick 0, long before
        records[0]["counterexample"]["tick"] = 0
        records[1]["violations"] = ["never talks while driving"]

    edited = rewrite(cex, tmp_path / "edited.cex.jsonl", earlier)
    code, out, _ = replay(capsys, str(edited), "--out", str(tmp_path / "r"))
    assert code == 1
    assert out.startswith("NOT REPRODUCED")
    assert "'never talks while driving' is not broken within 0.5 s of t = 0 s" in out


def test_a_changed_spec_is_a_warning_not_an_error(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
        ) -> None:
    monkeypatch.chdir(tmp_path)  # the project: a spec file outside it is not imported
    spec_file = tmp_path / "wrong_never.py"
    shutil.copy(ROOT / "examples" / "wrong_never.py", spec_file)
    path = never_cex(spec_file, tmp_path / "check")
    spec_file.write_text(spec_file.read_text() + "\n# edited after the check\n")
    code, out, err = replay(capsys, str(path), "--out", str(tmp_path / "r"))
    assert code == 0 and out.startswith("REPRODUCED")
    assert "warning:" in err and "has changed" in err
    assert json.loads((tmp_path / "r" / "report.json").read_text())["spec_changed"] is True


def header(change: Callable[[dict[str, Any]], None]) -> Callable[[list[Any]], None]:
    return lambda records: change(records[0])


def set_position(records: list[Any]) -> None:
    records[1]["inputs"]["position"] = [1e300, 0.0]


BAD: dict[str, tuple[Callable[[list[Any]], None], str]] = {
    "truncated": (lambda r: r.pop(), "truncated trace"),
    "no counterexample": (header(lambda h: h.pop("counterexample")),
                          "this trace is not a counterexample; use `frob-check crosscheck`"),
    "wrong version": (header(lambda h: h.update(version=2)), "trace version 2 is not supported"),
    "spec missing": (header(lambda h: h["spec"].update(file="/nowhere/gone.py")),
                     "its spec file /nowhere/gone.py is missing"),
    "spec renamed": (header(lambda h: h["spec"].update(task="renamed")),
                     "its spec 'renamed' is not in"),
    "tick beyond the trace": (header(lambda h: h["counterexample"].update(tick=10**12)),
                              "counterexample.tick 1000000000000 is not a tick of the trace"),
    "unknown kind": (header(lambda h: h["counterexample"].update(kind="liveness")),
                     "counterexample.kind 'liveness' is not one of"),
    "huge position": (set_position, "beyond 10000 m"),
    "huge reading": (header(lambda h: h["counterexample"].update(readings={"5": {"front": 1e200}})),
                     "is not a finite value"),
    "reading off the trace": (header(lambda h: h["counterexample"].update(
        readings={"999999": {"front": 1.0}})), "which is not a tick of the trace"),
    "huge dt": (header(lambda h: h.update(dt=1e300)), "dt = 1e+300 s"),
    "a monitor the spec lacks": (header(lambda h: h["counterexample"].update(
        property="never stands still")), "it refutes 'never stands still', which is not a "
        "property of 'announce_early'"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_counterexample_file_exits_3_naming_it(
        case: str, cex: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    change, message = BAD[case]
    bad = rewrite(cex, tmp_path / "bad.cex.jsonl", change)
    code, out, err = replay(capsys, str(bad), "--out", str(tmp_path / "r"))
    assert code == 3
    assert err.startswith("error: ") and str(bad) in err and message in err, err
    assert "Traceback" not in err + out and not (tmp_path / "r" / "report.json").exists()


@pytest.mark.parametrize("text", ["not json at all\n", "", '{"type": "tick"}\n',
                                  '{"format": "frob-trace", "version": 1, "type": "header", '
                                  '"dt": NaN}\n'])
def test_files_that_are_no_trace_exit_3(text: str, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "x.cex.jsonl"
    bad.write_text(text)
    code, out, err = replay(capsys, str(bad))
    assert code == 3 and err.startswith(f"error: {bad}") and "Traceback" not in err + out


def test_a_nan_in_a_tick_exits_3(cex: Path, tmp_path: Path,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    lines = cex.read_text().splitlines()
    lines[2] = lines[2].replace('"heading":0.0', '"heading":NaN', 1)
    assert "NaN" in lines[2]
    bad = tmp_path / "nan.cex.jsonl"
    bad.write_text("\n".join(lines) + "\n")
    code, _, err = replay(capsys, str(bad))
    assert code == 3 and f"{bad}:3" in err and "Traceback" not in err


def test_a_missing_file_and_a_bad_slack_or_world_exit_3(
        cex: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = replay(capsys, str(tmp_path / "none.cex.jsonl"))
    assert code == 3 and "cannot read trace file" in err
    code, _, err = replay(capsys, str(cex), "--slack", "-1")
    assert code == 3 and "--slack" in err
    world = tmp_path / "w.toml"
    world.write_text("version = 1\n[room]\nmin = [0.0, 0.0]\nmax = [-1.0, 1.0]\n")
    code, _, err = replay(capsys, str(cex), "--world", str(world))
    assert code == 3 and str(world) in err and "Traceback" not in err
