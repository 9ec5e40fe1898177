//! The solver: a robot model, named weighted objectives, a collision world, and the per-frame solve.

use std::collections::HashMap;

use serde::Deserialize;

use crate::capture::capture_state;
use crate::collision::{CollisionWorld, ShapeSpec, ShapeUpdate};
use crate::error::{finite, non_negative, Num};
use crate::eval::EvalContext;
use crate::goals::Goal;
use crate::objectives::{ObjectiveSpec, WeightedObjective};
use crate::random::{mix, SplitMix64};
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::solve::{
    at_joint_limit, copies_of, frame_bounds, frame_terms, validate_root_bounds, Escape, FrameCost, Lbfgsb, MinimizeReport, RootBounds, SolveOptions,
    SolveOutcome,
};
use crate::state::{History, State, NOMINAL_STEP};
use crate::SolverError;

/// Everything needed to build a [`Solver`].
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct SolverConfig {
    /// URDF text.
    pub urdf: String,
    #[serde(default)]
    pub objectives: Vec<ObjectiveSpec>,
    /// Root bounds (x, y, z, roll, pitch, yaw); a fixed base at the origin when absent.
    #[serde(default)]
    #[cfg_attr(feature = "typescript", tsify(optional))]
    pub root_bounds: Option<RootBounds>,
    /// Initial joint values by joint name (actuated joints only); 0 (clamped into limits) otherwise.
    #[serde(default)]
    pub initial_joints: HashMap<String, f64>,
    /// Environment shapes and extra link shapes.
    #[serde(default)]
    pub shapes: Vec<ShapeSpec>,
    #[serde(default)]
    pub options: SolveOptions,
}

/// One frame's request: its time, goal and weight changes (partial; they persist) and changes to
/// the collision shapes.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct SolveInput {
    /// Seconds; never decreasing from one solve to the next.
    pub time: f64,
    #[serde(default)]
    pub goals: HashMap<String, Goal>,
    #[serde(default)]
    pub weights: HashMap<String, f64>,
    #[serde(default)]
    pub shape_updates: Vec<ShapeUpdate>,
    /// Whether the State lists `proximity` (pairs within `options.collision.reportDistance`);
    /// off by default, so frames nobody reads them on do not pay for the distance queries.
    #[serde(default)]
    pub proximity: bool,
}

/// Solves a robot pose per frame from weighted objectives. Build with [`Solver::new`].
#[derive(Debug)]
pub struct Solver {
    model: RobotModel,
    objectives: Vec<WeightedObjective>,
    /// For each objective, the first that is the same function of the pose ([`copies_of`]).
    copy_of: Vec<usize>,
    /// This frame's terms of the cost ([`frame_terms`]) and their scratch space.
    terms: Vec<(usize, f64)>,
    term_sums: Vec<f64>,
    by_name: HashMap<String, usize>,
    root_bounds: RootBounds,
    options: SolveOptions,
    collision: CollisionWorld,
    kin: Kinematics,
    x: Vec<f64>,
    history: History,
    last_time: Option<f64>,
    lbfgs: Lbfgsb,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The goal last applied to each objective (to tell a changed request from a repeated one).
    goals: Vec<Option<Goal>>,
    escape: Escape,
    /// Scratch: the next travel point of an escape.
    next: Vec<f64>,
    /// User shapes in the collision world (bounded by `limits::MAX_SHAPES`).
    shape_count: usize,
}

/// A solve that stops within one iteration with `cost > STALLED_COST · Σ weights` is retried.
const STALLED_COST: f64 = 1e-3;

fn check_weight(name: &str, w: f64) -> Result<f64, SolverError> {
    non_negative(&format!("weight of '{name}'"), w)
}

