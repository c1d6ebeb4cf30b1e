"""Progress of long steps on standard error: what is running and for how long.

Off by default for the library; the command line turns it on when standard error is a terminal
(or with ``--progress``; ``--no-progress`` turns it off). A step is shown only once it has run
for ``DELAY_S``: quick commands print nothing. On a terminal the line is redrawn in place
(``loading a320.yaml … 1.4 s``); elsewhere (``--progress`` into a log) one line is written when
a shown step ends. Steps nest: the line shows the outer step and the current inner one.

Standard output is never touched, so ``--json`` output stays machine-readable.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

DELAY_S = 1.0  # a step shorter than this prints nothing
TICK_S = 0.2

_state: dict[str, bool | None] = {"enabled": False}
_lock = threading.Lock()
_stack: list[str] = []


def configure(enabled: bool | None) -> None:
    """``True``: show progress; ``False``: never; ``None``: when standard error is a terminal."""
    _state["enabled"] = enabled


def enabled() -> bool:
    flag = _state["enabled"]
    if flag is None:
        try:
            return sys.stderr.isatty()
        except (AttributeError, ValueError):
            return False
    return bool(flag)


def _write(text: str) -> None:
    try:
        sys.stderr.write(text)
        sys.stderr.flush()
    except (OSError, ValueError):  # a closed or broken stream: progress is not worth an error
        pass


@contextmanager
def stage(text: str) -> Iterator[None]:
    """Show ``text`` with the elapsed time while the block runs (when progress is enabled)."""
    if not enabled():
        yield
        return
    with _lock:
        _stack.append(text)
        outer = len(_stack) == 1
    if not outer:  # the outer step's ticker shows it
        try:
            yield
        finally:
            with _lock:
                _stack.pop()
        return
    tty = _isatty()
    start = time.perf_counter()
    done = threading.Event()
    shown = threading.Event()

    def label() -> str:
        with _lock:
            return " › ".join(_stack)

    def tick() -> None:
        if done.wait(DELAY_S):
            return
        shown.set()
        while tty:
            _write(f"\r{label()} … {time.perf_counter() - start:.1f} s\x1b[K")
            if done.wait(TICK_S):
                return

    thread = threading.Thread(target=tick, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
        with _lock:
            _stack.pop()
        if shown.is_set():
            elapsed = time.perf_counter() - start
            _write(f"\r{text}: {elapsed:.1f} s\x1b[K\n" if tty else f"{text}: {elapsed:.1f} s\n")


def _isatty() -> bool:
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False
