//! The fighter: skeleton as data, poses and forward kinematics, and the
//! joint servos that hold a pose.

mod action;
mod control;
mod fighter;
mod getup;
mod idle;
mod ik;
mod pose;
mod poses;
mod senses;
mod skeleton;

pub use action::Action;
pub use control::{key_pose, Controller, Leg};
pub use fighter::{Drive, Fighter};
pub use getup::{at_rest, still_ticks, upside_down, Lying};
pub use pose::{facing_to_world, forward_kinematics, world_angles, Pose};
pub use skeleton::{
    joint, link, link_index, BodyPlan, JointSpec, JointTuning, LinkSpec, Proportions, JOINT_COUNT, JOINT_NAMES,
    LINK_COUNT, LINK_NAMES,
};
