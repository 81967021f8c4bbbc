//! Pose scripts: a fighter (`FighterDef`) as TOML text that people write
//! by hand, share by URL (`url`) and open from strangers. Every field is
//! optional (what a script leaves out is the default fighter's), every
//! value is range-checked (`schema`), and an error names its line and
//! column. `write` gives the canonical text: `parse(&write(d)) == Ok(d)`.

pub mod fields;
mod read;
mod schema;
pub mod url;
mod write;

use std::fmt;

use crate::character::FighterDef;
use crate::snapshot::fnv1a64;

pub use schema::{visit_def, Visitor, MAX_KEYS, MAX_KEY_TIME, ROOT_RANGE};
pub use write::number;

/// Scripts longer than this are refused unread, bytes.
pub const MAX_SCRIPT_BYTES: usize = 64 * 1024;
/// The script format's version, the first line of a written script.
pub const FORMAT: u32 = 1;

/// Why a script was refused: where (1-based line and column, in
/// characters) and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScriptError {
    /// The line, from 1.
    pub line: usize,
    /// The column, from 1, in characters.
    pub col: usize,
    /// What is wrong, for a modder.
    pub message: String,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.col, self.message)
    }
}

impl ScriptError {
    fn at(text: &str, offset: usize, message: String) -> ScriptError {
        let offset = offset.min(text.len());
        let before = &text[..text.floor_char_boundary(offset)];
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        ScriptError { line, col, message }
    }
}

/// The fighter a script describes: the default fighter with the script's
/// values in place. The first error in the text, if any, instead.
pub fn parse(text: &str) -> Result<FighterDef, ScriptError> {
    if text.len() > MAX_SCRIPT_BYTES {
        return Err(ScriptError {
            line: 1,
            col: 1,
            message: format!("the script is {} bytes; at most {MAX_SCRIPT_BYTES}", text.len()),
        });
    }
    let doc = toml_edit::Document::parse(text).map_err(|e| {
        let at = e.span().map_or(0, |s| s.start);
        ScriptError::at(text, at, e.message().trim().to_string())
    })?;
    let mut def = FighterDef::default();
    let mut found = Vec::new();
    let mut reader = read::Reader::new(doc.as_table(), String::new(), 0, &mut found);
    visit_def(&mut def, &mut reader);
    reader.finish();
    match found.into_iter().min_by_key(|f| (f.late, f.at)) {
        Some(f) => Err(ScriptError::at(text, f.at, f.message)),
        None => Ok(def),
    }
}

/// The canonical text of `def`: every field, in a fixed order.
pub fn write(def: &FighterDef) -> String {
    let mut w = write::Writer::new();
    visit_def(&mut def.clone(), &mut w);
    format!("# Knockabout fighter script, format {FORMAT}\n{}", w.finish())
}

/// The def's identity: the 64-bit FNV-1a hash of its canonical text.
pub fn def_hash(def: &FighterDef) -> u64 {
    fnv1a64(write(def).as_bytes())
}
