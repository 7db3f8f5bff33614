//! What the UI tests share: the window size, the GPU check, a kittest harness running the app's whole frame
//! on wgpu (lavapipe here), and an app run deterministically to a time.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use egui_kittest::{Harness, SnapshotOptions};
use yawlab::render::gpu;
use yawlab::render::top_down::TopDownResources;
use yawlab::ui::{Settings, YawlabApp};

pub const SIZE: [f32; 2] = [1280.0, 800.0];

/// Per-pixel colour tolerance (egui_kittest's weighted YIQ distance; its default) and how many pixels of
/// the 1 024 000 may exceed it: a few edge pixels, for a different Mesa rasteriser version.
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(0.6).max_failed_pixels(64)
}

/// False (after saying so loudly) when the user opted out of GPU tests; a missing adapter fails.
pub fn gpu_or_skip(test: &str) -> bool {
    if std::env::var("YAWLAB_SKIP_GPU_TESTS").is_ok_and(|v| v == "1") {
        eprintln!(
            "\n!!!!!!!! SKIPPED GPU TEST `{test}`: YAWLAB_SKIP_GPU_TESTS=1 is set. Nothing was rendered. !!!!!!!!\n"
        );
        return false;
    }
    if let Err(e) = gpu::headless_device() {
        panic!(
            "{test}: {e}\n(no GPU adapter: install `{}`, or set YAWLAB_SKIP_GPU_TESTS=1 to skip GPU tests)",
            gpu::SOFTWARE_DRIVER_PACKAGE
        );
    }
    true
}

/// A kittest harness running the app's whole frame on wgpu, with the top-down view's resources.
pub fn harness(app: YawlabApp) -> Harness<'static, YawlabApp> {
    let render_state = egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    TopDownResources::register_with_eframe(&render_state);
    Harness::builder()
        .with_size(SIZE)
        .with_pixels_per_point(1.0)
        .with_options(snapshot_options())
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(render_state))
        .build_ui_state(
            |ui, app: &mut YawlabApp| {
                // What eframe's clear colour does in the window: the harness clears to transparent.
                let fill = ui.visuals().panel_fill;
                ui.painter().rect_filled(ui.max_rect(), 0.0, fill);
                app.app_ui(ui);
            },
            app,
        )
}

pub fn app_at(settings: Settings, t_s: f64) -> YawlabApp {
    let mut app = YawlabApp::deterministic(settings).unwrap();
    app.run_to(t_s);
    app
}
