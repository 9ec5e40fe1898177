//! Which link–link pairs are checked for self-collision.
//!
//! A pair is excluded when its links are rigidly joined (fixed joints merge links into one rigid
//! group), adjacent (their groups are joined by one movable joint), touching at the home pose
//! (every joint at 0, clamped into its limits: coarse collision models such as the Panda's spheres
//! or fitted capsules overlap there by design, and the robot would otherwise start "in collision"),
//! or found touching in at least half of [`SAMPLES`] seeded random configurations within the joint
//! limits (such pairs always touch, e.g. overlapping primitives around a joint). Everything else is checked.

use super::body::{closest, Body, Placed};
use crate::random::SplitMix64;
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};

/// Random configurations sampled to find pairs that always touch.
pub(crate) const SAMPLES: usize = 100;

/// Rigid group of each link: links joined by fixed joints share a group.
fn rigid_groups(model: &RobotModel) -> Vec<usize> {
    let mut group: Vec<usize> = (0..model.links.len()).collect();
    // Joints are sorted parents-first, so one pass propagates groups down the tree.
    for j in &model.joints {
        if !j.kind.is_movable() {
            group[j.child_link] = group[j.parent_link];
        }
    }
    group
}

/// A pair of links and the body pairs between them.
type LinkPair = ((usize, usize), Vec<(usize, usize)>);

/// Body index pairs `(a, b)`, `a < b`, of link bodies to check for self-collision.
pub(crate) fn self_collision_pairs(model: &RobotModel, bodies: &[Body], seed: u64) -> Vec<(usize, usize)> {
    let group = rigid_groups(model);
    let adjacent = |a: usize, b: usize| {
        model.joints.iter().any(|j| {
            let (p, c) = (group[j.parent_link], group[j.child_link]);
            (p == group[a] && c == group[b]) || (p == group[b] && c == group[a])
        })
    };
    // Candidate link pairs and their body pairs.
    let mut candidates: Vec<LinkPair> = Vec::new();
    for (i, a) in bodies.iter().enumerate() {
        for (k, b) in bodies.iter().enumerate().skip(i + 1) {
            let (Some(la), Some(lb)) = (a.link(), b.link()) else { continue };
            if group[la] == group[lb] || adjacent(la, lb) {
                continue;
            }
            let key = (la.min(lb), la.max(lb));
            match candidates.iter_mut().find(|(k2, _)| *k2 == key) {
                Some((_, list)) => list.push((i, k)),
                None => candidates.push((key, vec![(i, k)])),
            }
        }
    }
    if candidates.is_empty() {
        return Vec::new();
    }
    let mut touching = vec![0usize; candidates.len()];
    let mut rng = SplitMix64::new(seed ^ 0x5E1F_C011_1DE5);
    let mut kin = Kinematics::new(model);
    let mut x = vec![0.0; model.variable_count()];
    let touching_at = |kin: &Kinematics, list: &[(usize, usize)]| {
        let placed: Vec<(usize, Placed)> = list.iter().flat_map(|&(i, k)| [(i, bodies[i].place(kin)), (k, bodies[k].place(kin))]).collect();
        list.iter().enumerate().any(|(n, &(i, k))| {
            let (pi, pk) = (&placed[2 * n].1, &placed[2 * n + 1].1);
            closest(&bodies[i], pi, &bodies[k], pk, 1e-9).is_some_and(|p| p.distance <= 0.0)
        })
    };
    for v in ROOT_VARS..x.len() {
        let (lo, hi) = model.variable_limits(v);
        x[v] = 0.0f64.clamp(lo, hi);
    }
    kin.update(model, &x);
    candidates.retain(|(_, list)| !touching_at(&kin, list));
    for _ in 0..SAMPLES {
        for (v, value) in x.iter_mut().enumerate().skip(ROOT_VARS) {
            let (lo, hi) = model.variable_limits(v);
            let (lo, hi) = if lo.is_finite() && hi.is_finite() { (lo, hi) } else { (-std::f64::consts::PI, std::f64::consts::PI) };
            *value = rng.range(lo, hi);
        }
        kin.update(model, &x);
        let placed: Vec<Placed> = bodies.iter().map(|b| b.place(&kin)).collect();
        for (c, (_, list)) in candidates.iter().enumerate() {
            let touch = |&(i, k): &(usize, usize)| closest(&bodies[i], &placed[i], &bodies[k], &placed[k], 1e-9).is_some_and(|p| p.distance <= 0.0);
            if list.iter().any(touch) {
                touching[c] += 1;
            }
        }
    }
    candidates
        .into_iter()
        .zip(touching)
        .filter(|(_, t)| *t * 2 < SAMPLES)
        .flat_map(|((_, list), _)| list)
        .collect()
}
