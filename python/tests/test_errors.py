"""Errors are Python exceptions with the command line's one-sentence message: `CaseError` (a
`ValueError`) for what the user gave, `AnalysisError` (a `RuntimeError`) for a failed
computation, both `GallopError`; no panic crosses into Python."""

import pytest

import gallop
from conftest import ROOT


@pytest.fixture(scope="module")
def case():
    return gallop.Case.from_toml(ROOT / "examples/cs2-d3.toml")


def test_the_family():
    assert issubclass(gallop.CaseError, ValueError)
    assert issubclass(gallop.CaseError, gallop.GallopError)
    assert issubclass(gallop.AnalysisError, RuntimeError)
    assert issubclass(gallop.AnalysisError, gallop.GallopError)


def one_sentence(error):
    text = str(error.value)
    assert "\n" not in text and len(text) > 10
    return text


def test_a_missing_file():
    with pytest.raises(gallop.CaseError) as e:
        gallop.Case.from_toml(ROOT / "examples/no-such-case.toml")
    assert "cannot be read" in one_sentence(e)


def test_a_bad_field_of_a_case_file(tmp_path):
    path = tmp_path / "bad.toml"
    text = (ROOT / "examples/cs2-d3.toml").read_text().replace("mass = 2.0", "mass = -2.0")
    path.write_text(text)
    with pytest.raises(gallop.CaseError) as e:
        gallop.Case.from_toml(path)
    assert "`cable.mass` is -2: it must be positive" in one_sentence(e)


def test_an_unknown_key_in_tables():
    with pytest.raises(gallop.CaseError) as e:
        gallop.Case(cable={"span": 100.0, "masss": 1.0}, section={"name": "x"})
    assert "masss" in one_sentence(e)


@pytest.mark.parametrize(
    "change, needle",
    [({"sag": -1.0}, "cable.sag"), ({"theta0_deg": 1e6}, "section.theta0_deg"),
     ({"stiffness": 1.0}, "stiffness"), ({"damping": "high"}, "damping")],
)
def test_a_bad_replacement(case, change, needle):
    with pytest.raises(gallop.CaseError) as e:
        case.replace(**change)
    assert needle in one_sentence(e)


def test_a_bad_wind(case):
    with pytest.raises(gallop.CaseError) as e:
        case.state(-1.0)
    assert "`wind` is -1" in one_sentence(e)


def test_a_wind_beyond_the_models_limit():
    case = gallop.Case.from_toml(ROOT / "examples/fold.toml")
    with pytest.raises(gallop.CaseError) as e:
        case.state(60.0)
    assert "60" in one_sentence(e)


def test_a_bad_assembler(case):
    with pytest.raises(gallop.CaseError) as e:
        case.assemble(10.0, assembler="fast")
    assert "assembler" in one_sentence(e)


def test_a_bad_map_request(case):
    with pytest.raises(gallop.CaseError) as e:
        case.map("sag", 5.0, 2.0)
    assert "--to" in one_sentence(e)
    with pytest.raises(gallop.CaseError):
        case.map("stiffness", 1.0, 2.0)


def test_bad_kernel_inputs():
    with pytest.raises(gallop.CaseError) as e:
        gallop.kernels.sym1_w1(gallop.KernelInputs(span=100.0))
    one_sentence(e)
    with pytest.raises(gallop.CaseError):
        gallop.KernelInputs(stiffness=1.0)
    with pytest.raises(gallop.CaseError):
        gallop.kernels.assemble("no_such_kernel", gallop.KernelInputs())


def test_a_file_without_end_is_refused_at_the_size_limit():
    with pytest.raises(gallop.CaseError) as e:
        gallop.Case.from_toml("/dev/zero")
    assert one_sentence(e) == "case file /dev/zero: the file is larger than 1 MiB, the limit for a case file"
