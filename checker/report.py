"""The ``check`` report: a table for people, JSON (with a published schema) for CI."""

from __future__ import annotations

import importlib.resources
import json
from collections.abc import Sequence
from typing import Any

from checker.result import Result

__all__ = ["summary", "exit_code", "report_json", "load_schema", "table"]


def summary(results: Sequence[Result]) -> dict[str, int]:
    return {v: sum(r.verdict == v for r in results) for v in ("PROVEN", "VIOLATED", "UNKNOWN")}


def exit_code(results: Sequence[Result]) -> int:
    """0 all proven, 1 something violated, 2 something unknown and nothing violated."""
    s = summary(results)
    return 1 if s["VIOLATED"] else 2 if s["UNKNOWN"] else 0


def report_json(results: Sequence[Result], tool_version: str) -> dict[str, Any]:
    return {"format": "frob-check-report", "version": 1, "tool_version": tool_version,
            "summary": {**summary(results), "exit_code": exit_code(results)},
            "results": [r.to_json() for r in results]}


def load_schema() -> dict[str, Any]:
    text = importlib.resources.files("checker").joinpath("schemas/report-v1.schema.json")
    return json.loads(text.read_text())  # type: ignore[no-any-return]


def table(results: Sequence[Result]) -> str:
    """Aligned text, one row per property, reasons wrapped under their row."""
    rows = [(r.spec, r.task, r.property, r.verdict, f"{r.seconds:.2f}s",
             f"{r.source['file'].rsplit('/', 1)[-1]}:{r.source['line']}") for r in results]
    head = ("spec", "task", "property", "verdict", "time", "source")
    widths = [max(len(str(x[i])) for x in [head, *rows]) for i in range(len(head))]
    lines = ["  ".join(str(c).ljust(w) for c, w in zip(head, widths, strict=True)).rstrip()]
    for r, row in zip(results, rows, strict=True):
        lines.append("  ".join(str(c).ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
        if r.verdict != "PROVEN":
            lines.append(f"    {r.reason}")
            if r.counterexample:
                for a in r.details.get("active", []):
                    where = f"{a['file'].rsplit('/', 1)[-1]}:{a['line']}"
                    lines.append(f"      branch {a['branch']:<8} {a['task']}  ({where})")
                for ev, ticks in sorted(r.details.get("events", {}).items()):
                    lines.append(f"      event {ev} at tick(s) {', '.join(map(str, ticks))}")
                lines.append(f"    counterexample: {r.counterexample}")
    for r in results:
        for w in r.details.get("warnings", []):
            where = f"{w['source']['file'].rsplit('/', 1)[-1]}:{w['source']['line']}"
            lines.append(f"warning: {r.spec} {r.task}: {w['message']} ({where})")
    s = summary(results)
    lines.append(f"{s['PROVEN']} proven, {s['VIOLATED']} violated, {s['UNKNOWN']} unknown")
    return "\n".join(lines)
