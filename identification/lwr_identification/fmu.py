"""The arm FMU (LwrArm) driven through its FMI 2.0 Co-Simulation C API with ctypes.

Only what the validation and the tests need: load an unpacked FMU folder or an .fmu archive,
set parameters (real, integer, string) and the start state by variable name, step with inputs
held over each communication step (zero-order hold, as fmi2DoStep sees them), read outputs by
name.
Every fmi2 status is checked: anything but fmi2OK raises FmuError with the FMU's log.
"""

import ctypes
import os
import shutil
import tempfile
import urllib.parse
import xml.etree.ElementTree as ET
import zipfile

FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)
FMI2_CO_SIMULATION = 1
_STATUS = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]


class FmuError(Exception):
    """A call that did not return fmi2OK, with the messages the FMU logged."""


# The logger is variadic in C; the glue escapes '%' in its messages and passes no arguments,
# so reading the five fixed arguments is enough.
_LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
_ALLOCATE = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
_FREE = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
_STEP_FINISHED = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int)


class _Callbacks(ctypes.Structure):
    _fields_ = [("logger", _LOGGER), ("allocateMemory", _ALLOCATE), ("freeMemory", _FREE),
                ("stepFinished", _STEP_FINISHED), ("componentEnvironment", ctypes.c_void_p)]


