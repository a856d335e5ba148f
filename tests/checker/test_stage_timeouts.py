"""A spec that loops at import or inside its task generator no longer hangs ``check`` and
``list``: the import is bounded (exit 3, naming the line), the lowering by ``--timeout``
(UNKNOWN, naming the stage), the listing's exploration by its own limit (issue 11)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

import checker.cli
from checker.check import CheckOptions, check_spec
from checker.cli import main
from frob_spec import limits
from frob_spec.limits import StageTimeout
from frob_spec.loader import load_path

AT_IMPORT = '''
from frob_spec import pure, spec

n = 0
while n >= 0:  # never false
    n += 1

s = spec(pure(1), name="s")
'''

IN_TASK = '''
from frob_spec import Keyboard, Robot, spec, task, wait


@task
def spin():
    n = 0
    while n >= 0:  # never false, and never yields
        n += 1
    yield wait(Keyboard.lbp)


spinning = spec(spin(), name="spinning", robot=Robot("mouse", [Keyboard]))
spinning_too = spec(spin(), name="spinning_too", robot=Robot("mouse", [Keyboard]))
'''


def spec_file(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / f"{name}.py"
    p.write_text(text)
    return p


def loop_line(text: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if "never false" in line)


def test_an_import_that_never_ends_is_a_timeout_naming_its_line(tmp_path: Path) -> None:
    f = spec_file(tmp_path, "at_import", AT_IMPORT)
    t0 = time.perf_counter()
    with pytest.raises(StageTimeout) as info:
        load_path(f, timeout=0.5)
    assert time.perf_counter() - t0 < 5
    e = info.value
    assert e.loc is not None and e.loc.file == str(f)
    assert e.loc.line in (loop_line(AT_IMPORT), loop_line(AT_IMPORT) + 1)
    assert f"importing {f} ran out of time (0.5 s)" in e.message and "loop" in (e.hint or "")


@pytest.mark.parametrize("command", ["check", "list"])
def test_check_and_list_stop_at_an_import_that_never_ends(
        command: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(limits, "IMPORT_SECONDS", 0.5)
    f = spec_file(tmp_path, "at_import", AT_IMPORT)
    t0 = time.perf_counter()
    code = main([command, str(f)])
    _, err = capsys.readouterr()
    assert time.perf_counter() - t0 < 10
    assert code == 3 and "ran out of time" in err and f"{f}:" in err and "Traceback" not in err


def test_a_generator_that_never_yields_is_unknown_with_the_stage_named(tmp_path: Path) -> None:
    m = load_path(spec_file(tmp_path, "in_task", IN_TASK))
    t0 = time.perf_counter()
    results = check_spec(m.specs[0], m.name, CheckOptions(timeout=1.0, out=tmp_path / "out"))
    assert time.perf_counter() - t0 < 5
    assert [r.verdict for r in results] == ["UNKNOWN"] * 3
    for r in results:
        assert r.reason.startswith("timeout: lowering ran out of time (1 s)") and r.engine == \
            "lowering"
        assert f"in_task.py:{loop_line(IN_TASK)}" in r.reason or \
            f"in_task.py:{loop_line(IN_TASK) + 1}" in r.reason


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_check_ends_unknown_within_the_timeout_and_caches_nothing(
        jobs: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = spec_file(tmp_path, "in_task", IN_TASK)
    cache = tmp_path / "cache"
    t0 = time.perf_counter()
    code = main(["check", str(f), "--timeout", "1", "--jobs", jobs, "--cache", str(cache),
                 "--out", str(tmp_path / "out")])
    out, err = capsys.readouterr()
    # per spec: the fingerprint's lowering and the check's, one second each
    assert time.perf_counter() - t0 < 20
    assert code == 2, (out, err)
    assert out.count("lowering ran out of time") == 6 and "0 proven, 0 violated, 6 unknown" in out
    assert not list(cache.glob("*.json"))  # a timeout is never cached


def test_list_explores_what_it_can_in_its_time(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(checker.cli, "EXPLORE_SECONDS", 0.3)
    f = spec_file(tmp_path, "in_task", IN_TASK)
    t0 = time.perf_counter()
    code = main(["list", str(f)])
    out, _ = capsys.readouterr()
    assert time.perf_counter() - t0 < 10
    assert code == 0 and "spinning" in out and "spinning_too" in out
    assert out.count("explored partly (exploring the task ran out of time (0.3 s)") == 2


@pytest.mark.parametrize("command", ["explain", "graph"])
def test_explain_and_graph_stop_at_a_generator_that_never_yields(
        command: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(limits, "LOWERING_SECONDS", 0.5)
    monkeypatch.chdir(tmp_path)
    f = spec_file(tmp_path, "in_task", IN_TASK)
    extra = ["--out", str(tmp_path / "g")] if command == "graph" else []
    t0 = time.perf_counter()
    code = main([command, f"{f}:spinning", *extra])
    _, err = capsys.readouterr()
    assert time.perf_counter() - t0 < 10
    assert code == 3 and "lowering ran out of time (0.5 s)" in err and "Traceback" not in err
