//! Pose scripts: the canonical writer round-trips, the parser is strict
//! and says where (the corpus in tests/scripts/bad/), links carry scripts
//! and refuse damage, nothing a stranger sends panics (a bounded fuzz run;
//! `make fuzz` runs longer), and no script that parses blows up the world.

use std::sync::Arc;

use knockabout::arena::{Arena, Spawn};
use knockabout::character::{Action, FighterDef, Keys, PoseName};
use knockabout::physics::Terrain;
use knockabout::rng::Rng;
use knockabout::script::{self, url, visit_def, Visitor, MAX_KEYS};

/// Sets every field of a def: each number at `frac` of the way through its
/// range (or, with `rng`, at a random place in the middle of it).
struct Set<'a> {
    frac: f32,
    rng: Option<&'a mut Rng>,
}

impl Set<'_> {
    fn at(&mut self, lo: f32, hi: f32) -> f32 {
        let f = match self.rng.as_mut() {
            Some(r) => r.range(0.3, 0.7),
            None => self.frac,
        };
        (lo + f * (hi - lo)).clamp(lo, hi)
    }
}

impl Visitor for Set<'_> {
    fn num(&mut self, _: &'static str, v: &mut f32, lo: f32, hi: f32) {
        *v = self.at(lo, hi);
    }
    fn int(&mut self, _: &'static str, v: &mut u32, lo: u32, hi: u32) {
        *v = self.at(lo as f32, hi as f32).round() as u32;
    }
    fn flag(&mut self, _: &'static str, v: &mut bool) {
        *v = self.at(0.0, 1.0) > 0.5;
    }
    fn text(&mut self, _: &'static str, v: &mut String, _: usize) {
        *v = format!("Tester \"{}\" \\ é", self.at(0.0, 100.0));
    }
    fn colours(&mut self, _: &'static str, v: &mut [u32; 2]) {
        *v = [self.at(0.0, 16_777_215.0) as u32, 0x00ff00];
    }
    fn choice(&mut self, _: &'static str, v: &mut usize, names: &[&'static str]) {
        *v = (self.at(0.0, names.len() as f32 - 1.0).round() as usize).min(names.len() - 1);
    }
    fn angles(&mut self, _: &'static str, v: &mut [f32; 12], ranges: &[(f32, f32); 12]) {
        for (a, &(lo, hi)) in v.iter_mut().zip(ranges) {
            *a = self.at(lo, hi);
        }
    }
    fn keys(&mut self, _: &'static str, v: &mut Keys) {
        let n = v.len().clamp(1, MAX_KEYS);
        let step = self.at(0.05, 0.3);
        *v = (0..n).map(|i| (step * (i + 1) as f32, PoseName::ALL[(i * 7) % PoseName::ALL.len()])).collect();
    }
    fn table(&mut self, _: &'static str, _: bool, body: &mut dyn FnMut(&mut dyn Visitor)) {
        body(self);
    }
    fn check(&mut self, _: &'static str, _: bool, _: &str) {}
}

fn set(frac: f32) -> FighterDef {
    let mut d = FighterDef::default();
    visit_def(&mut d, &mut Set { frac, rng: None });
    d
}

#[test]
fn the_default_fighter_round_trips_and_writes_stably() {
    let d = FighterDef::default();
    let text = script::write(&d);
    assert_eq!(script::parse(&text), Ok(d.clone()));
    assert_eq!(script::write(&script::parse(&text).unwrap()), text);
    // An empty script is the default fighter.
    assert_eq!(script::parse(""), Ok(d));
}

#[test]
fn edited_scripts_round_trip_bit_for_bit() {
    let mut rng = Rng::new(7);
    for _ in 0..50 {
        let mut d = FighterDef::default();
        visit_def(&mut d, &mut Set { frac: 0.0, rng: Some(&mut rng) });
        let text = script::write(&d);
        let back = script::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back, d, "{text}");
        assert_eq!(script::write(&back), text);
    }
}

#[test]
fn a_short_script_changes_only_what_it_names() {
    // The README's minimal example: a heavier fighter with a faster jab.
    let text = "name = \"Heavy\"\n\
                [body]\n\
                torso = { mass = 25 }\n\
                [moves.jab]\n\
                keys = [[0.08, \"jab\"], [0.16, \"jab\"], [0.3, \"stand\"]]\n";
    let d = script::parse(text).unwrap();
    let mut want = FighterDef { name: "Heavy".into(), ..FighterDef::default() };
    want.body.torso.1 = 25.0;
    want.moves.jab.keys = vec![(0.08, PoseName::Jab), (0.16, PoseName::Jab), (0.3, PoseName::Stand)];
    assert_eq!(d, want);
    assert_ne!(script::def_hash(&d), script::def_hash(&FighterDef::default()));
}

