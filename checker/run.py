"""``frob-check run SPEC[:TASK] --world W``: run one spec on the physics runtime.

Prints how the run ended, the task's result, the simulated duration and ticks, the
effector conflicts and the real-time factor; writes the trace and the pictures when
asked (``-``: to standard output, the summary then going to standard error). Exit
codes, as for the other subcommands (:mod:`checker.exits`): 0 the task ended done; 1 it
failed, the plant faulted or (under ``--policy error``) two writers hit one effector, or
the cross-check of the run against the spec's proofs raised an alarm; 2 the duration
limit came first and nothing else went wrong; 3 a usage, spec, world or scenario error.
A run that hit its duration limit *and* raised an alarm exits 1: the most severe
outcome wins (:func:`checker.exits.worst`).

Unless ``--no-crosscheck``, the spec is checked (from the verdict cache when it is
unchanged) and the run cross-checked against the proofs (:mod:`checker.crosscheck`).
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from checker.exits import Exit, worst
from frob_spec.errors import SpecError

__all__ = ["add_parser", "run", "exit_code", "DEFAULT_DURATION"]

DEFAULT_DURATION = 300.0
"""Simulated seconds a run lasts at most unless ``--duration`` says otherwise."""


def add_parser(sub: Any) -> None:
    """Register ``run`` with the CLI's subparsers."""
    rp = sub.add_parser(
        "run", help="run a spec in a physics world and record what happened",
        description="Run one spec on the pymunk runtime in a world, optionally with a scenario "
                    "of scripted events, print how it ended, and cross-check the run against "
                    "the spec's proofs. Exit 0 if the task ended done, 1 if it failed, faulted "
                    "or conflicted or the cross-check raised an alarm (also when the duration "
                    "limit came first), 2 if the duration limit came first and nothing went "
                    "wrong, 3 for a usage, spec, world or scenario error.")
    rp.add_argument("target", metavar="SPEC[:TASK]",
                    help="a spec file and a spec name in it (the name may be left out when "
                         "the file declares one spec)")
    rp.add_argument("--world", metavar="W", required=True, help="the world file (.toml or .json)")
    rp.add_argument("--scenario", metavar="S", help="a scenario file (.toml or .json)")
    rp.add_argument("--duration", metavar="T", type=float, default=DEFAULT_DURATION,
                    help=f"stop after T simulated seconds (default {DEFAULT_DURATION:g})")
    rp.add_argument("--seed", metavar="N", type=int, default=0,
                    help="seed of the sensor noise (default 0)")
    rp.add_argument("--dt", metavar="DT", type=float, default=0.01,
                    help="the tick in seconds (default 0.01)")
    rp.add_argument("--trace", metavar="FILE",
                    help="write the trace (JSON Lines) to FILE (- for standard output)")
    rp.add_argument("--plot", metavar="FILE",
                    help="draw the trajectory over the world (PNG; - for standard output)")
    rp.add_argument("--timeline", metavar="FILE",
                    help="draw the active tasks, effector claims and events over time (PNG; "
                         "- for standard output)")
    rp.add_argument("--policy", choices=("error", "first", "last"), default="error",
                    help="on two writers of one effector: stop (error, default), or keep the "
                         "first or the last writer and go on")
    rp.add_argument("--realtime", action="store_true",
                    help="pace the run to the wall clock instead of running as fast as it can")
    rp.add_argument("--no-crosscheck", action="store_true",
                    help="do not cross-check the run against the spec's proofs afterwards")
    rp.add_argument("--out", metavar="DIR", default="out/check",
                    help="where the cross-check's certificates go (default: out/check)")
    from checker.cli import add_cache_arguments

    add_cache_arguments(rp)
    rp.set_defaults(run=run)


def exit_code(ending: str, alarms: int = 0) -> Exit:
    """The exit code of a run that ended with ``ending`` and whose cross-check raised
    ``alarms`` alarms: the most severe of the two outcomes.

    >>> int(exit_code("done")), int(exit_code("duration")), int(exit_code("duration", 1))
    (0, 2, 1)
    """
    ended = Exit.OK if ending == "done" else Exit.UNDECIDED if ending == "duration" \
        else Exit.FAILED
    # an alarm: the run is not covered by the proofs, or shows a bug
    return worst(ended, Exit.FAILED if alarms else Exit.OK)


