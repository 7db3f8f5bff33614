//! Polynomials of degree ≤ 2 in s and the transfer functions built from them. Every transfer function of
//! the 2-DOF model is a ratio of such polynomials over the one characteristic polynomial D(s).

/// A complex number (nalgebra's re-export of num-complex).
pub type Complex = nalgebra::Complex<f64>;

/// c0 + c1·s + c2·s², ascending powers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Poly {
    /// Coefficients of s⁰, s¹, s².
    pub coeffs: [f64; 3],
}

impl Poly {
    /// From ascending coefficients.
    #[must_use]
    pub fn new(coeffs: [f64; 3]) -> Self {
        Self { coeffs }
    }

    /// The degree, ignoring leading zero coefficients (0 for a constant, including zero).
    #[must_use]
    pub fn degree(&self) -> usize {
        self.coeffs.iter().rposition(|&c| c != 0.0).unwrap_or(0)
    }

    /// The coefficient of the highest non-zero power.
    #[must_use]
    pub fn leading(&self) -> f64 {
        self.coeffs[self.degree()]
    }

    /// Coefficients highest power first, trimmed to the degree (as MATLAB and the thesis write them).
    #[must_use]
    pub fn highest_first(&self) -> Vec<f64> {
        self.coeffs[..=self.degree()].iter().rev().copied().collect()
    }

    /// Value at a complex s.
    #[must_use]
    pub fn eval(&self, s: Complex) -> Complex {
        let [c0, c1, c2] = self.coeffs;
        (s * c2 + c1) * s + c0
    }

    /// Value at s = jω: (c0 − c2 ω²) + j c1 ω.
    #[must_use]
    #[inline]
    pub fn eval_jw(&self, omega: f64) -> Complex {
        let [c0, c1, c2] = self.coeffs;
        Complex::new(c0 - c2 * omega * omega, c1 * omega)
    }

    /// The roots (0, 1 or 2 of them), complex pairs with the positive imaginary part first. Computed
    /// without cancellation (the larger root from the quadratic formula, the other from their product).
    #[must_use]
    pub fn roots(&self) -> Vec<Complex> {
        let [c0, c1, c2] = self.coeffs;
        match self.degree() {
            0 => Vec::new(),
            1 => vec![Complex::new(-c0 / c1, 0.0)],
            _ => {
                let disc = c1 * c1 - 4.0 * c2 * c0;
                if disc >= 0.0 {
                    let q = -0.5 * (c1 + c1.signum() * disc.sqrt());
                    if q == 0.0 {
                        return vec![Complex::new(0.0, 0.0), Complex::new(0.0, 0.0)];
                    }
                    let (r1, r2) = (q / c2, c0 / q);
                    vec![Complex::new(r1.min(r2), 0.0), Complex::new(r1.max(r2), 0.0)]
                } else {
                    let re = -c1 / (2.0 * c2);
                    let im = (-disc).sqrt() / (2.0 * c2).abs();
                    vec![Complex::new(re, im), Complex::new(re, -im)]
                }
            }
        }
    }
}

/// N(s)/D(s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransferFunction {
    /// Numerator.
    pub num: Poly,
    /// Denominator (the characteristic polynomial).
    pub den: Poly,
}

impl TransferFunction {
    /// H(s).
    #[must_use]
    pub fn eval(&self, s: Complex) -> Complex {
        self.num.eval(s) / self.den.eval(s)
    }

    /// H(jω).
    #[must_use]
    #[inline]
    pub fn eval_jw(&self, omega: f64) -> Complex {
        self.num.eval_jw(omega) / self.den.eval_jw(omega)
    }

    /// The steady-state gain H(0); `None` where D(0) = 0 (a pole at the origin: at the critical speed).
    #[must_use]
    pub fn dc_gain(&self) -> Option<f64> {
        let d0 = self.den.coeffs[0];
        (d0 != 0.0).then(|| self.num.coeffs[0] / d0)
    }

    /// Zeros: the roots of the numerator.
    #[must_use]
    pub fn zeros(&self) -> Vec<Complex> {
        self.num.roots()
    }

    /// Poles: the roots of the denominator.
    #[must_use]
    pub fn poles(&self) -> Vec<Complex> {
        self.den.roots()
    }
}
