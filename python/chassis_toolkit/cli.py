"""Command line: `chassis simulate | handling | ride | study | tyre | info | compare | sweep | batch | cosim | procedure`.

Every bad input ends with `chassis: error: ...` on stderr and exit code 2; Ctrl-C with exit
code 130. Output files are written whole or not at all (report.atomic)."""
import argparse
import fnmatch
import sys
from pathlib import Path

from . import units
from .batch_cli import add_commands
from .cli_args import _fmu_params, _out, _params, _stem, _vehicle  # noqa: F401
from .cosim_cli import add_cosim
from .procedure_cli import add_procedure_command
from .fmu import ChassisFMU, ToolkitError
from .report import plot_bode, plot_run, plot_transmissibility, write_csv, write_json
from .scenario import iso_class, vehicle_values
from .simulate import MANOEUVRES, simulate
from .tyre import add_command as add_tyre_command

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it


class Parser(argparse.ArgumentParser):
    """argparse's usage errors in the toolkit's form (`chassis: error: ...`, exit 2)."""

    def error(self, message):
        raise ToolkitError(message)


def cmd_simulate(a):
    fmu = ChassisFMU(a.fmu)
    out = _out(a)
    params = _fmu_params(fmu, a)
    vehicle = _vehicle(a, params, "smallSuv")
    amplitude = units.angle(a.amplitude) if a.amplitude is not None else None
    stop = units.time(a.stop_time) if a.stop_time is not None else None
    gvwr = units.mass(a.gvwr) if a.gvwr is not None else None
    res, summary = simulate(vehicle, a.manoeuvre, units.speed(a.speed), amplitude, params, a.surface, a.road,
                            a.friction, fmu, stop_time=stop, gvwr=gvwr)
    stem = f"{a.manoeuvre}_{_stem(fmu, vehicle, params)}"
    csv = write_csv(res, out / f"{stem}.csv")
    png = plot_run(res, out / f"{stem}.png", title=f"{a.manoeuvre}, {summary.vehicle}, {summary.speed_kmh:.0f} km/h",
                   events=summary.figure_events())
    js = write_json(summary.as_dict(), out / f"{stem}.json")
    print("\n".join(summary.lines()))
    print(f"wrote {csv}, {js}, {png}")


def cmd_handling(a):
    from .handling import analyse
    fmu = ChassisFMU(a.fmu)
    out = _out(a)
    params = _fmu_params(fmu, a)
    vehicle = _vehicle(a, params, "passengerCar")
    ss, st, (f, mag, ph) = analyse(fmu, vehicle, units.speed(a.speed), params)
    stem = f"handling_{_stem(fmu, vehicle, params)}"
    png = plot_bode(f, mag, ph, out / f"{stem}.png", title=f"yaw rate / steering-wheel angle, {ss.speed_kmh:.0f} km/h")
    write_json({"steady_state": ss.__dict__, "step": st.__dict__, "params": params}, out / f"{stem}.json")
    print("\n".join(ss.lines() + st.lines()))
    print(f"wrote {png}")


def cmd_ride(a):
    from tqdm import tqdm

    from .ride import FREQUENCIES, analyse, check_params
    fmu = ChassisFMU(a.fmu)
    out = _out(a)
    params = _fmu_params(fmu, a)
    vehicle = _vehicle(a, params, "passengerCar")
    # Checked before the progress bar starts.
    iso_class(a.road_class)
    vehicle_values(fmu, vehicle, params)
    check_params(params)
    with tqdm(total=len(FREQUENCIES), desc="sine-road runs", disable=a.quiet) as bar:
        r = analyse(fmu, vehicle, units.speed(a.speed), a.road_class, params, progress=bar)
    stem = f"ride_{_stem(fmu, vehicle, params)}"
    png = plot_transmissibility(r.frequencies_hz, r.transmissibility, out / f"{stem}.png",
                                title=f"body heave acceleration / road acceleration, {r.speed_kmh:.0f} km/h")
    write_json({**r.as_dict(), "params": params}, out / f"{stem}.json")
    print("\n".join(r.lines()))
    print(f"wrote {png}")


