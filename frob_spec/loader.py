"""Loading spec modules from files and folders, the way pytest loads test files.

A spec module is a Python file; its module-level :class:`~frob_spec.properties.Spec`
objects are the specs. Folders are searched recursively for ``*.py`` files
(skipping ``_*.py`` and hidden folders). A file that fails to import is
reported with the file and line where it failed, and so is one whose import
does not end (:data:`frob_spec.limits.IMPORT_SECONDS`).

Finding a spec by name is here too, for every command: :func:`find_spec` (a name in a
loaded module), :func:`split_target` and :func:`load_target` (``FILE.py[:NAME]``, the
file loaded once).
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
from frob_spec.binding import bound_specs
from frob_spec.errors import FrobError, SpecError
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.properties import Spec
from frob_spec.source import SourceLoc

__all__ = ["SpecModule", "LoadFailure", "load_path", "load_paths", "load_each", "spec_files",
           "display_name", "split_target", "find_spec", "load_target"]


@dataclass(frozen=True)
class SpecModule:
    """A loaded spec file and the specs it declares, in source order."""

    path: Path
    name: str
    specs: tuple[Spec, ...]
    doc: str
    expected: dict[tuple[str, str], str] = dataclasses.field(default_factory=dict)


@dataclass(frozen=True)
class LoadFailure:
    """A spec file that could not be imported, and why (see :func:`load_each`)."""

    path: Path
    name: str
    error: FrobError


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
    specs = [dataclasses.replace(v, module=shown) for v in bound_specs(vars(module), path)]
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
    """Load every spec file under ``paths``, in order (each import within ``timeout``); the
    first that fails to load raises."""
    out = []
    for p in paths:
        for f in spec_files(p):
            out.append(load_path(f, timeout=timeout))
    return out


def load_each(paths: list[str]) -> list[SpecModule | LoadFailure]:
    """Every spec file under ``paths``, in order, loaded, or the reason it could not be (so
    one broken file does not hide the others' results). A path that does not exist is
    still raised: that is a usage error, not a broken spec."""
    out: list[SpecModule | LoadFailure] = []
    for p in paths:
        for f in spec_files(p):
            try:
                out.append(load_path(f))
            except FrobError as e:
                out.append(LoadFailure(f, display_name(f), e))
    return out


def split_target(target: str) -> tuple[str, str | None]:
    """``FILE[:NAME]`` as ``(FILE, NAME)``, ``NAME`` ``None`` when not given. A path that
    exists as written is taken whole (a file name may hold a colon).

    >>> split_target("examples/fsa.py:find_object"), split_target("examples/fsa.py")
    (('examples/fsa.py', 'find_object'), ('examples/fsa.py', None))
    """
    if not os.path.exists(target) and ":" in target:
        path, _, name = target.rpartition(":")
        return path, name or None
    return target, None


def find_spec(module: SpecModule, name: str | None) -> Spec:
    """The spec called ``name`` in ``module`` (``None``: its only spec).

    Raises
    ------
    SpecError
        No spec of that name (or, without a name, not exactly one spec); the hint lists
        the specs there.
    """
    listing = ", ".join(s.name for s in module.specs) or "none"
    if name is None:
        if len(module.specs) == 1:
            return module.specs[0]
        raise SpecError(f"{module.path} declares {len(module.specs)} specs; say which one", None,
                        f"write {module.path}:NAME; its specs: {listing}")
    for s in module.specs:
        if s.name == name:
            return s
    raise SpecError(f"{module.path} has no spec named {name!r}", None, f"its specs: {listing}")


def load_target(target: str) -> tuple[SpecModule, Spec]:
    """The spec file and the spec ``FILE.py[:NAME]`` names, the file imported once."""
    path, name = split_target(target)
    if not path:
        raise SpecError(f"no spec file in {target!r}", None,
                        "write SPEC:TASK, e.g. examples/colbert_patrol.py:patrol")
    p = Path(path)
    if p.is_dir():
        raise SpecError(f"{p} is a folder, not a spec file", None,
                        "write SPEC:TASK with a .py file, e.g. examples/colbert_patrol.py:patrol")
    module = load_path(spec_files(p)[0])  # spec_files: it exists and is a .py file
    return module, find_spec(module, name)
