"""``frob-check crosscheck TRACE...``: a recorded run against the proofs of its spec.

Each trace names its spec (file and task) in its header; the spec is checked (from
the verdict cache when unchanged) and the trace cross-checked with
:func:`checker.crosscheck.crosscheck`. Exit codes: 0 no alarm, 1 some alarm (the
world broke an assumption, a controller broke its contract, or — a bug — the run
left the automaton or broke a proven property), 3 a bad trace or spec, or a trace that
is not a run of the spec as it is now (stale or foreign: see
:func:`checker.crosscheck.refuse_foreign`).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from checker.crosscheck import CrossCheck, crosscheck, refuse_foreign
from checker.result import Result
from frob_spec.errors import FrobError
from frob_spec.properties import Spec
from frob_spec.trace import Trace

__all__ = ["add_parser", "command", "check_and_crosscheck", "spec_of_trace", "print_crosscheck"]


def add_parser(sub: Any) -> None:
    from checker.cli import add_cache_arguments

    p = sub.add_parser(
        "crosscheck", help="check recorded runs against the proofs of their spec",
        description="Map every tick of each trace to the spec's lowered automaton, check each "
                    "stay within its phase's window and the run as a whole against the "
                    "automaton, and evaluate every PROVEN property on every tick. Exit 0 if "
                    "nothing is found, 1 for any alarm, 3 for a bad trace or spec.")
    p.add_argument("traces", nargs="+", metavar="TRACE",
                   help="trace files (JSON Lines; - for standard input)")
    p.add_argument("--spec", metavar="FILE",
                   help="the spec file, if not where the trace's header says (a file the "
                        "header names is imported only inside the working folder)")
    p.add_argument("--json", metavar="FILE",
                   help="also write the findings as JSON to FILE (- for standard output)")
    p.add_argument("--out", metavar="DIR", default="out/check",
                   help="where the check's certificates go (default: out/check)")
    p.add_argument("--timeout", metavar="S", type=float, default=30.0,
                   help="seconds per solver call (default 30)")
    add_cache_arguments(p)
    p.set_defaults(run=command)


def spec_of_trace(trace: Trace, path: str, spec_file: str | None = None
                  ) -> tuple[Any, Spec]:
    """The spec module and spec a trace's header names (``spec_file`` overrides the file)."""
    from frob_spec.errors import SpecError
    from frob_spec.import_policy import load_named_spec
    from frob_spec.loader import find_spec

    head = trace.header
    file = spec_file or str(head["spec"]["file"])
    task = str(head["spec"]["task"])
    module = load_named_spec(file, path, given=spec_file)  # not code a data file chose
    try:
        spec = find_spec(module, task)
    except SpecError as e:
        raise FrobError(f"{path}: the trace is a run of {task!r}: {e.message}",
                        hint=e.hint) from None
    refuse_foreign(spec, trace, path)  # before the spec is checked: a stale trace stops here
    return module, spec


def check_and_crosscheck(module: Any, spec: Spec, trace: Trace, *, cache: Any, out: Path,
                         timeout: float) -> tuple[CrossCheck, list[Result]]:
    """Check ``spec`` (through ``cache``) and cross-check ``trace`` against the verdicts."""
    from checker.batch import check_modules
    from checker.check import CheckOptions

    only = dataclasses.replace(module, specs=(spec,))
    opts = CheckOptions(dt=float(trace.header["dt"]), timeout=timeout, out=out)
    (checked,) = check_modules([only], opts, 1, cache=cache)
    checked.raise_error()  # a spec check refuses is no spec to cross-check a run against
    return crosscheck(spec, trace, checked.results, timeout=timeout), checked.results


def print_crosscheck(x: CrossCheck, name: str, dt: float) -> None:
    from rich.console import Console
    from rich.markup import escape

    console = Console(highlight=False, soft_wrap=True)
    if x.ok:
        console.print(f"crosscheck [bold]{escape(name)}[/bold]: [green]no alarm[/green] "
                      f"({x.ticks} ticks; {'; '.join(x.checked)})")
    else:
        console.print(f"crosscheck [bold]{escape(name)}[/bold]: [red]{len(x.alarms)} "
                      f"alarm(s)[/red] in {x.ticks} ticks")
    for a in x.alarms:
        style = "red bold" if a.cause == "soundness" else "yellow"
        console.print(f"  [{style}]{a.cause:<10}[/{style}] {a.tick * dt:8.2f} s  "
                      f"{escape(a.message)}")
        for then in a.details.get("then", []):
            console.print(f"{'':24}then: {escape(then)}")
    for n in x.notes:
        console.print(f"  note: {escape(n)}")


def command(args: argparse.Namespace) -> int:
    from frob_spec.stdio import people_to_stderr, stdout_option

    with people_to_stderr(stdout_option({"--json": args.json}) is not None):
        return _command(args)


def _command(args: argparse.Namespace) -> int:
    from checker.cli import cache_of
    from checker.exits import Exit
    from frob_spec.trace import read_trace

    if not args.timeout > 0:
        raise FrobError("--timeout must be a positive number of seconds")
    found: list[dict[str, Any]] = []
    alarms = 0
    for path in args.traces:
        trace = read_trace(path)
        module, spec = spec_of_trace(trace, path, args.spec)
        x, _ = check_and_crosscheck(module, spec, trace, cache=cache_of(args),
                                    out=Path(args.out), timeout=args.timeout)
        print_crosscheck(x, path, float(trace.header["dt"]))
        alarms += len(x.alarms)
        found.append({"trace": path, **x.to_json()})
    if args.json:
        from frob_spec.stdio import write_output

        write_output(args.json, json.dumps(
            {"format": "frob-crosscheck", "version": 1, "traces": found}, indent=2,
            sort_keys=True) + "\n")
    return Exit.FAILED if alarms else Exit.OK


def main(argv: Sequence[str]) -> int:  # pragma: no cover - python -m entry
    from checker.cli import main as cli_main

    return cli_main(["crosscheck", *argv])
