//! Every input a fuzzer (fuzz/, `scripts/fuzz.sh`) crashed or hung on, run again through the very check
//! the fuzz target made (fuzz/checks.rs): the reader refuses it with an error naming the file and line,
//! or what it read works. The inputs live in tests/fuzz-regressions/<target>/, named for what they found;
//! the hand-written seeds of the fuzz corpora (fuzz/corpus/<target>/seed-*) are run too. Below them, the
//! bugs those inputs found, each reduced to a plain test that says what it was.

// A panic in a test is a failed test, not a crashed user session.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;
use std::sync::Arc;

use yawlab::model::{Model, ModelKind, VehicleParams, kmh_to_mps};
use yawlab::sim::integrate::{IntegrationError, rk23};
use yawlab::sim::{
    Divergence, DivergenceReason, Flow, InputComponent, InputSpec, MAX_RK23_STEPS, Method, Rk23Request, RunOptions,
    SteerHistory, Tolerances, run,
};

use crate::checks;

/// Runs `check` on every file of `dir` (relative to the package), and says which file failed.
fn each_file(dir: &str, check: fn(&str)) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let Ok(entries) = std::fs::read_dir(&dir) else { return 0 };
    let mut files: Vec<_> = entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()).collect();
    files.sort();
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        // The fuzz targets drop what is not UTF-8 before it reaches a reader; so does this.
        if let Ok(text) = std::str::from_utf8(&bytes) {
            let result = std::panic::catch_unwind(|| check(text));
            assert!(result.is_ok(), "{} fails its fuzz check (see above)", path.display());
        }
    }
    files.len()
}

fn target(name: &str, check: fn(&str)) {
    let crashes = each_file(&format!("tests/fuzz-regressions/{name}"), check);
    let seeds = each_file(&format!("fuzz/corpus/{name}"), check);
    assert!(seeds > 0, "no seeds for {name}");
    eprintln!("{name}: {crashes} regression inputs and {seeds} seeds pass");
}

#[test]
fn vehicle_toml_inputs() {
    target("vehicle_toml", checks::vehicle_toml);
}

#[test]
fn scenario_toml_inputs() {
    target("scenario_toml", checks::scenario_toml);
}

#[test]
fn tir_inputs() {
    target("tir", checks::tir);
}

#[test]
fn steer_csv_inputs() {
    target("steer_csv", checks::steer_csv);
}

#[test]
fn fit_csv_inputs() {
    target("fit_csv", checks::fit_csv);
}

/// steer_csv/timeout-80-deg-history-diverges-between-rk4-outputs.csv: a constant 80° steer spins the
/// linear sedan up within a quarter second. A fixed-step run whose car diverged between two output times
/// (RK4 at 1 ms, outputs every 10 ms) stepped in place for ever: `Simulation::step` does nothing once the
/// car has diverged, and `run` kept asking for steps until the next output time. It now stops there and
/// reports the divergence, as ode23 always did.
#[test]
fn a_fixed_step_run_stops_when_its_car_diverges_between_outputs() {
    let history = SteerHistory::new(vec![0.4], vec![80f64.to_radians()]).unwrap();
    let input = InputSpec::single(InputComponent::SteerHistory(Arc::new(history)));
    let model = Model::new(ModelKind::Linear, &VehicleParams::thesis_sedan()).unwrap();
    let options = RunOptions { duration_s: 0.5, output_step_s: 0.01, method: Method::Rk4 { dt_s: 1e-3 } };
    let trajectory = run(&model, &input, &options);
    let divergence = trajectory.divergence.expect("diverged");
    assert_eq!(divergence.reason, DivergenceReason::YawRate);
    // The yaw rate passes 4π rad/s between the outputs at 0.21 and 0.22 s (the step at 0.214 s); the
    // samples stop at the last output before it.
    assert!(divergence.t_s > 0.21 && divergence.t_s < 0.22, "{divergence:?}");
    assert!((trajectory.samples.last().unwrap().t_s - 0.21).abs() < 1e-12);
}

/// vehicle_toml/timeout-mass-60-mg.toml: `mass_kg = 6e-5` was a valid car (mass only had to be > 0), with
/// a sideslip pole near −1.6e8 1/s at 100 km/h: ode23 needed 6.5 million steps per simulated millisecond,
/// hours for the thesis' 4 s. The mass is now refused outside 1 kg to 1000 t, with the file's line.
#[test]
fn a_60_mg_car_is_refused_with_its_line() {
    let e = VehicleParams::from_toml_str("# a car\nmass_kg = 6e-5\n", "car.toml").unwrap_err().to_string();
    assert_eq!(e, "car.toml:2: mass_kg = 6e-5 is outside the allowed range > 0, at least 1 and at most 1e6 kg");
}

/// Within the allowed ranges a car can still be stiff beyond what an explicit integrator can follow: a
/// 1 kg car on 1e8 N/rad tires at 1 km/h has a sideslip pole near −1.4e9 1/s. ode23 now stops after
/// `MAX_RK23_STEPS` and says why, rather than run for hours. Shown on ẏ = −1e9·y (the car's run, in the
/// debug build, would spend a minute on its ten million steps), and the car's pole checked.
#[test]
fn a_problem_too_stiff_for_ode23_is_stopped_and_says_why() {
    let params = VehicleParams {
        mass_kg: 1.0,
        yaw_inertia_kg_m2: 1.0,
        front_cornering_stiffness_n_per_rad: -1e8,
        rear_cornering_stiffness_n_per_rad: -1e8,
        speed_mps: kmh_to_mps(1.0),
        tire: yawlab::tire::RadtMagicParams { c3_per_deg_per_n: 0.0, c5_per_n: 0.0, ..Default::default() },
        ..VehicleParams::thesis_sedan()
    };
    let poles = yawlab::analysis::LinearAnalysis::new(&params).unwrap().poles();
    assert!(poles.iter().any(|p| p.norm() > 1e9), "{poles:?}");
    let request =
        Rk23Request { t0: 0.0, y0: [1.0], t_end: 1.0, breakpoints: &[], t_out: &[1.0], tol: Tolerances::default() };
    let result = rk23(|_, y: &[f64; 1]| [-1e9 * y[0]], &request, |_, _| Flow::Continue);
    let Err(IntegrationError::TooManySteps { t_s, steps }) = result else { panic!("{result:?}") };
    assert!(steps == MAX_RK23_STEPS && t_s < 0.1, "{t_s} {steps}");
    let d = Divergence { t_s, reason: DivergenceReason::TooManySteps };
    assert!(d.to_string().contains("ode23 took 10 million steps"), "{d}");
}
