//! The fighters and the world they stand in, stepped together at 100 Hz:
//! controllers set joint servos, then physics steps, then fighters observe.

use std::sync::Arc;

use crate::character::{Action, Drive, Fighter, FighterDef, FighterState};
use crate::math::Vec2;
use crate::physics::{Terrain, World, WorldConfig};
use crate::script::def_hash;
use crate::snapshot::{fnv1a64, Reader, SnapshotError, Writer};

/// A world and the fighters in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Arena {
    world: World,
    fighters: Vec<Fighter>,
    /// Each fighter's `script::def_hash`: a snapshot records them, and a
    /// restore into other fighters is refused.
    defs: Vec<u64>,
    spare: Spare,
}

/// What `restore` reads into before it swaps it in: buffers, not state
/// (never snapshotted, and any two are equal; a clone starts empty).
#[derive(Debug, Default)]
struct Spare {
    world: Option<World>,
    fighters: Vec<FighterState>,
}

impl Clone for Spare {
    fn clone(&self) -> Spare {
        Spare::default()
    }
}

impl PartialEq for Spare {
    fn eq(&self, _: &Spare) -> bool {
        true
    }
}

/// Which fighter starts where: its def, hips above `x`, facing +1
/// (towards +x) or −1, and how its body is moved.
#[derive(Clone, Debug, PartialEq)]
pub struct Spawn {
    /// The fighter: body, servos, tuning, moves.
    pub def: Arc<FighterDef>,
    /// The x the hips stand above, m.
    pub x: f32,
    /// +1 faces +x, −1 faces −x.
    pub facing: f32,
    /// How the fighter's body is moved: servos or kinematic.
    pub drive: Drive,
    /// Life-like idle noise on the upper body (seed §11).
    pub idle: bool,
}

impl Spawn {
    /// The default fighter on its servos, idle noise on.
    pub fn new(x: f32, facing: f32) -> Spawn {
        Spawn { def: FighterDef::shared_default(), x, facing, drive: Drive::Servos, idle: true }
    }
}

impl Arena {
    /// Default-configured physics on `terrain` with one fighter per spawn;
    /// fighter `i`'s collision group is `i + 1`.
    pub fn new(terrain: Terrain, spawns: &[Spawn]) -> Arena {
        let mut world = World::new(WorldConfig::default(), terrain);
        let fighters = spawns
            .iter()
            .enumerate()
            .map(|(i, s)| {
                // Each fighter's idle noise has its own seed, fixed by its place.
                let idle = s.idle.then_some(i as u64 + 1);
                Fighter::spawn(&mut world, s.def.clone(), s.x, s.facing, i as u32 + 1, s.drive, idle)
            })
            .collect();
        let mut defs: Vec<u64> = Vec::with_capacity(spawns.len());
        for (i, s) in spawns.iter().enumerate() {
            // Crowds share one def: hash each distinct one once.
            let same = i.checked_sub(1).filter(|&p| Arc::ptr_eq(&spawns[p].def, &s.def));
            defs.push(same.map_or_else(|| def_hash(&s.def), |p| defs[p]));
        }
        Arena { world, fighters, defs, spare: Spare::default() }
    }

    /// The physics world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The fighters, in spawn order.
    pub fn fighters(&self) -> &[Fighter] {
        &self.fighters
    }

    /// Each fighter's def hash (`script::def_hash`), in spawn order.
    pub fn def_hashes(&self) -> &[u64] {
        &self.defs
    }

    /// Steps taken since the arena was built.
    pub fn steps(&self) -> u64 {
        self.world.steps()
    }

    /// One tick: each fighter's controller acts, physics steps, then each fighter observes.
    pub fn step(&mut self) {
        for f in &mut self.fighters {
            f.control(&mut self.world);
        }
        self.world.step();
        for f in &mut self.fighters {
            f.observe(&self.world);
        }
    }

    /// How hard fighters `a` and `b` pushed on each other in the last step,
    /// N: the normal forces of every contact between their bodies.
    pub fn contact_force(&self, a: usize, b: usize) -> f32 {
        let (of_a, of_b) = (self.fighters[a].bodies(), self.fighters[b].bodies());
        self.world
            .contact_forces()
            .filter(|(x, y, _)| (of_a.contains(x) && of_b.contains(y)) || (of_a.contains(y) && of_b.contains(x)))
            .map(|(.., force)| force)
            .sum()
    }

    /// Tells a fighter what to do next; it starts on the coming step.
    pub fn act(&mut self, fighter: usize, action: Action) {
        let now = self.world.steps();
        self.fighters[fighter].act(action, now);
    }

    /// An instantaneous push (N·s) on a link's centre of mass.
    pub fn push(&mut self, fighter: usize, link: usize, impulse: Vec2) {
        let body = self.fighters[fighter].body(link);
        let at = self.world.body(body).position();
        self.world.apply_impulse(body, impulse, at);
    }

    /// A force (N) on a link's centre of mass for the coming step.
    pub fn force(&mut self, fighter: usize, link: usize, force: Vec2) {
        let body = self.fighters[fighter].body(link);
        let at = self.world.body(body).position();
        self.world.apply_force(body, force, at);
    }

    /// The arena's state as bytes: the world's snapshot, then each fighter's
    /// def hash and state (`restore` reads it back).
    pub fn snapshot(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.header(b"KNKA");
        self.world.write(&mut w);
        w.len(self.fighters.len());
        for (f, &def) in self.fighters.iter().zip(&self.defs) {
            w.u64(def);
            f.write(&mut w);
        }
        w.into_bytes()
    }

    /// The 64-bit FNV-1a hash of `snapshot()` (a report's `hash`).
    pub fn hash(&self) -> u64 {
        fnv1a64(&self.snapshot())
    }

    /// Restores a snapshot taken from an arena built from the same scenario.
    /// On error nothing changes.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        let mut r = Reader::new(bytes);
        r.header(b"KNKA", "arena")?;
        // Read into the spare world and states, and swap them in only once
        // all of it has been read: no allocation after the first restore.
        let spare = &mut self.spare;
        match &mut spare.world {
            Some(world) => world.read_over(&mut r)?,
            None => spare.world = Some(World::read(&mut r)?),
        }
        if r.len(1)? != self.fighters.len() {
            return Err(SnapshotError("the snapshot has a different number of fighters".into()));
        }
        spare.fighters.clear();
        for (i, (f, &def)) in self.fighters.iter().zip(&self.defs).enumerate() {
            let theirs = r.u64()?;
            if theirs != def {
                return Err(SnapshotError(format!(
                    "fighter {} in the snapshot is another fighter (def {theirs:016x}; this arena's is {def:016x})",
                    i + 1
                )));
            }
            spare.fighters.push(f.read_state(&mut r)?);
        }
        r.finish()?;
        std::mem::swap(&mut self.world, spare.world.as_mut().expect("read above"));
        for (f, s) in self.fighters.iter_mut().zip(spare.fighters.drain(..)) {
            f.set_state(s);
        }
        Ok(())
    }
}
