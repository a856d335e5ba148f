"""Pictures of a run, so people see what happened without reading JSON.

* :func:`plot_trajectory`: the world map (room, walls, doors, obstacles, movable
  objects, targets, named points, the ball's path) with the robot's path from the
  trace's per-tick ``world.pose``, where its sonars hit, and start and end markers.
* :func:`plot_timeline`: a Gantt chart like a model checker's simulator shows: one row
  per parallel branch with the active tasks as bars over time, one row per effector
  showing when it was written (conflicting ticks in red), and the events as markers.

The data each figure is drawn from is computed by plain functions
(:func:`trajectory_data`, :func:`timeline_bars`) that tests check directly. A trace is
a :class:`~frob_spec.trace.Trace` or a trace file, read tick by tick. PNG files are
written atomically (a temporary file, then ``os.replace``). Drawing uses matplotlib's
Agg backend, so no display is needed.
"""

from __future__ import annotations

import io
import math
import os
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from frob_spec.atomic import write_atomically
from frob_spec.trace import Trace, iter_trace

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from runtime.world import World

__all__ = [
    "Bar",
    "Timeline",
    "Trajectory",
    "timeline_bars",
    "trajectory_data",
    "plot_timeline",
    "plot_trajectory",
]

TraceLike = Trace | str | os.PathLike[str]

MAX_SONAR_POINTS = 4000
"""At most this many sonar hits are drawn (evenly spread over the run), to keep big runs light."""


# ---------------------------------------------------------------------------
# Reading


def _header_and_ticks(trace: TraceLike) -> tuple[dict[str, Any], Iterator[dict[str, Any]]]:
    """The header, and the tick records one at a time (a file is not held in memory)."""
    if isinstance(trace, Trace):
        return trace.header, iter(trace.ticks)
    records = iter_trace(trace, allow_incomplete=True)
    header = next(records)
    return header, (r for r in records if r["type"] == "tick")


# ---------------------------------------------------------------------------
# The timeline's data


@dataclass(frozen=True, slots=True)
class Bar:
    """One bar of the timeline: ``label`` on row ``row`` over ``[start, end)`` seconds."""

    row: str
    label: str
    start: float
    end: float


@dataclass
class Timeline:
    """What :func:`plot_timeline` draws.

    Attributes
    ----------
    tasks:
        Active tasks, on one row per parallel branch (``branch main``, ``branch 0``, ...).
    claims:
        When each effector was written, on one row per effector.
    conflicts:
        The ticks two writers hit one effector, on that effector's row.
    events:
        Each event's occurrence times, by event name.
    end:
        Where the time axis ends: the end of the last tick.
    """

    tasks: list[Bar] = field(default_factory=list)
    claims: list[Bar] = field(default_factory=list)
    conflicts: list[Bar] = field(default_factory=list)
    events: dict[str, list[float]] = field(default_factory=dict)
    end: float = 0.0

    @property
    def branch_rows(self) -> list[str]:
        """The task rows in order of first appearance."""
        return list(dict.fromkeys(b.row for b in self.tasks))

    @property
    def effector_rows(self) -> list[str]:
        """The effector rows, sorted."""
        return sorted({b.row for b in self.claims} | {b.row for b in self.conflicts})


class _Runs:
    """Contiguous runs of keys over ticks: a key present at consecutive ticks is one bar,
    from its first tick's time to the end of its last tick."""

    def __init__(self, dt: float) -> None:
        self.dt = dt
        self.open: dict[tuple[str, str], tuple[str, str, int, int]] = {}
        self.done: list[Bar] = []

    def tick(self, k: int, items: Iterable[tuple[tuple[str, str], str, str]]) -> None:
        """At tick ``k`` these ``(key, row, label)`` are present."""
        now = {key: (row, label) for key, row, label in items}
        for key in [key for key in self.open if key not in now]:
            self._close(key)
        for key, (row, label) in now.items():
            first = self.open[key][2] if key in self.open else k
            self.open[key] = (row, label, first, k)

    def _close(self, key: tuple[str, str]) -> None:
        row, label, first, last = self.open.pop(key)
        self.done.append(Bar(row, label, first * self.dt, (last + 1) * self.dt))

    def finish(self) -> list[Bar]:
        for key in list(self.open):
            self._close(key)
        return self.done


