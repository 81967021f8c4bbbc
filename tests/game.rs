//! The fight's rules (src/game): hits from contact, blocks, chip, knockdowns,
//! KO, time-out, rounds, hit-stop, and whole CPU matches that replay.

use knockabout::arena::{Arena, Spawn};
use knockabout::character::{link, Action};
use knockabout::game::{Ending, Event, Phase, Referee, Rules, Stage};
use knockabout::math::Vec2;
use knockabout::measure::fight::play_match;
use knockabout::physics::Terrain;
use knockabout::play::{Level, Mode, Play};

/// Two default fighters `gap` apart (hips), face to face.
fn duel(gap: f32) -> Arena {
    Arena::new(Terrain::flat(20.0), &[Spawn::new(-0.5 * gap, 1.0), Spawn::new(0.5 * gap, -1.0)])
}

/// Rules with a short intro, so that tests fight at once.
fn quick() -> Rules {
    Rules { intro_ticks: 1, ..Rules::default() }
}

/// Steps `arena` `ticks` times under `referee`, `act` first each tick;
/// every event seen.
fn run(arena: &mut Arena, referee: &mut Referee, ticks: u64, mut act: impl FnMut(u64, &mut Arena)) -> Vec<Event> {
    let mut events = Vec::new();
    for t in 0..ticks {
        act(t, arena);
        arena.step();
        events.extend(referee.observe(arena));
    }
    events
}

fn clean_hits(events: &[Event], by: usize) -> Vec<f32> {
    events
        .iter()
        .filter_map(|e| match *e {
            Event::Hit { attacker, blocked: false, damage, .. } if attacker == by => Some(damage),
            _ => None,
        })
        .collect()
}

#[test]
fn a_jab_in_reach_lands_and_one_out_of_reach_does_not() {
    for (gap, lands) in [(0.9, true), (2.0, false)] {
        let mut arena = duel(gap);
        let mut r = Referee::new(quick());
        let events = run(&mut arena, &mut r, 100, |t, a| {
            if t == 10 {
                a.act(0, Action::Jab)
            }
        });
        let hits = clean_hits(&events, 0);
        assert_eq!(!hits.is_empty(), lands, "gap {gap}: {events:?}");
        if lands {
            assert!(r.health()[1] < 100.0 && r.health()[0] == 100.0, "{:?}", r.health());
            assert_eq!(r.tally()[0].hits as usize, hits.len());
        }
    }
}

#[test]
fn standing_together_is_not_hitting() {
    // Guards touching, feet close, nobody striking: no hits for 5 s.
    let mut arena = duel(0.8);
    let mut r = Referee::new(quick());
    let events = run(&mut arena, &mut r, 500, |_, _| {});
    assert!(events.iter().all(|e| !matches!(e, Event::Hit { .. })), "{events:?}");
    assert_eq!(r.health(), [100.0; 2]);
}

#[test]
fn a_jab_into_a_guard_is_blocked_and_chip_never_knocks_out() {
    let mut arena = duel(0.9);
    // One health point: a clean hit would end the round, the chip must not.
    let mut r = Referee::new(Rules { health: 1.0, ..quick() });
    let events = run(&mut arena, &mut r, 120, |t, a| match t {
        0 => a.act(1, Action::Protect),
        30 => a.act(0, Action::Jab),
        _ => {}
    });
    let blocked = events.iter().filter(|e| matches!(e, Event::Hit { blocked: true, .. })).count();
    assert!(blocked >= 1, "{events:?}");
    assert!(r.health()[1] > 0.0, "chip took the last point: {:?}", r.health());
    assert_eq!(r.phase(), Phase::Fight, "a block ended the round");
    assert!(r.tally()[1].blocks >= 1);
}

#[test]
fn a_knockdown_costs_health_and_lying_too_long_is_a_ko() {
    let mut arena = duel(3.0);
    let rules = Rules { down_ticks: 30, round_over_ticks: 10_000, ..quick() };
    let (cost, health) = (rules.knockdown_cost, rules.health);
    let mut r = Referee::new(rules);
    let events = run(&mut arena, &mut r, 300, |t, a| {
        if t == 5 {
            a.push(1, link::HEAD, Vec2::new(90.0, 0.0));
        }
    });
    assert!(events.contains(&Event::Knockdown { fighter: 1 }), "{events:?}");
    assert_eq!(r.tally()[1].knockdowns, 1, "{events:?}");
    let end = events.iter().find_map(|e| match e {
        Event::RoundEnd { winner, how, .. } => Some((*winner, *how)),
        _ => None,
    });
    assert_eq!(end, Some((Some(0), Ending::Ko)), "{events:?}");
    assert!(health - r.health()[1] >= cost);
}