#[test]
fn every_bad_script_in_the_corpus_names_its_line_column_and_fault() {
    // Each file's first line is `# expect: LINE:COL: MESSAGE`.
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scripts/bad");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(files.len() >= 12, "the corpus has {} files", files.len());
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text.lines().next().and_then(|l| l.strip_prefix("# expect: ")).expect("an expect line");
        let got = script::parse(&text).map(|_| ()).unwrap_err().to_string();
        assert_eq!(got, expect, "{}", path.display());
    }
}

#[test]
fn an_oversized_script_is_refused_unread() {
    let text = format!("name = \"x\"\n#{}\n", "a".repeat(script::MAX_SCRIPT_BYTES));
    assert!(script::parse(&text).unwrap_err().message.contains("at most"));
}

#[test]
fn links_carry_scripts_and_stay_short() {
    let full = script::write(&FighterDef::default());
    let link = url::fragment(&full, None);
    let few = "[joints.knee_l]\nkp = 1800\n[body]\nthigh = { mass = 12 }\n";
    let short = url::fragment(few, None);
    let every = url::fragment(&script::write(&set(0.37)), None);
    println!(
        "links: the default fighter written out {} characters, a two-value script {}, every value changed {}",
        link.len(),
        short.len(),
        every.len()
    );
    assert!(short.len() < 300, "{short}");
    assert!(link.len() < 2000, "{}", link.len());
    for (f, text) in [(&link, &full), (&short, &few.to_string())] {
        let [p1, _] = url::split_fragment(f);
        assert_eq!(&url::decode(p1.unwrap()).unwrap(), text);
    }
}

/// Fuzz iterations: a bounded run in `make test`, more with
/// KNOCKABOUT_FUZZ_ITERS (`make fuzz`).
fn fuzz_iters() -> u64 {
    std::env::var("KNOCKABOUT_FUZZ_ITERS").ok().and_then(|v| v.parse().ok()).unwrap_or(3000)
}

/// What the fuzzer writes over a byte: TOML's punctuation, digits, letters.
const PUNCTUATION: &[u8] = b"=[]{}\",.#\n0123456789-+e_ax";

#[test]
fn fuzzed_scripts_and_links_never_panic() {
    let base = script::write(&FighterDef::default()).into_bytes();
    let link = url::encode(&String::from_utf8(base.clone()).unwrap()).into_bytes();
    let mut rng = Rng::new(99);
    let (mut parsed, mut refused) = (0u64, 0u64);
    for i in 0..fuzz_iters() {
        // Mutate the default script (or the link) a few bytes at a time:
        // flips, deletions, insertions of TOML's own punctuation.
        let mut bytes = if i % 4 == 3 { link.clone() } else { base.clone() };
        for _ in 0..1 + rng.next_u64() % 8 {
            let at = (rng.next_u64() as usize) % bytes.len().max(1);
            match rng.next_u64() % 4 {
                0 if !bytes.is_empty() => bytes[at] = PUNCTUATION[(rng.next_u64() as usize) % PUNCTUATION.len()],
                1 if bytes.len() > 1 => {
                    bytes.remove(at);
                }
                2 => bytes.insert(at, (rng.next_u64() & 0xff) as u8),
                _ => bytes.truncate(at),
            }
        }
        let text = String::from_utf8_lossy(&bytes);
        if i % 4 == 3 {
            let _ = url::decode(&text);
            continue;
        }
        match script::parse(&text) {
            Ok(d) => {
                parsed += 1;
                // What parses writes and reads back the same.
                assert_eq!(script::parse(&script::write(&d)), Ok(d));
            }
            Err(e) => {
                refused += 1;
                assert!(e.line >= 1 && e.col >= 1 && !e.message.is_empty());
            }
        }
    }
    assert!(parsed > 0 && refused > 0, "parsed {parsed}, refused {refused}");
}

