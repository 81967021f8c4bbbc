//! A fighter in the world: its bodies and joints, the PD servos that hold
//! the target pose, and what it knows about itself (centre of mass, fallen).

use crate::character::action::Action;
use crate::character::control::{ground_ankle, leg_angles, pose_hip_height, Controller, Geometry};
use crate::character::def::FighterDef;
use crate::character::idle::IdleNoise;
use crate::character::pose::{facing_to_world, forward_kinematics, Pose};
use crate::character::poses;
use crate::character::senses::Senses;
use crate::character::skeleton::{joint, link, BodyPlan, JOINT_COUNT, LINK_COUNT};
use crate::math::{Rot, Transform, Vec2};
use crate::physics::{BodyDef, BodyId, JointDef, JointId, JointMotor, MotorModel, Shape, Terrain, World};
use crate::snapshot::{Reader, SnapshotError, Writer};
use std::sync::Arc;

/// Each link's world frame for `pose` (facing frame) with the hips above
/// `x`, lowered or raised until the lower sole rests `clearance` (m) above
/// the ground.
fn standing_frames(
    plan: &BodyPlan,
    pose: &Pose,
    x: f32,
    facing: f32,
    terrain: &Terrain,
    clearance: f32,
) -> [Transform; LINK_COUNT] {
    let hip_anchor = plan.joints[joint::HIP_L].parent_anchor;
    let torso = Rot::from_angle(0.5 * crate::math::PI + pose.root);
    let local = forward_kinematics(plan, pose, -torso.rotate(hip_anchor));
    let mut frames = local.map(|t| facing_to_world(t, facing, Vec2::new(x, 0.0)));
    let lift = [link::FOOT_L, link::FOOT_R]
        .iter()
        .flat_map(|&f| {
            let Shape::Capsule { half_length, radius } = plan.links[f].shape else { return [f32::MIN; 2] };
            [-half_length, half_length].map(|e| {
                let end = frames[f].apply(Vec2::new(e, 0.0));
                terrain.height_at(end.x) - (end.y - radius)
            })
        })
        .fold(f32::MIN, f32::max)
        + clearance;
    for frame in &mut frames {
        frame.p.y += lift;
    }
    frames
}

/// The ground as the controller reads it (`Ground`): height and slope angle
/// under a facing-frame x, for a fighter facing `facing` from `origin`.
fn facing_ground(terrain: &Terrain, facing: f32, origin: f32) -> impl Fn(f32) -> (f32, f32) + '_ {
    move |fx| {
        let wx = origin + facing * fx;
        (terrain.height_at(wx), facing * terrain.angle_at(wx))
    }
}

/// Each foot's share of the weight `weight` (N), from where the centre of
/// mass lies between the ankles, times the lever `toe` (m): the most
/// torque its ankle can apply before the sole tips.
fn ankle_caps(s: &Senses, weight: f32, toe: f32) -> [f32; 2] {
    let [a, b] = s.ankles.map(|a| a.x);
    let share = if (a - b).abs() < 1e-3 { 0.5 } else { ((s.com.x - b) / (a - b)).clamp(0.0, 1.0) };
    [share * weight * toe, (1.0 - share) * weight * toe]
}

/// How a fighter's body is moved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Drive {
    /// Joint servos with the def's torque law (`FighterDef::servo`);
    /// physics does the rest.
    #[default]
    Servos,
    /// The seed's comparison: the links are set each tick from the key
    /// poses by forward kinematics, with no physics feedback. Such a body
    /// pushes others and is never pushed.
    Kinematic,
}

/// One fighter in the world: the bodies and joints built from its body
/// plan, the controller that drives them, and whether it is down.
#[derive(Clone, Debug, PartialEq)]
pub struct Fighter {
    plan: BodyPlan,
    geometry: Geometry,
    /// What makes it this fighter (configuration, like the plan: not in
    /// snapshots, which record its hash).
    def: Arc<FighterDef>,
    /// +1 faces +x, −1 faces −x; the body is built mirrored for −1.
    facing: f32,
    bodies: [BodyId; LINK_COUNT],
    joints: [JointId; JOINT_COUNT],
    drive: Drive,
    controller: Controller,
    /// The servo targets of the last tick (facing frame), for the debug ghost.
    target: Pose,
    fallen: bool,
    falls: u32,
}

