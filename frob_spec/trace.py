"""The trace format: what a run of a task did, tick by tick, as JSON Lines.

A trace file holds one JSON object per line:

* first a ``header`` record: the format name and version, the task that was run
  (module, name, file and line), its parameters, the hash of the spec, the tick
  period ``dt``, the robot (name, sensors, effectors) and the version of the tool;
  a run in a simulated world adds, optionally, the ``world`` and ``scenario``
  files it ran with and the ``seed``;
* then one ``tick`` record per tick, with consecutive tick numbers: the inputs
  read, the outputs written, the events, the active tasks, the effector
  conflicts, and the status (``running``, ``done`` or ``failed``) and result;
  optionally ``world``, the simulated plant's physical state at the tick
  (the robot's ``pose``, speeds, sonar hits, objects);
* last an ``end`` record: how many ticks there were, the final status (``done``,
  ``failed`` or ``stopped``), the result and why the run ended. Its presence
  marks the trace complete; a trace without it was cut short.

The schema of each line is ``frob_spec/schemas/trace-v1.schema.json`` (JSON
Schema draft 2020-12, see :func:`load_schema`). :class:`TraceWriter` writes a
trace atomically, and byte for byte the same for the same records;
:func:`read_trace` and :func:`iter_trace` read one back, checking every line.

>>> import os, tempfile
>>> header = {
...     "spec": {"module": "examples.patrol", "task": "patrol", "file": "patrol.py", "line": 3},
...     "parameters": {"laps": 2}, "spec_hash": "0" * 64, "dt": 0.05,
...     "robot": {"name": "diffbot", "sensors": ["bump"], "effectors": ["wheels"]},
...     "tool_version": "0.1.0",
... }
>>> tick = {"tick": 0, "time": 0.0, "inputs": {"bump": False}, "outputs": {"wheels": (1.0, 1.0)},
...         "events": {}, "active": [], "conflicts": [], "status": "running", "result": None}
>>> with tempfile.TemporaryDirectory() as folder:
...     path = os.path.join(folder, "run.jsonl")
...     with TraceWriter(path, header) as writer:
...         writer.write_tick(tick)
...         writer.close("stopped", None, "time limit")
...     trace = read_trace(path)
>>> trace.header["version"], len(trace.ticks), trace.end["status"]
(1, 1, 'stopped')
>>> trace.ticks[0]["outputs"]
{'wheels': [1.0, 1.0]}
"""

from __future__ import annotations

import contextlib
import dataclasses
import enum
import functools
import importlib.resources
import json
import math
import os
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from types import TracebackType
from typing import IO, Any, TypeAlias

from frob_spec.atomic import temporary_for
from frob_spec.errors import TraceError
from frob_spec.limits import MAX_JSON_DEPTH, dt_problem
from frob_spec.source import SourceLoc
from frob_spec.stdio import open_input, shown_name

__all__ = [
    "END_STATUSES",
    "FORMAT_NAME",
    "TICK_STATUSES",
    "TRACE_VERSION",
    "JsonValue",
    "Trace",
    "TraceWriter",
    "check_nesting",
    "iter_trace",
    "load_json",
    "load_toml",
    "no_duplicate_keys",
    "finite_float",
    "load_schema",
    "read_trace",
    "to_json_value",
]

TRACE_VERSION = 1
"""The version of the trace format this module writes and reads."""

FORMAT_NAME = "frob-trace"
"""The value of the header's ``format`` field."""

TICK_STATUSES = frozenset({"running", "done", "failed"})
"""The statuses a tick record may have."""

END_STATUSES = frozenset({"done", "failed", "stopped"})
"""The statuses an end record may have."""

JsonValue: TypeAlias = "bool | int | float | str | list[JsonValue] | dict[str, JsonValue] | None"
"""A value that JSON represents exactly."""

