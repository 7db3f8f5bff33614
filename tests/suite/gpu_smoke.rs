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
    let got = image.pixel(x, y).unwrap_or_else(|| panic!("{what}: ({x}, {y}) is outside the image"));
    let close = got.iter().zip(expected).all(|(&g, e)| g.abs_diff(e) <= 1);
    assert!(close, "{what}: pixel ({x}, {y}) is {got:?}, expected {expected:?}");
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
    let vertices: Vec<SolidVertex> =
        [0, 1, 2, 0, 2, 3].iter().map(|&i| SolidVertex { position_m: corners[i], colour: orange }).collect();
    let uniforms = SolidUniforms::new(glam::Mat4::IDENTITY, target.texture().format());
    batch.upload(&device, &queue, &uniforms, &vertices);

    let background = wgpu::Color { r: 0.2, g: 0.4, b: 0.6, a: 1.0 };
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
    for (x, y) in [(0, 0), (99, 0), (99, 59), (0, 59), (10, 30), (90, 30), (50, 5), (50, 55)] {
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
        ctx.run_ui(offscreen::egui_raw_input(&device, &target, 2.0, 0.0), |ui| {
            egui::CentralPanel::default().frame(egui::Frame::new().fill(fill)).show(ui, |ui| {
                ui.label("yawlab");
            });
        })
    };
    // Two frames, like a window's first two: the first uploads the font atlas.
    let first = run(&ctx);
    offscreen::render_egui(&device, &queue, &mut renderer, &target, &ctx, first, wgpu::Color::BLACK).unwrap();
    let output = run(&ctx);
    assert_eq!(output.pixels_per_point, 2.0);
    let image =
        offscreen::render_egui(&device, &queue, &mut renderer, &target, &ctx, output, wgpu::Color::BLACK).unwrap();

    // The panel's fill comes out as the same sRGB bytes, as in a window.
    assert_close(&image, 150, 100, [40, 160, 90, 255], "panel fill");
    // The label's text is drawn: some pixels near the top-left corner differ from the fill.
    let text_pixels = (0..40)
        .flat_map(|y| (0..100).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y).unwrap()[..3] != [40, 160, 90])
        .count();
    assert!(text_pixels > 20, "no text drawn ({text_pixels} pixels differ from the fill)");
}

// ---------------------------------------------------------------------------------------------
// The top-down view

use yawlab::render::top_down::{self, AxleArrows, Camera, CarDrawing, TopDownScene, Trail, world_to_screen_px};

fn car_at(x_m: f64, y_m: f64, psi_deg: f64, colour: [f32; 4]) -> CarDrawing {
    CarDrawing {
        x_m,
        y_m,
        psi_rad: psi_deg.to_radians(),
        steer_rad: 0.0,
        a_m: 1.2,
        b_m: 1.4,
        track_m: 1.5,
        // 0.85 m of overhang beyond each axle.
        body_length_m: 1.2 + 1.4 + 2.0 * 0.85,
        body_width_m: 1.75,
        colour,
        front: AxleArrows::default(),
        rear: AxleArrows::default(),
    }
}

fn rgba8(c: [f32; 4]) -> [u8; 4] {
    c.map(|v| (v * 255.0).round() as u8)
}

fn is_colour(pixel: [u8; 4], colour: [u8; 4]) -> bool {
    pixel.iter().zip(colour).all(|(&p, c)| p.abs_diff(c) <= 2)
}

fn full_viewport(image: &RgbaImage) -> egui::Rect {
    egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(image.width as f32, image.height as f32))
}

/// Pixels from `start` along the screen direction `dir` (unit, y down) until the ground shows.
fn reach_px(image: &RgbaImage, start: egui::Pos2, dir: egui::Vec2) -> f32 {
    let ground = rgba8(top_down::palette::GROUND);
    let mut t = 0.0;
    loop {
        let p = start + dir * t;
        let Some(pixel) = image.pixel(p.x as u32, p.y as u32) else {
            return t;
        };
        if is_colour(pixel, ground) || t > 1000.0 {
            return t;
        }
        t += 0.25;
    }
}

fn save(image: &RgbaImage, name: &str) {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    if let Err(e) = image.write_png(&path) {
        panic!("{e}");
    }
    println!("wrote {}", path.display());
}

