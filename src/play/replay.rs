//! Replays: a session's setup (mode, stage, CPU seed and level, both
//! fighters' scripts) and every tick's held buttons, run-length coded, with
//! the hash the session ended on. Playing one re-simulates it bit for bit;
//! a replay of another format, a corrupt or a truncated one is refused with
//! the reason. A short one travels in a link: `#r=1.<base64url of its
//! raw-deflated JSON>`.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::game::Stage;
use crate::play::{button, Level, Mode, Play};
use crate::script;
use crate::script::url::LinkFormat;

/// The replay format's version (2: the stage).
pub const REPLAY_FORMAT: u32 = 2;
/// The replay link format's version: the part of the value before the '.'.
pub const REPLAY_LINK_VERSION: &str = "1";
/// The longest replay link value (after `#r=`), characters; a longer
/// replay is shared as a file.
pub const MAX_REPLAY_LINK: usize = 8000;
/// The most a replay link may inflate to, bytes.
pub const MAX_LINK_INFLATED: usize = 1 << 20;
/// Replays longer than this are refused unread, bytes.
pub const MAX_REPLAY_BYTES: usize = 1 << 22;
/// The longest replay, ticks (an hour).
pub const MAX_REPLAY_TICKS: u64 = 360_000;

/// A recorded session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Replay {
    /// `REPLAY_FORMAT` when written.
    pub format: u32,
    /// cpu, versus or training.
    pub mode: String,
    /// flat, slope or bumps.
    pub stage: String,
    /// The CPU opponent's seed.
    pub cpu_seed: u64,
    /// Its level: easy, normal or hard.
    pub cpu_level: String,
    /// Player 1's and player 2's fighters, as scripts.
    pub fighters: [String; 2],
    /// Runs of held buttons: [ticks, player 1's, player 2's].
    pub inputs: Vec<[u64; 3]>,
    /// Ticks played.
    pub ticks: u64,
    /// The session's hash at the end (`Play::hash`), hex.
    pub hash: String,
}

/// Records a session as it is played.
pub struct Recorder {
    replay: Replay,
}

impl Recorder {
    /// Starts a record of `play` from its start: its mode, stage and CPU,
    /// between the fighters `scripts` describe.
    pub fn new(play: &Play, cpu_seed: u64, scripts: [String; 2]) -> Recorder {
        let replay = Replay {
            format: REPLAY_FORMAT,
            mode: play.mode().name().into(),
            stage: play.stage().name().into(),
            cpu_seed,
            cpu_level: play.cpu_level().name.into(),
            fighters: scripts,
            inputs: Vec::new(),
            ticks: 0,
            hash: String::new(),
        };
        Recorder { replay }
    }

    /// One tick's held buttons.
    pub fn push(&mut self, buttons: [u32; 2]) {
        let [a, b] = buttons.map(u64::from);
        match self.replay.inputs.last_mut() {
            Some(run) if run[1] == a && run[2] == b => run[0] += 1,
            _ => self.replay.inputs.push([1, a, b]),
        }
        self.replay.ticks += 1;
    }

    /// The replay, ending on `play`'s state.
    pub fn finish(mut self, play: &Play) -> Replay {
        self.replay.hash = format!("{:016x}", play.hash());
        self.replay
    }

    /// The replay so far, ending on `play`'s state; recording goes on.
    pub fn snapshot(&self, play: &Play) -> Replay {
        Replay { hash: format!("{:016x}", play.hash()), ..self.replay.clone() }
    }
}

