"""A long fuzz campaign over mutated architecture files (not a pytest test).

Generates ``--cases`` mutated file trees with ``tests/fuzz/mutations.py`` (from the embedded seeds,
``architectures/*.yaml`` and, unless ``--no-harvest``, every architecture string in ``tests/``),
runs ``powergraph validate`` on most and ``powergraph solve --json`` on a fraction, and checks
each ending: exit 0, or exit 1 with one ``FILE:LINE:COL: error: path: message`` line per problem.
Anything else (traceback, internal error, unlocated line, other exit status, crash, timeout,
memory blow-up, non-JSON output) is a failure, saved with its files and a README for reproduction.

Cases run in worker processes (``--workers``), each with its address space limited to
``--memory-mb`` and each case to ``--timeout`` seconds; a worker that crashes or hangs is killed
and replaced, and the case is reported as such. Case N depends only on ``--seed`` and N:
``--only N`` reruns one case in this process and prints it.

Usage::

    cd /work/main && python3 benchmarks/fuzz.py --cases 10000 [--seed 0] [--workers 2]
        [--solve-fraction 0.1] [--timeout 30] [--memory-mb 3072] [--out benchmarks/out/fuzz]
        [--keep-known 3] [--no-harvest] [--ci-limits] [--only N [--command solve]]

Exit status: 0 when no new failure was found (failures matching ``mutations.KNOWN_BUGS`` are
counted and reported, not fatal), 1 otherwise.
"""

from __future__ import annotations

import argparse
import collections
import multiprocessing as mp
import os
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
for entry in (ROOT / "tests" / "fuzz", ROOT):
    if str(entry) not in sys.path:
        sys.path.insert(0, str(entry))
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # smaller address space per worker
os.environ.setdefault("OMP_NUM_THREADS", "1")

import mutations as mu  # noqa: E402  (tests/fuzz is on sys.path now)

DEFAULT_OUT = ROOT / "benchmarks" / "out" / "fuzz"


# --------------------------------------------------------------------------- the worker


def _seeds(harvest: bool) -> list[mu.Seed]:
    seeds = mu.embedded_seeds() + mu.architecture_seeds()
    if harvest:
        seeds += mu.harvested_seeds()
    return seeds


def _limits(ci: bool) -> mu.Limits:
    return mu.CI_LIMITS if ci else mu.CAMPAIGN_LIMITS


def worker(conn: Connection, stream: str, harvest: bool, ci_limits: bool, timeout_s: float,
           memory_mb: int) -> None:
    """Receive (index, command), generate and run the case in-process, send the outcome."""
    import resource

    limit = memory_mb * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    seeds = _seeds(harvest)
    limits = _limits(ci_limits)
    scratch = Path(tempfile.mkdtemp(prefix="powergraph_fuzz_"))
    import powergraph.cli  # noqa: F401  (import once, before the first case is timed)

    conn.send(("ready", len(seeds)))
    try:
        while True:
            job = conn.recv()
            if job is None:
                break
            index, command = job
            case = mu.generate(seeds, index, seed=stream, command=command, limits=limits)
            folder = scratch / f"case_{index}"
            try:
                outcome = mu.run_in_process(case, folder, timeout_s=timeout_s,
                                            memory_growth_mb=memory_mb * 0.6)
            except MemoryError:
                outcome = mu.Outcome("memory", None, "", "", 0.0, "MemoryError in the harness")
            shutil.rmtree(folder, ignore_errors=True)
            conn.send(("done", index, command, _pack(outcome), mu.category(case), case.label()))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _pack(outcome: mu.Outcome) -> dict[str, Any]:
    return {"kind": outcome.kind, "exit_code": outcome.exit_code, "stdout": outcome.stdout[:20000],
            "stderr": outcome.stderr[:20000], "seconds": outcome.seconds, "detail": outcome.detail,
            "peak_rss_growth_mb": outcome.peak_rss_growth_mb}


def _unpack(data: dict[str, Any]) -> mu.Outcome:
    return mu.Outcome(**data)


# --------------------------------------------------------------------------- the parent


@dataclass
class Worker:
    process: Any
    conn: Connection
    job: tuple[int, str] | None = None
    started: float = 0.0


@dataclass
class Tally:
    outcomes: collections.Counter[str] = field(default_factory=collections.Counter)
    commands: collections.Counter[str] = field(default_factory=collections.Counter)
    known: collections.Counter[str] = field(default_factory=collections.Counter)
    new: list[tuple[int, str, str, str]] = field(default_factory=list)  # index, command, kind, label
    by_category: dict[str, collections.Counter[str]] = field(
        default_factory=lambda: collections.defaultdict(collections.Counter))
    slowest: list[tuple[float, str]] = field(default_factory=list)
    saved: dict[str, int] = field(default_factory=lambda: collections.defaultdict(int))
    restarts: int = 0
    no_file: list[str] = field(default_factory=list)  # located, but as <input>:1:1


