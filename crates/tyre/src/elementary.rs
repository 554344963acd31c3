//! `atan`, `sin` and `cos` for the force laws' hot path: inlined, branch-light and about half the
//! instructions of the C library's (which also saves and restores the floating-point
//! environment on every call), accurate to about one unit in the last place, and exactly
//! odd, so that mirror-image manoeuvres stay bit-exact mirror images. Being inlined, the
//! four wheels' evaluations overlap in the processor instead of queueing behind calls.
//!
//! Both reduce the argument to a small interval and evaluate a polynomial whose
//! coefficients interpolate the function at Chebyshev nodes (computed at 50 digits; the
//! reduced-range error is 0.51 ulp for `atan`, 0.88 ulp for `sin`). The polynomials are
//! evaluated by Estrin's scheme (a few multiply-adds deep instead of Horner's chain),
//! since the Magic Formula chains these calls (`sin(C atan(.. atan(..)))`).

/// `atan(u) = u + u z P(z)`, `z = u^2`, on `|u| <= tan(pi/8)`.
const ATAN_P: [f64; 11] = [
    -0.3333333333333333,
    0.1999999999999552,
    -0.14285714284666542,
    0.11111111015256361,
    -0.09090904578123903,
    0.07692183190826087,
    -0.06664511447381948,
    0.0585814891280221,
    -0.0508544973794026,
    0.03923165829558719,
    -0.01917688711906226,
];

/// `sin(x) = x + x z S(z)`, `z = x^2`, on `|x| <= pi/2`.
const SIN_S: [f64; 8] = [
    -0.16666666666666666,
    0.008333333333333316,
    -0.00019841269841254974,
    2.7557319219163234e-06,
    -2.5052107616996182e-08,
    1.6058977312464087e-10,
    -7.643970296798572e-13,
    2.7314447669863995e-15,
];

const TAN_PI_8: f64 = 0.41421356237309503;
const TAN_3PI_8: f64 = 2.414213562373095;
/// pi/4, pi/2 and pi as a double plus the remainder, so the reductions add no rounding.
const PI_4: (f64, f64) = (std::f64::consts::FRAC_PI_4, 3.061616997868383e-17);
const PI_2: (f64, f64) = (std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
const PI: (f64, f64) = (std::f64::consts::PI, 1.2246467991473532e-16);

#[inline(always)]
fn atan_poly(z: f64) -> f64 {
    let c = &ATAN_P;
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
    let q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
    let q2 = (c[8] + c[9] * z) + c[10] * z2;
    (q0 + q1 * z4) + q2 * z8
}

#[inline(always)]
fn sin_poly(z: f64) -> f64 {
    let c = &SIN_S;
    let z2 = z * z;
    let z4 = z2 * z2;
    let q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
    let q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
    q0 + q1 * z4
}

/// Arc tangent, rad, for every `x` (NaN gives NaN, +-inf gives +-pi/2).
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    let t = x.abs();
    // atan t = base + atan u with |u| <= tan(pi/8): u = t, (t - 1)/(t + 1) or -1/t.
    let (u, base) = if t <= TAN_PI_8 {
        (t, (0.0, 0.0))
    } else if t <= TAN_3PI_8 {
        ((t - 1.0) / (t + 1.0), PI_4)
    } else {
        (-1.0 / t, PI_2)
    };
    let z = u * u;
    let r = base.0 + (base.1 + (u + u * z * atan_poly(z)));
    r.copysign(x)
}

/// Sine for `|x| <= pi` (the Magic Formula's `C atan(..)` for shape factors up to 2); the
/// standard library's beyond.
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    let a = x.abs();
    let y = if a <= PI_2.0 {
        a
    } else if a <= PI.0 {
        // sin(pi - a) = sin a; pi - a is exact for a in [pi/2, pi] (Sterbenz).
        (PI.0 - a) + PI.1
    } else {
        return x.sin();
    };
    let z = y * y;
    (y + y * z * sin_poly(z)).copysign(x)
}

/// `cos(x) = 1 + z C(z)`, `z = x^2`, on `|x| <= pi/4`: the Taylor coefficients
/// `(-1)^k / (2k)!`, k = 1..8 (the first term left out is below 3e-18).
const COS_C: [f64; 8] = [
    -0.5,
    0.041666666666666664,
    -0.001388888888888889,
    2.48015873015873e-05,
    -2.755731922398589e-07,
    2.08767569878681e-09,
    -1.1470745597729725e-11,
    4.779477332387385e-14,
];

