"""Command line: python3 -m lwr_replay RESULT.csv [options] (scripts/view runs it)."""

import argparse
import os
import sys

from . import chromium, page, replay
from .errors import ReplayError
from .result import read_result
from .robot import read_urdf
from .scene import read_scene
from .system import FmuResources, read_system

DEFAULT_URDF = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                            "resources", "kuka_lwr4plus.urdf")


def parse_arguments(argv):
    p = argparse.ArgumentParser(
        prog="scripts/view",
        description="Writes a self-contained HTML 3D replay of an lwr-cosim result CSV (it opens from disk, no "
                    "network): the robot's collision shapes and the scene's obstacles posed over time, with the "
                    "contact forces as arrows.")
    p.add_argument("result", metavar="RESULT.csv", help="result of lwr-cosim run or run-single")
    p.add_argument("--system", metavar="SYSTEM.ssd",
                   help="the system that was run: body poses come from the outputs connected to the contact "
                        "world's pose inputs, the scene and robot from the FMUs' resources")
    p.add_argument("--scene", metavar="SCENE.xml", help="contact scene to draw (default: the contact world FMU's)")
    p.add_argument("--urdf", metavar="ROBOT.urdf",
                   help="robot to draw when there is no scene (default: the arm FMU's, else %s)"
                        % os.path.relpath(DEFAULT_URDF))
    p.add_argument("--fmu", metavar="MODEL.fmu", help="for run-single results: the arm FMU that was run (its URDF)")
    p.add_argument("--arm-instance", metavar="NAME", help="instance whose link[k] outputs pose the robot")
    p.add_argument("--contact-instance", metavar="NAME", help="instance of the contact world")
    p.add_argument("--fps", type=float, default=60.0,
                   help="frames kept per second of simulated time (0: every row) (default: 60)")
    p.add_argument("--title", help="page title (default: the result file's name)")
    p.add_argument("--output-file", "-o", metavar="REPLAY.html", help="default: RESULT.html next to RESULT.csv")
    p.add_argument("--screenshot", metavar="PICTURE.png", help="also render the replay in headless Chromium to a PNG")
    p.add_argument("--at", type=float, metavar="T", help="time of the screenshot [s] (default: the end)")
    p.add_argument("--size", default="1280x800", metavar="WxH", help="screenshot size in pixels (default: 1280x800)")
    return p.parse_args(argv)


def screenshot(replay, picture, at, size):
    """Renders the replay at time `at` (None: the end) in headless Chromium into a PNG file."""
    try:
        width, height = (int(v) for v in size.lower().split("x"))
    except ValueError:
        raise ReplayError("--size must be WIDTHxHEIGHT, got '%s'" % size) from None
    executable = chromium.find_chromium()
    if executable is None:
        raise ReplayError("--screenshot needs Chromium (/usr/bin/chromium; Debian package chromium)")
    browser = chromium.Browser(executable)
    try:
        tab = chromium.Page(browser, width, height)
        tab.navigate("file://" + os.path.abspath(replay))
        if not tab.wait_for("document.body.dataset.ready === 'true'"):
            raise ReplayError("%s: the page did not get ready in Chromium: %s" % (replay, "; ".join(tab.problems) or "no message"))
        tab.evaluate("lwrReplay.seek(%s)" % ("lwrReplay.stop" if at is None else repr(at)))
        tab.evaluate("lwrReplay.rendered().then(() => lwrReplay.rendered())", await_promise=True)
        data = tab.screenshot()
        for problem in tab.problems:
            print("view: %s: %s" % (replay, problem), file=sys.stderr)
    except chromium.CdpError as error:
        raise ReplayError("Chromium: %s" % error) from None
    finally:
        browser.close()
    try:
        with open(picture, "wb") as f:
            f.write(data)
    except OSError as error:
        raise ReplayError("%s: cannot write the screenshot: %s" % (picture, error.strerror)) from None


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    try:
        if not (args.fps >= 0.0):
            raise ReplayError("--fps must be >= 0, got %g" % args.fps)
        result = read_result(args.result)
        system = read_system(args.system) if args.system else None
        scene = read_scene(args.scene) if args.scene else None
        contact_instance = args.contact_instance
        robot = None
        opened = []
        try:
            if scene is None and system is not None:
                # The contact world's scene: the component named, else the one whose FMU holds a scene.
                names = [contact_instance] if contact_instance else list(system.components)
                for name in names:
                    component = system.components.get(name)
                    if component is None:
                        raise ReplayError("%s: no component '%s'" % (system.path, name))
                    if not os.path.isfile(component.source):
                        print("view: warning: %s: component '%s': no FMU at %s, so no scene from it (--scene gives one)"
                              % (system.path, name, component.source), file=sys.stderr)
                        continue
                    resources = FmuResources(component.source)
                    opened.append(resources)
                    path = resources.chosen_file(component.parameters, ".xml", "scene")
                    if path:
                        scene = read_scene(path)
                        contact_instance = name
                        break
            if scene is None:
                urdf = args.urdf
                if urdf is None and args.fmu:
                    resources = FmuResources(args.fmu)
                    opened.append(resources)
                    urdf = resources.chosen_file({}, ".urdf", "robot")
                if urdf is None and system is not None:
                    arm = args.arm_instance or next(
                        (n for n in system.components if any(name.startswith(n + ".link[") for name in result.names)), None)
                    component = system.components.get(arm) if arm else None
                    if component is not None and os.path.isfile(component.source):
                        resources = FmuResources(component.source)
                        opened.append(resources)
                        urdf = resources.chosen_file(component.parameters, ".urdf", "robot")
                robot = read_urdf(urdf or DEFAULT_URDF)
        finally:
            for r in opened:
                r.close()
        title = args.title or os.path.basename(args.result)
        data = replay.build(result, robot=robot, scene=scene, system=system, contact_instance=contact_instance,
                            arm_instance=args.arm_instance, fps=args.fps, title=title)
        output = args.output_file or os.path.splitext(args.result)[0] + ".html"
        page.write(data, output)
        if args.screenshot:
            screenshot(output, args.screenshot, args.at, args.size)
    except ReplayError as error:
        print("view: %s" % error, file=sys.stderr)
        return 1
    print(output)
    if args.screenshot:
        print(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
