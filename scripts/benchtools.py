"""Small helpers the benchmark scripts share (run them as `python scripts/bench_*.py`)."""

import os
import time

import numpy as np


def pin_one_core():
    """Pin this process to one CPU, so that 'one core' means one core; says what it did."""
    try:
        cpus = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpus[0]})
        return f"pinned to CPU {cpus[0]}"
    except (AttributeError, OSError):
        return "not pinned (no sched_setaffinity)"


def best_of(fn, repeat=7):
    """The shortest of ``repeat`` wall-clock timings of fn() (s): the least disturbed run."""
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def print_table(head, rows):
    """Print rows under a header, columns left-aligned to their widest cell."""
    widths = [max(len(str(r[i])) for r in [head] + list(rows)) for i in range(len(head))]
    layout = "  ".join("{:<%d}" % w for w in widths)
    print(layout.format(*head))
    print("  ".join("-" * w for w in widths))
    for row in rows:
        print(layout.format(*row))
