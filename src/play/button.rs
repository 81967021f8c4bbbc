//! The buttons a player holds: one bit each in a tick's input mask.

/// Button bits, one per entry of `BUTTON_NAMES`; the page builds its masks
/// from the names, so this order is the only place they are defined.
pub const BUTTON_NAMES: [&str; 9] = ["left", "right", "up", "down", "jab", "upper", "kick", "protect", "push"];
pub const LEFT: u32 = 1 << 0;
pub const RIGHT: u32 = 1 << 1;
pub const UP: u32 = 1 << 2;
pub const DOWN: u32 = 1 << 3;
pub const JAB: u32 = 1 << 4;
pub const UPPER: u32 = 1 << 5;
pub const KICK: u32 = 1 << 6;
pub const PROTECT: u32 = 1 << 7;
pub const PUSH: u32 = 1 << 8;
