"""Regressions of the hostile-input review (issue 12): each failed before its fix."""

import subprocess
import sys
import time

import numpy as np
import pytest

import ldsample


@pytest.mark.parametrize("d", [30, 40, 3000])
def test_one_point_in_many_dimensions_is_refused_at_once(d):
    """d >= ~3000 killed the interpreter (stack overflow); d = 25..3000 never returned. Now the
    guard prices the (N + 1)^(d - 2) sweeps: one point is computed up to d = 27 and
    refused above."""
    t = time.perf_counter()
    with pytest.raises(ValueError, match="star-ta"):
        ldsample.discrepancy(np.full((1, d), 0.5))
    assert time.perf_counter() - t < 5


def test_the_cli_survives_a_point_in_3000_dimensions():
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "discrepancy", "-"], input=" ".join(["0.5"] * 3000),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert "star-ta" in r.stderr and "Traceback" not in r.stderr


def test_gfsr_with_dependent_columns_is_refused():
    """delay = 0 made every bit column equal: points (0, 0) or (0.99.., 0.99..)."""
    with pytest.raises(ValueError, match="linearly dependent"):
        ldsample.points("gfsr", 4, 2, delay=0)
    with pytest.raises(ValueError, match="linearly dependent"):
        ldsample.points("gfsr", 4, 2, preset="lewis-payne", delay=0)


def test_a_huge_thread_count_is_a_clear_error_not_a_panic():
    """RAYON_NUM_THREADS=100000 spun for a minute, then printed a rayon panic and backtrace."""
    env = dict(__import__("os").environ, RAYON_NUM_THREADS="100000")
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "lattice", "-n", "64"], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "RAYON_NUM_THREADS" in r.stderr and "panicked" not in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "reproduce", "--tiny", "--jobs", "100000", "--out", "/tmp/never"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "too many" in r.stderr and "panicked" not in r.stderr
    with pytest.raises(ValueError, match="too many"):
        ldsample.points("sobol", 4, 2, workers=100000)


def test_counts_beyond_64_bits_are_a_clear_error():
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "sobol", "-n", "18446744073709551616"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "2**64 - 1" in r.stderr and "Traceback" not in r.stderr
    with pytest.raises(ValueError, match="2\\*\\*64 - 1"):
        ldsample.points("sobol", 2**64, 2)


def test_zaremba_lattices_past_the_korobov_size_use_the_2d_search():
    """N = 16384 with criterion=zaremba said 'zaremba is for 2D searches; in d = 2 ...'."""
    x = ldsample.points("lattice", 16384, 2, criterion="zaremba")
    g = int(round(x[1, 1] * 16384))
    assert g == ldsample.search_lattice(16384, "zaremba")[0]["g"]
    with pytest.raises(ValueError, match="drop method=cbc"):
        ldsample.points("lattice", 64, 2, criterion="zaremba", method="cbc")


@pytest.mark.parametrize("method", ["centered", "wraparound", "mixture", "symmetric", "l2-star"])
def test_l2_in_thousands_of_dimensions_is_finite_or_a_clear_error(method):
    """NaN at d ~ 5000 for four kinds, and a garbage 2e-162 for l2-star (true value 1e-775)."""
    for x in (np.full((10, 5000), 0.3), np.full((10, 800), 0.3), ldsample.points("random", 10, 1500, seed=1)):
        try:
            v = ldsample.discrepancy(x, method)
        except ValueError as e:
            assert "beyond the range of a double" in str(e)
        else:
            assert np.isfinite(v) and v > 0
    # the exact value for identical points: 3^-d - 2 ((1 - x^2)/2)^d + (1 - x)^d
    with pytest.raises(ValueError, match=r"10\^-774\.5"):
        ldsample.discrepancy(np.full((10, 5000), 0.3), "l2-star")


def _limit_address_space():
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))


def test_the_memory_guard_sees_ulimit_v():
    """Under `ulimit -v` a large request aborted the process (SIGABRT, 'memory allocation of
    8000000000 bytes failed'); the guard now takes RLIMIT_AS headroom into account."""
    code = "import ldsample; ldsample.points('sobol', 2**28, 4)"
    r = subprocess.run([sys.executable, "-c", code], preexec_fn=_limit_address_space, capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, (r.returncode, r.stderr[-500:])
    assert "exceeds the memory limit" in r.stderr and "ulimit" in r.stderr


def test_a_bad_ldsample_max_bytes_is_an_error():
    env = dict(__import__("os").environ, LDSAMPLE_MAX_BYTES="abc")
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "sobol", "-n", "4"], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "LDSAMPLE_MAX_BYTES" in r.stderr, r.stderr


