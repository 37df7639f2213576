"""Cases pickle (for process pools and Dask), and analyses run in parallel threads with the
same results as one after the other (the interpreter is released while they compute)."""

import pickle
from concurrent.futures import ThreadPoolExecutor

import gallop
from conftest import ROOT


def test_a_case_pickles_with_its_replacements():
    case = gallop.Case.from_toml(ROOT / "examples/cs2-table.toml").replace(sag=4.5, damping=0.005)
    again = pickle.loads(pickle.dumps(case))
    assert again.value("sag") == 4.5 and again.value("damping") == 0.005
    assert again.critical() == case.critical()


def test_a_thread_parallel_batch_gives_the_sequential_results():
    base = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    cases = [base.replace(sag=2.0 + 0.25 * i) for i in range(16)]
    sequential = [c.critical() for c in cases]
    with ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(lambda c: c.critical(), cases))
    assert parallel == sequential
