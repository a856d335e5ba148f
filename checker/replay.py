"""``frob-check replay CEX``: watch a checker's counterexample happen in physics.

The counterexample (a ``*.cex.jsonl`` trace that ``check`` wrote for a VIOLATED
property) is first judged against the spec as it is now
(:func:`checker.trust.refutation_problem`: the property is the spec's, of that kind, a
deadline's tick is its own, and the trace shows that property broken there), so a
counterexample re-labelled to another property is refused, never REPRODUCED. It is
then staged in a world (``--world``, or an open floor around its path) with a
scenario of its events and readings, run on the physics robot and judged
(:mod:`runtime.replay`). Prints the verdict and why, what was injected rather than
staged, and the files written into ``--out``: the physics trace, the scenario (and the
synthesised world) to re-run it with ``frob-check run``, the trajectory and timeline
pictures with the violation marked, the HTML player and ``report.json``.

Exit codes: 0 REPRODUCED, 1 NOT REPRODUCED, 3 bad input (a file that is not a
counterexample, a truncated or corrupt one, a missing spec, one that is not of the
spec's property, a bad world).
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from checker.exits import Exit
from frob_spec.errors import FrobError

__all__ = ["add_parser", "run", "EXIT_REPRODUCED", "EXIT_NOT_REPRODUCED"]

EXIT_REPRODUCED = Exit.OK
EXIT_NOT_REPRODUCED = Exit.FAILED


def add_parser(sub: Any) -> None:
    """Register ``replay`` with the CLI's subparsers."""
    rp = sub.add_parser(
        "replay", help="replay a counterexample in the physics world",
        description="Stage a checker counterexample (a *.cex.jsonl trace) in a physics world, "
                    "run it and say whether the same violation happens near the same time. "
                    "Exit 0 REPRODUCED, 1 NOT REPRODUCED (with the first tick the physics "
                    "run left the counterexample's path), 3 bad input.")
    rp.add_argument("cex", metavar="CEX",
                    help="the counterexample trace (*.cex.jsonl; - for standard input)")
    rp.add_argument("--spec", metavar="FILE",
                    help="the spec file, if not where the counterexample's header says (a file "
                         "the header names is imported only inside the working folder)")
    rp.add_argument("--world", metavar="W",
                    help="the world to replay in (default: an open floor around the path)")
    rp.add_argument("--out", metavar="DIR",
                    help="where the files go (default: out/replay/<the file's stem>)")
    rp.add_argument("--seed", metavar="N", type=int, default=0,
                    help="seed of the physics run's sensor noise (default 0)")
    rp.add_argument("--slack", metavar="S", type=float,
                    help="seconds the violation may be away from the counterexample's time "
                         "(default: 0.5 s or a tenth of that time, whichever is more)")
    rp.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """The ``replay`` command; returns the exit code."""
    from frob_spec.stdio import refuse_folder
    from runtime.replay import replay_counterexample
    from runtime.world import load_world

    if args.slack is not None and not (math.isfinite(args.slack) and args.slack >= 0):
        raise FrobError(f"--slack must be a finite number of seconds >= 0, got {args.slack:g}")
    refuse_folder("--out", args.out)
    world = None if args.world is None else load_world(args.world)
    report = replay_counterexample(args.cex, world=world, out=args.out, seed=args.seed,
                                   slack=args.slack, belongs=_belongs, spec_file=args.spec)
    ref = report.cex.spec_ref
    if report.spec_changed:
        print(f"warning: {args.cex}: the spec {ref['task']!r} in {ref['file']} has changed "
              "since this counterexample was made (its hash differs); it was replayed as it "
              "is now", file=sys.stderr)
    v = report.verdict
    print(f"{v.word}: {report.cex.property_name} ({report.cex.kind}) of {ref['task']}")
    print(f"  {v.reason}")
    for p in report.staged.placements:
        print(f"  reading at tick {p.tick}: {p.sensor} = {p.value!r}: {p.how} ({p.detail})")
    if v.divergence is not None:
        d = v.divergence
        print(f"  diverged at tick {d.tick} (t = {d.time:g} s)")
    for kind, path in sorted(report.files.items()):
        print(f"  {kind:<10} {path}")
    return EXIT_REPRODUCED if v.reproduced else EXIT_NOT_REPRODUCED


def _belongs(cex: Any, spec: Any) -> str | None:
    from checker.trust import refutation_problem

    return refutation_problem(spec, cex.trace.header["counterexample"], cex.trace.ticks, cex.dt)


if __name__ == "__main__":  # pragma: no cover
    from checker.cli import main

    sys.exit(main(["replay", *sys.argv[1:]]))
