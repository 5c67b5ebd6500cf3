"""A thin, fast fmpy wrapper for co-simulation FMUs (any FMU, not only tandem's).

    fmu = Fmu("build/fmus/MultiPointImpedance.fmu", name="ctrl")
    fmu.initialize(parameters={"mode": 0, "tau_max": [150, 150, 150]})
    fmu.bind(inputs=["q", "dq", "ee.force"], outputs=["tau", "rank_class", "fault"])
    out = fmu.step(t, dt, {"q": q, "dq": dq, "ee.force": f})   # -> {"tau": array(3), "rank_class": 2, ...}
    fmu.messages            # every log line: (status, category, text)
    fmu.free()

Names are structured names (`q[1]`) or base names that expand to every element in
value-reference order (`q` -> q[1]..q[n], `ee.inertia` -> ee.inertia[1,1]..[l,l]). `step` sets
the bound inputs at t, calls fmi2DoStep(t, dt) and gets the bound outputs, with one
fmi2SetReal/GetReal/GetInteger/GetBoolean call per type on preallocated ctypes arrays.
"""

from __future__ import annotations

import re
import shutil
import itertools
from ctypes import byref, c_double, c_int, c_uint, c_void_p
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy import calloc, free
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)

STATUS = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")

# fmpy's native logger proxy (it formats the variadic message) keeps one Python logger in a C
# global, so every instance uses the same callback and messages are routed by the
# componentEnvironment pointer, a number unique per instance.
_SINKS: dict[int, list] = {}
_ENV_IDS = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    text = message.decode("utf-8", "replace") if message else ""
    cat = category.decode("utf-8", "replace") if category else ""
    entry = (STATUS[status] if 0 <= status < len(STATUS) else str(status), cat, text)
    sink = _SINKS.get(env or 0)
    if sink is None:
        name = instance.decode("utf-8", "replace") if instance else "?"
        print(f"[{entry[0]}] {name} {cat}: {text}")
    else:
        sink.append(entry)


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


class FmuError(RuntimeError):
    """An FMI call returned fmi2Error/Fatal (or Discard where a step was expected); carries the log."""

    def __init__(self, call: str, status: int, messages: list[tuple[str, str, str]]):
        tail = "\n".join(f"  [{s}] {c}: {m}" for s, c, m in messages[-5:])
        super().__init__(f"{call} returned {STATUS[status] if 0 <= status < len(STATUS) else status}\n{tail}")
        self.call = call
        self.status = status


