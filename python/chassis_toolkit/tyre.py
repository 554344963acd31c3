"""`chassis tyre [FILE.tir]`: a tyre's characteristic through the FMU's tyre rig.

The FMU holds its front axle's tyre (a `.tir` file through `tyre.front.tirFile`, or any
preset's tyre law) at the load, slips, camber and speed of its `tyreRig.*` inputs and gives
the steady-state `tyreRig.Fx`, `tyreRig.Fy`, `tyreRig.Mz` at once, with no step: the same law
and coefficients a vehicle drives on, read through fmpy like everything else in the toolkit.

Curves, at 0.5, 1 and 1.5 times the law's nominal load (`tyreRig.nominalLoad`) and cambers 0
and 3 deg: F_x(kappa), F_y(alpha), M_z(alpha); the friction ellipse (F_x, F_y) over slip
ratio at four slip angles, nominal load; and the cornering and longitudinal slip
stiffnesses (central differences at zero slip) against load. Signs are the FMU's ISO 8855
wheel axes: a positive slip angle gives a positive F_y, a positive slip ratio drives."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .fmu import ChassisFMU, Run, ToolkitError, logging_to
from .scenario import vehicle_file, vehicle_values

INPUTS = ("tyreRig.Fz", "tyreRig.slipRatio", "tyreRig.slipAngle", "tyreRig.camber", "tyreRig.speed")
OUTPUTS = ("tyreRig.Fx", "tyreRig.Fy", "tyreRig.Mz", "tyreRig.muPeak")
LOAD_FACTORS = (0.5, 1.0, 1.5)
CAMBERS_DEG = (0.0, 3.0)
KAPPA = np.linspace(-0.5, 0.5, 201)
ALPHA_DEG = np.linspace(-15.0, 15.0, 121)
ELLIPSE_ALPHA_DEG = (1.0, 2.0, 4.0, 8.0)
STIFFNESS_LOAD_FACTORS = np.linspace(0.25, 2.0, 8)
STIFFNESS_STEP = 1e-4  # slip ratio or rad: central difference at zero slip
SPEED = 16.7  # m/s, wheel speed of the rig (the usual measurement speed LONGVL)


class TyreRig:
    """One FMU instance initialised with `start_values`, whose rig is evaluated point by
    point: set the five inputs, get the four outputs (a context manager; the instance is
    freed on leaving)."""

    def __init__(self, fmu: ChassisFMU, start_values: dict):
        self.fmu = fmu
        self.start_values = {k: fmu.check_value(k, v) for k, v in start_values.items()}
        self.run = Run()
        self._in = [fmu.var(n).valueReference for n in INPUTS]
        self._out = [fmu.var(n).valueReference for n in OUTPUTS]
        self._nominal = fmu.var("tyreRig.nominalLoad").valueReference

    def __enter__(self):
        from fmpy.simulation import apply_start_values

        self.slave = self.fmu._instantiate()
        try:
            with logging_to(self.run):
                self.slave.setupExperiment(startTime=0.0)
                apply_start_values(self.slave, self.fmu.md, dict(self.start_values))
                self.slave.enterInitializationMode()
                self.slave.exitInitializationMode()
        except Exception as e:  # fmpy raises a plain Exception with the FMU's status
            self.slave.freeInstance()
            raise ToolkitError(f"the FMU refused the tyre: {self.run.reason() or e}") from None
        self.nominal_load = float(self.slave.getReal([self._nominal])[0])
        self.law = self.fmu.item_name("tyre.front.law", self.slave.getInteger([self.fmu.var("tyre.front.law").valueReference])[0])
        return self

    def __exit__(self, *exc):
        try:
            self.slave.terminate()
        except Exception:  # an instance left in the error state by a refused input
            pass
        self.slave.freeInstance()

    def forces(self, fz, kappa, alpha, gamma, speed=SPEED):
        """(F_x, F_y, M_z, mu_peak) arrays at the broadcast inputs (N, -, rad, rad, m/s)."""
        args = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (fz, kappa, alpha, gamma, speed)))
        out = np.empty((args[0].size, len(OUTPUTS)))
        with logging_to(self.run):
            for k, point in enumerate(zip(*(a.ravel() for a in args))):
                try:
                    self.slave.setReal(self._in, list(point))
                    out[k] = self.slave.getReal(self._out)
                except Exception as e:  # fmpy raises a plain Exception with the FMU's status
                    raise ToolkitError(f"tyre rig: {self.run.reason() or e}") from None
        return tuple(out[:, j].reshape(args[0].shape) for j in range(len(OUTPUTS)))


def rig_start_values(fmu, tir=None, vehicle=None, params=None):
    """Start values of the rig: the vehicle (default the passenger car) and, when `tir` is
    given, that `.tir` file as the front tyre (a path as given, or relative to the FMU's
    resources/, as the FMU resolves it); `params` last."""
    params = dict(params or {})
    if tir is not None and "tyre.front.tirFile" in params:
        raise ToolkitError("give the .tir file once: as the argument or as --param tyre.front.tirFile, not both")
    sv = vehicle_values(fmu, vehicle if vehicle is not None or "vehicle.file" in params else "passengerCar", params)
    if tir is not None:
        params["tyre.front.tirFile"] = tir
    if "tyre.front.tirFile" in params:
        params["tyre.front.tirFile"] = vehicle_file(fmu, str(params["tyre.front.tirFile"]), ".tir file", "*.tir")
    sv.update({k: v for k, v in params.items() if k != "vehicle.file"})
    return sv


@dataclass
class TyreCurves:
    """The curves (one long table) and the figures of merit at each load."""
    table: pd.DataFrame
    stiffness: pd.DataFrame
    nominal_load: float
    label: str

    def at_nominal(self):
        row = self.stiffness.iloc[(self.stiffness["Fz"] - self.nominal_load).abs().argmin()]
        return row

    def peaks(self):
        """Peak |F_x| and |F_y| of the pure-slip curves at each load, camber 0."""
        t = self.table[self.table["camber_deg"] == 0.0]
        rows = []
        for fz, g in t.groupby("Fz"):
            fx = g[g["curve"] == "Fx(kappa)"]["Fx"].abs()
            fy = g[g["curve"] == "Fy(alpha)"]["Fy"].abs()
            rows.append(dict(Fz=fz, peak_Fx=float(fx.max()), peak_Fy=float(fy.max()),
                             mu_x=float(fx.max() / fz), mu_y=float(fy.max() / fz)))
        return pd.DataFrame(rows)

    def lines(self):
        s = self.at_nominal()
        out = [f"tyre                 {self.label}",
               f"nominal load         {self.nominal_load:.0f} N",
               f"cornering stiffness  {s['C_alpha']:.0f} N/rad at {s['Fz']:.0f} N ({s['C_alpha'] * math.pi / 180:.0f} N/deg)",
               f"slip stiffness       {s['C_kappa']:.0f} N at {s['Fz']:.0f} N",
               "load N   peak Fx N  mu_x   peak Fy N  mu_y   (pure slip, camber 0, within the plotted slips)"]
        for _, r in self.peaks().iterrows():
            out.append(f"{r['Fz']:6.0f}  {r['peak_Fx']:9.0f}  {r['mu_x']:.3f}  {r['peak_Fy']:9.0f}  {r['mu_y']:.3f}")
        return out


def curves(rig: TyreRig, label: str = "") -> TyreCurves:
    fz0 = rig.nominal_load
    parts = []
    for factor in LOAD_FACTORS:
        fz = factor * fz0
        for g_deg in CAMBERS_DEG:
            g = math.radians(g_deg)
            fx, fy, mz, mu = rig.forces(fz, KAPPA, 0.0, g)
            parts.append(pd.DataFrame(dict(curve="Fx(kappa)", Fz=fz, camber_deg=g_deg, kappa=KAPPA, alpha_deg=0.0,
                                           Fx=fx, Fy=fy, Mz=mz, mu_peak=mu)))
            a = np.radians(ALPHA_DEG)
            fx, fy, mz, mu = rig.forces(fz, 0.0, a, g)
            parts.append(pd.DataFrame(dict(curve="Fy(alpha)", Fz=fz, camber_deg=g_deg, kappa=0.0, alpha_deg=ALPHA_DEG,
                                           Fx=fx, Fy=fy, Mz=mz, mu_peak=mu)))
    for a_deg in ELLIPSE_ALPHA_DEG:
        fx, fy, mz, mu = rig.forces(fz0, KAPPA, math.radians(a_deg), 0.0)
        parts.append(pd.DataFrame(dict(curve="ellipse", Fz=fz0, camber_deg=0.0, kappa=KAPPA, alpha_deg=a_deg,
                                       Fx=fx, Fy=fy, Mz=mz, mu_peak=mu)))
    loads = STIFFNESS_LOAD_FACTORS * fz0
    h = STIFFNESS_STEP
    fy_p = rig.forces(loads, 0.0, h, 0.0)[1]
    fy_m = rig.forces(loads, 0.0, -h, 0.0)[1]
    fx_p = rig.forces(loads, h, 0.0, 0.0)[0]
    fx_m = rig.forces(loads, -h, 0.0, 0.0)[0]
    stiffness = pd.DataFrame(dict(Fz=loads, C_alpha=(fy_p - fy_m) / (2 * h), C_kappa=(fx_p - fx_m) / (2 * h)))
    return TyreCurves(pd.concat(parts, ignore_index=True), stiffness, fz0, label)


def plot(c: TyreCurves, path):
    from .report import _plt, _save

    plt = _plt()
    fig, ax = plt.subplots(2, 3, figsize=(14, 8))
    styles = {0.0: "-", 3.0: "--"}
    colours = dict(zip(sorted(c.table[c.table["curve"] != "ellipse"]["Fz"].unique()), ("tab:blue", "tab:green", "tab:red")))
    for (curve, fz, g), d in c.table[c.table["curve"] != "ellipse"].groupby(["curve", "Fz", "camber_deg"]):
        kw = dict(color=colours[fz], ls=styles.get(g, ":"), label=f"{fz:.0f} N, {g:g} deg")
        if curve == "Fx(kappa)":
            ax[0, 0].plot(d["kappa"], d["Fx"], **kw)
        else:
            ax[0, 1].plot(d["alpha_deg"], d["Fy"], **kw)
            ax[0, 2].plot(d["alpha_deg"], d["Mz"], **kw)
    for a_deg, d in c.table[c.table["curve"] == "ellipse"].groupby("alpha_deg"):
        ax[1, 0].plot(d["Fy"], d["Fx"], label=f"alpha {a_deg:g} deg")
    ax[1, 1].plot(c.stiffness["Fz"], c.stiffness["C_alpha"] * math.pi / 180, "o-")
    ax[1, 2].plot(c.stiffness["Fz"], c.stiffness["C_kappa"], "o-")
    for a, (x, y, title) in zip(ax.flat, [("slip ratio", "F_x [N]", "longitudinal force, pure slip"),
                                          ("slip angle [deg]", "F_y [N]", "lateral force, pure slip"),
                                          ("slip angle [deg]", "M_z [N m]", "aligning moment, pure slip"),
                                          ("F_y [N]", "F_x [N]", f"combined slip at {c.nominal_load:.0f} N (kappa -0.5..0.5)"),
                                          ("F_z [N]", "C_alpha [N/deg]", "cornering stiffness"),
                                          ("F_z [N]", "C_kappa [N]", "longitudinal slip stiffness")]):
        a.set_xlabel(x)
        a.set_ylabel(y)
        a.set_title(title, fontsize=10)
        a.grid(True, alpha=0.3)
    ax[0, 0].legend(fontsize=7)
    ax[1, 0].legend(fontsize=7)
    ax[1, 0].set_aspect("equal", adjustable="datalim")
    fig.suptitle(f"tyre rig: {c.label} (ISO 8855 wheel axes)")
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out


def cmd_tyre(a):
    from .cli_args import _fmu_params, _out
    from .report import atomic, write_json

    fmu = ChassisFMU(a.fmu)
    out = _out(a)
    params = _fmu_params(fmu, a)
    sv = rig_start_values(fmu, a.tir, a.vehicle, params)
    with TyreRig(fmu, sv) as rig:
        if "tyre.front.tirFile" in sv:
            label, stem = Path(sv["tyre.front.tirFile"]).name, Path(sv["tyre.front.tirFile"]).stem
        else:
            vehicle = Path(a.vehicle).stem if a.vehicle else "passengerCar"
            label, stem = f"front tyre of {vehicle} ({rig.law})", vehicle
        c = curves(rig, label)
    stem = f"tyre_{stem}"
    csv = out / f"{stem}.csv"
    with atomic(csv) as tmp:
        c.table.to_csv(tmp, index=False)
    s = c.at_nominal()
    js = write_json(dict(tyre=label, nominal_load_N=c.nominal_load, cornering_stiffness_N_per_rad=float(s["C_alpha"]),
                         slip_stiffness_N=float(s["C_kappa"]), stiffness_against_load=c.stiffness.to_dict("list"),
                         peaks=c.peaks().to_dict("records"), start_values=sv), out / f"{stem}.json")
    png = plot(c, out / f"{stem}.png")
    print("\n".join(c.lines()))
    print(f"wrote {csv}, {js}, {png}")


def add_command(sub):
    t = sub.add_parser("tyre", help="a tyre's curves through the FMU's tyre rig: Fx(kappa), Fy(alpha), Mz(alpha) at "
                       "three loads and two cambers, the friction ellipse, stiffnesses against load")
    t.add_argument("tir", nargs="?", help=".tir property file (a path, or relative to the FMU's resources/, e.g. "
                   "tyres/passengerCar_mf52.tir); default: the front tyre of --vehicle")
    t.add_argument("--vehicle", help="preset or .json vehicle file whose front tyre law is shown (default passengerCar)")
    t.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="any FMU parameter, repeatable (e.g. tyre.front.law, tyre.front.mf.PDY1)")
    t.add_argument("--out", default="out", help="output folder (default out/)")
    t.set_defaults(func=cmd_tyre)
