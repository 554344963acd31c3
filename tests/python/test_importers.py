"""Importers that must run Chassis.fmu (FMI 2.0 conformance checklist): fmpy's SSP simulation and fmpy's
container FMU, each with two Chassis instances connected.

The system in both: component "leader" runs the built-in J-turn; its output
`steer.appliedSteeringWheelAngle` drives the input `steer.steeringWheelAngle` of component
"follower", which has no program of its own. Both start at the same speed, so the follower's
yaw rate must follow the leader's, one communication step late.

Everything (the .ssp, the container FMU, the copies of Chassis.fmu) is generated under pytest's
tmp_path; nothing is committed.

What fmpy 0.3.32 does not do by itself, and how the tests get round it (each workaround is
local and named where it is used):

* `fmpy.ssp.simulation.simulate_ssp` ignores the ParameterBindings of the SSD: it applies only
  its `parameter_set` argument (`instantiate_fmu` -> `set_parameters`, names prefixed by the
  component path). The SSD below still carries the J-turn as standard inline ParameterValues;
  the test reads them back with fmpy's `read_ssd` and hands them to `simulate_ssp` as that
  parameter set. fmpy's `set_value` writes an Enumeration with `int(value)`, whereas SSP gives
  an enumeration parameter by item name (`<ssv:Enumeration value="jTurn"/>`), so the name is
  turned into its value from the FMU's model description.
* `fmpy.container_fmu.write_configuration` writes a connection's "variableType" as the
  component variable's own type (`"variableType": c.startConnectors[0].type`), i.e. the FMI 2.0
  "Real", which the container binary rejects when it parses container.json ("unknown variant
  `Real`, expected one of `Float32`, `Float64`, ..."), so the FMU fails to instantiate. The
  connection is therefore given copies of the two component variables typed "Float64" (only
  the type and the value reference go into container.json).
* The container binary has no Enumeration variable type (same list), so the container exposes
  `leader.manoeuvre.kind` as an Integer mapped onto the component's Enumeration; in FMI 2.0 an
  Enumeration is set with fmi2SetInteger anyway.

The container itself is an FMI 2.0 Co-Simulation FMU (binaries/linux64/container_fmu.so
exports fmi2* and loads FMI 2.0 components), so it runs through the ordinary `simulate_fmu`.
"""
import shutil
import uuid
import zipfile
from pathlib import Path

import attrs
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Configuration, Connection
from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from fmpy.validation import validate_fmu

SPEED = 20.0        # m/s, both vehicles
AMPLITUDE = 0.5     # rad of steering wheel, leader's J-turn
START = 0.5         # s, J-turn start
STOP = 3.0          # s simulated
H = 0.01            # s, communication step

LEADER_PARAMETERS = {   # the J-turn, by SSP literal (enumeration by item name)
    "vehicle.initialSpeed": ("Real", repr(SPEED)),
    "manoeuvre.kind": ("Enumeration", "jTurn"),
    "manoeuvre.amplitude": ("Real", repr(AMPLITUDE)),
    "manoeuvre.startTime": ("Real", repr(START)),
}
FOLLOWER_PARAMETERS = {"vehicle.initialSpeed": ("Real", repr(SPEED))}
SIGNALS = ["steer.appliedSteeringWheelAngle", "body.yawRate", "body.ay"]


@pytest.fixture(scope="module")
def chassis(fmu_path, tmp_path_factory):
    """A private copy of Chassis.fmu (others may rebuild fmu/ meanwhile) and its description."""
    path = tmp_path_factory.mktemp("chassis") / "Chassis.fmu"
    shutil.copyfile(fmu_path, path)
    md = read_model_description(str(path))
    return path, md, {v.name: v for v in md.modelVariables}


def enum_value(variables, name, item):
    return int(next(i.value for i in variables[name].declaredType.items if i.name == item))