_SCHEMA_FILE = "trace-v1.schema.json"
_DUMP_OPTIONS: dict[str, Any] = {
    "sort_keys": True,
    "allow_nan": False,
    "separators": (",", ":"),
    "ensure_ascii": True,
}
_HEADER_KEYS = frozenset(
    {"type", "format", "version", "spec", "parameters", "spec_hash", "dt", "robot", "tool_version"}
)
# optional: what a physics run adds (the world and scenario files, the seed)
_HEADER_OPTIONAL = frozenset({"world", "scenario", "seed", "counterexample"})
_TICK_KEYS = frozenset(
    {
        "type",
        "tick",
        "time",
        "inputs",
        "outputs",
        "events",
        "active",
        "conflicts",
        "status",
        "result",
    }
)
# optional: the plant's physical state when the tick's inputs were read (a physics run), and
# the always / never monitors broken on the tick (only when some are)
_TICK_OPTIONAL = frozenset({"world", "violations"})
_END_KEYS = frozenset({"type", "ticks", "status", "result", "reason"})
_ACTIVE_KEYS = frozenset({"path", "task", "file", "line", "branch"})
_ACTIVE_OPTIONAL = frozenset({"since"})  # the tick the task started (traces since 0.1.0)
_CONFLICT_KEYS = frozenset({"effector", "writers", "chosen"})
_PLAIN = frozenset({str, int, bool, type(None)})


# ---------------------------------------------------------------------------
# Schema


