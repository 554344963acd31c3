"""Command line: `chassis simulate`, `chassis info`."""
import argparse
import json
import sys
from pathlib import Path

from . import units
from .fmu import ChassisFMU, ToolkitError
from .report import plot, write_csv
from .simulate import MANOEUVRES, simulate


def _params(pairs):
    out = {}
    for p in pairs or []:
        if "=" not in p:
            raise ToolkitError(f"parameter '{p}' must be given as name=value")
        k, v = p.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def cmd_simulate(a):
    fmu = ChassisFMU(a.fmu)
    res, summary = simulate(a.manoeuvre, units.speed(a.speed), units.angle(a.amplitude), _params(a.param), fmu)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = f"{a.manoeuvre}"
    csv = write_csv(res, out / f"{stem}.csv")
    png = plot(res, out / f"{stem}.png", title=f"{a.manoeuvre}, {summary.speed_kmh:.0f} km/h")
    (out / f"{stem}.json").write_text(json.dumps(summary.as_dict(), indent=2))
    print("\n".join(summary.lines()))
    print(f"wrote {csv}, {png}")


def cmd_info(a):
    fmu = ChassisFMU(a.fmu)
    for causality in ("input", "output", "parameter", "calculatedParameter"):
        names = fmu.names(causality)
        print(f"{causality}s ({len(names)}):")
        for n in names:
            v = fmu.variables[n]
            rng = f"[{v.min}, {v.max}]" if v.min is not None or v.max is not None else ""
            print(f"  {n:40s} {v.unit or '':8s} {rng:24s} {v.description or ''}")


def main(argv=None):
    p = argparse.ArgumentParser(prog="chassis", description="Manoeuvres and analyses over Chassis.fmu (fmpy)")
    p.add_argument("--fmu", help="path of Chassis.fmu (default: the project's fmu/Chassis.fmu)")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("simulate", help="run a manoeuvre, print a summary, write CSV and a figure")
    s.add_argument("--manoeuvre", default="step", choices=sorted(MANOEUVRES))
    s.add_argument("--speed", default="80 km/h", help="initial speed with unit: km/h, mph, m/s (default 80 km/h)")
    s.add_argument("--amplitude", default="60 deg", help="steering-wheel amplitude, deg or rad (default 60 deg)")
    s.add_argument("--param", action="append", metavar="NAME=VALUE", help="any FMU parameter, repeatable")
    s.add_argument("--out", default="out", help="output folder (default out/)")
    s.set_defaults(func=cmd_simulate)
    i = sub.add_parser("info", help="list the FMU's inputs, outputs and parameters")
    i.set_defaults(func=cmd_info)
    a = p.parse_args(argv)
    try:
        a.func(a)
    except ToolkitError as e:
        print(f"chassis: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
