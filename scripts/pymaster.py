#!/usr/bin/env python3
"""An independent co-simulation master on fmpy's FMU2Slave, for cross-checking drillcosim.

It reads a drillcosim scenario (TOML, see scenarios/README.md) and runs it with exactly the
algorithm contract described there, call for call: the same initialisation sequence (setup,
start values, initial propagation in Gauss-Seidel order inside initialisation mode), Jacobi or
Gauss-Seidel stepping at t_k = start + k*step, zoh or foh inputs (foh through
fmi2SetRealInputDerivatives where the FMU declares canInterpolateInputs), and iterative
coupling with fmi2GetFMUstate/fmi2SetFMUstate rollback. The result is a CSV in the same format
as `drillcosim run` (header `time [s]`, then `instance.variable [unit]`, values written with
Python's repr(float), which round-trips exactly).

Only fmpy and the .fmu files are used: nothing of drillcosim's Rust code.

    .venv/bin/python scripts/pymaster.py scenarios/seed002.toml --out /tmp/seed002.csv
"""
from __future__ import annotations

import argparse
import csv
import math
import pathlib
import shutil
import sys
import tomllib
from dataclasses import dataclass, field
from typing import Any

import fmpy
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackLoggerTYPE,
)


class ScenarioError(Exception):
    """A scenario that cannot be run as written (the message names file, instance, variable)."""


class SimulationError(Exception):
    """An FMU error or a non-finite value during the run (names instance, variable, time)."""


# --------------------------------------------------------------------------- scenario model


@dataclass
class Variable:
    """The part of a ScalarVariable the master needs."""

    name: str
    vr: int
    type: str  # Real, Integer, Enumeration, Boolean, String
    causality: str
    unit: str | None


@dataclass
class InstanceSpec:
    """One `[fmus.<name>]` table, resolved against the FMU's model description."""

    name: str
    path: pathlib.Path
    model_description: Any
    variables: dict[str, Variable]
    starts: list[tuple[Variable, Any]]
    can_interpolate: bool
    can_get_set_state: bool

    def var(self, name: str, where: str) -> Variable:
        try:
            return self.variables[name]
        except KeyError:
            raise ScenarioError(
                f"{where}: instance '{self.name}' ({self.path.name}) has no variable '{name}'"
            ) from None


@dataclass
class ConnectionSpec:
    """to = gain * from + offset, between two Real variables."""

    src: int  # instance index
    src_var: Variable
    dst: int
    dst_var: Variable
    gain: float
    offset: float
    label: str


@dataclass
class Scenario:
    """A parsed and resolved scenario file."""

    file: pathlib.Path
    description: str
    start: float
    stop: float
    step: float
    algorithm: str
    extrapolation: str
    iterations: int
    tolerance: float
    instances: list[InstanceSpec]
    connections: list[ConnectionSpec]
    recorded: list[tuple[int, Variable]]
    every: int
    output_file: pathlib.Path | None
    order: list[int] = field(default_factory=list)

    @property
    def steps(self) -> int:
        """n = round((stop - start)/step), rounding half away from zero like Rust's f64::round."""
        return int(math.floor((self.stop - self.start) / self.step + 0.5))

    def header(self) -> list[str]:
        """CSV header: `time [s]`, then `instance.variable [unit]` (unit `1` when there is none)."""
        return ["time [s]"] + [
            f"{self.instances[i].name}.{v.name} [{v.unit or '1'}]" for i, v in self.recorded
        ]


def _variable_unit(v: Any) -> str | None:
    unit = getattr(v, "unit", None)
    if not unit and getattr(v, "declaredType", None) is not None:
        unit = getattr(v.declaredType, "unit", None)
    return unit or None


def _split_ref(text: str, where: str) -> tuple[str, str]:
    inst, dot, var = text.strip().partition(".")
    if not dot or not inst or not var:
        raise ScenarioError(f"{where}: '{text}' is not of the form instance.variable")
    return inst, var


def _check_keys(table: dict, allowed: set[str], where: str) -> None:
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)}")


