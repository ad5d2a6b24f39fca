#!/usr/bin/env python3
"""Makes every screenshot of README.md and docs/ (resources/screenshots/*.png)
from the commands the documentation prints, and checks that it does.

    python3 scripts/screenshots.py [--build build]   # run them all, write resources/screenshots/
    python3 scripts/screenshots.py --only gui_regime.png
    python3 scripts/screenshots.py --check           # the commands printed are the ones below

Each picture is listed below with the commands that make it, written exactly
as docs/gallery.md prints them (a long command broken over lines with a
backslash there counts as one line), and the file its last command writes.
The commands run in a scratch folder (with `resources` linked to the source
tree's), with the programs of the build folder first on the PATH, through
`sh -c`: the command printed is the command run. --check fails when a
command is not printed verbatim in the gallery, or when a page refers to a
screenshot that no entry makes; the docs test runs it.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHOTS_DIR = ROOT / "resources" / "screenshots"
GALLERY = ROOT / "docs" / "gallery.md"

# (picture, commands as printed in docs/gallery.md, the file the last one
# writes: a name, or a pattern of which the last file in name order is taken)
SHOTS = [
    ("fig2_sigma_yy.png",
     ["indentlab-batch --preset fig2 --frames out --field sigma_yy --every 10"],
     "out/sigma_yy_00200.png"),
    ("gui_transonic.png",
     ["xvfb-run -a indentlab --preset fig3 --screenshot gui_transonic.png --steps 70"],
     "gui_transonic.png"),
    ("fig4_v_plots.png",
     ["indentlab-batch --preset fig4 --frames out --field v --every 1000 --layout plots"],
     "out/v_*.png"),
    ("gui_accelerating_div.png",
     ["xvfb-run -a indentlab --preset fig6 --field div --screenshot gui_accelerating_div.png --steps 90"],
     "gui_accelerating_div.png"),
    ("gui_impact.png",
     ["xvfb-run -a indentlab --preset impact_cylinder --screenshot gui_impact.png --steps 205"],
     "gui_impact.png"),
    ("gui_axisym_section.png",
     ["xvfb-run -a indentlab --preset impact_sphere --set grid.width=3 --set grid.depth=3 "
      "--field sigma_tt --screenshot gui_axisym_section.png --steps 220"],
     "gui_axisym_section.png"),
    ("gui_axisym_revolved.png",
     ["xvfb-run -a indentlab --preset impact_sphere --set grid.width=3 --set grid.depth=3 "
      "--field sigma_tt --revolved --screenshot gui_axisym_revolved.png --steps 220"],
     "gui_axisym_revolved.png"),
    ("gui_presenter.png",
     ['xvfb-run -a -s "-screen 0 1920x1080x24" indentlab --preset fig4 --presenter '
      "--screenshot gui_presenter.png --steps 80 --size 1920x1080"],
     "gui_presenter.png"),
    ("gui_lesson.png",
     ["xvfb-run -a indentlab --preset fig6 --screenshot gui_lesson.png"],
     "gui_lesson.png"),
    ("gui_receivers.png",
     ["xvfb-run -a indentlab --preset fig6 --set 'receivers=[[0.5,0],[0.6,0.3]]' --set units.material=steel "
      "--screenshot gui_receivers.png --steps 200"],
     "gui_receivers.png"),
    ("gui_compare.png",
     ["xvfb-run -a indentlab --preset fig2 --reference-set motion.V=0.0164 --difference "
      "--screenshot gui_compare.png --steps 70"],
     "gui_compare.png"),
    ("gui_regime.png",
     ["indentlab-sweep resources/sweeps/wedge_three_regimes.json --out three",
      "xvfb-run -a indentlab --preset fig2 --sweep three --screenshot gui_regime.png --steps 100"],
     "gui_regime.png"),
]


def printed_text(path):
    """The page with each backslash-continued line joined into one."""
    return re.sub(r"\\\n\s*", "", path.read_text())


def check():
    """Problems: commands not printed verbatim, screenshots no entry makes."""
    problems = []
    gallery = printed_text(GALLERY)
    for name, commands, _ in SHOTS:
        for c in commands:
            if c not in gallery:
                problems.append(f"{name}: the command is not printed in docs/gallery.md: {c}")
    made = {name for name, _, _ in SHOTS}
    pages = [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))
    # Any command a user page prints that writes one of the pictures is one
    # of ours (docs/engineering/ keeps the commands of its time).
    ours = {c for _, commands, _ in SHOTS for c in commands}
    for page in pages:
        if "engineering" in page.parts:
            continue
        text = printed_text(page)
        for line in re.findall(r"`([^`\n]*--screenshot[^`\n]*)`|^ {4,}(\S.*--screenshot.*)$", text, re.M):
            printed = (line[0] or line[1]).strip()
            target = re.search(r"--screenshot\s+(\S+)", printed)
            if target and Path(target.group(1)).name in made and printed not in ours:
                problems.append(f"{page.relative_to(ROOT)}: prints a command the script does not run: {printed}")
    for page in pages:
        for ref in re.findall(r"resources/screenshots/([\w.-]+\.png)", page.read_text()):
            if ref not in made:
                problems.append(f"{page.relative_to(ROOT)}: {ref} is made by no entry of scripts/screenshots.py")
    for name in made:
        if not any(f"resources/screenshots/{name}" in p.read_text() for p in pages):
            problems.append(f"{name}: made but shown on no page")
    return problems


def make(build, only):
    """Runs the commands of each picture (or of `only`) and copies the picture in."""
    env = dict(os.environ)
    env["PATH"] = str((build / "app").resolve()) + os.pathsep + env.get("PATH", "")
    env["OMP_WAIT_POLICY"] = "passive"
    for name, commands, written in SHOTS:
        if only and name not in only:
            continue
        with tempfile.TemporaryDirectory(prefix="indentlab_shot_") as scratch:
            os.symlink(ROOT / "resources", Path(scratch) / "resources")
            for c in commands:
                print(f"[{name}] {c}", flush=True)
                subprocess.run(["sh", "-c", c], cwd=scratch, env=env, check=True)
            # A pattern: the last file it matches (the run's last frame).
            files = sorted(Path(scratch).glob(written))
            if not files:
                raise SystemExit(f"screenshots: {name}: the commands wrote no {written}")
            shutil.copyfile(files[-1], SHOTS_DIR / name)
        print(f"  -> resources/screenshots/{name}", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=ROOT / "build", help="the build folder (its app/ programs)")
    ap.add_argument("--only", action="append", help="make only this picture (repeatable)")
    ap.add_argument("--check", action="store_true", help="only check the commands against the docs")
    a = ap.parse_args()
    problems = check()
    for p in problems:
        print(f"screenshots: {p}", file=sys.stderr)
    if problems:
        return 1
    if a.check:
        print(f"screenshots: {len(SHOTS)} pictures, every command printed in docs/gallery.md")
        return 0
    make(a.build, a.only)
    return 0


if __name__ == "__main__":
    sys.exit(main())
