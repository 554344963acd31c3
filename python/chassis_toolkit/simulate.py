"""`simulate`: run a built-in manoeuvre on a vehicle through fmpy and summarise it from the
FMU's own monitors (exact whatever the output interval).

The summary is computed from the result of the run alone (`summarise(fmu, res, case)`): the
monitors, the parameters the FMU ran with and the criteria times are recorded in it, so a
batch runner gets the same summary from the same result."""
from dataclasses import asdict, dataclass, field
import math

from .fmu import ChassisFMU, ToolkitError, final
from .reference import reference_angle
from .scenario import (AMPLITUDE_FACTOR, CORNERS, NHTSA_J_TURN_FACTOR, G, check_surface, conditions, stop_reason,  # noqa: F401
                       vehicle_label, vehicle_values)

# Signals recorded for the CSV and the figure.
RECORD = [
    "steer.appliedSteeringWheelAngle", "body.speed", "body.ax", "body.ay", "body.yawRate", "body.roll",
    "body.pitch", "body.sideslip", "axle.front.LTR", "axle.rear.LTR", "body.X", "body.Y",
] + [f"tyre.{c}.eta" for c in CORNERS] + [f"tyre.{c}.Fz" for c in CORNERS] + [f"tyre.{c}.contactGap" for c in CORNERS]
EVENTS = {"ltrLiftOff": "|LTR| = 1", "twoWheelLiftOff": "two-wheel lift-off", "spinOut": "spin-out"}
EVENT_TIMES = {"ltrLiftOff": "monitor.timeLTRLiftOff", "twoWheelLiftOff": "monitor.timeTwoWheelLiftOff",
               "spinOut": "monitor.timeSpinOut"}
EVENT_STATE = ("ay", "steeringWheelAngle", "speed", "roll")
PEAKS = ["maxAbsAy", "maxAbsRoll", "maxAbsYawRate", "maxAbsSideslip", "front.maxAbsLTR", "rear.maxAbsLTR", "maxEta"]
MONITORS = (
    [f"monitor.{p}" for p in PEAKS] + [f"monitor.beforeLiftOff.{p}" for p in PEAKS]
    + ["monitor.twoWheelLiftOff", "monitor.mechanism", "monitor.timeLTRWarning", "monitor.timeEtaSaturation"]
    + list(EVENT_TIMES.values()) + [f"monitor.{e}.{q}" for e in EVENTS for q in EVENT_STATE]
    + ["monitor.swd.peakYawRate", "monitor.swd.yawRateRatio1000", "monitor.swd.yawRateRatio1750",
       "monitor.swd.lateralDisplacement"]
)
# Parameters recorded with the run, so the summary states what the FMU ran with.
RAN_WITH = [
    "vehicle.initialSpeed", "vehicle.mass", "manoeuvre.kind", "manoeuvre.startTime", "manoeuvre.amplitude",
    "manoeuvre.rate", "manoeuvre.dwellTime", "manoeuvre.frequency", "manoeuvre.endTime", "speed.mode",
    "monitor.swd.time1000", "monitor.swd.time1750", "monitor.swd.timeLateralDisplacement",
]
# FMVSS 126 S5.2 (49 CFR 571.126): yaw-rate ratios at 1.0 s and 1.75 s after completion of
# steer, lateral displacement 1.07 s after the beginning of steer; the standard covers
# vehicles of GVWR up to 4536 kg, the displacement limit is 1.83 m up to 3500 kg GVWR and
# 1.52 m above, and applies to runs of 5 A or more. Tests at 80 +- 2 km/h, 0.7 Hz, 0.5 s dwell.
SWD_RATIO_LIMITS = (0.35, 0.20)
SWD_GVWR_MAX = 4536.0
SWD_GVWR_LIGHT = 3500.0
SWD_DISPLACEMENT = {True: 1.83, False: 1.52}  # by GVWR <= 3500 kg
SWD_RESPONSIVENESS_FROM = 5.0  # x A
SWD_SPEED_KMH = (78.0, 82.0)
SWD_FREQUENCY = 0.7
SWD_DWELL = 0.5


