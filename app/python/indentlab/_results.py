"""Runs read back: the run file of docs/reference/run_file.md as NumPy arrays."""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Dict, Iterator, List, NamedTuple, Optional

import numpy as np

from . import _core


class Progress(NamedTuple):
    """What a run's progress callback receives: steps done, steps of the run,
    time t (d/c1), sub-grid contact edge X (d) and load P on the punch."""

    step: int
    steps: int
    t: float
    edge: float
    load: float


@dataclass
class Surface:
    """Surface histories: row k holds the surface at time t[k], column i at
    x[i]; arrays (len(t), len(x)). sigma_yy in lam + 2 mu, v and u in d."""

    x: np.ndarray
    t: np.ndarray
    sigma_yy: np.ndarray
    v: np.ndarray
    u: np.ndarray

    def __getitem__(self, name: str) -> np.ndarray:
        return getattr(self, name)


class Snapshots:
    """Field snapshots at the times ``t``: ``snapshots["sigma_yy"]`` is an
    array (len(t), ny, nx) of float32 (row j at depth y[j], column i at x[i]),
    read-only, read from the run file when first asked for (a run without a
    file holds them already); ``frame(field, k)`` one of them."""

    def __init__(self, run_file: _core.RunFile, path: Optional[str], x: np.ndarray, y: np.ndarray):
        self._file = run_file
        self._path = path
        self._cache: Dict[str, np.ndarray] = dict(run_file.snapshot_values)
        self.t: np.ndarray = run_file.snapshot_t
        self.fields: List[str] = list(run_file.snapshot_fields)
        self.x, self.y = x, y

    def __len__(self) -> int:
        return len(self.t)

    def __iter__(self) -> Iterator[str]:
        return iter(self.fields)

    def __contains__(self, name: object) -> bool:
        return name in self.fields

    def frame(self, name: str, index: int) -> np.ndarray:
        """Snapshot ``index`` of field ``name``, (ny, nx)."""
        return self[name][index]

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.fields:
            raise KeyError(f"{name!r}: the run file holds snapshots of {self.fields or 'no field'}")
        if name not in self._cache:
            frames = [self._file.read_snapshot(self._path, name, k) for k in range(len(self.t))]
            shape = (0, len(self.y), len(self.x))
            values = np.stack(frames) if frames else np.zeros(shape, np.float32)
            values.setflags(write=False)
            self._cache[name] = values
        return self._cache[name]


@dataclass
class Receivers:
    """Receiver traces: ``positions`` (r, 2) in d, sample times ``t``,
    predicted ``arrivals`` ("P", "S", "R": r values each, d/c1) and, per
    field in ``fields``, ``receivers[field]`` an array (len(t), r)."""

    positions: np.ndarray
    t: np.ndarray
    arrivals: Dict[str, np.ndarray]
    values: Dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def fields(self) -> List[str]:
        return list(self.values)

    def __len__(self) -> int:
        return len(self.positions)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[name]


class RunResult:
    """A run, from ``indentlab.run`` or ``indentlab.open_run``.

    summary    the --summary JSON of indentlab-batch as a dict (empty for a
               partial file)
    scene      the scene that ran, as a dict
    complete   False for a run stopped early (Ctrl-C, divergence)
    steps_done steps the file holds
    x, y       grid nodes (d)
    series     time series by the file's names: t, X (grid edge),
               X_subgrid, P, p, p_dot, t_P (one value per stored step)
    surface    surface histories over x and t (Surface)
    friction   a friction run's /friction group by the file's names:
               stick_edge (one value per stored step), sigma_xy and state
               (len(t), nx); empty for another contact law
    sliding    a sliding run's /sliding group by the file's names: x_p,
               X_left, X_right and, with friction, stick_left, stick_right
               (one value per stored step); empty for a punch pressed in place
    snapshots  field snapshots (Snapshots)
    receivers  receiver traces (Receivers)
    path       the run file, or None when the run kept no file
    lost       what could not be read from a damaged partial file
    """

    def __init__(self, run_file: _core.RunFile, path: Optional[str], summary: Optional[dict] = None):
        self.path = path
        self.scene: dict = json.loads(run_file.scene_json)
        if summary is None:
            summary = json.loads(run_file.summary_json) if run_file.summary_json else {}
        self.summary: dict = summary
        self.complete: bool = bool(run_file.complete)
        self.steps_done: int = run_file.steps_done
        self.x: np.ndarray = run_file.x
        self.y: np.ndarray = run_file.y
        self.series: Dict[str, np.ndarray] = dict(run_file.series)
        surf = run_file.surface
        self.surface = Surface(self.x, self.series["t"], surf["sigma_yy"], surf["v"], surf["u"])
        self.friction: Dict[str, np.ndarray] = dict(run_file.friction)
        self.sliding: Dict[str, np.ndarray] = dict(run_file.sliding)
        self.snapshots = Snapshots(run_file, path, self.x, self.y)
        positions = np.array(run_file.receiver_positions, dtype=float).reshape(-1, 2)
        self.receivers = Receivers(positions, run_file.receiver_t, dict(run_file.receiver_arrivals),
                                   dict(run_file.receiver_values))
        self.lost: List[str] = list(run_file.lost)

    def __repr__(self) -> str:
        state = "complete" if self.complete else "partial"
        return (f"<indentlab.RunResult {self.scene.get('name', '')!r}, {state}, {self.steps_done} steps, "
                f"file {self.path!r}>")


def open_run(path: "os.PathLike[str] | str") -> RunResult:
    """Reads a run file (indentlab-batch --output, indentlab.run(output=...)),
    complete or partial. Raises RunFileError for a missing or foreign file."""
    path = os.fspath(path)
    return RunResult(_core.read_run_file(path), path)
