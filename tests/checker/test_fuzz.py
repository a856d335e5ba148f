"""``frob-check fuzz``: campaigns find injected faults and write files that replay them,
give the same report on every back end, stay quiet on the correct examples, and refuse
bad input with exit code 3."""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import shlex
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from checker.campaign import (
    OPEN_FLOOR,
    RunJob,
    SpecCampaign,
    campaign,
    report_json,
    run_one,
    targets,
    world_for,
)
from checker.cli import main
from checker.result import Result
from frob_spec.loader import load_path
from frob_spec.trace import Trace, read_trace
from runtime.scenario import load_scenario
from runtime.world import load_world

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"

CLICKS = '''
"""A press within 2 s, at most twice and not before 0.5 s."""
from frob_spec import Keyboard, Robot, at_most, deadline, not_before, spec, time_limit, wait

clicks = spec(time_limit(2.0, wait(Keyboard.lbp)), name="clicks",
              robot=Robot("mouse", [Keyboard]), properties=[deadline(3, "within 3 s")],
              assumptions=[at_most(Keyboard.lbp, 2), not_before(Keyboard.lbp, 0.5)])
'''

WALL_BUMP = '''
"""Drives into a wall while assuming it never gets stuck: the world breaks that."""
from frob_spec import HeadingControl, Odometry, Robot, StuckDetection, at_most, race, spec, wait
from frob_spec.primitives import move

into_the_wall = spec(race(move(3.0), wait(StuckDetection.stuck)), name="into_the_wall",
                     robot=Robot("pioneer", [Odometry, HeadingControl, StuckDetection]),
                     assumptions=[at_most(StuckDetection.stuck, 0)])
'''

WALL_WORLD = '''version = 1
name = "wall_bump"
[room]
min = [-1.0, -1.0]
max = [1.5, 1.0]
[robot]
x = 0.0
y = 0.0
'''


@dataclasses.dataclass(frozen=True)
class _Alarm:
    cause: str
    tick: int
    property: str | None
    message: str

    def to_json(self) -> dict[str, Any]:
        return {"cause": self.cause, "tick": self.tick, "property": self.property,
                "message": self.message, "details": {}}


def odd_seeds_alarm(spec: Any, trace: Trace, results: Any) -> Any:
    """A stand-in cross-check with an injected fault: every run whose noise seed is odd
    'breaks' a PROVEN property at its last tick. Module level, so it pickles to workers."""
    proven = [r.property for r in results if r.task == spec.name and r.verdict == "PROVEN"]
    assert proven, "the campaign passes the check's results to the cross-check"
    assert trace.header["spec"]["task"] == spec.name
    if trace.header["seed"] % 2 == 0:
        return SimpleNamespace(alarms=[])
    return SimpleNamespace(alarms=[_Alarm("soundness", trace.ticks[-1]["tick"], proven[0],
                                          f"injected: seed {trace.header['seed']} is odd")])


def _spec_file(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / f"{name}.py"
    p.write_text(text)
    return p


def _stable(report: dict[str, Any]) -> dict[str, Any]:
    """The report without its wall-clock figures."""
    return {k: v for k, v in report.items() if k != "timing"}


def _files_under(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and "check" not in p.relative_to(folder).parts}


# --------------------------------------------------------------------------- worlds


def test_a_spec_runs_in_its_own_world_else_the_given_one_else_the_open_floor(
        tmp_path: Path) -> None:
    ex = EXAMPLES / "colbert_patrol.py"
    assert world_for(ex, Path("elsewhere.toml")) == ROOT / "worlds" / "colbert_patrol.toml"
    mine = _spec_file(tmp_path, "clicks", CLICKS)
    assert world_for(mine, tmp_path / "w.toml") == tmp_path / "w.toml"
    assert world_for(mine, None) == OPEN_FLOOR
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "clicks.toml").write_text(WALL_WORLD)
    assert world_for(mine, tmp_path / "w.toml") == tmp_path / "worlds" / "clicks.toml"
    assert load_world(OPEN_FLOOR).name == "open_floor"


# --------------------------------------------------------------------------- findings


