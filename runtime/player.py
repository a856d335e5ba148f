"""The HTML player: one self-contained file that steps through a run.

The page draws the world (room, walls, doors, obstacles, objects, targets, named
points, the ball) on a canvas, the robot's pose at the current tick and its path so
far, and lists the tick, the time, the active tasks, the effector commands, the
events and the conflicts of that tick. Play / pause, a slider, single steps, and one
button per mark (a violation, a divergence) that jumps to its tick. Everything is
inline (no network, no external script); a long run is subsampled to at most
:data:`MAX_FRAMES` frames, every ``stride``-th tick plus the marked ticks, and the
page says the stride. A second path, dashed, can show another trace's poses (the
counterexample's kinematic robot) for comparison.
"""

from __future__ import annotations

import html
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from frob_spec.atomic import write_atomically
from frob_spec.ticks import nearest_tick
from frob_spec.trace import Trace

if TYPE_CHECKING:
    from runtime.world import World

__all__ = ["MAX_FRAMES", "player_data", "player_html", "write_player"]

MAX_FRAMES = 2000
"""At most this many frames (plus the marked ticks) go into a player."""


def _r(x: float) -> float:
    return round(float(x), 4)


def _short(value: Any) -> str:
    """A value as compact JSON with short floats, for the tick's lists."""
    def shorten(v: Any) -> Any:
        if isinstance(v, float):
            return round(v, 3)
        if isinstance(v, list | tuple):
            return [shorten(x) for x in v]
        if isinstance(v, dict):
            return {k: shorten(x) for k, x in sorted(v.items())}
        return v
    return json.dumps(shorten(value), sort_keys=True, separators=(",", ":"))


def _world_data(world: World) -> dict[str, Any]:
    from runtime.shapes import box_corners
    from runtime.world import Circle

    obstacles: list[dict[str, Any]] = []
    for o in world.obstacles:
        if isinstance(o, Circle):
            obstacles.append({"name": o.name, "circle": [_r(o.x), _r(o.y), _r(o.radius)]})
        else:
            obstacles.append({"name": o.name,
                              "poly": [[_r(x), _r(y)] for x, y in box_corners(o)]})
    ball = world.ball
    return {
        "room": [_r(world.room.min[0]), _r(world.room.min[1]), _r(world.room.max[0]),
                 _r(world.room.max[1]), _r(world.room.wall_thickness)],
        "walls": [[_r(w.a[0]), _r(w.a[1]), _r(w.b[0]), _r(w.b[1]), _r(w.thickness)]
                  for w in world.walls],
        "doors": [{"name": d.name, "seg": [_r(d.a[0]), _r(d.a[1]), _r(d.b[0]), _r(d.b[1])],
                   "open": d.open} for d in world.doors],
        "obstacles": obstacles,
        "objects": [{"name": m.name, "circle": [_r(m.x), _r(m.y), _r(m.radius)]}
                    for m in world.objects],
        "targets": [{"name": t.name, "at": [_r(t.x), _r(t.y)]} for t in world.targets],
        "points": [{"name": k, "at": [_r(v[0]), _r(v[1])]}
                   for k, v in sorted(world.points.items())],
        "ball": None if ball is None else {"at": [_r(ball.x), _r(ball.y)], "r": _r(ball.radius),
                                           "path": [[_r(w[1]), _r(w[2])] for w in ball.path]},
        "robot_radius": _r(world.robot.radius),
        "name": world.name or world.source,
    }


def _frame_ticks(n: int, must: Sequence[int]) -> tuple[list[int], int]:
    """Which ticks become frames: every ``stride``-th, the last, and ``must``."""
    stride = max(1, math.ceil(n / MAX_FRAMES))
    ticks = set(range(0, n, stride)) | {k for k in must if 0 <= k < n}
    if n:
        ticks.add(n - 1)
    return sorted(ticks), stride


def _pose(rec: Mapping[str, Any]) -> list[float] | None:
    pose = (rec.get("world") or {}).get("pose")
    if pose is not None:
        return [_r(pose[0]), _r(pose[1]), _r(pose[2])]
    inputs = rec.get("inputs") or {}
    p, h = inputs.get("position"), inputs.get("heading")
    if isinstance(p, list) and len(p) == 2 and isinstance(h, int | float):
        return [_r(p[0]), _r(p[1]), _r(h)]
    return None


