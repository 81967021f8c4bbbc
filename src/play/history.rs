//! The last seconds of a session, to show again (a KO in slow motion): a
//! snapshot every `SNAPSHOT_EVERY` ticks, the last few kept, and every
//! tick's buttons since the oldest. A rewind restores the snapshot before
//! the moment asked for and plays the buttons forward, so what it shows is
//! the session itself, bit for bit.

use std::collections::VecDeque;

use crate::play::Play;

/// Ticks between snapshots.
const SNAPSHOT_EVERY: u64 = 50;
/// Snapshots kept: enough to go back `SNAPSHOT_EVERY * (KEEP - 1)` ticks.
const KEEP: usize = 7;

/// A session's recent past.
#[derive(Default)]
pub struct History {
    /// (tick, `Play::snapshot` at that tick), oldest first.
    snapshots: VecDeque<(u64, Vec<u8>)>,
    /// The buttons of each tick from the oldest snapshot's on, oldest first.
    inputs: VecDeque<[u32; 2]>,
}

impl History {
    /// An empty history.
    pub fn new() -> History {
        History::default()
    }

    /// How far back a rewind can go now, ticks.
    pub fn reach(&self, play: &Play) -> u64 {
        self.snapshots.front().map_or(0, |&(t, _)| play.ticks() - t)
    }

    /// Notes `play` as it is and the buttons it is about to be ticked with.
    pub fn record(&mut self, play: &Play, buttons: [u32; 2]) {
        if play.ticks().is_multiple_of(SNAPSHOT_EVERY) || self.snapshots.is_empty() {
            self.snapshots.push_back((play.ticks(), play.snapshot()));
            if self.snapshots.len() > KEEP {
                let (dropped, _) = self.snapshots.pop_front().expect("more than KEEP");
                let oldest = self.snapshots.front().expect("KEEP > 1").0;
                self.inputs.drain(..(oldest - dropped) as usize);
            }
        }
        self.inputs.push_back(buttons);
    }

    /// `fresh` (a session of the same setup as `play`) set back `ticks`
    /// before `play`'s present, with the buttons that bring it back there;
    /// None when the history does not reach so far.
    pub fn rewind(&self, play: &Play, mut fresh: Play, ticks: u64) -> Option<Rewind> {
        let target = play.ticks().checked_sub(ticks)?;
        let (start, bytes) = self.snapshots.iter().rev().find(|(t, _)| *t <= target)?;
        fresh.restore(bytes).ok()?;
        let oldest = self.snapshots.front()?.0;
        let mut inputs: Vec<[u32; 2]> = self.inputs.iter().skip((start - oldest) as usize).copied().collect();
        let lead = (target - start) as usize;
        for &buttons in &inputs[..lead] {
            fresh.tick(buttons);
        }
        inputs.drain(..lead);
        fresh.take_events();
        Some(Rewind { play: fresh, inputs, next: 0 })
    }
}

/// A session played again from a moment in its past up to where it was.
pub struct Rewind {
    /// The session as it was, moving forward.
    pub play: Play,
    inputs: Vec<[u32; 2]>,
    next: usize,
}

impl Rewind {
    /// One tick forward; false once it has caught up (nothing more to play).
    pub fn tick(&mut self) -> bool {
        let Some(&buttons) = self.inputs.get(self.next) else { return false };
        self.play.tick(buttons);
        self.play.take_events();
        self.next += 1;
        true
    }

    /// Ticks left to play.
    pub fn left(&self) -> u64 {
        (self.inputs.len() - self.next) as u64
    }
}
