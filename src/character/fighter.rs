//! A fighter in the world: its bodies and joints, the PD servos that hold
//! the target pose, and what it knows about itself (centre of mass, fallen).

use crate::character::action::Action;
use crate::character::pose::{forward_kinematics, Pose};
use crate::character::skeleton::{link, BodyPlan, Proportions, JOINT_COUNT, LINK_COUNT};
use crate::math::{Rot, Transform, Vec2};
use crate::physics::{BodyDef, BodyId, JointDef, JointId, JointMotor, MotorModel, Shape, World};
use crate::snapshot::{Reader, SnapshotError, Writer};

/// How close (m) a link must be to the ground to count as touching it.
const TOUCH_TOLERANCE: f32 = 0.01;

#[derive(Clone, Debug, PartialEq)]
pub struct Fighter {
    plan: BodyPlan,
    /// +1 faces +x, −1 faces −x; the body is built mirrored for −1.
    facing: f32,
    bodies: [BodyId; LINK_COUNT],
    joints: [JointId; JOINT_COUNT],
    target: Pose,
    action: Action,
    fallen: bool,
    falls: u32,
}

impl Fighter {
    /// Builds the fighter in `pose` with its hips above `x`, lowered until
    /// the lower sole rests on the ground. `group` keeps its own links from
    /// colliding with each other.
    pub fn spawn(world: &mut World, proportions: &Proportions, x: f32, facing: f32, group: u32) -> Fighter {
        let plan = BodyPlan::new(proportions);
        let facing = if facing < 0.0 { -1.0 } else { 1.0 };
        let ground = facing * world.terrain().angle_at(x);
        let pose = Pose::stand().with_flat_feet(&plan, ground);
        let local = forward_kinematics(&plan, &pose, Vec2::ZERO);
        let to_world = |t: Transform, lift: f32| Transform {
            p: Vec2::new(x + facing * t.p.x, t.p.y + lift),
            q: if facing > 0.0 { t.q } else { Rot { c: -t.q.c, s: t.q.s } },
        };
        // Lift so that no sole is below the ground and the lowest touches it.
        let sole_radius = match plan.links[link::FOOT_L].shape {
            Shape::Capsule { radius, .. } => radius,
            _ => 0.0,
        };
        let lift = [link::FOOT_L, link::FOOT_R]
            .iter()
            .map(|&f| {
                let p = to_world(local[f], 0.0).p;
                world.terrain().height_at(p.x) - (p.y - sole_radius)
            })
            .fold(f32::MIN, f32::max)
            + 0.001;

        let mirror = |v: Vec2| Vec2::new(v.x, facing * v.y);
        let mut bodies = [BodyId(0); LINK_COUNT];
        for (i, spec) in plan.links.iter().enumerate() {
            let frame = to_world(local[i], lift);
            let mut def = BodyDef::new(spec.shape, spec.mass, frame.p, frame.q.angle());
            def.group = group;
            bodies[i] = world.add_body(&def);
        }
        let mut joints = [JointId(0); JOINT_COUNT];
        for (j, spec) in plan.joints.iter().enumerate() {
            let (lo, hi) = spec.tuning.limits_deg;
            let (lo, hi) = (lo.to_radians(), hi.to_radians());
            joints[j] = world.add_joint(JointDef {
                body_a: bodies[spec.parent],
                body_b: bodies[spec.child],
                local_anchor_a: mirror(spec.parent_anchor),
                local_anchor_b: mirror(plan.links[spec.child].joint_anchor),
                reference_angle: facing * spec.rest_angle,
                limits: Some(if facing > 0.0 { (lo, hi) } else { (-hi, -lo) }),
            });
        }
        let mut fighter = Fighter { plan, facing, bodies, joints, target: pose, action: Action::Stand, fallen: false, falls: 0 };
        fighter.control(world);
        fighter
    }

    pub fn facing(&self) -> f32 {
        self.facing
    }

    pub fn body(&self, link: usize) -> BodyId {
        self.bodies[link]
    }

    pub fn bodies(&self) -> &[BodyId; LINK_COUNT] {
        &self.bodies
    }

