"""RunResult.friction and RunResult.sliding: a friction run's /friction group
and a sliding run's /sliding group, against the run file indentlab-batch
writes for the same scene, read with h5py: every array is that file's
dataset bit for bit (dtype, shape, bytes), from run() in memory, from
run(output=...) and from open_run() of batch's file. And a check the solver
does not make itself: in gross sliding the tangential force on the punch is
mu times its normal load (Amontons-Coulomb), at every step where no node
enters contact to round-off, and on average over the run to first order in h."""
import h5py
import numpy as np
import pytest

import indentlab
from conftest import assert_same, run_program, set_args

CASES = {
    "friction": ("fig2", {"grid.dx": 0.04, "boundary.layer_cells": 12, "contact": "friction"}),
    # A parabola pressed while it slides slowly: a stick zone off its axis and
    # slipping ends (docs/friction.md, a sliding punch's stick zone).
    "sliding_friction": ("fig2", {"punch.shape": "parabola", "punch.b": 0.4, "motion.kind": "velocity",
                                  "motion.V": 0.02, "motion.U": 0.003, "contact": "friction",
                                  "grid.dx": 0.04, "grid.width": 1.6, "grid.depth": 1.0,
                                  "boundary.layer_cells": 8, "time.t_end": 0.8}),
    "sliding_smooth": ("slide_subrayleigh", {"grid.dx": 0.04, "boundary.layer_cells": 12, "time.t_end": 0.6}),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, batch, tmp_path_factory):
    """(name, {how: RunResult}, batch's file) of one scene: run() in memory,
    run(output=), open_run() of batch's file."""
    preset, changes = CASES[request.param]
    folder = tmp_path_factory.mktemp(request.param)
    program_file = folder / "program.h5"
    done = run_program([batch, "--preset", preset, *set_args(changes), "--quiet", "--output", str(program_file)])
    assert done.returncode == 0, done.stderr
    scene = indentlab.scene(preset, changes)
    results = {"memory": indentlab.run(scene), "output": indentlab.run(scene, output=folder / "module.h5"),
               "open_run": indentlab.open_run(program_file)}
    return request.param, results, program_file


def assert_group_is_the_files(arrays, f, group):
    """`arrays` holds the file's group `group` by its names, or is empty when the file has none."""
    if group not in f:
        assert arrays == {}, group
        return
    assert sorted(arrays) == sorted(f[group]), group
    for name, values in arrays.items():
        assert_same(values, f[group + "/" + name], group + "/" + name)


def test_friction_and_sliding_are_the_files_datasets(case):
    name, results, program_file = case
    with h5py.File(program_file, "r") as f:
        assert ("friction" in f) == name.endswith("friction")
        assert ("sliding" in f) == name.startswith("sliding")
        if name == "sliding_friction":  # the arrays hold more than NaN and one state
            assert np.isfinite(f["sliding/stick_left"][()]).any() and np.isfinite(f["sliding/stick_right"][()]).any()
            assert (f["friction/state"][()] == 1).any() and (f["friction/state"][()] == 2).any()
        for how, result in results.items():
            assert len(result.series["t"]) > 10, how
            assert_group_is_the_files(result.friction, f, "friction")
            assert_group_is_the_files(result.sliding, f, "sliding")


def test_rows_beyond_the_series_are_cut_to_it(batch, tmp_path):
    """A step's /sliding and /friction rows reach the file before its
    /series row (RunRecorder::record_stored_step), so a file whose writer
    stopped between them holds more of those rows than of t. Made here from
    batch's file by two more rows in every /sliding and /friction dataset
    (h5py): open_run gives each array the first len(t) rows of its dataset,
    stick_left and stick_right among them."""
    preset, changes = CASES["sliding_friction"]
    path = tmp_path / "rows_beyond.h5"
    done = run_program([batch, "--preset", preset, *set_args(changes), "--quiet", "--output", str(path)])
    assert done.returncode == 0, done.stderr
    expected = {}
    with h5py.File(path, "r+") as f:
        n = len(f["series/t"])
        for group in ("sliding", "friction"):
            for name, dataset in f[group].items():
                expected[group, name] = dataset[()]
                dataset.resize(n + 2, axis=0)
                dataset[n:] = 7.0
        assert sorted(name for group, name in expected if group == "sliding") == [
            "X_left", "X_right", "stick_left", "stick_right", "x_p"]
    result = indentlab.open_run(path)
    assert len(result.series["t"]) == n
    for (group, name), rows in expected.items():
        got = getattr(result, group)[name]
        assert len(rows) == n and got.shape == rows.shape, (group, name, got.shape, rows.shape)
        assert got.tobytes() == rows.tobytes(), (group, name)


