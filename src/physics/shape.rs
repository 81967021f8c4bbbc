//! Collision shapes and their mass properties.

use crate::math::{Transform, Vec2, PI};

/// A convex shape in its body's frame, centred on the body's origin (which
/// is also its centre of mass).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A disc.
    Circle {
        /// The radius, m.
        radius: f32,
    },
    /// The segment from (-half_length, 0) to (half_length, 0), swept by `radius`.
    Capsule {
        /// Half the segment's length, m.
        half_length: f32,
        /// The radius, m.
        radius: f32,
    },
    /// A rectangle, axis-aligned in the body's frame.
    Box {
        /// Half its width (x) and height (y), m.
        half_extents: Vec2,
    },
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The lower-left corner, m.
    pub min: Vec2,
    /// The upper-right corner, m.
    pub max: Vec2,
}

impl Aabb {
    /// Whether the two boxes overlap or touch.
    #[inline]
    pub fn overlaps(&self, other: &Aabb) -> bool {
        self.min.x <= other.max.x && other.min.x <= self.max.x && self.min.y <= other.max.y && other.min.y <= self.max.y
    }

    /// The box enlarged by `margin` (m) on every side.
    pub fn grow(self, margin: f32) -> Aabb {
        Aabb { min: self.min - Vec2::splat(margin), max: self.max + Vec2::splat(margin) }
    }
}

impl Shape {
    /// The shape's area, m².
    pub fn area(&self) -> f32 {
        match *self {
            Shape::Circle { radius } => PI * radius * radius,
            Shape::Capsule { half_length, radius } => 4.0 * half_length * radius + PI * radius * radius,
            Shape::Box { half_extents } => 4.0 * half_extents.x * half_extents.y,
        }
    }

    /// Moment of inertia about the centre per kilogram, m², for uniform density.
    pub fn unit_inertia(&self) -> f32 {
        match *self {
            Shape::Circle { radius } => 0.5 * radius * radius,
            Shape::Capsule { half_length, radius } => {
                // Box2D's b2ComputeCapsuleMass: a rectangle plus two half discs
                // whose centroids sit 4r/3π beyond the segment's ends.
                let length = 2.0 * half_length;
                let rect_area = length * 2.0 * radius;
                let circle_area = PI * radius * radius;
                let area = rect_area + circle_area;
                let rect_share = rect_area / area;
                let circle_share = circle_area / area;
                let rect = rect_share * (length * length + 4.0 * radius * radius) / 12.0;
                let lc = 4.0 * radius / (3.0 * PI);
                let h = half_length;
                let discs = circle_share * (0.5 * radius * radius + h * h + 2.0 * h * lc);
                rect + discs
            }
            Shape::Box { half_extents } => (half_extents.x * half_extents.x + half_extents.y * half_extents.y) / 3.0,
        }
    }

    /// The farthest any point of the shape lies from its centre, m.
    pub fn extent(&self) -> f32 {
        match *self {
            Shape::Circle { radius } => radius,
            Shape::Capsule { half_length, radius } => half_length + radius,
            Shape::Box { half_extents } => half_extents.length(),
        }
    }

    /// The tightest axis-aligned box around the shape placed by `xf`.
    pub fn aabb(&self, xf: Transform) -> Aabb {
        match *self {
            Shape::Circle { radius } => Aabb { min: xf.p - Vec2::splat(radius), max: xf.p + Vec2::splat(radius) },
            Shape::Capsule { half_length, radius } => {
                let a = xf.apply(Vec2::new(-half_length, 0.0));
                let b = xf.apply(Vec2::new(half_length, 0.0));
                Aabb { min: a.min(b) - Vec2::splat(radius), max: a.max(b) + Vec2::splat(radius) }
            }
            Shape::Box { half_extents } => {
                let ex = xf.q.rotate(Vec2::new(half_extents.x, 0.0)).abs();
                let ey = xf.q.rotate(Vec2::new(0.0, half_extents.y)).abs();
                let e = ex + ey;
                Aabb { min: xf.p - e, max: xf.p + e }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rot;

    #[test]
    fn capsule_inertia_lies_between_its_box_and_its_segment() {
        let (h, r) = (0.2, 0.05);
        let cap = Shape::Capsule { half_length: h, radius: r }.unit_inertia();
        let rod = (2.0 * h) * (2.0 * h) / 12.0;
        let outer = Shape::Box { half_extents: Vec2::new(h + r, r) }.unit_inertia();
        assert!(cap > rod && cap < outer, "{rod} < {cap} < {outer}");
        // A zero-length capsule is a disc.
        let disc = Shape::Capsule { half_length: 0.0, radius: r }.unit_inertia();
        assert!((disc - 0.5 * r * r).abs() < 1e-7);
    }

    #[test]
    fn rotated_box_aabb_is_tight() {
        let b = Shape::Box { half_extents: Vec2::new(1.0, 0.5) };
        let aabb = b.aabb(Transform { p: Vec2::ZERO, q: Rot::from_angle(PI / 2.0) });
        assert!((aabb.max - Vec2::new(0.5, 1.0)).length() < 1e-6);
    }
}
