//! Frequency response (Bode) of the transfer functions: gain and phase at any frequencies.
//!
//! The phase is continuous across the band, with no ±360° jumps: it is the sum of the angles of the
//! factors (jω − zᵢ) minus those of (jω − pᵢ), each on a branch chosen so it cannot jump as ω grows. It is
//! then shifted by a whole number of turns so that its low-frequency limit is the angle of the steady-state
//! gain: 0° for a positive gain, +180° for a negative one (so β/δ starts at 180° above the tangent speed,
//! as the thesis' Figure 4.7 shows), ±90° per zero or pole at the origin.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::{Complex, LinearAnalysis, Tf, TransferFunction};

/// Gain and phase at one frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodePoint {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// |H(j2πf)| in the transfer function's SI unit.
    pub gain: f64,
    /// Phase of H(j2πf), degrees, continuous over the band.
    pub phase_deg: f64,
}

/// The angle of (jω − z) on a branch that is continuous in ω ≥ 0 for a fixed root z: (−π/2, π/2] when
/// z lies in the closed left half-plane, [0, 2π) when it lies in the right.
#[inline]
fn factor_angle(omega: f64, z: Complex) -> f64 {
    let (re, im) = (-z.re, omega - z.im);
    let angle = im.atan2(re);
    if re < 0.0 && angle < 0.0 { angle + TAU } else { angle }
}

/// The factor's angle as ω → 0⁺ (π/2 for a root at the origin).
fn factor_angle_at_zero(z: Complex) -> f64 {
    if z.re == 0.0 && z.im == 0.0 { FRAC_PI_2 } else { factor_angle(0.0, z) }
}

/// A transfer function prepared for fast repeated evaluation of its phase.
struct PhaseFactors {
    roots: Vec<Complex>,
    /// π when the leading coefficient is negative.
    lead: f64,
}

impl PhaseFactors {
    fn new(roots: Vec<Complex>, leading: f64) -> Self {
        Self { roots, lead: if leading < 0.0 { PI } else { 0.0 } }
    }

    #[inline]
    fn angle(&self, omega: f64) -> f64 {
        self.lead + self.roots.iter().map(|&z| factor_angle(omega, z)).sum::<f64>()
    }

    fn angle_at_zero(&self) -> f64 {
        self.lead + self.roots.iter().map(|&z| factor_angle_at_zero(z)).sum::<f64>()
    }
}

/// The whole turns to add so the low-frequency limit lies in (−180°, 180°]. That limit is a multiple of
/// 90° in exact arithmetic; it is rounded to one first so that rounding error cannot flip +180° to −180°.
fn turn_offset(angle_at_zero: f64) -> f64 {
    let exact = (angle_at_zero / FRAC_PI_2).round() * FRAC_PI_2;
    -TAU * ((exact - PI) / TAU).ceil()
}

/// Bode points of one transfer function at the given frequencies (Hz, ascending or not).
#[must_use]
pub fn bode(tf: &TransferFunction, freqs_hz: &[f64]) -> Vec<BodePoint> {
    let den = PhaseFactors::new(tf.poles(), tf.den.leading());
    let num = PhaseFactors::new(tf.zeros(), tf.num.leading());
    let offset = turn_offset(num.angle_at_zero() - den.angle_at_zero());
    freqs_hz
        .iter()
        .map(|&freq_hz| {
            let omega = TAU * freq_hz;
            let gain = tf.num.eval_jw(omega).norm() / tf.den.eval_jw(omega).norm();
            let phase = num.angle(omega) - den.angle(omega) + offset;
            BodePoint { freq_hz, gain, phase_deg: phase.to_degrees() }
        })
        .collect()
}

/// Bode points of several transfer functions of one model at the same frequencies, sharing the work on
/// the common denominator. Returns one vector per entry of `tfs`, in order.
#[must_use]
pub fn bode_all(analysis: &LinearAnalysis, tfs: &[Tf], freqs_hz: &[f64]) -> Vec<Vec<BodePoint>> {
    let den_poly = analysis.characteristic_polynomial();
    let den = PhaseFactors::new(den_poly.roots(), den_poly.leading());
    let den_at_zero = den.angle_at_zero();
    let nums: Vec<_> = tfs
        .iter()
        .map(|&tf| {
            let poly = analysis.numerator(tf);
            let factors = PhaseFactors::new(poly.roots(), poly.leading());
            let offset = turn_offset(factors.angle_at_zero() - den_at_zero);
            (poly, factors, offset)
        })
        .collect();
    let mut out: Vec<Vec<BodePoint>> = tfs.iter().map(|_| Vec::with_capacity(freqs_hz.len())).collect();
    for &freq_hz in freqs_hz {
        let omega = TAU * freq_hz;
        let den_norm = den_poly.eval_jw(omega).norm();
        let den_angle = den.angle(omega);
        for ((poly, factors, offset), points) in nums.iter().zip(out.iter_mut()) {
            let gain = poly.eval_jw(omega).norm() / den_norm;
            let phase = factors.angle(omega) - den_angle + offset;
            points.push(BodePoint { freq_hz, gain, phase_deg: phase.to_degrees() });
        }
    }
    out
}

/// `n` frequencies spaced evenly in log10 from `from_hz` to `to_hz` inclusive (MATLAB's logspace).
#[must_use]
pub fn log_frequencies_hz(from_hz: f64, to_hz: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![from_hz],
        _ => {
            let (lo, hi) = (from_hz.log10(), to_hz.log10());
            #[allow(clippy::cast_precision_loss)]
            let step = (hi - lo) / (n - 1) as f64;
            #[allow(clippy::cast_precision_loss)]
            (0..n).map(|i| 10f64.powf(lo + step * i as f64)).collect()
        }
    }
}