def load_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of one line of a version-1 trace.

    Returns
    -------
    dict
        The schema, freshly parsed: the caller may change it.

    Examples
    --------
    >>> load_schema()["$defs"]["header"]["properties"]["version"]
    {'const': 1}
    """
    resource = importlib.resources.files(__package__ or "frob_spec") / "schemas" / _SCHEMA_FILE
    schema: dict[str, Any] = json.loads(resource.read_text(encoding="utf-8"))
    return schema


@functools.cache
def _validators() -> dict[str | None, Any]:
    """Compiled validators: one per record type (faster than the whole schema's
    ``if``/``then`` chain), and the whole schema under ``None`` for anything else."""
    import jsonschema

    schema = load_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    validators: dict[str | None, Any] = {None: jsonschema.Draft202012Validator(schema)}
    for kind in ("header", "tick", "end"):
        sub = {
            "$schema": schema["$schema"],
            "$id": schema["$id"],
            "$ref": f"#/$defs/{kind}",
            "$defs": schema["$defs"],
        }
        validators[kind] = jsonschema.Draft202012Validator(sub)
    return validators


@functools.cache
def _fast_validators() -> dict[str | None, Any]:
    """The same validators compiled by ``jsonschema_rs``: a tick record is checked in about
    a microsecond instead of some hundreds (a trace of an hour has 360,000 of them)."""
    import jsonschema_rs

    schema = load_schema()
    fast: dict[str | None, Any] = {None: jsonschema_rs.validator_for(schema)}
    for kind in ("header", "tick", "end"):
        fast[kind] = jsonschema_rs.validator_for({
            "$schema": schema["$schema"], "$id": schema["$id"], "$ref": f"#/$defs/{kind}",
            "$defs": schema["$defs"]})
    return fast


def _fast_pass(key: str | None, record: dict[str, Any]) -> bool:
    """Whether the fast validator passes ``record``; a value it cannot take (an int past
    64 bits) is left to the reference."""
    try:
        return bool(_fast_validators()[key].is_valid(record))
    except (ValueError, TypeError, OverflowError):
        return False


def _schema_problem(record: dict[str, Any]) -> str | None:
    """What is wrong with ``record`` according to the schema, or ``None``. The fast
    validator passes the valid records; one it does not pass is judged (and its error
    worded) by ``jsonschema``, the reference."""
    import jsonschema.exceptions

    kind = record.get("type")
    key = kind if kind in ("header", "tick", "end") else None
    if _fast_pass(key, record):
        return None
    validator = _validators()[key]
    if validator.is_valid(record):
        return None
    error = jsonschema.exceptions.best_match(validator.iter_errors(record))
    return f"schema violation at {error.json_path}: {error.message}"


# ---------------------------------------------------------------------------
# Values


class _Unconvertible(Exception):
    """Raised deep inside the conversion; the path is filled in on the way out."""

    def __init__(self, value: object, why: str) -> None:
        super().__init__(why)
        self.value = value
        self.why = why
        self.path: list[str] = []


def _convert(x: Any) -> JsonValue:
    t = type(x)
    if t in _PLAIN:
        return x
    if t is float:
        if math.isfinite(x):
            return x
        raise _Unconvertible(x, "NaN and infinite numbers have no JSON form")
    if t is dict:
        return _convert_dict(x)
    if t is list or t is tuple:
        return _convert_list(x)
    if isinstance(x, enum.Enum):
        return x.name
    # Subclasses of the plain types (enums are handled above): their plain value.
    if isinstance(x, int):
        return int(x)
    if isinstance(x, str):
        return str.__str__(x)
    if isinstance(x, float):
        return _convert(float(x))
    if isinstance(x, Mapping) and not hasattr(x, "to_json"):
        return _convert_dict(x)
    if isinstance(x, list | tuple):
        return _convert_list(x)
    to_json = getattr(x, "to_json", None)
    if callable(to_json):
        return _convert(to_json())
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        out: dict[str, JsonValue] = {}
        for field in dataclasses.fields(x):
            try:
                out[field.name] = _convert(getattr(x, field.name))
            except _Unconvertible as e:
                e.path.append(f".{field.name}")
                raise
        return out
    raise _Unconvertible(x, "it has no JSON form (give its class a to_json() method)")


def _convert_dict(x: Mapping[Any, Any]) -> dict[str, JsonValue]:
    out: dict[str, JsonValue] = {}
    for k, v in x.items():
        if type(k) is not str:
            if isinstance(k, int) and not isinstance(k, bool | enum.Enum):
                k = str(int(k))  # as JSON writes it: a task's result {box id: count}
                if k in x or k in out:
                    raise _Unconvertible(x, f"its keys {int(k)!r} and {k!r} would be one")
            elif isinstance(k, enum.Enum) or not isinstance(k, str):
                raise _Unconvertible(x, f"its key {k!r} is a {_type_name(k)}, not a str "
                                        "or an int")
            else:
                k = str.__str__(k)
        try:
            out[k] = v if type(v) in _PLAIN else _convert(v)
        except _Unconvertible as e:
            e.path.append(f"[{k!r}]")
            raise
    return out


def _convert_list(x: list[Any] | tuple[Any, ...]) -> list[JsonValue]:
    out: list[JsonValue] = []
    append = out.append
    for i, v in enumerate(x):
        try:
            append(v if type(v) in _PLAIN else _convert(v))
        except _Unconvertible as e:
            e.path.append(f"[{i}]")
            raise
    return out


def _type_name(x: object) -> str:
    t = type(x)
    return t.__qualname__ if t.__module__ == "builtins" else f"{t.__module__}.{t.__qualname__}"


def _short_repr(x: object, limit: int = 80) -> str:
    try:
        text = repr(x)
    except Exception:
        text = f"<{_type_name(x)} object>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def to_json_value(x: object) -> JsonValue:
    """Convert a value to JSON-safe data, the same way every time.

    Parameters
    ----------
    x:
        The value: ``None``, a bool, int, str or finite float (kept as they are;
        subclasses become the plain type); a tuple or list (a list of the
        converted items); a dict or other mapping with str or int keys (a dict of
        the converted values, int keys written in decimal as JSON does, refused if
        that makes two keys one; the keys are sorted when the trace is written); an
        ``enum.Enum`` member (its name); an object with a ``to_json()`` method
        (what that returns, converted); a dataclass instance (a dict of its
        fields, converted).

    Returns
    -------
    JsonValue
        A value made only of ``None``, bool, int, finite float, str, list and
        dict with str keys.

    Raises
    ------
    TraceError
        For a NaN or infinite float, a mapping key that is not a str, a value
        nested too deeply (or containing itself), or any other kind of value;
        the message names the value, its type and where it sits inside ``x``.

    Examples
    --------
    >>> import enum
    >>> class Mode(enum.Enum):
    ...     FAST = 1
    >>> to_json_value({"mode": Mode.FAST, "v": (1, 2.5), "ok": True})
    {'mode': 'FAST', 'v': [1, 2.5], 'ok': True}
    >>> to_json_value({"x": float("nan")})
    Traceback (most recent call last):
    ...
    frob_spec.errors.TraceError: cannot put nan (float) at ['x'] into a trace: \
