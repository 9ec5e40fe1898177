//! The collision world: URDF primitives and user shapes as bodies, the checked pairs, the
//! Collision Avoidance cost with its analytic gradient, and proximity reports.

use std::cell::RefCell;

use nalgebra::{Isometry3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry3d_f64::shape::SharedShape;

use super::barrier::barrier;
use super::body::{approach, spheres_within, Approach, Body, Closest, Owner, Placed};
use super::memo::{PairMemo, Relative, LOOKAHEAD};
use super::pairs::{self_collision_pairs, SelfPairs};
use super::settings::CollisionSettings;
use super::shape::{parry_shape, pose_of, urdf_shape, ShapeSpec, ShapeUpdate, WORLD_FRAME};
use crate::error::closest_names;
use crate::eval::EvalContext;
use crate::robot::{add_point_gradient, Kinematics, RobotModel};
use crate::SolverError;

/// A user shape as validated: its spec, owner, pose and parry shape (with axis offset).
#[derive(Clone)]
struct UserShape {
    spec: ShapeSpec,
    owner: Option<usize>,
    pose: Isometry3<f64>,
    shape: SharedShape,
    offset: Isometry3<f64>,
}

/// Every collision body and the pairs that are checked. Built once; changed only by
/// [`CollisionWorld::apply`], which rebuilds exactly as construction does.
///
/// Per evaluation, every link body is placed once (world pose and bounding-sphere centre, kept in
/// a reused scratch buffer); world bodies never move, so their placements and a bounding-volume
/// tree over their AABBs are built with the world. A link body only meets the world bodies whose
/// AABB overlaps its bounding sphere grown by the distance of interest, then bounding spheres,
/// and only the survivors reach parry's exact contact query.
#[derive(Clone, Default)]
pub struct CollisionWorld {
    settings: CollisionSettings,
    seed: u64,
    urdf_bodies: Vec<Body>,
    user: Vec<UserShape>,
    pub(super) link_bodies: Vec<Body>,
    world_bodies: Vec<Body>,
    pub(super) world_names: Vec<String>,
    world_placed: Vec<Placed>,
    world_tree: Bvh,
    pub(super) self_pairs: SelfPairs,
    /// Scratch: the link bodies' placements of the evaluation under way.
    placed: RefCell<Vec<Placed>>,
    /// Per checked self pair, what its last exact query found (see `memo.rs`).
    self_memos: RefCell<Vec<PairMemo>>,
    /// Per link body, its gap to the nearest world body when last queried.
    world_memos: RefCell<Vec<PairMemo>>,
    /// Exact queries the memos saved (counted in tests only).
    #[cfg(test)]
    pub(super) memo_skips: std::cell::Cell<usize>,
}

impl std::fmt::Debug for CollisionWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CollisionWorld")
            .field("link_bodies", &self.link_bodies.len())
            .field("world_bodies", &self.world_names)
            .field("self_pairs", &self.self_pairs.checked.len())
            .finish()
    }
}

impl CollisionWorld {
    /// A world with no bodies at all.
    pub fn empty() -> CollisionWorld {
        CollisionWorld::default()
    }

    /// The robot's URDF primitives (meshes are skipped) plus `shapes`.
    pub fn new(model: &RobotModel, shapes: &[ShapeSpec], settings: CollisionSettings, seed: u64) -> Result<CollisionWorld, SolverError> {
        let mut urdf_bodies = Vec::new();
        for (l, link) in model.links.iter().enumerate() {
            for c in &link.collisions {
                if let Some((shape, offset)) = urdf_shape(&link.name, &c.geometry) {
                    urdf_bodies.push(Body::new(Owner::Link(l), c.origin * offset, shape));
                }
            }
        }
        let mut world = CollisionWorld { settings, seed, urdf_bodies, ..CollisionWorld::default() };
        let updates: Vec<ShapeUpdate> = shapes.iter().map(|s| ShapeUpdate::Add { shape: s.clone() }).collect();
        world.edit(model, &updates)?;
        world.rebuild(model, true);
        Ok(world)
    }

    /// Applies run-time shape updates in order. On any error nothing changes.
    pub fn apply(&mut self, model: &RobotModel, updates: &[ShapeUpdate]) -> Result<(), SolverError> {
        if updates.is_empty() {
            return Ok(());
        }
        let mut next = self.clone();
        let links_changed = next.edit(model, updates)?;
        next.rebuild(model, links_changed);
        *self = next;
        Ok(())
    }

