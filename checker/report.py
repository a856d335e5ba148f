"""The ``check`` report: a table for people, JSON (with a published schema) for CI.

Both take the checks of the specs (:class:`~checker.result.SpecCheck`): each spec's
results and its warnings. The exit code is the CLI's (:mod:`checker.exits`): 0 all proven,
1 something violated, 2 something unknown, 3 a spec could not be checked (an ``ERROR``
result, reported with the others); the report's ``summary.exit_code`` is the one the
command exits with (with ``--expected``, judged by the recorded verdicts).
"""

from __future__ import annotations

import importlib.resources
import json
from collections.abc import Sequence
from typing import Any

from checker.exits import of_verdict, worst
from checker.result import VERDICTS, Result, SpecCheck, results_of

__all__ = ["FORMAT", "VERSION", "summary", "exit_code", "report_json", "load_schema",
           "result_schema", "warning_schema", "table"]

FORMAT = "frob-check-report"
VERSION = 2  # 2: per-spec warnings ("specs"), the verdict ERROR


def summary(results: Sequence[Result]) -> dict[str, int]:
    return {v: sum(r.verdict == v for r in results) for v in VERDICTS}


def exit_code(results: Sequence[Result]) -> int:
    """3 a spec error, else 1 something violated, 2 something unknown, 0 all proven (the
    most severe verdict, :func:`checker.exits.worst`)."""
    return int(worst(*(of_verdict(r.verdict) for r in results)))


def report_json(checks: Sequence[SpecCheck], tool_version: str,
                code: int | None = None) -> dict[str, Any]:
    """The JSON report; ``code`` is the exit code the command gives (default: the one of
    the verdicts, :func:`exit_code`)."""
    results = results_of(checks)
    return {"format": FORMAT, "version": VERSION, "tool_version": tool_version,
            "summary": {**summary(results), "warnings": sum(len(c.warnings) for c in checks),
                        "exit_code": exit_code(results) if code is None else int(code)},
            "specs": [c.to_json() for c in checks],
            "results": [r.to_json() for r in results]}


def load_schema() -> dict[str, Any]:
    text = importlib.resources.files("checker").joinpath(f"schemas/report-v{VERSION}.schema.json")
    return json.loads(text.read_text())  # type: ignore[no-any-return]


def _part(*path: str) -> dict[str, Any]:
    schema = load_schema()
    part: Any = schema
    for key in path:
        part = part[key]
    return {"$schema": schema["$schema"], "$defs": schema["$defs"], **part}


def result_schema() -> dict[str, Any]:
    """The schema of one result of the report (what the verdict cache stores, too)."""
    return _part("properties", "results", "items")


def warning_schema() -> dict[str, Any]:
    """The schema of one warning of a spec."""
    return _part("$defs", "warning")


def _where(source: dict[str, Any]) -> str:
    return f"{source['file'].rsplit('/', 1)[-1]}:{source['line']}"


def table(checks: Sequence[SpecCheck]) -> str:
    """Aligned text, one row per property, reasons wrapped under their row and each spec's
    warnings under its last row."""
    results = results_of(checks)
    rows = [(r.spec, r.task, r.property, r.verdict, f"{r.seconds:.2f}s", _where(r.source))
            for r in results]
    head = ("spec", "task", "property", "verdict", "time", "source")
    widths = [max(len(str(x[i])) for x in [head, *rows]) for i in range(len(head))]
    lines = ["  ".join(str(c).ljust(w) for c, w in zip(head, widths, strict=True)).rstrip()]
    row = iter(rows)
    for c in checks:
        for r in c.results:
            lines.append("  ".join(str(x).ljust(w) for x, w in zip(next(row), widths,
                                                                   strict=True)).rstrip())
            if r.verdict != "PROVEN":
                lines.append(f"    {r.reason}")
                if r.details.get("hint"):
                    lines.append(f"    hint: {r.details['hint']}")
                if r.counterexample:
                    for a in r.details.get("active", []):
                        where = f"{a['file'].rsplit('/', 1)[-1]}:{a['line']}"
                        lines.append(f"      branch {a['branch']:<8} {a['task']}  ({where})")
                    for ev, ticks in sorted(r.details.get("events", {}).items()):
                        lines.append(f"      event {ev} at tick(s) {', '.join(map(str, ticks))}")
                    lines.append(f"    counterexample: {r.counterexample}")
        for w in c.warnings:
            lines.append(f"    warning: {w.message} ({_where(w.source)})")
    s = summary(results)
    lines.append(f"{s['PROVEN']} proven, {s['VIOLATED']} violated, {s['UNKNOWN']} unknown"
                 + (f", {s['ERROR']} spec error(s)" if s["ERROR"] else ""))
    return "\n".join(lines)
