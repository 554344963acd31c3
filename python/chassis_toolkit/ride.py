"""Ride analyses over the FMU: body heave transmissibility from sine-road runs, and the ISO
2631-1 frequency-weighted RMS vertical acceleration (W_k) on an ISO 8608 road with its
comfort band. The body's vertical acceleration is the FMU output `body.az`
(dw/dt + p v - q u in body axes)."""
from dataclasses import asdict, dataclass
import math

import numpy as np

from .fmu import ChassisFMU, ToolkitError, refuse_set_by_analysis
from .scenario import iso_class, stop_reason, vehicle_values

# ISO 2631-1:1997 Annex A, weighting W_k (vertical, seated): band limits f1, f2 (Hz),
# acceleration-velocity transition f3, f4, Q4, upward step f5, Q5, f6, Q6.
WK = dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91)

# Comfort bands of a_w (m/s^2): the overview seed's reading of ISO 2631-1 up to 0.9, then the
# standard's higher bands.
COMFORT = [(0.315, "not uncomfortable"), (0.63, "a little uncomfortable"), (0.9, "fairly uncomfortable"),
           (1.6, "uncomfortable"), (2.5, "very uncomfortable"), (math.inf, "extremely uncomfortable")]

BODY = ["body.az", "body.heave"]
# Sine-road frequencies of the transmissibility, Hz.
FREQUENCIES = np.geomspace(0.5, 20.0, 14)
# The first seconds of a random-road run are left out of a_w (the start from rest on the road).
SETTLE_S = 2.0


def wk(f):
    """Complex W_k weighting at frequencies `f` (Hz): band limiting (2nd-order Butterworth
    high-pass f1 and low-pass f2), acceleration-velocity transition and upward step."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w = {k: 2 * np.pi * v for k, v in WK.items() if k.startswith("f")}
    q1 = 1 / math.sqrt(2)
    hh = s ** 2 / (s ** 2 + w["f1"] * s / q1 + w["f1"] ** 2)
    hl = w["f2"] ** 2 / (s ** 2 + w["f2"] * s / q1 + w["f2"] ** 2)
    ht = (1 + s / w["f3"]) / (1 + s / (WK["q4"] * w["f4"]) + (s / w["f4"]) ** 2)
    # Upward step: gain (f5/f6)^2 at low frequency, 1 at high frequency.
    hs = (s ** 2 + w["f5"] * s / WK["q5"] + w["f5"] ** 2) / (s ** 2 + w["f6"] * s / WK["q6"] + w["f6"] ** 2)
    return hh * hl * ht * hs


def weighted_rms(a, dt):
    """ISO 2631-1 weighted RMS a_w of the acceleration series `a` (m/s^2) sampled every `dt` s."""
    a = np.asarray(a, dtype=float) - np.mean(a)
    A = np.fft.rfft(a)
    f = np.fft.rfftfreq(len(a), dt)
    return float(np.sqrt(np.mean(np.fft.irfft(A * wk(f), len(a)) ** 2)))


def comfort(aw):
    return next(label for limit, label in COMFORT if aw < limit)


@dataclass
class RideResult:
    speed_kmh: float
    road_class: str
    aw: float            # None when the run left the model's validity (see comfort)
    comfort: str
    frequencies_hz: list
    transmissibility: list

    def lines(self):
        k = int(np.argmax(self.transmissibility))
        aw = (f"a_w = {self.aw:.3f} m/s^2 (ISO 2631-1 W_k) -> {self.comfort}" if self.aw is not None
              else f"a_w n/a ({self.comfort})")
        return [
            f"ride at {self.speed_kmh:.1f} km/h",
            f"ISO 8608 class {self.road_class}: {aw}",
            f"heave transmissibility peak {self.transmissibility[k]:.2f} at {self.frequencies_hz[k]:.2f} Hz",
        ]

    def as_dict(self):
        return asdict(self)


def _base(fmu, base, speed):
    return {**base, "vehicle.initialSpeed": speed, "speed.mode": fmu.item("speed.mode", "hold")}


def transmissibility(fmu, base, speed=20.0, amplitude=0.005, freqs=None, progress=None):
    """Body heave acceleration over road acceleration for equal left/right sine roads (sine
    in time, driven at `speed`, m/s)."""
    freqs = FREQUENCIES if freqs is None else np.asarray(freqs)
    out = []
    dt = 1e-3
    for f in freqs:
        cycles = 8
        settle = max(2.0, 4.0 / f)
        stop = settle + cycles / f
        sv = {**_base(fmu, base, speed), "road.profile": fmu.item("road.profile", "sine"),
              "road.sine.amplitudeLeft": amplitude, "road.sine.amplitudeRight": amplitude, "road.sine.frequency": float(f)}
        res = fmu.run(sv, stop, BODY, dt)
        t = np.asarray(res["time"])
        if t[-1] < stop - 1e-9:
            raise ToolkitError(f"the {f:.2f} Hz sine road of {amplitude * 1e3:.0f} mm took the vehicle beyond the "
                               f"model's validity at {t[-1]:.2f} s: {ended(fmu)}")
        az = np.asarray(res["body.az"])
        sel = t >= settle
        # Least-squares amplitude of the response at the excitation frequency.
        m = np.column_stack([np.sin(2 * np.pi * f * t[sel]), np.cos(2 * np.pi * f * t[sel]), np.ones(sel.sum())])
        c = np.linalg.lstsq(m, az[sel], rcond=None)[0]
        out.append(float(math.hypot(c[0], c[1]) / (amplitude * (2 * np.pi * f) ** 2)))
        if progress:
            progress.update(1)
    return freqs, np.array(out)


def ended(fmu):
    """Why the FMU ended its last run early, in its own words."""
    return stop_reason(getattr(fmu, "last_run", None)) or "the FMU discarded the step"


def iso_road_comfort(fmu, base, speed=80 / 3.6, road_class="C", duration=20.0, seed=1):
    """(a_w, comfort band) on an ISO 8608 road; (None, why) when the run left the model's
    validity before its end, since a_w over a part of the run would not be the road's."""
    dt = 1e-3
    sv = {**_base(fmu, base, speed), "road.profile": fmu.item("road.profile", "iso8608"),
          "road.iso.class": iso_class(road_class), "road.iso.seed": seed}
    res = fmu.run(sv, duration, BODY, dt)
    t = np.asarray(res["time"])
    if t[-1] < duration - 1e-9:
        return None, f"the vehicle left the model's validity at {t[-1]:.2f} s of {duration:.0f} s: {ended(fmu)}"
    az = np.asarray(res["body.az"])[t > SETTLE_S]
    aw = weighted_rms(az, dt)
    return aw, comfort(aw)


def check_params(params):
    """The ride analysis sets its roads and speed itself: refuse them among `params`."""
    refuse_set_by_analysis(params, ["road.profile", "road.sine.", "road.iso.", "speed.mode", "vehicle.initialSpeed"],
                           "ride analysis")


def analyse(fmu=None, vehicle="passengerCar", speed=80 / 3.6, road_class="C", params=None, progress=None):
    """The `ride` command: transmissibility and a_w, both at `speed` (m/s)."""
    fmu = fmu if isinstance(fmu, ChassisFMU) else ChassisFMU(fmu)
    iso_class(road_class)
    check_params(params)
    base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in (params or {}).items() if k != "vehicle.file"}}
    f, tr = transmissibility(fmu, base, speed=speed, progress=progress)
    aw, label = iso_road_comfort(fmu, base, speed, road_class)
    return RideResult(speed * 3.6, road_class.upper(), aw, label, list(map(float, f)), list(map(float, tr)))
