"""What the analyses share: how a vehicle, a road surface and a road are given to the FMU,
the reference steer of the standard manoeuvres (a slowly increasing steer to 0.3 g) and the
reading of the FMU's reason for ending a run. `simulate`, `handling` and `ride` build on it;
it imports none of them."""
import math
from pathlib import Path
import re

import numpy as np

from .fmu import ToolkitError

G = 9.80665
CORNERS = ("fl", "fr", "rl", "rr")
SURFACES = {"dry": "dryAsphalt", "wet": "wetGravel", "ice": "ice",
            "dryAsphalt": "dryAsphalt", "wetGravel": "wetGravel"}
ROADS = ("flat", "sine", "iso8608", "bump")
ISO_CLASSES = "ABCDEFGH"
# NHTSA fishhook and FMVSS 126: amplitude 6.5 times the steering-wheel angle A for 0.3 g.
AMPLITUDE_FACTOR = 6.5
# NHTSA J-turn: 8 times A.
NHTSA_J_TURN_FACTOR = 8.0
RAMP_RATE = math.radians(13.5)  # NHTSA slowly increasing steer, steering-wheel deg/s


def ramp(fmu, base, rate=RAMP_RATE, stop=12.0, direction=1.0):
    # The ramp's end angle is where it stands at `stop`: the steer rises over the whole run
    # (to the left, or to the right for direction -1).
    start = 1.0
    sv = {**base, "manoeuvre.kind": fmu.item("manoeuvre.kind", "ramp"), "manoeuvre.rate": rate,
          "manoeuvre.amplitude": direction * rate * (stop - start), "manoeuvre.startTime": start,
          "speed.mode": fmu.item("speed.mode", "hold")}
    return fmu.run(sv, stop, ["steer.appliedSteeringWheelAngle", "body.ay", "body.roll", "body.speed",
                              "body.yawRate", "body.sideslip"], 0.01)


def steer_for_ay(fmu, base, ay):
    """Steering-wheel angle (rad) at which a slowly increasing steer reaches lateral
    acceleration `ay` (m/s^2): the reference of the NHTSA fishhook and FMVSS 126 amplitudes."""
    res = ramp(fmu, base)
    a = np.asarray(res["body.ay"])
    d = np.asarray(res["steer.appliedSteeringWheelAngle"])
    k = np.nonzero(a >= ay)[0]
    if len(k) == 0:
        raise ToolkitError(f"the slowly increasing steer never reached {ay / G:.2f} g (peak {a.max() / G:.2f} g)")
    i = k[0]
    return float(d[i - 1] + (d[i] - d[i - 1]) * (ay - a[i - 1]) / (a[i] - a[i - 1]))


def vehicle_values(fmu, vehicle, params=None):
    """Start values selecting `vehicle`: a preset name or a vehicle file path (as given, if it
    exists there, or relative to the FMU's resources/ folder, as the FMU resolves it).
    A `vehicle.file` among `params` is checked the same way."""
    presets = fmu.items("vehicle.preset")
    sv = {}
    if vehicle is None:
        pass
    elif vehicle in presets:
        sv["vehicle.preset"] = presets[vehicle]
    elif Path(vehicle).suffix == ".json":
        sv["vehicle.file"] = vehicle
    else:
        raise ToolkitError(f"unknown vehicle '{vehicle}': a preset ({', '.join(presets)}) or a .json vehicle file")
    if params and "vehicle.file" in params:
        sv["vehicle.file"] = str(params["vehicle.file"])
    if "vehicle.file" in sv:
        sv["vehicle.file"] = vehicle_file(fmu, sv["vehicle.file"])
    return sv


def vehicle_file(fmu, name, what="vehicle file", pattern="*.json"):
    """The vehicle file (or other file the FMU reads, `what`, shipped as `pattern`) `name` as
    the FMU should get it: an absolute path if it exists as given, else as given if the FMU's
    resources/ folder has it."""
    path = Path(name).expanduser()
    if path.is_file():
        return str(path.resolve())
    if not path.is_absolute() and fmu.resource(name):
        return name
    shipped = sorted(p.relative_to(fmu.dir / "resources").as_posix() for p in (fmu.dir / "resources").rglob(pattern))
    raise ToolkitError(f"{what} {name} not found (neither as given nor in the FMU's resources/, which has "
                       f"{', '.join(shipped)})")


def vehicle_label(fmu, vehicle, sv):
    """What was run: the preset, or the vehicle file (and the preset under it)."""
    if "vehicle.file" in sv:
        file = Path(sv["vehicle.file"]).name
        if "vehicle.preset" in sv:
            return f"{file} (over preset {fmu.item_name('vehicle.preset', sv['vehicle.preset'])})"
        return file
    if "vehicle.preset" in sv:
        return fmu.item_name("vehicle.preset", sv["vehicle.preset"])
    return str(vehicle)


def conditions(fmu, surface=None, road=None, friction=None):
    """Start values for the road surface (per-wheel Burckhardt surface), friction scale and profile."""
    sv = {}
    if surface is not None:
        if surface not in SURFACES:
            raise ToolkitError(f"unknown surface '{surface}' (dry, wet, ice)")
        for c in CORNERS:
            sv[f"tyre.{c}.surface"] = fmu.item(f"tyre.{c}.surface", SURFACES[surface])
    if friction is not None:
        for c in CORNERS:
            sv[f"road.{c}.frictionScale"] = float(friction)
    if road is not None:
        kind, _, cls = road.partition(":")
        if kind not in ROADS:
            raise ToolkitError(f"unknown road '{road}' ({', '.join(ROADS)}; iso8608:C for a class)")
        sv["road.profile"] = fmu.item("road.profile", kind)
        if cls:
            sv["road.iso.class"] = iso_class(cls)
    return sv


def iso_class(text):
    """ISO 8608 road class letter A-H as the FMU's 1-8."""
    if len(text) != 1 or text.upper() not in ISO_CLASSES:
        raise ToolkitError(f"ISO 8608 road class '{text}' is not one of A-H")
    return ISO_CLASSES.index(text.upper()) + 1


def check_surface(fmu, sv, surface):
    """--surface selects Burckhardt coefficients: refuse it on tyres of another law rather
    than ignore it."""
    if surface is None:
        return
    laws = fmu.values(sv, ["tyre.front.law", "tyre.rear.law"])
    names = {k.split(".")[1]: fmu.item_name("tyre.front.law", v) for k, v in laws.items()}
    other = {axle: law for axle, law in names.items() if law != "burckhardt"}
    if other:
        which = ", ".join(f"{axle} {law}" for axle, law in other.items())
        raise ToolkitError(f"--surface {surface} sets the road surface of Burckhardt tyres; this vehicle's tyres are "
                           f"{which}, which have no surface: scale the friction with --friction (1 = nominal) or "
                           f"choose the law with --param tyre.front.law=burckhardt --param tyre.rear.law=burckhardt")


def stop_reason(run):
    """The FMU's reason for ending a run early (from its log), without the call's preamble."""
    why = run.reason() if run is not None and run.ended_at is not None else None
    if why:
        m = re.search(r"discarded at [^:]*: (.*)", why)
        why = m.group(1) if m else why
        # Six significant digits are plenty for a reason; the FMU prints every digit.
        return re.sub(r"-?\d+\.\d{7,}", lambda x: f"{float(x.group()):.6g}", why)
    return None
