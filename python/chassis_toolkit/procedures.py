"""Test procedures over the FMU, each with the quantities its defining document asks for.

- SAE J266 / NHTSA slowly increasing steer (`slowly_increasing_steer`): the steering-wheel
  angle A for 0.3 g at 50 mph, which fixes the amplitudes of the NHTSA fishhook (6.5 A),
  NHTSA's J-turn (8 A) and the FMVSS 126 sine with dwell (1.5 A to 6.5 A);
- FMVSS 126's amplitude series (`fmvss126_amplitudes`, `fmvss126`), each run judged by the
  toolkit's FMVSS 126 verdict (`simulate.swd_verdict`);
- ISO 7975 braking in a turn (`braking_in_turn`) and ISO 14512 split-mu straight-line
  braking (`split_mu`): steering held, brake torques through the FMU's inputs (fmpy `input`);
- ISO 4138 constant radius (`constant_radius`), closed on the curvature through FMU2Slave;
- the frequency response from an ISO 7401 pulse or random steer (`handling.transfer_function`).

The built-in steering programs (`manoeuvre.kind`: `nhtsaJTurn`, `pulse`, `randomSteer`, and
the older ones) are run through `simulate`; this module holds what is not a single run of
one program."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
import math

import numpy as np

from .fmu import ToolkitError
from .handling import transfer_function
from .reference import (G, MPH, REFERENCE_AY, REFERENCE_SPEED, SWD_CAP_DEG, SWD_FIRST, SWD_FLOOR_DEG, SWD_LAST,  # noqa: F401
                        SWD_STEP, SlowlyIncreasingSteer, fmvss126_amplitudes, reference_angle,
                        slowly_increasing_steer)
from .scenario import AMPLITUDE_FACTOR, NHTSA_J_TURN_FACTOR  # noqa: F401



@dataclass
class SeriesRun:
    direction: str               # "left" (counter-clockwise first) or "right"
    amplitude_deg: float
    factor: float                # amplitude / A
    yaw_ratio_1000: float | None
    yaw_ratio_1750: float | None
    lateral_displacement_m: float | None
    verdict: str


@dataclass
class Fmvss126Series:
    vehicle: str
    speed_kmh: float
    a_deg: float
    runs: list = field(default_factory=list)
    verdict: str = ""

    def lines(self):
        out = [f"vehicle              {self.vehicle}",
               f"procedure            FMVSS 126 sine with dwell series at {self.speed_kmh:.1f} km/h, 0.7 Hz, 0.5 s dwell",
               f"A                    {self.a_deg:.1f} deg (slowly increasing steer at 50 mph)",
               "run  direction  amplitude deg  x A   yaw 1.0 s  yaw 1.75 s  lat. disp. m  verdict"]
        f = lambda v, p: "n/a" if v is None else f"{v:.{p}f}"  # noqa: E731
        for i, r in enumerate(self.runs, 1):
            out.append(f"{i:3d}  {r.direction:9s}  {r.amplitude_deg:13.1f}  {r.factor:4.1f}  {f(r.yaw_ratio_1000, 3):>9s}"
                       f"  {f(r.yaw_ratio_1750, 3):>10s}  {f(r.lateral_displacement_m, 2):>12s}  {r.verdict}")
        out.append(f"FMVSS 126 verdict    {self.verdict}")
        return out

    def as_dict(self):
        return asdict(self)


def fmvss126(fmu, vehicle="passengerCar", speed=80 / 3.6, params=None, gvwr=None, directions=("left", "right"),
             surface=None, friction=None, progress=None):
    """FMVSS 126 S7.9: A from the slowly increasing steer at 50 mph, then the sine with dwell
    at each amplitude of the series, in each direction; each run gets the toolkit's verdict.
    The series verdict: FAIL if any run fails, PASS if every run's criteria pass."""
    from .scenario import conditions, vehicle_label, vehicle_values
    from .simulate import simulate
    params = dict(params or {})
    if "manoeuvre.amplitude" in params:
        raise ToolkitError("manoeuvre.amplitude is set by the series itself (1.5 A to 6.5 A)")
    base = {**vehicle_values(fmu, vehicle, params), **conditions(fmu, surface, None, friction),
            **{k: v for k, v in params.items() if k != "vehicle.file"}}
    sis = slowly_increasing_steer(fmu, base)
    series = Fmvss126Series(vehicle_label(fmu, vehicle, base), speed * 3.6, sis.a_deg)
    for direction in directions:
        if direction not in ("left", "right"):
            raise ToolkitError(f"direction '{direction}': left or right")
        sign = 1.0 if direction == "left" else -1.0
        for amp in fmvss126_amplitudes(sis.a_deg):
            _, s = simulate(vehicle, "sine-with-dwell", speed, sign * math.radians(amp), params, surface, None,
                            friction, fmu, gvwr=gvwr, reference=math.radians(sis.a_deg))
            series.runs.append(SeriesRun(direction, amp, amp / sis.a_deg, s.swd[0].value, s.swd[1].value,
                                         s.swd[2].value, s.swd_verdict))
            if progress is not None:
                progress.update(1)
    verdicts = [r.verdict for r in series.runs]
    failed = [r for r in series.runs if r.verdict.startswith("FAIL")]
    if failed:
        per = [f"{sum(r.direction == d for r in failed)} of {sum(r.direction == d for r in series.runs)} {d}"
               for d in directions]
        first = min(failed, key=lambda r: r.amplitude_deg)
        series.verdict = (f"FAIL ({', '.join(per)} runs; the first at {first.factor:.1f} A = "
                          f"{first.amplitude_deg:.1f} deg)")
    elif all(v.startswith("PASS") for v in verdicts):
        series.verdict = "PASS"
    else:
        series.verdict = "n/a (" + next(v for v in verdicts if not v.startswith(("PASS", "FAIL"))) + ")"
    return series


