"""``frob-check explain SPEC:TASK``: what the checker sees of one spec.

The spec's task is lowered exactly as ``check`` lowers it
(:func:`checker.lowering.lowered`: as a scope, under the spec's assumptions), and the
result is shown phase by phase: each distinct phase (one per name and spec line, however
many alternatives and loop rounds repeat it) with the effectors and actuator
resources it claims, its dwell window in seconds and where that window comes
from (a primitive's contract, a timer, an environment event), then the
alternatives (the ways the task can go) and which of them depend on data the
checker does not track. A spec the checker cannot lower is reported with the
construct and its line, and exit code 2 (the same as an UNKNOWN verdict).

The target is found by :func:`frob_spec.loader.load_target`, as every command finds it.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from checker.exits import Exit
from frob_spec.errors import SpecError
from frob_spec.properties import Spec
from frob_spec.source import SourceLoc

if TYPE_CHECKING:  # the lowering pulls in the control models; import it only when run
    from checker.ir import Alt
    from checker.lower import Unsupported

__all__ = ["shown_file", "result_text", "PhaseInfo", "explain_data",
           "explain_text", "unsupported_data", "unsupported_text", "add_parser", "run"]

EXIT_OK = Exit.OK
EXIT_UNKNOWN = Exit.UNDECIDED  # "cannot decide": the spec cannot be lowered


def shown_file(file: str) -> str:
    """A spec file as people read it: relative to the working folder when below it."""
    try:
        return str(Path(file).resolve().relative_to(Path.cwd().resolve()))
    except (ValueError, OSError):
        return file


def result_text(value: Any, limit: int = 60) -> str:
    """A short, printable form of an alternative's result (stand-ins show as ``<result>``)."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


@dataclass
class PhaseInfo:
    """One distinct phase (name and spec line) and every way it occurs."""

    name: str
    loc: SourceLoc
    effectors: tuple[str, ...]
    resources: tuple[str, ...]
    windows: list[tuple[int, int | None, bool, str, str | None, bool]] = field(
        default_factory=list)  # (lo, hi, ends, why, env, data), distinct, first seen first
    occurrences: int = 0
    alternatives: list[int] = field(default_factory=list)
    declared: list[tuple[int, int | None]] = field(default_factory=list)  # its contracts' windows


def _walk(n: Any) -> list[Any]:
    """The phases and instants of an IR term, in the order they are written."""
    from checker.ir import (
        Both,
        Instant,
        Iter,
        Loop,
        Maintain,
        Named,
        Phase,
        Race,
        Scope,
        Seq,
        Signal,
        Spawn,
        Terminate,
    )

    if isinstance(n, (Phase, Instant)):
        return [n]
    if isinstance(n, Seq):
        return [x for i in n.items for x in _walk(i)]
    if isinstance(n, (Race, Both)):
        return [x for c in n.children for x in _walk(c)]
    if isinstance(n, (Scope, Loop, Iter)):
        return _walk(n.body)
    if isinstance(n, Spawn):
        return _walk(n.node)
    if isinstance(n, (Terminate, Signal)):
        return []
    if isinstance(n, Named):
        return [*_walk(n.body), *(x for h in n.handlers for x in _walk(h))]
    if isinstance(n, Maintain):
        return [*_walk(n.body), *(x for r in n.restores for x in _walk(r))]
    raise TypeError(n)


def _phases(alts: list[Alt]) -> tuple[list[PhaseInfo], list[PhaseInfo]]:
    from checker.ir import Phase

    phases: dict[tuple[str, int], PhaseInfo] = {}
    commands: dict[tuple[str, int], PhaseInfo] = {}
    for i, a in enumerate(alts):
        for item in _walk(a.node):
            table = phases if isinstance(item, Phase) else commands
            key = (item.name, item.loc.line)
            info = table.get(key)
            if info is None:
                info = table[key] = PhaseInfo(item.name, item.loc, tuple(item.effectors),
                                              tuple(sorted(item.resources)))
            info.occurrences += 1
            if not info.alternatives or info.alternatives[-1] != i:
                info.alternatives.append(i)
            if isinstance(item, Phase):
                blocked = getattr(item, "blocked", None)  # a wait that can never end
                why = f"{item.why} ({blocked})" if blocked else item.why
                w = (item.lo, item.hi, item.ends, why, item.env, item.data)
                if w not in info.windows:
                    info.windows.append(w)
                if item.declared is not None and item.declared not in info.declared:
                    info.declared.append(item.declared)
    return list(phases.values()), list(commands.values())


def _seconds(ticks: int, dt: float) -> float:
    return round(ticks * dt, 9)


