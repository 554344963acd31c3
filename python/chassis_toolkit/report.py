"""CSV and figure of a run."""
import math
from pathlib import Path

import numpy as np


def write_csv(res, path):
    path = Path(path)
    names = list(res.dtype.names)
    np.savetxt(path, np.column_stack([res[n] for n in names]), delimiter=",", header=",".join(names), comments="")
    return path


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_run(res, path, title=""):
    plt = _plt()
    t = res["time"]
    fig, ax = plt.subplots(4, 2, figsize=(11, 11))
    panels = [
        (ax[0, 0], [("steer.appliedSteeringWheelAngle", "steering wheel", math.degrees(1))], "steering-wheel angle [deg]"),
        (ax[0, 1], [("body.ay", "a_y", 1 / 9.80665)], "lateral acceleration [g]"),
        (ax[1, 0], [("body.roll", "roll", math.degrees(1))], "roll angle [deg]"),
        (ax[1, 1], [("body.yawRate", "yaw rate", math.degrees(1))], "yaw rate [deg/s]"),
        (ax[2, 0], [("axle.front.LTR", "front", 1), ("axle.rear.LTR", "rear", 1)], "load transfer ratio LTR [-]"),
        (ax[2, 1], [(f"tyre.{c}.eta", c, 1) for c in ("fl", "fr", "rl", "rr")], "friction utilisation eta [-]"),
        (ax[3, 0], [("body.sideslip", "sideslip", math.degrees(1))], "body sideslip angle [deg]"),
    ]
    for a, series, label in panels:
        for name, lab, k in series:
            a.plot(t, res[name] * k, label=lab)
        a.set_xlabel("time [s]")
        a.set_ylabel(label)
        a.grid(True)
        if len(series) > 1:
            a.legend()
    a = ax[3, 1]
    a.plot(res["body.X"], res["body.Y"])
    a.set_xlabel("X [m]")
    a.set_ylabel("Y [m]")
    a.set_aspect("equal", adjustable="datalim")
    a.set_title("path (ISO 8855 earth axes)")
    a.grid(True)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def plot_bode(f, mag, phase, path, title=""):
    plt = _plt()
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    ax[0].loglog(f, mag)
    ax[0].set_ylabel("|yaw rate / steering-wheel angle| [1/s]")
    ax[1].semilogx(f, phase)
    ax[1].set_ylabel("phase [deg]")
    ax[1].set_xlabel("frequency [Hz]")
    for a in ax:
        a.grid(True, which="both")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def plot_transmissibility(f, tr, path, title="body heave acceleration / road acceleration (equal left and right)"):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.loglog(f, tr, "o-")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("transmissibility [-]")
    ax.grid(True, which="both")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
