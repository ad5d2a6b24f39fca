"""Shared fixtures of the module's tests: the programs the module is
compared with (their paths from ctest's environment, tests/python/CMakeLists.txt)
and small scenes that run in a fraction of a second."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

# A coarse Fig. 2 (d/25): the preset's physics on a grid that runs in ~0.1 s,
# with a receiver so that every part of the run file is there.
SMALL_FIG2 = {"grid.dx": 0.04, "boundary.layer_cells": 12, "receivers": [[0.3, 0.2]],
              "output.receiver_fields": ["sigma_yy"]}


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config):
    """tmp_path's directories in one base directory per session under TMPDIR
    (pytest's own default keeps a user's last three sessions in
    pytest-of-USER), unless --basetemp names one."""
    if config.option.basetemp is None:
        config.option.basetemp = str(Path(tempfile.gettempdir()) / f"indentlab_pytest_{os.getpid()}")


@pytest.fixture(scope="session", autouse=True)
def _base_temp_removed_after_a_pass(request, tmp_path_factory):
    """The session's base directory removed when every test passed, kept (and
    its path printed) when one failed, as tests/support/scratch_dir.hpp does:
    BASE.scratch-held beside it until then tells tests/support/check_test_tmp.py
    that a failed or killed session left it."""
    base = tmp_path_factory.getbasetemp()
    held = Path(f"{base}.scratch-held")
    held.write_text("held by a running pytest session\n")
    yield
    if request.session.testsfailed:
        print(f"\na test failed; its temporary directories are kept: {base}", file=sys.stderr)
        return
    shutil.rmtree(base, onerror=lambda _f, path, err: print(f"cannot remove {path}: {err[1]}", file=sys.stderr))
    held.unlink()


def _program(variable):
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"{variable} is not set (run through ctest)")
    return path


@pytest.fixture(scope="session")
def batch():
    """Path of indentlab-batch."""
    return _program("INDENTLAB_BATCH_EXE")


@pytest.fixture(scope="session")
def sweep_program():
    """Path of indentlab-sweep."""
    return _program("INDENTLAB_SWEEP_EXE")


def set_args(changes):
    """The --set arguments of a dict of dotted changes, each value as JSON."""
    args = []
    for key, value in changes.items():
        args += ["--set", f"{key}={json.dumps(value)}"]
    return args


def run_program(args, **kwargs):
    """Runs a program, returning the CompletedProcess (text output)."""
    return subprocess.run(args, capture_output=True, text=True, timeout=300, **kwargs)


def assert_same(array, dataset, name):
    """`array` has the same dtype, shape and bytes as the file's h5py dataset."""
    stored = dataset[()]
    assert isinstance(array, np.ndarray), name
    assert array.dtype == stored.dtype and array.shape == stored.shape, (name, array.dtype, array.shape,
                                                                         stored.dtype, stored.shape)
    assert array.tobytes() == stored.tobytes(), name