CORNERS = ("fl", "fr", "rl", "rr")
BRAKE_INPUTS = [f"wheel.{c}.brakeTorque" for c in CORNERS]
# Seconds of steady driving before the brakes go on (ISO 7975 and ISO 14512 start from a
# steady state), and the time after brake onset at which ISO 7975 takes its values.
SETTLE_S = 5.0
ISO7975_T = 1.0
BRAKE_RECORD = ["body.speed", "body.ax", "body.ay", "body.yawRate", "body.heading", "body.X", "body.Y",
                "body.sideslip", "steer.appliedSteeringWheelAngle"] + [f"tyre.{c}.Fx" for c in CORNERS] + \
               [f"wheel.{c}.omega" for c in CORNERS] + [f"wheel.{c}.appliedBrakeTorque" for c in CORNERS]


def _brake_plant(fmu, base):
    """Mass, static front load share, rolling radii and wheel inertias per axle, tracks, yaw
    inertia: what open-loop brake torques for a deceleration and the yaw moment need."""
    names = ["vehicle.mass", "vehicle.cgToFront", "vehicle.wheelbase", "wheel.front.rollingRadius",
             "wheel.rear.rollingRadius", "wheel.front.inertia", "wheel.rear.inertia", "susp.front.track",
             "susp.rear.track", "vehicle.IzzTotal", "steer.ratio"]
    return fmu.values(base, names)


def brake_torques(plant, deceleration):
    """Brake torques (N m, fl fr rl rr) that give the deceleration (m/s^2) on a straight road
    with the brake force split by static axle load, as a fixed brake balance does; each
    wheel's torque also decelerates its spin inertia (J_w a / R_e^2 of force)."""
    m = plant["vehicle.mass"]
    front = 1.0 - plant["vehicle.cgToFront"] / plant["vehicle.wheelbase"]
    out = []
    for c in CORNERS:
        ax = "front" if c[0] == "f" else "rear"
        r = plant[f"wheel.{ax}.rollingRadius"]
        share = front if ax == "front" else 1.0 - front
        force = 0.5 * m * deceleration * share + plant[f"wheel.{ax}.inertia"] * deceleration / r ** 2
        out.append(force * r)
    return out


def _brake_input(fmu, sv, torques, t_on, t_end):
    """fmpy input of every FMU input (fmpy warns of any it is not given): the brake torques
    zero until `t_on`, then `torques` held (a step); the others constant at their start
    values in `sv` (or the model description's)."""
    names = fmu.names("input")
    const = [float(sv.get(n, fmu.start(n))) for n in names]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    brake = {n: k for k, n in enumerate(BRAKE_INPUTS)}

    def row(t, on):
        return (t, *[(torques[brake[n]] if on else 0.0) if n in brake else c for n, c in zip(names, const)])
    return np.array([row(0.0, False), row(t_on, False), row(t_on, True), row(t_end, True)], dtype=dtype)


def _at(res, name, t):
    return float(np.interp(t, res["time"], res[name]))


@dataclass
class BrakingInTurnRun:
    deceleration_cmd: float        # m/s^2, the brake torques' straight-road deceleration
    mean_deceleration: float       # m/s^2, -mean a_x over the ISO 7975 interval
    yaw_rate_ratio: float          # yaw rate / (speed / R) at t0 + 1 s: 1 keeps the circle
    ay_ratio: float                # a_y(t0 + 1 s) / a_y(t0)
    yaw_angle_deviation_deg: float  # heading change less that of the initial circle at the speed driven
    path_deviation_m: float        # distance from the initial circle at t0 + 1 s, + outside
    sideslip_change_deg: float
    locked_wheels: list


@dataclass
class BrakingInTurn:
    vehicle: str
    radius_m: float
    speed_kmh: float
    ay0_g: float
    steering_wheel_angle_deg: float
    radius_reached_m: float
    runs: list = field(default_factory=list)

    def lines(self):
        out = [f"vehicle              {self.vehicle}",
               f"procedure            braking in a turn (ISO 7975), steering held, throttle released at the brake",
               f"initial circle       R {self.radius_m:.1f} m (reached {self.radius_reached_m:.2f} m), "
               f"{self.speed_kmh:.1f} km/h, a_y {self.ay0_g:.3f} g, steering {self.steering_wheel_angle_deg:.1f} deg",
               f"values at            {ISO7975_T:g} s after brake onset",
               "decel. cmd m/s2  mean decel. m/s2  yaw rate ratio  a_y ratio  yaw dev. deg  path dev. m  "
               "slip change deg  locked"]
        for r in self.runs:
            out.append(f"{r.deceleration_cmd:15.2f}  {r.mean_deceleration:16.3f}  {r.yaw_rate_ratio:14.3f}  "
                       f"{r.ay_ratio:9.3f}  {r.yaw_angle_deviation_deg:12.2f}  {r.path_deviation_m:11.3f}  "
                       f"{r.sideslip_change_deg:15.2f}  {','.join(r.locked_wheels) or '-'}")
        return out

    def as_dict(self):
        return asdict(self)


