"""Shared fixtures: the repository root, the bundled examples, the command line to compare
with (`target/release/gallop`, built by `cargo build --release`; `GALLOP` overrides it), and
the optional test dependencies (dask, pandas, Playwright with Chromium): a test that needs one
is skipped without it, unless `GALLOP_CI` is set (as `.ci/run` does), when it fails."""

import importlib
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))
PAPER = sorted((ROOT / "examples" / "paper").glob("*.toml"))


def gallop_binary():
    binary = pathlib.Path(os.environ.get("GALLOP", ROOT / "target" / "release" / "gallop"))
    if not binary.exists():
        pytest.fail(f"the command line {binary} is not built: run `cargo build --release`")
    return binary


def need(module):
    """The module `module`, or the test skipped (failed under `GALLOP_CI`) without it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        message = f"this test needs {module}, which is not installed"
        if os.environ.get("GALLOP_CI"):
            pytest.fail(message)
        pytest.skip(message)


def cli(*args):
    """The JSON document `gallop ARGS --format json` prints, parsed."""
    out = subprocess.run(
        [str(gallop_binary()), *map(str, args), "--format", "json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


@pytest.fixture(scope="session")
def root():
    return ROOT
