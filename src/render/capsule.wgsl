// The GPU renderer's one shader: instanced anti-aliased capsules (circles are
// zero-length capsules, square-ended lines use a box distance instead), and
// plain coloured triangles for polygon fills. Positions are world metres;
// colours arrive sRGB-encoded, as tiny-skia blends them.

struct View {
    center: vec2<f32>,
    // Half the target's size in pixels.
    half_px: vec2<f32>,
    // Pixels per metre.
    scale: f32,
    // 1 when the target is an sRGB format, which would encode the colours
    // a second time: they are decoded first to come out as tiny-skia's.
    srgb: f32,
    pad: vec2<f32>,
};

@group(0) @binding(0) var<uniform> view: View;

fn clip(p: vec2<f32>) -> vec4<f32> {
    return vec4<f32>((p - view.center) * view.scale / view.half_px, 0.0, 1.0);
}

fn target_color(c: vec4<f32>) -> vec4<f32> {
    if view.srgb > 0.5 {
        return vec4<f32>(pow(c.rgb, vec3<f32>(2.2)), c.a);
    }
    return c;
}

struct CapsuleOut {
    @builtin(position) position: vec4<f32>,
    // The fragment in the capsule's frame: x along the segment from its
    // middle, y across it (metres).
    @location(0) local: vec2<f32>,
    // half length, radius, outline width, 1 for square ends.
    @location(1) @interpolate(flat) shape: vec4<f32>,
    @location(2) @interpolate(flat) fill: vec4<f32>,
    @location(3) @interpolate(flat) edge: vec4<f32>,
};

@vertex
fn capsule_vs(
    @builtin(vertex_index) corner: u32,
    @location(0) a: vec2<f32>,
    @location(1) b: vec2<f32>,
    // radius, outline width, square ends (0 or 1).
    @location(2) params: vec3<f32>,
    @location(3) fill: vec4<f32>,
    @location(4) edge: vec4<f32>,
) -> CapsuleOut {
    let d = b - a;
    let len = length(d);
    var dir = vec2<f32>(1.0, 0.0);
    if len > 1e-6 {
        dir = d / len;
    }
    let half_len = 0.5 * len;
    // Room for the outline plus a pixel and a half of anti-aliasing.
    let extent = params.x + params.y + 1.5 / view.scale;
    let sign = vec2<f32>(f32(corner & 1u) * 2.0 - 1.0, f32((corner >> 1u) & 1u) * 2.0 - 1.0);
    let local = sign * vec2<f32>(half_len + extent, extent);
    let world = 0.5 * (a + b) + dir * local.x + vec2<f32>(-dir.y, dir.x) * local.y;
    var out: CapsuleOut;
    out.position = clip(world);
    out.local = local;
    out.shape = vec4<f32>(half_len, params.x, params.y, params.z);
    out.fill = fill;
    out.edge = edge;
    return out;
}

@fragment
fn capsule_fs(in: CapsuleOut) -> @location(0) vec4<f32> {
    let half_len = in.shape.x;
    let radius = in.shape.y;
    var dist: f32;
    if in.shape.w > 0.5 {
        let q = abs(in.local) - vec2<f32>(half_len, radius);
        dist = length(max(q, vec2<f32>(0.0))) + min(max(q.x, q.y), 0.0);
    } else {
        dist = length(vec2<f32>(max(abs(in.local.x) - half_len, 0.0), in.local.y)) - radius;
    }
    let inside = clamp(0.5 - dist * view.scale, 0.0, 1.0);
    let covered = clamp(0.5 - (dist - in.shape.z) * view.scale, 0.0, 1.0);
    let c = mix(in.edge, in.fill, inside);
    return target_color(vec4<f32>(c.rgb, c.a * covered));
}

struct FillOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn fill_vs(@location(0) p: vec2<f32>, @location(1) color: vec4<f32>) -> FillOut {
    var out: FillOut;
    out.position = clip(p);
    out.color = color;
    return out;
}

@fragment
fn fill_fs(in: FillOut) -> @location(0) vec4<f32> {
    return target_color(in.color);
}
