//! Writing a script: the canonical text of a def, fields in the schema's
//! order, numbers written so that they read back to the same bits.

use crate::character::Keys;
use crate::script::schema::Visitor;

/// Writes one table: its own `key = value` lines, then its sub-tables.
pub struct Writer {
    /// The table's dotted name ("" at the top).
    path: String,
    /// Written on one line as `{ k = v, ... }` inside its parent.
    inline: bool,
    /// The table's own values, `key = value` each.
    values: Vec<String>,
    /// Its sub-tables, headers and all.
    tables: String,
}

impl Writer {
    /// A writer of the top table.
    pub fn new() -> Writer {
        Writer { path: String::new(), inline: false, values: Vec::new(), tables: String::new() }
    }

    /// The text written.
    pub fn finish(self) -> String {
        let mut out = String::new();
        for v in &self.values {
            out.push_str(v);
            out.push('\n');
        }
        out + &self.tables
    }

    fn put(&mut self, key: &str, value: String) {
        self.values.push(format!("{key} = {value}"));
    }
}

/// A number as its shortest text that reads back to the same `f32`:
/// whole numbers without a fraction (TOML integers, read as numbers too).
pub fn number(x: f32) -> String {
    if x == x.trunc() && x.abs() < 1e6 && !(x == 0.0 && x.is_sign_negative()) {
        format!("{}", x as i32)
    } else {
        // Debug writes the shortest round-tripping digits.
        format!("{x:?}")
    }
}

/// A TOML basic string.
fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out + "\""
}

impl Visitor for Writer {
    fn num(&mut self, key: &'static str, v: &mut f32, _: f32, _: f32) {
        self.put(key, number(*v));
    }

    fn int(&mut self, key: &'static str, v: &mut u32, _: u32, _: u32) {
        self.put(key, v.to_string());
    }

    fn flag(&mut self, key: &'static str, v: &mut bool) {
        self.put(key, v.to_string());
    }

    fn text(&mut self, key: &'static str, v: &mut String, _: usize) {
        self.put(key, quoted(v));
    }

    fn colours(&mut self, key: &'static str, v: &mut [u32; 2]) {
        self.put(key, format!("[\"#{:06x}\", \"#{:06x}\"]", v[0], v[1]));
    }

    fn choice(&mut self, key: &'static str, v: &mut usize, names: &[&'static str]) {
        self.put(key, quoted(names[*v]));
    }

    fn angles(&mut self, key: &'static str, v: &mut [f32; 12], _: &[(f32, f32); 12]) {
        let list: Vec<String> = v.iter().map(|&a| number(a)).collect();
        self.put(key, format!("[{}]", list.join(", ")));
    }

    fn keys(&mut self, key: &'static str, v: &mut Keys) {
        let list: Vec<String> = v.iter().map(|(t, p)| format!("[{}, {}]", number(*t), quoted(p.name()))).collect();
        self.put(key, format!("[{}]", list.join(", ")));
    }

    fn table(&mut self, key: &'static str, inline: bool, body: &mut dyn FnMut(&mut dyn Visitor)) {
        let path = if self.path.is_empty() { key.to_string() } else { format!("{}.{key}", self.path) };
        let mut child = Writer { path, inline: inline || self.inline, values: Vec::new(), tables: String::new() };
        body(&mut child);
        if child.inline {
            self.put(key, format!("{{ {} }}", child.values.join(", ")));
        } else {
            if !child.values.is_empty() {
                self.tables.push_str(&format!("\n[{}]\n", child.path));
                for v in &child.values {
                    self.tables.push_str(v);
                    self.tables.push('\n');
                }
            }
            self.tables.push_str(&child.tables);
        }
    }

    fn check(&mut self, _: &'static str, _: bool, _: &str) {}
}
