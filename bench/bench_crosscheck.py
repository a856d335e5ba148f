"""Cross-checking a trace against what producing it cost (issue 5: it should cost less).

For each example: one physics run kept in memory (its wall time is what producing the
trace costs), then ``crosscheck`` of that trace against the spec's verdicts (checked once
beforehand, not counted). Cross-check time is split into the part that grows with the
trace (stays, windows, the events and every proven property on every tick) and the
fixed part (lowering, z3 membership queries, re-checking the certificates).

Run: ``python bench/bench_crosscheck.py`` (``make bench`` runs every benchmark).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "examples")]

from checker.check import CheckOptions, check_spec  # noqa: E402
from checker.crosscheck import crosscheck  # noqa: E402
from frob_spec.loader import load_path  # noqa: E402
from runtime import load_world, run  # noqa: E402

CASES = [
    ("colbert_patrol.py", "patrol", "colbert_patrol.toml", 40.0),
    ("colbert_patrol2.py", "patrol2", "colbert_patrol2.toml", 40.0),
    ("goalkeeper.py", "goalkeeper", "goalkeeper.toml", 40.0),
    ("lyons.py", "traffic", "lyons.toml", 40.0),
    ("subsumption.py", "subsumption", "subsumption.toml", 40.0),
    ("tdl_deliver_mail.py", "deliver_mail", "tdl_deliver_mail.toml", 40.0),
    ("wrong_deadline.py", "patrol_40s", "open_floor.toml", 40.0),
]


def main() -> None:
    out = Path(tempfile.mkdtemp())
    print(f"{'example':<34} {'ticks':>6} {'run µs/tick':>12} {'xc µs/tick':>11} "
          f"{'xc fixed ms':>12} {'xc/run':>7}")
    for file, name, world, duration in CASES:
        w = ROOT / "worlds" / world
        if not w.exists():
            w = ROOT / "worlds" / "open_floor.toml"
        m = load_path(ROOT / "examples" / file)
        s = next(x for x in m.specs if x.name == name)
        results = check_spec(s, m.name, CheckOptions(out=out))
        t0 = time.perf_counter()
        r = run(s, load_world(w), None, duration=duration, seed=0, conflict_policy="first")
        t_run = time.perf_counter() - t0
        assert r.trace is not None
        # the fixed part: the same cross-check on the first tick only
        head = type(r.trace)(header=r.trace.header, ticks=r.trace.ticks[:1], end=r.trace.end)
        t0 = time.perf_counter()
        crosscheck(s, head, results)
        t_fixed = time.perf_counter() - t0
        t0 = time.perf_counter()
        x = crosscheck(s, r.trace, results)
        t_xc = time.perf_counter() - t0
        n = max(1, r.ticks)
        per_tick = max(0.0, t_xc - t_fixed) / n * 1e6
        print(f"{m.name.split('.')[-1] + ':' + name:<34} {r.ticks:>6} {t_run / n * 1e6:>12.1f} "
              f"{per_tick:>11.1f} {t_fixed * 1e3:>12.1f} {t_xc / t_run:>7.2f}"
              + ("" if x.ok else f"  ({len(x.alarms)} alarm(s)!)"))
    print("xc/run: the whole cross-check (fixed part included) over the run that made the trace")


if __name__ == "__main__":
    main()
