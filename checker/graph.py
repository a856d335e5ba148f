"""``frob-check graph SPEC:TASK --out DIR``: the lowered task as a timed automaton graph.

The graph is one :class:`networkx.MultiDiGraph` holding every alternative (the
ways the task can go, see :mod:`checker.ir`). One graph rather than one per
alternative because a reader wants a single picture of the task, and the
alternatives are disjoint sub-automata anyway: an initial location ``start``
has one ``choice`` edge into each alternative (drawn as a DOT cluster), and
each alternative that ends has its own final location showing its result.
Alternatives share no locations: the lowering does not keep which prefix two
alternatives have in common, so a phase both go through is drawn in both.

Locations (nodes):

* ``phase``: a primitive task, active from entry to exit. Attributes: ``label``
  (its name), ``line`` and ``file`` (its spec line), ``effectors``,
  ``resources``, ``clock`` (the clock of its parallel branch, reset on entry:
  ``reset``), ``invariant`` (``x <= hi`` in ticks; ``true`` when unbounded),
  ``guard`` (``x >= lo``, carried by its outgoing edges; none when it never
  ends), ``event`` (the environment event that ends it, if any) and ``why``
  (where the window comes from).
* ``command``: an effector command (an instant): invariant ``x <= 0``.
* ``fork`` / ``join`` / ``race`` / ``race_end``: committed locations (no time
  passes in them) where parallel branches start and meet. Their ``line`` is
  the line of the first phase inside them (for ``till`` and ``time_limit``
  that is the phase of the terminating event, written where the call is).
* ``initial`` and ``final``, at the spec's line.

Every location has a ``line``. Each parallel branch has its own clock
(``x`` at the top, ``x<k>_<i>`` for branch ``i`` of parallel node ``k``), the
way a network of timed automata gives each component one.

Edges (transitions) have a ``kind``: ``seq`` (one step after another),
``fork`` (into a branch of a parallel node), ``join`` (out of a branch of
``both``), ``win`` (the race's winner ends) and ``abort`` (a losing branch is
stopped, from wherever it is), ``choice`` and ``end``. Edges with the same
``sync`` label fire together: the ``fork<k>`` edges all at once, the
``join<k>`` edges when the last branch arrives, and a race's ``win<k>`` edge
with one ``abort`` edge (also labelled ``win<k>``) from each losing branch.
``guard`` (from the source location) and ``reset`` (the target's clock) are on
the edges too.

The DOT text is written directly from the networkx graph (no pydot needed).
An SVG is made with Graphviz's ``dot`` when it is on PATH.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from checker.exits import Exit
from checker.explain import result_text, shown_file, unsupported_text
from frob_spec.errors import SpecError
from frob_spec.properties import Spec

if TYPE_CHECKING:  # networkx is imported when a graph is built, not for every command
    import networkx as nx

    from checker.ir import Alt

__all__ = ["automaton", "to_dot", "write_graph", "add_parser", "run"]

EXIT_OK = Exit.OK
EXIT_UNKNOWN = Exit.UNDECIDED  # the spec cannot be lowered
DOT_TIMEOUT_S = 20.0


@dataclass
class _Frag:
    """A piece of automaton: where it is entered, where it is left, what it contains."""

    entry: str | None  # None: the piece is empty (takes no step)
    exit: str | None  # None: the piece never ends (or is empty, see ``ends``)
    ends: bool
    located: list[str] = field(default_factory=list)  # its phase and command locations


class _Builder:
    def __init__(self, spec: Spec, dt: float) -> None:
        import networkx

        self.g = networkx.MultiDiGraph(name=spec.name, dt=dt, spec_line=spec.loc.line,
                                 spec_file=shown_file(spec.loc.file))
        self.spec = spec
        self.n = 0
        self.k = 0

    def node(self, alt: int, kind: str, label: str, line: int, file: str, **attrs: Any) -> str:
        self.n += 1
        nid = f"a{alt}.n{self.n}" if alt >= 0 else "start"
        defaults: dict[str, Any] = {"effectors": (), "resources": (), "clock": None,
                                    "reset": None, "invariant": "true", "guard": None,
                                    "event": None, "why": ""}
        self.g.add_node(nid, kind=kind, label=label, line=line, file=file, alt=alt,
                        **{**defaults, **attrs})
        return nid

    def edge(self, u: str, v: str, kind: str, sync: str | None = None, label: str = "") -> None:
        src, dst = self.g.nodes[u], self.g.nodes[v]
        forced = kind == "abort"  # an abort is taken when the winner ends, whatever the clock
        self.g.add_edge(u, v, kind=kind, sync=sync, guard=None if forced else src["guard"],
                        event=None if forced else src["event"], reset=dst["reset"], label=label)

    # -- the series-parallel IR, compositionally ---------------------------------------------
    def frag(self, n: Any, alt: int, clock: str) -> _Frag:
        from checker.ir import (
            Both,
            Instant,
            Iter,
            Loop,
            Maintain,
            Named,
            Phase,
            Race,
            Scope,
            Seq,
            Signal,
            Spawn,
            Terminate,
        )

        if isinstance(n, Scope):
            return self.frag(n.body, alt, clock)
        if isinstance(n, (Loop, Iter)):  # the body, with a back edge: it goes round again
            f = self.frag(n.body, alt, clock)
            if f.ends and f.exit is not None and f.entry is not None:
                self.edge(f.exit, f.entry, "loop", label="again")
            ends = isinstance(n, Iter) or n.final
            return _Frag(f.entry, f.exit if ends else None, ends, f.located)
        if isinstance(n, Spawn):  # a side branch that does not delay what follows
            self.k += 1
            nid = self.node(alt, "spawn", f"spawn {n.name}", n.loc.line, shown_file(n.loc.file),
                            clock=clock, reset=clock, invariant=f"{clock} <= 0",
                            guard=f"{clock} >= 0")
            f = self.frag(n.node, alt, f"x{self.k}_spawn")
            if f.entry is not None:
                self.edge(nid, f.entry, "fork", f"spawn_{n.name}")
            return _Frag(nid, nid, True, [nid, *f.located])
        if isinstance(n, (Named, Maintain)):  # the body; the others run only when called on
            return self.frag(n.body, alt, clock)
        if isinstance(n, Signal):
            nid = self.node(alt, "terminate", f"{n.kind} {n.name}", n.loc.line,
                            shown_file(n.loc.file), clock=clock, reset=clock,
                            invariant=f"{clock} <= 0", guard=f"{clock} >= 0")
            return _Frag(nid, nid, True, [nid])
        if isinstance(n, Terminate):
            nid = self.node(alt, "terminate", f"terminate {n.name}", n.loc.line,
                            shown_file(n.loc.file), clock=clock, reset=clock,
                            invariant=f"{clock} <= 0", guard=f"{clock} >= 0")
            return _Frag(nid, nid, True, [nid])
        if isinstance(n, Phase):
            nid = self.node(
                alt, "phase", n.name, n.loc.line, shown_file(n.loc.file),
                effectors=tuple(n.effectors), resources=tuple(sorted(n.resources)),
                clock=clock, reset=clock,
                invariant="true" if n.hi is None or not n.ends else f"{clock} <= {n.hi}",
                guard=f"{clock} >= {n.lo}" if n.ends else None,
                event=n.env if n.ends else None, why=n.why, ends=n.ends, data=n.data)
            return _Frag(nid, nid if n.ends else None, n.ends, [nid])
        if isinstance(n, Instant):
            nid = self.node(alt, "command", n.name, n.loc.line, shown_file(n.loc.file),
                            effectors=tuple(n.effectors), resources=tuple(sorted(n.resources)),
                            clock=clock, reset=clock, invariant=f"{clock} <= 0",
                            guard=f"{clock} >= 0")
            return _Frag(nid, nid, True, [nid])
        if isinstance(n, Seq):
            return self.seq(n, alt, clock)
        if isinstance(n, (Both, Race)):
            return self.par(n, alt, isinstance(n, Race))
        raise TypeError(n)

    def seq(self, n: Any, alt: int, clock: str) -> _Frag:
        entry: str | None = None
        last: str | None = None
        located: list[str] = []
        for item in n.items:
            f = self.frag(item, alt, clock)
            located += f.located
            if f.entry is not None:
                if last is None:
                    entry = entry or f.entry
                else:
                    self.edge(last, f.entry, "seq")
                last = f.exit
            if not f.ends:
                return _Frag(entry, None, False, located)
        if n.cut:
            return _Frag(entry, None, False, located)
        return _Frag(entry, last, True, located)

    def par(self, n: Any, alt: int, race: bool) -> _Frag:
        self.k += 1
        k = self.k
        line, file = self.first_loc(n)
        what = "race" if race else "fork"
        fork = self.node(alt, what, f"{what} {k}", line, file)
        kids = [self.frag(c, alt, f"x{k}_{i}") for i, c in enumerate(n.children)]
        located = [x for f in kids for x in f.located]
        for f in kids:
            if f.entry is not None:
                self.edge(fork, f.entry, "fork", f"fork{k}")
        if race:
            w = n.winner
            if w < 0 or not kids[w].ends:
                return _Frag(fork, None, False, located)
            end = self.node(alt, "race_end", f"race {k} ends", line, file)
            win = kids[w]
            self.edge(win.exit if win.exit is not None else fork, end, "win", f"win{k}",
                      f"branch {w} wins")
            for i, f in enumerate(kids):
                if i != w:
                    for loc in f.located:
                        self.edge(loc, end, "abort", f"win{k}", f"branch {i} aborted")
            return _Frag(fork, end, True, located)
        if not all(f.ends for f in kids):
            return _Frag(fork, None, False, located)
        join = self.node(alt, "join", f"join {k}", line, file)
        for f in kids:
            self.edge(f.exit if f.exit is not None else fork, join, "join", f"join{k}")
        return _Frag(fork, join, True, located)

    def first_loc(self, n: Any) -> tuple[int, str]:
        from checker.explain import _walk

        items = _walk(n)
        if not items:
            return self.spec.loc.line, shown_file(self.spec.loc.file)
        return items[0].loc.line, shown_file(items[0].loc.file)

    def build(self, alts: list[Alt]) -> nx.MultiDiGraph:
        line, file = self.spec.loc.line, shown_file(self.spec.loc.file)
        start = self.node(-1, "initial", f"start {self.spec.name}", line, file)
        self.g.graph["alternatives"] = []
        for i, a in enumerate(alts):
            shown = result_text(a.result)
            self.g.graph["alternatives"].append({"index": i, "result": shown, "data": a.data})
            f = self.frag(a.node, i, "x")
            choice = f"alternative {i}" + (" (depends on data)" if a.data else "")
            if f.entry is not None:
                self.edge(start, f.entry, "choice", label=choice)
            if f.ends:
                end = self.node(i, "final", f"end: {shown}", line, file)
                self.edge(f.exit if f.exit is not None else start, end, "end",
                          label=choice if f.exit is None else "")
        return self.g


def automaton(spec: Spec, dt: float) -> nx.MultiDiGraph:
    """``spec``'s lowered task as one automaton graph (raises ``Unsupported``)."""
    from checker.lowering import lowered

    return _Builder(spec, dt).build(lowered(spec, dt).alts)