NaN and infinite numbers have no JSON form
    """
    try:
        return _convert(x)
    except _Unconvertible as e:
        where = "".join(reversed(e.path)) or "the top level"
        raise TraceError(
            f"cannot put {_short_repr(e.value)} ({_type_name(e.value)}) at {where} into a trace: "
            f"{e.why}"
        ) from None
    except RecursionError:
        raise TraceError(
            f"cannot put {_short_repr(x)} ({_type_name(x)}) into a trace: "
            "it is nested too deeply or contains itself"
        ) from None


def _dumps(record: JsonValue) -> str:
    return json.dumps(record, **_DUMP_OPTIONS)


# ---------------------------------------------------------------------------
# Cheap shape checks for the writer (the reader runs the full schema)


def _is_int(x: object) -> bool:
    return type(x) is int


def _is_number(x: object) -> bool:
    return type(x) is int or type(x) is float


def _tick_problem(rec: dict[str, JsonValue]) -> str | None:
    if rec.keys() != _TICK_KEYS and not _TICK_KEYS <= rec.keys() <= _TICK_KEYS | _TICK_OPTIONAL:
        return _keys_problem("the tick record", rec, _TICK_KEYS, _TICK_OPTIONAL)
    if "world" in rec and type(rec["world"]) is not dict:
        return f"'world' must be an object, not {_type_name(rec['world'])}"
    if rec["type"] != "tick":
        return f"a tick record has type 'tick', not {rec['type']!r}"
    tick = rec["tick"]
    if not _is_int(tick) or tick < 0:  # type: ignore[operator]
        return f"'tick' must be an int >= 0, not {tick!r}"
    if not _is_number(rec["time"]):
        return f"'time' must be a number, not {rec['time']!r}"
    for name in ("inputs", "outputs", "events"):
        if type(rec[name]) is not dict:
            return f"{name!r} must be an object, not {_type_name(rec[name])}"
    active = rec["active"]
    if type(active) is not list:
        return f"'active' must be a list, not {_type_name(active)}"
    for i, entry in enumerate(active):
        if type(entry) is not dict or not (
            _ACTIVE_KEYS <= entry.keys() <= _ACTIVE_KEYS | _ACTIVE_OPTIONAL
        ):
            return _keys_problem(f"active[{i}]", entry, _ACTIVE_KEYS, _ACTIVE_OPTIONAL)
        if not _is_int(entry["line"]) or entry["line"] < 0:  # type: ignore[operator]
            return f"active[{i}].line must be an int >= 0, not {entry['line']!r}"
        for name in ("path", "task", "file", "branch"):
            if type(entry[name]) is not str:
                return f"active[{i}].{name} must be a str, not {_type_name(entry[name])}"
    conflicts = rec["conflicts"]
    if type(conflicts) is not list:
        return f"'conflicts' must be a list, not {_type_name(conflicts)}"
    for i, entry in enumerate(conflicts):
        if type(entry) is not dict or entry.keys() != _CONFLICT_KEYS:
            return _keys_problem(f"conflicts[{i}]", entry, _CONFLICT_KEYS)
        if type(entry["effector"]) is not str:
            return f"conflicts[{i}].effector must be a str, not {_type_name(entry['effector'])}"
        writers = entry["writers"]
        if type(writers) is not list or any(type(w) is not str for w in writers):
            return f"conflicts[{i}].writers must be a list of str, not {writers!r}"
    if rec["status"] not in TICK_STATUSES:
        return f"'status' must be one of {sorted(TICK_STATUSES)}, not {rec['status']!r}"
    return None


def _keys_problem(what: str, got: object, want: frozenset[str],
                  optional: frozenset[str] = frozenset()) -> str:
    if not isinstance(got, dict):
        return f"{what} must be an object, not {_type_name(got)}"
    missing = sorted(want - got.keys())
    extra = sorted(got.keys() - want - optional)
    parts = []
    if missing:
        parts.append(f"lacks {', '.join(missing)}")
    if extra:
        parts.append(f"has unknown field(s) {', '.join(extra)}")
    return f"{what} " + " and ".join(parts)


# ---------------------------------------------------------------------------
# Writing


class TraceWriter:
    """Write a trace file atomically: it appears, complete, only on :meth:`close`.

    The records are streamed to a temporary file ``.NAME.*.frob-part`` in the
    folder of ``path`` (:func:`frob_spec.atomic.temporary_for`); :meth:`close`
    writes the end record, flushes, fsyncs and renames it to ``path``. If the
    ``with`` block is left by an exception (including ``KeyboardInterrupt``), the
    temporary file is removed and ``path`` is left as it was. A ``with`` block
    left normally without :meth:`close` closes the trace with status ``stopped``.
    The same records give byte-identical files.

    Parameters
    ----------
    path:
        Where the trace goes; its folder must exist. An existing file there is
        replaced on :meth:`close`.
    header:
        The header record (see the module docstring). ``type``, ``format`` and
        ``version`` may be left out; they are filled in. Values are converted
        with :func:`to_json_value`.

    Raises
    ------
    TraceError
        If the header is not a valid version-1 header; then no file is made.
    """

    def __init__(self, path: str | os.PathLike[str], header: Mapping[str, object]) -> None:
        self.path = os.fspath(path)
        full = {"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION, **header}
        record = to_json_value(full)
        assert isinstance(record, dict)
        if record["version"] != TRACE_VERSION:
            raise TraceError(
                f"cannot write trace version {record['version']!r}; "
                f"this tool writes version {TRACE_VERSION}",
                loc=SourceLoc(self.path, 1),
            )
        if record["type"] != "header":
            raise TraceError(
                f"a header record has type 'header', not {record['type']!r}",
                loc=SourceLoc(self.path, 1),
            )
        problem = _schema_problem(record)
        known = _HEADER_KEYS | _HEADER_OPTIONAL
        if problem is not None or not _HEADER_KEYS <= record.keys() <= known:
            keys = _keys_problem("the header", record, _HEADER_KEYS, _HEADER_OPTIONAL)
            raise TraceError(
                f"bad trace header: {problem or keys}",
                loc=SourceLoc(self.path, 1),
            )
        why = dt_problem(record["dt"])
        if why is not None:
            raise TraceError(f"bad trace header: {why}", loc=SourceLoc(self.path, 1))
        self.header: dict[str, JsonValue] = record
        # asking for out/run/x.jsonl makes out/run; an unwritable folder is told by self.path
        fd, self.temp_path = temporary_for(self.path)
        self._file: IO[str] | None = os.fdopen(fd, "w", encoding="utf-8", newline="\n")
        self._next_tick: int | None = None
        self._ticks = 0
        self._closed = False
        try:
            self._file.write(self._line(record, 1))
        except BaseException:
            self.abort()
            raise

    # -- context manager --------------------------------------------------

    def __enter__(self) -> TraceWriter:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is not None:
            self.abort()
        elif not self._closed:
            self.close("stopped", None, "the trace writer was left without close()")

    # -- state ------------------------------------------------------------

    @property
    def ticks_written(self) -> int:
        """How many tick records have been written so far."""
        return self._ticks

    @property
    def closed(self) -> bool:
        """Whether the trace was closed (written to ``path``) or aborted."""
        return self._closed

    # -- writing ----------------------------------------------------------

    def write_tick(self, record: Mapping[str, object]) -> None:
        """Append one tick record.

        Parameters
        ----------
        record:
            The tick record (see the module docstring); ``type`` may be left
            out. Its tick number must follow the previous one (the first may be
            any int >= 0). Values are converted with :func:`to_json_value`.

        Raises
        ------
        TraceError
            If the record is malformed, holds a value with no JSON form (NaN,
            say), or breaks the tick sequence, or if the writer is closed.
            Nothing is written then, and the writer stays usable.
        """
        line = 2 + self._ticks
        file = self._open_file(line)
        if "type" not in record:
            record = {"type": "tick", **record}
        try:
            rec = to_json_value(record)
        except TraceError as e:
            raise TraceError(e.message, loc=SourceLoc(self.path, line), hint=e.hint) from None
        if type(rec) is not dict:
            raise TraceError(
                f"a tick record must be a mapping, not {_type_name(record)}",
                loc=SourceLoc(self.path, line),
            )
        problem = _tick_problem(rec)
        if problem is None and self._next_tick is not None and rec["tick"] != self._next_tick:
            problem = (
                f"tick {rec['tick']} follows tick {self._next_tick - 1}; ticks must be consecutive"
            )
        if problem is not None:
            raise TraceError(f"bad tick record: {problem}", loc=SourceLoc(self.path, line))
        file.write(self._line(rec, line))
        tick = rec["tick"]
        assert type(tick) is int  # checked by _tick_problem
        self._next_tick = tick + 1
        self._ticks += 1

    def close(self, status: str, result: object = None, reason: str = "") -> None:
        """Write the end record and put the complete trace at ``path``.

        Parameters
        ----------
        status:
            ``"done"``, ``"failed"`` or ``"stopped"``.
        result:
            The task's result, converted with :func:`to_json_value`.
        reason:
            Why the run ended, for a person.

        Raises
        ------
        TraceError
            If the status, result or reason is not valid, or if the writer is
            already closed. The trace stays open then: fix and close again, or
            leave the ``with`` block to drop it.
        """
        line = 2 + self._ticks
        file = self._open_file(line)
        if status not in END_STATUSES:
            raise TraceError(
                f"the end status must be one of {sorted(END_STATUSES)}, not {status!r}",
                loc=SourceLoc(self.path, line),
            )
        if type(reason) is not str:
            raise TraceError(
                f"the end reason must be a str, not {_type_name(reason)}",
                loc=SourceLoc(self.path, line),
            )
        try:
            result_value = to_json_value(result)
        except TraceError as e:
            raise TraceError(e.message, loc=SourceLoc(self.path, line), hint=e.hint) from None
        end: dict[str, JsonValue] = {
            "type": "end",
            "ticks": self._ticks,
            "status": status,
            "result": result_value,
            "reason": reason,
        }
        file.write(self._line(end, line))
        file.flush()
        os.fsync(file.fileno())
        file.close()
        self._file = None
        try:
            os.replace(self.temp_path, self.path)
        except OSError as e:  # told by the trace's own name (a folder there, say)
            self.abort()
            raise OSError(e.errno, e.strerror, self.path) from None
        self._closed = True
        _fsync_folder(os.path.dirname(os.path.abspath(self.path)))

    def abort(self) -> None:
        """Drop the trace: remove the temporary file, leave ``path`` untouched.

        Does nothing if the trace is already closed or aborted.
        """
        if self._closed:
            return
        self._closed = True
        file, self._file = self._file, None
        try:
            if file is not None:
                file.close()
        finally:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self.temp_path)

    def _line(self, record: JsonValue, line: int) -> str:
        """The record as its line, refused if no reader would take it back."""
        text = _dumps(record)
        if _too_deep(text.encode(), MAX_JSON_DEPTH):
            raise TraceError(f"cannot write this record: {_nesting_problem(MAX_JSON_DEPTH)}",
                             loc=SourceLoc(self.path, line))
        return text + "\n"

    def _open_file(self, line: int) -> IO[str]:
        if self._file is None:
            raise TraceError("the trace writer is already closed", loc=SourceLoc(self.path, line))
        return self._file


def _fsync_folder(folder: str) -> None:
    """Make the rename durable; not every platform can open a folder."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