/// Cosine for `|x| <= pi` (the Magic Formula's combined-slip weights `cos(C atan(..))`); the
/// standard library's beyond. Up to pi/4 a polynomial (so `cos(0)` is exactly 1, as the
/// weights' normalisation at zero shift needs); above it `sin(pi/2 - |x|)`, where
/// `pi/2 - |x|` is exact (Sterbenz). Exactly even.
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    let a = x.abs();
    if a <= PI_4.0 {
        let c = &COS_C;
        let z = a * a;
        let z2 = z * z;
        let z4 = z2 * z2;
        let q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
        let q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
        1.0 + z * (q0 + q1 * z4)
    } else if a <= PI.0 {
        sin((PI_2.0 - a) + PI_2.1)
    } else {
        x.cos()
    }
}

/// `cos(atan(x)) = 1 / sqrt(1 + x^2)`, the identity in place of two library calls (the
/// Magic Formula's slope factors `B cos(atan(R x))`, MF 6.1 4.E54, 4.E62, 4.E67, 4.E48).
#[inline(always)]
pub fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic samples: log-uniform magnitudes in [1e-8, 1e8], the reduction
    /// boundaries and extremes, both signs.
    fn samples() -> Vec<f64> {
        let mut v = vec![0.0, TAN_PI_8, TAN_3PI_8, 1.0, PI_2.0, PI.0, 1e-300, 1e300];
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (s >> 11) as f64 / (1u64 << 53) as f64;
            v.push(10f64.powf(-8.0 + 16.0 * u));
        }
        let neg: Vec<f64> = v.iter().map(|x| -x).collect();
        v.extend(neg);
        v
    }

    /// Difference in units of `f64::EPSILON * scale`.
    fn ulps(a: f64, b: f64, scale: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        (a - b).abs() / (f64::EPSILON * scale.max(f64::MIN_POSITIVE))
    }

    #[test]
    fn atan_matches_the_library_within_two_ulp_and_is_odd() {
        let mut worst: f64 = 0.0;
        for x in samples() {
            let (a, b) = (atan(x), x.atan());
            worst = worst.max(ulps(a, b, b.abs()));
            assert_eq!(atan(-x).to_bits(), (-a).to_bits(), "odd at {x}");
        }
        println!("atan: worst {worst} ulp against the C library");
        assert!(worst <= 2.0, "{worst}");
        assert_eq!(atan(f64::INFINITY), PI_2.0);
        assert_eq!(atan(f64::NEG_INFINITY), -PI_2.0);
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(-0.0).to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn sin_matches_the_library_within_two_ulp_and_is_odd() {
        let mut worst: f64 = 0.0;
        for x in samples() {
            let (a, b) = (sin(x), x.sin());
            if x.abs() <= PI.0 {
                // Near the zero at pi both are accurate in absolute terms (about 1e-16 of 1).
                let scale = if x.abs() > 3.0 { 1.0 } else { b.abs() };
                worst = worst.max(ulps(a, b, scale));
            } else {
                assert_eq!(a, b);
            }
            assert_eq!(sin(-x).to_bits(), (-a).to_bits(), "odd at {x}");
        }
        println!("sin: worst {worst} ulp against the C library");
        assert!(worst <= 2.0, "{worst}");
        assert!(sin(f64::NAN).is_nan());
        assert!(sin(f64::INFINITY).is_nan());
    }
    #[test]
    fn cos_matches_the_library_within_two_ulp_and_is_even() {
        let mut worst: f64 = 0.0;
        for x in samples() {
            let (a, b) = (cos(x), x.cos());
            if x.abs() <= PI.0 {
                // Near the zero at pi/2 both are accurate in absolute terms.
                let scale = b.abs().max(if (x.abs() - PI_2.0).abs() < 0.5 {
                    1.0
                } else {
                    0.0
                });
                worst = worst.max(ulps(a, b, scale));
            } else {
                assert_eq!(a, b);
            }
            assert_eq!(cos(-x).to_bits(), a.to_bits(), "even at {x}");
        }
        println!("cos: worst {worst} ulp against the C library");
        assert!(worst <= 2.0, "{worst}");
        assert_eq!(cos(0.0), 1.0);
        assert!(cos(f64::NAN).is_nan());
    }

    #[test]
    fn cos_atan_matches_the_library_composition() {
        // Where the composition is itself accurate (|x| <= 1: cos(atan x) >= 0.7; beyond,
        // atan's rounding near pi/2 costs the composition relative accuracy, not the identity).
        let mut worst: f64 = 0.0;
        for x in samples().into_iter().filter(|x| x.abs() <= 1.0) {
            let (a, b) = (cos_atan(x), x.atan().cos());
            worst = worst.max(ulps(a, b, b.abs()));
        }
        println!("cos(atan): worst {worst} ulp against the C library's composition");
        assert!(worst <= 3.0, "{worst}");
        assert_eq!(cos_atan(0.0), 1.0);
        assert_eq!(cos_atan(f64::INFINITY), 0.0);
    }
}
