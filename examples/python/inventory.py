"""A line inventory through Dask: every span of a line is its own case, analysed under every ice
and damping scenario, the analyses spread over a Dask cluster, the results one table.

    python examples/python/inventory.py                          # examples/python/line.csv
    python examples/python/inventory.py --synthetic 5000         # 5000 made-up spans
    python examples/python/inventory.py --scheduler tcp://scheduler:8786 --out risk.csv

Without ``--scheduler`` a local cluster of ``--workers`` processes runs the batch on this
machine; with it, the same batch goes to the cluster whose scheduler is at that address
(``dask.distributed.Client(address)``), whose workers need ``gallop`` installed.

Each span's row of the inventory (``span_id`` and any parameters of ``gallop.parameters()``)
is applied to a base case (``--base``, default ``examples/cs2-d3.toml``) with
``Case.replace``; each scenario then sets the ice angle ``theta0_deg`` and the damping ratio.
A result row is the row of ``gallop study`` for that span and scenario
(``Case.study_row``: the first critical speeds with and without ``H``, ``model_limit``,
``error``) with the span's and scenario's values beside it; ``gallop.columns`` turns the rows
into columns for ``pandas.DataFrame``. A span whose values are refused is a row with its
sentence in ``error``, not a failed batch.
"""

import argparse
import csv
import math
import pathlib
import random

import gallop

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]

#: Ice angles ``theta0_deg`` (deg) and damping ratios of the scenarios: their product.
ICE_ANGLES = (-44.4, -30.0, -60.0)
DAMPING = (0.0044, 0.008)


def scenarios(ice_angles=ICE_ANGLES, damping=DAMPING):
    """Every (ice angle, damping) pair, as the values ``Case.replace`` takes."""
    return [{"theta0_deg": t, "damping": xi} for t in ice_angles for xi in damping]


def read_inventory(path):
    """The spans of an inventory CSV (``#`` lines are comments): ``span_id`` kept as text,
    every other column a number named as in ``gallop.parameters()``."""
    with open(path, newline="") as f:
        rows = csv.DictReader(line for line in f if not line.lstrip().startswith("#"))
        spans = []
        for row in rows:
            span = {"span_id": row.pop("span_id")}
            span.update({key: float(value) for key, value in row.items()})
            spans.append(span)
    return spans


def synthetic_inventory(count, seed=2026):
    """``count`` made-up spans (span 150–400 m, sag 1–3 % of it, mass 1.7–2.4 kg/m)."""
    rng = random.Random(seed)
    spans = []
    for i in range(count):
        span = round(rng.uniform(150.0, 400.0), 1)
        spans.append(
            {
                "span_id": f"S{i + 1:05d}",
                "span": span,
                "sag": round(span * rng.uniform(0.01, 0.03), 2),
                "mass": round(rng.uniform(1.7, 2.4), 3),
            }
        )
    return spans


def analyse_span(span, base, scenarios):
    """The result rows of one span under every scenario (one Dask task: a span's scenarios
    share the task, so that a task is worth sending)."""
    values = {k: v for k, v in span.items() if k != "span_id"}
    rows = []
    for scenario in scenarios:
        labels = {"span_id": span["span_id"], **values, **scenario}
        try:
            case = base.replace(**values, **scenario)
        except gallop.CaseError as e:
            rows.append({**labels, "error": str(e)})
            continue
        rows.append({**labels, **case.study_row()})
    return rows


def run(client, base, spans, scenarios):
    """Every span under every scenario on the cluster of ``client``: the result rows as
    columns (``gallop.columns``), in inventory order, scenarios innermost."""
    base_on_workers = client.scatter(base, broadcast=True)
    tasks = client.map(
        analyse_span, spans, base=base_on_workers, scenarios=scenarios, pure=False
    )
    rows = [row for span_rows in client.gather(tasks) for row in span_rows]
    return gallop.columns(rows)


def at_risk(columns, below):
    """How many rows gallop (lose stability with ``H``) below the wind ``below`` (m/s)."""
    return sum(1 for u in columns["loses_with_h"] if not math.isnan(u) and u < below)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--base", default=ROOT / "examples" / "cs2-d3.toml", type=pathlib.Path)
    parser.add_argument("--inventory", default=HERE / "line.csv", type=pathlib.Path)
    parser.add_argument("--synthetic", type=int, help="analyse this many made-up spans instead")
    parser.add_argument("--scheduler", help="address of a Dask scheduler (default: a local cluster)")
    parser.add_argument("--workers", type=int, default=2, help="processes of the local cluster")
    parser.add_argument("--out", type=pathlib.Path, help="write the table as CSV (needs pandas)")
    parser.add_argument("--below", type=float, default=10.0, help="wind (m/s) for the risk count")
    args = parser.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    base = gallop.Case.from_toml(args.base)
    spans = synthetic_inventory(args.synthetic) if args.synthetic else read_inventory(args.inventory)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1))
    with client:
        columns = run(client, base, spans, scenarios())

    n = len(columns["span_id"])
    failed = sum(1 for e in columns["error"] if e) if "error" in columns else 0
    print(f"{len(spans)} spans x {len(scenarios())} scenarios = {n} analyses, {failed} refused")
    print(f"{at_risk(columns, args.below)} of them gallop (with H) below {args.below} m/s")
    if args.out:
        import pandas

        pandas.DataFrame(columns).to_csv(args.out, index=False)
        print(f"table written to {args.out}")


if __name__ == "__main__":
    main()
