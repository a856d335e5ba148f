"""Tests of the trace format: writing, reading back, and every way a file can be bad."""

from __future__ import annotations

import dataclasses
import enum
import json
import math
import time
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from frob_spec.errors import TraceError
from frob_spec.limits import MAX_DT, MIN_DT
from frob_spec.source import SourceLoc
from frob_spec.trace import (
    TRACE_VERSION,
    Trace,
    TraceWriter,
    iter_trace,
    load_schema,
    read_trace,
    to_json_value,
)

# ---------------------------------------------------------------------------
# Helpers


def make_header(**changes: Any) -> dict[str, Any]:
    header: dict[str, Any] = {
        "spec": {"module": "examples.patrol", "task": "patrol", "file": "patrol.py", "line": 12},
        "parameters": {"laps": 3, "speed": 0.5},
        "spec_hash": "ab" * 32,
        "dt": 0.05,
        "robot": {"name": "diffbot", "sensors": ["bump", "range"], "effectors": ["wheels"]},
        "tool_version": "0.1.0",
    }
    header.update(changes)
    return header


def make_tick(n: int, **changes: Any) -> dict[str, Any]:
    tick: dict[str, Any] = {
        "tick": n,
        "time": n * 0.05,
        "inputs": {"bump": False, "range": 1.5},
        "outputs": {"wheels": (0.5, 0.5)},
        "events": {"near": n % 2 == 0},
        "active": [
            {"path": "0", "task": "patrol", "file": "patrol.py", "line": 12, "branch": "body"},
            {"path": "0.1", "task": "go", "file": "patrol.py", "line": 15, "branch": "left"},
        ],
        "conflicts": [{"effector": "wheels", "writers": ["0.1", "0.2"], "chosen": [0.5, 0.5]}],
        "status": "running",
        "result": None,
    }
    tick.update(changes)
    return tick


def write_trace(path: Path, ticks: int = 3, first: int = 0) -> None:
    with TraceWriter(path, make_header()) as writer:
        for n in range(first, first + ticks):
            writer.write_tick(make_tick(n))
        writer.close("done", {"laps": 3}, "the task finished")


def lines_of(path: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def put_lines(path: Path, records: list[Any]) -> None:
    path.write_text("".join(json.dumps(r) + "\n" for r in records))


def error_at(path: Path, **kwargs: Any) -> TraceError:
    with pytest.raises(TraceError) as info:
        read_trace(path, **kwargs)
    return info.value


# JSON-safe values: what a trace stores exactly.
json_scalars = (
    st.none()
    | st.booleans()
    | st.integers(min_value=-(2**70), max_value=2**70)
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=12)
)
json_values = st.recursive(
    json_scalars,
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)
json_objects = st.dictionaries(st.text(max_size=8), json_values, max_size=5)
names = st.text(max_size=10)
active_entries = st.fixed_dictionaries(
    {
        "path": names,
        "task": names,
        "file": names,
        "line": st.integers(min_value=0, max_value=10_000),
        "branch": names,
    }
)
conflict_entries = st.fixed_dictionaries(
    {"effector": names, "writers": st.lists(names, max_size=3), "chosen": json_values}
)
tick_bodies = st.fixed_dictionaries(
    {
        "time": st.floats(allow_nan=False, allow_infinity=False) | st.integers(),
        "inputs": json_objects,
        "outputs": json_objects,
        "events": json_objects,
        "active": st.lists(active_entries, max_size=3),
        "conflicts": st.lists(conflict_entries, max_size=2),
        "status": st.sampled_from(["running", "done", "failed"]),
        "result": json_values,
    }
)
headers = st.builds(
    make_header,
    parameters=json_objects,
    dt=st.floats(min_value=MIN_DT, max_value=MAX_DT),
    tool_version=names,
)


# ---------------------------------------------------------------------------
# to_json_value


class Color(enum.Enum):
    RED = 1
    GREEN = 2


class Level(enum.IntEnum):
    LOW = 1


@dataclasses.dataclass(frozen=True)
class Pose:
    x: float
    y: float
    tags: tuple[str, ...] = ()


class Custom:
    def to_json(self) -> object:
        return {"kind": "custom", "color": Color.GREEN}


