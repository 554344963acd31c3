//! Equations of motion: state layout, quantities derived from the parameters at
//! initialisation, and the right-hand side. See docs/model.md for the derivation.
//!
//! Frames (ISO 8855): world (X, Y, Z up); yaw frame = world turned by the heading `psi`;
//! body frame = yaw frame turned by pitch `theta` then roll `phi` (Euler z-y-x), so
//! `v_yaw = A v_body` with `A = Ry(theta) Rx(phi)`.

use serde::{Deserialize, Serialize};
use tyre::{TyreInput, TyreParams};

use crate::axle::{self, Corners};
use crate::elements::{air_pipe_accel, damper_force, spring_force, stop_force};
use crate::io::Inputs;
use crate::params::{Params, SpringKind};

/// Number of states.
pub const N_STATES: usize = 40;

/// Indices into the state vector.
pub mod idx {
    /// Global position of the sprung-mass CG, m.
    pub const X: usize = 0;
    pub const Y: usize = 1;
    pub const Z: usize = 2;
    /// Euler angles roll, pitch, yaw (z-y-x), rad.
    pub const ROLL: usize = 3;
    pub const PITCH: usize = 4;
    pub const YAW: usize = 5;
    /// Body-axis velocities u, v, w (m/s) and rates p, q, r (rad/s) of the sprung body.
    pub const U: usize = 6;
    pub const V: usize = 7;
    pub const W: usize = 8;
    pub const P: usize = 9;
    pub const Q: usize = 10;
    pub const R: usize = 11;
    /// Unsprung positions per corner slot: independent = wheel-centre height (m); solid
    /// axle = axle-centre height in the left slot, axle roll angle (rad) in the right slot.
    pub const ZU: usize = 12;
    /// Their rates.
    pub const WU: usize = 16;
    /// Wheel spin speeds, rad/s.
    pub const OMEGA: usize = 20;
    /// Lagged slip ratio per wheel.
    pub const KAPPA: usize = 24;
    /// Lagged tangent of the slip angle per wheel.
    pub const ALPHA: usize = 28;
    /// Air-spring pipe air displacement (m) and rate (m/s) per corner (truck eq 2.6).
    pub const AIR_W: usize = 32;
    pub const AIR_V: usize = 36;
}

/// Quantities fixed at initialisation.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Derived {
    /// Sprung mass, kg.
    pub m_s: f64,
    /// Sprung CG height at design, m.
    pub h_s: f64,
    /// Sprung CG to front / rear axle, m.
    pub a_s: f64,
    pub b_s: f64,
    /// Sprung CG ahead of the total CG, m.
    pub x_s: f64,
    /// Unsprung mass carried at each corner, kg.
    pub m_u: [f64; 4],
    /// Corner x relative to the sprung CG, m.
    pub cx: [f64; 4],
    /// Wheel (contact patch) y, m.
    pub wy: [f64; 4],
    /// Spring y (independent: the wheel; solid axle: the spring seat), m.
    pub sy: [f64; 4],
    /// Roll-centre height relative to the sprung CG, m (where lateral forces, spring forces
    /// and the lateral inertia of the unsprung masses act on the body).
    pub z_rc: [f64; 4],
    /// Wheel-centre height relative to the sprung CG (longitudinal unsprung inertia), m.
    pub z_wc: [f64; 4],
    /// Jacking factor: body vertical force per unit yaw-frame lateral tyre force
    /// (`-sign(y) tan(gamma)`, Hac eq 1, Fig 7), 0 for a solid axle.
    pub jack: [f64; 4],
    /// Spring force at zero deflection, N.
    pub preload: [f64; 4],
    /// Static spring deflection, m (0 except for table springs and unlevelled air springs).
    pub x_static: [f64; 4],
    /// World height of the body spring point at design, m.
    pub zc_ref: [f64; 4],
    /// World height of the wheel centre (independent) / axle centre (solid) at design, m.
    pub zu_ref: [f64; 4],
    /// Static tyre loads, N.
    pub fz_static: [f64; 4],
    /// Static sprung-CG height (for heave), m.
    pub z_static: f64,
    /// Moments of the unsprung masses about the sprung CG, for their horizontal inertia:
    /// total mass (kg), first moment `sum m p` (kg m) and second moment `sum m p p^T`
    /// (kg m^2) of the points that carry it, per direction (0: yaw-frame X at the wheel
    /// centres, 1: Y at the roll centres on the axle's centreline). Summed pairwise, so exact
    /// zeros stay zeros for a symmetric vehicle.
    pub unsprung_mass: f64,
    pub unsprung_first: [[f64; 3]; 2],
    pub unsprung_second: [[[f64; 3]; 3]; 2],
}

/// What the geometric steer angles depend on (steering-wheel angle, rear angle, ratio,
/// Ackermann factor, front track, wheelbase) and the `(angle, sin, cos)` per wheel.
pub type SteerCache = ([f64; 6], [(f64, f64, f64); 4]);

/// Per-evaluation results kept for the outputs, and a cache of the geometric steer angles
/// (they depend on inputs only, which are constant over an `advance_to`).
#[derive(Clone, Debug, Default)]
pub struct Eval {
    pub steer_cache: Option<SteerCache>,
    pub delta: [f64; 4],
    pub fx: [f64; 4],
    pub fy: [f64; 4],
    pub fz: [f64; 4],
    pub mz: [f64; 4],
    pub mu_peak: [f64; 4],
    pub gap: [f64; 4],
    pub travel: [f64; 4],
    pub spring: [f64; 4],
    pub damper: [f64; 4],
    pub kingpin: [f64; 4],
    /// Jacking force on the body per corner (Hac eq 1), N, positive up.
    pub jack: [f64; 4],
    /// Body-axis accelerations du/dt, dv/dt, dw/dt.
    pub udot: f64,
    pub vdot: f64,
    pub wdot: f64,
}

pub(crate) fn corner_axle(i: usize) -> usize {
    i / 2
}