# ---------------------------------------------------------------------------
# Reading


@dataclass(frozen=True)
class Trace:
    """A trace read back from a file.

    Attributes
    ----------
    header:
        The header record.
    ticks:
        The tick records, in order.
    end:
        The end record; ``None`` for an incomplete trace (read with
        ``allow_incomplete=True``).
    """

    header: dict[str, Any]
    ticks: list[dict[str, Any]]
    end: dict[str, Any] | None

    @property
    def complete(self) -> bool:
        """Whether the trace has its end record."""
        return self.end is not None


def _reject_constant(name: str) -> Any:
    raise ValueError(f"{name} is not a JSON number")


def finite_float(text: str) -> float:
    """A ``json.loads`` float hook that refuses a number too large for a float (``1e999``
    would otherwise read as infinity)."""
    x = float(text)
    if not math.isfinite(x):
        raise ValueError(f"{text} is too large for a number")
    return x


def no_duplicate_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """A ``json.loads`` object hook that refuses an object with a key written twice (the
    standard parser silently keeps the last), for every JSON file the project reads."""
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set[str] = set()
        for k, _ in pairs:
            if k in seen:
                raise ValueError(f"duplicate key {k!r}")
            seen.add(k)
    return out


_JSON_STRING = re.compile(rb'"[^"\\]*(?:\\.[^"\\]*)*"')
# brackets of either kind become "[" and "]" (the depth is the same), all else goes
_BRACKETS = bytes.maketrans(b"{}", b"[]")
_NOT_BRACKETS = bytes(c for c in range(256) if c not in b"[]{}")


