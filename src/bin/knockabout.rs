//! The native runner: `knockabout run FILE.json|-`,
//! `knockabout render FILE.json --out DIR` and
//! `knockabout bench --fighters N --seconds S`, `knockabout eval` and
//! `knockabout robustness` (each optionally `--controller LAW`), and
//! `knockabout matches --seeds N --from S`, and `knockabout script
//! check|write|url`.

use std::io::Read;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use knockabout::measure::eval::Lab;
use knockabout::measure::robustness;
use knockabout::render::{contact_sheet, rasterize, Scene};
use knockabout::scenario::{Run, Scenario};
use tiny_skia::Pixmap;

const USAGE: &str = "usage:
  knockabout run FILE.json|-             play a scenario headless, print its report
  knockabout render FILE.json|- --out DIR [--every N] [--size WxH]
                                         play it, writing DIR/frame_STEP.png every N steps
                                         (default 10; also the last) and DIR/contact_sheet.png
  knockabout bench --fighters N --seconds S   time N standing fighters
  knockabout bench --session --seconds S      time the page's tick: a session against the CPU (easy), player 1 idle
  knockabout bench-snapshot [--fighters N]    time snapshot and restore of N standing fighters (default 2)
  knockabout eval [--controller LAW]     measure the default fighter (or one on servo law LAW:
                                         stable_pd, explicit_pd, joint_spring): balance, pushes, poses
  knockabout robustness [--controller LAW]  the same over families of pushes, start times, slopes and gaps
  knockabout matches [--seeds N] [--from S]  CPU against CPU, one minute for each of seeds S..S+N
                                         (default 400 from 0): falls, time down, the first fall
  knockabout match [--seed N] [--p1 cpu:LEVEL|jabber] [--p2 cpu:LEVEL] [--stage flat|slope|bumps] [--record FILE]
                                         a whole match under the rules, as JSON (levels easy, normal,
                                         hard, default normal; jabber walks in and jabs; --record: its replay)
  knockabout levels [--seeds N]          the CPU levels against each other and a walk-in-and-jab player
  knockabout replay FILE [--render DIR [--every N]]  play a replay again: exit 0 if it ends on its hash,
                                         1 if not, 2 if bad (--render: DIR/frame_TICK.png every N ticks)
  knockabout soak [--minutes M] [--seed S]  CPU against CPU at random levels and stages, shoved at random,
                                         for M simulated minutes (default 60): one line a minute with the
                                         process's resident memory, then the worst of everything, as JSON
  knockabout fights [--seeds N]          the figures of N such matches (default 20): hits, blocks, knockdowns, endings
  knockabout script check FILE|-         check a fighter script (exit 2 with FILE:line:col: message)
  knockabout script write                the default fighter's full script
  knockabout script url FILE|-           the share-link fragment (#s=...) for a script";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("run") => run(&args[1..]),
        Some("render") => render(&args[1..]),
        Some("bench") => bench(&args[1..]),
        Some("bench-snapshot") => bench_snapshot(&args[1..]),
        Some("eval") => measure(&args[1..], Lab::report),
        Some("robustness") => measure(&args[1..], robustness::report),
        Some("matches") => matches(&args[1..]),
        Some("script") => script(&args[1..]),
        Some("match") => match_(&args[1..]),
        Some("fights") => fights(&args[1..]),
        Some("levels") => count(&args[1..], "--seeds", 20)
            .map(|n| knockabout::measure::fight::levels(0..n.clamp(1, 10_000)).trim_end().to_string()),
        Some("replay") => return replay(&args[1..]),
        Some("soak") => soak(&args[1..]),
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(out) => {
            println!("{out}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("knockabout: {message}");
            ExitCode::from(2)
        }
    }
}

/// `eval` and `robustness`: the default fighter, or with
/// `--controller NAME` one on that servo law.
fn measure(args: &[String], report: fn(&Lab) -> String) -> Result<String, String> {
    let out = match args {
        [] => report(&Lab::default()),
        [flag, name] if flag == "--controller" => match knockabout::physics::MotorModel::from_name(name) {
            Some(model) => report(&Lab::on(model)),
            None => {
                return Err(format!(
                    "--controller: {name:?} is not a servo law; they are stable_pd, explicit_pd, joint_spring"
                ))
            }
        },
        _ => return Err(USAGE.to_string()),
    };
    Ok(out.trim_end().to_string())
}

