"""`truck`: where the truck of the truck paper (seed 004) rolls over and where it slides.

The paper's J-turn (eq 2.18, tau `manoeuvre.tau`), run as the paper runs it (speed held,
`truck_paper.run_case`), over a grid of entry speed (20-80 km/h) x surface (dry asphalt, wet
gravel, ice; the Burckhardt surfaces of its Table 1) x steering-wheel amplitude. Each run's
mechanism is the FMU's own verdict (`monitor.mechanism`: stable, rolloverWarning for
|LTR| > 0.8, wheelLiftOff, sideSlip for eta saturated, combined, spinOut), its peak |LTR| (the
larger axle's) and eta_max are held at the first two-wheel lift-off, as the summaries hold
them. The map marks the paper's table points (120 deg: sec 3.1, sec 3.2 and Table 3) with the
paper's mechanism beside the model's.

The paper's "combined" is not the FMU's. The FMU calls a run combined when eta reaches 1
(friction saturated) and the wheels lift; the paper calls its dry 55-60 km/h runs combined
because "both LTR_max and eta_max approach unity" (sec 3.3; sec 3.1: eta_max "approximately
1.0" at 60 km/h), and its 50 km/h run, lifted at eta_max 0.797 (Fig 8), wheel lift-off. The
map's `paper_reading` column applies that reading: a wheelLiftOff run whose eta_max is at
least ETA_APPROACHES_UNITY is combined. The paper gives no number; 0.95 lies between its own
0.797 and unity, and every value from 0.93 to 0.98 gives the same mechanisms at the paper's
points. The agreement with the paper is counted on this reading, and on the FMU's strict
verdict beside it."""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from . import markdown_table, write_outputs
from .. import truck_paper
from ..batch import batch
from ..cases import Case
from ..fmu import ChassisFMU, ToolkitError

SPEEDS_KMH = tuple(float(v) for v in range(20, 81, 5))          # 13 speeds
SURFACES = ("dry", "wet", "ice")
AMPLITUDES_DEG = (60.0, 90.0, 120.0, 150.0, 180.0)              # the paper's 120 deg in the middle
ETA_APPROACHES_UNITY = 0.95
MECHANISMS = ("stable", "rolloverWarning", "wheelLiftOff", "sideSlip", "combined", "spinOut")
COLOURS = {"stable": "#b8e0b8", "rolloverWarning": "#ffe08a", "wheelLiftOff": "#f4a582", "sideSlip": "#92c5de",
           "combined": "#c2a5cf", "spinOut": "#878787"}


def cases(speeds=SPEEDS_KMH, surfaces=SURFACES, amplitudes=AMPLITUDES_DEG, params=None):
    """The grid as batch cases, in the order surface, amplitude, speed."""
    hold = {"speed.mode": "hold", **(params or {})}  # the paper's constant speed (truck_paper)
    return [Case(vehicle="truck", manoeuvre="j-turn", speed=v / 3.6, amplitude=math.radians(a), surface=s,
                 params=hold)
            for s in surfaces for a in amplitudes for v in speeds]