#[test]
fn top_down_car_is_where_the_camera_says_and_turns_right() {
    let Some((device, queue)) = device_or_skip("top_down_car_is_where_the_camera_says_and_turns_right") else {
        return;
    };
    // Far from the origin, to show that f64 positions survive the trip to f32.
    let centre = [12_000.0, -7_500.0];
    let colour = top_down::LINEAR_MODEL_COLOUR;
    let car = car_at(centre[0] + 1.0, centre[1] - 2.0, 30.0, colour);
    let scene = TopDownScene {
        camera: Camera { center_m: centre, metres_per_px: 0.02 },
        cars: vec![car],
        ..Default::default()
    };
    let image = top_down::render_scene_offscreen(&device, &queue, &scene, 400, 300).unwrap();
    save(&image, "top_down_one_car.png");
    let viewport = full_viewport(&image);
    let m_per_px = scene.camera.metres_per_px as f32;

    // The centre of gravity shows the body colour, where world_to_screen_px puts it.
    let cg = world_to_screen_px(&scene.camera, viewport, [car.x_m, car.y_m]);
    assert_eq!(cg, egui::pos2(100.0, 100.0), "car 2 m left, 1 m up of centre at 50 px/m");
    let body = rgba8(colour);
    let pixel = image.pixel(cg.x as u32, cg.y as u32).unwrap();
    assert!(is_colour(pixel, body), "CG pixel {pixel:?}, expected body {body:?}");

    // psi = +30 deg: the nose is up and to the RIGHT of the centre on screen (y grows downward).
    let (s, c) = 30f32.to_radians().sin_cos();
    let nose_dir = egui::vec2(s, -c);
    let tail_dir = -nose_dir;
    let mirrored_dir = egui::vec2(-s, -c);
    let nose_m = reach_px(&image, cg, nose_dir) * m_per_px;
    let tail_m = reach_px(&image, cg, tail_dir) * m_per_px;
    let mirrored_m = reach_px(&image, cg, mirrored_dir) * m_per_px;
    let expected_nose = (car.a_m + 0.85) as f32;
    let expected_tail = (car.b_m + 0.85) as f32;
    println!("reach: nose {nose_m:.2} m, tail {tail_m:.2} m, mirrored {mirrored_m:.2} m");
    assert!((nose_m - expected_nose).abs() < 0.06, "nose reach {nose_m} m, expected {expected_nose}");
    assert!((tail_m - expected_tail).abs() < 0.06, "tail reach {tail_m} m, expected {expected_tail}");
    assert!(mirrored_m < 0.7 * nose_m, "up-left reach {mirrored_m} m should be much shorter than the nose's");

    // Nothing but ground far from the car.
    let ground = rgba8(top_down::palette::GROUND);
    for (x, y) in [(5, 5), (395, 295), (300, 150)] {
        assert!(is_colour(image.pixel(x, y).unwrap(), ground), "({x}, {y}) is not ground");
    }
}

/// A right-hand circle from the origin, heading north: centre (0, radius).
fn right_arc(radius_m: f64, to_angle_rad: f64, n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|i| {
            let theta = to_angle_rad * i as f64 / n as f64;
            [radius_m * theta.sin(), radius_m * (1.0 - theta.cos())]
        })
        .collect()
}

#[test]
fn top_down_trail_pixels_follow_its_points() {
    let Some((device, queue)) = device_or_skip("top_down_trail_pixels_follow_its_points") else {
        return;
    };
    let colour = [0.55, 0.10, 0.60, 1.0];
    let points = right_arc(20.0, 1.2, 240);
    let scene = TopDownScene {
        camera: Camera { center_m: [10.0, 8.0], metres_per_px: 0.1 },
        trails: vec![Trail { points_m: points.clone(), colour }],
        ..Default::default()
    };
    let image = top_down::render_scene_offscreen(&device, &queue, &scene, 320, 320).unwrap();
    save(&image, "top_down_trail.png");
    let viewport = full_viewport(&image);
    let trail = rgba8(colour);

    // Every trail point is drawn...
    let screen: Vec<egui::Pos2> = points.iter().map(|&p| world_to_screen_px(&scene.camera, viewport, p)).collect();
    for p in &screen {
        let pixel = image.pixel(p.x as u32, p.y as u32).unwrap();
        assert!(is_colour(pixel, trail), "trail point at {p:?} shows {pixel:?}");
    }
    // ... and every trail-coloured pixel lies within the line's half width of the polyline.
    let distance_to_polyline = |q: egui::Pos2| {
        screen
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let ab = b - a;
                let t = ((q - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
                (a + ab * t).distance(q)
            })
            .fold(f32::INFINITY, f32::min)
    };
    let mut count = 0;
    for y in 0..image.height {
        for x in 0..image.width {
            if is_colour(image.pixel(x, y).unwrap(), trail) {
                count += 1;
                let centre = egui::pos2(x as f32 + 0.5, y as f32 + 0.5);
                let d = distance_to_polyline(centre);
                assert!(d < 2.5, "trail pixel ({x}, {y}) is {d:.2} px from the path");
            }
        }
    }
    let length_px = 20.0 * 1.2 / 0.1;
    println!("{count} trail pixels for a {length_px} px long path");
    assert!(count as f64 > 2.0 * length_px, "trail too thin: {count} pixels");
}

