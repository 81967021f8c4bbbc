//! Reading a script: the TOML document walked by the schema, every value
//! checked where it stands, errors kept with their byte offsets.

use std::ops::Range;

use toml_edit::{Item, TableLike, Value};

use crate::character::{Keys, PoseName};
use crate::script::schema::{Visitor, MAX_KEYS, MAX_KEY_TIME};

/// A problem at a byte offset of the text.
pub struct Found {
    /// Where, bytes from the start.
    pub at: usize,
    /// What, for a modder.
    pub message: String,
    /// A consequence of another fault (a default that no longer fits): told
    /// only when nothing else is wrong.
    pub late: bool,
}

/// Reads one table of the document into the def the schema walks.
pub struct Reader<'a> {
    table: &'a dyn TableLike,
    /// The table's name as a header writes it ("" at the top).
    path: String,
    /// Where the table starts (its key's offset), for errors about it.
    at: usize,
    /// The keys the schema asked for, to name the nearest to an unknown one.
    known: Vec<&'static str>,
    found: &'a mut Vec<Found>,
}

impl<'a> Reader<'a> {
    /// A reader of `table`, called `path`, that starts at byte `at`.
    pub fn new(table: &'a dyn TableLike, path: String, at: usize, found: &'a mut Vec<Found>) -> Reader<'a> {
        Reader { table, path, at, known: Vec::new(), found }
    }

    /// Reports every key of the table the schema did not ask for.
    pub fn finish(self) {
        for (key, _) in self.table.iter() {
            if self.known.contains(&key) {
                continue;
            }
            let at = self.table.key(key).and_then(|k| k.span()).map_or(self.at, |s| s.start);
            let place = if self.path.is_empty() { "at the top".to_string() } else { format!("in [{}]", self.path) };
            let hint = nearest(key, &self.known).map(|k| format!("; did you mean `{k}`?")).unwrap_or_default();
            self.found.push(Found { at, late: false, message: format!("unknown key `{key}` {place}{hint}") });
        }
    }

    fn error(&mut self, at: Option<Range<usize>>, message: String) {
        let at = at.map_or(self.at, |s| s.start);
        self.found.push(Found { at, message, late: false });
    }

    /// The value under `key`, if the text gives one; `None` when it is
    /// absent or not a plain value (reported).
    fn value(&mut self, key: &str) -> Option<&'a Value> {
        let item = self.table.get(key)?;
        match item.as_value() {
            Some(v) => Some(v),
            None => {
                let at = self.table.key(key).and_then(|k| k.span());
                self.error(at, format!("{}: expected a value, found a table", self.name(key)));
                None
            }
        }
    }

    /// The key's full name, for messages: `joints.knee_l.kp`.
    fn name(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    fn known(&mut self, key: &'static str) {
        self.known.push(key);
    }
}

/// The nearest of `known` to `key` by edit distance, if near enough to be
/// a slip (at most a third of the key's length, at least 1).
fn nearest<'k>(key: &str, known: &[&'k str]) -> Option<&'k str> {
    let limit = (key.chars().count() / 3).max(1);
    known.iter().map(|k| (distance(key, k), *k)).filter(|(d, _)| *d <= limit).min_by_key(|(d, _)| *d).map(|(_, k)| k)
}

/// Levenshtein distance.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (prev + (ca != cb) as usize).min(row[j] + 1).min(here + 1);
            prev = here;
        }
    }
    row[b.len()]
}

/// A number, integer or float, that is finite.
fn number(v: &Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64)).filter(|x| x.is_finite())
}

/// A number as the def holds it: rounded to f32, then range-checked.
fn in_range(v: &Value, lo: f32, hi: f32) -> Result<f32, String> {
    let x = number(v).ok_or_else(|| format!("expected a number, found {}", shown(v)))?;
    let x = x as f32;
    if (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(format!("{x} is out of range {lo} to {hi}"))
    }
}