def run(fmu=None, out="out", speeds=SPEEDS_KMH, surfaces=SURFACES, amplitudes=AMPLITUDES_DEG, params=None,
        workers=None, scheduler=None, client=None, figures=True, progress=True, vehicle=None, speed=None):
    """The map; returns its summary dict (tables, the paper's points, timings, files)."""
    if vehicle not in (None, "truck"):
        raise ToolkitError("the truck study runs the truck preset (the paper's vehicle); --vehicle is not an option of it")
    if speed is not None:
        raise ToolkitError("the truck study sweeps the speed itself (20-80 km/h); use --speeds to change the grid")
    for s in surfaces:
        if s not in truck_paper.BURCKHARDT:
            raise ToolkitError(f"unknown surface '{s}' (dry, wet, ice)")
    if not speeds or not amplitudes or not surfaces:
        raise ToolkitError("the truck map needs at least one speed, surface and amplitude")
    fmu = fmu if isinstance(fmu, ChassisFMU) else ChassisFMU(fmu)
    grid = cases(speeds, surfaces, amplitudes, params)
    t0 = time.perf_counter()
    result = batch(grid, fmu, workers=workers, scheduler=scheduler, client=client, progress=progress)
    wall = time.perf_counter() - t0
    if result.failed:
        r = result.failed[0]
        raise ToolkitError(f"truck: {len(result.failed)} runs failed, the first ({r.case.label()}): {r.error}")
    f = result.frame
    points = [(sf, float(a), float(v)) for sf in surfaces for a in amplitudes for v in speeds]  # the order of `cases`
    table = pd.DataFrame(dict(surface=[p[0] for p in points], speed_kmh=[p[2] for p in points],
                              amplitude_deg=[p[1] for p in points],
                              mechanism=f["mechanism"].to_numpy(),
                              peak_ltr=np.maximum(f["peak_ltr_front"], f["peak_ltr_rear"]).to_numpy(),
                              peak_ltr_front=f["peak_ltr_front"].to_numpy(), peak_ltr_rear=f["peak_ltr_rear"].to_numpy(),
                              eta_max=f["eta_max"].to_numpy(), peak_ay_g=f["peak_ay_g"].to_numpy(),
                              peak_roll_deg=f["peak_roll_deg"].to_numpy(),
                              two_wheel_lift_off=f["two_wheel_lift_off"].to_numpy(),
                              ended_by_fmu_s=f["stopped_at_s"].to_numpy() if "stopped_at_s" in f else np.nan))
    table["paper_reading"] = [paper_reading(m, e) for m, e in zip(table["mechanism"], table["eta_max"])]
    points = paper_points(table)
    agree = int(points["agrees"].sum()) if len(points) else 0
    strict = int(points["agrees_strict"].sum()) if len(points) else 0
    summary = dict(speeds_kmh=list(speeds), surfaces=list(surfaces), amplitudes_deg=list(amplitudes),
                   runs=len(grid), wall_s=wall, paper_points=len(points), paper_points_agree=agree,
                   paper_points_agree_strict=strict, eta_approaches_unity=ETA_APPROACHES_UNITY)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tables = dict(map=table, paper_points=points)
    figs = plot(table, points, out / "truck_map.png") if figures else []
    summary["headline"] = "\n".join(headline(summary, points))
    paths = write_outputs(out, "truck", tables, summary, report_text(summary, tables, figs))
    summary["files"] = [str(x) for x in paths + figs]
    summary["tables"] = tables
    return summary


def paper_reading(mechanism, eta_max):
    """The paper's mechanism for a run the FMU judged `mechanism` (module doc)."""
    return "combined" if mechanism == "wheelLiftOff" and eta_max >= ETA_APPROACHES_UNITY else mechanism


def paper_points(table):
    """The paper's points that lie on the grid (all at 120 deg): its J-turn table (sec 3.1,
    3.2 and Table 3, `truck_paper.PAPER`) and its boundary map (sec 3.3,
    `truck_paper.BOUNDARY_MAP`), the paper's mechanism beside the map's."""
    rows = []
    table_points = {(s, float(v)): p for (s, v), p in truck_paper.PAPER.items()}
    points = [(s, v, p["mechanism"], "table") for (s, v), p in table_points.items()]
    points += [(s, v, m, "map") for s, v, m in truck_paper.boundary_points() if (s, v) not in table_points]
    for surface, kmh, mech, source in points:
        hit = table[(table.surface == surface) & np.isclose(table.speed_kmh, kmh) & np.isclose(table.amplitude_deg, 120.0)]
        if hit.empty:
            continue
        r = hit.iloc[0]
        p = table_points.get((surface, kmh), {})
        rows.append(dict(surface=surface, speed_kmh=kmh, amplitude_deg=120.0, source=source, paper=mech,
                         model=r.mechanism, reading=r.paper_reading, agrees=mech == r.paper_reading,
                         agrees_strict=mech == r.mechanism, peak_ltr=r.peak_ltr,
                         paper_ltr=p.get("ltr_max", max(p["ltr"]) if "ltr" in p else (1.0 if p.get("lift_off") else math.nan)),
                         eta_max=r.eta_max, paper_eta=p.get("eta_max", math.nan)))
    cols = ["surface", "speed_kmh", "amplitude_deg", "source", "paper", "model", "reading", "agrees", "agrees_strict",
            "peak_ltr", "paper_ltr", "eta_max", "paper_eta"]
    return pd.DataFrame(rows, columns=cols).sort_values(["surface", "speed_kmh"], kind="stable").reset_index(drop=True)