def _steady_base(fmu, base, steer, speed):
    return {**base, "vehicle.initialSpeed": speed, "manoeuvre.kind": fmu.item("manoeuvre.kind", "external"),
            "steer.steeringWheelAngle": steer}


def steer_for_radius(fmu, base, radius, speed, tol=1e-3):
    """Steering-wheel angle (rad) for a steady circle of `radius` (m, + left) at `speed`
    (m/s, held): the angle scaled by the radius ratio until the radius is within `tol`.
    Returns (angle, radius reached)."""
    plant = _brake_plant(fmu, base)
    steer = plant["steer.ratio"] * plant["vehicle.wheelbase"] / radius * 1.5
    hold = {"speed.mode": fmu.item("speed.mode", "hold")}
    for _ in range(12):
        res = fmu.run({**_steady_base(fmu, base, steer, speed), **hold}, SETTLE_S, ["body.speed", "body.yawRate"], 0.05)
        r, u = float(res["body.yawRate"][-1]), float(res["body.speed"][-1])
        if not r * radius > 0:
            raise ToolkitError(f"no steady turn of radius {radius} m at {speed * 3.6:.1f} km/h (yaw rate {r:.3g} rad/s)")
        reached = u / r
        if abs(reached / radius - 1.0) < tol:
            return steer, reached
        steer *= reached / radius
    raise ToolkitError(f"no steady circle of {radius} m at {speed * 3.6:.1f} km/h within 12 runs: the vehicle is "
                       "at its limit there")


def braking_in_turn(fmu, vehicle="passengerCar", radius=100.0, ay=5.0, decelerations=(0.0, 2.0, 4.0, 6.0),
                    params=None):
    """ISO 7975: a steady circle of `radius` (m) at lateral acceleration `ay` (m/s^2), then at
    t0 the throttle released and the brakes applied with open-loop torques for each of
    `decelerations` (m/s^2), the steering held. The values at t0 + 1 s: the yaw rate against
    that of the initial circle at the speed driven (v/R), the a_y ratio, the yaw angle
    deviation from the initial circle, the path deviation from it, the mean deceleration."""
    from .scenario import vehicle_label, vehicle_values
    params = dict(params or {})
    for k in params:
        if k.startswith(("manoeuvre.", "speed.")) or k in ("vehicle.initialSpeed", "steer.steeringWheelAngle") \
                or k in BRAKE_INPUTS:
            raise ToolkitError(f"{k}: set by the procedure itself")
    if not (radius > 0 and ay > 0):
        raise ToolkitError("the radius and the lateral acceleration must be > 0")
    for d in decelerations:
        if not (0 <= d <= 15):
            raise ToolkitError(f"deceleration {d} m/s2: must lie in [0, 15]")
    base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in params.items() if k != "vehicle.file"}}
    speed = math.sqrt(ay * radius)
    steer, reached = steer_for_radius(fmu, base, radius, speed)
    plant = _brake_plant(fmu, base)
    t0, t_end = SETTLE_S, SETTLE_S + ISO7975_T + 0.5
    out = BrakingInTurn(vehicle_label(fmu, vehicle, base), radius, speed * 3.6, ay / G, math.degrees(steer), reached)
    for d in decelerations:
        sv = {**_steady_base(fmu, base, steer, speed), "speed.mode": fmu.item("speed.mode", "releaseAtStart"),
              "manoeuvre.startTime": t0}
        res = fmu.run(sv, t_end, BRAKE_RECORD, 0.01, input=_brake_input(fmu, sv, brake_torques(plant, d), t0, t_end))
        if fmu.last_run.ended_at is not None:
            raise ToolkitError(f"braking at {d} m/s2: the FMU ended the run at {fmu.last_run.ended_at:.2f} s "
                               f"({fmu.last_run.reason()})")
        tn = t0 + ISO7975_T
        t = np.asarray(res["time"])
        sel = (t >= t0) & (t <= tn)
        v = np.asarray(res["body.speed"])
        # The initial circle, at the speed driven: heading rate v / R; its centre from the
        # position and course at t0 (course = heading + sideslip).
        ref_heading = float(np.trapezoid(v[sel], t[sel])) / reached
        course = _at(res, "body.heading", t0) + _at(res, "body.sideslip", t0)
        cx = _at(res, "body.X", t0) - reached * math.sin(course)
        cy = _at(res, "body.Y", t0) + reached * math.cos(course)
        dist = math.hypot(_at(res, "body.X", tn) - cx, _at(res, "body.Y", tn) - cy)
        locked = [c for c in CORNERS if np.min(np.abs(np.asarray(res[f"wheel.{c}.omega"])[sel])) < 0.5]
        out.runs.append(BrakingInTurnRun(
            d, -float(np.mean(np.asarray(res["body.ax"])[sel])),
            _at(res, "body.yawRate", tn) / (_at(res, "body.speed", tn) / reached),
            _at(res, "body.ay", tn) / _at(res, "body.ay", t0),
            math.degrees(_at(res, "body.heading", tn) - _at(res, "body.heading", t0) - ref_heading),
            dist - reached,
            math.degrees(_at(res, "body.sideslip", tn) - _at(res, "body.sideslip", t0)), locked))
    return out