def _too_deep(text: bytes, limit: int) -> bool:
    """Whether the JSON ``text`` nests arrays and objects deeper than ``limit``: each pass
    drops the innermost pairs of brackets (outside strings), all in C, so a line of a
    trace costs microseconds and a 100,000-deep file a few milliseconds."""
    if text.count(b"[") + text.count(b"{") <= limit:
        return False
    rest = _JSON_STRING.sub(b"", text).translate(_BRACKETS, _NOT_BRACKETS)
    for _ in range(limit):
        shorter = rest.replace(b"[]", b"")
        if len(shorter) == len(rest) or not shorter:
            return False  # shallow enough, or unbalanced: the parser says what is wrong
        rest = shorter
    return b"[]" in rest


def _nesting_problem(limit: int) -> str:
    return (f"it nests deeper than {limit} levels (the limit of the files this tool reads: "
            "frob_spec.limits.MAX_JSON_DEPTH)")


def load_json(text: str | bytes, *, non_finite: bool = False) -> Any:
    """Parse JSON text as every reader of the project does, refusing what it must not meet.

    Refused, each with a :class:`ValueError` that says why: a syntax error
    (:class:`json.JSONDecodeError`, with its line), ``NaN`` and ``Infinity`` (unless
    ``non_finite``: for a reader that refuses them itself, naming the entry, as it must
    for TOML's ``nan`` anyway), a number too large for a float, a key written twice in
    one object, and values nested deeper than :data:`frob_spec.limits.MAX_JSON_DEPTH`
    (which would crash the parser or a reader walking the value with a
    ``RecursionError``).

    >>> load_json('{"a": [1, 2.5]}')
    {'a': [1, 2.5]}
    >>> load_json("[" * 200 + "]" * 200)
    Traceback (most recent call last):
    ...
    ValueError: it nests deeper than 100 levels (the limit of the files this tool reads: \
frob_spec.limits.MAX_JSON_DEPTH)
    """
    if isinstance(text, str):
        raw = text.encode("utf-8", "surrogatepass")
    else:
        raw, text = bytes(text), bytes(text).decode("utf-8")  # UTF-8 only, as written
    if _too_deep(raw, MAX_JSON_DEPTH):
        raise ValueError(_nesting_problem(MAX_JSON_DEPTH))
    try:
        return json.loads(text, parse_constant=None if non_finite else _reject_constant,
                          parse_float=finite_float, object_pairs_hook=no_duplicate_keys)
    except RecursionError:  # unbalanced brackets the scan above let through
        raise ValueError(_nesting_problem(MAX_JSON_DEPTH)) from None