def _window_json(w: tuple[int, int | None, bool, str, str | None, bool],
                 dt: float) -> dict[str, Any]:
    lo, hi, ends, why, env, data = w
    return {"ends": ends,
            "lo_ticks": lo if ends else None, "hi_ticks": hi if ends else None,
            "lo_seconds": _seconds(lo, dt) if ends else None,
            "hi_seconds": None if hi is None or not ends else _seconds(hi, dt),
            "why": why, "event": env, "data": data}


def _window_text(w: tuple[int, int | None, bool, str, str | None, bool], dt: float) -> str:
    lo, hi, ends, _, _, _ = w
    if not ends:
        return "never ends"
    if hi is None:
        return f"[{_seconds(lo, dt):g} s, unbounded]  (ticks {lo}..)"
    return f"[{_seconds(lo, dt):g} s, {_seconds(hi, dt):g} s]  (ticks {lo}..{hi})"


def explain_data(spec: Spec, dt: float) -> dict[str, Any]:
    """What ``explain`` shows, as JSON-ready data (raises ``Unsupported``)."""
    from checker.ir import Phase
    from checker.lowering import lowered

    low = lowered(spec, dt)
    alts = low.alts
    phases, commands = _phases(alts)
    seen = low.ctx.notes.get("untracked", {})
    return {
        "spec": spec.name,
        "module": spec.module,
        "source": {"file": shown_file(spec.loc.file), "line": spec.loc.line},
        "dt": dt,
        "lowered": True,
        "phases": [{"name": p.name, "line": p.loc.line, "file": shown_file(p.loc.file),
                    "effectors": list(p.effectors), "resources": list(p.resources),
                    "windows": [_window_json(w, dt) for w in p.windows],
                    "declared": [{"lo_seconds": _seconds(lo, dt),
                                  "hi_seconds": None if hi is None else _seconds(hi, dt)}
                                 for lo, hi in p.declared],
                    "occurrences": p.occurrences, "alternatives": p.alternatives}
                   for p in phases],
        "commands": [{"name": c.name, "line": c.loc.line, "file": shown_file(c.loc.file),
                      "effectors": list(c.effectors), "resources": list(c.resources),
                      "occurrences": c.occurrences, "alternatives": c.alternatives}
                     for c in commands],
        "alternatives": [{"index": i, "result": result_text(a.result), "data": a.data,
                          "phases": sum(isinstance(x, Phase) for x in _walk(a.node)),
                          "notes": list(a.notes)}
                         for i, a in enumerate(alts)],
        "data_dependent": [i for i, a in enumerate(alts) if a.data],
        # what the checker stands in for, where it does (any value: a replay forks where the
        # spec's code branches on one, and refuses to read one as a single value)
        "untracked": [{"file": shown_file(f), "line": line, "what": what, "reading": reading}
                      for (f, line, what), reading in sorted(seen.items())],
        # topics a loop sends on for ever that no receive or message event of the run
        # listens on: those sends change nothing a run can observe (checker.lowering)
        "unheard_topics": sorted(low.ctx.notes.get("quiet_topics", ())),
        # the values a get_state may read (checker.task_state), where the spec writes the
        # state: None when nothing writes it
        "task_state": None if not low.ctx.state_written else {
            "tracked": bool(low.ctx.states),
            "values": [result_text(v, 120) for v in low.ctx.states or ()],
            # the get_state reads that had the one value the run has there (the lowering
            # follows the state along the run's one thread: checker.lower.LowerCtx)
            "followed": [{"file": shown_file(f), "line": line}
                         for f, line in sorted(low.ctx.notes.get("state_followed", ()))]},
    }


