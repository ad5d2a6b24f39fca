"""indentlab.run without output (its results from the run's memory, no
file) against the run file indentlab-batch writes for the same scene, read
with h5py: every array run() returns is that file's dataset bit for bit
(dtype, shape, bytes), the summary is batch's but for its timings, and with
output= the file is still batch's (scripts/compare_runs.py). A plane preset
with snapshots and receivers, an r-z preset and a friction run."""
import json

import h5py
import numpy as np
import pytest

import indentlab
from compare_runs import compare, without_timing
from conftest import SMALL_FIG2, assert_same, run_program, set_args

CASES = {
    "plane": ("fig2", SMALL_FIG2),
    "rz": ("indent_cone", {"grid.dx": 0.1, "grid.width": 3, "grid.depth": 3, "time.t_end": 2,
                           "boundary.layer_cells": 8, "output.snapshot_interval": 0.4}),
    "friction": ("fig2", {"grid.dx": 0.04, "boundary.layer_cells": 12, "contact": "friction"}),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, batch, tmp_path_factory):
    """(run() without output, run() with output, batch's file, batch's summary) of one scene."""
    preset, changes = CASES[request.param]
    folder = tmp_path_factory.mktemp(request.param)
    (folder / "program").mkdir()
    (folder / "module").mkdir()
    program_file, summary_file = folder / "program" / "run.h5", folder / "program" / "summary.json"
    done = run_program([batch, "--preset", preset, *set_args(changes), "--quiet",
                        "--output", str(program_file), "--summary", str(summary_file)])
    assert done.returncode == 0, done.stderr
    scene = indentlab.scene(preset, changes)
    in_memory = indentlab.run(scene)
    with_file = indentlab.run(scene, output=folder / "module" / "run.h5")
    return in_memory, with_file, program_file, json.loads(summary_file.read_text())


def datasets(group, leave_out=()):
    return sorted(name for name in group if name not in leave_out and not name.startswith("arrival_"))


def test_every_array_is_the_batch_files_dataset(case):
    result, _, program_file, _ = case
    assert result.path is None
    with h5py.File(program_file, "r") as f:
        assert sorted(result.series) == datasets(f["series"])
        for name, values in result.series.items():
            assert_same(values, f["series/" + name], "series/" + name)
        for name in ("sigma_yy", "v", "u"):
            assert_same(result.surface[name], f["surface/" + name], "surface/" + name)
        assert_same(result.surface.t, f["series/t"], "surface.t")
        assert_same(result.x, f["grid/x"], "grid/x")
        assert_same(result.y, f["grid/y"], "grid/y")
        assert len(result.snapshots) > 2
        assert_same(result.snapshots.t, f["snapshots/t"], "snapshots/t")
        assert sorted(result.snapshots.fields) == datasets(f["snapshots"], ("t",))
        for name in result.snapshots:
            assert_same(result.snapshots[name], f["snapshots/" + name], "snapshots/" + name)
            assert not result.snapshots[name].flags.writeable
            frame = result.snapshots.frame(name, 1)
            assert frame.dtype == np.float32 and frame.tobytes() == f["snapshots/" + name][1].tobytes()
        if "receivers" not in f:
            assert len(result.receivers) == 0 and result.receivers.fields == []
            return
        assert len(result.receivers) > 0
        assert_same(result.receivers.positions, f["receivers/positions"], "receivers/positions")
        assert_same(result.receivers.t, f["receivers/t"], "receivers/t")
        for wave in ("P", "S", "R"):
            assert_same(result.receivers.arrivals[wave], f["receivers/arrival_" + wave], "arrival_" + wave)
        assert sorted(result.receivers.fields) == datasets(f["receivers"], ("t", "positions"))
        for name in result.receivers.fields:
            assert_same(result.receivers[name], f["receivers/" + name], "receivers/" + name)


def test_names_and_order_are_those_read_from_the_file(case):
    result, _, program_file, _ = case
    opened = indentlab.open_run(program_file)
    assert list(result.series) == list(opened.series)
    assert result.snapshots.fields == opened.snapshots.fields
    assert result.receivers.fields == opened.receivers.fields
    assert result.scene == opened.scene
    assert result.complete and opened.complete
    assert result.steps_done == opened.steps_done and result.lost == opened.lost == []


def test_summary_is_batchs_but_the_timings(case):
    result, _, _, program_summary = case
    assert result.summary["output"] == "" and program_summary["output"].endswith("run.h5")
    mine, theirs = without_timing(result.summary), without_timing(program_summary)
    del mine["output"], theirs["output"]
    assert mine == theirs


def test_output_still_writes_batchs_file(case):
    _, with_file, program_file, program_summary = case
    assert compare(program_file, with_file.path) == []
    assert without_timing(with_file.summary) == without_timing(program_summary)