@dataclass
class Manoeuvre:
    kind: str            # Enumeration item of manoeuvre.kind
    amplitude: float     # default steering-wheel amplitude (ramp: end angle), rad (None: `factor` x A)
    speed_mode: str      # Enumeration item of speed.mode
    description: str
    # The procedure's own settings of FMU parameters (a user's --param overrides them).
    settings: dict = field(default_factory=dict)
    # Default amplitude as a multiple of A, the steering-wheel angle for 0.3 g in the slowly
    # increasing steer at 50 mph (procedures.reference_angle), where `amplitude` is None.
    factor: float = AMPLITUDE_FACTOR


MANOEUVRES = {
    "fishhook": Manoeuvre("fishhook", None, "procedure", "NHTSA fishhook, 720 deg/s, 6.5 x delta(0.3 g)"),
    "sine-with-dwell": Manoeuvre("sineWithDwell", None, "procedure", "FMVSS 126 sine with dwell, 0.7 Hz, "
                                 "0.5 s dwell, 6.5 x delta(0.3 g)", {"manoeuvre.dwellTime": SWD_DWELL}),
    "j-turn": Manoeuvre("jTurn", math.radians(120.0), "procedure", "J-turn, truck eq 2.18, 120 deg, tau manoeuvre.tau"),
    "step": Manoeuvre("step", math.radians(60.0), "procedure", "step steer at 720 deg/s, 60 deg"),
    "ramp": Manoeuvre("ramp", math.radians(270.0), "procedure", "slowly increasing steer at 13.5 deg/s (NHTSA) to an "
                      "end angle, 270 deg", {"manoeuvre.rate": math.radians(13.5)}),
    "sweep": Manoeuvre("sineSweep", math.radians(20.0), "procedure", "sine sweep 0.1-3 Hz over 20 s, 20 deg"),
    # NHTSA J-turn (Forkenbrock 2002): 8 A at 1000 deg/s, coasting from the start of steer.
    "nhtsa-j-turn": Manoeuvre("nhtsaJTurn", None, "procedure", "NHTSA J-turn, 1000 deg/s to 8 x delta(0.3 g), "
                              "held 3 s", {"manoeuvre.rate": math.radians(1000.0), "manoeuvre.holdTime": 3.0},
                              factor=NHTSA_J_TURN_FACTOR),
    # ISO 7401 pulse: triangle of 0.4 s (the standard allows 0.3-0.5 s) at a held speed.
    "pulse": Manoeuvre("pulse", math.radians(60.0), "procedure", "ISO 7401 pulse steer, triangle of 0.4 s, 60 deg",
                       {"manoeuvre.pulseDuration": 0.4}),
    # ISO 7401 random steer: the band the standard asks the response for (up to 2 Hz).
    "random-steer": Manoeuvre("randomSteer", math.radians(10.0), "procedure", "ISO 7401 random steer, RMS 10 deg, "
                              "0.1-2 Hz over 30 s", {"manoeuvre.sweepStartFrequency": 0.1,
                                                     "manoeuvre.sweepEndFrequency": 2.0,
                                                     "manoeuvre.sweepDuration": 30.0}),
}


def na(reason):
    """A figure that is not available, with why."""
    return f"n/a ({reason})"


@dataclass
class Event:
    """The vehicle's state at a monitor event (FMU monitors, interpolated to the event time)."""
    time_s: float
    ay_g: float
    steering_wheel_angle_deg: float
    speed_kmh: float
    roll_deg: float


@dataclass
class Criterion:
    """One FMVSS 126 criterion: its value (None if not available), limit and verdict."""
    name: str
    value: float = None
    limit: str = ""
    passed: bool = None
    reason: str = None   # why the value or the verdict is not available

    def line(self, fmt):
        if self.value is None:
            return f"{self.name:21s}{na(self.reason)} (FMVSS 126: {self.limit})"
        verdict = "pass" if self.passed else "FAIL" if self.passed is not None else na(self.reason)
        return f"{self.name:21s}{fmt.format(self.value)} (FMVSS 126: {self.limit}) {verdict}"


