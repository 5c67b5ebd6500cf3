"""The dual-iiwa14 task as an SSP 1.0 system: the controller FMU and the plant FMU "MultiArmPlant"
connected by name, and runners for three co-simulation masters.

    from tandem_sim import ssp
    path = ssp.build()                                   # build/ssp/MultiArm.ssp, the carry task
    runs = {m: ssp.RUNNERS[m](path, stop_time=3.0) for m in ssp.RUNNERS}   # fmpy, libcosim, ecos
    runs["ecos"].vector("plant", "object.position")      # (3000 x 3), at t_1 .. t_n

    # or by hand: any start values, any stop time
    system = ssp.multiarm_system(stop_time=3.0, controller_params=ssp.carry_parameters())
    path = ssp.write_ssp(system, "build/ssp/MultiArm.ssp")

From the shell: `PYTHONPATH=python .venv/bin/python -m tandem_sim.ssp --run fmpy --run libcosim --run ecos`.

`build/ssp/MultiArm.ssp` is a zip holding `SystemStructure.ssd` and the two FMUs under
`resources/`. Every controller output `armK.tau[i]` drives the plant input of the same name and
every plant measurement (`armK.q`, `armK.dq`, `armK.ft.force`, `armK.ft.torque`) the controller
input of the same name. The controller's built-in waypoint trajectory is switched on by a
ParameterBinding (`trajectory.use_builtin = true`), together with the few other start values
listed in `controller_parameters`. Further output connectors are declared, unconnected, so that
the masters that only record connectors (fmpy) report the object pose and the contact force.

One file for three masters (what each one accepts, found by reading their sources and running them):

- The XML uses the literal prefixes `ssd:`, `ssc:`, `ssv:` (libcosim reads it with Boost's
  property tree, Ecos with pugixml: neither resolves namespaces) and validates against the SSP 1.0
  schemas fmpy ships (fmpy validates).
- Every connector carries its type (`<ssc:Real/>`, ...): libcosim rejects a connector without one,
  Ecos connects only connectors of equal declared type. Units are declared in `ssd:Units` with
  their SI exponents and named on the Real connectors; no master converts units (libcosim and Ecos
  ignore them, fmpy only parses them), so connected variables have identical units by construction.
- Parameters are one inline `ssv:ParameterSet` per component (a `ssd:ParameterValues` child of the
  component's `ssd:ParameterBinding`, names relative to the component), named "initialValues":
  libcosim applies a component's first set by default; Ecos applies only a set named in
  `init(parameter_set=...)`, after fmi2EnterInitializationMode; fmpy's `simulate_ssp` parses the
  bindings but does not apply them: it takes a `parameter_set` argument with names prefixed by the
  component (`controller.trajectory.use_builtin`), applied before fmi2EnterInitializationMode, and
  it sets a Boolean to `value != 0.0`, so the string "false" would become true; `run_fmpy` passes
  the bindings as typed values.
- The step size: libcosim reads `osp:FixedStepAlgorithm baseStepSize` from the DefaultExperiment
  annotation (or the integer-nanosecond step given to `from_ssp_file`, which the runner passes);
  Ecos and fmpy take it as an argument.
- Stepping: all three are Jacobi masters (every FMU steps from the values of the last communication
  point, then values are exchanged), so with the same FMUs and the same step they compute the same
  numbers: fmpy and Ecos bit for bit, libcosim within ~1e-9 N.m of torque (it keeps time in integer
  nanoseconds and passes t_{k+1} - t_k in seconds, a few ulps off 1 ms). One difference at the
  start: libcosim and Ecos propagate the plant's initial outputs to the controller in
  initialization mode, fmpy's `simulate_ssp` sets every connector to 0.0 before the first step, so
  the controller's first tick sees q = 0 (the arms straight up) and starts its references from
  that pose: with the shipped trajectory the box ended 0.39 m low after 2 s. `run_fmpy` therefore propagates the initial outputs through a hook
  around fmpy's `instantiate_fmu` (the stepping stays simulate_ssp's); `run_fmpy(initial_outputs=
  False)` is simulate_ssp verbatim, and `run_ecos(first_inputs_zero=True)` reproduces its start.
- Recording: libcosim's observer reports an input at t_k as the value used during the step that
  ends at t_k, fmpy and Ecos as the value passed on for the next step (one step apart by
  construction); outputs are reported alike by all three.
- Contact: the default task (`build(trajectory="carry")`) stays clear of the plate. The controller's
  shipped waypoints (`trajectory="config"`) push the box 2 cm into it. Until the configuration's
  alpha_eps was raised from 1.5 to 30 (docs/contact_stability.md) MultiArmPlant's penalty contact
  chattered there (contact force 0 to ~300 N around 22 N) and the masters drifted apart in
  contact; now the contact force is steady (23.06 N over the hold under all three masters, eq. 22
  in series with the plate 23.08 N).
"""

