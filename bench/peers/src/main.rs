//! Knockabout's step against Box2D v3 and rapier2d on the same ragdoll crowd
//! (issue 31, target 2).
//!
//!     peers one ENGINE FIGHTERS STEPS [WARMUP]   one timed run: prints "ENGINE FIGHTERS µs STANDING"
//!     peers table [--rounds R] [--warmup W] FIGHTERS:STEPS ...
//!                                                rounds of runs, each engine in a fresh process,
//!                                                interleaved; prints docs/peers.md's markdown
//!
//! ENGINE is knockabout (the game's own crowd bench, `knockabout bench`'s
//! workload: fighters balancing under control), box2d or rapier (passive
//! ragdolls of the same body, motors toward the standing pose).

mod box2d;
mod ragdoll;
mod rapier;

use std::process::{Command, Stdio};
use std::time::Instant;

use ragdoll::Ragdoll;

/// A crowd in some engine, stepped at 100 Hz.
pub trait Engine {
    /// One 10 ms step, motors or controllers included.
    fn step(&mut self);
    /// Each ragdoll's torso centre height, m.
    fn torso_heights(&self) -> Vec<f32>;
}

/// The game's own crowd (`knockabout::measure::bench::crowd`, as `knockabout
/// bench --fighters N` steps it): each step runs every fighter's controller,
/// then the physics.
struct Knockabout(knockabout::Arena);

impl Engine for Knockabout {
    fn step(&mut self) {
        self.0.step();
    }

    fn torso_heights(&self) -> Vec<f32> {
        let world = self.0.world();
        self.0.fighters().iter().map(|f| world.body(f.body(0)).position().y).collect()
    }
}

const ENGINES: [&str; 3] = ["knockabout", "box2d", "rapier"];

fn build(engine: &str, fighters: usize) -> Box<dyn Engine> {
    match engine {
        "knockabout" => Box::new(Knockabout(knockabout::measure::bench::crowd(fighters))),
        "box2d" => Box::new(box2d::Box2d::new(&Ragdoll::default_fighter(), fighters)),
        "rapier" => Box::new(rapier::Rapier::new(&Ragdoll::default_fighter(), fighters)),
        other => fail(&format!("unknown engine '{other}' (knockabout, box2d, rapier)")),
    }
}

/// One run: `warmup` steps untimed, then `steps` each timed alone. Returns the
/// median step in µs and how many ragdolls still stand (torso centre above
/// 70 % of its starting height).
fn run(engine: &str, fighters: usize, steps: usize, warmup: usize) -> (f64, usize) {
    let mut crowd = build(engine, fighters);
    let start_height = Ragdoll::default_fighter().torso_height();
    for _ in 0..warmup {
        crowd.step();
    }
    let mut times: Vec<f64> = (0..steps)
        .map(|_| {
            let t = Instant::now();
            crowd.step();
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    let standing = crowd.torso_heights().iter().filter(|&&h| h > 0.7 * start_height).count();
    (median(&mut times), standing)
}

fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        0.5 * (xs[n / 2 - 1] + xs[n / 2])
    }
}

fn fail(message: &str) -> ! {
    eprintln!("peers: {message}");
    std::process::exit(2)
}

fn number<T: std::str::FromStr>(s: &str, what: &str) -> T {
    s.parse().unwrap_or_else(|_| fail(&format!("{what}: '{s}' is not a number")))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("one") if args.len() == 4 || args.len() == 5 => {
            let (fighters, steps) = (number(&args[2], "FIGHTERS"), number(&args[3], "STEPS"));
            let warmup = args.get(4).map_or(100, |w| number(w, "WARMUP"));
            let (us, standing) = run(&args[1], fighters, steps, warmup);
            println!("{} {fighters} {us} {standing}", args[1]);
        }
        Some("table") => table(&args[1..]),
        _ => fail("usage: peers one ENGINE FIGHTERS STEPS [WARMUP] | peers table [--rounds R] [--warmup W] FIGHTERS:STEPS ..."),
    }
}

/// One crowd size's figures: per engine, each round's median µs per step,
/// and the standing count of the last round.
struct Row {
    fighters: usize,
    steps: usize,
    us: [Vec<f64>; 3],
    standing: [usize; 3],
}

