#![warn(missing_docs)]
//! Knockabout: a physics-based fighting game. Two articulated capsule
//! fighters move only through joint torques; everything else is physics.
//!
//! Data flows one way: scenario/inputs → arena (controllers → physics) →
//! report or draw list. The core has no platform code; `web` is the thin
//! wasm-bindgen surface.
//!
//! The step's phases and the controller's parts carry
//! `#[cfg_attr(target_arch = "wasm32", inline(never))]`: V8 runs a wasm
//! function on baseline code until TurboFan has compiled all of it, and
//! inlined into one 28 KB step they took it 0.1–0.2 s, 2 700–5 000 steps
//! in (`make bench`'s warm-up line). Apart, the largest is 11 KB and all
//! are optimised within the first 1 000 steps. Natively they still inline.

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