@dataclass
class SplitMu:
    vehicle: str
    speed_kmh: float
    high_side: str
    friction_high: float
    friction_low: float
    deceleration_cmd: float
    mean_deceleration: float       # over the first 2 s of braking, or to standstill
    yaw_moment_nm: float           # of the tyres' longitudinal forces, mean over the first 1 s (ISO 8855, + left)
    peak_yaw_rate_deg_s: float     # signed: the largest |r| in the first 2 s
    yaw_angle_1s_deg: float
    yaw_angle_2s_deg: float
    lateral_displacement_2s_m: float
    locked_wheels: list

    def lines(self):
        return [
            f"vehicle              {self.vehicle}",
            f"procedure            split-mu straight-line braking (ISO 14512), steering held straight",
            f"surface              {self.high_side} wheels friction {self.friction_high:g}, other side "
            f"{self.friction_low:g}, {self.speed_kmh:.1f} km/h",
            f"brake                {self.deceleration_cmd:.2f} m/s2 commanded (fixed balance by static axle "
            f"load), mean {self.mean_deceleration:.3f} m/s2",
            f"yaw moment           {self.yaw_moment_nm:.0f} N.m from the longitudinal forces, mean over the first "
            f"1 s (+ = to the left)",
            f"peak yaw rate        {self.peak_yaw_rate_deg_s:.2f} deg/s",
            f"yaw angle            {self.yaw_angle_1s_deg:.2f} deg at 1 s, {self.yaw_angle_2s_deg:.2f} deg at 2 s",
            f"lateral displacement {self.lateral_displacement_2s_m:.3f} m at 2 s (+ = to the left)",
            f"locked wheels        {', '.join(self.locked_wheels) or 'none'}",
        ]

    def as_dict(self):
        return asdict(self)


def split_mu(fmu, vehicle="passengerCar", speed=100 / 3.6, friction_high=1.0, friction_low=0.3,
             deceleration=3.0, high_side="left", params=None):
    """ISO 14512: straight-line braking with the wheels of `high_side` on friction scale
    `friction_high` and the others on `friction_low` (road.*.frictionScale), steering held
    straight, open-loop brake torques for `deceleration` (m/s^2) from t0. The yaw moment of
    the tyres' longitudinal forces, M_z = sum(-y_i F_x,i) with y = +track/2 on the left
    (ISO 8855), turns the vehicle towards the high-friction side."""
    from .scenario import vehicle_label, vehicle_values
    params = dict(params or {})
    fixed = ("vehicle.initialSpeed", "steer.steeringWheelAngle", *BRAKE_INPUTS,
             *(f"road.{c}.frictionScale" for c in CORNERS))
    for k in params:
        if k.startswith(("manoeuvre.", "speed.")) or k in fixed:
            raise ToolkitError(f"{k}: set by the procedure itself")
    if high_side not in ("left", "right"):
        raise ToolkitError(f"high-friction side '{high_side}': left or right")
    for name, x in (("high", friction_high), ("low", friction_low)):
        try:
            fmu.check_value("road.fl.frictionScale", x)
        except ToolkitError as e:
            raise ToolkitError(f"friction of the {name} side: {e}") from None
    if not 0 <= deceleration <= 15:
        raise ToolkitError(f"deceleration {deceleration} m/s2: must lie in [0, 15]")
    base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in params.items() if k != "vehicle.file"}}
    left = high_side == "left"
    mu = {c: (friction_high if (c[1] == "l") == left else friction_low) for c in CORNERS}
    plant = _brake_plant(fmu, base)
    t0 = SETTLE_S
    t_end = t0 + 2.0
    sv = {**_steady_base(fmu, base, 0.0, speed), "speed.mode": fmu.item("speed.mode", "releaseAtStart"),
          "manoeuvre.startTime": t0, **{f"road.{c}.frictionScale": mu[c] for c in CORNERS}}
    res = fmu.run(sv, t_end, BRAKE_RECORD, 0.01, input=_brake_input(fmu, sv, brake_torques(plant, deceleration), t0, t_end))
    t = np.asarray(res["time"])
    v = np.asarray(res["body.speed"])
    moving = (t >= t0) & (v > 0.5)
    sel = moving & (t <= t_end)
    first = moving & (t <= t0 + 1.0)
    y_of = {"fl": plant["susp.front.track"] / 2, "fr": -plant["susp.front.track"] / 2,
            "rl": plant["susp.rear.track"] / 2, "rr": -plant["susp.rear.track"] / 2}
    mz = float(np.mean(sum(-y_of[c] * np.asarray(res[f"tyre.{c}.Fx"])[first] for c in CORNERS)))
    r = np.asarray(res["body.yawRate"])[sel]
    psi0 = _at(res, "body.heading", t0)
    # Lateral displacement across the initial heading (the run starts straight along X).
    y_lat = -math.sin(psi0) * (_at(res, "body.X", t_end) - _at(res, "body.X", t0)) + \
        math.cos(psi0) * (_at(res, "body.Y", t_end) - _at(res, "body.Y", t0))
    locked = [c for c in CORNERS if np.min(np.abs(np.asarray(res[f"wheel.{c}.omega"])[sel])) < 0.5]
    return SplitMu(vehicle_label(fmu, vehicle, base), speed * 3.6, high_side, friction_high, friction_low,
                   deceleration, -float(np.mean(np.asarray(res["body.ax"])[sel])), mz,
                   math.degrees(float(r[np.argmax(np.abs(r))])),
                   math.degrees(_at(res, "body.heading", t0 + 1.0) - psi0),
                   math.degrees(_at(res, "body.heading", t_end) - psi0), y_lat, locked)


