#![warn(missing_docs)]
//! Knockabout: a physics-based fighting game. Two articulated capsule
//! fighters move only through joint torques; everything else is physics.
//!
//! Data flows one way: scenario/inputs → arena (controllers → physics) →
//! report or draw list. The core has no platform code; `web` is the thin
//! wasm-bindgen surface.

pub mod arena;
pub mod character;
pub mod game;
pub mod input;
pub mod math;
pub mod measure;
pub mod physics;
pub mod play;
pub mod render;
pub mod rng;
pub mod scenario;
pub mod script;
pub mod snapshot;
pub mod tick;
#[cfg(target_arch = "wasm32")]
mod web;

pub use arena::{Arena, Spawn};
pub use scenario::{run_json, Report, Scenario, ScenarioError};
