//! A small deterministic 2D rigid-body engine: capsules, boxes and circles,
//! revolute joints with limits and PD servos, a polyline ground.

mod body;
pub mod collide;
mod contact;
mod joint;
mod shape;
mod solver;
mod terrain;
mod world;

pub use body::{Body, BodyDef, BodyId};
pub use joint::{Joint, JointDef, JointId, JointMotor, MotorModel};
pub use shape::{Aabb, Shape};
pub use solver::{Softness, WorldConfig};
pub use terrain::{Terrain, TerrainKind, GROUND_HALF_WIDTH};
pub use world::World;
