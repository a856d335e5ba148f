"""Writing a file so that it appears whole or not at all.

Every file the project writes for people or tools (reports, certificates, pictures'
companions, players, scenarios) goes through :func:`write_atomically`: a reader never
sees half a file, and a crash or Ctrl-C leaves the old one (or nothing) in place.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

__all__ = ["write_atomically"]


def write_atomically(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8, or bytes) to ``path`` through a temporary file in the
    same folder, made readable like any other file (``mkstemp`` makes it private), then
    renamed into place."""
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    try:
        fd, tmp = tempfile.mkstemp(dir=final.parent, prefix=f".{final.name}.", suffix=".part")
    except OSError as e:
        raise _named(e, final) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, final)
    except BaseException as e:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise _named(e, final) from None
        raise


def _named(e: OSError, final: Path) -> OSError:
    """``e`` about the file the caller asked for, not the temporary one next to it, which
    the user never named."""
    return type(e)(e.errno, e.strerror, str(final))