/// A steady right turn, as the UI would show it: the linear car (blue) on a 30 m circle, the
/// non-linear one (orange) understeering onto 40 m, both 40 m along their arcs from the origin
/// (heading north), with trails, cones along the lane, and axle arrows.
fn right_turn_scene() -> TopDownScene {
    let lane = |radius_m: f64, theta: f64| [radius_m * theta.sin(), radius_m * (1.0 - theta.cos())];
    let car_on_arc = |radius_m: f64, colour, steer_deg: f64, alpha_f_deg: f64, alpha_r_deg: f64| {
        let theta = 40.0 / radius_m;
        let [x_m, y_m] = lane(radius_m, theta);
        let speed_mps = 15.0;
        let lateral_accel = speed_mps * speed_mps / radius_m;
        let (mass_kg, a_m, b_m) = (1500.0, 1.2, 1.4);
        CarDrawing {
            x_m,
            y_m,
            psi_rad: theta,
            steer_rad: steer_deg.to_radians(),
            a_m,
            b_m,
            track_m: 1.5,
            body_length_m: a_m + b_m + 1.7,
            body_width_m: 1.75,
            colour,
            front: AxleArrows {
                slip_angle_rad: alpha_f_deg.to_radians(),
                speed_mps,
                lateral_force_n: mass_kg * lateral_accel * b_m / (a_m + b_m),
            },
            rear: AxleArrows {
                slip_angle_rad: alpha_r_deg.to_radians(),
                speed_mps,
                lateral_force_n: mass_kg * lateral_accel * a_m / (a_m + b_m),
            },
        }
    };
    let trail = |radius_m: f64, colour: [f32; 4]| {
        let theta_end = 40.0 / radius_m;
        let mut points: Vec<[f64; 2]> = (0..=40).map(|i| [-20.0 + 0.5 * f64::from(i), 0.0]).collect();
        points.extend((1..=200).map(|i| lane(radius_m, theta_end * f64::from(i) / 200.0)));
        Trail { points_m: points, colour: [colour[0], colour[1], colour[2], 0.85] }
    };
    let cone = |[x_m, y_m]: [f64; 2]| top_down::ConeDrawing {
        x_m,
        y_m,
        radius_m: 0.18,
        struck: false,
        fallen_heading_rad: 0.0,
    };
    let mut cones = Vec::new();
    for i in 0..=16 {
        let theta = 0.1 * f64::from(i);
        cones.push(cone(lane(27.0, theta)));
        cones.push(cone(lane(33.0, theta)));
    }
    TopDownScene {
        camera: Camera { center_m: [25.0, 13.0], metres_per_px: 0.05 },
        cars: vec![
            car_on_arc(40.0, top_down::NONLINEAR_MODEL_COLOUR, 7.1, -8.0, -4.5),
            car_on_arc(30.0, top_down::LINEAR_MODEL_COLOUR, 6.0, -4.0, -3.0),
        ],
        trails: vec![trail(40.0, top_down::NONLINEAR_MODEL_COLOUR), trail(30.0, top_down::LINEAR_MODEL_COLOUR)],
        cones,
        paths: Vec::new(),
        markers: Vec::new(),
        grid: true,
        axle_arrows: true,
        arrows: top_down::ArrowScales { force_n_per_m: 2500.0, speed_mps_per_m: 5.0 },
    }
}