class Campaign:
    def __init__(self, args: argparse.Namespace):
        self.args = args
        self.ctx = mp.get_context("spawn")
        self.tally = Tally()
        self.out = Path(args.out)
        self._seeds: list[mu.Seed] | None = None

    # ------------------------------------------------------------------ workers
    def start_worker(self) -> Worker:
        parent, child = self.ctx.Pipe()
        a = self.args
        process = self.ctx.Process(target=worker, args=(child, a.seed, not a.no_harvest, a.ci_limits,
                                                        a.timeout, a.memory_mb), daemon=True)
        process.start()
        child.close()
        message = parent.recv()
        assert message[0] == "ready", message
        self.seed_count = message[1]
        return Worker(process, parent)

    def stop_worker(self, w: Worker, kill: bool = False) -> None:
        if kill:
            w.process.kill()
        else:
            try:
                w.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        w.process.join(timeout=10)
        if w.process.is_alive():
            w.process.kill()
            w.process.join()
        w.conn.close()

    def seeds(self) -> list[mu.Seed]:
        if self._seeds is None:
            self._seeds = _seeds(not self.args.no_harvest)
        return self._seeds

    # ------------------------------------------------------------------ results
    def record(self, index: int, command: str, outcome: mu.Outcome, cat: str | None = None,
               label: str | None = None) -> None:
        t = self.tally
        case = mu.generate(self.seeds(), index, seed=self.args.seed, command=command,
                           limits=_limits(self.args.ci_limits)) if (
            outcome.failed or cat is None) else None
        if case is not None:
            cat = cat or mu.category(case)
            label = label or case.label()
        assert cat is not None and label is not None
        t.commands[command] += 1
        t.by_category[cat]["cases"] += 1
        t.slowest.append((outcome.seconds, label))
        t.slowest = sorted(t.slowest, reverse=True)[:8]
        if not outcome.failed:
            t.outcomes[outcome.kind] += 1
            t.by_category[cat][outcome.kind] += 1
            if outcome.kind == "located" and "<input>:1:1: error:" in outcome.stderr:
                t.outcomes["located-no-file"] += 1  # located by path only, not in a file
                line = next(ln for ln in outcome.stderr.split("\n") if ln.startswith("<input>:1:1:"))
                t.no_file.append(f"#{index} {command}: {line[:120]}")
            return
        assert case is not None
        t.outcomes["failure"] += 1
        t.by_category[cat]["failure"] += 1
        bug = mu.known_bug(outcome, case)
        if bug is not None:
            t.known[bug] += 1
            group = f"known-{bug}"
            keep = self.args.keep_known
        else:
            t.new.append((index, command, outcome.kind, label))
            group = f"NEW-{outcome.kind}"
            keep = 10**9
        if t.saved[group] < keep:
            t.saved[group] += 1
            mu.save_case(case, outcome, self.out / group / f"case_{index}_{command}")

    # ------------------------------------------------------------------ the loop
    def jobs(self) -> list[tuple[int, str]]:
        every = max(1, round(1 / self.args.solve_fraction)) if self.args.solve_fraction > 0 else 0
        return [(i, "solve" if every and i % every == every - 1 else "validate")
                for i in range(self.args.cases)]

    def run(self) -> float:
        a = self.args
        if self.out.exists():
            shutil.rmtree(self.out)
        self.out.mkdir(parents=True)
        pending = self.jobs()[::-1]
        total = len(pending)
        done = 0
        start = time.perf_counter()
        last_report = start
        workers = [self.start_worker() for _ in range(a.workers)]
        hard_timeout = a.timeout + 30.0
        try:
            while done < total:
                for w in workers:
                    if w.job is None and pending:
                        w.job = pending.pop()
                        w.started = time.perf_counter()
                        w.conn.send(w.job)
                busy = [w for w in workers if w.job is not None]
                ready = wait([w.conn for w in busy], timeout=1.0)
                now = time.perf_counter()
                for i, w in enumerate(workers):
                    if w.job is None:
                        continue
                    finished: mu.Outcome | None = None
                    restart = False
                    cat = label = None
                    if w.conn in ready:
                        try:
                            message = w.conn.recv()
                        except (EOFError, ConnectionResetError):
                            message = None
                        if message is None:
                            w.process.join(timeout=5)
                            code = w.process.exitcode
                            detail = (f"killed by signal {-code}" if code is not None and code < 0
                                      else f"worker died (exit status {code})")
                            finished = mu.Outcome("crash", code, "", "", now - w.started, detail)
                            restart = True
                        else:
                            _, _, _, packed, cat, label = message
                            finished = _unpack(packed)
                            restart = finished.kind in ("memory", "timeout")
                    elif now - w.started > hard_timeout:
                        finished = mu.Outcome("timeout", None, "", "", now - w.started,
                                              f"worker stuck for more than {hard_timeout:g} s: killed")
                        restart = True
                    if finished is None:
                        continue
                    index, command = w.job
                    w.job = None
                    self.record(index, command, finished, cat, label)
                    done += 1
                    if restart:
                        self.stop_worker(w, kill=True)
                        workers[i] = self.start_worker()
                        self.tally.restarts += 1
                if now - last_report > 10 or done == total:
                    last_report = now
                    rate = done / (now - start)
                    print(f"[{done}/{total}] {rate:.1f} cases/s, failures {self.tally.outcomes['failure']} "
                          f"(new {len(self.tally.new)})", file=sys.stderr, flush=True)
        finally:
            for w in workers:
                self.stop_worker(w, kill=w.job is not None)
        return time.perf_counter() - start

    # ------------------------------------------------------------------ summary
    def summary(self, seconds: float) -> str:
        a, t = self.args, self.tally
        total = sum(t.commands.values())
        lines = [
            f"powergraph fuzz campaign: {total} cases ({t.commands['validate']} validate, "
            f"{t.commands['solve']} solve --json), seed {a.seed!r}, {a.workers} worker(s), "
            f"{seconds:.1f} s ({total / seconds:.1f} cases/s)",
            f"seeds: {self.seed_count} (embedded, architectures/*.yaml"
            f"{'' if a.no_harvest else ', strings of tests/'}); "
            f"limits: {'CI' if a.ci_limits else 'campaign'}; per case {a.timeout:g} s, "
            f"{a.memory_mb} MiB address space",
            "",
            f"  ok (exit 0)                {t.outcomes['ok']:7d}",
            f"  located error (exit 1)     {t.outcomes['located']:7d}"
            f"   (of which with a '<input>:1:1' line: {t.outcomes['located-no-file']})",
            f"  FAILURES                   {t.outcomes['failure']:7d}",
        ]
        for bug, n in t.known.most_common():
            lines.append(f"    known bug {bug:<28s} {n:5d}")
        new = collections.Counter(kind for _, _, kind, _ in t.new)
        for kind, n in new.most_common():
            lines.append(f"    NEW {kind:<34s} {n:5d}")
        if t.restarts:
            lines.append(f"  (workers restarted after a crash, hang or memory failure: {t.restarts})")
        lines += ["", f"  {'category (last mutation)':<30s} {'cases':>6s} {'ok':>6s} {'located':>8s} "
                      f"{'failures':>8s}"]
        for cat, c in sorted(t.by_category.items(), key=lambda kv: -kv[1]["cases"]):
            lines.append(f"  {cat:<30s} {c['cases']:6d} {c['ok']:6d} {c['located']:8d} {c['failure']:8d}")
        lines += ["", "slowest cases:"]
        lines += [f"  {s:7.2f} s  {label[:110]}" for s, label in t.slowest[:5]]
        if t.no_file:
            lines += ["", "located errors without a file position (first 5):"]
            lines += [f"  {text}" for text in t.no_file[:5]]
        if t.new:
            lines += ["", "NEW failures (first 20):"]
            lines += [f"  #{i} {cmd} {kind}: {label[:120]}" for i, cmd, kind, label in t.new[:20]]
        if t.outcomes["failure"]:
            lines += ["", f"failing cases saved under {self.out}/ (one folder per case: files/ and "
                          f"README.txt with the command and the output; at most {a.keep_known} per "
                          "known bug)"]
        return "\n".join(lines)


