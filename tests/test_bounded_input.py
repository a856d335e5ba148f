"""Input that would make a stage hang or fill memory is refused at its reader, through the
real command line: exit 3, the file, the field and the limit, no traceback (issue 11).

World, scenario and trace values have limits (``frob_spec.limits``), and every JSON
reader (traces, counterexamples, worlds, scenarios, the proofs manifest, the verdict
cache) refuses a file nested 100,000 deep instead of crashing with a RecursionError.
"""

from __future__ import annotations

import copy
import json
import time
import tomllib
from pathlib import Path
from typing import Any

import pytest

from checker.cli import main
from frob_spec import limits
from frob_spec.recording import record_run
from tests.trace_edits import edit_trace, without_import_notes

ROOT = Path(__file__).resolve().parents[1]
PATROL = f"{ROOT / 'examples' / 'colbert_patrol.py'}:patrol"
WORLD = tomllib.loads((ROOT / "worlds" / "colbert_patrol.toml").read_text())
DEEP = "[" * 100_000 + "]" * 100_000

CLICKS = '''
"""A press within 2 s."""
from frob_spec import Keyboard, Robot, deadline, spec, time_limit, wait

clicks = spec(time_limit(2.0, wait(Keyboard.lbp)), name="clicks",
              robot=Robot("mouse", [Keyboard]), properties=[deadline(3, "within 3 s")])
'''


def cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str, float]:
    t0 = time.perf_counter()
    code = main(list(argv))
    out, err = capsys.readouterr()
    err = without_import_notes(err)
    return code, out, err, time.perf_counter() - t0


def refused(result: tuple[int, str, str, float], *words: str) -> None:
    code, out, err, _ = result
    assert code == 3, (out, err)
    assert err.startswith("error: ") and "Traceback" not in out + err
    for w in words:
        assert w in err, (w, err)


def world_file(tmp_path: Path, change: Any, name: str = "w.json") -> Path:
    data = copy.deepcopy(WORLD)
    change(data)
    p = tmp_path / name
    p.write_text(json.dumps(data))
    return p


# --------------------------------------------------------------------------- worlds

