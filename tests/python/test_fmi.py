"""FMI 2.0 Co-Simulation conformance through fmpy: validation, simulate_fmu in its
common uses, FMU state restore, repeated instantiation and several instances at once."""
import os
import threading

import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

STEER = "steer.steeringWheelAngle"
OUTPUTS = ["body.ay", "body.yawRate", "body.roll", "body.speed"]
# The default vehicle starts at rest; the dynamic tests drive at 72 km/h.
MOVING = {"vehicle.initialSpeed": 20.0}


def test_validate_fmu_reports_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_basics(md, variables):
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "Chassis"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    # ModelStructure lists exactly the outputs, by their 1-based index.
    assert [u.variable for u in md.outputs] == outputs
    for name in OUTPUTS + [STEER]:
        assert name in variables, name


def test_simulate_with_defaults(fmu_path, md):
    res = simulate_fmu(fmu_path)
    de = md.defaultExperiment
    assert res["time"][0] == pytest.approx(float(de.startTime))
    assert res["time"][-1] == pytest.approx(float(de.stopTime))
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), name


def test_simulate_without_validation(fmu_path):
    res = simulate_fmu(fmu_path, validate=False, stop_time=1.0)
    assert res["time"][-1] == pytest.approx(1.0)


def test_start_value_changes_the_result(fmu_path):
    slow = simulate_fmu(fmu_path, stop_time=1.0, start_values={"vehicle.initialSpeed": 10.0}, output=["body.speed"])
    fast = simulate_fmu(fmu_path, stop_time=1.0, start_values={"vehicle.initialSpeed": 25.0}, output=["body.speed"])
    assert slow["body.speed"][0] == pytest.approx(10.0, rel=1e-6)
    assert fast["body.speed"][0] == pytest.approx(25.0, rel=1e-6)


def test_input_signal_steers_the_vehicle(fmu_path):
    # A steering-wheel ramp to 45 deg to the left: positive yaw rate and lateral acceleration (ISO 8855).
    t = np.array([0.0, 0.5, 1.0, 3.0])
    delta = np.radians([0.0, 0.0, 45.0, 45.0])
    signal = np.array(list(zip(t, delta)), dtype=[("time", np.float64), (STEER, np.float64)])
    res = simulate_fmu(fmu_path, stop_time=3.0, input=signal, start_values=MOVING, output=OUTPUTS + [STEER])
    assert res[STEER][-1] == pytest.approx(np.radians(45.0))
    assert res["body.yawRate"][-1] > 0.05
    assert res["body.ay"][-1] > 1.0
    straight = simulate_fmu(fmu_path, stop_time=3.0, start_values=MOVING, output=OUTPUTS)
    assert abs(straight["body.yawRate"][-1]) < 1e-9


@pytest.mark.parametrize("interval", [1e-3, 1e-2])
def test_output_intervals(fmu_path, interval):
    res = simulate_fmu(fmu_path, stop_time=0.5, output_interval=interval, output=OUTPUTS)
    assert len(res) == pytest.approx(0.5 / interval + 1, abs=1)
    assert np.all(np.diff(res["time"]) == pytest.approx(interval))


def test_communication_step_does_not_change_the_result(fmu_path):
    t = np.array([0.0, 0.2, 0.7, 2.0])
    delta = np.radians([0.0, 0.0, 60.0, 60.0])
    signal = np.array(list(zip(t, delta)), dtype=[("time", np.float64), (STEER, np.float64)])
    fine = simulate_fmu(fmu_path, stop_time=2.0, input=signal, start_values=MOVING, output_interval=1e-3, output=OUTPUTS)
    coarse = simulate_fmu(fmu_path, stop_time=2.0, input=signal, start_values=MOVING, output_interval=1e-2, output=OUTPUTS)
    # fmpy interpolates the input linearly at communication points, so compare where the
    # input is constant: the end.
    for name in OUTPUTS:
        assert coarse[name][-1] == pytest.approx(fine[name][-1], rel=1e-3, abs=1e-6), name