#[test]
fn at_time_the_healthier_fighter_wins_and_equal_health_draws() {
    let rules = Rules { round_ticks: 150, ..quick() };
    // Nothing happens: a drawn round.
    let mut arena = duel(3.0);
    let mut r = Referee::new(rules.clone());
    let events = run(&mut arena, &mut r, 160, |_, _| {});
    assert!(events.contains(&Event::RoundEnd { round: 1, winner: None, how: Ending::Time }), "{events:?}");
    // A jab lands: its thrower wins on time.
    let mut arena = duel(0.9);
    let mut r = Referee::new(rules);
    let events = run(&mut arena, &mut r, 160, |t, a| {
        if t == 10 {
            a.act(0, Action::Jab)
        }
    });
    assert!(events.contains(&Event::RoundEnd { round: 1, winner: Some(0), how: Ending::Time }), "{events:?}");
}

#[test]
fn a_clean_hit_freezes_the_match_for_its_hit_stop() {
    let mut play = Play::new(Mode::Versus);
    let jab = knockabout::play::button::JAB;
    // Walk in (player 1 holds right) to 0.95 m, then jab until a hit lands.
    let mut frozen = None;
    for t in 0..3000 {
        let w = play.arena().world();
        let [a, b] = [0, 1].map(|i| play.arena().fighters()[i].center_of_mass(w).x);
        let b = if b - a > 0.95 {
            knockabout::play::button::RIGHT
        } else if t % 50 < 5 {
            jab
        } else {
            0
        };
        let before = play.arena().hash();
        play.tick([b, 0]);
        if let Some(n) = frozen.as_mut() {
            if *n > 0 {
                assert_eq!(play.arena().hash(), before, "tick {t}: the arena moved during hit-stop");
                *n -= 1;
                continue;
            }
            return;
        }
        if play.take_events().iter().any(|e| matches!(e, Event::Hit { blocked: false, .. })) {
            frozen = Some(play.referee().unwrap().rules().hitstop_light);
        }
    }
    panic!("no clean hit in 30 s of walking in and jabbing");
}

#[test]
fn a_new_round_starts_both_fighters_afresh_at_their_marks() {
    let mut play = Play::new(Mode::Versus).with_rules(Rules { stage_half_width: 1.5, ..Rules::default() });
    let start: Vec<f32> = play.arena().fighters().iter().map(|f| f.center_of_mass(play.arena().world()).x).collect();
    // Player 1 walks off the stage: ring-out, then round 2 begins.
    for _ in 0..3000 {
        play.tick([knockabout::play::button::LEFT, 0]);
        if play.referee().unwrap().round() == 2 {
            break;
        }
    }
    let r = play.referee().unwrap();
    assert_eq!(r.round(), 2, "never reached round 2");
    assert_eq!(r.tally()[1].rounds, 1);
    assert_eq!(r.health(), [100.0; 2]);
    let now: Vec<f32> = play.arena().fighters().iter().map(|f| f.center_of_mass(play.arena().world()).x).collect();
    for (a, b) in start.iter().zip(&now) {
        assert!((a - b).abs() < 0.05, "{start:?} vs {now:?}");
    }
}

#[test]
fn cpu_matches_end_and_replay_bit_for_bit() {
    for seed in [1, 2] {
        let (a, replay) = play_match(seed);
        let (b, _) = play_match(seed);
        assert!(a.winner.is_some() || a.rounds.iter().any(|r| r.winner.is_none()), "{a:?}");
        assert!((2..=3).contains(&a.rounds.len()), "{a:?}");
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
        // Its replay, through its text, plays again to the same hash.
        let text = replay.to_json();
        let back = knockabout::play::replay::Replay::parse(&text).unwrap();
        assert_eq!(back, replay);
        assert_eq!(back.verify(), Ok(true));
        assert!(text.len() < 40_000, "{} bytes", text.len());
    }
}

