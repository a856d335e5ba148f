"""The ``check`` results as SARIF 2.1.0, the log format code-scanning views read.

One run of the tool ``frob-check``, one rule per property kind
(:data:`checker.result.KINDS`, with ``error`` for specs that cannot be checked) and one
for warnings, one SARIF result per property checked and one per warning:

=========  ===============  ===========  ======================================
verdict    ``kind``         ``level``    why
=========  ===============  ===========  ======================================
VIOLATED   ``fail``         ``error``    a counterexample shows the property broken
ERROR      ``fail``         ``error``    the spec cannot be checked (rule ``frob/error``)
UNKNOWN    ``fail``         ``warning``  nothing shows the property holds; CI must see it
PROVEN     ``pass``         ``none``     logged so the file is complete
warning    ``fail``         ``warning``  a spec's warning at its line (``frob/warning``)
=========  ===============  ===========  ======================================

A PROVEN result has level ``none`` because SARIF §3.27.10 requires ``none`` for
every kind other than ``fail``; code-scanning views therefore show only what
needs attention. Each result points at the spec file (relative to ``root``,
under the ``%SRCROOT%`` base) and the line of the spec or property, so the view
annotates the task; the certificate or counterexample is attached. The log holds no
absolute path of the checkout: ``%SRCROOT%`` is described, not given a URI, so the
consumer (code scanning: the repository's root) resolves it; only a file outside
``root`` gets an absolute ``file:`` URI.

Judged against the modules' recorded verdicts (``check --expected``, with
:class:`checker.expected.Expected`), a VIOLATED or UNKNOWN result that ``EXPECTED``
records keeps its level but is *suppressed* (``suppressions: [{kind: "inSource",
status: "accepted", justification: ...}]``: the record is in the spec file), so code
scanning does not raise an alert for a deliberately wrong example; a verdict other than
the recorded one (a PROVEN where VIOLATED was recorded too) is a ``fail`` at level
``error`` saying so.

The log validates against ``schemas/sarif-2.1.0-subset.schema.json``, a
transcription of the parts of the official OASIS schema that this writer uses
(see its description), and the tests validate it against the official schema too.
"""

from __future__ import annotations

import hashlib
import importlib.resources
import json
import math
import os
from collections.abc import Sequence
from pathlib import Path, PurePosixPath
from typing import Any
from urllib.parse import quote

from checker.expected import Expected, Judgement
from checker.result import KINDS, Note, Result, SpecCheck
from frob_spec.stdio import write_output

__all__ = ["SARIF_VERSION", "SARIF_SCHEMA_URI", "TOOL_NAME", "RULES", "WARNING", "SRCROOT",
           "rule_id",
           "fingerprint", "sarif_log", "write_sarif", "load_schema"]

SARIF_VERSION = "2.1.0"
SARIF_SCHEMA_URI = ("https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/"
                    "sarif-schema-2.1.0.json")
TOOL_NAME = "frob-check"
SRCROOT = "%SRCROOT%"

# kind -> (rule name, short description, full description, help)
RULES: dict[str, tuple[str, str, str, str]] = {
    "conflict": (
        "EffectorConflict",
        "Two controllers write one effector at the same time.",
        "Effector-conflict freedom: no reachable state has two concurrently active controllers "
        "writing the same effector (wheels, heading, speaker, ...) without an arbitration that "
        "makes one writer.",
        "Combine the concurrent writers with an arbitration (with_priority / subsumes, a "
        "situation controller, voting) so that one writer drives the effector, or run them one "
        "after the other. The counterexample trace shows the tick where both write; replay it "
        "with `frob-check replay`."),
    "deadlock": (
        "Deadlock",
        "The task can reach a wait that never ends.",
        "Deadlock freedom: no run reaches a wait whose ending event can never occur under the "
        "spec's assumptions.",
        "Give the wait a timeout (`till(... | after(s))`), or state the assumption that makes "
        "its event occur (for example `occurs_within`). The counterexample trace ends in the "
        "stuck wait."),
    "timelock": (
        "Timelock",
        "Time can stop advancing: an unbounded chain of instantaneous tasks.",
        "Timelock freedom: every chain of instantaneous tasks is finite, so each tick ends and "
        "time advances.",
        "Break the instantaneous loop with a task that takes time (a wait, a motion), or bound "
        "the recursion."),
    "deadline": (
        "Deadline",
        "The task can run past its declared deadline.",
        "Deadline: every run of the task ends within the declared number of seconds, given the "
        "controller contracts and the assumptions.",
        "Raise the deadline, speed up the controllers (their contracts bound the durations), or "
        "add a timeout; the counterexample shows a run that is still going at the deadline."),
    "always": (
        "Always",
        "A state property declared with always_ can be broken.",
        "always_: the declared predicate holds on every tick of every run.",
        "The counterexample trace shows the first tick where the predicate is false; change the "
        "task or the predicate."),
    "never": (
        "Never",
        "A state property declared with never_ can be broken.",
        "never_: the declared predicate holds on no tick of any run.",
        "The counterexample trace shows the first tick where the predicate holds; change the "
        "task or the predicate."),
    "error": (
        "SpecError",
        "The spec cannot be checked: it is wrong whatever tool reads it.",
        "Spec error: the spec asks for a capability its robot does not have, has a property "
        "about an effector it cannot have or an assumption about an event it never reads, or "
        "its file does not import. No property of it is checked; `frob-check run` refuses it "
        "too.",
        "The message says what is wrong and the location where; the hint says what to do."),
    "warning": (
        "SpecWarning",
        "Part of the spec can never take effect.",
        "A warning about a spec that holds whatever the verdicts: a time limit that can never "
        "fire (the task inside always ends first), an exception handler that can never run.",
        "Remove the construct or change the task so that it matters."),
}
WARNING = "warning"
"""The rule (``frob/warning``) of the results that are a spec's warnings."""

