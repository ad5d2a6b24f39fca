"""indentlab.sweep against indentlab-sweep: the DataFrame is the program's
results.csv for the same SPEC (apart from the timings), and a table cut
short is continued with resume=True as --resume continues it."""
import json

import pandas as pd
import pytest

import indentlab
from conftest import run_program

SPEC = {
    "name": "small-wedge",
    "base": {"preset": "fig2"},
    "set": {"grid.dx": 0.04, "boundary.layer_cells": 12, "output.snapshot_interval": 0},
    "axes": {"motion.V": [0.02, 0.05], "material.kappa": [0.25, 0.3]},
}


def without_timing(table):
    return table.drop(columns=["wall_seconds"])


@pytest.fixture(scope="module")
def program_table(sweep_program, tmp_path_factory):
    folder = tmp_path_factory.mktemp("program")
    spec = folder / "spec.json"
    spec.write_text(json.dumps(SPEC))
    done = run_program([sweep_program, str(spec), "--out", str(folder / "out"), "--jobs", "2", "--quiet"])
    assert done.returncode == 0, done.stderr
    return pd.read_csv(folder / "out" / "results.csv", keep_default_na=False, na_values=[""])


def test_dataframe_is_the_programs_table(program_table, tmp_path):
    lines = []
    table = indentlab.sweep(SPEC, out=tmp_path / "out", jobs=2, progress=lines.append)
    assert len(table) == 4 and (table["status"] == "ok").all()
    pd.testing.assert_frame_equal(without_timing(table), without_timing(program_table))
    assert table.attrs["outcome"]["ran"] == 4 and table.attrs["outcome"]["complete"]
    assert len(lines) == 4
    pd.testing.assert_frame_equal(indentlab.read_sweep(tmp_path / "out"), table)


def test_resume_continues_a_table_cut_short(program_table, tmp_path):
    out = tmp_path / "out"
    indentlab.sweep(SPEC, out=out, jobs=1)
    table = out / "results.csv"
    header_and_first = "".join(table.read_text().splitlines(keepends=True)[:2])
    table.write_text(header_and_first)
    with pytest.raises(indentlab.SceneError, match="--resume"):
        indentlab.sweep(SPEC, out=out)
    resumed = indentlab.sweep(SPEC, out=out, jobs=1, resume=True)
    assert resumed.attrs["outcome"]["reused"] == 1 and resumed.attrs["outcome"]["ran"] == 3
    pd.testing.assert_frame_equal(without_timing(resumed), without_timing(program_table))


def test_bad_spec_is_a_scene_error(tmp_path):
    bad = dict(SPEC, axes={"motion.V": {"from": 0.01, "to": 0.02, "steps": 0}})
    with pytest.raises(indentlab.SceneError, match="axes.motion.V.steps"):
        indentlab.sweep(bad, out=tmp_path / "out")