@dataclass
class ConstantRadiusPoint:
    ay: float                      # m/s^2, measured
    speed_kmh: float
    steering_wheel_angle_deg: float
    radius_m: float                # reached: u / r
    roll_deg: float
    sideslip_deg: float
    cross_track_error_m: float = 0.0   # the Driver's, positive left of the path


@dataclass
class ConstantRadius:
    vehicle: str
    radius_m: float
    steering_ratio: float
    points: list = field(default_factory=list)
    steering_gradient_deg_per_ms2: float = None   # d(delta_sw)/d(a_y) over the linear range
    understeer_gradient_deg_g: float = None       # at the road wheels: gradient / i_s, per g
    roll_gradient_deg_g: float = None
    sideslip_gradient_deg_g: float = None
    fit_range: tuple = (0.0, 4.0)
    not_steady: str = None                        # the first a_y the controller could not hold, and why
    driver: str = "fmu"                           # fmu: Driver.fmu; toolkit: the curvature controller

    def lines(self):
        by = ("the Driver FMU (path following, speed through the wheel torques)" if self.driver == "fmu"
              else "a curvature controller, speed held by the FMU")
        out = [f"vehicle              {self.vehicle}",
               f"procedure            steady-state circular driving, constant radius {self.radius_m:.0f} m (ISO 4138), "
               f"speed in steps, driven by {by}",
               "a_y m/s2  speed km/h  steering deg  radius m  roll deg  sideslip deg  path error m"]
        for p in self.points:
            out.append(f"{p.ay:8.2f}  {p.speed_kmh:10.1f}  {p.steering_wheel_angle_deg:12.2f}  {p.radius_m:8.2f}  "
                       f"{p.roll_deg:8.2f}  {p.sideslip_deg:12.2f}  {p.cross_track_error_m:12.3f}")
        if self.not_steady:
            out.append(f"not steady           {self.not_steady}")
        out += [f"fitted over          a_y {self.fit_range[0]:g}-{self.fit_range[1]:g} m/s2",
                f"steering gradient    {self.steering_gradient_deg_per_ms2:.3f} deg per m/s2 at the steering wheel",
                f"understeer gradient  {self.understeer_gradient_deg_g:.3f} deg/g (road wheels less L/R of the radius "
                f"driven, steering ratio {self.steering_ratio:g})",
                f"roll gradient        {self.roll_gradient_deg_g:.3f} deg/g",
                f"sideslip gradient    {self.sideslip_gradient_deg_g:.3f} deg/g"]
        return out

    def as_dict(self):
        return asdict(self)


# Curvature controller of the constant-radius procedure, per unit of i_s L (the steering-wheel
# angle per curvature of the kinematic turn): proportional 1, integral 2 1/s. The loop gain
# is then about L / (L + K u^2) < 1 and the integral removes the understeer part within a few
# seconds; the communication step is 10 ms, well inside the yaw response (0.1-0.3 s).
RADIUS_KP, RADIUS_KI = 1.0, 2.0
RADIUS_STEP = 0.01
RADIUS_SETTLE_S = 10.0
RADIUS_AVERAGE_S = 1.0


def _hold_radius(fmu, sv, radius, ratio, wheelbase, speed):
    """One run at a held `speed` with the steering closed on the curvature r / u = 1 / radius
    through fmpy's FMU2Slave; returns the means over the last second and the spread of the
    steering there (rad)."""
    from fmpy.simulation import apply_start_values
    slave = fmu._instantiate()
    var = fmu.variables
    try:
        slave.setupExperiment(startTime=0.0, stopTime=RADIUS_SETTLE_S)
        apply_start_values(slave, fmu.md, {k: fmu.check_value(k, v) for k, v in sv.items()})
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        names = ["body.yawRate", "body.speed", "body.ay", "body.roll", "body.sideslip"]
        vrs = [var[n].valueReference for n in names]
        steer_vr = var["steer.steeringWheelAngle"].valueReference
        gain = ratio * wheelbase
        integral = 0.0
        n = int(round(RADIUS_SETTLE_S / RADIUS_STEP))
        keep = int(round(RADIUS_AVERAGE_S / RADIUS_STEP))
        rows = []
        for k in range(n):
            r, u, ay, roll, beta = slave.getReal(vrs)
            e = 1.0 / radius - r / max(u, 0.1)
            delta = gain * (1.0 / radius + RADIUS_KP * e + RADIUS_KI * integral)
            integral += e * RADIUS_STEP
            if k >= n - keep:
                rows.append((delta, r, u, ay, roll, beta))
            slave.setReal([steer_vr], [delta])
            status = slave.doStep(currentCommunicationPoint=k * RADIUS_STEP, communicationStepSize=RADIUS_STEP)
            if status not in (0, None):
                raise ToolkitError(f"the FMU ended the constant-radius run at {k * RADIUS_STEP:.2f} s")
        slave.terminate()
    except Exception as e:
        if isinstance(e, ToolkitError):
            raise
        raise ToolkitError(f"the FMU stopped the constant-radius run at {speed * 3.6:.1f} km/h: {e}") from None
    finally:
        slave.freeInstance()
    a = np.asarray(rows)
    return a.mean(axis=0), float(np.ptp(a[:, 0]))


