//! The fighter: its body as data, poses and forward kinematics, the
//! controller that balances, steps and gets it up, and the joint servos
//! that carry out its targets.

mod action;
mod control;
mod def;
mod fighter;
mod getup;
mod idle;
mod ik;
mod moves;
mod pose;
mod poses;
mod senses;
mod skeleton;
mod tuning;

pub use action::Action;
pub use control::{key_pose, Controller, Leg};
pub use def::{FighterDef, MAX_NAME};
pub(crate) use fighter::FighterState;
pub use fighter::{Drive, Fighter};
pub use getup::{at_rest, still_ticks, upside_down, Lying};
pub use moves::{KeyPose, KeyPoses, Keys, Moves, PoseName, Track};
pub use pose::{facing_to_world, forward_kinematics, world_angles, Pose};
pub use skeleton::{
    joint, link, link_index, BodyPlan, JointSpec, JointTuning, LinkSpec, Proportions, JOINT_COUNT, JOINT_NAMES,
    LINK_COUNT, LINK_NAMES,
};
pub use tuning::{Ankles, Balance, Contact, GettingUp, Kick, SlopeLean, Steps, Tuning};