fn side(i: usize) -> f64 {
    if i.is_multiple_of(2) {
        1.0
    } else {
        -1.0
    }
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Body-to-yaw-frame rotation `A = Ry(theta) Rx(phi)` by its sines and cosines.
#[derive(Clone, Copy)]
pub(crate) struct Tilt {
    pub sp: f64,
    pub cp: f64,
    pub st: f64,
    pub ct: f64,
}

impl Tilt {
    /// `A v`.
    fn to_yaw(self, v: [f64; 3]) -> [f64; 3] {
        let y = self.cp * v[1] - self.sp * v[2];
        let z = self.sp * v[1] + self.cp * v[2];
        [
            self.ct * v[0] + self.st * z,
            y,
            -self.st * v[0] + self.ct * z,
        ]
    }
    /// `A^T f`.
    fn to_body(self, f: [f64; 3]) -> [f64; 3] {
        let x = self.ct * f[0] - self.st * f[2];
        let z = self.st * f[0] + self.ct * f[2];
        [
            x,
            self.cp * f[1] + self.sp * z,
            -self.sp * f[1] + self.cp * z,
        ]
    }
    /// First row of `A`: the yaw-frame X direction in body components.
    fn row_x(self) -> [f64; 3] {
        [self.ct, self.st * self.sp, self.st * self.cp]
    }
    /// Second row of `A`: the yaw-frame Y direction in body components.
    pub(crate) fn row_y(self) -> [f64; 3] {
        [0.0, self.cp, -self.sp]
    }
    /// World height change of a body-fixed offset `p` (third row of `A`).
    fn height(self, p: [f64; 3]) -> f64 {
        -self.st * p[0] + self.ct * (self.sp * p[1] + self.cp * p[2])
    }
}

/// Generalised force on the body: force and moment about the sprung CG, body axes.
#[derive(Clone, Copy, Default)]
struct Wrench {
    f: [f64; 3],
    m: [f64; 3],
}

impl Wrench {
    /// Adds a yaw-frame force `f` acting at the body point `p`.
    fn add(&mut self, tilt: &Tilt, p: [f64; 3], f: [f64; 3]) {
        let fb = tilt.to_body(f);
        let m = cross(p, fb);
        for k in 0..3 {
            self.f[k] += fb[k];
            self.m[k] += m[k];
        }
    }
    /// Adds a yaw-frame moment `m`.
    fn add_moment(&mut self, tilt: &Tilt, m: [f64; 3]) {
        let mb = tilt.to_body(m);
        for k in 0..3 {
            self.m[k] += mb[k];
        }
    }
    fn plus(&self, o: &Wrench) -> Wrench {
        let mut r = *self;
        for k in 0..3 {
            r.f[k] += o.f[k];
            r.m[k] += o.m[k];
        }
        r
    }
}

/// Front road-wheel angles `(angle, sin, cos)` from the bicycle angle `d0` with Ackermann
/// factor `f` (`cot d_out - cot d_in = f t / L`, truck eq 2.9 with the track over the
/// wheelbase); written with atan2 so it is defined at any angle and exactly odd in `d0`.
pub(crate) fn ackermann(d0: f64, f: f64, track: f64, wheelbase: f64) -> [(f64, f64, f64); 2] {
    let (s, c) = d0.sin_cos();
    let e = f * 0.5 * track * s;
    let y = wheelbase * s;
    let wheel = |x: f64| {
        let r = (x * x + y * y).sqrt();
        (y.atan2(x), y / r, x / r)
    };
    [wheel(wheelbase * c - e), wheel(wheelbase * c + e)]
}

/// Solves `A x = b` for the symmetric positive definite 6x6 `A` by LDL^T (no pivoting, so
/// mirror-image systems give bit-exact mirror-image solutions; only the lower triangle is
/// read). `None` if `A` is not positive definite (or not finite).
fn solve_spd6(a: &[[f64; 6]; 6], b: [f64; 6]) -> Option<[f64; 6]> {
    // l[i][k] (k < i) is L; ld[i][k] = l[i][k] d[k]; inv_d[j] = 1 / d[j]. Every loop runs
    // over the full 0..6 with the triangle as a condition, so the compiler unrolls the whole
    // factorisation into straight-line code.
    let mut l = [[0.0; 6]; 6];
    let mut ld = [[0.0; 6]; 6];
    let mut inv_d = [0.0; 6];
    for j in 0..6 {
        let mut djj = a[j][j];
        for k in 0..6 {
            if k < j {
                djj -= l[j][k] * ld[j][k];
            }
        }
        if !(djj > 0.0 && djj < f64::INFINITY) {
            return None;
        }
        let r = 1.0 / djj;
        inv_d[j] = r;
        for i in 0..6 {
            if i > j {
                let mut v = a[i][j];
                for k in 0..6 {
                    if k < j {
                        v -= l[i][k] * ld[j][k];
                    }
                }
                ld[i][j] = v;
                l[i][j] = v * r;
            }
        }
    }
    let mut y = b;
    for i in 0..6 {
        for k in 0..6 {
            if k < i {
                y[i] -= l[i][k] * y[k];
            }
        }
    }
    for i in 0..6 {
        y[i] *= inv_d[i];
    }
    for ii in 0..6 {
        let i = 5 - ii;
        for k in 0..6 {
            if k > i {
                y[i] -= l[k][i] * y[k];
            }
        }
    }
    Some(y)
}

/// `(sin e, cos e)` by their Taylor series for the small angles of body roll and pitch and of
/// compliance steer: exact to rounding for |e| < 0.25 rad (the first omitted terms are below
/// 1e-21 relative), and cheaper than the library's `sin_cos`, which is used beyond.
pub(crate) fn small_sin_cos(e: f64) -> (f64, f64) {
    const S: [f64; 6] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362880.0,
        -1.0 / 39916800.0,
        1.0 / 6227020800.0,
    ];
    const C: [f64; 7] = [
        -0.5,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40320.0,
        -1.0 / 3628800.0,
        1.0 / 479001600.0,
        -1.0 / 87178291200.0,
    ];
    if !(e.abs() < 0.25) {
        return e.sin_cos();
    }
    let z = e * e;
    let ps = S[0] + z * (S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5]))));
    let pc = C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * (C[5] + z * C[6])))));
    (e + e * z * ps, 1.0 + z * pc)
}

/// The unsprung masses ride with the body horizontally (yaw-frame X at wheel-centre height,
/// Y at the roll centre on the centreline) and move freely in world Z. Their horizontal
/// inertia adds `sum m J^T J` to the mass matrix `mm` and `-sum m J^T c` to the force `q`,
/// with `J = [h, p x h]` the map from the body velocities to the velocity of the point `p`
/// along the horizontal direction `h` (body components) and `c = h . (w x v + w x (w x p))`
/// its velocity-dependent acceleration. `h` is the same for every corner, so the sums need
/// only the masses' moments (`Derived::unsprung_*`): with `H = [h]x`, `s = sum m p` and
/// `S = sum m p p^T`, `sum m J^T J = [[M h h^T, h (s x h)^T], [(s x h) h^T, H S H^T]]`, and
/// `c = h . (w x v) + g . p` with `g = (h . w) w - |w|^2 h`, so
/// `sum m c J = [(M a + g . s) h, (a s + S g) x h]`, `a = h . (w x v)`.
fn unsprung_inertia(
    d: &Derived,
    tilt: &Tilt,
    om: [f64; 3],
    wv: [f64; 3],
    mm: &mut [[f64; 6]; 6],
    q: &mut Wrench,
) {
    let m = d.unsprung_mass;
    let w2 = dot(om, om);
    for (dir, h) in [tilt.row_x(), tilt.row_y()].into_iter().enumerate() {
        let s1 = d.unsprung_first[dir];
        let s2 = &d.unsprung_second[dir];
        let sh = cross(s1, h);
        // H S H^T, column by column: (H S)^T has rows h x S_k, and H (H S)^T = H S H^T.
        let hs = [cross(h, s2[0]), cross(h, s2[1]), cross(h, s2[2])];
        let hst = [
            [hs[0][0], hs[1][0], hs[2][0]],
            [hs[0][1], hs[1][1], hs[2][1]],
            [hs[0][2], hs[1][2], hs[2][2]],
        ];
        let b = [cross(h, hst[0]), cross(h, hst[1]), cross(h, hst[2])];
        // Each entry computed once and written to both triangles (bit-symmetric).
        for r in 0..3 {
            for c in 0..3 {
                let v = h[r] * sh[c];
                mm[r][3 + c] += v;
                mm[3 + c][r] += v;
                if c <= r {
                    let (t, u) = (m * h[r] * h[c], b[r][c]);
                    mm[r][c] += t;
                    mm[3 + r][3 + c] += u;
                    if c < r {
                        mm[c][r] += t;
                        mm[3 + c][3 + r] += u;
                    }
                }
            }
        }
        let a = dot(h, wv);
        let hw = dot(h, om);
        let g = [
            hw * om[0] - w2 * h[0],
            hw * om[1] - w2 * h[1],
            hw * om[2] - w2 * h[2],
        ];
        let lin = m * a + dot(g, s1);
        let sg = [dot(s2[0], g), dot(s2[1], g), dot(s2[2], g)];
        let mom = cross([a * s1[0] + sg[0], a * s1[1] + sg[1], a * s1[2] + sg[2]], h);
        for k in 0..3 {
            q.f[k] -= lin * h[k];
            q.m[k] -= mom[k];
        }
    }
}