def test_silent_acceptances_are_errors(tmp_path):
    from ldsample import warps

    with pytest.raises(ValueError, match="boolean"):
        ldsample.discrepancy(np.ones((4, 2), dtype=bool))
    with pytest.raises(ValueError, match="complex"):
        ldsample.discrepancy(np.full((4, 2), 0.5 + 0.1j))
    with pytest.raises(ValueError, match="zero vector"):
        warps.spherical_triangle([[0.2, 0.3]], [0, 0, 0], [1, 0, 1], [0, 1, 1])
    with pytest.raises(ValueError, match="normal"):
        warps.polygon_irradiance([[0, 0, 1], [1, 0, 1], [0, 1, 1]], [0, 0, 0], [0, 0, 0])
    for bad in ([[0.0, 0.0, 0.0]], [[0.0, 0.0, 2.0]]):
        with pytest.raises(ValueError, match="unit directions"):
            warps.uniform_sphere.inverse(bad)
    f = tmp_path / "c.npy"
    np.save(f, np.full((4, 2), 0.5 + 0.1j))
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "discrepancy", str(f)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "real numbers" in r.stderr


def test_npy_output_follows_the_extension(tmp_path):
    """`-o x.npy` wrote text into x.npy; `--format npy -o x.csv` wrote x.csv.npy; reading a
    bad .npy suggested allow_pickle."""
    f = tmp_path / "sub" / "x.npy"
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "sobol", "-n", "4", "-o", str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(np.load(f), ldsample.points("sobol", 4, 2))
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "sobol", "-n", "4", "--format", "npy", "-o", str(tmp_path / "x.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "contradicts" in r.stderr and not (tmp_path / "x.csv.npy").exists()
    obj = tmp_path / "o.npy"
    np.save(obj, np.array([{"a": 1}], dtype=object), allow_pickle=True)
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "discrepancy", str(obj)], capture_output=True, text=True)
    assert r.returncode == 2 and "allow_pickle" not in r.stderr and "objects" in r.stderr
    fake = tmp_path / "t.npy"
    fake.write_text("0.1 0.2\n")
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "discrepancy", str(fake)], capture_output=True, text=True)
    assert r.returncode == 2 and "not a NumPy .npy file" in r.stderr


