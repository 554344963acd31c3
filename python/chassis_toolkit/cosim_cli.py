"""`chassis cosim SYSTEM.ssp`: run a connected system of FMUs (docs/cosimulation.md), print
its report, write the samples, the report and a figure."""
from pathlib import Path

from .fmu import ToolkitError
from .report import _plt, _save, atomic, write_json


def _pairs(pairs, what):
    out = {}
    for p in pairs or []:
        if "=" not in p or "." not in p.split("=", 1)[0]:
            raise ToolkitError(f"{what} '{p}' must be given as component.name=value")
        k, v = p.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _seconds(text, what):
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        raise ToolkitError(f"{what} '{text}': give a number of seconds") from None


def _figure(system, runs, path):
    """Yaw rate and steering for a sine with dwell, path and cross-track error for a
    driver, body acceleration for a ride: the panels the system's report reads."""
    from .cosim import identifiers
    plt = _plt()
    ids = identifiers(system)
    ch = next(c for c, i in ids.items() if i == "Chassis")
    driver = next((c for c, i in ids.items() if i == "Driver"), None)
    if driver:
        panels = [(f"{ch}.body.Y", "Y of the CG [m]", 1), (f"{driver}.path.crossTrackError", "cross-track error [m]", 1),
                  (f"{ch}.steer.appliedSteeringWheelAngle", "steering-wheel angle [deg]", 57.29577951308232)]
    elif "Skyhook" in ids.values():
        panels = [(f"{ch}.body.az", "body a_z [m/s2]", 1), (f"{ch}.tyre.fl.Fz", "F_z front left [N]", 1)]
    else:
        panels = [(f"{ch}.body.yawRate", "yaw rate [deg/s]", 57.29577951308232),
                  (f"{ch}.steer.appliedSteeringWheelAngle", "steering-wheel angle [deg]", 57.29577951308232)]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.4 * len(panels)), sharex=True)
    for ax, (name, label, scale) in zip(axes, panels):
        for lab, res in runs:
            ax.plot(res.frame["time"], res.frame[name] * scale, label=lab)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend()
    axes[0].set_title(system.description, fontsize=9)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def cmd_cosim(a):
    from .cosim import cosimulate, read_ssp, report, report_record
    system = read_ssp(a.system)
    params = _pairs(a.param, "--param")
    record = report_record(system)
    stop = _seconds(a.stop_time, "--stop-time")
    step = _seconds(a.step, "--step")
    res = cosimulate(system, stop_time=stop, step=step, record=record, parameters=params)
    summary, lines = report(system, res)
    runs = [("as in the file", res)]
    for line in lines:
        print(line)
    if a.versus:
        other = {**params, **_pairs(a.versus, "--versus")}
        res2 = cosimulate(system, stop_time=stop, step=step, record=record, parameters=other)
        summary2, lines2 = report(system, res2)
        label = ", ".join(a.versus)
        print(f"versus {label}:")
        for line in lines2[2:]:
            print(f"  {line}")
        runs.append((label, res2))
        summary = {"as_given": summary, "versus": {"parameters": a.versus, **summary2}}
    out = Path(a.out)
    if out.exists() and not out.is_dir():
        raise ToolkitError(f"--out {out} is a file: give a folder (it is created if missing)")
    out.mkdir(parents=True, exist_ok=True)
    stem = f"cosim_{system.name}"
    with atomic(out / f"{stem}.csv") as tmp:
        res.frame.to_csv(tmp, index=False)
    write_json({"system": system.name, "file": str(a.system), "parameters": params, **summary}, out / f"{stem}.json")
    _figure(system, runs, out / f"{stem}.png")
    print(f"wrote {out / stem}.csv, {out / stem}.json, {out / stem}.png")


def add_cosim(sub):
    c = sub.add_parser("cosim", help="run an SSP system of FMUs (systems/*.ssp) at a fixed communication step; "
                       "report, CSV, JSON and a figure")
    c.add_argument("system", help="SSP file, e.g. systems/esc_swd.ssp")
    c.add_argument("--stop-time", help="end of the run, s (default: the file's DefaultExperiment)")
    c.add_argument("--step", help="communication step, s (default: the file's, 1 ms)")
    c.add_argument("--param", action="append", metavar="COMPONENT.NAME=VALUE",
                   help="a parameter of one component over the file's values, repeatable")
    c.add_argument("--versus", action="append", metavar="COMPONENT.NAME=VALUE",
                   help="run again with this change too and overlay both (e.g. esc.esc.enabled=false), repeatable")
    c.add_argument("--out", default="out", help="output folder (default out/)")
    c.set_defaults(func=cmd_cosim)
