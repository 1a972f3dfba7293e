"""FMI 2.0 Co-Simulation test helpers on top of fmpy.

`open_fmu(path)` reads and extracts an FMU once per process; `Slave(fmu)` is an
`fmpy.fmi2.FMU2Slave` instantiated with a logger that records every message the FMU sends
(status, category, text), so tests can check what a refused call logged.

Why messages are routed through `componentEnvironment`: fmpy's native logger proxy
(`fmpy.logging.addLoggerProxy`, which formats the FMU's variadic message with vsnprintf)
keeps *one* process-wide Python logger, the one given to the latest addLoggerProxy call.
Every callbacks struct made here therefore uses the same Python function, `_route`, and
carries a unique id in `componentEnvironment`; `_route` files each message under that id.
The FMU must pass `componentEnvironment` back unchanged for this to work, which is itself
an FMI requirement (messages with an unknown environment land in `UNROUTED`).
"""

from __future__ import annotations

import re
import atexit
import itertools
import pathlib
import shutil
import tempfile
from ctypes import byref
from dataclasses import dataclass

import fmpy
import fmpy.fmi2 as fmi2
import fmpy.fmi3 as fmi3
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.logging import addLoggerProxy

STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]


@dataclass(frozen=True)
class LogMessage:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        label = STATUS_NAMES[self.status] if 0 <= self.status < len(STATUS_NAMES) else str(self.status)
        return f"[{self.instance}|{label}|{self.category}] {self.message}"


_ROUTES: dict[int, list[LogMessage]] = {}
UNROUTED: list[LogMessage] = []
_IDS = itertools.count(1)


def _decode(b: bytes | None) -> str:
    return "" if b is None else b.decode("utf-8", errors="replace")


def _route(env, instance_name, status, category, message):
    msg = LogMessage(_decode(instance_name), int(status), _decode(category), _decode(message))
    _ROUTES.get(env, UNROUTED).append(msg)


# One ctypes function object for the whole process, never freed: the native proxy keeps a
# raw pointer to it.
_LOGGER = fmi2.fmi2CallbackLoggerTYPE(_route)
_ALLOCATE = fmi2.fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2.fmi2CallbackFreeMemoryTYPE(free)


def _route3(env, status, category, message):
    """An FMI 3 message: no instance name in it; the environment names the instance."""
    name, log = _ROUTES3.get(env, ("", UNROUTED))
    log.append(LogMessage(name, int(status), _decode(category), _decode(message)))


_ROUTES3: dict[int, tuple[str, list[LogMessage]]] = {}
_LOGGER3 = fmi3.fmi3LogMessageCallback(_route3)


def capturing_callbacks() -> tuple[fmi2.fmi2CallbackFunctions, list[LogMessage]]:
    """A callbacks struct whose messages are appended to the returned list."""
    env = next(_IDS)
    log: list[LogMessage] = []
    _ROUTES[env] = log
    callbacks = fmi2.fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.allocateMemory = _ALLOCATE
    callbacks.freeMemory = _FREE
    callbacks.componentEnvironment = env
    addLoggerProxy(byref(callbacks))
    return callbacks, log


# ---------------------------------------------------------------------------------------
# FMU files


@dataclass
class OpenedFmu:
    path: pathlib.Path
    unzipdir: str
    md: object  # fmpy.model_description.ModelDescription

    @property
    def variables(self):
        return self.md.modelVariables

    def var(self, name: str):
        for v in self.md.modelVariables:
            if v.name == name:
                return v
        raise KeyError(name)

    def vr(self, name: str) -> int:
        return self.var(name).valueReference

    def by(self, causality=None, variability=None, type_=None):
        return [
            v
            for v in self.md.modelVariables
            if (causality is None or v.causality == causality)
            and (variability is None or v.variability == variability)
            and (type_ is None or v.type == type_)
        ]

    @property
    def step_size(self) -> float:
        de = self.md.defaultExperiment
        return float(de.stepSize) if de is not None and de.stepSize is not None else 0.01


_OPENED: dict[pathlib.Path, OpenedFmu] = {}


def open_fmu(path) -> OpenedFmu:
    path = pathlib.Path(path).resolve()
    if path not in _OPENED:
        unzipdir = tempfile.mkdtemp(prefix="fmu-test-")
        atexit.register(shutil.rmtree, unzipdir, ignore_errors=True)
        fmpy.extract(str(path), unzipdir=unzipdir)
        _OPENED[path] = OpenedFmu(path, unzipdir, fmpy.read_model_description(str(path)))
    return _OPENED[path]


