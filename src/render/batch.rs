//! A `Scene` as the GPU rasterisers draw it (`gpu.rs` through wgpu,
//! `webgl.rs` through the browser's WebGL2), both with `capsule.wgsl`:
//! capsules, circles and lines become instances of one signed-distance
//! quad; polygons become triangles, their outlines capsules along the edges.
//! Items keep painter's order: each run of one kind is one draw call.

use crate::math::Vec2;
use crate::render::scene::{Color, Item, Primitive, Scene, OUTLINE_WIDTH};
use bytemuck::{Pod, Zeroable};
use std::ops::Range;

/// One capsule quad: vertex buffer slot 0, stepped per instance.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub(crate) struct Instance {
    pub a: [f32; 2],
    pub b: [f32; 2],
    /// radius, outline width, square ends (0 or 1)
    pub params: [f32; 3],
    pub fill: [u8; 4],
    pub edge: [u8; 4],
}

/// A filled triangle's vertex: vertex buffer slot 0, stepped per vertex.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub(crate) struct Vertex {
    pub p: [f32; 2],
    pub color: [u8; 4],
}

/// The one uniform block both pipelines read (std140: 32 bytes).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub(crate) struct ViewUniform {
    center: [f32; 2],
    half_px: [f32; 2],
    scale: f32,
    srgb: f32,
    pad: [f32; 2],
}

impl ViewUniform {
    /// The camera of `scene` on a `width` × `height` target (`srgb`: its
    /// colours are converted to linear).
    pub fn of(scene: &Scene, width: u32, height: u32, srgb: bool) -> ViewUniform {
        ViewUniform {
            center: scene.camera.center.into(),
            half_px: [0.5 * width as f32, 0.5 * height as f32],
            scale: scene.camera.scale(width, height),
            srgb: srgb as u32 as f32,
            pad: [0.0; 2],
        }
    }
}

/// A run of items of one kind: instances of the capsule quad, or vertices
/// of filled triangles.
pub(crate) enum Batch {
    Capsules(Range<u32>),
    Triangles(Range<u32>),
}

/// A scene as the GPU draws it: what to upload, and the draw calls.
#[derive(Default)]
pub(crate) struct Geometry {
    pub instances: Vec<Instance>,
    pub vertices: Vec<Vertex>,
    pub batches: Vec<Batch>,
}

impl Geometry {
    pub fn of(scene: &Scene, width: u32, height: u32) -> Geometry {
        let mut g = Geometry::default();
        for item in scene.items.iter().chain(&scene.hud_items(width, height)) {
            g.push(item);
        }
        g
    }

    fn capsule(&mut self, a: Vec2, b: Vec2, radius: f32, square: bool, fill: Color, outline: Option<Color>) {
        let start = self.instances.len() as u32;
        self.instances.push(Instance {
            a: a.into(),
            b: b.into(),
            params: [radius, if outline.is_some() { OUTLINE_WIDTH } else { 0.0 }, square as u32 as f32],
            fill: rgba(fill),
            edge: rgba(outline.unwrap_or(fill)),
        });
        match self.batches.last_mut() {
            Some(Batch::Capsules(r)) => r.end = start + 1,
            _ => self.batches.push(Batch::Capsules(start..start + 1)),
        }
    }

    fn push(&mut self, item: &Item) {
        match &item.primitive {
            Primitive::Capsule { a, b, radius } => self.capsule(*a, *b, *radius, false, item.fill, item.outline),
            Primitive::Circle { center, radius } => {
                self.capsule(*center, *center, *radius, false, item.fill, item.outline)
            }
            Primitive::Line { a, b, width } => self.capsule(*a, *b, 0.5 * width, true, item.fill, item.outline),
            Primitive::Polygon { points } => {
                let start = self.vertices.len() as u32;
                let color = rgba(item.fill);
                for t in triangulate(points) {
                    self.vertices.extend(t.iter().map(|&i| Vertex { p: points[i].into(), color }));
                }
                let end = self.vertices.len() as u32;
                if end > start {
                    match self.batches.last_mut() {
                        Some(Batch::Triangles(r)) => r.end = end,
                        _ => self.batches.push(Batch::Triangles(start..end)),
                    }
                }
                // As tiny-skia strokes it: centred on the edge, round joins.
                if let Some(c) = item.outline {
                    for (i, &p) in points.iter().enumerate() {
                        self.capsule(p, points[(i + 1) % points.len()], OUTLINE_WIDTH, false, c, None);
                    }
                }
            }
        }
    }
}

fn rgba(c: Color) -> [u8; 4] {
    [c.r, c.g, c.b, c.a]
}

/// Ear clipping: triangles (as point indices) covering a simple polygon of
/// either winding. Degenerate or non-finite input gives fewer or none.
fn triangulate(points: &[Vec2]) -> Vec<[usize; 3]> {
    let area2: f32 = (0..points.len()).map(|i| points[i].perp_dot(points[(i + 1) % points.len()])).sum();
    let winding = if area2 < 0.0 { -1.0 } else { 1.0 };
    let mut left: Vec<usize> = (0..points.len()).collect();
    let mut out = Vec::with_capacity(points.len().saturating_sub(2));
    let mut misses = 0;
    let mut i = 0;
    while left.len() > 2 && misses < left.len() {
        let n = left.len();
        let (ia, ib, ic) = (left[(i + n - 1) % n], left[i % n], left[(i + 1) % n]);
        let (a, b, c) = (points[ia], points[ib], points[ic]);
        let convex = winding * (b - a).perp_dot(c - b) > 0.0;
        let inside = |p: Vec2| {
            let s = |u: Vec2, v: Vec2| winding * (v - u).perp_dot(p - u) >= 0.0;
            s(a, b) && s(b, c) && s(c, a)
        };
        let ear = convex && !left.iter().any(|&j| j != ia && j != ib && j != ic && inside(points[j]));
        if ear {
            out.push([ia, ib, ic]);
            left.remove(i % n);
            misses = 0;
        } else {
            i += 1;
            misses += 1;
        }
        if !left.is_empty() {
            i %= left.len();
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ear_clipping_covers_a_concave_polygon_in_either_winding() {
        // An L: area 3.
        let l = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)].map(|(x, y)| Vec2::new(x, y));
        for points in [l.to_vec(), l.iter().rev().copied().collect()] {
            let tris = triangulate(&points);
            assert_eq!(tris.len(), 4);
            let area: f32 = tris
                .iter()
                .map(|t| 0.5 * (points[t[1]] - points[t[0]]).perp_dot(points[t[2]] - points[t[0]]).abs())
                .sum();
            assert!((area - 3.0).abs() < 1e-5, "{area}");
        }
    }
}
