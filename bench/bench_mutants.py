"""Benchmark of the differential harness's power (never part of the tests).

Every mutant of :mod:`checker.difftest.mutants` (an encoding broken on purpose; the numbered
ones put back the classes of wrong PROVEN the harness was built against) is judged on
soak seeds 0, 1, 2 … until the harness reports something the mutant gives and the real
checker does not, or ``--seeds`` are used up. Printed as a table: the seed that kills each,
the seeds tried, the wall seconds and what was found.

Run with ``make bench`` (the default budget) or
``.venv/bin/python bench/bench_mutants.py --seeds 2000 --only "(1)"``; with ``--shrink 60``
each killing spec is also shrunk to the minimal one that still tells the mutant apart.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from checker.difftest.mutants import MUTANTS, kill, smallest  # noqa: E402
from checker.difftest.render import render  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=300, help="soak seeds per mutant (300)")
    ap.add_argument("--only", default="", help="mutants whose name contains this text")
    ap.add_argument("--start", type=int, default=0, help="the first soak seed tried (0)")
    ap.add_argument("--shrink", type=float, default=0.0, metavar="SECONDS",
                    help="also shrink each killing spec for up to SECONDS and print it")
    args = ap.parse_args()
    names = [n for n in MUTANTS if args.only in n]
    print(f"mutants killed by the differential harness, at most {args.seeds} seed(s) each")
    head = f"{'mutant':<54}{'seed':>6}{'tried':>7}{'seconds':>9}  found"
    print(head)
    print("-" * len(head))
    for name in names:
        k = kill(name, range(args.start, args.start + args.seeds))
        seed = "-" if k.seed is None else str(k.seed)
        found = ", ".join(k.found) if k.found else "survived"
        print(f"{name:<54}{seed:>6}{k.tried:>7}{k.seconds:>9.1f}  {found}", flush=True)
        if args.shrink and k.seed is not None:
            print(render(smallest(k, args.shrink)), flush=True)


if __name__ == "__main__":
    main()
