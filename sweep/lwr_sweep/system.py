"""The thing a sweep runs: an SSP system (.ssd, `lwr-cosim run`) or one FMU (`lwr-cosim run-single`).

From it the sweep needs (a) the bytes of every file a run reads, to send them to the workers,
(b) the system's text with its component sources replaced by placeholders, so that each run's
copy points at the worker's FMU files, and (c) the FMUs' variables, to refuse a study that names
a variable the runs could not set before any run starts, and to know the result's columns.
Names follow the master (master/README.md): INSTANCE.VARIABLE in a system, VARIABLE alone for
one FMU; a system's result has the outputs of its components in their order.
"""

import os
import re
import xml.etree.ElementTree as ET
import zipfile

from .errors import SweepError

# The largest modelDescription.xml read from an archive (the master's own bound is larger, but
# this is only for the client's checks).
MAX_MODEL_DESCRIPTION_BYTES = 64 << 20


def local_name(tag):
    return tag.rsplit("}", 1)[-1]


class Variable:
    def __init__(self, name, type_, causality, variability, initial, unit=None):
        self.name = name
        self.unit = unit                # of the variable, else of its declared type; None
        self.type = type_               # Real, Integer, Boolean, String, Enumeration
        self.causality = causality
        self.variability = variability
        self.initial = initial          # as written, or None

    def effective_initial(self):
        """FMI 2.0 section 2.2.7: the default of `initial` where the file gives none."""
        if self.initial is not None:
            return self.initial
        if self.causality in ("input", "independent"):
            return None
        if self.variability == "constant" or self.causality == "parameter":
            return "exact"
        return "calculated"

    def settable(self):
        """What lwr-cosim --start-value accepts (master/src/system.cpp, set_start_value)."""
        return (self.variability != "constant" and self.causality != "independent" and
                (self.causality == "input" or self.effective_initial() in ("exact", "approx")))


class ModelDescription:
    def __init__(self, fmu_path):
        self.path = fmu_path
        try:
            with zipfile.ZipFile(fmu_path) as archive:
                info = archive.getinfo("modelDescription.xml")
                if info.file_size > MAX_MODEL_DESCRIPTION_BYTES:
                    raise SweepError("%s: modelDescription.xml is larger than %d bytes" % (fmu_path, MAX_MODEL_DESCRIPTION_BYTES))
                text = archive.read(info)
        except KeyError:
            raise SweepError("%s: the FMU has no modelDescription.xml" % fmu_path) from None
        except (zipfile.BadZipFile, OSError) as error:
            raise SweepError("%s: cannot read the FMU: %s" % (fmu_path, getattr(error, "strerror", None) or error)) from None
        try:
            root = ET.fromstring(text)
        except ET.ParseError as error:
            raise SweepError("%s: modelDescription.xml: %s" % (fmu_path, error)) from None
        self.model_name = root.get("modelName", "")
        self.variables = []
        type_units = {}
        for group in root:
            if local_name(group.tag) == "TypeDefinitions":
                for t in group:
                    unit = next((k.get("unit") for k in t if k.get("unit")), None)
                    if t.get("name") and unit:
                        type_units[t.get("name")] = unit
            if local_name(group.tag) != "ModelVariables":
                continue
            for v in group:
                if local_name(v.tag) != "ScalarVariable":
                    continue
                element = next((t for t in v
                                if local_name(t.tag) in ("Real", "Integer", "Boolean", "String", "Enumeration")), None)
                type_ = local_name(element.tag) if element is not None else None
                unit = None
                if element is not None:
                    unit = element.get("unit") or type_units.get(element.get("declaredType"))
                self.variables.append(Variable(v.get("name", ""), type_, v.get("causality", "local"),
                                               v.get("variability", "continuous"), v.get("initial"), unit))
        self.by_name = {v.name: v for v in self.variables}


class Component:
    def __init__(self, name, source, fmu_path):
        self.name = name
        self.source = source            # as written in the .ssd
        self.fmu_path = fmu_path        # absolute
        self.model = ModelDescription(fmu_path)


