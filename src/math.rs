//! The one place the simulation gets its math.
//!
//! `std`'s transcendental functions may differ by an ulp between native and
//! wasm32, so every sin/cos/atan2/exp in the core goes through `libm` here.
//! `+ - * /` and `sqrt` are IEEE-754 exact on every target and stay as they are.

pub use glam::Vec2;

/// π as an `f32`.
pub const PI: f32 = core::f32::consts::PI;

/// The sine of `x` (rad), from `libm`.
#[inline]
pub fn sin(x: f32) -> f32 {
    libm::sinf(x)
}

/// The cosine of `x` (rad), from `libm`.
#[inline]
pub fn cos(x: f32) -> f32 {
    libm::cosf(x)
}

/// The angle (rad, in [-π, π]) of the point (x, y), from `libm`.
#[inline]
pub fn atan2(y: f32, x: f32) -> f32 {
    libm::atan2f(y, x)
}

/// e to the power `x`, from `libm`.
#[inline]
pub fn exp(x: f32) -> f32 {
    libm::expf(x)
}

/// 2D cross product of two vectors (the z of their 3D cross product).
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f32 {
    a.x * b.y - a.y * b.x
}

/// Cross product of a scalar (an angular velocity) and a vector: ω × r.
#[inline]
pub fn cross_sv(s: f32, v: Vec2) -> Vec2 {
    Vec2::new(-s * v.y, s * v.x)
}

/// Wraps an angle into [-π, π).
#[inline]
pub fn wrap_angle(a: f32) -> f32 {
    // Most angles are well in range, where the result is `a` itself: no
    // division needed (below 3 rad, `turns` lies in 0.02..0.98).
    if a.abs() < 3.0 {
        return a;
    }
    let two_pi = 2.0 * PI;
    let turns = (a + PI) / two_pi;
    // Near ±π too the floor would be 0 (bit for bit the same result).
    if (0.0..1.0).contains(&turns) {
        return a;
    }
    a - two_pi * libm::floorf(turns)
}

/// A rotation stored as its cosine and sine, as in Box2D v3: composing and
/// integrating it needs no trigonometry at all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rot {
    /// The cosine of the angle.
    pub c: f32,
    /// The sine of the angle.
    pub s: f32,
}

impl Rot {
    /// No rotation.
    pub const IDENTITY: Rot = Rot { c: 1.0, s: 0.0 };

    /// The rotation by `angle`, rad (counter-clockwise).
    pub fn from_angle(angle: f32) -> Rot {
        Rot { c: cos(angle), s: sin(angle) }
    }

    /// The rotation's angle, rad, in [-π, π].
    pub fn angle(self) -> f32 {
        atan2(self.s, self.c)
    }

    /// `v` rotated by this rotation.
    #[inline]
    pub fn rotate(self, v: Vec2) -> Vec2 {
        Vec2::new(self.c * v.x - self.s * v.y, self.s * v.x + self.c * v.y)
    }

    /// `v` rotated by the inverse of this rotation.
    #[inline]
    pub fn inv_rotate(self, v: Vec2) -> Vec2 {
        Vec2::new(self.c * v.x + self.s * v.y, -self.s * v.x + self.c * v.y)
    }

    /// The rotation `self` followed by `other`.
    #[inline]
    pub fn then(self, other: Rot) -> Rot {
        Rot { c: other.c * self.c - other.s * self.s, s: other.s * self.c + other.c * self.s }
    }

    /// The angle that takes `self` to `other`, in [-π, π].
    #[inline]
    pub fn angle_to(self, other: Rot) -> f32 {
        let s = self.c * other.s - self.s * other.c;
        let c = self.c * other.c + self.s * other.s;
        atan2(s, c)
    }

    /// Advances the rotation by a small angle and renormalises (Box2D's
    /// `b2IntegrateRotation`): exact IEEE arithmetic, no trigonometry.
    #[inline]
    pub fn integrate(self, delta_angle: f32) -> Rot {
        let c = self.c - delta_angle * self.s;
        let s = self.s + delta_angle * self.c;
        let mag = (c * c + s * s).sqrt();
        let inv = if mag > 0.0 { 1.0 / mag } else { 0.0 };
        Rot { c: c * inv, s: s * inv }
    }

    /// The angle `integrate(delta_angle)` turns by: atan(δ), here to within
    /// δ⁵/5 (under 2·10⁻⁹ rad at a substep's usual δ of 0.03).
    #[inline]
    pub fn integrated_angle(delta_angle: f32) -> f32 {
        delta_angle - delta_angle * delta_angle * delta_angle * (1.0 / 3.0)
    }
}

/// A rigid transform: rotate, then translate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// The translation, m.
    pub p: Vec2,
    /// The rotation.
    pub q: Rot,
}

impl Transform {
    /// No rotation, no translation.
    pub const IDENTITY: Transform = Transform { p: Vec2::ZERO, q: Rot::IDENTITY };

    /// `v` (local) in the outer frame: rotated, then translated.
    #[inline]
    pub fn apply(self, v: Vec2) -> Vec2 {
        self.p + self.q.rotate(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_round_trips_and_composes() {
        let a = Rot::from_angle(0.7);
        let b = Rot::from_angle(-1.9);
        assert!((a.then(b).angle() - (0.7 - 1.9)).abs() < 1e-6);
        assert!((a.angle_to(b) - (-2.6)).abs() < 1e-6);
        let v = Vec2::new(0.3, -2.0);
        assert!((a.inv_rotate(a.rotate(v)) - v).length() < 1e-6);
    }

    #[test]
    fn integrated_angle_is_the_turn_integrate_makes() {
        // Up to the clamp's 100 rad/s over a 2.5 ms substep (δ = 0.25).
        for k in -50..=50 {
            let delta = 0.005 * k as f32;
            let r = Rot::from_angle(0.3);
            let turned = r.angle_to(r.integrate(delta));
            let bound = delta.abs().powi(5) / 5.0 + 1e-6;
            assert!((Rot::integrated_angle(delta) - turned).abs() <= bound, "{delta}: {turned}");
        }
    }

    #[test]
    fn wrap_angle_stays_in_range() {
        for k in -20..20 {
            let a = wrap_angle(k as f32 * 0.9);
            assert!((-PI..PI).contains(&a), "{a}");
        }
    }

    #[test]
    fn wrap_angles_short_cut_gives_the_full_formulas_bits() {
        let full = |a: f32| a - 2.0 * PI * libm::floorf((a + PI) / (2.0 * PI));
        let near_pi = [PI, -PI, PI.next_down(), (-PI).next_up(), (-PI).next_down(), 0.0, -0.0, 1e-30, -1e-30];
        let sweep = (-40_000..40_000).map(|k| k as f32 * 3.1e-4);
        for a in near_pi.into_iter().chain(sweep) {
            assert_eq!(wrap_angle(a).to_bits(), full(a).to_bits(), "{a:e}");
        }
    }
}
