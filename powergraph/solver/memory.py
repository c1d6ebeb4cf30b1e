"""Let the C allocator keep freed memory for reuse (glibc), instead of returning it at once.

A solve allocates and frees hundreds of arrays of one size (one per node and time grid, ~0.5 MiB
for 72 001 points). By default glibc serves such blocks with ``mmap`` or gives the top of its heap
back to the system as soon as it is free (thresholds of 128 KiB that adapt slowly); every new block
then costs a page fault per 4 KiB page when first written, which on virtual machines is ~2 µs each:
several times the cost of the arithmetic on the array. Raising the two thresholds makes freed
blocks available to the next node instead, so a solve touches fresh memory only for what it keeps.

The process then holds up to :data:`TRIM_THRESHOLD_BYTES` of freed memory for later reuse. Set
``POWERGRAPH_KEEP_FREED_MEMORY=0`` to leave the allocator alone. Elsewhere than glibc (macOS,
Windows, musl) this does nothing.
"""

from __future__ import annotations

import ctypes
import os
import sys

__all__ = ["MMAP_THRESHOLD_BYTES", "TRIM_THRESHOLD_BYTES", "keep_freed_memory"]

#: Blocks below this come from the heap (reusable), not from their own mapping: glibc's own
#: upper bound for its adaptive threshold.
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
#: Free memory at the top of the heap kept for reuse rather than returned to the system.
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024

_M_TRIM_THRESHOLD = -1  # from glibc's malloc.h
_M_MMAP_THRESHOLD = -3

_state: list[bool] = []  # the outcome, once tried


def keep_freed_memory() -> bool:
    """Raise glibc's mmap and trim thresholds once per process; whether it took effect."""
    if _state:
        return _state[0]
    _state.append(False)
    if os.environ.get("POWERGRAPH_KEEP_FREED_MEMORY", "1") == "0" or sys.platform != "linux":
        return False
    try:
        mallopt = ctypes.CDLL("libc.so.6").mallopt
    except (OSError, AttributeError):  # not glibc
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    done = (mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
            and mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) == 1)
    _state[0] = done
    return done
