"""'Did you mean ...?' hints for misspelt names."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def closest(word: str, candidates: Iterable[str]) -> str | None:
    """The candidate closest to ``word`` (case-insensitive), or None when nothing is close."""
    pool = list(candidates)
    lowered = {c.lower(): c for c in pool}
    hits = difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)
    return lowered[hits[0]] if hits else None


def did_you_mean(word: str, candidates: Iterable[str]) -> str:
    """``"; did you mean 'efficiency'?"`` or ``""`` when no candidate is close."""
    hit = closest(word, (c for c in candidates if c != word))  # never the word itself
    return f"; did you mean '{hit}'?" if hit else ""
