#!/usr/bin/env python3
"""Opens a run's report.html in headless Chromium (Debian's chromium) and checks that the
3-D canvas draws.

  check_report.py RUN_DIR [--min-pixels N]

The page's script renders one frame with the model and one without, and writes how many
pixels differ into <p id="view-status" data-pixels="N">; Chromium's --dump-dom gives the DOM
after the scripts ran. Also checks that the page loads nothing from elsewhere (no src or
href to another host: it must work offline) and that the three SVG plots are there.
Exits 1 on a failure.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile


def fail(message):
    print("check_report: FAILED: " + message)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run_dir")
    parser.add_argument("--min-pixels", type=int, default=10000)
    args = parser.parse_args()
    page = os.path.abspath(os.path.join(args.run_dir, "report.html"))
    if not os.path.exists(page):
        fail(f"{page} is missing")
    html = open(page, encoding="utf-8").read()
    external = re.findall(r'(?:src|href)\s*=\s*"(?:https?:)?//[^"]*"', html)
    if external:
        fail(f"the page loads from elsewhere: {external[:3]}")
    for svg in ("top_view.svg", "radius_profile.svg", "force_state.svg"):
        if not os.path.exists(os.path.join(args.run_dir, svg)):
            fail(f"{svg} is missing")
    if html.count("<svg") < 3:
        fail("the page has fewer than three plots")
    chromium = shutil.which("chromium")
    if not chromium:
        fail("chromium is not installed (scripts/bootstrap installs it)")
    profile = tempfile.mkdtemp(prefix="tactus-chromium-")
    try:
        done = subprocess.run(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--user-data-dir=" + profile, "--enable-unsafe-swiftshader",
             "--use-angle=swiftshader", "--virtual-time-budget=10000", "--window-size=1100,900",
             "--dump-dom", "file://" + page],
            capture_output=True, text=True, timeout=180)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    status = re.search(r'<p id="view-status"( data-pixels="(\d+)")?>([^<]*)<', done.stdout)
    if not status:
        fail(f"no view-status in Chromium's DOM (exit {done.returncode}):\n{done.stderr[-2000:]}")
    if status.group(2) is None:
        fail("the 3-D view did not draw: " + status.group(3))
    pixels = int(status.group(2))
    print(f"check_report: Chromium: {status.group(3)}")
    if pixels < args.min_pixels:
        fail(f"the 3-D view drew {pixels} pixels, fewer than {args.min_pixels}")


if __name__ == "__main__":
    main()