    pub fn plan(&self) -> &BodyPlan {
        &self.plan
    }

    pub fn target(&self) -> &Pose {
        &self.target
    }

    /// The action under way (`Stand` when idle in guard).
    pub fn action(&self) -> Action {
        self.action
    }

    pub(crate) fn act(&mut self, action: Action) {
        self.action = action;
    }

    pub fn fallen(&self) -> bool {
        self.fallen
    }

    pub fn falls(&self) -> u32 {
        self.falls
    }

    /// Points every joint servo at the target pose (mirrored when facing −x),
    /// with the ankles re-aimed so the feet lie flat on the ground under them.
    pub fn control(&mut self, world: &mut World) {
        let under = world.body(self.bodies[link::TORSO]).position().x;
        let ground = self.facing * world.terrain().angle_at(under);
        self.target = self.target.with_flat_feet(&self.plan, ground);
        for (j, spec) in self.plan.joints.iter().enumerate() {
            let t = spec.tuning;
            world.set_motor(
                self.joints[j],
                JointMotor {
                    target_angle: self.facing * self.target.joints[j],
                    kp: t.kp,
                    kd: t.kd,
                    max_torque: t.max_torque,
                    model: MotorModel::Implicit,
                },
            );
        }
    }

    /// Updates what the fighter knows after a step: fallen means the head,
    /// torso or a thigh touches the ground; `falls` counts each new fall.
    pub fn observe(&mut self, world: &World) {
        let down = [link::HEAD, link::TORSO, link::THIGH_L, link::THIGH_R]
            .iter()
            .any(|&l| world.touches_ground(self.bodies[l], TOUCH_TOLERANCE));
        if down && !self.fallen {
            self.falls += 1;
        }
        self.fallen = down;
    }

    /// The whole-body centre of mass (seed eq. 4-1).
    pub fn center_of_mass(&self, world: &World) -> Vec2 {
        let (sum, mass) = self.bodies.iter().fold((Vec2::ZERO, 0.0), |(s, m), &id| {
            let b = world.body(id);
            (s + b.mass() * b.position(), m + b.mass())
        });
        sum / mass
    }

    pub fn center_of_mass_velocity(&self, world: &World) -> Vec2 {
        let (sum, mass) = self.bodies.iter().fold((Vec2::ZERO, 0.0), |(s, m), &id| {
            let b = world.body(id);
            (s + b.mass() * b.velocity(), m + b.mass())
        });
        sum / mass
    }

    pub fn total_mass(&self, world: &World) -> f32 {
        self.bodies.iter().map(|&id| world.body(id).mass()).sum()
    }

    /// The fighter's mutable state. Its body plan is rebuilt from the
    /// scenario, and the world snapshot already holds the gains it set.
    pub(crate) fn write(&self, w: &mut Writer) {
        w.f32(self.facing);
        for &b in &self.bodies {
            w.u32(b.0);
        }
        for &j in &self.joints {
            w.u32(j.0);
        }
        w.f32(self.target.root);
        for &q in &self.target.joints {
            w.f32(q);
        }
        w.u8(self.action.index());
        w.bool(self.fallen);
        w.u32(self.falls);
    }

    pub(crate) fn read(&mut self, r: &mut Reader) -> Result<(), SnapshotError> {
        let facing = r.f32()?;
        let mut bodies = self.bodies;
        for b in &mut bodies {
            *b = BodyId(r.u32()?);
        }
        let mut joints = self.joints;
        for j in &mut joints {
            *j = JointId(r.u32()?);
        }
        if facing != self.facing || bodies != self.bodies || joints != self.joints {
            return Err(SnapshotError("the snapshot is of a different fighter layout".into()));
        }
        self.target.root = r.f32()?;
        for q in &mut self.target.joints {
            *q = r.f32()?;
        }
        self.action = Action::from_index(r.u8()?).ok_or_else(|| SnapshotError("unknown action".into()))?;
        self.fallen = r.bool()?;
        self.falls = r.u32()?;
        Ok(())
    }
}
