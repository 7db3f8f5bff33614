//! Transfer functions from a state space ẋ = A·x + B·u, y = C·x + D·u of any order: the characteristic
//! polynomial det(sI − A) and the numerators C·adj(sI − A)·B + D·det(sI − A), by the Faddeev–LeVerrier
//! recursion (M₀ = 0; Mₖ = A·Mₖ₋₁ + c_{n−k+1}·I, c_{n−k} = −tr(A·Mₖ)/k; adj(sI − A) = Σ Mₖ·s^{n−k}).
//! It is exact in exact arithmetic; for the four states of the 2-DOF model with tire lag it agrees with
//! the resolvent (sI − A)⁻¹ to about 1e-12 (tests/suite/relaxation.rs).

use nalgebra::DMatrix;

use super::Poly;

/// The recursion's matrices and the characteristic polynomial of one A.
pub(crate) struct Leverrier {
    /// M₁ … Mₙ.
    m: Vec<DMatrix<f64>>,
    /// det(sI − A), ascending, monic.
    den: Poly,
}

impl Leverrier {
    /// Runs the recursion on the square matrix `a`.
    pub(crate) fn of(a: &DMatrix<f64>) -> Self {
        let n = a.nrows();
        let mut c = vec![0.0; n + 1];
        c[n] = 1.0;
        let mut m = Vec::with_capacity(n);
        let mut previous = DMatrix::<f64>::zeros(n, n);
        for k in 1..=n {
            let mk = a * &previous + DMatrix::<f64>::identity(n, n) * c[n - k + 1];
            #[allow(clippy::cast_precision_loss)]
            let trace = (a * &mk).trace() / k as f64;
            c[n - k] = -trace;
            m.push(mk.clone());
            previous = mk;
        }
        Self { m, den: Poly::new(c) }
    }

    /// det(sI − A).
    pub(crate) fn characteristic_polynomial(&self) -> Poly {
        self.den.clone()
    }

    /// The numerator of y/u for output row `c` (length n), input column `b` (length n) and feedthrough
    /// `d`: Σₖ (c·Mₖ·b)·s^{n−k} + d·det(sI − A).
    pub(crate) fn numerator(&self, c: &[f64], b: &[f64], d: f64) -> Poly {
        let n = self.m.len();
        let mut coeffs: Vec<f64> = self.den.coeffs.iter().map(|&x| d * x).collect();
        for (k, mk) in self.m.iter().enumerate() {
            let mut sum = 0.0;
            for i in 0..n {
                for j in 0..n {
                    sum += c[i] * mk[(i, j)] * b[j];
                }
            }
            // Mₖ with k = index + 1 multiplies s^{n−k}.
            coeffs[n - 1 - k] += sum;
        }
        Poly::new(coeffs)
    }
}
