"""Do-notation for tasks: generator functions, decorated with :func:`task`.

Inside a task generator, ``x = yield t`` runs the task ``t`` and binds its
result; ``return v`` ends with the result ``v``; ``return t2`` (returning a
*task*) is a tail call: the generator's task becomes ``t2``, so recursive
loops written as ``return loop()`` run in constant space. A ``TaskException``
raised by a yielded task is raised at the ``yield``, so ancestors handle it
with ``try`` / ``except``.

Calling a decorated function builds a task; nothing runs until the task is
started, so a task may refer to itself::

    @task
    def patrol(n):
        while n != 0:
            n -= 1
            yield turn_to(180)
            yield move(1.0)

A plain (non-generator) function decorated with :func:`task` is called when
its task starts and must return a task; that too allows recursion.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any, ParamSpec

from frob_spec.source import SourceLoc, caller_loc
from frob_spec.task import Task

__all__ = ["task", "TaskFunction"]

P = ParamSpec("P")


class TaskFunction:
    """What :func:`task` returns: calling it gives a :class:`Task`."""

    def __init__(self, fn: Callable[..., Any]) -> None:
        functools.update_wrapper(self, fn)
        self.fn = fn
        self.generator = inspect.isgeneratorfunction(fn)
        code = fn.__code__
        self.def_loc = SourceLoc(code.co_filename, code.co_firstlineno)

    def __call__(self, *args: Any, **kwargs: Any) -> Task:
        return Task("do", (), (self.fn, args, kwargs, self.fn.__name__, self.generator,
                               self.def_loc), caller_loc())

    def __repr__(self) -> str:
        return f"<task function {self.fn.__name__}>"


def task(fn: Callable[P, Any]) -> Callable[P, Task]:
    """Make a task constructor of a generator function (or a function returning a task)."""
    return TaskFunction(fn)  # type: ignore[return-value]
