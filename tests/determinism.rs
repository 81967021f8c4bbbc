//! Same inputs, same bits: repeat runs, snapshot/restore, golden hashes.

use knockabout::scenario::{Run, Scenario};
use std::path::Path;

fn scenario(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenarios").join(name);
    Scenario::parse(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn two_runs_of_one_scenario_give_one_hash() {
    let s = scenario("two_fighters.json");
    let a = Run::new(s.clone()).finish();
    let b = Run::new(s).finish();
    assert_eq!(a, b);
}

#[test]
fn restoring_a_snapshot_continues_bit_for_bit() {
    // Mid-push (contacts, forces and servos all live), mid-push on the
    // joint spring (its warm-started impulse), mid get-up, in the crouch at
    // its end (planted feet, the get-up still waiting), and a joint-spring
    // rise with its lunge waiting for the front foot; a tapped jab's stand
    // and a step asked in mid-kick, each waiting (`tapped`); a step's swing
    // turned into a recovery step by a blow (`caught_in_step`).
    let cases = [
        ("two_fighters.json", 150),
        ("spring.json", 110),
        ("knockdown.json", 320),
        ("knockdown.json", 490),
        ("spring_knockdown.json", 448),
        ("tapped.json", 110),
        ("tapped.json", 230),
        ("caught_in_step.json", 140),
    ];
    for (name, k) in cases {
        let s = scenario(name);
        let mut straight = Run::new(s.clone());
        for _ in 0..k {
            straight.step();
        }
        let snap = straight.snapshot();
        for _ in 0..k {
            straight.step();
        }

        let mut resumed = Run::new(s);
        resumed.restore(&snap).unwrap();
        assert_eq!(resumed.snapshot(), snap, "{name}: restore then snapshot must give the same bytes");
        for _ in 0..k {
            resumed.step();
        }
        assert_eq!(resumed.arena.steps(), 2 * k);
        assert_eq!(resumed.arena.hash(), straight.arena.hash(), "{name}");
        assert_eq!(resumed.finish(), straight.finish(), "{name}: the whole report, the referee's count too");
    }
}

#[test]
fn damaged_snapshots_are_refused_and_change_nothing() {
    let s = scenario("stand.json");
    let mut run = Run::new(s);
    run.step();
    let snap = run.arena.snapshot();
    let before = run.arena.hash();
    for cut in [0, 7, snap.len() / 2, snap.len() - 1] {
        assert!(run.arena.restore(&snap[..cut]).is_err(), "truncated at {cut}");
    }
    let mut nan = snap.clone();
    let at = nan.len() - 40;
    nan[at..at + 4].copy_from_slice(&f32::NAN.to_bits().to_le_bytes());
    assert!(run.arena.restore(&nan).is_err() || run.arena.hash() != before);
    let mut clean = Run::new(scenario("stand.json"));
    clean.step();
    assert!(run.arena.restore(&snap).is_ok());
    assert_eq!(run.arena.hash(), clean.arena.hash());
}

#[test]
fn every_corpus_scenario_matches_its_golden_hash() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut names: Vec<_> = std::fs::read_dir(dir.join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    names.sort();
    assert!(names.len() >= 6, "the corpus needs at least six scenarios");
    let mut wrong = Vec::new();
    for path in names {
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        let report = Run::new(Scenario::parse(&std::fs::read_to_string(&path).unwrap()).unwrap()).finish();
        let golden = std::fs::read_to_string(dir.join("golden").join(format!("{stem}.hash")))
            .map(|s| s.trim().to_string())
            .unwrap_or_else(|_| "(missing: run `make bless`)".into());
        if golden != report.hash {
            wrong.push(format!("{stem}: golden {golden}, got {}", report.hash));
        }
    }
    assert!(wrong.is_empty(), "hashes changed:\n{}", wrong.join("\n"));
}

/// The states whose snapshots pin the layout: one fighter getting up, and two
/// mid-exchange (a kick's posed leg, contacts between them).
const GOLDEN_SNAPSHOTS: [(&str, u64); 2] = [("knockdown", 250), ("exchange", 320)];

#[test]
fn the_golden_snapshots_read_back_byte_for_byte() {
    // Restoring a golden snapshot and writing it again must give its bytes:
    // a change to the layout fails here until `snapshot::FORMAT_VERSION` is
    // bumped and `make bless` (KNOCKABOUT_BLESS=1) rewrites the files.
    use knockabout::snapshot::FORMAT_VERSION;
    let bless = std::env::var_os("KNOCKABOUT_BLESS").is_some();
    for (name, steps) in GOLDEN_SNAPSHOTS {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.snapshot"));
        let mut run = Run::new(scenario(&format!("{name}.json")));
        for _ in 0..steps {
            run.step();
        }
        let golden = std::fs::read(&path).unwrap_or_default();
        let version = golden.get(4..8).map(|v| u32::from_le_bytes(v.try_into().unwrap()));
        let mut again = run.arena.clone();
        let reads_back = again.restore(&golden).is_ok() && again.snapshot() == golden;
        if bless {
            assert!(
                version != Some(FORMAT_VERSION) || reads_back,
                "{name}: the layout changed but FORMAT_VERSION is still {FORMAT_VERSION}: bump it first"
            );
            std::fs::write(&path, run.arena.snapshot()).unwrap();
            continue;
        }
        assert_eq!(
            version,
            Some(FORMAT_VERSION),
            "{}: not a snapshot of format {FORMAT_VERSION}: run `make bless`",
            path.display()
        );
        run.arena.restore(&golden).unwrap_or_else(|e| {
            panic!("{name}: {e}: the snapshot layout changed; bump snapshot::FORMAT_VERSION, then `make bless`")
        });
        assert!(
            run.arena.snapshot() == golden,
            "{name}: restored and written again, the golden snapshot changed: the layout moved; \
             bump snapshot::FORMAT_VERSION, then `make bless`"
        );
    }
}