def is_array(v) -> bool:
    """Whether `v` is an FMI 3 array."""
    return bool(getattr(v, "dimensions", None))


def size(v) -> int:
    """The number of values of `v` (an FMI 3 array's elements, else 1)."""
    n = 1
    for d in getattr(v, "dimensions", None) or []:
        n *= int(d.start)
    return n


def real_type(v) -> bool:
    """Whether `v` is an FMI 2 Real or an FMI 3 Float64."""
    return v.type in ("Real", "Float64")


def integer_type(v) -> bool:
    """Whether `v` is read with fmi2GetInteger (FMI 3: fmi3GetInt32 or fmi3GetInt64)."""
    return v.type in ("Integer", "Int32", "Enumeration")


def start_value(v):
    """A variable's start attribute as a Python value (None if it has none); a list for an
    FMI 3 array."""
    if v.start is None:
        return None
    if is_array(v):
        parts = str(v.start).split()
        return [float(x) if real_type(v) else int(x) for x in parts]
    if real_type(v):
        return float(v.start)
    if integer_type(v):
        return int(v.start)
    if v.type == "Boolean":
        return v.start in ("true", "1", True)
    return v.start


# ---------------------------------------------------------------------------------------
# Instances


class Fmi3Calls:
    """An fmpy FMU3Slave behind the method names of fmpy's FMU2Slave that the generic tests
    call, so that they run unchanged on an FMI 3.0 FMU: getReal is fmi3GetFloat64 (with
    nValues from the variables' dimensions), getInteger fmi3GetInt32 or, for enumerations,
    fmi3GetInt64, getFMUstate fmi3GetFMUState, ...; setupExperiment keeps the start time for
    fmi3EnterInitializationMode. `last` is the FMI 3 function called last (what a refusal's
    message must name). Errors raise FMICallException as fmpy's methods do."""

    def __init__(self, fmu, name, guid, logging_on, log, event_mode_used=False):
        self.fmu = fmu
        self.s = fmi3.FMU3Slave(guid=guid, modelIdentifier=fmu.md.coSimulation.modelIdentifier,
                                unzipDirectory=fmu.unzipdir, instanceName=name)
        self.env = next(_IDS)
        _ROUTES3[self.env] = (name, log)
        self.start = (None, 0.0, None)
        self.last = "fmi3InstantiateCoSimulation"
        resources = (pathlib.Path(fmu.unzipdir) / "resources").as_posix() + "/"
        self.component = self.s.fmi3InstantiateCoSimulation(
            name.encode("utf-8"), guid.encode("utf-8"), resources.encode("utf-8"), False,
            logging_on, event_mode_used, False, None, 0, self.env, _LOGGER3,
            fmi3.fmi3IntermediateUpdateCallback())
        self.s.component = self.component
        if not self.component:
            raise FMICallException(function="fmi3InstantiateCoSimulation", status=fmi2.fmi2Error)

    def _types(self, vrs):
        by_vr = {v.valueReference: v for v in self.fmu.variables}
        return [by_vr.get(vr) for vr in vrs]

    def _n(self, vrs):
        return sum(size(v) if v is not None else 1 for v in self._types(vrs))

    def _call(self, name, fn, *args):
        self.last = name
        return fn(*args)

    # life cycle
    def setupExperiment(self, tolerance=None, startTime=0.0, stopTime=None):
        self.start = (tolerance, startTime, stopTime)

    def enterInitializationMode(self):
        tol, start, stop = self.start
        self._call("fmi3EnterInitializationMode", self.s.enterInitializationMode, tol, start, stop)

    def exitInitializationMode(self):
        self._call("fmi3ExitInitializationMode", self.s.exitInitializationMode)

    def doStep(self, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint=True):
        return self._call("fmi3DoStep", self.s.doStep, currentCommunicationPoint, communicationStepSize,
                          noSetFMUStatePriorToCurrentPoint)

    def terminate(self):
        self._call("fmi3Terminate", self.s.terminate)

    def reset(self):
        self._call("fmi3Reset", self.s.reset)

    def freeInstance(self):
        self.s.freeInstance()
        _ROUTES3.pop(self.env, None)

    def setDebugLogging(self, loggingOn, categories):
        self._call("fmi3SetDebugLogging", self.s.setDebugLogging, loggingOn, categories)

    # values
    def getReal(self, vrs):
        return self._call("fmi3GetFloat64", self.s.getFloat64, list(vrs), self._n(vrs))

    def setReal(self, vrs, values):
        self._call("fmi3SetFloat64", self.s.setFloat64, list(vrs), list(values))

    def _enum(self, vrs):
        return bool(vrs) and all(v is not None and v.type == "Enumeration" for v in self._types(vrs))

    def getInteger(self, vrs):
        if self._enum(vrs):
            return self._call("fmi3GetInt64", self.s.getInt64, list(vrs), self._n(vrs))
        return self._call("fmi3GetInt32", self.s.getInt32, list(vrs), self._n(vrs))

    def setInteger(self, vrs, values):
        if self._enum(vrs):
            return self._call("fmi3SetInt64", self.s.setInt64, list(vrs), list(values))
        return self._call("fmi3SetInt32", self.s.setInt32, list(vrs), list(values))

    def getBoolean(self, vrs):
        return self._call("fmi3GetBoolean", self.s.getBoolean, list(vrs), self._n(vrs))

    def setBoolean(self, vrs, values):
        self._call("fmi3SetBoolean", self.s.setBoolean, list(vrs), list(values))

    def getString(self, vrs):
        return self._call("fmi3GetString", self.s.getString, list(vrs), self._n(vrs))

    def setString(self, vrs, values):
        self._call("fmi3SetString", self.s.setString, list(vrs), list(values))

    # FMU state
    def getFMUstate(self):
        return self._call("fmi3GetFMUState", self.s.getFMUState)

    def fmi2GetFMUstate(self, component, state_ref):
        """The raw call (overwriting an existing state)."""
        return self._call("fmi3GetFMUState", self.s.fmi3GetFMUState, component, state_ref)

    def setFMUstate(self, state):
        self._call("fmi3SetFMUState", self.s.setFMUState, state)

    def freeFMUstate(self, state):
        self._call("fmi3FreeFMUState", self.s.freeFMUState, state)

    def serializeFMUstate(self, state):
        return self._call("fmi3SerializeFMUState", self.s.serializeFMUState, state)

    def deSerializeFMUstate(self, data, state=None):
        return self._call("fmi3DeserializeFMUState", self.s.deserializeFMUState, data, state)

    def refusedCall(self):
        """A call the FMU always refuses (FMI 3 has no fmi3CancelStep): fmi3GetOutputDerivatives
        (maxOutputDerivativeOrder is 0)."""
        self._call("fmi3GetOutputDerivatives", self.s.getOutputDerivatives, [], [])


