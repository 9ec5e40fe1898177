//! Replays a bench scenario file (written by scripts/bench/ into `$TMPDIR/brio-bench/`) and prints
//! one JSON object per frame: iterations, convergence, total and per-objective (unweighted) costs,
//! the joint values and the end effector's position, then a summary line on stderr. For comparing
//! solver changes frame by frame: `cargo run --release --example replay -- scenario.json > frames.jsonl`.

use std::time::Instant;

use brio_core::{SolveInput, Solver};

#[path = "shared/scenario.rs"]
mod scenario;

fn main() {
    let path = std::env::args().nth(1).expect("usage: replay <scenario.json> [passes]");
    let passes: usize = std::env::args().nth(2).map_or(1, |p| p.parse().expect("passes"));
    let scenario = scenario::read(&path).expect("a readable scenario file");
    let inputs: Vec<SolveInput> = scenario.frames.iter().map(scenario::Frame::solve_input).collect();
    let mut times = Vec::new();
    for pass in 0..passes {
        let mut solver = Solver::new(&scenario.config).expect("solver");
        for input in &inputs {
            let start = Instant::now();
            let state = solver.solve(input).expect("solve");
            times.push(start.elapsed().as_secs_f64() * 1e3);
            if pass == 0 {
                let costs: Vec<(String, f64)> = state.costs.iter().filter(|c| c.weight > 0.0).map(|c| (c.name.clone(), c.cost)).collect();
                // the end effector's position, when the scenario names one (its tracking rows)
                let ee = state.frames.iter().find(|l| l.link == scenario.end_effector).map(|l| l.world.translation);
                let line = serde_json::json!({ "t": state.time, "it": state.iterations, "conv": state.converged,
                    "total": state.total_cost, "costs": costs, "q": state.joint_values, "ee": ee });
                println!("{line}");
            }
        }
    }
    times.sort_by(f64::total_cmp);
    eprintln!("median {:.4} ms over {} solves", times[times.len() / 2], times.len());
}
