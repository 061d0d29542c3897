"""Writes an identified model as a robot description: the reference URDF with the identified
inertial parameters in the <inertial> of each moving body and the friction in <dynamics>.

Everything else (kinematics, limits, collision and visual shapes) is copied. A body that the
reader folded from several links (fixed joints) gets the whole identified inertia on its moving
link, and the folded links lose their <inertial> (the dynamics are the same).
"""

import xml.etree.ElementTree as ET

from . import regressor as rg


class _CommentKeeper(ET.TreeBuilder):
    def __init__(self):
        super().__init__(insert_comments=True)


def _number(x):
    return f"{float(x):.12g}"


def write_identified_urdf(reference_path, output_path, chain, phi, viscous, coulomb, header):
    """Writes the URDF. phi: standard parameters (10 per body, regressor.py); viscous [N m s/rad]
    and coulomb [N m] per joint go to <dynamics damping friction>; header: the provenance
    comment placed at the top (a list of lines)."""
    tree = ET.parse(reference_path, parser=ET.XMLParser(target=_CommentKeeper()))
    root = tree.getroot()
    links = {link.get("name"): link for link in root.findall("link")}
    joints = {joint.get("name"): joint for joint in root.findall("joint")}
    for i, body in enumerate(chain.bodies):
        m, c, I = rg.body_from_parameters(phi[rg.PARAMETERS_PER_BODY * i:rg.PARAMETERS_PER_BODY * (i + 1)])
        for folded in body.links:
            e = links[folded].find("inertial")
            if folded != body.name and e is not None:
                links[folded].remove(e)
        link = links[body.name]
        inertial = link.find("inertial")
        if inertial is None:
            inertial = ET.SubElement(link, "inertial")
        tail = inertial.tail
        inertial.clear()
        indent = "\n" + " " * 6
        inertial.text = indent
        inertial.tail = tail
        comment = ET.Comment(" identified (see the header): mass, centre of mass and inertia about it ")
        comment.tail = indent
        inertial.append(comment)
        ET.SubElement(inertial, "origin", {"xyz": " ".join(_number(x) for x in c), "rpy": "0 0 0"}).tail = indent
        ET.SubElement(inertial, "mass", {"value": _number(m)}).tail = indent
        ET.SubElement(inertial, "inertia", {"ixx": _number(I[0, 0]), "ixy": _number(I[0, 1]), "ixz": _number(I[0, 2]),
                                            "iyy": _number(I[1, 1]), "iyz": _number(I[1, 2]),
                                            "izz": _number(I[2, 2])}).tail = "\n" + " " * 4
        joint = joints[chain.joints[i].name]
        dynamics = joint.find("dynamics")
        if dynamics is None:
            dynamics = ET.SubElement(joint, "dynamics")
        dynamics.set("damping", _number(viscous[i]))
        dynamics.set("friction", _number(coulomb[i]))
    # The reference's header comment described its own values: replace it by the provenance.
    with open(output_path, "w") as f:
        f.write('<?xml version="1.0"?>\n<!--\n')
        for line in header:
            f.write(f"  {line}".rstrip().replace("--", "- -") + "\n")
        f.write("-->\n")
        f.write(ET.tostring(root, encoding="unicode"))
        f.write("\n")


def check_consistent(chain):
    """Raises ValueError naming the body when a chain read back is not physically consistent."""
    for body in chain.bodies:
        phi = rg.body_parameters(body.mass, body.com, body.inertia_com)
        c = rg.consistency(phi)
        if not c.consistent:
            raise ValueError(f"body {body.name} is not physically consistent: {c}")
    return True


def comment_lines(text, width=96):
    """Splits a paragraph into comment lines of at most `width` characters."""
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    if line:
        lines.append(line)
    return lines

