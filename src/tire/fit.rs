//! The thesis' Magic Formula curve fit (MagicFit.m and MagicError.m, appendix A.1–A.2): find B, C, D, E
//! of y = D·sin(C·atan(B·ψ)), ψ = (1 − E)·t + (E/B)·atan(B·t), that minimise the squared error to
//! measured points (t, y). The thesis used MATLAB's `leastsq`; here the maintained
//! `levenberg-marquardt` crate does the minimising, from the thesis' starting point.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DVector, Dyn, OMatrix, Owned, U4, Vector4};

use super::MagicFormula;

/// The thesis' starting point for the fit (MagicFit.m): B = 0.7407, C = 1.35, D = 1.00, E = −0.5.
pub const THESIS_START: MagicFormula = MagicFormula { b: 0.7407, c: 1.35, d: 1.00, e: -0.5 };

/// The result of a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MagicFit {
    /// The fitted curve.
    pub curve: MagicFormula,
    /// Root-mean-square error of the fit, in y's unit.
    pub rms_error: f64,
    /// Residual evaluations the solver used.
    pub evaluations: usize,
}

/// Why a fit failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Fewer points than parameters.
    #[error("a Magic Formula fit needs at least 4 points (t, y); got {0}")]
    TooFewPoints(usize),
    /// A point is NaN or infinite.
    #[error("point {index} is not finite: t = {t}, y = {y}")]
    NotFinite {
        /// 0-based index of the point.
        index: usize,
        /// Its t.
        t: f64,
        /// Its y.
        y: f64,
    },
    /// The solver stopped without converging.
    #[error("the least-squares solver did not converge: {0}")]
    NoConvergence(String),
}

struct Problem<'a> {
    t: &'a [f64],
    y: &'a [f64],
    x: Vector4<f64>,
}

impl Problem<'_> {
    fn curve(&self) -> MagicFormula {
        MagicFormula { b: self.x[0], c: self.x[1], d: self.x[2], e: self.x[3] }
    }
}

impl LeastSquaresProblem<f64, Dyn, U4> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, U4>;
    type ParameterStorage = Owned<f64, U4>;

    fn set_params(&mut self, x: &Vector4<f64>) {
        self.x = *x;
    }

    fn params(&self) -> Vector4<f64> {
        self.x
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        // MagicError.m: e = y − F.
        let curve = self.curve();
        Some(DVector::from_iterator(self.t.len(), self.t.iter().zip(self.y).map(|(&t, &y)| y - curve.eval(t))))
    }

    fn jacobian(&self) -> Option<OMatrix<f64, Dyn, U4>> {
        let curve = self.curve();
        let mut j = OMatrix::<f64, Dyn, U4>::zeros(self.t.len());
        for (row, &t) in self.t.iter().enumerate() {
            for (col, g) in curve.gradient(t).into_iter().enumerate() {
                j[(row, col)] = -g;
            }
        }
        Some(j)
    }
}

/// Fits the Magic Formula to points (t, y) from `start` (use [`THESIS_START`] for the thesis' fit).
pub fn fit_magic_formula(t: &[f64], y: &[f64], start: MagicFormula) -> Result<MagicFit, FitError> {
    let n = t.len().min(y.len());
    if n < 4 {
        return Err(FitError::TooFewPoints(n));
    }
    let (t, y) = (&t[..n], &y[..n]);
    if let Some(index) = (0..n).find(|&i| !(t[i].is_finite() && y[i].is_finite())) {
        return Err(FitError::NotFinite { index, t: t[index], y: y[index] });
    }
    let problem = Problem { t, y, x: Vector4::new(start.b, start.c, start.d, start.e) };
    let (problem, report) = LevenbergMarquardt::new().with_patience(1000).minimize(problem);
    if !report.termination.was_successful() {
        return Err(FitError::NoConvergence(format!("{:?}", report.termination)));
    }
    // The crate's objective is ½·Σe².
    #[allow(clippy::cast_precision_loss)]
    let rms_error = (2.0 * report.objective_function / n as f64).sqrt();
    let curve = problem.curve();
    if !(rms_error.is_finite() && [curve.b, curve.c, curve.d, curve.e].iter().all(|x| x.is_finite())) {
        return Err(FitError::NoConvergence(format!(
            "the fit ended on a non-finite result (rms error {rms_error}; the points' scale is beyond double precision?)"
        )));
    }
    Ok(MagicFit { curve: problem.curve(), rms_error, evaluations: report.number_of_evaluations })
}
