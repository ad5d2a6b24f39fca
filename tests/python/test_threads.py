"""The GIL is released while the solver runs: two runs in two Python
threads are seen inside the solver at once (the module counts the threads
doing solver work without the GIL), and each gives the result of a run
alone. The CPU over wall time of the pair is printed, not asserted (the
machine is shared)."""
import threading
import time

import numpy as np
import pytest

import indentlab
from indentlab import _core

SCENE = {"grid.dx": 0.005, "boundary.layer_cells": 30, "scheme.threads": 1, "output.snapshot_interval": 0,
         "time.t_end": 1.5}


def test_two_runs_overlap_in_the_solver():
    scene = indentlab.scene("fig2", SCENE)
    alone = indentlab.run(scene)
    # Each run waits after its first step until the other has made its own:
    # from there on both have the rest of their steps to do.
    both_started = threading.Barrier(2, timeout=120)

    def progress(p):
        if p.step == 1:
            both_started.wait()

    results = [None, None]

    def work(k):
        results[k] = indentlab.run(scene, progress=progress)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    _core.reset_gil_free_peak()
    cpu, wall = time.process_time(), time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    now, peak = _core.gil_free_threads()
    print(f"two runs: CPU {cpu:.2f} s over wall {wall:.2f} s = {cpu / wall:.2f}; alone "
          f"{alone.summary['wall_seconds']:.2f} s")
    assert now == 0
    assert peak == 2
    for r in results:
        assert r.complete
        for name in alone.series:
            np.testing.assert_array_equal(r.series[name], alone.series[name])


def test_a_simulation_is_not_read_while_another_thread_steps_it():
    sim = indentlab.Simulation(indentlab.scene("fig2", {**SCENE, "grid.dx": 0.02, "motion.V": 0.005, "time.t_end": 8.0}))
    worker = threading.Thread(target=sim.step, args=(sim.steps,))
    worker.start()
    while _core.gil_free_threads()[0] == 0:
        assert worker.is_alive(), "the step ended before it was seen"
        time.sleep(0.001)
    with pytest.raises(RuntimeError, match="another thread"):
        sim.field("sigma_yy")
    with pytest.raises(RuntimeError, match="another thread"):
        sim.step()
    worker.join()
    assert sim.finished and sim.field("sigma_yy").shape == (sim.ny, sim.nx)
