"""Writes the replay: one HTML file that holds the bundled viewer (dist/replay.js: three.js,
its OrbitControls and src/*.js, built once with npm and checked in) and the data, so that it
opens from disk with no network and no other file.

The data is JSON in a <script type="application/json" id="replay-data"> element:
  format "lwr-cosim-replay", version 1, title, source (the result CSV),
  times[n]                frame times [s],
  bodies[] name, role ("robot" or "body"), pose_source, shapes[] (in the body's CoM frame),
           poses[7 n]     per frame: CoM position in the world [m], then its orientation
                          quaternion (w, x, y, z),
  obstacles[] name, shapes[] (in the world frame),
  forces[] body, source, arrows[6 n]: per frame a point of the line of action and the force
           [N], both in the world,
  max_force, typical_force  largest and median |force| of the arrows that are not zero [N]
                          (the page scales arrows by the median: impacts can be 100 times
                          the forces of resting contact).
A shape is kind (sphere, cylinder, capsule, box, plane), p [m] and q (w, x, y, z) of its pose,
and radius, length (along its z) or size [m].
"""

import html
import json
import os

from .errors import ReplayError

BUNDLE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "dist", "replay.js")


def _script_safe(text):
    """Text that cannot end the <script> element it sits in."""
    return text.replace("</", "<\\/")


def render(data, bundle=BUNDLE):
    try:
        with open(bundle, encoding="utf-8") as f:
            code = f.read()
    except OSError as error:
        raise ReplayError("%s: cannot read the viewer bundle: %s (rebuild it: see docs/viewer.md)"
                          % (bundle, error.strerror)) from None
    if "</script" in code.lower():
        raise ReplayError("%s: the bundle contains '</script', which would end the page's script early" % bundle)
    payload = _script_safe(json.dumps(data, separators=(",", ":"), allow_nan=False))
    title = html.escape(data.get("title") or "lwr-cosim replay")
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            "<title>%s</title>\n</head>\n<body>\n"
            "<script type=\"application/json\" id=\"replay-data\">%s</script>\n"
            "<script>%s</script>\n</body>\n</html>\n") % (title, payload, code)


def write(data, path, bundle=BUNDLE):
    text = render(data, bundle)
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as error:
        raise ReplayError("%s: cannot write the replay: %s" % (path, error.strerror)) from None
