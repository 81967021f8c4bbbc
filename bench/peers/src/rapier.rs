//! rapier2d: the ragdoll crowd with impulse joints (Box2D's kind of joint),
//! rapier's default integration parameters but for the 100 Hz step.

use crate::ragdoll::{self, LinkShape, Ragdoll};
use crate::Engine;
use rapier2d::prelude::*;

/// The motors' damping, in rapier's acceleration-based units: large, so that
/// the motor is a stiff velocity constraint (the same law as Box2D's motor).
const MOTOR_DAMPING: f32 = 1.0e4;

pub struct Rapier {
    world: PhysicsWorld,
    torsos: Vec<RigidBodyHandle>,
    /// Every joint with its motor's target angle (read by the tests only).
    #[cfg_attr(not(test), allow(dead_code))]
    joints: Vec<(ImpulseJointHandle, f32)>,
}

impl Rapier {
    pub fn new(r: &Ragdoll, n: usize) -> Rapier {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::from(r.gravity);
        world.integration_parameters.dt = r.dt;

        let half = ragdoll::ground_half_width(n);
        let ground = ColliderBuilder::segment(Vector::new(-half, 0.0), Vector::new(half, 0.0)).friction(r.friction);
        world.insert(RigidBodyBuilder::fixed(), ground);
        // Links collide with the ground only: rapier's 32 groups cannot keep
        // 1000 ragdolls apart one by one, and the ragdolls never touch anyway.
        let limbs = InteractionGroups::new(Group::GROUP_2, Group::GROUP_1, InteractionTestMode::And);

        let mut torsos = Vec::with_capacity(n);
        let mut joints = Vec::with_capacity(n * r.joints.len());
        for i in 0..n {
            let x = ragdoll::place(i, n);
            let bodies: Vec<RigidBodyHandle> = r
                .links
                .iter()
                .map(|link| {
                    let body = RigidBodyBuilder::dynamic()
                        .translation(Vector::new(x + link.position[0], link.position[1]))
                        .rotation(link.angle)
                        // Knockabout never sleeps its bodies; a sleeping crowd would cost nothing.
                        .can_sleep(false);
                    let shape = match link.shape {
                        LinkShape::Capsule { half_length, radius } => ColliderBuilder::capsule_x(half_length, radius),
                        LinkShape::Circle { radius } => ColliderBuilder::ball(radius),
                    };
                    // The game's mass and inertia, not rapier's from a density.
                    let collider = shape
                        .friction(r.friction)
                        .collision_groups(limbs)
                        .mass_properties(MassProperties::new(Vector::ZERO, link.mass, link.inertia));
                    world.insert(body, collider).0
                })
                .collect();
            for j in &r.joints {
                // Motors toward upright, set once: rapier's position motor with
                // erp = stiffness / damping = the gain, i.e. the velocity motor
                // speed = gain · (target − angle), capped at the servo's torque.
                // (Changing a motor every step would make rapier rebuild its
                // joint assembly each step.)
                let mut joint: GenericJoint = RevoluteJointBuilder::new()
                    .limits([j.lower, j.upper])
                    .motor_position(j.target, j.gain * MOTOR_DAMPING, MOTOR_DAMPING)
                    .motor_max_force(j.max_torque)
                    .build()
                    .into();
                // The joint angle reads zero at the game's reference angle.
                joint.set_local_frame1(Pose::new(Vector::from(j.anchor_parent), j.reference));
                joint.set_local_frame2(Pose::new(Vector::from(j.anchor_child), 0.0));
                joints.push((world.impulse_joints.insert(bodies[j.parent], bodies[j.child], joint, true), j.target));
            }
            torsos.push(bodies[0]);
        }
        Rapier { world, torsos, joints }
    }

    /// Each joint's angle less its motor's target, rad (the tests' check
    /// that rapier reads angles as the game does).
    #[cfg(test)]
    pub fn joint_errors(&self) -> Vec<f32> {
        let w = &self.world;
        self.joints
            .iter()
            .map(|&(h, target)| {
                let joint = w.impulse_joints.get(h).expect("its own joint");
                let (a, b) = (w.bodies[joint.body1()].rotation(), w.bodies[joint.body2()].rotation());
                joint.data.as_revolute().expect("a revolute joint").angle(a, b) - target
            })
            .collect()
    }
}

impl Engine for Rapier {
    fn step(&mut self) {
        self.world.step();
    }

    fn torso_heights(&self) -> Vec<f32> {
        self.torsos.iter().map(|&h| self.world.bodies[h].translation().y).collect()
    }
}