@dataclass
class Summary:
    """The figures engineers quote, read from the FMU's monitor outputs. Peaks are taken up
    to the first two-wheel lift-off (the monitors hold them there) or the end of the run,
    whichever is first; the full-run peaks, tip-over included, are kept apart."""
    vehicle: str
    manoeuvre: str
    speed_kmh: float
    amplitude_deg: float
    peak_ay_g: float
    peak_roll_deg: float
    peak_yaw_rate_deg_s: float
    peak_sideslip_deg: float
    peak_ltr_front: float
    peak_ltr_rear: float
    eta_max: float
    two_wheel_lift_off: bool
    mechanism: str
    start_time_s: float = None
    stop_time_s: float = None        # the planned end of the run
    program_end_s: float = None      # the FMU's manoeuvre.endTime
    end_time_s: float = None         # where it ended
    # Time the FMU ended the run before its planned end (fmi2Discard: beyond the model's
    # validity), None if it ran to the end, and the FMU's reason.
    stopped_at_s: float = None
    stop_reason: str = None
    full_run: dict = None            # full-run peaks when they differ (after a lift-off)
    events: dict = None              # name -> Event, or a reason string
    time_ltr_warning_s: float = None
    time_eta_saturation_s: float = None
    swd: list = None                 # FMVSS 126 criteria
    swd_verdict: str = None
    swd_notes: list = None
    case: dict = None                # what was run: the start values sent, surface, ...

    # Kept for scripts that read them (values or None).
    @property
    def swd_yaw_rate_ratio_1000(self):
        return self.swd[0].value if self.swd else None

    @property
    def swd_yaw_rate_ratio_1750(self):
        return self.swd[1].value if self.swd else None

    @property
    def swd_lateral_displacement_m(self):
        return self.swd[2].value if self.swd else None

    def lines(self):
        upto = ("up to the first two-wheel lift-off" if self.two_wheel_lift_off
                else "up to the FMU's end of the run" if self.stopped_at_s is not None else "whole run")
        lift = self.events.get("twoWheelLiftOff") if self.events else None
        out = [
            f"vehicle              {self.vehicle}",
            f"manoeuvre            {self.manoeuvre} at {self.speed_kmh:.1f} km/h, amplitude {self.amplitude_deg:.1f} deg",
            f"run                  {self.start_time_s:.2f} s start of steer, to {self.stop_time_s:.2f} s"
            + (f" (the manoeuvre's end time is {self.program_end_s:.2f} s)"
               if self.program_end_s is not None and self.stop_time_s < self.program_end_s - 1e-9 else ""),
            f"peaks                {upto}",
            f"peak a_y             {self.peak_ay_g:.3f} g",
            f"peak roll            {self.peak_roll_deg:.2f} deg",
            f"peak yaw rate        {self.peak_yaw_rate_deg_s:.2f} deg/s",
            f"peak sideslip        {self.peak_sideslip_deg:.2f} deg",
            f"peak |LTR| front     {self.peak_ltr_front:.3f}",
            f"peak |LTR| rear      {self.peak_ltr_rear:.3f}",
            f"eta_max              {self.eta_max:.3f}",
            f"two-wheel lift-off   " + (f"yes, at {lift.time_s:.3f} s" if isinstance(lift, Event) else "no"),
            f"mechanism            {self.mechanism}",
            "event                time s   a_y g  steer deg  speed km/h  roll deg",
        ]
        for key, label in EVENTS.items():
            e = self.events[key]
            if isinstance(e, Event):
                out.append(f"  {label:19s}{e.time_s:6.3f} {e.ay_g:7.3f} {e.steering_wheel_angle_deg:10.1f} "
                           f"{e.speed_kmh:11.1f} {e.roll_deg:9.2f}")
            else:
                out.append(f"  {label:19s}{na(e)}")
        if self.full_run:
            f = self.full_run
            # Only a run the FMU ended at its roll limit tipped over; otherwise the wheels came
            # back down and the full-run peaks are those of the rest of the run.
            tipped = self.stopped_at_s is not None and bool(self.stop_reason) and "vehicle.rollLimit" in self.stop_reason
            after = "the tip-over" if tipped else "the wheels came back down"
            out.append(f"full-run peaks       a_y {f['ay_g']:.3f} g, roll {f['roll_deg']:.2f} deg, yaw rate "
                       f"{f['yaw_rate_deg_s']:.2f} deg/s, sideslip {f['sideslip_deg']:.2f} deg (after lift-off: "
                       f"{after}, past what the peaks above describe)")
        if self.stopped_at_s is not None:
            out.append(f"run ended at         {self.stopped_at_s:.2f} s by the FMU: beyond the model's validity"
                       + (f" ({self.stop_reason})" if self.stop_reason else ""))
        if self.swd is not None:
            out += [self.swd[0].line("{:.3f}"), self.swd[1].line("{:.3f}"), self.swd[2].line("{:.2f} m")]
            out.append(f"FMVSS 126 verdict    {self.swd_verdict}")
            out += [f"  note: {n}" for n in self.swd_notes]
        return out

    def figure_events(self):
        """{label: (time, kind)} of the events to draw on the run's figures."""
        ev = {f"{EVENTS[k]} at {e.time_s:.2f} s": (e.time_s, k) for k, e in self.events.items() if isinstance(e, Event)}
        if self.stopped_at_s is not None:
            ev[f"end of validity at {self.stopped_at_s:.2f} s"] = (self.stopped_at_s, "end")
        return ev

    def as_dict(self):
        return asdict(self)