def test_an_injected_fault_is_reported_and_only_its_runs_write_replay_files(
        tmp_path: Path) -> None:
    spec = _spec_file(tmp_path, "clicks", CLICKS)
    out = tmp_path / "out"
    [c] = campaign(targets([f"{spec}:clicks"]), runs=6, seed=1, duration=3.0, out=out,
                   crosscheck=odd_seeds_alarm)
    odd = [o for o in c.outcomes if o.seed % 2]
    assert odd and len(odd) < len(c.outcomes)  # some runs find it, some do not
    assert c.alarms_by_cause() == {"assumption": 0, "contract": 0, "soundness": len(odd)}
    written = sorted(p.name for p in (out / c.module / "clicks").iterdir())
    assert written == sorted(f"run-{o.index}" for o in odd)  # quiet runs write nothing
    for o in odd:
        files = c.files[o.index]
        assert load_world(files["world"]).to_json() == o.world
        scenario = load_scenario(files["scenario"], world=load_world(files["world"]))
        # the events the run saw are the scenario's, within the assumptions
        presses = [e for e in scenario.events if e.event == "lbp"]
        assert len(presses) <= 2 and all(e.time >= 0.5 for e in presses)
        trace = read_trace(files["trace"])
        assert trace.header["seed"] == o.seed and len(trace.ticks) == o.ticks
        assert trace.header["scenario"]["file"] == files["scenario"]
    report = report_json([c])
    assert report["summary"]["exit_code"] == 1
    assert report["summary"]["alarms"]["soundness"] == len(odd)
    assert [r["alarms"] != [] for r in report["specs"][0]["runs"]] == \
        [bool(o.seed % 2) for o in c.outcomes]


def test_the_replay_command_makes_the_same_run_again(tmp_path: Path, monkeypatch: Any,
                                                      capsys: Any) -> None:
    monkeypatch.chdir(tmp_path)
    spec = _spec_file(tmp_path, "clicks", CLICKS)
    [c] = campaign(targets([str(spec)]), runs=4, seed=1, duration=3.0, out=Path("out"),
                   crosscheck=odd_seeds_alarm)
    o = next(o for o in c.outcomes if o.finding)
    run_cmd, cross_cmd = report_json([c])["specs"][0]["runs"][o.index]["replay"]
    argv = shlex.split(run_cmd)
    assert argv[0] == "frob-check" and argv[1] == "run"
    assert cross_cmd == f"frob-check crosscheck {c.files[o.index]['trace']}"
    main([*argv[1:], "--trace", "again.jsonl"])
    first, again = read_trace(c.files[o.index]["trace"]), read_trace("again.jsonl")
    assert again.ticks == first.ticks and again.end == first.end
    assert again.header["scenario"] == first.header["scenario"]
    assert again.header["world"] == first.header["world"]


def test_a_world_that_breaks_an_assumption_is_found_end_to_end(tmp_path: Path,
                                                                capsys: Any) -> None:
    # the spec assumes it never gets stuck and drives into a wall: the cross-check's
    # assumption alarm, through the command line, with the files to replay it
    spec = _spec_file(tmp_path, "wall_bump", WALL_BUMP)
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "wall_bump.toml").write_text(WALL_WORLD)
    out = tmp_path / "out"
    code = main(["fuzz", str(spec), "--runs", "2", "--duration", "10", "--out", str(out),
                 "--json", str(tmp_path / "fuzz.json"), "--no-cache"])
    text = capsys.readouterr().out
    assert code == 1
    report = json.loads((tmp_path / "fuzz.json").read_text())
    assert report == json.loads((out / "summary.json").read_text())
    assert report["summary"]["alarms"]["assumption"] == 2
    for r in report["specs"][0]["runs"]:
        assert [a["cause"] for a in r["alarms"]] == ["assumption"]
        assert "stuck occurs at most 0" in r["alarms"][0]["message"]
        assert all(Path(f).is_file() for f in r["files"].values())
        assert r["replay"][0] in text.replace("\n", "") or r["replay"][0][:60] in text


