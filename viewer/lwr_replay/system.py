"""What the replay needs from an SSP System Structure Description (.ssd) as the master runs it
(master/README.md, "The .ssd subset"): the components with their FMU files and parameter
values, and the connections. With them the replay finds which recorded output a contact
world's body pose input came from, and the scene and robot files inside the FMUs."""

import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile

from .errors import ReplayError
from .xml_util import local_name


class Component:
    def __init__(self, name, source, parameters):
        self.name = name
        self.source = source          # the .fmu, as an absolute path
        self.parameters = parameters  # name -> value as written (text)


class System:
    def __init__(self, name, path, components, connections):
        self.name = name
        self.path = path
        self.components = components    # by name, in file order
        self.connections = connections  # (start element, start connector, end element, end connector)

    def sources_of(self, element):
        """connector of `element` -> 'startElement.startConnector' for every input it gets."""
        return {ec: "%s.%s" % (se, sc) for se, sc, ee, ec in self.connections if ee == element}


def read_system(path):
    try:
        root = ET.parse(path).getroot()
    except OSError as error:
        raise ReplayError("%s: cannot read the system: %s" % (path, error.strerror)) from None
    except ET.ParseError as error:
        raise ReplayError("%s: malformed XML: %s" % (path, error)) from None
    if local_name(root.tag) != "SystemStructureDescription":
        raise ReplayError("%s: the root element must be <ssd:SystemStructureDescription>" % path)
    system = next((e for e in root if local_name(e.tag) == "System"), None)
    if system is None:
        raise ReplayError("%s: no <ssd:System>" % path)
    folder = os.path.dirname(os.path.abspath(path))
    components = {}
    connections = []
    for group in system:
        if local_name(group.tag) == "Elements":
            for c in group:
                if local_name(c.tag) != "Component":
                    continue
                name, source = c.get("name"), c.get("source")
                if not name or not source:
                    raise ReplayError("%s: a <ssd:Component> needs a name and a source" % path)
                parameters = {}
                for p in c.iter():
                    if local_name(p.tag) == "Parameter" and p.get("name"):
                        value = next((v.get("value") for v in p if v.get("value") is not None), None)
                        if value is not None:
                            parameters[p.get("name")] = value
                components[name] = Component(name, os.path.join(folder, source), parameters)
        elif local_name(group.tag) == "Connections":
            for c in group:
                if local_name(c.tag) != "Connection":
                    continue
                ends = tuple(c.get(a) for a in ("startElement", "startConnector", "endElement", "endConnector"))
                if not all(ends):
                    raise ReplayError("%s: a <ssd:Connection> needs its four attributes" % path)
                connections.append(ends)
    return System(system.get("name", root.get("name", "")), path, components, connections)


class FmuResources:
    """The resources/ folder and the model description of an FMU, unpacked into a private
    temporary directory that close() removes."""

    def __init__(self, fmu_path):
        self.fmu_path = fmu_path
        self.dir = tempfile.mkdtemp(prefix="lwr-replay-")
        try:
            with zipfile.ZipFile(fmu_path) as z:
                for info in z.infolist():
                    name = info.filename
                    if name.startswith("/") or "\\" in name or ".." in name.split("/"):
                        raise ReplayError("%s: refusing the archive entry '%s'" % (fmu_path, name))
                    if name == "modelDescription.xml" or name.startswith("resources/"):
                        z.extract(info, self.dir)
        except (OSError, zipfile.BadZipFile) as error:
            self.close()
            raise ReplayError("%s: cannot unpack the FMU: %s" % (fmu_path, error)) from None
        except ReplayError:
            self.close()
            raise
        self.resources = os.path.join(self.dir, "resources")

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def string_starts(self):
        """Start values of the String variables in the model description, by name."""
        try:
            root = ET.parse(os.path.join(self.dir, "modelDescription.xml")).getroot()
        except (OSError, ET.ParseError) as error:
            raise ReplayError("%s: cannot read modelDescription.xml: %s" % (self.fmu_path, error)) from None
        out = {}
        for v in root.iter("ScalarVariable"):
            s = v.find("String")
            if s is not None and s.get("start") is not None:
                out[v.get("name")] = s.get("start")
        return out

    def files(self, suffix):
        """Paths under resources/ (relative, with /) of the files ending in suffix."""
        out = []
        for folder, _, names in os.walk(self.resources):
            for n in names:
                if n.endswith(suffix):
                    out.append(os.path.relpath(os.path.join(folder, n), self.resources).replace(os.sep, "/"))
        return sorted(out)

    def chosen_file(self, parameters, suffix, root_tag):
        """The resource file of the given kind this instance uses: the one a String parameter
        names (its value in the .ssd, else its start value), else the only one there is.
        None when there is none; an error when several fit and no parameter says which."""
        candidates = []
        for rel in self.files(suffix):
            try:
                if ET.parse(os.path.join(self.resources, rel)).getroot().tag == root_tag:
                    candidates.append(rel)
            except ET.ParseError:
                continue
        if not candidates:
            return None
        values = dict(self.string_starts())
        values.update(parameters)
        named = [rel for rel in candidates if rel in values.values()]
        if len(named) == 1:
            return os.path.join(self.resources, named[0])
        if len(candidates) == 1:
            return os.path.join(self.resources, candidates[0])
        raise ReplayError("%s: several <%s> files in resources/ (%s) and no parameter names one; pass it explicitly"
                          % (self.fmu_path, root_tag, ", ".join(candidates)))
