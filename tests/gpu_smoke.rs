//! GPU smoke tests: a real wgpu device on the software adapter (Mesa lavapipe or llvmpipe), no
//! window and no display; draw, read the pixels back, assert what they must show.
//!
//! No adapter is a failure that names the package to install. Only `YAWLAB_SKIP_GPU_TESTS=1`
//! skips these tests, and it says so loudly.
#![cfg(feature = "gui")]

use yawlab::render::gpu;
use yawlab::render::offscreen::{OffscreenTarget, RgbaImage};
use yawlab::render::solid::{SolidBatch, SolidPipeline, SolidUniforms, SolidVertex};

/// The device for a test, or `None` when the user explicitly opted out.
fn device_or_skip(test: &str) -> Option<(wgpu::Device, wgpu::Queue)> {
    if std::env::var("YAWLAB_SKIP_GPU_TESTS").is_ok_and(|v| v == "1") {
        eprintln!(
            "\n!!!!!!!! SKIPPED GPU TEST `{test}`: YAWLAB_SKIP_GPU_TESTS=1 is set. Nothing was rendered. !!!!!!!!\n"
        );
        return None;
    }
    match gpu::headless_device() {
        Ok((device, queue, info)) => {
            println!("{test}: wgpu adapter {}", gpu::describe_adapter(&info));
            Some((device, queue))
        }
        Err(e) => panic!(
            "{test}: {e}\n(no GPU adapter: install `{}`, or set YAWLAB_SKIP_GPU_TESTS=1 to skip GPU tests)",
            gpu::SOFTWARE_DRIVER_PACKAGE
        ),
    }
}

fn assert_close(image: &RgbaImage, x: u32, y: u32, expected: [u8; 4], what: &str) {
    let got = image
        .pixel(x, y)
        .unwrap_or_else(|| panic!("{what}: ({x}, {y}) is outside the image"));
    let close = got.iter().zip(expected).all(|(&g, e)| g.abs_diff(e) <= 1);
    assert!(
        close,
        "{what}: pixel ({x}, {y}) is {got:?}, expected {expected:?}"
    );
}

#[test]
fn quad_of_known_colour_reads_back() {
    let Some((device, queue)) = device_or_skip("quad_of_known_colour_reads_back") else {
        return;
    };
    // 100 px wide: the read-back rows are padded from 400 to 512 bytes, which must be undone.
    let (width, height) = (100, 60);
    let target = OffscreenTarget::new(&device, width, height).unwrap();
    let pipeline = SolidPipeline::new(&device, target.texture().format());
    let mut batch = SolidBatch::new(&device, &pipeline);

    // A quad over the middle half of the target, in clip space (identity transform).
    let orange = [255, 128, 0, 255];
    let corners = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]];
    let vertices: Vec<SolidVertex> = [0, 1, 2, 0, 2, 3]
        .iter()
        .map(|&i| SolidVertex {
            position_m: corners[i],
            colour: orange,
        })
        .collect();
    let uniforms = SolidUniforms::new(glam::Mat4::IDENTITY, target.texture().format());
    batch.upload(&device, &queue, &uniforms, &vertices);

    let background = wgpu::Color {
        r: 0.2,
        g: 0.4,
        b: 0.6,
        a: 1.0,
    };
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("smoke"),
            color_attachments: &[Some(target.clearing_attachment(background))],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        batch.draw(&mut pass, &pipeline);
    }
    queue.submit([encoder.finish()]);
    let image = target.read_rgba(&device, &queue).unwrap();

    assert_eq!((image.width, image.height), (width, height));
    assert_eq!(image.pixels.len(), (width * height * 4) as usize);
    let bg = [51, 102, 153, 255];
    // Inside: the quad covers x in [25, 75), y in [15, 45).
    for (x, y) in [(50, 30), (26, 16), (73, 43)] {
        assert_close(&image, x, y, orange, "inside the quad");
    }
    // Outside, including the last column, which sits right before the row padding.
    for (x, y) in [
        (0, 0),
        (99, 0),
        (99, 59),
        (0, 59),
        (10, 30),
        (90, 30),
        (50, 5),
        (50, 55),
    ] {
        assert_close(&image, x, y, bg, "background");
    }
}

#[test]
fn egui_frame_renders_offscreen() {
    use yawlab::render::offscreen;
    let Some((device, queue)) = device_or_skip("egui_frame_renders_offscreen") else {
        return;
    };
    let target = OffscreenTarget::new(&device, 200, 120).unwrap();
    let mut renderer = offscreen::egui_renderer(&device);
    let ctx = egui::Context::default();
    let fill = egui::Color32::from_rgb(40, 160, 90);
    let run = |ctx: &egui::Context| {
        ctx.run_ui(
            offscreen::egui_raw_input(&device, &target, 2.0, 0.0),
            |ui| {
                egui::CentralPanel::default()
                    .frame(egui::Frame::new().fill(fill))
                    .show(ui, |ui| {
                        ui.label("yawlab");
                    });
            },
        )
    };
    // Two frames, like a window's first two: the first uploads the font atlas.
    let first = run(&ctx);
    offscreen::render_egui(
        &device,
        &queue,
        &mut renderer,
        &target,
        &ctx,
        first,
        wgpu::Color::BLACK,
    )
    .unwrap();
    let output = run(&ctx);
    assert_eq!(output.pixels_per_point, 2.0);
    let image = offscreen::render_egui(
        &device,
        &queue,
        &mut renderer,
        &target,
        &ctx,
        output,
        wgpu::Color::BLACK,
    )
    .unwrap();

    // The panel's fill comes out as the same sRGB bytes, as in a window.
    assert_close(&image, 150, 100, [40, 160, 90, 255], "panel fill");
    // The label's text is drawn: some pixels near the top-left corner differ from the fill.
    let text_pixels = (0..40)
        .flat_map(|y| (0..100).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y).unwrap()[..3] != [40, 160, 90])
        .count();
    assert!(
        text_pixels > 20,
        "no text drawn ({text_pixels} pixels differ from the fill)"
    );
}