impl Replay {
    /// A replay from its JSON text, checked: format, sizes, buttons, scripts.
    pub fn parse(text: &str) -> Result<Replay, String> {
        if text.len() > MAX_REPLAY_BYTES {
            return Err(format!("the replay is {} bytes; at most {MAX_REPLAY_BYTES}", text.len()));
        }
        let r: Replay = serde_json::from_str(text).map_err(|e| format!("not a replay: {e}"))?;
        if r.format != REPLAY_FORMAT {
            return Err(format!("a replay of format {}; this build plays format {REPLAY_FORMAT}", r.format));
        }
        Mode::from_name(&r.mode).ok_or_else(|| format!("unknown mode {:?}", r.mode))?;
        Stage::from_name(&r.stage).ok_or_else(|| format!("unknown stage {:?}", r.stage))?;
        Level::from_name(&r.cpu_level).ok_or_else(|| format!("unknown CPU level {:?}", r.cpu_level))?;
        if r.ticks > MAX_REPLAY_TICKS {
            return Err(format!("{} ticks; at most {MAX_REPLAY_TICKS}", r.ticks));
        }
        let all = (1u64 << button::BUTTON_NAMES.len()) - 1;
        let mut total = 0u64;
        for run in &r.inputs {
            if run[0] == 0 || run[1] & !all != 0 || run[2] & !all != 0 {
                return Err(format!("a bad run of inputs {run:?}"));
            }
            total = total.saturating_add(run[0]);
        }
        if total != r.ticks {
            return Err(format!("the inputs cover {total} ticks of {} (cut short?)", r.ticks));
        }
        if r.hash.len() != 16 || u64::from_str_radix(&r.hash, 16).is_err() {
            return Err("the replay's hash is not 16 hex digits".into());
        }
        for (i, s) in r.fighters.iter().enumerate() {
            script::parse(s).map_err(|e| format!("fighter {}: {e}", i + 1))?;
        }
        Ok(r)
    }

    /// The replay as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a replay serialises")
    }

    /// Plays it again from the start; the session at its end.
    pub fn play(&self) -> Result<Play, String> {
        let mut play = self.session()?;
        for &[n, a, b] in &self.inputs {
            for _ in 0..n {
                play.tick([a as u32, b as u32]);
            }
        }
        Ok(play)
    }

    /// The session as it began: its mode, fighters and CPU.
    pub fn session(&self) -> Result<Play, String> {
        let mode = Mode::from_name(&self.mode).ok_or_else(|| format!("unknown mode {:?}", self.mode))?;
        let def =
            |i: usize| script::parse(&self.fighters[i]).map(Arc::new).map_err(|e| format!("fighter {}: {e}", i + 1));
        let stage = Stage::from_name(&self.stage).ok_or_else(|| format!("unknown stage {:?}", self.stage))?;
        let mut play = Play::with_defs(mode, [def(0)?, def(1)?]).on_stage(stage);
        let level =
            Level::from_name(&self.cpu_level).ok_or_else(|| format!("unknown CPU level {:?}", self.cpu_level))?;
        play.set_cpu(self.cpu_seed, level);
        Ok(play)
    }

    /// The replay as a link value (`1.<base64url>`, after `#r=`), or why
    /// it is too long for one.
    pub fn to_link(&self) -> Result<String, String> {
        let value = link_format(&link_dictionary()).seal(&self.to_json());
        if value.len() > MAX_REPLAY_LINK {
            return Err(format!(
                "this replay would make a link of {} characters, over {MAX_REPLAY_LINK}: save it as a file",
                value.len()
            ));
        }
        Ok(value)
    }

    /// The replay a link value carries, checked as `parse` checks a file,
    /// or why it cannot be read.
    pub fn from_link(value: &str) -> Result<Replay, String> {
        Replay::parse(&link_format(&link_dictionary()).open(value)?)
    }

    /// Whether playing it again ends on its recorded hash.
    pub fn verify(&self) -> Result<bool, String> {
        Ok(format!("{:016x}", self.play()?.hash()) == self.hash)
    }
}

/// Replay links, version 1, with the dictionary `link_dictionary` gives.
fn link_format(dictionary: &[u8]) -> LinkFormat<'_> {
    LinkFormat {
        what: "the replay link",
        version: REPLAY_LINK_VERSION,
        dictionary,
        max_encoded: MAX_REPLAY_LINK,
        max_inflated: MAX_LINK_INFLATED,
    }
}

/// Version 1's preset dictionary for replay links: the scripts' link
/// dictionary as a JSON string, as a replay's scripts appear in it.
fn link_dictionary() -> Vec<u8> {
    serde_json::to_string(script::url::DICTIONARY).expect("a string serialises").into_bytes()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_replay_link_dictionary_never_changes() {
        assert_eq!(crate::snapshot::fnv1a64(&link_dictionary()), 4997059052876925870);
    }
}
