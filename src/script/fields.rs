//! Every number of a def by its dotted key (`joints.knee_l.kp`,
//! `poses.jab.elbow_l`), with its range: what the page's sliders list and set.

use serde::Serialize;

use crate::character::{FighterDef, Keys};
use crate::script::schema::{visit_def, Visitor};

/// One number of a def.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// Its dotted key; a pose's angle is `poses.POSE.JOINT` (`root` for the
    /// torso's lean).
    pub key: String,
    /// Its value.
    pub value: f32,
    /// Its range.
    pub lo: f32,
    /// See `lo`.
    pub hi: f32,
}

/// Walks a def keeping the dotted path; `on` sees each number.
struct Numbers<'f> {
    path: Vec<&'static str>,
    on: &'f mut dyn FnMut(String, &mut f32, f32, f32),
}

impl Numbers<'_> {
    fn key(&self, last: &str) -> String {
        let mut k = self.path.join(".");
        if !k.is_empty() {
            k.push('.');
        }
        k + last
    }
}

impl Visitor for Numbers<'_> {
    fn num(&mut self, key: &'static str, v: &mut f32, lo: f32, hi: f32) {
        let k = self.key(key);
        (self.on)(k, v, lo, hi);
    }
    fn int(&mut self, key: &'static str, v: &mut u32, lo: u32, hi: u32) {
        let mut x = *v as f32;
        let k = self.key(key);
        (self.on)(k, &mut x, lo as f32, hi as f32);
        *v = x.round().clamp(lo as f32, hi as f32) as u32;
    }
    fn flag(&mut self, _: &'static str, _: &mut bool) {}
    fn text(&mut self, _: &'static str, _: &mut String, _: usize) {}
    fn colours(&mut self, _: &'static str, _: &mut [u32; 2]) {}
    fn choice(&mut self, _: &'static str, _: &mut usize, _: &[&'static str]) {}
    fn angles(&mut self, key: &'static str, v: &mut [f32; 12], ranges: &[(f32, f32); 12]) {
        for (i, (a, &(lo, hi))) in v.iter_mut().zip(ranges).enumerate() {
            let joint = if i == 0 { "root" } else { crate::character::JOINT_NAMES[i - 1] };
            let k = format!("{}.{joint}", self.key(key));
            (self.on)(k, a, lo, hi);
        }
    }
    fn keys(&mut self, _: &'static str, _: &mut Keys) {}
    fn table(&mut self, key: &'static str, _: bool, body: &mut dyn FnMut(&mut dyn Visitor)) {
        self.path.push(key);
        body(self);
        self.path.pop();
    }
    fn check(&mut self, _: &'static str, _: bool, _: &str) {}
}

/// Every number of `def`, in the script's order.
pub fn fields(def: &FighterDef) -> Vec<Field> {
    let mut out = Vec::new();
    let mut on = |key, v: &mut f32, lo, hi| out.push(Field { key, value: *v, lo, hi });
    visit_def(&mut def.clone(), &mut Numbers { path: Vec::new(), on: &mut on });
    out
}

/// `def` with the number at `key` set to `value`; an unknown key, a value
/// out of its range, or one that breaks a rule between fields (a pose
/// beyond narrowed limits) is refused with the reason.
pub fn set_field(def: &FighterDef, key: &str, value: f32) -> Result<FighterDef, String> {
    let mut out = def.clone();
    let mut found = None;
    let mut on = |k: String, v: &mut f32, lo: f32, hi: f32| {
        if k == key {
            found = Some((lo, hi));
            if (lo..=hi).contains(&value) {
                *v = value;
            }
        }
    };
    visit_def(&mut out, &mut Numbers { path: Vec::new(), on: &mut on });
    match found {
        None => Err(format!("no number called `{key}`")),
        Some((lo, hi)) if !(lo..=hi).contains(&value) => Err(format!("{key}: {value} is out of range {lo} to {hi}")),
        Some(_) => crate::script::parse(&crate::script::write(&out)).map_err(|e| e.message),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_number_is_listed_and_can_be_set_within_its_range() {
        let d = FighterDef::default();
        let all = fields(&d);
        assert!(all.len() > 300, "{}", all.len());
        let kp = all.iter().find(|f| f.key == "joints.knee_l.kp").unwrap();
        assert_eq!((kp.value, kp.lo, kp.hi), (1500.0, 0.0, 5000.0));
        let set = set_field(&d, "joints.knee_l.kp", 1800.0).unwrap();
        assert_eq!(set.body.joints[6].kp, 1800.0);
        assert!(set_field(&d, "joints.knee_l.kp", 9000.0).unwrap_err().contains("out of range"));
        assert!(set_field(&d, "joints.knee_l.kpp", 1.0).unwrap_err().contains("no number"));
        let jab = set_field(&d, "poses.jab.shoulder_l", 90.0).unwrap();
        assert_eq!(jab.moves.poses.jab[2], 90.0);
        // Narrowing a limit past a pose that uses it is refused.
        assert!(set_field(&d, "joints.shoulder_l.max", 20.0).is_err());
    }
}