def test_fmu_state_restore_continues_identically(fmu_path, md):
    """simulate_fmu's fmu_state: a run restored at 1 s from a serialised state (in a new
    instance) continues bitwise identically to the uninterrupted run."""
    # Turning at 72 km/h with 30 deg at the steering wheel: a state with everything moving.
    TURNING = {**MOVING, STEER: 0.52}
    full = simulate_fmu(fmu_path, stop_time=2.0, start_values=TURNING, output_interval=1e-2, output=OUTPUTS)
    d = extract(fmu_path)
    fmu = instantiate_fmu(d, md)
    simulate_fmu(d, fmu_instance=fmu, stop_time=1.0, start_values=TURNING, output_interval=1e-2, output=OUTPUTS, terminate=False)
    blob = fmu.serializeFMUState(fmu.getFMUState())
    fmu.terminate()
    fmu.freeInstance()
    fresh = instantiate_fmu(d, md)
    second = simulate_fmu(d, fmu_instance=fresh, fmu_state=blob, start_time=1.0, stop_time=2.0,
                          output_interval=1e-2, output=OUTPUTS)
    fresh.freeInstance()
    assert second["time"][0] == pytest.approx(1.0)
    for name in OUTPUTS:
        assert second[name][-1] == full[name][-1], name
        assert np.array_equal(second[name], full[name][100:]), name


def _run_slave(md_dir, guid, vr, name, steps=200, h=1e-2, steer=0.3):
    s = FMU2Slave(guid=guid, unzipDirectory=md_dir, modelIdentifier="Chassis", instanceName=name)
    s.instantiate()
    s.setReal([vr["vehicle.initialSpeed"]], [MOVING["vehicle.initialSpeed"]])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setReal([vr[STEER]], [steer])
    out = []
    for k in range(steps):
        s.doStep(k * h, h)
        out.append(s.getReal([vr[n] for n in OUTPUTS]))
    s.terminate()
    s.freeInstance()
    return np.array(out)


@pytest.fixture(scope="module")
def unzipped(fmu_path):
    from fmpy import read_model_description

    d = extract(fmu_path)
    md = read_model_description(d)
    return d, md.guid, {v.name: v.valueReference for v in md.modelVariables}


def test_two_hundred_instantiate_simulate_free_cycles(unzipped):
    d = unzipped[0]
    ref = simulate_fmu(d, stop_time=0.2, output=OUTPUTS)
    for _ in range(200):
        res = simulate_fmu(d, stop_time=0.2, output=OUTPUTS, validate=False)
        for name in OUTPUTS:
            assert np.array_equal(res[name], ref[name])


def test_two_interleaved_instances_match_one_alone(unzipped):
    d, guid, vr = unzipped
    alone = _run_slave(d, guid, vr, "alone", steps=100)
    s1 = FMU2Slave(guid=guid, unzipDirectory=d, modelIdentifier="Chassis", instanceName="one")
    s2 = FMU2Slave(guid=guid, unzipDirectory=d, modelIdentifier="Chassis", instanceName="two")
    for s in (s1, s2):
        s.instantiate()
        s.setReal([vr["vehicle.initialSpeed"]], [MOVING["vehicle.initialSpeed"]])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.setReal([vr[STEER]], [0.3])
    out1, out2 = [], []
    h = 1e-2
    for k in range(100):
        s1.doStep(k * h, h)
        s2.doStep(k * h, h)
        out1.append(s1.getReal([vr[n] for n in OUTPUTS]))
        out2.append(s2.getReal([vr[n] for n in OUTPUTS]))
    for s in (s1, s2):
        s.terminate()
        s.freeInstance()
    assert np.array_equal(np.array(out1), alone)
    assert np.array_equal(np.array(out2), alone)


def test_four_instances_on_threads_match_one_alone(unzipped):
    d, guid, vr = unzipped
    alone = _run_slave(d, guid, vr, "alone", steps=100, steer=-0.2)
    results = [None] * 4

    def work(i):
        results[i] = _run_slave(d, guid, vr, f"thread{i}", steps=100, steer=-0.2)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for r in results:
        assert np.array_equal(r, alone)


