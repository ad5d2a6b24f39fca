"""indentlab.run against indentlab-batch: the same scene gives the same
summary (apart from timings) and the same datasets bit for bit
(scripts/compare_runs.py); the result's arrays are the file's; a
Simulation stepped by hand is the run's stepping."""
import json

import h5py
import numpy as np
import pytest

import indentlab
from compare_runs import compare, without_timing
from conftest import SMALL_FIG2, run_program, set_args

CASES = {
    "fig2": SMALL_FIG2,
    "impact_wedge": {"grid.dx": 0.04, "boundary.layer_cells": 12},
}


@pytest.fixture(scope="module", params=sorted(CASES))
def pair(request, batch, tmp_path_factory):
    """(Python result, program's file, program's summary) of one scene."""
    name = request.param
    folder = tmp_path_factory.mktemp(name)
    (folder / "program").mkdir()
    (folder / "module").mkdir()
    # The same file name: the summary records the output path, compared by name.
    program_file, summary_file = folder / "program" / "run.h5", folder / "program" / "summary.json"
    done = run_program([batch, "--preset", name, *set_args(CASES[name]), "--quiet",
                        "--output", str(program_file), "--summary", str(summary_file)])
    assert done.returncode == 0, done.stderr
    result = indentlab.run(indentlab.scene(name, CASES[name]), output=folder / "module" / "run.h5")
    return result, program_file, json.loads(summary_file.read_text())


def test_same_summary(pair):
    result, _, program_summary = pair
    assert result.summary["complete"] is True
    assert without_timing(result.summary) == without_timing(program_summary)


def test_same_datasets(pair):
    result, program_file, _ = pair
    assert compare(program_file, result.path) == []


def test_result_arrays_are_the_files(pair):
    result, program_file, _ = pair
    with h5py.File(program_file, "r") as f:
        for name, values in result.series.items():
            np.testing.assert_array_equal(values, f["series/" + name][()])
        for name in ("sigma_yy", "v", "u"):
            np.testing.assert_array_equal(result.surface[name], f["surface/" + name][()])
        np.testing.assert_array_equal(result.x, f["grid/x"][()])
        np.testing.assert_array_equal(result.snapshots.t, f["snapshots/t"][()])
        for name in result.snapshots:
            np.testing.assert_array_equal(result.snapshots[name], f["snapshots/" + name][()])
        if len(result.receivers):
            np.testing.assert_array_equal(result.receivers.positions, f["receivers/positions"][()])
            for name in result.receivers.fields:
                np.testing.assert_array_equal(result.receivers[name], f["receivers/" + name][()])
    assert result.surface.sigma_yy.shape == (len(result.series["t"]), len(result.x))


def test_open_run_reads_the_programs_file(pair):
    result, program_file, program_summary = pair
    opened = indentlab.open_run(program_file)
    assert opened.complete and opened.steps_done == result.steps_done
    assert without_timing(opened.summary) == without_timing(program_summary)
    assert opened.scene == result.scene
    np.testing.assert_array_equal(opened.series["X_subgrid"], result.series["X_subgrid"])


def test_run_without_output_keeps_everything_in_memory(pair):
    result, _, _ = pair
    in_memory = indentlab.run(result.scene)
    assert in_memory.path is None and in_memory.summary["output"] == ""
    for name in result.series:
        np.testing.assert_array_equal(in_memory.series[name], result.series[name])
    for name in result.snapshots:
        np.testing.assert_array_equal(in_memory.snapshots[name], result.snapshots[name])


def test_simulation_stepping_is_the_run(pair):
    result, _, _ = pair
    sim = indentlab.Simulation(result.scene)
    assert sim.steps == result.steps_done
    every = round((result.snapshots.t[1] - result.snapshots.t[0]) / sim.dt)
    for k, t in enumerate(result.snapshots.t):
        sim.step(round(t / sim.dt) - sim.step_index)
        assert sim.t == t
        for name in result.snapshots:
            np.testing.assert_array_equal(sim.field(name).astype(np.float32), result.snapshots.frame(name, k))
    assert every > 1
    sim.step(sim.steps)
    assert sim.finished and sim.t == result.series["t"][-1]
    assert sim.edge == result.series["X_subgrid"][-1] and sim.load == result.series["P"][-1]
    np.testing.assert_array_equal(sim.surface["sigma_yy"], result.surface.sigma_yy[-1])


def test_field_is_a_copy():
    sim = indentlab.Simulation(indentlab.scene("fig2", SMALL_FIG2))
    sim.step(5)
    before = sim.field("sigma_yy")
    kept = before.copy()
    sim.step(5)
    np.testing.assert_array_equal(before, kept)
    assert not np.array_equal(sim.field("sigma_yy"), kept)


def test_bad_field_and_bad_output(tmp_path):
    sim = indentlab.Simulation(indentlab.scene("fig2", SMALL_FIG2))
    with pytest.raises(indentlab.SceneError, match="sigma_yy"):
        sim.field("stress")
    with pytest.raises(indentlab.RunFileError):
        indentlab.run(indentlab.scene("fig2", SMALL_FIG2), output=tmp_path / "missing" / "run.h5")
    with pytest.raises(indentlab.RunFileError):
        indentlab.open_run(tmp_path / "none.h5")
