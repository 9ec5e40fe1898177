//! The solver: a robot model, named weighted objectives, and the per-frame solve.

use std::collections::HashMap;

use serde::Deserialize;

use crate::error::finite;
use crate::goals::Goal;
use crate::objectives::{EvalContext, ObjectiveSpec, WeightedObjective};
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::solve::{frame_bounds, validate_root_bounds, Lbfgsb, RootBounds, SolveOptions};
use crate::state::{History, LinkFrame, NamedValue, ObjectiveCost, State, Transform, NOMINAL_STEP};
use crate::SolverError;

/// Everything needed to build a [`Solver`].
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SolverConfig {
    /// URDF text.
    pub urdf: String,
    #[serde(default)]
    pub objectives: Vec<ObjectiveSpec>,
    /// Root bounds (x, y, z, roll, pitch, yaw); a fixed base at the origin when absent.
    #[serde(default)]
    pub root_bounds: Option<RootBounds>,
    /// Initial joint values by joint name (actuated joints only); 0 (clamped into limits) otherwise.
    #[serde(default)]
    pub initial_joints: HashMap<String, f64>,
    #[serde(default)]
    pub options: SolveOptions,
}

/// One frame's request: its time and any goal or weight changes (partial; they persist).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SolveInput {
    /// Seconds; never decreasing from one solve to the next.
    pub time: f64,
    #[serde(default)]
    pub goals: HashMap<String, Goal>,
    #[serde(default)]
    pub weights: HashMap<String, f64>,
}

