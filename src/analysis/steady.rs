//! Steady-state step-input response gains (the thesis' Table 4.3, appendix B): sideslip, yaw rate, front
//! and rear slip angle, path curvature and lateral acceleration, per unit of steer, aerodynamic side force
//! and road side slope, at any speed.

use serde::Serialize;

use super::{LinearAnalysis, Tf};
use crate::model::GRAVITY_MPS2;

/// The steady-state response to a unit step of one input. Units are per unit of the input (rad for steer
/// and slope, N for the aerodynamic force). Every field is `None` at the critical speed, where D(0) = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct InputGains {
    /// Sideslip angle β, rad per unit input.
    pub sideslip_rad: Option<f64>,
    /// Yaw rate r, rad/s per unit input.
    pub yaw_rate_radps: Option<f64>,
    /// Front tire slip angle αf, rad per unit input.
    pub front_slip_rad: Option<f64>,
    /// Rear tire slip angle αr, rad per unit input.
    pub rear_slip_rad: Option<f64>,
    /// Path curvature 1/R, 1/m per unit input.
    pub curvature_per_m: Option<f64>,
    /// Lateral acceleration, g per unit input.
    pub lateral_accel_g: Option<f64>,
}

impl InputGains {
    /// Radius of the steady turn for an input of `amount` (rad or N), m; `None` where the path is straight
    /// (no curvature, or a radius beyond 1000 km) or the gain does not exist.
    #[must_use]
    pub fn turn_radius_m(&self, amount: f64) -> Option<f64> {
        self.curvature_per_m.map(|c| 1.0 / (c * amount)).filter(|r| r.abs() < 1e6)
    }
}

/// Steady-state gains for all three inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SteadyStateGains {
    /// Per rad of steer.
    pub steer: InputGains,
    /// Per N of aerodynamic side force.
    pub aero: InputGains,
    /// Per rad of road side slope.
    pub slope: InputGains,
    /// False above the critical speed: the gains are then those of an unstable equilibrium the car never
    /// reaches.
    pub stable: bool,
}

impl SteadyStateGains {
    /// Computes the gains from the transfer functions at s = 0 (appendix B: Safd = Sbd + a/V·Srd − 1, …).
    #[must_use]
    pub fn of(analysis: &LinearAnalysis) -> Self {
        let p = &analysis.params;
        let (a, b, v) = (p.a_m(), p.b_m(), p.speed_mps);
        let gains = |beta_tf: Tf, r_tf: Tf, front_slip_offset: f64| {
            let beta = analysis.transfer_function(beta_tf).dc_gain();
            let r = analysis.transfer_function(r_tf).dc_gain();
            match (beta, r) {
                (Some(beta), Some(r)) => InputGains {
                    sideslip_rad: Some(beta),
                    yaw_rate_radps: Some(r),
                    front_slip_rad: Some(beta + a / v * r + front_slip_offset),
                    rear_slip_rad: Some(beta - b / v * r),
                    curvature_per_m: Some(r / v),
                    lateral_accel_g: Some(v / GRAVITY_MPS2 * r),
                },
                _ => InputGains::default(),
            }
        };
        Self {
            // αf = β + a r / V − δ: per unit steer the −1.
            steer: gains(Tf::BetaDelta, Tf::RDelta, -1.0),
            aero: gains(Tf::BetaAero, Tf::RAero, 0.0),
            slope: gains(Tf::BetaSlope, Tf::RSlope, 0.0),
            stable: analysis.is_stable(),
        }
    }
}
