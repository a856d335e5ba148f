"""``frob-check explain`` and ``frob-check graph``: phases, windows, automaton graphs, errors."""

from __future__ import annotations

import json
import os
import re
import shutil
import stat
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from checker.cli import main
from checker.graph import automaton, to_dot
from checker.ir import Phase
from checker.lowering import lowered
from frob_spec.loader import load_target
from frob_spec.properties import Spec

ROOT = Path(__file__).resolve().parents[2]
PATROL = ROOT / "examples" / "colbert_patrol.py"
MOVE_OBJECT = ROOT / "examples" / "rap_move_object.py"


@pytest.fixture(autouse=True)
def _at_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)


def resolve(target: str) -> Spec:
    return load_target(target)[1]


def line_of(path: Path, text: str) -> int:
    """The (first) line of ``path`` containing ``text``: keeps tests valid when examples move."""
    for i, line in enumerate(path.read_text().splitlines(), 1):
        if text in line:
            return i
    raise AssertionError(f"{text!r} not in {path}")


def write_spec(tmp_path: Path, body: str, name: str = "specs.py") -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(body))
    return p


TWO_WRITERS = """
    from frob_spec import SPEED, WHEELS, Controller, after, both, lift_t, race, spec

    wheels = lift_t(Controller({WHEELS: (0.2, 0.2)}, name="wheels")).till(after(0.5))
    speed = lift_t(Controller({SPEED: 0.3}, name="speed")).till(after(1.0))
    parallel = spec(both(wheels, speed), name="parallel")
    racing = spec(race(wheels, speed), name="racing")
"""


# -- a tiny DOT reader: enough to show the output is well-formed DOT ---------------------------

_TOKEN = re.compile(r'\s+|"(?:[^"\\]|\\.)*"|->|[{}\[\];=,]|[A-Za-z0-9_.]+')


def parse_dot(text: str) -> tuple[dict[str, dict[str, str]], list[tuple[str, str, dict[str, str]]]]:
    toks: list[str] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        assert m is not None, f"bad DOT at {pos}: {text[pos:pos + 40]!r}"
        if not m.group().isspace():
            toks.append(m.group())
        pos = m.end()
    nodes: dict[str, dict[str, str]] = {}
    edges: list[tuple[str, str, dict[str, str]]] = []
    i = 0

    def ident() -> str:
        nonlocal i
        t = toks[i]
        assert t not in "{}[];=," and t != "->", f"expected an id, got {t!r}"
        i += 1
        return t[1:-1].encode().decode("unicode_escape") if t.startswith('"') else t

    def expect(t: str) -> None:
        nonlocal i
        assert toks[i] == t, f"expected {t!r}, got {toks[i]!r}"
        i += 1

    def attrs() -> dict[str, str]:
        nonlocal i
        out: dict[str, str] = {}
        if i < len(toks) and toks[i] == "[":
            i += 1
            while toks[i] != "]":
                k = ident()
                expect("=")
                out[k] = ident()
                if toks[i] in (",", ";"):
                    i += 1
            i += 1
        return out

    def stmts() -> None:
        nonlocal i
        while toks[i] != "}":
            if toks[i] == "subgraph":
                i += 1
                ident()
                expect("{")
                stmts()
                expect("}")
            elif toks[i] in ("node", "edge", "graph"):
                i += 1
                attrs()
            else:
                a = ident()
                if toks[i] == "=":
                    i += 1
                    ident()
                elif toks[i] == "->":
                    i += 1
                    b = ident()
                    edges.append((a, b, attrs()))
                else:
                    nodes[a] = attrs()
            if toks[i] == ";":
                i += 1

    expect("digraph")
    ident()
    expect("{")
    stmts()
    expect("}")
    assert i == len(toks), "text after the graph"
    return nodes, edges


# -- explain ---------------------------------------------------------------------------------

