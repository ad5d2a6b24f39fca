"""IndentLab from Python: scenes, runs, run files, simulations stepped by
hand, and parameter sweeps, over the solver library itself (no subprocess).

    import indentlab
    s = indentlab.scene("fig2", {"motion.V": 0.03})
    r = indentlab.run(s, output="fig2.h5")
    print(r.summary["contact_speed"], r.summary["contact_speed_reference"])
    X = r.series["X_subgrid"]             # numpy, one value per stored step

Quantities are the solver's dimensionless ones (docs/method.md section 2):
lengths in d, time in d/c1, speeds over c1, stresses in lam + 2 mu. A
scene is a plain dict with every key of docs/reference/scene.md. Runs and
sweeps release the GIL; Ctrl-C raises KeyboardInterrupt after the step
under way, leaving a partial run file as indentlab-batch does. See
docs/python.md.
"""
from __future__ import annotations

import json
import os
from typing import Any, Callable, List, Mapping, Optional, Union

import numpy as np

from . import _core
from . import analytic
from ._errors import Error, RunError, RunFileError, SceneError
from ._results import Progress, Receivers, RunResult, Snapshots, Surface, open_run
from ._sweep import read_sweep, sweep

__all__ = [
    "Error", "RunError", "RunFileError", "SceneError", "Progress", "Receivers", "RunResult", "Simulation",
    "Snapshots", "Surface", "analytic", "field_names", "open_run", "preset", "presets", "read_sweep", "run",
    "scene", "sweep", "validate",
]

SceneSource = Union[Mapping[str, Any], str, "os.PathLike[str]"]


def presets() -> List[str]:
    """Names of the built-in presets ("fig2", ...)."""
    return list(_core.preset_names())


def preset(name: str) -> dict:
    """The preset's scene as a dict (every key). SceneError for an unknown name."""
    return json.loads(_core.preset_text(name))


def field_names() -> List[str]:
    """Names of the fields of output.fields and Simulation.field ("u", ..., "sigma_yy", ...)."""
    return list(_core.field_names())


def _set_value(value: Any) -> str:
    """The VALUE of KEY=VALUE: a string as given (parsed as --set parses it:
    JSON when it parses, a number with a unit, else text), else JSON."""
    if isinstance(value, str):
        return value
    return json.dumps(value, default=lambda v: v.item() if isinstance(v, np.generic) else v.tolist())


def _source(source: SceneSource) -> tuple:
    """("preset" | "file" | "json", text) for a scene source."""
    if isinstance(source, Mapping):
        return "json", json.dumps(dict(source), default=lambda v: v.item())
    if isinstance(source, os.PathLike):
        return "file", os.fspath(source)
    if not isinstance(source, str):
        raise TypeError(f"scene: expected a dict, a preset name or a JSON file, got {type(source).__name__}")
    if source.lstrip().startswith("{"):
        return "json", source
    if os.sep in source or source.endswith(".json") or os.path.exists(source):
        return "file", source
    return "preset", source


def _scene_text(source: SceneSource, changes: Optional[Mapping[str, Any]] = None) -> tuple:
    kind, text = _source(source)
    sets = [f"{key}={_set_value(value)}" for key, value in (changes or {}).items()]
    return _core.scene_text(kind, text, sets)


def scene(source: SceneSource = "fig2", changes: Optional[Mapping[str, Any]] = None, /, **more: Any) -> dict:
    """A validated scene as a dict.

    source   a preset name ("fig2"), a scene dict (missing keys take their
             defaults) or the path of a scene JSON file
    changes  dotted changes applied in order, as --set KEY=VALUE does:
             ``scene("fig2", {"motion.V": 0.03, "grid.dx": 0.01})``; keyword
             arguments too: ``scene("fig2", **{"motion.V": 0.03})``. A
             string value is read as the text after --set KEY= is: with
             a material chosen, ``{"motion.V": "120m/s"}`` is in SI units
             (docs/units.md)

    Raises SceneError (a ValueError) with indentlab-batch's one-line message
    naming the key and its allowed range. Warnings of the validation (a far
    boundary's reflection reaching the surface, ...) come with ``validate``.
    """
    text, _ = _scene_text(source, {**(changes or {}), **more})
    return json.loads(text)


def validate(source: SceneSource) -> List[str]:
    """Validates a scene (as ``scene`` does) and returns its warnings."""
    return list(_scene_text(source)[1])


def run(scene: SceneSource, output: "Optional[os.PathLike[str] | str]" = None,
        progress: Optional[Callable[[Progress], Any]] = None) -> RunResult:
    """Runs a scene to its end as indentlab-batch does and returns the result.

    scene     a scene dict, preset name or scene file (validated first)
    output    path of the run file to write (the same file as
              ``indentlab-batch --output``); None: no file, the results
              (snapshots included) come from the run's memory, the same
              values the file would hold
    progress  called with a Progress (step, steps, t, edge, load) after the
              first step, about five times a second, and after the last;
              an exception it raises stops the run and is raised

    The GIL is released while the solver steps. Ctrl-C stops the run after
    the step under way and raises KeyboardInterrupt; the partial run file
    (complete = 0) stays at ``output``. Raises SceneError for a bad scene,
    RunFileError when the file cannot be written, RunError on divergence.
    """
    text, _ = _scene_text(scene)
    callback = None if progress is None else (lambda *values: progress(Progress(*values)))
    if output is not None:
        path = os.fspath(output)
        summary = json.loads(_core.run(text, path, callback))
        return RunResult(_core.read_run_file(path), path, summary)
    summary_text, results = _core.run_in_memory(text, callback)
    result = RunResult(results, None, json.loads(summary_text))
    result.summary["output"] = ""  # no file (the summary's JSON has null)
    return result


class Simulation(_core.Simulation):
    """A simulation stepped by hand, for live plots.

        sim = indentlab.Simulation("fig2")
        while not sim.finished:
            sim.step(20)
            plt.imshow(sim.field("sigma_yy"))

    ``step(n)`` advances up to n steps with the GIL released (Ctrl-C:
    KeyboardInterrupt after the pass under way); ``t``, ``edge``, ``load``,
    ``surface`` and ``field(name)`` read the state as NumPy copies, (ny, nx)
    for a field, row j at depth y[j], column i at x[i]. One thread steps a
    Simulation at a time; it is the same stepping as ``run``'s.
    """

    def __init__(self, scene: SceneSource = "fig2"):
        text, _ = _scene_text(scene)
        super().__init__(text)
        self._scene = json.loads(text)

    @property
    def scene(self) -> dict:
        """The scene, as a dict."""
        return self._scene

    @property
    def x(self) -> np.ndarray:
        """Node abscissae x_i = i h (d)."""
        return np.arange(self.nx) * self.h

    @property
    def y(self) -> np.ndarray:
        """Node depths y_j = j h (d)."""
        return np.arange(self.ny) * self.h
