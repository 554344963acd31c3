"""Connected systems of FMUs: SSP files (SSP 1.0) and the co-simulation runner.

An SSP file is a zip with `SystemStructure.ssd` (the components, their connectors, the
connections and each component's parameter values) and the FMUs under `resources/`.
`write_ssp` writes one from a `System`; `read_ssp` reads one back (through fmpy's SSD
reader); `cosimulate` runs it.

The runner steps every FMU with fmpy's `FMU2Slave` at one fixed communication step h
(Jacobi: all FMUs step from t to t + h on the inputs they were given at t, then every
connection copies its start output to its end input). Before the first step, once every
FMU has left initialisation, the outputs at the start time are copied to the inputs the
same way, so no FMU starts from an input of 0 that another FMU's output does not have.
Results are sampled at the communication points, the start time included.

fmpy's own `fmpy.ssp.simulation.simulate_ssp` runs the same files with these gaps
(fmpy 0.3.32; docs/cosimulation.md): it does not apply the SSD's own parameter bindings
(only a parameter set passed to it), reads Boolean values "false" as true, cannot set
Enumeration items by name nor String values, starts every connector at 0.0 instead of the
initial outputs, and labels each sample with the time at the start of the step whose end
values it holds. `fmpy_parameter_set` turns a system's bindings into the parameter set it
takes (Enumerations as numbers, Booleans as 0/1), so the files run there too.
"""
import atexit
from dataclasses import dataclass, field
from functools import lru_cache
import math
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pandas as pd
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from .fmu import ChassisFMU, Run, ToolkitError, callbacks, logging_to

STEP = 1e-3  # the communication step of the systems (docs/cosimulation.md)

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
ANNOTATION = "org.chassis-fmu.cosimulation"


@lru_cache(maxsize=None)
def _fmu(path):
    """The FMU at `path`, extracted once per process."""
    return ChassisFMU(path)


def _page(fmu):
    """The variables page of an FMU of this project."""
    name = fmu.md.modelName
    return "docs/variables.md" if name == "Chassis" else f"docs/variables-{name.lower()}.md"


@dataclass
class Component:
    """One FMU of a system: its name in the system, the FMU file, and the parameter values
    it starts from ({name: value}; Enumerations by item name)."""
    name: str
    fmu: str
    parameters: dict = field(default_factory=dict)


@dataclass
class System:
    """Components, connections (start component, output, end component, input), the
    communication step and the stop time."""
    name: str
    description: str
    components: list
    connections: list
    stop_time: float
    step: float = STEP

    def component(self, name):
        for c in self.components:
            if c.name == name:
                return c
        raise ToolkitError(f"system {self.name} has no component '{name}' (it has "
                           f"{', '.join(c.name for c in self.components)})")


def _value_text(var, value):
    if var.type == "Boolean":
        return "true" if value else "false"
    if var.type == "Real":
        return repr(float(value))
    return str(value)


