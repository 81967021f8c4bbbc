//! The measurement harness: `eval` (the controller's figures against their
//! targets), `robustness` (the same over families of trials, and CPU matches),
//! `fight` (whole matches under the rules, CPU against CPU), `soak` (hours
//! of them, shoved at random, watched for what must never happen)
//! and `bench` (the step's cost). It sits above the game and nothing in the
//! game imports it.

pub mod bench;
pub mod eval;
pub mod fight;
pub mod robustness;
pub mod soak;