class Slave:
    """An instantiated FMU2Slave, or for an FMI 3.0 FMU an FMU3Slave behind the same method
    names ([`Fmi3Calls`]), with a capturing logger.

    `self.log` holds every message; `self.s` is the fmpy FMU2Slave or the `Fmi3Calls` (their
    methods raise FMICallException on Error/Fatal); `self.version` is 2 or 3.
    """

    def __init__(self, fmu: OpenedFmu, name: str = "instance", guid: str | None = None,
                 logging_on: bool = False, event_mode_used: bool = False):
        self.fmu = fmu
        self.version = 3 if str(fmu.md.fmiVersion).startswith("3") else 2
        self._freed = False
        if self.version == 3:
            self.log = []
            self.s = Fmi3Calls(fmu, name, fmu.md.guid if guid is None else guid, logging_on,
                               self.log, event_mode_used)
            return
        self.callbacks, self.log = capturing_callbacks()
        self.s = fmi2.FMU2Slave(
            guid=fmu.md.guid if guid is None else guid,
            modelIdentifier=fmu.md.coSimulation.modelIdentifier,
            unzipDirectory=fmu.unzipdir,
            instanceName=name,
        )
        self._freed = False
        try:
            self.s.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
            self.s.refusedCall = self.s.cancelStep
            self.s.last = None
        except Exception:
            self.s.freeLibrary()
            self._freed = True
            raise

    # -- lifecycle ------------------------------------------------------------------------
    def free(self):
        if not self._freed:
            self._freed = True
            self.s.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()

    def init(self, start_time: float = 0.0, reals=None, integers=None):
        """setupExperiment, enterInitializationMode, optional parameters, exit."""
        self.s.setupExperiment(startTime=start_time)
        self.s.enterInitializationMode()
        self.set(reals, integers)
        self.s.exitInitializationMode()

    def set(self, reals=None, integers=None):
        if reals:
            self.s.setReal([self.fmu.vr(n) for n in reals], list(reals.values()))
        if integers:
            self.s.setInteger([self.fmu.vr(n) for n in integers], list(integers.values()))

    def real(self, name: str) -> float:
        return self.s.getReal([self.fmu.vr(name)])[0]

    def reals(self, names) -> list[float]:
        return self.s.getReal([self.fmu.vr(n) for n in names])

    def integer(self, name: str) -> int:
        return self.s.getInteger([self.fmu.vr(name)])[0]

    def get(self, v):
        """The value of model variable `v` with the getter of its type (a list for an FMI 3
        array)."""
        if real_type(v):
            values = self.s.getReal([v.valueReference])
        elif integer_type(v):
            values = self.s.getInteger([v.valueReference])
        elif v.type == "Boolean":
            values = self.s.getBoolean([v.valueReference])
        else:
            values = self.s.getString([v.valueReference])
        return list(values) if is_array(v) else values[0]

    def put(self, v, value):
        """Sets model variable `v` with the setter of its type (a list for an FMI 3 array)."""
        values = list(value) if is_array(v) else [value]
        if real_type(v):
            self.s.setReal([v.valueReference], values)
        elif integer_type(v):
            self.s.setInteger([v.valueReference], values)
        elif v.type == "Boolean":
            self.s.setBoolean([v.valueReference], values)
        else:
            self.s.setString([v.valueReference], values)

    def values(self, v) -> list[float]:
        """The value(s) of `v` as a list of floats (one per FMI 3 array element)."""
        value = self.get(v)
        return [float(x) for x in value] if is_array(v) else [float(value)]

    def name(self, fmi2_function: str) -> str:
        """The FMI function a refusal of the last call must name: `fmi2_function` for an
        FMI 2 FMU, the FMI 3 function the last call made for an FMI 3 one."""
        return fmi2_function if self.version == 2 else self.s.last

    # -- log inspection -------------------------------------------------------------------
    def clear_log(self):
        self.log.clear()

    def errors(self) -> list[LogMessage]:
        return [m for m in self.log if m.status >= fmi2.fmi2Error]

    def log_text(self) -> str:
        return "\n".join(map(str, self.log)) or "(no messages)"