def write_ssp(system, path):
    """Write `system` as an SSP file at `path` (written whole, or not at all)."""
    ET.register_namespace("ssd", NS["ssd"])
    ET.register_namespace("ssc", NS["ssc"])
    ET.register_namespace("ssv", NS["ssv"])
    q = lambda ns, tag: f"{{{NS[ns]}}}{tag}"  # noqa: E731
    fmus = {c.name: _fmu(c.fmu) for c in system.components}
    root = ET.Element(q("ssd", "SystemStructureDescription"), {"version": "1.0", "name": system.name})
    sysel = ET.SubElement(root, q("ssd", "System"), {"name": system.name, "description": system.description})
    elements = ET.SubElement(sysel, q("ssd", "Elements"))
    used = {}
    for a, out, b, inp in system.connections:
        used.setdefault(a, set()).add(out)
        used.setdefault(b, set()).add(inp)
    for c in system.components:
        fmu = fmus[c.name]
        comp = ET.SubElement(elements, q("ssd", "Component"), {
            "name": c.name, "type": "application/x-fmu-sharedlibrary", "source": f"resources/{Path(c.fmu).name}"})
        conns = ET.SubElement(comp, q("ssd", "Connectors"))
        for n in sorted(used.get(c.name, ()), key=lambda n: fmu.var(n).valueReference):
            v = fmu.var(n)
            if v.causality not in ("input", "output"):
                raise ToolkitError(f"{c.name}.{n} is a {v.causality}: connections join outputs to inputs")
            con = ET.SubElement(conns, q("ssd", "Connector"), {"name": n, "kind": v.causality})
            ET.SubElement(con, q("ssc", "Integer" if v.type == "Enumeration" else v.type))
        if c.parameters:
            binding = ET.SubElement(ET.SubElement(comp, q("ssd", "ParameterBindings")), q("ssd", "ParameterBinding"))
            values = ET.SubElement(binding, q("ssd", "ParameterValues"))
            pset = ET.SubElement(values, q("ssv", "ParameterSet"), {"version": "1.0", "name": c.name})
            params = ET.SubElement(pset, q("ssv", "Parameters"))
            for name, value in c.parameters.items():
                v = fmu.var(name)
                fmu.check_value(name, value)
                p = ET.SubElement(params, q("ssv", "Parameter"), {"name": name})
                attrs = {"value": _value_text(v, value)}
                if v.type == "Real" and v.unit:
                    attrs["unit"] = v.unit
                ET.SubElement(p, q("ssv", v.type), attrs)
    connections = ET.SubElement(sysel, q("ssd", "Connections"))
    for a, out, b, inp in system.connections:
        for comp, name, kind in ((a, out, "output"), (b, inp, "input")):
            v = fmus[system.component(comp).name].var(name)
            if v.causality != kind:
                raise ToolkitError(f"connection {a}.{out} -> {b}.{inp}: {comp}.{name} is a {v.causality}, not an {kind}")
        ET.SubElement(connections, q("ssd", "Connection"),
                      {"startElement": a, "startConnector": out, "endElement": b, "endConnector": inp})
    # Units of the unit definitions the parameters name.
    units = sorted({fmus[c.name].var(n).unit for c in system.components for n in c.parameters
                    if fmus[c.name].var(n).type == "Real" and fmus[c.name].var(n).unit})
    if units:
        ud = ET.SubElement(root, q("ssd", "Units"))
        for u in units:
            unit = next(x for f in fmus.values() for x in f.md.unitDefinitions if x.name == u)
            e = ET.SubElement(ud, q("ssc", "Unit"), {"name": u})
            base = {k: getattr(unit.baseUnit, k) for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")}
            ET.SubElement(e, q("ssc", "BaseUnit"), {k: str(x) for k, x in base.items() if x})
    exp = ET.SubElement(root, q("ssd", "DefaultExperiment"), {"startTime": "0.0", "stopTime": repr(system.stop_time)})
    ann = ET.SubElement(ET.SubElement(exp, q("ssd", "Annotations")), q("ssc", "Annotation"), {"type": ANNOTATION})
    ET.SubElement(ann, "CommunicationStep", {"value": repr(system.step)})
    ET.indent(root)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ET.tostring(root, encoding="unicode", xml_declaration=True))
        for c in system.components:
            name = f"resources/{Path(c.fmu).name}"
            if name not in z.namelist():
                z.write(c.fmu, name)
    tmp.replace(path)
    return path


def read_ssp(path):
    """The `System` of an SSP file (fmpy's SSD reader; FMUs extracted to a temporary folder,
    `system.folder`, removed when the process ends)."""
    from fmpy.ssp.ssd import read_ssd
    path = Path(path)
    if not path.is_file() or not zipfile.is_zipfile(path):
        raise ToolkitError(f"{path} is not an SSP file (a zip archive with SystemStructure.ssd)")
    try:
        ssd = read_ssd(str(path))
    except Exception as e:  # fmpy raises plain exceptions for a malformed SSD
        raise ToolkitError(f"{path}: not a readable SSD: {e}") from None
    folder = Path(tempfile.mkdtemp(prefix="chassis-ssp-"))
    with zipfile.ZipFile(path) as z:
        z.extractall(folder)
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    components = []
    for c in ssd.system.elements:
        params = {}
        for b in c.parameterBindings:
            for pset in b.parameterValues:
                for p in pset.parameters:
                    params[p.name] = p.value if p.type != "Boolean" else p.value == "true"
        components.append(Component(c.name, str(folder / c.source), params))
    connections = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]
    exp = root.find("ssd:DefaultExperiment", NS)
    stop = float(exp.get("stopTime")) if exp is not None and exp.get("stopTime") else 1.0
    step = STEP
    if exp is not None:
        for a in exp.iterfind("ssd:Annotations/ssc:Annotation", NS):
            if a.get("type") == ANNOTATION and a.find("CommunicationStep") is not None:
                step = float(a.find("CommunicationStep").get("value"))
    system = System(ssd.system.name, ssd.system.description or "", components, connections, stop, step)
    system.folder = folder
    # Removed at exit, not with the system: a component's FMU path may outlive it.
    atexit.register(shutil.rmtree, str(folder), True)
    return system


