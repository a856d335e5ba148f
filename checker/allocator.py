"""The C allocator's settings for a process that makes thousands of Z3 contexts.

A Z3 context allocates about 16 MB when it is made and frees it when it is deleted. With
glibc's defaults (a mmap threshold that adapts, and a heap trimmed back to the kernel
once 128 KB lies free at its top) that memory goes back to the kernel every time, and the
next context takes it again page by page: 4,100 page faults and 15-18 ms a context, a
fifth of a differential soak. Keeping freed memory in the heap makes a context 3 ms.

The memory is kept, not lost: it is reused by the next allocation, and a process's
address space limit (:mod:`frob_spec.limits`) still bounds it. On a C library without
``mallopt`` (not glibc) nothing is changed.
"""

from __future__ import annotations

import ctypes
import ctypes.util

__all__ = ["keep_freed_memory", "MMAP_THRESHOLD", "TRIM_THRESHOLD"]

_M_TRIM_THRESHOLD = -1  # glibc's mallopt parameters (malloc.h)
_M_MMAP_THRESHOLD = -3

MMAP_THRESHOLD = 32 * 2**20
"""Bytes from which a block is its own mapping (below it, blocks come from the heap)."""
TRIM_THRESHOLD = 256 * 2**20
"""Bytes free at the heap's top before they are given back to the kernel."""

_done = False


def keep_freed_memory() -> bool:
    """Set the allocator's thresholds once per process; whether they were set."""
    global _done
    if _done:
        return True
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
    except (OSError, AttributeError, TypeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    # a fixed mmap threshold also stops glibc adapting it (and the trim threshold with it)
    _done = bool(mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and \
        bool(mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD))
    return _done
