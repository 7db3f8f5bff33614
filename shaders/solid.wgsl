// Flat-coloured triangles in world metres: the one pipeline of the top-down view.
//
// Positions are metres relative to the camera centre (f32, so precision stays fine far from the
// origin); `clip_from_view` maps them to clip space. Colours arrive as sRGB, not premultiplied,
// and leave premultiplied, in the colour space of the target: sRGB bytes for an `*Unorm` target
// (what egui prefers), linear for an `*UnormSrgb` target. All the work is per vertex; the fragment
// stage only passes the interpolated colour through, which is what a CPU rasteriser wants.
// Stays within WebGL2: one uniform buffer, no storage buffers, no compute.

struct Uniforms {
    clip_from_view: mat4x4<f32>,
    // 1 if the target applies the sRGB transfer function itself (an `*Srgb` format), else 0.
    linear_output: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0)
var<uniform> uniforms: Uniforms;

struct VertexIn {
    @location(0) position_m: vec2<f32>,
    @location(1) colour: vec4<f32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) colour: vec4<f32>,
}

fn linear_from_srgb(srgb: vec3<f32>) -> vec3<f32> {
    let is_low = srgb <= vec3<f32>(0.04045);
    let low = srgb / 12.92;
    let high = pow((srgb + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(high, low, is_low);
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var rgb = in.colour.rgb;
    if uniforms.linear_output != 0u {
        rgb = linear_from_srgb(rgb);
    }
    var out: VertexOut;
    out.clip_position = uniforms.clip_from_view * vec4<f32>(in.position_m, 0.0, 1.0);
    out.colour = vec4<f32>(rgb * in.colour.a, in.colour.a);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.colour;
}