_LEVEL = {"VIOLATED": "error", "ERROR": "error", "UNKNOWN": "warning", "PROVEN": "none"}
_KIND = {"VIOLATED": "fail", "ERROR": "fail", "UNKNOWN": "fail", "PROVEN": "pass"}


def rule_id(kind: str) -> str:
    """The SARIF rule id of a property kind, e.g. ``frob/conflict``."""
    return f"frob/{kind}"


def _rule(kind: str) -> dict[str, Any]:
    name, short, full, help_text = RULES.get(kind, (
        kind.title().replace("_", ""), f"A {kind} property does not hold or is not shown to hold.",
        f"A property of kind {kind!r}.", "See the result's message."))
    return {"id": rule_id(kind), "name": name,
            "shortDescription": {"text": short}, "fullDescription": {"text": full},
            "help": {"text": help_text},
            "defaultConfiguration": {"level": "warning" if kind == WARNING else "error"},
            "properties": {"tags": ["frob", kind]}}


def _uri(path: str, root: Path) -> tuple[str, str | None]:
    """``(uri, uriBaseId)`` for a file: relative to ``root`` with forward slashes when it is
    inside it, else an absolute ``file:`` URI (and no base)."""
    p = Path(path)
    absolute = p if p.is_absolute() else Path.cwd() / p
    absolute = Path(os.path.normpath(absolute))
    try:
        rel = absolute.relative_to(root)
    except ValueError:
        return absolute.as_uri(), None
    return quote(PurePosixPath(*rel.parts).as_posix(), safe="/"), SRCROOT


def _artifact(path: str, root: Path) -> dict[str, Any]:
    uri, base = _uri(path, root)
    return {"uri": uri, "uriBaseId": base} if base else {"uri": uri}


def _real_file(source: dict[str, Any]) -> bool:
    f = source.get("file")
    return isinstance(f, str) and bool(f) and not f.startswith("<")


def _location(source: dict[str, Any], root: Path, message: str | None = None,
              loc_id: int | None = None) -> dict[str, Any]:
    phys: dict[str, Any] = {"artifactLocation": _artifact(source["file"], root)}
    line = source.get("line")
    if isinstance(line, int) and line >= 1:  # line 0 means "somewhere in the file"
        phys["region"] = {"startLine": line}
    loc: dict[str, Any] = {"physicalLocation": phys}
    if loc_id is not None:
        loc["id"] = loc_id
    if message is not None:
        loc["message"] = {"text": message}
    return loc


def fingerprint(r: Result) -> str:
    """Stable per (module, task, property): code-scanning tracks an alert across runs by it,
    so it must not change when a line moves or a reason is reworded."""
    key = "\0".join((r.spec, r.task, r.property)).encode("utf-8", "surrogatepass")
    return hashlib.sha256(key).hexdigest()[:32]


def _warning(c: SpecCheck, w: Note, index: int, root: Path) -> dict[str, Any]:
    # tracked across runs by spec and text: a warning that moves a line is the same one
    key = "\0".join((c.spec, c.task, w.message)).encode("utf-8", "surrogatepass")
    out: dict[str, Any] = {
        "ruleId": rule_id(WARNING), "ruleIndex": index, "kind": "fail", "level": "warning",
        "message": {"text": w.message},
        "partialFingerprints": {"frobWarning/v1": hashlib.sha256(key).hexdigest()[:32]},
        "properties": {"module": c.spec, "task": c.task},
    }
    if _real_file(w.source):
        out["locations"] = [_location(w.source, root)]
    return out


def _seconds(x: float) -> float:
    return round(x, 4) if math.isfinite(x) and x >= 0 else 0.0


