"""Where a spec module binds its specs: the source every tool reports for a spec.

A spec is a module-level :class:`~frob_spec.properties.Spec` value of a spec file. Its
source is the spec file and a line of it, even when a helper function in another module
built it (``demo = make_patrol(2)`` with ``make_patrol`` in ``helpers.py``): the report's
source column, SARIF and JUnit point at the spec file, and a trace or counterexample names
that file, so ``replay`` and ``crosscheck`` find the spec where it is bound.

:func:`bound_specs` is the rule, applied by the loader to every module it imports:

* a spec whose ``spec(...)`` call is in the spec file keeps that line;
* a spec made elsewhere gets the line where the spec file binds it (an assignment, an
  ``import``, a ``for`` or ``with`` target at module level, the last one if there are
  several; line 0, "somewhere in the file", when no statement binds it by name, e.g.
  ``globals()[n] = ...``);
* a spec whose fields have the wrong types (a ``Spec(...)`` built by hand) is refused there,
  as a spec error at the binding's line (:func:`~frob_spec.properties.spec_field_problem`).
"""

from __future__ import annotations

import ast
import os
import tokenize
from collections.abc import Iterator, Mapping
from dataclasses import replace
from pathlib import Path

from frob_spec.errors import SpecTypeError
from frob_spec.properties import Spec, spec_field_problem
from frob_spec.source import SourceLoc

__all__ = ["bound_specs", "binding_lines"]


def bound_specs(namespace: Mapping[str, object], path: Path) -> list[Spec]:
    """The specs bound in a module's ``namespace`` (imported from ``path``), each with its
    source in that file, in namespace order.

    Raises
    ------
    SpecTypeError
        A spec whose fields have the wrong types, at the line that binds it.
    """
    lines: dict[str, int] | None = None
    here = os.path.realpath(path)
    out: list[Spec] = []
    for name, v in namespace.items():
        if not isinstance(v, Spec):
            continue
        loc = v.loc if isinstance(v.loc, SourceLoc) else None
        if loc is not None and _same_file(loc.file, here):
            at = loc
        else:
            if lines is None:
                lines = binding_lines(path)
            at = SourceLoc(str(path), lines.get(name, 0))
        problem = spec_field_problem(v)
        if problem is not None:
            raise SpecTypeError(f"the spec {name!r}: {problem}", at,
                                "build specs with spec(task, name=..., robot=Robot(...), "
                                "properties=[...], assumptions=[...])")
        out.append(v if at is loc else replace(v, loc=at))
    return out


def _same_file(a: str, real_b: str) -> bool:
    try:
        return os.path.realpath(a) == real_b
    except (OSError, ValueError):
        return False


def binding_lines(path: Path) -> dict[str, int]:
    """The line of the last module-level statement of ``path`` that binds each name
    (``{}`` when the file cannot be read or parsed).

    >>> import tempfile
    >>> with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
    ...     _ = f.write("from h import make\\nif True:\\n    a = make()\\nb, c = 1, 2\\n")
    >>> sorted(binding_lines(Path(f.name)).items())
    [('a', 3), ('b', 4), ('c', 4), ('make', 1)]
    """
    try:
        with tokenize.open(path) as f:  # the encoding the file declares, as import reads it
            tree = ast.parse(f.read(), str(path))
    except (OSError, SyntaxError, UnicodeDecodeError, ValueError):
        return {}
    out: dict[str, int] = {}
    for stmt in _module_level(tree.body):
        for name in _bound(stmt):
            out[name] = stmt.lineno
    return out


def _module_level(body: list[ast.stmt]) -> Iterator[ast.stmt]:
    """The statements that run at module level, into ``if`` / ``try`` / ``with`` / loops
    (not into functions and classes, whose names are bound but not their bodies')."""
    for stmt in body:
        yield stmt
        if isinstance(stmt, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            continue
        for block in ("body", "orelse", "finalbody"):
            yield from _module_level(getattr(stmt, block, []) or [])
        for handler in getattr(stmt, "handlers", []) or []:
            yield from _module_level(handler.body)
        for case in getattr(stmt, "cases", []) or []:
            yield from _module_level(case.body)


def _bound(stmt: ast.stmt) -> Iterator[str]:
    targets: list[ast.expr] = []
    if isinstance(stmt, ast.Assign):
        targets = list(stmt.targets)
    elif isinstance(stmt, ast.AnnAssign | ast.AugAssign | ast.For | ast.AsyncFor):
        targets = [stmt.target]
    elif isinstance(stmt, ast.With | ast.AsyncWith):
        targets = [i.optional_vars for i in stmt.items if i.optional_vars is not None]
    elif isinstance(stmt, ast.Import | ast.ImportFrom):
        for alias in stmt.names:
            if alias.name != "*":
                yield alias.asname or alias.name.split(".")[0]
        return
    elif isinstance(stmt, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
        yield stmt.name
        return
    for t in targets:
        yield from _names(t)


def _names(target: ast.expr) -> Iterator[str]:
    if isinstance(target, ast.Name):
        yield target.id
    elif isinstance(target, ast.Tuple | ast.List):
        for e in target.elts:
            yield from _names(e)
    elif isinstance(target, ast.Starred):
        yield from _names(target.value)
