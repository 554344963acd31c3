"""An independent Magic Formula 6.1 / 5.2 for the tests, written from the published equations
(Pacejka and Besselink, Tyre and Vehicle Dynamics, 3rd ed. 2012, sec 4.3.2, eqs 4.E1-4.E78,
turn slip left out: every zeta is 1), in the property file's own (TNO ISO) axes, with
Python's math library. It shares no code with the FMU's law (crates/tyre/src/mf61.rs):
the tests compare the FMU's tyre rig with it over grids of slip, load, camber, pressure
and speed.

MF 5.2 differs from 6.1 in (PAC2002 / MF-Tool 5.2 equations): no pressure terms; camber
gamma itself instead of sin(gamma); K_y with the fixed exponent 2 and no PKY5; S_Hy and S_Vy
with the camber terms PHY3 and PVY3/PVY4; B_t with QBZ4 gamma + QBZ5 |gamma|; D_t with
QDZ3 gamma (signed)."""
from __future__ import annotations

import math
import re
from pathlib import Path

A_MU = 10.0   # 4.E8
EPS = 1e-6    # the epsilons of 4.E13, 4.E25, 4.E38 (small against forces of newtons)

DEFAULTS = dict(
    LONGVL=16.7, LFZO=1, LCX=1, LMUX=1, LEX=1, LKX=1, LHX=1, LVX=1, LCY=1, LMUY=1, LEY=1, LKY=1, LKYC=1, LKZC=1,
    LHY=1, LVY=1, LTR=1, LRES=1, LXAL=1, LYKA=1, LVYKA=1, LS=1, LMUV=0, RCX1=1, RCY1=1, PKY4=2, NOMPRES=0, INFLPRES=0,
)


def read_tir(path_or_text):
    """{KEY: float} of every numeric `KEY = value` line (SI-unit files only; `$` comments);
    FITTYP gives the version."""
    text = Path(path_or_text).read_text() if isinstance(path_or_text, Path) else path_or_text
    c = dict(DEFAULTS)
    for line in text.splitlines():
        line = line.split("$", 1)[0].strip()
        m = re.match(r"^([A-Z_0-9]+)\s*=\s*([-+0-9.eEdD]+)$", line)
        if m:
            c[m.group(1)] = float(m.group(2).replace("D", "E").replace("d", "e"))
    if not c.get("INFLPRES"):
        c["INFLPRES"] = c["NOMPRES"]
    c["v52"] = int(c.get("FITTYP", 61)) in (6, 21)
    return c


def _sgn(x):
    return -1.0 if x < 0 else 1.0


def _mf(b, c, d, e, x):
    return d * math.sin(c * math.atan(b * x - e * (b * x - math.atan(b * x))))


def _weight(b, c, e, x):
    return math.cos(c * math.atan(b * x - e * (b * x - math.atan(b * x))))