# The Driver FMU's constant-radius course (ISO 4138 with a path follower): a straight entry,
# then the circle; the point is taken over the last second of DRIVER_CIRCLE_S on the circle.
DRIVER_ENTRY_M = 30.0
DRIVER_CIRCLE_S = 12.0
DRIVER_STEP = 0.005
DRIVER_WIDTH_OVER_TRACK = 0.25  # the vehicle width the Driver's footprint needs (as systems.py)


def _driver_point(fmu, driver_fmu, base, v, radius, u):
    """One constant-radius point with Chassis.fmu and Driver.fmu co-simulated (the toolkit's
    runner, fixed step over FMU2Slave): means over the last second and the steering spread."""
    from .cosim import Component, System, cosimulate
    from .systems import wire_driver
    track = v["susp.front.track"]
    driver = {"course.kind": "constantRadius", "course.radius": radius, "course.entry": DRIVER_ENTRY_M,
              "course.laps": min(1000.0, (u * DRIVER_CIRCLE_S + 50.0) / (2 * math.pi * abs(radius))),
              "speed.target": u, "speed.coastInCourse": False, "vehicle.width": track + DRIVER_WIDTH_OVER_TRACK,
              "vehicle.wheelbase": v["vehicle.wheelbase"], "vehicle.cgToFrontEnd": v["vehicle.cgToFront"] + 0.9,
              "vehicle.length": v["vehicle.wheelbase"] + 1.8, "steer.ratio": v["steer.ratio"],
              "vehicle.mass": v["vehicle.mass"], "wheel.rollingRadius": v["wheel.rear.rollingRadius"],
              "drive.frontShare": v["speed.frontDriveShare"]}
    chassis = {**base, "vehicle.initialSpeed": u, "speed.mode": "external", "manoeuvre.kind": "external"}
    stop = DRIVER_ENTRY_M / u + DRIVER_CIRCLE_S
    system = System("constant_radius", f"ISO 4138 constant radius {radius:g} m at {u * 3.6:.1f} km/h",
                    [Component("chassis", str(fmu.path), chassis), Component("driver", str(driver_fmu), driver)],
                    wire_driver("driver"), stop, DRIVER_STEP)
    names = ["steer.appliedSteeringWheelAngle", "body.yawRate", "body.speed", "body.ay", "body.roll", "body.sideslip"]
    res = cosimulate(system, record=[f"chassis.{n}" for n in names] + ["driver.path.crossTrackError"])
    if res.stopped_at is not None:
        raise ToolkitError(f"the constant-radius run at {u * 3.6:.1f} km/h stopped at {res.stopped_at:.2f} s: "
                           f"{res.reason}")
    last = res.frame[res.frame["time"] > stop - RADIUS_AVERAGE_S]
    means = [float(last[f"chassis.{n}"].mean()) for n in names]
    return means, float(np.ptp(last[f"chassis.{names[0]}"])), float(last["driver.path.crossTrackError"].mean())