from __future__ import annotations

import math
import re
import time as _time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence
from xml.sax.saxutils import quoteattr

import numpy as np

from . import paths

FMU_DIR = paths.BUILD_DIR / "fmus"
SSP_DIR = paths.BUILD_DIR / "ssp"
SSP_PATH = SSP_DIR / "MultiArm.ssp"
STEP = 1e-3  # s, the communication step of every master
PARAMETER_SET = "initialValues"

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "https://opensimulationplatform.com/SSP/OSPAnnotations",
}

# SI exponents (kg, m, s, rad) of the FMU units that appear on connectors
UNITS = {
    "1": {},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "N": {"kg": 1, "m": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
}


@dataclass
class Connector:
    """One connector: an FMU variable by its exact name, `kind` input or output, `type` Real,
    Integer or Boolean, `unit` the FMU's unit (Real only)."""

    name: str
    kind: str
    type: str = "Real"
    unit: str | None = None


@dataclass
class Component:
    """One FMU in the system: `name` (the instance name), the FMU file, its connectors and the
    start values its ParameterBinding sets (names relative to the component)."""

    name: str
    fmu: Path
    connectors: list[Connector] = field(default_factory=list)
    parameters: dict[str, object] = field(default_factory=dict)

    def connector(self, name: str) -> Connector:
        for c in self.connectors:
            if c.name == name:
                return c
        raise KeyError(f"component {self.name!r} has no connector {name!r}")


@dataclass
class System:
    """An SSP system: components, connections (start component, start connector, end component,
    end connector) and the default experiment."""

    name: str
    components: list[Component]
    connections: list[tuple[str, str, str, str]]
    start_time: float = 0.0
    stop_time: float = 2.0
    step_size: float = STEP
    description: str = ""

    def component(self, name: str) -> Component:
        for c in self.components:
            if c.name == name:
                return c
        raise KeyError(f"system {self.name!r} has no component {name!r}")

    def observed(self) -> list[tuple[str, str]]:
        """(component, variable) of every declared connector: what the runners record."""
        return [(c.name, k.name) for c in self.components for k in c.connectors]


# ------------------------------------------------------------------------------------------------
# FMU model descriptions
# ------------------------------------------------------------------------------------------------
class FmuInterface:
    """The variables of one FMU from its modelDescription.xml: name -> (causality, type, unit,
    start), and base names (`arm1.q`) expanded into element names in value-reference order."""

    def __init__(self, fmu: Path):
        from fmpy import read_model_description

        self.path = Path(fmu)
        self.md = read_model_description(str(self.path), validate=False)
        self.variables = {v.name: v for v in self.md.modelVariables}
        self._bases: dict[str, list[str]] = {}
        for v in sorted(self.md.modelVariables, key=lambda v: v.valueReference):
            base = re.sub(r"\[[0-9,]+\]$", "", v.name)
            if base != v.name:
                self._bases.setdefault(base, []).append(v.name)

    def expand(self, name: str) -> list[str]:
        if name in self.variables:
            return [name]
        if name in self._bases:
            return list(self._bases[name])
        raise KeyError(f"{self.path.name} has no variable {name!r}")

    def unit(self, name: str) -> str | None:
        v = self.variables[name]
        unit = getattr(v, "unit", None) or (getattr(v, "declaredType", None) and v.declaredType.unit)
        return unit or None

    def connectors(self, names: Iterable[str], kind: str) -> list[Connector]:
        out = []
        for base in names:
            for n in self.expand(base):
                v = self.variables[n]
                if kind == "input" and v.causality != "input":
                    raise ValueError(f"{self.path.name}: {n} has causality {v.causality}, not input")
                if kind == "output" and v.causality != "output":
                    raise ValueError(f"{self.path.name}: {n} has causality {v.causality}, not output")
                unit = self.unit(n) if v.type == "Real" else None
                if unit is not None and unit not in UNITS:
                    raise ValueError(f"{self.path.name}: {n} has unit {unit!r}, not in ssp.UNITS")
                out.append(Connector(n, kind, v.type, unit))
        return out

    def start(self, name: str) -> np.ndarray:
        return np.array([float(self.variables[n].start) for n in self.expand(name)])

    def parameter_values(self, values: Mapping[str, object]) -> dict[str, object]:
        """Base names with scalar or array values -> element names with typed values."""
        out: dict[str, object] = {}
        for base, value in values.items():
            names = self.expand(base)
            vals = np.atleast_1d(np.asarray(value, dtype=object)).ravel()
            if len(vals) != len(names):
                raise ValueError(f"{base}: {len(vals)} values for {len(names)} variables")
            for n, x in zip(names, vals):
                kind = self.variables[n].type
                out[n] = bool(x) if kind == "Boolean" else int(x) if kind == "Integer" else float(x)
        return out


# ------------------------------------------------------------------------------------------------
# the dual-iiwa14 system
# ------------------------------------------------------------------------------------------------
MEASUREMENTS = ("q", "dq", "ft.force", "ft.torque")
PLANT_OBSERVED = ("object.position", "object.quaternion", "object.velocity", "plate.x", "plate.contact_force")
CONTROLLER_OBSERVED = ("object.desired.position", "object.desired.quaternion", "arm1.internal.force_norm",
                       "arm2.internal.force_norm", "status")


def controller_parameters(plant: FmuInterface, controller: FmuInterface) -> dict[str, object]:
    """Start values of MultiArmImpedance bound in the SSD: the built-in trajectory on (the point of
    the binding), and the start pose of that trajectory and the null-space posture given explicitly
    (the plant's initial object pose and joint angles) rather than latched from the first
    measurement, so that they are the same whatever a master delivers at the first step."""
    params: dict[str, object] = {"trajectory.use_builtin": True}
    if "trajectory.start_measured" in controller.variables:
        params["trajectory.start_measured"] = False
        params["trajectory.start.xyz"] = plant.start("object.xyz0")
        params["trajectory.start.rpy"] = plant.start("object.rpy0")
    arms = sorted({int(m.group(1)) for n in plant.variables if (m := re.match(r"arm(\d+)\.q0\[", n))})
    for k in arms:
        if f"arm{k}.posture_from_initial" in controller.variables:
            params[f"arm{k}.posture_from_initial"] = False
            params[f"arm{k}.posture"] = plant.start(f"arm{k}.q0")
    return params


# A carry that stays clear of the plate: from the start pose, 8 cm up, 5 cm back (-y) and 0.3 rad
# about the world z axis in 1.5 s (quintic), then held. Offsets relative to the start pose.
CARRY = ((0.0, -0.05, 0.08), (0.0, 0.0, 0.3), 1.5)
CARRY_START_TIME = 0.5  # s


def carry_parameters(goal=CARRY, start_time: float = CARRY_START_TIME, slots: int = 4) -> dict[str, object]:
    """Controller start values of a point-to-point built-in trajectory: `goal` = (xyz offset,
    rpy offset, duration) from the start pose (relative waypoints), the remaining waypoint slots
    holding the goal."""
    xyz, rpy, duration = goal
    params: dict[str, object] = {"trajectory.relative": True, "trajectory.start_time": float(start_time)}
    for i in range(1, slots + 1):
        params[f"trajectory.waypoint{i}.xyz"] = [float(v) for v in xyz]
        params[f"trajectory.waypoint{i}.rpy"] = [float(v) for v in rpy]
        params[f"trajectory.waypoint{i}.duration"] = float(duration if i == 1 else 0.5)
    return params


def multiarm_system(fmu_dir: Path = FMU_DIR, controller: str = "MultiArmImpedance",
                    stop_time: float | None = None, controller_params: Mapping[str, object] | None = None,
                    plant_params: Mapping[str, object] | None = None, plant: str = "MultiArmPlant") -> System:
    """The controller FMU and MultiArmPlant connected by name (see the module docstring).

    `controller = "GravityPD"` builds the stand-in used before MultiArmImpedance existed: one
    GravityPD FMU per arm (components `arm1_ctrl`, `arm2_ctrl`) holding the plant's initial joint
    angles (bound to its `q_d` inputs). `controller_params` / `plant_params` add start values
    (base names, arrays allowed) to the bindings.
    """
    fmu_dir, plant_name = Path(fmu_dir), plant
    plant_fmu = FmuInterface(fmu_dir / f"{plant_name}.fmu")
    arms = sorted({int(m.group(1)) for n in plant_fmu.variables if (m := re.match(r"arm(\d+)\.tau\[", n))})
    plant_inputs = [f"arm{k}.tau" for k in arms]
    plant_outputs = [f"arm{k}.{s}" for k in arms for s in MEASUREMENTS]
    plant = Component("plant", plant_fmu.path,
                      plant_fmu.connectors(plant_inputs, "input")
                      + plant_fmu.connectors(plant_outputs + [n for n in PLANT_OBSERVED if n in plant_fmu._bases or n in plant_fmu.variables], "output"),
                      plant_fmu.parameter_values(plant_params or {}))
    components = [plant]
    connections: list[tuple[str, str, str, str]] = []
    if controller == "GravityPD":
        pd = FmuInterface(fmu_dir / "GravityPD.fmu")
        for k in arms:
            name = f"arm{k}_ctrl"
            params = {"q_d": plant_fmu.start(f"arm{k}.q0"), **(controller_params or {})}
            components.append(Component(name, pd.path,
                                        pd.connectors(["q", "dq"], "input") + pd.connectors(["tau", "error_norm"], "output"),
                                        pd.parameter_values(params)))
            for n in pd.expand("q") + pd.expand("dq"):
                connections.append(("plant", f"arm{k}.{n}", name, n))
            for n in pd.expand("tau"):
                connections.append((name, n, "plant", f"arm{k}.{n}"))
        stop = 2.0 if stop_time is None else stop_time
        description = "Stand-in: one GravityPD per iiwa14 holding the initial posture, on MultiArmPlant"
    else:
        ctrl = FmuInterface(fmu_dir / f"{controller}.fmu")
        inputs = [f"arm{k}.{s}" for k in arms for s in MEASUREMENTS]
        outputs = [f"arm{k}.tau" for k in arms]
        observed = [n for n in CONTROLLER_OBSERVED if n in ctrl.variables or n in ctrl._bases]
        params = {**controller_parameters(plant_fmu, ctrl), **(controller_params or {})}
        components.append(Component("controller", ctrl.path,
                                    ctrl.connectors(inputs, "input") + ctrl.connectors(outputs + observed, "output"),
                                    ctrl.parameter_values(params)))
        for base in inputs:
            for n in ctrl.expand(base):
                connections.append(("plant", n, "controller", n))
        for base in outputs:
            for n in ctrl.expand(base):
                connections.append(("controller", n, "plant", n))
        de = ctrl.md.defaultExperiment
        stop = stop_time if stop_time is not None else float(de.stopTime) if de and de.stopTime else 8.0
        description = f"{controller} (cooperative impedance control) on {plant_name} ({len(arms)} arms, object"
        description += ", plate)" if any(n.startswith("plate.") for n in plant_fmu.variables) else ")"
    _check_connections(components, connections)
    return System("MultiArm", components, connections, 0.0, float(stop), STEP, description)


def _check_connections(components: Sequence[Component], connections: Sequence[tuple[str, str, str, str]]):
    by_name = {c.name: c for c in components}
    ends = set()
    for a, ac, b, bc in connections:
        src, dst = by_name[a].connector(ac), by_name[b].connector(bc)
        if (src.kind, dst.kind) != ("output", "input"):
            raise ValueError(f"{a}.{ac} -> {b}.{bc}: must connect an output to an input")
        if (src.type, src.unit) != (dst.type, dst.unit):
            raise ValueError(f"{a}.{ac} ({src.type}, {src.unit}) -> {b}.{bc} ({dst.type}, {dst.unit}): "
                             "type or unit differ")
        if (b, bc) in ends:
            raise ValueError(f"{b}.{bc} is connected twice")
        ends.add((b, bc))
    for c in components:
        for k in c.connectors:
            if k.kind == "input" and (c.name, k.name) not in ends:
                # fmpy's simulate_ssp reads an unconnected input connector as a connection from
                # whatever it resolved last: every declared input must be connected
                raise ValueError(f"input connector {c.name}.{k.name} is not connected")


# ------------------------------------------------------------------------------------------------
# writing the SSD and the SSP
# ------------------------------------------------------------------------------------------------
def _value_xml(value) -> str:
    if isinstance(value, bool):
        return f'<ssv:Boolean value="{"true" if value else "false"}"/>'
    if isinstance(value, int):
        return f'<ssv:Integer value="{value}"/>'
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"parameter value {value!r} is not finite")
    return f'<ssv:Real value="{x!r}"/>'