/// The right-hand side with everything it reads.
pub struct Rhs<'a> {
    pub p: &'a Params,
    pub d: &'a Derived,
    pub inp: &'a Inputs,
    pub e: &'a mut Eval,
}

impl crate::solver::OdeSystem for Rhs<'_> {
    fn rhs(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
        eval(self.p, self.d, self.inp, x, dx, self.e);
    }
}

/// The sprung body's attitude and velocities, the first stage.
#[derive(Clone, Copy)]
struct Pose {
    tilt: Tilt,
    /// Body-axis velocities u, v, w, m/s, and rates p, q, r, rad/s.
    vel: [f64; 3],
    om: [f64; 3],
    /// Sine and cosine of the heading.
    yaw_sin: f64,
    yaw_cos: f64,
}

#[inline(always)]
fn pose(x: &[f64]) -> Pose {
    use idx::*;
    let (sp, cp) = small_sin_cos(x[ROLL]);
    let (st, ct) = small_sin_cos(x[PITCH]);
    let (yaw_sin, yaw_cos) = x[YAW].sin_cos();
    Pose {
        tilt: Tilt { sp, cp, st, ct },
        vel: [x[U], x[V], x[W]],
        om: [x[P], x[Q], x[R]],
        yaw_sin,
        yaw_cos,
    }
}

/// Suspension deflections and the forces between body and unsprung parts.
struct Suspension {
    /// Spring deflection (compression positive), m.
    xs: [f64; 4],
    /// Spring + damper + active + anti-roll bar, on the body, up, N.
    fsusp: [f64; 4],
}

/// Springs, bump stops, dampers, active forces and anti-roll bars at the spring points.
#[inline(always)]
fn suspension(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    x: &[f64],
    s: &Pose,
    c: &Corners,
    e: &mut Eval,
) -> Suspension {
    use idx::*;
    let (tilt, vel, om) = (s.tilt, s.vel, s.om);
    let mut xs = [0.0; 4];
    let mut xsd = [0.0; 4];
    let mut fsusp = [0.0; 4];
    for i in 0..4 {
        let a = &p.susp[corner_axle(i)];
        let pt = [d.cx[i], d.sy[i], d.z_rc[i]];
        let zc = x[Z] + tilt.height(pt);
        let vpt = cross(om, pt);
        let zcd = tilt.height([vel[0] + vpt[0], vel[1] + vpt[1], vel[2] + vpt[2]]);
        xs[i] = (c.zseat[i] - d.zu_ref[i]) - (zc - d.zc_ref[i]);
        xsd[i] = c.zseatd[i] - zcd;
        let spring = spring_force(&a.spring, d.preload[i], xs[i], x[AIR_W + i])
            + stop_force(&a.spring, xs[i]);
        let damp = damper_force(&a.damper, inp.damper_scale[i], xsd[i]);
        e.spring[i] = spring;
        e.damper[i] = damp;
        e.travel[i] = xs[i];
        fsusp[i] = spring + damp + inp.active_force[i];
    }
    // Anti-roll bars: a force pair resisting the relative roll (x_l - x_r)/t_a.
    for k in 0..2 {
        let (l, r) = (2 * k, 2 * k + 1);
        let ta = d.sy[l] - d.sy[r];
        let f = p.susp[k].anti_roll_bar * (xs[l] - xs[r]) / (ta * ta);
        fsusp[l] += f;
        fsusp[r] -= f;
    }
    Suspension { xs, fsusp }
}

/// Tyre loads from the wheel-centre heights over the road.
#[inline(always)]
fn tyre_loads(p: &Params, inp: &Inputs, c: &Corners, e: &mut Eval) -> [f64; 4] {
    let mut fz = [0.0; 4];
    for i in 0..4 {
        let k = corner_axle(i);
        let defl = p.wheel[k].unloaded_radius - (c.zw[i] - inp.road_height[i]);
        let rate = -(c.zwd[i] - inp.road_height_rate[i]);
        let (f, gap) = p.tyre[k].vertical.load(defl, rate);
        fz[i] = f;
        e.gap[i] = gap;
    }
    e.fz = fz;
    fz
}

/// What the tyre stage gives the later ones.
struct Tyres {
    /// Yaw-frame velocity of each wheel's attachment point, m/s.
    vpx: [f64; 4],
    vpy: [f64; 4],
    forces: [tyre::TyreForces; 4],
    /// `(sin, cos)` of each road-wheel angle with compliance steer.
    dsc: [(f64, f64); 4],
}

