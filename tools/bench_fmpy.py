#!/usr/bin/env python3
"""fmpy benchmark of the 10 s NHTSA fishhook on Chassis.fmu next to the same loops on
Trivial.fmu (y = u, the floor: what fmpy itself costs per step).

Three ways of driving each FMU, 1 ms and 10 ms communication steps:
  simulate_fmu   fmpy's own loop (recorder included), on the extracted FMU;
  slave          a hand-written FMU2Slave loop: doStep + getReal(20 value references);
  slave_ctypes   the same loop calling fmi2DoStep/fmi2GetReal with ctypes arrays built once.
On Trivial.fmu the 20 value references are the one output 20 times, so the Python side
marshals exactly as much as for Chassis.fmu.

The set-up (start values, Enumeration items by name, the 20 outputs) comes from
`native-bench scenario` so every benchmark uses the same one. Writes JSON to --out.
Usage: bench_fmpy.py --chassis FMU --trivial FMU --scenario FILE --out FILE [--repeats N]
"""

import argparse
import ctypes
import json
import shutil
import time

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

STOP = 10.0


def read_scenario(path):
    values = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.strip().partition("=")
            if key:
                values[key] = value
    outputs = values.pop("outputs").split(",")
    return values, outputs


def start_values(md, scenario):
    """Start values by name; Enumeration items resolved from the model description."""
    by_name = {v.name: v for v in md.modelVariables}
    out = {}
    for name, text in scenario.items():
        var = by_name[name]
        if var.type == "Enumeration":
            items = {i.name: int(i.value) for i in var.declaredType.items}
            out[name] = items[text]
        else:
            out[name] = float(text)
    return out


def best(f, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


class Slave:
    """An initialised FMU2Slave with the fishhook start values."""

    def __init__(self, unzipdir, md, starts, outputs):
        self.md = md
        vrs = {v.name: v.valueReference for v in md.modelVariables}
        types = {v.name: v.type for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="bench",
        )
        self.fmu.instantiate()
        for name, value in starts.items():
            if types[name] in ("Integer", "Enumeration"):
                self.fmu.setInteger([vrs[name]], [int(value)])
            else:
                self.fmu.setReal([vrs[name]], [float(value)])
        self.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.out_vr = [vrs[n] for n in outputs]

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def loop_api(slave, h):
    fmu, vr = slave.fmu, slave.out_vr
    n = round(STOP / h)
    for k in range(n):
        fmu.doStep(k * h, h)
        fmu.getReal(vr)


def loop_ctypes(slave, h):
    fmu = slave.fmu
    n_vr = len(slave.out_vr)
    vr = (ctypes.c_uint * n_vr)(*slave.out_vr)
    value = (ctypes.c_double * n_vr)()
    do_step, get_real, c = fmu.fmi2DoStep, fmu.fmi2GetReal, fmu.component
    n = round(STOP / h)
    for k in range(n):
        do_step(c, k * h, h, 1)
        get_real(c, vr, n_vr, value)


def measure(fmu_path, scenario, outputs, trivial, repeats):
    md = read_model_description(fmu_path)
    unzipdir = extract(fmu_path)
    try:
        if trivial:
            starts = {}
            outputs = ["y"] * len(outputs)
        else:
            starts = start_values(md, scenario)
        result = {}
        for h in (0.001, 0.01):
            n = round(STOP / h)
            key = f"h={h}"
            t_sim = best(
                lambda: simulate_fmu(
                    unzipdir,
                    model_description=md,
                    stop_time=STOP,
                    output_interval=h,
                    start_values=starts,
                    output=sorted(set(outputs)),
                ),
                repeats,
            )
            per = {}
            for name, loop in (("slave", loop_api), ("slave_ctypes", loop_ctypes)):
                times = []
                for _ in range(repeats):
                    s = Slave(unzipdir, md, starts, outputs)
                    t0 = time.perf_counter()
                    loop(s, h)
                    times.append(time.perf_counter() - t0)
                    s.free()
                per[name] = min(times) / n * 1e6
            result[key] = {
                "steps": n,
                "simulate_fmu_us_per_step": t_sim / n * 1e6,
                "slave_us_per_step": per["slave"],
                "slave_ctypes_us_per_step": per["slave_ctypes"],
            }
        return result
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chassis", required=True)
    ap.add_argument("--trivial", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    scenario, outputs = read_scenario(a.scenario)
    res = {
        "chassis": measure(a.chassis, scenario, outputs, False, a.repeats),
        "trivial": measure(a.trivial, scenario, outputs, True, a.repeats),
        "outputs_per_step": len(outputs),
    }
    with open(a.out, "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
