#!/usr/bin/env python3
"""Plots the tyre laws of crate `tyre` (force against slip for three loads), one PNG per law.

The curves come from the Rust laws themselves: `cargo run -p tyre --example curves` prints
them as CSV. Usage, from the repository root:

    .venv/bin/python tools/plot_tyres.py            # writes docs/img/tyre_*.png
    .venv/bin/python tools/plot_tyres.py --csv f.csv  # plot a saved CSV instead
"""

import argparse
import csv
import io
import math
import pathlib
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "img"


def load_rows(csv_path):
    if csv_path:
        text = pathlib.Path(csv_path).read_text()
    else:
        cmd = ["cargo", "run", "-q", "-p", "tyre", "--example", "curves"]
        text = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    rows = []
    for r in csv.DictReader(io.StringIO(text)):
        for key in ("fz", "kappa", "alpha_deg", "fx", "fy", "mz", "mu_peak"):
            r[key] = float(r[key])
        rows.append(r)
    return rows


def select(rows, law, sweep, surface="DryAsphalt"):
    """Rows of one law and sweep, grouped by load: {fz: [rows]}."""
    out = {}
    for r in rows:
        if r["law"] == law and r["sweep"] == sweep and r["surface"] == surface:
            out.setdefault(r["fz"], []).append(r)
    return out


def panel(ax, groups, x, y, xlabel, ylabel, title, scale=1.0):
    for fz, rs in sorted(groups.items()):
        ax.plot([r[x] for r in rs], [r[y] * scale for r in rs], label=f"F_z = {fz / 1000:g} kN")
    ax.axhline(0.0, color="0.7", lw=0.6)
    ax.axvline(0.0, color="0.7", lw=0.6)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def force_panels(rows, law, axes):
    panel(axes[0], select(rows, law, "alpha"), "alpha_deg", "fy", "slip angle alpha (deg)", "F_y (kN)", "lateral, kappa = 0", 1e-3)
    panel(axes[1], select(rows, law, "kappa"), "kappa", "fx", "slip ratio kappa (-)", "F_x (kN)", "longitudinal, alpha = 0", 1e-3)


def plot_magic_formula(rows):
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.4))
    force_panels(rows, "magic_formula", axes)
    panel(axes[2], select(rows, "magic_formula", "alpha"), "alpha_deg", "mz", "slip angle alpha (deg)", "M_z (N m)", "aligning moment")
    ax = axes[3]
    combined = [r for r in rows if r["law"] == "magic_formula" and r["sweep"] == "combined"]
    for alpha in sorted({r["alpha_deg"] for r in combined}):
        rs = [r for r in combined if r["alpha_deg"] == alpha]
        ax.plot([r["fx"] * 1e-3 for r in rs], [r["fy"] * 1e-3 for r in rs], label=f"alpha = {alpha:g} deg, kappa -1..1")
    # Friction ellipse at this load: semi-axes mu_x F_z and mu_y F_z (pure-slip peaks).
    pure_x = select(rows, "magic_formula", "kappa")[4000.0]
    pure_y = select(rows, "magic_formula", "alpha")[4000.0]
    dx = max(abs(r["fx"]) for r in pure_x) * 1e-3
    dy = max(abs(r["fy"]) for r in pure_y) * 1e-3
    steps = [i * 2 * math.pi / 360 for i in range(361)]
    ax.plot([dx * math.cos(t) for t in steps], [dy * math.sin(t) for t in steps], "k--", lw=0.8, label="friction ellipse")
    ax.set_xlabel("F_x (kN)")
    ax.set_ylabel("F_y (kN)")
    ax.set_title("combined slip, F_z = 4 kN")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower center")
    fig.suptitle("Magic Formula, default coefficients (Hassan eq 8; trail falls to zero at saturation)")
    save(fig, "tyre_magic_formula.png")


def plot_burckhardt(rows):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    force_panels(rows, "burckhardt", axes)
    for a in axes[:2]:
        a.set_title(a.get_title() + ", dry asphalt")
    ax = axes[2]
    for surface in ("DryAsphalt", "WetGravel", "Ice"):
        rs = [r for r in select(rows, "burckhardt", "kappa", surface)[4000.0] if r["kappa"] <= 0.0]
        ax.plot([-r["kappa"] for r in rs], [-r["fx"] / r["fz"] for r in rs], label=surface)
    ax.set_xlabel("braking slip -kappa = s (-)")
    ax.set_ylabel("mu = -F_x / F_z (-)")
    ax.set_title("mu(s) per surface (truck Table 1)")
    ax.plot([0.170], [1.171], "k+", ms=10)
    ax.annotate("1.171 at s = 0.170", (0.170, 1.171), textcoords="offset points", xytext=(8, -12), fontsize=8)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle("Burckhardt, mu(s) = C1 (1 - exp(-C2 s)) - C3 s on the resultant slip (truck eqs 2.10-2.12)")
    save(fig, "tyre_burckhardt.png")


def plot_linear(rows):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    force_panels(rows, "linear", axes)
    fig.suptitle("Linear tyre (no saturation; for bicycle-model checks)")
    save(fig, "tyre_linear.png")


def save(fig, name):
    OUT.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(OUT / name, dpi=110)
    plt.close(fig)
    print(OUT / name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--csv", help="CSV from `cargo run -p tyre --example curves` (default: run it)")
    args = parser.parse_args()
    rows = load_rows(args.csv)
    plot_magic_formula(rows)
    plot_burckhardt(rows)
    plot_linear(rows)


if __name__ == "__main__":
    main()
