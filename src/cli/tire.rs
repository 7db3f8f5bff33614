//! `yawlab tire`: the tire's lateral force against slip angle at the car's static loads (front and rear
//! tire), non-linear (Radt / Magic Formula, as the non-linear model uses it) beside linear.

use clap::Args;
use yawlab::model::NonlinearModel;
use yawlab::tire::TireModel;

use super::VehicleArgs;
use super::output::{print_table, write_csv};

/// Options of `tire`.
#[derive(Debug, Args)]
pub struct TireArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Largest slip angle, degrees (the curve runs from 0 to it).
    #[arg(long = "max-slip-deg", default_value_t = 15.0)]
    max_slip_deg: f64,
    /// Number of slip angles.
    #[arg(long, default_value_t = 16)]
    points: usize,
    /// Write CSV to FILE (`-` for stdout) instead of a table.
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
}

/// Runs `tire`.
pub fn run(args: &TireArgs) -> anyhow::Result<()> {
    if !(args.max_slip_deg.is_finite() && args.max_slip_deg > 0.0 && args.max_slip_deg < 90.0) {
        anyhow::bail!("--max-slip-deg {} is outside the allowed range (0, 90)", args.max_slip_deg);
    }
    if !(2..=1_000_000).contains(&args.points) {
        anyhow::bail!("--points {} is outside the allowed range 2..=1000000", args.points);
    }
    let params = args.vehicle.load()?;
    let model = NonlinearModel::new(&params)?;
    let (fz_f, fz_r) = (params.front_tire_load_n(0.0), params.rear_tire_load_n(0.0));
    let rows: Vec<Vec<f64>> = (0..args.points)
        .map(|i| {
            #[allow(clippy::cast_precision_loss)]
            let slip_deg = args.max_slip_deg * i as f64 / (args.points - 1) as f64;
            let a = slip_deg.to_radians();
            vec![
                slip_deg,
                model.front_tire().lateral_force_n(a, fz_f),
                params.front_cornering_stiffness_n_per_rad * a,
                model.rear_tire().lateral_force_n(a, fz_r),
                params.rear_cornering_stiffness_n_per_rad * a,
            ]
        })
        .collect();
    let headers = ["slip_deg", "fy_front_n", "fy_front_linear_n", "fy_rear_n", "fy_rear_linear_n"];
    if let Some(dest) = &args.csv {
        return write_csv(dest, &headers, &rows);
    }
    println!(
        "Lateral force of one tire (SAE sign: negative for positive slip); front load {fz_f:.0} N, rear {fz_r:.0} N"
    );
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            r.iter().enumerate().map(|(j, v)| if j == 0 { format!("{v:.2}") } else { format!("{v:.1}") }).collect()
        })
        .collect();
    print_table(&headers, &cells);
    Ok(())
}