def timeline_bars(trace: TraceLike) -> Timeline:
    """The bars and markers of the timeline of ``trace``.

    A task is on the row of its parallel branch (the ``branch`` of its ``active``
    entry); a bar lasts while the same task (same path in the task tree) stays active
    at consecutive ticks. An effector's bar lasts while it is written at consecutive
    ticks; a conflict on ``heading+wheels`` marks both effectors.

    >>> from frob_spec.trace import Trace
    >>> tick = lambda k, act, out: {"tick": k, "time": k * 0.5, "active": act, "outputs": out,
    ...     "events": {}, "conflicts": []}
    >>> a = {"path": "p/turn", "task": "turn", "branch": "main", "file": "", "line": 1}
    >>> t = Trace({"dt": 0.5}, [tick(0, [a], {"speed": 0}), tick(1, [a], {}), tick(2, [], {})],
    ...           None)
    >>> tl = timeline_bars(t)
    >>> tl.tasks, tl.claims
    ([Bar(row='branch main', label='turn', start=0.0, end=1.0)], \
[Bar(row='speed', label='speed', start=0.0, end=0.5)])
    """
    header, ticks = _header_and_ticks(trace)
    dt = float(header["dt"])
    tasks, claims = _Runs(dt), _Runs(dt)
    timeline = Timeline()
    end = 0.0
    for rec in ticks:
        k = int(rec["tick"])
        t = k * dt
        end = t + dt
        tasks.tick(k, (((a["branch"], a["path"]), f"branch {a['branch']}", a["task"])
                       for a in rec["active"]))
        claims.tick(k, (((eff, ""), eff, eff) for eff in rec["outputs"]))
        for c in rec["conflicts"]:
            for eff in str(c["effector"]).split("+"):
                timeline.conflicts.append(Bar(eff, c["effector"], t, t + dt))
        for name in rec["events"]:
            timeline.events.setdefault(name, []).append(t)
    timeline.tasks = sorted(tasks.finish(), key=lambda b: (b.start, b.row, b.label))
    timeline.claims = sorted(claims.finish(), key=lambda b: (b.row, b.start))
    timeline.end = end
    return timeline


# ---------------------------------------------------------------------------
# The trajectory's data


@dataclass
class Trajectory:
    """What :func:`plot_trajectory` draws from the trace.

    Attributes
    ----------
    xs, ys:
        The robot's position at each tick (from ``world.pose``).
    start, end:
        The first and last pose ``(x, y, heading)``, or ``None`` for a trace without
        poses.
    sonar_hits:
        Where sonar rays hit, at most :data:`MAX_SONAR_POINTS` of them, evenly spread.
    objects_end:
        Each movable object's last recorded position.
    times:
        The time of each pose in ``xs`` / ``ys`` (the tick's ``time``).
    """

    xs: list[float] = field(default_factory=list)
    ys: list[float] = field(default_factory=list)
    start: tuple[float, float, float] | None = None
    end: tuple[float, float, float] | None = None
    sonar_hits: list[tuple[float, float]] = field(default_factory=list)
    objects_end: dict[str, tuple[float, float]] = field(default_factory=dict)
    times: list[float] = field(default_factory=list)

    def pose_at(self, t: float) -> tuple[float, float] | None:
        """The recorded position nearest in time to ``t`` (``None`` without poses)."""
        if not self.times:
            return None
        i = min(range(len(self.times)), key=lambda j: (abs(self.times[j] - t), j))
        return (self.xs[i], self.ys[i])


def trajectory_data(trace: TraceLike) -> Trajectory:
    """The robot's path, sonar hits and objects' end positions recorded in ``trace``.

    >>> from frob_spec.trace import Trace
    >>> w = lambda x: {"pose": [x, 0.0, 90.0], "sonar_hits": [[x, 1.0], None]}
    >>> t = Trace({"dt": 0.1}, [{"tick": k, "world": w(k / 10)} for k in range(3)], None)
    >>> d = trajectory_data(t)
    >>> d.xs, d.start, d.end, d.sonar_hits
    ([0.0, 0.1, 0.2], (0.0, 0.0, 90.0), (0.2, 0.0, 90.0), [(0.0, 1.0), (0.1, 1.0), (0.2, 1.0)])
    """
    _, ticks = _header_and_ticks(trace)
    out = Trajectory()
    hits: list[tuple[float, float]] = []
    stride = 1
    seen = 0
    for rec in ticks:
        w = rec.get("world")
        if not w:
            continue
        pose = w.get("pose")
        if pose is not None:
            x, y, h = (float(v) for v in pose)
            out.xs.append(x)
            out.ys.append(y)
            out.times.append(float(rec.get("time", 0.0)))
            if out.start is None:
                out.start = (x, y, h)
            out.end = (x, y, h)
        for hit in w.get("sonar_hits") or ():
            if hit is None:
                continue
            # keep every stride-th hit; when the sample is full, halve it and double
            # the stride, so a long run still gets an even spread in bounded memory
            if seen % stride == 0:
                hits.append((float(hit[0]), float(hit[1])))
                if len(hits) >= 2 * MAX_SONAR_POINTS:
                    hits = hits[::2]
                    stride *= 2
            seen += 1
        for name, pos in (w.get("objects") or {}).items():
            out.objects_end[name] = (float(pos[0]), float(pos[1]))
    if len(hits) > MAX_SONAR_POINTS:
        hits = hits[:: math.ceil(len(hits) / MAX_SONAR_POINTS)]
    out.sonar_hits = hits
    return out