def simulate(vehicle="smallSuv", manoeuvre="fishhook", speed=50 * 0.44704, amplitude=None, params=None,
             surface=None, road=None, friction=None, fmu=None, output_interval=1e-2, progress=False,
             stop_time=None, gvwr=None, record=None, reference=None):
    """Run `manoeuvre` on `vehicle` (preset or file) at `speed` (m/s). `amplitude` (rad;
    ramp: end angle) defaults per manoeuvre (fishhook and sine-with-dwell: 6.5 x the
    steering-wheel angle for 0.3 g, found by a slowly increasing steer run). `params`: any
    FMU parameter {name: value}; it always wins over the toolkit's defaults. The run ends at
    the FMU's `manoeuvre.endTime` unless `stop_time` (s) is given. `gvwr` (kg) selects the
    FMVSS 126 limits (default: the vehicle mass). `record`: the outputs recorded besides the
    monitors (default RECORD). `reference` (rad): A, the steering-wheel angle for 0.3 g,
    when already known (default: the slowly increasing steer at 50 mph, run when needed).
    Returns (fmpy result, Summary)."""
    fmu = fmu if isinstance(fmu, ChassisFMU) else ChassisFMU(fmu)
    if manoeuvre not in MANOEUVRES:
        raise ToolkitError(f"unknown manoeuvre '{manoeuvre}' (available: {', '.join(MANOEUVRES)})")
    m = MANOEUVRES[manoeuvre]
    params = dict(params or {})
    if "manoeuvre.kind" in params:
        raise ToolkitError(f"manoeuvre.kind is set by --manoeuvre; give one of {', '.join(MANOEUVRES)} there")
    if amplitude is not None and "manoeuvre.amplitude" in params:
        raise ToolkitError("the amplitude is given twice (--amplitude and --param manoeuvre.amplitude): give one")
    base = {**vehicle_values(fmu, vehicle, params), "vehicle.initialSpeed": speed,
            **conditions(fmu, surface, road, friction)}
    base.update({k: v for k, v in params.items() if k != "vehicle.file"})
    check_surface(fmu, base, surface)
    # The steering-wheel angle A for 0.3 g, when it is needed: NHTSA fixes it from the slowly
    # increasing steer at 50 mph, whatever the speed of the manoeuvre.
    if reference is None and (m.kind == "sineWithDwell" or (amplitude is None and "manoeuvre.amplitude" not in params
                                                            and m.amplitude is None)):
        reference = reference_angle(fmu, base)
    if amplitude is None:
        amplitude = m.amplitude if m.amplitude is not None else m.factor * reference
    sv = {"speed.mode": fmu.item("speed.mode", m.speed_mode), **base, "manoeuvre.kind": fmu.item("manoeuvre.kind", m.kind),
          **m.settings, "manoeuvre.amplitude": amplitude, **{k: v for k, v in params.items() if k != "vehicle.file"}}
    if stop_time is None:
        stop_time = fmu.values(sv, ["manoeuvre.endTime"])["manoeuvre.endTime"]
    if not (stop_time > 0 and math.isfinite(stop_time)):
        raise ToolkitError(f"stop time {stop_time} s: must be > 0")
    if record is None:
        res = fmu.run(sv, stop_time, RECORD + MONITORS + RAN_WITH, output_interval)
        end = res
    else:
        # Only `record` at every output interval; the monitors once, where the run ended.
        res = fmu.run(sv, stop_time, list(record), output_interval,
                      at_end=[n for n in MONITORS + RAN_WITH if n not in record])
        end = end_row(res, fmu.last_run.at_end)
    case = {"vehicle": vehicle_label(fmu, vehicle, sv), "manoeuvre": manoeuvre, "stop_time_s": stop_time,
            "surface": surface, "friction": friction, "road": road, "params": params, "start_values": sv,
            "steering_for_0.3g_deg": math.degrees(reference) if reference is not None else None, "gvwr_kg": gvwr,
            "fmu_guid": fmu.md.guid}
    return res, summarise(fmu, end, case, stop_reason(getattr(fmu, "last_run", None)))