def constant_radius(fmu, vehicle="passengerCar", radius=100.0, ays=(0.5, 1, 2, 3, 4, 5, 6, 7), params=None,
                    fit_range=(0.0, 4.0), driver="fmu"):
    """ISO 4138 constant radius: for each lateral acceleration in `ays` (m/s^2), a run at the
    speed sqrt(a_y R) on the circle, averaged over its last second. `driver`: "fmu", the
    Driver FMU beside the Chassis FMU on its constant-radius course (path following, its PI
    speed control through the wheel torques), co-simulated by the toolkit's runner; or
    "toolkit", a PI curvature controller in the toolkit through fmpy's FMU2Slave with the
    FMU's own speed hold, which keeps the radius exactly. The understeer gradient is the slope
    of the road-wheel angle less the kinematic angle L/R of the radius driven, over a_y
    (Allen eq 9): on a constant radius the kinematic angle barely changes."""
    from .scenario import vehicle_label, vehicle_values
    params = dict(params or {})
    for k in params:
        if k.startswith(("manoeuvre.", "speed.")) or k in ("vehicle.initialSpeed", "steer.steeringWheelAngle"):
            raise ToolkitError(f"{k}: set by the procedure itself")
    if not radius > 0:
        raise ToolkitError(f"radius {radius} m: must be > 0")
    if driver not in ("fmu", "toolkit"):
        raise ToolkitError(f"driver '{driver}': fmu (the Driver FMU) or toolkit (a curvature controller)")
    driver_fmu = fmu.path.parent / "Driver.fmu"
    if driver == "fmu" and not driver_fmu.is_file():
        raise ToolkitError(f"{driver_fmu} not found: build it with tools/build-fmu, or use the toolkit's curvature "
                           "controller (--driver toolkit)")
    if any(ay <= 0 for ay in ays):
        raise ToolkitError(f"lateral accelerations {ays} m/s2: each must be > 0")
    base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in params.items() if k != "vehicle.file"}}
    plant = {**_brake_plant(fmu, base), **fmu.values(base, ["speed.frontDriveShare"])}
    ratio, wheelbase = plant["steer.ratio"], plant["vehicle.wheelbase"]
    out = ConstantRadius(vehicle_label(fmu, vehicle, base), radius, ratio, fit_range=tuple(fit_range), driver=driver)
    for ay in sorted(ays):
        u = math.sqrt(ay * radius)
        if driver == "fmu":
            (delta, r, speed, ay_m, roll, beta), spread, cte = _driver_point(fmu, driver_fmu, base, plant, radius, u)
        else:
            sv = {**_steady_base(fmu, base, 0.0, u), "speed.mode": fmu.item("speed.mode", "hold")}
            (delta, r, speed, ay_m, roll, beta), spread = _hold_radius(fmu, sv, radius, ratio, wheelbase, u)
            cte = 0.0
        reached = speed / r if r else math.inf
        if abs(reached / radius - 1) > 0.01 or spread > math.radians(0.5):
            out.not_steady = (f"a_y {ay:g} m/s2 at {u * 3.6:.1f} km/h: radius {reached:.1f} m, steering spread "
                              f"{math.degrees(spread):.2f} deg over the last second (the limit of the vehicle)")
            break
        out.points.append(ConstantRadiusPoint(ay_m, speed * 3.6, math.degrees(delta), reached, math.degrees(roll),
                                              math.degrees(beta), cte))
    fit = [p for p in out.points if fit_range[0] <= p.ay <= fit_range[1]]
    if len(fit) < 2:
        raise ToolkitError(f"fewer than two steady points in the fit range a_y {fit_range[0]:g}-{fit_range[1]:g} m/s2")
    x = np.array([p.ay for p in fit])
    slope = lambda y: float(np.polyfit(x, np.array(y), 1)[0])  # noqa: E731 - per m/s^2
    out.steering_gradient_deg_per_ms2 = slope([p.steering_wheel_angle_deg for p in fit])
    out.understeer_gradient_deg_g = slope([p.steering_wheel_angle_deg / ratio - math.degrees(wheelbase / p.radius_m)
                                           for p in fit]) * G
    out.roll_gradient_deg_g = slope([p.roll_deg for p in fit]) * G
    out.sideslip_gradient_deg_g = slope([p.sideslip_deg for p in fit]) * G
    return out


# ISO 7401: the step reaches a steady lateral acceleration of 4 m/s^2 (the standard's
# reference level), steered at 500 deg/s (10-90 % of the angle well inside its 0.15 s); the
# frequency response is evaluated up to 2 Hz (pulse and random steer) and read at 1 Hz for
# the phase delays.
ISO7401_AY = 4.0
ISO7401_STEP_RATE = math.radians(500.0)
ISO7401_FREQUENCIES = (0.2, 0.5, 1.0, 1.5, 2.0)
ISO7401_RANDOM_S = 60.0
ISO7401_SEGMENT_S = 10.0


@dataclass
class Iso7401:
    vehicle: str
    speed_kmh: float
    step_amplitude_deg: float
    steady_ay: float                 # m/s^2
    yaw_rate_gain: float             # steady yaw rate / steering-wheel angle, 1/s
    ay_gain: float                   # steady a_y / steering-wheel angle, m/s^2 per rad
    yaw_response_time_s: float       # 50 % of the steer to 90 % of the steady yaw rate
    yaw_peak_response_time_s: float  # 50 % of the steer to the peak yaw rate
    yaw_overshoot_pct: float
    ay_response_time_s: float
    pulse: dict = field(default_factory=dict)    # f Hz -> (|H| 1/s, phase deg) of yaw rate
    random: dict = field(default_factory=dict)
    random_coherence_min: float = None
    resonance_hz: float = None                   # the peak of the random steer's |H|, None if |H| only falls
    resonance_ratio: float = None                # |H| there over |H| at the band's start
    yaw_phase_1hz_deg: float = None
    ay_phase_1hz_deg: float = None

    def lines(self):
        out = [f"vehicle              {self.vehicle}",
               f"procedure            ISO 7401 lateral transient response at {self.speed_kmh:.1f} km/h, speed held",
               f"step                 {self.step_amplitude_deg:.1f} deg at 500 deg/s, steady a_y {self.steady_ay:.2f} m/s2",
               f"yaw-rate gain        {self.yaw_rate_gain:.4f} 1/s (steady yaw rate / steering-wheel angle)",
               f"a_y gain             {self.ay_gain:.3f} m/s2 per rad",
               f"yaw response time    {self.yaw_response_time_s:.3f} s (50 % steer to 90 % of the steady yaw rate)",
               f"yaw peak time        {self.yaw_peak_response_time_s:.3f} s, overshoot {self.yaw_overshoot_pct:.1f} %",
               f"a_y response time    {self.ay_response_time_s:.3f} s",
               "frequency Hz   pulse |H| 1/s  phase deg   random |H| 1/s  phase deg"]
        for f in ISO7401_FREQUENCIES:
            (hp, pp), (hr, pr) = self.pulse[f], self.random[f]
            out.append(f"{f:12.1f}   {hp:13.4f}  {pp:9.1f}   {hr:14.4f}  {pr:9.1f}")
        res = ("none (|H| falls over the band)" if self.resonance_hz is None
               else f"{self.resonance_hz:.2f} Hz, ratio {self.resonance_ratio:.2f}")
        out += [f"random steer         coherence >= {self.random_coherence_min:.3f} over 0.1-2 Hz; resonance {res}",
                f"phase delay at 1 Hz  yaw rate {-self.yaw_phase_1hz_deg:.1f} deg, a_y {-self.ay_phase_1hz_deg:.1f} deg "
                "(random steer)"]
        return out

    def as_dict(self):
        d = asdict(self)
        d["pulse"] = {str(k): v for k, v in self.pulse.items()}
        d["random"] = {str(k): v for k, v in self.random.items()}
        return d


