//! Native timing for `npm run bench`: reads a scenario JSON file (written by scripts/bench/), solves
//! every frame and prints one JSON object with per-frame times (ms) and the end effector's
//! positions and proximity minima. Run: `cargo run --release --example bench -- scenario.json`.

use std::time::Instant;

use brio_core::Solver;

#[path = "shared/scenario.rs"]
mod scenario;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        eprintln!("usage: bench <scenario.json>");
        std::process::exit(2)
    });
    let scenario = scenario::read(&path).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let mut solver = Solver::new(&scenario.config).unwrap_or_else(|e| {
        eprintln!("solver: {e}");
        std::process::exit(1)
    });
    let mut times = Vec::with_capacity(scenario.frames.len());
    let mut positions = Vec::with_capacity(scenario.frames.len());
    let mut min_distance = Vec::with_capacity(scenario.frames.len());
    for f in &scenario.frames {
        let input = f.solve_input();
        let start = Instant::now();
        let state = solver.solve(&input).unwrap_or_else(|e| {
            eprintln!("solve: {e}");
            std::process::exit(1)
        });
        times.push(start.elapsed().as_secs_f64() * 1e3);
        let ee = state.frames.iter().find(|l| l.link == scenario.end_effector).map(|l| l.world.translation);
        positions.push(ee.unwrap_or([f64::NAN; 3]));
        let world: Vec<f64> = state.proximity.iter().filter(|p| p.shape2.starts_with("box")).map(|p| p.distance).collect();
        min_distance.push(world.into_iter().fold(f64::INFINITY, f64::min));
    }
    let min_distance: Vec<Option<f64>> = min_distance.into_iter().map(|d| d.is_finite().then_some(d)).collect();
    println!("{}", serde_json::json!({ "timesMs": times, "positions": positions, "minBoxDistance": min_distance }));
}
