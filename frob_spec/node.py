"""The one AST every back end walks: behaviors, events and tasks are nodes.

A node is inert data: an ``op`` tag naming the construct, its ``args`` (child
nodes or plain values), op-specific ``data`` and the spec line it was written on.
Back ends (the reference evaluator, the static explorer, the checker's lowering,
the DOT renderer) each dispatch on ``op`` in one table of their own.
"""

from __future__ import annotations

from typing import Any

from frob_spec.source import SourceLoc

__all__ = ["Node", "NO_EVENT", "NoEvent"]


class NoEvent:
    """The value of an event stream at a tick where it does not occur."""

    _instance: NoEvent | None = None

    def __new__(cls) -> NoEvent:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "_"

    def __bool__(self) -> bool:
        return False


NO_EVENT = NoEvent()


class Node:
    """Base of :class:`Behavior`, :class:`Event` and :class:`Task`."""

    __slots__ = ("op", "args", "data", "loc")

    op: str
    args: tuple[Any, ...]
    data: Any
    loc: SourceLoc

    def __init__(self, op: str, args: tuple[Any, ...], data: Any, loc: SourceLoc) -> None:
        self.op = op
        self.args = args
        self.data = data
        self.loc = loc

    def children(self) -> tuple[Node, ...]:
        """The child nodes (plain-value arguments left out)."""
        return tuple(a for a in self.args if isinstance(a, Node))

    # Identity semantics: behaviors overload ``==`` to build comparisons, so
    # nodes are hashed and compared by identity everywhere.
    __hash__ = object.__hash__
