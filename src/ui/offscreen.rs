//! The visualiser rendered off-screen with no window or display: the same [`YawlabApp::app_ui`] the
//! window runs, into a texture on the headless (software) adapter, with the top-down view's resources
//! registered into a bare egui_wgpu renderer. Frame times are fixed (1/60 s apart) and the app's
//! simulation only moves when told, so the same app state gives the same picture (the side panel names
//! the adapter it was rendered on).
//!
//! Used by `yawlab screenshot` and the tests.

use crate::render::RenderError;
use crate::render::gpu::headless_device;
use crate::render::offscreen::{
    OFFSCREEN_FORMAT, OffscreenTarget, RgbaImage, egui_raw_input, egui_renderer, render_egui,
};
use crate::render::top_down::TopDownResources;

use super::YawlabApp;

/// Frames run before the picture is taken: the first uploads the font atlas and lets panels and plots
/// settle their sizes.
pub const SETTLE_FRAMES: usize = 3;

/// Renders `app` at `width` × `height` physical pixels and `pixels_per_point`, and returns the last of
/// [`SETTLE_FRAMES`] frames. Creates its own device.
///
/// # Errors
/// No adapter, a size the device cannot take, or a wgpu error while rendering.
pub fn render_app(
    app: &mut YawlabApp,
    width: u32,
    height: u32,
    pixels_per_point: f32,
) -> Result<RgbaImage, RenderError> {
    let (device, queue, info) = headless_device()?;
    log::info!("screenshot on {}", crate::render::gpu::describe_adapter(&info));
    app.set_adapter_info(&info);
    let target = OffscreenTarget::new(&device, width, height)?;
    let mut renderer = egui_renderer(&device);
    TopDownResources::register(&mut renderer, &device, OFFSCREEN_FORMAT);
    let ctx = egui::Context::default();
    let mut image = None;
    for frame in 0..SETTLE_FRAMES {
        #[allow(clippy::cast_precision_loss)]
        let time_s = frame as f64 / 60.0;
        let input = egui_raw_input(&device, &target, pixels_per_point, time_s);
        let output = ctx.run_ui(input, |ui| app.app_ui(ui));
        let clear = ctx.global_style().visuals.panel_fill.to_normalized_gamma_f32().map(f64::from);
        let clear = wgpu::Color { r: clear[0], g: clear[1], b: clear[2], a: clear[3] };
        image = Some(render_egui(&device, &queue, &mut renderer, &target, &ctx, output, clear)?);
    }
    image.ok_or(RenderError::Gpu { action: "rendering the visualiser off-screen", message: "no frame".to_owned() })
}
