//! The non-linear 2-DOF model (thesis section 4.6, DOF2NLDE.m of appendix C.9): slip angles through
//! atan, the front force through cos δ, and a tire model per tire (two per axle).
//!
//! The tires are generic over [`TireModel`]; the default is the thesis' Radt / Magic Formula tire.

use super::{Evaluation, GRAVITY_MPS2, Inputs, LateralModel, ParamError, VehicleParams};
use crate::tire::{RadtMagicTire, TireModel};

/// The non-linear equations of motion.
#[derive(Clone, Debug, PartialEq)]
pub struct NonlinearModel<F = RadtMagicTire, R = RadtMagicTire> {
    mass_kg: f64,
    yaw_inertia_kg_m2: f64,
    a_m: f64,
    b_m: f64,
    aero_point_from_front_m: f64,
    speed_mps: f64,
    /// Static normal load on one front tire on level ground, N (`VehicleParams::front_tire_load_n`).
    front_tire_load_n: f64,
    /// The same for one rear tire, N.
    rear_tire_load_n: f64,
    front_tire: F,
    rear_tire: R,
}

impl NonlinearModel {
    /// The thesis' non-linear model: Radt / Magic Formula tires from `params.tire`.
    ///
    /// The vehicle's linear cornering stiffness is honoured: each axle's tire has its cornering
    /// coefficient scaled by Cα / (−Cc·Fz) at the static load, the thesis' own relation between the two
    /// tire models (section 4.6.2). For the thesis sedan the scale is 1 to five digits (1230.5 N/deg is
    /// Cc·Fz rounded), so the thesis' non-linear results are unchanged; a softer rear tire on a slider
    /// softens the non-linear car's rear tire too, with the same friction limit.
    pub fn new(params: &VehicleParams) -> Result<Self, ParamError> {
        params.validate()?;
        // validate() has checked the tire's coefficients at these loads.
        let tire = |stiffness: f64, fz: f64| {
            let derived = params.tire.derived_cornering_stiffness_n_per_rad(fz);
            RadtMagicTire { params: params.tire.clone(), stiffness_scale: stiffness / derived }
        };
        let front_tire = tire(params.front_cornering_stiffness_n_per_rad, params.front_tire_load_n(0.0));
        let rear_tire = tire(params.rear_cornering_stiffness_n_per_rad, params.rear_tire_load_n(0.0));
        Ok(Self::with_tires(params, front_tire, rear_tire))
    }
}

impl<F: TireModel, R: TireModel> NonlinearModel<F, R> {
    /// The non-linear model with any tire models (one instance per axle; forces are per tire).
    /// `params` must already be valid.
    pub fn with_tires(params: &VehicleParams, front_tire: F, rear_tire: R) -> Self {
        Self {
            mass_kg: params.mass_kg,
            yaw_inertia_kg_m2: params.yaw_inertia_kg_m2,
            a_m: params.a_m(),
            b_m: params.b_m(),
            aero_point_from_front_m: params.aero_point_from_front_m,
            speed_mps: params.speed_mps,
            front_tire_load_n: params.front_tire_load_n(0.0),
            rear_tire_load_n: params.rear_tire_load_n(0.0),
            front_tire,
            rear_tire,
        }
    }

    /// The front tire model.
    pub fn front_tire(&self) -> &F {
        &self.front_tire
    }

    /// The rear tire model.
    pub fn rear_tire(&self) -> &R {
        &self.rear_tire
    }
}

impl<F: TireModel, R: TireModel> LateralModel for NonlinearModel<F, R> {
    #[inline]
    fn evaluate(&self, v_mps: f64, r_radps: f64, inputs: &Inputs) -> Evaluation {
        let u = self.speed_mps;
        let delta = inputs.steer_rad;
        // Eq. (4.14).
        let alpha_f_rad = ((v_mps + self.a_m * r_radps) / u).atan() - delta;
        let alpha_r_rad = ((v_mps - self.b_m * r_radps) / u).atan();
        // Normal loads per tire and the side-slope force (DOF2DependParam.m).
        let (sin_t, cos_t) = inputs.slope_rad.sin_cos();
        let (fz_front, fz_rear) = (self.front_tire_load_n * cos_t, self.rear_tire_load_n * cos_t);
        let fy_f = self.front_tire.lateral_force_n(alpha_f_rad, fz_front);
        let fy_r = self.rear_tire.lateral_force_n(alpha_r_rad, fz_rear);
        let fy_gravity_n = self.mass_kg * GRAVITY_MPS2 * sin_t;
        let front_y = 2.0 * fy_f * delta.cos();
        // Eq. (4.89).
        let v_dot_mps2 = (front_y + 2.0 * fy_r + inputs.aero_force_n + fy_gravity_n) / self.mass_kg - u * r_radps;
        let r_dot_radps2 = (self.a_m * front_y
            - 2.0 * self.b_m * fy_r
            - (self.aero_point_from_front_m - self.a_m) * inputs.aero_force_n)
            / self.yaw_inertia_kg_m2;
        Evaluation {
            v_dot_mps2,
            r_dot_radps2,
            alpha_f_rad,
            alpha_r_rad,
            fy_front_axle_n: 2.0 * fy_f,
            fy_rear_axle_n: 2.0 * fy_r,
            beta_rad: (v_mps / u).atan(),
        }
    }

    fn speed_mps(&self) -> f64 {
        self.speed_mps
    }
}
