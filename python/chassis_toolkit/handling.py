"""Handling analyses over the FMU: steady state from a slowly increasing steer, step-steer
response, yaw-rate frequency response from a sine sweep.

Steady state (Allen eqs 9-10): road-wheel angle delta = L/R + K a_y with L/R = L r / u, so the
understeer gradient is K = d(delta - L r/u)/d(a_y); the characteristic speed is sqrt(L/K) for
K > 0. Roll gradient = d(roll)/d(a_y). The gradients come from a slow ramp (3 deg/s at the
steering wheel, quasi steady state as in ISO 4138): at NHTSA's 13.5 deg/s the yaw
acceleration I_z dr/dt still loads the front axle and biases K. The steering-wheel angle
for 0.3 g is taken from the 13.5 deg/s ramp, which is how NHTSA defines it."""
from dataclasses import dataclass
import math

import numpy as np

from .fmu import ChassisFMU, ToolkitError, refuse_set_by_analysis
from .scenario import G, ramp, steer_for_ay, vehicle_values

STEADY_RATE = math.radians(3.0)  # quasi-steady ramp for the gradients


@dataclass
class SteadyState:
    speed_kmh: float
    understeer_gradient_deg_g: float
    roll_gradient_deg_g: float
    characteristic_speed_kmh: float  # NaN for an oversteering or neutral vehicle
    steering_wheel_angle_03g_deg: float

    def lines(self):
        vch = "n/a (not understeering)" if math.isnan(self.characteristic_speed_kmh) else f"{self.characteristic_speed_kmh:.1f} km/h"
        return [
            f"steady state at {self.speed_kmh:.1f} km/h (quasi-steady ramp, 3 deg/s)",
            f"understeer gradient  {self.understeer_gradient_deg_g:.3f} deg/g",
            f"roll gradient        {self.roll_gradient_deg_g:.3f} deg/g",
            f"characteristic speed {vch}",
            f"steering for 0.3 g   {self.steering_wheel_angle_03g_deg:.1f} deg at the steering wheel",
        ]


def steady_state(fmu, base, fit=(0.05 * G, 0.3 * G)):
    """Understeer and roll gradients from a quasi-steady ramp at the base speed, fitted over
    the linear range `fit` of a_y (m/s^2)."""
    d03 = steer_for_ay(fmu, base, 0.3 * G)
    res = ramp(fmu, base, STEADY_RATE, stop=1.0 + 1.3 * abs(d03) / STEADY_RATE + 1.0)
    a = np.asarray(res["body.ay"])
    sel = (a >= fit[0]) & (a <= fit[1])
    if sel.sum() < 10:
        raise ToolkitError("the slowly increasing steer did not cover the linear range 0.05-0.3 g")
    u = float(np.mean(np.asarray(res["body.speed"])[sel]))
    L, ratio = parameter_values(fmu, base, ["vehicle.wheelbase", "steer.ratio"])
    delta = np.asarray(res["steer.appliedSteeringWheelAngle"])[sel] / ratio
    kinematic = L * np.asarray(res["body.yawRate"])[sel] / np.asarray(res["body.speed"])[sel]
    K = np.polyfit(a[sel], delta - kinematic, 1)[0]
    roll = np.polyfit(a[sel], np.asarray(res["body.roll"])[sel], 1)[0]
    vch = math.sqrt(L / K) * 3.6 if K > 0 else float("nan")
    return SteadyState(u * 3.6, math.degrees(K) * G, math.degrees(roll) * G, vch, math.degrees(d03))


def parameter_values(fmu, base, names):
    """Values of parameters after the FMU applied preset, file and start values (read at t = 0)."""
    res = fmu.run(base, 0.01, names, 0.01)
    return [float(res[n][0]) for n in names]


@dataclass
class StepResponse:
    steady_gain: float       # steady yaw rate / steering-wheel angle, 1/s
    rise_time_s: float       # 10 % to 90 % of the steady yaw rate, from 50 % of the steer
    overshoot_pct: float
    peak_response_time_s: float

    def lines(self):
        return [
            "step steer (ISO 7401)",
            f"yaw-rate gain        {self.steady_gain:.4f} 1/s (yaw rate / steering-wheel angle)",
            f"rise time 10-90 %    {self.rise_time_s:.3f} s",
            f"overshoot            {self.overshoot_pct:.1f} %",
            f"peak response time   {self.peak_response_time_s:.3f} s (from 50 % steer)",
        ]


