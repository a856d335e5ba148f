"""Helpers the command-line tests share: a trace edited record by record, and stderr without
the notes that name the spec files a command imports."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["edit_trace", "without_import_notes"]


def edit_trace(src: Path, dst: Path, change: Callable[[list[Any]], None]) -> Path:
    """``src``'s records, changed in place by ``change``, written to ``dst``."""
    records = [json.loads(line) for line in src.read_text().splitlines()]
    change(records)
    dst.write_text("".join(json.dumps(r) + "\n" for r in records))
    return dst


def without_import_notes(err: str) -> str:
    """``err`` without the "note: importing FILE" lines (they are not the error)."""
    return "".join(line for line in err.splitlines(keepends=True)
                   if not line.startswith("note: importing"))