def end_row(res, at_end):
    """A one-row result: the last recorded row of `res` with the values read at the end of
    the run (`at_end`, {name: value}) beside it, for `summarise`."""
    import numpy as np
    kind = lambda v: np.bool_ if isinstance(v, bool) else (np.float64 if isinstance(v, float) else np.int32)  # noqa: E731
    cols = [(n, res.dtype[n]) for n in res.dtype.names] + [(n, kind(v)) for n, v in at_end.items()
                                                             if n not in res.dtype.names]
    row = np.zeros(1, dtype=cols)
    for n in res.dtype.names:
        row[n] = res[n][-1]
    for n, v in at_end.items():
        row[n] = v
    return row


def summarise(fmu, res, case, reason=None):
    """The Summary of one run from its result (MONITORS and RAN_WITH recorded) and its case
    (vehicle label, manoeuvre, planned stop time; see `simulate`). `reason`: the FMU's
    message when it ended the run early."""
    at = lambda name: final(res, name)  # noqa: E731 - the monitors' last values
    t_end = float(res["time"][-1])
    stop = case["stop_time_s"]
    stopped_at = t_end if t_end < stop - 1e-9 * max(1.0, stop) else None
    lifted = bool(res["monitor.twoWheelLiftOff"][-1])
    before = "monitor.beforeLiftOff." if lifted else "monitor."
    s = Summary(
        vehicle=case["vehicle"], manoeuvre=case["manoeuvre"], speed_kmh=at("vehicle.initialSpeed") * 3.6,
        amplitude_deg=math.degrees(at("manoeuvre.amplitude")),
        peak_ay_g=at(before + "maxAbsAy") / G,
        peak_roll_deg=math.degrees(at(before + "maxAbsRoll")),
        peak_yaw_rate_deg_s=math.degrees(at(before + "maxAbsYawRate")),
        peak_sideslip_deg=math.degrees(at(before + "maxAbsSideslip")),
        peak_ltr_front=at(before + "front.maxAbsLTR"),
        peak_ltr_rear=at(before + "rear.maxAbsLTR"),
        eta_max=at(before + "maxEta"),
        two_wheel_lift_off=lifted,
        mechanism=fmu.item_name("monitor.mechanism", res["monitor.mechanism"][-1]),
        start_time_s=at("manoeuvre.startTime"), stop_time_s=case["stop_time_s"], end_time_s=t_end,
        program_end_s=at("manoeuvre.endTime"),
        stopped_at_s=stopped_at, stop_reason=reason, case=case,
    )
    if lifted:
        s.full_run = {"ay_g": at("monitor.maxAbsAy") / G, "roll_deg": math.degrees(at("monitor.maxAbsRoll")),
                      "yaw_rate_deg_s": math.degrees(at("monitor.maxAbsYawRate")),
                      "sideslip_deg": math.degrees(at("monitor.maxAbsSideslip")),
                      "ltr_front": at("monitor.front.maxAbsLTR"), "ltr_rear": at("monitor.rear.maxAbsLTR"),
                      "eta_max": at("monitor.maxEta")}
    never = {"ltrLiftOff": "|LTR| stayed under 1", "twoWheelLiftOff": "no two wheels of one side 5 cm off the road",
             "spinOut": "|body slip angle| stayed under 20 deg"}
    s.events = {}
    for key in EVENTS:
        t = at(EVENT_TIMES[key])
        if t < 0:
            s.events[key] = never[key] + (f" up to {t_end:.2f} s" if stopped_at is not None else "")
        else:
            q = {n: at(f"monitor.{key}.{n}") for n in EVENT_STATE}
            s.events[key] = Event(t, q["ay"] / G, math.degrees(q["steeringWheelAngle"]), q["speed"] * 3.6,
                                  math.degrees(q["roll"]))
    s.time_ltr_warning_s = at("monitor.timeLTRWarning") if at("monitor.timeLTRWarning") >= 0 else None
    s.time_eta_saturation_s = at("monitor.timeEtaSaturation") if at("monitor.timeEtaSaturation") >= 0 else None
    if fmu.item_name("manoeuvre.kind", at("manoeuvre.kind")) == "sineWithDwell":
        swd_verdict(s, res, case, t_end)
    return s