#[test]
fn bad_replays_are_refused_with_the_reason() {
    use knockabout::play::replay::Replay;
    let (_, replay) = play_match(3);
    let text = replay.to_json();
    let refused = |t: &str| Replay::parse(t).unwrap_err();
    assert!(refused(&text[..text.len() / 2]).starts_with("not a replay"));
    assert!(refused(&text.replace("\"format\":2", "\"format\":1")).contains("format 1"));
    assert!(refused(&text.replace("\"stage\":\"flat\"", "\"stage\":\"moon\"")).contains("unknown stage"));
    let mut short = replay.clone();
    short.inputs.pop();
    assert!(refused(&short.to_json()).contains("cut short"));
    let mut wrong = replay.clone();
    wrong.inputs[0][1] = 1 << 20;
    assert!(refused(&wrong.to_json()).contains("bad run"));
    let mut tampered = replay.clone();
    tampered.inputs[0][0] += 1;
    tampered.inputs[1][0] -= 1;
    assert_eq!(
        Replay::parse(&tampered.to_json()).map(|r| r.verify()),
        Ok(Ok(false)),
        "a changed input changes the end"
    );
}

#[test]
fn a_session_restored_mid_hit_stop_or_mid_round_ends_the_same() {
    // CPU against a scripted player 1 (walks in, jabs): snapshots at
    // several ticks, restored into a fresh session, go on to the same hash.
    let buttons = |play: &Play, t: u64| {
        let w = play.arena().world();
        let [a, b] = [0, 1].map(|i| play.arena().fighters()[i].center_of_mass(w).x);
        if b - a > 0.95 {
            knockabout::play::button::RIGHT
        } else if t % 50 < 5 {
            knockabout::play::button::JAB
        } else {
            0
        }
    };
    let mut play = Play::new(Mode::Cpu);
    let mut saved = Vec::new();
    let mut in_hitstop = false;
    for t in 0..3000 {
        let b = buttons(&play, t);
        let before = play.arena().hash();
        play.tick([b, 0]);
        let frozen = play.arena().hash() == before && t > 200;
        if [500, 1500].contains(&t) || (frozen && !in_hitstop) {
            in_hitstop |= frozen;
            saved.push((t, play.snapshot()));
        }
    }
    assert!(in_hitstop, "no hit-stop to snapshot in 30 s");
    let end = play.hash();
    for (at, bytes) in saved {
        let mut again = Play::new(Mode::Cpu);
        again.restore(&bytes).unwrap();
        for t in at + 1..3000 {
            let b = buttons(&again, t);
            again.tick([b, 0]);
        }
        assert_eq!(again.hash(), end, "restored at tick {at}");
    }
    // Refused: another mode, and damage.
    let bytes = play.snapshot();
    assert!(Play::new(Mode::Versus).restore(&bytes).is_err());
    assert!(Play::new(Mode::Cpu).restore(&bytes[..bytes.len() - 3]).is_err());
}

#[test]
fn regression_cpu_levels_over_20_seeded_matches() {
    // The thresholds over seeds 0-19 (measured on 2026-12-25: hard
    // beats easy 20, normal beats easy 19, hard beats normal 19, walking in
    // and jabbing beats easy 19 and loses to hard 20).
    use knockabout::measure::fight::record;
    use knockabout::play::Level;
    let wins = |p1, p2| record(p1, p2, 0..20).0;
    assert!(wins(Some(Level::HARD), Level::EASY) >= 16);
    assert!(wins(Some(Level::NORMAL), Level::EASY) >= 13);
    assert!(wins(Some(Level::HARD), Level::NORMAL) >= 12);
    assert!(wins(None, Level::EASY) >= 10, "a new player must be able to beat easy");
    assert!(record(None, Level::HARD, 0..20).1 >= 15, "walking in and jabbing must not beat hard");
}

