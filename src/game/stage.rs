//! The stages a match is played on: part of its setup, and of its replay.

use crate::physics::TerrainKind;

/// A match's ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Level ground.
    Flat,
    /// Ground rising gently towards +x: player 1 fights uphill.
    Slope,
    /// Low, smooth bumps.
    Bumps,
}

impl Stage {
    /// Every stage, in the order the title screen offers them.
    pub const ALL: [Stage; 3] = [Stage::Flat, Stage::Slope, Stage::Bumps];

    /// Its name: `flat`, `slope` or `bumps`.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Flat => "flat",
            Stage::Slope => "slope",
            Stage::Bumps => "bumps",
        }
    }

    /// The stage named `name`, if any.
    pub fn from_name(name: &str) -> Option<Stage> {
        Stage::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Its index in `ALL` (for snapshots).
    pub fn index(self) -> u8 {
        self as u8
    }

    /// Its ground: a slope and bumps well within those the fighter is
    /// measured on (`knockabout robustness` to ±15°; the bumps scenario).
    pub fn terrain(self) -> TerrainKind {
        match self {
            Stage::Flat => TerrainKind::Flat,
            Stage::Slope => TerrainKind::Slope { degrees: 4.0 },
            Stage::Bumps => TerrainKind::Bumps { height: 0.05, seed: 7 },
        }
    }
}