def load_toml(text: str) -> Any:
    """Parse TOML text (a world or scenario file) with the same limit on nesting as
    :func:`load_json`; a :class:`ValueError` (``tomllib.TOMLDecodeError`` is one) if not.

    >>> load_toml("a = [[1]]")
    {'a': [[1]]}
    """
    import tomllib

    try:
        data = tomllib.loads(text)
    except RecursionError:  # tomllib parses nested arrays and tables by recursion
        raise ValueError(_nesting_problem(MAX_JSON_DEPTH)) from None
    check_nesting(data)
    return data


def check_nesting(value: Any, limit: int = MAX_JSON_DEPTH) -> None:
    """Refuse (:class:`ValueError`) parsed data nested deeper than ``limit``: for data
    that :func:`load_json` did not parse (a TOML file). Walks without recursing.

    >>> check_nesting({"a": [[1]]}, limit=3)
    >>> check_nesting({"a": [[[1]]]}, limit=3)
    Traceback (most recent call last):
    ...
    ValueError: it nests deeper than 3 levels (the limit of the files this tool reads: \
frob_spec.limits.MAX_JSON_DEPTH)
    """
    todo: list[tuple[Any, int]] = [(value, 1)]
    while todo:
        v, depth = todo.pop()
        if isinstance(v, dict):
            children: Any = v.values()
        elif isinstance(v, list | tuple):
            children = v
        else:
            continue
        if depth > limit:
            raise ValueError(_nesting_problem(limit))
        todo.extend((c, depth + 1) for c in children)


