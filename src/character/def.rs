//! The fighter as one value: everything that makes a fighter, and nothing
//! about where it stands or what it is doing. A script (`script`) reads and
//! writes it; the arena builds each fighter from its own.

use std::sync::{Arc, OnceLock};

use crate::character::moves::Moves;
use crate::character::skeleton::Proportions;
use crate::character::tuning::Tuning;
use crate::physics::MotorModel;

/// A fighter's definition. `FighterDef::default()` is the default 60 kg
/// fighter (the seed's), every part of it its part's `Default`.
#[derive(Clone, Debug, PartialEq)]
pub struct FighterDef {
    /// What the page calls it (plain text, at most `MAX_NAME` characters).
    pub name: String,
    /// Its colour as 0xRRGGBB when it plays as player 1, and as player 2.
    pub colours: [u32; 2],
    /// The body: links' lengths, radii and masses; joints' limits, gains
    /// and strengths.
    pub body: Proportions,
    /// The joint servos' torque law.
    pub servo: MotorModel,
    /// The controller's tuning: balance, steps, kick, get-up, ankles, contact.
    pub tuning: Tuning,
    /// The key poses and the moves' key-pose tracks.
    pub moves: Moves,
}

/// The longest name a fighter may have, in characters.
pub const MAX_NAME: usize = 40;

impl Default for FighterDef {
    fn default() -> FighterDef {
        FighterDef {
            name: "Knockabout".into(),
            colours: [0xd6453d, 0x3d7bd6],
            body: Proportions::default(),
            servo: MotorModel::StablePd,
            tuning: Tuning::default(),
            moves: Moves::default(),
        }
    }
}

impl FighterDef {
    /// The default fighter, built once and shared.
    pub fn shared_default() -> Arc<FighterDef> {
        static DEFAULT: OnceLock<Arc<FighterDef>> = OnceLock::new();
        DEFAULT.get_or_init(|| Arc::new(FighterDef::default())).clone()
    }

    /// This def with the servo law `servo`.
    pub fn with_servo(&self, servo: MotorModel) -> FighterDef {
        FighterDef { servo, ..self.clone() }
    }
}
