"""frob-check's command line: list, --json, --version, and its errors."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import frob_spec
from checker.cli import EXIT_ERROR, EXIT_OK, main

SPEC = textwrap.dedent('''\
    """A demo spec."""
    from frob_spec import (HeadingControl, Odometry, Robot, StuckDetection, at_most, deadline,
                           never_, spec, task, commanded, SPEED)
    from frob_spec.primitives import move, turn_to


    @task
    def patrol(n):
        while n != 0:
            n -= 1
            yield turn_to(180)
            yield move(1.0)


    demo = spec(patrol(2), name="patrol",
                robot=Robot("r", [Odometry, HeadingControl, StuckDetection]),
                properties=[deadline(60), never_(commanded(SPEED, 0.0) > 1.0, "too fast")],
                assumptions=[at_most(StuckDetection.stuck, 1)])
    ''')


@pytest.fixture
def spec_dir(tmp_path: Path) -> Path:
    (tmp_path / "demo.py").write_text(SPEC)
    (tmp_path / "_helper.py").write_text("raise RuntimeError('helpers are not loaded')\n")
    return tmp_path


def test_list_text_shows_task_capabilities_properties_and_lines(
        spec_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list", str(spec_dir)]) == EXIT_OK
    out = capsys.readouterr().out
    assert f"patrol  ({spec_dir / 'demo.py'}:15)" in out
    assert "sensors:   Odometry  [heading, position]" in out
    assert "effectors: HeadingControl  [heading, speed]" in out
    assert "deadline   finishes within 60 s  (line 17)" in out
    assert "never      never too fast  (line 17)" in out
    assert "at_most        stuck occurs at most 1 time(s)  (line 18)" in out


def test_list_json_has_the_documented_fields(spec_dir: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list", "--json", str(spec_dir / "demo.py")]) == EXIT_OK
    tasks = json.loads(capsys.readouterr().out)
    assert isinstance(tasks, list) and len(tasks) == 1
    t = tasks[0]
    for key in ("name", "module", "source", "sensors", "effectors", "properties",
                "assumptions"):
        assert key in t
    assert t["name"] == "patrol"
    assert t["source"] == {"file": str(spec_dir / "demo.py"), "line": 15}
    assert t["sensors"] == ["Odometry"]
    assert t["effectors"] == ["HeadingControl"]
    assert [p["kind"] for p in t["properties"]] == ["deadline", "never"]
    assert t["assumptions"][0]["event"] == "stuck"
    assert t["explored"]["complete"] is True


def test_version_and_help(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert frob_spec.__version__ in capsys.readouterr().out
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    assert e.value.code == 0
    assert "list" in capsys.readouterr().out


def test_usage_error_exits_3(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["list"])
    assert e.value.code == EXIT_ERROR


def test_missing_path_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list", str(tmp_path / "nope")]) == EXIT_ERROR
    err = capsys.readouterr().err
    assert "no such file or folder" in err and "Traceback" not in err


@pytest.mark.parametrize(("body", "line", "words"), [
    ("x = 1\ndef f(:\n", 2, "SyntaxError"),
    ("from frob_spec import sensor\nif sensor('x') > 1:\n    pass\n", 2, "no single truth value"),
    ("from frob_spec import lift\nb = lift(3, 4)\n", 2, "lift needs a function"),
    ("import frob_spec\n\nraise ValueError('boom')\n", 3, "ValueError: boom"),
])
def test_spec_errors_name_file_and_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                        body: str, line: int, words: str) -> None:
    f = tmp_path / "bad.py"
    f.write_text(body)
    assert main(["list", str(f)]) == EXIT_ERROR
    err = capsys.readouterr().err
    assert f"{f}:{line}" in err
    assert words in err
    assert "Traceback" not in err


def test_console_script_exit_codes_without_traceback(tmp_path: Path) -> None:
    f = tmp_path / "bad.py"
    f.write_text("from frob_spec import sensor\nif sensor('x'):\n    pass\n")
    r = subprocess.run([sys.executable, "-m", "checker.cli", "list", str(f)],
                       capture_output=True, text=True, check=False)
    assert r.returncode == EXIT_ERROR
    assert "Traceback" not in r.stderr
    assert f"{f}:2" in r.stderr


def test_exploration_is_not_fooled_by_reused_object_ids() -> None:
    from typing import Any

    from frob_spec import requirements, sensor_event, task, wait

    def job(i: int) -> Any:
        @task
        def body() -> Any:
            yield wait(sensor_event(f"go{i}"))  # a new task each replay, freed after it

        return body()

    from frob_spec import both

    t = both(both(job(0), job(1)), both(job(2), job(3)))
    assert requirements(t).sensors == {"go0", "go1", "go2", "go3"}
