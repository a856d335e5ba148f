"""The verdict cache: hits re-earn their verdicts, edits miss, corrupt entries are rebuilt."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from random import Random

import pytest
from hypothesis import given
from hypothesis import strategies as st

from checker.batch import check_modules
from checker.cache import VERSION, Cache, entry_checksum
from checker.check import CheckOptions
from checker.cli import main
from checker.fingerprint import canonical, fingerprint
from checker.result import Result, SpecCheck, results_of
from frob_spec.loader import load_paths

ROOT = Path(__file__).resolve().parents[2]

SPEC = '''\
from frob_spec import SPEED, Controller, after, deadline, lift_t, spec

run = lift_t(Controller({SPEED: 0.3}, name="speed")).till(after(RUN))
s = spec(run, name="short", properties=[deadline(LIMIT, "in time")])
'''


def write_spec(path: Path, run: float = 1.0, limit: float = 2.0, head: str = "") -> Path:
    path.write_text(head + SPEC.replace("RUN", repr(run)).replace("LIMIT", repr(limit)))
    return path


def verdicts(results: list[Result]) -> dict[tuple[str, str], str]:
    return {(r.task, r.property): r.verdict for r in results}


def checks(paths: list[Path], cache: Cache | None, out: Path, jobs: int = 1
           ) -> list[SpecCheck]:
    return check_modules(load_paths([str(p) for p in paths]), CheckOptions(out=out), jobs,
                         cache=cache)


def run(paths: list[Path], cache: Cache | None, out: Path, jobs: int = 1) -> list[Result]:
    return results_of(checks(paths, cache, out, jobs))


def test_a_second_check_of_unchanged_examples_is_a_hit_with_the_same_verdicts(
        tmp_path: Path) -> None:
    paths = [ROOT / "examples" / "wrong_conflict.py", ROOT / "examples" / "wrong_never.py"]
    cache = Cache(tmp_path / "cache")
    first = run(paths, cache, tmp_path / "out1", jobs=2)
    assert not any(r.engine.startswith("cache") for r in first)
    second = run(paths, cache, tmp_path / "out2", jobs=2)
    assert verdicts(second) == verdicts(first)
    assert all(r.engine.startswith("cache+") for r in second)
    assert [r.reason for r in second] == [r.reason for r in first]
    assert [r.source for r in second] == [r.source for r in first]
    for r in second:  # the files are in the new --out folder and are what was checked
        for f in (r.certificate, r.counterexample):
            if f is not None:
                assert Path(f).is_relative_to(tmp_path / "out2")
                old = Path(f.replace(str(tmp_path / "out2"), str(tmp_path / "out1")))
                assert Path(f).read_text() == old.read_text()
    assert any(r.verdict == "VIOLATED" for r in second)


@pytest.mark.parametrize("edit", ["bound", "line"])
def test_editing_a_spec_misses(tmp_path: Path, edit: str) -> None:
    f = write_spec(tmp_path / "s.py", run=1.0, limit=2.0)
    cache = Cache(tmp_path / "cache")
    assert verdicts(run([f], cache, tmp_path / "o"))[("short", "in time")] == "PROVEN"
    if edit == "bound":
        write_spec(f, run=1.0, limit=0.5)
    else:
        write_spec(f, run=1.0, limit=2.0, head="# a line more\n")
    again = run([f], cache, tmp_path / "o")
    assert not any(r.engine.startswith("cache") for r in again)
    want = "VIOLATED" if edit == "bound" else "PROVEN"
    assert verdicts(again)[("short", "in time")] == want
    if edit == "line":
        assert {r.source["line"] for r in again if r.property == "in time"} == {5}
    assert len(list((tmp_path / "cache").glob("*.json"))) == 2


def _entry(cache: Cache) -> Path:
    (entry,) = cache.folder.glob("*.json")
    return entry


def _flip_certificate(entry: Path) -> None:
    d = json.loads(entry.read_text())
    rel, text = next((k, v) for k, v in sorted(d["files"].items()) if k.endswith("in_time.smt2"))
    # the deadline's tick bound is the constant that makes the proof: move it below the run
    d["files"][rel] = text.replace("200", "50")
    assert d["files"][rel] != text
    d["checksum"] = entry_checksum(d)  # consistent, so only the re-check can catch it
    entry.write_text(json.dumps(d))


@pytest.mark.parametrize(("damage", "why"), [
    ("truncate", "not readable JSON"), ("garble", "damaged"),
    ("certificate", "not the obligation check states"), ("other spec", "it is the entry of"),
    ("version", f"version {VERSION} entry")])
def test_a_corrupt_entry_is_ignored_and_rebuilt(tmp_path: Path, damage: str, why: str,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    f = write_spec(tmp_path / "s.py", run=1.0, limit=2.0)
    cache = Cache(tmp_path / "cache")
    first = run([f], cache, tmp_path / "o")
    entry = _entry(cache)
    if damage == "truncate":
        entry.write_text(entry.read_text()[:100])
    elif damage == "garble":
        # one reason's text changed: still JSON, no longer the data its checksum was made
        # of (a flipped byte may break the syntax instead, which is another case)
        d = json.loads(entry.read_text())
        results = next(v for v in d.values() if isinstance(v, list) and v
                       and isinstance(v[0], dict) and "reason" in v[0])
        results[0]["reason"] += " (edited)"
        entry.write_text(json.dumps(d))
    elif damage == "certificate":
        _flip_certificate(entry)
    elif damage == "other spec":  # a tighter spec's entry (its deadline VIOLATED) put in place
        g = write_spec(tmp_path / "other.py", run=1.0, limit=0.5)
        other = Cache(tmp_path / "cache2")
        run([g], other, tmp_path / "o2")
        shutil.copy(_entry(other), entry)
    else:
        d = json.loads(entry.read_text())
        d["version"] = 99
        d["checksum"] = entry_checksum(d)
        entry.write_text(json.dumps(d))
    capsys.readouterr()
    again = run([f], cache, tmp_path / "o")
    err = capsys.readouterr().err
    assert "ignoring cache entry" in err and why in err
    assert not any(r.engine.startswith("cache") for r in again)
    assert verdicts(again) == verdicts(first)
    assert verdicts(again)[("short", "in time")] == "PROVEN"
    third = run([f], cache, tmp_path / "o")  # rebuilt: a hit again
    assert all(r.engine.startswith("cache+") for r in third)


def test_no_cache_writes_nothing_to_the_cache_folder(tmp_path: Path) -> None:
    f = write_spec(tmp_path / "s.py")
    folder = tmp_path / "cache"
    args = ["check", str(f), "--out", str(tmp_path / "o"), "--jobs", "1"]
    assert main([*args, "--no-cache", "--cache", str(folder)]) == 0
    assert not folder.exists()
    assert main([*args, "--cache", str(folder)]) == 0
    assert len(list(folder.glob("*.json"))) == 1


def test_an_unwritable_cache_only_warns(tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    f = write_spec(tmp_path / "s.py")
    (tmp_path / "cache").write_text("a file where the folder should be")
    got = run([f], Cache(tmp_path / "cache"), tmp_path / "o")
    assert verdicts(got)[("short", "in time")] == "PROVEN"
    assert "cannot write the cache entry" in capsys.readouterr().err


def test_timeouts_and_crashes_are_not_cached(tmp_path: Path) -> None:
    f = write_spec(tmp_path / "s.py")
    (m,) = load_paths([str(f)])
    (s,) = m.specs
    cache = Cache(tmp_path / "cache")
    opts = CheckOptions(out=tmp_path / "o")
    base = dict(spec=m.name, task=s.name, kind="deadline", seconds=0.0, source={})
    timed = Result(property="in time", verdict="UNKNOWN", reason="timeout: the property's 1 s "
                   "ran out", **base)  # type: ignore[arg-type]
    crash = Result(property="in time", verdict="UNKNOWN", reason="the checking process failed",
                   engine="worker", **base)  # type: ignore[arg-type]
    for r in (timed, crash):
        assert not cache.store(s, m.name, fingerprint(s, opts),
                               SpecCheck(m.name, s.name, s.loc.to_json(), [r]), opts)
    assert not cache.folder.exists()


def test_warnings_come_back_from_the_cache_and_spec_errors_are_not_stored(
        tmp_path: Path) -> None:
    f = tmp_path / "w.py"
    f.write_text("from frob_spec import *\n"
                 "t = time_limit(5, wait(after(1)))\n"
                 "w = spec(t, name='w')\n"
                 "bad = spec(beep(), name='bad', robot=Robot('r', [WheelControl]))\n")
    cache = Cache(tmp_path / "cache")
    first = checks([f], cache, tmp_path / "o")
    second = checks([f], cache, tmp_path / "o")
    w1, bad1 = first
    w2, bad2 = second
    assert [x.message for x in w1.warnings] == [x.message for x in w2.warnings] != []
    assert w2.warnings[0].source == {"file": str(f), "line": 2}
    assert all(r.engine.startswith("cache+") for r in w2.results)
    assert bad1.error is not None and bad2.error is not None  # refused both times, not stored
    assert bad2.error.source == {"file": str(f), "line": 4}
    assert len(list(cache.folder.glob("*.json"))) == 1


_FP = ("import sys; from checker.check import CheckOptions; from checker.fingerprint import "
       "fingerprint; from frob_spec.loader import load_paths; "
       "print([fingerprint(s, CheckOptions()) for m in load_paths(sys.argv[1:]) "
       "for s in m.specs])")


def test_the_fingerprint_is_the_same_in_every_process_and_folder(tmp_path: Path) -> None:
    moved = tmp_path / "examples"  # the module names are relative to the working folder
    moved.mkdir()
    for name in ("rap_move_object.py", "colbert_patrol2.py", "_drive.py"):
        shutil.copy(ROOT / "examples" / name, moved / name)
    seen = set()
    for seed, folder in (("1", ROOT), ("2", ROOT), ("3", tmp_path)):
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(ROOT)}
        out = subprocess.run([sys.executable, "-c", _FP, "examples/rap_move_object.py",
                              "examples/colbert_patrol2.py"], env=env, check=True,
                             capture_output=True, text=True, cwd=folder).stdout
        seen.add(out)
    assert len(seen) == 1


def test_the_fingerprint_follows_dt_and_the_spec(tmp_path: Path) -> None:
    (m,) = load_paths([str(write_spec(tmp_path / "a.py"))])
    (n,) = load_paths([str(write_spec(tmp_path / "b.py", run=1.5))])
    a, b = m.specs[0], n.specs[0]
    assert fingerprint(a, CheckOptions(dt=0.01)) != fingerprint(a, CheckOptions(dt=0.02))
    assert fingerprint(a, CheckOptions()) != fingerprint(b, CheckOptions())
    assert fingerprint(a, CheckOptions()) == fingerprint(a, CheckOptions())


@given(st.lists(st.one_of(st.integers(), st.text(max_size=4)), max_size=8), st.randoms())
def test_canonical_forms_do_not_depend_on_insertion_order(xs: list[object], rnd: Random) -> None:
    ys = list(xs)
    rnd.shuffle(ys)
    assert canonical(frozenset(xs)) == canonical(frozenset(ys))
    assert canonical({x: 1 for x in xs}) == canonical({y: 1 for y in ys})
    # but a sequence's order is content
    assert (canonical(tuple(xs)) == canonical(tuple(ys))) == (xs == ys)
