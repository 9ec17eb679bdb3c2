"""`ldsample reproduce`: the paper's experiments re-run on this machine, as an HTML report.

- `paper`: the paper's published numbers; `protocol`: presets and how we read its protocol;
- one module per section (`figures`, `discrepancy`, `render`, `convergence`, `lighting`,
  `spectra`), listed in order in `sections.SECTIONS`;
- `runner.run`: the sections with progress, resume cache and Ctrl-C handling, then the report.
"""

from .paper import PAPER_RMSE, PAPER_TABLE3, PAPER_TIMES
from .protocol import PRESETS, Preset
from .runner import run
from .sections import SECTIONS

__all__ = ["PAPER_RMSE", "PAPER_TABLE3", "PAPER_TIMES", "PRESETS", "Preset", "SECTIONS", "run"]
