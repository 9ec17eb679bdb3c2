"""A pytest plugin that puts `ldsample.scipy` in place of `scipy.stats.qmc` before SciPy's own
QMC tests are imported: `pytest -p scipy_qmc_plugin .../scipy/stats/tests/test_qmc.py`.
Every public name of `scipy.stats.qmc` that `ldsample.scipy` defines is replaced (the engines,
`discrepancy`, `update_discrepancy`, ...). In `scipy.stats._qmc` only the functions the tests
import from there directly are replaced: SciPy's own classes built on its Sobol (such as
`MultivariateNormalQMC`, re-exported by ldsample.scipy) keep SciPy's engine inside."""


def pytest_configure(config):
    import scipy.stats._qmc as private
    from scipy.stats import qmc

    import ldsample.scipy as ours

    for name in qmc.__all__:
        if name in ours.__dict__ and ours.__dict__[name] is not getattr(qmc, name):
            setattr(qmc, name, ours.__dict__[name])
    for name in ("update_discrepancy",):
        if name in ours.__dict__:
            setattr(private, name, ours.__dict__[name])