/// Solves a robot pose per frame from weighted objectives. Build with [`Solver::new`].
#[derive(Debug)]
pub struct Solver {
    model: RobotModel,
    objectives: Vec<WeightedObjective>,
    by_name: HashMap<String, usize>,
    root_bounds: RootBounds,
    options: SolveOptions,
    kin: Kinematics,
    x: Vec<f64>,
    history: History,
    last_time: Option<f64>,
    lbfgs: Lbfgsb,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Solver {
    /// Parses the URDF, resolves every objective's names and validates every number.
    pub fn new(config: &SolverConfig) -> Result<Solver, SolverError> {
        let model = RobotModel::from_urdf_str(&config.urdf)?;
        let options = config.options.validated()?;
        let root_bounds = validate_root_bounds(&config.root_bounds.unwrap_or_default())?;
        let mut objectives = Vec::with_capacity(config.objectives.len());
        let mut by_name = HashMap::new();
        for spec in &config.objectives {
            if by_name.insert(spec.name.clone(), objectives.len()).is_some() {
                return Err(SolverError::DuplicateObjective { name: spec.name.clone() });
            }
            objectives.push(spec.build(&model)?);
        }
        let n = model.variable_count();
        let mut x = vec![0.0; n];
        for (v, b) in root_bounds.iter().enumerate() {
            x[v] = b.value;
        }
        for (name, &value) in &config.initial_joints {
            let j = model.movable_joint_index(name)?;
            let value = finite(&format!("initial value of joint '{name}'"), value)?;
            let pos = model.actuated.iter().position(|&a| a == j).ok_or_else(|| {
                SolverError::invalid_input(format!("joint '{name}' is a mimic joint; set its master instead"))
            })?;
            x[ROOT_VARS + pos] = value;
        }
        for v in ROOT_VARS..n {
            let (lo, hi) = model.variable_limits(v);
            x[v] = x[v].clamp(lo, hi);
        }
        let kin = Kinematics::new(&model);
        let mut history = History::default();
        history.push_newest(x.clone());
        Ok(Solver {
            kin,
            x,
            history,
            last_time: None,
            lbfgs: Lbfgsb::new(n),
            lo: vec![0.0; n],
            hi: vec![0.0; n],
            model,
            objectives,
            by_name,
            root_bounds,
            options,
        })
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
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

    /// Applies the input's goal and weight changes, then solves the frame at `input.time`.
    /// On any error nothing changes: goals, weights and the last solved state stay as they were.
    pub fn solve(&mut self, input: &SolveInput) -> Result<State, SolverError> {
        let time = finite("time", input.time)?;
        if let Some(last) = self.last_time {
            if time < last {
                return Err(SolverError::InvalidNumber {
                    field: "time".into(),
                    reason: format!("{time} is before the previous frame's time {last}"),
                });
            }
        }
        let mut goal_updates = Vec::with_capacity(input.goals.len());
        for (name, goal) in &input.goals {
            let i = self.objective_index(name)?;
            goal_updates.push((i, goal.validated(&format!("goal of '{name}'"))?));
            let o = &self.objectives[i];
            if o.objective.goal_type() != Some(goal.goal_type()) {
                return Err(SolverError::WrongGoalType {
                    objective: name.clone(),
                    expected: o.objective.goal_type().map_or("no", |t| t.name()).to_string(),
                    got: goal.goal_type().name().to_string(),
                });
            }
        }
        let mut weight_updates = Vec::with_capacity(input.weights.len());
        for (name, &w) in &input.weights {
            let i = self.objective_index(name)?;
            let w = finite(&format!("weight of '{name}'"), w)?;
            if w < 0.0 {
                return Err(SolverError::InvalidNumber { field: format!("weight of '{name}'"), reason: "is negative".into() });
            }
            weight_updates.push((i, w));
        }
        // Everything is valid: apply.
        for (i, goal) in goal_updates {
            self.objectives[i].objective.set_goal(&goal);
        }
        for (i, w) in weight_updates {
            self.objectives[i].weight = w;
        }
        let dt = self.last_time.map_or(NOMINAL_STEP, |last| time - last);
        self.history.set_current_step(dt);
        for o in &mut self.objectives {
            o.objective.advance(time);
        }
        frame_bounds(&self.model, &self.root_bounds, self.history.previous(0), self.history.step(0), &mut self.lo, &mut self.hi);

        let (model, objectives, history, kin) = (&self.model, &self.objectives, &self.history, &mut self.kin);
        let report = self.lbfgs.minimize(&mut self.x, &self.lo, &self.hi, self.options.max_iterations, self.options.tolerance, |x, grad| {
            total_cost(model, objectives, history, kin, time, x, grad)
        });
        self.kin.update(&self.model, &self.x);
        let state = self.state(time, report.iterations, report.converged);
        self.history.push_newest(self.x.clone());
        self.last_time = Some(time);
        Ok(state)
    }

    fn state(&self, time: f64, iterations: usize, converged: bool) -> State {
        let (model, kin) = (&self.model, &self.kin);
        let mut scratch = vec![0.0; self.x.len()];
        let ctx = EvalContext { model, kin, x: &self.x, history: &self.history, time };
        let costs: Vec<ObjectiveCost> = self
            .objectives
            .iter()
            .map(|o| ObjectiveCost { name: o.name.clone(), cost: o.objective.evaluate(&ctx, 0.0, &mut scratch), weight: o.weight })
            .collect();
        let frames = model
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let world = kin.link_world[i];
                let local = match l.parent_joint {
                    Some(j) => kin.link_world[model.joints[j].parent_link].inverse() * world,
                    None => world,
                };
                LinkFrame { link: l.name.clone(), world: (&world).into(), local: (&local).into() }
            })
            .collect();
        let joints = model
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.kind.is_movable())
            .map(|(i, j)| NamedValue { name: j.name.clone(), value: kin.joint_values[i] })
            .collect();
        State {
            time,
            joint_values: self.x[ROOT_VARS..].to_vec(),
            joints,
            origin: Transform::from(&kin.root),
            frames,
            proximity: Vec::new(),
            center_of_mass: center_of_mass(model, kin),
            total_cost: costs.iter().map(|c| c.cost * c.weight).sum(),
            costs,
            iterations,
            converged,
        }
    }
}

/// `Σ wᵢ · costᵢ(x)` and its gradient, with forward kinematics computed once for all objectives.
fn total_cost(
    model: &RobotModel,
    objectives: &[WeightedObjective],
    history: &History,
    kin: &mut Kinematics,
    time: f64,
    x: &[f64],
    grad: &mut [f64],
) -> f64 {
    kin.update(model, x);
    grad.iter_mut().for_each(|g| *g = 0.0);
    let ctx = EvalContext { model, kin, x, history, time };
    objectives.iter().filter(|o| o.weight > 0.0).map(|o| o.weight * o.objective.evaluate(&ctx, o.weight, grad)).sum()
}

/// Mass-weighted centre of the links' inertial origins; the plain mean of link origins when the
/// URDF has no masses.
pub(crate) fn center_of_mass(model: &RobotModel, kin: &Kinematics) -> [f64; 3] {
    let total: f64 = model.links.iter().map(|l| l.mass).sum();
    if total <= 0.0 {
        let sum = kin.link_world.iter().fold(nalgebra::Vector3::zeros(), |acc, t| acc + t.translation.vector);
        return (sum / model.links.len() as f64).into();
    }
    let sum = model
        .links
        .iter()
        .zip(&kin.link_world)
        .fold(nalgebra::Vector3::zeros(), |acc, (l, t)| acc + (t * l.center_of_mass).coords * l.mass);
    (sum / total).into()
}