def ssd_xml(system: System, source: Callable[[Component], str] = lambda c: f"resources/{c.fmu.name}") -> str:
    """SystemStructure.ssd of `system` (SSP 1.0)."""
    q = quoteattr
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{NS["ssd"]}" xmlns:ssc="{NS["ssc"]}" '
             f'xmlns:ssv="{NS["ssv"]}" xmlns:osp="{NS["osp"]}" version="1.0" name={q(system.name)} '
             f'generationTool="tandem_sim.ssp">',
             f'  <ssd:System name={q(system.name)} description={q(system.description)}>',
             '    <ssd:Elements>']
    for c in system.components:
        lines.append(f'      <ssd:Component name={q(c.name)} type="application/x-fmu-sharedlibrary" source={q(source(c))}>')
        lines.append('        <ssd:Connectors>')
        for k in c.connectors:
            unit = f" unit={q(k.unit)}" if k.unit is not None else ""
            lines.append(f'          <ssd:Connector name={q(k.name)} kind="{k.kind}"><ssc:{k.type}{unit}/></ssd:Connector>')
        lines.append('        </ssd:Connectors>')
        if c.parameters:
            lines += ['        <ssd:ParameterBindings>',
                      '          <ssd:ParameterBinding>',
                      '            <ssd:ParameterValues>',
                      f'              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">',
                      '                <ssv:Parameters>']
            for name, value in c.parameters.items():
                lines.append(f'                  <ssv:Parameter name={q(name)}>{_value_xml(value)}</ssv:Parameter>')
            lines += ['                </ssv:Parameters>',
                      '              </ssv:ParameterSet>',
                      '            </ssd:ParameterValues>',
                      '          </ssd:ParameterBinding>',
                      '        </ssd:ParameterBindings>']
        lines.append('      </ssd:Component>')
    lines.append('    </ssd:Elements>')
    lines.append('    <ssd:Connections>')
    for a, ac, b, bc in system.connections:
        lines.append(f'      <ssd:Connection startElement={q(a)} startConnector={q(ac)} endElement={q(b)} endConnector={q(bc)}/>')
    lines.append('    </ssd:Connections>')
    lines.append('  </ssd:System>')
    used = sorted({k.unit for c in system.components for k in c.connectors if k.unit is not None})
    if used:
        lines.append('  <ssd:Units>')
        for u in used:
            exps = "".join(f' {dim}="{e}"' for dim, e in UNITS[u].items())
            lines.append(f'    <ssc:Unit name={q(u)}><ssc:BaseUnit{exps}/></ssc:Unit>')
        lines.append('  </ssd:Units>')
    lines += [f'  <ssd:DefaultExperiment startTime="{system.start_time!r}" stopTime="{system.stop_time!r}">',
              '    <ssd:Annotations>',
              '      <ssc:Annotation type="com.opensimulationplatform">',
              f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{system.step_size!r}"/></osp:Algorithm>',
              '      </ssc:Annotation>',
              '    </ssd:Annotations>',
              '  </ssd:DefaultExperiment>',
              '</ssd:SystemStructureDescription>', '']
    return "\n".join(lines)


