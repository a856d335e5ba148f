"""Source locations: which line of which spec file a construct was written on."""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

__all__ = ["SourceLoc", "caller_loc", "UNKNOWN_LOC"]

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
    return os.path.dirname(os.path.abspath(filename)) == _PKG_DIR or filename.startswith("<frozen")


def caller_loc() -> SourceLoc:
    """The first stack frame outside ``frob_spec``: the spec line that called us.

    Walks frames directly (``sys._getframe``) rather than building a traceback,
    since every DSL constructor records its location.
    """
    frame = sys._getframe(1)
    while frame is not None and _is_internal(frame.f_code.co_filename):
        frame = frame.f_back  # type: ignore[assignment]
    if frame is None:
        return UNKNOWN_LOC
    return SourceLoc(frame.f_code.co_filename, frame.f_lineno)
