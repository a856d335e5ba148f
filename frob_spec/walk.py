"""Iterative walks over the node DAG (never recursive on user input)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from frob_spec.node import Node

__all__ = ["iter_nodes", "sensor_inputs"]


def _embedded(x: Any) -> Iterator[Node]:
    """Nodes hidden in plain-value arguments: tagged values, controllers, tuples."""
    if isinstance(x, Node):
        yield x
        return
    value = getattr(x, "value", None)  # event tags (`e.tag(b2)`) keep their value here
    if isinstance(value, Node):
        yield value
    writes = getattr(x, "writes", None)  # controllers
    if isinstance(writes, dict):
        yield from (w for w in writes.values() if isinstance(w, Node))
    if isinstance(x, tuple):
        for y in x:
            yield from _embedded(y)


def iter_nodes(*roots: Any) -> Iterator[Node]:
    """Every node reachable from ``roots``, each once, in depth-first order."""
    seen: set[int] = set()
    stack: list[Any] = list(reversed(roots))
    while stack:
        x = stack.pop()
        for n in _embedded(x):
            if id(n) in seen:
                continue
            seen.add(id(n))
            yield n
            stack.extend(reversed(n.args))
            if n.data is not None and not isinstance(n.data, (str, int, float, bool)):
                stack.append(n.data)


def sensor_inputs(*roots: Any) -> set[str]:
    """The names of the sensor inputs (behaviors and events) reachable from ``roots``."""
    return {n.data for n in iter_nodes(*roots) if n.op == "sensor"}