def write_ssp(system: System, path: Path = SSP_PATH) -> Path:
    """Writes the SSP archive (SystemStructure.ssd + resources/<fmu>) and returns its path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".ssp.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_xml(system))
        for fmu in sorted({c.fmu for c in system.components}):
            z.write(fmu, f"resources/{fmu.name}")
    tmp.replace(path)
    return path


def read_system(path: Path) -> dict:
    """What the SSD of an SSP says, read back with fmpy's parser (which validates it against the
    SSP 1.0 schemas): components with their connectors and bound parameters, connections."""
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(path))
    comps = {}
    for e in ssd.system.elements:
        params = {}
        for b in e.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    params[p.name] = (p.type, p.value)
        comps[e.name] = {"source": e.source, "connectors": [(c.name, c.kind) for c in e.connectors],
                         "parameters": params}
    conns = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]
    return {"name": ssd.name, "components": comps, "connections": conns,
            "units": {u.name: u for u in ssd.units}}


# ------------------------------------------------------------------------------------------------
# the three masters
# ------------------------------------------------------------------------------------------------
@dataclass
class Run:
    """A master's recording: `time` (n) the communication points t_1..t_n after each step, and
    `values[(component, variable)]` (n) every declared connector at those points."""

    master: str
    time: np.ndarray
    values: dict[tuple[str, str], np.ndarray]
    wall_time: float

    def __getitem__(self, key: tuple[str, str]) -> np.ndarray:
        return self.values[key]

    def vector(self, component: str, base: str) -> np.ndarray:
        """(n x m) of the elements base[1..m] (or (n,) for a scalar name)."""
        if (component, base) in self.values:
            return self.values[(component, base)]
        cols, i = [], 1
        while (component, f"{base}[{i}]") in self.values:
            cols.append(self.values[(component, f"{base}[{i}]")])
            i += 1
        if not cols:
            raise KeyError(f"{component}.{base} was not recorded")
        return np.stack(cols, axis=1)


def _steps(stop_time: float, step: float) -> int:
    n = int(round(stop_time / step))
    if n < 1 or abs(n * step - stop_time) > 1e-9 * max(1.0, stop_time):
        raise ValueError(f"stop_time = {stop_time} s must be a positive multiple of the step {step} s")
    return n


def _bindings(path: Path) -> dict[str, dict[str, object]]:
    """component -> {variable: typed value} of the ParameterBindings in the SSD."""
    out: dict[str, dict[str, object]] = {}
    for name, comp in read_system(path)["components"].items():
        vals = {}
        for var, (kind, text) in comp["parameters"].items():
            if kind == "Boolean":
                vals[var] = text.strip().lower() in ("true", "1")
            elif kind == "Integer":
                vals[var] = int(text)
            else:
                vals[var] = float(text)
        out[name] = vals
    return out


def run_fmpy(path: Path = SSP_PATH, stop_time: float = 2.0, step: float = STEP, initial_outputs: bool = True) -> Run:
    """fmpy's `fmpy.ssp.simulate_ssp`, with the SSD's parameter bindings passed as its
    `parameter_set` (simulate_ssp does not read them itself).

    simulate_ssp (fmpy 0.3.32) starts every connector at 0.0 and moves values along the connections
    only after each step, so at the first step every input is 0.0 whatever the FMUs' initial
    outputs; the controller then latches its impedance states at the arms-straight-up pose that
    q = 0 describes and the system never recovers. With `initial_outputs` (the default) the run
    keeps simulate_ssp's loop but does what libcosim and Ecos do at initialisation: once every
    FMU has left initialisation mode, each output connector takes the FMU's output and each
    connected input the value of its source (a hook around fmpy's `instantiate_fmu`, which
    simulate_ssp calls for each component). Since MultiArmImpedance calculates its outputs at
    initialization, the hook also sets, before each FMU enters initialization mode, the inputs
    whose source FMU is already initialised (fmpy initialises them in SSD order, the plant first),
    so the controller's torques at t0 are those for the plant's initial state rather than for
    q = 0. `initial_outputs=False` is simulate_ssp verbatim."""
    from fmpy.ssp import simulation as fmpy_sim
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, get_connections

    n = _steps(stop_time, step)
    pset = ParameterSet(name=PARAMETER_SET)
    for comp, vals in _bindings(path).items():
        for var, value in vals.items():
            pset.parameters.append(Parameter(name=f"{comp}.{var}", value=value))
    original = fmpy_sim.instantiate_fmu
    propagated = []

    def instantiate_and_propagate(component, *args, **kwargs):
        original(component, *args, **kwargs)
        for connector in component.connectors:
            if connector.kind == "output":
                connector.value = fmpy_sim.get_value(component, connector.name)
        system = component.parent
        if all(getattr(c, "fmu", None) is not None for c in find_components(system)):
            for start, end in get_connections(system):
                end.value = start.value
            propagated.append(len(get_connections(system)))

    original_set = fmpy_sim.set_parameters

    def set_parameters_and_inputs(component, parameter_set):
        # before fmi2EnterInitializationMode: connected inputs whose source FMU is initialised
        # already take its outputs (the plant comes first in the SSD), so outputs calculated at
        # initialization (the controller's torques at t0) are computed from the right inputs
        original_set(component, parameter_set)
        for start, end in get_connections(component.parent):
            if end.parent is component and getattr(start.parent, "fmu", None) is not None:
                fmpy_sim.set_value(component, end.name, fmpy_sim.get_value(start.parent, start.name))

    t0 = _time.perf_counter()
    if initial_outputs:
        fmpy_sim.instantiate_fmu = instantiate_and_propagate
        fmpy_sim.set_parameters = set_parameters_and_inputs
    try:
        # fmpy accumulates time += step and stops at time >= stop_time: half a step short of the end
        # gives exactly n steps whatever the rounding
        result = fmpy_sim.simulate_ssp(str(path), start_time=0.0, stop_time=(n - 0.5) * step, step_size=step,
                                       parameter_set=pset)
    finally:
        fmpy_sim.instantiate_fmu = original
        fmpy_sim.set_parameters = original_set
    wall = _time.perf_counter() - t0
    if initial_outputs and not propagated:
        raise RuntimeError("fmpy: the initial outputs were not propagated (simulate_ssp changed?)")
    if len(result) != n:
        raise RuntimeError(f"fmpy made {len(result)} steps, expected {n}")
    system = read_system(path)
    values = {}
    for comp, spec in system["components"].items():
        for name, _ in spec["connectors"]:
            col = f"{system['name']}.{comp}.{name}" if f"{system['name']}.{comp}.{name}" in result.dtype.names else f"{comp}.{name}"
            values[(comp, name)] = np.asarray(result[col], dtype=float)
    return Run("fmpy" if initial_outputs else "fmpy-verbatim", np.arange(1, n + 1) * step, values, wall)


def run_libcosim(path: Path = SSP_PATH, stop_time: float = 2.0, step_ns: int = 1_000_000) -> Run:
    """OSP libcosim: `CosimExecution.from_ssp_file(path, step_ns)` (integer-nanosecond steps), one
    `step()` per communication step, values read through a last-value observer."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    n = _steps(stop_time, step_ns * 1e-9)
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(path), step_size=int(step_ns))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    system = read_system(path)
    plan = []  # (component, slave index, [(name, vr, type)])
    for comp, spec in system["components"].items():
        index = execution.slave_index_from_instance_name(comp)
        variables = {v.name.decode(): (v.reference, v.type) for v in execution.slave_variables(index)}
        plan.append((comp, index, [(name, *variables[name]) for name, _ in spec["connectors"]]))
    out = {(comp, name): np.empty(n) for comp, _, vars_ in plan for name, _, _ in vars_}
    # per slave and type: (getter, references, destination arrays); CosimVariableType REAL 0, INTEGER 1, BOOLEAN 3
    getters = {0: observer.last_real_values, 1: observer.last_integer_values, 3: observer.last_boolean_values}
    reads = []
    for comp, index, vars_ in plan:
        for ty, get in getters.items():
            sel = [(name, vr) for name, vr, t in vars_ if t == ty]
            if sel:
                reads.append((get, index, [vr for _, vr in sel], [out[(comp, name)] for name, _ in sel]))
    t0 = _time.perf_counter()
    for k in range(n):
        if not execution.step():
            raise RuntimeError(f"libcosim step {k} failed at t = {k * step_ns * 1e-9} s")
        for get, index, vrs, dests in reads:
            for dest, x in zip(dests, get(index, vrs)):
                dest[k] = x
    wall = _time.perf_counter() - t0
    now = execution.status().current_time
    if now != n * step_ns:
        raise RuntimeError(f"libcosim ended at {now} ns, expected {n * step_ns} ns")
    del execution
    return Run("libcosim", np.arange(1, n + 1) * step_ns * 1e-9, out, wall)