def test_a_spec_whose_run_breaks_a_property_marked_proven_raises_an_alarm(
        tmp_path: Path) -> None:
    # wrong_conflict's goto_with_nudge conflicts on the wheels at run time; results that
    # claim "no effector conflict" PROVEN are contradicted by the run (the real cross-check)
    m = load_path(EXAMPLES / "wrong_conflict.py")
    spec = next(s for s in m.specs if s.name == "goto_with_nudge")
    claim = Result(m.name, spec.name, "no effector conflict", "conflict", "PROVEN",
                   "injected: claimed without a proof", 0.0, spec.loc.to_json())
    job = RunJob(str(m.path.resolve()), m.name, spec.name, 0, 0,
                 str((ROOT / "worlds" / "wrong_conflict.toml").resolve()), 10.0, 0.01,
                 str(tmp_path / "run-0"), (claim,))
    o = run_one(job)
    assert o.error is None
    assert [a["property"] for a in o.alarms if a["property"]] == ["no effector conflict"]
    assert o.trace is not None and any(t["conflicts"] for t in o.trace.ticks)


def test_an_effector_conflict_in_a_run_is_a_finding(tmp_path: Path, capsys: Any) -> None:
    # goto_with_nudge's "no effector conflict" is VIOLATED, so no proof is contradicted and
    # the cross-check raises nothing; still, two writers drive the wheels on every tick
    target = f"{EXAMPLES / 'wrong_conflict.py'}:goto_with_nudge"
    code = main(["fuzz", target, "--runs", "2", "--duration", "3", "--out",
                 str(tmp_path / "out"), "--json", str(tmp_path / "f.json"),
                 "--cache", str(tmp_path / "cache")])
    out = capsys.readouterr().out
    report = json.loads((tmp_path / "f.json").read_text())
    assert code == 1 and report["summary"]["exit_code"] == 1
    assert report["summary"]["alarms"] == {"assumption": 0, "contract": 0, "soundness": 0}
    assert report["summary"]["conflicts"] == 2 == report["summary"]["runs_with_findings"]
    [spec] = report["specs"]
    assert spec["conflicts"] == 2
    for run in spec["runs"]:
        assert run["conflicts"] > 0 and run["first_conflict"]["tick"] == 0
        assert "set_wheel_speeds" in " ".join(run["first_conflict"]["writers"])
        assert set(run["files"]) == {"world", "scenario", "trace"}
        assert any(t["conflicts"] for t in read_trace(run["files"]["trace"]).ticks)
    assert "conflicts" in out and "conflict at tick 0" in out and "no alarm" not in out
    assert "2 run(s), 2 with findings" in out


def test_a_run_that_crashes_is_a_finding_not_a_stopped_campaign(tmp_path: Path) -> None:
    def broken(spec: Any, trace: Any, results: Any) -> Any:
        raise RuntimeError("the cross-check fell over")

    spec = _spec_file(tmp_path, "clicks", CLICKS)
    [c] = campaign(targets([str(spec)]), runs=2, duration=1.0, out=tmp_path / "out",
                   crosscheck=broken)
    assert [o.error for o in c.outcomes] == ["the cross-check: RuntimeError: the cross-check "
                                             "fell over"] * 2
    assert c.errors == 2 and report_json([c])["summary"]["exit_code"] == 1
    assert all(set(c.files[o.index]) == {"world", "scenario"} for o in c.outcomes)
    # a spec file gone by the time a worker reads it fails that run, with nothing drawn
    gone = RunJob(str(tmp_path / "gone.py"), "gone", "t", 0, 0, str(OPEN_FLOOR), 1.0, 0.01,
                  str(tmp_path / "r"), ())
    o = run_one(gone)
    assert o.error is not None and "gone.py" in o.error and o.world == {} and o.trace is None


# --------------------------------------------------------------------------- back ends


def test_the_same_campaign_gives_the_same_report_on_one_and_two_workers(tmp_path: Path) -> None:
    spec = _spec_file(tmp_path, "clicks", CLICKS)
    out = tmp_path / "out"
    reports, files = [], []
    for jobs in (1, 2):
        cs = campaign(targets([str(spec)]), runs=6, seed=5, duration=3.0, out=out,
                      jobs=jobs, crosscheck=odd_seeds_alarm)
        reports.append(_stable(report_json(cs)))
        files.append(_files_under(out))
        for p in sorted(out.rglob("run-*")):
            for f in p.iterdir():
                f.unlink()
    assert reports[0] == reports[1]
    assert files[0] == files[1] and files[0]
    other = campaign(targets([str(spec)]), runs=6, seed=6, duration=3.0, out=out,
                     crosscheck=odd_seeds_alarm)
    assert _stable(report_json(other)) != reports[0]  # the seed does matter


