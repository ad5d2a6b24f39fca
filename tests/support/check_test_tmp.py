#!/usr/bin/env python3
"""The first and the last test of every ctest run: nothing a passed test made
in its temporary directory may be left behind.

ctest gives every test TMPDIR and TEST_TMPDIR (GoogleTest's TempDir() reads
it first) = ROOT/<test name>, each character but letters, digits and ._-
made '_' (cmake/TestTmp.cmake).

  check_test_tmp.py prepare ROOT   touches ROOT/.run-started (the setup fixture)
  check_test_tmp.py check ROOT     lists what this run left (the cleanup fixture)

An entry of a test's directory made after ROOT/.run-started (its ctime, which
nothing can set back) is what a test of this run left there; tests that did
not run in this run (ctest -R, -L) made none. A directory with
<directory>.scratch-held beside it is excused: tests/support/scratch_dir.hpp's
ScratchDir and the pytest session (tests/python/conftest.py) keep that file
until they remove their directory after a pass, so it remains only when the
test failed (the directory kept on purpose, its path printed) or was killed.
Anything else is a leak, and the check fails naming each test and its entries.
"""
import sys
from pathlib import Path

STAMP = ".run-started"
HELD = ".scratch-held"


def left_by_this_run(test_dir, since):
    """The entries of test_dir made after `since` that no held scratch excuses."""
    new = sorted(e for e in test_dir.iterdir() if e.lstat().st_ctime_ns > since)
    excused = set()
    for e in new:
        if e.name.endswith(HELD):
            excused |= {e.name, e.name[: -len(HELD)]}
    return [e for e in new if e.name not in excused]


def check(root):
    stamp = root / STAMP
    if not stamp.exists():
        sys.exit(f"check_test_tmp: {stamp} is missing: the setup fixture test_tmp.Prepare did not run")
    since = stamp.stat().st_mtime_ns
    leaks = {}
    for test_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        left = left_by_this_run(test_dir, since)
        if left:
            leaks[test_dir.name] = left
    if not leaks:
        print(f"check_test_tmp: no test of this run left anything in {root}/<test>")
        return
    print(f"check_test_tmp: {len(leaks)} test(s) left files in their TMPDIR (none of them a failed test's kept scratch):")
    for test, left in leaks.items():
        print(f"  {test}:")
        for e in left:
            print(f"    {e.name}{'/' if e.is_dir() else ''}")
    sys.exit(1)


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("prepare", "check"):
        sys.exit(__doc__)
    root = Path(sys.argv[2])
    if sys.argv[1] == "prepare":
        root.mkdir(parents=True, exist_ok=True)
        (root / STAMP).touch()
    else:
        check(root)


if __name__ == "__main__":
    main()