    /// Edits the user shape list; returns whether a link-attached shape changed.
    fn edit(&mut self, model: &RobotModel, updates: &[ShapeUpdate]) -> Result<bool, SolverError> {
        let mut links_changed = false;
        for u in updates {
            match u {
                ShapeUpdate::Add { shape } => {
                    let s = self.validate(model, shape)?;
                    links_changed |= s.owner.is_some();
                    self.user.push(s);
                }
                ShapeUpdate::Move { name, pose } => {
                    let i = self.find(name)?;
                    self.user[i].pose = pose_of(name, pose)?;
                    self.user[i].spec.pose = *pose;
                    links_changed |= self.user[i].owner.is_some();
                }
                ShapeUpdate::Delete { name } => {
                    let i = self.find(name)?;
                    links_changed |= self.user.remove(i).owner.is_some();
                }
            }
        }
        Ok(links_changed)
    }

    fn find(&self, name: &str) -> Result<usize, SolverError> {
        self.user.iter().position(|s| s.spec.name == name).ok_or_else(|| {
            let closest = closest_names(name, self.user.iter().map(|s| s.spec.name.as_str()), 3);
            let hint = if closest.is_empty() { String::new() } else { format!("; closest valid names: {}", closest.join(", ")) };
            SolverError::invalid_input(format!("unknown shape '{name}'{hint}"))
        })
    }

    fn validate(&self, model: &RobotModel, spec: &ShapeSpec) -> Result<UserShape, SolverError> {
        let name = &spec.name;
        if name.trim().is_empty() {
            return Err(SolverError::invalid_input("a shape has an empty name"));
        }
        if self.user.iter().any(|s| &s.spec.name == name) {
            return Err(SolverError::invalid_input(format!("two shapes are named '{name}'")));
        }
        if model.links.iter().any(|l| &l.name == name) {
            return Err(SolverError::invalid_input(format!("shape name '{name}' is already a link name; pick another")));
        }
        let owner = if spec.frame == WORLD_FRAME {
            None
        } else {
            // The frame may also be "world": offer it among the closest names.
            Some(model.link_index(&spec.frame).map_err(|e| match e {
                SolverError::UnknownLink { name, mut closest } => {
                    closest.insert(0, WORLD_FRAME.to_string());
                    closest.truncate(4);
                    SolverError::UnknownLink { name, closest }
                }
                other => other,
            })?)
        };
        let pose = pose_of(name, &spec.pose)?;
        let (shape, offset) = parry_shape(name, &spec.geometry)?;
        Ok(UserShape { spec: spec.clone(), owner, pose, shape, offset })
    }

    /// Rebuilds the bodies from the URDF and user shapes (and the self pairs if links changed).
    fn rebuild(&mut self, model: &RobotModel, links_changed: bool) {
        self.link_bodies = self.urdf_bodies.clone();
        self.world_bodies.clear();
        self.world_names.clear();
        for s in &self.user {
            match s.owner {
                Some(l) => self.link_bodies.push(Body::new(Owner::Link(l), s.pose * s.offset, s.shape.clone())),
                None => {
                    self.world_bodies.push(Body::new(Owner::World(self.world_names.len()), s.pose * s.offset, s.shape.clone()));
                    self.world_names.push(s.spec.name.clone());
                }
            }
        }
        if links_changed {
            self.self_pairs = self_collision_pairs(model, &self.link_bodies, self.settings.self_margin, self.seed);
        }
        let kin = Kinematics::new(model);
        self.world_placed = self.world_bodies.iter().map(|b| b.place(&kin)).collect();
        let boxes: Vec<Aabb> = self.world_bodies.iter().map(|b| b.shape.compute_aabb(&b.local)).collect();
        self.world_tree = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        self.placed = RefCell::new(Vec::with_capacity(self.link_bodies.len()));
        self.self_memos = RefCell::new(vec![PairMemo::default(); self.self_pairs.checked.len()]);
        self.world_memos = RefCell::new(vec![PairMemo::default(); self.link_bodies.len()]);
    }

