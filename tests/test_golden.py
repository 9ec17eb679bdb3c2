"""Golden vectors: the first 4 points (d = 2, seed = 7) of every generator and randomization,
as exact float.hex values. A failure means seeded results changed for every user: bump the
version and say so in the changelog, or fix the regression."""

import pytest

import ldsample

GOLDEN = [
    ('sobol', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.0000000000000p-1', '0x1.0000000000000p-1'], ['0x1.8000000000000p-1', '0x1.0000000000000p-2'], ['0x1.0000000000000p-2', '0x1.8000000000000p-1']]),
    ('sobol', 'digital-shift', [['0x1.7d033c3800000p-1', '0x1.49e2c10a00000p-1'], ['0x1.f40cf0e000000p-3', '0x1.278b042800000p-3'], ['0x1.fa06787000000p-2', '0x1.c9e2c10a00000p-1'], ['0x1.fd033c3800000p-1', '0x1.93c5821400000p-2']]),
    ('sobol', 'owen', [['0x1.427abd8000000p-3', '0x1.db93a50400000p-1'], ['0x1.b2e4b03400000p-1', '0x1.46b6fd8000000p-5'], ['0x1.0395e7d800000p-1', '0x1.7558a11a00000p-1'], ['0x1.7bd64c2800000p-2', '0x1.b92ef1b000000p-2']]),
    ('sobol', 'lms', [['0x1.7d033c3800000p-1', '0x1.49e2c10a00000p-1'], ['0x1.a151bd5800000p-2', '0x1.7094432000000p-4'], ['0x1.e61abe4800000p-3', '0x1.e622d8f400000p-1'], ['0x1.d42d4d0600000p-1', '0x1.03a5233400000p-2']]),
    ('halton', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.0000000000000p-1', '0x1.5555555555555p-2'], ['0x1.0000000000000p-2', '0x1.5555555555555p-1'], ['0x1.8000000000000p-1', '0x1.c71c71c71c71cp-4']]),
    ('halton', 'digit-permutation', [['0x1.9a7d91c8196c2p-2', '0x1.e01ab8bc7d106p-1'], ['0x1.cd3ec8e40cb61p-1', '0x1.158ac6ce4f762p-2'], ['0x1.34fb239032d84p-3', '0x1.35700e11d265cp-1'], ['0x1.4d3ec8e40cb61p-1', '0x1.6e539c4ab5f3fp-1']]),
    ('halton', 'owen', [['0x1.115312dd9200bp-1', '0x1.0c5dbdd9ee0cfp-2'], ['0x1.73a17a43d0d2ep-2', '0x1.6420b468aceb1p-1'], ['0x1.e83973fd1b7afp-1', '0x1.213395c11f6ebp-1'], ['0x1.fe110ea296c00p-5', '0x1.05e20495331f3p-7']]),
    ('halton', 'cranley-patterson', [['0x1.26d54aa46327fp-1', '0x1.aceef44f3386ap-1'], ['0x1.36aa552319400p-4', '0x1.5e667be778c50p-3'], ['0x1.a6d54aa46327fp-1', '0x1.024449a488dc0p-1'], ['0x1.4daa9548c6500p-2', '0x1.e5d282881714ep-1']]),
    ('hammersley', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.0000000000000p-2', '0x1.0000000000000p-1'], ['0x1.0000000000000p-1', '0x1.0000000000000p-2'], ['0x1.8000000000000p-1', '0x1.8000000000000p-1']]),
    ('hammersley', 'digit-permutation', [['0x1.fe7ce7d800400p-2', '0x1.9a7d91c8196c2p-2'], ['0x1.fcf9cfb000800p-3', '0x1.cd3ec8e40cb61p-1'], ['0x1.ff3e73ec00200p-1', '0x1.34fb239032d84p-3'], ['0x1.7f3e73ec00200p-1', '0x1.4d3ec8e40cb61p-1']]),
    ('hammersley', 'owen', [['0x1.b02cd9ea22a62p-2', '0x1.765ba6c49da2cp-3'], ['0x1.7d969be3dbef0p-4', '0x1.119bedc7ba0e4p-1'], ['0x1.eeddcd44807e8p-1', '0x1.8a98cc21989eep-2'], ['0x1.11018fb56ef83p-1', '0x1.b0bda55f820abp-1']]),
    ('hammersley', 'cranley-patterson', [['0x1.26d54aa46327fp-1', '0x1.aceef44f3386ap-1'], ['0x1.a6d54aa46327fp-1', '0x1.59dde89e670d4p-2'], ['0x1.36aa552319400p-4', '0x1.6777a2799c350p-4'], ['0x1.4daa9548c6500p-2', '0x1.2ceef44f3386ap-1']]),
    ('random', 'none', [['0x1.542120415999cp-3', '0x1.3279bbf8c3aaep-1'], ['0x1.8e03645a1b6b0p-3', '0x1.e424c3c64669bp-1'], ['0x1.e96a7d5704436p-2', '0x1.ad95636fcacaep-1'], ['0x1.649b21289ab24p-3', '0x1.ef0d96da7b71cp-3']]),
    ('ansi-rand', 'none', [['0x1.31b0000000000p-1', '0x1.3270000000000p-2'], ['0x1.53a0000000000p-2', '0x1.6248000000000p-1'], ['0x1.fc4c000000000p-1', '0x1.a4a0000000000p-4'], ['0x1.f488000000000p-1', '0x1.f0b8000000000p-1']]),
    ('jittered', 'none', [['0x1.21118c4d3afe5p-2', '0x1.0bd20931dc1d9p-2'], ['0x1.476f7f61735cep-1', '0x1.ca4c6cc0912cbp-2'], ['0x1.671a0d0ea2f73p-2', '0x1.025060ced0de2p-1'], ['0x1.2ac8412cea872p-1', '0x1.471af3d8e4c5ap-1']]),
    ('n-rooks', 'none', [['0x1.484463134ebf9p-1', '0x1.c2f4824c77076p-1'], ['0x1.1dbdfd85cd73ap-4', '0x1.e526366048966p-2'], ['0x1.d9c68343a8bddp-1', '0x1.01283067686f1p-1'], ['0x1.2ac8412cea872p-2', '0x1.1c6bcf6393168p-4']]),
    ('poisson-disk', 'none', [['0x1.dc0e824a57f76p-1', '0x1.74618a74021e1p-1'], ['0x1.969acc92659dfp-1', '0x1.aa0885e91b7d4p-3'], ['0x1.c675b9dc3c528p-3', '0x1.5ddba7a27d528p-4'], ['0x1.06d7d734df76bp-1', '0x1.5ae57397b2abbp-1']]),
    ('gfsr', 'none', [['0x1.ab643cb800000p-1', '0x1.813bac2400000p-2'], ['0x1.632e0a1400000p-2', '0x1.6c0dc34400000p-1'], ['0x1.3993052000000p-1', '0x1.9b5e57ec00000p-1'], ['0x1.3e8a45d000000p-3', '0x1.29349b8600000p-1']]),
    ('gfsr-set', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.4000000000000p-1', '0x1.0000000000000p-4'], ['0x1.0000000000000p-4', '0x1.4000000000000p-2'], ['0x1.4000000000000p-2', '0x1.0000000000000p-3']]),
    ('gfsr-set', 'digital-shift', [['0x1.7d033c3800000p-1', '0x1.49e2c10a00000p-1'], ['0x1.e819e1c000000p-4', '0x1.69e2c10a00000p-1'], ['0x1.5d033c3800000p-1', '0x1.e9e2c10a00000p-1'], ['0x1.dd033c3800000p-1', '0x1.09e2c10a00000p-1']]),
    ('gfsr-set', 'owen', [['0x1.427abd8000000p-3', '0x1.db93a50400000p-1'], ['0x1.c1345b3c00000p-1', '0x1.fd5c8d8e00000p-1'], ['0x1.f5e94da800000p-3', '0x1.4afa21b800000p-1'], ['0x1.02a2f31000000p-2', '0x1.a0a9376e00000p-1']]),
    ('lattice', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.0000000000000p-2', '0x1.0000000000000p-2'], ['0x1.0000000000000p-1', '0x1.0000000000000p-1'], ['0x1.8000000000000p-1', '0x1.8000000000000p-1']]),
    ('lattice', 'cranley-patterson', [['0x1.0648e5c38320cp-1', '0x1.81c659e8aa59ep-1'], ['0x1.8648e5c38320cp-1', '0x1.c659e8aa59e00p-9'], ['0x1.923970e0c8300p-7', '0x1.038cb3d154b3cp-2'], ['0x1.0c91cb8706418p-2', '0x1.01c659e8aa59ep-1']]),
    ('fibonacci', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.3b13b13b13b14p-4', '0x1.3b13b13b13b14p-1'], ['0x1.3b13b13b13b14p-3', '0x1.d89d89d89d89ep-3'], ['0x1.d89d89d89d89ep-3', '0x1.b13b13b13b13bp-1']]),
    ('fibonacci', 'cranley-patterson', [['0x1.0648e5c38320cp-1', '0x1.81c659e8aa59ep-1'], ['0x1.2dab5beae596ep-1', '0x1.79b416477c164p-2'], ['0x1.550dd212480d1p-1', '0x1.f7edbc5ed1bc6p-1'], ['0x1.7c704839aa834p-1', '0x1.33016d99e56d8p-1']]),
    ('lattice-sequence', 'none', [['0x0.0p+0', '0x0.0p+0'], ['0x1.0000000000000p-1', '0x1.0000000000000p-1'], ['0x1.0000000000000p-2', '0x1.8000000000000p-1'], ['0x1.8000000000000p-1', '0x1.0000000000000p-2']]),
    ('lattice-sequence', 'cranley-patterson', [['0x1.0648e5c38320cp-1', '0x1.81c659e8aa59ep-1'], ['0x1.923970e0c8300p-7', '0x1.038cb3d154b3cp-2'], ['0x1.8648e5c38320cp-1', '0x1.01c659e8aa59ep-1'], ['0x1.0c91cb8706418p-2', '0x1.c659e8aa59e00p-9']]),
]

# point sets whose size must be a power of two or a Fibonacci number
SIZES = {"gfsr-set": 16, "fibonacci": 13}


@pytest.mark.parametrize("name,scramble,rows", GOLDEN, ids=[f"{g[0]}-{g[1]}" for g in GOLDEN])
def test_golden(name, scramble, rows):
    got = ldsample.points(name, SIZES.get(name, 4), 2, scramble=scramble, seed=7)[:4].tolist()
    assert [[x.hex() for x in row] for row in got] == rows


def test_every_generator_and_randomization_is_pinned():
    pinned = {(n, s) for n, s, _ in GOLDEN}
    listed = {(g["name"], s) for g in ldsample.catalogue() for s in g["randomizations"]}
    assert pinned == listed
