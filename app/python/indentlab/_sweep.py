"""Parameter sweeps (docs/sweeps.md) from Python: the results table as a pandas DataFrame."""
from __future__ import annotations

import json
import os
from typing import Any, Callable, Mapping, Optional, Union

from . import _core

SpecSource = Union[Mapping[str, Any], str, "os.PathLike[str]"]


def _spec_source(spec: SpecSource) -> tuple:
    if isinstance(spec, Mapping):
        return "json", json.dumps(spec)
    text = os.fspath(spec)
    if text.lstrip().startswith("{"):
        return "json", text
    return "file", text


def read_sweep(out: "os.PathLike[str] | str"):
    """The table ``out``/results.csv as a pandas DataFrame (an empty cell is
    NaN; every other text as written, "none" and "NA" included)."""
    import pandas as pd

    return pd.read_csv(os.path.join(os.fspath(out), "results.csv"), keep_default_na=False, na_values=[""])


def sweep(spec: SpecSource, out: "os.PathLike[str] | str", jobs: Optional[int] = None, resume: bool = False,
          progress: Optional[Callable[[str], Any]] = None):
    """Runs a sweep as ``indentlab-sweep SPEC --out DIR [--jobs N] [--resume]``
    does and returns DIR/results.csv as a pandas DataFrame.

    spec      the SPEC: a dict, a JSON file's path or JSON text (docs/sweeps.md)
    out       the sweep's directory (created; with resume=True an earlier one
              of the same SPEC, whose ok rows are kept)
    jobs      cases run at once (default: the machine's cores)
    progress  called with each progress line (one per finished case)

    The GIL is released while the cases run. Ctrl-C stops the sweep as
    SIGINT stops the program: finished rows stay in results.csv, and
    ``sweep(spec, out, resume=True)`` continues it; KeyboardInterrupt is
    raised. ``df.attrs["outcome"]`` holds total, reused, ran, not_ok,
    cancelled and complete. Bad SPECs raise SceneError.
    """
    kind, source = _spec_source(spec)
    out = os.fspath(out)
    outcome = _core.sweep(kind, source, out, 0 if jobs is None else int(jobs), bool(resume), progress)
    table = read_sweep(out)
    table.attrs["outcome"] = outcome
    return table