def player_data(trace: Trace, world: World, *, marks: Sequence[tuple[float, str]] = (),
                title: str = "", verdict: str = "", cex: Trace | None = None) -> dict[str, Any]:
    """What the page shows: the world, the frames, the marks and the comparison path.

    >>> from runtime.world import world_from_data
    >>> w = world_from_data({"version": 1, "room": {"min": [0, 0], "max": [2, 2]},
    ...                      "robot": {"x": 1, "y": 1}})
    >>> rec = lambda k: {"tick": k, "time": k * 0.1, "active": [], "outputs": {"speed": 0.5},
    ...     "events": {}, "conflicts": [], "status": "running", "world": {"pose": [1, 1, 0]}}
    >>> d = player_data(Trace({"dt": 0.1}, [rec(k) for k in range(5)], None), w,
    ...                 marks=[(0.3, "violation")])
    >>> [f["k"] for f in d["frames"]], d["stride"], d["marks"]
    ([0, 1, 2, 3, 4], 1, [{'label': 'violation', 'tick': 3, 'time': 0.3, 'frame': 3}])
    """
    ticks = trace.ticks
    dt = float(trace.header.get("dt", 0.01))
    mark_ticks = [nearest_tick(t, dt) for t, _ in marks]
    chosen, stride = _frame_ticks(len(ticks), mark_ticks)
    active_sets: dict[str, int] = {}
    frames = []
    for i in chosen:
        rec = ticks[i]
        active = [f"{a['task']}  [{a['branch']}]  {Path(str(a['file'])).name}:{a['line']}"
                  for a in rec.get("active", [])]
        key = "\n".join(active)
        frames.append({
            "k": int(rec["tick"]), "t": _r(rec["time"]), "p": _pose(rec),
            "a": active_sets.setdefault(key, len(active_sets)),
            "o": _short(rec.get("outputs", {})), "e": _short(rec.get("events", {})),
            "c": [f"{c['effector']}: {' / '.join(c['writers'])}"
                  for c in rec.get("conflicts", [])],
            "s": rec.get("status", ""),
        })
    index = {f["k"]: j for j, f in enumerate(frames)}
    mark_data = []
    for (t, label), k in zip(marks, mark_ticks, strict=True):
        k = min(max(k, 0), len(ticks) - 1) if ticks else 0
        if ticks:
            mark_data.append({"label": label, "tick": k, "time": _r(t),
                              "frame": index.get(k, 0)})
    other: list[list[float]] = []
    if cex is not None:
        picked, _ = _frame_ticks(len(cex.ticks), ())
        other = [p[:2] for i in picked if (p := _pose(cex.ticks[i])) is not None]
    end = trace.end or {}
    return {"title": title, "verdict": verdict, "dt": dt, "stride": stride,
            "ticks": len(ticks), "world": _world_data(world), "frames": frames,
            "active": [k.split("\n") if k else [] for k in active_sets],
            "marks": mark_data, "other_path": other, "ended": end.get("reason", "")}


def player_html(data: Mapping[str, Any]) -> str:
    """The page for :func:`player_data`'s data: HTML, CSS and script in one string."""
    payload = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)
    payload = payload.replace("</", "<\\/")  # the data cannot close the script element
    return (_PAGE.replace("@TITLE@", html.escape(str(data.get("title") or "frob run")))
            .replace("@DATA@", payload))


def write_player(path: str | os.PathLike[str], trace: Trace, world: World, *,
                 marks: Sequence[tuple[float, str]] = (), title: str = "", verdict: str = "",
                 cex: Trace | None = None) -> None:
    """Write the player of ``trace`` in ``world`` to ``path`` (atomically)."""
    text = player_html(player_data(trace, world, marks=marks, title=title, verdict=verdict,
                                   cex=cex))
    write_atomically(path, text)


