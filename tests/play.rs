//! The page's session as a player drives it: step buttons tapped and held.

use knockabout::measure::eval::Lab;
use knockabout::measure::robustness;
use knockabout::play::button;

#[test]
fn a_tapped_step_button_takes_one_whole_step() {
    // Let go halfway through, the step is still finished, and only one.
    for (key, lo, hi) in [(button::RIGHT, 0.1, 0.3), (button::LEFT, -0.3, -0.1)] {
        for hold in [5, 30, 60] {
            let robustness::Pressed { moved, still, .. } = robustness::press(&Lab::default(), key, 0, hold);
            assert!((lo..=hi).contains(&moved), "held {hold} ticks: moved {moved} m");
            assert!(still, "held {hold} ticks: fell or not still");
        }
    }
}

#[test]
fn a_walk_begun_at_the_spawn_stops_when_let_go() {
    // Let go after 1.4-2.6 s, a walk stops within 0.4 m: the guard's last
    // correction must not lift a foot that still bears weight.
    for (key, sign) in [(button::RIGHT, 1.0), (button::LEFT, -1.0)] {
        for hold in (140..=260).step_by(20) {
            let robustness::Pressed { after, still, .. } = robustness::press(&Lab::default(), key, 0, hold);
            assert!(still && sign * after < 0.4, "held {hold} ticks: {after} m on after letting go, still {still}");
        }
    }
}

#[test]
fn a_scenarios_held_buttons_play_as_a_players() {
    // Player 1 holds right for 2.2 s, then right + jab (the jab wins) for
    // 0.4 s, and lets go; player 2 guards from 3 s. The scenario runner and
    // the page's session (training: no rules, no intro) take the same
    // buttons to the same bits, tick by tick.
    use knockabout::play::{Mode, Play};
    use knockabout::scenario::{EventKind, Run, Scenario};
    let text = r#"{"seconds": 4, "fighters": [{"x": -0.8, "facing": 1}, {"x": 0.8, "facing": -1}], "events": [
        {"t": 0.0, "fighter": 0, "buttons": ["right"]},
        {"t": 2.2, "fighter": 0, "buttons": ["right", "jab"]},
        {"t": 2.6, "fighter": 0, "buttons": []},
        {"t": 3.0, "fighter": 1, "buttons": ["protect"]}]}"#;
    let scenario = Scenario::parse(text).unwrap();
    let mut run = Run::new(scenario.clone());
    let mut play = Play::new(Mode::Training);
    let held = |fighter: usize, step: u64| {
        scenario.events.iter().rev().find_map(|e| match e.kind {
            EventKind::Buttons(m) if e.fighter == fighter && e.step <= step => Some(m),
            _ => None,
        })
    };
    let mut actions = Vec::new();
    for step in 0..scenario.steps {
        run.step();
        play.tick([held(0, step).unwrap_or(0), held(1, step).unwrap_or(0)]);
        assert_eq!(run.arena.hash(), play.arena().hash(), "step {step}");
        let now = [0, 1].map(|i| run.arena.fighters()[i].action().name());
        if actions.last() != Some(&now) {
            actions.push(now);
        }
    }
    let w = run.arena.world();
    assert!(run.arena.fighters()[0].center_of_mass(w).x > -0.7, "held right walks in");
    let p1: Vec<_> = actions.iter().map(|a| a[0]).collect();
    assert!(p1.windows(3).any(|w| w == ["step_forward", "jab", "stand"]), "{actions:?}");
    assert_eq!(actions.last().unwrap()[1], "protect");
}

#[test]
fn a_scenarios_referee_counts_clean_hits_and_blocks() {
    // A jab in reach lands; one thrown into a guard is blocked.
    use knockabout::scenario::run_json;
    let text = r#"{"seconds": 3, "fighters": [{"x": -0.45, "facing": 1}, {"x": 0.45, "facing": -1}], "events": [
        {"t": 0.5, "fighter": 0, "buttons": ["jab"]},
        {"t": 0.8, "fighter": 0, "buttons": []},
        {"t": 1.4, "fighter": 1, "buttons": ["protect"]},
        {"t": 2.0, "fighter": 0, "buttons": ["jab"]},
        {"t": 2.3, "fighter": 0, "buttons": []}]}"#;
    let report: serde_json::Value = serde_json::from_str(&run_json(text).unwrap()).unwrap();
    let [p1, p2] = [&report["fighters"][0], &report["fighters"][1]];
    assert!(p1["hits"].as_u64().unwrap() >= 1 && p2["health"].as_f64().unwrap() < 100.0, "{report}");
    assert!(p2["blocks"].as_u64().unwrap() >= 1, "{report}");
    assert_eq!(p1["health"], 100.0);
}

