"""gallop against the vectorised NumPy yardstick of `critical`, side by side in one process.

    python python/bench/peer.py [--peer DIR] [--repeats 60]

The yardstick (``peer_lib.py`` in ``DIR``, default the folder ``GALLOP_PEER`` names; it is
not part of this repository) is
what a user of this field would otherwise write: the swing path from its explicit ``U²(phi)``,
batched Newton, batched Gauss–Legendre integrals, one ``np.linalg.eigvals`` on the stack of
state matrices, batched refinement. For the bundled ``cs2-d3`` with the trial sets {sym1; w1},
(2, 2), (4, 4) and (8, 8), both compute the critical speeds with and without ``H`` from a case
already read: ``Peer(case).critical()`` and ``gallop.Case.critical()``, interleaved in rounds
after a warm-up; the table gives the medians, their ratio, and the largest difference of the
critical winds (the two must agree). Without the yardstick the script says so and stops.
"""

import argparse
import os
import pathlib
import statistics
import sys
import tempfile
import time

import gallop

ROOT = pathlib.Path(__file__).resolve().parents[2]

#: The trial sets measured: label and (in-plane, out-of-plane).
SETS = [
    ("{sym1; w1}", (["sym1"], [1])),
    ("(2, 2)", (["sym1", "anti1"], [1, 2])),
    ("(4, 4)", (["sym1", "anti1", "sym2", "anti2"], [1, 2, 3, 4])),
    (
        "(8, 8)",
        (["sym1", "anti1", "sym2", "anti2", "sym3", "anti3", "sym4", "anti4"], list(range(1, 9))),
    ),
]


def case_file(folder, in_plane, out_of_plane):
    """`cs2-d3` with the trial set replaced, written into `folder`."""
    text = (ROOT / "examples" / "cs2-d3.toml").read_text()
    head, _, rest = text.partition("[galerkin]")
    _, _, tail = rest.partition("[wind]")
    names = ", ".join(f'"{f}"' for f in in_plane)
    path = pathlib.Path(folder) / f"cs2-d3-{len(in_plane)}-{len(out_of_plane)}.toml"
    path.write_text(
        f"{head}[galerkin]\nin_plane = [{names}]\nout_of_plane = {out_of_plane}\n\n[wind]{tail}"
    )
    return path


def timed(call):
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def winds(document):
    return sorted(
        c["wind"] for key in ("with_circulatory", "without_circulatory") for c in document[key]
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--peer", type=pathlib.Path, default=os.environ.get("GALLOP_PEER"))
    parser.add_argument("--repeats", type=int, default=60)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    if args.peer is None or not (args.peer / "peer_lib.py").is_file():
        print("no NumPy yardstick given (--peer DIR or GALLOP_PEER, a folder holding peer_lib.py): nothing to compare")
        return 0
    sys.path.insert(0, str(args.peer))
    import peer_lib

    print("| trial set (cs2-d3) | NumPy yardstick | gallop (Python package) | gallop ahead by | largest wind difference |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for label, (in_plane, out_of_plane) in SETS:
            path = case_file(folder, in_plane, out_of_plane)
            peer_case = peer_lib.Case(str(path))
            ours = gallop.Case.from_toml(path)

            def peer():
                return peer_lib.Peer(peer_case).critical()

            def gallop_critical():
                return ours.critical()

            for _ in range(5):
                peer()
                gallop_critical()
            peer_times, our_times = [], []
            for _ in range(args.rounds):
                peer_times += [timed(peer) for _ in range(args.repeats // args.rounds)]
                our_times += [timed(gallop_critical) for _ in range(args.repeats // args.rounds)]
            p, g = statistics.median(peer_times), statistics.median(our_times)
            difference = wind_difference(peer(), gallop_critical())
            print(
                f"| {label} | {p * 1e3:.3f} ms | {g * 1e3:.3f} ms | {p / g:.2f}× | {difference:.1e} m/s |"
            )
    return 0


def wind_difference(peer_result, document):
    """Largest difference (m/s) between the peer's critical winds and gallop's (both documents
    have `with_circulatory` and `without_circulatory` lists of crossings with a `wind`),
    infinite where they do not find the same number of crossings."""
    theirs, ours = winds(peer_result), winds(document)
    if len(theirs) != len(ours):
        return float("inf")
    return max((abs(a - b) for a, b in zip(theirs, ours)), default=0.0)


if __name__ == "__main__":
    sys.exit(main())
