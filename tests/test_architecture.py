"""The shape of the code: the Rust core's modules depend only downward (no circles between
files or layers), and the Python layer takes its name lists from the core."""

import subprocess
import sys
from pathlib import Path

import ldsample
from ldsample import _core, metrics, rendering, warps

ROOT = Path(__file__).resolve().parent.parent


def test_rust_modules_have_no_dependency_circles():
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "deps.py")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().endswith("no circles")
    # the listing is real: the registry reaches the sequences and the randomizers
    assert "registry::digital -> " in r.stdout and "seq::sobol" in r.stdout


def test_python_name_lists_come_from_the_core():
    assert rendering.STRATEGIES == tuple(_core.strategies()[0])
    assert rendering.SCENES == tuple(s[0] for s in _core.scenes())
    assert set(metrics.METHODS) == {m for m, _ in _core.methods()[0]}
    assert [w.name for w in warps.ALL] == [w[0] for w in _core.warps()]
    assert {g["name"] for g in ldsample.catalogue()} == {g["name"] for g in _core.catalogue()}