# -- DOT -----------------------------------------------------------------------------------------

def _q(s: Any) -> str:
    text = str(s).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{text}"'


_SHAPES = {"phase": "box", "command": "box", "fork": "diamond", "join": "diamond",
           "race": "diamond", "race_end": "diamond", "initial": "circle",
           "final": "doublecircle", "spawn": "invhouse", "terminate": "house"}
_STYLES = {"phase": "rounded", "command": "dashed", "seq": "solid", "fork": "bold",
           "join": "bold", "win": "bold", "abort": "dashed", "choice": "dotted", "end": "solid",
           "loop": "bold"}


def _node_label(d: dict[str, Any]) -> str:
    parts = [d["label"], f"line {d['line']}"]
    if d["effectors"]:
        parts.append(", ".join(d["effectors"]))
    if d["kind"] in ("phase", "command"):
        parts.append(f"inv {d['invariant']}")
        if d["kind"] == "phase" and not d.get("ends", True):
            parts.append("never ends")
    return "\n".join(parts)


def _edge_label(d: dict[str, Any]) -> str:
    parts = [d["label"]] if d["label"] else []
    if d["guard"]:
        parts.append(d["guard"] + (f" && {d['event']}" if d["event"] else ""))
    if d["sync"]:
        parts.append(f"sync {d['sync']}")
    if d["reset"]:
        parts.append(f"{d['reset']} := 0")
    return "\n".join(parts)