/// `matches`: the report's CPU-against-CPU row over more seeds.
fn matches(args: &[String]) -> Result<String, String> {
    let (mut seeds, mut from) = (400u64, 0u64);
    for pair in args.chunks(2) {
        let [flag, value] = pair else { return Err(USAGE.to_string()) };
        let n: u64 = value.parse().map_err(|_| format!("{flag}: {value:?} is not a whole number"))?;
        match flag.as_str() {
            "--seeds" if (1..=100_000).contains(&n) => seeds = n,
            "--from" if n <= u64::MAX / 2 => from = n,
            "--seeds" | "--from" => return Err(format!("{flag}: {n} is out of range")),
            _ => return Err(USAGE.to_string()),
        }
    }
    Ok(robustness::matches(&Lab::default(), from..from + seeds).trim_end().to_string())
}

/// The number after `flag` in `args` (`[flag, n]`), or `default` when empty.
fn count(args: &[String], flag: &str, default: u64) -> Result<u64, String> {
    match args {
        [] => Ok(default),
        [f, n] if f == flag => n.parse().map_err(|_| format!("{flag}: {n:?} is not a whole number")),
        _ => Err(USAGE.to_string()),
    }
}

/// `match`: one match under the rules, CPU against CPU (or the jabber).
fn match_(args: &[String]) -> Result<String, String> {
    use knockabout::game::Stage;
    use knockabout::play::Level;
    let (mut seed, mut p1, mut p2, mut stage, mut record) = (0, Some(Level::NORMAL), Level::NORMAL, Stage::Flat, None);
    let level = |flag: &str, v: &str| {
        v.strip_prefix("cpu:")
            .and_then(Level::from_name)
            .ok_or_else(|| format!("{flag}: {v:?} is not cpu:easy, cpu:normal or cpu:hard"))
    };
    for pair in args.chunks(2) {
        let [flag, v] = pair else { return Err(USAGE.to_string()) };
        match flag.as_str() {
            "--seed" => seed = v.parse().map_err(|_| format!("--seed: {v:?} is not a whole number"))?,
            "--p1" if v == "jabber" => p1 = None,
            "--p1" => p1 = Some(level(flag, v)?),
            "--p2" => p2 = level(flag, v)?,
            "--stage" => {
                stage = Stage::from_name(v).ok_or_else(|| format!("--stage: {v:?} is not flat, slope or bumps"))?
            }
            "--record" => record = Some(v),
            _ => return Err(USAGE.to_string()),
        }
    }
    let (report, replay) = knockabout::measure::fight::play_levels(seed, p1, p2, stage);
    if let Some(file) = record {
        std::fs::write(file, replay.to_json()).map_err(|e| format!("{file}: {e}"))?;
    }
    Ok(serde_json::to_string(&report).expect("a report serialises"))
}

/// `replay FILE [--render DIR [--every N]]`: exit 0 when it ends on its
/// hash, 1 when not, 2 when bad.
fn replay(args: &[String]) -> ExitCode {
    match replay_checked(args) {
        Ok((out, same)) => {
            println!("{out}");
            ExitCode::from(if same { 0 } else { 1 })
        }
        Err(message) => {
            eprintln!("knockabout: {message}");
            ExitCode::from(2)
        }
    }
}

