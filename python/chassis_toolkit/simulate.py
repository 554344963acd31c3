"""`simulate`: run a manoeuvre on a vehicle through fmpy and summarise it."""
from dataclasses import dataclass, asdict
import math

import numpy as np
from fmpy import simulate_fmu

from .fmu import ChassisFMU, ToolkitError

STEER = "steer.steeringWheelAngle"
# Signals recorded for the CSV, the plot and the summary.
RECORD = [
    STEER, "body.speed", "body.ax", "body.ay", "body.yawRate", "body.roll", "body.pitch",
    "body.sideslip", "axle.front.LTR", "axle.rear.LTR", "body.X", "body.Y",
    "tyre.fl.eta", "tyre.fr.eta", "tyre.rl.eta", "tyre.rr.eta",
    "tyre.fl.contactGap", "tyre.fr.contactGap", "tyre.rl.contactGap", "tyre.rr.contactGap",
]
G = 9.80665


def step_steer(amplitude, start=0.5, rate=math.radians(500.0), stop=4.0):
    """Steering-wheel step: rise at `rate` (rad/s) from `start` to `amplitude` (rad), hold.
    Returned as an fmpy input table (linear interpolation between points)."""
    t_rise = abs(amplitude) / rate
    t = [0.0, start, start + t_rise, max(stop, start + t_rise + 1e-3)]
    d = [0.0, 0.0, amplitude, amplitude]
    return np.array(list(zip(t, d)), dtype=[("time", np.float64), (STEER, np.float64)]), t[-1]


MANOEUVRES = {"step": step_steer}


@dataclass
class Summary:
    """Peak figures of a run (SI units, angles in degrees where named _deg)."""
    manoeuvre: str
    speed_kmh: float
    peak_ay_g: float
    peak_roll_deg: float
    peak_yaw_rate_deg_s: float
    peak_sideslip_deg: float
    peak_ltr_front: float
    peak_ltr_rear: float
    eta_max: float
    two_wheel_lift_off: bool

    def lines(self):
        yes = "yes" if self.two_wheel_lift_off else "no"
        return [
            f"manoeuvre            {self.manoeuvre} at {self.speed_kmh:.1f} km/h",
            f"peak a_y             {self.peak_ay_g:.3f} g",
            f"peak roll            {self.peak_roll_deg:.2f} deg",
            f"peak yaw rate        {self.peak_yaw_rate_deg_s:.2f} deg/s",
            f"peak sideslip        {self.peak_sideslip_deg:.2f} deg",
            f"peak |LTR| front     {self.peak_ltr_front:.3f}",
            f"peak |LTR| rear      {self.peak_ltr_rear:.3f}",
            f"eta_max              {self.eta_max:.3f}",
            f"two-wheel lift-off   {yes}",
        ]

    def as_dict(self):
        return asdict(self)


def summarise(res, manoeuvre):
    def peak(name):
        return float(np.max(np.abs(res[name])))

    gaps = {c: res[f"tyre.{c}.contactGap"] for c in ("fl", "fr", "rl", "rr")}
    # NHTSA: both wheels of one side 5 cm (2 in) or more off the road at the same time.
    lift = bool(np.any((gaps["fl"] >= 0.05) & (gaps["rl"] >= 0.05)) or np.any((gaps["fr"] >= 0.05) & (gaps["rr"] >= 0.05)))
    eta = max(peak(f"tyre.{c}.eta") for c in ("fl", "fr", "rl", "rr"))
    return Summary(
        manoeuvre=manoeuvre,
        speed_kmh=float(res["body.speed"][0]) * 3.6,
        peak_ay_g=peak("body.ay") / G,
        peak_roll_deg=math.degrees(peak("body.roll")),
        peak_yaw_rate_deg_s=math.degrees(peak("body.yawRate")),
        peak_sideslip_deg=math.degrees(peak("body.sideslip")),
        peak_ltr_front=peak("axle.front.LTR"),
        peak_ltr_rear=peak("axle.rear.LTR"),
        eta_max=eta,
        two_wheel_lift_off=lift,
    )


def simulate(manoeuvre="step", speed=80 / 3.6, amplitude=math.radians(60.0), params=None,
             fmu=None, output_interval=1e-2):
    """Run `manoeuvre` at `speed` (m/s) with steering-wheel `amplitude` (rad) and FMU
    parameters `params` ({name: value}). Returns (fmpy result array, Summary)."""
    fmu = fmu if isinstance(fmu, ChassisFMU) else ChassisFMU(fmu)
    if manoeuvre not in MANOEUVRES:
        raise ToolkitError(f"unknown manoeuvre '{manoeuvre}' (available: {', '.join(MANOEUVRES)})")
    start_values = {"vehicle.initialSpeed": fmu.check_value("vehicle.initialSpeed", speed)}
    for name, value in (params or {}).items():
        start_values[name] = fmu.check_value(name, value)
    signal, stop = MANOEUVRES[manoeuvre](amplitude)
    for name in RECORD:
        fmu.var(name)
    res = simulate_fmu(str(fmu.path), stop_time=stop, start_values=start_values, input=signal,
                       output=RECORD, output_interval=output_interval)
    return res, summarise(res, manoeuvre)