@pytest.fixture(scope="module")
def standalone(chassis):
    """The leader alone: the J-turn through plain simulate_fmu, rows at t = 0, H, ..., STOP."""
    path, _, variables = chassis
    start_values = {
        "vehicle.initialSpeed": SPEED,
        "manoeuvre.kind": enum_value(variables, "manoeuvre.kind", "jTurn"),
        "manoeuvre.amplitude": AMPLITUDE,
        "manoeuvre.startTime": START,
    }
    return simulate_fmu(str(path), stop_time=STOP, step_size=H, output_interval=H,
                        start_values=start_values, output=SIGNALS)


def check_leader_follower(time, leader, follower):
    """Assertions shared by both importers. `leader`/`follower` map signal -> array, one entry
    per communication point, `time` the time of each entry."""
    a_l, a_f = leader["steer.appliedSteeringWheelAngle"], follower["steer.appliedSteeringWheelAngle"]
    r_l, r_f = leader["body.yawRate"], follower["body.yawRate"]
    ay_l, ay_f = leader["body.ay"], follower["body.ay"]

    # the leader runs the J-turn: nothing before the start, the amplitude at the end
    before = time < START - 1e-9
    assert np.all(a_l[before] == 0.0)
    assert a_l[-1] == pytest.approx(AMPLITUDE, rel=1e-3)

    # the connection: the follower sees the leader's steering angle one step late, exactly
    np.testing.assert_array_equal(a_f[1:], a_l[:-1])
    assert a_f[0] == 0.0

    # nothing moves before the J-turn; afterwards both turn, left (positive), non-trivially
    assert np.max(np.abs(r_l[before])) < 1e-9 and np.max(np.abs(r_f[before])) < 1e-9
    assert r_l[-1] > 0.05 and r_f[-1] > 0.05
    assert ay_l[-1] > 1.0 and ay_f[-1] > 1.0

    # the follower's yaw rate and lateral acceleration follow the leader's
    assert r_f[-1] == pytest.approx(r_l[-1], rel=0.02)
    assert ay_f[-1] == pytest.approx(ay_l[-1], rel=0.02)
    assert np.max(np.abs(r_f - r_l)) < 0.05 * np.max(np.abs(r_l))
    assert np.max(np.abs(r_f)) == pytest.approx(np.max(np.abs(r_l)), rel=0.02)


# --------------------------------------------------------------------------------------------
# SSP

def connector(name, kind, real=True):
    kind_type = "<ssc:Real/>" if real else ""
    return f'          <ssd:Connector name="{name}" kind="{kind}">{kind_type}</ssd:Connector>\n'


def parameter_binding(set_name, parameters):
    entries = "".join(
        f'                  <ssv:Parameter name="{name}"><ssv:{kind} value="{value}"/></ssv:Parameter>\n'
        for name, (kind, value) in parameters.items())
    return ("        <ssd:ParameterBindings>\n"
            "          <ssd:ParameterBinding>\n"
            "            <ssd:ParameterValues>\n"
            f'              <ssv:ParameterSet version="1.0" name="{set_name}">\n'
            "                <ssv:Parameters>\n"
            f"{entries}"
            "                </ssv:Parameters>\n"
            "              </ssv:ParameterSet>\n"
            "            </ssd:ParameterValues>\n"
            "          </ssd:ParameterBinding>\n"
            "        </ssd:ParameterBindings>\n")


def component(name, connectors, parameters):
    return (f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
            f'source="resources/{name}.fmu">\n'
            "        <ssd:Connectors>\n"
            f"{''.join(connectors)}"
            "        </ssd:Connectors>\n"
            f"{parameter_binding(name, parameters)}"
            "      </ssd:Component>\n")


def system_structure():
    """SystemStructure.ssd (SSP 1.0): two Chassis components, leader -> follower steering."""
    def parameter_connectors(parameters):
        return [connector(n, "parameter", real=(k == "Real")) for n, (k, _) in parameters.items()]

    outputs = [connector(n, "output") for n in SIGNALS]
    leader = component("leader", parameter_connectors(LEADER_PARAMETERS) + outputs, LEADER_PARAMETERS)
    follower = component("follower", parameter_connectors(FOLLOWER_PARAMETERS)
                         + [connector("steer.steeringWheelAngle", "input")] + outputs, FOLLOWER_PARAMETERS)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<ssd:SystemStructureDescription version="1.0" name="LeaderFollower"\n'
            '  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"\n'
            '  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"\n'
            '  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">\n'
            '  <ssd:System name="LeaderFollower">\n'
            "    <ssd:Elements>\n"
            f"{leader}{follower}"
            "    </ssd:Elements>\n"
            "    <ssd:Connections>\n"
            '      <ssd:Connection startElement="leader" startConnector="steer.appliedSteeringWheelAngle"'
            ' endElement="follower" endConnector="steer.steeringWheelAngle"/>\n'
            "    </ssd:Connections>\n"
            "  </ssd:System>\n"
            "</ssd:SystemStructureDescription>\n")


