"""Fuzzing every reader (issue 12): generated and mutated inputs for the CLI's point readers
(txt, csv, npy), the report cache and the scene-reference cache. Each input gives a clean
error or a correct result, never another exception, a crash or a hang."""

import io
import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import ldsample
from ldsample import cli, rendering
from ldsample.reproduce import runner

FUZZ = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def _valid_npy() -> bytes:
    b = io.BytesIO()
    np.save(b, ldsample.points("sobol", 8, 2))
    return b.getvalue()


def _mutate(data: bytes, edits) -> bytes:
    b = bytearray(data)
    for pos, val, kind in edits:
        if not b:
            b.append(val)
            continue
        i = pos % len(b)
        if kind == 0:
            b[i] = val
        elif kind == 1:
            del b[i:]
        else:
            b.insert(i, val)
    return bytes(b)


EDITS = st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255), st.integers(0, 2)), max_size=6)


def _check_points_reader(tmp_path, name: str, data: bytes):
    f = tmp_path / name
    f.write_bytes(data)
    try:
        x = cli._read_points(str(f))
    except cli.UserError:
        return
    assert isinstance(x, np.ndarray)
    try:  # whatever was read, the metric either accepts it or says why not
        ldsample.discrepancy(x, "l2-star")
    except (ValueError, TypeError):
        pass


@FUZZ
@given(edits=EDITS, suffix=st.sampled_from([".npy", ".txt", ".csv", ""]))
def test_point_readers_survive_mutated_files(tmp_path, edits, suffix):
    base = _valid_npy() if suffix == ".npy" else b"x0,x1\n0.1,0.2\n0.5,0.75\n" if suffix == ".csv" else b"0.1 0.2\n0.5 0.75\n"
    _check_points_reader(tmp_path, "p" + suffix, _mutate(base, edits))


@FUZZ
@given(data=st.binary(max_size=300), suffix=st.sampled_from([".npy", ".txt", ".csv"]))
def test_point_readers_survive_random_bytes(tmp_path, data, suffix):
    _check_points_reader(tmp_path, "r" + suffix, data)


@FUZZ
@given(text=st.text(alphabet="0123456789.,-+eEnaif #\n\t x", max_size=200))
def test_point_readers_survive_numeric_looking_text(tmp_path, text):
    _check_points_reader(tmp_path, "t.txt", text.encode())


@FUZZ
@given(edits=EDITS, payload=st.one_of(st.none(), st.integers(), st.text(max_size=20), st.lists(st.integers(), max_size=3),
                                      st.dictionaries(st.text(max_size=8), st.integers(), max_size=3)))
def test_the_report_cache_reader_never_raises(tmp_path, edits, payload):
    entry = {"format": runner.CACHE_FORMAT, "section": "figures", "key": "k", "version": ldsample.__version__,
             "files": [], "result": {"a": 1}}
    if payload is not None:
        entry["result"] = payload
    hit = tmp_path / "figures-k.json"
    hit.write_bytes(_mutate(json.dumps(entry).encode(), edits))
    said = []
    got = runner._read_cache(hit, "figures", "k", tmp_path, said.append)
    assert got is None or isinstance(got, dict)
    if got is None:
        assert said and hit.name in said[0]


@pytest.fixture(scope="module")
def reference_bytes(tmp_path_factory):
    d = tmp_path_factory.mktemp("refcache")
    import os

    old = os.environ.get("LDSAMPLE_CACHE")
    os.environ["LDSAMPLE_CACHE"] = str(d)
    try:
        good = rendering.reference("scene", 8, spp=4, realizations=2)
    finally:
        if old is None:
            del os.environ["LDSAMPLE_CACHE"]
        else:
            os.environ["LDSAMPLE_CACHE"] = old
    (entry,) = list(d.rglob("*.npz"))
    import numpy

    key = str(numpy.load(entry)["key"])
    return entry.read_bytes(), key, good


@FUZZ
@given(edits=EDITS)
def test_the_reference_cache_reader_never_raises(tmp_path, reference_bytes, edits):
    raw, key, good = reference_bytes
    f = tmp_path / "ref.npz"
    f.write_bytes(_mutate(raw, edits))
    got = rendering._read_reference(f, key, good.shape)
    assert got is None or np.array_equal(got[0], good)


def _joe_kuo_head(rows: int) -> bytes:
    from pathlib import Path

    table = Path(__file__).resolve().parent.parent / "crates/ldsample/data/joe-kuo/new-joe-kuo-6.21201"
    return b"".join(table.read_bytes().splitlines(keepends=True)[: rows + 1])


def test_a_direction_table_file_gives_the_same_sobol_points(tmp_path):
    """`directions=` reads a table in Joe & Kuo's format; the shipped table's head gives the
    shipped sequence, and a shorter table bounds d."""
    f = tmp_path / "jk.txt"
    f.write_bytes(_joe_kuo_head(20))
    assert np.array_equal(ldsample.points("sobol", 64, 21, directions=str(f)), ldsample.points("sobol", 64, 21))
    assert np.array_equal(ldsample.points("sobol", 64, 5, scramble="owen", seed=3, directions=str(f)),
                          ldsample.points("sobol", 64, 5, scramble="owen", seed=3))
    with pytest.raises(ValueError, match="allowed 1..=21"):
        ldsample.points("sobol", 4, 22, directions=str(f))
    with pytest.raises(ValueError, match="No such file"):
        ldsample.points("sobol", 4, 2, directions=str(tmp_path / "missing"))


@FUZZ
@given(edits=EDITS)
def test_direction_table_files_survive_mutation(tmp_path, edits):
    f = tmp_path / "jk.txt"
    f.write_bytes(_mutate(_joe_kuo_head(12), edits))
    try:
        x = ldsample.points("sobol", 32, 4, directions=str(f))
    except ValueError as exc:
        assert "direction table" in str(exc) or "out of range" in str(exc), exc
        return
    # a table that parses is a valid Sobol construction: a (0, m, 1)-net in each coordinate
    assert np.all((x >= 0) & (x < 1))
    for j in range(4):
        assert sorted(np.floor(x[:, j] * 32).astype(int)) == list(range(32))
