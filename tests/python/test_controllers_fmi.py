"""The controller FMUs (Driver, ESC, Skyhook) through fmpy: validation and the conformance
checks Chassis.fmu passes (tests/python/test_fmi.py): defaults, FMU state round trip,
reset, repeated instantiation, several instances on threads."""
import threading
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]

# Per controller: an input signal that makes its outputs move, and the outputs watched.
CASES = {
    "Driver": ({"body.speed": [20.0, 18.0, 23.0, 21.0], "body.Y": [0.0, 0.5, -0.5, 0.2]},
               ["steer.steeringWheelAngle", "wheel.rl.driveTorque", "wheel.fl.brakeTorque", "path.crossTrackError"]),
    "ESC": ({"body.u": [22.0, 22.0, 21.0, 20.0], "body.yawRate": [0.0, 0.6, -0.7, 0.1],
             "steer.appliedSteeringWheelAngle": [0.0, 1.5, -1.5, 0.0]},
            ["esc.fl.brakeTorque", "esc.fr.brakeTorque", "esc.rl.brakeTorque", "esc.yawMomentDemand"]),
    "Skyhook": ({"body.w": [0.0, 0.1, -0.1, 0.05], "susp.fl.travel": [0.0, 0.01, -0.01, 0.0],
                 "susp.fr.travel": [0.0, -0.01, 0.01, 0.0],
                 "body.rollRate": [0.0, 0.2, -0.1, 0.0]},
                ["susp.fl.damperScale", "susp.fr.damperScale", "skyhook.fl.bodyVelocity", "skyhook.fl.extensionRate"]),
}
STOP = 1.0


def signal(inputs):
    """The inputs' four values at 0, 0.1, 0.2 and 0.3 s, interpolated, then held (so a run
    restored later sees the same inputs to the bit)."""
    t = np.array([0.0, 0.1, 0.2, 0.3])
    names = list(inputs)
    return np.array(list(zip(t, *[inputs[n] for n in names])),
                    dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


@pytest.fixture(scope="module", params=list(CASES))
def ctrl(request):
    path = ROOT / "fmu" / f"{request.param}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: build it with tools/build-fmu")
    return request.param, str(path), read_model_description(str(path))


def test_validate_fmu_reports_no_problems(ctrl):
    assert validate_fmu(ctrl[1]) == []


def test_model_description_basics(ctrl):
    name, _, md = ctrl
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == name
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert [u.variable for u in md.outputs] == outputs
    names = {v.name for v in md.modelVariables}
    inputs, watched = CASES[name]
    assert set(inputs) | set(watched) <= names


def test_simulate_with_defaults_and_inputs(ctrl):
    name, path, md = ctrl
    res = simulate_fmu(path)
    assert res["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    for n in res.dtype.names:
        assert np.all(np.isfinite(res[n].astype(float))), n
    inputs, watched = CASES[name]
    moved = simulate_fmu(path, stop_time=STOP, input=signal(inputs), output=watched, output_interval=1e-3)
    for n in watched:
        assert np.ptp(moved[n]) > 0, f"{name}: {n} does not move with the inputs"


def test_fmu_state_restore_continues_identically(ctrl):
    """A run restored at 0.15 s from a serialised state, in a new instance, continues
    bitwise identically to the uninterrupted run (the same steps of 1 ms)."""
    name, path, md = ctrl
    d = extract(path)
    full = _run_slave(d, md, "full")
    first = _slave(d, md, "first")
    _steps(first, md, 0, 150)
    blob = first.serializeFMUState(first.getFMUState())
    first.terminate()
    first.freeInstance()
    fresh = _slave(d, md, "fresh")
    fresh.setFMUState(fresh.deserializeFMUState(blob))
    rest = _steps(fresh, md, 150, 300)
    fresh.terminate()
    fresh.freeInstance()
    assert np.array_equal(rest, full[150:])


def test_reset_gives_start_values(ctrl):
    name, path, md = ctrl
    inputs, watched = CASES[name]
    fmu = instantiate_fmu(extract(path), md)
    kw = dict(stop_time=STOP, input=signal(inputs), output=watched, output_interval=1e-2)
    first = simulate_fmu(path, fmu_instance=fmu, terminate=False, **kw)
    fmu.reset()
    again = simulate_fmu(path, fmu_instance=fmu, **kw)
    fmu.freeInstance()
    for n in watched:
        assert np.array_equal(first[n], again[n]), n


H = 1e-3


def _slave(d, md, name):
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


def _steps(s, md, k0, k1):
    """Steps k0..k1 of 1 ms: the case's inputs change every 50 steps (held between)."""
    inputs, watched = CASES[md.coSimulation.modelIdentifier]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    out = []
    for k in range(k0, k1):
        s.setReal([vr[n] for n in inputs], [v[min(3, k // 50)] for v in inputs.values()])
        s.doStep(k * H, H)
        out.append(s.getReal([vr[n] for n in watched]))
    return np.array(out)


def _run_slave(d, md, name, steps=300):
    s = _slave(d, md, name)
    out = _steps(s, md, 0, steps)
    s.terminate()
    s.freeInstance()
    return out


def test_repeated_instances_and_threads_match_one_alone(ctrl):
    name, path, md = ctrl
    d = extract(path)
    alone = _run_slave(d, md, "alone")
    for k in range(50):
        assert np.array_equal(_run_slave(d, md, f"again{k}", steps=100), alone[:100])
    results = [None] * 4

    def work(i):
        results[i] = _run_slave(d, md, f"thread{i}")

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for r in results:
        assert np.array_equal(r, alone)


def test_bad_parameter_is_refused_with_its_range(ctrl):
    name, path, md = ctrl
    bad = {"Driver": {"course.radius": 2.0}, "ESC": {"esc.friction": 10.0}, "Skyhook": {"skyhook.cSky": -1.0}}[name]
    with pytest.raises(Exception):
        simulate_fmu(path, stop_time=0.01, start_values=bad)


def test_driver_reads_a_course_from_its_resources():
    """course.file relative to the FMU's resources/: the 18 m slalom shipped with Driver.fmu
    (30 m straight, five half waves of 1.5 m, 30 m straight: 150 m of path, the whole judged)."""
    path = str(ROOT / "fmu" / "Driver.fmu")
    res = simulate_fmu(path, stop_time=0.01, start_values={"course.kind": 4, "course.file": "courses/slalom18.csv"},
                       output=["course.station"])
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Driver", instanceName="slalom")
    s.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.setInteger([vr["course.kind"]], [4])
    s.setString([vr["course.file"]], ["courses/slalom18.csv"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    length = s.getReal([vr["course.length"]])[0]
    s.terminate()
    s.freeInstance()
    xs = np.arange(0.0, 150.0 + 1e-9, 0.5)
    ys = np.where((xs > 30) & (xs <= 120), 1.5 * np.sin(np.pi * (xs - 30) / 18), 0.0)
    expected = np.sum(np.hypot(np.diff(xs), np.diff(np.round(ys, 4))))
    assert length == pytest.approx(expected, rel=1e-9)
    assert res["course.station"][0] == pytest.approx(0.0, abs=1e-9)
