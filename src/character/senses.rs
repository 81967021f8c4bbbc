//! What the controller and the get-up read of the body each tick, in the
//! facing frame (the fighter faces +x), and what follows from it: the
//! capture point.

use crate::math::Vec2;

/// The front leg's index in per-leg arrays (the `_l` links: the near side).
pub const FRONT: usize = 0;
/// The rear leg's index in per-leg arrays.
pub const REAR: usize = 1;

/// The lowest height (m) of the centre of mass over the ankles that the
/// capture point's pendulum is given, so a crouch never makes it instant.
const MIN_PENDULUM_HEIGHT: f32 = 0.3;

/// What the controller reads from the world each tick (facing frame).
#[derive(Clone, Copy, Debug)]
pub struct Senses {
    /// The hip joint, m.
    pub hip: Vec2,
    /// Each ankle joint, front and rear, m.
    pub ankles: [Vec2; 2],
    /// The torso's angle, radians (upright is π/2).
    pub torso_angle: f32,
    /// The whole body's centre of mass, m.
    pub com: Vec2,
    /// The centre of mass's velocity, m/s.
    pub com_velocity: Vec2,
    /// Is each foot on the ground?
    pub grounded: [bool; 2],
    /// How hard the ground pushes on each foot, N (`World::ground_load`).
    pub load: [f32; 2],
    /// Is the fighter down (`Fighter::fallen`)?
    pub down: bool,
    /// The world's gravity, downward, m/s² (`WorldConfig::gravity`).
    pub gravity: f32,
}

impl Senses {
    /// The capture point's x (facing frame): where the body would come to
    /// rest over a single point of support — the centre of mass, ahead by
    /// its velocity times the pendulum's time constant √(h/g), h being its
    /// height over the ankles plus `ankle_height` (the soles), at least 0.3 m.
    pub fn capture_point(&self, ankle_height: f32) -> f32 {
        self.com.x + self.com_velocity.x * self.time_constant(ankle_height)
    }

    /// The share of the feet's load on foot `leg`, 0–1 (both unloaded: 1,
    /// nothing being known of it).
    pub fn load_share(&self, leg: usize) -> f32 {
        let total = self.load[FRONT] + self.load[REAR];
        if total > 0.0 {
            self.load[leg] / total
        } else {
            1.0
        }
    }

    /// The pendulum's time constant √(h/g), s (h as in `capture_point`).
    fn time_constant(&self, ankle_height: f32) -> f32 {
        let h =
            (self.com.y - 0.5 * (self.ankles[FRONT].y + self.ankles[REAR].y) + ankle_height).max(MIN_PENDULUM_HEIGHT);
        (h / self.gravity).sqrt()
    }

    /// The capture point's and the centre of mass's x `t` s on, the body a
    /// linear inverted pendulum about `pivot` (ω = √(g/h)): the capture point
    /// runs away from it, ξ(t) = p + (ξ − p)·e^{ωt}, and the centre of mass
    /// x(t) = p + ½(ξ − p)·e^{ωt} + ½(x − v/ω − p)·e^{−ωt}.
    pub fn capture_point_after(&self, ankle_height: f32, pivot: f32, t: f32) -> (f32, f32) {
        let tau = self.time_constant(ankle_height);
        let (grow, shrink) = (crate::math::exp(t / tau), crate::math::exp(-t / tau));
        let diverging = self.capture_point(ankle_height) - pivot;
        let converging = self.com.x - self.com_velocity.x * tau - pivot;
        (pivot + diverging * grow, pivot + 0.5 * (diverging * grow + converging * shrink))
    }
}

/// Ground height and slope angle (facing frame) under a facing-frame x.
pub type Ground<'a> = &'a dyn Fn(f32) -> (f32, f32);