/// Wheel kinematics, geometric steering (cached per input), tyre forces and compliance
/// steer (Hac eq 18).
#[inline(always)]
#[allow(clippy::too_many_arguments)] // one stage of `eval`: what it reads of the others
fn tyres(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    x: &[f64],
    s: &Pose,
    c: &Corners,
    fz: &[f64; 4],
    e: &mut Eval,
) -> Tyres {
    use idx::*;
    let (tilt, vel, om) = (s.tilt, s.vel, s.om);
    // Wheel kinematics (in the yaw frame) at the attachment points.
    let mut vpx = [0.0; 4];
    let mut vpy = [0.0; 4];
    for i in 0..4 {
        let pt = [d.cx[i], d.wy[i], d.z_rc[i]];
        let w = cross(om, pt);
        let vy = tilt.to_yaw([vel[0] + w[0], vel[1] + w[1], vel[2] + w[2]]);
        vpx[i] = vy[0];
        vpy[i] = vy[1];
    }
    let key = [
        inp.steering_wheel_angle,
        inp.rear_steer_angle,
        p.steer.ratio,
        p.steer.ackermann,
        p.susp[0].track,
        p.vehicle.wheelbase,
    ];
    let geom = match e.steer_cache {
        Some((k, g)) if k == key => g,
        _ => {
            let d0 = inp.steering_wheel_angle / p.steer.ratio;
            let front = ackermann(d0, p.steer.ackermann, p.susp[0].track, p.vehicle.wheelbase);
            let (rs, rc) = inp.rear_steer_angle.sin_cos();
            let rear = (inp.rear_steer_angle, rs, rc);
            let g = [front[0], front[1], rear, rear];
            e.steer_cache = Some((key, g));
            g
        }
    };
    let mut tins = [TyreInput::default(); 4];
    for i in 0..4 {
        let k = corner_axle(i);
        let (_, s, c_) = geom[i];
        let vxw = c_ * vpx[i] + s * vpy[i];
        let vyw = -s * vpx[i] + c_ * vpy[i];
        let re = p.wheel[k].rolling_radius;
        // Slips for the law: lagged states plus the tyre crate's low-speed damping.
        let (kappa, alpha) =
            p.tyre[k].slips(x[KAPPA + i], x[ALPHA + i], vxw, vyw, x[OMEGA + i] * re);
        tins[i] = TyreInput {
            fz: fz[i],
            kappa,
            alpha,
            gamma: c.gamma[i],
            vx: vxw,
            mu_scale: inp.friction_scale[i],
            surface: p.surface[i],
        };
    }
    let tp = &p.tyre;
    let forces = TyreParams::forces4([&tp[0], &tp[0], &tp[1], &tp[1]], &tins);
    for (i, f) in forces.iter().enumerate() {
        e.fx[i] = f.fx;
        e.fy[i] = f.fy;
        e.mz[i] = f.mz;
        e.mu_peak[i] = f.mu_peak;
    }
    let mut delta = [0.0; 4];
    // Compliance steer turns both wheels of an axle by the same small angle `eps` (0 without
    // compliance, which leaves the geometric sines and cosines exact).
    let mut dsc = [(0.0, 1.0); 4];
    for k in 0..2 {
        let eps = p.steer.compliance[k] * (e.fy[2 * k] + e.fy[2 * k + 1]);
        let (se, ce) = if eps == 0.0 {
            (0.0, 1.0)
        } else {
            small_sin_cos(eps)
        };
        for i in [2 * k, 2 * k + 1] {
            let (g, s, c_) = geom[i];
            delta[i] = g - eps;
            dsc[i] = (s * ce - c_ * se, c_ * ce + s * se);
        }
    }
    e.delta = delta;
    Tyres {
        vpx,
        vpy,
        forces,
        dsc,
    }
}

/// Forces the corners pass to the body besides the suspension's.
struct CornerForces {
    /// Tyre forces turned into the yaw frame, `[x, y]`, N.
    fxy: [[f64; 2]; 4],
    /// Jacking (Hac eq 1) and anti-dive/anti-squat forces on the body, up, N.
    fjack: [f64; 4],
    fanti: [f64; 4],
}

/// The body's equations: the corner wrenches, aligning moments, the unsprung horizontal
/// inertia, gravity, aerodynamics and the gyroscopic terms, solved through the composite
/// 6x6 mass matrix. Returns the accelerations, the yaw-frame CG velocity and the corner
/// forces the unsprung stage needs.
#[inline(always)]
fn body(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    s: &Pose,
    susp: &Suspension,
    ty: &Tyres,
    e: &mut Eval,
) -> ([f64; 6], [f64; 3], [f64; 3], CornerForces) {
    let g = p.vehicle.gravity;
    let (tilt, vel, om) = (s.tilt, s.vel, s.om);
    let h_s = d.h_s;
    // Forces on the body, per corner, then summed pairwise (mirror-exact).
    let h_over_l = p.vehicle.cg_height / p.vehicle.wheelbase;
    let mut wr = [Wrench::default(); 4];
    let mut fxy = [[0.0; 2]; 4];
    let mut fjack = [0.0; 4];
    let mut fanti = [0.0; 4];
    for i in 0..4 {
        let k = corner_axle(i);
        let (s, c) = ty.dsc[i];
        let fxx = c * e.fx[i] - s * e.fy[i];
        let fyy = s * e.fx[i] + c * e.fy[i];
        fxy[i] = [fxx, fyy];
        fjack[i] = d.jack[i] * fyy;
        e.jack[i] = fjack[i];
        // Anti-dive/anti-squat: links carry `f` of the pitch load transfer of this force.
        let sign = if k == 0 { -1.0 } else { 1.0 };
        fanti[i] = sign * p.susp[k].anti_pitch * fxx * h_over_l;
        // Longitudinal force at the wheel centre's x, y and ground height. The lateral force
        // enters the body where the links transmit it: at the axle's roll centre on the
        // centreline (Hac Fig 7; truck eq 2.2's `(h_CG - h_R) F'_R`), together with the
        // jacking force (Hac eq 1). A body-fixed point at the wheel's y would roll with the
        // body and give the outer wheel's force an extra arm `y sin(phi)`. Suspension and
        // anti-pitch forces act at the spring point (roll-centre height).
        let w = &mut wr[i];
        w.add(&tilt, [d.cx[i], d.wy[i], -h_s], [fxx, 0.0, 0.0]);
        w.add(&tilt, [d.cx[i], 0.0, d.z_rc[i]], [0.0, fyy, fjack[i]]);
        w.add(
            &tilt,
            [d.cx[i], d.sy[i], d.z_rc[i]],
            [0.0, 0.0, susp.fsusp[i] + fanti[i]],
        );
    }
    let mut q = wr[0].plus(&wr[1]).plus(&wr[2].plus(&wr[3]));
    // The aligning moments act about the road normal on the wheels, whose carriers (and solid
    // axles) ride with the body horizontally: they turn the whole vehicle in yaw, besides
    // loading the rack (`e.kingpin`). Overview seed, tyre mechanics: `M_z = -C_m alpha`, the
    // lateral force acting a pneumatic trail behind the contact centre. One yaw-frame moment
    // for all four, summed pairwise like the corner wrenches (mirror-exact).
    let mz = (e.mz[0] + e.mz[1]) + (e.mz[2] + e.mz[3]);
    q.add_moment(&tilt, [0.0, 0.0, mz]);
    let wv = cross(om, vel);
    let mut mm = [[0.0; 6]; 6];
    unsprung_inertia(d, &tilt, om, wv, &mut mm, &mut q);

    // Gravity, aerodynamics, gyroscopic terms of the sprung body.
    let m_s = d.m_s;
    let mut body = Wrench::default();
    body.add(&tilt, [0.0, 0.0, 0.0], [0.0, 0.0, -m_s * g]);
    let vcg = tilt.to_yaw(vel);
    let ae = &p.aero;
    let qa = 0.5 * ae.air_density * ae.frontal_area;
    let vrel_y = inp.crosswind - vcg[1];
    let drag = -qa * ae.drag_coefficient * vcg[0] * vcg[0].abs();
    let side_f = qa * ae.side_coefficient * vrel_y * vrel_y.abs();
    let xcp = ae.cp_forward - d.x_s;
    body.add(&tilt, [xcp, 0.0, ae.cp_height - h_s], [drag, side_f, 0.0]);
    let v2 = vcg[0] * vcg[0];
    body.add(
        &tilt,
        [d.a_s, 0.0, d.z_rc[0]],
        [0.0, 0.0, qa * ae.lift_front * v2],
    );
    body.add(
        &tilt,
        [-d.b_s, 0.0, d.z_rc[2]],
        [0.0, 0.0, qa * ae.lift_rear * v2],
    );
    let b = &p.body;
    let iw = [
        b.ixx * om[0] - b.ixz * om[2],
        b.iyy * om[1],
        b.izz * om[2] - b.ixz * om[0],
    ];
    let gyro = cross(om, iw);
    for k in 0..3 {
        body.f[k] -= m_s * wv[k];
        body.m[k] -= gyro[k];
    }
    q = q.plus(&body);
    // Composite mass matrix: the unsprung horizontal inertia plus the sprung body.
    for k in 0..3 {
        mm[k][k] += m_s;
    }
    mm[3][3] += b.ixx;
    mm[4][4] += b.iyy;
    mm[5][5] += b.izz;
    mm[3][5] -= b.ixz;
    mm[5][3] -= b.ixz;
    // Positive definite for validated masses and inertias; a NaN state gives NaN rates,
    // which the integrator's check rejects.
    let acc =
        solve_spd6(&mm, [q.f[0], q.f[1], q.f[2], q.m[0], q.m[1], q.m[2]]).unwrap_or([f64::NAN; 6]);
    (acc, wv, vcg, CornerForces { fxy, fjack, fanti })
}