def run_ecos(path: Path = SSP_PATH, stop_time: float = 2.0, step: float = STEP, first_inputs_zero: bool = False) -> Run:
    """Ecos: `EcosSimulation(step, ssp_path=...)`, initialised with the SSD's parameter set by name
    (`init(parameter_set="initialValues")`), one `step()` per communication step.

    `first_inputs_zero` sets every connected input to 0.0 before the first step, as fmpy's
    `simulate_ssp` does (Ecos has propagated the initial outputs by then)."""
    from ecospy import EcosSimulation

    n = _steps(stop_time, step)
    system = read_system(path)
    kinds = {}
    for comp, spec in system["components"].items():
        fmu = FmuInterface(_resource(path, comp, spec["source"]))
        for name, _ in spec["connectors"]:
            kinds[(comp, name)] = fmu.variables[name].type
    out = {key: np.empty(n) for key in kinds}
    t0 = _time.perf_counter()
    with EcosSimulation(step_size=step, ssp_path=str(path)) as sim:
        if not sim.init(parameter_set=PARAMETER_SET):
            raise RuntimeError("Ecos init failed")
        if first_inputs_zero:
            for _, _, b, bc in system["connections"]:
                if kinds[(b, bc)] == "Real":
                    sim.set_real(f"{b}::{bc}", 0.0)
        getters = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
        ids = [(key, f"{key[0]}::{key[1]}", getters[kind]) for key, kind in kinds.items()]
        for k in range(n):
            sim.step()
            for key, ident, get in ids:
                out[key][k] = get(ident)
        end = sim.get_time()
        sim.terminate()
    wall = _time.perf_counter() - t0
    if abs(end - n * step) > 1e-9:
        raise RuntimeError(f"Ecos ended at {end} s, expected {n * step} s")
    return Run("ecos", np.arange(1, n + 1) * step, out, wall)