def test_instantiate_fmu_reset_gives_start_values(fmu_path, md):
    fmu = instantiate_fmu(extract(fmu_path), md)
    res1 = simulate_fmu(fmu_path, fmu_instance=fmu, stop_time=0.5, output=OUTPUTS, terminate=False)
    fmu.reset()
    res2 = simulate_fmu(fmu_path, fmu_instance=fmu, stop_time=0.5, output=OUTPUTS)
    fmu.freeInstance()
    for name in OUTPUTS:
        assert np.array_equal(res1[name], res2[name])


def test_rollover_past_the_roll_limit_is_discarded_at_the_last_good_time(unzipped, md):
    """The small SUV rolls over in a 50 mph fishhook: DoStep returns fmi2Discard, the last
    successful time says where, fmi2Terminated says it cannot go on, the state stays at the
    last good point (roll within the limit, everything finite), and a further DoStep is refused."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated, fmi2True

    d, guid, vr = unzipped
    items = {v.name: {i.name: int(i.value) for i in v.declaredType.items} for v in md.modelVariables if v.type == "Enumeration"}
    s = FMU2Slave(guid=guid, unzipDirectory=d, modelIdentifier="Chassis", instanceName="rollover")
    s.instantiate()
    s.setInteger([vr["vehicle.preset"], vr["manoeuvre.kind"], vr["speed.mode"]],
                 [items["vehicle.preset"]["smallSuv"], items["manoeuvre.kind"]["fishhook"], items["speed.mode"]["releaseAtStart"]])
    s.setReal([vr["vehicle.initialSpeed"], vr["manoeuvre.amplitude"], vr["vehicle.rollLimit"]], [22.352, 3.5, 0.8])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    h, status, k = 0.01, None, 0
    while k < 1000:
        try:
            s.doStep(k * h, h)
        except FMICallException as e:
            status = e.status
            break
        k += 1
    assert status == fmi2Discard
    last = s.getRealStatus(fmi2LastSuccessfulTime)
    assert 1.0 < last < 10.0
    assert k * h <= last <= (k + 1) * h   # within the step that was discarded
    assert s.getBooleanStatus(fmi2Terminated) == fmi2True
    roll, ay = s.getReal([vr["body.roll"], vr["body.ay"]])
    assert abs(roll) <= 0.8 and np.isfinite(ay)
    assert s.getBoolean([vr["monitor.twoWheelLiftOff"]])[0]
    with pytest.raises(FMICallException):
        s.doStep(last, h)
    # The refused step put the instance in Error, where the FMI 2.0 state table allows no
    # fmi2Terminate: only reset or free.
    with pytest.raises(FMICallException):
        s.terminate()
    s.freeInstance()


def _process_resources():
    rss = int(open("/proc/self/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    with open("/proc/self/maps") as f:
        maps = sum(1 for _ in f)
    return len(os.listdir("/proc/self/fd")), maps, rss


def test_thousand_load_instantiate_simulate_free_cycles_leave_no_growth(unzipped):
    """FMI checklist: 1,000 load/instantiate/simulate/free cycles in one process, with no
    growth in memory, file descriptors or mappings. fmpy loads and unloads the library
    in every cycle; nothing the FMU builds may outlive an unload."""
    d, guid, vr = unzipped

    def cycle(i):
        s = FMU2Slave(guid=guid, unzipDirectory=d, modelIdentifier="Chassis", instanceName=f"c{i}")
        s.instantiate()
        s.setReal([vr["vehicle.initialSpeed"]], [20.0])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        for k in range(5):
            s.doStep(k * 0.01, 0.01)
        s.terminate()
        s.freeInstance()  # fmpy also unloads the library here

    for i in range(50):
        cycle(i)
    fds0, maps0, rss0 = _process_resources()
    for i in range(1000):
        cycle(i)
    fds1, maps1, rss1 = _process_resources()
    assert fds1 == fds0
    # Python's allocator may map another arena or two; a library copy left mapped per load
    # would add 4 mappings per cycle (4,000 here).
    assert maps1 - maps0 <= 2, (maps0, maps1)
    # fmpy's own bookkeeping costs about 0.9 KB per load (measured with a trivial FMU);
    # a table rebuilt and lost per load would cost about 110 KB (110 MB here).
    assert rss1 - rss0 < 3e6, f"resident memory grew by {(rss1 - rss0) / 1e6:.1f} MB"
