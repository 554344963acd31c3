//! Ride: natural frequencies from a finite-difference linearisation of the model's own RHS
//! equal the textbook 7-DOF (Hassan eqs 1-7) and two-mass quarter-car values for a symmetric
//! car, and a free-decay run shows the heave frequency.
mod common;

use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;
use vehicle::{idx, Params, Vehicle, N_STATES};

/// Symmetric car: CG mid-wheelbase, equal axles, no damping anywhere.
fn symmetric() -> Params {
    let mut p = common::clean_params();
    p.vehicle.cg_to_front = 0.5 * p.vehicle.wheelbase;
    p.susp[1] = p.susp[0].clone();
    p.tyre[1] = p.tyre[0];
    p.wheel[1] = p.wheel[0].clone();
    for a in &mut p.susp {
        a.damper.bump = 0.0;
        a.damper.rebound = 0.0;
    }
    for t in &mut p.tyre {
        t.vertical.damping = 0.0;
        // Camber thrust would couple roll to the lateral states at rest; the ride
        // comparison is about the vertical model.
        t.law = tyre::LawKind::Linear;
    }
    p
}

/// Vertical (ride) states: heave, roll, pitch, four wheel hops, and their rates.
const POS: [usize; 7] = [
    idx::Z,
    idx::ROLL,
    idx::PITCH,
    idx::ZU,
    idx::ZU + 1,
    idx::ZU + 2,
    idx::ZU + 3,
];
const VEL: [usize; 7] = [
    idx::W,
    idx::P,
    idx::Q,
    idx::WU,
    idx::WU + 1,
    idx::WU + 2,
    idx::WU + 3,
];

