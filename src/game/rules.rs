//! Every number of the fight's rules, in one value.

use crate::game::Region;
use crate::tick::ticks;

/// The rules of a match (health points, N·s, ticks at 100 Hz).
#[derive(Clone, Debug, PartialEq)]
pub struct Rules {
    /// Health at each round's start.
    pub health: f32,
    /// Rounds a fighter must win to win the match.
    pub rounds_to_win: u32,
    /// The most rounds a match lasts (drawn rounds count for no one).
    pub max_rounds: u32,
    /// A round's fighting time, ticks (after its intro).
    pub round_ticks: u64,
    /// The intro before each round, ticks: inputs are ignored.
    pub intro_ticks: u64,
    /// The pause after a round before the next one's intro, ticks.
    pub round_over_ticks: u64,
    /// A striking link's touch must carry this normal impulse to be a hit, N·s.
    pub hit_impulse: f32,
    /// A forearm or lower leg this fast (m/s) hits even outside a strike
    /// (never a leg on a leg).
    pub strike_speed: f32,
    /// Ticks before the same link can hit again.
    pub hit_cooldown_ticks: u32,
    /// Damage per N·s of impulse, before the region's factor.
    pub damage_per_impulse: f32,
    /// The most one hit can take.
    pub max_damage: f32,
    /// Damage factor on the head.
    pub head: f32,
    /// Damage factor on the torso.
    pub torso: f32,
    /// Damage factor on a limb.
    pub limb: f32,
    /// The share of a blocked hit's damage taken (chip); it never knocks out.
    pub chip: f32,
    /// Health a knockdown costs.
    pub knockdown_cost: f32,
    /// Lying down this long loses the round, ticks.
    pub down_ticks: u64,
    /// A clean hit of at least this damage is heavy.
    pub heavy_damage: f32,
    /// Hit-stop after a light clean hit, ticks (fighting games: 7 frames at 60 Hz).
    pub hitstop_light: u32,
    /// Hit-stop after a heavy clean hit, ticks (11 frames at 60 Hz).
    pub hitstop_heavy: u32,
    /// Past this |x| of its centre of mass a fighter is out of the ring, m.
    pub stage_half_width: f32,
}

impl Rules {
    /// The damage factor of a region.
    pub fn region_factor(&self, r: Region) -> f32 {
        match r {
            Region::Head => self.head,
            Region::Torso => self.torso,
            Region::Limb => self.limb,
        }
    }
}

impl Default for Rules {
    fn default() -> Rules {
        Rules {
            health: 100.0,
            rounds_to_win: 2,
            max_rounds: 3,
            round_ticks: ticks(60.0),
            intro_ticks: ticks(1.0),
            round_over_ticks: ticks(2.0),
            hit_impulse: 2.0,
            strike_speed: 5.0,
            hit_cooldown_ticks: 20,
            damage_per_impulse: 2.0,
            max_damage: 25.0,
            head: 1.5,
            torso: 1.0,
            limb: 0.5,
            chip: 0.15,
            knockdown_cost: 10.0,
            down_ticks: ticks(5.0),
            heavy_damage: 12.0,
            hitstop_light: 12,
            hitstop_heavy: 18,
            stage_half_width: 6.0,
        }
    }
}