def headline(s, points):
    lines = [f"grid                 {len(s['speeds_kmh'])} speeds {s['speeds_kmh'][0]:g}-{s['speeds_kmh'][-1]:g} km/h x "
             f"{', '.join(s['surfaces'])} x {', '.join(f'{a:g}' for a in s['amplitudes_deg'])} deg: "
             f"{s['runs']} J-turns in {s['wall_s']:.1f} s"]
    for r in points[points.source == "table"].itertuples():
        lines.append(f"paper table point    {r.surface} {r.speed_kmh:.0f} km/h 120 deg: paper {r.paper}, map {r.model}"
                     f"{'' if r.reading == r.model else f' ({r.reading} on the paper reading)'}"
                     f" (LTR {r.peak_ltr:.3f}, eta {r.eta_max:.3f}){'' if r.agrees else '  DIFFERS'}")
    t = points[points.source == "table"]
    lines.append(f"agreement            {int(t.agrees.sum())} of {len(t)} table points, {s['paper_points_agree']} of "
                 f"{s['paper_points']} with the boundary map's (sec 3.3), the paper's combined read as wheel lift-off "
                 f"with eta_max >= {ETA_APPROACHES_UNITY:g}; {s['paper_points_agree_strict']} of {s['paper_points']} "
                 "on the FMU's strict verdict")
    for r in points[~points.agrees].itertuples():
        lines.append(f"differs              {r.surface} {r.speed_kmh:.0f} km/h: paper {r.paper}, map {r.reading} "
                     f"(LTR {r.peak_ltr:.3f}, eta {r.eta_max:.3f})")
    return lines