/// A value, briefly, for a message: its type, or its text if a number.
fn shown(v: &Value) -> String {
    match v {
        Value::String(_) => "a string".into(),
        Value::Integer(i) => i.value().to_string(),
        Value::Float(f) => f.value().to_string(),
        Value::Boolean(_) => "true or false".into(),
        Value::Datetime(_) => "a date".into(),
        Value::Array(_) => "an array".into(),
        Value::InlineTable(_) => "a table".into(),
    }
}

/// "#rrggbb" as 0xRRGGBB.
fn colour(text: &str) -> Option<u32> {
    let hex = text.strip_prefix('#')?;
    (hex.len() == 6 && hex.bytes().all(|b| b.is_ascii_hexdigit())).then(|| u32::from_str_radix(hex, 16).ok())?
}

impl Visitor for Reader<'_> {
    fn num(&mut self, key: &'static str, v: &mut f32, lo: f32, hi: f32) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        match in_range(value, lo, hi) {
            Ok(x) => *v = x,
            Err(e) => self.error(value.span(), format!("{}: {e}", self.name(key))),
        }
    }

    fn int(&mut self, key: &'static str, v: &mut u32, lo: u32, hi: u32) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        match value.as_integer() {
            Some(i) if (lo as i64..=hi as i64).contains(&i) => *v = i as u32,
            Some(i) => self.error(value.span(), format!("{}: {i} is out of range {lo} to {hi}", self.name(key))),
            None => {
                self.error(value.span(), format!("{}: expected a whole number, found {}", self.name(key), shown(value)))
            }
        }
    }

    fn flag(&mut self, key: &'static str, v: &mut bool) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        match value.as_bool() {
            Some(b) => *v = b,
            None => {
                self.error(value.span(), format!("{}: expected true or false, found {}", self.name(key), shown(value)))
            }
        }
    }

    fn text(&mut self, key: &'static str, v: &mut String, max_chars: usize) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        match value.as_str() {
            Some(s) if s.chars().count() > max_chars => {
                self.error(value.span(), format!("{}: at most {max_chars} characters", self.name(key)))
            }
            Some(s) if s.chars().any(char::is_control) => {
                self.error(value.span(), format!("{}: no control characters", self.name(key)))
            }
            Some(s) => *v = s.to_string(),
            None => self.error(value.span(), format!("{}: expected a string, found {}", self.name(key), shown(value))),
        }
    }

    fn colours(&mut self, key: &'static str, v: &mut [u32; 2]) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        let parsed: Option<Vec<u32>> =
            value.as_array().map(|a| a.iter().map(|c| c.as_str().and_then(colour)).collect()).unwrap_or(None);
        match parsed {
            Some(c) if c.len() == 2 => *v = [c[0], c[1]],
            _ => self.error(
                value.span(),
                format!("{}: expected two colours like [\"#d6453d\", \"#3d7bd6\"]", self.name(key)),
            ),
        }
    }

    fn choice(&mut self, key: &'static str, v: &mut usize, names: &[&'static str]) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        match value.as_str().map(|s| names.iter().position(|n| *n == s)) {
            Some(Some(i)) => *v = i,
            _ => {
                let given = value.as_str().map_or_else(|| shown(value), |s| format!("{s:?}"));
                let msg = format!("{}: {given} is not one of {}", self.name(key), names.join(", "));
                self.error(value.span(), msg)
            }
        }
    }

    fn angles(&mut self, key: &'static str, v: &mut [f32; 12], ranges: &[(f32, f32); 12]) {
        self.known(key);
        let what = |i: usize| if i == 0 { "root" } else { crate::character::JOINT_NAMES[i - 1] };
        if self.table.get(key).is_none() {
            // Left as it is, the pose must still fit limits the script narrowed.
            let bad = v.iter().zip(ranges).position(|(&a, &(lo, hi))| !(lo..=hi).contains(&a));
            if let Some(i) = bad {
                let (lo, hi) = ranges[i];
                let msg = format!(
                    "{}, {}: the default {} is outside the limits {lo} to {hi}; give this pose too",
                    self.name(key),
                    what(i),
                    v[i]
                );
                self.found.push(Found { at: self.at, message: msg, late: true });
            }
            return;
        }
        let Some(value) = self.value(key) else { return };
        let Some(array) = value.as_array().filter(|a| a.len() == 12) else {
            let msg = format!("{}: expected 12 angles (root, then the 11 joints in order), degrees", self.name(key));
            return self.error(value.span(), msg);
        };
        let mut out = *v;
        for (i, (x, &(lo, hi))) in array.iter().zip(ranges).enumerate() {
            match in_range(x, lo, hi) {
                Ok(a) => out[i] = a,
                Err(e) => {
                    let what =
                        if i == 0 { "root".to_string() } else { crate::character::JOINT_NAMES[i - 1].to_string() };
                    return self.error(x.span(), format!("{}, {what}: {e}", self.name(key)));
                }
            }
        }
        *v = out;
    }

    fn keys(&mut self, key: &'static str, v: &mut Keys) {
        self.known(key);
        let Some(value) = self.value(key) else { return };
        let name = self.name(key);
        let shape = format!("{name}: expected 1 to {MAX_KEYS} keys like [[0.12, \"jab\"], [0.38, \"stand\"]]");
        let Some(array) = value.as_array().filter(|a| (1..=MAX_KEYS).contains(&a.len())) else {
            return self.error(value.span(), shape);
        };
        let mut out = Keys::new();
        let mut last = 0.0;
        for item in array.iter() {
            let pair = item.as_array().filter(|p| p.len() == 2);
            let (Some(t), Some(p)) = (pair.and_then(|p| p.get(0)), pair.and_then(|p| p.get(1))) else {
                return self.error(item.span(), shape);
            };
            let t = match in_range(t, 0.0, MAX_KEY_TIME) {
                Ok(x) if x > last => x,
                Ok(x) if out.is_empty() => {
                    return self.error(item.span(), format!("{name}: the first key must come after 0 s, not at {x} s"))
                }
                Ok(x) => return self.error(item.span(), format!("{name}: the key at {x} s must come after {last} s")),
                Err(e) => return self.error(t.span(), format!("{name}: a key's time: {e}")),
            };
            let Some(pose) = p.as_str().and_then(PoseName::from_name) else {
                let names: Vec<&str> = PoseName::ALL.iter().map(|n| n.name()).collect();
                let given = p.as_str().map_or_else(|| shown(p), |s| format!("{s:?}"));
                return self.error(p.span(), format!("{name}: {given} is not a pose; poses are {}", names.join(", ")));
            };
            out.push((t, pose));
            last = t;
        }
        *v = out;
    }

    fn table(&mut self, key: &'static str, _inline: bool, body: &mut dyn FnMut(&mut dyn Visitor)) {
        self.known(key);
        let path = self.name(key);
        let Some(item) = self.table.get(key) else {
            // Absent: its fields keep their values, but still meet rules
            // that depend on fields read before (a pose within new limits).
            let empty = toml_edit::Table::new();
            let mut child = Reader::new(&empty, path, self.at, self.found);
            return body(&mut child);
        };
        let at = self.table.key(key).and_then(|k| k.span()).map_or(self.at, |s| s.start);
        let Some(table) = item.as_table_like().filter(|_| !matches!(item, Item::ArrayOfTables(_))) else {
            return self.found.push(Found { at, late: false, message: format!("{path}: expected a table") });
        };
        let mut child = Reader::new(table, path, at, self.found);
        body(&mut child);
        child.finish();
    }

    fn check(&mut self, key: &'static str, ok: bool, message: &str) {
        if !ok {
            let at = self.table.key(key).and_then(|k| k.span());
            let msg = format!("{}: {message}", self.name(key));
            self.error(at, msg);
        }
    }
}