def fmpy_parameter_set(system):
    """The system's parameter bindings as the parameter set fmpy's `simulate_ssp` applies
    (`component.name` keys; Enumeration items as their numbers and Booleans as 1/0, the forms
    its setter understands)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet
    pset = ParameterSet(name=system.name)
    for c in system.components:
        fmu = _fmu(c.fmu)
        for name, value in c.parameters.items():
            v = fmu.var(name)
            x = fmu.check_value(name, value)
            if v.type == "String":
                raise ToolkitError(f"{c.name}.{name}: fmpy's simulate_ssp cannot set String parameters")
            p = Parameter(name=f"{c.name}.{name}")
            p.type, p.value = v.type, (float(x) if v.type == "Real" else int(x))
            pset.parameters.append(p)
    return pset


class _Instance:
    """One component's FMU2Slave and the value references of its connectors."""

    def __init__(self, component, fmu, start_time):
        self.name = component.name
        self.fmu = fmu
        self.slave = FMU2Slave(guid=fmu.md.guid, unzipDirectory=str(fmu.dir),
                               modelIdentifier=fmu.md.coSimulation.modelIdentifier, instanceName=component.name)
        self.slave.instantiate(callbacks=callbacks(), loggingOn=True)
        self.slave.setupExperiment(startTime=start_time)
        setters = {"Real": self.slave.setReal, "Integer": self.slave.setInteger, "Enumeration": self.slave.setInteger,
                   "Boolean": self.slave.setBoolean, "String": self.slave.setString}
        for name, value in component.parameters.items():
            v = fmu.var(name)
            x = fmu.check_value(name, value)
            setters[v.type]([v.valueReference], [x])
        self.slave.enterInitializationMode()


def _reals(fmu, names, what):
    out = []
    for n in names:
        v = fmu.var(n)
        if v.type != "Real":
            raise ToolkitError(f"{what} {n} is a {v.type}: the runner connects Real variables")
        out.append(v.valueReference)
    return out


def _loop(comps, fmus, connections, sampled, stop_time, h, run):
    """The stepping loop of `cosimulate`: (rows, time it stopped early or None, why)."""
    instances = {}
    try:
        for n, c in comps.items():
            instances[n] = _Instance(c, fmus[n], 0.0)
        for inst in instances.values():
            inst.slave.exitInitializationMode()
        # Per component: the sampled Real value references and the inputs it is given.
        reals = [(c, name) for c, name in sampled if fmus[c].var(name).type == "Real"]
        others = [(c, name) for c, name in sampled if (c, name) not in reals]
        reads = {n: [name for (c, name) in reals if c == n] for n in comps}
        read_vrs = {n: _reals(fmus[n], reads[n], f"{n}:") for n in comps}
        index = {(n, name): k for n in comps for k, name in enumerate(reads[n])}
        feeds = {n: [] for n in comps}
        for a, out, b, inp in connections:
            if fmus[a].var(out).type != "Real" or fmus[b].var(inp).type != "Real":
                raise ToolkitError(f"connection {a}.{out} -> {b}.{inp}: the runner connects Real variables")
            feeds[b].append((index[(a, out)], a, fmus[b].var(inp).valueReference))

        def exchange():
            values = {n: instances[n].slave.getReal(read_vrs[n]) if read_vrs[n] else [] for n in comps}
            for n, fs in feeds.items():
                if fs:
                    instances[n].slave.setReal([vr for _, _, vr in fs], [values[a][k] for k, a, _ in fs])
            for c, name in others:
                v = fmus[c].var(name)
                get = instances[c].slave.getBoolean if v.type == "Boolean" else instances[c].slave.getInteger
                values[(c, name)] = get([v.valueReference])[0]
            return [values[(c, name)] if (c, name) in values else values[c][index[(c, name)]] for c, name in sampled]

        n_steps = int(round(stop_time / h))
        rows = [[0.0, *exchange()]]
        stopped_at, reason = None, None
        for k in range(n_steps):
            t = k * h
            for inst in instances.values():
                try:
                    inst.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                except FMICallException as e:
                    stopped_at = t
                    reason = f"{inst.name} ended the step from {t:.3f} s (status {e.status}): {run.reason() or e}"
            if stopped_at is not None:
                break
            rows.append([(k + 1) * h, *exchange()])
    except Exception as e:
        if isinstance(e, ToolkitError):
            raise
        raise ToolkitError(f"the co-simulation stopped: {run.reason() or e}") from None
    finally:
        for inst in instances.values():
            try:
                inst.slave.terminate()
            except Exception:
                pass
            inst.slave.freeInstance()
    return rows, stopped_at, reason