def forces_file(p, fz, kappa, alpha, gamma, vx=0.0):
    """(F_x, F_y, M_z) in file axes at load fz (N), slip ratio kappa, slip angle alpha and
    inclination gamma (rad, file axes) and wheel speed vx (m/s)."""
    g = p.get
    if fz <= 0:
        return 0.0, 0.0, 0.0
    v52 = p["v52"]
    a_star = math.tan(alpha)                                              # 4.E3
    gs = gamma if v52 else math.sin(gamma)                                # 4.E4
    fz0p = g("LFZO") * g("FNOMIN")                                        # 4.E1
    dfz = (fz - fz0p) / fz0p                                              # 4.E2a
    dpi = 0.0 if v52 or not g("NOMPRES") else (g("INFLPRES") - g("NOMPRES")) / g("NOMPRES")  # 4.E2b
    vs = abs(vx) * math.hypot(kappa, a_star)
    decay = 1.0 + g("LMUV", 0) * vs / g("LONGVL")                         # 4.E7
    lmux, lmuy = g("LMUX") / decay, g("LMUY") / decay
    lmux_p = A_MU * lmux / (1 + (A_MU - 1) * lmux)                        # 4.E8
    lmuy_p = A_MU * lmuy / (1 + (A_MU - 1) * lmuy)
    k = lambda name: g(name, 0.0)  # noqa: E731  coefficient, 0 when absent

    # Pure longitudinal slip, 4.E9-4.E18.
    kx_slip = kappa + (k("PHX1") + k("PHX2") * dfz) * g("LHX")
    cx = k("PCX1") * g("LCX")
    mux = (k("PDX1") + k("PDX2") * dfz) * (1 + k("PPX3") * dpi + k("PPX4") * dpi ** 2) * (1 - k("PDX3") * gamma ** 2) * lmux
    dx = mux * fz
    ex = min(1.0, (k("PEX1") + k("PEX2") * dfz + k("PEX3") * dfz ** 2) * (1 - k("PEX4") * _sgn(kx_slip)) * g("LEX"))
    kxk = fz * (k("PKX1") + k("PKX2") * dfz) * math.exp(k("PKX3") * dfz) * (1 + k("PPX1") * dpi + k("PPX2") * dpi ** 2) * g("LKX")
    bx = kxk / (cx * dx + math.copysign(EPS, cx * dx))
    svx = fz * (k("PVX1") + k("PVX2") * dfz) * g("LVX") * lmux_p
    fx0 = _mf(bx, cx, dx, ex, kx_slip) + svx

    # Pure lateral slip, 4.E19-4.E30 (5.2: its camber shifts).
    cy = k("PCY1") * g("LCY")
    muy = (k("PDY1") + k("PDY2") * dfz) * (1 + k("PPY3") * dpi + k("PPY4") * dpi ** 2) * (1 - k("PDY3") * gs ** 2) * lmuy
    dy = muy * fz
    if v52:
        kya = (k("PKY1") * fz0p * math.sin(2 * math.atan(fz / (k("PKY2") * fz0p))) * (1 - k("PKY3") * abs(gs)) * g("LKY"))
        shy = (k("PHY1") + k("PHY2") * dfz) * g("LHY") + k("PHY3") * gs * g("LKYC")
        svy = fz * ((k("PVY1") + k("PVY2") * dfz) * g("LVY") + (k("PVY3") + k("PVY4") * dfz) * gs * g("LKYC")) * lmuy_p
    else:
        kya = (k("PKY1") * fz0p * (1 + k("PPY1") * dpi) * (1 - k("PKY3") * abs(gs))
               * math.sin(g("PKY4") * math.atan(fz / ((k("PKY2") + k("PKY5") * gs ** 2) * (1 + k("PPY2") * dpi) * fz0p)))
               * g("LKY"))
        svyg = fz * (k("PVY3") + k("PVY4") * dfz) * gs * g("LKYC") * lmuy_p
        svy = fz * (k("PVY1") + k("PVY2") * dfz) * g("LVY") * lmuy_p + svyg
        kyg0 = fz * (k("PKY6") + k("PKY7") * dfz) * (1 + k("PPY5") * dpi) * g("LKYC")
        shy = (k("PHY1") + k("PHY2") * dfz) * g("LHY") + (kyg0 * gs - svyg) / (kya + math.copysign(EPS, kya))
    ay = a_star + shy
    ey = min(1.0, (k("PEY1") + k("PEY2") * dfz) * (1 + k("PEY5") * gs ** 2 - (k("PEY3") + k("PEY4") * gs) * _sgn(ay)) * g("LEY"))
    by = kya / (cy * dy + math.copysign(EPS, cy * dy))
    fy0 = _mf(by, cy, dy, ey, ay) + svy

    # Combined slip, 4.E50-4.E67.
    bxa = max(0.0, (k("RBX1") + k("RBX3") * gs ** 2) * math.cos(math.atan(k("RBX2") * kappa)) * g("LXAL"))
    cxa, exa, shxa = g("RCX1"), min(1.0, k("REX1") + k("REX2") * dfz), k("RHX1")
    fx = fx0 * _weight(bxa, cxa, exa, a_star + shxa) / _weight(bxa, cxa, exa, shxa)
    byk = max(0.0, (k("RBY1") + k("RBY4") * gs ** 2) * math.cos(math.atan(k("RBY2") * (a_star - k("RBY3")))) * g("LYKA"))
    cyk, eyk, shyk = g("RCY1"), min(1.0, k("REY1") + k("REY2") * dfz), k("RHY1") + k("RHY2") * dfz
    gyk = _weight(byk, cyk, eyk, kappa + shyk) / _weight(byk, cyk, eyk, shyk)
    dvyk = muy * fz * (k("RVY1") + k("RVY2") * dfz + k("RVY3") * gs) * math.cos(math.atan(k("RVY4") * a_star))
    svyk = dvyk * math.sin(k("RVY5") * math.atan(k("RVY6") * kappa)) * g("LVYKA")
    fy = gyk * fy0 + svyk

    # Aligning moment, 4.E31-4.E49 with the combined-slip equivalent slips 4.E71-4.E78.
    r0 = k("UNLOADED_RADIUS")
    cos_a = math.cos(alpha)
    kya_p = kya + math.copysign(EPS, kya)
    sht = k("QHZ1") + k("QHZ2") * dfz + (k("QHZ3") + k("QHZ4") * dfz) * gs
    at = a_star + sht
    ar = a_star + shy + svy / kya_p
    lmuy_pos = max(lmuy, EPS)
    if v52:
        bt_camber = 1 + k("QBZ4") * gs + k("QBZ5") * abs(gs)
        dt_camber = 1 + k("QDZ3") * gs + k("QDZ4") * gs ** 2
    else:
        bt_camber = 1 + k("QBZ5") * abs(gs) + k("QBZ6") * gs ** 2
        dt_camber = 1 + k("QDZ3") * abs(gs) + k("QDZ4") * gs ** 2
    bt = (k("QBZ1") + k("QBZ2") * dfz + k("QBZ3") * dfz ** 2) * bt_camber * g("LKY") / lmuy_pos
    ct = k("QCZ1")
    dt = fz * (r0 / fz0p) * (k("QDZ1") + k("QDZ2") * dfz) * (1 - k("PPZ1") * dpi) * g("LTR") * dt_camber
    et = min(1.0, (k("QEZ1") + k("QEZ2") * dfz + k("QEZ3") * dfz ** 2)
             * (1 + (k("QEZ4") + k("QEZ5") * gs) * (2 / math.pi) * math.atan(bt * ct * at)))
    br = k("QBZ9") * g("LKY") / lmuy_pos + k("QBZ10") * by * cy
    dr = fz * r0 * ((k("QDZ6") + k("QDZ7") * dfz) * g("LRES")
                    + ((k("QDZ8") + k("QDZ9") * dfz) * (1 + k("PPZ2") * dpi) + (k("QDZ10") + k("QDZ11") * dfz) * abs(gs))
                    * gs * g("LKZC")) * lmuy * cos_a
    kk = kxk / kya_p * kappa
    at_eq = math.copysign(math.hypot(at, kk), at)
    ar_eq = math.copysign(math.hypot(ar, kk), ar)
    t = dt * math.cos(ct * math.atan(bt * at_eq - et * (bt * at_eq - math.atan(bt * at_eq)))) * cos_a
    mzr = dr * math.cos(math.atan(br * ar_eq))
    s = r0 * (k("SSZ1") + k("SSZ2") * fy / fz0p + (k("SSZ3") + k("SSZ4") * dfz) * gs) * g("LS")
    mz = -t * (fy - svyk) + mzr + s * fx
    return fx, fy, mz


def forces(p, fz, kappa, alpha, gamma, vx=0.0):
    """(F_x, F_y, M_z) with the FMU's inputs, ISO 8855 wheel axes, on the side the file was
    measured on: the file's slip angle and inclination are their negatives."""
    return forces_file(p, fz, kappa, -alpha, -gamma, vx)