def run_one(args: argparse.Namespace) -> int:
    """``--only N``: regenerate case N, run it in a subprocess, print everything."""
    seeds = _seeds(not args.no_harvest)
    case = mu.generate(seeds, args.only, seed=args.seed, command=args.command,
                       limits=_limits(args.ci_limits))
    folder = Path(tempfile.mkdtemp(prefix="powergraph_fuzz_one_"))
    outcome = mu.run_subprocess(case, folder, timeout_s=args.timeout, memory_mb=args.memory_mb)
    print(case.label())
    print(f"files in {folder}")
    print("--- main file ---")
    print(case.main_text())
    print("--- outcome ---")
    print(outcome.report())
    print(f"known bug: {mu.known_bug(outcome, case)}")
    return 1 if outcome.failed and mu.known_bug(outcome, case) is None else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", type=int, default=1000, help="number of cases (default 1000)")
    parser.add_argument("--seed", default="0", help="stream seed: same seed, same cases (default 0)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--solve-fraction", type=float, default=0.1,
                        help="fraction of the cases run with solve --json (default 0.1)")
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds per case (default 30)")
    parser.add_argument("--memory-mb", type=int, default=3072,
                        help="address-space limit of each worker, MiB (default 3072)")
    parser.add_argument("--out", default=str(DEFAULT_OUT), help="folder for failing cases")
    parser.add_argument("--keep-known", type=int, default=3,
                        help="failing cases saved per known bug (default 3; new ones: all)")
    parser.add_argument("--no-harvest", action="store_true",
                        help="do not use the architecture strings of tests/ as seeds")
    parser.add_argument("--ci-limits", action="store_true",
                        help="the CI subset's sizes (no crash-prone nesting, smaller lists)")
    parser.add_argument("--only", type=int, help="run only case N (in a subprocess) and print it")
    parser.add_argument("--command", default="validate", choices=["validate", "solve"],
                        help="with --only: the command of the case")
    args = parser.parse_args(argv)
    if args.only is not None:
        return run_one(args)
    campaign = Campaign(args)
    seconds = campaign.run()
    print(campaign.summary(seconds))
    return 1 if campaign.tally.new else 0


if __name__ == "__main__":
    sys.exit(main())
