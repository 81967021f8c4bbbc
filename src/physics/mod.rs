//! A small deterministic 2D rigid-body engine: capsules, boxes and circles,
//! revolute joints with limits and PD servos, a polyline ground.

mod body;
pub mod collide;
mod contact;
mod joint;
mod shape;
mod soft;
mod terrain;
mod world;

pub use body::{Body, BodyDef, BodyId};
pub use joint::{Joint, JointDef, JointId, JointMotor, MotorModel};
pub use shape::{Aabb, Shape};
pub use soft::Softness;
pub use terrain::Terrain;
pub use world::{World, WorldConfig};