def parameter_set_from_ssd(ssd, variables):
    """The SSD's inline ParameterValues as the parameter set simulate_ssp applies (it ignores
    the bindings itself): names prefixed by the component, enumerations by value not name."""
    parameters = []
    for element in ssd.system.elements:
        for binding in element.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    value = p.value
                    if p.type == "Enumeration":
                        value = str(enum_value(variables, p.name, p.value))
                    parameters.append(Parameter(name=f"{element.name}.{p.name}", type=p.type, value=value))
    return ParameterSet(name="bindings", parameters=parameters)


def test_ssp_two_chassis_leader_drives_follower(chassis, standalone, tmp_path):
    fmu, _, variables = chassis
    ssp = tmp_path / "LeaderFollower.ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", system_structure())
        z.write(fmu, "resources/leader.fmu")
        z.write(fmu, "resources/follower.fmu")

    # fmpy reads (and validates against the SSP 1.0 schema) the SSD and its bindings
    ssd = read_ssd(str(ssp))
    components = {e.name: e for e in ssd.system.elements}
    assert set(components) == {"leader", "follower"}
    assert components["leader"].source == "resources/leader.fmu"
    bound = {p.name: (p.type, p.value) for b in components["leader"].parameterBindings
             for s in b.parameterValues for p in s.parameters}
    assert bound == LEADER_PARAMETERS

    parameter_set = parameter_set_from_ssd(ssd, variables)
    assert {p.name: p.value for p in parameter_set.parameters}["leader.manoeuvre.kind"] == \
        str(enum_value(variables, "manoeuvre.kind", "jTurn"))

    result = simulate_ssp(str(ssp), stop_time=STOP, step_size=H, parameter_set=parameter_set)

    # simulate_ssp labels each row with the time at the start of the step but records the values
    # at its end (time += step_size after the row), so row k holds t = (k + 1) H
    n = len(result)
    assert n >= round(STOP / H)
    time = (np.arange(n) + 1) * H
    leader = {s: result[f"leader.{s}"] for s in SIGNALS}
    follower = {s: result[f"follower.{s}"] for s in SIGNALS}
    # the input connector recorded is what the follower gets for its next step
    np.testing.assert_array_equal(result["follower.steer.steeringWheelAngle"],
                                  leader["steer.appliedSteeringWheelAngle"])
    check_leader_follower(time, leader, follower)

    # the leader inside the SSP is the leader alone (same steps, same parameters)
    m = min(n, len(standalone) - 1)
    for s in SIGNALS:
        np.testing.assert_allclose(leader[s][:m], standalone[s][1:m + 1], rtol=1e-12, atol=1e-12)


# --------------------------------------------------------------------------------------------
# container FMU

