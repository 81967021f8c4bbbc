//! The ragdoll every engine builds, read from the game rather than copied:
//! Knockabout spawns its default fighter once, standing in its guard on flat
//! ground, and this reads back each link's shape, mass, inertia and pose and
//! each joint's anchors, reference angle and limits. The peers' motors aim
//! at the joint angles of that standing pose ("upright").

use knockabout::character::LINK_COUNT;
use knockabout::physics::{BodyDef, Shape, Terrain, WorldConfig};
use knockabout::{Arena, Spawn};

/// A link's collision shape, centred on its centre of mass, along its x axis.
#[derive(Clone, Copy, Debug)]
pub enum LinkShape {
    /// The segment (−half_length, 0)–(half_length, 0) swept by `radius`, m.
    Capsule { half_length: f32, radius: f32 },
    /// A disc (the head), m.
    Circle { radius: f32 },
}

/// One rigid link as it stands at spawn.
#[derive(Clone, Copy, Debug)]
pub struct Link {
    pub shape: LinkShape,
    /// kg, and kg·m² about the centre of mass: the game's, so no engine
    /// derives its own from a density.
    pub mass: f32,
    pub inertia: f32,
    /// The centre of mass, m, relative to a point on the ground under the hips.
    pub position: [f32; 2],
    /// rad, counter-clockwise.
    pub angle: f32,
}

/// One revolute joint, in the game's convention: angle = angle(child) −
/// angle(parent) − reference, limited to [lower, upper].
#[derive(Clone, Copy, Debug)]
pub struct Joint {
    pub parent: usize,
    pub child: usize,
    /// The joint's point in the parent's and in the child's frame, m.
    pub anchor_parent: [f32; 2],
    pub anchor_child: [f32; 2],
    pub reference: f32,
    pub lower: f32,
    pub upper: f32,
    /// The joint angle at spawn, which the peers' motors drive towards, rad.
    pub target: f32,
    /// The game's servo strength for this joint, N·m: the motors' cap.
    pub max_torque: f32,
    /// kp / kd of the game's servo, 1/s: the motors' speed per radian of
    /// error (a PD servo in its stiff, damped limit is a velocity motor).
    pub gain: f32,
}

/// The default fighter's body as the peers build it, and the world's constants.
pub struct Ragdoll {
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    /// Coulomb friction of every shape and of the ground (a contact mixes two
    /// equal values, so every engine's mixing rule gives the same).
    pub friction: f32,
    pub gravity: [f32; 2],
    /// The fixed step, s (100 Hz).
    pub dt: f32,
}

/// Ragdolls stand this far apart, m: passive ones fall, and a fallen one
/// must not reach its neighbour.
pub const SPACING: f32 = 3.0;

/// Where ragdoll `i` of `n` stands (its hips' x), m: centred on x = 0.
pub fn place(i: usize, n: usize) -> f32 {
    SPACING * (i as f32 - 0.5 * (n as f32 - 1.0))
}

/// Half the width of the ground under `n` ragdolls, m: 5 m past the outermost.
pub fn ground_half_width(n: usize) -> f32 {
    0.5 * SPACING * n as f32 + 5.0
}

impl Ragdoll {
    /// The game's default fighter, as `knockabout bench` spawns it.
    pub fn default_fighter() -> Ragdoll {
        let arena = Arena::new(Terrain::flat(5.0), &[Spawn::new(0.0, 1.0)]);
        let (world, fighter) = (arena.world(), &arena.fighters()[0]);
        let plan = fighter.plan();
        let links: Vec<Link> = (0..LINK_COUNT)
            .map(|i| {
                let body = world.body(fighter.body(i));
                let shape = match *body.shape() {
                    Shape::Capsule { half_length, radius } => LinkShape::Capsule { half_length, radius },
                    Shape::Circle { radius } => LinkShape::Circle { radius },
                    other => panic!("the fighter has a {other:?}; the peers build capsules and circles"),
                };
                let p = body.position();
                Link { shape, mass: body.mass(), inertia: body.inertia(), position: [p.x, p.y], angle: body.angle() }
            })
            .collect();
        let joints = fighter
            .joints()
            .iter()
            .zip(&plan.joints)
            .map(|(&id, spec)| {
                let joint = world.joint(id);
                let def = joint.def();
                let (lower, upper) = def.limits.expect("every fighter joint is limited");
                let t = spec.tuning;
                Joint {
                    parent: spec.parent,
                    child: spec.child,
                    anchor_parent: def.local_anchor_a.to_array(),
                    anchor_child: def.local_anchor_b.to_array(),
                    reference: def.reference_angle,
                    lower,
                    upper,
                    target: joint.angle(world.bodies()),
                    max_torque: t.max_torque,
                    gain: t.kp / t.kd,
                }
            })
            .collect();
        let config = WorldConfig::default();
        // The game's default friction (BodyDef::new); the fighter and the ground keep it.
        let friction = BodyDef::new(Shape::Circle { radius: 1.0 }, 1.0, Default::default(), 0.0).friction;
        Ragdoll { links, joints, friction, gravity: config.gravity.to_array(), dt: config.dt }
    }

    /// The height of the torso's centre at spawn, m.
    pub fn torso_height(&self) -> f32 {
        self.links[0].position[1]
    }
}
