//! `yawlab gui` and `yawlab screenshot` (feature `gui`).

use clap::Args;

/// Options of the visualiser.
#[derive(Debug, Default, Args)]
pub struct GuiArgs {}

/// Options of `screenshot`.
#[derive(Debug, Args)]
pub struct ScreenshotArgs {}

/// Opens the visualiser.
pub fn run(_args: &GuiArgs) -> anyhow::Result<()> {
    anyhow::bail!("the visualiser is being built; use the headless commands (yawlab --help)")
}

/// Renders a screenshot off-screen.
pub fn screenshot(_args: &ScreenshotArgs) -> anyhow::Result<()> {
    anyhow::bail!("the visualiser is being built")
}