class ModelDescription:
    """The parts of modelDescription.xml the driver needs: identifier, GUID, variables."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.guid = root.get("guid")
        cs = root.find("CoSimulation")
        if cs is None:
            raise FmuError(f"{path}: not a Co-Simulation FMU")
        self.model_identifier = cs.get("modelIdentifier")
        self.enumerations = {}
        for t in root.iter("SimpleType"):
            e = t.find("Enumeration")
            if e is not None:
                self.enumerations[t.get("name")] = {i.get("name"): int(i.get("value")) for i in e.findall("Item")}
        self.variables = {}  # name -> (value reference, type element tag, declaredType)
        for v in root.find("ModelVariables").findall("ScalarVariable"):
            kind = v[0]
            self.variables[v.get("name")] = (int(v.get("valueReference")), kind.tag, kind.get("declaredType"))


class ArmFmu:
    """One instance of the arm FMU. Use as a context manager, or call close()."""

    def __init__(self, fmu, instance_name="validation", log=False):
        self._tmp = None
        if os.path.isfile(fmu):
            self._tmp = tempfile.mkdtemp(prefix="lwr-fmu-")
            with zipfile.ZipFile(fmu) as z:
                z.extractall(self._tmp)
            fmu = self._tmp
        if not os.path.isfile(os.path.join(fmu, "modelDescription.xml")):
            raise FmuError(f"{fmu}: neither an .fmu file nor an unpacked FMU folder")
        self.dir = os.path.abspath(fmu)
        self.md = ModelDescription(os.path.join(self.dir, "modelDescription.xml"))
        binary = os.path.join(self.dir, "binaries", "linux64", self.md.model_identifier + ".so")
        self._lib = ctypes.CDLL(binary, mode=os.RTLD_LOCAL | os.RTLD_NOW)
        self._declare()
        self.messages = []
        self._log = log

        def logger(_env, name, status, category, message):
            text = message.decode(errors="replace").replace("%%", "%")
            self.messages.append(f"[{_STATUS[status] if 0 <= status < 6 else status}] {text}")
            if self._log:
                print(f"FMU {name.decode()} {category.decode()}: {text}")

        libc = ctypes.CDLL(None)
        self._callbacks = _Callbacks(_LOGGER(logger), _ALLOCATE(("calloc", libc)), _FREE(("free", libc)),
                                     _STEP_FINISHED(), None)
        resources = "file://" + urllib.parse.quote(os.path.join(self.dir, "resources"))
        self._c = self._lib.fmi2Instantiate(instance_name.encode(), FMI2_CO_SIMULATION, self.md.guid.encode(),
                                            resources.encode(), ctypes.byref(self._callbacks), 0, 0)
        if not self._c:
            raise FmuError("fmi2Instantiate failed: " + " | ".join(self.messages))
        self._fresh = True

    def _declare(self):
        L, c = self._lib, ctypes
        comp, vrs, n = c.c_void_p, c.POINTER(c.c_uint), c.c_size_t
        L.fmi2Instantiate.restype = comp
        L.fmi2Instantiate.argtypes = [c.c_char_p, c.c_int, c.c_char_p, c.c_char_p, c.c_void_p, c.c_int, c.c_int]
        L.fmi2FreeInstance.restype = None
        L.fmi2FreeInstance.argtypes = [comp]
        for name, args in [("fmi2SetupExperiment", [comp, c.c_int, c.c_double, c.c_double, c.c_int, c.c_double]),
                           ("fmi2EnterInitializationMode", [comp]), ("fmi2ExitInitializationMode", [comp]),
                           ("fmi2Reset", [comp]), ("fmi2Terminate", [comp]),
                           ("fmi2SetReal", [comp, vrs, n, c.POINTER(c.c_double)]),
                           ("fmi2GetReal", [comp, vrs, n, c.POINTER(c.c_double)]),
                           ("fmi2SetInteger", [comp, vrs, n, c.POINTER(c.c_int)]),
                           ("fmi2SetString", [comp, vrs, n, c.POINTER(c.c_char_p)]),
                           ("fmi2DoStep", [comp, c.c_double, c.c_double, c.c_int])]:
            f = getattr(L, name)
            f.restype = c.c_int
            f.argtypes = args

    def _check(self, status, what):
        if status != FMI2_OK:
            log = " | ".join(self.messages[-5:])
            raise FmuError(f"{what} returned {_STATUS[status] if 0 <= status < 6 else status}: {log}")

    def refs(self, names):
        """Value references of variables by name, as a ctypes array."""
        try:
            return (ctypes.c_uint * len(names))(*[self.md.variables[n][0] for n in names])
        except KeyError as e:
            raise FmuError(f"the FMU has no variable {e}") from None

    def start(self, t0, reals=None, integers=None, tolerance=None, strings=None):
        """Back to a fresh instance, then parameters and start values (name -> value; an
        enumeration may be given by its item name), and initialisation at time t0 [s]."""
        if not self._fresh:
            self._check(self._lib.fmi2Reset(self._c), "fmi2Reset")
        self._fresh = False
        self.messages.clear()
        for name, value in (strings or {}).items():
            vr = self.refs([name])
            self._check(self._lib.fmi2SetString(self._c, vr, 1, (ctypes.c_char_p * 1)(value.encode())),
                        f"fmi2SetString({name})")
        if reals:
            names = list(reals)
            self.set_real(self.refs(names), [reals[n] for n in names])
        for name, value in (integers or {}).items():
            if isinstance(value, str):
                declared = self.md.variables[name][2]
                try:
                    value = self.md.enumerations[declared][value]
                except KeyError:
                    raise FmuError(f"{name}: '{value}' is not an item of {declared}") from None
            vr = self.refs([name])
            self._check(self._lib.fmi2SetInteger(self._c, vr, 1, (ctypes.c_int * 1)(value)), f"fmi2SetInteger({name})")
        self._check(self._lib.fmi2SetupExperiment(self._c, tolerance is not None, tolerance or 0.0, t0, 0, 0.0),
                    "fmi2SetupExperiment")
        self._check(self._lib.fmi2EnterInitializationMode(self._c), "fmi2EnterInitializationMode")
        self._check(self._lib.fmi2ExitInitializationMode(self._c), "fmi2ExitInitializationMode")

    def set_real(self, refs, values):
        buf = (ctypes.c_double * len(refs))(*values)
        self._check(self._lib.fmi2SetReal(self._c, refs, len(refs), buf), "fmi2SetReal")

    def get_real(self, refs):
        buf = (ctypes.c_double * len(refs))()
        self._check(self._lib.fmi2GetReal(self._c, refs, len(refs), buf), "fmi2GetReal")
        return list(buf)

    def do_step(self, t, h):
        self._check(self._lib.fmi2DoStep(self._c, t, h, 1), f"fmi2DoStep(t = {t}, h = {h})")

    def close(self):
        if getattr(self, "_c", None):
            self._lib.fmi2FreeInstance(self._c)
            self._c = None
        if self._tmp:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        self.close()
