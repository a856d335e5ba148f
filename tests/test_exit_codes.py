"""frob-check's exit codes: one table, the most severe outcome wins, internal errors have their
own code, and a run of nothing or a wrongly typed spec is the user's error (3)."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

import checker.cli
from checker.cli import TRACEBACK_ENV, main
from checker.exits import SEVERITY, Exit, worst
from checker.run import exit_code as run_exit_code

ROOT = Path(__file__).resolve().parents[1]

GOOD = textwrap.dedent('''\
    from frob_spec import SPEED, Controller, after, deadline, lift_t, spec

    calm = spec(lift_t(Controller({SPEED: 0.3}, name="speed")).till(after(0.5)), name="calm",
                properties=[deadline(2.0)])
    ''')


# -- the table ------------------------------------------------------------------------------

@given(st.lists(st.sampled_from(list(Exit))))
def test_worst_is_the_most_severe_code_whatever_the_order(codes: list[Exit]) -> None:
    got = worst(*codes)
    assert got == (max(codes, key=SEVERITY.index) if codes else Exit.OK)
    assert worst(*reversed(codes)) == got and worst(got, *codes) == got


def test_the_precedence_is_the_documented_one() -> None:
    assert SEVERITY == (Exit.OK, Exit.UNDECIDED, Exit.FAILED, Exit.ERROR, Exit.INTERNAL,
                        Exit.INTERRUPTED)
    assert [int(c) for c in Exit] == [0, 1, 2, 3, 4, 130]
    with pytest.raises(ValueError):
        worst(7)


def test_a_run_at_its_duration_limit_with_an_alarm_exits_1() -> None:
    assert run_exit_code("duration") == Exit.UNDECIDED
    assert run_exit_code("duration", alarms=1) == Exit.FAILED
    assert run_exit_code("done", alarms=2) == Exit.FAILED
    assert run_exit_code("conflict") == Exit.FAILED and run_exit_code("done") == Exit.OK


BLOCKED = textwrap.dedent('''\
    from frob_spec import HeadingControl, Odometry, Robot, deadline, spec
    from frob_spec.primitives import move

    blocked = spec(move(3.0), name="blocked", robot=Robot("r", [Odometry, HeadingControl]),
                   properties=[deadline(20)])
    ''')

WALL = textwrap.dedent('''\
    version = 1
    name = "wall"
    [room]
    min = [-3.0, -3.0]
    max = [3.0, 3.0]
    [robot]
    x = 0.0
    y = 0.0
    heading = 0.0
    [[obstacles]]
    shape = "box"
    name = "wall"
    x = 1.0
    y = 0.0
    width = 0.2
    height = 4.0
    ''')


@pytest.mark.slow
def test_run_exits_1_when_the_duration_limit_comes_with_an_alarm_and_a_broken_deadline(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A wall stops the move: its contract is broken, the PROVEN deadline passes, and the run
    then reaches --duration. The README promises 1 for an alarm; it used to be 2."""
    (tmp_path / "blocked.py").write_text(BLOCKED)
    (tmp_path / "wall.toml").write_text(WALL)
    code = main(["run", str(tmp_path / "blocked.py"), "--world", str(tmp_path / "wall.toml"),
                 "--duration", "21", "--no-cache", "--out", str(tmp_path / "out")])
    out = capsys.readouterr().out
    assert "ended      duration" in out
    assert "alarm(s)" in out and "'deadline 20s' was PROVEN but this run breaks it" in out
    assert code == Exit.FAILED


# -- internal errors ------------------------------------------------------------------------

def _boom(args: object) -> int:
    raise RuntimeError("an invariant broke\nsecond line")


def test_an_unexpected_exception_is_an_internal_error_with_one_line(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
        ) -> None:
    monkeypatch.delenv(TRACEBACK_ENV, raising=False)
    monkeypatch.setattr(checker.cli, "_cmd_list", _boom)
    (tmp_path / "good.py").write_text(GOOD)
    assert main(["list", str(tmp_path)]) == Exit.INTERNAL == 4
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("frob-check: internal error, please report it: RuntimeError: an "
                          "invariant broke (--traceback")


