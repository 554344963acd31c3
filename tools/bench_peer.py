#!/usr/bin/env python3
"""Peer benchmark: the CommonRoad multi-body model (commonroad-vehicle-models,
`vehicle_dynamics_mb`, BMW 320i = parameter set 2) on the same 10 s fishhook steering
input, integrated with scipy.integrate.solve_ivp, in the same run as the FMU benchmarks.

The steering input is the FMU's own: `steer.appliedSteeringWheelAngle` of Chassis.fmu at
1 ms (one untimed fmpy run), divided by the FMU's `steer.ratio`, gives the road-wheel
angle; the MB model's input is its rate (piecewise constant per millisecond), with zero
longitudinal acceleration. The 320i's steering-rate limit (0.4 rad/s) is lifted so the
fishhook's 720 deg/s hand-wheel rate reaches the wheels as it does in the FMU.
At the full input the 320i spins (yaw rate > 2.5 rad/s, wheel speeds through zero, where
RK45's step collapses); `--scales` adds runs at a fraction of the input (default 0.1) that
stay in the peer's range, so its cost is also measured on a run it completes.
Writes JSON to --out.
Usage: bench_peer.py --chassis FMU --scenario FILE --out FILE [--repeats N]
"""

import argparse
import json
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu
from scipy.integrate import solve_ivp
from vehiclemodels.init_mb import init_mb
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

from bench_fmpy import STOP, read_scenario, start_values


def steering_trace(fmu_path, scenario):
    md = read_model_description(fmu_path)
    ratio = next(float(v.start) for v in md.modelVariables if v.name == "steer.ratio")
    res = simulate_fmu(
        fmu_path,
        stop_time=STOP,
        output_interval=0.001,
        start_values=start_values(md, scenario),
        output=["steer.appliedSteeringWheelAngle", "body.yawRate"],
    )
    return res["time"], res["steer.appliedSteeringWheelAngle"] / ratio, res["body.yawRate"], ratio


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chassis", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--scales", type=float, nargs="+", default=[1.0, 0.1],
                    help="steering input scale factors to run (1 = the FMU's fishhook)")
    a = ap.parse_args()
    scenario, _ = read_scenario(a.scenario)
    t_tr, delta, yaw_fmu, ratio = steering_trace(a.chassis, scenario)
    rate = np.diff(delta) / np.diff(t_tr)

    p = parameters_vehicle2()
    p.steering.v_max = 100.0
    p.steering.v_min = -100.0
    speed = float(scenario["vehicle.initialSpeed"])
    x0 = init_mb([0.0, 0.0, float(delta[0]), speed, 0.0, 0.0, 0.0], p)

    evals = [0]

    result = {"steer_ratio": ratio, "initial_speed": speed, "parameter_set": "vehicle2 (BMW 320i)"}
    scale = [1.0]

    def rhs_scaled(t, x):
        evals[0] += 1
        k = min(max(int(np.searchsorted(t_tr, t, side="right")) - 1, 0), len(rate) - 1)
        return vehicle_dynamics_mb(x, [scale[0] * rate[k], 0.0], p)

    runs = [(f"{m}_x{s}", m, s) for s in a.scales for m in ("RK45", "LSODA")]
    for key, method, s in runs:
        scale[0] = s
        times = []
        for _ in range(a.repeats):
            evals[0] = 0
            t0 = time.perf_counter()
            with np.errstate(all="ignore"):
                sol = solve_ivp(rhs_scaled, (0.0, STOP), x0, method=method)
            times.append(time.perf_counter() - t0)
        dt = min(times)
        result[key] = {
            "method": method,
            "steering_scale": s,
            "simulated_s": float(sol.t[-1]),
            "success": bool(sol.success),
            "message": sol.message,
            "rhs_evaluations": evals[0],
            "steps": int(len(sol.t) - 1),
            "wall_s": dt,
            "us_per_sim_ms": dt * 1e6 / (max(sol.t[-1], 1e-9) * 1e3),
            "us_per_rhs": dt * 1e6 / max(evals[0], 1),
            "max_abs_yaw_rate": float(np.nanmax(np.abs(sol.y[5]))),
            "rtol": 1e-3,
            "atol": 1e-6,
        }
    result["fmu_max_abs_yaw_rate"] = float(np.max(np.abs(yaw_fmu)))
    with open(a.out, "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