class Fmu:
    """One co-simulation instance of an FMU, driven step by step (see the module docstring)."""

    def __init__(self, path: str | Path, name: str = "instance", logging: bool = True,
                 categories: Iterable[str] | None = None, unzip_dir: str | Path | None = None):
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self._own_dir = unzip_dir is None
        self.unzip_dir = extract(str(self.path)) if unzip_dir is None else str(unzip_dir)
        # variable by name, and base name -> element names in value-reference order
        self.variables = {v.name: v for v in self.md.modelVariables}
        self._bases: dict[str, list[str]] = {}
        for v in sorted(self.md.modelVariables, key=lambda v: v.valueReference):
            base = re.sub(r"\[[0-9,]+\]$", "", v.name)
            if base != v.name:
                self._bases.setdefault(base, []).append(v.name)
        # log lines (status, category, text) of this instance
        self.messages: list[tuple[str, str, str]] = []
        self._env = next(_ENV_IDS)
        _SINKS[self._env] = self.messages
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = _LOGGER
        self._callbacks.allocateMemory = _ALLOCATE
        self._callbacks.freeMemory = _FREE
        self._callbacks.componentEnvironment = c_void_p(self._env)
        try:
            from fmpy.logging import addLoggerProxy

            # formats the variadic message in C before it reaches _log
            addLoggerProxy(byref(self._callbacks))
        except Exception:  # pragma: no cover - fmpy without its native proxy: raw format strings
            pass
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=logging)
        if categories is not None:
            self.slave.setDebugLogging(True, list(categories))
        self.component = self.slave.component
        funcs = getattr(self.slave, "_functions", {})
        # raw ctypes functions (status returned, not raised); fmpy's wrappers otherwise
        self._raw = {n: funcs.get(n) or getattr(self.slave, n) for n in (
            "fmi2SetReal", "fmi2GetReal", "fmi2SetInteger", "fmi2GetInteger", "fmi2SetBoolean",
            "fmi2GetBoolean", "fmi2DoStep")}
        self._inputs: list = []
        self._n_in = 0
        self._getters: list = []
        self._out_plan: list = []
        self.time = 0.0
        self.freed = False

    # ---------------------------------------------------------------- logging
    def log_lines(self, status: str | None = None, contains: str | None = None) -> list[str]:
        """Texts of the collected messages, optionally of one status and containing a string."""
        return [m for s, _, m in self.messages if (status is None or s == status) and (contains is None or contains in m)]

    # ---------------------------------------------------------------- names
    def expand(self, name: str) -> list[str]:
        """Element names of `name` (a scalar name, or a vector/matrix base name), in vr order."""
        if name in self.variables:
            return [name]
        if name in self._bases:
            return self._bases[name]
        raise KeyError(f"{self.path.name} has no variable {name!r}")

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def vrs(self, name: str) -> list[int]:
        return [self.variables[n].valueReference for n in self.expand(name)]

    def start(self, name: str):
        """Start value(s) from the description (array for a base name)."""
        vals = []
        for n in self.expand(name):
            v = self.variables[n]
            conv = {"Real": float, "Integer": int, "Boolean": lambda s: s in ("true", "1", True)}[v.type]
            vals.append(conv(v.start))
        return vals[0] if name in self.variables else np.array(vals)

    # ---------------------------------------------------------------- get / set by name
    def _check(self, call: str, status: int, ok: tuple[int, ...] = (0, 1)):
        if status not in ok:
            raise FmuError(call, status, self.messages)
        return status

    def set(self, values: Mapping[str, object]) -> int:
        """Sets variables by name (scalars or arrays for base names); returns the worst status."""
        worst = 0
        for name, value in values.items():
            names = self.expand(name)
            vals = np.atleast_1d(np.asarray(value)).ravel()
            if vals.size != len(names):
                raise ValueError(f"{name}: {vals.size} values for {len(names)} variables")
            kind = self.variables[names[0]].type
            vr = (c_uint * len(names))(*[self.variables[n].valueReference for n in names])
            if kind == "Real":
                arr = (c_double * len(names))(*[float(x) for x in vals])
                st = self._raw["fmi2SetReal"](self.component, vr, len(names), arr)
            elif kind == "Integer":
                arr = (c_int * len(names))(*[int(x) for x in vals])
                st = self._raw["fmi2SetInteger"](self.component, vr, len(names), arr)
            elif kind == "Boolean":
                arr = (c_int * len(names))(*[1 if x else 0 for x in vals])
                st = self._raw["fmi2SetBoolean"](self.component, vr, len(names), arr)
            else:
                raise TypeError(f"{name}: {kind} variables are not supported by set()")
            worst = max(worst, self._check(f"set {name}", st))
        return worst

    def try_set(self, values: Mapping[str, object]) -> int:
        """As `set`, but returns the status (3 = fmi2Error) instead of raising."""
        try:
            return self.set(values)
        except FmuError as e:
            return e.status
        except FMICallException as e:  # pragma: no cover - only through fmpy's wrappers
            return e.status

    def get(self, name: str):
        """Value(s) by name: a number for a scalar name, an array for a base name."""
        names = self.expand(name)
        kind = self.variables[names[0]].type
        vr = (c_uint * len(names))(*[self.variables[n].valueReference for n in names])
        if kind == "Real":
            arr = (c_double * len(names))()
            self._check(f"get {name}", self._raw["fmi2GetReal"](self.component, vr, len(names), arr))
            vals = np.array(arr[:], dtype=float)
        else:
            arr = (c_int * len(names))()
            fn = "fmi2GetInteger" if kind == "Integer" else "fmi2GetBoolean"
            self._check(f"get {name}", self._raw[fn](self.component, vr, len(names), arr))
            vals = np.array(arr[:], dtype=int if kind == "Integer" else bool)
        return vals[0] if name in self.variables else vals

    # ---------------------------------------------------------------- life cycle
    def initialize(self, start_time: float = 0.0, stop_time: float | None = None,
                   parameters: Mapping[str, object] | None = None, tolerance: float | None = None,
                   in_initialization=None):
        """SetupExperiment, EnterInitializationMode, set `parameters`, `in_initialization(self)` if
        given (it may get calculated outputs and set inputs), ExitInitializationMode."""
        self.slave.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.slave.enterInitializationMode()
        if parameters:
            self.set(parameters)
        if in_initialization is not None:
            in_initialization(self)
        try:
            self.slave.exitInitializationMode()
        except FMICallException as e:
            raise FmuError("fmi2ExitInitializationMode", e.status, self.messages) from None
        self.time = float(start_time)

    def bind(self, inputs: Iterable[str] = (), outputs: Iterable[str] = ()):
        """Precomputes the value-reference arrays and slices `step` uses (inputs: Real only)."""
        self._inputs, in_vrs = [], []
        for name in inputs:
            names = self.expand(name)
            if any(self.variables[n].type != "Real" for n in names):
                raise TypeError(f"step() inputs must be Real variables: {name}")
            self._inputs.append((name, slice(len(in_vrs), len(in_vrs) + len(names))))
            in_vrs += [self.variables[n].valueReference for n in names]
        self._n_in = len(in_vrs)
        self._in_vr = (c_uint * len(in_vrs))(*in_vrs)
        self._in_val = (c_double * len(in_vrs))()
        self._in_np = np.frombuffer(self._in_val, dtype=np.float64) if in_vrs else np.zeros(0)
        vrs = {"Real": [], "Integer": [], "Boolean": []}
        plan = []
        for name in outputs:
            names = self.expand(name)
            kind = self.variables[names[0]].type
            if kind not in vrs:
                raise TypeError(f"step() outputs must be Real, Integer or Boolean: {name}")
            o = len(vrs[kind])
            plan.append((name, kind, o, o + len(names), name in self.variables))
            vrs[kind] += [self.variables[n].valueReference for n in names]
        getters = {"Real": "fmi2GetReal", "Integer": "fmi2GetInteger", "Boolean": "fmi2GetBoolean"}
        self._getters, arrays = [], {}
        for kind, lst in vrs.items():
            val = (c_double * len(lst))() if kind == "Real" else (c_int * len(lst))()
            arrays[kind] = np.frombuffer(val, dtype=np.float64 if kind == "Real" else np.int32) if lst else None
            if lst:
                self._getters.append((getters[kind], self._raw[getters[kind]], (c_uint * len(lst))(*lst), len(lst), val))
        self._out_plan = []
        for name, kind, a, b, scalar in plan:
            arr = arrays[kind]
            if scalar:
                conv = {"Real": float, "Integer": int, "Boolean": bool}[kind]
                self._out_plan.append((name, arr, a, None, conv))
            else:
                self._out_plan.append((name, arr, slice(a, b), kind == "Boolean", None))

    def step(self, t: float, dt: float, inputs: Mapping[str, object] | None = None) -> dict:
        """Sets the bound inputs (missing ones keep their values), DoStep(t, dt), returns the bound outputs.

        Raises FmuError on fmi2Discard/Error/Fatal; `self.last_status` is 0 (OK) or 1 (Warning).
        """
        c = self.component
        if inputs and self._n_in:
            buf = self._in_np
            for name, sl in self._inputs:
                v = inputs.get(name)
                if v is not None:
                    buf[sl] = v
            st = self._raw["fmi2SetReal"](c, self._in_vr, self._n_in, self._in_val)
            if st > 1:
                raise FmuError("fmi2SetReal", st, self.messages)
        st = self._raw["fmi2DoStep"](c, t, dt, 1)
        if st > 1:
            raise FmuError("fmi2DoStep", st, self.messages)
        self.last_status = st
        self.time = t + dt
        for call, fn, vr, n, val in self._getters:
            s = fn(c, vr, n, val)
            if s > 1:
                raise FmuError(call, s, self.messages)
        out = {}
        for name, arr, where, flag, conv in self._out_plan:
            if conv is not None:
                out[name] = conv(arr[where])
            elif flag:
                out[name] = arr[where] != 0
            else:
                out[name] = arr[where].copy()
        return out

    # ---------------------------------------------------------------- FMU state
    def get_state(self):
        return self.slave.getFMUState()

    def set_state(self, state):
        self.slave.setFMUState(state)

    def free_state(self, state):
        self.slave.freeFMUState(state)

    # ---------------------------------------------------------------- end
    def free(self):
        """Terminate (if possible), free the instance and remove the extracted files."""
        if self.freed:
            return
        try:
            self.slave.terminate()
        except FMICallException:
            pass
        self.slave.freeInstance()
        self.freed = True
        _SINKS.pop(self._env, None)
        if self._own_dir:
            shutil.rmtree(self.unzip_dir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.free()
        except Exception:
            pass