/// Kinematics: body-axis accelerations, Euler-angle rates and the global velocity.
#[inline(always)]
fn kinematics(s: &Pose, acc: &[f64; 6], vcg: [f64; 3], dx: &mut [f64], e: &mut Eval) {
    use idx::*;
    let Tilt { sp, cp, st, ct } = s.tilt;
    let om = s.om;
    dx[U] = acc[0];
    dx[V] = acc[1];
    dx[W] = acc[2];
    dx[P] = acc[3];
    dx[Q] = acc[4];
    dx[R] = acc[5];
    e.udot = acc[0];
    e.vdot = acc[1];
    e.wdot = acc[2];
    let tt = st / ct;
    let qs_rc = om[1] * sp + om[2] * cp;
    dx[ROLL] = om[0] + qs_rc * tt;
    dx[PITCH] = om[1] * cp - om[2] * sp;
    dx[YAW] = qs_rc / ct;
    dx[X] = s.yaw_cos * vcg[0] - s.yaw_sin * vcg[1];
    dx[Y] = s.yaw_sin * vcg[0] + s.yaw_cos * vcg[1];
    dx[Z] = vcg[2];
}

/// Wheel spin (truck eq 2.8 + brake + rolling resistance), transient slip, kingpin moment.
#[inline(always)]
fn wheels(
    p: &Params,
    inp: &Inputs,
    x: &[f64],
    fz: &[f64; 4],
    ty: &Tyres,
    dx: &mut [f64],
    e: &mut Eval,
) {
    use idx::*;
    let tau = p.brake.hold_time_constant;
    for i in 0..4 {
        let k = corner_axle(i);
        let wp = &p.wheel[k];
        let om_w = x[OMEGA + i];
        let re = wp.rolling_radius;
        let m_rr = p.tyre[k].rolling.moment(fz[i], om_w, re);
        let t_other = inp.drive_torque[i] - e.fx[i] * re - m_rr;
        // Regularised Coulomb brake: the torque that stops the wheel in `tau`, saturated.
        let tb = inp.brake_torque[i].max(0.0);
        let t_brake = (t_other + wp.inertia * om_w / tau).clamp(-tb, tb);
        dx[OMEGA + i] = (t_other - t_brake) / wp.inertia;
        let (s, c) = ty.dsc[i];
        let vxw = c * ty.vpx[i] + s * ty.vpy[i];
        let vyw = -s * ty.vpx[i] + c * ty.vpy[i];
        let (dk, da) = p.tyre[k].slip_rates_at(
            fz[i],
            x[KAPPA + i],
            x[ALPHA + i],
            vxw,
            vyw,
            om_w * re,
            ty.forces[i].rho,
        );
        dx[KAPPA + i] = dk;
        dx[ALPHA + i] = da;
        // Kingpin moment: aligning moment plus the lateral force on the mechanical trail.
        e.kingpin[i] = e.mz[i] - p.steer.mechanical_trail * e.fy[i];
    }
}

/// Air-spring pipe air (truck eq 2.6).
#[inline(always)]
fn air_springs(p: &Params, x: &[f64], xs: &[f64; 4], dx: &mut [f64]) {
    use idx::*;
    for i in 0..4 {
        let s = &p.susp[corner_axle(i)].spring;
        if s.kind == SpringKind::Air {
            dx[AIR_W + i] = x[AIR_V + i];
            dx[AIR_V + i] = air_pipe_accel(s, xs[i], x[AIR_W + i], x[AIR_V + i]);
        } else {
            dx[AIR_W + i] = 0.0;
            dx[AIR_V + i] = 0.0;
        }
    }
}

/// Evaluates `dx = f(x)` and records forces in `e`, stage by stage: pose of the body,
/// unsprung geometry per axle kind (`axle`), suspension forces and tyre loads, tyre forces,
/// the body's equations, kinematics, unsprung dynamics, wheels and air springs. No
/// allocation.
pub fn eval(p: &Params, d: &Derived, inp: &Inputs, x: &[f64], dx: &mut [f64], e: &mut Eval) {
    let s = pose(x);
    let c = axle::corners(p, x);
    let susp = suspension(p, d, inp, x, &s, &c, e);
    let fz = tyre_loads(p, inp, &c, e);
    let ty = tyres(p, d, inp, x, &s, &c, &fz, e);
    let (acc, wv, vcg, cf) = body(p, d, inp, &s, &susp, &ty, e);
    kinematics(&s, &acc, vcg, dx, e);
    let loads = axle::CornerLoads {
        fz: &fz,
        fsusp: &susp.fsusp,
        fjack: &cf.fjack,
        fanti: &cf.fanti,
        fxy: &cf.fxy,
    };
    let motion = axle::BodyMotion {
        tilt: s.tilt,
        om: s.om,
        wv,
        acc,
    };
    axle::dynamics(p, d, x, &c, &loads, &motion, dx);
    wheels(p, inp, x, &fz, &ty, dx, e);
    air_springs(p, x, &susp.xs, dx);
}

