"""The ``frob-check`` command line.

Exit codes (the same for every subcommand):

====  ===========================================================
0     success (for ``check``: every property proven)
1     a property was violated (or: the run failed, an alarm was raised, a
      counterexample was not reproduced, a proof did not verify)
2     something is unknown and nothing was violated
3     a usage or input error (bad arguments, a spec that fails to load, a
      malformed world, scenario, trace, counterexample or proofs folder)
====  ===========================================================

Subcommands: ``list`` (what the specs need and declare), ``check`` (prove or
refute their properties), ``explain`` (each phase's dwell-time contract and where
it came from), ``graph`` (the lowered automaton as DOT, and SVG with Graphviz),
``run`` (execute one spec in a physics world and cross-check the run),
``crosscheck`` (a recorded run against the proofs), ``replay`` (a counterexample
in the physics world), ``fuzz`` (randomised runs within the assumptions, each
cross-checked), ``prove`` and ``verify-proofs`` (a folder of certificates).
Errors a user can cause are printed as ``error: file:line: message`` with a hint,
never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import frob_spec
from frob_spec.errors import FrobError
from frob_spec.explore import requirements
from frob_spec.limits import EXPLORE_SECONDS
from frob_spec.loader import SpecModule, load_each, load_paths
from frob_spec.properties import Spec

__all__ = ["main", "check_options", "print_spec_errors", "EXIT_OK", "EXIT_VIOLATED",
           "EXIT_UNKNOWN", "EXIT_ERROR"]

EXIT_OK = 0
EXIT_VIOLATED = 1
EXIT_UNKNOWN = 2
EXIT_ERROR = 3


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors exit with the documented code 3."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="frob-check",
        description="Check and run robot task specs written with frob_spec.",
        epilog="exit codes: 0 ok / all proven, 1 violated, 2 unknown, 3 usage or spec error",
    )
    p.add_argument("--version", action="version", version=f"frob-check {frob_spec.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    ls = sub.add_parser("list", help="list the specs in files or folders",
                        description="Load spec modules and list each spec with the sensors and "
                                    "effectors it needs and its properties and assumptions.")
    ls.add_argument("paths", nargs="+", metavar="PATH", help="spec files or folders")
    ls.add_argument("--json", action="store_true", help="print JSON instead of text")
    ck = sub.add_parser("check", help="prove or refute the specs' properties",
                        description="Check effector-conflict freedom and the declared deadlines "
                                    "of every spec. Each property ends PROVEN (with a re-checked "
                                    "certificate), VIOLATED (with a counterexample trace) or "
                                    "UNKNOWN (with the reason).")
    ck.add_argument("paths", nargs="+", metavar="PATH", help="spec files or folders")
    ck.add_argument("--json", metavar="FILE", help="also write the JSON report to FILE")
    ck.add_argument("--out", metavar="DIR", default="out/check",
                    help="where certificates and counterexamples go (default: out/check)")
    ck.add_argument("--timeout", metavar="S", type=float, default=30.0,
                    help="seconds per solver call (default 30); a timeout is UNKNOWN")
    ck.add_argument("--dt", metavar="S", type=float, default=0.01,
                    help="the tick the specs run at (default 0.01 s)")
    ck.add_argument("--jobs", metavar="N", type=int, default=min(4, os.cpu_count() or 1),
                    help="check specs in N worker processes, which also contains a solver "
                         "crash to its own spec (default: the number of cores, at most 4; "
                         "1 checks in this process)")
    ck.add_argument("--expected", action="store_true",
                    help="compare with each module's recorded EXPECTED verdicts: exit 0 if all "
                         "match, 1 if any differs")
    ck.add_argument("--sarif", metavar="FILE",
                    help="also write the results as SARIF 2.1.0 (for code-scanning views)")
    ck.add_argument("--junit", metavar="FILE",
                    help="also write the results as JUnit XML (one test case per property)")
    add_cache_arguments(ck)
    # light: each imports the lowering, the solver or the runtime only when it runs
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(f"checker.{name}").add_parser(sub)
    return p


SUBCOMMAND_MODULES = ("explain", "graph", "run", "crosscheck_command", "replay", "fuzz", "proofs")
"""The modules that add a subcommand each (``add_parser(sub)``, ``set_defaults(run=...)``)."""


def add_cache_arguments(p: argparse.ArgumentParser) -> None:
    """``--cache DIR`` / ``--no-cache``, for every subcommand that checks specs."""
    default = os.environ.get(CACHE_ENV) or DEFAULT_CACHE
    p.add_argument("--cache", metavar="DIR", default=default,
                   help="reuse the verdicts of unchanged specs from DIR (default "
                        f"${CACHE_ENV} or {DEFAULT_CACHE}); an entry that does not re-check "
                        "is rebuilt")
    p.add_argument("--no-cache", action="store_true",
                   help="check every spec afresh; read and write no cache")


DEFAULT_CACHE = ".frob-cache"
CACHE_ENV = "FROB_CHECK_CACHE"  # CI can point every command at one cache folder


def cache_of(args: argparse.Namespace) -> Any:
    """The cache the arguments ask for, or ``None`` with ``--no-cache``."""
    if args.no_cache:
        return None
    from checker.cache import Cache

    return Cache(Path(args.cache))


def spec_summary(s: Spec) -> dict[str, Any]:
    """What ``list`` shows of one spec, as JSON-ready data."""
    req = requirements(s.task, seconds=EXPLORE_SECONDS)  # a generator that loops: listed
    robot = None if s.robot is None else {"name": s.robot.name,
                                          "sensors": s.robot.sensor_names,
                                          "effectors": s.robot.effector_names}
    return {
        "name": s.name,
        "module": s.module,
        "source": s.loc.to_json(),
        "description": s.description,
        "sensors": sorted(req.sensor_capabilities),
        "effectors": sorted(req.effector_capabilities),
        "inputs": sorted(req.sensors),
        "outputs": sorted(e.name for e in req.effectors),
        "subtasks": [{"name": n, "source": loc.to_json()}
                     for n, loc in sorted(req.tasks.items(), key=lambda kv: (kv[1].line, kv[0]))],
        "properties": [p.to_json() for p in s.properties],
        "assumptions": [a.to_json() for a in s.assumptions],
        "robot": robot,
        "explored": {"complete": req.complete, "notes": req.notes},
    }


def _print_text(modules: Sequence[SpecModule], summaries: dict[int, dict[str, Any]]) -> None:
    for m in modules:
        print(f"{m.path}")
        if not m.specs:
            print("  (no specs)")
        for s in m.specs:
            d = summaries[id(s)]
            print(f"  {d['name']}  ({d['source']['file']}:{d['source']['line']})")
            if d["description"]:
                print(f"    {d['description']}")
            print(f"    sensors:   {', '.join(d['sensors']) or '-'}"
                  + (f"  [{', '.join(d['inputs'])}]" if d["inputs"] else ""))
            print(f"    effectors: {', '.join(d['effectors']) or '-'}"
                  + (f"  [{', '.join(d['outputs'])}]" if d["outputs"] else ""))
            if d["robot"] is not None:
                print(f"    robot:     {d['robot']['name']}")
            for p in d["properties"]:
                print(f"    property   {p['kind']:<10} {p['description']}  "
                      f"(line {p['source']['line']})")
            for a in d["assumptions"]:
                print(f"    assumes    {a['kind']:<14} {a['description']}  "
                      f"(line {a['source']['line']})")
            if not d["explored"]["complete"]:
                print(f"    note: explored partly ({'; '.join(d['explored']['notes'])})")


def _cmd_list(args: argparse.Namespace) -> int:
    modules = load_paths(args.paths)
    summaries = {id(s): spec_summary(s) for m in modules for s in m.specs}
    if args.json:
        tasks = [summaries[id(s)] for m in modules for s in m.specs]
        json.dump(tasks, sys.stdout, indent=2, sort_keys=True)
        sys.stdout.write("\n")
    else:
        _print_text(modules, summaries)
    return EXIT_OK


def check_options(args: argparse.Namespace, out: Path) -> Any:
    """The :class:`~checker.check.CheckOptions` of ``--dt``, ``--timeout`` (and ``--jobs``,
    checked here too), refusing values that make no sense."""
    from checker.check import CheckOptions

    if not args.timeout > 0 or not args.dt > 0:
        raise FrobError("--timeout and --dt must be positive numbers of seconds")
    if args.jobs < 1:
        raise FrobError(f"--jobs must be at least 1, got {args.jobs}")
    return CheckOptions(dt=args.dt, timeout=args.timeout, out=out)


def print_spec_errors(checks: Sequence[Any]) -> int:
    """Print each spec error of ``checks`` as every command prints an error (``error:
    file:line: message`` and the hint, on stderr); how many there were."""
    errors = [c.error for c in checks if c.error is not None]
    for r in errors:
        where = f"{r.source['file']}:{r.source['line']}" if r.source.get("line") else \
            r.source["file"]
        hint = f"\n  hint: {r.details['hint']}" if r.details.get("hint") else ""
        print(f"error: {where}: {r.reason}{hint}", file=sys.stderr)
    return len(errors)


def _cmd_check(args: argparse.Namespace) -> int:
    from checker.batch import check_files, compare_expected
    from checker.report import exit_code, report_json, table
    from checker.result import results_of
    from frob_spec.atomic import write_atomically

    opts = check_options(args, Path(args.out))
    items = load_each(args.paths)  # a file that does not import is one error, not the end
    checks = check_files(items, opts, args.jobs, progress=sys.stderr.isatty(),
                         cache=cache_of(args))
    print(table(checks))
    if args.json:
        write_atomically(Path(args.json),
                         json.dumps(report_json(checks, frob_spec.__version__), indent=2) + "\n")
    if args.sarif:
        from checker.sarif import write_sarif

        write_sarif(Path(args.sarif), checks, frob_spec.__version__)
    if args.junit:
        from checker.junit import write_junit

        write_junit(Path(args.junit), checks)
    errors = print_spec_errors(checks)
    if args.expected:
        wrong = compare_expected([m for m in items if isinstance(m, SpecModule)], checks)
        for w in wrong:
            print(f"MISMATCH {w.module} {w.task} / {w.property}: expected {w.expected}, "
                  f"got {w.got}")
        print("every verdict as expected" if not wrong else f"{len(wrong)} verdict(s) differ "
              "from EXPECTED")
        if errors:
            print(f"{errors} spec error(s): those specs were not checked")
        return EXIT_ERROR if errors else EXIT_VIOLATED if wrong else EXIT_OK
    return exit_code(results_of(checks))


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``frob-check``; returns the exit code."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_ERROR
    try:
        if args.command not in ("check", "list"):
            return int(args.run(args))
        return _cmd_check(args) if args.command == "check" else _cmd_list(args)
    except FrobError as e:
        print(f"error: {e.render()}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return EXIT_OK
    except OSError as e:  # a file that cannot be read or written: the user's to fix
        where = f" {e.filename}" if e.filename else ""
        print(f"error: cannot use{where}: {e.strerror or e}\n  hint: check the path and its "
              "permissions", file=sys.stderr)
        return EXIT_ERROR


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
