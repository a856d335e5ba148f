"""The atomic writer's temporary files: recognisable, cleared when a killed writer left them,
and never the name an error is reported by (issue 11)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from checker.cli import main
from frob_spec.atomic import STALE_SECONDS, clear_stale, is_part, write_atomically
from frob_spec.trace import TraceWriter

ROOT = Path(__file__).resolve().parents[1]
HEADER = {"spec": {"module": "m", "task": "t", "file": "t.py", "line": 1}, "parameters": {},
          "spec_hash": "0" * 64, "dt": 0.01,
          "robot": {"name": "r", "sensors": [], "effectors": []}, "tool_version": "0.1.0"}
TICK = {"tick": 0, "time": 0.0, "inputs": {}, "outputs": {}, "events": {}, "active": [],
        "conflicts": [], "status": "running", "result": None}

# a writer streaming a trace, killed with -9 in the middle of it
WRITER = f'''
import sys, time
sys.path.insert(0, {str(ROOT)!r})
from frob_spec.trace import TraceWriter
w = TraceWriter(sys.argv[1], {HEADER!r})
for k in range(10):
    w.write_tick({{**{TICK!r}, "tick": k, "time": k * 0.01}})
w._file.flush()
print("writing", flush=True)
time.sleep(600)
'''


def old(path: Path, seconds: float = 2 * STALE_SECONDS) -> Path:
    t = time.time() - seconds
    os.utime(path, (t, t))
    return path


def parts(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if is_part(p.name))


def test_a_write_clears_the_stale_temporary_files_of_its_folder(tmp_path: Path) -> None:
    stale = tmp_path / ".report.json.k2j4_x9a.frob-part"
    legacy = tmp_path / ".trace.jsonl.abcdefgh.part"  # named as before
    fresh = tmp_path / ".other.json.zzzzzzzz.frob-part"  # a writer at work right now
    theirs = [tmp_path / n for n in ("notes.part", ".hidden", "movie.mkv.part")]
    for p in (stale, legacy, fresh, *theirs):
        p.write_text("half")
    for p in (stale, legacy, *theirs):
        old(p)
    write_atomically(tmp_path / "report.json", "{}\n")
    assert not stale.exists() and not legacy.exists()
    assert fresh.exists() and all(p.exists() for p in theirs)
    assert (tmp_path / "report.json").read_text() == "{}\n"
    assert parts(tmp_path) == [fresh.name]


def test_a_killed_writer_leaves_a_recognisable_file_the_next_process_clears(
        tmp_path: Path) -> None:
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(out / "run.jsonl")],
                            stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "writing"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    [left] = parts(out)
    assert left.startswith(".run.jsonl.") and left.endswith(".frob-part")
    assert not (out / "run.jsonl").exists()
    # not yet stale: a write in this folder keeps it (a writer could still be at it)
    clear = [sys.executable, "-c", "import sys; sys.path.insert(0, sys.argv[2]); "
             "from frob_spec.atomic import write_atomically; "
             "write_atomically(sys.argv[1], 'x')", str(out / "x.json"), str(ROOT)]
    subprocess.run(clear, check=True)
    assert parts(out) == [left]
    old(out / left)  # an hour later, the next process to write there removes it
    subprocess.run(clear, check=True)
    assert parts(out) == []
    assert clear_stale(out) == []


def test_an_unwritable_output_is_reported_by_its_own_name(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    taken = tmp_path / "report.json"
    taken.mkdir()  # a folder where the file should go
    with pytest.raises(OSError) as info:
        write_atomically(taken, "{}")
    assert info.value.filename == str(taken)
    assert parts(tmp_path) == []
    with pytest.raises(OSError) as trace_info, TraceWriter(taken, HEADER) as w:
        w.write_tick(TICK)
        w.close("stopped")
    assert trace_info.value.filename == str(taken) and parts(tmp_path) == []
    # through the command line: the report's name, never a temporary one
    code = main(["check", str(ROOT / "examples" / "signal_click.py"), "--json", str(taken),
                 "--out", str(tmp_path / "out"), "--cache", str(tmp_path / "cache")])
    err = capsys.readouterr().err
    assert code == 3
    assert f"error: cannot use {taken}:" in err and "frob-part" not in err


@pytest.mark.skipif(not Path("/sys").is_dir(), reason="needs a folder no one may write in")
def test_a_folder_no_one_may_write_in_is_reported_by_the_file_name(tmp_path: Path) -> None:
    target = Path("/sys/frob-report.json")
    try:
        write_atomically(target, "{}")
    except OSError as e:
        assert e.filename == str(target)
    else:  # pragma: no cover - a system that lets us write there
        target.unlink()
        pytest.skip("/sys is writable here")