/// Velocity of the sprung CG in the yaw frame (world axes turned by the heading), from the
/// state alone.
pub fn cg_yaw_velocity(x: &[f64]) -> [f64; 3] {
    use idx::*;
    let (sp, cp) = small_sin_cos(x[ROLL]);
    let (st, ct) = small_sin_cos(x[PITCH]);
    Tilt { sp, cp, st, ct }.to_yaw([x[U], x[V], x[W]])
}

/// `|V_b - V_a|` of two world velocities given in their yaw frames (`va` at heading `yaw_a`):
/// `V_b` is turned into `a`'s frame by the heading change, small over a step (so the Taylor
/// sine and cosine serve, and no library call is made).
pub fn velocity_change(va: [f64; 3], yaw_a: f64, vb: [f64; 3], yaw_b: f64) -> f64 {
    let (s, c) = small_sin_cos(yaw_b - yaw_a);
    let dx = c * vb[0] - s * vb[1] - va[0];
    let dy = s * vb[0] + c * vb[1] - va[1];
    let dz = vb[2] - va[2];
    (dx * dx + dy * dy + dz * dz).sqrt()
}

/// Builds the derived quantities and the static-equilibrium state for `p` at speed
/// `p.initial_speed` on a flat road at height 0. Errors name the offending parameter.
pub fn initialise(p: &Params, x: &mut [f64]) -> Result<Derived, String> {
    use idx::*;
    let g = p.vehicle.gravity;
    let m = p.vehicle.mass;
    let l = p.vehicle.wheelbase;
    let a = p.vehicle.cg_to_front;
    let b = l - a;
    let mut d = Derived::default();
    let mut m_u = [0.0; 4];
    for (i, mu) in m_u.iter_mut().enumerate() {
        *mu = p.susp[corner_axle(i)].unsprung_mass;
    }
    let (muf, mur) = (2.0 * m_u[0], 2.0 * m_u[2]);
    let m_s = m - muf - mur;
    // Sprung CG ahead of the total CG (unsprung masses sit on the axles).
    let x_s = (-muf * a + mur * b) / m_s;
    let a_s = a - x_s;
    let b_s = l - a_s;
    let rw = [p.wheel[0].unloaded_radius, p.wheel[1].unloaded_radius];
    // Sprung CG height from the total CG height (unsprung CGs at the wheel centres).
    let h_s = (m * p.vehicle.cg_height - muf * rw[0] - mur * rw[1]) / m_s;
    if !(h_s > 0.0) {
        return Err(format!(
            "vehicle.cgHeight = {}: gives a sprung-mass CG height {h_s} m <= 0",
            p.vehicle.cg_height
        ));
    }
    d.m_s = m_s;
    d.h_s = h_s;
    d.a_s = a_s;
    d.b_s = b_s;
    d.x_s = x_s;
    d.m_u = m_u;
    // Aerodynamic lift at the initial speed is part of the static balance.
    let qa = 0.5 * p.aero.air_density * p.aero.frontal_area * p.initial_speed * p.initial_speed;
    let lift = [qa * p.aero.lift_front, qa * p.aero.lift_rear];
    let sprung_axle = [m_s * g * b_s / l - lift[0], m_s * g * a_s / l - lift[1]];
    for i in 0..4 {
        let k = corner_axle(i);
        let ax = &p.susp[k];
        d.cx[i] = if k == 0 { a_s } else { -b_s };
        d.wy[i] = side(i) * 0.5 * ax.track;
        (d.sy[i], d.jack[i]) = axle::spring_y_and_jack(p, k, side(i), d.wy[i]);
        d.z_rc[i] = ax.roll_centre_height - h_s;
        d.z_wc[i] = rw[k] - h_s;
        let load = 0.5 * sprung_axle[k];
        if !(load > 0.0) {
            return Err(format!(
                "susp.{}: static spring load {load} N is not positive (aero lift exceeds weight?)",
                crate::params::AXLES[k]
            ));
        }
        let s = &ax.spring;
        match s.kind {
            SpringKind::Linear | SpringKind::Progressive => {
                d.preload[i] = load;
                d.x_static[i] = 0.0;
            }
            SpringKind::Table => {
                d.preload[i] = 0.0;
                d.x_static[i] = crate::elements::table_deflection_for(s, load)
                    .ok_or_else(|| format!("susp.{}.spring.tableForce: table does not rise through the static load {load} N", crate::params::AXLES[k]))?;
            }
            SpringKind::Air => {
                if s.air.levelling {
                    d.preload[i] = load;
                    d.x_static[i] = 0.0;
                } else {
                    d.preload[i] = s.air.static_force();
                    // (P - Pa) A_e + C_e x = load with the pipe air at rest (w_s = x).
                    d.x_static[i] = (load - d.preload[i]) / s.air.elastic_rate;
                }
            }
        }
        d.fz_static[i] = load + m_u[i] * g;
    }
    d.unsprung_mass = (m_u[0] + m_u[1]) + (m_u[2] + m_u[3]);
    // X inertia at the wheel centres; Y inertia at the roll centres on the centreline, where
    // the lateral tyre forces enter the body (the lateral force path, `eval`).
    for (dir, (y, z)) in [(d.wy, d.z_wc), ([0.0; 4], d.z_rc)].iter().enumerate() {
        let pts: [[f64; 3]; 4] = std::array::from_fn(|i| [d.cx[i], y[i], z[i]]);
        let pair = |f: &dyn Fn(usize) -> f64| (f(0) + f(1)) + (f(2) + f(3));
        for r in 0..3 {
            d.unsprung_first[dir][r] = pair(&|i| m_u[i] * pts[i][r]);
            for c in 0..3 {
                d.unsprung_second[dir][r][c] = pair(&|i| m_u[i] * pts[i][r] * pts[i][c]);
            }
        }
    }
    // Body attitude from the static deflections (front and rear means).
    let xf = 0.5 * (d.x_static[0] + d.x_static[1]);
    let xr = 0.5 * (d.x_static[2] + d.x_static[3]);
    let (zf, zr) = (-xf, -xr);
    let dz = (b_s * zf + a_s * zr) / l;
    let pitch = (zr - zf) / l;
    for i in 0..4 {
        let k = corner_axle(i);
        d.zc_ref[i] = h_s + d.z_rc[i];
        d.zu_ref[i] = rw[k] - d.fz_static[i] / p.tyre[k].vertical.stiffness;
    }
    d.z_static = h_s + dz;
    // State at static equilibrium.
    for v in x.iter_mut() {
        *v = 0.0;
    }
    x[Z] = d.z_static;
    x[PITCH] = pitch;
    level_velocity(p, x);
    for k in 0..2 {
        axle::set_design_state(p, &d, k, x);
    }
    for i in 0..4 {
        let k = corner_axle(i);
        x[OMEGA + i] = p.initial_speed / p.wheel[k].rolling_radius;
        x[AIR_W + i] = d.x_static[i];
    }
    Ok(d)
}

