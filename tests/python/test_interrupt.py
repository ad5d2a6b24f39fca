"""Ctrl-C: SIGINT raises KeyboardInterrupt out of indentlab.run after the
step under way and leaves the partial run file (complete = 0) that
indentlab-batch leaves when it is interrupted; a sweep interrupted keeps its
finished rows and is continued with resume=True."""
import os
import signal
import subprocess
import sys
import threading
import time

import h5py
import pandas as pd
import pytest

import indentlab
from conftest import set_args

# Long enough (10 000 steps) not to end before the signal; a slow punch, so
# that its contact stays inside the grid.
LONG = {"motion.V": 0.0004, "grid.dx": 0.04, "boundary.layer_cells": 12, "time.t_end": 200.0, "output.snapshot_interval": 20.0}


def interrupt_when(event):
    """Sends SIGINT to this process once `event` is set (from another thread)."""
    def send():
        assert event.wait(120)
        os.kill(os.getpid(), signal.SIGINT)

    thread = threading.Thread(target=send, daemon=True)
    thread.start()
    return thread


def wait_for_file(path, process):
    deadline = time.monotonic() + 120
    while not os.path.exists(path):
        assert process.poll() is None and time.monotonic() < deadline, "the program never opened its file"
        time.sleep(0.01)


def layout(path):
    with h5py.File(path, "r") as f:
        names = []
        f.visit(names.append)
        return sorted(names), int(f.attrs["complete"])


def test_ctrl_c_stops_the_run_and_leaves_the_programs_partial_file(batch, tmp_path):
    scene = indentlab.scene("fig2", LONG)
    started = threading.Event()
    sender = interrupt_when(started)
    out = tmp_path / "module.h5"
    with pytest.raises(KeyboardInterrupt):
        indentlab.run(scene, output=out, progress=lambda p: started.set())
    sender.join()
    partial = indentlab.open_run(out)
    assert not partial.complete and not (tmp_path / "module.h5.partial").exists()
    assert 0 < partial.steps_done < 10000
    assert partial.summary["complete"] is False

    program_out = tmp_path / "batch.h5"
    program = subprocess.Popen([batch, "--preset", "fig2", *set_args(LONG), "--quiet", "--output",
                                str(program_out)], stderr=subprocess.PIPE, text=True)
    wait_for_file(f"{program_out}.partial", program)
    program.send_signal(signal.SIGINT)
    _, err = program.communicate(timeout=120)
    assert program.returncode == 128 + signal.SIGINT, err
    assert "partial results written" in err
    assert layout(out) == layout(program_out)
    assert layout(out)[1] == 0


def test_ctrl_c_in_a_sweep_keeps_the_finished_rows(tmp_path):
    spec = {"base": {"preset": "fig2"},
            "set": {"grid.dx": 0.03, "boundary.layer_cells": 15, "output.snapshot_interval": 0},
            "axes": {"motion.V": [0.01, 0.015, 0.02, 0.025, 0.03, 0.035]}}
    first_row = threading.Event()
    sender = interrupt_when(first_row)
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        indentlab.sweep(spec, out=out, jobs=1, progress=lambda line: first_row.set())
    sender.join()
    kept = pd.read_csv(out / "results.csv")
    assert 1 <= len(kept) < 6
    resumed = indentlab.sweep(spec, out=out, jobs=1, resume=True)
    assert resumed.attrs["outcome"]["reused"] == len(kept)
    assert len(resumed) == 6 and (resumed["status"] == "ok").all()


CHILD = """
import sys
import indentlab

scene = indentlab.scene("fig2", {changes!r})
try:
    indentlab.run(scene, output=sys.argv[1], progress=lambda p: print("step", p.step, flush=True))
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(3)
"""


def test_ctrl_c_to_a_python_process_running_a_run(tmp_path):
    out = tmp_path / "child.h5"
    child = subprocess.Popen([sys.executable, "-c", CHILD.format(changes=LONG), str(out)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().startswith("step 1"), child.stderr.read()
    child.send_signal(signal.SIGINT)
    said, err = child.communicate(timeout=120)
    assert child.returncode == 3, err
    assert said.splitlines()[-1] == "KeyboardInterrupt"
    partial = indentlab.open_run(out)
    assert not partial.complete and 0 < partial.steps_done < 10000


def test_an_exception_from_progress_stops_the_run_and_is_raised(tmp_path):
    class Enough(Exception):
        pass

    def progress(p):
        raise Enough(p.step)

    out = tmp_path / "run.h5"
    with pytest.raises(Enough):
        indentlab.run(indentlab.scene("fig2", LONG), output=out, progress=progress)
    partial = indentlab.open_run(out)
    assert not partial.complete and 0 < partial.steps_done < 10000


def test_ctrl_c_stops_simulation_step_and_the_simulation_steps_on():
    from indentlab import _core

    sim = indentlab.Simulation(indentlab.scene("fig2", LONG))
    inside = threading.Event()

    def watch():
        while _core.gil_free_threads()[0] == 0:
            time.sleep(0.001)
        inside.set()

    threading.Thread(target=watch, daemon=True).start()
    sender = interrupt_when(inside)
    with pytest.raises(KeyboardInterrupt):
        sim.step(sim.steps)
    sender.join()
    stopped_at = sim.step_index
    assert 0 < stopped_at < sim.steps
    sim.step(3)
    assert sim.step_index == stopped_at + 3