def to_dot(g: nx.MultiDiGraph) -> str:
    """DOT text for an :func:`automaton` graph: one cluster per alternative."""
    out = [f"digraph {_q(g.graph.get('name', 'task'))} {{",
           "  rankdir=LR;",
           '  node [fontname="Helvetica", fontsize=10];',
           '  edge [fontname="Helvetica", fontsize=9];']

    def node_line(nid: str, d: dict[str, Any]) -> str:
        style = _STYLES.get(d["kind"], "solid")
        return (f"    {_q(nid)} [label={_q(_node_label(d))}, shape={_SHAPES[d['kind']]}, "
                f"style={style}, line={d['line']}, kind={d['kind']}];")

    alts: dict[int, list[str]] = {}
    for nid, d in g.nodes(data=True):
        alts.setdefault(d["alt"], []).append(nid)
    for nid in alts.pop(-1, []):
        out.append(node_line(nid, g.nodes[nid])[2:])
    info = {a["index"]: a for a in g.graph.get("alternatives", [])}
    for alt, nids in sorted(alts.items()):
        a = info.get(alt, {})
        title = f"alternative {alt}: result {a.get('result', '?')}" \
            + (" (depends on data)" if a.get("data") else "")
        out.append(f"  subgraph {_q(f'cluster_a{alt}')} {{")
        out.append(f"    label={_q(title)};")
        out.extend(node_line(nid, g.nodes[nid]) for nid in nids)
        out.append("  }")
    for u, v, d in g.edges(data=True):
        out.append(f"  {_q(u)} -> {_q(v)} [label={_q(_edge_label(d))}, kind={d['kind']}, "
                   f"style={_STYLES.get(d['kind'], 'solid')}];")
    out.append("}")
    return "\n".join(out) + "\n"


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", s).strip("_.") or "task"


