#!/usr/bin/env python3
"""Every test ctest lists has a name of its own.

Two tests of one name (a GoogleTest case compiled into two programs) run the
same work twice where it is the same test, share one temporary directory
(cmake/TestTmp.cmake names it after the test), and reach the JUnit file as
one name, of which .ci/check_skips.py keeps one outcome only.

  check_test_names.py CTEST BUILD_DIR

Reads `CTEST --test-dir BUILD_DIR --show-only=json-v1` (the tests of the
programs built so far) and fails naming each name listed more than once with
the commands that register it.
"""
import collections
import json
import subprocess
import sys


def program(command):
    """The program a test runs: for a GoogleTest case the word before its
    --gtest_filter (after xvfb-run's own words for the GUI tests)."""
    for k, word in enumerate(command):
        if word.startswith("--gtest_filter") and k > 0:
            return command[k - 1]
    return command[0] if command else "(no command)"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    ctest, build = sys.argv[1], sys.argv[2]
    listing = subprocess.run([ctest, "--test-dir", build, "--show-only=json-v1"], check=True,
                             capture_output=True, text=True).stdout
    tests = json.loads(listing)["tests"]
    commands = collections.defaultdict(list)
    for t in tests:
        commands[t["name"]].append(program(t.get("command", [])))
    twice = {n: c for n, c in commands.items() if len(c) > 1}
    for name, cmds in sorted(twice.items()):
        print(f"check_test_names: {name} is registered {len(cmds)} times: {', '.join(cmds)}")
    if twice:
        print(f"check_test_names: {len(twice)} of {len(commands)} test names are registered more than once")
        sys.exit(1)
    print(f"check_test_names: all {len(tests)} tests have names of their own")


if __name__ == "__main__":
    main()