def call_status(fn, *args, **kwargs) -> int:
    """Runs an fmpy wrapper and returns the FMI status it got (fmpy raises on >= Error)."""
    try:
        fn(*args, **kwargs)
    except FMICallException as e:
        return e.status
    return fmi2.fmi2OK


def names_function(message: str, function: str) -> bool:
    """Whether `message` names FMI function `function` as a whole word (`fmi2GetReal` does
    not name `fmi2GetRealStatus`)."""
    return re.search(rf"\b{re.escape(function)}\b", message) is not None


def assert_refused(slave: Slave, function: str, fn, *args, **kwargs) -> list[LogMessage]:
    """Asserts that `fn(*args)` returns fmi2Error and logs, in category logStatusError with
    status fmi2Error, a message naming `function` (for an FMI 3 FMU: the FMI 3 function the
    call made, see `Slave.name`). Returns the error messages of the call."""
    slave.clear_log()
    status = call_status(fn, *args, **kwargs)
    function = getattr(slave, "name", lambda f: f)(function)
    assert status == fmi2.fmi2Error, (
        f"{function}: expected status 3 (fmi2Error), got {status}; log:\n{slave.log_text()}"
    )
    errors = [m for m in slave.log if m.status == fmi2.fmi2Error]
    assert errors, f"{function} was refused without an error message; log:\n{slave.log_text()}"
    assert any(m.category == "logStatusError" for m in errors), (
        f"{function}: error not in category logStatusError:\n{slave.log_text()}"
    )
    assert any(names_function(m.message, function) for m in errors), (
        f"{function}: no error message names the function:\n{slave.log_text()}"
    )
    return errors


def same_bits(a, b) -> bool:
    """Bit-identical sequences of floats (NaN-safe, -0.0 != 0.0)."""
    import struct

    if len(a) != len(b):
        return False
    return all(struct.pack("<d", x) == struct.pack("<d", y) for x, y in zip(a, b))


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if not same_bits([x], [y]):
            return i, x, y
    return None if len(a) == len(b) else (min(len(a), len(b)), None, None)


__all__ = [
    "FMICallException",
    "Fmi3Calls",
    "LogMessage",
    "OpenedFmu",
    "Slave",
    "UNROUTED",
    "assert_refused",
    "call_status",
    "capturing_callbacks",
    "first_difference",
    "integer_type",
    "is_array",
    "real_type",
    "size",
    "names_function",
    "open_fmu",
    "same_bits",
    "start_value",
]