def iter_trace(
    path: str | os.PathLike[str], *, allow_incomplete: bool = False
) -> Iterator[dict[str, Any]]:
    """Read a trace record by record, checking each as it comes.

    Each line must be a JSON object valid against :func:`load_schema`; the first
    must be a version-1 header, the ticks must be numbered consecutively, and
    the end record, if present, must be last and count the ticks.

    Parameters
    ----------
    path:
        The trace file.
    allow_incomplete:
        Accept a trace without an end record (a run still going, or cut short).

    Yields
    ------
    dict
        The header, then each tick record, then the end record.

    Raises
    ------
    TraceError
        At the first problem, located at the file and line: the file cannot be
        read, a line is not JSON, a record breaks the schema (the message gives
        the JSON path of the offending field), the header is missing or of
        another version, ticks are not consecutive, or the end record is
        missing (unless ``allow_incomplete``). Records before the problem have
        already been yielded.
    """
    name = os.fspath(path)
    try:
        handle = open_input(name)  # "-": standard input (closed below, also on generator close)
    except OSError as e:
        raise TraceError(f"cannot read trace file {name}: {e.strerror or e}") from e
    name = shown_name(name)
    with handle:
        lineno = 0
        next_tick: int | None = None
        ticks = 0
        ended = False
        for raw in handle:
            lineno += 1
            loc = SourceLoc(name, lineno)
            record = _parse_line(raw, loc)
            kind = record.get("type")
            if lineno == 1:
                if kind != "header":
                    raise TraceError(
                        "missing header: the first line of a trace is its header record, "
                        f"this one has type {kind!r}",
                        loc=loc,
                    )
                _check_version(record, loc)
            elif ended:
                raise TraceError(f"a {kind!r} record after the end record", loc=loc)
            problem = _schema_problem(record)
            if problem is not None:
                raise TraceError(problem, loc=loc)
            if kind == "header":
                if lineno != 1:
                    raise TraceError("a second header record", loc=loc)
                why = dt_problem(record["dt"])
                if why is not None:
                    raise TraceError(f"the header's {why}: no run of this tool has that tick",
                                     loc=loc, hint="a trace's dt is the tick it was recorded "
                                     "at; this one was damaged or made by another tool")
            elif kind == "tick":
                tick = record["tick"]
                if type(tick) is not int:
                    raise TraceError(f"tick number {tick!r} is not an integer", loc=loc)
                if next_tick is not None and tick != next_tick:
                    raise TraceError(
                        f"tick {tick} follows tick {next_tick - 1}; ticks must be consecutive",
                        loc=loc,
                    )
                next_tick = tick + 1
                ticks += 1
            else:
                if record["ticks"] != ticks:
                    raise TraceError(
                        f"the end record counts {record['ticks']} ticks, the trace holds {ticks}",
                        loc=loc,
                    )
                ended = True
            yield record
        if lineno == 0:
            raise TraceError("missing header: the trace file is empty", loc=SourceLoc(name, 1))
        if not ended and not allow_incomplete:
            raise TraceError(
                f"truncated trace: no end record after line {lineno} "
                "(the run was cut short, or its writer did not finish)",
                loc=SourceLoc(name, lineno),
                hint="pass allow_incomplete=True to read it anyway",
            )


def _parse_line(raw: bytes, loc: SourceLoc) -> dict[str, Any]:
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise TraceError(f"bad JSON: not UTF-8 ({e.reason} at byte {e.start})", loc=loc) from None
    if not text.strip():
        raise TraceError("bad JSON: a blank line", loc=loc)
    try:
        record = load_json(text)
    except ValueError as e:
        raise TraceError(f"bad JSON: {e}", loc=loc) from None
    if type(record) is not dict:
        raise TraceError(
            f"a trace record is a JSON object, this line holds a {_type_name(record)}", loc=loc
        )
    return record


def _check_version(header: dict[str, Any], loc: SourceLoc) -> None:
    if header.get("format") != FORMAT_NAME:
        raise TraceError(
            f"not a frob trace: the header's format is {header.get('format')!r}, "
            f"not {FORMAT_NAME!r}",
            loc=loc,
        )
    version = header.get("version")
    if version != TRACE_VERSION or type(version) is not int:
        raise TraceError(
            f"trace version {version!r} is not supported; this tool reads version {TRACE_VERSION}",
            loc=loc,
        )


def read_trace(path: str | os.PathLike[str], *, allow_incomplete: bool = False) -> Trace:
    """Read a whole trace file, checking every line.

    Parameters
    ----------
    path:
        The trace file.
    allow_incomplete:
        Accept a trace without an end record; its :attr:`Trace.end` is ``None``.

    Returns
    -------
    Trace
        The header, the ticks and the end record.

    Raises
    ------
    TraceError
        As :func:`iter_trace` does, located at the file and line.
    """
    records = iter_trace(path, allow_incomplete=allow_incomplete)
    header = next(records)
    ticks: list[dict[str, Any]] = []
    end: dict[str, Any] | None = None
    for record in records:
        if record["type"] == "tick":
            ticks.append(record)
        else:
            end = record
    return Trace(header=header, ticks=ticks, end=end)