def _number(table: dict, key: str, default: Any, where: str, kind=float) -> Any:
    if key not in table:
        if default is None:
            raise ScenarioError(f"{where}: '{key}' is required")
        return default
    value = table[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f"{where}: '{key}' must be a number, not {value!r}")
    if kind is int:
        if not isinstance(value, int):
            raise ScenarioError(f"{where}: '{key}' must be an integer, not {value!r}")
        return value
    return float(value)


def _start_value(inst: str, var: Variable, value: Any, where: str) -> Any:
    """Check a start value against the variable's type; return it as the FMI setter wants it."""
    bad = ScenarioError(
        f"{where}: start value {value!r} of {inst}.{var.name} does not fit its type {var.type}"
    )
    if var.type == "Real":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise bad
        return float(value)
    if var.type in ("Integer", "Enumeration"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise bad
        return value
    if var.type == "Boolean":
        if not isinstance(value, bool):
            raise bad
        return value
    if var.type == "String":
        if not isinstance(value, str):
            raise bad
        return value
    raise ScenarioError(f"{where}: {inst}.{var.name} has unsupported type {var.type}")


def load_scenario(path: str | pathlib.Path) -> Scenario:
    """Parse a scenario TOML and resolve it against the FMUs' model descriptions."""
    file = pathlib.Path(path)
    try:
        with open(file, "rb") as f:
            doc = tomllib.load(f)
    except FileNotFoundError:
        raise ScenarioError(f"{file}: no such scenario file") from None
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{file}: invalid TOML: {e}") from None
    base = file.resolve().parent
    _check_keys(doc, {"description", "connections", "connection", "simulation", "fmus", "output"},
                str(file))

    sim = doc.get("simulation")
    if not isinstance(sim, dict):
        raise ScenarioError(f"{file}: [simulation] table is required")
    where = f"{file}: [simulation]"
    _check_keys(sim, {"start", "stop", "step", "algorithm", "extrapolation", "iterations",
                      "tolerance"}, where)
    start = _number(sim, "start", 0.0, where)
    stop = _number(sim, "stop", None, where)
    step = _number(sim, "step", None, where)
    if not (math.isfinite(step) and step > 0):
        raise ScenarioError(f"{where}: step must be > 0, not {step}")
    if not stop > start:
        raise ScenarioError(f"{where}: stop ({stop}) must be after start ({start})")
    algorithm = sim.get("algorithm", "gauss-seidel")
    if algorithm not in ("gauss-seidel", "jacobi"):
        raise ScenarioError(f"{where}: algorithm must be 'gauss-seidel' or 'jacobi', not {algorithm!r}")
    extrapolation = sim.get("extrapolation", "zoh")
    if extrapolation not in ("zoh", "foh"):
        raise ScenarioError(f"{where}: extrapolation must be 'zoh' or 'foh', not {extrapolation!r}")
    iterations = _number(sim, "iterations", 1, where, kind=int)
    if iterations < 1:
        raise ScenarioError(f"{where}: iterations must be >= 1, not {iterations}")
    tolerance = _number(sim, "tolerance", 1e-8, where)

    fmus = doc.get("fmus")
    if not isinstance(fmus, dict) or not fmus:
        raise ScenarioError(f"{file}: at least one [fmus.<instance>] table is required")
    instances: list[InstanceSpec] = []
    index: dict[str, int] = {}
    for name, entry in fmus.items():
        where = f"{file}: [fmus.{name}]"
        if "." in name:
            raise ScenarioError(f"{where}: instance names cannot contain '.'")
        if not isinstance(entry, dict) or "path" not in entry:
            raise ScenarioError(f"{where}: 'path' (the .fmu file) is required")
        _check_keys(entry, {"path", "start"}, where)
        fmu_path = (base / entry["path"]).resolve()
        if not fmu_path.is_file():
            raise ScenarioError(f"{where}: FMU {fmu_path} does not exist (run scripts/build_fmus.sh?)")
        try:
            md = fmpy.read_model_description(str(fmu_path), validate=False)
        except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions
            raise ScenarioError(f"{where}: cannot read the model description of {fmu_path}: {e}") from None
        if md.fmiVersion != "2.0" or md.coSimulation is None:
            raise ScenarioError(f"{where}: {fmu_path.name} is not an FMI 2.0 Co-Simulation FMU")
        variables = {
            v.name: Variable(v.name, v.valueReference, v.type, v.causality, _variable_unit(v))
            for v in md.modelVariables
        }
        spec = InstanceSpec(
            name=name,
            path=fmu_path,
            model_description=md,
            variables=variables,
            starts=[],
            can_interpolate=bool(md.coSimulation.canInterpolateInputs),
            can_get_set_state=bool(md.coSimulation.canGetAndSetFMUstate),
        )
        starts = entry.get("start", {})
        if not isinstance(starts, dict):
            raise ScenarioError(f"{where}: 'start' must be a table")
        for var_name, value in starts.items():
            var = spec.var(var_name, f"{where}.start")
            spec.starts.append((var, _start_value(name, var, value, f"{where}.start")))
        index[name] = len(instances)
        instances.append(spec)

    def resolve(text: str, where: str) -> tuple[int, Variable]:
        inst, var = _split_ref(text, where)
        if inst not in index:
            raise ScenarioError(f"{where}: no FMU instance '{inst}' (declared: {', '.join(index)})")
        return index[inst], instances[index[inst]].var(var, where)

    raw: list[tuple[str, str, float | None, float, str]] = []
    conns = doc.get("connections", [])
    if not isinstance(conns, list):
        raise ScenarioError(f"{file}: 'connections' must be a list of \"a.x -> b.y\" strings")
    for text in conns:
        where = f"{file}: connection \"{text}\""
        if not isinstance(text, str) or text.count("->") != 1:
            raise ScenarioError(f"{where}: expected \"instance.output -> instance.input\"")
        a, b = text.split("->")
        raw.append((a.strip(), b.strip(), None, 0.0, where))
    for i, table in enumerate(doc.get("connection", [])):
        where = f"{file}: [[connection]] #{i + 1}"
        if not isinstance(table, dict) or "from" not in table or "to" not in table:
            raise ScenarioError(f"{where}: 'from' and 'to' are required")
        _check_keys(table, {"from", "to", "gain", "offset"}, where)
        gain = _number(table, "gain", float("nan"), where)
        gain = None if math.isnan(gain) else gain
        offset = _number(table, "offset", 0.0, where)
        raw.append((table["from"], table["to"], gain, offset, where + f" ({table['from']} -> {table['to']})"))

    connections: list[ConnectionSpec] = []
    seen_inputs: dict[tuple[int, int], str] = {}
    for a, b, gain, offset, where in raw:
        si, sv = resolve(a, where)
        di, dv = resolve(b, where)
        if sv.causality != "output":
            raise ScenarioError(f"{where}: source {a} is not an output (causality {sv.causality})")
        if dv.causality != "input":
            raise ScenarioError(f"{where}: destination {b} is not an input (causality {dv.causality})")
        if sv.type != "Real" or dv.type != "Real":
            raise ScenarioError(f"{where}: only Real -> Real connections are supported ({sv.type} -> {dv.type})")
        if gain is None:
            if (sv.unit or "") != (dv.unit or ""):
                raise ScenarioError(
                    f"{where}: unit mismatch, {a} is [{sv.unit or '1'}] but {b} is [{dv.unit or '1'}];"
                    " give an explicit 'gain' (and 'offset') in a [[connection]] table"
                )
            gain = 1.0
        key = (di, dv.vr)
        if key in seen_inputs:
            raise ScenarioError(f"{where}: input {b} is already connected by {seen_inputs[key]}")
        seen_inputs[key] = where
        connections.append(ConnectionSpec(si, sv, di, dv, gain, offset, f"{a} -> {b}"))

    out = doc.get("output", {})
    where = f"{file}: [output]"
    _check_keys(out, {"file", "every", "variables"}, where)
    every = _number(out, "every", 1, where, kind=int)
    if every < 1:
        raise ScenarioError(f"{where}: every must be >= 1, not {every}")
    if "variables" in out:
        recorded = [resolve(t, f"{where} variables") for t in out["variables"]]
    else:
        recorded = [
            (i, v) for i, s in enumerate(instances) for v in s.variables.values()
            if v.causality == "output"
        ]
    output_file = (base / out["file"]).resolve() if "file" in out else None

    scenario = Scenario(
        file=file, description=doc.get("description", ""), start=start, stop=stop, step=step,
        algorithm=algorithm, extrapolation=extrapolation, iterations=iterations,
        tolerance=tolerance, instances=instances, connections=connections, recorded=recorded,
        every=every, output_file=output_file,
    )
    if iterations > 1:
        for s in instances:
            if not s.can_get_set_state:
                raise ScenarioError(
                    f"{file}: iterations = {iterations} needs fmi2GetFMUstate, which instance"
                    f" '{s.name}' ({s.path.name}) does not provide (canGetAndSetFMUstate)"
                )
    scenario.order = gauss_seidel_order(len(instances), [(c.src, c.dst) for c in connections])
    return scenario


def gauss_seidel_order(n: int, edges: list[tuple[int, int]]) -> list[int]:
    """Kahn's topological sort of the instance graph (an edge per connection, self-loops
    ignored). At each choice the ready instance declared first is taken; when a cycle leaves
    none ready, the remaining instance declared first."""
    indegree = [0] * n
    succ: list[list[int]] = [[] for _ in range(n)]
    for a, b in edges:
        if a != b:
            indegree[b] += 1
            succ[a].append(b)
    remaining = list(range(n))
    order: list[int] = []
    while remaining:
        ready = [i for i in remaining if indegree[i] == 0]
        pick = ready[0] if ready else remaining[0]  # `remaining` is kept in declaration order
        remaining.remove(pick)
        order.append(pick)
        for b in succ[pick]:
            indegree[b] -= 1
    return order


# --------------------------------------------------------------------------- the master


class _Logger:
    """FMU log messages, kept per instance name so that errors can quote them."""

    def __init__(self, verbose: bool = False):
        self.messages: dict[str, list[str]] = {}
        self.verbose = verbose
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
        try:  # formats the variadic message in C; without it the raw format string is logged
            from fmpy.logging import addLoggerProxy
            from ctypes import byref

            addLoggerProxy(byref(self.callbacks))
        except Exception:  # noqa: BLE001
            pass

    def _log(self, _env, instance_name, status, category, message):
        name = instance_name.decode("utf-8", "replace") if instance_name else "?"
        text = message.decode("utf-8", "replace") if message else ""
        label = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"][status] if 0 <= status < 6 else str(status)
        lines = self.messages.setdefault(name, [])
        lines.append(f"[{label}] {text}")
        del lines[:-5]
        if self.verbose or status in (1, 2):  # errors are quoted in the exception instead
            print(f"{name}: [{label}] {text}", file=sys.stderr)

    def last(self, name: str) -> str:
        lines = self.messages.get(name, [])
        return ("; FMU log: " + " | ".join(lines)) if lines else ""


class _Slave:
    """One running instance: the fmpy slave plus its unzip directory."""

    def __init__(self, spec: InstanceSpec, logger: _Logger):
        self.spec = spec
        self.name = spec.name
        self.unzipdir = fmpy.extract(str(spec.path))
        md = spec.model_description
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=spec.name,
        )
        self.time = math.nan
        self.instantiated = False
        self.logger = logger

    def free(self) -> None:
        try:
            if self.instantiated:
                try:
                    self.fmu.terminate()
                except Exception:  # noqa: BLE001 - freeing after an error
                    pass
                self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def get(self, variables: list[Variable]) -> list[float]:
        """Values of `variables` as floats (one FMI get per type)."""
        out: list[float] = [0.0] * len(variables)
        by_type: dict[str, list[int]] = {}
        for k, v in enumerate(variables):
            by_type.setdefault(v.type, []).append(k)
        for t, ks in by_type.items():
            vrs = [variables[k].vr for k in ks]
            if t == "Real":
                vals = self.fmu.getReal(vrs)
            elif t in ("Integer", "Enumeration"):
                vals = self.fmu.getInteger(vrs)
            elif t == "Boolean":
                vals = [1.0 if b else 0.0 for b in self.fmu.getBoolean(vrs)]
            else:
                raise SimulationError(f"{self.name}.{variables[ks[0]].name}: cannot record a {t}")
            for k, x in zip(ks, vals):
                out[k] = float(x)
        return out


