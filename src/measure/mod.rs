//! The measurement harness: `eval` (the controller's figures against their
//! targets), `robustness` (the same over families of trials, and CPU matches)
//! and `bench` (the step's cost). It sits above the game and nothing in the
//! game imports it.

pub mod bench;
pub mod eval;
pub mod robustness;
