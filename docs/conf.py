"""Sphinx configuration: furo theme, Markdown pages (MyST), the Python API from docstrings,
the CLI reference from the argparse parser. Built by `bash scripts/docs.sh`."""

import os
import sys

sys.path.insert(0, os.path.abspath("../python"))

project = "ldsample"
author = "the ldsample authors"
copyright = "2026, the ldsample authors"
extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinxarg.ext"]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
exclude_patterns = ["_build", "README.md"]
html_theme = "furo"
html_title = "ldsample"
html_static_path = []
myst_heading_anchors = 3
autodoc_member_order = "bysource"
autodoc_typehints = "description"
napoleon_numpy_docstring = True
suppress_warnings = ["myst.header", "myst.domains"]