impl Fighter {
    /// Builds the fighter in its guard with its hips above `x`, lowered until
    /// the lower sole rests on the ground. `group` keeps its own links from
    /// colliding with each other.
    pub fn spawn(
        world: &mut World,
        def: Arc<FighterDef>,
        x: f32,
        facing: f32,
        group: u32,
        drive: Drive,
        idle_seed: Option<u64>,
    ) -> Fighter {
        let plan = BodyPlan::new(&def.body);
        let geometry = Geometry::of(&def.body, &plan, &def.moves.poses);
        let facing = if facing < 0.0 { -1.0 } else { 1.0 };
        // The guard, with both feet put flat on the ground under them by IK
        // (on a slope or bumps they stand at different heights).
        let pose = {
            let ground = facing_ground(world.terrain(), facing, x);
            let mut pose = poses::guard(&def.moves.poses);
            let flat = forward_kinematics(&plan, &pose.with_flat_feet(&plan, 0.0), Vec2::ZERO);
            let hip_anchor = plan.joints[joint::HIP_L].parent_anchor;
            let hip_flat = flat[link::TORSO].apply(hip_anchor);
            let ankles = [link::FOOT_L, link::FOOT_R]
                .map(|f| ground_ankle(&ground, &geometry, flat[f].apply(plan.links[f].joint_anchor).x - hip_flat.x));
            let hip = Vec2::new(0.0, 0.5 * (ankles[0].y + ankles[1].y) + pose_hip_height(&pose, &geometry));
            let torso = 0.5 * crate::math::PI + pose.root;
            for (leg, [h, k, a]) in joint::LEGS.into_iter().enumerate() {
                let (_, slope) = ground(ankles[leg].x);
                [pose.joints[h], pose.joints[k], pose.joints[a]] =
                    leg_angles(hip, ankles[leg], torso, slope, &geometry);
            }
            pose
        };
        let frames = standing_frames(&plan, &pose, x, facing, world.terrain(), def.tuning.contact.spawn_clearance);

        let mirror = |v: Vec2| Vec2::new(v.x, facing * v.y);
        let mut bodies = [BodyId(0); LINK_COUNT];
        for (i, spec) in plan.links.iter().enumerate() {
            let frame = frames[i];
            let mut body = BodyDef::new(spec.shape, spec.mass, frame.p, frame.q.angle());
            body.group = group;
            body.kinematic = drive == Drive::Kinematic;
            bodies[i] = world.add_body(&body);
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
        let mut fighter = Fighter {
            plan,
            geometry,
            facing,
            bodies,
            joints,
            drive,
            controller: Controller::new([Vec2::ZERO; 2], None, &def.moves.poses),
            def,
            target: pose,
            fallen: false,
            falls: 0,
        };
        fighter.controller =
            Controller::new(fighter.senses(world).ankles, idle_seed.map(IdleNoise::new), &fighter.def.moves.poses);
        fighter.control(world);
        fighter
    }

    /// +1 when the fighter faces +x, −1 when it faces −x.
    pub fn facing(&self) -> f32 {
        self.facing
    }

    /// The physics body of link `link` (`skeleton::link`).
    pub fn body(&self, link: usize) -> BodyId {
        self.bodies[link]
    }

    /// Every link's body, in link order (`LINK_NAMES`).
    pub fn bodies(&self) -> &[BodyId; LINK_COUNT] {
        &self.bodies
    }

    /// Every joint, in joint order (`JOINT_NAMES`).
    pub fn joints(&self) -> &[JointId; JOINT_COUNT] {
        &self.joints
    }

    /// The body plan it was built from.
    pub fn plan(&self) -> &BodyPlan {
        &self.plan
    }

    /// What makes it this fighter: body, servos, tuning, moves.
    pub fn def(&self) -> &Arc<FighterDef> {
        &self.def
    }

    /// The servo targets of the last tick (radians, facing frame): the
    /// pose the debug ghost draws.
    pub fn target(&self) -> &Pose {
        &self.target
    }

    /// The action under way (`Stand` when idle in guard).
    pub fn action(&self) -> Action {
        self.controller.action
    }

    pub(crate) fn act(&mut self, action: Action, now: u64) {
        self.controller.act(action, &self.def, now);
    }

    /// The controller: what it is doing, and each leg's state.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// Corrective and deliberate steps completed so far.
    pub fn steps_taken(&self) -> u32 {
        self.controller.steps_taken
    }

    /// The furthest a planted foot has slid since it was put down, m.
    pub fn max_foot_slip(&self) -> f32 {
        self.controller.max_foot_slip
    }

    /// RMS of (servo target − joint angle) over the joints and the torso's
    /// tilt, degrees: how far the body is from the pose it is told to hold.
    pub fn pose_error_deg(&self, world: &World) -> f32 {
        let mut sum = 0.0;
        for &id in &self.joints {
            let joint = world.joint(id);
            let e = crate::math::wrap_angle(joint.motor().target_angle - joint.angle(world.bodies()));
            sum += e * e;
        }
        let tilt = self.torso_angle(world) - (0.5 * crate::math::PI + self.target.root);
        sum += tilt * tilt;
        (sum / (JOINT_COUNT + 1) as f32).sqrt().to_degrees()
    }

    /// Down as of the last `observe`.
    pub fn fallen(&self) -> bool {
        self.fallen
    }

    /// Falls so far: each time it went down while not already getting up.
    pub fn falls(&self) -> u32 {
        self.falls
    }

    /// The torso's angle in the facing frame (π/2 is upright).
    pub fn torso_angle(&self, world: &World) -> f32 {
        let torso = world.body(self.bodies[link::TORSO]).angle();
        if self.facing > 0.0 {
            torso
        } else {
            crate::math::wrap_angle(crate::math::PI - torso)
        }
    }

    /// What the controller reads, in the facing frame.
    fn senses(&self, world: &World) -> Senses {
        let f = |v: Vec2| Vec2::new(self.facing * v.x, v.y);
        let anchor = |j: usize| f(world.joint(self.joints[j]).anchor(world.bodies()));
        Senses {
            hip: anchor(joint::HIP_L),
            ankles: [anchor(joint::ANKLE_L), anchor(joint::ANKLE_R)],
            torso_angle: self.torso_angle(world),
            com: f(self.center_of_mass(world)),
            com_velocity: f(self.center_of_mass_velocity(world)),
            grounded: [link::FOOT_L, link::FOOT_R]
                .map(|l| world.touches_ground(self.bodies[l], self.def.tuning.contact.touch_tolerance)),
            load: [link::FOOT_L, link::FOOT_R].map(|l| world.ground_load(self.bodies[l])),
            down: self.fallen,
            gravity: -world.config().gravity.y,
        }
    }

    /// Runs the controller and points every joint servo at its targets
    /// (mirrored when facing −x). Feet on the ground get their full ankle
    /// stiffness, both planted they balance (`Ankles::balancing_kp`); a foot in
    /// the air is only kept level, softly (seed §6).
    pub fn control(&mut self, world: &mut World) {
        if self.drive == Drive::Kinematic {
            return self.pose_kinematically(world);
        }
        let model = match self.def.servo {
            // Down, the joint spring's body follows the get-up's open-loop
            // keys too exactly to get up: it rises on stable PD, whose give
            // under load lets the body settle into its contacts.
            MotorModel::JointSpring if self.controller.getting_up() => MotorModel::StablePd,
            model => model,
        };
        let senses = self.senses(world);
        let (pose, support) = {
            let ground = facing_ground(world.terrain(), self.facing, 0.0);
            self.controller.update(&senses, &ground, &self.geometry, &self.def, world.steps())
        };
        self.target = pose;
        // Ankle caps while balancing, none otherwise.
        let caps = (support == [true; 2] && self.controller.balancing()).then(|| {
            let weight = -world.config().gravity.y * self.plan.total_mass();
            ankle_caps(&senses, weight, self.geometry.toe)
        });
        for (j, spec) in self.plan.joints.iter().enumerate() {
            let target_angle = self.facing * pose.joints[j];
            let ankle = j == joint::ANKLE_L || j == joint::ANKLE_R;
            let airborne_foot = (j == joint::ANKLE_L && !support[0]) || (j == joint::ANKLE_R && !support[1]);
            let soft = if airborne_foot { self.def.tuning.ankles.swing_scale } else { 1.0 };
            let t = spec.tuning;
            let motor = if let Some(caps) = caps.filter(|_| ankle) {
                let max_torque = caps[if j == joint::ANKLE_L { 0 } else { 1 }];
                let a = &self.def.tuning.ankles;
                JointMotor {
                    target_angle,
                    kp: a.balancing_kp,
                    kd: a.balancing_kd,
                    max_torque,
                    model: a.balancing_model,
                }
            } else {
                JointMotor { target_angle, kp: soft * t.kp, kd: soft * t.kd, max_torque: t.max_torque, model }
            };
            world.set_motor(self.joints[j], motor);
        }
    }

    /// Kinematic drive: the key pose, feet flat on the ground under the
    /// hips, the lower sole on the ground; each link is driven there.
    fn pose_kinematically(&mut self, world: &mut World) {
        let x = world.joint(self.joints[joint::HIP_L]).anchor(world.bodies()).x;
        let slope = self.facing * world.terrain().angle_at(x);
        let pose = self.controller.key_pose_now(&self.def, world.steps()).with_flat_feet(&self.plan, slope);
        self.target = pose;
        let clearance = self.def.tuning.contact.spawn_clearance;
        let frames = standing_frames(&self.plan, &pose, x, self.facing, world.terrain(), clearance);
        for (&id, frame) in self.bodies.iter().zip(frames) {
            world.drive(id, frame);
        }
        for (j, &id) in self.joints.iter().enumerate() {
            // No torque (the links have no dynamics), but the target is kept
            // so the pose error still reads true.
            let target_angle = self.facing * pose.joints[j];
            world.set_motor(id, JointMotor { target_angle, ..JointMotor::default() });
        }
    }

    /// Updates what the fighter knows after a step: fallen means the head,
    /// torso or a thigh touches the ground, or the head is within
    /// `Contact::head_down_height` of it; `falls` counts each new fall.
    pub fn observe(&mut self, world: &World) {
        let head = world.body(self.bodies[link::HEAD]).position();
        let down = [link::HEAD, link::TORSO, link::THIGH_L, link::THIGH_R]
            .iter()
            .any(|&l| world.touches_ground(self.bodies[l], self.def.tuning.contact.touch_tolerance))
            || head.y - world.terrain().height_at(head.x) < self.def.tuning.contact.head_down_height;
        // Touches while already getting up are part of the same fall.
        if down && !self.fallen && !self.controller.getting_up() {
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

    /// The whole-body centre of mass's velocity, m/s.
    pub fn center_of_mass_velocity(&self, world: &World) -> Vec2 {
        let (sum, mass) = self.bodies.iter().fold((Vec2::ZERO, 0.0), |(s, m), &id| {
            let b = world.body(id);
            (s + b.mass() * b.velocity(), m + b.mass())
        });
        sum / mass
    }

    /// The capture point the controller steps to (`Senses::capture_point`),
    /// in the world frame, on the ground under it.
    pub fn capture_point(&self, world: &World) -> Vec2 {
        let x = self.facing * self.senses(world).capture_point(self.geometry.ankle_height);
        Vec2::new(x, world.terrain().height_at(x))
    }

    /// The mass of its bodies in the world, kg.
    pub fn total_mass(&self, world: &World) -> f32 {
        self.bodies.iter().map(|&id| world.body(id).mass()).sum()
    }

    /// The fighter's mutable state. Its body plan and tuning are rebuilt
    /// from the scenario, and the world snapshot already holds the gains it
    /// set.
    pub(crate) fn write(&self, w: &mut Writer) {
        w.f32(self.facing);
        for &b in &self.bodies {
            w.u32(b.0);
        }
        for &j in &self.joints {
            w.u32(j.0);
        }
        self.controller.write(w);
        w.f32(self.target.root);
        for &q in &self.target.joints {
            w.f32(q);
        }
        w.bool(self.fallen);
        w.u32(self.falls);
    }

    /// This fighter's state as a snapshot records it, read and checked
    /// against this fighter's layout; nothing changes until `set_state`.
    pub(crate) fn read_state(&self, r: &mut Reader) -> Result<FighterState, SnapshotError> {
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
        let controller = self.controller.read(r, &self.def.tuning)?;
        let mut target = self.target;
        target.root = r.f32()?;
        for q in &mut target.joints {
            *q = r.f32()?;
        }
        Ok(FighterState { controller, target, fallen: r.bool()?, falls: r.u32()? })
    }

    /// Puts back a state `read_state` read.
    pub(crate) fn set_state(&mut self, s: FighterState) {
        self.controller = s.controller;
        self.target = s.target;
        self.fallen = s.fallen;
        self.falls = s.falls;
    }
}

/// What of a fighter changes as it fights: what a snapshot holds of it.
#[derive(Clone, Debug)]
pub(crate) struct FighterState {
    controller: Controller,
    target: Pose,
    fallen: bool,
    falls: u32,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing_over(com_x: f32) -> Senses {
        Senses {
            hip: Vec2::new(com_x, 0.9),
            ankles: [Vec2::new(0.25, 0.075), Vec2::new(-0.25, 0.075)],
            torso_angle: 0.5 * crate::math::PI,
            com: Vec2::new(com_x, 0.9),
            com_velocity: Vec2::ZERO,
            grounded: [true; 2],
            load: [300.0; 2],
            down: false,
            gravity: 9.81,
        }
    }

    #[test]
    fn each_ankle_may_push_with_its_foots_share_of_the_weight() {
        // Midway between the feet each carries half; over one, it carries all.
        let [front, rear] = ankle_caps(&standing_over(0.0), 600.0, 0.125);
        assert!((front - 37.5).abs() < 1e-4 && (rear - 37.5).abs() < 1e-4, "{front} {rear}");
        assert_eq!(ankle_caps(&standing_over(0.25), 600.0, 0.125), [75.0, 0.0]);
        // Beyond the front foot the rear one still gets nothing to push with.
        assert_eq!(ankle_caps(&standing_over(0.4), 600.0, 0.125), [75.0, 0.0]);
    }
}