WORLDS: dict[str, tuple[Any, str, str]] = {
    # (change, entry, limit): the two, then absurd sizes and counts
    "wheel speed 1e300": (lambda d: d["robot"].update(max_wheel_speed=1e300),
                          "robot.max_wheel_speed", "MAX_WHEEL_SPEED"),
    "100,000 sonars": (lambda d: d["robot"].update(
        sonar_angles=[i * 360 / 100_000 for i in range(100_000)]),
        "robot.sonar_angles: 100000 entries", "MAX_SONARS"),
    "a 1e300 m room": (lambda d: d["room"].update(min=[-1e300, 0.0]), "room.min", "MAX_COORD"),
    "a robot of 1e-300 m": (lambda d: d["robot"].update(radius=1e-300), "robot.radius",
                            "MIN_SIZE"),
    "an object of 1e300 kg": (lambda d: d["objects"][0].update(mass=1e300), "objects[0].mass",
                              "MAX_MASS"),
    "acceleration 1e300": (lambda d: d["robot"].update(max_wheel_accel=1e300),
                           "robot.max_wheel_accel", "MAX_WHEEL_ACCEL"),
    "a sonar range of 1e300 m": (lambda d: d["robot"].update(sonar_range=1e300),
                                 "robot.sonar_range", "MAX_COORD"),
    "101 objects": (lambda d: d.update(objects=[
        {"name": f"o{i}", "x": 0.2 + 0.06 * (i % 100), "y": 4.0 - 0.2 * (i // 100),
         "radius": 0.02} for i in range(101)]), "objects: 101 entries", "MAX_OBJECTS"),
    "20,000 obstacles": (lambda d: d.update(obstacles=[
        {"shape": "circle", "x": 0.01 * (i % 700), "y": 0.01 * (i // 700), "radius": 0.001}
        for i in range(20_000)]), "obstacles: 20000 entries", "MAX_ITEMS"),
}


@pytest.mark.parametrize("case", sorted(WORLDS))
def test_a_world_beyond_the_limits_is_refused_by_run(case: str, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    change, entry, limit = WORLDS[case]
    w = world_file(tmp_path, change)
    r = cli(capsys, "run", PATROL, "--world", str(w), "--no-crosscheck")
    refused(r, str(w), entry, f"frob_spec.limits.{limit}")
    assert r[3] < 30  # before: the 1e300 world never ended, 100,000 sonars took minutes


def test_a_world_at_the_limits_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    w = world_file(tmp_path, lambda d: d["robot"].update(
        max_wheel_speed=limits.MAX_WHEEL_SPEED, max_wheel_accel=limits.MAX_WHEEL_ACCEL,
        sonar_angles=[i * 360 / limits.MAX_SONARS for i in range(limits.MAX_SONARS)]))
    code, _, err, _ = cli(capsys, "run", PATROL, "--world", str(w), "--no-crosscheck",
                          "--duration", "1")
    assert code == 2, err  # the duration came first: it ran


# --------------------------------------------------------------------------- scenarios and runs


def scenario_file(tmp_path: Path, data: dict[str, Any]) -> Path:
    p = tmp_path / "s.json"
    p.write_text(json.dumps({"version": 1, **data}))
    return p


@pytest.mark.parametrize(("data", "words"), [
    ({"events": [{"time": 1e308, "event": "lbp"}]},
     ("events[0]", "1e+308 s is beyond any run", "MAX_SCENARIO_SECONDS")),
    ({"overrides": [{"sensor": "front", "value": 1.0, "from": 2.0 * i, "until": 2.0 * i + 1}
                    for i in range(limits.MAX_OVERRIDES + 1)]},
     ("overrides", f"{limits.MAX_OVERRIDES + 1} entries", "MAX_OVERRIDES")),
    ({"events": [{"time": 0.01 * i, "event": "lbp"} for i in range(limits.MAX_ITEMS + 1)]},
     ("events", f"{limits.MAX_ITEMS + 1} entries", "MAX_ITEMS")),
], ids=["a time of 1e308 s", "too many overrides", "too many events"])
def test_a_scenario_beyond_the_limits_is_refused_by_run(
        data: dict[str, Any], words: tuple[str, ...], tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    s = scenario_file(tmp_path, data)
    refused(cli(capsys, "run", PATROL, "--world", str(ROOT / "worlds" / "colbert_patrol.toml"),
                "--scenario", str(s), "--no-crosscheck"), str(s), *words)


@pytest.mark.parametrize(("flag", "value", "words"), [
    ("--duration", "1e9", ("ticks; a run lasts at most 100,000 ticks", "MAX_RUN_TICKS")),
    ("--duration", "1e308", ("a run lasts at most", "MAX_RUN_TICKS")),
    ("--dt", "1e-9", ("dt = 1e-09 s is outside [0.001, 1] s", "MIN_DT")),
])
def test_an_absurd_duration_or_tick_is_refused_by_run(
        flag: str, value: str, words: tuple[str, ...],
        capsys: pytest.CaptureFixture[str]) -> None:
    refused(cli(capsys, "run", PATROL, "--world", str(ROOT / "worlds" / "colbert_patrol.toml"),
                "--no-crosscheck", flag, value), *words)


# --------------------------------------------------------------------------- traces


@pytest.fixture
def clicks_trace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(tmp_path)  # a trace's spec file is imported only inside the working folder
    spec_file = tmp_path / "clicks.py"
    spec_file.write_text(CLICKS)
    from frob_spec.loader import load_path

    [s] = load_path(spec_file).specs
    trace = tmp_path / "clicks.jsonl"
    record_run(s, trace, ticks=300, lbp=[None] * 50 + [True])
    return trace


def test_a_trace_with_a_tick_of_1e9_s_is_refused_by_crosscheck(
        clicks_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    def tiny(records: list[Any]) -> None:
        records[0]["dt"] = 1e-9
        for r in records[1:-1]:
            r["time"] = r["tick"] * 1e-9

    bad = edit_trace(clicks_trace, tmp_path / "tiny.jsonl", tiny)
    r = cli(capsys, "crosscheck", str(bad), "--out", str(tmp_path / "o"))
    refused(r, f"{bad}:1", "dt = 1e-09 s is outside [0.001, 1] s")
    assert r[3] < 30  # before: it never ended


def test_a_trace_that_starts_at_an_odd_tick_is_refused_by_crosscheck(
        clicks_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    def shifted(records: list[Any]) -> None:
        for r in records[1:-1]:
            r["tick"] += 7
            r["time"] = r["tick"] * records[0]["dt"]

    bad = edit_trace(clicks_trace, tmp_path / "shifted.jsonl", shifted)
    refused(cli(capsys, "crosscheck", str(bad), "--out", str(tmp_path / "o")), str(bad),
            "starts at tick 7, not 0")


# --------------------------------------------------------------------------- nesting, every reader


def test_a_deep_trace_is_refused_by_crosscheck(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "deep.jsonl"
    bad.write_text(DEEP + "\n")
    refused(cli(capsys, "crosscheck", str(bad)), f"{bad}:1", "nests deeper than 100 levels")


def test_a_deep_counterexample_is_refused_by_replay(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "deep.cex.jsonl"
    bad.write_text(DEEP + "\n")
    refused(cli(capsys, "replay", str(bad), "--out", str(tmp_path / "r")), f"{bad}:1",
            "nests deeper than 100 levels")


@pytest.mark.parametrize(("name", "text"), [
    ("deep.json", '{"version": 1, "name": ' + DEEP + "}"),
    ("deep.toml", "version = 1\nname = " + DEEP + "\n"),
])
def test_a_deep_world_is_refused_by_run(name: str, text: str, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / name
    bad.write_text(text)
    refused(cli(capsys, "run", PATROL, "--world", str(bad), "--no-crosscheck"), str(bad),
            "nests deeper than")


@pytest.mark.parametrize(("name", "text"), [
    ("deep.json", '{"version": 1, "description": ' + DEEP + "}"),
    ("deep.toml", "version = 1\ndescription = " + DEEP + "\n"),
])
def test_a_deep_scenario_is_refused_by_run(name: str, text: str, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / name
    bad.write_text(text)
    refused(cli(capsys, "run", PATROL, "--world", str(ROOT / "worlds" / "colbert_patrol.toml"),
                "--scenario", str(bad), "--no-crosscheck"), str(bad), "nests deeper than")


def test_a_deep_proofs_manifest_is_refused_by_verify_proofs(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "manifest.json").write_text(DEEP)
    refused(cli(capsys, "verify-proofs", str(tmp_path)), "manifest.json",
            "nests deeper than 100 levels")


def test_a_deep_cache_entry_is_damaged_so_it_is_rebuilt(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec_file = tmp_path / "clicks.py"
    spec_file.write_text(CLICKS)
    cache, out = tmp_path / "cache", tmp_path / "out"
    args = ("check", str(spec_file), "--cache", str(cache), "--out", str(out))
    code, first, _, _ = cli(capsys, *args)
    [entry] = cache.glob("*.json")
    entry.write_text(DEEP)
    code2, again, err, _ = cli(capsys, *args)
    assert code == code2 == 0
    assert again.splitlines()[-1] == first.splitlines()[-1] == "4 proven, 0 violated, 0 unknown"
    assert "warning: ignoring cache entry" in err and "nests deeper than 100 levels" in err
    assert "Traceback" not in err
    assert json.loads(entry.read_text())["format"] == "frob-check-cache"  # rebuilt
    code3, _, err3, _ = cli(capsys, *args)
    assert code3 == 0 and "warning" not in err3  # and used again


def test_check_refuses_a_tick_no_stage_can_work_at(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    spec_file = tmp_path / "clicks.py"
    spec_file.write_text(CLICKS)
    refused(cli(capsys, "check", str(spec_file), "--dt", "1e-9", "--out", str(tmp_path / "o")),
            "--dt: dt = 1e-09 s is outside [0.001, 1] s")


@pytest.mark.parametrize(("change", "words"), [
    (lambda r: r[0].update(dt=1e-9), ("dt = 1e-09 s is outside [0.001, 1] s",)),
    (lambda r: [t.update(tick=t["tick"] + 7) for t in r[1:-1]], ("starts at tick 7, not 0",)),
], ids=["a tick of 1e-9 s", "an odd first tick"])
def test_replay_refuses_a_counterexample_beyond_the_limits(
        change: Any, words: tuple[str, ...], clicks_trace: Path, tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    def as_counterexample(records: list[Any]) -> None:
        records[0]["counterexample"] = {"property": "within 3 s", "kind": "deadline",
                                        "tick": 10, "what": "late", "events": {},
                                        "readings": {}}
        change(records)

    bad = edit_trace(clicks_trace, tmp_path / "bad.cex.jsonl", as_counterexample)
    refused(cli(capsys, "replay", str(bad), "--out", str(tmp_path / "r")), str(bad), *words)
    assert not (tmp_path / "r").exists()
