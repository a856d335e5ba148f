"""Tests of ``frob-check run``: its summary, files and exit codes."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from checker.cli import main
from frob_spec.trace import read_trace

ROOT = Path(__file__).resolve().parents[2]
PATROL = str(ROOT / "examples" / "colbert_patrol.py")
CONFLICT = str(ROOT / "examples" / "wrong_conflict.py")
WORLD = str(ROOT / "worlds" / "colbert_patrol.toml")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_a_patrol_run_ends_done_and_writes_its_files(tmp_path: Path,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    trace, plot, timeline = tmp_path / "t.jsonl", tmp_path / "p.png", tmp_path / "tl.png"
    code = main(["run", f"{PATROL}:patrol", "--world", WORLD, "--trace", str(trace),
                 "--plot", str(plot), "--timeline", str(timeline), "--seed", "3"])
    out = capsys.readouterr().out
    assert code == 0
    t = read_trace(trace)
    assert t.end is not None and t.end["status"] == "done"
    assert t.header["seed"] == 3 and t.header["world"]["file"] == WORLD
    assert f"{len(t.ticks)} ticks" in out
    assert "done" in out and "'done'" in out and "conflicts  none" in out
    assert "x real time" in out
    for png in (plot, timeline):
        assert png.read_bytes()[:8] == PNG_SIGNATURE


def test_pictures_without_a_trace_file_come_from_the_trace_in_memory(tmp_path: Path) -> None:
    plot = tmp_path / "p.png"
    assert main(["run", f"{PATROL}:patrol", "--world", WORLD, "--plot", str(plot)]) == 0
    assert plot.read_bytes()[:8] == PNG_SIGNATURE
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.png"]


def test_the_duration_limit_first_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", f"{PATROL}:patrol_forever", "--world", WORLD, "--duration", "2"])
    out = capsys.readouterr().out
    assert code == 2
    assert "duration" in out and "200 ticks" in out


def test_a_conflict_exits_1_and_names_the_writers(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", f"{CONFLICT}:goto_with_nudge", "--world", WORLD])
    out = capsys.readouterr().out
    assert code == 1
    assert "conflict" in out and "set_wheel_speeds" in out and "goto_point" in out


def test_policy_first_goes_on_and_counts_the_conflicts(capsys: pytest.CaptureFixture[str]
                                                       ) -> None:
    code = main(["run", f"{CONFLICT}:goto_with_nudge", "--world", WORLD, "--policy", "first",
                 "--duration", "0.5"])
    out = capsys.readouterr().out
    assert code == 2
    assert "50 tick(s), first at tick 0" in out


@pytest.mark.parametrize(("args", "expected"), [
    (["--world", "nowhere.toml"], "nowhere.toml"),
    (["--world", WORLD, "--scenario", "nothing.toml"], "nothing.toml"),
    (["--world", WORLD, "--dt", "0"], "--dt"),
    (["--world", WORLD, "--duration", "nan"], "--duration"),
])
def test_bad_files_and_values_exit_3_without_a_traceback(
        args: list[str], expected: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", f"{PATROL}:patrol", *args])
    err = capsys.readouterr().err
    assert code == 3
    assert err.startswith("error:") and expected in err and "Traceback" not in err


def test_a_bad_scenario_entry_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    s = tmp_path / "s.toml"
    s.write_text('version = 1\n[[actions]]\ntime = 1\naction = "open_door"\nname = "attic"\n')
    trace = tmp_path / "t.jsonl"
    code = main(["run", f"{PATROL}:patrol", "--world", WORLD, "--scenario", str(s),
                 "--trace", str(trace)])
    err = capsys.readouterr().err
    assert code == 3 and "actions[0]" in err and "attic" in err
    assert not trace.exists()


def test_a_missing_capability_exits_3_before_running(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "blind.py"
    spec.write_text(
        "from frob_spec import Odometry, Robot, Vision, sensor, spec, wait, when\n"
        "watch = spec(wait(when(sensor('ball') != None)), name='watch',\n"
        "             robot=Robot('blind', [Odometry]))\n")
    trace = tmp_path / "t.jsonl"
    code = main(["run", str(spec), "--world", WORLD, "--trace", str(trace)])
    err = capsys.readouterr().err
    assert code == 3 and "Vision" in err and not trace.exists()


def test_usage_errors_exit_3(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["run", f"{PATROL}:patrol"])  # no --world
    assert info.value.code == 3
    with pytest.raises(SystemExit) as info:
        main(["run", f"{PATROL}:patrol", "--world", WORLD, "--policy", "any"])
    assert info.value.code == 3


def test_the_command_line_program_reports_and_exits(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "checker.cli", "run", f"{PATROL}:nope",
                           "--world", WORLD], cwd=ROOT, capture_output=True, text=True,
                          check=False)
    assert done.returncode == 3
    assert "no spec named 'nope'" in done.stderr and "Traceback" not in done.stderr


def test_a_trace_that_cannot_be_written_exits_3_naming_it(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code = main(["run", f"{PATROL}:patrol", "--world", WORLD, "--duration", "1",
                 "--trace", str(blocker / "t.jsonl")])
    err = capsys.readouterr().err
    assert code == 3
    assert "cannot use" in err and str(blocker) in err and "Traceback" not in err


@pytest.mark.parametrize(("value", "said"), [
    ('"near"', "front reads a number, but the override holds it at 'near' (a string)"),
    ("true", "front reads a number, but the override holds it at True (a boolean)"),
])
def test_a_wrongly_typed_override_is_blamed_on_the_scenario(
        value: str, said: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scenario = tmp_path / "s.toml"
    scenario.write_text(f'version = 1\n\n[[overrides]]\nsensor = "front"\nvalue = {value}\n'
                        'from = 0.0\nuntil = 1.0\n')
    code = main(["run", f"{PATROL}:approach", "--world", WORLD, "--scenario", str(scenario),
                 "--duration", "2", "--no-crosscheck"])
    err = capsys.readouterr().err
    assert code == 3
    assert f"error: {scenario}:3: overrides[0]: {said}" in err
    assert "colbert_patrol.py" not in err and "Traceback" not in err
