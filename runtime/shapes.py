"""pymunk shapes of a world's static bodies, shared by validation and the physics plant.

A wall or door is a segment whose radius is half its thickness; a box is a
(rotated) polygon; a circle obstacle a circle. The room is enclosed by four
walls lying just outside its bounds, so the free floor is exactly the bounds.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import pymunk

from runtime.world import Box, Circle, Door, Obstacle, Room, Wall

__all__ = ["ALL", "box_corners", "obstacle_shape", "segment_shape", "enclosure", "enclosure_walls",
           "overlaps", "disc_penetration"]

ALL = pymunk.ShapeFilter()  # a filter that lets every shape through


def box_corners(box: Box) -> list[tuple[float, float]]:
    """The four corners of ``box``, counter-clockwise, in world coordinates."""
    c, s = math.cos(math.radians(box.angle)), math.sin(math.radians(box.angle))
    hw, hh = box.width / 2.0, box.height / 2.0
    return [(box.x + c * px - s * py, box.y + s * px + c * py)
            for px, py in ((-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh))]


def obstacle_shape(obstacle: Obstacle, body: pymunk.Body) -> pymunk.Shape:
    """The shape of a box or circle obstacle on ``body`` (a static body at the origin)."""
    if isinstance(obstacle, Circle):
        return pymunk.Circle(body, obstacle.radius, (obstacle.x, obstacle.y))
    return pymunk.Poly(body, box_corners(obstacle))


def segment_shape(part: Wall | Door, body: pymunk.Body) -> pymunk.Segment:
    """A wall or (closed) door as a thick segment on ``body``."""
    return pymunk.Segment(body, part.a, part.b, part.thickness / 2.0)


def enclosure_walls(room: Room) -> list[Wall]:
    """The four walls around ``room``, offset outwards so their inner faces are the bounds."""
    (x0, y0), (x1, y1) = room.min, room.max
    t = room.wall_thickness
    h = t / 2.0
    # extended by the thickness at both ends so the corners are closed
    return [Wall("room.south", (x0 - t, y0 - h), (x1 + t, y0 - h), t),
            Wall("room.north", (x0 - t, y1 + h), (x1 + t, y1 + h), t),
            Wall("room.west", (x0 - h, y0 - t), (x0 - h, y1 + t), t),
            Wall("room.east", (x1 + h, y0 - t), (x1 + h, y1 + t), t)]


def enclosure(room: Room, body: pymunk.Body) -> Iterator[pymunk.Segment]:
    """Shapes of :func:`enclosure_walls` on ``body``."""
    for wall in enclosure_walls(room):
        yield segment_shape(wall, body)


def overlaps(space: pymunk.Space, shape: pymunk.Shape) -> list[pymunk.Shape]:
    """Shapes in ``space`` that ``shape`` touches or overlaps (shrink it to ignore touching)."""
    return [info.shape for info in space.shape_query(shape)]


def disc_penetration(space: pymunk.Space, x: float, y: float, radius: float,
                     shape_filter: pymunk.ShapeFilter = ALL) -> float:
    """How deep (m) a disc at ``(x, y)`` reaches into the nearest shape of ``space``; 0 if clear.

    Measured from the centre's signed distance to the nearest surface (negative
    inside a shape), which, unlike a contact set, stays exact for a disc whose
    centre lies deep inside.
    """
    info = space.point_query_nearest((x, y), radius, shape_filter)
    if info is None:
        return 0.0
    return max(0.0, radius - info.distance)
