"""``-`` as a file name: standard output for what is written, standard input for what is
read.

Every option that names a file the tools write (``check --json/--sarif/--junit``,
``crosscheck --json``, ``fuzz --json``, ``run --trace/--plot/--timeline``) takes ``-`` for
standard output, and every file they read as a trace (``crosscheck TRACE``, ``replay
CEX``) takes ``-`` for standard input; it is never a file named ``-``. Options that name a
folder refuse ``-`` (:func:`refuse_folder`). While a command writes a file to standard
output, what it prints for people goes to standard error (:func:`people_to_stderr`), so
the output stays a clean JSON, XML, trace or PNG; two outputs to ``-`` in one command are
refused (:func:`stdout_option`).
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import IO, Any

from frob_spec.atomic import write_atomically
from frob_spec.errors import FrobError

__all__ = ["STDIO", "STDIN_NAME", "is_stdio", "stdout_option", "people_to_stderr",
           "write_output", "output_path", "open_input", "shown_name", "refuse_folder"]

STDIO = "-"
STDIN_NAME = "<stdin>"
"""How standard input is named in messages (``<stdin>:3: ...``)."""

# the real standard output while people's text is sent to standard error
_MACHINE: list[IO[str]] = []


def is_stdio(name: str | os.PathLike[str] | None) -> bool:
    """Whether ``name`` is ``-`` (standard input or output)."""
    return name is not None and os.fspath(name) == STDIO


def stdout_option(options: Mapping[str, str | os.PathLike[str] | None]) -> str | None:
    """The option (of ``{option: value}``) that writes to standard output, if any.

    Raises
    ------
    FrobError
        Two options write to ``-``.

    >>> stdout_option({"--json": "-", "--sarif": "x.sarif", "--junit": None})
    '--json'
    """
    taken = [k for k, v in options.items() if is_stdio(v)]
    if len(taken) > 1:
        raise FrobError(f"{' and '.join(taken)} both write to - (standard output)",
                        hint="send at most one of them to -, the others to files")
    return taken[0] if taken else None


@contextlib.contextmanager
def people_to_stderr(active: bool = True) -> Iterator[None]:
    """Inside, ``print`` (and rich) write to standard error and :func:`write_output` of
    ``-`` to the real standard output (nothing changes unless ``active``)."""
    if not active:
        yield
        return
    _MACHINE.append(sys.stdout)
    try:
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        _MACHINE.pop()


def _stdout() -> IO[str]:
    return _MACHINE[-1] if _MACHINE else sys.stdout


def write_output(name: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` to the file ``name`` atomically, or to standard output for ``-``."""
    if not is_stdio(name):
        write_atomically(name, data)
        return
    out = _stdout()
    if isinstance(data, bytes):
        out.flush()
        buffer = getattr(out, "buffer", None)
        if buffer is None:  # a text-only stream (a test's capture): bytes as Latin-1
            out.write(data.decode("latin-1"))
        else:
            buffer.write(data)
            buffer.flush()
    else:
        out.write(data)
    out.flush()


@contextlib.contextmanager
def output_path(name: str | None, suffix: str = "") -> Iterator[str | None]:
    """A path to write the output ``name`` to: ``name`` itself, or for ``-`` a temporary
    file whose bytes go to standard output when the block ends without an error (for the
    writers that want a path: traces, pictures)."""
    if not is_stdio(name):
        yield name
        return
    with tempfile.TemporaryDirectory(prefix="frob-stdout-") as tmp:
        path = str(Path(tmp) / f"output{suffix}")
        yield path
        if os.path.exists(path):
            write_output(STDIO, Path(path).read_bytes())


def open_input(name: str) -> IO[bytes]:
    """The file ``name`` opened for reading in binary, or standard input for ``-``."""
    if is_stdio(name):
        stdin: Any = sys.stdin
        raw = stdin.buffer.read() if hasattr(stdin, "buffer") else stdin.read().encode()
        return io.BytesIO(raw)
    return open(name, "rb")


def shown_name(name: str) -> str:
    """``name`` as messages show it: ``<stdin>`` for ``-``."""
    return STDIN_NAME if is_stdio(name) else name


def refuse_folder(option: str, value: str | os.PathLike[str] | None) -> None:
    """Refuse ``-`` for an option that names a folder (it would make a folder named ``-``).

    Raises
    ------
    FrobError
        ``value`` is ``-``.
    """
    if is_stdio(value):
        raise FrobError(f"{option} names a folder; - (standard output) cannot be one",
                        hint=f"give {option} a folder")