def plot(table, points, path):
    """One panel per surface: the mechanism over speed x amplitude (cells), peak |LTR| and
    eta_max contours, the paper's points (circle: same mechanism, cross: different; the
    table's points labelled with the paper's mechanism)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch
    surfaces = list(dict.fromkeys(table.surface))
    fig, axes = plt.subplots(1, len(surfaces), figsize=(5.0 * len(surfaces), 4.6), squeeze=False, sharey=True)
    cmap = ListedColormap([COLOURS[m] for m in MECHANISMS])
    names = {"dry": "dry asphalt", "wet": "wet gravel", "ice": "ice"}
    for ax, s in zip(axes[0], surfaces):
        d = table[table.surface == s]
        v = np.sort(d.speed_kmh.unique())
        a = np.sort(d.amplitude_deg.unique())
        grid = lambda col: d.pivot(index="amplitude_deg", columns="speed_kmh", values=col).loc[a, v].to_numpy()  # noqa: E731
        mech = np.vectorize(MECHANISMS.index)(grid("mechanism"))
        ax.pcolormesh(_edges(v), _edges(a), mech, cmap=cmap, vmin=-0.5, vmax=len(MECHANISMS) - 0.5, shading="flat")
        if len(v) > 1 and len(a) > 1:
            c = ax.contour(v, a, grid("peak_ltr"), levels=[0.5, 0.8, 0.95], colors="k", linewidths=0.9)
            ax.clabel(c, fmt="LTR %.2g", fontsize=7)
            e = ax.contour(v, a, grid("eta_max"), levels=[0.5, 0.8, 0.95], colors="navy", linestyles="--", linewidths=0.9)
            ax.clabel(e, fmt="eta %.2g", fontsize=7)
        p = points[points.surface == s]
        for r in p.itertuples():
            ax.plot(r.speed_kmh, r.amplitude_deg, marker="o" if r.agrees else "X", ms=9, mfc="none" if r.agrees else "r",
                    mec="k", mew=1.5)
            if r.source == "table":
                ax.annotate(f"paper: {r.paper}", (r.speed_kmh, r.amplitude_deg), xytext=(2, 8), textcoords="offset points",
                            fontsize=6.5, rotation=50)
        ax.set_title(f"J-turn, truck, {names.get(s, s)}", fontsize=10)
        ax.set_xlabel("entry speed, km/h (held)")
    axes[0][0].set_ylabel("steering-wheel amplitude, deg")
    handles = [Patch(color=COLOURS[m], label=m) for m in MECHANISMS if m in set(table.mechanism)]
    handles.append(plt.Line2D([], [], marker="o", mfc="none", mec="k", ls="", label="paper point (table or sec 3.3 map), same mechanism"))
    if not points.empty and not points.agrees.all():
        handles.append(plt.Line2D([], [], marker="X", mfc="r", mec="k", ls="", label="paper point, different"))
    fig.tight_layout()
    # The legend below the panels, kept in the file by a tight bounding box.
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=len(handles), fontsize=7,
               frameon=False)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    files = [Path(path)]
    return files


def _edges(x):
    x = np.asarray(x, dtype=float)
    if len(x) == 1:
        return np.array([x[0] - 0.5, x[0] + 0.5])
    m = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (m[0] - x[0])], m, [x[-1] + (x[-1] - m[-1])]])


def report_text(s, tables, figs):
    p = tables["paper_points"]
    t = tables["map"]
    count = t.groupby(["surface", "mechanism"]).size().unstack(fill_value=0).reset_index()
    lines = ["# The truck paper: rollover and side-slip map of the J-turn", "",
             f"Truck preset, J-turn (eq 2.18) at held speed over {len(s['speeds_kmh'])} speeds "
             f"({s['speeds_kmh'][0]:g}-{s['speeds_kmh'][-1]:g} km/h) x {len(s['surfaces'])} surfaces x "
             f"{len(s['amplitudes_deg'])} steering-wheel amplitudes: {s['runs']} runs in {s['wall_s']:.1f} s. "
             "Mechanism: the FMU's monitor; peak |LTR| (larger axle) and eta_max held at the first two-wheel lift-off.",
             "", "## Against the seed: the paper's points (120 deg), its J-turn table and its boundary map (sec 3.3)", "",
             markdown_table(p, ".3g"), "",
             f"{s['paper_points_agree']} of {s['paper_points']} points have the paper's mechanism (column "
             "`reading`), reading the paper's combined as it defines it: the wheels lifted while 'both LTR_max and "
             "eta_max approach unity' (sec 3.3), taken as wheel lift-off with eta_max >= "
             f"{s['eta_approaches_unity']:g} (the paper gives no number; its own 50 km/h lift-off at eta_max 0.797 "
             "stays wheel lift-off, and any value from 0.93 to 0.98 gives the same result here). On the FMU's strict "
             "verdict (column `model`: combined only when eta reaches 1), "
             f"{s['paper_points_agree_strict']} of {s['paper_points']} agree: its eta_max at the dry 55 and 60 km/h "
             "lift-offs is just short of 1.", "",
             "## Runs by mechanism", "", markdown_table(count), ""]
    lines += [f"![{Path(f).stem}]({Path(f).name})" for f in figs]
    return "\n".join(lines) + "\n"