#[test]
fn a_whole_match_travels_in_a_replay_link_and_bad_links_say_why() {
    use knockabout::play::replay::{Replay, MAX_REPLAY_LINK};
    let (report, replay) = knockabout::measure::fight::play_levels(2, Some(Level::HARD), Level::EASY, Stage::Bumps);
    let link = replay.to_link().expect("a three-round match fits a link");
    assert!(link.len() <= MAX_REPLAY_LINK, "{} characters", link.len());
    let back = Replay::from_link(&link).unwrap();
    assert_eq!(back, replay);
    assert_eq!((back.stage.as_str(), back.verify()), ("bumps", Ok(true)), "{report:?}");
    let refused = |v: &str| Replay::from_link(v).unwrap_err();
    // Cut short: base64 whose last symbol no longer ends cleanly, or a deflate stream that stops.
    let cut = refused(&link[..link.len() - 40]);
    assert!(cut.contains("cut short"), "{cut}");
    assert!(refused(&link[..link.len() - 42]).contains("cut short"));
    assert!(refused(&link.replacen("1.", "2.", 1)).contains("format \"2\""));
    assert!(refused("1.%%%").contains("base64"));
    assert!(refused("nodot").contains("version"));
    assert!(refused(&"A".repeat(MAX_REPLAY_LINK + 1)).contains("at most"));
    // A link to 2 MB of spaces (a few kB packed) is refused before it is read as a replay.
    let bomb = knockabout::script::url::pack(b"", &vec![b' '; 2 << 20]);
    use base64::Engine;
    let bomb = format!("1.{}", base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(bomb));
    assert!(bomb.len() < MAX_REPLAY_LINK && refused(&bomb).contains("inflates"), "{}", bomb.len());
    // A well-formed link to a tampered replay plays, and ends off its hash.
    let mut tampered = replay.clone();
    tampered.inputs[3][1] ^= knockabout::play::button::JAB as u64;
    assert_eq!(Replay::from_link(&tampered.to_link().unwrap()).map(|r| r.verify()), Ok(Ok(false)));
}

#[test]
fn the_stage_is_part_of_the_match() {
    // Each stage's ground is under the fighters' feet, and a session's
    // snapshot goes only into a session on the same stage.
    let play = |stage| {
        let mut p = Play::new(Mode::Cpu).on_stage(stage);
        for _ in 0..300 {
            p.tick([0, 0]);
        }
        p
    };
    let [flat, slope, bumps] = Stage::ALL.map(play);
    let ground = |p: &Play, x: f32| p.arena().world().terrain().height_at(x);
    assert_eq!(ground(&flat, 2.0), 0.0);
    assert!(ground(&slope, 2.0) - ground(&slope, -2.0) > 0.2, "a slope rises to +x");
    assert!((0..40).any(|k| ground(&bumps, -4.0 + 0.2 * k as f32).abs() > 0.01), "bumps");
    for p in [&flat, &slope, &bumps] {
        assert!(p.arena().fighters().iter().all(|f| !f.fallen()), "{:?}: both stand through the intro", p.stage());
    }
    let mut other = Play::new(Mode::Cpu);
    assert!(other.restore(&slope.snapshot()).unwrap_err().0.contains("stage"));
    let mut same = Play::new(Mode::Cpu).on_stage(Stage::Slope);
    same.restore(&slope.snapshot()).unwrap();
    assert_eq!(same.hash(), slope.hash());
}

#[test]
fn a_rewind_plays_the_last_two_seconds_again_bit_for_bit() {
    use knockabout::play::history::History;
    let mut play = Play::new(Mode::Cpu);
    let mut history = History::new();
    let mut hashes = Vec::new();
    for t in 0..700u64 {
        let w = play.arena().world();
        let gap = play.arena().fighters()[1].center_of_mass(w).x - play.arena().fighters()[0].center_of_mass(w).x;
        let b = if gap > 0.95 {
            knockabout::play::button::RIGHT
        } else if t % 50 < 5 {
            knockabout::play::button::JAB
        } else {
            0
        };
        history.record(&play, [b, 0]);
        play.tick([b, 0]);
        hashes.push(play.hash());
    }
    assert!(history.reach(&play) >= 250, "reaches back {} ticks", history.reach(&play));
    let mut rewind = history.rewind(&play, Play::new(Mode::Cpu), 200).expect("two seconds back");
    assert_eq!((rewind.play.ticks(), rewind.play.hash()), (500, hashes[499]), "it starts 2 s back");
    assert_eq!(rewind.left(), 200);
    while rewind.tick() {}
    assert_eq!(rewind.play.hash(), play.hash(), "and ends where the session is");
    assert!(history.rewind(&play, Play::new(Mode::Cpu), 600).is_none(), "not further than it keeps");
    assert!(history.rewind(&play, Play::new(Mode::Versus), 100).is_none(), "nor into another setup");
}
