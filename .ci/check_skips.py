#!/usr/bin/env python3
"""Skips that count: reads the JUnit file of a ctest run (ctest --output-junit)
and the list of tests CI expects to run (.ci/expected_to_run.txt), prints
every test that was skipped (GTEST_SKIP or a ctest skip) with its reason, and
fails (exit 1) if a listed test was skipped, was not run, or is missing from
the run, so that a test cannot stop running without CI saying so, or if two
tests of the run have one name (their outcomes cannot be told apart).

usage: check_skips.py JUNIT.xml EXPECTED.txt
  EXPECTED.txt: one ctest test name a line; '#' starts a comment.
"""
import sys
import xml.etree.ElementTree as ET


def skip_reason(case):
    """The reason GoogleTest printed after 'Skipped', or ctest's message."""
    out = case.findtext("system-out") or ""
    lines = out.splitlines()
    for k, line in enumerate(lines):
        if line.rstrip().endswith(": Skipped") and k + 1 < len(lines):
            return lines[k + 1].strip()
    skipped = case.find("skipped")
    if skipped is not None and skipped.get("message"):
        return skipped.get("message")
    return "(no reason printed)"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    junit, expected_path = sys.argv[1], sys.argv[2]
    expected = []
    with open(expected_path) as f:
        for line in f:
            name = line.split("#", 1)[0].strip()
            if name:
                expected.append(name)
    status = {}
    reasons = {}
    twice = set()
    for case in ET.parse(junit).getroot().iter("testcase"):
        name = case.get("name")
        if name in status:
            twice.add(name)
        s = case.get("status", "run")
        if case.find("skipped") is not None and s == "run":
            s = "skipped"
        status[name] = s
        if s in ("skipped", "notrun", "disabled"):
            reasons[name] = skip_reason(case)
    skipped = sorted(n for n, s in status.items() if s in ("skipped", "notrun", "disabled"))
    print(f"check_skips: {len(status)} tests in the run, {len(skipped)} not run")
    for n in skipped:
        mark = "EXPECTED TO RUN" if n in expected else "allowed here"
        print(f"  {status[n]:8} {n}: {reasons[n]}  [{mark}]")
    missing = [n for n in expected if n not in status]
    bad = [n for n in expected if n in status and status[n] in ("skipped", "notrun", "disabled")]
    for n in missing:
        print(f"  missing  {n}: listed in {expected_path} but not in the run  [EXPECTED TO RUN]")
    for n in sorted(twice):
        print(f"  twice    {n}: two tests of one name, of which only the last outcome is read")
    if bad or missing:
        print(f"check_skips: {len(bad) + len(missing)} of the {len(expected)} tests CI expects to run did not run")
    if bad or missing or twice:
        sys.exit(1)
    print(f"check_skips: all {len(expected)} tests CI expects to run ran")


if __name__ == "__main__":
    main()