/// The worst a fighter does to the world in `seconds` of fighting another:
/// (largest joint separation m, fastest link m/s), or None on a NaN.
fn stress(a: FighterDef, b: FighterDef, seconds: u32) -> Option<(f32, f32)> {
    let spawns =
        [Spawn { def: Arc::new(a), ..Spawn::new(-0.5, 1.0) }, Spawn { def: Arc::new(b), ..Spawn::new(0.5, -1.0) }];
    let mut arena = Arena::new(Terrain::flat(20.0), &spawns);
    let (mut gap, mut fastest) = (0.0f32, 0.0f32);
    for step in 0..seconds * 100 {
        if step % 60 == 0 {
            let action = Action::ALL[(step / 60) as usize % Action::ALL.len()];
            arena.act(0, action);
            arena.act(1, Action::ALL[(step / 60 + 5) as usize % Action::ALL.len()]);
        }
        arena.step();
        let w = arena.world();
        for j in w.joints() {
            gap = gap.max(j.separation(w.bodies()));
        }
        for body in w.bodies() {
            let (p, v) = (body.position(), body.velocity());
            if !(p.is_finite() && v.is_finite() && body.angular_velocity().is_finite()) {
                return None;
            }
            fastest = fastest.max(v.length());
        }
    }
    Some((gap, fastest))
}

#[test]
fn no_script_that_parses_blows_up_the_world() {
    // Every number at the bottom of its range, at the top, and in the
    // middle, against the default fighter and against each other, for
    // 60 s of every action in turn.
    let clamp = knockabout::physics::WorldConfig::default().max_linear_speed;
    let extremes = [set(0.0), set(1.0), set(0.5)];
    for d in &extremes {
        assert_eq!(script::parse(&script::write(d)).as_ref(), Ok(d), "every extreme parses");
    }
    let pairs = [(0, 9), (1, 9), (2, 9), (0, 1)];
    std::thread::scope(|s| {
        let handles: Vec<_> = pairs
            .iter()
            .map(|&(a, b)| {
                let da = extremes[a].clone();
                let db = if b == 9 { FighterDef::default() } else { extremes[b].clone() };
                s.spawn(move || ((a, b), stress(da, db, 60)))
            })
            .collect();
        for h in handles {
            let ((a, b), worst) = h.join().unwrap();
            let (gap, fastest) = worst.unwrap_or_else(|| panic!("extremes {a} vs {b}: NaN in the world"));
            println!("extremes {a} vs {b}: joint gap {:.2} mm, fastest link {fastest:.1} m/s", gap * 1000.0);
            assert!(gap < 0.01, "extremes {a} vs {b}: a joint came {gap} m apart");
            assert!(fastest < 0.9 * clamp, "extremes {a} vs {b}: a link reached {fastest} m/s (clamp {clamp})");
        }
    });
}

/// A corpus fighter (tests/fighters/NAME.toml).
fn corpus(name: &str) -> FighterDef {
    let path = format!("{}/tests/fighters/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    script::parse(&std::fs::read_to_string(&path).unwrap()).unwrap_or_else(|e| panic!("{path}:{e}"))
}

#[test]
fn the_corpus_bodies_stand_and_do_every_action() {
    // The paper's "short, fat" and "thin" as scripts: each stands 10 s
    // without a fall, and does each of the twelve actions from its guard
    // (then 4 s back in guard) without one.
    for name in ["stocky", "lanky"] {
        let def = Arc::new(corpus(name));
        assert_ne!(def.body, FighterDef::default().body);
        for action in [None].into_iter().chain(Action::ALL.map(Some)) {
            let mut arena = Arena::new(Terrain::flat(20.0), &[Spawn { def: def.clone(), ..Spawn::new(0.0, 1.0) }]);
            for step in 0..1000 {
                match (step, action) {
                    (100, Some(a)) => arena.act(0, a),
                    (180, Some(_)) => arena.act(0, Action::Stand),
                    _ => {}
                }
                arena.step();
            }
            let f = &arena.fighters()[0];
            assert_eq!(f.falls(), 0, "{name}, {action:?}: fell");
        }
    }
}

#[test]
fn a_snapshot_is_refused_by_an_arena_of_other_fighters() {
    let default = Arena::new(Terrain::flat(20.0), &[Spawn::new(0.0, 1.0)]);
    let stocky =
        || Arena::new(Terrain::flat(20.0), &[Spawn { def: Arc::new(corpus("stocky")), ..Spawn::new(0.0, 1.0) }]);
    let mut other = stocky();
    let before = other.hash();
    let e = other.restore(&default.snapshot()).unwrap_err();
    assert!(e.to_string().contains("another fighter"), "{e}");
    assert_eq!(other.hash(), before, "a refused restore changes nothing");
    // The same def built anew restores.
    let mut again = stocky();
    again.restore(&other.snapshot()).unwrap();
    assert_eq!(again.hash(), other.hash());
}
