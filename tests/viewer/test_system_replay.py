#!/usr/bin/env python3
"""The replay of a system run (lwr-cosim run SYSTEM.ssd) with the real FMUs: the arm falling
onto the table through the ContactWorld. scripts/view --system must find the scene inside the
ContactWorld FMU (by its `scene` parameter), pose the seven links by the outputs the .ssd
connects to the contact world's body inputs, and draw the contact world's forces on their
bodies: each arrow is the recorded body[k].f turned into the world by the link's orientation.

usage: test_system_replay.py --lwr-cosim EXE --arm-fmu LwrArm.fmu --contact-fmu ContactWorld.fmu --work DIR
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "viewer"))

from lwr_replay.geometry import matvec, rotation_from_quaternion  # noqa: E402
from lwr_replay.result import read_result  # noqa: E402

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="arm_table"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="arm_table">
    <ssd:Elements>
      <ssd:Component name="arm" source="{arm}">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="arm"><ssv:Parameters>
            <ssv:Parameter name="q[2]"><ssv:Real value="-0.3"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="world" source="{contact}">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="world"><ssv:Parameters>
            <ssv:Parameter name="scene"><ssv:String value="scenes/lwr_table.xml"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""


def connections():
    out = []
    for k in range(1, 8):
        for part, n in (("p", 3), ("quat", 4), ("w", 3), ("v", 3)):
            for i in range(1, n + 1):
                out.append('<ssd:Connection startElement="arm" startConnector="link[{k}].{p}[{i}]" endElement="world" '
                           'endConnector="body[{k}].{p}[{i}]"/>'.format(k=k, p=part, i=i))
        for part in ("t", "f"):
            for i in range(1, 4):
                out.append('<ssd:Connection startElement="world" startConnector="body[{k}].{p}[{i}]" endElement="arm" '
                           'endConnector="link[{k}].{p}[{i}]"/>'.format(k=k, p=part, i=i))
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser()
    for name in ("--lwr-cosim", "--arm-fmu", "--contact-fmu", "--work"):
        p.add_argument(name, required=True)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    ssd = os.path.join(args.work, "arm_table.ssd")
    with open(ssd, "w") as f:
        f.write(SSD.format(arm=os.path.abspath(args.arm_fmu), contact=os.path.abspath(args.contact_fmu),
                           connections=connections()))
    csv = os.path.join(args.work, "arm_table.csv")
    # Released 0.3 rad forward, the arm reaches the table after about 0.44 s.
    subprocess.run([args.lwr_cosim, "run", ssd, "--stop-time", "0.8", "--step-size", "1e-3", "--output-file", csv],
                   check=True)
    html = os.path.join(args.work, "arm_table.html")
    subprocess.run([os.path.join(ROOT, "scripts", "view"), csv, "--system", ssd, "--fps", "0", "--output-file", html],
                   check=True)
    with open(html) as f:
        data = json.loads(re.search(r'id="replay-data">(.*?)</script>', f.read(), re.S).group(1).replace("<\\/", "</"))
    result = read_result(csv)

    failures = []

    def check(condition, message):
        print(("ok      " if condition else "FAILED  ") + message)
        if not condition:
            failures.append(message)

    check([o["name"] for o in data["obstacles"]] == ["world", "table", "floor"],
          "the scene from the FMU: obstacles %s" % [o["name"] for o in data["obstacles"]])
    check([b["name"] for b in data["bodies"]] == ["lwr_%d_link" % k for k in range(1, 8)], "the seven links are its bodies")
    check(data["times"] == [round(t, 9) for t in result.time], "--fps 0 keeps every row (%d)" % len(data["times"]))

    worst_pose, worst_force, arrows_drawn = 0.0, 0.0, 0
    forces = {f["body"]: f for f in data["forces"]}
    for k, body in enumerate(data["bodies"], start=1):
        names = ["arm.link[%d].p[%d]" % (k, i) for i in (1, 2, 3)] + ["arm.link[%d].quat[%d]" % (k, i) for i in (1, 2, 3, 4)]
        force = forces.get(body["name"])
        for row in range(len(result.time)):
            recorded = [result.column(n)[row] for n in names]
            worst_pose = max(worst_pose, max(abs(a - b) for a, b in zip(body["poses"][7 * row:7 * row + 7], recorded)))
            if force is None:
                continue
            f_C = [result.column("world.body[%d].f[%d]" % (k, i))[row] for i in (1, 2, 3)]
            f_W = matvec(rotation_from_quaternion(recorded[3:]), f_C)
            drawn = force["arrows"][6 * row + 3:6 * row + 6]
            worst_force = max(worst_force, max(abs(a - b) for a, b in zip(drawn, f_W)) / max(1.0, math.hypot(*f_W)))
            arrows_drawn += math.hypot(*drawn) > 1.0
    check(worst_pose <= 5.000001e-7, "poses are the connected arm outputs (worst difference %.2g, rounding 5e-7)" % worst_pose)
    check(len(forces) == 7, "a force track per link (%d)" % len(forces))
    check(worst_force <= 1e-5, "arrows are the recorded forces in the world (worst relative difference %.2g)" % worst_force)
    check(arrows_drawn > 10, "the arm touches the table: %d arrows above 1 N" % arrows_drawn)
    print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
