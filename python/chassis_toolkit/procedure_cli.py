"""The `procedure` command (registered by `cli.main`): test procedures that are more than one
run of a built-in program (`procedures.py`)."""
from __future__ import annotations

import argparse

from . import units
from .fmu import ChassisFMU, ToolkitError
from .report import write_json

PROCEDURES = {
    "j266": "SAE J266 / NHTSA slowly increasing steer at 50 mph: the steering-wheel angle A for 0.3 g",
    "fmvss126": "FMVSS 126 sine-with-dwell series, 1.5 A to 6.5 A (or 270/300 deg), both directions, verdict per run",
    "braking-in-turn": "ISO 7975 braking in a turn from a steady circle",
    "split-mu": "ISO 14512 straight-line braking on split friction",
    "constant-radius": "ISO 4138 steady-state circular driving on a constant radius, speed in steps",
    "iso7401": "ISO 7401 step (to 4 m/s2), pulse and random steer: gains, response times, frequency response",
}
# Options of each procedure; the others are refused rather than ignored.
OWN = {
    "j266": ("speed",),
    "fmvss126": ("speed", "gvwr", "direction", "surface", "friction", "quiet"),
    "braking-in-turn": ("radius", "ay", "decelerations"),
    "split-mu": ("speed", "friction_high", "friction_low", "deceleration", "high_side"),
    "constant-radius": ("radius", "accelerations", "driver"),
    "iso7401": ("speed",),
}
DEFAULT_SPEED = {"j266": "50 mph", "fmvss126": "80 km/h", "split-mu": "100 km/h", "iso7401": "80 km/h"}


def cmd_procedure(a: argparse.Namespace) -> None:
    from . import procedures as p
    from .cli_args import _fmu_params, _out, _stem, _vehicle
    if a.name not in PROCEDURES:
        raise ToolkitError(f"unknown procedure '{a.name}' (available: {', '.join(PROCEDURES)})")
    for opt in ("speed", "gvwr", "direction", "surface", "friction", "radius", "ay", "decelerations", "friction_high",
                "friction_low", "deceleration", "high_side", "accelerations", "driver", "quiet"):
        if getattr(a, opt) not in (None, False) and opt not in OWN[a.name]:
            raise ToolkitError(f"--{opt.replace('_', '-')} is not an option of procedure {a.name}")
    fmu = ChassisFMU(a.fmu)
    out = _out(a)
    params = _fmu_params(fmu, a)
    vehicle = _vehicle(a, params, "passengerCar")
    speed = units.speed(a.speed or DEFAULT_SPEED.get(a.name, "50 mph"))
    if a.name == "j266":
        from .simulate import vehicle_label, vehicle_values
        base = {**vehicle_values(fmu, vehicle, params), **{k: v for k, v in params.items() if k != "vehicle.file"}}
        result = p.slowly_increasing_steer(fmu, base, vehicle_label(fmu, vehicle, base), speed)
    elif a.name == "fmvss126":
        from tqdm import tqdm
        directions = {"both": ("left", "right"), "left": ("left",), "right": ("right",)}.get(a.direction or "both")
        if directions is None:
            raise ToolkitError(f"--direction {a.direction}: left, right or both")
        gvwr = units.mass(a.gvwr) if a.gvwr is not None else None
        with tqdm(desc="sine-with-dwell runs", disable=a.quiet, unit="run") as bar:
            result = p.fmvss126(fmu, vehicle, speed, params, gvwr, directions, a.surface, a.friction, progress=bar)
    elif a.name == "iso7401":
        result = p.iso7401(fmu, vehicle, speed, params)
    elif a.name == "constant-radius":
        kw = {"ays": _numbers(a.accelerations, "accelerations")} if a.accelerations is not None else {}
        result = p.constant_radius(fmu, vehicle, a.radius or 100.0, params=params, driver=a.driver or "fmu", **kw)
    elif a.name == "braking-in-turn":
        decelerations = (0.0, 2.0, 4.0, 6.0) if a.decelerations is None else _numbers(a.decelerations, "decelerations")
        result = p.braking_in_turn(fmu, vehicle, a.radius or 100.0, a.ay or 5.0, decelerations, params)
    else:
        kw = {k: getattr(a, k) for k in ("friction_high", "friction_low", "deceleration", "high_side")
              if getattr(a, k) is not None}
        result = p.split_mu(fmu, vehicle, speed, params=params, **kw)
    path = write_json({**result.as_dict(), "params": params}, out / f"procedure_{a.name}_{_stem(fmu, vehicle, params)}.json")
    print("\n".join(result.lines()))
    print(f"wrote {path}")


def _numbers(text: str, what: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in text.split(","))
    except ValueError:
        raise ToolkitError(f"--{what} '{text}': give comma-separated numbers, m/s2") from None


def add_procedure_command(sub: argparse._SubParsersAction) -> None:
    s = sub.add_parser("procedure", help="test procedures: " + "; ".join(f"{k} ({v})" for k, v in PROCEDURES.items()))
    s.add_argument("name", help=", ".join(PROCEDURES))
    s.add_argument("--vehicle", help="preset or .json vehicle file (default passengerCar)")
    s.add_argument("--speed", help="j266 (default 50 mph, NHTSA's), fmvss126 and iso7401 (80 km/h), split-mu "
                   "(100 km/h); with unit")
    s.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="any FMU parameter the procedure does not set itself, repeatable")
    s.add_argument("--out", default="out", help="output folder (default out/)")
    s.add_argument("--gvwr", help="fmvss126: gross vehicle weight rating, kg (default: the mass)")
    s.add_argument("--direction", help="fmvss126: left, right or both (default both)")
    s.add_argument("--surface", help="fmvss126: road surface of Burckhardt tyres: dry, wet, ice")
    s.add_argument("--friction", type=float, help="fmvss126: friction scale on all wheels (1 = nominal)")
    s.add_argument("--quiet", action="store_true", help="fmvss126: no progress bar")
    s.add_argument("--radius", type=float, help="braking-in-turn: radius of the initial circle; constant-radius: of "
                   "the circle; m (default 100)")
    s.add_argument("--accelerations", help="constant-radius: lateral accelerations of the steps, m/s2, comma-separated "
                   "(default 0.5,1,2,...,7; the steps end where the vehicle can no longer hold the circle)")
    s.add_argument("--ay", type=float, help="braking-in-turn: initial lateral acceleration, m/s2 (default 5)")
    s.add_argument("--decelerations", help="braking-in-turn: brake decelerations, m/s2, comma-separated "
                   "(default 0,2,4,6)")
    s.add_argument("--driver", help="constant-radius: fmu (Driver.fmu beside the Chassis FMU, the default) or "
                   "toolkit (a curvature controller in the toolkit)")
    s.add_argument("--friction-high", type=float, help="split-mu: friction scale of the high side (default 1)")
    s.add_argument("--friction-low", type=float, help="split-mu: friction scale of the low side (default 0.3)")
    s.add_argument("--deceleration", type=float, help="split-mu: brake deceleration, m/s2 (default 3)")
    s.add_argument("--high-side", help="split-mu: left or right (default left)")
    s.set_defaults(func=cmd_procedure)

