"""The 3D sampling study and the lookup-table strategy."""

import numpy as np
import pytest

import ldsample
from ldsample.lighting import configurations, estimate


def test_estimates_converge_to_lamberts_formula():
    cfg = configurations(5, seed=3)
    for c in cfg:
        u = ldsample.points("sobol", 1 << 14, 2, scramble="owen", seed=1)
        assert estimate(c, u) == pytest.approx(c["exact"], rel=2e-3)


def test_study_structure_and_verdict():
    r = ldsample.lighting_study(ns=[16, 64], configs=40, image=8)
    pats = {row["pattern"] for row in r["rows"]}
    assert {"rand() (ANSI C)", "random (PCG64)", "jittered", "Sobol", "Hammersley", "Sobol, Owen-scrambled"} <= pats
    assert all(np.isfinite(row["rmse"]) and row["rmse"] > 0 for row in r["rows"] + r["image_rows"])
    v = r["verdict"]
    assert set(v) >= {"vs_rand", "vs_random", "vs_jittered"}
    assert set(v["vs_random"]) == {"best", "worst", "holds_for_every_paper_lds_at_every_n"}
    owen = [row["rmse"] for row in r["rows"] if row["pattern"] == "Sobol, Owen-scrambled"]
    rnd = [row["rmse"] for row in r["rows"] if row["pattern"] == "random (PCG64)"]
    assert all(a < b for a, b in zip(owen, rnd))


def test_table_strategy():
    ref = ldsample.reference("zoneplate", 64)
    kw = dict(size=64, strategy="table", seed=2, time_sampling=False)
    one = ldsample.render("zoneplate", "gfsr", 16, tables=1, **kw)[0]
    many = ldsample.render("zoneplate", "gfsr", 16, tables=256, **kw)[0]
    # K = 1 repeats one pattern in every pixel: exactly the `same` strategy (the paper's warning:
    # correlated, structured error); K = 256 spreads 256 patterns over the pixels
    assert np.array_equal(one, ldsample.render("zoneplate", "gfsr", 16, size=64, strategy="same", seed=2, time_sampling=False)[0])
    assert not np.array_equal(one, many)
    assert ldsample.rmse(many, ref) > 0
    assert np.array_equal(many, ldsample.render("zoneplate", "gfsr", 16, tables=256, workers=1, **kw)[0])
    xor = ldsample.render("zoneplate", "sobol", 16, tables=1, table_xor=True, **kw)[0]
    same = ldsample.render("zoneplate", "sobol", 16, strategy="same", size=64, time_sampling=False)[0]
    assert not np.array_equal(xor, same)
    with pytest.raises(ValueError, match="tables"):
        ldsample.render("zoneplate", "gfsr", 16, tables=0, **kw)


def test_study_input_checks():
    with pytest.raises(ValueError, match="configs"):
        ldsample.lighting_study(configs=0)
    with pytest.raises(ValueError, match="N"):
        ldsample.lighting_study(ns=[0], configs=2, image=0)
