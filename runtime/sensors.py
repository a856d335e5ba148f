"""The robot's sensors, read from the pymunk space once per tick.

Conventions (the same as :class:`frob_spec.kinematic.KinematicRobot`): headings
and bearings in degrees counter-clockwise, bearings relative to the robot's
heading in [-180, 180); distances in metres.

* :class:`SonarRing`: one ray per angle, cast from the robot's centre by
  ``segment_query_first`` with a filter that leaves out the robot's own shape;
  a reading is the free distance from the robot's *rim* (where a real sonar
  sits) to the first surface, ``sonar_range`` when nothing is in range, plus
  optional seeded Gaussian noise. ``front`` is the least reading within 15
  degrees of straight ahead.
* :class:`Odometry`: the pose integrated from the body's motion each tick, with
  an optional seeded heading drift (a random walk of ``odometry_drift`` deg per
  square-root metre travelled).
* :class:`StuckDetector`: commanded against actual motion over a window.
* :class:`Bumpers`: a contact beginning between the robot and anything.
* :class:`Camera`: objects, targets and the ball within the field of view and
  range and not hidden behind a static body, as (distance, bearing) from the
  robot's centre sorted by distance; and the offset of the nearest open door.
"""

from __future__ import annotations

import math
import random
from collections import deque
from collections.abc import Iterable, Sequence
from typing import Any

import pymunk

from frob_spec.primitives import angle_diff
from frob_spec.ticks import nearest_tick
from runtime.body import ROBOT_CATEGORY, STATIC_CATEGORY, RobotBody
from runtime.shapes import disc_penetration
from runtime.world import RobotParams

__all__ = ["RayCaster", "SonarRing", "Odometry", "StuckDetector", "Bumpers", "Camera",
           "FRONT_HALF_ANGLE", "SONAR_FILTER", "OCCLUSION_FILTER", "ROBOT_COLLISION_TYPE"]

FRONT_HALF_ANGLE = 15.0  # deg: the sonars that make up ``front``
ROBOT_COLLISION_TYPE = 1

# everything but the robot itself
SONAR_FILTER = pymunk.ShapeFilter(mask=pymunk.ShapeFilter.ALL_MASKS() ^ ROBOT_CATEGORY)
# only static bodies (walls, obstacles, closed doors) hide things from the camera
OCCLUSION_FILTER = pymunk.ShapeFilter(mask=STATIC_CATEGORY)


class RayCaster:
    """``segment_query_first`` for one filter, without pymunk's per-call wrapping.

    A sonar ring casts several rays every tick; pymunk's Python wrapper builds a
    query-info object, a shape lookup and two vectors per call, five times the
    cost of the query itself. This calls Chipmunk through pymunk's own cffi
    binding with one preallocated result, and falls back to the public method
    if that binding is not there.
    """

    def __init__(self, space: pymunk.Space, shape_filter: pymunk.ShapeFilter) -> None:
        self.space = space
        self.filter = shape_filter
        try:
            from pymunk._chipmunk import ffi, lib
        except ImportError:  # pragma: no cover - another pymunk build
            self._fast = False
            return
        self._fast = True
        self._null = ffi.NULL
        self._info = ffi.new("cpSegmentQueryInfo *")
        self._cfilter = ffi.new("cpShapeFilter *", tuple(shape_filter))[0]
        self._query = lib.cpSpaceSegmentQueryFirst
        self._pinfo = ffi.new("cpPointQueryInfo *")
        self._nearest = lib.cpSpacePointQueryNearest

    def cast(self, start: tuple[float, float],
             end: tuple[float, float]) -> tuple[float, float, float] | None:
        """``(alpha, x, y)`` of the first hit along ``start -> end``, or ``None``."""
        if self._fast:
            info = self._info
            # the space's handle is read each call: pymunk may not keep one for its lifetime
            if self._query(self.space._space, start, end, 0.0, self._cfilter,
                           info) == self._null:
                return None
            return (info.alpha, info.point.x, info.point.y)
        hit = self.space.segment_query_first(start, end, 0.0, self.filter)
        return None if hit is None else (hit.alpha, hit.point.x, hit.point.y)

    def depth(self, x: float, y: float, radius: float) -> float:
        """How deep a disc at ``(x, y)`` reaches into the nearest shape (as
        :func:`runtime.shapes.disc_penetration`)."""
        if self._fast:
            info = self._pinfo
            if self._nearest(self.space._space, (x, y), radius, self._cfilter,
                             info) == self._null:
                return 0.0
            return max(0.0, radius - info.distance)
        return disc_penetration(self.space, x, y, radius, self.filter)


