"""What the Python package costs beside Rust, and what threads gain, measured in one process.

    python python/bench/bench.py [--repeats 200] [--batch 1000]

1. ``case.critical()`` from Python against the same analysis timed inside Rust
   (``gallop._gallop._critical_seconds_in_rust``: the report built, not converted), the two
   interleaved in rounds after a warm-up; medians per call and their ratio, for the bundled
   examples ``cs2-d3`` ({sym1; w1}) and ``cs1-basic``.
2. A batch of ``--batch`` independent ``critical`` analyses (``cs2-d3`` at sags spread over
   2–8 m) on one thread and on two threads of a ``ThreadPoolExecutor``; the speed-up. The
   analyses release the interpreter, so threads run them in parallel on two cores.

Prints a Markdown table (for docs/python.md).
"""

import argparse
import os
import pathlib
import statistics
import time
from concurrent.futures import ThreadPoolExecutor

import gallop
from gallop import _gallop

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_seconds(case, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        case.critical()
        times.append(time.perf_counter() - start)
    return times


def overhead(name, repeats, rounds=5):
    """Median seconds per call from Python and inside Rust, interleaved in `rounds`."""
    case = gallop.Case.from_toml(ROOT / "examples" / f"{name}.toml")
    python_seconds(case, 20)
    _gallop._critical_seconds_in_rust(case, 20)
    py, rust = [], []
    for _ in range(rounds):
        py += python_seconds(case, repeats // rounds)
        rust += _gallop._critical_seconds_in_rust(case, repeats // rounds)
    return statistics.median(py), statistics.median(rust)


def batch(cases, threads):
    start = time.perf_counter()
    if threads == 1:
        for case in cases:
            case.critical()
    else:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            list(pool.map(lambda c: c.critical(), cases))
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=200)
    parser.add_argument("--batch", type=int, default=1000)
    args = parser.parse_args()

    print(f"machine: {os.cpu_count()} logical CPUs; gallop {gallop.__version__}\n")
    print("| case | `case.critical()` from Python | same analysis inside Rust | ratio |")
    print("|---|---|---|---|")
    for name in ["cs2-d3", "cs1-basic"]:
        py, rust = overhead(name, args.repeats)
        print(f"| `{name}` | {py * 1e3:.3f} ms | {rust * 1e3:.3f} ms | {py / rust:.3f} |")

    base = gallop.Case.from_toml(ROOT / "examples" / "cs2-d3.toml")
    n = args.batch
    cases = [base.replace(sag=2.0 + 6.0 * i / (n - 1)) for i in range(n)]
    batch(cases[:50], 2)
    one = min(batch(cases, 1) for _ in range(2))
    two = min(batch(cases, 2) for _ in range(2))
    print()
    print(f"| batch of {n} `critical` | 1 thread | 2 threads | speed-up |")
    print("|---|---|---|---|")
    print(f"| `cs2-d3`, sag 2–8 m | {one:.3f} s | {two:.3f} s | {one / two:.2f}× |")


if __name__ == "__main__":
    main()
