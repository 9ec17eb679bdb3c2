#!/usr/bin/env bash
# Builds the documentation site into docs/_build/html (Sphinx with the furo theme; warnings are
# errors), with the Rust crate's `cargo doc` output under rust/. Usage: bash scripts/docs.sh
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --disable-pip-version-check "sphinx>=8" furo myst-parser sphinx-argparse
rm -rf docs/_build
python3 -m sphinx -W --keep-going -q -b html docs docs/_build/html
cargo doc -p ldsample --no-deps --quiet
cp -r target/doc docs/_build/html/rust
echo "docs: docs/_build/html/index.html"