def test_to_json_value_converts_the_supported_kinds() -> None:
    value = {
        "none": None,
        "bool": True,
        "int": 7,
        "float": -0.25,
        "str": "s",
        "tuple": (1, (2, 3)),
        "enum": Color.RED,
        "intenum": Level.LOW,
        "dataclass": Pose(1.0, 2.0, ("a",)),
        "custom": Custom(),
        "loc": SourceLoc("f.py", 3),
    }
    assert to_json_value(value) == {
        "none": None,
        "bool": True,
        "int": 7,
        "float": -0.25,
        "str": "s",
        "tuple": [1, [2, 3]],
        "enum": "RED",
        "intenum": "LOW",
        "dataclass": {"x": 1.0, "y": 2.0, "tags": ["a"]},
        "custom": {"kind": "custom", "color": "GREEN"},
        "loc": {"file": "f.py", "line": 3},
    }
    assert type(to_json_value(True)) is bool


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_to_json_value_rejects_non_finite_floats(bad: float) -> None:
    with pytest.raises(TraceError, match=r"at \['outputs'\]\['wheels'\]\[1\]"):
        to_json_value({"outputs": {"wheels": (1.0, bad)}})


@pytest.mark.parametrize(
    ("value", "words"),
    [
        ({1.5: "a"}, "key 1.5 is a float, not a str or an int"),
        ({1: "a", "1": "b"}, "keys 1 and '1' would be one"),
        ({"s": {1, 2}}, "(set) at ['s']"),
        ([object()], "(object) at [0]"),
        (b"bytes", "(bytes) at the top level"),
        (Pose(1.0, math.nan), "at .y"),
    ],
)
def test_to_json_value_names_what_it_cannot_convert(value: object, words: str) -> None:
    with pytest.raises(TraceError) as info:
        to_json_value(value)
    assert words in str(info.value)


def test_int_keys_are_written_as_json_writes_them() -> None:
    # a task's result counting things by number ({box id: count}) goes into a trace
    assert to_json_value({"result": {5301: 2, 7: (1, 2)}}) == {"result": {"5301": 2,
                                                                         "7": [1, 2]}}
    with pytest.raises(TraceError, match="key True is a bool"):  # refused, not written "1"
        to_json_value({True: 1})


def test_to_json_value_rejects_a_value_that_contains_itself() -> None:
    loop: list[Any] = []
    loop.append(loop)
    with pytest.raises(TraceError, match="contains itself"):
        to_json_value(loop)


@given(json_values)
def test_to_json_value_keeps_json_values(value: Any) -> None:
    assert to_json_value(value) == value


# ---------------------------------------------------------------------------
# Round trips and determinism


@settings(max_examples=60, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                   HealthCheck.too_slow])
@given(header=headers, bodies=st.lists(tick_bodies, max_size=6), first=st.integers(0, 10**6))
def test_round_trip(
    tmp_path: Path, header: dict[str, Any], bodies: list[dict[str, Any]], first: int
) -> None:
    path = tmp_path / "run.jsonl"
    records = [{"tick": first + i, **body} for i, body in enumerate(bodies)]
    with TraceWriter(path, header) as writer:
        for record in records:
            writer.write_tick(record)
        writer.close("failed", {"why": [1, 2.5]}, "the robot bumped")
    trace = read_trace(path)
    assert trace.header == to_json_value(
        {"type": "header", "format": "frob-trace", "version": TRACE_VERSION, **header}
    )
    assert trace.ticks == [to_json_value({"type": "tick", **r}) for r in records]
    assert trace.end == {
        "type": "end",
        "ticks": len(records),
        "status": "failed",
        "result": {"why": [1, 2.5]},
        "reason": "the robot bumped",
    }
    assert trace.complete
    assert list(iter_trace(path)) == [trace.header, *trace.ticks, trace.end]


@settings(max_examples=30, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                   HealthCheck.too_slow])
@given(bodies=st.lists(tick_bodies, min_size=1, max_size=4))
def test_same_records_give_byte_identical_files(
    tmp_path: Path, bodies: list[dict[str, Any]]
) -> None:
    outputs = []
    for name in ("a.jsonl", "b.jsonl"):
        path = tmp_path / name
        with TraceWriter(path, make_header()) as writer:
            for i, body in enumerate(bodies):
                # The second copy has its keys in the reverse order: sorting hides it.
                record = {"tick": i, **body}
                if name == "b.jsonl":
                    record = dict(reversed(list(record.items())))
                writer.write_tick(record)
            writer.close("done", None, "")
        outputs.append(path.read_bytes())
    assert outputs[0] == outputs[1]


def test_written_lines_are_compact_sorted_and_valid(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path)
    text = path.read_text()
    assert text.endswith("\n")
    validator = jsonschema.Draft202012Validator(load_schema())
    for line in text.splitlines():
        record = json.loads(line)
        assert line == json.dumps(record, sort_keys=True, separators=(",", ":"))
        validator.validate(record)
    kinds = [r["type"] for r in lines_of(path)]
    assert kinds == ["header", "tick", "tick", "tick", "end"]


