"""Shared fixtures: the repository root, the bundled examples and the command line to compare
with (`target/release/gallop`, built by `cargo build --release`; `GALLOP` overrides it)."""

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