class Target:
    """What every run of the sweep runs. command is 'run' (a system) or 'run-single' (an FMU)."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        if not os.path.isfile(self.path):
            raise SweepError("%s: no such file" % path)
        if self.path.endswith(".fmu"):
            self.command = "run-single"
            self.components = [Component("", os.path.basename(self.path), self.path)]
            self.system_text = None
            self.name = self.components[0].model.model_name or os.path.splitext(os.path.basename(path))[0]
        else:
            self.command = "run"
            self._read_system()

    def _read_system(self):
        try:
            with open(self.path, "rb") as f:
                raw = f.read()
        except OSError as error:
            raise SweepError("%s: cannot read the system: %s" % (self.path, error.strerror)) from None
        try:
            root = ET.fromstring(raw)
            text = raw.decode("utf-8")
        except ET.ParseError as error:
            raise SweepError("%s: malformed XML: %s" % (self.path, error)) from None
        except UnicodeDecodeError:
            raise SweepError("%s: the system is not UTF-8 text" % self.path) from None
        if local_name(root.tag) != "SystemStructureDescription":
            raise SweepError("%s: the root element must be <ssd:SystemStructureDescription>" % self.path)
        self.name = root.get("name") or os.path.splitext(os.path.basename(self.path))[0]
        folder = os.path.dirname(self.path)
        self.components = []
        for element in root.iter():
            if local_name(element.tag) != "Component":
                continue
            name, source = element.get("name"), element.get("source")
            if not name or source is None:
                raise SweepError("%s: a <ssd:Component> needs a name and a source" % self.path)
            # As the master resolves it (master/src/system_structure.cpp).
            path = source[5:] if source.startswith("file:") else source
            if "://" in path or not path:
                raise SweepError("%s: component '%s': source \"%s\" is not a path to an .fmu file" % (self.path, name, source))
            path = path if os.path.isabs(path) else os.path.join(folder, path)
            if not os.path.isfile(path):
                raise SweepError("%s: component '%s': no FMU at %s" % (self.path, name, os.path.normpath(path)))
            self.components.append(Component(name, source, os.path.normpath(path)))
        if not self.components:
            raise SweepError("%s: the system has no components" % self.path)
        self.system_text = source_placeholders(text, len(self.components), self.path)

    def variable(self, name):
        """The Variable of a name as the master reads it; SweepError with the master's words."""
        if self.command == "run-single":
            v = self.components[0].model.by_name.get(name)
            if v is None:
                raise SweepError("the FMU has no variable \"%s\"" % name)
            return v
        dot = name.find(".")
        if dot < 0:
            raise SweepError("\"%s\" is not INSTANCE.VARIABLE" % name)
        instance, variable = name[:dot], name[dot + 1:]
        for c in self.components:
            if c.name == instance:
                v = c.model.by_name.get(variable)
                if v is None:
                    raise SweepError("the component \"%s\" has no variable \"%s\"" % (instance, variable))
                return v
        raise SweepError("there is no component \"%s\" (in \"%s\")" % (instance, name))

    def unit(self, name):
        """The unit of a variable by its name in the result (None when it has none or is unknown)."""
        try:
            return self.variable(name).unit
        except SweepError:
            return None

    def output_names(self):
        """The result's columns after `time`: every output that is not a String."""
        names = []
        for c in self.components:
            prefix = c.name + "." if self.command == "run" else ""
            names += [prefix + v.name for v in c.model.variables if v.causality == "output" and v.type != "String"]
        return names

    def files(self, lwr_cosim, input_file):
        """(files for worker.RunFiles, config entries naming them). One file per FMU even when
        components share it, as on the client."""
        files = {}
        config = {}

        def add(relative, path, executable=False):
            try:
                with open(path, "rb") as f:
                    files[relative] = (f.read(), executable)
            except OSError as error:
                raise SweepError("%s: cannot read: %s" % (path, error.strerror)) from None
            return relative

        config["lwr_cosim"] = add("bin/lwr-cosim", lwr_cosim, executable=True)
        by_path = {}
        for c in self.components:
            if c.fmu_path not in by_path:
                by_path[c.fmu_path] = add("fmus/%d/%s" % (len(by_path), os.path.basename(c.fmu_path)), c.fmu_path)
        config["fmu_paths"] = [by_path[c.fmu_path] for c in self.components]
        if self.command == "run":
            config["system"] = "system/" + os.path.basename(self.path)
        else:
            config["system"] = config["fmu_paths"][0]
        config["system_text"] = self.system_text
        config["input"] = add("input/" + os.path.basename(input_file), input_file) if input_file else None
        return files, config


# A start tag of a Component element (any prefix), and its source attribute (not prefix:source).
COMPONENT_TAG = re.compile(r"""<(?:[A-Za-z_][\w.-]*:)?Component(?=[\s/>])(?:\s+[^\s=/>]+\s*=\s*(?:"[^"]*"|'[^']*'))*\s*/?>""")
SOURCE_ATTRIBUTE = re.compile(r"""(\ssource\s*=\s*)(?:"[^"]*"|'[^']*')""")
COMMENT = re.compile(r"<!--.*?-->|<!\[CDATA\[.*?\]\]>", re.S)


def source_placeholders(text, count, path):
    """The system's text for str.format: each Component's source="..." as source="{k}" (k in
    document order), everything else as written."""
    skipped = [m.span() for m in COMMENT.finditer(text)]
    out = []
    position = 0
    k = 0
    for m in COMPONENT_TAG.finditer(text):
        if any(a <= m.start() < b for a, b in skipped):
            continue
        tag = m.group(0)
        sources = list(SOURCE_ATTRIBUTE.finditer(tag))
        if len(sources) != 1:
            raise SweepError("%s: cannot find the source attribute of a <Component> tag at offset %d" % (path, m.start()))
        s = sources[0]
        new_tag = tag[:s.start()] + s.group(1) + '"\0%d\0"' % k + tag[s.end():]
        out.append(text[position:m.start()])
        out.append(new_tag)
        position = m.end()
        k += 1
    out.append(text[position:])
    if k != count:
        raise SweepError("%s: found %d <Component> tags in the text but %d components" % (path, k, count))
    # Braces of the text are escaped for str.format, then the markers become {k}.
    joined = "".join(out).replace("{", "{{").replace("}", "}}")
    return re.sub("\0(\\d+)\0", r"{\1}", joined)
