//! Rigid bodies: the state the solver touches every substep, and the
//! constants it reads.

use crate::math::{Rot, Transform, Vec2};
use crate::physics::shape::Shape;

/// Index of a body in its world. Body 0 is the static ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct BodyId(pub u32);

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyDef {
    pub shape: Shape,
    /// Kilograms; 0 makes the body static.
    pub mass: f32,
    pub position: Vec2,
    pub angle: f32,
    pub velocity: Vec2,
    pub angular_velocity: f32,
    pub friction: f32,
    /// Bodies sharing a non-zero group never collide with each other (Box2D's
    /// negative group index): a fighter's own limbs overlap in a side view.
    pub group: u32,
    /// Moved by its velocity alone, which `World::drive` sets: it pushes
    /// dynamic bodies and nothing pushes it (Box2D's kinematic body). Its
    /// mass is kept for the fighter's centre of mass, not for dynamics.
    pub kinematic: bool,
}

impl BodyDef {
    pub fn new(shape: Shape, mass: f32, position: Vec2, angle: f32) -> BodyDef {
        BodyDef {
            shape,
            mass,
            position,
            angle,
            velocity: Vec2::ZERO,
            angular_velocity: 0.0,
            friction: 0.8,
            group: 0,
            kinematic: false,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub(crate) p: Vec2,
    pub(crate) q: Rot,
    pub(crate) v: Vec2,
    pub(crate) w: f32,
    /// Force and torque accumulated for the next step, cleared after it.
    pub(crate) force: Vec2,
    pub(crate) torque: f32,
    pub(crate) inv_mass: f32,
    pub(crate) inv_inertia: f32,
    pub(crate) mass: f32,
    pub(crate) shape: Shape,
    pub(crate) friction: f32,
    pub(crate) group: u32,
    pub(crate) kinematic: bool,
}

impl Body {
    pub(crate) fn from_def(def: &BodyDef) -> Body {
        let dynamic = def.mass > 0.0 && !def.kinematic;
        let (inv_mass, inv_inertia) =
            if dynamic { (1.0 / def.mass, 1.0 / (def.mass * def.shape.unit_inertia())) } else { (0.0, 0.0) };
        let moving = dynamic || def.kinematic;
        Body {
            p: def.position,
            q: Rot::from_angle(def.angle),
            v: if moving { def.velocity } else { Vec2::ZERO },
            w: if moving { def.angular_velocity } else { 0.0 },
            force: Vec2::ZERO,
            torque: 0.0,
            inv_mass,
            inv_inertia,
            mass: def.mass.max(0.0),
            shape: def.shape,
            friction: def.friction,
            group: def.group,
            kinematic: def.kinematic,
        }
    }

    pub fn position(&self) -> Vec2 {
        self.p
    }
    pub fn rotation(&self) -> Rot {
        self.q
    }
    pub fn angle(&self) -> f32 {
        self.q.angle()
    }
    pub fn transform(&self) -> Transform {
        Transform { p: self.p, q: self.q }
    }
    pub fn velocity(&self) -> Vec2 {
        self.v
    }
    pub fn angular_velocity(&self) -> f32 {
        self.w
    }
    pub fn mass(&self) -> f32 {
        self.mass
    }
    /// Moment of inertia about the centre (0 for static and kinematic bodies).
    pub fn inertia(&self) -> f32 {
        if self.inv_inertia > 0.0 {
            1.0 / self.inv_inertia
        } else {
            0.0
        }
    }
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
    pub fn is_static(&self) -> bool {
        self.inv_mass == 0.0 && !self.kinematic
    }

    pub fn is_kinematic(&self) -> bool {
        self.kinematic
    }
    pub fn kinetic_energy(&self) -> f32 {
        0.5 * self.mass * self.v.length_squared() + 0.5 * self.inertia() * self.w * self.w
    }
}