def run(args: argparse.Namespace) -> int:
    """The ``run`` command; returns the exit code."""
    from frob_spec.stdio import people_to_stderr, stdout_option

    machine = stdout_option({"--trace": args.trace, "--plot": args.plot,
                             "--timeline": args.timeline})
    with people_to_stderr(machine is not None):
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    from contextlib import ExitStack

    from frob_spec.loader import load_target
    from frob_spec.stdio import output_path, refuse_folder

    for name in ("dt", "duration"):
        v = getattr(args, name)
        if not (math.isfinite(v) and (v > 0 if name == "dt" else v >= 0)):
            raise SpecError(f"--{name} must be a {'positive' if name == 'dt' else 'non-negative'}"
                            f" finite number of seconds, got {v:g}")
    refuse_folder("--out", args.out)
    module, spec = load_target(args.target)  # loaded once: the run and its check share it
    from runtime.executor import run as execute
    from runtime.world import load_world

    world = load_world(args.world)
    crosscheck = not args.no_crosscheck
    with ExitStack() as stack:  # "-": a temporary file, sent to stdout at the end
        trace_to, plot_to, timeline_to = (
            stack.enter_context(output_path(name, suffix))
            for name, suffix in ((args.trace, ".jsonl"), (args.plot, ".png"),
                                 (args.timeline, ".png")))
        result = execute(spec, world, args.scenario, dt=args.dt, duration=args.duration,
                         seed=args.seed, trace=trace_to, conflict_policy=args.policy,
                         realtime=args.realtime,
                         keep_steps=bool(args.plot or args.timeline or crosscheck))
        pictures: list[tuple[str, str]] = []
        trace = None
        if args.plot or args.timeline or crosscheck:
            from frob_spec.trace import read_trace

            trace = result.trace if result.trace is not None or trace_to is None else \
                read_trace(trace_to)
        if trace is not None and (args.plot or args.timeline):
            from runtime.plots import plot_timeline, plot_trajectory

            if plot_to is not None:
                plot_trajectory(trace, world, plot_to)
                pictures.append(("plot", args.plot))
            if timeline_to is not None:
                plot_timeline(trace, timeline_to)
                pictures.append(("timeline", args.timeline))
    _summary(args, spec.name, result, pictures)
    alarms = 0
    if crosscheck and trace is not None:
        from pathlib import Path

        from checker.cli import cache_of
        from checker.crosscheck_command import check_and_crosscheck, print_crosscheck

        x, _ = check_and_crosscheck(module, spec, trace, cache=cache_of(args),
                                    out=Path(args.out), timeout=30.0)
        print_crosscheck(x, "of the run", args.dt)
        alarms = len(x.alarms)
    return exit_code(result.ending, alarms)


def _summary(args: argparse.Namespace, name: str, r: Any, pictures: list[tuple[str, str]]
             ) -> None:
    from rich.console import Console
    from rich.table import Table

    style = {"done": "green", "duration": "yellow"}.get(r.ending, "red")
    console = Console(highlight=False, soft_wrap=True)
    console.print(f"run [bold]{name}[/bold] in {args.world}"
                  + (f" with {args.scenario}" if args.scenario else "")
                  + f" (seed {args.seed}, dt {args.dt:g} s)")
    grid = Table.grid(padding=(0, 2))
    grid.add_column(style="bold")
    grid.add_column()
    # the reason starts with the ending's name, shown in colour before it
    detail = r.reason.split(": ", 1)[1] if r.reason.startswith(f"{r.ending}: ") else r.reason
    grid.add_row("ended", f"[{style}]{r.ending}[/{style}]  {_escape(detail)}")
    grid.add_row("result", _escape(repr(r.result)))
    factor = "inf" if math.isinf(r.realtime_factor) else f"{r.realtime_factor:,.0f}"
    grid.add_row("duration", f"{r.duration:.2f} s simulated in {r.ticks} ticks, "
                             f"{r.wall_seconds:.2f} s wall ({factor}x real time)")
    if r.conflicts:
        tick, c = r.first_conflict
        grid.add_row("conflicts", f"[red]{r.conflicts} tick(s)[/red], first at tick {tick}: "
                                  f"{_escape(c.effector)} written by "
                                  + _escape(" and ".join(c.writers)))
    else:
        grid.add_row("conflicts", "none")
    for monitor, tick in sorted(r.violations.items()):
        grid.add_row("violated", f"[red]{_escape(monitor)}[/red] from tick {tick}")
    if args.trace:
        grid.add_row("trace", _escape(args.trace))
    for kind, path in pictures:
        grid.add_row(kind, _escape(path))
    console.print(grid)


def _escape(text: str) -> str:
    from rich.markup import escape

    return escape(text)


if __name__ == "__main__":  # pragma: no cover
    from checker.cli import main

    sys.exit(main(["run", *sys.argv[1:]]))
