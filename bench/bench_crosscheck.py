"""Cross-checking a trace against what producing it cost (issue 5: it should cost less).

For each example: one physics run kept in memory (its wall time is what producing the
trace costs), then ``crosscheck`` of that trace against the spec's verdicts (checked once
beforehand, not counted). Cross-checking is timed cold (lowering the spec and re-checking
its certificates included, as one ``frob-check crosscheck`` pays) and warm (the spec's
automaton and certificate verdicts kept, as every run after the first of a fuzz campaign
pays: the stays, windows, z3 membership query, events and proven properties per tick).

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
from checker.crosscheck import crosscheck, forget  # noqa: E402
from frob_spec.loader import find_spec, load_path  # noqa: E402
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
          f"{'xc cold ms':>11} {'cold/run':>9} {'warm/run':>9}")
    for file, name, world, duration in CASES:
        w = ROOT / "worlds" / world
        if not w.exists():
            w = ROOT / "worlds" / "open_floor.toml"
        m = load_path(ROOT / "examples" / file)
        s = find_spec(m, name)
        results = check_spec(s, m.name, CheckOptions(out=out))
        t0 = time.perf_counter()
        r = run(s, load_world(w), None, duration=duration, seed=0, conflict_policy="first")
        t_run = time.perf_counter() - t0
        assert r.trace is not None
        forget()  # cold: lower the spec and re-check its certificates, as one `crosscheck` does
        t0 = time.perf_counter()
        x = crosscheck(s, r.trace, results)
        t_cold = time.perf_counter() - t0
        t0 = time.perf_counter()  # warm: the automaton and verdicts kept, as in a campaign
        crosscheck(s, r.trace, results)
        t_warm = time.perf_counter() - t0
        n = max(1, r.ticks)
        print(f"{m.name.split('.')[-1] + ':' + name:<34} {r.ticks:>6} {t_run / n * 1e6:>12.1f} "
              f"{t_warm / n * 1e6:>11.1f} {t_cold * 1e3:>11.1f} {t_cold / t_run:>9.3f} "
              f"{t_warm / t_run:>9.3f}" + ("" if x.ok else f"  ({len(x.alarms)} alarm(s)!)"))
    print("cold/run, warm/run: the whole cross-check over the run that made the trace")


if __name__ == "__main__":
    main()
