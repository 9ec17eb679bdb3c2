"""Packages as users get them (scripts/package_check.sh): the abi3 wheel installs into a fresh
virtual environment with no Rust toolchain on PATH and runs `ldsample points` and
`ldsample reproduce --tiny` there; the sdist carries the data files and the licence; and
`cargo package -p ldsample` builds the crate from its packaged files."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.skipif(shutil.which("cargo") is None, reason="building the wheel needs the Rust toolchain")
def test_wheel_sdist_and_crate(tmp_path):
    r = subprocess.run(["bash", str(ROOT / "scripts" / "package_check.sh"), str(tmp_path)],
                       capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, (r.stdout[-2000:], r.stderr[-3000:])
    assert "all good" in r.stdout
    assert "0.25 0.75" in r.stdout  # the fourth Sobol' point, printed by the installed CLI


def test_licence_files_exist():
    assert "MIT License" in (ROOT / "LICENSE").read_text()
    assert (ROOT / "crates" / "ldsample" / "LICENSE").read_text() == (ROOT / "LICENSE").read_text()
    listed = (ROOT / "THIRD_PARTY.md").read_text()
    for data in (ROOT / "crates" / "ldsample" / "data").rglob("*"):
        if data.is_file() and data.suffix not in (".md", ".LICENSE"):
            assert data.name in listed, f"{data.name} is shipped but not listed in THIRD_PARTY.md"