@dataclass
class CosimResult:
    """The samples at the communication points (`frame`: a `time` column and one column per
    `component.variable`, units in `frame.attrs["units"]`), the stop time reached, and why a
    run ended early (None when it reached the stop time)."""
    frame: pd.DataFrame
    stopped_at: float = None
    reason: str = None

    def final(self, name):
        return float(self.frame[name].iloc[-1])


def cosimulate(system, stop_time=None, step=None, record=(), parameters=None):
    """Run `system` (a `System` or an SSP file's path) from 0 to `stop_time` (default the
    file's) at communication step `step` (default the file's). `record`: extra variables
    `component.name` to sample besides every connected output; `parameters`:
    {`component.name`: value} over the bindings."""
    if not isinstance(system, System):
        system = read_ssp(system)
    stop_time = system.stop_time if stop_time is None else float(stop_time)
    h = system.step if step is None else float(step)
    if not (h > 0 and math.isfinite(h)):
        raise ToolkitError(f"communication step {h} s: must be > 0")
    if not (stop_time > 0 and math.isfinite(stop_time)):
        raise ToolkitError(f"stop time {stop_time} s: must be > 0")
    comps = {c.name: Component(c.name, c.fmu, dict(c.parameters)) for c in system.components}
    for key, value in (parameters or {}).items():
        comp, _, name = key.partition(".")
        if comp not in comps or not name:
            raise ToolkitError(f"parameter '{key}': give it as component.name with a component of {system.name} "
                               f"({', '.join(comps)})")
        comps[comp].parameters[name] = value
    fmus = {n: _fmu(c.fmu) for n, c in comps.items()}
    for key in parameters or {}:
        comp, _, name = key.partition(".")
        if name not in fmus[comp].variables:
            raise ToolkitError(f"parameter '{key}': {comp} ({fmus[comp].md.modelName}.fmu) has no variable '{name}'; "
                               f"{_page(fmus[comp])} lists them")
    for a, out, b, inp in system.connections:
        if a not in comps or b not in comps:
            raise ToolkitError(f"connection {a}.{out} -> {b}.{inp}: unknown component")
    sampled = []  # (component, variable) sampled, connected outputs first
    for a, out, _, _ in system.connections:
        if (a, out) not in sampled:
            sampled.append((a, out))
    for key in record:
        comp, _, name = key.partition(".")
        if comp not in comps:
            raise ToolkitError(f"record '{key}': no component '{comp}' in {system.name} ({', '.join(comps)})")
        fmus[comp].var(name)
        if (comp, name) not in sampled:
            sampled.append((comp, name))
    run = Run()
    with logging_to(run):
        rows, stopped_at, reason = _loop(comps, fmus, system.connections, sampled, stop_time, h, run)
    columns = ["time"] + [f"{c}.{name}" for c, name in sampled]
    frame = pd.DataFrame(np.array(rows), columns=columns)
    frame.attrs["units"] = {"time": "s", **{f"{c}.{name}": fmus[c].var(name).unit or "" for c, name in sampled}}
    return CosimResult(frame, stopped_at, reason)


# What the report reads, by the model identifier of a component.
_REPORTED = {
    "Driver": ["course.coneHits", "path.maxAbsCrossTrackError", "course.finished", "path.crossTrackError"],
    "ESC": ["esc.active"],
    "Skyhook": [],
    "Chassis": ["body.az", "body.yawRate", "body.Y", "monitor.maxAbsSideslip", "monitor.swd.yawRateRatio1000",
                "monitor.swd.yawRateRatio1750", "monitor.swd.lateralDisplacement", "monitor.swd.time1000",
                "monitor.swd.time1750", "monitor.swd.timeLateralDisplacement", "manoeuvre.kind",
                "steer.appliedSteeringWheelAngle"] + [f"tyre.{c}.Fz" for c in ("fl", "fr", "rl", "rr")],
}
RIDE_SETTLE_S = 2.0  # as the toolkit's ride analysis: the first seconds are the road's fade-in


def identifiers(system):
    """{component: model identifier}."""
    return {c.name: _fmu(c.fmu).md.coSimulation.modelIdentifier for c in system.components}


def report_record(system):
    """The variables `report` needs, as `component.name`."""
    return [f"{c}.{n}" for c, ident in identifiers(system).items() for n in _REPORTED.get(ident, [])]


