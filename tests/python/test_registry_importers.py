"""Independent FMI importers from the package registries run Chassis.fmu, and every Real output
equals fmpy's to 1e-9 with no error in the importer's log:

* DNV's libcosim through libcosimpy (PyPI), which reads the model description with FMI
  Library 2.x: its log must not carry the "Start attribute is required" error that FMI Library
  2.1-2.4 gave for the explicit `time` variable (which the FMU therefore leaves out);
* Ecos through ecospy (PyPI; Debian's libtbb12);
* fmi-sim (crates.io), in the full run only (tools/test --full): its install builds Apache
  Arrow, minutes on two cores, cached outside the repository by tools/setup-importers, which
  hands its path over in CHASSIS_FMI_SIM.

(The fourth, the `fmi` crate as a Rust importer, is crates/importers/tests/fmi_crate.rs.)

libcosim and Ecos ignore FMI 2.0 Enumeration variables (both say so in their logs, as a warning
for each), so the run is one they can set up with Reals alone: the steering-wheel input held
from t = 0 at 20 m/s on the default vehicle with a changed mass, i.e. a steering step whose
turn-in, roll and tyre transients fill the 3 s. libcosim counts time in integer nanoseconds:
its communication points are k * 10 ms exactly, converted to seconds for fmi2DoStep.
"""
import csv
import os
import re
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

H, STOP = 0.01, 3.0
N = round(STOP / H)
START = {"vehicle.initialSpeed": 20.0, "vehicle.mass": 1650.0, "steer.steeringWheelAngle": 0.6}
TOL = 1e-9


@pytest.fixture(scope="module")
def fmu_copy(fmu_path, tmp_path_factory):
    path = tmp_path_factory.mktemp("importers") / "Chassis.fmu"
    shutil.copyfile(fmu_path, path)
    return path


@pytest.fixture(scope="module")
def outputs(md):
    return [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


@pytest.fixture(scope="module")
def reference(fmu_copy, outputs):
    res = simulate_fmu(str(fmu_copy), stop_time=STOP, step_size=H, output_interval=H,
                       start_values=START, output=[v.name for v in outputs])
    assert len(res) == N + 1
    # the run is not trivial: the vehicle turns left and rolls right side down
    assert res["body.yawRate"][-1] > 0.1 and res["body.roll"][-1] > 0.01
    return res


def assert_equal_to_fmpy(rows, reference, outputs, first_row):
    """rows[k][j]: output j after step first_row + k; compared with fmpy's row."""
    got = np.asarray(rows, dtype=float)
    for j, v in enumerate(outputs):
        want = np.asarray(reference[v.name][first_row:first_row + len(got)], dtype=float)
        np.testing.assert_allclose(got[:, j], want, rtol=TOL, atol=TOL, err_msg=v.name)


def errors_in(log):
    return [line for line in log.splitlines() if re.search(r"\[(error|critical|fatal)\]", line, re.I)]


# --------------------------------------------------------------------------------------------

def test_libcosim(fmu_copy, outputs, reference, capfd):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.INFO)   # FMI Library's model-description messages included
    execution = CosimExecution.from_step_size(step_size=round(H * 1e9))   # nanoseconds
    slave = CosimLocalSlave(fmu_path=str(fmu_copy), instance_name="chassis")
    index = execution.add_local_slave(slave)
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    for name, value in START.items():
        execution.real_initial_value(index, vr[name], value)
    refs = [vr[v.name] for v in outputs]
    rows = []
    for _ in range(N):
        assert execution.step()
        rows.append(observer.last_real_values(index, refs))
    assert execution.status().current_time == round(STOP * 1e9)
    captured = capfd.readouterr()
    log = captured.out + captured.err
    assert "FMI Library" in log, "libcosim logged its FMI Library messages"
    assert "Start attribute is required" not in log
    assert errors_in(log) == []
    assert_equal_to_fmpy(rows, reference, outputs, first_row=1)


def test_ecos(fmu_copy, outputs, reference, capfd):
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("info")
    with EcosSimulationStructure() as structure:
        structure.add_model("chassis", str(fmu_copy))
        structure.add_parameter_set("run", {f"chassis::{k}": float(v) for k, v in START.items()})
        with EcosSimulation(structure=structure, step_size=H) as sim:
            sim.init(parameter_set="run")
            rows = [[sim.get_real(f"chassis::{v.name}") for v in outputs]]   # after initialisation
            for _ in range(N):
                sim.step()
                rows.append([sim.get_real(f"chassis::{v.name}") for v in outputs])
            assert sim.get_time() == pytest.approx(STOP, abs=1e-9)
            sim.terminate()
    log = capfd.readouterr()
    assert errors_in(log.out + log.err) == []
    assert_equal_to_fmpy(rows, reference, outputs, first_row=0)


@pytest.mark.skipif("CHASSIS_FMI_SIM" not in os.environ,
                    reason="full run only (tools/test --full): fmi-sim's install builds Apache Arrow, "
                           "minutes on two cores, cached by tools/setup-importers")
def test_fmi_sim(fmu_copy, outputs, reference, tmp_path):
    exe = os.path.join(os.environ["CHASSIS_FMI_SIM"], "fmi-sim")
    out = tmp_path / "fmi-sim.csv"
    args = [exe, "--model", str(fmu_copy), "--output-file", str(out), "co-simulation",
            "--step", repr(H), "-n", "0", "-s", "0", "-f", repr(STOP)]
    args += [f"--init-values={k}={v!r}" for k, v in START.items()]
    run = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert errors_in(run.stdout + run.stderr) == [] and "ERROR" not in run.stderr
    with open(out, newline="") as f:
        table = list(csv.reader(f))
    header, body = table[0], table[1:]
    columns = {name.strip('"'): i for i, name in enumerate(header)}
    times = np.array([float(r[columns["time"]]) for r in body])
    np.testing.assert_allclose(times, np.asarray(reference["time"][:len(times)]), atol=1e-12)
    assert len(body) == N + 1
    rows = [[float(r[columns[v.name]]) for v in outputs] for r in body]
    assert_equal_to_fmpy(rows, reference, outputs, first_row=0)