def swd_verdict(s, res, case, t_end):
    """FMVSS 126 S5.2 criteria and a PASS/FAIL verdict for this run, with what keeps it from
    being the standard's verdict."""
    at = lambda name: final(res, name)  # noqa: E731
    times = [at("monitor.swd.time1000"), at("monitor.swd.time1750"), at("monitor.swd.timeLateralDisplacement")]
    mass = at("vehicle.mass")
    gvwr = case.get("gvwr_kg") or mass
    light = gvwr <= SWD_GVWR_LIGHT
    crit = [Criterion("SWD yaw ratio 1.0 s", limit=f"<= {SWD_RATIO_LIMITS[0]:.2f}"),
            Criterion("SWD yaw ratio 1.75 s", limit=f"<= {SWD_RATIO_LIMITS[1]:.2f}"),
            Criterion("SWD lateral disp.", limit=f">= {SWD_DISPLACEMENT[light]:.2f} m at 1.07 s")]
    ended = f"the run ended at {t_end:.2f} s" + (" by the FMU" if s.stopped_at_s is not None else "")
    whens = ["1.0 s after completion of steer", "1.75 s after completion of steer", "1.07 s after start of steer"]
    peak = at("monitor.swd.peakYawRate")
    for k, c in enumerate(crit):
        if t_end < times[k] - 1e-9:
            c.reason = f"{ended}, before {times[k]:.2f} s, {whens[k]}"
        elif k < 2 and not peak > 0:
            c.reason = "no yaw rate against the first steer after the reversal"
        else:
            c.value = at(["monitor.swd.yawRateRatio1000", "monitor.swd.yawRateRatio1750",
                          "monitor.swd.lateralDisplacement"][k])
            c.passed = c.value <= SWD_RATIO_LIMITS[k] if k < 2 else c.value >= SWD_DISPLACEMENT[light]
    notes = []
    if case.get("gvwr_kg") is None:
        notes.append(f"GVWR taken as the vehicle mass, {mass:.0f} kg (--gvwr gives it)")
    a = case.get("steering_for_0.3g_deg")
    if a and abs(s.amplitude_deg) < SWD_RESPONSIVENESS_FROM * a - 1e-9:
        crit[2].passed = None
        crit[2].reason = f"applies from {SWD_RESPONSIVENESS_FROM:.0f} A = {SWD_RESPONSIVENESS_FROM * a:.1f} deg"
    if a:
        notes.append(f"amplitude {abs(s.amplitude_deg) / a:.2f} A, A = {a:.1f} deg for 0.3 g; the standard's series "
                     "(S7.9) steps from 1.5 A by 0.5 A to the larger of 6.5 A and 270 deg (at most 300 deg), in both "
                     "directions: this is one run of it (chassis procedure fmvss126 runs the series)")
    off = []
    if not SWD_SPEED_KMH[0] <= s.speed_kmh <= SWD_SPEED_KMH[1]:
        off.append(f"speed {s.speed_kmh:.1f} km/h (80 +- 2 km/h)")
    if abs(at("manoeuvre.frequency") - SWD_FREQUENCY) > 1e-9:
        off.append(f"frequency {at('manoeuvre.frequency'):.3g} Hz (0.7 Hz)")
    if abs(at("manoeuvre.dwellTime") - SWD_DWELL) > 1e-9:
        off.append(f"dwell {at('manoeuvre.dwellTime'):.3g} s (0.5 s)")
    if off:
        notes.append("not the standard's test conditions: " + ", ".join(off))
    s.swd, s.swd_notes = crit, notes
    if gvwr > SWD_GVWR_MAX:
        s.swd_verdict = na(f"FMVSS 126 covers vehicles up to {SWD_GVWR_MAX:.0f} kg GVWR; this one is {gvwr:.0f} kg")
    elif any(c.passed is False for c in crit):
        failed = ", ".join(c.name.removeprefix("SWD ") for c in crit if c.passed is False)
        s.swd_verdict = f"FAIL ({failed})"
    elif all(c.value is not None for c in crit):
        s.swd_verdict = "PASS" + (" (criteria only: not the standard's test conditions)" if off else "")
    else:
        s.swd_verdict = na("; ".join(c.reason for c in crit if c.value is None))
