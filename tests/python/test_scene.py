"""Scenes from Python against the program: presets, dotted changes, and the
errors, whose message must be indentlab-batch's own line."""
import json

import pytest

import indentlab
from conftest import run_program, set_args


def test_presets_are_the_programs(batch):
    names = indentlab.presets()
    assert "fig2" in names and "fig3" in names
    for name in ("fig2", "impact_wedge"):
        printed = run_program([batch, "--preset", name, "--print-scene"])
        assert printed.returncode == 0, printed.stderr
        assert indentlab.preset(name) == json.loads(printed.stdout)


def test_dotted_changes_as_set(batch):
    changes = {"motion.V": 0.03, "grid.dx": 0.04, "boundary.layer_cells": 12, "punch.shape": "parabola"}
    printed = run_program([batch, "--preset", "fig2", *set_args(changes), "--print-scene"])
    assert printed.returncode == 0, printed.stderr
    expected = json.loads(printed.stdout)
    assert indentlab.scene("fig2", changes) == expected
    assert indentlab.scene("fig2", **changes) == expected
    # A dict is a scene too, and a file.
    assert indentlab.scene(expected) == expected


def test_string_values_are_read_as_set_reads_them(batch):
    changes = {"units.material": "steel", "motion.V": "120m/s", "grid.dx": "0.2mm", "punch.shape": "wedge"}
    args = []
    for key, value in changes.items():
        args += ["--set", f"{key}={value}"]
    printed = run_program([batch, "--preset", "fig2", *args, "--print-scene"])
    assert printed.returncode == 0, printed.stderr
    assert indentlab.scene("fig2", changes) == json.loads(printed.stdout)


def test_scene_file(tmp_path):
    path = tmp_path / "mine.json"
    path.write_text(json.dumps({"material": {"kappa": 0.25}}))
    assert indentlab.scene(path)["material"]["kappa"] == 0.25
    assert indentlab.scene(str(path), {"material.kappa": 0.2})["material"]["kappa"] == 0.2


@pytest.mark.parametrize("changes", [
    {"material.kappa": 0.7},
    {"grid.dx": -1},
    {"punch.shape": "circle"},
    {"motion.nonsense": 1},
])
def test_scene_error_is_the_programs_message(batch, changes):
    refused = run_program([batch, "--preset", "fig2", *set_args(changes), "--print-scene"])
    assert refused.returncode == 2
    line = refused.stderr.strip()
    assert line.startswith("indentlab-batch: ") and "\n" not in line
    with pytest.raises(indentlab.SceneError) as caught:
        indentlab.scene("fig2", changes)
    assert isinstance(caught.value, ValueError)
    assert str(caught.value) == line[len("indentlab-batch: "):]
    assert caught.value.key and caught.value.key in str(caught.value)


def test_unknown_preset_names_the_choices():
    with pytest.raises(indentlab.SceneError) as caught:
        indentlab.preset("fig99")
    assert "fig2" in str(caught.value)


def test_help_and_stubs_describe_the_api():
    import inspect
    from pathlib import Path

    for name in ("scene", "run", "open_run", "sweep", "Simulation", "presets", "preset"):
        assert inspect.getdoc(getattr(indentlab, name)), name
    assert inspect.getdoc(indentlab.Simulation.step)
    stubs = Path(indentlab.__file__).with_name("_core.pyi").read_text()
    for name in ("def run", "def sweep", "class Simulation", "class RunFile", "def step"):
        assert name in stubs
