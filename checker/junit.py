"""The ``check`` results as JUnit XML, the test report every CI server reads.

``<testsuites>`` holds one ``<testsuite name=MODULE>`` per spec module (in the
order the modules were checked) and one ``<testcase classname="MODULE.TASK"
name=PROPERTY file=... line=...>`` per property:

=========  ===============================================================
PROVEN     passes; ``<system-out>`` names the certificate
VIOLATED   ``<failure type="VIOLATED" message=REASON>``, the body giving the
           counterexample path, the events and the active branches
UNKNOWN    ``<skipped message=REASON>``: CI decides whether unknown fails
ERROR      ``<error type="SpecError" message=MESSAGE>``, the body giving the
           hint: the spec (the case ``spec error``) could not be checked
=========  ===============================================================

A spec's warnings are written, one a line with their spec and line, in its suite's
``<system-err>``.

Judged against the modules' recorded verdicts (``check --expected``, with
:class:`checker.expected.Expected`), a case passes when its verdict is the one
``EXPECTED`` records (a deliberately wrong example's VIOLATED too; ``<system-out>``
says it was expected) and fails, ``<failure type="NOT_EXPECTED">``, when it is another
one; the failures and skips counted are those of the judgement.

The format is the common one of Ant and Jenkins, with the ``file`` and ``line``
attributes on test cases that pytest and GitLab write; the bundled
``schemas/junit.xsd`` describes it. XML 1.0 cannot carry most control characters,
so they are written as visible ``\\x..`` escapes rather than dropped silently.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path, PurePosixPath

from checker.expected import Expected, Judgement
from checker.result import Result, SpecCheck, results_of
from frob_spec.stdio import write_output

__all__ = ["xml_text", "junit_xml", "write_junit"]

# what XML 1.0 forbids: C0 controls other than tab/newline/CR, lone surrogates, U+FFFE/F
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


def xml_text(s: str) -> str:
    """``s`` with every character XML 1.0 forbids replaced by a visible escape.

    >>> xml_text("bell\\x07 & tab\\t")
    'bell\\\\x07 & tab\\t'
    """
    return _NOT_XML.sub(lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 0x100
                        else f"\\u{ord(m.group()):04x}", s)


def _rel(path: str, root: Path) -> str:
    """The file as CI shows it: relative to ``root`` with forward slashes when inside it."""
    p = Path(path)
    absolute = Path(os.path.normpath(p if p.is_absolute() else Path.cwd() / p))
    try:
        return PurePosixPath(*absolute.relative_to(root).parts).as_posix()
    except ValueError:
        return absolute.as_posix()


def _time(seconds: float) -> str:
    return f"{seconds:.3f}" if math.isfinite(seconds) and seconds >= 0 else "0.000"


def _failure_body(r: Result) -> str:
    lines = [r.reason]
    if r.counterexample:
        lines.append(f"counterexample: {r.counterexample}")
    for ev, ticks in sorted(r.details.get("events", {}).items()):
        lines.append(f"event {ev} at tick(s) {', '.join(map(str, ticks))}")
    for a in r.details.get("active", []):
        if isinstance(a, dict):
            lines.append(f"branch {a.get('branch')} {a.get('task')} "
                         f"({a.get('file')}:{a.get('line')})")
    return "\n".join(lines)


def _set(el: ET.Element, **attrs: str) -> None:
    for k, v in attrs.items():
        el.set(k, xml_text(v))


def _case(suite: ET.Element, r: Result, root: Path, j: Judgement) -> None:
    case = ET.SubElement(suite, "testcase")
    _set(case, classname=f"{r.spec}.{r.task}", name=r.property, time=_time(r.seconds))
    f, line = r.source.get("file"), r.source.get("line")
    if isinstance(f, str) and f and not f.startswith("<"):
        _set(case, file=_rel(f, root))
    if isinstance(line, int) and line >= 1:
        _set(case, line=str(line))
    if j.outcome == "failed":
        el = ET.SubElement(case, "failure")
        _set(el, message=j.why if j.by_record else r.reason,
             type="NOT_EXPECTED" if j.by_record else r.verdict)
        el.text = xml_text(_failure_body(r) if not j.by_record else
                           "\n".join([j.why, _failure_body(r)]))
    elif j.outcome == "error":
        el = ET.SubElement(case, "error")
        _set(el, message=r.reason, type="SpecError")
        el.text = xml_text("\n".join([r.reason] + ([f"hint: {r.details['hint']}"]
                                                    if r.details.get("hint") else [])))
    elif j.outcome == "unknown":
        _set(ET.SubElement(case, "skipped"), message=r.reason)
    out = [f"verdict: {r.verdict}", f"engine: {r.engine}"]
    if j.by_record:
        out.append(f"expected: {j.recorded}" + (" (as EXPECTED)" if j.as_recorded else ""))
    if r.certificate:
        out.append(f"certificate: {r.certificate}")
    ET.SubElement(case, "system-out").text = xml_text("\n".join(out))


def _counts(el: ET.Element, results: Sequence[Result], judge: _Judge) -> None:
    total = sum(r.seconds for r in results if math.isfinite(r.seconds) and r.seconds >= 0)
    outcomes = [judge(r).outcome for r in results]
    _set(el, tests=str(len(results)), failures=str(outcomes.count("failed")),
         errors=str(outcomes.count("error")), skipped=str(outcomes.count("unknown")),
         time=_time(total))


_Judge = Callable[[Result], Judgement]


def junit_xml(checks: Sequence[SpecCheck], root: Path | None = None,
              expected: Expected | None = None) -> str:
    """The JUnit XML document of the specs' ``checks`` (ASCII text, non-ASCII as character
    references, so the file reads the same under any locale).

    ``root`` is the folder ``file`` attributes are relative to (default: the working
    folder); ``expected`` the recorded verdicts to judge by (default none: by the verdicts
    alone).

    >>> from checker.result import Result, SpecCheck
    >>> r = Result("m", "t", "no deadlock", "deadlock", "UNKNOWN", "timeout", 0.5,
    ...            {"file": "/src/m.py", "line": 3})
    >>> print(junit_xml([SpecCheck("m", "t", r.source, [r])], root=Path("/src"))
    ...       .splitlines()[3].strip())
    <testcase classname="m.t" name="no deadlock" time="0.500" file="m.py" line="3">
    """
    base = Path(os.path.normpath(root.absolute() if root is not None else Path.cwd()))
    judge = (expected or Expected()).judge
    top = ET.Element("testsuites")
    _set(top, name="frob-check")
    _counts(top, results_of(checks), judge)
    modules: dict[str, list[SpecCheck]] = {}
    for c in checks:  # insertion order: the order the modules were checked in
        modules.setdefault(c.spec, []).append(c)
    for name, cs in modules.items():
        rs = results_of(cs)
        suite = ET.SubElement(top, "testsuite")
        _set(suite, name=name)
        _counts(suite, rs, judge)
        f = cs[0].source.get("file")
        if isinstance(f, str) and f and not f.startswith("<"):
            _set(suite, file=_rel(f, base))
        for r in rs:
            _case(suite, r, base, judge(r))
        said = [f"warning: {c.task}: {w.message} ({_rel(w.source['file'], base)}:"
                f"{w.source['line']})" for c in cs for w in c.warnings]
        if said:
            ET.SubElement(suite, "system-err").text = xml_text("\n".join(said))
    ET.indent(top)
    body = ET.tostring(top, encoding="us-ascii", xml_declaration=False).decode("ascii")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + body + "\n"


def write_junit(path: str | os.PathLike[str], checks: Sequence[SpecCheck],
                root: Path | None = None, expected: Expected | None = None) -> None:
    """Write :func:`junit_xml` to ``path`` atomically, or to standard output for ``-``."""
    write_output(path, junit_xml(checks, root, expected))