def cmd_study(a):
    from .studies import run_study
    fmu = ChassisFMU(a.fmu)
    kw = dict(fmu=fmu, out=a.out, params=_fmu_params(fmu, a))
    if a.vehicle is not None:
        kw["vehicle"] = a.vehicle
    if a.speed is not None:
        kw["speed"] = units.speed(a.speed)
    if a.name == "hac" and a.ay0 is not None:
        kw["ay0"] = a.ay0
    # Options of the batch studies; each is refused by a study that has no use for it.
    own = {"hassan": ("seed", "samples", "frequencies", "sobol_samples", "workers", "scheduler", "quiet"),
           "truck": ("speeds", "amplitudes", "surfaces", "workers", "scheduler", "quiet")}.get(a.name, ())
    for opt in ("seed", "samples", "frequencies", "sobol_samples", "speeds", "amplitudes", "surfaces", "workers",
                "scheduler", "quiet"):
        given = getattr(a, opt)
        if given in (None, False):
            continue
        if opt not in own:
            raise ToolkitError(f"--{opt.replace('_', '-')} is not an option of study {a.name}")
        if opt == "quiet":
            kw["progress"] = False
        elif opt in ("speeds", "amplitudes"):
            kw[opt] = tuple(_numbers(given, opt))
        elif opt == "surfaces":
            kw[opt] = tuple(x.strip() for x in given.split(","))
        else:
            kw[opt] = given
    summary = run_study(a.name, **kw)
    print(summary["headline"])
    print("wrote " + ", ".join(summary["files"]))


def _numbers(text, what):
    """A comma-separated list of numbers (--speeds in km/h, --amplitudes in deg)."""
    try:
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise ToolkitError(f"--{what} '{text}': give comma-separated numbers") from None


