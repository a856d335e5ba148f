"""Writing a file so that it appears whole or not at all.

Every file the project writes for people or tools (reports, certificates, pictures'
companions, players, scenarios, traces) goes through a temporary file in its folder,
renamed into place when complete (:func:`write_atomically`, or :func:`temporary_for` for
a writer that streams): a reader never sees half a file, and a crash or Ctrl-C leaves
the old one (or nothing) in place.

A process killed mid-write (``kill -9``, a power cut) cannot remove its temporary file,
so each is named to be recognised, ``.NAME.XXXXXXXX.frob-part``, and the first write
into a folder in a process removes the ones there older than :data:`STALE_SECONDS`
(:func:`clear_stale`): no live writer's file is that old, since a streaming writer
touches its file every tick. An error is reported by the name of the file that was
to be written, never by the temporary one's.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
import time
from pathlib import Path

__all__ = ["PART_SUFFIX", "STALE_SECONDS", "write_atomically", "temporary_for", "is_part",
           "clear_stale"]

PART_SUFFIX = ".frob-part"
"""How a temporary file of this tool ends."""

STALE_SECONDS = 3600.0
"""A temporary file not written to for an hour is left over from a writer that was killed:
a write of a whole file takes milliseconds, and a streaming writer (a trace) adds to its
file every tick."""

# ours: the current name, and the one before it (``.NAME.XXXXXXXX.part``, mkstemp's eight
# random characters), still left in folders written before
_PART = re.compile(r"^\..+\.[a-z0-9_]{8}(?:\.frob-part|\.part)$")
_CLEARED: set[str] = set()  # folders this process has cleared already


def is_part(name: str) -> bool:
    """Whether ``name`` (a file's name, not a path) is one of this tool's temporary files.

    >>> is_part(".report.json.k2j4_x9a.frob-part"), is_part("report.json.part")
    (True, False)
    """
    return _PART.match(name) is not None


def clear_stale(folder: str | os.PathLike[str], older_than: float = STALE_SECONDS) -> list[Path]:
    """Remove this tool's temporary files in ``folder`` not modified for ``older_than``
    seconds; returns the ones removed. Errors (a file gone meanwhile, no permission) are
    ignored: clearing is housekeeping, never a reason for a write to fail."""
    removed: list[Path] = []
    limit = time.time() - older_than
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        if not is_part(entry.name):
            continue
        try:
            if entry.is_file(follow_symlinks=False) and entry.stat().st_mtime < limit:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            continue
    return removed


def temporary_for(path: str | os.PathLike[str]) -> tuple[int, str]:
    """A new temporary file for ``path``, in its folder (made if missing): ``(fd, name)``,
    open for writing and readable like any other file (``mkstemp`` makes it private). The
    folder's stale temporary files are cleared first, once per process.

    Raises
    ------
    OSError
        Naming ``path`` (not the temporary file) when the folder cannot be made or
        written to.
    """
    final = Path(path)
    folder = final.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        key = os.path.abspath(folder)
        if key not in _CLEARED:
            _CLEARED.add(key)
            clear_stale(folder)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{final.name}.", suffix=PART_SUFFIX)
        os.fchmod(fd, 0o644)
    except OSError as e:
        raise _as_final(e, final) from None
    return fd, tmp


def write_atomically(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8, or bytes) to ``path`` through a temporary file in the
    same folder (:func:`temporary_for`), then renamed into place.

    Raises
    ------
    OSError
        Naming ``path`` when it cannot be written; ``path`` is left as it was.
    """
    final = Path(path)
    fd, tmp = temporary_for(final)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, final)
    except BaseException as e:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise _as_final(e, final) from None
        raise


def _as_final(e: OSError, final: Path) -> OSError:
    """``e`` told of the file that was to be written (a full disk, a read-only folder, a
    folder where the file should be)."""
    if e.errno is None or (e.filename is not None and Path(str(e.filename)) == final.parent):
        return e  # the folder itself cannot be made: its name is the one to fix
    return type(e)(e.errno, e.strerror, str(final))