def step_response(fmu, base, amplitude=math.radians(20.0)):
    rate = math.radians(500.0)
    sv = {**base, "manoeuvre.kind": fmu.item("manoeuvre.kind", "step"), "manoeuvre.amplitude": amplitude,
          "manoeuvre.rate": rate, "manoeuvre.startTime": 1.0, "speed.mode": fmu.item("speed.mode", "hold")}
    res = fmu.run(sv, 6.0, ["steer.appliedSteeringWheelAngle", "body.yawRate"], 1e-3)
    t = np.asarray(res["time"])
    r = np.asarray(res["body.yawRate"]) * np.sign(amplitude)
    r_ss = float(np.mean(r[t > 5.0]))
    t50 = 1.0 + 0.5 * abs(amplitude) / rate
    t10 = t[np.nonzero(r >= 0.1 * r_ss)[0][0]]
    t90 = t[np.nonzero(r >= 0.9 * r_ss)[0][0]]
    k = int(np.argmax(r))
    return StepResponse(r_ss / abs(amplitude), float(t90 - t10), 100.0 * (r[k] - r_ss) / r_ss, float(t[k] - t50))


def transfer_function(t, u, y, band, segment=None, window=None):
    """|H|, phase (deg) and coherence of y over u (e.g. yaw rate over steering-wheel angle) at
    the frequencies of `band` (Hz): H1 = G_uy / G_uu from Welch's averaged cross and auto
    spectra (scipy.signal), no detrending. `segment` (s): the length of the averaged segments
    (a random steer), default the whole record (a sweep, a pulse); `window`: default Hann for
    segments, none (boxcar) for the whole record, where a pulse's response has died out (or
    an array of the segment's length).
    Returns (f, |H|, phase, coherence)."""
    from scipy import signal
    t, u, y = np.asarray(t), np.asarray(u), np.asarray(y)
    fs = 1.0 / float(np.median(np.diff(t)))
    n = len(u) if segment is None else int(round(segment * fs))
    if window is None:
        window = "boxcar" if segment is None else "hann"
    kw = dict(fs=fs, nperseg=n, window=window, detrend=False)
    f, guu = signal.welch(u, **kw)
    _, guy = signal.csd(u, y, **kw)
    _, gyy = signal.welch(y, **kw)
    sel = (f >= band[0]) & (f <= band[1])
    h = guy[sel] / guu[sel]
    return f[sel], np.abs(h), np.degrees(np.angle(h)), np.abs(guy[sel]) ** 2 / (guu[sel] * gyy[sel])


def frequency_response(fmu, base, amplitude=math.radians(10.0), f0=0.1, f1=3.0, duration=30.0):
    """Yaw rate / steering-wheel angle from a sine sweep: H(f) = S_xy / S_xx (cross-spectral
    estimate over the whole Hann-windowed record). Returns (f, |H| in 1/s, phase in deg)."""
    sv = {**base, "manoeuvre.kind": fmu.item("manoeuvre.kind", "sineSweep"), "manoeuvre.amplitude": amplitude,
          "manoeuvre.sweepStartFrequency": f0, "manoeuvre.sweepEndFrequency": f1,
          "manoeuvre.sweepDuration": duration, "manoeuvre.startTime": 0.5, "speed.mode": fmu.item("speed.mode", "hold")}
    dt = 0.01
    res = fmu.run(sv, duration + 0.5, ["steer.appliedSteeringWheelAngle", "body.yawRate"], dt)
    # numpy's symmetric Hann window over the whole record, as this estimate always used.
    f, mag, phase, _ = transfer_function(res["time"], res["steer.appliedSteeringWheelAngle"], res["body.yawRate"],
                                         (f0, f1), window=np.hanning(len(res)))
    return f, mag, phase


def analyse(fmu=None, vehicle="passengerCar", speed=80 / 3.6, params=None):
    """The `handling` command: (SteadyState, StepResponse, (f, |H|, phase))."""
    fmu = fmu if isinstance(fmu, ChassisFMU) else ChassisFMU(fmu)
    refuse_set_by_analysis(params, ["manoeuvre.", "speed.mode", "vehicle.initialSpeed"],
                           "handling analysis")
    base = {**vehicle_values(fmu, vehicle, params), "vehicle.initialSpeed": speed,
            **{k: v for k, v in (params or {}).items() if k != "vehicle.file"}}
    return steady_state(fmu, base), step_response(fmu, base), frequency_response(fmu, base)

