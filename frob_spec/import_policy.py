"""Which spec files a data file may make the tools import.

Importing a spec file runs its Python code. A trace, a counterexample and a proofs
manifest name the spec file they belong to, but they are data: a file downloaded from a CI
run or sent by someone must not make ``crosscheck``, ``replay`` or ``verify-proofs``
execute code the user did not name. So a spec file named by a data file is imported only

* when the user gave it on the command line (``--spec FILE``), or
* when it lies inside the *project root*, the working folder the command runs in (after
  resolving ``..`` and symbolic links, so neither can lead out of it);

otherwise the command stops with an error (exit code 3) before anything is imported. Each
file imported because a data file named it is said on standard error (``note: importing
...``), so the user sees which code ran. Spec files and folders given on the command line
(``check``, ``run``, ...) are the user's own choice and are imported as given.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from frob_spec.errors import FrobError
from frob_spec.loader import SpecModule, load_path

__all__ = ["ImportRefused", "project_root", "may_import", "refuse_outside", "load_named_spec"]


class ImportRefused(FrobError):
    """A data file names a spec file outside the project root that the user did not give."""


def project_root() -> Path:
    """The folder whose spec files a data file may name: the working folder, resolved."""
    return Path.cwd().resolve()


def may_import(file: str | os.PathLike[str], root: Path | None = None) -> bool:
    """Whether a data file may make the tools import ``file``: it lies inside ``root``
    (default :func:`project_root`) once ``..`` and symbolic links are resolved.

    >>> may_import("/etc/x.py", Path("/srv/project")), may_import("a/b.py", Path.cwd())
    (False, True)
    """
    base = (root or project_root()).resolve()
    try:
        return Path(file).resolve().is_relative_to(base)
    except (OSError, RuntimeError, ValueError):  # a symlink loop, a NUL byte
        return False


def refuse_outside(file: str, named_by: str, option: str | None = "--spec") -> None:
    """Raise :class:`ImportRefused` unless :func:`may_import` allows ``file``."""
    if may_import(file):
        return
    instead = "" if option is None else f", or give the spec file with {option} FILE if you " \
        "trust it"
    raise ImportRefused(
        f"{named_by}: names the spec file {file}, which is outside the project folder "
        f"{project_root()}: it is not imported (a data file must not make frob-check run "
        "code you did not name)",
        hint=f"run frob-check in the project's folder{instead}")


def load_named_spec(file: str, named_by: str, *, given: str | None = None,
                    option: str | None = "--spec") -> SpecModule:
    """Import the spec file ``file`` that the data file ``named_by`` names (``given``: the
    one the user named with ``option`` instead, imported as given; ``option`` ``None``: the
    command has no such option).

    Raises
    ------
    ImportRefused
        ``file`` lies outside the project root and was not given by the user.
    FrobError
        The file is missing or does not load (as :func:`~frob_spec.loader.load_path`).
    """
    if given is not None:
        return load_path(Path(given))
    if not Path(file).is_file():
        raise FrobError(f"{named_by}: the spec file {file} it names is not there",
                        hint=None if option is None else f"give it with {option} FILE")
    refuse_outside(file, named_by, option)
    print(f"note: importing {file}, the spec file {named_by} names", file=sys.stderr)
    return load_path(Path(file))