_RESOURCE_CACHE: dict[tuple[str, str], Path] = {}


def _resource(path: Path, component: str, source: str) -> Path:
    """A copy of one FMU of the SSP on disk (to read its model description)."""
    key = (str(Path(path).resolve()), source)
    if key not in _RESOURCE_CACHE or not _RESOURCE_CACHE[key].is_file():
        import tempfile

        tmp = Path(tempfile.mkdtemp(prefix="tandem_ssp_"))
        with zipfile.ZipFile(path) as z:
            z.extract(source, tmp)
        _RESOURCE_CACHE[key] = tmp / source
    return _RESOURCE_CACHE[key]


RUNNERS: dict[str, Callable[..., Run]] = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


TRAJECTORIES = ("carry", "config")


def build(fmu_dir: Path = FMU_DIR, out: Path = SSP_PATH, controller: str = "MultiArmImpedance",
          stop_time: float | None = None, trajectory: str = "carry") -> Path:
    """Writes build/ssp/MultiArm.ssp (or `out`) from the FMUs in `fmu_dir`. `trajectory`: "carry"
    (CARRY, clear of the plate; stopTime 3 s unless given) or "config" (the controller's shipped
    waypoints, which push the box into the plate; stopTime from the FMU's default experiment)."""
    if trajectory not in TRAJECTORIES:
        raise ValueError(f"trajectory {trajectory!r}: expected one of {TRAJECTORIES}")
    params = carry_parameters() if trajectory == "carry" and controller != "GravityPD" else None
    if params is not None and stop_time is None:
        stop_time = 3.0
    return write_ssp(multiarm_system(fmu_dir, controller=controller, stop_time=stop_time, controller_params=params), out)