_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@</title>
<style>
body { font: 13px/1.4 sans-serif; margin: 12px; color: #222; }
#top { display: flex; gap: 16px; align-items: flex-start; }
canvas { border: 1px solid #999; background: #fff; }
#side { min-width: 340px; max-width: 520px; }
#side h3 { margin: 8px 0 2px; font-size: 13px; }
pre { margin: 0; white-space: pre-wrap; word-break: break-all; font-size: 12px; }
#controls { margin: 8px 0; display: flex; gap: 6px; align-items: center; flex-wrap: wrap; }
#slider { width: 520px; }
.mark { color: #fff; background: #c00; border: none; padding: 3px 8px; cursor: pointer; }
.bad { color: #c00; }
#verdict { margin: 4px 0 8px; }
</style>
</head>
<body>
<h2 id="title"></h2>
<div id="verdict"></div>
<div id="controls">
  <button id="play">play</button>
  <button id="prev">&lt;</button><button id="next">&gt;</button>
  <input id="slider" type="range" min="0" value="0">
  <span id="marks"></span>
</div>
<div id="top">
  <canvas id="view" width="640" height="640"></canvas>
  <div id="side">
    <div id="clock"></div>
    <h3>active tasks</h3><pre id="active"></pre>
    <h3>effector commands</h3><pre id="outputs"></pre>
    <h3>events</h3><pre id="events"></pre>
    <h3>conflicts</h3><pre id="conflicts" class="bad"></pre>
    <h3>about</h3><pre id="about"></pre>
  </div>
</div>
<script>
"use strict";
const D = @DATA@;
const W = D.world, F = D.frames;
const cv = document.getElementById("view"), g = cv.getContext("2d");
const [x0, y0, x1, y1, th] = W.room;
const pad = th + 0.2;
const scale = Math.min(cv.width / (x1 - x0 + 2 * pad), cv.height / (y1 - y0 + 2 * pad));
cv.height = Math.ceil((y1 - y0 + 2 * pad) * scale);
const X = x => (x - x0 + pad) * scale, Y = y => cv.height - (y - y0 + pad) * scale;
let cur = 0, timer = null;

function text(id, s) { document.getElementById(id).textContent = s; }
function seg(a, b, c, d, width, colour, dash) {
  g.beginPath(); g.setLineDash(dash || []); g.strokeStyle = colour; g.lineWidth = width;
  g.moveTo(X(a), Y(b)); g.lineTo(X(c), Y(d)); g.stroke(); g.setLineDash([]);
}
function disc(x, y, r, fill, stroke) {
  g.beginPath(); g.arc(X(x), Y(y), Math.max(2, r * scale), 0, 2 * Math.PI);
  if (fill) { g.fillStyle = fill; g.fill(); }
  if (stroke) { g.strokeStyle = stroke; g.lineWidth = 1.5; g.stroke(); }
}
function label(s, x, y, colour) { g.fillStyle = colour; g.font = "11px sans-serif";
  g.fillText(s, X(x) + 4, Y(y) - 4); }
function path(points, colour, dash, upto) {
  if (points.length < 2) return;
  g.beginPath(); g.setLineDash(dash); g.strokeStyle = colour; g.lineWidth = 1.5;
  g.moveTo(X(points[0][0]), Y(points[0][1]));
  for (let i = 1; i < Math.min(points.length, upto); i++) {
    g.lineTo(X(points[i][0]), Y(points[i][1]));
  }
  g.stroke(); g.setLineDash([]);
}
function world() {
  g.fillStyle = "#595959"; g.fillRect(0, 0, cv.width, cv.height);
  g.fillStyle = "#fff"; g.fillRect(X(x0), Y(y1), (x1 - x0) * scale, (y1 - y0) * scale);
  for (const w of W.walls) seg(w[0], w[1], w[2], w[3], Math.max(1.5, w[4] * scale), "#595959");
  for (const d of W.doors) { const s = d.seg;
    seg(s[0], s[1], s[2], s[3], d.open ? 1.5 : 3, "#8b4513", d.open ? [4, 4] : []);
    label(d.name, (s[0] + s[2]) / 2, (s[1] + s[3]) / 2, "#8b4513"); }
  for (const o of W.obstacles) {
    if (o.circle) disc(o.circle[0], o.circle[1], o.circle[2], "#999", "#4d4d4d");
    else { g.beginPath(); o.poly.forEach((p, i) => i ? g.lineTo(X(p[0]), Y(p[1]))
                                                  : g.moveTo(X(p[0]), Y(p[1])));
      g.closePath(); g.fillStyle = "#999"; g.fill(); g.strokeStyle = "#4d4d4d"; g.stroke(); }
  }
  for (const m of W.objects) { disc(m.circle[0], m.circle[1], m.circle[2], null, "#ff7f0e");
    label(m.name, m.circle[0], m.circle[1], "#ff7f0e"); }
  for (const t of W.targets) {
    disc(t.at[0], t.at[1], 0.04, "#9467bd"); label(t.name, t.at[0], t.at[1], "#9467bd");
  }
  for (const p of W.points) {
    disc(p.at[0], p.at[1], 0.03, "#2ca02c"); label(p.name, p.at[0], p.at[1], "#2ca02c");
  }
  if (W.ball) { path(W.ball.path, "#d62728", [2, 3], W.ball.path.length);
    disc(W.ball.at[0], W.ball.at[1], W.ball.r, null, "#d62728"); }
}
const poses = F.map(f => f.p).filter(p => p);
function draw() {
  const f = F[cur];
  world();
  path(D.other_path, "#888", [6, 4], D.other_path.length);
  let upto = 0; for (let i = 0; i <= cur; i++) if (F[i].p) upto++;
  path(poses, "#1f77b4", [], upto);
  for (const m of D.marks) { const p = F[m.frame].p;
    if (p) { disc(p[0], p[1], 0.05, "#c00"); label(m.label, p[0], p[1], "#c00"); } }
  if (f.p) { const [x, y, h] = f.p, r = W.robot_radius, a = h * Math.PI / 180;
    disc(x, y, r, "rgba(214,39,40,0.3)", "#d62728");
    seg(x, y, x + r * Math.cos(a), y + r * Math.sin(a), 2, "#d62728"); }
  const here = D.marks.filter(m => m.frame === cur).map(m => "  <- " + m.label).join("");
  text("clock", "tick " + f.k + "   t = " + f.t.toFixed(2) + " s   status " + f.s + here);
  text("active", D.active[f.a].join("\\n") || "(none)");
  text("outputs", f.o); text("events", f.e === "{}" ? "(none)" : f.e);
  text("conflicts", f.c.join("\\n") || "(none)");
  document.getElementById("slider").value = cur;
}
function go(i) { cur = Math.max(0, Math.min(F.length - 1, i)); draw(); }
function stop() { if (timer) { clearInterval(timer); timer = null; } text("play", "play"); }
document.getElementById("title").textContent = D.title;
document.getElementById("verdict").textContent = D.verdict;
text("about", D.ticks + " ticks of " + D.dt + " s; " + F.length + " frames, every " + D.stride +
     (D.stride === 1 ? " tick" : " ticks") + " (and the marked ones)" +
     "\\nworld: " + W.name + "\\nended: " + D.ended +
     (D.other_path.length ? "\\ndashed grey: the counterexample's path" : ""));
const slider = document.getElementById("slider");
slider.max = Math.max(0, F.length - 1);
slider.addEventListener("input", () => { stop(); go(+slider.value); });
document.getElementById("prev").onclick = () => { stop(); go(cur - 1); };
document.getElementById("next").onclick = () => { stop(); go(cur + 1); };
document.getElementById("play").onclick = () => {
  if (timer) { stop(); return; }
  if (cur >= F.length - 1) cur = 0;
  text("play", "pause");
  timer = setInterval(() => { if (cur >= F.length - 1) stop(); else go(cur + 1); },
                      Math.max(10, 1000 * D.dt * D.stride));
};
for (const m of D.marks) {
  const b = document.createElement("button"); b.className = "mark";
  b.textContent = m.label + " (t = " + m.time + " s)";
  b.onclick = () => { stop(); go(m.frame); };
  document.getElementById("marks").appendChild(b);
}
if (F.length) go(0); else { world(); text("clock", "no ticks: " + D.ended); }
</script>
</body>
</html>
"""
