"""The line-inventory example (`examples/python/inventory.py`) on a local Dask cluster of two
worker processes: every span under every scenario comes back, in inventory order, with the
same numbers as the same cases analysed one after the other here, a refused span as a row
with its sentence, and the columns make a pandas table."""

import importlib.util
import math

import gallop
import pytest
from conftest import ROOT, need

SCENARIOS = [{"theta0_deg": -44.4, "damping": 0.0044}, {"theta0_deg": -60.0, "damping": 0.008}]


@pytest.fixture(scope="module")
def inventory():
    spec = importlib.util.spec_from_file_location(
        "inventory", ROOT / "examples" / "python" / "inventory.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def client():
    distributed = need("dask.distributed")
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def same(a, b):
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def test_the_cluster_gives_the_sequential_results(inventory, client):
    base = gallop.Case.from_toml(ROOT / "examples" / "cs2-d3.toml")
    spans = inventory.read_inventory(ROOT / "examples" / "python" / "line.csv")[:8]
    spans.append({"span_id": "bad", "span": 250.0, "sag": -1.0, "mass": 2.0})
    columns = inventory.run(client, base, spans, SCENARIOS)

    expected = []
    for span in spans:
        values = {k: v for k, v in span.items() if k != "span_id"}
        for scenario in SCENARIOS:
            try:
                row = base.replace(**values, **scenario).study_row()
            except gallop.CaseError as e:
                row = {"error": str(e)}
            expected.append({"span_id": span["span_id"], **values, **scenario, **row})
    assert len(columns["span_id"]) == len(expected) == 2 * len(spans)
    for key, column in columns.items():
        for i, value in enumerate(column):
            want = expected[i].get(key)
            want = ("" if key in ("error", "span_id") else math.nan) if want is None else want
            assert same(value, want), (key, i, value, want)

    assert columns["error"][-1].startswith("`sag` is -1") or "sag" in columns["error"][-1]
    assert all(e == "" for e in columns["error"][:-2]), "only the refused span has an error"
    analysed = [u for u in columns["loses_with_h"] if not math.isnan(u)]
    assert len(analysed) >= 4, "the spans of the CS2-like base case gallop at -44.4°"


def test_the_columns_make_a_pandas_table(inventory, client):
    pandas = need("pandas")
    base = gallop.Case.from_toml(ROOT / "examples" / "cs2-d3.toml")
    spans = inventory.synthetic_inventory(6)
    table = pandas.DataFrame(inventory.run(client, base, spans, inventory.scenarios()))
    assert table.shape[0] == 6 * len(inventory.scenarios())
    assert list(table.columns[:6]) == ["span_id", "span", "sag", "mass", "theta0_deg", "damping"]
    assert table["loses_with_h"].dtype == float
    nan = float("nan")
    expected = [
        base.replace(**{k: v for k, v in span.items() if k != "span_id"}, **scenario)
        .study_row()["loses_with_h"]
        for span in spans
        for scenario in inventory.scenarios()
    ]
    expected = [nan if u is None else u for u in expected]
    assert all(same(a, b) for a, b in zip(table["loses_with_h"].tolist(), expected))
    assert table["loses_with_h"].notna().sum() >= 3, "some made-up spans gallop"