def test_a_run_without_friction_or_sliding_has_neither():
    result = indentlab.run(indentlab.scene("fig2", {"grid.dx": 0.04, "boundary.layer_cells": 12,
                                                    "output.snapshot_interval": 0}))
    assert result.friction == {} and result.sliding == {}


def gross_sliding(dx, layer_cells):
    """A cylinder dead-loaded onto the surface while it slides at U = 0.3 with
    mu = 0.3 (slide_subrayleigh with friction), to t = 1, kept in memory."""
    return indentlab.run(indentlab.scene("slide_subrayleigh", {
        "grid.dx": dx, "boundary.layer_cells": layer_cells, "contact": "friction", "time.t_end": 1.0,
        "output.snapshot_interval": 0}))


def shear_force(result):
    """Tangential force of the surface shear, -sum_i h sigma_xy_i (the nodes
    in contact are interior nodes, of width h), per stored step."""
    return -(result.friction["sigma_xy"] * result.scene["grid"]["dx"]).sum(axis=1)


@pytest.fixture(scope="module")
def sliding_runs():
    return [gross_sliding(0.04, 12), gross_sliding(0.02, 24), gross_sliding(0.01, 48)]


def test_gross_sliding_sticks_nowhere(sliding_runs):
    """The premise of the checks below: no node sticks at any stored step."""
    for result in sliding_runs:
        assert not (result.friction["state"] == 1).any()
        assert np.isnan(result.sliding["stick_left"]).all() and np.isnan(result.sliding["stick_right"]).all()
        assert (result.friction["state"] == 2).any()


def test_gross_sliding_shear_is_mu_times_the_load_where_no_node_enters(sliding_runs):
    """Every node in contact slips, so its shear is mu times its pressure, and
    the shear force is mu P (P the run's load series, the solver's own sum)
    but for the nodes that enter contact in the step, which carry no shear
    in it (docs/friction.md, rule 4): left out here, to round-off (measured
    below 1e-15)."""
    for result in sliding_runs:
        mu = result.scene["friction"]["mu"]
        state, shear = result.friction["state"], result.friction["sigma_xy"]
        entering = ((state != 0) & (shear == 0)).any(axis=1)
        loaded = result.series["P"] > 0
        kept = loaded & ~entering
        assert kept.sum() > len(kept) / 2
        force, load = shear_force(result)[kept], result.series["P"][kept]
        assert np.abs(force - mu * load).max() <= 1e-12 * np.abs(mu * load).max()


def test_gross_sliding_shear_tends_to_mu_times_the_load(sliding_runs):
    """Over t in (0.3, 1] (after the first touch) the shear force's sum over
    the stored steps against mu times the load's: the deficit the entering
    nodes make is first order in h (measured 0.0069, 0.0034, 0.0018 at d/25,
    d/50, d/100: ratios 2.0 and 1.9), so the shear force tends to mu P.
    Asserted: a deficit (>= 0) that falls at least 1.5 times per halving of h."""
    deficits = []
    for result in sliding_runs:
        late = result.series["t"] > 0.3
        mu = result.scene["friction"]["mu"]
        deficits.append(1 - shear_force(result)[late].sum() / (mu * result.series["P"][late].sum()))
    assert all(d >= 0 for d in deficits), deficits
    assert deficits[0] >= 1.5 * deficits[1] and deficits[1] >= 1.5 * deficits[2], deficits