    /// Calls `visit(a, b, closest)` for every checked self pair closer than `self_within` and every
    /// link–world pair closer than `world_within`, at kinematics `kin`.
    pub(super) fn for_each_close(&self, kin: &Kinematics, self_within: f64, world_within: f64, mut visit: impl FnMut(&Body, &Body, Closest)) {
        let mut placed = self.placed.borrow_mut();
        placed.clear();
        placed.extend(self.link_bodies.iter().map(|b| b.place(kin)));
        let mut memos = self.self_memos.borrow_mut();
        for (&(i, k), memo) in self.self_pairs.checked.iter().zip(memos.iter_mut()) {
            let (a, b, pa, pb) = (&self.link_bodies[i], &self.link_bodies[k], &placed[i], &placed[k]);
            if !spheres_within(a, pa, b, pb, self_within) {
                continue;
            }
            let now = Relative::of(pa, pb);
            if memo.rules_out(&now, b.radius, self_within) {
                #[cfg(test)]
                self.memo_skips.set(self.memo_skips.get() + 1);
                continue;
            }
            match approach(a, pa, b, pb, self_within, LOOKAHEAD) {
                Approach::Close(c) => {
                    *memo = PairMemo::default();
                    visit(a, b, c);
                }
                Approach::Apart(gap) => *memo = PairMemo::new(gap, now),
            }
        }
        if self.world_bodies.is_empty() {
            return;
        }
        let mut world_memos = self.world_memos.borrow_mut();
        for ((a, pa), memo) in self.link_bodies.iter().zip(placed.iter()).zip(world_memos.iter_mut()) {
            // World bodies never move: one memo per link body, its gap to the nearest of them.
            let now = Relative::absolute(pa);
            if memo.rules_out(&now, a.radius, world_within) {
                #[cfg(test)]
                self.memo_skips.set(self.memo_skips.get() + 1);
                continue;
            }
            // The bodies the tree leaves out are at least `lookahead` beyond `world_within`.
            let mut gap = world_within + LOOKAHEAD;
            let r = Vector3::repeat(a.radius + gap);
            for w in self.world_tree.intersect_aabb(&Aabb::new(pa.center - r, pa.center + r)) {
                let (b, pb) = (&self.world_bodies[w as usize], &self.world_placed[w as usize]);
                if !spheres_within(a, pa, b, pb, world_within) {
                    gap = gap.min((pa.center - pb.center).norm() - a.radius - b.radius);
                    continue;
                }
                match approach(a, pa, b, pb, world_within, LOOKAHEAD) {
                    Approach::Close(c) => {
                        gap = f64::NEG_INFINITY;
                        visit(a, b, c);
                    }
                    Approach::Apart(g) => gap = gap.min(g),
                }
            }
            *memo = PairMemo::new(gap, now);
        }
    }

    pub fn settings(&self) -> &CollisionSettings {
        &self.settings
    }

    /// Forgets what the self pairs' last queries found (tests compare with and without the memos).
    #[cfg(test)]
    pub(super) fn forget_memos(&self) {
        self.self_memos.borrow_mut().iter_mut().for_each(|m| *m = PairMemo::default());
        self.world_memos.borrow_mut().iter_mut().for_each(|m| *m = PairMemo::default());
    }

    /// Number of link–link body pairs checked for self-collision.
    pub fn self_pair_count(&self) -> usize {
        self.self_pairs.checked.len()
    }

    /// `Σ barrier(d, margin)` over checked self pairs (self margin) and link–world pairs (margin),
    /// adding `scale · ∂/∂x` through the closest points: moving body a's witness point along the
    /// normal n (a → b) changes d by `−n·δp_a`, moving b's by `+n·δp_b`.
    pub(crate) fn avoidance_cost(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let mut cost = 0.0;
        let (self_margin, margin) = (self.settings.self_margin, self.settings.margin);
        self.for_each_close(ctx.kin, self_margin, margin, |a, b, c| {
            let m = if b.link().is_some() { self_margin } else { margin };
            let (phi, slope) = barrier(c.distance, m);
            cost += phi;
            if scale != 0.0 {
                if let Some(l) = a.link() {
                    add_point_gradient(ctx.model, ctx.kin, l, &c.point_a, &(c.normal * -slope), scale, grad);
                }
                if let Some(l) = b.link() {
                    add_point_gradient(ctx.model, ctx.kin, l, &c.point_b, &(c.normal * slope), scale, grad);
                }
            }
        });
        cost
    }
}

#[cfg(test)]
impl CollisionWorld {
    /// Distinct (link, link) pairs checked for self-collision, smaller index first.
    pub(crate) fn link_pairs(&self) -> Vec<(usize, usize)> {
        let mut pairs: Vec<(usize, usize)> = self
            .self_pairs
            .checked
            .iter()
            .filter_map(|&(i, k)| {
                let (a, b) = (self.link_bodies[i].link()?, self.link_bodies[k].link()?);
                Some((a.min(b), a.max(b)))
            })
            .collect();
        pairs.sort();
        pairs.dedup();
        pairs
    }

    pub(crate) fn world_shape_names(&self) -> Vec<String> {
        self.world_names.clone()
    }
}
