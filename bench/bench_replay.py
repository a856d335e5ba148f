"""Benchmark of counterexample replay (never part of the tests).

For each deliberately wrong example: ``check_spec`` writes its counterexample (not
timed), then the replay's steps are timed apart, each the best of ``REPEAT`` runs:
reading and checking the counterexample file (every line against the schema), staging
(loading the spec, building the world and the scenario), the physics run (the trace
streamed to disk and read back, checked), judging, and writing the pictures, the HTML
player and the report. Printed as a table with the simulated
seconds, the ticks and the verdict.

Run with ``make bench`` or ``.venv/bin/python bench/bench_replay.py``.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from checker.check import CheckOptions, check_spec  # noqa: E402
from frob_spec.loader import find_spec, load_path  # noqa: E402
from runtime.replay import ReplayReport, replay_counterexample  # noqa: E402

REPEAT = 3
WRONG = [
    ("wrong_conflict.py", "goto_with_nudge", "no effector conflict"),
    ("wrong_deadline.py", "patrol_20s", "within 20 s"),
    ("wrong_deadlock.py", "courier_waits_forever", "no deadlock"),
    ("wrong_never.py", "announce_early", "never talks while driving"),
]


def counterexample(file: str, task: str, prop: str, out: Path) -> Path:
    module = load_path(ROOT / "examples" / file)
    spec = find_spec(module, task)
    r = next(r for r in check_spec(spec, module.name, CheckOptions(out=out))
             if r.property == prop)
    assert r.counterexample is not None, r.reason
    return Path(r.counterexample)


def once(path: Path, out: Path) -> tuple[dict[str, float], ReplayReport]:
    report = replay_counterexample(path, out=out)  # times its own steps
    return dict(report.seconds), report


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        rows = []
        for file, task, prop in WRONG:
            path = counterexample(file, task, prop, folder / "check")
            best: dict[str, float] = {}
            report = None
            for i in range(REPEAT):
                seconds, report = once(path, folder / f"{task}-{i}")
                best = {k: min(v, best.get(k, v)) for k, v in seconds.items()}
            assert report is not None
            ticks = len(report.physics.trace.ticks)
            rows.append((task, report.cex.kind, ticks * report.cex.dt, ticks, best,
                         report.verdict.word))
    print(f"counterexample replay, best of {REPEAT} (wall seconds per step)")
    head = (f"{'spec':<24}{'kind':<10}{'sim s':>7}{'ticks':>7}{'read':>8}{'stage':>8}{'run':>8}"
            f"{'judge':>8}{'write':>8}{'total':>8}  verdict")
    print(head)
    print("-" * len(head))
    for task, kind, sim, ticks, s, word in rows:
        total = sum(s.values())
        print(f"{task:<24}{kind:<10}{sim:>7.2f}{ticks:>7}{s['read']:>8.3f}{s['stage']:>8.3f}"
              f"{s['run']:>8.3f}"
              f"{s['judge']:>8.4f}{s['write']:>8.3f}{total:>8.3f}  {word}")


if __name__ == "__main__":
    main()
