//! The wasm-bindgen surface, kept thin: JSON in, JSON or numbers out.

use crate::physics::Shape;
use crate::scenario::{run_json, Run, Scenario};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

/// Plays a scenario headless; the same report, byte for byte, as
/// `knockabout run`. Throws with the error message on a bad scenario.
#[wasm_bindgen]
pub fn run_scenario(json: &str) -> Result<String, JsError> {
    run_json(json).map_err(|e| JsError::new(&e.0))
}

/// The crowd benchmark, timed with `performance.now()`.
#[wasm_bindgen]
pub fn bench(fighters: usize, seconds: f64) -> String {
    let report = crate::bench::run(fighters, seconds, &mut performance_now);
    serde_json::to_string(&report).expect("a report always serialises")
}

/// A scenario played live for the page: one `tick` is one 0.01 s step.
#[wasm_bindgen]
pub struct Sandbox {
    run: Run,
}

#[wasm_bindgen]
impl Sandbox {
    #[wasm_bindgen(constructor)]
    pub fn new(json: &str) -> Result<Sandbox, JsError> {
        let scenario = Scenario::parse(json).map_err(|e| JsError::new(&e.0))?;
        Ok(Sandbox { run: Run::new(scenario) })
    }

    pub fn tick(&mut self) {
        self.run.step();
    }

    pub fn steps(&self) -> f64 {
        self.run.arena.steps() as f64
    }

    /// Seven numbers per fighter body: fighter index, shape kind (0 circle,
    /// 1 capsule, 2 box), x, y, angle, and the shape's two sizes (capsule:
    /// half length, radius; box: half extents; circle: radius, 0).
    pub fn bodies(&self) -> Vec<f32> {
        let arena = &self.run.arena;
        let mut out = Vec::new();
        for (i, fighter) in arena.fighters().iter().enumerate() {
            for &id in fighter.bodies() {
                let body = arena.world().body(id);
                let (kind, a, b) = match *body.shape() {
                    Shape::Circle { radius } => (0.0, radius, 0.0),
                    Shape::Capsule { half_length, radius } => (1.0, half_length, radius),
                    Shape::Box { half_extents } => (2.0, half_extents.x, half_extents.y),
                };
                let p = body.position();
                out.extend_from_slice(&[i as f32, kind, p.x, p.y, body.angle(), a, b]);
            }
        }
        out
    }

    /// The ground polyline as x, y pairs.
    pub fn terrain(&self) -> Vec<f32> {
        self.run.arena.world().terrain().points().iter().flat_map(|p| [p.x, p.y]).collect()
    }
}