def main(argv: Sequence[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m tandem_sim.ssp",
                                 description="Write the SSP system of the controller and MultiArmPlant, optionally run it")
    ap.add_argument("--fmus", type=Path, default=FMU_DIR, help="folder with the FMUs (default build/fmus)")
    ap.add_argument("--out", type=Path, default=SSP_PATH, help="SSP file to write (default build/ssp/MultiArm.ssp)")
    ap.add_argument("--controller", default="MultiArmImpedance", choices=["MultiArmImpedance", "GravityPD"],
                    help="controller FMU (GravityPD: the one-per-arm stand-in)")
    ap.add_argument("--trajectory", default="carry", choices=TRAJECTORIES,
                    help="carry: point-to-point move clear of the plate (default); config: the shipped waypoints")
    ap.add_argument("--stop-time", type=float, default=None, help="DefaultExperiment stopTime (s)")
    ap.add_argument("--run", action="append", choices=sorted(RUNNERS), default=[],
                    help="also run the system under this master and print the final object pose")
    args = ap.parse_args(argv)
    path = build(args.fmus, args.out, args.controller, args.stop_time, args.trajectory)
    system = read_system(path)
    print(f"wrote {path}: {len(system['components'])} components, {len(system['connections'])} connections")
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    stop = float(root.find(f"{{{NS['ssd']}}}DefaultExperiment").get("stopTime"))
    for master in args.run:
        run = RUNNERS[master](path, stop_time=stop)
        pos = run.vector("plant", "object.position")[-1]
        quat = run.vector("plant", "object.quaternion")[-1]
        print(f"{master}: {len(run.time)} steps in {run.wall_time:.1f} s, object at {np.round(pos, 5).tolist()} m, "
              f"quaternion {np.round(quat, 5).tolist()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
