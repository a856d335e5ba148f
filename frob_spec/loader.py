"""Loading spec modules from files and folders, the way pytest loads test files.

A spec module is a Python file; its module-level :class:`~frob_spec.properties.Spec`
objects are the specs. Folders are searched recursively for ``*.py`` files
(skipping ``_*.py`` and hidden folders). A file that fails to import is
reported with the file and line where it failed, and so is one whose import
does not end (:data:`frob_spec.limits.IMPORT_SECONDS`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.util
import os
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path

from frob_spec import limits
from frob_spec.errors import FrobError, SpecError
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.properties import Spec
from frob_spec.source import SourceLoc

__all__ = ["SpecModule", "load_path", "load_paths", "spec_files"]


@dataclass(frozen=True)
class SpecModule:
    """A loaded spec file and the specs it declares, in source order."""

    path: Path
    name: str
    specs: tuple[Spec, ...]
    doc: str
    expected: dict[tuple[str, str], str] = dataclasses.field(default_factory=dict)


def spec_files(path: str | os.PathLike[str]) -> list[Path]:
    """The spec files at ``path`` (a file, or every ``*.py`` below a folder)."""
    p = Path(path)
    if not p.exists():
        raise SpecError(f"no such file or folder: {p}", None,
                        "give a spec file (.py) or a folder that contains spec files")
    if p.is_file():
        if p.suffix != ".py":
            raise SpecError(f"not a Python spec file: {p}", None, "spec files end in .py")
        return [p]
    out: list[Path] = []
    for root, dirs, files in os.walk(p):
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "_")))
        out.extend(Path(root, f) for f in sorted(files)
                   if f.endswith(".py") and not f.startswith("_"))
    return out


def display_name(path: Path) -> str:
    """The dotted name people read: the path relative to the working folder."""
    try:
        rel = path.resolve().relative_to(Path.cwd().resolve())
    except ValueError:
        rel = Path(path.name)
    return ".".join(rel.with_suffix("").parts)


def _module_name(path: Path) -> str:
    digest = hashlib.sha256(str(path.resolve()).encode()).hexdigest()[:10]
    return f"frob_specs.{path.stem}_{digest}"


def _where(path: Path, exc: BaseException) -> SourceLoc:
    if isinstance(exc, SyntaxError) and exc.lineno is not None:
        return SourceLoc(str(path), exc.lineno)
    resolved = str(path.resolve())
    line = 0
    for fs in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(fs.filename) == resolved:
            line = fs.lineno or 0
    return SourceLoc(str(path), line)


def load_path(path: Path, *, timeout: float | None = None) -> SpecModule:
    """Import one spec file and collect its specs.

    The import runs in this process (specs are Python values, which do not cross to
    another) under :func:`frob_spec.limits.time_limit`: a module that does not finish
    importing within ``timeout`` seconds (``None``: :data:`frob_spec.limits.IMPORT_SECONDS`;
    ``math.inf``: no limit) is a :class:`~frob_spec.limits.StageTimeout` naming the line
    it was running.
    """
    if timeout is None:
        timeout = limits.IMPORT_SECONDS
    name = _module_name(path)
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise SpecError(f"cannot load {path} as a Python module", SourceLoc(str(path), 0))
    module = importlib.util.module_from_spec(spec)
    module.__dict__["__spec_file__"] = str(path)
    sys.modules[name] = module
    folder = str(path.parent.resolve())
    added = folder not in sys.path
    if added:
        sys.path.insert(0, folder)  # let a spec import its sibling helper modules
    try:
        with time_limit(timeout, stage=f"importing {path}"):
            spec.loader.exec_module(module)
    except StageTimeout as e:
        sys.modules.pop(name, None)
        file, line = e.where or (str(path), 0)
        raise StageTimeout(e.stage, e.seconds, SourceLoc(file, line),
                           "a spec module must import quickly: look for a loop at module "
                           "level (or in a function it calls) that does not end",
                           e.where) from None
    except FrobError:
        sys.modules.pop(name, None)
        raise
    except Exception as e:
        sys.modules.pop(name, None)
        raise SpecError(f"loading the spec failed: {type(e).__name__}: {e}", _where(path, e),
                        "fix the error above; the spec file must import without errors") from e
    finally:
        if added:
            sys.path.remove(folder)
    shown = display_name(path)
    specs = [dataclasses.replace(v, module=shown) for v in vars(module).values()
             if isinstance(v, Spec)]
    specs.sort(key=lambda s: s.loc.line)
    seen: dict[str, Spec] = {}
    for s in specs:
        if s.name in seen:
            raise SpecError(f"two specs in {path.name} are named {s.name!r}", s.loc,
                            "give each spec its own name=")
        seen[s.name] = s
    expected = _expected(vars(module).get("EXPECTED", {}), path)
    return SpecModule(path, shown, tuple(specs), (module.__doc__ or "").strip(), expected)


def _expected(raw: object, path: Path) -> dict[tuple[str, str], str]:
    """A module's recorded verdicts: ``EXPECTED = {(spec, property): verdict}``."""
    where = SourceLoc(str(path), 0)
    if not isinstance(raw, dict):
        raise SpecError("EXPECTED must be a dict {(spec name, property): verdict}", where)
    out = {}
    for k, v in raw.items():
        if not (isinstance(k, tuple) and len(k) == 2 and all(isinstance(x, str) for x in k)) \
                or v not in ("PROVEN", "VIOLATED", "UNKNOWN"):
            raise SpecError(f"bad EXPECTED entry {k!r}: {v!r}", where,
                            "write (spec name, property name): 'PROVEN' | 'VIOLATED' | 'UNKNOWN'")
        out[k] = v
    return out


def load_paths(paths: list[str], *, timeout: float | None = None) -> list[SpecModule]:
    """Load every spec file under ``paths``, in order (each import within ``timeout``)."""
    out = []
    for p in paths:
        for f in spec_files(p):
            out.append(load_path(f, timeout=timeout))
    return out