def build_container(chassis, tmp_path):
    fmu, component_md, cv = chassis
    jturn = enum_value(cv, "manoeuvre.kind", "jTurn")
    components = {}
    for name in ("leader", "follower"):
        path = tmp_path / f"{name}.fmu"   # resources/<stem>/ inside the container
        shutil.copyfile(fmu, path)
        components[name] = Component(name=name, filename=path, modelDescription=component_md)
    leader, follower = components["leader"], components["follower"]

    variables = [ModelVariable(name="time", type="Real", causality="independent", variability="continuous")]
    mappings = {}
    outputs = []

    def expose(comp, name, causality, variability, type_, start=None, initial=None):
        v = ModelVariable(name=f"{comp.name}.{name}", type=type_, causality=causality,
                          variability=variability, start=start, initial=initial,
                          description=cv[name].description)
        variables.append(v)
        mappings[v] = [(comp, cv[name])]
        return v

    # the J-turn travels as the container's start values (as in the SSD's bindings)
    expose(leader, "vehicle.initialSpeed", "parameter", "fixed", "Real", repr(SPEED))
    expose(leader, "manoeuvre.kind", "parameter", "fixed", "Integer", str(jturn))  # no Enumeration in the container
    expose(leader, "manoeuvre.amplitude", "parameter", "fixed", "Real", repr(AMPLITUDE))
    expose(leader, "manoeuvre.startTime", "parameter", "fixed", "Real", repr(START))
    expose(follower, "vehicle.initialSpeed", "parameter", "fixed", "Real", repr(SPEED))
    for comp in (leader, follower):
        for s in SIGNALS:
            outputs.append(expose(comp, s, "output", "continuous", "Real", initial="calculated"))

    md = ModelDescription(
        fmiVersion="2.0", modelName="LeaderFollower", instantiationToken="{%s}" % uuid.uuid4(),
        description="Two Chassis.fmu: the leader's applied steering angle steers the follower",
        coSimulation=CoSimulation(fixedInternalStepSize=H, canHandleVariableCommunicationStepSize=True),
        defaultExperiment=DefaultExperiment(startTime="0", stopTime=repr(STOP), stepSize=repr(H)),
        modelVariables=variables,
        outputs=[Unknown(variable=v) for v in outputs],
        initialUnknowns=[Unknown(variable=v) for v in outputs],
    )

    # write_configuration writes the connection's type as the component's own ("Real"), which
    # the container binary cannot parse: give it the same variables typed Float64
    def float64(name):
        return attrs.evolve(cv[name], type="Float64")

    configuration = Configuration(
        parallelDoStep=False, modelDescription=md, components=[leader, follower],
        connections=[Connection(leader, [float64("steer.appliedSteeringWheelAngle")],
                                follower, [float64("steer.steeringWheelAngle")])],
        variableMappings=mappings,
    )
    unzipdir = tmp_path / "container"
    unzipdir.mkdir()
    filename = tmp_path / "LeaderFollower.fmu"
    create_container_fmu(configuration, unzipdir, filename)
    return filename


def test_container_fmu_two_chassis_leader_drives_follower(chassis, standalone, tmp_path):
    container = build_container(chassis, tmp_path)

    with zipfile.ZipFile(container) as z:
        names = set(z.namelist())
    assert "binaries/linux64/container_fmu.so" in names
    assert "resources/leader/binaries/linux64/Chassis.so" in names
    assert "resources/follower/binaries/linux64/Chassis.so" in names
    md = read_model_description(str(container))
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == "container_fmu"
    assert validate_fmu(str(container)) == []

    output = [f"{c}.{s}" for c in ("leader", "follower") for s in SIGNALS]
    result = simulate_fmu(str(container), stop_time=STOP, step_size=H, output_interval=H, output=output)
    time = result["time"]
    assert len(time) == round(STOP / H) + 1 and time[-1] == pytest.approx(STOP)
    leader = {s: result[f"leader.{s}"] for s in SIGNALS}
    follower = {s: result[f"follower.{s}"] for s in SIGNALS}
    check_leader_follower(time, leader, follower)

    # the leader inside the container is the leader alone
    for s in SIGNALS:
        np.testing.assert_allclose(leader[s], standalone[s], rtol=1e-12, atol=1e-12)

    # start values set on the container reach the component: the mirrored J-turn
    mirrored = simulate_fmu(str(container), stop_time=STOP, step_size=H, output_interval=H, output=output,
                            start_values={"leader.manoeuvre.amplitude": -AMPLITUDE})
    for c in ("leader", "follower"):
        assert mirrored[f"{c}.steer.appliedSteeringWheelAngle"][-1] == pytest.approx(-AMPLITUDE, rel=1e-3)
        assert mirrored[f"{c}.body.yawRate"][-1] == pytest.approx(-result[f"{c}.body.yawRate"][-1], rel=1e-3)
