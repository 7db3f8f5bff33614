//! Output for people (aligned tables) and for programs (CSV with a header, JSON).

use std::io::Write;

use anyhow::Context;

/// Prints an aligned table: a header row, then rows, columns right-aligned.
pub fn print_table(headers: &[&str], rows: &[Vec<String>]) {
    let mut widths: Vec<usize> = headers.iter().map(|h| h.chars().count()).collect();
    for row in rows {
        for (w, cell) in widths.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let line = |cells: &mut dyn Iterator<Item = &str>| {
        let parts: Vec<String> = cells.zip(&widths).map(|(c, &w)| format!("{c:>w$}")).collect();
        parts.join("  ")
    };
    println!("{}", line(&mut headers.iter().copied()));
    for row in rows {
        println!("{}", line(&mut row.iter().map(String::as_str)));
    }
}

/// Writes CSV to `dest` (`-` for stdout): a header line, then one line per row, numbers in full
/// (shortest round-trip) precision.
pub fn write_csv(dest: &str, headers: &[&str], rows: &[Vec<f64>]) -> anyhow::Result<()> {
    let cells: Vec<Vec<String>> = rows.iter().map(|r| r.iter().map(f64::to_string).collect()).collect();
    write_csv_cells(dest, headers, &cells)
}

/// Writes CSV of ready-made cells (an empty cell for a value that does not exist).
pub fn write_csv_cells(dest: &str, headers: &[&str], rows: &[Vec<String>]) -> anyhow::Result<()> {
    let mut text = headers.join(",");
    text.push('\n');
    for row in rows {
        text.push_str(&row.join(","));
        text.push('\n');
    }
    if dest == "-" {
        std::io::stdout().lock().write_all(text.as_bytes()).context("cannot write to stdout")?;
    } else {
        std::fs::write(dest, text).with_context(|| format!("cannot write {dest}"))?;
    }
    Ok(())
}

/// Prints a JSON value, pretty.
pub fn print_json(value: &serde_json::Value) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value).context("cannot format JSON")?;
    println!("{text}");
    Ok(())
}

/// A number for a table: `—` when absent, else with `digits` significant-looking decimals.
pub fn cell(value: Option<f64>, decimals: usize) -> String {
    value.map_or_else(|| "—".to_owned(), |v| format!("{v:.decimals$}"))
}
