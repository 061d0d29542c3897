#!/usr/bin/python3
"""Writes the <ssd:Connection>s and power bonds that couple the arm FMU to the ContactWorld FMU.

    resources/scenarios/tools/contact_coupling.py [--links 7] [--slots 4] [--arm arm] [--contact contact]

prints, to be pasted into an .ssd (resources/scenarios/arm_on_table.ssd holds its output):
- per link k, its pose and twist to body k, and the contact wrench back (the plain coupling);
- per link and contact slot m, the slot's depth, point, normal and the other side's velocity
  (the ContactWorld's body[k].contact[m] outputs to the arm's link[k].contact[m] inputs), and
  the contact law, so that the arm integrates the contact law along its steps;
- per link, one power bond of six ports (moment with angular velocity, force with velocity)
  whose applied effort is the arm's port wrench, for the adaptive master.
Standard library only.
"""
import argparse


def connection(start_element, start, end_element, end):
    return (f'      <ssd:Connection startElement="{start_element}" startConnector="{start}" '
            f'endElement="{end_element}" endConnector="{end}"/>')


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--links", type=int, default=7)
    parser.add_argument("--slots", type=int, default=4)
    parser.add_argument("--arm", default="arm")
    parser.add_argument("--contact", default="contact")
    a = parser.parse_args()
    lines = ["    <ssd:Connections>"]
    for k in range(1, a.links + 1):
        lines.append(f"      <!-- link {k} -->")
        for part, count in (("p", 3), ("quat", 4), ("w", 3), ("v", 3)):
            for i in range(1, count + 1):
                lines.append(connection(a.arm, f"link[{k}].{part}[{i}]", a.contact, f"body[{k}].{part}[{i}]"))
        for part in ("t", "f"):
            for i in range(1, 4):
                lines.append(connection(a.contact, f"body[{k}].{part}[{i}]", a.arm, f"link[{k}].{part}[{i}]"))
        for m in range(1, a.slots + 1):
            slot = f"contact[{m}]"
            lines.append(connection(a.contact, f"body[{k}].{slot}.depth", a.arm, f"link[{k}].{slot}.depth"))
            for part in ("point", "normal", "other_velocity"):
                for i in range(1, 4):
                    lines.append(connection(a.contact, f"body[{k}].{slot}.{part}[{i}]", a.arm,
                                            f"link[{k}].{slot}.{part}[{i}]"))
    lines.append("      <!-- the contact law, for the arm's integration of the slots -->")
    for name in ("stiffness", "exponent", "damping", "friction_coefficient", "friction_velocity"):
        lines.append(connection(a.contact, f"contact_law.{name}", a.arm, f"contact_law.{name}"))
    lines.append("    </ssd:Connections>")
    print("\n".join(lines))
    bonds = []
    for k in range(1, a.links + 1):
        bonds.append(f'        <lwr:PowerBond name="link[{k}]">')
        for effort, flow, applied in (("t", "w", "port_t"), ("f", "v", "port_f")):
            for i in range(1, 4):
                bonds.append(f'          <lwr:Port effort="{a.contact}.body[{k}].{effort}[{i}]" '
                             f'flow="{a.arm}.link[{k}].{flow}[{i}]" appliedEffort="{a.arm}.link[{k}].{applied}[{i}]"/>')
        bonds.append("        </lwr:PowerBond>")
    print("\n".join(bonds))


if __name__ == "__main__":
    main()
