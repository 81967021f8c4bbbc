//! The joint-angle vector (seed Fig. 4-1(c)) and forward kinematics.

use crate::character::skeleton::{joint, BodyPlan, JOINT_COUNT, LINK_COUNT};
use crate::math::{wrap_angle, Rot, Transform, Vec2, PI};

/// A kinematic pose in the facing-forward frame (the fighter faces +x;
/// positive angles turn counter-clockwise): the root orientation (torso
/// tilt from upright, so positive leans back) and the eleven relative joint
/// angles, each measured from the rest pose. Radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The torso's tilt from upright, rad (positive leans back).
    pub root: f32,
    /// Each joint's angle from its rest angle, rad, in joint order (`JOINT_NAMES`).
    pub joints: [f32; JOINT_COUNT],
}

impl Pose {
    /// Builds a pose from degrees, in joint order (see `JOINT_NAMES`).
    pub fn from_degrees(root: f32, joints: [f32; JOINT_COUNT]) -> Pose {
        Pose { root: root.to_radians(), joints: joints.map(f32::to_radians) }
    }

    /// The same pose with each ankle set so its foot lies at `ground_angle`
    /// (facing frame) when the rest of the chain is as posed.
    pub fn with_flat_feet(mut self, plan: &BodyPlan, ground_angle: f32) -> Pose {
        let angles = world_angles(plan, &self);
        for ankle in [joint::ANKLE_L, joint::ANKLE_R] {
            let spec = &plan.joints[ankle];
            self.joints[ankle] = wrap_angle(ground_angle - angles[spec.parent] - spec.rest_angle);
        }
        self
    }
}

/// A frame in the facing frame, placed in the world at `origin`: mirrored
/// in x when the fighter faces −x (a mirror turns angle θ into π − θ).
pub fn facing_to_world(t: Transform, facing: f32, origin: Vec2) -> Transform {
    Transform {
        p: origin + Vec2::new(facing * t.p.x, t.p.y),
        q: if facing > 0.0 { t.q } else { Rot { c: -t.q.c, s: t.q.s } },
    }
}

/// Each link's angle in the facing frame (the torso upright is π/2).
pub fn world_angles(plan: &BodyPlan, pose: &Pose) -> [f32; LINK_COUNT] {
    let mut angles = [0.0; LINK_COUNT];
    angles[0] = 0.5 * PI + pose.root;
    for (j, spec) in plan.joints.iter().enumerate() {
        angles[spec.child] = angles[spec.parent] + spec.rest_angle + pose.joints[j];
    }
    angles
}

/// Forward kinematics: each link's frame (centre of mass, orientation) in
/// the facing frame, with the torso's centre at `torso_center`.
pub fn forward_kinematics(plan: &BodyPlan, pose: &Pose, torso_center: Vec2) -> [Transform; LINK_COUNT] {
    let angles = world_angles(plan, pose);
    let mut frames = [Transform::IDENTITY; LINK_COUNT];
    frames[0] = Transform { p: torso_center, q: Rot::from_angle(angles[0]) };
    for spec in &plan.joints {
        let joint = frames[spec.parent].apply(spec.parent_anchor);
        let q = Rot::from_angle(angles[spec.child]);
        frames[spec.child] = Transform { p: joint - q.rotate(plan.links[spec.child].joint_anchor), q };
    }
    frames
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::character::skeleton::{link, Proportions};

    #[test]
    fn rest_pose_stands_straight() {
        let plan = BodyPlan::new(&Proportions::default());
        let zero = Pose { root: 0.0, joints: [0.0; JOINT_COUNT] };
        let f = forward_kinematics(&plan, &zero, Vec2::ZERO);
        // Hip at the torso's bottom, thigh and shank hanging straight below it.
        let hip_y = -0.235;
        assert!((f[link::THIGH_L].p - Vec2::new(0.0, hip_y - 0.275)).length() < 1e-5);
        assert!((f[link::SHANK_L].p - Vec2::new(0.0, hip_y - 0.55 - 0.195)).length() < 1e-5);
        // The foot points forward.
        assert!(f[link::FOOT_L].q.angle().abs() < 1e-5);
    }
}