/// `replay`'s report and whether the replay ended on its hash.
fn replay_checked(args: &[String]) -> Result<(String, bool), String> {
    use knockabout::play::replay::{Replay, MAX_REPLAY_BYTES};
    let (path, render, every) = match args {
        [path] => (path, None, 10),
        [path, r, dir] if r == "--render" => (path, Some(dir), 10),
        [path, r, dir, e, n] if r == "--render" && e == "--every" => {
            let n = n.parse().ok().filter(|&n| n >= 1).ok_or("--every: a whole number of ticks, at least 1")?;
            (path, Some(dir), n)
        }
        _ => return Err(USAGE.to_string()),
    };
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_REPLAY_BYTES as u64 + 1).read_to_string(&mut text))
        .map_err(|e| format!("{path}: {e}"))?;
    let replay = Replay::parse(&text).map_err(|e| format!("{path}: {e}"))?;
    let mut play = replay.session().map_err(|e| format!("{path}: {e}"))?;
    let mut buttons = replay.inputs.iter().flat_map(|&[n, a, b]| (0..n).map(move |_| [a as u32, b as u32]));
    let mut frames = None;
    if let Some(dir) = render {
        let report = write_frames(dir, replay.ticks, every, (640, 400), |tick| {
            while play.ticks() < tick {
                play.tick(buttons.next().expect("the inputs cover every tick"));
            }
            play.scene(1.0)
        })?;
        frames = Some(serde_json::from_str::<serde_json::Value>(&report).expect("a report"));
    }
    for b in buttons {
        play.tick(b);
    }
    let hash = format!("{:016x}", play.hash());
    let same = hash == replay.hash;
    let out = serde_json::json!({"ticks": replay.ticks, "hash": hash, "recorded": replay.hash, "same": same, "frames": frames});
    Ok((out.to_string(), same))
}

/// `soak`: a line a minute (stderr), the report (stdout).
fn soak(args: &[String]) -> Result<String, String> {
    let (mut minutes, mut seed) = (60.0f32, 0u64);
    for pair in args.chunks(2) {
        let [flag, v] = pair else { return Err(USAGE.to_string()) };
        match flag.as_str() {
            "--minutes" => {
                minutes = v.parse().ok().filter(|m| (0.0..=10_000.0).contains(m)).ok_or("--minutes: 0 to 10000")?
            }
            "--seed" => seed = v.parse().map_err(|_| format!("--seed: {v:?} is not a whole number"))?,
            _ => return Err(USAGE.to_string()),
        }
    }
    // Resident memory from Linux's /proc (0 elsewhere), KiB.
    let rss = || {
        let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
        statm.split_whitespace().nth(1).and_then(|p| p.parse::<u64>().ok()).unwrap_or(0) * 4
    };
    let start = rss();
    let report = knockabout::measure::soak::soak(seed, minutes, |minute, r| {
        eprintln!(
            "minute {minute}: {} matches, resident {} KiB ({:+} since the start), joint gap {:.4} m, overlap {:.3} m",
            r.matches,
            rss(),
            rss() as i64 - start as i64,
            r.joint_gap,
            r.overlap
        );
    });
    Ok(serde_json::to_string(&report).expect("a report serialises"))
}

/// `fights`: the figures of seeds 0..N.
fn fights(args: &[String]) -> Result<String, String> {
    let n = count(args, "--seeds", 20)?.clamp(1, 10_000);
    Ok(knockabout::measure::fight::fights(0..n))
}

/// `script check|write|url`.
fn script(args: &[String]) -> Result<String, String> {
    use knockabout::script;
    match args {
        [verb] if verb == "write" => Ok(script::write(&Default::default()).trim_end().to_string()),
        [verb, path] if verb == "check" || verb == "url" => {
            let text = read_input(path)?;
            let def = script::parse(&text).map_err(|e| format!("{path}:{e}"))?;
            Ok(if verb == "check" { format!("{path}: ok, {:?}", def.name) } else { script::url::fragment(&text, None) })
        }
        _ => Err(USAGE.to_string()),
    }
}

fn read_input(path: &str) -> Result<String, String> {
    let limit = knockabout::scenario::MAX_SCENARIO_BYTES as u64 + 1;
    let mut text = String::new();
    let read = if path == "-" {
        std::io::stdin().take(limit).read_to_string(&mut text)
    } else {
        std::fs::File::open(path).and_then(|f| f.take(limit).read_to_string(&mut text))
    };
    read.map_err(|e| format!("{path}: {e}"))?;
    Ok(text)
}

fn run(args: &[String]) -> Result<String, String> {
    let [path] = args else { return Err(USAGE.to_string()) };
    let text = read_input(path)?;
    knockabout::run_json(&text).map_err(|e| format!("{path}: {e}"))
}

/// The contact sheet shows at most this many frames, evenly spread.
const SHEET_FRAMES: usize = 64;
const SHEET_COLUMNS: u32 = 8;

