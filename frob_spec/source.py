"""Source locations: which line of which spec file a construct was written on."""

from __future__ import annotations

import functools
import os
import sys
import sysconfig
from dataclasses import dataclass

__all__ = ["SourceLoc", "caller_loc", "UNKNOWN_LOC", "is_internal", "is_tool", "is_stdlib",
           "attribute_to"]

_PKG_DIR = os.path.dirname(os.path.abspath(__file__))


@dataclass(frozen=True, slots=True)
class SourceLoc:
    """A file and a line in it."""

    file: str
    line: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"

    def to_json(self) -> dict[str, object]:
        return {"file": self.file, "line": self.line}


UNKNOWN_LOC = SourceLoc("<unknown>", 0)


def _is_internal(filename: str) -> bool:
    # asked for every frame above every constructor: an absolute name is decided once
    if os.path.isabs(filename):
        return _is_internal_absolute(filename)
    return _in_package(filename)  # relative: depends on the working folder


@functools.lru_cache(maxsize=4096)
def _is_internal_absolute(filename: str) -> bool:
    return _in_package(filename)


def _in_package(filename: str) -> bool:
    return os.path.dirname(os.path.abspath(filename)) == _PKG_DIR or filename.startswith("<frozen")


def is_internal(filename: str) -> bool:
    """Whether ``filename`` is part of ``frob_spec`` itself (not a spec)."""
    return _is_internal(filename)


_TOOL_DIRS = tuple(os.path.join(os.path.dirname(_PKG_DIR), pkg) + os.sep
                   for pkg in ("frob_spec", "checker", "runtime"))


_STDLIB_DIRS = tuple(sorted({os.path.abspath(p) + os.sep for k, p in sysconfig.get_paths().items()
                             if k in ("stdlib", "platstdlib")}))


def is_stdlib(filename: str) -> bool:
    """Whether ``filename`` is the standard library's (installed packages are not: a spec
    may be one)."""
    return filename.startswith(_STDLIB_DIRS) and f"{os.sep}site-packages{os.sep}" not in filename


def is_tool(filename: str) -> bool:
    """Whether ``filename`` is part of this tool (``frob_spec``, ``checker``, ``runtime``):
    code of the user's, a spec or a helper, is not."""
    return filename.startswith(_TOOL_DIRS) or filename.startswith("<frozen")


# While a task generator of frob_spec's own (``move``, ``turn``) runs, the spec
# line that asked for it is not on the stack: the evaluator resumed it. Nodes it
# builds are attributed to that line instead.
_ATTRIBUTION: list[SourceLoc] = []


class attribute_to:
    """Context manager: nodes built inside are attributed to ``loc``."""

    def __init__(self, loc: SourceLoc | None) -> None:
        self.loc = loc

    def __enter__(self) -> None:
        if self.loc is not None:
            _ATTRIBUTION.append(self.loc)

    def __exit__(self, *_: object) -> None:
        if self.loc is not None:
            _ATTRIBUTION.pop()


def caller_loc() -> SourceLoc:
    """The first stack frame outside ``frob_spec``: the spec line that called us.

    Walks frames directly (``sys._getframe``) rather than building a traceback,
    since every DSL constructor records its location.
    """
    if _ATTRIBUTION:
        return _ATTRIBUTION[-1]
    frame = sys._getframe(1)
    while frame is not None and _is_internal(frame.f_code.co_filename):
        frame = frame.f_back  # type: ignore[assignment]
    if frame is None:
        return UNKNOWN_LOC
    return SourceLoc(frame.f_code.co_filename, frame.f_lineno)