def write_graph(g: nx.MultiDiGraph, out: Path) -> tuple[Path, Path | None, str]:
    """Write ``<out>/<task>.dot`` (and ``.svg`` with Graphviz): (dot, svg or None, a note)."""
    from frob_spec.atomic import temporary_for, write_atomically

    dot_path = out / f"{_slug(str(g.graph.get('name', 'task')))}.dot"
    write_atomically(dot_path, to_dot(g))
    exe = shutil.which("dot")
    if exe is None:
        return dot_path, None, ("note: Graphviz `dot` is not on PATH, so no SVG was made; "
                                "install it (e.g. `apt-get install graphviz`) or run "
                                f"`dot -Tsvg {dot_path} -o {dot_path.with_suffix('.svg')}`")
    svg_path = dot_path.with_suffix(".svg")
    fd, tmp = temporary_for(svg_path)
    os.close(fd)
    try:
        r = subprocess.run([exe, "-Tsvg", str(dot_path), "-o", tmp], capture_output=True,
                           text=True, timeout=DOT_TIMEOUT_S, check=False)
        if r.returncode != 0:
            return dot_path, None, (f"warning: `dot` failed (exit {r.returncode}): "
                                    f"{r.stderr.strip()[:300]}; no SVG was made")
        os.replace(tmp, svg_path)
    except subprocess.TimeoutExpired:
        return dot_path, None, f"warning: `dot` took over {DOT_TIMEOUT_S:g} s; no SVG was made"
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return dot_path, svg_path, ""


def add_parser(sub: Any) -> None:
    """Register ``graph`` with the CLI's subparsers."""
    gr = sub.add_parser("graph", help="write a spec's lowered task as an automaton graph",
                        description="Lower one spec as `check` does and write it as a timed "
                                    "automaton: DOT always, SVG when Graphviz is installed.")
    gr.add_argument("target", metavar="SPEC:TASK",
                    help="a spec file and a spec name in it (the name may be left out when "
                         "the file declares one spec)")
    gr.add_argument("--out", metavar="DIR", default="out/graph",
                    help="where <task>.dot and <task>.svg go (default: out/graph)")
    gr.add_argument("--dt", metavar="S", type=float, default=0.01,
                    help="the tick the spec runs at (default 0.01 s)")
    gr.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """The ``graph`` command; returns the exit code."""
    if not args.dt > 0:
        raise SpecError("--dt must be a positive number of seconds")
    from frob_spec.loader import load_target
    from frob_spec.stdio import refuse_folder
    from frob_spec.validation import validate_spec

    refuse_folder("--out", args.out)

    from frob_spec.limits import LOWERING_SECONDS, time_limit

    _, spec = load_target(args.target)
    from checker.lower import Unsupported  # after loading: a bad target fails fast

    try:
        with time_limit(LOWERING_SECONDS, stage="lowering", loc=spec.loc):
            validate_spec(spec)  # what check refuses, graph refuses
            g = automaton(spec, args.dt)
    except Unsupported as e:
        print(unsupported_text(spec, e))
        return EXIT_UNKNOWN
    dot_path, svg_path, note = write_graph(g, Path(args.out))
    print(f"wrote {dot_path} ({g.number_of_nodes()} locations, {g.number_of_edges()} edges, "
          f"{len(g.graph['alternatives'])} alternative(s))")
    if svg_path is not None:
        print(f"wrote {svg_path}")
    if note:
        print(note)
    return EXIT_OK