def test_explain_patrol_lists_turns_and_moves_with_contract_windows_and_lines(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", f"{PATROL}:patrol", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    got = {(p["name"], p["line"]): p for p in d["phases"]}
    want = {("turn_to(180)", line_of(PATROL, "yield turn_to(180)")),
            ("move(1)", line_of(PATROL, "yield move(1.0)")),
            ("turn_to(0)", line_of(PATROL, "yield turn_to(0)"))}
    assert want <= set(got)
    assert len(got) == 4  # two moves on two lines, deduplicated across the loop's rounds
    # the windows are the lowered phases' windows, in seconds, with the contract's reason
    spec = resolve(f"{PATROL}:patrol")
    (alt,) = lowered(spec, 0.01).alts
    phases = {(p.name, p.loc.line): p for p in alt.node.body.items
              if isinstance(p, Phase)}  # the run is a scope, as check lowers it
    for key, p in got.items():
        (w,) = p["windows"]
        ph = phases[key]
        assert (w["lo_ticks"], w["hi_ticks"]) == (ph.lo, ph.hi)
        assert w["lo_seconds"] == pytest.approx(ph.lo * 0.01)
        assert w["hi_seconds"] == pytest.approx(ph.hi * 0.01)  # type: ignore[operator]
        assert w["why"] == ph.why and "P-loop" in w["why"]
        assert p["effectors"] == ["heading", "speed"] and p["occurrences"] == 2
    turn = got[("turn_to(180)", line_of(PATROL, "yield turn_to(180)"))]["windows"][0]
    assert turn["why"].startswith("turn_to") and turn["hi_seconds"] >= 2.0  # 180° at 90°/s
    assert d["alternatives"] == [{"index": 0, "result": "'done'", "data": False, "phases": 8,
                                  "notes": []}]
    assert d["data_dependent"] == []


def test_explain_text_shows_names_lines_windows_and_reasons(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", f"{PATROL}:patrol"]) == 0
    out = capsys.readouterr().out
    line = line_of(PATROL, "yield turn_to(180)")
    spec = resolve(f"{PATROL}:patrol")
    (alt,) = lowered(spec, 0.01).alts
    turn = alt.node.body.items[0]  # inside the run's scope
    assert f"turn_to(180)  line {line}" in out
    assert f"window [{turn.lo * 0.01:g} s, {turn.hi * 0.01:g} s]" in out
    assert f"from {turn.why}" in out
    assert "1 alternative; none depends on data" in out


def test_explain_shows_timers_events_and_data_dependent_alternatives(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", f"{PATROL}:approach", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    by_name = {p["name"]: p for p in d["phases"]}
    (limit,) = by_name["time_limit(30)"]["windows"]
    assert (limit["lo_seconds"], limit["hi_seconds"]) == (30.0, 30.0)
    assert by_name["time_limit(30)"]["line"] == line_of(PATROL, "time_limit(PATROL_LIMIT, seen)")
    stuck = [w for p in d["phases"] for w in p["windows"] if w["event"] == "stuck"]
    assert stuck and all(w["hi_seconds"] is None and w["why"] == "event stuck" for w in stuck)
    spec = resolve(f"{PATROL}:approach")
    alts = lowered(spec, 0.01).alts
    assert len(d["alternatives"]) == len(alts)
    # move(x - STANDOFF), x a reading below 2 m when taken: sized by its interval
    (move,) = [p for p in d["phases"] if p["name"].startswith("move(<result in [-0.2, 1.8]>")]
    assert [(w["hi_seconds"] is not None, w["data"]) for w in move["windows"]] == [(True, False)]
    assert "move(|dist| in [0, 1.8])" in move["windows"][0]["why"]
    # what it stands in for, and where: the front range taken at the patrol's end (a
    # reading), the stuck event's value
    seen = {(u["line"], u["what"]): u["reading"] for u in d["untracked"]}
    taken = line_of(PATROL, ".snapshot(RangeDetection.front)")
    assert seen[(taken, "a snapshot at the task's end")] is True
    assert seen[(0, "the value of event 'stuck'")] is True
    # a goto_point to a point computed from a position: its window depends on data
    assert main(["explain", f"{MOVE_OBJECT}:move_object", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    alts = lowered(resolve(f"{MOVE_OBJECT}:move_object"), 0.01).alts
    assert d["data_dependent"] == [i for i, a in enumerate(alts) if a.data] != []
    assert any(w["data"] for p in d["phases"] for w in p["windows"] if p["name"] == "goto_point")


def test_explain_lists_what_the_checker_does_not_track(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", f"{PATROL}:patrol_forever"]) == 0
    out = capsys.readouterr().out
    assert "values the checker does not track (any value;" in out
    assert "patrol's argument n, widened: a loop counter that never comes back" in out
    assert main(["explain", f"{PATROL}:patrol"]) == 0  # patrol(2) is replayed exactly
    assert "values the checker does not track: none" in capsys.readouterr().out


def test_explain_says_never_ends(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = write_spec(tmp_path, """
        from frob_spec import WHEELS, Controller, lift_t, spec
        s = spec(lift_t(Controller({WHEELS: (0.1, 0.1)}, name="spin")), name="spin")
    """)
    assert main(["explain", str(p)]) == 0  # one spec: :TASK may be left out
    out = capsys.readouterr().out
    assert "window never ends" in out and "spin  line 3" in out


def test_explain_unsupported_exits_2_naming_the_construct(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = write_spec(tmp_path, """
        from frob_spec import WHEELS, Controller, after, lift_t, spec, task
        @task
        def counting():
            n = 0
            while True:  # the counter changes: no state comes back, no bound on its time
                n += 1
                yield lift_t(Controller({WHEELS: (0.1, 0.1)}, name="w")).till(after(1))
        s = spec(counting(), name="endless")
    """)
    assert main(["explain", f"{p}:endless"]) == 2
    out = capsys.readouterr().out
    assert "cannot be lowered" in out and "no bound on its time" in out and f"{p.name}:" in out
    assert main(["explain", f"{p}:endless", "--json"]) == 2
    d = json.loads(capsys.readouterr().out)
    assert d["lowered"] is False and "no bound on its time" in d["unsupported"]["message"]
    assert d["unsupported"]["line"] == 9  # the spec line that calls it
    assert main(["graph", f"{p}:endless", "--out", str(tmp_path / "g")]) == 2
    assert "no bound on its time" in capsys.readouterr().out
    assert not (tmp_path / "g").exists()


@pytest.mark.parametrize(("target", "said"), [
    ("examples/no_such_file.py:patrol", "no such file"),
    ("examples/colbert_patrol.py:no_such_spec", "no spec named 'no_such_spec'"),
    ("examples/colbert_patrol.py", "say which one"),
    ("examples:patrol", "is a folder"),
    ("README.md:x", "not a Python spec file"),
])
@pytest.mark.parametrize("command", ["explain", "graph"])
def test_bad_target_exits_3_with_a_hint(command: str, target: str, said: str,
                                        capsys: pytest.CaptureFixture[str],
                                        tmp_path: Path) -> None:
    assert main([command, target, "--out", str(tmp_path)] if command == "graph"
                else [command, target]) == 3
    err = capsys.readouterr().err
    assert err.startswith("error: ") and said in err and "hint:" in err
    assert "Traceback" not in err


def test_bad_target_from_the_shell_has_no_traceback() -> None:  # the real entry point
    r = subprocess.run([sys.executable, "-m", "checker.cli", "explain",
                        "examples/colbert_patrol.py:nope"], capture_output=True, text=True,
                       cwd=ROOT, timeout=60)
    assert r.returncode == 3
    assert "no spec named 'nope'" in r.stderr and "patrol_forever" in r.stderr  # lists them
    assert "Traceback" not in r.stderr and r.stdout == ""


# -- graph ----------------------------------------------------------------------------------------

def test_graph_writes_dot_that_parses_with_spec_lines(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "g"
    assert main(["graph", f"{PATROL}:patrol", "--out", str(out)]) == 0
    said = capsys.readouterr().out
    nodes, edges = parse_dot((out / "patrol.dot").read_text())
    g = automaton(resolve(f"{PATROL}:patrol"), 0.01)
    assert len(nodes) == g.number_of_nodes() == 10  # start, 8 phases, end
    assert len(edges) == g.number_of_edges() == 9
    for nid, a in nodes.items():
        assert f"line {a['line']}" in a["label"]
        assert int(a["line"]) == g.nodes[nid]["line"]
    lines = {int(a["line"]) for a in nodes.values() if a["kind"] == "phase"}
    assert lines == {line_of(PATROL, s) for s in ("yield turn_to(180)", "yield turn_to(0)")} | {
        line_of(PATROL, "yield turn_to(180)") + 1, line_of(PATROL, "yield turn_to(0)") + 1}
    seq = [a for _, _, a in edges if a["kind"] == "seq"]
    assert len(seq) == 7 and all("x := 0" in a["label"] and "x >= " in a["label"] for a in seq)
    move = next(a for a in nodes.values() if a["label"].startswith("move(1)"))
    top = lowered(resolve(f"{PATROL}:patrol"), 0.01).alts[0].node  # the run's scope
    hi = next(p.hi for p in top.body.items if p.name == "move(1)")
    assert f"inv x <= {hi}" in move["label"]
    if shutil.which("dot"):
        assert (out / "patrol.svg").stat().st_size > 0
    else:
        assert "apt-get install graphviz" in said and not (out / "patrol.svg").exists()


def test_graph_parallel_fork_join_with_a_clock_per_branch(tmp_path: Path) -> None:
    p = write_spec(tmp_path, TWO_WRITERS)
    g = automaton(resolve(f"{p}:parallel"), 0.01)
    kinds = [d["kind"] for _, _, d in g.edges(data=True)]
    # both(a.till(t1), b.till(t2)): one fork into two races, each a fork into its till and body
    assert (kinds.count("fork"), kinds.count("join")) == (6, 2)
    assert (kinds.count("win"), kinds.count("abort")) == (2, 2)
    phases = [d for _, d in g.nodes(data=True) if d["kind"] == "phase"]
    assert len({d["clock"] for d in phases}) == 4  # every parallel branch has its own clock
    lines = {"wheels": line_of(p, "wheels = "), "speed": line_of(p, "speed = ")}
    tills = sorted((d for d in phases if d["label"] == "till"), key=lambda d: d["line"])
    for d, (name, n) in zip(tills, [("wheels", 50), ("speed", 100)], strict=True):
        assert d["line"] == lines[name]
        assert d["invariant"] == f"{d['clock']} <= {n}" and d["guard"] == f"{d['clock']} >= {n}"
    for nid, d in g.nodes(data=True):
        if d["label"] in lines:  # the controllers never end by themselves: they are aborted
            assert d["line"] == lines[d["label"]] and d["guard"] is None
            assert [e["kind"] for _, _, e in g.out_edges(nid, data=True)] == ["abort"]
    joins = [(u, d) for u, _, d in g.edges(data=True) if d["kind"] == "join"]
    assert len({d["sync"] for _, d in joins}) == 1
    assert all(g.nodes[u]["kind"] == "race_end" for u, _ in joins)
    for _, v, d in g.edges(data=True):
        if d["kind"] == "fork" and g.nodes[v]["kind"] == "phase":
            assert d["reset"] == g.nodes[v]["clock"]


def test_graph_race_winner_end_aborts_the_losing_branch(tmp_path: Path) -> None:
    p = write_spec(tmp_path, TWO_WRITERS)
    g = automaton(resolve(f"{p}:racing"), 0.01)
    assert len(g.graph["alternatives"]) == 2  # either branch may be the first to end
    lines = [line_of(p, "wheels = "), line_of(p, "speed = ")]
    for alt, (win_line, lose_line) in enumerate([lines, lines[::-1]]):
        (final,) = [n for n, d in g.nodes(data=True) if d["alt"] == alt and d["kind"] == "final"]
        (end,) = g.predecessors(final)  # the outer race's end
        into = [(g.nodes[u], d) for u, _, d in g.in_edges(end, data=True)]
        (win,) = [(n, d) for n, d in into if d["kind"] == "win"]
        aborts = [(n, d) for n, d in into if d["kind"] == "abort"]
        assert win[0]["line"] == win_line
        assert {n["line"] for n, _ in aborts} == {lose_line} and len(aborts) == 2
        assert all(d["sync"] == win[1]["sync"] and d["guard"] is None for _, d in aborts)
    nodes, edges = parse_dot(to_dot(g))
    assert len(nodes) == g.number_of_nodes() and len(edges) == g.number_of_edges()
    assert all(f"line {a['line']}" in a["label"] for a in nodes.values())


def _fake_dot(folder: Path, script: str) -> None:
    folder.mkdir()
    exe = folder / "dot"
    exe.write_text("#!/bin/sh\n" + script)
    exe.chmod(exe.stat().st_mode | stat.S_IEXEC)


@pytest.mark.skipif(os.name != "posix", reason="a shell-script stand-in for Graphviz")
def test_graph_runs_dot_for_the_svg_when_it_is_on_path(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    # a stand-in for Graphviz's dot: `dot -Tsvg IN -o OUT`
    _fake_dot(tmp_path / "bin", 'printf "<svg>%s</svg>" "$2" > "$4"\n')
    monkeypatch.setenv("PATH", f"{tmp_path / 'bin'}{os.pathsep}{os.environ['PATH']}")
    out = tmp_path / "g"
    assert main(["graph", f"{PATROL}:patrol", "--out", str(out)]) == 0
    assert (out / "patrol.svg").read_text() == f"<svg>{out / 'patrol.dot'}</svg>"
    assert "wrote" in capsys.readouterr().out
    assert sorted(f.name for f in out.iterdir()) == ["patrol.dot", "patrol.svg"]


@pytest.mark.skipif(os.name != "posix", reason="a shell-script stand-in for Graphviz")
def test_graph_keeps_the_dot_when_dot_fails(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    _fake_dot(tmp_path / "bin", 'echo "syntax error" >&2\nexit 1\n')
    monkeypatch.setenv("PATH", f"{tmp_path / 'bin'}{os.pathsep}{os.environ['PATH']}")
    out = tmp_path / "g"
    assert main(["graph", f"{PATROL}:patrol", "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "dot` failed" in said and "syntax error" in said
    assert sorted(f.name for f in out.iterdir()) == ["patrol.dot"]  # no partial SVG left


def test_explain_shows_the_values_of_the_task_state(capsys: pytest.CaptureFixture[str]) -> None:
    patrol2 = str(Path(PATROL).with_name("colbert_patrol2.py"))
    assert main(["explain", f"{patrol2}:patrol2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    state = d["task_state"]
    assert state["tracked"] and len(state["values"]) == 1
    assert "'goal'" in state["values"][0] and "'n'" in state["values"][0]
    assert main(["explain", f"{patrol2}:patrol2"]) == 0
    assert "task state: 1 value a get_state may read" in capsys.readouterr().out
    assert main(["explain", f"{PATROL}:patrol", "--json"]) == 0  # writes no state
    assert json.loads(capsys.readouterr().out)["task_state"] is None