@pytest.mark.parametrize("how", ["before", "after", "env"])
def test_the_traceback_is_behind_a_flag_or_the_environment(
        how: str, tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(TRACEBACK_ENV, raising=False)
    monkeypatch.setattr(checker.cli, "_cmd_list", _boom)
    argv = {"before": ["--traceback", "list", str(tmp_path)],
            "after": ["list", "--traceback", str(tmp_path)], "env": ["list", str(tmp_path)]}[how]
    if how == "env":
        monkeypatch.setenv(TRACEBACK_ENV, "1")
    assert main(argv) == Exit.INTERNAL
    err = capsys.readouterr().err
    assert "Traceback (most recent call last)" in err and "in _boom" in err
    assert err.rstrip().splitlines()[-1].startswith("frob-check: internal error, please report")


def test_a_spec_error_is_not_an_internal_error(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "bad.py").write_text("from frob_spec import spec\nx = spec(42)\n")
    assert main(["list", str(tmp_path / "bad.py")]) == Exit.ERROR
    assert "internal error" not in capsys.readouterr().err


# -- wrongly typed spec fields --------------------------------------------------------------

TYPED = textwrap.dedent('''\
    from frob_spec.primitives import move
    from frob_spec.properties import Spec
    from frob_spec.source import SourceLoc

    ok = 1
    bad = Spec("bad", move(1.0), SourceLoc("elsewhere.py", 1), "m",
               robot="pioneer")
    ''')


@pytest.mark.parametrize("command", ["list", "check"])
def test_a_spec_with_a_wrongly_typed_field_is_a_user_error_at_its_line(
        command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "typed.py"
    f.write_text(TYPED)
    extra = ["--no-cache", "--jobs", "1", "--out", str(tmp_path / "o")] if command == "check" \
        else []
    assert main([command, str(f), *extra]) == Exit.ERROR
    captured = capsys.readouterr()
    text = captured.err + captured.out
    assert f"{f}:6: the spec 'bad': robot is 'pioneer' (a str), but must be a Robot or None" \
        in text
    assert "hint: build specs with spec(task" in text
    assert "Traceback" not in text and "AttributeError" not in text


@pytest.mark.parametrize(("arg", "said"), [
    ('name=3', "name is 3 (a int), but must be a non-empty str"),
    ('description=5', "description is 5 (a int), but must be a str"),
    ('params=[1, 2]', "params= takes a dict, got list"),
])
def test_spec_refuses_wrongly_typed_arguments_at_the_call(
        arg: str, said: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "s.py"
    f.write_text("from frob_spec import spec\nfrom frob_spec.primitives import move\n\n"
                 f"s = spec(move(1.0), {arg})\n")
    assert main(["list", str(f)]) == Exit.ERROR
    err = capsys.readouterr().err
    assert f"{f}:4: " in err and said in err and "Traceback" not in err


# -- nothing to check -----------------------------------------------------------------------

def _check(tmp_path: Path, *paths: str) -> list[str]:
    return ["check", *paths, "--no-cache", "--jobs", "1", "--out", str(tmp_path / "o"),
            "--json", str(tmp_path / "r.json")]


def test_check_of_an_empty_folder_says_nothing_was_checked_and_exits_3(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "_helper.py").write_text("x = 1\n")  # skipped: not a spec file
    assert main(_check(tmp_path, str(empty))) == Exit.ERROR
    err = capsys.readouterr().err
    assert f"error: {empty}: nothing to check: no spec file under it declares a spec" in err
    assert json.loads((tmp_path / "r.json").read_text())["summary"]["exit_code"] == 3


def test_check_of_a_file_without_specs_exits_3_and_the_other_files_are_reported(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "good.py").write_text(GOOD)
    (tmp_path / "none.py").write_text("import frob_spec\nX = 1\n")
    assert main(_check(tmp_path, str(tmp_path / "good.py"), str(tmp_path / "none.py"))) == 3
    captured = capsys.readouterr()
    assert f"error: {tmp_path / 'none.py'}: nothing to check: it declares no spec" in captured.err
    assert "4 proven, 0 violated, 0 unknown" in captured.out
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["summary"]["PROVEN"] == 4 and report["summary"]["exit_code"] == 3


def test_a_folder_with_a_spec_file_among_others_is_checked_as_usual(tmp_path: Path) -> None:
    (tmp_path / "good.py").write_text(GOOD)
    (tmp_path / "none.py").write_text("X = 1\n")
    assert main(_check(tmp_path, str(tmp_path))) == Exit.OK


def test_list_of_nothing_exits_3(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "none.py").write_text("X = 1\n")
    assert main(["list", str(tmp_path)]) == Exit.ERROR
    assert "nothing to check" in capsys.readouterr().err


def test_prove_of_nothing_exits_3_and_leaves_the_proofs_folder_alone(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    proofs = tmp_path / "proofs"
    proofs.mkdir()
    (proofs / "manifest.json").write_text("{}\n")
    keep = proofs / "0.1" / "x" / "p.smt2"
    keep.parent.mkdir(parents=True)
    keep.write_text("(check-sat)\n")
    assert main(["prove", str(empty), "--write", str(proofs), "--no-cache", "--jobs", "1"]) == 3
    assert "nothing to check" in capsys.readouterr().err
    assert keep.exists() and (proofs / "manifest.json").read_text() == "{}\n"