def explain_text(d: dict[str, Any]) -> str:
    """The text form of :func:`explain_data`'s result."""
    src = d["source"]
    lines = [f"{d['spec']}  ({src['file']}:{src['line']})  lowered at dt {d['dt']:g} s", "",
             f"phases ({len(d['phases'])} distinct):"]
    for p in d["phases"]:
        effs = ", ".join(p["effectors"]) or "no effectors"
        res = f"  [{', '.join(p['resources'])}]" if p["resources"] else ""
        times = f"{p['occurrences']} time{'s' if p['occurrences'] != 1 else ''}"
        lines.append(f"  {p['name']}  line {p['line']}  {effs}{res}  ({times})")
        for w in p["windows"]:
            wt = _window_text((w["lo_ticks"] or 0, w["hi_ticks"], w["ends"], w["why"],
                               w["event"], w["data"]), d["dt"])
            lines.append(f"      window {wt}")
            why = "no terminating event" if w["why"] == "never ends" else w["why"] or "-"
            lines.append(f"        from {why}"
                         + ("  (depends on data)" if w["data"] else ""))
        for c in p.get("declared", ()):
            hi = "unbounded" if c["hi_seconds"] is None else f"{c['hi_seconds']:g} s"
            lines.append(f"      declared contract: ends by itself in [{c['lo_seconds']:g} s, "
                         f"{hi}] unless cut off first (trusted; runs are held to it)")
    if d["commands"]:
        lines += ["", "commands (one tick each):"]
        for c in d["commands"]:
            lines.append(f"  {c['name']}  line {c['line']}  [{', '.join(c['resources'])}]")
    n = len(d["alternatives"])
    dd = d["data_dependent"]
    lines += ["", f"{n} alternative{'s' if n != 1 else ''}; "
              + (f"{len(dd)} depend{'s' if len(dd) == 1 else ''} on data: "
                 + ", ".join(str(i) for i in dd) if dd else "none depends on data")]
    for a in d["alternatives"]:
        lines.append(f"  {a['index']}: result {a['result']}, {a['phases']} phase occurrence(s)"
                     + ("  (depends on data)" if a["data"] else ""))
    state = d.get("task_state")
    if state is not None:
        vs = state["values"]
        lines += ["", f"task state: {len(vs)} value{'s' if len(vs) != 1 else ''} a get_state "
                  "may read (None too before a set_state surely ran):" if state["tracked"]
                  else "task state: not tracked (a get_state reads any value)"]
        lines += [f"  {v}" for v in vs]
        followed = state.get("followed", [])
        if followed:
            at = ", ".join(f"{x['file']}:{x['line']}" for x in followed)
            lines.append(f"  read as the one value the run has there (nothing else writes it "
                         f"meanwhile): {at}")
    unheard = d.get("unheard_topics", [])
    if unheard:
        shown = ", ".join(repr(x) for x in unheard)
        lines += ["", f"sent on in a loop, heard by nothing in the run: {shown} (a receive or "
                  "message event on it would make those sends count)"]
    untracked = d.get("untracked", [])
    lines += ["", "values the checker does not track (any value; a replay takes both ways "
              "where the code branches on one):" if untracked else
              "values the checker does not track: none"]
    for u in untracked:
        where = "a capability" if u["line"] == 0 else f"{u['file']}:{u['line']}"
        lines.append(f"  {where}  {u['what']}"
                     + ("  (data: never a task)" if u["reading"] else ""))
    return "\n".join(lines)


def unsupported_data(spec: Spec, e: Unsupported) -> dict[str, Any]:
    """The JSON form of a spec the checker cannot lower."""
    return {"spec": spec.name, "module": spec.module,
            "source": {"file": shown_file(spec.loc.file), "line": spec.loc.line},
            "lowered": False,
            "unsupported": {"message": e.message, "hint": e.hint,
                            "file": None if e.loc is None else shown_file(e.loc.file),
                            "line": None if e.loc is None else e.loc.line}}


def unsupported_text(spec: Spec, e: Unsupported) -> str:
    """The text form of a spec the checker cannot lower: the construct and its line."""
    where = "" if e.loc is None else f"{shown_file(e.loc.file)}:{e.loc.line}: "
    text = f"{spec.name}: cannot be lowered: {where}{e.message}"
    return text + (f"\n  hint: {e.hint}" if e.hint else "")


def add_parser(sub: Any) -> None:
    """Register ``explain`` with the CLI's subparsers."""
    ex = sub.add_parser("explain", help="show the phases and timing the checker sees in a spec",
                        description="Lower one spec as `check` does and show each distinct "
                                    "phase with its spec line, effectors, dwell window and "
                                    "where the window comes from, then the alternatives.")
    ex.add_argument("target", metavar="SPEC:TASK",
                    help="a spec file and a spec name in it (the name may be left out when "
                         "the file declares one spec)")
    ex.add_argument("--json", action="store_true", help="print JSON instead of text")
    ex.add_argument("--dt", metavar="S", type=float, default=0.01,
                    help="the tick the spec runs at (default 0.01 s)")
    ex.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """The ``explain`` command; returns the exit code."""
    if not args.dt > 0:
        raise SpecError("--dt must be a positive number of seconds")
    from frob_spec.limits import LOWERING_SECONDS, time_limit
    from frob_spec.loader import load_target
    from frob_spec.validation import validate_spec

    _, spec = load_target(args.target)
    from checker.lower import Unsupported  # after loading: a bad target fails fast

    try:
        with time_limit(LOWERING_SECONDS, stage="lowering", loc=spec.loc):
            validate_spec(spec)  # what check refuses, explain refuses
            d = explain_data(spec, args.dt)
        code = EXIT_OK
    except Unsupported as e:
        d, code = unsupported_data(spec, e), EXIT_UNKNOWN
        if not args.json:
            print(unsupported_text(spec, e))
            return code
    if args.json:
        json.dump(d, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(explain_text(d))
    return code