/// The static unknowns: (states moved together, acceleration that must vanish). Body heave
/// and pitch, axle heave or wheel hop per axle, pipe air of air springs; left and right move
/// together, so the state stays exactly mirror-symmetric (the equilibrium is for a flat road).
fn static_unknowns(p: &Params) -> Vec<(Vec<usize>, usize)> {
    use idx::*;
    let mut unknowns: Vec<(Vec<usize>, usize)> = vec![(vec![Z], W), (vec![PITCH], Q)];
    for k in 0..2 {
        let (l, r) = (2 * k, 2 * k + 1);
        unknowns.push(axle::static_unknown(p, k));
        if p.susp[k].spring.kind == SpringKind::Air {
            unknowns.push((vec![AIR_W + l, AIR_W + r], AIR_V + l));
        }
    }
    unknowns
}

/// Largest |acceleration| of the static unknowns at `x` (`f` receives the rates).
fn static_residual(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    unknowns: &[(Vec<usize>, usize)],
    x: &[f64],
    f: &mut [f64],
    e: &mut Eval,
) -> f64 {
    eval(p, d, inp, x, f, e);
    unknowns
        .iter()
        .map(|(_, a)| f[*a].abs())
        .fold(0.0, |m, v| if v > m || v.is_nan() { v } else { m })
}

/// The Jacobian of the static accelerations by forward differences of `h` at `x`.
#[allow(clippy::too_many_arguments)]
fn static_jacobian(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    unknowns: &[(Vec<usize>, usize)],
    x: &mut [f64],
    f0: &[f64],
    e: &mut Eval,
    h: f64,
) -> nalgebra::DMatrix<f64> {
    let n = unknowns.len();
    let mut f1 = vec![0.0; N_STATES];
    let mut jac = nalgebra::DMatrix::<f64>::zeros(n, n);
    for (c, (states, _)) in unknowns.iter().enumerate() {
        let keep = x[states[0]];
        for &j in states {
            x[j] = keep + h;
        }
        level_velocity(p, x);
        eval(p, d, inp, x, &mut f1, e);
        for &j in states {
            x[j] = keep;
        }
        level_velocity(p, x);
        for (r, (_, a)) in unknowns.iter().enumerate() {
            jac[(r, c)] = (f1[*a] - f0[*a]) / h;
        }
    }
    jac
}

#[allow(clippy::too_many_arguments)]
/// The Newton step `-J^-1 r` of the static unknowns at `x`, or None for a singular
/// Jacobian.
fn static_newton_step(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    unknowns: &[(Vec<usize>, usize)],
    x: &mut [f64],
    f0: &[f64],
    e: &mut Eval,
    h: f64,
) -> Option<nalgebra::DVector<f64>> {
    let jac = static_jacobian(p, d, inp, unknowns, x, f0, e, h);
    let rhs = nalgebra::DVector::from_iterator(jac.nrows(), unknowns.iter().map(|(_, a)| -f0[*a]));
    jac.lu().solve(&rhs)
}

/// The residual that rounding alone leaves: a few units in the last place of every
/// position, times the stiffness `|J|` that turns it into an acceleration.
fn static_rounding_floor(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    unknowns: &[(Vec<usize>, usize)],
    x: &mut [f64],
    f0: &[f64],
    e: &mut Eval,
) -> f64 {
    let jac = static_jacobian(p, d, inp, unknowns, x, f0, e, 1e-7);
    let mut floor = STATIC_TOLERANCE;
    for r in 0..jac.nrows() {
        let mut f = 0.0;
        for (c, (states, _)) in unknowns.iter().enumerate() {
            f += jac[(r, c)].abs() * 64.0 * f64::EPSILON * x[states[0]].abs().max(0.1);
        }
        floor = floor.max(f);
    }
    floor
}

fn apply_static_step(
    p: &Params,
    unknowns: &[(Vec<usize>, usize)],
    x: &mut [f64],
    step: &nalgebra::DVector<f64>,
    scale: f64,
) {
    for (c, (states, _)) in unknowns.iter().enumerate() {
        let v = x[states[0]] + scale * step[c];
        for &j in states {
            x[j] = v;
        }
    }
    level_velocity(p, x);
}

/// Body-axis `u`, `w` of a body pitched by `theta` that moves horizontally at
/// `vehicle.initialSpeed` (`u = V cos theta`, `w = V sin theta`): a pitched body with `w = 0`
/// climbs or sinks at `-V sin theta`, which loads the dampers of a "static" state. Exactly
/// `(V, 0)` at zero pitch.
fn level_velocity(p: &Params, x: &mut [f64]) {
    if p.initial_speed == 0.0 {
        // At rest exactly as before (no -0.0 from 0 sin(theta) for a nose-up pitch).
        x[idx::U] = 0.0;
        x[idx::W] = 0.0;
        return;
    }
    let (s, c) = x[idx::PITCH].sin_cos();
    x[idx::U] = p.initial_speed * c;
    x[idx::W] = p.initial_speed * s;
}

/// Residual below which the static state counts as balanced, m/s^2 (rad/s^2 for pitch).
const STATIC_TOLERANCE: f64 = 1e-10;
/// Newton corrections this small (m, rad) are below what any output resolves.
const STATIC_STEP_FLOOR: f64 = 1e-13;

/// Solves the static equilibrium of the vertical positions (body heave and pitch, axle heave
/// or wheel hop per axle, pipe air of air springs) until their accelerations vanish: makes
/// the analytic static state of `initialise` exact for nonlinear (table, unlevelled air)
/// springs, for bump stops and for the aerodynamic forces at the initial speed. A state that
/// is already balanced is left untouched. Updates `d.z_static`.
///
/// Plain Newton first (30 steps, unchanged, so every vehicle it balances starts from the
/// same state as before); where it stalls (a stop's kink makes the Jacobian jump, and full
/// steps cycle across it) the same iteration globalised with a backtracking line search on
/// the largest residual, from the analytic state again. Errors name the cause: no contact,
/// a suspension beyond its stops, or the residual left.
pub fn refine_static(
    p: &Params,
    d: &mut Derived,
    inp: &Inputs,
    x: &mut [f64],
) -> Result<(), String> {
    use idx::*;
    let unknowns = static_unknowns(p);
    let mut e = Eval::default();
    let mut f0 = vec![0.0; N_STATES];
    let start = x.to_vec();
    for _ in 0..30 {
        let r0 = static_residual(p, d, inp, &unknowns, x, &mut f0, &mut e);
        if !r0.is_finite() {
            return Err("static equilibrium: non-finite accelerations at the initial state".into());
        }
        if r0 < STATIC_TOLERANCE {
            d.z_static = x[Z];
            return Ok(());
        }
        let step = static_newton_step(p, d, inp, &unknowns, x, &f0, &mut e, 1e-7)
            .ok_or("static equilibrium: singular vertical Jacobian")?;
        apply_static_step(p, &unknowns, x, &step, 1.0);
    }
    // Globalised from the analytic state again; where that stalls, continuation through
    // the stops' kinks: the stop rates are raised from 0 to their values in decades, each
    // solve starting from the last one's balance.
    x.copy_from_slice(&start);
    if globalised_static(p, d, inp, &unknowns, x) {
        d.z_static = x[Z];
        return Ok(());
    }
    x.copy_from_slice(&start);
    let mut q = p.clone();
    let mut found = true;
    for scale in [0.0, 1e-3, 1e-2, 1e-1, 1.0] {
        for k in 0..2 {
            q.susp[k].spring.stop_rate = scale * p.susp[k].spring.stop_rate;
        }
        found = globalised_static(&q, d, inp, &unknowns, x);
        if !found {
            break;
        }
    }
    if found {
        d.z_static = x[Z];
        return Ok(());
    }
    // Refresh the per-corner quantities at the best state reached, then name the cause.
    static_residual(p, d, inp, &unknowns, x, &mut f0, &mut e);
    Err(static_failure(p, &unknowns, &f0, &e))
}