def _value(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def cmd_info(a):
    fmu = ChassisFMU(a.fmu)
    print(f"{fmu.path}: {fmu.md.description}")
    print("vehicles (presets): " + ", ".join(fmu.items("vehicle.preset")) + "; or a .json vehicle file (docs/parameters.md)")
    print("manoeuvres: " + ", ".join(f"{k} ({m.description})" for k, m in MANOEUVRES.items()))
    pattern = a.filter
    match = (lambda n: True) if not pattern else (
        (lambda n: fnmatch.fnmatchcase(n.lower(), pattern.lower())) if any(c in pattern for c in "*?[")
        else (lambda n: pattern.lower() in n.lower()))
    values = {}
    if a.vehicle is not None:
        # The values the FMU uses for this vehicle: preset or file applied, then calculated.
        names = [v.name for v in fmu.md.modelVariables if v.causality in ("parameter", "calculatedParameter")
                 and v.type != "String" and match(v.name)]
        values = fmu.values(vehicle_values(fmu, a.vehicle), names) if names else {}
        print(f"values for vehicle {a.vehicle}")
    shown = 0
    for causality in ("input", "output", "parameter", "calculatedParameter"):
        names = [n for n in fmu.names(causality) if match(n)]
        if a.vehicle is not None and causality in ("input", "output"):
            continue
        if not names:
            continue
        print(f"\n{causality}s ({len(names)}):")
        for n in names:
            v = fmu.variables[n]
            if n in values:
                val = fmu.item_name(n, values[n]) if v.type == "Enumeration" else _value(values[n])
            else:
                val = ""
            rng = f"[{v.min}, {v.max}]" if v.min is not None or v.max is not None else ""
            print(f"  {n:44s} {val:>12s} {v.unit or '-':9s} {rng:26s} {v.description or ''}")
            if v.type == "Enumeration":
                items = ", ".join(f"{i.value} {i.name}" + (f" ({i.description})" if i.description else "")
                                  for i in v.declaredType.items)
                print(f"  {'':44s} items: {items}")
            shown += 1
    if not shown:
        raise ToolkitError(f"no variable matches '{pattern}'")


def build_parser():
    p = Parser(prog="chassis", description="Manoeuvres and analyses over Chassis.fmu (through fmpy)")
    p.add_argument("--fmu", help="path of Chassis.fmu (default: the project's fmu/Chassis.fmu)")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)

    def common(s, speed, vehicle):
        s.add_argument("--vehicle", help=f"preset (passengerCar, smallSuv, mediumSuv, truck) or a .json vehicle file "
                       f"(default {vehicle}, or the file of --param vehicle.file)")
        s.add_argument("--speed", default=speed, help=f"speed with unit: km/h, mph, m/s (default {speed})")
        s.add_argument("--param", action="append", metavar="NAME=VALUE",
                       help="any FMU parameter, repeatable; it wins over the command's own settings")
        s.add_argument("--out", default="out", help="output folder (default out/)")

    s = sub.add_parser("simulate", help="run a manoeuvre, print a summary, write CSV, JSON and a figure")
    common(s, "50 mph", "smallSuv")
    s.add_argument("--manoeuvre", default="fishhook", help=f"one of {', '.join(MANOEUVRES)} (default fishhook)")
    s.add_argument("--amplitude", help="steering-wheel amplitude (ramp: end angle), deg or rad (default per "
                   "manoeuvre; fishhook and sine-with-dwell: 6.5 A, nhtsa-j-turn: 8 A, A the angle for 0.3 g in the slowly "
                   "increasing steer at 50 mph)")
    s.add_argument("--stop-time", help="end of the run, s (default: the FMU's manoeuvre.endTime, which covers the "
                   "manoeuvre and what is judged after it)")
    s.add_argument("--surface", help="road surface of Burckhardt tyres: dry, wet, ice (refused for other tyre laws)")
    s.add_argument("--friction", type=float, help="friction scale on all wheels (1 = nominal)")
    s.add_argument("--road", help="road profile: flat, sine, bump, iso8608 or iso8608:C (class A-H)")
    s.add_argument("--gvwr", help="gross vehicle weight rating, kg, for the FMVSS 126 limits (default: the mass)")
    s.set_defaults(func=cmd_simulate)

    h = sub.add_parser("handling", help="understeer and roll gradients, characteristic speed, step and frequency response")
    common(h, "80 km/h", "passengerCar")
    h.set_defaults(func=cmd_handling)

    r = sub.add_parser("ride", help="heave transmissibility and ISO 2631-1 weighted RMS on an ISO 8608 road")
    common(r, "80 km/h", "passengerCar")
    r.add_argument("--road-class", default="C", help="ISO 8608 class A-H (default C)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_ride)

    st = sub.add_parser("study", help="the seeds' studies: hac (roll-heave stability, Hac 2005), allen (inertia "
                        "and handling report, Allen 2003), hassan (Monte Carlo sensitivity), truck (J-turn map); table, JSON, figures and a Markdown report (docs/studies.md)")
    st.add_argument("name", help="hac, allen, hassan (Monte Carlo sensitivity, Hassan 2021, on Dask) or truck "
                    "(J-turn mechanism map, the truck paper)")
    st.add_argument("--seed", type=int, help="hassan: seed of the draws (default 2024)")
    st.add_argument("--samples", type=int, help="hassan: parameter samples per parameter (default 40)")
    st.add_argument("--frequencies", type=int, help="hassan: road frequencies per parameter (default 40)")
    st.add_argument("--sobol-samples", type=int, help="hassan: Sobol base sample N (default: the largest power of "
                    "two whose N (D + 2) runs fit in the Monte Carlo budget; 0: none)")
    st.add_argument("--speeds", help="truck: entry speeds, km/h, comma-separated (default 20,25,...,80)")
    st.add_argument("--amplitudes", help="truck: steering-wheel amplitudes, deg, comma-separated (default 60,90,120,150,180)")
    st.add_argument("--surfaces", help="truck: dry, wet, ice, comma-separated (default all three)")
    st.add_argument("--workers", type=int, help="hassan, truck: local Dask worker processes (default one per CPU; 0: "
                    "serial)")
    st.add_argument("--scheduler", help="hassan, truck: address of a running Dask scheduler instead")
    st.add_argument("--quiet", action="store_true", help="hassan, truck: no progress bar")
    st.add_argument("--vehicle", help="preset or .json vehicle file (default: hac pickup; allen every preset)")
    st.add_argument("--speed", help="hac: fishhook entry speed (default 40 mph); allen: T_d sensitivity speed")
    st.add_argument("--ay0", type=float, help="hac: lateral acceleration of the linearised turn, m/s^2 (default 8.5)")
    st.add_argument("--param", action="append", metavar="NAME=VALUE", help="any FMU parameter, repeatable")
    st.add_argument("--out", default="out", help="output folder (default out/)")
    st.set_defaults(func=cmd_study)

    i = sub.add_parser("info", help="the FMU's inputs, outputs and parameters with units, ranges and enumeration items; "
                       "the presets")
    i.add_argument("--vehicle", help="show the values a preset or vehicle file gives every parameter and calculated "
                   "parameter")
    i.add_argument("--filter", help="only variables whose name contains this text (or matches it, with * ? [ ])")
    i.set_defaults(func=cmd_info)

    add_tyre_command(sub)
    add_commands(sub)  # compare, sweep, batch
    add_cosim(sub)
    add_procedure_command(sub)
    return p


def main(argv=None):
    try:
        a = build_parser().parse_args(argv)
        return a.func(a) or 0
    except ToolkitError as e:
        print(f"chassis: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("chassis: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
