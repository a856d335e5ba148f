"""The ``frob-check`` command line.

Exit codes (the same for every subcommand; the table is :mod:`checker.exits`):

====  ===========================================================
0     success (for ``check``: every property proven, or with ``--expected`` every
      verdict as recorded)
1     something is wrong: a property was violated or a verdict is not the
      recorded one (or: the run failed, an alarm was raised, a counterexample
      was not reproduced, a proof did not verify)
2     something is unknown (or a run stopped at its duration limit) and nothing
      was violated
3     a usage or input error (bad arguments, a spec that fails to load or has
      wrong-typed fields, a path that holds no spec, a malformed world,
      scenario, trace, counterexample or proofs folder, a file that cannot be
      written)
4     an internal error: a bug in frob-check (one line asking to report it; the
      traceback with ``--traceback`` or ``FROB_TRACEBACK=1``)
====  ===========================================================

When a command has several outcomes, the most severe wins: 4 > 3 > 1 > 2 > 0
(:func:`checker.exits.worst`), so a run that hit its duration limit and raised an alarm
exits 1, and a spec error beside a violation exits 3.

Subcommands: ``list`` (what the specs need and declare), ``check`` (prove or
refute their properties), ``explain`` (each phase's dwell-time contract and where
it came from), ``graph`` (the lowered automaton as DOT, and SVG with Graphviz),
``run`` (execute one spec in a physics world and cross-check the run),
``crosscheck`` (a recorded run against the proofs), ``replay`` (a counterexample
in the physics world), ``fuzz`` (randomised runs within the assumptions, each
cross-checked), ``prove`` and ``verify-proofs`` (a folder of certificates).
Errors a user can cause are printed as ``error: file:line: message`` with a hint,
never as a traceback. A file name ``-`` is standard output for what is written and
standard input for what is read (:mod:`frob_spec.stdio`).
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import frob_spec
from checker.exits import Exit, worst
from frob_spec.errors import FrobError
from frob_spec.explore import requirements
from frob_spec.limits import EXPLORE_SECONDS
from frob_spec.loader import LoadFailure, SpecModule, load_each, load_paths, spec_files
from frob_spec.properties import Spec
from frob_spec.stdio import people_to_stderr, refuse_folder, stdout_option, write_output

__all__ = ["main", "check_options", "print_spec_errors", "no_specs", "EXIT_OK",
           "EXIT_VIOLATED", "EXIT_UNKNOWN", "EXIT_ERROR", "EXIT_INTERNAL", "TRACEBACK_ENV"]

# the names the commands used before the table of checker.exits; the same values
EXIT_OK = Exit.OK
EXIT_VIOLATED = Exit.FAILED
EXIT_UNKNOWN = Exit.UNDECIDED
EXIT_ERROR = Exit.ERROR
EXIT_INTERNAL = Exit.INTERNAL

TRACEBACK_ENV = "FROB_TRACEBACK"
"""Set to 1 to print the traceback of an internal error, as ``--traceback`` does."""


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors exit with the documented code 3."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="frob-check",
        description="Check and run robot task specs written with frob_spec.",
        epilog="exit codes: 0 ok / all proven, 1 violated / failed / alarm, 2 unknown / "
               "duration limit, 3 usage or input error, 4 internal error (the most severe "
               "wins); a file name - is standard output (or input)",
    )
    p.add_argument("--version", action="version", version=f"frob-check {frob_spec.__version__}")
    p.add_argument("--traceback", action="store_true", default=False, help=_TRACEBACK_HELP)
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
    ck.add_argument("--json", metavar="FILE",
                    help="also write the JSON report to FILE (- for standard output)")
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
                         "match, 1 if any differs (modules without EXPECTED are judged by "
                         "their verdicts); in SARIF an expected verdict is a suppressed "
                         "result, in JUnit a passing case")
    ck.add_argument("--sarif", metavar="FILE",
                    help="also write the results as SARIF 2.1.0 (for code-scanning views; - "
                         "for standard output)")
    ck.add_argument("--junit", metavar="FILE",
                    help="also write the results as JUnit XML (one test case per property; - "
                         "for standard output)")
    add_cache_arguments(ck)
    # light: each imports the lowering, the solver or the runtime only when it runs
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(f"checker.{name}").add_parser(sub)
    for command in sub.choices.values():  # also after the subcommand: check --traceback ...
        command.add_argument("--traceback", action="store_true", default=argparse.SUPPRESS,
                             help=_TRACEBACK_HELP)
    return p


_TRACEBACK_HELP = (f"on an internal error, print its traceback (also ${TRACEBACK_ENV}=1)")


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
    return Exit.ERROR if print_no_specs(no_specs(args.paths, modules)) else Exit.OK


def no_specs(paths: Sequence[str], items: Sequence[SpecModule | LoadFailure]) -> list[str]:
    """The paths given on the command line that hold no spec (a folder with no spec file,
    or files that declare none): nothing was checked there, which is an error (exit 3),
    never a success. A file that failed to load is an error of its own, not counted here."""
    out = []
    for p in paths:
        files = {f.resolve() for f in spec_files(p)}
        there = [m for m in items if m.path.resolve() in files]
        if not any(isinstance(m, LoadFailure) or m.specs for m in there):
            out.append(p)
    return out


def print_no_specs(paths: Sequence[str]) -> int:
    """Print each path of :func:`no_specs` as an error; how many there were."""
    for p in paths:
        what = "no spec file under it declares a spec" if Path(p).is_dir() else \
            "it declares no spec"
        print(f"error: {p}: nothing to check: {what}\n  hint: a spec is a module-level "
              "spec(...) value in a .py file (files and folders starting with _ or . are "
              "skipped)", file=sys.stderr)
    return len(paths)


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
    machine = stdout_option({"--json": args.json, "--sarif": args.sarif,
                             "--junit": args.junit})
    refuse_folder("--out", args.out)
    with people_to_stderr(machine is not None):  # the table, then, goes to stderr
        return _check(args)


def _check(args: argparse.Namespace) -> Exit:
    from checker.batch import check_files
    from checker.expected import Expected
    from checker.report import report_json, table

    opts = check_options(args, Path(args.out))
    items = load_each(args.paths)  # a file that does not import is one error, not the end
    checks = check_files(items, opts, args.jobs, progress=sys.stderr.isatty(),
                         cache=cache_of(args))
    modules = [m for m in items if isinstance(m, SpecModule)]
    expected = Expected.of(modules) if args.expected else Expected()
    empty = no_specs(args.paths, items)
    code = worst(expected.exit_code(checks), Exit.ERROR if empty else Exit.OK)
    print(table(checks))
    if args.json:
        write_output(args.json, json.dumps(report_json(checks, frob_spec.__version__, code),
                                           indent=2) + "\n")
    if args.sarif:
        from checker.sarif import write_sarif

        write_sarif(args.sarif, checks, frob_spec.__version__, expected=expected)
    if args.junit:
        from checker.junit import write_junit

        write_junit(args.junit, checks, expected=expected)
    errors = print_spec_errors(checks)
    print_no_specs(empty)
    if args.expected:
        wrong = expected.mismatches(checks)
        for w in wrong:
            print(f"MISMATCH {w.module} {w.task} / {w.property}: expected {w.expected}, "
                  f"got {w.got}")
        print("every verdict as expected" if not wrong else f"{len(wrong)} verdict(s) differ "
              "from EXPECTED")
        if errors:
            print(f"{errors} spec error(s): those specs were not checked")
    return code


def _dispatch(args: argparse.Namespace) -> int:
    if args.command == "check":
        return _cmd_check(args)
    if args.command == "list":
        return _cmd_list(args)
    return int(args.run(args))


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``frob-check``; returns the exit code (:class:`checker.exits.Exit`)."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_ERROR
    try:
        return int(_dispatch(args))
    except FrobError as e:
        print(f"error: {e.render()}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return Exit.INTERRUPTED
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return EXIT_OK
    except OSError as e:  # a file that cannot be read or written: the user's to fix
        where = f" {e.filename}" if e.filename else ""
        print(f"error: cannot use{where}: {e.strerror or e}\n  hint: check the path and its "
              "permissions", file=sys.stderr)
        return EXIT_ERROR
    except Exception as e:  # anything else is frob-check's own bug
        return internal_error(e, args.traceback or os.environ.get(TRACEBACK_ENV, "") not in
                              ("", "0"))


def internal_error(e: BaseException, show_traceback: bool) -> int:
    """Report ``e``, an exception frob-check did not expect, as its own bug: one line (and
    the traceback when asked); :data:`Exit.INTERNAL`."""
    if show_traceback:
        traceback.print_exception(e, file=sys.stderr)
    said = str(e).splitlines()[0] if str(e) else ""
    print(f"frob-check: internal error, please report it: {type(e).__name__}"
          + (f": {said}" if said else "")
          + ("" if show_traceback else f" (--traceback or {TRACEBACK_ENV}=1 shows where)"),
          file=sys.stderr)
    return Exit.INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