def test_load_schema_is_a_valid_draft_2020_12_schema() -> None:
    schema = load_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)


def test_writer_converts_values(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with TraceWriter(path, make_header(parameters={"color": Color.RED})) as writer:
        writer.write_tick(make_tick(0, outputs={"pose": Pose(1.0, 2.0)}, result=Color.GREEN))
        writer.close("done", Pose(0.0, 0.0), "ok")
    trace = read_trace(path)
    assert trace.header["parameters"] == {"color": "RED"}
    assert trace.ticks[0]["outputs"] == {"pose": {"x": 1.0, "y": 2.0, "tags": []}}
    assert trace.ticks[0]["result"] == "GREEN"
    assert trace.end is not None and trace.end["result"] == {"x": 0.0, "y": 0.0, "tags": []}


def test_writing_many_ticks_is_fast(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    start = time.perf_counter()
    with TraceWriter(path, make_header()) as writer:
        for n in range(20_000):
            writer.write_tick(make_tick(n))
        writer.close("done", None, "")
    # 100,000 ticks must take a few seconds at most; 20,000 well under that.
    assert time.perf_counter() - start < 5.0


# ---------------------------------------------------------------------------
# Atomicity


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_final_file_appears_only_on_close(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with TraceWriter(path, make_header()) as writer:
        writer.write_tick(make_tick(0))
        assert not path.exists()
        (part,) = leftovers(tmp_path)
        assert part.startswith(".run.jsonl.") and part.endswith(".frob-part")
        assert writer.temp_path == str(tmp_path / part)
        writer.close("done", None, "")
        assert writer.closed
    assert leftovers(tmp_path) == ["run.jsonl"]
    assert read_trace(path).complete


@pytest.mark.parametrize("exc_type", [RuntimeError, KeyboardInterrupt])
def test_exception_in_with_block_leaves_nothing(
    tmp_path: Path, exc_type: type[BaseException]
) -> None:
    path = tmp_path / "run.jsonl"
    with pytest.raises(exc_type), TraceWriter(path, make_header()) as writer:
        writer.write_tick(make_tick(0))
        raise exc_type("interrupted")
    assert leftovers(tmp_path) == []


def test_exception_in_with_block_keeps_an_older_trace(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=2)
    before = path.read_bytes()
    with pytest.raises(RuntimeError), TraceWriter(path, make_header()) as writer:
        writer.write_tick(make_tick(0))
        raise RuntimeError("boom")
    assert path.read_bytes() == before
    assert leftovers(tmp_path) == ["run.jsonl"]


def test_close_replaces_an_older_trace(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=2)
    write_trace(path, ticks=5)
    assert len(read_trace(path).ticks) == 5
    assert leftovers(tmp_path) == ["run.jsonl"]


def test_leaving_the_with_block_without_close_stops_the_trace(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with TraceWriter(path, make_header()) as writer:
        writer.write_tick(make_tick(0))
    trace = read_trace(path)
    assert trace.end is not None and trace.end["status"] == "stopped"
    assert trace.end["ticks"] == 1


def test_bad_header_makes_no_file(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with pytest.raises(TraceError, match=r"\$\.dt"):
        TraceWriter(path, make_header(dt=0))
    with pytest.raises(TraceError, match="robot"):
        TraceWriter(path, {k: v for k, v in make_header().items() if k != "robot"})
    with pytest.raises(TraceError, match="trace version 2"):
        TraceWriter(path, make_header(version=2))
    assert leftovers(tmp_path) == []


def test_writer_rejects_bad_ticks_and_stays_usable(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with TraceWriter(path, make_header()) as writer:
        writer.write_tick(make_tick(4))
        with pytest.raises(TraceError, match="NaN") as nan:
            writer.write_tick(make_tick(5, inputs={"range": math.nan}))
        assert nan.value.loc == SourceLoc(str(path), 3)
        with pytest.raises(TraceError, match="tick 7 follows tick 4"):
            writer.write_tick(make_tick(7))
        with pytest.raises(TraceError, match="lacks events"):
            writer.write_tick({k: v for k, v in make_tick(5).items() if k != "events"})
        with pytest.raises(TraceError, match="unknown field"):
            writer.write_tick(make_tick(5, extra=1))
        with pytest.raises(TraceError, match="status"):
            writer.write_tick(make_tick(5, status="stopped"))
        with pytest.raises(TraceError, match=r"active\[0\]\.line"):
            writer.write_tick(make_tick(5, active=[{**make_tick(0)["active"][0], "line": "3"}]))
        writer.write_tick(make_tick(5))
        with pytest.raises(TraceError, match="end status"):
            writer.close("running", None, "")
        with pytest.raises(TraceError, match="NaN"):
            writer.close("done", math.inf, "")
        writer.close("done", None, "")
        with pytest.raises(TraceError, match="closed"):
            writer.write_tick(make_tick(6))
    assert [t["tick"] for t in read_trace(path).ticks] == [4, 5]


# ---------------------------------------------------------------------------
# Bad files: every one a TraceError at the right line


def test_truncated_trace(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    put_lines(path, lines_of(path)[:-1])
    err = error_at(path)
    assert "truncated" in err.message
    assert err.loc == SourceLoc(str(path), 4)
    trace = read_trace(path, allow_incomplete=True)
    assert trace.end is None and not trace.complete and len(trace.ticks) == 3


def test_line_cut_in_the_middle(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    data = path.read_bytes()
    path.write_bytes(data[: data.index(b'"tick":2') + 3])
    err = error_at(path, allow_incomplete=True)
    assert "bad JSON" in err.message
    assert err.loc == SourceLoc(str(path), 4)


def test_bad_json(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    lines = path.read_text().splitlines()
    lines[2] = lines[2][:-1] + ",}"
    path.write_text("\n".join(lines) + "\n")
    err = error_at(path)
    assert "bad JSON" in err.message
    assert err.loc == SourceLoc(str(path), 3)
    assert str(err).startswith(f"{path}:3: ")


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_in_a_file_are_bad_json(tmp_path: Path, token: str) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=2)
    text = path.read_text().replace('"range":1.5', f'"range":{token}', 1)
    path.write_text(text)
    err = error_at(path)
    assert "bad JSON" in err.message and err.loc == SourceLoc(str(path), 2)


@pytest.mark.parametrize(
    ("content", "line", "words"),
    [
        (b"", 1, "missing header"),
        (b"\n", 1, "blank line"),
        (b"[1, 2]\n", 1, "JSON object"),
        (b'{"type": "tick"}\n', 1, "missing header"),
        (b'{"a": 1, "a": 2}\n', 1, "duplicate key"),
        (b'{"type": "header", "format": "frob-trace", "version": 1}\xff\n', 1, "UTF-8"),
    ],
)
def test_bad_first_lines(tmp_path: Path, content: bytes, line: int, words: str) -> None:
    path = tmp_path / "run.jsonl"
    path.write_bytes(content)
    err = error_at(path)
    assert words in err.message
    assert err.loc == SourceLoc(str(path), line)


def test_wrong_version(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path)
    records = lines_of(path)
    records[0]["version"] = 2
    records[0]["something_new"] = True
    put_lines(path, records)
    err = error_at(path)
    assert err.message == "trace version 2 is not supported; this tool reads version 1"
    assert err.loc == SourceLoc(str(path), 1)


def test_wrong_format(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path)
    records = lines_of(path)
    records[0]["format"] = "other"
    put_lines(path, records)
    assert "not a frob trace" in error_at(path).message


@pytest.mark.parametrize(
    ("line", "edit", "json_path"),
    [
        (1, lambda r: r.pop("dt"), "$"),
        (1, lambda r: r["spec"].pop("line"), "$.spec"),
        (1, lambda r: r.update(spec_hash="xyz"), "$.spec_hash"),
        (1, lambda r: r["robot"].update(sensors=[1]), "$.robot.sensors[0]"),
        (2, lambda r: r.pop("active"), "$"),
        (2, lambda r: r.update(status="stopped"), "$.status"),
        (3, lambda r: r["active"][1].update(line="15"), "$.active[1].line"),
        (3, lambda r: r["conflicts"][0].pop("chosen"), "$.conflicts[0]"),
        (4, lambda r: r.update(time="soon"), "$.time"),
        (5, lambda r: r.pop("reason"), "$"),
        (5, lambda r: r.update(status="running"), "$.status"),
        (3, lambda r: r.update(type="tock"), "$.type"),
    ],
)
def test_schema_violations_name_the_line_and_field(
    tmp_path: Path, line: int, edit: Any, json_path: str
) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    records = lines_of(path)
    edit(records[line - 1])
    put_lines(path, records)
    err = error_at(path)
    assert err.loc == SourceLoc(str(path), line)
    assert err.message.startswith(f"schema violation at {json_path}: "), err.message


def test_missing_field_message_names_the_field(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=2)
    records = lines_of(path)
    del records[2]["events"]
    put_lines(path, records)
    err = error_at(path)
    assert "'events' is a required property" in err.message
    assert err.loc == SourceLoc(str(path), 3)


@pytest.mark.parametrize(
    ("ticks", "bad_line"), [([0, 1, 3], 4), ([0, 2], 3), ([5, 5], 3), ([3, 2], 3)]
)
def test_non_consecutive_ticks(tmp_path: Path, ticks: list[int], bad_line: int) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=len(ticks))
    records = lines_of(path)
    for record, n in zip(records[1:-1], ticks, strict=True):
        record["tick"] = n
    put_lines(path, records)
    err = error_at(path)
    assert "consecutive" in err.message
    assert err.loc == SourceLoc(str(path), bad_line)


def test_ticks_may_start_anywhere(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3, first=100)
    assert [t["tick"] for t in read_trace(path).ticks] == [100, 101, 102]


def test_end_record_must_count_the_ticks(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    records = lines_of(path)
    records[-1]["ticks"] = 2
    put_lines(path, records)
    err = error_at(path)
    assert "counts 2 ticks" in err.message and err.loc == SourceLoc(str(path), 5)


def test_records_after_the_end(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=1)
    records = lines_of(path)
    put_lines(path, [*records, records[1]])
    err = error_at(path)
    assert "after the end record" in err.message and err.loc == SourceLoc(str(path), 4)


def test_second_header(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=1)
    records = lines_of(path)
    put_lines(path, [records[0], records[0], *records[1:]])
    err = error_at(path)
    assert "second header" in err.message and err.loc == SourceLoc(str(path), 2)


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "absent.jsonl"
    with pytest.raises(TraceError, match=r"absent\.jsonl"):
        read_trace(path)


def test_iter_trace_yields_records_before_the_problem(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=3)
    records = lines_of(path)
    records[2]["tick"] = 9
    put_lines(path, records)
    seen: list[dict[str, Any]] = []
    with pytest.raises(TraceError) as info:
        seen.extend(iter_trace(path))
    assert [r["type"] for r in seen] == ["header", "tick"]
    assert info.value.loc == SourceLoc(str(path), 3)


def test_trace_is_frozen(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    write_trace(path, ticks=1)
    trace = read_trace(path)
    assert isinstance(trace, Trace)
    with pytest.raises(dataclasses.FrozenInstanceError):
        trace.end = None  # type: ignore[misc]


def test_trace_error_is_a_value_error(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    path.write_text("")
    with pytest.raises(ValueError):
        read_trace(path)


def test_the_writer_makes_the_folder_it_is_asked_to_write_into(tmp_path: Path) -> None:
    path = tmp_path / "new" / "deeper" / "t.jsonl"
    with TraceWriter(path, make_header()) as writer:
        writer.close("done", None, "ok")
    assert read_trace(path).complete


# ---------------------------------------------------------------------------
# The fast validator and the reference agree

_SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-10, 10**20),
                     st.floats(allow_nan=False, allow_infinity=False), st.text(max_size=4))


@st.composite
def _edited_records(draw: st.DrawFn) -> dict[str, Any]:
    """A valid header or tick, then one field removed, retyped or added at any depth."""
    record = draw(st.sampled_from([make_header(), make_tick(0), make_tick(3)]))
    record = json.loads(json.dumps(
        {"type": "header", "format": "frob-trace", "version": TRACE_VERSION, **record}
        if "tick" not in record else {"type": "tick", **record}))
    node: Any = record
    while isinstance(node, dict) and node and draw(st.booleans()):
        key = draw(st.sampled_from(sorted(node)))
        if not isinstance(node[key], dict):
            break
        node = node[key]
    if isinstance(node, dict) and node:
        key = draw(st.sampled_from(sorted(node)))
        how = draw(st.sampled_from(["drop", "retype", "add"]))
        if how == "drop":
            del node[key]
        elif how == "retype":
            node[key] = draw(_SCALARS | st.lists(_SCALARS, max_size=2))
        else:
            node[draw(st.text(min_size=1, max_size=5))] = draw(_SCALARS)
    return record  # type: ignore[no-any-return]


@settings(max_examples=300, deadline=None)
@given(_edited_records())
def test_the_fast_validator_judges_every_record_as_the_reference_does(
        record: dict[str, Any]) -> None:
    from frob_spec import trace

    kind = record.get("type")
    kind = kind if kind in ("header", "tick", "end") else None
    try:
        fast = trace._fast_validators()[kind].is_valid(record)
    except (ValueError, TypeError, OverflowError):
        return  # a value it cannot take: the reference decides alone
    assert fast == trace._validators()[kind].is_valid(record)
