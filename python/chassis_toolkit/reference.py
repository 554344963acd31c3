"""SAE J266 / NHTSA slowly increasing steer: the steering-wheel angle A for 0.3 g at 50 mph,
which fixes the amplitudes of the NHTSA fishhook (6.5 A), NHTSA's J-turn (8 A) and the
FMVSS 126 sine-with-dwell series (1.5 A to 6.5 A). `simulate` takes A from here;
`procedures` reports it as a procedure of its own."""
from __future__ import annotations

from dataclasses import asdict, dataclass
import math

import numpy as np

from .fmu import ToolkitError
from .scenario import AMPLITUDE_FACTOR, NHTSA_J_TURN_FACTOR, RAMP_RATE, ramp

G = 9.80665
MPH = 0.44704
# NHTSA fixes A from the slowly increasing steer at 50 mph (FMVSS 126 S7.6: 80 +- 2 km/h),
# at a constant speed, steering at 13.5 deg/s.
REFERENCE_SPEED = 50 * MPH
REFERENCE_AY = 0.3 * G
# The linear regression of a_y on the steering-wheel angle that gives A is taken over
# 0.1-0.375 g (NHTSA's laboratory test procedure for FMVSS 126); A is rounded to 0.1 deg,
# per direction and averaged over both (S7.6).
SIS_FIT = (0.1 * G, 0.375 * G)
# FMVSS 126 S7.9: the series starts at 1.5 A and rises by 0.5 A; its last run is the larger
# of 6.5 A and 270 deg, and 300 deg where 6.5 A would exceed 300 deg.
SWD_FIRST, SWD_STEP, SWD_LAST = 1.5, 0.5, AMPLITUDE_FACTOR
SWD_FLOOR_DEG, SWD_CAP_DEG = 270.0, 300.0


@dataclass
class SlowlyIncreasingSteer:
    """A (deg) for 0.3 g, per direction and averaged, from the 13.5 deg/s ramps at a held speed."""
    vehicle: str
    speed_kmh: float
    a_left_deg: float
    a_right_deg: float
    a_deg: float                  # the mean of |A| over both directions, to 0.1 deg
    gain_g_per_100deg: float      # slope of the regression, left
    peak_ay_g: float              # the highest a_y of the left ramp

    def lines(self):
        return [
            f"vehicle              {self.vehicle}",
            f"procedure            slowly increasing steer at 13.5 deg/s, {self.speed_kmh:.1f} km/h held "
            f"(SAE J266, NHTSA / FMVSS 126 S7.6)",
            f"A left               {self.a_left_deg:.1f} deg (regression of a_y over 0.1-0.375 g, at 0.3 g)",
            f"A right              {self.a_right_deg:.1f} deg",
            f"A                    {self.a_deg:.1f} deg at the steering wheel",
            f"a_y gain             {self.gain_g_per_100deg:.3f} g per 100 deg (linear range)",
            f"peak a_y             {self.peak_ay_g:.3f} g",
            f"amplitudes from A    fishhook {AMPLITUDE_FACTOR * self.a_deg:.1f} deg ({AMPLITUDE_FACTOR:g} A), NHTSA "
            f"J-turn {NHTSA_J_TURN_FACTOR * self.a_deg:.1f} deg ({NHTSA_J_TURN_FACTOR:g} A), sine with dwell "
            f"{SWD_FIRST * self.a_deg:.1f} to {fmvss126_amplitudes(self.a_deg)[-1]:.1f} deg",
        ]

    def as_dict(self):
        return asdict(self)


def _fit_a(res, sign):
    """A (deg, signed as the steer) from one ramp: the line a_y = c0 + c1 delta fitted over
    the fit window of |a_y|, evaluated at 0.3 g; and the slope (1/deg) and peak |a_y|."""
    ay = sign * np.asarray(res["body.ay"])
    delta = np.degrees(sign * np.asarray(res["steer.appliedSteeringWheelAngle"]))
    # The window on the rising part only, up to the peak (past it a ramp may lose the car).
    top = int(np.argmax(ay))
    sel = np.zeros(len(ay), bool)
    sel[:top + 1] = (ay[:top + 1] >= SIS_FIT[0]) & (ay[:top + 1] <= SIS_FIT[1])
    if ay[top] < SIS_FIT[1] or sel.sum() < 10:
        raise ToolkitError(f"the slowly increasing steer reached {ay[top] / G:.3f} g, short of the "
                           f"{SIS_FIT[1] / G:.3f} g its regression needs: the vehicle cannot give the reference angle")
    c1, c0 = np.polyfit(delta[sel], ay[sel], 1)
    return sign * round((REFERENCE_AY - c0) / c1, 1), c1, ay[top]


def slowly_increasing_steer(fmu, base, vehicle_label="", speed=REFERENCE_SPEED):
    """The slowly increasing steer to the left and to the right at `speed` (held), from the
    start values `base` (vehicle, conditions; manoeuvre and speed parameters are the
    procedure's). Returns a SlowlyIncreasingSteer."""
    base = {k: v for k, v in base.items() if not k.startswith(("manoeuvre.", "speed."))}
    base["vehicle.initialSpeed"] = speed
    a = {}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        a[side] = _fit_a(ramp(fmu, base, RAMP_RATE, direction=sign), sign)
    mean = round((abs(a["left"][0]) + abs(a["right"][0])) / 2, 1)
    return SlowlyIncreasingSteer(vehicle_label, speed * 3.6, a["left"][0], a["right"][0], mean,
                                 a["left"][1] * 100 / G, a["left"][2] / G)


def reference_angle(fmu, base):
    """A (rad) for the fishhook, NHTSA J-turn and sine-with-dwell amplitudes: the slowly
    increasing steer at 50 mph, whatever the speed of the manoeuvre (NHTSA's definition)."""
    return math.radians(slowly_increasing_steer(fmu, base).a_deg)


def fmvss126_amplitudes(a_deg):
    """FMVSS 126 S7.9's steering amplitudes (deg) for the reference angle `a_deg`: 1.5 A,
    then up by 0.5 A, to the final run, the larger of 6.5 A and 270 deg (300 deg where
    6.5 A is above 300 deg); an increment past the final run is not run."""
    if not (a_deg > 0 and math.isfinite(a_deg)):
        raise ToolkitError(f"reference angle A = {a_deg} deg: must be > 0")
    last = max(SWD_LAST * a_deg, SWD_FLOOR_DEG)
    if SWD_LAST * a_deg > SWD_CAP_DEG:
        last = SWD_CAP_DEG
    out = []
    k = 0
    while True:
        x = (SWD_FIRST + SWD_STEP * k) * a_deg
        if x >= last - 1e-9:
            break
        out.append(round(x, 6))
        k += 1
    return out + [round(last, 6)]