/// Undamped natural frequencies (Hz, ascending) of the ride block of the Jacobian.
fn model_frequencies(v: &Vehicle) -> Vec<f64> {
    let x0 = v.state().to_vec();
    let mut f0 = vec![0.0; N_STATES];
    v.rhs(&x0, &mut f0);
    // With no damping the ride block is [[0, I], [A, 0]]: the accelerations' derivatives
    // with respect to the positions give A, and -A's eigenvalues are omega^2.
    let mut a = DMatrix::<f64>::zeros(7, 7);
    for (c, &j) in POS.iter().enumerate() {
        let h = 1e-6;
        let mut xp = x0.clone();
        let mut xm = x0.clone();
        xp[j] += h;
        xm[j] -= h;
        let mut fp = vec![0.0; N_STATES];
        let mut fm = vec![0.0; N_STATES];
        v.rhs(&xp, &mut fp);
        v.rhs(&xm, &mut fm);
        for (r, &i) in VEL.iter().enumerate() {
            a[(r, c)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let mut w2: Vec<f64> = (-a).complex_eigenvalues().iter().map(|z| z.re).collect();
    w2.sort_by(|x, y| x.total_cmp(y));
    w2.iter().map(|w| w.max(0.0).sqrt() / (2.0 * PI)).collect()
}

/// Textbook 7-DOF: body heave/pitch/roll on four corner springs, anti-roll bars, four
/// unsprung masses on tyre springs. Inertias are those of the body with the unsprung
/// masses riding along in x and y; the roll and pitch stiffnesses lose `m_s g h'` since the
/// body turns about axes at roll-centre height (Hassan eq 4, `M_b g h_c sin(phi)`).
fn textbook_frequencies(p: &Params, v: &Vehicle) -> Vec<f64> {
    let d = v.derived();
    let m_s = d.m_s;
    let g = p.vehicle.gravity;
    let mut k = DMatrix::<f64>::zeros(7, 7);
    let mut m = DMatrix::<f64>::zeros(7, 7);
    let mu_tot: f64 = d.m_u.iter().sum();
    let zx = d.z_wc[0];
    let zy = d.z_rc[0];
    let ipitch = p.body.iyy + mu_tot * zx * zx - (mu_tot * zx).powi(2) / (m_s + mu_tot);
    let iroll = p.body.ixx + mu_tot * zy * zy - (mu_tot * zy).powi(2) / (m_s + mu_tot);
    m[(0, 0)] = m_s;
    m[(1, 1)] = iroll;
    m[(2, 2)] = ipitch;
    for i in 0..4 {
        m[(3 + i, 3 + i)] = d.m_u[i];
    }
    // Suspension deflection x_i = z_ui - (z + y_i phi - x_i theta).
    let mut b = DMatrix::<f64>::zeros(4, 7);
    for i in 0..4 {
        b[(i, 0)] = -1.0;
        b[(i, 1)] = -d.sy[i];
        b[(i, 2)] = d.cx[i];
        b[(i, 3 + i)] = 1.0;
    }
    for i in 0..4 {
        let ks = p.susp[i / 2].spring.rate;
        let row = b.row(i).clone_owned();
        k += ks * row.transpose() * &row;
        k[(3 + i, 3 + i)] += p.tyre[i / 2].vertical.stiffness;
    }
    for ax in 0..2 {
        let t = d.sy[2 * ax] - d.sy[2 * ax + 1];
        let row = (b.row(2 * ax) - b.row(2 * ax + 1)) / t;
        k += p.susp[ax].anti_roll_bar * row.transpose() * &row;
    }
    let h_rc = -zy;
    k[(1, 1)] -= m_s * g * h_rc;
    k[(2, 2)] -= m_s * g * h_rc;
    let minv_sqrt = DMatrix::from_diagonal(&m.diagonal().map(|x| 1.0 / x.sqrt()));
    let s = &minv_sqrt * k * &minv_sqrt;
    let mut w2: Vec<f64> = SymmetricEigen::new(s).eigenvalues.iter().copied().collect();
    w2.sort_by(|x, y| x.total_cmp(y));
    w2.iter().map(|w| w.sqrt() / (2.0 * PI)).collect()
}

/// Two-mass quarter car of a front corner: (heave, wheel hop) natural frequencies, Hz.
fn quarter_car(p: &Params, v: &Vehicle) -> (f64, f64) {
    let d = v.derived();
    let (ms, mu) = (d.m_s / 4.0, d.m_u[0]);
    let (ks, kt) = (p.susp[0].spring.rate, p.tyre[0].vertical.stiffness);
    let a = ks / ms;
    let b = (ks + kt) / mu;
    let c = ks / ms * kt / mu;
    let disc = ((a + b) * (a + b) - 4.0 * c).sqrt();
    let lo = (0.5 * (a + b - disc)).sqrt() / (2.0 * PI);
    let hi = (0.5 * (a + b + disc)).sqrt() / (2.0 * PI);
    (lo, hi)
}

#[test]
fn ride_frequencies_match_seven_dof_and_quarter_car() {
    let p = symmetric();
    let v = common::init(p.clone());
    let fm = model_frequencies(&v);
    let ft = textbook_frequencies(&p, &v);
    println!("model    Hz: {fm:.4?}");
    println!("textbook Hz: {ft:.4?}");
    for (a, b) in fm.iter().zip(&ft) {
        assert!(
            common::rel(*a, *b) < 0.01,
            "model {a} Hz vs textbook {b} Hz"
        );
    }
    let (heave, hop) = quarter_car(&p, &v);
    println!("quarter car: heave {heave:.4} Hz, wheel hop {hop:.4} Hz");
    assert!(
        fm.iter().any(|f| common::rel(*f, heave) < 0.01),
        "no heave mode at {heave} Hz"
    );
    assert!(
        fm.iter().any(|f| common::rel(*f, hop) < 0.01),
        "no wheel-hop mode at {hop} Hz"
    );
}

#[test]
fn free_decay_shows_heave_frequency() {
    let mut p = symmetric();
    // A little damping so the wheel-hop content dies out; the damped frequency differs from
    // the natural one by far less than the 2 % asked.
    for a in &mut p.susp {
        a.damper.bump = 300.0;
        a.damper.rebound = 300.0;
    }
    let mut v = common::init(p.clone());
    let mut x = v.state().to_vec();
    x[idx::Z] += 0.02;
    v.set_state(&x).expect("state");
    let mut last = v.out.heave;
    let mut crossings = Vec::new();
    common::run(&mut v, 6.0, 0.001, |v| {
        let h = v.out.heave;
        if last > 0.0 && h <= 0.0 {
            // Linear interpolation of the downward zero crossing.
            let t = v.time() - 0.001 * h / (h - last);
            crossings.push(t);
        }
        last = h;
    })
    .expect("run");
    assert!(crossings.len() >= 4, "crossings {crossings:?}");
    let n = crossings.len() - 1;
    let period = (crossings[n] - crossings[0]) / n as f64;
    let (heave, _) = quarter_car(&p, &v);
    println!(
        "free decay: {:.4} Hz over {n} periods, quarter car {heave:.4} Hz",
        1.0 / period
    );
    assert!(common::rel(1.0 / period, heave) < 0.02);
}