@pytest.mark.slow
def test_ray_runs_the_same_campaign(tmp_path: Path) -> None:
    if importlib.util.find_spec("ray") is None:
        pytest.skip("ray is not installed (pip install 'ray>=2.40'); the local back ends "
                    "are tested without it")
    spec = _spec_file(tmp_path, "wall_bump", WALL_BUMP)
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "wall_bump.toml").write_text(WALL_WORLD)
    out = tmp_path / "out"

    def go(**kw: Any) -> list[SpecCampaign]:
        return campaign(targets([str(spec)]), runs=3, seed=2, duration=6.0, out=out, **kw)

    local = _stable(report_json(go()))
    on_ray = _stable(report_json(go(ray="local", jobs=2)))
    assert on_ray == local
    assert local["summary"]["alarms"]["assumption"] == 3


# --------------------------------------------------------------------------- the examples


def _correct_example_specs() -> list[str]:
    out = []
    for f in sorted(EXAMPLES.glob("*.py")):
        if f.name.startswith("_"):
            continue
        m = load_path(f)
        for s in m.specs:
            verdicts = [v for (task, _), v in m.expected.items() if task == s.name]
            if f.name.startswith("wrong_") and set(verdicts) != {"PROVEN"}:
                continue  # a deliberately wrong spec: its VIOLATED property is the point
            out.append(f"{f}:{s.name}")
    return out


@pytest.mark.slow
def test_campaigns_over_every_correct_example_raise_no_alarm(tmp_path: Path,
                                                             capsys: Any) -> None:
    specs = _correct_example_specs()
    assert len(specs) > 20 and not any("goto_with_nudge" in s for s in specs)
    code = main(["fuzz", *specs, "--runs", "2", "--jobs", "2", "--duration", "20",
                 "--out", str(tmp_path / "out"), "--json", str(tmp_path / "f.json"),
                 "--cache", str(tmp_path / "cache")])
    report = json.loads((tmp_path / "f.json").read_text())
    found = [(s["task"], r["index"], r["alarms"], r["error"]) for s in report["specs"]
             for r in s["runs"] if r["alarms"] or r["error"]]
    assert found == [] and code == 0
    assert report["summary"]["runs"] == 2 * len(specs)
    assert not list((tmp_path / "out").glob("*/*/run-*"))


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("argv, said", [
    (["no/such/spec.py", "--runs", "1"], "no such file or folder"),
    (["{clicks}:nope", "--runs", "1"], "has no spec named 'nope'"),
    (["{clicks}", "--runs", "0"], "--runs must be a whole number >= 1"),
    (["{clicks}", "--runs", "1", "--jobs", "0"], "--jobs must be a whole number >= 1"),
    (["{clicks}", "--runs", "1", "--duration", "nan"], "--duration must be a positive"),
    (["{clicks}", "--runs", "1", "--world", "{bad_world}"], "robot"),
    (["{unsat}", "--runs", "1"], "no schedule of 'lbp' meets its assumptions"),
])
def test_bad_input_is_an_error_naming_it_with_exit_code_3(tmp_path: Path, capsys: Any,
                                                          argv: list[str], said: str) -> None:
    clicks = _spec_file(tmp_path, "clicks", CLICKS)
    unsat = _spec_file(tmp_path, "unsat", CLICKS.replace(
        "assumptions=[at_most(Keyboard.lbp, 2), not_before(Keyboard.lbp, 0.5)]",
        "assumptions=[occurs_within(Keyboard.lbp, 1, 1), occurs_within(Keyboard.lbp, 2, 2), "
        "min_separation(Keyboard.lbp, 5)]").replace(
        "not_before, spec", "not_before, occurs_within, min_separation, spec"))
    bad_world = tmp_path / "bad.toml"
    bad_world.write_text('version = 1\n[room]\nmin = [0, 0]\nmax = [1, 1]\n[robot]\nx = 5\ny = 5\n')
    names = {"clicks": clicks, "unsat": unsat, "bad_world": bad_world}
    args = [a.format(**names) for a in argv]
    code = main(["fuzz", *args, "--out", str(tmp_path / "out"), "--no-cache"])
    err = capsys.readouterr().err
    assert code == 3
    assert said in err and "Traceback" not in err
    assert not list((tmp_path / "out").glob("*/*/run-*"))