def test_a_corrupt_reference_cache_is_recomputed(tmp_path, monkeypatch):
    """A truncated or empty .npz gave BadZipFile/EOFError tracebacks, a wrong-shape entry a
    broadcast error."""
    from ldsample import rendering

    monkeypatch.setenv("LDSAMPLE_CACHE", str(tmp_path))
    good = rendering.reference("scene", 16, spp=16, realizations=2)
    (entry,) = list(tmp_path.rglob("*.npz"))
    raw = entry.read_bytes()
    key = str(np.load(entry)["key"])
    for damage in (b"", raw[: len(raw) // 2], b"PK\x03\x04garbage"):
        entry.write_bytes(damage)
        assert np.array_equal(rendering.reference("scene", 16, spp=16, realizations=2), good)
    for mean in (np.zeros((3, 3)), good.astype(np.float32), good + 1e-9):  # wrong shape, dtype, checksum
        with open(entry, "wb") as fh:
            np.savez_compressed(fh, mean=mean, key=key, info="{}", checksum=rendering._checksum(good))
        assert np.array_equal(rendering.reference("scene", 16, spp=16, realizations=2), good)
    assert np.array_equal(rendering.reference("scene", 16, spp=16, realizations=2), good)
    assert not list(tmp_path.rglob("*.tmp*"))


@pytest.mark.parametrize("args", [
    ["search", "gfsr", "-n", "4096", "--quiet"],
    ["spectrum", "--generator", "random", "-n", "1000000", "--size", "1024", "-o", "{tmp}/s.png"],
    ["render", "zoneplate", "--sampler", "sobol", "--size", "4096", "--spp", "4096", "-o", "{tmp}/r.png"],
    ["discrepancy", "{tmp}/big3d.npy"],
    ["discrepancy", "{tmp}/big2d.npy"],
    ["points", "poisson-disk", "-n", "100000", "--param", "radius=0.1", "--param", "max_attempts=100000000000"],
], ids=["search", "spectrum", "render", "discrepancy", "discrepancy2d", "poisson"])
def test_ctrl_c_stops_long_rust_calls_within_a_second(args, tmp_path):
    """Ctrl-C was ignored by every long Rust call (the kernel had to be restarted in Jupyter)."""
    import signal

    np.save(tmp_path / "big3d.npy", ldsample.points("random", 20000, 3, seed=1))
    if "{tmp}/big2d.npy" in args:
        np.save(tmp_path / "big2d.npy", ldsample.points("random", 2**21, 2, seed=1))  # about 30 s
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    p = subprocess.Popen([sys.executable, "-m", "ldsample.cli"] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    assert p.poll() is None, "the job finished before it could be interrupted"
    t = time.perf_counter()
    p.send_signal(signal.SIGINT)
    try:
        _, err = p.communicate(timeout=20)
    finally:
        p.kill()
    assert time.perf_counter() - t < 1.5, err
    assert p.returncode == 130 and "interrupted" in err and "Traceback" not in err, err


def test_keyboard_interrupt_reaches_python_callers():
    """In Python the interrupted call raises KeyboardInterrupt, and the next call works."""
    import os
    import signal
    import threading

    x = ldsample.points("random", 20000, 3, seed=2)
    threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        ldsample.discrepancy(x)
    assert ldsample.discrepancy(x[:50]) > 0


def test_version_module_entry_and_consistent_range_messages():
    r = subprocess.run([sys.executable, "-m", "ldsample", "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("ldsample ")
    for d in ("-1", "0"):
        r = subprocess.run([sys.executable, "-m", "ldsample", "points", "sobol", "-n", "4", "-d", d], capture_output=True, text=True)
        assert r.returncode == 2 and ">= 1" in r.stderr
    with pytest.raises(ValueError) as e:
        ldsample.points("gfsr-set", 2**16, 2)
    assert "search gfsr" not in str(e.value)  # the search stops at N = 2^14


HOSTILE = [
    (["discrepancy", "{pts}", "--method", "star", "--squared"], "L2 methods"),
    (["discrepancy", "{pts}", "--method", "l2-star", "--count"], "count form"),
    (["search", "lattice", "-n", "64", "--mode", "tausworthe"], "belong to 'search gfsr'"),
    (["search", "gfsr", "-n", "64", "--method", "cbc"], "belong to 'search lattice'"),
    (["spectrum", "{pts}", "--scramble", "owen", "-o", "{tmp}/s.png"], "apply to --generator"),
    (["render", "zoneplate", "--sampler", "sobol", "--spp", "4", "--size", "8", "--tables", "4", "-o", "{tmp}/r.png"], "--strategy table"),
    (["render", "zoneplate", "--sampler", "sobol", "--spp", "4", "--size", "8", "--reference-spp", "64", "-o", "{tmp}/r.png"], "exact"),
    (["points", "sobol", "-n", "-3"], ">= 0"),
    (["points", "sobol", "-n", "4", "-d", "30000"], "maximum"),
    (["points", "nope", "-n", "4"], "unknown generator"),
    (["points", "sobol", "-n", "4", "--scramble", "bogus"], "unknown randomization"),
    (["points", "sobol", "-n", "4", "--param", "bits=16"], "32 or 64"),
    (["points", "jittered", "-n", "50"], "k^d"),
    (["points", "gfsr", "-n", "4", "--param", "delay=0"], "linearly dependent"),
    (["discrepancy", "{tmp}/missing.npy"], "cannot read"),
    (["reproduce", "--tiny", "--out", ""], "empty"),
]


@pytest.mark.parametrize("args,needle", HOSTILE, ids=[" ".join(a[:3]) + f" #{i}" for i, (a, _) in enumerate(HOSTILE)])
def test_hostile_cli_inputs_get_one_clear_line(args, needle, tmp_path):
    pts = tmp_path / "p.txt"
    pts.write_text("0.1 0.2\n0.6 0.7\n")
    args = [a.replace("{pts}", str(pts)).replace("{tmp}", str(tmp_path)) for a in args]
    r = subprocess.run([sys.executable, "-m", "ldsample"] + args, capture_output=True, text=True, timeout=120)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert "Traceback" not in r.stderr and "panicked" not in r.stderr


def test_ignored_options_warn():
    r = subprocess.run([sys.executable, "-m", "ldsample", "points", "sobol", "-n", "2", "--seed", "3"], capture_output=True, text=True)
    assert r.returncode == 0 and "warning: --seed has no effect" in r.stderr
    r = subprocess.run([sys.executable, "-m", "ldsample", "points", "sobol", "-n", "2", "--seed", "3", "--scramble", "owen"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and "warning" not in r.stderr


@pytest.mark.parametrize("cmd", ["points", "plot", "list", "search", "discrepancy", "spectrum", "render", "reproduce"])
def test_every_subcommand_has_examples(cmd):
    r = subprocess.run([sys.executable, "-m", "ldsample", cmd, "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "examples:" in r.stdout and f"ldsample {cmd}" in r.stdout


def test_progress_is_plain_lines_off_a_terminal():
    """Long commands were silent (the first `render scene` took two minutes building its
    reference with no output)."""
    import io

    from ldsample._progress import Progress

    s = io.StringIO()
    with Progress(3, "building", stream=s, delay=0.0) as p:
        for _ in range(3):
            p.advance()
    out = s.getvalue()
    assert "building: 3/3 (100%)" in out and "\r" not in out
    quiet = io.StringIO()
    with Progress(3, "fast", stream=quiet) as p:  # finished within the 2 s delay: nothing shown
        p.advance(3)
    assert quiet.getvalue() == ""


def _counts(call):
    seen = []
    out = call(lambda done, total: seen.append((done, total)))
    return out, seen


@pytest.mark.parametrize("job", ["star2d", "star3d", "l2", "render", "spectrum"])
def test_long_rust_calls_report_progress_and_the_same_result(job):
    """The core's long loops were silent: a 3D exact discrepancy of 20000 points ran 41 s with
    no output. They now count their work off for a bar; the counts rise to the total and the
    result is the one without a bar."""
    rng = np.random.default_rng(3)
    x3, x2, x5, x2big = rng.random((3000, 3)), rng.random((3000, 2)), rng.random((8000, 5)), rng.random((70000, 2))
    calls = {
        "star2d": lambda cb: ldsample.discrepancy(x2big, "star", progress=cb),
        "star3d": lambda cb: ldsample.discrepancy(x3, "star", progress=cb),
        "l2": lambda cb: ldsample.discrepancy(x5, "centered", progress=cb),
        "render": lambda cb: ldsample.render("zoneplate", "sobol", 256, size=512, progress=cb)[0],
        "spectrum": lambda cb: ldsample.periodogram(x2, 256, progress=cb),
    }
    plain = {k: v(False) for k, v in calls.items()}
    got, seen = _counts(calls[job])
    assert seen, "no progress reported"
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:])), seen
    assert seen[-1][0] == seen[-1][1] > 0
    if plain[job] is not None:
        assert np.array_equal(np.asarray(got), np.asarray(plain[job]))
    with pytest.raises(TypeError, match="progress must be"):
        ldsample.discrepancy(x3[:10], "star", progress="yes")


def test_points_in_chunks_with_start():
    """The memory hint said 'generate in chunks with a start index' and there was none."""
    import numpy as np

    whole = ldsample.points("sobol", 96, 3, scramble="owen", seed=4)
    parts = [ldsample.points("sobol", 32, 3, scramble="owen", seed=4, start=s) for s in (0, 32, 64)]
    assert np.array_equal(np.vstack(parts), whole)
    assert np.array_equal(ldsample.points("hammersley", 5, 2, start=10, size=20), ldsample.points("hammersley", 20, 2)[10:15])
    r = subprocess.run([sys.executable, "-m", "ldsample", "points", "halton", "-n", "2", "--start", "3"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.splitlines()[0].split()[0] == repr(0.75)


@pytest.mark.parametrize("preset", ["lewis-payne", "r250", "m521", "m607", "m1279"])
def test_fushimi_tezuka_equals_the_classic_init_for_the_presets(preset):
    """Documented in `ldsample list` and the README: the presets' classic offsets are
    already maximally equidistributed, so the rank-checked init keeps them."""
    a = ldsample.points("gfsr", 500, 2, preset=preset)
    assert np.array_equal(a, ldsample.points("gfsr", 500, 2, preset=preset, init="fushimi-tezuka"))
    assert "equal to lewis-payne" in {p[0]: p[2] for p in ldsample.catalogue()[[g["name"] for g in ldsample.catalogue()].index("gfsr")]["params"]}["init"]


def test_numpy_generators_are_accepted_as_seeds():
    """points() refused numpy.random.Generator seeds that ldsample.scipy accepts."""
    a = ldsample.points("sobol", 8, 2, scramble="owen", seed=np.random.default_rng(5))
    b = ldsample.points("sobol", 8, 2, scramble="owen", seed=np.random.default_rng(5))
    assert np.array_equal(a, b)
    assert ldsample.points("halton", 4, 2, scramble="owen", seed=np.random.SeedSequence(3)).shape == (4, 2)
    with pytest.raises(TypeError):
        ldsample.points("sobol", 4, 2, scramble="owen", seed=1.5)


def test_one_rule_for_defaults_and_1d_arrays(tmp_path):
    """points() defaulted to no scrambling and Sobol() to scrambling with the rule written
    nowhere; a 1-D array was n 1-D points to `discrepancy` but one point to the warps."""
    import ldsample.scipy as lq

    assert np.array_equal(ldsample.points("sobol", 8, 2), ldsample.points("sobol", 8, 2, scramble="none"))
    assert np.array_equal(ldsample.Sobol(2, seed=4).random(8), ldsample.Sobol(2, scramble="lms", seed=4).random(8))
    assert not np.array_equal(lq.Sobol(2, seed=4).random(8), ldsample.points("sobol", 8, 2))  # scrambled, as SciPy
    # a 1-D array is one point: warps give one result without a row axis
    s = ldsample.warps.uniform_sphere
    one = s([0.25, 0.5])
    assert one.shape == (3,) and np.allclose(one, s([[0.25, 0.5]])[0])
    assert np.allclose(s.inverse(one), [0.25, 0.5]) and np.ndim(s.pdf(one)) == 0
    # metrics need a set: the 1-D array is refused with the reshape that was meant
    with pytest.raises(ValueError, match=r"x\[:, None\] for 5 points in 1D"):
        ldsample.discrepancy(np.linspace(0.1, 0.9, 5))
    assert ldsample.discrepancy(np.linspace(0.1, 0.9, 5)[:, None]) == pytest.approx(0.1)


def test_every_cli_option_says_what_it_does():
    import argparse

    from ldsample import cli

    sub = cli.build_parser()._subparsers._group_actions[0].choices
    missing = [f"{name} {a.option_strings or a.dest}" for name, sp in sub.items() for a in sp._actions
               if not a.help and not isinstance(a, argparse._HelpAction)]
    assert not missing, missing


# one valid, fast invocation per subcommand; each option's value is replaced by each bad value
VALID = {
    "points": ["points", "sobol", "-n", "4", "-d", "2", "--scramble", "owen", "--seed", "1", "--start", "0"],
    "plot": ["plot", "sobol", "-n", "16", "-o", "{tmp}/p.png"],
    "search": ["search", "lattice", "-n", "64", "--keep", "2"],
    "discrepancy": ["discrepancy", "{pts}", "--method", "star"],
    "spectrum": ["spectrum", "--generator", "sobol", "-n", "64", "--size", "16", "-o", "{tmp}/s.png"],
    "render": ["render", "zoneplate", "--sampler", "sobol", "--spp", "1", "--size", "8", "--seed", "0", "-o", "{tmp}/r.png"],
    "reproduce": ["reproduce", "--tiny", "--only", "figures", "--out", "{tmp}/rep", "--jobs", "1"],
}
BAD = ["-1", "abc", "", "nan", "inf", "1e400", "2.5", "18446744073709551616", "0x10", "-", "\x00", "9" * 40]


def _cli_matrix():
    cases = []
    for cmd, args in VALID.items():
        for i, tok in enumerate(args):
            if i == 0 or not args[i - 1].startswith("-") or tok.startswith("{"):
                continue  # only option values
            for bad in BAD:
                cases.append((cmd, args[:i] + [bad] + args[i + 1:]))
        cases.append((cmd, args + ["--no-such-option"]))
    return cases


def test_cli_matrix_of_bad_values_never_tracebacks(tmp_path, capsys):
    """Every subcommand x every option x hostile values (about 300 invocations, run in
    process): exit 0 for the few that are valid, else exit 2 with exactly one stderr line
    starting 'ldsample: error', and never a traceback or a panic."""
    from ldsample import cli

    pts = tmp_path / "p.txt"
    pts.write_text("0.1 0.2\n0.6 0.7\n")
    outcomes = {0: 0, 2: 0}
    for cmd, args in _cli_matrix():
        argv = [a.replace("{pts}", str(pts)).replace("{tmp}", str(tmp_path)) for a in args]
        try:
            code = cli.main(argv)
        except SystemExit as exc:  # argparse's own errors
            code = exc.code
        out = capsys.readouterr()
        lines = [ln for ln in out.err.splitlines() if ln.strip() and not ln.startswith("warning")]
        assert code in (0, 2), (argv, code, out.err)
        outcomes[code] += 1
        if code == 2:
            assert len(lines) == 1 and lines[0].startswith("ldsample: error"), (argv, out.err)
        assert "Traceback" not in out.err and "panicked" not in out.err, (argv, out.err)
    print(outcomes)
    assert outcomes[2] > 200, outcomes