class Master:
    """Runs a Scenario with the exact algorithm of scenarios/README.md."""

    def __init__(self, scenario: Scenario, verbose: bool = False):
        self.sc = scenario
        self.logger = _Logger(verbose)
        self.slaves: list[_Slave] = []
        self.unconverged_steps = 0
        # Connections grouped by destination instance, and the distinct sources per instance.
        n = len(scenario.instances)
        self.inputs_of: list[list[int]] = [[] for _ in range(n)]
        for c_idx, c in enumerate(scenario.connections):
            self.inputs_of[c.dst].append(c_idx)
        self.sources: list[tuple[int, Variable]] = []
        seen: set[tuple[int, int]] = set()
        for c in scenario.connections:
            if (c.src, c.src_var.vr) not in seen:
                seen.add((c.src, c.src_var.vr))
                self.sources.append((c.src, c.src_var))
        self.source_index = {(i, v.vr): k for k, (i, v) in enumerate(self.sources)}
        self.conn_source = [self.source_index[(c.src, c.src_var.vr)] for c in scenario.connections]
        self.u_prev: list[float | None] = [None] * len(scenario.connections)

    # ---- helpers ----------------------------------------------------------------------------

    def _call(self, slave: _Slave, what: str, t: float, fn, *args):
        try:
            return fn(*args)
        except FMICallException as e:
            raise SimulationError(
                f"{self.sc.file}: instance '{slave.name}': {what} at t = {t!r} s failed ({e})"
                f"{self.logger.last(slave.name)}"
            ) from None

    def _finite(self, slave: _Slave, var: Variable, value: float, t: float) -> None:
        if not math.isfinite(value):
            raise SimulationError(
                f"{self.sc.file}: instance '{slave.name}': output {var.name} is {value!r} at t = {t!r} s"
            )

    def _read_source(self, k: int) -> float:
        i, var = self.sources[k]
        s = self.slaves[i]
        y = self._call(s, f"fmi2GetReal({var.name})", s.time, s.fmu.getReal, [var.vr])[0]
        self._finite(s, var, y, s.time)
        return y

    def _read_sources(self, ks: list[int] | None = None) -> dict[int, float]:
        ks = range(len(self.sources)) if ks is None else ks
        return {k: self._read_source(k) for k in ks}

    def _set_inputs(self, i: int, values: dict[int, float], slopes: dict[int, float] | None) -> None:
        """Set the connected inputs of instance i (connection index -> value), and their
        first-order derivatives when `slopes` is given and the FMU can interpolate inputs."""
        s = self.slaves[i]
        cs = self.inputs_of[i]
        if not cs:
            return
        vrs = [self.sc.connections[c].dst_var.vr for c in cs]
        self._call(s, "fmi2SetReal(inputs)", s.time, s.fmu.setReal, vrs, [values[c] for c in cs])
        if slopes is not None and s.spec.can_interpolate:
            self._call(s, "fmi2SetRealInputDerivatives", s.time, s.fmu.setRealInputDerivatives,
                       vrs, [1] * len(vrs), [slopes[c] for c in cs])

    def _input_value(self, c: int, y: dict[int, float]) -> float:
        conn = self.sc.connections[c]
        return conn.gain * y[self.conn_source[c]] + conn.offset

    def _foh_slopes(self, cs: list[int], u: dict[int, float], h: float) -> dict[int, float] | None:
        if self.sc.extrapolation != "foh":
            return None
        slopes = {}
        for c in cs:
            prev = self.u_prev[c]
            slopes[c] = 0.0 if prev is None else (u[c] - prev) / h
        return slopes

    def _do_step(self, i: int, t: float, h: float) -> None:
        s = self.slaves[i]
        self._call(s, "fmi2DoStep", t, s.fmu.doStep, t, h)
        s.time = t + h

    # ---- the run ----------------------------------------------------------------------------

    def initialize(self) -> None:
        """Contract steps 1-2: instantiate, setup, start values, enter initialisation mode (in
        declaration order); propagate connected inputs in Gauss-Seidel order; exit
        initialisation mode (declaration order)."""
        sc = self.sc
        for spec in sc.instances:
            s = _Slave(spec, self.logger)
            self.slaves.append(s)
            try:
                s.fmu.instantiate(callbacks=self.logger.callbacks)
            except Exception as e:  # noqa: BLE001 - fmpy raises a plain Exception
                raise SimulationError(f"{sc.file}: instance '{spec.name}': {e}{self.logger.last(spec.name)}") from None
            s.instantiated = True
            s.time = sc.start
            self._call(s, "fmi2SetupExperiment", sc.start, s.fmu.setupExperiment, None, sc.start, None)
            for var, value in spec.starts:
                setter = {"Real": s.fmu.setReal, "Integer": s.fmu.setInteger,
                          "Enumeration": s.fmu.setInteger, "Boolean": s.fmu.setBoolean,
                          "String": s.fmu.setString}[var.type]
                self._call(s, f"setting start value of {var.name}", sc.start, setter, [var.vr], [value])
            self._call(s, "fmi2EnterInitializationMode", sc.start, s.fmu.enterInitializationMode)
        for i in sc.order:
            cs = self.inputs_of[i]
            y = self._read_sources(sorted({self.conn_source[c] for c in cs}))
            self._set_inputs(i, {c: self._input_value(c, y) for c in cs}, None)
        for s in self.slaves:
            self._call(s, "fmi2ExitInitializationMode", sc.start, s.fmu.exitInitializationMode)
        # The inputs' values at the start: where a Gauss-Seidel + foh step 0 interpolates from.
        y0 = self._read_sources()
        self.u_start = {c: self._input_value(c, y0) for c in range(len(sc.connections))}

    def step_jacobi(self, t: float, h: float) -> None:
        y = self._read_sources()
        u = {c: self._input_value(c, y) for c in range(len(self.sc.connections))}
        for i in range(len(self.slaves)):
            cs = self.inputs_of[i]
            self._set_inputs(i, u, self._foh_slopes(cs, u, h))
        for c, v in u.items():
            self.u_prev[c] = v
        for i in range(len(self.slaves)):
            self._do_step(i, t, h)

    def step_gauss_seidel(self, t: float, h: float) -> None:
        pos = {inst: k for k, inst in enumerate(self.sc.order)}
        foh = self.sc.extrapolation == "foh"
        for i in self.sc.order:
            cs = self.inputs_of[i]
            y = self._read_sources(sorted({self.conn_source[c] for c in cs}))
            u = {c: self._input_value(c, y) for c in cs}
            # foh: an input whose source is already stepped (it holds its t_{k+1} value) runs
            # from u(t_k) to u(t_{k+1}) where the FMU interpolates inputs (contract step 4).
            stepped = [c for c in cs if pos[self.sc.connections[c].src] < pos[i]]
            if foh and stepped and self.slaves[i].spec.can_interpolate:
                start = dict(u)
                slopes = self._foh_slopes(cs, u, h)
                for c in stepped:
                    u0 = self.u_start[c] if self.u_prev[c] is None else self.u_prev[c]
                    start[c] = u0
                    slopes[c] = (u[c] - u0) / h
                self._set_inputs(i, start, slopes)
            else:
                self._set_inputs(i, u, self._foh_slopes(cs, u, h))
            for c in cs:
                self.u_prev[c] = u[c]
            self._do_step(i, t, h)

    def step_iterative(self, t: float, h: float) -> None:
        """Contract step 6: Jacobi sweeps with rollback until the connected outputs settle."""
        sc = self.sc
        states = [self._call(s, "fmi2GetFMUstate", t, s.fmu.getFMUstate) for s in self.slaves]
        try:
            y0 = self._read_sources()
            u0 = {c: self._input_value(c, y0) for c in range(len(sc.connections))}
            for i in range(len(self.slaves)):
                self._set_inputs(i, u0, self._foh_slopes(self.inputs_of[i], u0, h))
            for c, v in u0.items():
                self.u_prev[c] = v
            for i in range(len(self.slaves)):
                self._do_step(i, t, h)
            y = self._read_sources()
            sweep = 1
            while True:
                if sweep >= sc.iterations:
                    self.unconverged_steps += 1
                    break
                for i, s in enumerate(self.slaves):
                    self._call(s, "fmi2SetFMUstate", t, s.fmu.setFMUstate, states[i])
                    s.time = t
                latest = {c: self._input_value(c, y) for c in range(len(sc.connections))}
                for i, s in enumerate(self.slaves):
                    cs = self.inputs_of[i]
                    if not cs:
                        continue
                    if s.spec.can_interpolate:
                        self._set_inputs(i, u0, {c: (latest[c] - u0[c]) / h for c in cs})
                    else:
                        self._set_inputs(i, latest, None)
                for i in range(len(self.slaves)):
                    self._do_step(i, t, h)
                sweep += 1
                y_new = self._read_sources()
                converged = all(
                    abs(y_new[k] - y[k]) <= sc.tolerance * (1.0 + abs(y_new[k])) for k in y_new
                )
                y = y_new
                if converged:
                    break
        finally:
            for s, st in zip(self.slaves, states):
                try:
                    s.fmu.freeFMUstate(st)
                except Exception:  # noqa: BLE001
                    pass

    def record(self, writer, t: float) -> None:
        row = [repr(float(t))]
        by_inst: dict[int, list[int]] = {}
        for k, (i, _v) in enumerate(self.sc.recorded):
            by_inst.setdefault(i, []).append(k)
        values = [0.0] * len(self.sc.recorded)
        for i, ks in by_inst.items():
            s = self.slaves[i]
            vars_ = [self.sc.recorded[k][1] for k in ks]
            vals = self._call(s, "reading recorded variables", t, s.get, vars_)
            for k, v, x in zip(ks, vars_, vals):
                if v.causality == "output":
                    self._finite(s, v, x, t)
                values[k] = x
        row += [repr(x) for x in values]
        writer.writerow(row)

    def run(self, out_path: pathlib.Path) -> int:
        """Run the scenario, streaming the CSV to out_path. Returns the number of steps whose
        iterative coupling hit the iteration cap (0 without iterations)."""
        sc = self.sc
        out_path.parent.mkdir(parents=True, exist_ok=True)
        n = sc.steps
        h = sc.step
        with open(out_path, "w", newline="") as f:
            writer = csv.writer(f, lineterminator="\n")
            writer.writerow(sc.header())
            try:
                self.initialize()
                self.record(writer, sc.start)
                if sc.iterations > 1:
                    step = self.step_iterative
                elif sc.algorithm == "jacobi":
                    step = self.step_jacobi
                else:
                    step = self.step_gauss_seidel
                for k in range(n):
                    t = sc.start + k * h
                    step(t, h)
                    if (k + 1) % sc.every == 0 or k + 1 == n:
                        self.record(writer, sc.start + (k + 1) * h)
            finally:
                f.flush()
                for s in self.slaves:
                    s.free()
                self.slaves = []
        return self.unconverged_steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", type=pathlib.Path, help="scenario TOML file")
    ap.add_argument("--out", type=pathlib.Path, default=None,
                    help="CSV to write (default: the scenario's [output] file)")
    ap.add_argument("--verbose", action="store_true", help="print every FMU log message")
    args = ap.parse_args(argv)
    try:
        sc = load_scenario(args.scenario)
        out = args.out or sc.output_file
        if out is None:
            raise ScenarioError(f"{args.scenario}: no --out given and no [output] file in the scenario")
        unconverged = Master(sc, verbose=args.verbose).run(out)
    except (ScenarioError, SimulationError) as e:
        print(f"pymaster: error: {e}", file=sys.stderr)
        return 1
    msg = f"pymaster: wrote {out} ({sc.steps} steps, {sc.algorithm}, {sc.extrapolation}"
    if sc.iterations > 1:
        msg += f", iterations <= {sc.iterations}, {unconverged} step(s) not converged"
    print(msg + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main())
