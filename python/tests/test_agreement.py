"""The Python package gives the command line's numbers to the last bit: every document is
compared with `gallop … --format json` by exact equality, on every bundled example."""

import numpy as np
import pytest

import gallop
from conftest import EXAMPLES, PAPER, ROOT, cli


def names(paths):
    return [p.relative_to(ROOT).as_posix() for p in paths]


@pytest.mark.parametrize("example", names(EXAMPLES + PAPER))
def test_critical_equals_the_command_line(example):
    case = gallop.Case.from_toml(ROOT / example)
    assert case.critical() == cli("critical", example)


@pytest.mark.parametrize("example", names(EXAMPLES))
def test_sensitivities_equal_the_command_line(example):
    case = gallop.Case.from_toml(ROOT / example)
    assert case.critical(sensitivities=True) == cli("critical", example, "--sensitivities")


@pytest.mark.parametrize("example", names(EXAMPLES))
@pytest.mark.parametrize("wind", [0.0, 7.5, 12.0])
def test_state_equals_the_command_line(example, wind):
    case = gallop.Case.from_toml(ROOT / example)
    assert case.state(wind) == cli("state", example, "--wind", wind)


@pytest.mark.parametrize("example", names(EXAMPLES))
def test_assemble_equals_the_command_line(example):
    case = gallop.Case.from_toml(ROOT / example)
    ours = case.assemble(10.0)
    theirs = cli("assemble", example, "--wind", 10.0)
    for key in ["wind", "assembler", "trial"]:
        assert ours[key] == theirs[key]
    for key in ["M", "C", "K", "H"]:
        assert isinstance(ours[key], np.ndarray)
        assert ours[key].tolist() == theirs[key]


@pytest.mark.parametrize("example", names(EXAMPLES))
@pytest.mark.parametrize("circulatory", [True, False])
def test_sweep_arrays_equal_the_command_line(example, circulatory):
    case = gallop.Case.from_toml(ROOT / example)
    ours = case.sweep(circulatory=circulatory)
    args = ["sweep", example] + ([] if circulatory else ["--no-circulatory"])
    rows = cli(*args)
    for key in ["wind", "phi_deg", "tension", "max_re"]:
        assert ours[key].tolist() == [r[key] for r in rows], key
    eigenvalues = [[complex(re, im) for re, im in r["eigenvalues"]] for r in rows]
    assert ours["eigenvalues"].tolist() == eigenvalues


def test_study_columns_equal_the_command_line_rows():
    case = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    ours = case.study(sag=[3.0, 6.18], damping=[0.0044, 0.0065])
    rows = cli("study", "examples/cs2-d3.toml", "--sag", "3,6.18", "--damping", "0.0044,0.0065")
    assert len(ours["sag"]) == len(rows)
    for key, column in ours.items():
        expected = [r.get(key) for r in rows]
        if key == "error":
            assert column == [e or "" for e in expected]
        else:
            assert [None if np.isnan(x) else x for x in column] == expected, key


@pytest.mark.parametrize("example", names(EXAMPLES))
def test_a_study_row_equals_the_command_line_at_the_case_itself(example):
    case = gallop.Case.from_toml(ROOT / example)
    (row,) = cli("study", example, "--sag", repr(case.value("sag")))
    assert row.pop("sag") == case.value("sag")
    assert case.study_row() == row


def test_map_equals_the_command_line():
    case = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    ours = case.map("damping", 0.003, 0.006, points=8)
    theirs = cli(
        "map", "examples/cs2-d3.toml", "--vary", "damping", "--from", "0.003", "--to", "0.006",
        "--points", "8",
    )
    assert ours == theirs


def test_complete_equals_the_command_line():
    case = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    assert case.complete() == cli("complete", "examples/cs2-d3.toml")


def test_catalogue_kernels_give_the_assembled_matrices():
    case = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    inputs = case.kernel_inputs(10.0)
    kernel = gallop.kernels.sym1_w1(inputs)
    assembled = case.assemble(10.0, assembler="generated")
    for key in ["M", "C", "K", "H"]:
        assert np.array_equal(kernel[key], assembled[key]), key
    assert gallop.kernels.trial("sym1_w1") == ["sym1", "w1"]
    assert "sym1to4_anti1to4_w1to8" in gallop.kernels.names()


def test_a_case_from_tables_equals_its_case_file():
    tables = {
        "cable": {
            "span": 267.0, "sag": 3.0, "mass": 2.0, "EA": 29.7e6, "EI": 2100.0, "GJ": 159.0,
            "diameter": 0.0281, "damping": 0.0044, "polar_inertia": 1.686e-4,
        },
        "section": {
            "name": "CS2-like", "theta0_deg": -44.4,
            "drag": {"fourier": {"cos": [1.10, 0.0, 0.10, 0.0, 0.05]}},
            "lift": {"fourier": {"sin": [0.0, -0.45, 0.0, 0.35]}},
        },
    }
    built = gallop.Case(**tables)
    read = gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")
    assert built.critical()["with_circulatory"] == read.critical()["with_circulatory"]
    assert built.replace(sag=6.18).critical() == read.replace(sag=6.18).critical()
