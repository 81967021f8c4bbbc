//! The `knockabout` command line: reports on stdout, errors with status 2.

use std::io::Write;
use std::process::{Command, Stdio};

fn run_stdin(input: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_knockabout"))
        .args(["run", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The runner stops reading at its size cap, so a long write may be cut off.
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let out = child.wait_with_output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn a_good_scenario_prints_one_report() {
    let (code, out, _) = run_stdin(r#"{"seconds": 0.5, "fighters": [{"x": 0, "facing": 1}]}"#);
    assert_eq!(code, 0);
    let report: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(report["steps"], 50);
    assert_eq!(report["hash"].as_str().unwrap().len(), 16);
    let f = &report["fighters"][0];
    assert_eq!(f["fallen"], false);
    assert_eq!(f["falls"], 0);
    assert_eq!(f["health"], 100.0);
    assert_eq!(f["com"].as_array().unwrap().len(), 2);
    assert_eq!(f["head"].as_array().unwrap().len(), 2);
}

#[test]
fn bad_scenarios_are_refused_with_status_2_naming_the_field() {
    let one = r#""fighters": [{"x": 0, "facing": 1}]"#;
    let cases = [
        (format!(r#"{{"seconds": 1, {one}, "colour": "red"}}"#), "colour"),
        (format!(r#"{{"seconds": "long", {one}}}"#), "string"),
        (format!(r#"{{"seconds": -1, {one}}}"#), "seconds"),
        (format!(r#"{{"seconds": 1e999, {one}}}"#), "number"),
        (format!(r#"{{"seconds": NaN, {one}}}"#), "scenario"),
        (
            r#"{"seconds": 1, "fighters": [{"x":0,"facing":1},{"x":1,"facing":-1},{"x":2,"facing":1}]}"#.to_string(),
            "fighters",
        ),
        (r#"{"seconds": 1, "fighters": []}"#.to_string(), "fighters"),
        (
            format!(
                r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0, "push": {{"link": "tail", "impulse": [1, 0]}}}}]}}"#
            ),
            "events[0].push.link",
        ),
        (
            format!(r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0, "buttons": ["right", "fire"]}}]}}"#),
            "events[0].buttons: unknown button \"fire\"",
        ),
        (
            format!(
                r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0, "buttons": ["jab"], "action": "jab"}}]}}"#
            ),
            "exactly one of push, force, action, buttons",
        ),
        (
            format!(
                r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 1, "push": {{"link": "torso", "impulse": [1, 0]}}}}]}}"#
            ),
            "events[0].fighter",
        ),
        (
            format!(
                r#"{{"seconds": 1, {one}, "events": [{{"t": 2, "fighter": 0, "push": {{"link": "torso", "impulse": [1, 0]}}}}]}}"#
            ),
            "events[0].t",
        ),
        (
            format!(r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0, "action": "moonwalk"}}]}}"#),
            "events[0].action",
        ),
        (format!(r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0, "action": 3}}]}}"#), "string"),
        (
            r#"{"seconds": 1, "fighters": [{"x": 0, "facing": 1, "controller": "telepathy"}]}"#.to_string(),
            "fighters[0].controller",
        ),
        (r#"{"seconds": 1, "fighters": [{"x": 0, "facing": 1, "idle": "yes"}]}"#.to_string(), "boolean"),
        (format!(r#"{{"seconds": 1, {one}, "events": [{{"t": 0.5, "fighter": 0}}]}}"#), "events[0]"),
        (format!(r#"{{"seconds": 1, {one}, "terrain": {{"kind": "lava"}}}}"#), "lava"),
        (format!(r#"{{"seconds": 1, {one}, "terrain": {{"kind": "slope", "degrees": 80}}}}"#), "terrain.degrees"),
        (r#"{"seconds": 1, "fighters": [{"x": 0, "facing": 2}]}"#.to_string(), "fighters[0].facing"),
        (r#"{"seconds": 1, "fighters": [{"x": 999, "facing": 1}]}"#.to_string(), "fighters[0].x"),
        ("{\"seconds\": 1,".to_string(), "line 1"),
        ("x".repeat(2 << 20), "larger than"),
    ];
    for (input, expect) in cases {
        let (code, out, err) = run_stdin(&input);
        let shown: String = input.chars().take(80).collect();
        assert_eq!(code, 2, "{shown}: status {code}, stderr {err}");
        assert!(out.is_empty(), "{shown}: printed {out}");
        assert!(err.contains(expect), "{shown}: error {err:?} should mention {expect:?}");
    }
}

#[test]
fn bench_prints_its_figures() {
    let out = Command::new(env!("CARGO_BIN_EXE_knockabout"))
        .args(["bench", "--fighters", "3", "--seconds", "0.2"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["fighters"], 3);
    assert_eq!(report["steps"], 20);
    assert!(report["us_per_step"].as_f64().unwrap() > 0.0);
}

#[test]
fn eval_takes_only_a_servo_law_for_its_controller() {
    for args in [
        &["eval", "--controller", "kinematic"][..],
        &["robustness", "--controller", "stiff"],
        &["eval", "--controller"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_knockabout")).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} printed a report");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("servo law") || err.contains("usage"), "{args:?}: {err}");
    }
}

#[test]
fn matches_plays_the_seeds_asked_for_and_refuses_bad_counts() {
    let out = Command::new(env!("CARGO_BIN_EXE_knockabout"))
        .args(["matches", "--seeds", "2", "--from", "7"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let row = String::from_utf8_lossy(&out.stdout);
    assert!(row.starts_with("CPU against CPU, 2 x 60 s") && row.contains("first fall at a median"), "{row}");
    for args in [
        &["matches", "--seeds", "0"][..],
        &["matches", "--seeds", "-3"],
        &["matches", "--from"],
        &["matches", "--fast", "1"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_knockabout")).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} printed a row");
    }
}
