//! Rigid bodies: the state the solver touches every substep, and the
//! constants it reads.

use crate::math::{Rot, Transform, Vec2};
use crate::physics::shape::Shape;

/// Index of a body in its world. Body 0 is the static ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct BodyId(pub u32);

impl BodyId {
    /// The static body that stands for the terrain: every world's first,
    /// at the origin, unrotated and still.
    pub const GROUND: BodyId = BodyId(0);
}

/// What a body is made from: `World::add_body` builds the body it describes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyDef {
    /// The collision shape, centred on the body's origin.
    pub shape: Shape,
    /// Kilograms; 0 makes the body static.
    pub mass: f32,
    /// Where the body's centre starts, m (world).
    pub position: Vec2,
    /// The body's starting rotation, rad (counter-clockwise).
    pub angle: f32,
    /// The starting velocity of its centre, m/s (ignored for static bodies).
    pub velocity: Vec2,
    /// The starting angular velocity, rad/s (ignored for static bodies).
    pub angular_velocity: f32,
    /// Coulomb friction coefficient; a contact uses the geometric mean of its
    /// two bodies'.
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
    /// A body at rest at `position` (m) turned by `angle` (rad), with
    /// friction 0.8, no collision group, not kinematic.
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

/// A rigid body in a world: its pose, velocities and mass properties.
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

    /// The body's centre (its centre of mass), m.
    pub fn position(&self) -> Vec2 {
        self.p
    }
    /// The body's rotation.
    pub fn rotation(&self) -> Rot {
        self.q
    }
    /// The body's rotation as an angle, rad, in [-π, π].
    pub fn angle(&self) -> f32 {
        self.q.angle()
    }
    /// The body's frame: body coordinates to world coordinates.
    pub fn transform(&self) -> Transform {
        Transform { p: self.p, q: self.q }
    }
    /// The velocity of the body's centre, m/s.
    pub fn velocity(&self) -> Vec2 {
        self.v
    }
    /// The body's angular velocity, rad/s (counter-clockwise positive).
    pub fn angular_velocity(&self) -> f32 {
        self.w
    }
    /// The body's mass, kg (as defined, so also for kinematic bodies; 0 for static).
    pub fn mass(&self) -> f32 {
        self.mass
    }
    /// Moment of inertia about the centre, kg·m² (0 for static and kinematic bodies).
    pub fn inertia(&self) -> f32 {
        if self.inv_inertia > 0.0 {
            1.0 / self.inv_inertia
        } else {
            0.0
        }
    }
    /// The body's collision shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
    /// Whether the body never moves: massless and not kinematic.
    pub fn is_static(&self) -> bool {
        self.inv_mass == 0.0 && !self.kinematic
    }

    /// Whether the body is kinematic: moved by the velocity `World::drive` sets.
    pub fn is_kinematic(&self) -> bool {
        self.kinematic
    }
    /// Translational plus rotational kinetic energy, J (0 rotational for
    /// kinematic bodies, whose inertia reads 0).
    pub fn kinetic_energy(&self) -> f32 {
        0.5 * self.mass * self.v.length_squared() + 0.5 * self.inertia() * self.w * self.w
    }
}

/// What the substeps read and change of a body, kept apart from the rest in
/// one dense array while a step runs (Box2D v3's `b2BodyState`): the
/// solver's passes then stream 20 bytes a body, not the whole body.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct State {
    pub v: Vec2,
    pub w: f32,
    pub inv_mass: f32,
    pub inv_inertia: f32,
}

impl State {
    pub fn of(body: &Body) -> State {
        State { v: body.v, w: body.w, inv_mass: body.inv_mass, inv_inertia: body.inv_inertia }
    }
}