#[test]
fn a_live_def_change_rebuilds_the_fighter_where_it_stands() {
    // The script editor in training: player 1 walks in, then gets a heavier
    // torso and stiffer knees. Both keep their place (within 5 mm: a spawn
    // at the centre of mass's x alone is 1.5 cm off), the other fighter its
    // def, the session its tick count; the snapshot names the new def, and
    // the fighter stands on for 3 s.
    use knockabout::play::{Mode, Play};
    use knockabout::script;
    use std::sync::Arc;
    let mut play = Play::new(Mode::Training);
    for t in 0..260 {
        play.tick([if t < 120 { button::RIGHT } else { 0 }, 0]);
    }
    let xs = |play: &Play| [0, 1].map(|i| play.arena().fighters()[i].center_of_mass(play.arena().world()).x);
    let (before, hashes) = (xs(&play), play.arena().def_hashes().to_vec());
    assert!(before[0] > -0.6, "player 1 walked in: {before:?}");
    let def = script::parse("name = \"Heavy\"\n[body]\ntorso = { mass = 25 }\n[joints.knee_l]\nkp = 1800\n").unwrap();
    let hash = script::def_hash(&def);
    assert_ne!(hash, hashes[0]);
    play.set_def(0, Arc::new(def));
    let after = xs(&play);
    for i in 0..2 {
        assert!((after[i] - before[i]).abs() < 0.005, "fighter {i}: {before:?} → {after:?}");
    }
    assert_eq!(play.arena().def_hashes(), [hash, hashes[1]]);
    assert_eq!(play.arena().fighters()[0].def().name, "Heavy");
    assert_eq!(play.ticks(), 260);
    for _ in 0..300 {
        play.tick([0, 0]);
        assert!(play.arena().fighters().iter().all(|f| !f.fallen()), "both stand at tick {}", play.ticks());
    }
    let moved = (xs(&play)[0] - after[0]).abs();
    assert!(moved < 0.1, "and stay put: {moved} m");
}

#[test]
fn an_action_asked_by_the_page_goes_on_until_the_buttons_change() {
    // `Play::act` (the editor's "Do it"): a kick plays while the buttons
    // stay as they were, a protect holds with nothing held, and pressing a
    // button takes over at once.
    use knockabout::character::Action;
    use knockabout::play::{Mode, Play};
    let mut play = Play::new(Mode::Training);
    let action = |play: &Play| play.arena().fighters()[0].action();
    for _ in 0..50 {
        play.tick([0, 0]);
    }
    play.act(0, Action::Kick);
    let kicked = (0..30).all(|_| {
        play.tick([0, 0]);
        action(&play) == Action::Kick
    });
    assert!(kicked, "the kick goes on with nothing held");
    for _ in 0..100 {
        play.tick([0, 0]);
    }
    assert_eq!(action(&play), Action::Stand, "a kick is a timed move: back to the guard");
    play.act(0, Action::Protect);
    for _ in 0..100 {
        play.tick([0, 0]);
    }
    assert_eq!(action(&play), Action::Protect, "a hold holds");
    play.tick([button::JAB, 0]);
    assert_eq!(action(&play), Action::Jab, "a button pressed takes over");
    // Held buttons: player 2 holds protect, is told to crouch, and crouches
    // until protect is let go.
    for _ in 0..20 {
        play.tick([0, button::PROTECT]);
    }
    play.act(1, Action::Crouch);
    for _ in 0..20 {
        play.tick([0, button::PROTECT]);
    }
    assert_eq!(play.arena().fighters()[1].action(), Action::Crouch);
    play.tick([0, 0]);
    assert_eq!(play.arena().fighters()[1].action(), Action::Stand);
}