def report(system, result):
    """The figures of a run by what the system holds: a Driver's cone hits and largest
    cross-track error, a sine with dwell's FMVSS 126 criteria (from the Chassis monitors),
    the ISO 2631-1 weighted RMS body acceleration and the dynamic tyre load (RMS of F_z about
    its mean over the mean, past the road's fade-in) on a road. {label: value} and lines."""
    from .ride import weighted_rms
    from .simulate import SWD_DISPLACEMENT, SWD_GVWR_LIGHT, SWD_RATIO_LIMITS
    f = result.frame
    out, lines = {}, []
    t_end = float(f["time"].iloc[-1])
    ended = "" if result.stopped_at is None else f" (ended early: {result.reason})"
    lines.append(f"{'system':<28} {system.name}: {system.description}")
    lines.append(f"{'run':<28} 0 to {t_end:.3f} s at a {system.step * 1e3:g} ms communication step{ended}")
    ids = identifiers(system)
    chassis = next((c for c, i in ids.items() if i == "Chassis"), None)
    for c, ident in ids.items():
        if ident == "Driver":
            hits = int(result.final(f"{c}.course.coneHits"))
            e = result.final(f"{c}.path.maxAbsCrossTrackError")
            done = bool(result.final(f"{c}.course.finished"))
            out.update({"cone_hits": hits, "max_abs_cross_track_error_m": e, "course_finished": done})
            lines.append(f"{'cone hits':<28} {hits}")
            lines.append(f"{'max |cross-track error|':<28} {e:.3f} m (CG from the driver's line, in the course)")
            if not done:
                lines.append(f"{'course':<28} not finished by the end of the run")
        if ident == "Skyhook" and chassis:
            sel = f["time"] > RIDE_SETTLE_S
            aw = weighted_rms(f[f"{chassis}.body.az"][sel].to_numpy(), system.step)
            fz = np.array([f[f"{chassis}.tyre.{w}.Fz"][sel].to_numpy() for w in ("fl", "fr", "rl", "rr")])
            dyn = fz.std(axis=1) / fz.mean(axis=1)
            out.update({"weighted_rms_az_m_s2": aw, "dynamic_tyre_load": dict(zip(("fl", "fr", "rl", "rr"), dyn))})
            lines.append(f"{'ISO 2631-1 a_w':<28} {aw:.3f} m/s2 (vertical, W_k, after {RIDE_SETTLE_S:g} s)")
            lines.append(f"{'dynamic tyre load':<28} " + ", ".join(f"{w} {x:.3f}" for w, x in zip(("fl", "fr", "rl", "rr"), dyn))
                         + " (RMS of F_z about its mean / mean)")
    if chassis and _fmu(system.component(chassis).fmu).item_name(
            "manoeuvre.kind", int(result.final(f"{chassis}.manoeuvre.kind"))) == "sineWithDwell":
        r1, r2 = result.final(f"{chassis}.monitor.swd.yawRateRatio1000"), result.final(f"{chassis}.monitor.swd.yawRateRatio1750")
        y = result.final(f"{chassis}.monitor.swd.lateralDisplacement")
        mass = _fmu(system.component(chassis).fmu).values(
            {k: v for k, v in system.component(chassis).parameters.items()}, ["vehicle.mass"])["vehicle.mass"]
        limit_y = SWD_DISPLACEMENT[mass <= SWD_GVWR_LIGHT]
        known = all(t_end >= result.final(f"{chassis}.monitor.swd.{n}") - 1e-9
                    for n in ("time1000", "time1750", "timeLateralDisplacement"))
        crit = [("SWD yaw ratio 1.0 s", r1, r1 <= SWD_RATIO_LIMITS[0], f"<= {SWD_RATIO_LIMITS[0]:.2f}"),
                ("SWD yaw ratio 1.75 s", r2, r2 <= SWD_RATIO_LIMITS[1], f"<= {SWD_RATIO_LIMITS[1]:.2f}"),
                ("SWD lateral disp.", y, y >= limit_y, f">= {limit_y:.2f} m at 1.07 s")]
        for name, x, ok, limit in crit:
            lines.append(f"{name:<28} {x:.3f} (FMVSS 126: {limit}) {'pass' if ok else 'FAIL'}")
        verdict = "PASS" if known and all(ok for _, _, ok, _ in crit) else "FAIL"
        out.update({"swd_yaw_rate_ratio_1000": r1, "swd_yaw_rate_ratio_1750": r2, "swd_lateral_displacement_m": y,
                    "fmvss126": verdict if known else None})
        lines.append(f"{'FMVSS 126 criteria':<28} " + (verdict if known else "n/a: the run ended before they were known")
                     + " (GVWR taken as the vehicle mass)")
    return out, lines
