"""The docstring examples run and print what they say."""

import doctest
import importlib

import pytest

MODULES = ["ldsample", "ldsample._api", "ldsample.engines", "ldsample.scipy", "ldsample.metrics", "ldsample.search", "ldsample.stats", "ldsample.rendering", "ldsample.warps"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    assert name == "ldsample.scipy" or result.attempted > 0
