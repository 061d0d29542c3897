#!/usr/bin/env python3
"""The replay in a real browser: headless Chromium opens the replay of a short run of the arm
FMU (the arm released at q[2] = 0.5 rad, falling for 0.5 s) from disk and
  - logs no console error or uncaught exception, and asks for nothing but the file itself;
  - draws the arm: its orange links cover a good part of the screenshots at the first and the
    last time, and the force arrow (a force added to the result) is drawn at both;
  - shows it moving: the arm's pixels at those two times are mostly different ones;
  - plays when Play is pressed, the slider seeks, the arrow scale choice scales the arrows.
Exits 77 (ctest: skipped) when there is no Chromium.

usage: test_browser.py --lwr-cosim EXE --fmu LwrArm.fmu --work DIR
"""

import argparse
import colorsys
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "viewer"))

import png  # noqa: E402
from lwr_replay import chromium as cdp  # noqa: E402

SKIP = 77
WIDTH, HEIGHT = 960, 600


def classify(rows):
    """Masks (sets of pixel positions) of the arm's orange and of the force arrows' crimson."""
    arm, arrow = set(), set()
    for y, row in enumerate(rows):
        for x, (r, g, b) in enumerate(row):
            h, s, v = colorsys.rgb_to_hsv(r / 255, g / 255, b / 255)
            if s > 0.45 and v > 0.2:
                if 15 / 360 <= h <= 45 / 360:
                    arm.add((x, y))
                elif h >= 330 / 360 or h <= 8 / 360:
                    arrow.add((x, y))
    return arm, arrow


def with_force_columns(source, target):
    """A copy of the result with a contact force of 40 N along link 7's CoM-frame z (no
    moment), in the columns a contact world writes (body[7].f, body[7].t)."""
    with open(source, newline="") as f:
        rows = list(csv.reader(f))
    extra = ["body[7].f[1]", "body[7].f[2]", "body[7].f[3]", "body[7].t[1]", "body[7].t[2]", "body[7].t[3]"]
    with open(target, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows[0] + extra)
        for row in rows[1:]:
            w.writerow(row + ["0", "0", "40", "0", "0", "0"])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lwr-cosim", required=True)
    p.add_argument("--fmu", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    chromium = cdp.find_chromium()
    if chromium is None:
        print("skipped: no Chromium (/usr/bin/chromium; Debian packages chromium and chromium-driver)")
        return SKIP
    os.makedirs(args.work, exist_ok=True)
    run = os.path.join(args.work, "fall.csv")
    subprocess.run([args.lwr_cosim, "run-single", args.fmu, "--stop-time", "0.5", "--step-size", "1e-3",
                    "--start-value", "q[2]", "0.5", "--output-file", run], check=True)
    result = os.path.join(args.work, "fall_with_force.csv")
    with_force_columns(run, result)
    replay = os.path.join(args.work, "fall_with_force.html")
    subprocess.run([os.path.join(ROOT, "scripts", "view"), result, "--scene",
                    os.path.join(ROOT, "resources", "scenes", "lwr_table.xml"), "--output-file", replay], check=True)

    failures = []

    def check(condition, message):
        print(("ok      " if condition else "FAILED  ") + message)
        if not condition:
            failures.append(message)

    browser = cdp.Browser(chromium)
    try:
        page = cdp.Page(browser, WIDTH, HEIGHT)
        url = "file://" + os.path.abspath(replay)
        page.navigate(url)
        check(page.wait_for("document.body.dataset.ready === 'true'"), "the page is ready")
        info = page.evaluate("({start: lwrReplay.start, stop: lwrReplay.stop, frames: lwrReplay.frames, "
                             "bodies: lwrReplay.bodies.length})")
        # 0.5 s of 1 ms rows kept at 60 frames per second of simulated time: 31 frames.
        check(info["bodies"] == 7 and info["frames"] == 31 and info["stop"] == 0.5, "7 bodies, 31 frames to 0.5 s: %s" % info)

        shots = {}
        for name, t in (("start", info["start"]), ("stop", info["stop"])):
            page.evaluate("lwrReplay.seek(%r)" % t)
            page.evaluate("lwrReplay.rendered().then(() => lwrReplay.rendered())", await_promise=True)
            data = page.screenshot()
            with open(os.path.join(args.work, "replay_%s.png" % name), "wb") as f:
                f.write(data)
            shots[name] = classify(png.decode(data))
            arm, arrow = shots[name]
            check(len(arm) > 0.005 * WIDTH * HEIGHT, "t = %g s: the arm is drawn (%d orange pixels)" % (t, len(arm)))
            check(len(arrow) > 40, "t = %g s: the force arrow is drawn (%d crimson pixels)" % (t, len(arrow)))
        a, b = shots["start"][0], shots["stop"][0]
        changed = len(a ^ b) / max(len(a | b), 1)
        check(changed > 0.3, "the arm has moved: %.0f %% of its pixels differ between the two times" % (100 * changed))

        base = page.evaluate("lwrReplay.forceScale")
        page.evaluate("(() => { const s = document.getElementById('lwr-force-scale'); s.value = '4';"
                      " s.dispatchEvent(new Event('change')); })()")
        check(abs(page.evaluate("lwrReplay.forceScale") / base - 4) < 1e-12, "the arrow scale choice scales the arrows")

        page.evaluate("lwrReplay.seek(lwrReplay.start); document.getElementById('lwr-play').click()")
        check(page.wait_for("lwrReplay.time > lwrReplay.start", timeout=10), "Play runs the time on")
        page.evaluate("document.getElementById('lwr-play').click()")
        check(page.evaluate("!lwrReplay.playing"), "Pause stops it")
        t = page.evaluate("(() => { const s = document.getElementById('lwr-time'); s.value = '0.25';"
                          " s.dispatchEvent(new Event('input')); return lwrReplay.time; })()")
        check(abs(t - 0.25) < 1e-9, "the slider seeks (t = %s)" % t)

        problems = page.problems
        check(not problems, "no console errors%s" % ("" if not problems else ": " + "; ".join(problems)))
        foreign = [u for u in page.requests if not u.startswith(("file:", "data:", "blob:", "about:"))]
        check(not foreign, "no network requests%s" % ("" if not foreign else ": " + ", ".join(foreign)))
    finally:
        browser.close()
    print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