class SonarRing:
    """The sonar ring of ``robot``; :meth:`read` casts every ray."""

    def __init__(self, space: pymunk.Space, robot: RobotBody, params: RobotParams,
                 rng: random.Random) -> None:
        self.space = space
        self.robot = robot
        self.angles = tuple(math.radians(a) for a in params.sonar_angles)
        self.range = params.sonar_range
        self.noise = params.sonar_noise
        self.rng = rng
        self._rays = RayCaster(space, SONAR_FILTER)
        self._reach = params.radius + params.sonar_range
        self._front = tuple(i for i, a in enumerate(params.sonar_angles)
                            if abs(angle_diff(a, 0.0)) <= FRONT_HALF_ANGLE)
        self.ranges: tuple[float, ...] = tuple(self.range for _ in self.angles)
        self.hits: list[tuple[float, float]] = []  # world points the rays hit, for the trace

    def read(self) -> tuple[float, ...]:
        """Cast every ray now; the readings (also kept in :attr:`ranges`)."""
        body = self.robot.body
        x, y = body.position
        a0 = body.angle
        reach, radius, rng_max = self._reach, self.robot.radius, self.range
        cast = self._rays.cast
        out = []
        hits = []
        for a in self.angles:
            ca, sa = math.cos(a0 + a), math.sin(a0 + a)
            hit = cast((x, y), (x + reach * ca, y + reach * sa))
            if hit is None:
                r = rng_max
            else:
                r = max(0.0, hit[0] * reach - radius)
                hits.append((hit[1], hit[2]))
            if self.noise > 0.0:
                r = min(rng_max, max(0.0, r + self.rng.gauss(0.0, self.noise)))
            out.append(r)
        self.ranges = tuple(out)
        self.hits = hits
        return self.ranges

    @property
    def front(self) -> float:
        """The least reading within 15 degrees of ahead (``sonar_range`` without such a sonar)."""
        r = self.ranges
        return min((r[i] for i in self._front), default=self.range)


class Odometry:
    """Dead reckoning: the pose from the body's motion, with optional seeded heading drift."""

    def __init__(self, params: RobotParams, rng: random.Random) -> None:
        self.drift = params.odometry_drift
        self.rng = rng
        self.x, self.y = params.x, params.y
        self.heading = params.heading % 360.0
        self._error = 0.0  # deg: accumulated heading error
        self._last: tuple[float, float] | None = None

    def update(self, x: float, y: float, angle: float) -> None:
        """Integrate the body's motion to true pose ``(x, y, angle rad)`` since the last call."""
        true_heading = math.degrees(angle)
        if self.drift == 0.0:  # exact: no error to integrate
            self.x, self.y, self.heading = x, y, true_heading % 360.0
            return
        if self._last is None:
            self._last = (x, y)
        lx, ly = self._last
        ds = math.hypot(x - lx, y - ly)
        if ds > 0.0:
            self._error += self.rng.gauss(0.0, self.drift * math.sqrt(ds))
        # the step as the robot measured it: its length, turned by the accumulated error
        step_dir = math.atan2(y - ly, x - lx) + math.radians(self._error)
        self.x += ds * math.cos(step_dir)
        self.y += ds * math.sin(step_dir)
        self.heading = (true_heading + self._error) % 360.0
        self._last = (x, y)


