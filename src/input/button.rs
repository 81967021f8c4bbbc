//! The buttons a player holds: one bit each in a tick's input mask.

/// Button bits, one per entry of `BUTTON_NAMES`; the page builds its masks
/// from the names, so this order is the only place they are defined.
pub const BUTTON_NAMES: [&str; 9] = ["left", "right", "up", "down", "jab", "upper", "kick", "protect", "push"];
/// Towards −x on screen.
pub const LEFT: u32 = 1 << 0;
/// Towards +x on screen.
pub const RIGHT: u32 = 1 << 1;
/// Jump.
pub const UP: u32 = 1 << 2;
/// Crouch (with `PROTECT`: duck).
pub const DOWN: u32 = 1 << 3;
/// Jab.
pub const JAB: u32 = 1 << 4;
/// Uppercut.
pub const UPPER: u32 = 1 << 5;
/// Kick.
pub const KICK: u32 = 1 << 6;
/// Guard (with a direction: lean; with `DOWN`: duck).
pub const PROTECT: u32 = 1 << 7;
/// The training shove: in training mode, pressing it shoves the other fighter.
pub const PUSH: u32 = 1 << 8;
