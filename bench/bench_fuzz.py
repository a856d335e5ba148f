"""Benchmark of falsification campaigns (``frob-check fuzz``; never part of the tests).

For two examples, one campaign of RUNS randomised runs each (the same campaign seed, so
the same runs), printed side by side in runs per second:

* in this process with the cross-check replaced by a no-op (the cost of the runs alone),
* in this process (``--jobs 1``),
* in 2 worker processes (``--jobs 2``),
* on a local Ray instance of 2 CPUs (``--ray local``), when ray is installed.

The check before the runs is not timed (the cache holds it after the first back end).
Every back end must give the same report; the benchmark says so or stops.

Run with ``make bench`` or ``.venv/bin/python bench/bench_fuzz.py [RUNS]``.
"""

from __future__ import annotations

import importlib.util
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from checker.cache import Cache  # noqa: E402
from checker.campaign import campaign, report_json, targets  # noqa: E402

SPECS = ["examples/colbert_patrol.py:patrol", "examples/rap_approach_track.py:approach_track"]
DURATION = 30.0
SEED = 0


def no_crosscheck(spec: Any, trace: Any, results: Any) -> Any:
    """No alarms, at no cost: what the runs cost without the cross-check."""
    return SimpleNamespace(alarms=[])


def measure(runs: int, out: Path, cache: Cache, **backend: Any) -> tuple[list[float], Any]:
    cs = campaign(targets([str(ROOT / s) for s in SPECS]), runs=runs, seed=SEED,
                  duration=DURATION, out=out, cache=cache, **backend)
    report = {k: v for k, v in report_json(cs).items() if k != "timing"}
    return [c.runs_per_second for c in cs], report


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    columns: list[tuple[str, dict[str, Any]]] = [
        ("runs only", {"jobs": 1, "crosscheck": no_crosscheck}),
        ("jobs 1", {"jobs": 1}),
        ("jobs 2", {"jobs": 2}),
    ]
    if importlib.util.find_spec("ray") is not None:
        columns.append(("ray local 2", {"jobs": 2, "ray": "local"}))
    else:
        print("(ray is not installed: no Ray column)")
    with tempfile.TemporaryDirectory() as tmp:
        out, cache = Path(tmp) / "out", Cache(Path(tmp) / "cache")
        campaign(targets([str(ROOT / s) for s in SPECS]), runs=1, duration=1.0, out=out,
                 cache=cache, crosscheck=no_crosscheck)  # fills the cache: checks not timed
        rates: dict[str, list[float]] = {}
        reference = None
        for name, backend in columns:
            rates[name], report = measure(runs, out, cache, **backend)
            if "crosscheck" in backend:
                continue
            if reference is None:
                reference = report
            elif report != reference:
                raise SystemExit(f"{name} gave another report than jobs 1: a bug")
    print(f"fuzz: {runs} runs per spec, up to {DURATION:g} s simulated each, runs/s")
    head = f"{'spec':<40}" + "".join(f"{name:>14}" for name, _ in columns)
    print(head)
    for i, s in enumerate(SPECS):
        print(f"{s.split('/')[-1]:<40}" + "".join(f"{rates[n][i]:>14.2f}" for n, _ in columns))
    print("every back end gave the same report")


if __name__ == "__main__":
    main()