class StuckDetector:
    """``stuck`` occurs when, over ``window`` seconds, the robot moved less than ``ratio`` of
    what it was commanded to (at least ``min_travel`` m); once, until it moves freely again.

    Motion counts translation plus rotation at the rim (``radius * |dtheta|``), so a
    robot pinned while turning is stuck too.
    """

    def __init__(self, dt: float, radius: float, window: float = 0.5, ratio: float = 0.2,
                 min_travel: float = 0.05) -> None:
        self.n = max(1, nearest_tick(window, dt))
        self.radius = radius
        self.ratio = ratio
        self.min_travel = min_travel
        self._cmd: deque[float] = deque()
        self._act: deque[float] = deque()
        self._sum_cmd = 0.0
        self._sum_act = 0.0
        self._armed = True

    def update(self, commanded: float, actual: float) -> bool:
        """Add one tick's commanded and actual motion (m); whether ``stuck`` occurs now."""
        self._cmd.append(commanded)
        self._act.append(actual)
        self._sum_cmd += commanded
        self._sum_act += actual
        if len(self._cmd) > self.n:
            self._sum_cmd -= self._cmd.popleft()
            self._sum_act -= self._act.popleft()
        if len(self._cmd) < self.n or self._sum_cmd < self.min_travel:
            return False
        if self._sum_act < self.ratio * self._sum_cmd:
            fire, self._armed = self._armed, False
            return fire
        if self._sum_act > 0.5 * self._sum_cmd:  # moving freely again: the next stall counts
            self._armed = True
        return False


class Bumpers:
    """Contact sensing: :meth:`take` gives the bearing (deg) of a contact that began since
    the last call, or ``None``. Only the first contact of a tick is reported."""

    def __init__(self, space: pymunk.Space, robot: RobotBody) -> None:
        self.robot = robot
        self._bearing: float | None = None
        robot.shape.collision_type = ROBOT_COLLISION_TYPE
        space.on_collision(ROBOT_COLLISION_TYPE, None, begin=self._begin)

    def _begin(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        if self._bearing is None and arbiter.contact_point_set.points:
            p = arbiter.contact_point_set.points[0].point_a
            b = self.robot.body
            world = math.degrees(math.atan2(p.y - b.position.y, p.x - b.position.x))
            self._bearing = angle_diff(world, math.degrees(b.angle))

    def take(self) -> float | None:
        bearing, self._bearing = self._bearing, None
        return bearing


class Camera:
    """The camera: what lies within half the field of view of ahead, within range, in sight."""

    def __init__(self, space: pymunk.Space, params: RobotParams) -> None:
        self.space = space
        self.half_fov = params.camera_fov / 2.0
        self.range = params.camera_range
        self.near = params.radius  # nearer than this a thing is under the robot: any bearing
        self.on = True
        self.failed = False

    @property
    def working(self) -> bool:
        return self.on and not self.failed

    def _visible(self, x: float, y: float, heading: float, px: float,
                 py: float) -> tuple[float, float] | None:
        d = math.hypot(px - x, py - y)
        if d > self.range:
            return None
        b = angle_diff(math.degrees(math.atan2(py - y, px - x)), heading) if d > 0 else 0.0
        if abs(b) > self.half_fov and d > self.near:
            return None
        if d > 0 and self.space.segment_query_first((x, y), (px, py), 0.0,
                                                    OCCLUSION_FILTER) is not None:
            return None
        return (d, b)

    def see(self, x: float, y: float, heading: float,
            points: Iterable[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
        """(distance, bearing) of each visible point, nearest first."""
        if not self.working:
            return ()
        seen = [v for px, py in points if (v := self._visible(x, y, heading, px, py)) is not None]
        seen.sort()
        return tuple(seen)

    def see_one(self, x: float, y: float, heading: float,
                point: tuple[float, float] | None) -> tuple[float, float] | None:
        """(distance, bearing) of ``point`` if visible, else ``None``."""
        if point is None or not self.working:
            return None
        return self._visible(x, y, heading, point[0], point[1])

    def door_offset(self, x: float, y: float, heading: float,
                    centres: Sequence[tuple[float, float]]) -> float | None:
        """Metres the nearest visible door centre lies left of the robot's axis, or ``None``."""
        if not self.working:
            return None
        best: tuple[float, float] | None = None
        h = math.radians(heading)
        for cx, cy in centres:
            v = self._visible(x, y, heading, cx, cy)
            if v is not None and (best is None or v[0] < best[0]):
                lateral = -(cx - x) * math.sin(h) + (cy - y) * math.cos(h)
                best = (v[0], lateral)
        return None if best is None else best[1]