fn parse_size(text: &str) -> Option<(u32, u32)> {
    let (w, h) = text.split_once('x')?;
    let in_range = |n: &str| n.parse().ok().filter(|n| (16..=4096).contains(n));
    Some((in_range(w)?, in_range(h)?))
}

fn render(args: &[String]) -> Result<String, String> {
    let (mut path, mut out, mut every, mut size) = (None, None, 10u64, (640, 400));
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        if !arg.starts_with("--") || arg == "-" {
            if path.replace(arg).is_some() {
                return Err(USAGE.to_string());
            }
            continue;
        }
        let value = it.next().ok_or_else(|| format!("{arg} needs a value"))?;
        match arg.as_str() {
            "--out" => out = Some(value),
            "--every" => {
                every = value.parse().ok().filter(|&n| n >= 1).ok_or("--every: a whole number of steps, at least 1")?
            }
            "--size" => size = parse_size(value).ok_or("--size: WxH, each 16 to 4096")?,
            _ => return Err(USAGE.to_string()),
        }
    }
    let (Some(path), Some(out)) = (path, out) else { return Err(USAGE.to_string()) };
    let scenario = Scenario::parse(&read_input(path)?).map_err(|e| format!("{path}: {e}"))?;
    let last = scenario.steps;
    let mut run = Run::new(scenario);
    write_frames(out, last, every, size, |step| {
        while run.arena.steps() < step {
            run.step();
        }
        Scene::of(&run.arena)
    })
}

/// Writes OUT/frame_STEP.png every `every` steps from 0 (and at `last`),
/// the scene `scene_at(step)` gives (steps asked for in order), and
/// OUT/contact_sheet.png of an even spread of them.
fn write_frames(
    out: &str,
    last: u64,
    every: u64,
    size: (u32, u32),
    mut scene_at: impl FnMut(u64) -> Scene,
) -> Result<String, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{out}: {e}"))?;
    let shots: Vec<u64> = (0..=last).filter(|s| s % every == 0 || *s == last).collect();
    let stride = shots.len().div_ceil(SHEET_FRAMES);
    let on_sheet = |k: usize| k.is_multiple_of(stride) || k + 1 == shots.len();
    let mut sheet: Vec<Pixmap> = Vec::new();
    for (k, &shot) in shots.iter().enumerate() {
        let frame = rasterize(&scene_at(shot), size.0, size.1);
        let file = Path::new(out).join(format!("frame_{shot:05}.png"));
        frame.save_png(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        if on_sheet(k) {
            sheet.push(frame);
        }
    }
    let file = Path::new(out).join("contact_sheet.png");
    contact_sheet(&sheet, SHEET_COLUMNS).save_png(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    Ok(serde_json::json!({ "frames": shots.len(), "out": out }).to_string())
}

fn bench(args: &[String]) -> Result<String, String> {
    let (mut fighters, mut seconds, mut session) = (2usize, 10.0f64, false);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if flag == "--session" {
            session = true;
            continue;
        }
        let value = it.next().ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--fighters" => {
                fighters = value.parse().ok().filter(|n| (1..=10_000).contains(n)).ok_or("--fighters: 1 to 10000")?
            }
            "--seconds" => {
                seconds = value.parse().ok().filter(|s: &f64| *s > 0.0 && *s <= 600.0).ok_or("--seconds: (0, 600]")?
            }
            _ => return Err(USAGE.to_string()),
        }
    }
    let start = Instant::now();
    let mut now = || start.elapsed().as_secs_f64() * 1000.0;
    let report = if session {
        knockabout::measure::bench::session(seconds, &mut now)
    } else {
        knockabout::measure::bench::run(fighters, seconds, &mut now)
    };
    Ok(serde_json::to_string(&report).expect("a report always serialises"))
}

fn bench_snapshot(args: &[String]) -> Result<String, String> {
    let fighters = match args {
        [] => 2,
        [flag, value] if flag == "--fighters" => {
            value.parse().ok().filter(|n| (1..=10_000).contains(n)).ok_or("--fighters: 1 to 10000")?
        }
        _ => return Err(USAGE.to_string()),
    };
    let start = Instant::now();
    let report = knockabout::measure::bench::snapshots(fighters, &mut || start.elapsed().as_secs_f64() * 1000.0);
    Ok(serde_json::to_string(&report).expect("a report always serialises"))
}