/// Runs one egui frame that shows `scene` in a central panel with a scale bar, as the app would.
fn egui_frame_with_view(
    device: &wgpu::Device,
    ctx: &egui::Context,
    target: &OffscreenTarget,
    pixels_per_point: f32,
    scene: &TopDownScene,
    view_rect: &mut egui::Rect,
) -> egui::FullOutput {
    use yawlab::render::offscreen;
    let input = offscreen::egui_raw_input(device, target, pixels_per_point, 0.0);
    ctx.run_ui(input, |ui| {
        egui::CentralPanel::default().show(ui, |ui| {
            let (rect, _) = ui.allocate_exact_size(ui.available_size(), egui::Sense::drag());
            *view_rect = rect;
            let painter = ui.painter_at(rect);
            painter.add(top_down::top_down_callback(ui.scope_id().with("top-down"), rect, scene.clone()));
            let bar = scene.camera.scale_bar(120.0);
            let left = rect.left_bottom() + egui::vec2(16.0, -16.0);
            let ink = egui::Color32::from_gray(30);
            painter.line_segment([left, left + egui::vec2(bar.length_px, 0.0)], (2.0, ink));
            for x in [0.0, bar.length_px] {
                let tick = left + egui::vec2(x, 0.0);
                painter.line_segment([tick, tick - egui::vec2(0.0, 6.0)], (2.0, ink));
            }
            painter.text(
                left - egui::vec2(0.0, 8.0),
                egui::Align2::LEFT_BOTTOM,
                bar.label,
                egui::FontId::proportional(14.0),
                ink,
            );
        });
    })
}

#[test]
fn top_down_view_draws_through_egui_paint_callback() {
    use yawlab::render::offscreen::{self, OFFSCREEN_FORMAT};
    let Some((device, queue)) = device_or_skip("top_down_view_draws_through_egui_paint_callback") else {
        return;
    };
    let overview = right_turn_scene();
    // At 2 points per pixel, a close-up of the blue car.
    let mut close_up = overview.clone();
    let blue = close_up.cars[1];
    close_up.camera = Camera { center_m: [blue.x_m, blue.y_m], metres_per_px: 0.03 };
    // Points of bare ground (between grid lines, away from cars and cones) in each view.
    let bare_close_up = [blue.x_m.floor() - 1.25, blue.y_m.floor() - 2.25];
    for (scene, pixels_per_point, size, name, bare) in [
        (&overview, 1.0, [800, 560], "top_down_right_turn.png", [30.5, -3.5]),
        (&close_up, 2.0, [640, 480], "top_down_right_turn_2x.png", bare_close_up),
    ] {
        let target = OffscreenTarget::new(&device, size[0], size[1]).unwrap();
        let mut renderer = offscreen::egui_renderer(&device);
        top_down::TopDownResources::register(&mut renderer, &device, OFFSCREEN_FORMAT);
        let ctx = egui::Context::default();
        let mut rect = egui::Rect::NOTHING;
        let mut image = None;
        for _ in 0..2 {
            let output = egui_frame_with_view(&device, &ctx, &target, pixels_per_point, scene, &mut rect);
            image = Some(
                offscreen::render_egui(&device, &queue, &mut renderer, &target, &ctx, output, wgpu::Color::BLACK)
                    .unwrap(),
            );
        }
        let image = image.unwrap();
        save(&image, name);

        // Each car's body colour is at world_to_screen_px of its CG (in points, times the scale).
        for car in &scene.cars {
            let cg_points = world_to_screen_px(&scene.camera, rect, [car.x_m, car.y_m]);
            if !rect.shrink(20.0).contains(cg_points) {
                continue;
            }
            let cg = cg_points * pixels_per_point;
            // Sample 0.45 m to the car's right of the CG, clear of the arrows along its axis.
            let right = egui::vec2(car.psi_rad.cos() as f32, car.psi_rad.sin() as f32);
            let behind = cg + right * (0.45 / scene.camera.metres_per_px as f32 * pixels_per_point);
            let pixel = image.pixel(behind.x as u32, behind.y as u32).unwrap();
            assert!(
                is_colour(pixel, rgba8(car.colour)),
                "{name}: car at {behind:?} shows {pixel:?}, expected {:?}",
                rgba8(car.colour)
            );
        }
        // Outside the view, egui's panel; inside but away from everything, the ground.
        let ground = rgba8(top_down::palette::GROUND);
        let far = world_to_screen_px(&scene.camera, rect, bare) * pixels_per_point;
        let pixel = image.pixel(far.x as u32, far.y as u32).unwrap();
        assert!(is_colour(pixel, ground), "{name}: ground at {far:?} shows {pixel:?}");
    }
}
