"""The fingerprint of a spec: a content hash of everything its verdicts depend on.

The hash (hex SHA-256) covers a canonical serialisation of

* the lowered alternatives (:func:`checker.lowering.lowered`, as every command lowers:
  every IR node's type and fields; a source location as the file's base name and the
  line, so moving the repository keeps the fingerprint and editing a line changes it),
  and what lowering noticed (warnings, time limits);
* the assumptions and properties (kind, name, parameters, and for ``always`` /
  ``never`` the predicate's expression tree, functions by their byte code);
* the spec's name, module, robot capabilities and parameters, the tick ``dt`` and the
  tool version;
* the spec file's bytes (:func:`frob_spec.recording.spec_hash`). Predicates and data
  functions are Python code that the IR does not capture (what a lifted function
  computes, the globals it reads), so any edit of the spec file changes the
  fingerprint. Code in *other* modules a spec imports is covered only as far as it
  shows in the IR or in a predicate's byte code;
* the checker's own code a verdict depends on (:func:`code_hash`): the source of the
  lowering, the encoding, the contracts, the obligations, the certificates, the
  confirmation of counterexamples and this serialisation (``CODE`` below), of the whole
  DSL with its reference semantics (``frob_spec``: the lowering replays it and
  counterexamples are confirmed in it), and the versions of the solver and of the
  libraries the contracts are derived with. A fix in the lowering makes every stored
  proof stale, as it should: it was proven by other code.

A spec that cannot be lowered still has a fingerprint: from the spec file's hash and
the error. The serialisation never uses ``id()`` order, set or dict iteration order
or ``hash()``, so the fingerprint is the same in every process.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import hashlib
import importlib.metadata
import json
import os
import types
from pathlib import Path
from typing import Any

import frob_spec
from checker.check import CheckOptions
from checker.ir import Alt
from checker.lowering import lowered
from frob_spec.errors import FrobError
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.node import Node
from frob_spec.properties import Spec
from frob_spec.recording import spec_hash
from frob_spec.source import SourceLoc

__all__ = ["fingerprint", "canonical", "code_hash", "CODE", "LIBRARIES"]

FORMAT = "frob-fingerprint-2"  # bump when the serialisation changes

# the checker modules a verdict depends on (the CLI, reports, replay and cross-check do not
# decide verdicts); every module of frob_spec is covered too
CODE = tuple(f"checker/{m}.py" for m in (
    "ir", "lower", "encode", "contracts", "predicate", "obligation", "check", "certificate",
    "witness", "fingerprint", "lowering", "solver_limit", "terms", "task_state", "bounds"))
LIBRARIES = ("z3-solver", "control", "numpy", "scipy")  # the solver; what contracts come from
_ROOT = Path(__file__).resolve().parents[1]  # the folder holding checker/ and frob_spec/


def fingerprint(spec: Spec, opts: CheckOptions) -> str:
    """The hex SHA-256 of what ``spec``'s verdicts at ``opts.dt`` depend on.

    Raises :class:`~frob_spec.limits.StageTimeout` when the lowering does not end within
    ``opts.timeout`` (a task generator that never yields): such a spec has no fingerprint.
    """
    body: dict[str, Any] = {
        "format": FORMAT,
        "tool_version": frob_spec.__version__,
        "dt": repr(float(opts.dt)),
        "spec": spec.name,
        "module": spec.module,
        "file_hash": spec_hash(spec.loc.file, spec.name, spec.params),
        "loc": canonical(spec.loc),
        "robot": None if spec.robot is None else [spec.robot.name, sorted(
            c.__name__ for c in spec.robot.capabilities)],
        "params": canonical(dict(spec.params)),
        "properties": canonical(spec.properties),
        "assumptions": canonical(spec.assumptions),
        "code": code_hash(),
    }
    try:
        with time_limit(opts.timeout, stage="lowering"):
            low = lowered(spec, opts.dt)
        body["lowered"] = canonical(low.alts)
        # what check_spec reads of the notes (the rest is lowering's own memo)
        limits = {SourceLoc(*k): v for k, v in low.ctx.notes.get("limits", {}).items()}
        body["notes"] = canonical([low.ctx.notes.get("warnings"), limits])
    except StageTimeout:  # more time may lower it: no content to name it by
        raise
    except FrobError as e:  # Unsupported, Timelock, a spec error: the error is the content
        body["error"] = [type(e).__name__, e.message, canonical(e.loc), e.hint]
    text = json.dumps(body, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


@functools.cache
def code_hash() -> str:
    """The hex SHA-256 of the code and library versions verdicts depend on (see the
    module doc), the same in every process and folder."""
    h = hashlib.sha256()
    names = [*CODE, *sorted(f"frob_spec/{p.name}" for p in (_ROOT / "frob_spec").glob("*.py"))]
    for name in names:
        data = _source(name)
        h.update(f"{name}\0{len(data)}\0".encode())
        h.update(data)
    for lib in LIBRARIES:
        try:
            version = importlib.metadata.version(lib)
        except importlib.metadata.PackageNotFoundError:
            version = "absent"
        h.update(f"{lib}\0{version}\0".encode())
    return h.hexdigest()


def _source(name: str) -> bytes:
    """The bytes of one source file of the tool, by its path from the repository root."""
    return (_ROOT / name).read_bytes()


def canonical(x: Any) -> Any:
    """``x`` as JSON data that is equal for equal content, in any process.

    Shared and cyclic objects (IR nodes are compared by identity; recursive
    behaviors refer to themselves) are written once and then referred to by the
    order in which they were first met.
    """
    return _Canon().of(x)


class _Canon:
    def __init__(self) -> None:
        self.seen: dict[int, int] = {}
        self.keep: list[Any] = []  # holds what ``seen`` refers to, so no id is reused

    def of(self, x: Any) -> Any:
        if x is None or isinstance(x, (bool, str)):
            return x
        if isinstance(x, int):
            return ["int", str(x)]
        if isinstance(x, float):
            return ["float", repr(x)]
        if isinstance(x, SourceLoc):  # the base name: a moved repository keeps its hashes
            return ["loc", os.path.basename(x.file), x.line]
        if isinstance(x, (tuple, list)):
            return [type(x).__name__, [self.of(i) for i in x]]
        if isinstance(x, (frozenset, set)):
            items = [self.of(i) for i in x]
            return ["set", sorted(items, key=_key)]
        if isinstance(x, dict):
            pairs = [[self.of(k), self.of(v)] for k, v in x.items()]
            return ["dict", sorted(pairs, key=lambda kv: _key(kv[0]))]
        if isinstance(x, enum.Enum):
            return ["enum", type(x).__qualname__, x.name]
        if isinstance(x, type):
            return ["type", x.__qualname__]
        if isinstance(x, (bytes, bytearray)):
            return ["bytes", bytes(x).hex()]
        ref = self.seen.get(id(x))
        if ref is not None:
            return ["ref", ref]
        self.seen[id(x)] = len(self.seen)
        self.keep.append(x)
        # module names of spec classes carry a path hash (the loader's), so: qualnames
        name = type(x).__qualname__
        if isinstance(x, Alt):  # ``visits`` keys a generator's states by object identity
            return ["alt", self.of(x.node), self.of(x.result), x.data, self.of(x.notes),
                    sorted((x.visits or {}).values())]
        if isinstance(x, Node):
            return ["node", name, x.op, self.of(x.args), self.of(x.data), self.of(x.loc)]
        if dataclasses.is_dataclass(x):
            return ["dc", name, [[f.name, self.of(getattr(x, f.name))]
                                 for f in dataclasses.fields(x)]]
        if isinstance(x, BaseException):
            return ["exc", name, self.of(x.args)]
        if isinstance(x, types.FunctionType):
            cells = [c.cell_contents if _filled(c) else None for c in x.__closure__ or ()]
            return ["fn", x.__qualname__, self.of(x.__code__), self.of(x.__defaults__),
                    self.of(cells)]
        if isinstance(x, types.CodeType):
            return ["code", x.co_name, x.co_code.hex(), self.of(x.co_consts),
                    list(x.co_names), list(x.co_varnames)]
        if isinstance(x, functools.partial):
            return ["partial", self.of(x.func), self.of(x.args), self.of(x.keywords)]
        if isinstance(x, types.BuiltinFunctionType):
            return ["builtin", x.__module__, x.__qualname__]
        # anything else (a stand-in result, a singleton): its type is what lowering saw
        return ["obj", name]


def _filled(cell: Any) -> bool:
    try:
        cell.cell_contents  # noqa: B018 - an empty cell raises
    except ValueError:
        return False
    return True


def _key(x: Any) -> str:
    return json.dumps(x, sort_keys=True, separators=(",", ":"))
