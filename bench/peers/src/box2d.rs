//! Box2D v3 (the C library, through boxdd-sys's raw FFI): the ragdoll crowd
//! on one thread with 4 substeps, Box2D's own defaults otherwise.

use crate::ragdoll::{self, LinkShape, Ragdoll};
use crate::Engine;
use boxdd_sys::ffi::*;

/// Box2D's solver substeps per step (its recommended default).
const SUBSTEPS: i32 = 4;

pub struct Box2d {
    world: b2WorldId,
    dt: f32,
    /// Every joint with its motor's target angle and gain.
    joints: Vec<(b2JointId, f32, f32)>,
    torsos: Vec<b2BodyId>,
}

fn v([x, y]: [f32; 2]) -> b2Vec2 {
    b2Vec2 { x, y }
}

fn rot(angle: f32) -> b2Rot {
    b2Rot { c: angle.cos(), s: angle.sin() }
}

/// "3.2.0": the version of the C library linked in.
pub fn version() -> String {
    let b2Version { major, minor, revision } = unsafe { b2GetVersion() };
    format!("{major}.{minor}.{revision}")
}

impl Box2d {
    pub fn new(r: &Ragdoll, n: usize) -> Box2d {
        // SAFETY: every id passed below was returned by Box2D for this world,
        // and every definition starts from Box2D's own default.
        unsafe {
            let mut def = b2DefaultWorldDef();
            def.gravity = v(r.gravity);
            // Knockabout never sleeps its bodies; a sleeping crowd would cost nothing.
            def.enableSleep = false;
            // One thread: no task system, one worker.
            def.workerCount = 1;
            let world = b2CreateWorld(&def);

            let material = |shape: &mut b2ShapeDef| shape.material.friction = r.friction;
            let half = ragdoll::ground_half_width(n);
            let ground = b2CreateBody(world, &b2DefaultBodyDef());
            let mut shape = b2DefaultShapeDef();
            material(&mut shape);
            b2CreateSegmentShape(ground, &shape, &b2Segment { point1: v([-half, 0.0]), point2: v([half, 0.0]) });

            let mut joints = Vec::with_capacity(n * r.joints.len());
            let mut torsos = Vec::with_capacity(n);
            for i in 0..n {
                let x = ragdoll::place(i, n);
                let bodies: Vec<b2BodyId> = r
                    .links
                    .iter()
                    .map(|link| {
                        let mut body = b2DefaultBodyDef();
                        body.type_ = b2BodyType_b2_dynamicBody;
                        body.position = v([x + link.position[0], link.position[1]]);
                        body.rotation = rot(link.angle);
                        let id = b2CreateBody(world, &body);
                        let mut shape = b2DefaultShapeDef();
                        material(&mut shape);
                        // A ragdoll's own links never collide (the game's collision group).
                        shape.filter.groupIndex = -(i as i32 + 1);
                        match link.shape {
                            LinkShape::Capsule { half_length, radius } => {
                                let capsule = b2Capsule {
                                    center1: v([-half_length, 0.0]),
                                    center2: v([half_length, 0.0]),
                                    radius,
                                };
                                b2CreateCapsuleShape(id, &shape, &capsule)
                            }
                            LinkShape::Circle { radius } => {
                                b2CreateCircleShape(id, &shape, &b2Circle { center: v([0.0, 0.0]), radius })
                            }
                        };
                        // The game's mass and inertia, not Box2D's from a density.
                        let mass =
                            b2MassData { mass: link.mass, center: v([0.0, 0.0]), rotationalInertia: link.inertia };
                        b2Body_SetMassData(id, mass);
                        id
                    })
                    .collect();
                for j in &r.joints {
                    let mut def = b2DefaultRevoluteJointDef();
                    def.base.bodyIdA = bodies[j.parent];
                    def.base.bodyIdB = bodies[j.child];
                    // The joint angle reads zero at the game's reference angle.
                    def.base.localFrameA = b2Transform { p: v(j.anchor_parent), q: rot(j.reference) };
                    def.base.localFrameB = b2Transform { p: v(j.anchor_child), q: rot(0.0) };
                    // Box2D caps limits at ±0.99π (the shoulders' 180° becomes 178°).
                    def.enableLimit = true;
                    def.lowerAngle = j.lower;
                    def.upperAngle = j.upper;
                    def.enableMotor = true;
                    def.maxMotorTorque = j.max_torque;
                    joints.push((b2CreateRevoluteJoint(world, &def), j.target, j.gain));
                }
                torsos.push(bodies[0]);
            }
            Box2d { world, dt: r.dt, joints, torsos }
        }
    }
}

impl Box2d {
    /// Each joint's angle less its motor's target, rad (the tests' check
    /// that Box2D reads angles as the game does).
    #[cfg(test)]
    pub fn joint_errors(&self) -> Vec<f32> {
        self.joints.iter().map(|&(j, target, _)| unsafe { b2RevoluteJoint_GetAngle(j) } - target).collect()
    }
}

impl Engine for Box2d {
    fn step(&mut self) {
        // SAFETY: the ids are this world's.
        unsafe {
            // Motors toward upright: each joint's speed set from its error, capped by its torque.
            for &(joint, target, gain) in &self.joints {
                b2RevoluteJoint_SetMotorSpeed(joint, gain * (target - b2RevoluteJoint_GetAngle(joint)));
            }
            b2World_Step(self.world, self.dt, SUBSTEPS);
        }
    }

    fn torso_heights(&self) -> Vec<f32> {
        self.torsos.iter().map(|&b| unsafe { b2Body_GetPosition(b) }.y).collect()
    }
}

impl Drop for Box2d {
    fn drop(&mut self) {
        unsafe { b2DestroyWorld(self.world) }
    }
}