fn table(args: &[String]) {
    let (mut rounds, mut warmup, mut rows) = (5, 100, Vec::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().unwrap_or_else(|| fail(&format!("{name} needs a value"))).clone();
        match a.as_str() {
            "--rounds" => rounds = number(&value("--rounds"), "--rounds"),
            "--warmup" => warmup = number(&value("--warmup"), "--warmup"),
            run => {
                let (n, s) =
                    run.split_once(':').unwrap_or_else(|| fail(&format!("bad run '{run}', want FIGHTERS:STEPS")));
                let (fighters, steps) = (number(n, "FIGHTERS"), number(s, "STEPS"));
                rows.push(Row { fighters, steps, us: Default::default(), standing: [0; 3] });
            }
        }
    }
    if rows.is_empty() || rounds == 0 {
        fail("table: give at least one FIGHTERS:STEPS run and one round");
    }
    let load_before = load_average();
    let me = std::env::current_exe().expect("the running binary's path");
    // Round after round, each size, each engine in its own fresh process.
    for round in 1..=rounds {
        for row in &mut rows {
            for (e, engine) in ENGINES.iter().enumerate() {
                let out = Command::new(&me)
                    .args(["one", engine, &row.fighters.to_string(), &row.steps.to_string(), &warmup.to_string()])
                    .stderr(Stdio::inherit())
                    .output()
                    .expect("run peers one");
                let line = String::from_utf8_lossy(&out.stdout);
                let fields: Vec<&str> = line.split_whitespace().collect();
                if !out.status.success() || fields.len() != 4 {
                    fail(&format!("{engine} at {} fighters failed: {line}", row.fighters));
                }
                let us: f64 = number(fields[2], "µs");
                row.us[e].push(us);
                row.standing[e] = number(fields[3], "standing");
                eprintln!("peers: round {round}/{rounds}, {} fighters, {engine}: {us:.1} µs per step", row.fighters);
            }
        }
    }
    print_markdown(&rows, rounds, warmup, &load_before);
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map_or("unknown".into(), |s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
}

/// `x` (µs) in the row's unit: µs for a small crowd, ms from 100 fighters.
fn in_unit(x: f64, fighters: usize) -> String {
    let v = if fighters < 100 { x } else { x / 1000.0 };
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// "median (min – max)" of `xs`, each written by `f`.
fn spread(xs: &[f64], f: impl Fn(f64) -> String) -> String {
    let mut sorted = xs.to_vec();
    let m = median(&mut sorted);
    format!("{} ({} – {})", f(m), f(sorted[0]), f(sorted[sorted.len() - 1]))
}

fn print_markdown(rows: &[Row], rounds: usize, warmup: usize, load_before: &str) {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let rustc = Command::new("rustc")
        .arg("--version")
        .output()
        .map_or("rustc".into(), |o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    let lock = include_str!("../Cargo.lock");
    let runs: Vec<String> = rows.iter().map(|r| format!("{}:{}", r.fighters, r.steps)).collect();
    let command = std::env::var("PEERS_COMMAND")
        .unwrap_or_else(|_| format!("peers table --rounds {rounds} --warmup {warmup} {}", runs.join(" ")));
    println!("# Knockabout's step against Box2D v3 and rapier2d\n");
    println!("Written by `{command}` (bench/peers, scripts/bench-peers.sh). Issue 31's target 2 asks for a lead of at least 2× at every size.\n");
    println!("**The peers' ragdolls are passive: joint motors toward the standing pose, nothing else. Knockabout's fighters balance under control:** its column is the game's own crowd bench (`knockabout bench --fighters N`'s workload, `measure::bench::crowd`), each step running every fighter's balance controller and its joint servos, then the physics.\n");
    println!("| fighters | Knockabout | Box2D v3 | rapier2d | Knockabout's lead over the faster peer |");
    println!("|---|---|---|---|---|");
    for r in rows {
        let unit = if r.fighters < 100 { "µs" } else { "ms" };
        let cells: Vec<String> = r.us.iter().map(|xs| spread(xs, |x| in_unit(x, r.fighters))).collect();
        // Per round: the faster peer's median over Knockabout's.
        let leads: Vec<f64> = (0..rounds).map(|k| r.us[1][k].min(r.us[2][k]) / r.us[0][k]).collect();
        println!(
            "| {}, {unit} per step | {} | {} | {} | {} |",
            r.fighters,
            cells[0],
            cells[1],
            cells[2],
            spread(&leads, |x| format!("{x:.2}×"))
        );
    }
    println!("\nEach time cell is the median over {rounds} rounds of each run's median step (in brackets, the lowest and highest round). The lead is, per round, the faster peer's median over Knockabout's (above 1: Knockabout is faster); the median of the rounds and their range. A run: {warmup} steps (1 s) untimed, then the steps named in the command ({}), each timed alone. Every run is a fresh process; in each round every size runs Knockabout, Box2D, rapier in turn.\n", runs.join(", "));
    println!("Still standing after the last round's run (torso centre above 70 % of its starting height), Knockabout / Box2D / rapier:");
    for r in rows {
        println!("{} fighters: {} / {} / {}.", r.fighters, r.standing[0], r.standing[1], r.standing[2]);
    }
    println!("\n## The workload\n");
    println!("- **The body**: Knockabout's default fighter read from the game crate (`bench/peers/src/ragdoll.rs` spawns it and reads its world back): 12 links (11 capsules and a circle for the head), the game's masses and moments of inertia, 11 revolute joints at the game's anchors, reference angles and limits (Box2D caps limits at ±0.99π: the shoulders' 180° becomes 178°). They start in the fighter's guard, feet on the ground, as the game spawns it.");
    println!("- **The motors** (peers): each joint drives toward its angle in that pose at speed (kp/kd)·(target − angle), the game's servo gains for that joint, capped at the game's servo strength for it (120 – 500 N·m). Box2D: its revolute motor, the speed set before each step. rapier: its position motor with stiffness/damping = kp/kd and a large damping, which is the same stiff velocity law, set once (changing a rapier joint each step makes it rebuild its joint assembly).");
    println!("- **The world**: flat ground (a segment; Knockabout's polyline), gravity 9.81 m/s², 100 Hz steps, friction 0.8 everywhere as in the game, no restitution, no sleeping (Knockabout has none, and a sleeping crowd would cost nothing). A ragdoll's own links never collide. Peers' ragdolls stand {} m apart (fallen ones must not reach each other); Knockabout's crowd bench puts its fighters 1.5 m apart, out of each other's reach.", ragdoll::SPACING);
    println!("- **Box2D v3** {} (boxdd-sys {}, compiled from its bundled C sources with `-O3 -DNDEBUG`, SSE2): one thread (no task system), 4 substeps, its default contact softness.", box2d::version(), locked(lock, "boxdd-sys"));
    println!("- **rapier2d** {} (default features, impulse joints): its default integration parameters (4 solver iterations, one PGS iteration each) but dt = 0.01 s.", locked(lock, "rapier2d"));
    println!("- **Knockabout**: the game crate at this commit, built with its release profile (opt-level 3, LTO, one codegen unit) as are the peers.\n");
    println!("Machine: {cpu}, {cores} cores; load average {load_before} before and {} after; {rustc}. Wall-clock times on a shared machine move from run to run: read the ranges.", load_average());
}

/// The version of `name` in Cargo.lock.
fn locked(lock: &str, name: &str) -> String {
    let entry = format!("name = \"{name}\"\nversion = \"");
    lock.find(&entry).map_or("?".into(), |i| lock[i + entry.len()..].split('"').next().unwrap_or("?").to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ragdolls_joints_meet_and_the_peers_read_their_angles_as_the_game() {
        let r = Ragdoll::default_fighter();
        let world_point = |l: &ragdoll::Link, [x, y]: [f32; 2]| {
            let (s, c) = l.angle.sin_cos();
            [l.position[0] + c * x - s * y, l.position[1] + s * x + c * y]
        };
        for j in &r.joints {
            let (a, b) =
                (world_point(&r.links[j.parent], j.anchor_parent), world_point(&r.links[j.child], j.anchor_child));
            assert!((a[0] - b[0]).abs() < 1e-4 && (a[1] - b[1]).abs() < 1e-4, "{j:?}: {a:?} vs {b:?}");
            assert!(j.lower <= j.target && j.target <= j.upper, "{j:?}");
        }
        for errors in [box2d::Box2d::new(&r, 3).joint_errors(), rapier::Rapier::new(&r, 3).joint_errors()] {
            assert_eq!(errors.len(), 33);
            assert!(errors.iter().all(|e| e.abs() < 1e-4), "{errors:?}");
        }
    }

    #[test]
    fn every_engine_keeps_its_crowd_standing_for_two_seconds() {
        for engine in ENGINES {
            let (us, standing) = run(engine, 4, 100, 100);
            assert!(us > 0.0);
            assert_eq!(standing, 4, "{engine}");
        }
    }
}