impl Solver {
    /// Parses the URDF, resolves every objective's and shape's names and validates every number.
    pub fn new(config: &SolverConfig) -> Result<Solver, SolverError> {
        crate::boundary::check_config(config)?;
        let model = RobotModel::from_urdf_str(&config.urdf)?;
        let options = config.options.validated()?;
        let root_bounds = validate_root_bounds(&config.root_bounds.unwrap_or_default())?;
        let mut objectives = Vec::with_capacity(config.objectives.len());
        let mut by_name = HashMap::new();
        for spec in &config.objectives {
            if by_name.insert(spec.name.clone(), objectives.len()).is_some() {
                return Err(SolverError::DuplicateObjective { name: spec.name.clone() });
            }
            objectives.push(spec.build(&model, options.seed)?);
        }
        let kinds: Vec<_> = config.objectives.iter().map(|s| s.kind.clone()).collect();
        let copy_of = copies_of(&kinds, &objectives);
        let collision = CollisionWorld::new(&model, &config.shapes, options.collision, options.seed)?;
        let n = model.variable_count();
        let mut x = vec![0.0; n];
        for (v, b) in root_bounds.iter().enumerate() {
            x[v] = b.value;
        }
        let mut initial: Vec<(&String, &f64)> = config.initial_joints.iter().collect();
        initial.sort_by(|a, b| a.0.cmp(b.0));
        for (name, &value) in initial {
            let j = model.movable_joint_index(name)?;
            let value = finite(&format!("initial value of joint '{name}'"), value)?;
            let pos = model
                .actuated
                .iter()
                .position(|&a| a == j)
                .ok_or_else(|| SolverError::invalid_input(format!("joint '{name}' is a mimic joint; set its master instead")))?;
            x[ROOT_VARS + pos] = value;
        }
        for (v, xv) in x.iter_mut().enumerate().skip(ROOT_VARS) {
            let (lo, hi) = model.variable_limits(v);
            *xv = xv.clamp(lo, hi);
        }
        let mut kin = Kinematics::new(&model);
        kin.update(&model, &x);
        let mut history = History::default();
        history.push_newest(&x, &kin.link_world);
        let (mut full_lo, mut full_hi) = (vec![0.0; n], vec![0.0; n]);
        frame_bounds(&model, &root_bounds, None, 0.0, &mut full_lo, &mut full_hi);
        Ok(Solver {
            kin,
            x,
            history,
            last_time: None,
            lbfgs: Lbfgsb::new(n, full_lo.iter().zip(&full_hi).filter(|(l, h)| h > l).count()),
            lo: vec![0.0; n],
            hi: vec![0.0; n],
            goals: vec![None; objectives.len()],
            escape: Escape::new(full_lo, full_hi, SplitMix64::new(mix(options.seed ^ 0xE5CA_9E00_5EED))),
            next: vec![0.0; n],
            shape_count: config.shapes.len(),
            model,
            objectives,
            copy_of,
            terms: Vec::new(),
            term_sums: Vec::new(),
            by_name,
            root_bounds,
            options,
            collision,
        })
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    pub fn collision(&self) -> &CollisionWorld {
        &self.collision
    }

    /// Actuated joint names, in the order of `State::joint_values`.
    pub fn joint_names(&self) -> Vec<String> {
        self.model.joint_names()
    }

    pub fn objective_names(&self) -> Vec<String> {
        self.objectives.iter().map(|o| o.name.clone()).collect()
    }

    fn objective_index(&self, name: &str) -> Result<usize, SolverError> {
        self.by_name.get(name).copied().ok_or_else(|| SolverError::UnknownObjective {
            name: name.to_string(),
            closest: crate::error::closest_names(name, self.by_name.keys().map(String::as_str), 3),
        })
    }

    /// Link poses (world and parent-relative, the State's `frames`) for the actuated joint values
    /// `joints` (in [`Solver::joint_names`] order), the root where the last solve left it. Solves
    /// nothing and changes nothing.
    pub fn forward(&self, joints: &[f64]) -> Result<Vec<crate::state::LinkFrame>, SolverError> {
        let n = self.model.variable_count() - ROOT_VARS;
        if joints.len() != n {
            return Err(SolverError::invalid_input(format!("forward: expected {n} joint values (jointNames() order), got {}", joints.len())));
        }
        let mut x = self.x.clone();
        for (k, &v) in joints.iter().enumerate() {
            x[ROOT_VARS + k] = if v.is_finite() { v } else { finite(&format!("forward: value of joint '{}'", self.model.joint_names()[k]), v)? };
        }
        let mut kin = Kinematics::new(&self.model);
        kin.update(&self.model, &x);
        Ok(crate::capture::link_frames(&self.model, &kin))
    }

    /// Every pair of links that both have collision bodies, whether it is checked for
    /// self-collision and, if not, why.
    pub fn collision_pairs(&self) -> Vec<crate::collision::CollisionPair> {
        self.collision.pairs(&self.model)
    }

    /// Applies the input's goal, weight and shape changes, then solves the frame at `input.time`.
    /// On any error nothing changes: goals, weights, shapes and the last solved state stay as they were.
    pub fn solve(&mut self, input: &SolveInput) -> Result<State, SolverError> {
        let time = finite("time", input.time)?;
        crate::boundary::check_input(input)?;
        if let Some(last) = self.last_time {
            if time < last {
                return Err(SolverError::InvalidNumber {
                    field: "time".into(),
                    reason: format!("{} is before the previous frame's time {}", Num(time), Num(last)),
                });
            }
        }
        let mut goal_updates = Vec::with_capacity(input.goals.len());
        for (name, goal) in &input.goals {
            let i = self.objective_index(name)?;
            goal_updates.push((i, self.objectives[i].check_goal(goal)?));
        }
        let mut weight_updates = Vec::with_capacity(input.weights.len());
        for (name, &w) in &input.weights {
            weight_updates.push((self.objective_index(name)?, check_weight(name, w)?));
        }
        let shape_count = crate::boundary::shapes_after(self.shape_count, &input.shape_updates)?;
        let mut collision = None;
        if !input.shape_updates.is_empty() {
            let mut next = self.collision.clone();
            next.apply(&self.model, &input.shape_updates)?;
            collision = Some(next);
        }
        // Everything is valid: apply, noting whether the request actually changed.
        let mut changed = collision.is_some();
        for (i, goal) in goal_updates {
            changed |= self.goals[i].as_ref() != Some(&goal);
            self.objectives[i].apply_checked_goal(&goal)?;
            self.goals[i] = Some(goal);
        }
        for (i, w) in weight_updates {
            changed |= self.objectives[i].weight != w;
            self.objectives[i].weight = w;
        }
        if let Some(next) = collision {
            self.collision = next;
            self.shape_count = shape_count;
        }
        if changed {
            self.escape.reset();
        }
        let dt = self.last_time.map_or(NOMINAL_STEP, |last| time - last);
        self.history.set_current_step(dt);
        for o in &mut self.objectives {
            o.objective.advance(time, &self.model, &self.history);
        }
        frame_bounds(&self.model, &self.root_bounds, self.history.previous(0), self.history.step(0), &mut self.lo, &mut self.hi);
        frame_terms(&self.objectives, &self.copy_of, &mut self.term_sums, &mut self.terms);

        let report = self.minimize(time, changed);
        self.kin.update(&self.model, &self.x);
        let ctx = EvalContext { model: &self.model, kin: &self.kin, x: &self.x, history: &self.history, time, collision: &self.collision };
        let state = capture_state(&ctx, &self.objectives, report.iterations, report.converged, input.proximity);
        self.history.push_newest(&self.x, &self.kin.link_world);
        self.last_time = Some(time);
        Ok(state)
    }

    /// The frame's optimisation: a step of an escape under way, or the warm-started minimisation
    /// from the previous frame followed, when it is stuck, by the escape search
    /// ([`crate::solve::Escape`]; `changed`: the request differs from the previous frame's).
    fn minimize(&mut self, time: f64, changed: bool) -> MinimizeReport {
        if self.escape.is_travelling() {
            if let Some(report) = self.travel(time) {
                return report;
            }
        }
        let frame =
            FrameCost { model: &self.model, objectives: &self.objectives, terms: &self.terms, history: &self.history, collision: &self.collision, time };
        let kin = &mut self.kin;
        let mut f = |x: &[f64], grad: &mut [f64]| frame.total(kin, x, grad);
        let options = &self.options;
        let mut report = self.lbfgs.minimize(&mut self.x, &self.lo, &self.hi, options.max_iterations, options.tolerance, &mut f);
        // A solve that did (almost) nothing while far from satisfied is stuck at a stationary point.
        let weights: f64 = frame.objectives.iter().map(|o| o.weight).sum();
        let stalled = report.iterations <= 1 && report.cost > STALLED_COST * weights;
        let stuck = !changed && report.converged && (stalled || at_joint_limit(frame.model, &self.x, self.lbfgs.gradient()));
        let outcome = SolveOutcome { stuck, x: &self.x, cost: report.cost, weights };
        report.iterations += self.escape.after_solve(outcome, options, &mut f);
        report
    }

    /// One step of the escape under way: `None` when the regular solve should run this frame
    /// (arrived at the target, or the escape was abandoned because the step would raise the
    /// collision cost).
    fn travel(&mut self, time: f64) -> Option<MinimizeReport> {
        let arrived = self.escape.travel(&self.x, &self.lo, &self.hi, &mut self.next);
        let before = self.collision_cost(time, false);
        let after = self.collision_cost(time, true);
        if after > before + 1e-12 {
            self.escape.abandon();
            return None;
        }
        self.x.copy_from_slice(&self.next);
        if arrived {
            self.escape.abandon();
            return None;
        }
        // `next` is free again: it takes the gradient nobody reads.
        let frame =
            FrameCost { model: &self.model, objectives: &self.objectives, terms: &self.terms, history: &self.history, collision: &self.collision, time };
        let cost = frame.total(&mut self.kin, &self.x, &mut self.next);
        Some(MinimizeReport { cost, iterations: 0, converged: false })
    }

    /// The unweighted collision cost at the current point, or at the travel point `next`.
    fn collision_cost(&mut self, time: f64, next: bool) -> f64 {
        let x = if next { &self.next } else { &self.x };
        self.kin.update(&self.model, x);
        let ctx = EvalContext { model: &self.model, kin: &self.kin, x, history: &self.history, time, collision: &self.collision };
        self.collision.avoidance_cost(&ctx, 0.0, &mut [])
    }
}