def _step(fmu, base, amplitude):
    sv = {**base, "manoeuvre.kind": fmu.item("manoeuvre.kind", "step"), "manoeuvre.amplitude": amplitude,
          "manoeuvre.rate": ISO7401_STEP_RATE, "manoeuvre.startTime": 1.0, "speed.mode": fmu.item("speed.mode", "hold")}
    return fmu.run(sv, 6.0, ["steer.appliedSteeringWheelAngle", "body.yawRate", "body.ay"], 1e-3)


def response_times(t, y, t50):
    """ISO 7401 step: (steady value, time from 50 % steer `t50` to 90 % of it, time to the
    peak, overshoot in %) of a response `y` that settles by its last second."""
    t, y = np.asarray(t), np.asarray(y)
    ss = float(np.mean(y[t > t[-1] - 1.0]))
    k90 = np.nonzero(y >= 0.9 * ss)[0][0]
    k = int(np.argmax(y))
    return ss, float(t[k90] - t50), float(t[k] - t50), 100.0 * (y[k] - ss) / ss


def iso7401(fmu, vehicle="passengerCar", speed=80 / 3.6, params=None):
    """ISO 7401 at a held `speed`: the step to a steady 4 m/s^2 (its amplitude scaled from a
    first step), then a 0.4 s pulse of the same amplitude and a 60 s random steer of RMS a
    quarter of it over 0.1-2 Hz; the step's gains and response times, the yaw-rate frequency
    response of pulse and random steer, the random steer's resonance and phase delays."""
    from .scenario import vehicle_label, vehicle_values
    from .simulate import MANOEUVRES, simulate
    params = dict(params or {})
    refuse_names = [k for k in params if k.startswith(("manoeuvre.", "speed.")) or k == "vehicle.initialSpeed"]
    if refuse_names:
        raise ToolkitError(f"{refuse_names[0]}: set by the procedure itself")
    base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in params.items() if k != "vehicle.file"},
            "vehicle.initialSpeed": speed}
    amp = math.radians(20.0)
    for _ in range(2):
        res = _step(fmu, base, amp)
        ay_ss = float(np.mean(np.asarray(res["body.ay"])[np.asarray(res["time"]) > 5.0]))
        if not ay_ss > 0:
            raise ToolkitError(f"the step of {math.degrees(amp):.1f} deg gives no steady lateral acceleration")
        amp *= ISO7401_AY / ay_ss
    res = _step(fmu, base, amp)
    t = np.asarray(res["time"])
    t50 = 1.0 + 0.5 * amp / ISO7401_STEP_RATE
    r_ss, r_t90, r_peak, r_over = response_times(t, res["body.yawRate"], t50)
    ay_ss, ay_t90, _, _ = response_times(t, res["body.ay"], t50)
    out = Iso7401(vehicle_label(fmu, vehicle, base), speed * 3.6, math.degrees(amp), ay_ss, r_ss / amp, ay_ss / amp,
                  r_t90, r_peak, r_over, ay_t90)
    rec = ["steer.appliedSteeringWheelAngle", "body.yawRate", "body.ay"]
    common = {k: v for k, v in base.items() if k != "vehicle.initialSpeed"}
    pulse, _ = simulate(None, "pulse", speed, amp, common, fmu=fmu, record=rec, output_interval=0.005)
    f, h, ph, _ = transfer_function(pulse["time"], pulse[rec[0]], pulse[rec[1]], (0.05, 2.5))
    out.pulse = {x: (float(np.interp(x, f, h)), float(np.interp(x, f, ph))) for x in ISO7401_FREQUENCIES}
    band = (MANOEUVRES["random-steer"].settings["manoeuvre.sweepStartFrequency"],
            MANOEUVRES["random-steer"].settings["manoeuvre.sweepEndFrequency"])
    rnd, _ = simulate(None, "random-steer", speed, amp / 4, {**common, "manoeuvre.sweepDuration": ISO7401_RANDOM_S},
                      fmu=fmu, record=rec, output_interval=0.01)
    f, h, ph, coh = transfer_function(rnd["time"], rnd[rec[0]], rnd[rec[1]], band, segment=ISO7401_SEGMENT_S)
    out.random = {x: (float(np.interp(x, f, h)), float(np.interp(x, f, ph))) for x in ISO7401_FREQUENCIES}
    out.random_coherence_min = float(np.min(coh))
    k = int(np.argmax(h))
    if k > 0:
        out.resonance_hz, out.resonance_ratio = float(f[k]), float(h[k] / h[0])
    out.yaw_phase_1hz_deg = float(np.interp(1.0, f, ph))
    fa, _, pha, _ = transfer_function(rnd["time"], rnd[rec[0]], rnd[rec[2]], band, segment=ISO7401_SEGMENT_S)
    out.ay_phase_1hz_deg = float(np.interp(1.0, fa, pha))
    return out
