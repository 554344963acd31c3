"""The command line's shared argument handling: `--param` pairs, `--out` folders, the
vehicle a command runs and its name in file names. Used by `cli` and by the commands that
live in modules of their own (`procedure_cli`)."""
from pathlib import Path

from .fmu import ToolkitError
from .scenario import vehicle_values


def _params(pairs):
    out = {}
    for p in pairs or []:
        if "=" not in p:
            raise ToolkitError(f"parameter '{p}' must be given as name=value")
        k, v = p.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _out(a):
    out = Path(a.out)
    if out.exists() and not out.is_dir():
        raise ToolkitError(f"--out {out} is a file: give a folder (it is created if missing)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ToolkitError(f"--out {out}: cannot create the folder ({e.strerror})") from None
    return out


def _fmu_params(fmu, a):
    return {k: fmu.check_value(k, v) for k, v in _params(a.param).items()}


def _vehicle(a, params, default):
    """--vehicle, or none when a vehicle file comes through --param vehicle.file."""
    if a.vehicle is not None:
        return a.vehicle
    return None if "vehicle.file" in params else default


def _stem(fmu, vehicle, params):
    """Name of a vehicle for file names: the preset or the vehicle file's stem."""
    sv = vehicle_values(fmu, vehicle, params)
    if "vehicle.file" in sv:
        return Path(sv["vehicle.file"]).stem
    return vehicle
