"""Let the C allocator keep freed memory for reuse (glibc), instead of returning it at once.

A solve allocates and frees hundreds of arrays of one size (one per node and time grid, ~0.5 MiB
for 72 001 points). By default glibc serves such blocks with ``mmap`` or gives the top of its heap
back to the system as soon as it is free (thresholds of 128 KiB that adapt slowly); every new block
then costs a page fault per 4 KiB page when first written, which on virtual machines is ~2 µs each:
several times the cost of the arithmetic on the array. Raising the two thresholds makes freed
blocks available to the next node instead, so a solve touches fresh memory only for what it keeps.

Opt-in: the setting is the whole process's, so a library call leaves it alone unless asked.
``keep_freed_memory(True)`` applies it (once per process; it stays); the solver and the Monte
Carlo chunks call ``keep_freed_memory()``, which applies it only when the environment variable
``POWERGRAPH_KEEP_FREED_MEMORY=1`` is set (default: off in a library call; the ``powergraph``
command line, an application that owns its process, and powergraph's Monte Carlo worker
processes apply it unless :func:`declined`: ``=0`` opts out there too). The process then holds up to
:data:`TRIM_THRESHOLD_BYTES` of freed memory for later reuse. Elsewhere than glibc (macOS,
Windows, musl) this does nothing. What it saves depends on the network: on the 240-node
benchmark (one ~0.5 MiB array per node, most freed during the solve) the page faults of a warm
solve fall from thousands to ~0; on the shipped A320 (whose result keeps most of its arrays) they
stay near 71 000 either way and the solve time is the same (benchmarks/README.md).
"""

from __future__ import annotations

import ctypes
import os
import sys

__all__ = ["MMAP_THRESHOLD_BYTES", "TRIM_THRESHOLD_BYTES", "declined", "keep_freed_memory",
           "never_trim", "requested"]

#: Blocks below this come from the heap (reusable), not from their own mapping: glibc's own
#: upper bound for its adaptive threshold.
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
#: Free memory at the top of the heap kept for reuse rather than returned to the system.
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024

_M_TRIM_THRESHOLD, _M_TOP_PAD, _M_MMAP_THRESHOLD = -1, -2, -3  # from glibc's malloc.h

_state: list[bool] = []  # the outcome, once tried


def requested() -> bool:
    """Whether ``POWERGRAPH_KEEP_FREED_MEMORY=1`` asks the solver to tune the allocator."""
    return os.environ.get("POWERGRAPH_KEEP_FREED_MEMORY", "0").strip().lower() in ("1", "true", "yes", "on")


def declined() -> bool:
    """Whether ``POWERGRAPH_KEEP_FREED_MEMORY`` is 0 (or false, no, off): leave the allocator
    alone even in the processes powergraph owns (the command line, Monte Carlo workers)."""
    value = os.environ.get("POWERGRAPH_KEEP_FREED_MEMORY", "").strip().lower()
    return value in ("0", "false", "no", "off")


def keep_freed_memory(enable: bool | None = None) -> bool:
    """Raise glibc's mmap and trim thresholds, once per process; whether they are raised.

    ``enable=True`` applies the tuning now; ``None`` (what the solver calls) applies it only when
    :func:`requested`, and otherwise leaves the allocator as it is; ``False`` never applies it
    (it reports whether an earlier call did: the setting cannot be taken back).
    """
    if _state:
        return _state[0]
    if not (enable or (enable is None and requested())):
        return False
    _state.append(False)
    done = _mallopt((_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES),
                    (_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES))
    _state[0] = done
    return done


def never_trim() -> bool:
    """Keep every freed block for reuse (no trim threshold, a 64 MiB top pad); whether set.

    For a process that reaches its peak memory early and stays there, as a Monte Carlo process
    does in its first chunk: above :data:`TRIM_THRESHOLD_BYTES` of free memory glibc would give
    the top of the heap back at the end of each chunk, and the next chunk would fault it in
    again page by page. The caller decides when (after :func:`keep_freed_memory`)."""
    return _mallopt((_M_TRIM_THRESHOLD, 2**31 - 1), (_M_TOP_PAD, 64 * 1024 * 1024))


def _mallopt(*settings: tuple[int, int]) -> bool:
    """glibc's ``mallopt(option, value)`` for each setting in order, until one fails; whether all
    took (False elsewhere than glibc on Linux)."""
    if sys.platform != "linux":
        return False
    try:
        mallopt = ctypes.CDLL("libc.so.6").mallopt
    except (OSError, AttributeError):  # not glibc
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    return all(mallopt(option, value) == 1 for option, value in settings)
