"""``frob-check fuzz SPEC... --runs N``: falsification campaigns against the proofs.

The command runs a campaign (:func:`checker.campaign.campaign`) over the specs named,
prints a table of each spec's alarms by cause and every finding with the commands that
replay it, and writes the whole report (:func:`checker.campaign.report_json`) to
``--out``/``summary.json`` and, with ``--json``, to that file too. ``--jobs J`` runs
the campaign in ``J`` worker processes, ``--ray ADDRESS`` on Ray (an address, ``auto``
or ``local``); the report is the same on every back end.

Exit codes: 0 no finding, 1 an alarm, an effector conflict or a run that crashed, 3 bad
input (a spec, world or argument error).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from checker.campaign import (
    CAUSES,
    DEFAULT_DURATION,
    DEFAULT_OUT,
    SpecCampaign,
    campaign,
    exit_code,
    replay_commands,
    report_json,
    targets,
)

__all__ = [
    "add_parser",
    "run",
]


# --------------------------------------------------------------------------- the table


def _print(campaigns: Sequence[SpecCampaign]) -> None:
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    # piped output gets a width that fits the table, not rich's 80 columns
    console = Console(highlight=False, soft_wrap=True,
                      width=None if sys.stdout.isatty() else 160)
    table = Table(title="fuzz", title_justify="left")
    for col in ("spec", "task", "proven", "runs", *CAUSES, "conflicts", "errors", "runs/s"):
        table.add_column(col, justify="left" if col in ("spec", "task") else "right")
    for c in campaigns:
        by = c.alarms_by_cause()
        proven = sum(r.verdict == "PROVEN" for r in c.results)
        rate = "-" if not math.isfinite(c.runs_per_second) else f"{c.runs_per_second:.2f}"
        table.add_row(escape(c.module), escape(c.task), f"{proven}/{len(c.results)}",
                      str(len(c.outcomes)),
                      *(f"[red]{by[k]}[/red]" if by[k] else "0" for k in CAUSES),
                      f"[red]{c.conflicted}[/red]" if c.conflicted else "0",
                      f"[red]{c.errors}[/red]" if c.errors else "0", rate)
    console.print(table)
    for c in campaigns:
        for o in c.outcomes:
            if not o.finding:
                continue
            console.print(f"[bold]{escape(c.module)} {escape(c.task)}[/bold] run {o.index} "
                          f"(seed {o.seed}, ended {escape(o.ending)})")
            if o.error:
                console.print(f"  [red]error[/red] {escape(o.error)}")
            if o.first_conflict is not None:
                f = o.first_conflict
                console.print(f"  [red]conflict[/red] at tick {f['tick']}: "
                              f"{escape(str(f['effector']))} written by "
                              f"{escape(' and '.join(map(str, f['writers'])))} "
                              f"({o.conflicts} tick(s) in all)")
            for a in o.alarms:
                prop = f" {a['property']!r}" if a.get("property") else ""
                console.print(f"  [red]{escape(str(a['cause']))}[/red] at tick {a['tick']}"
                              f"{escape(prop)}: {escape(str(a['message']))}")
            for cmd in replay_commands(c, o):
                console.print(f"  replay: {escape(cmd)}")
    n = sum(o.finding for c in campaigns for o in c.outcomes)
    runs = sum(len(c.outcomes) for c in campaigns)
    console.print(f"{runs} run(s), {n} with findings" if n else
                  f"{runs} run(s), no finding (no alarm, conflict or crash)")


# --------------------------------------------------------------------------- the command


def add_parser(sub: Any) -> None:
    """Register ``fuzz`` with the CLI's subparsers."""
    from checker.cli import add_cache_arguments

    fp = sub.add_parser(
        "fuzz", help="run randomised worlds and scenarios and cross-check every run",
        description="Check each spec, then run it N times in randomly perturbed worlds with "
                    "environment events at random times within its assumptions and random "
                    "noise seeds, and cross-check every run against the proofs. Every run "
                    "with a finding (an alarm, an effector conflict, a crash) is written "
                    "under --out with the commands that replay it. Exit 0 if no run has a "
                    "finding, 1 if one has, 3 for a usage, spec or world error.")
    fp.add_argument("paths", nargs="+", metavar="SPEC",
                    help="spec files or folders, or FILE:TASK for one spec")
    fp.add_argument("--runs", metavar="N", type=int, required=True, help="runs per spec")
    fp.add_argument("--jobs", metavar="J", type=int, default=1,
                    help="worker processes (default 1: in this process); with --ray local, "
                         "the CPUs of the local Ray instance")
    fp.add_argument("--ray", metavar="ADDRESS",
                    help="run on Ray: a cluster address, 'auto' (the cluster this machine "
                         "belongs to) or 'local' (start a local instance); spec and world "
                         "files must be at the same paths on every node")
    fp.add_argument("--seed", metavar="S", type=int, default=0,
                    help="the campaign seed: the same seed makes the same runs (default 0)")
    fp.add_argument("--duration", metavar="T", type=float, default=DEFAULT_DURATION,
                    help=f"simulated seconds per run at most (default {DEFAULT_DURATION:g})")
    fp.add_argument("--out", metavar="DIR", default=str(DEFAULT_OUT),
                    help=f"where findings and certificates go (default {DEFAULT_OUT})")
    fp.add_argument("--world", metavar="W",
                    help="the world of specs without their own worlds/<module>.toml "
                         "(default: worlds/open_floor.toml)")
    fp.add_argument("--json", metavar="FILE",
                    help="also write the whole report as JSON (- for standard output)")
    add_cache_arguments(fp)
    fp.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """The ``fuzz`` command; returns the exit code."""
    from frob_spec.stdio import people_to_stderr, refuse_folder, stdout_option

    refuse_folder("--out", args.out)
    with people_to_stderr(stdout_option({"--json": args.json}) is not None):
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    from checker.cli import cache_of
    from frob_spec.atomic import write_atomically
    from frob_spec.stdio import write_output

    world = None
    if args.world is not None:
        from runtime.world import load_world

        load_world(args.world)  # a bad --world is an error even if no spec needs it
        world = Path(args.world)
    specs = targets(args.paths, world)
    backend = f"ray:{args.ray}" if args.ray else f"processes:{args.jobs}"
    campaigns = campaign(specs, runs=args.runs, seed=args.seed, duration=args.duration,
                         out=Path(args.out), jobs=args.jobs, ray=args.ray,
                         cache=cache_of(args), progress=sys.stderr.isatty())
    _print(campaigns)
    report = json.dumps(report_json(campaigns, backend=backend), indent=2, sort_keys=True) + "\n"
    write_atomically(Path(args.out) / "summary.json", report)
    if args.json:
        write_output(args.json, report)
    return exit_code(campaigns)


if __name__ == "__main__":  # pragma: no cover
    from checker.cli import main

    sys.exit(main(["fuzz", *sys.argv[1:]]))
