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


def start_value(v):
    """A variable's start attribute as a Python value (None if it has none)."""
    if v.start is None:
        return None
    if v.type == "Real":
        return float(v.start)
    if v.type in ("Integer", "Enumeration"):
        return int(v.start)
    if v.type == "Boolean":
        return v.start in ("true", "1", True)
    return v.start


# ---------------------------------------------------------------------------------------
# Instances


class Slave:
    """An instantiated FMU2Slave with a capturing logger.

    `self.log` holds every message; `self.s` is the fmpy FMU2Slave (its methods raise
    FMICallException on fmi2Error/fmi2Fatal).
    """

    def __init__(self, fmu: OpenedFmu, name: str = "instance", guid: str | None = None,
                 logging_on: bool = False):
        self.fmu = fmu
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
        """The value of model variable `v` with the getter of its type."""
        if v.type == "Real":
            return self.s.getReal([v.valueReference])[0]
        if v.type in ("Integer", "Enumeration"):
            return self.s.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return self.s.getBoolean([v.valueReference])[0]
        return self.s.getString([v.valueReference])[0]

    def put(self, v, value):
        """Sets model variable `v` with the setter of its type."""
        if v.type == "Real":
            self.s.setReal([v.valueReference], [value])
        elif v.type in ("Integer", "Enumeration"):
            self.s.setInteger([v.valueReference], [value])
        elif v.type == "Boolean":
            self.s.setBoolean([v.valueReference], [value])
        else:
            self.s.setString([v.valueReference], [value])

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
    status fmi2Error, a message naming `function`. Returns the error messages of the call."""
    slave.clear_log()
    status = call_status(fn, *args, **kwargs)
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
    "LogMessage",
    "OpenedFmu",
    "Slave",
    "UNROUTED",
    "assert_refused",
    "call_status",
    "capturing_callbacks",
    "first_difference",
    "names_function",
    "open_fmu",
    "same_bits",
    "start_value",
]