# ---------------------------------------------------------------------------
# Drawing


def _figure(width: float, height: float) -> tuple[Figure, Axes]:
    from matplotlib.figure import Figure

    # a Figure without pyplot: no global state, no display, Agg when saved
    fig = Figure(figsize=(width, height), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    return fig, ax


def _save(fig: Figure, path: str | os.PathLike[str]) -> None:
    """Write ``fig`` as PNG to ``path`` atomically."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    png = io.BytesIO()
    fig.savefig(png, format="png", metadata={"Software": None})
    write_atomically(path, png.getvalue())


def _draw_world(ax: Axes, world: World) -> None:
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon, Rectangle

    from runtime.shapes import box_corners
    from runtime.world import Circle

    room = world.room
    (x0, y0), (x1, y1) = room.min, room.max
    th = room.wall_thickness
    ax.add_patch(Rectangle((x0 - th, y0 - th), x1 - x0 + 2 * th, y1 - y0 + 2 * th,
                           facecolor="0.35", edgecolor="none", zorder=0))
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="white", edgecolor="none",
                           zorder=0))
    for wall in world.walls:
        ax.plot([wall.a[0], wall.b[0]], [wall.a[1], wall.b[1]], color="0.35",
                linewidth=max(1.5, wall.thickness * 40), solid_capstyle="butt", zorder=1)
    for d in world.doors:
        ax.plot([d.a[0], d.b[0]], [d.a[1], d.b[1]], color="saddlebrown",
                linestyle="-" if not d.open else ":", linewidth=3 if not d.open else 1.5,
                zorder=2)
        ax.annotate(d.name, d.centre, fontsize=7, color="saddlebrown", ha="center",
                    va="bottom", zorder=6)
    for o in world.obstacles:
        if isinstance(o, Circle):
            ax.add_patch(CirclePatch((o.x, o.y), o.radius, facecolor="0.6", edgecolor="0.3",
                                     zorder=2))
        else:
            ax.add_patch(Polygon(box_corners(o), closed=True, facecolor="0.6",
                                 edgecolor="0.3", zorder=2))
    for m in world.objects:
        ax.add_patch(CirclePatch((m.x, m.y), m.radius, facecolor="none", edgecolor="tab:orange",
                                 linestyle="--", zorder=3))
        ax.annotate(m.name, (m.x, m.y + m.radius), fontsize=7, color="tab:orange",
                    ha="center", va="bottom", zorder=6)
    for t in world.targets:
        ax.plot([t.x], [t.y], marker="X", color="tab:purple", markersize=8, zorder=4)
        ax.annotate(t.name, (t.x, t.y), fontsize=7, color="tab:purple",
                    xytext=(4, 4), textcoords="offset points", zorder=6)
    for name, (px, py) in sorted(world.points.items()):
        ax.plot([px], [py], marker="*", color="tab:green", markersize=9, zorder=4)
        ax.annotate(name, (px, py), fontsize=7, color="tab:green",
                    xytext=(4, -8), textcoords="offset points", zorder=6)
    if world.ball is not None:
        b = world.ball
        if b.path:
            ax.plot([w[1] for w in b.path], [w[2] for w in b.path], color="tab:red",
                    linestyle=":", linewidth=1, zorder=3, label="ball path")
        ax.add_patch(CirclePatch((b.x, b.y), b.radius, facecolor="none", edgecolor="tab:red",
                                 zorder=3))
    pad = th + 0.2
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)


def _robot_marker(ax: Axes, pose: tuple[float, float, float], radius: float, color: str,
                  label: str) -> None:
    from matplotlib.patches import Circle as CirclePatch

    x, y, h = pose
    ax.add_patch(CirclePatch((x, y), radius, facecolor=color, alpha=0.35, edgecolor=color,
                             zorder=7, label=label))
    ax.plot([x, x + radius * math.cos(math.radians(h))],
            [y, y + radius * math.sin(math.radians(h))], color=color, linewidth=2, zorder=8)


def plot_trajectory(trace: TraceLike, world: World, path: str | os.PathLike[str],
                    marks: Sequence[tuple[float, str]] = ()) -> Trajectory:
    """Draw the robot's path over the world map and write it as PNG to ``path``.

    Parameters
    ----------
    trace:
        A trace (or trace file) with per-tick ``world`` snapshots, as the executor records.
    world:
        The world the run was in.
    path:
        The PNG file; written atomically.
    marks:
        ``(time, label)`` pairs: the robot's position at each time is marked with a red
        cross and the label (a violation, a divergence).

    Returns
    -------
    Trajectory
        The data the figure was drawn from.
    """
    data = trajectory_data(trace)
    fig, ax = _figure(7.0, 7.0)
    _draw_world(ax, world)
    if data.sonar_hits:
        ax.scatter([h[0] for h in data.sonar_hits], [h[1] for h in data.sonar_hits], s=5,
                   color="tab:cyan", alpha=0.5, zorder=4, label="sonar hits", linewidths=0)
    if data.xs:
        ax.plot(data.xs, data.ys, color="tab:blue", linewidth=1.2, zorder=5, label="path")
    radius = world.robot.radius
    if data.start is not None:
        _robot_marker(ax, data.start, radius, "tab:green", "start")
    if data.end is not None:
        _robot_marker(ax, data.end, radius, "tab:red", "end")
    for ox, oy in data.objects_end.values():
        ax.plot([ox], [oy], marker="o", color="tab:orange", markersize=5, zorder=6)
    for i, (t, label) in enumerate(marks):
        at = data.pose_at(t)
        if at is not None:
            ax.plot([at[0]], [at[1]], marker="X", color="red", markersize=10, zorder=9)
            # each label one line below the last, so marks at one place stay readable
            ax.annotate(label, at, fontsize=7, color="red", xytext=(6, 6 - 9 * i),
                        textcoords="offset points", zorder=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(world.name or world.source, fontsize=10)
    if ax.get_legend_handles_labels()[0]:  # a trace without poses has nothing to explain
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    _save(fig, path)
    return data


def plot_timeline(trace: TraceLike, path: str | os.PathLike[str],
                  marks: Sequence[tuple[float, str]] = ()) -> Timeline:
    """Draw the Gantt chart of ``trace`` and write it as PNG to ``path``.

    Rows from the top: one per parallel branch (task bars, labelled with the task),
    one per effector (grey while written, red where two writers conflicted), and one
    for the events (a marker per occurrence, one colour per event). Each of ``marks``,
    ``(time, label)``, is a red vertical line at that time with its label on top.

    Returns
    -------
    Timeline
        The data the figure was drawn from.
    """
    tl = timeline_bars(trace)
    branches, effectors = tl.branch_rows, tl.effector_rows
    event_names = sorted(tl.events)
    rows = branches + effectors + (["events"] if event_names else [])
    fig, ax = _figure(11.0, max(2.5, 0.45 * len(rows) + 1.5))
    y_of = {r: len(rows) - 1 - i for i, r in enumerate(rows)}
    palette = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
               "tab:olive", "tab:cyan"]
    colours: dict[str, str] = {}
    span = max(tl.end, 1e-9)
    by_row: dict[str, list[Bar]] = {}
    for b in tl.tasks:
        by_row.setdefault(b.row, []).append(b)
    for row, bars in by_row.items():
        for b in bars:
            colour = colours.setdefault(b.label, palette[len(colours) % len(palette)])
            ax.broken_barh([(b.start, b.end - b.start)], (y_of[row] - 0.4, 0.8),
                           facecolors=colour, edgecolors="white", linewidth=0.5)
            if (b.end - b.start) / span > 0.04:  # label bars wide enough to hold text
                ax.text((b.start + b.end) / 2, y_of[row], b.label, ha="center", va="center",
                        fontsize=7, color="white", clip_on=True)
    for row in effectors:
        claims = [(b.start, b.end - b.start) for b in tl.claims if b.row == row]
        ax.broken_barh(claims, (y_of[row] - 0.3, 0.6), facecolors="0.6")
        clashes = [(b.start, b.end - b.start) for b in tl.conflicts if b.row == row]
        if clashes:
            ax.broken_barh(clashes, (y_of[row] - 0.3, 0.6), facecolors="red")
    markers = "ov^sDP*X"
    for i, name in enumerate(event_names):
        times = tl.events[name]
        ax.plot(times, [y_of["events"]] * len(times), linestyle="none",
                marker=markers[i % len(markers)], markersize=6, label=name,
                color=palette[i % len(palette)])
    ax.set_yticks([y_of[r] for r in rows])
    ax.set_yticklabels([f"effector {r}" if r in effectors else r for r in rows], fontsize=8)
    ax.set_ylim(-0.7, len(rows) - 0.3)
    for i, (t, label) in enumerate(marks):
        span = max(span, t)
        ax.axvline(t, color="red", linewidth=1.2, zorder=5)
        # labels stacked upwards, so marks close in time stay readable
        ax.text(t, len(rows) - 0.35 + 0.25 * i, f" {label}", color="red", fontsize=7,
                ha="left", va="bottom", clip_on=False)
    ax.set_xlim(0.0, span)
    ax.set_xlabel("time (s)")
    ax.grid(axis="x", color="0.9")
    if event_names:
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    fig.tight_layout()
    _save(fig, path)
    return tl
