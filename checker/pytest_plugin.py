"""A pytest plugin: ``pytest --frob PATH`` checks spec modules, one test item per property.

Each spec module under the given paths becomes a collector, each of its specs a
collector, and each property (effector-conflict, deadlock and timelock freedom,
then the spec's declared properties) a test item with the id
``path::spec::property``. A module is checked once, when its first item runs, in
this process (certificates and counterexamples go to pytest's cache folder,
``.pytest_cache/d/frob-check``).

Outcomes:

* PROVEN passes; VIOLATED fails with the reason and the counterexample path;
  UNKNOWN is skipped with the reason, or fails with ``--frob-strict``.
* A module with ``EXPECTED = {(spec, property): verdict}`` is judged against it
  instead (the default, by the rule ``check --expected`` uses,
  :class:`checker.expected.Expected`): an item passes when its verdict is the
  recorded one, so the deliberately wrong examples pass by being refuted, and fails
  on any other verdict or when the property is not recorded. ``--frob-no-expected``
  ignores ``EXPECTED``. ``--frob-strict`` fails every UNKNOWN, also one that
  ``EXPECTED`` records: nothing shows such a property holds.

A ``*.py`` file is taken for a spec module when ``--frob`` is given, it imports
``frob_spec``, and it is none of: a test file (``python_files``), a
``conftest.py``, a ``_*.py`` helper, or a file of this project's own packages.
Without ``--frob`` the plugin collects nothing, so normal test runs are untouched.

The plugin is registered under the ``pytest11`` entry point ``frob``; without the
installed entry point, enable it with ``-p checker.pytest_plugin``.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest

if TYPE_CHECKING:  # the DSL and the checker load only when --frob collects a spec module:
    # an entry-point plugin is imported by every pytest run in the environment
    from checker.result import Result
    from frob_spec.loader import SpecModule
    from frob_spec.properties import Spec

__all__ = ["PropertyFailure", "SpecFile", "SpecTask", "PropertyItem", "property_names",
           "judge", "is_spec_file", "pytest_addoption", "pytest_configure",
           "pytest_collect_file"]

_OWN_PACKAGES = tuple(Path(__file__).resolve().parents[1] / p
                      for p in ("frob_spec", "checker", "runtime"))


class PropertyFailure(Exception):
    """A property item failed: the text is the whole report (no traceback is useful)."""


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("frob", "frob spec checking")
    group.addoption("--frob", action="store_true", default=False,
                    help="collect the properties of the frob spec modules under the given "
                         "paths as test items and check them")
    group.addoption("--frob-strict", action="store_true", default=False,
                    help="fail, rather than skip, a property whose verdict is UNKNOWN")
    group.addoption("--frob-no-expected", action="store_true", default=False,
                    help="ignore the modules' EXPECTED verdicts: only PROVEN passes")
    group.addoption("--frob-timeout", type=float, default=30.0, metavar="S",
                    help="seconds per solver call (default 30); a timeout is UNKNOWN")


def is_spec_file(path: Path, config: pytest.Config) -> bool:
    """Whether ``--frob`` takes ``path`` for a spec module (see the module docstring)."""
    from _pytest.python import path_matches_patterns  # the test-file globs, as pytest reads them

    if path.suffix != ".py" or path.name.startswith("_") or path.name == "conftest.py":
        return False
    if path_matches_patterns(path, config.getini("python_files")):
        return False
    resolved = path.resolve()
    if any(resolved.is_relative_to(p) for p in _OWN_PACKAGES):
        return False
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False
    return "import frob_spec" in text or "from frob_spec" in text


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> SpecFile | None:
    if not parent.config.getoption("frob") or not is_spec_file(file_path, parent.config):
        return None
    return SpecFile.from_parent(parent, path=file_path)  # type: ignore[no-any-return]


def property_names(spec: Spec) -> list[tuple[str, str, int]]:
    """``(property, kind, line)`` of every property ``check_spec`` reports for ``spec``, in
    its order: the three it always checks, then the declared ones."""
    from checker.check import checked_properties

    return [(name, kind, loc.line) for name, kind, loc in checked_properties(spec)]


def judge(result: Result | None, expected: str | None, use_expected: bool,
          strict: bool) -> tuple[str, str]:
    """``("passed" | "failed" | "skipped", why)`` for one property's result.

    ``expected`` is the module's recorded verdict for it (``None``: not recorded);
    ``use_expected`` says whether the module has ``EXPECTED`` and it is to be used.

    >>> from checker.result import Result
    >>> r = Result("m", "t", "no deadlock", "deadlock", "VIOLATED", "stuck", 0.0, {})
    >>> judge(r, "VIOLATED", True, False)[0], judge(r, None, False, False)[0]
    ('passed', 'failed')
    """
    from checker.expected import Expected

    if result is None:
        return "failed", "the checker returned no verdict for this property"
    key = (result.spec, result.task, result.property)
    records = Expected({key: expected} if expected is not None else {},
                       frozenset({result.spec}) if use_expected else frozenset())
    j = records.judge(result)
    if strict and result.verdict == "UNKNOWN":
        return "failed", j.why + (" (--frob-strict fails an UNKNOWN, recorded or not)"
                                  if j.as_recorded else "")
    return {"passed": "passed", "unknown": "skipped"}.get(j.outcome, "failed"), j.why


class SpecFile(pytest.File):
    """A spec module: loaded at collection, checked once when its first item runs."""

    module: SpecModule
    _results: dict[tuple[str, str], Result] | None = None
    _errors: dict[str, Result] | None = None  # a spec error, by spec: its items fail with it

    def collect(self) -> Iterator[SpecTask]:
        from frob_spec.errors import FrobError
        from frob_spec.loader import load_path

        try:
            self.module = load_path(self.path)
        except FrobError as e:  # shown as the message alone, like the CLI's error:
            raise self.CollectError(f"error: {e.render()}") from e
        for s in self.module.specs:
            yield SpecTask.from_parent(self, name=s.name, spec=s)

    def results(self) -> dict[tuple[str, str], Result]:
        """Every result of the module by ``(spec, property)``, checking it the first time."""
        if self._results is None:
            from checker.batch import check_modules
            from checker.check import CheckOptions

            opts = CheckOptions(timeout=self.config.getoption("frob_timeout"),
                                out=_out_dir(self.config))
            got = check_modules([self.module], opts, jobs=1, cache=None)
            self._errors = {c.task: c.error for c in got if c.error is not None}
            self._results = {(r.task, r.property): r for c in got for r in c.results
                             if c.error is None}
            collected = {(s.name, p) for s in self.module.specs for p, _, _ in property_names(s)}
            extra = sorted(set(self._results) - collected)
            if extra:  # a verdict no item reports must not go unseen
                self.warn(pytest.PytestWarning(
                    f"{self.path}: results without a test item: {extra}"))
        return self._results

    def error(self, task: str) -> Result | None:
        """The spec error of ``task``, if it could not be checked."""
        self.results()
        assert self._errors is not None
        return self._errors.get(task)


def _out_dir(config: pytest.Config) -> Path:
    cache = getattr(config, "cache", None)
    if cache is not None:
        return Path(cache.mkdir("frob-check"))
    return Path(tempfile.mkdtemp(prefix="frob-check-"))  # the cache plugin is off (-p no:...)


class SpecTask(pytest.Collector):
    """One spec of a module; its items are the properties."""

    def __init__(self, *, spec: Spec, **kw: Any) -> None:
        super().__init__(**kw)
        self.spec = spec

    def collect(self) -> Iterator[PropertyItem]:
        for name, kind, line in property_names(self.spec):
            yield PropertyItem.from_parent(self, name=name, kind=kind, line=line)


class PropertyItem(pytest.Item):
    """One property of one spec: passes, fails or skips on its verdict."""

    def __init__(self, *, kind: str, line: int, **kw: Any) -> None:
        super().__init__(**kw)
        self.kind, self.line = kind, line
        self.add_marker(pytest.mark.frob)
        self.result: Result | None = None

    @property
    def spec_file(self) -> SpecFile:
        assert isinstance(self.parent, SpecTask) and isinstance(self.parent.parent, SpecFile)
        return self.parent.parent

    def runtest(self) -> None:
        f = self.spec_file
        task = self.parent.name if self.parent is not None else ""
        err = f.error(task)
        if err is not None:  # not a verdict: the spec is wrong, and every item says so
            hint = f"\n  hint: {err.details['hint']}" if err.details.get("hint") else ""
            raise PropertyFailure(f"spec error: {err.source['file']}:{err.source['line']}: "
                                  f"{err.reason}{hint}")
        self.result = f.results().get((task, self.name))
        use = bool(f.module.expected) and not self.config.getoption("frob_no_expected")
        outcome, why = judge(self.result, f.module.expected.get((task, self.name)), use,
                             self.config.getoption("frob_strict"))
        if outcome == "skipped":
            pytest.skip(why)
        if outcome == "failed":
            raise PropertyFailure(self._report(why))

    def _report(self, why: str) -> str:
        lines = [why, f"  {self.kind} property of spec {self.parent.name if self.parent else ''}"
                      f" at {self.path}:{self.line}"]
        r = self.result
        if r is not None:
            if r.counterexample:
                lines.append(f"  counterexample: {r.counterexample}")
            for ev, ticks in sorted(r.details.get("events", {}).items()):
                lines.append(f"  event {ev} at tick(s) {', '.join(map(str, ticks))}")
            if r.certificate:
                lines.append(f"  certificate: {r.certificate}")
        return "\n".join(lines)

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException],
                     style: Any = None) -> Any:
        if isinstance(excinfo.value, PropertyFailure):
            return str(excinfo.value)
        return super().repr_failure(excinfo, style=style)

    def reportinfo(self) -> tuple[Path, int, str]:
        task = self.parent.name if self.parent is not None else ""
        return self.path, max(self.line - 1, 0), f"{task}::{self.name}"


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "frob: a property of a frob spec, checked by frob-check")