def _result(r: Result, index: int, root: Path, j: Judgement) -> dict[str, Any]:
    props: dict[str, Any] = {"verdict": r.verdict, "module": r.spec, "task": r.task,
                             "property": r.property, "engine": r.engine,
                             "seconds": _seconds(r.seconds)}
    kind, level = _KIND[r.verdict], _LEVEL[r.verdict]
    text = r.reason or f"{r.property}: {r.verdict}"  # text must not be empty
    if j.by_record:
        props["expected"] = j.recorded
        if j.outcome == "failed":  # not the recorded verdict: what --expected fails on
            kind, level, text = "fail", "error", j.why
    out: dict[str, Any] = {
        "ruleId": rule_id(r.kind), "ruleIndex": index, "kind": kind, "level": level,
        "message": {"text": text},
        "partialFingerprints": {"frobProperty/v1": fingerprint(r)},
    }
    if j.as_recorded and kind == "fail":
        out["suppressions"] = [{
            "kind": "inSource", "status": "accepted",
            "justification": f"the spec module's EXPECTED records {r.verdict} for "
                             f"{r.task} / {r.property}: the verdict is the intended one"}]
    if _real_file(r.source):
        out["locations"] = [_location(r.source, root)]
    attachments: list[dict[str, Any]] = []
    for what, path in (("counterexample", r.counterexample), ("certificate", r.certificate)):
        if path:
            props[what] = path
            text = ("the counterexample trace (replay with `frob-check replay`)"
                    if what == "counterexample" else
                    "the SMT-LIB2 certificate (re-check with `z3`; expected answer: unsat)")
            attachments.append({"description": {"text": text},
                                "artifactLocation": _artifact(path, root)})
    if attachments:
        out["attachments"] = attachments
    related: list[dict[str, Any]] = []
    seen: set[str] = set()
    for a in r.details.get("active", []) if r.counterexample else []:
        if not (isinstance(a, dict) and _real_file(a)):
            continue
        loc = _location(a, root, f"active in the counterexample: branch {a.get('branch')} "
                                 f"{a.get('task')}", len(related) + 1)
        key = json.dumps(loc["physicalLocation"], sort_keys=True) + loc["message"]["text"]
        if key not in seen:  # relatedLocations must be unique
            seen.add(key)
            related.append(loc)
    if related:
        out["relatedLocations"] = related
    if r.details.get("hint"):
        props["hint"] = r.details["hint"]
    events = r.details.get("events")
    if r.counterexample and isinstance(events, dict) and events:
        props["events"] = {str(k): v for k, v in sorted(events.items())}
    out["properties"] = props
    return out


def sarif_log(checks: Sequence[SpecCheck], tool_version: str,
              root: Path | None = None, expected: Expected | None = None) -> dict[str, Any]:
    """The SARIF log (a JSON-ready dict) of the specs' ``checks``: their results, then
    their warnings.

    ``root`` is the folder file URIs are relative to (default: the working folder), the
    ``%SRCROOT%`` base, which the log describes but does not locate. ``expected``: the
    recorded verdicts to judge by (default none: by the verdicts alone).

    >>> from checker.result import Result, SpecCheck
    >>> r = Result("m", "t", "no deadlock", "deadlock", "VIOLATED", "stuck", 0.1,
    ...            {"file": "/src/m.py", "line": 3})
    >>> log = sarif_log([SpecCheck("m", "t", r.source, [r])], "0.1.0", root=Path("/src"))
    >>> res = log["runs"][0]["results"][0]
    >>> res["level"], res["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
    ('error', 'm.py')
    """
    base = Path(os.path.normpath(root.absolute() if root is not None else Path.cwd()))
    judge = (expected or Expected()).judge
    results = [r for c in checks for r in c.results]
    kinds = list(KINDS) + sorted({r.kind for r in results} - set(KINDS)) + [WARNING]
    index = {k: i for i, k in enumerate(kinds)}
    return {
        "$schema": SARIF_SCHEMA_URI,
        "version": SARIF_VERSION,
        "runs": [{
            "tool": {"driver": {
                "name": TOOL_NAME, "version": tool_version, "semanticVersion": tool_version,
                "fullName": f"{TOOL_NAME} {tool_version}",
                "rules": [_rule(k) for k in kinds],
            }},
            "originalUriBaseIds": {SRCROOT: {"description": {
                "text": "The folder frob-check ran in: the root of the checkout."}}},
            "columnKind": "unicodeCodePoints",
            "results": [_result(r, index[r.kind], base, judge(r)) for r in results]
            + [_warning(c, w, index[WARNING], base) for c in checks for w in c.warnings],
        }],
    }


def write_sarif(path: str | os.PathLike[str], checks: Sequence[SpecCheck], tool_version: str,
                root: Path | None = None, expected: Expected | None = None) -> None:
    """Write :func:`sarif_log` to ``path`` atomically, or to standard output for ``-``
    (ASCII JSON, keys sorted)."""
    text = json.dumps(sarif_log(checks, tool_version, root, expected), indent=2,
                      sort_keys=True)
    write_output(path, text + "\n")


def load_schema() -> dict[str, Any]:
    """The bundled SARIF 2.1.0 schema subset this writer's output is checked against."""
    res = importlib.resources.files("checker").joinpath("schemas/sarif-2.1.0-subset.schema.json")
    return json.loads(res.read_text(encoding="utf-8"))  # type: ignore[no-any-return]