/// Newton globalised by a backtracking line search: accepts the longest of the steps 1,
/// 1/2, 1/4, ... that lowers the sum of squared residuals. Where none does, the local
/// Jacobian sees only one side of a stop's kink: the differences are widened (1e-5, 1e-3
/// m), a secant across the kink. True when `x` is balanced.
fn globalised_static(
    p: &Params,
    d: &Derived,
    inp: &Inputs,
    unknowns: &[(Vec<usize>, usize)],
    x: &mut [f64],
) -> bool {
    let mut e = Eval::default();
    let mut f0 = vec![0.0; N_STATES];
    let mut trial = vec![0.0; N_STATES];
    let mut f1 = vec![0.0; N_STATES];
    let merit = |f: &[f64]| unknowns.iter().map(|(_, a)| f[*a] * f[*a]).sum::<f64>();
    let mut r0 = static_residual(p, d, inp, unknowns, x, &mut f0, &mut e);
    let mut m0 = merit(&f0);
    'outer: for _ in 0..200 {
        if r0 < STATIC_TOLERANCE {
            return true;
        }
        for (attempt, h) in [1e-7, 1e-5, 1e-3].into_iter().enumerate() {
            let Some(step) = static_newton_step(p, d, inp, unknowns, x, &f0, &mut e, h) else {
                continue;
            };
            // A Newton correction below the floor leaves the residual at its rounding level
            // (a stiff spring turns one unit in the last place of a position into more than
            // the absolute tolerance): as balanced as floating point allows.
            if attempt == 0 && step.iter().all(|s| s.abs() <= STATIC_STEP_FLOOR) {
                return true;
            }
            let mut scale = 1.0;
            while scale > 1e-6 {
                trial.copy_from_slice(x);
                apply_static_step(p, unknowns, &mut trial, &step, scale);
                let r1 = static_residual(p, d, inp, unknowns, &trial, &mut f1, &mut e);
                let m1 = merit(&f1);
                if m1 < m0 {
                    x.copy_from_slice(&trial);
                    f0.copy_from_slice(&f1);
                    (r0, m0) = (r1, m1);
                    continue 'outer;
                }
                scale *= 0.5;
            }
        }
        // No step lowers the residual: balanced if what is left is rounding.
        return r0 <= static_rounding_floor(p, d, inp, unknowns, x, &f0, &mut e);
    }
    false
}

/// Why no static equilibrium was found, from the best state reached.
fn static_failure(p: &Params, unknowns: &[(Vec<usize>, usize)], f: &[f64], e: &Eval) -> String {
    use crate::params::AXLES;
    let mut causes = Vec::new();
    for i in 0..4 {
        let k = corner_axle(i);
        if i % 2 == 1 {
            continue;
        }
        let s = &p.susp[k].spring;
        let ax = AXLES[k];
        if e.fz[i] <= 0.0 {
            causes.push(format!(
                "the {ax} tyres carry no load (aero lift at vehicle.initialSpeed = {} m/s exceeds the axle load?)",
                p.initial_speed
            ));
        }
        if e.travel[i] > s.bump_travel {
            causes.push(format!(
                "susp.{ax} compressed {:.4} m, beyond susp.{ax}.bumpTravel = {} m (spring too soft for the load?)",
                e.travel[i], s.bump_travel
            ));
        } else if e.travel[i] < -s.rebound_travel {
            causes.push(format!(
                "susp.{ax} extended {:.4} m, beyond susp.{ax}.reboundTravel = {} m (spring too hard or preloaded against the rebound stop?)",
                -e.travel[i], s.rebound_travel
            ));
        }
    }
    let worst = unknowns
        .iter()
        .map(|(states, a)| (states[0], f[*a].abs()))
        .fold((0, 0.0), |m, v| if v.1 > m.1 { v } else { m });
    let what = match worst.0 {
        idx::Z => "body heave".to_string(),
        idx::PITCH => "body pitch".to_string(),
        j if (idx::ZU..idx::ZU + 4).contains(&j) => {
            format!("{} axle heave", AXLES[corner_axle(j - idx::ZU)])
        }
        j => format!("{} air-spring pipe air", AXLES[corner_axle(j - idx::AIR_W)]),
    };
    let mut m = format!(
        "static equilibrium not found: the {what} acceleration stays at {:.3e} (tolerance {STATIC_TOLERANCE:e})",
        worst.1
    );
    if causes.is_empty() {
        m.push_str("; no spring is beyond its stops and every tyre carries load, so the suspension characteristic has no balanced position near the design ride height");
    } else {
        m.push_str(": ");
        m.push_str(&causes.join("; "));
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_sin_cos_matches_the_library_and_is_odd() {
        for k in -25000..=25000 {
            let e = k as f64 * 1e-5 + 1e-9;
            let (s, c) = small_sin_cos(e);
            let (s0, c0) = e.sin_cos();
            assert!((s - s0).abs() <= 2.0 * f64::EPSILON * s0.abs(), "sin {e}");
            assert!((c - c0).abs() <= f64::EPSILON, "cos {e}");
            assert_eq!(small_sin_cos(-e), (-s, c));
        }
        assert_eq!(small_sin_cos(0.3), 0.3f64.sin_cos());
    }

    #[test]
    fn solve_spd6_solves_and_rejects_indefinite() {
        let mut a = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                a[i][j] = 1.0 / (1.0 + (i as f64 - j as f64).abs());
            }
            a[i][i] += 2.0;
        }
        let x = [1.0, -2.0, 0.5, 3.0, -1.0, 0.25];
        let b: [f64; 6] = std::array::from_fn(|i| (0..6).map(|j| a[i][j] * x[j]).sum());
        let y = solve_spd6(&a, b).expect("positive definite");
        for i in 0..6 {
            assert!((y[i] - x[i]).abs() < 1e-14, "{y:?}");
        }
        a[3][3] = -1.0;
        assert!(solve_spd6(&a, b).is_none());
        a[3][3] = f64::NAN;
        assert!(solve_spd6(&a, b).is_none());
    }
}
