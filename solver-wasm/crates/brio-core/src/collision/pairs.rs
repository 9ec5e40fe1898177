//! Which link–link pairs are checked for self-collision, and why the others are not.
//!
//! A pair is excluded when its links are rigidly joined (fixed joints merge links into one rigid
//! group), adjacent (their groups are joined by one movable joint), closer than the self margin at
//! the home pose (every joint at 0, clamped into its limits: coarse collision models such as the
//! Panda's spheres or fitted capsules overlap there by design, and hulls fitted to a hand's meshes
//! sit millimetres apart; checked, such a pair would start inside its barrier and be pushed apart
//! on every frame, fighting every other objective: on Romeo's 44 fitted hulls that was 60 finger
//! pairs, 25 ms and 64 iterations a frame instead of 2 ms and 38),
//! or found touching in at least half of [`SAMPLES`] seeded random configurations within the joint
//! limits (such pairs always touch, e.g. overlapping primitives around a joint). Everything else is checked.
//!
//! Set-up is linear in the number of body pairs per sample: link pairs are grouped by sorting (no
//! search per pair), adjacency is one lookup, bounding spheres reject most pairs before parry, and
//! a pair stops being tested once its verdict is decided.

use serde::Serialize;

use super::body::{closest, Body, Placed};
use crate::random::SplitMix64;
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};

/// Random configurations sampled to find pairs that always touch.
pub(crate) const SAMPLES: usize = 100;

/// Why a link pair is not checked for self-collision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub enum PairExclusion {
    /// Joined by fixed joints: they never move relative to each other.
    SameRigidBody,
    /// Joined by one movable joint.
    Adjacent,
    /// Their shapes are closer than the self margin (`options.collision.selfMargin`) at the home pose.
    CloseAtHome,
    /// Their shapes overlap in at least half of the sampled configurations.
    AlwaysTouching,
}

/// One link pair (both links have collision bodies) and its verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LinkPairVerdict {
    pub links: (usize, usize),
    pub excluded: Option<PairExclusion>,
}

/// The self-collision pairs: body index pairs to check and every link pair's verdict.
#[derive(Debug, Clone, Default)]
pub(crate) struct SelfPairs {
    pub checked: Vec<(usize, usize)>,
    pub verdicts: Vec<LinkPairVerdict>,
}

/// A link pair as `Solver::collision_pairs` reports it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct CollisionPair {
    pub link1: String,
    pub link2: String,
    /// Checked for self-collision (then `excluded` is `None`).
    pub checked: bool,
    pub excluded: Option<PairExclusion>,
}

impl super::CollisionWorld {
    /// Every link pair whose links both have collision bodies, in link order, with its verdict.
    pub fn pairs(&self, model: &RobotModel) -> Vec<CollisionPair> {
        let name = |l: usize| model.links[l].name.clone();
        self.self_pairs
            .verdicts
            .iter()
            .map(|v| CollisionPair { link1: name(v.links.0), link2: name(v.links.1), checked: v.excluded.is_none(), excluded: v.excluded })
            .collect()
    }
}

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

/// Whether two bodies' placed shapes touch.
fn touch(bodies: &[Body], placed: &[Placed], (i, k): (usize, usize)) -> bool {
    closest(&bodies[i], &placed[i], &bodies[k], &placed[k], 1e-9).is_some_and(|p| p.distance <= 0.0)
}

/// Whether two bodies' placed shapes are closer than `within`.
fn closer_than(bodies: &[Body], placed: &[Placed], (i, k): (usize, usize), within: f64) -> bool {
    closest(&bodies[i], &placed[i], &bodies[k], &placed[k], within).is_some()
}

/// One candidate link pair: its links and its range in the body-pair list.
struct Candidate {
    links: (usize, usize),
    range: std::ops::Range<usize>,
}

// Long on purpose: the candidate pairs and their sampled verdicts share the body-pair ranges and the
// placed shapes; a split would pass all of them between the two halves.
pub(crate) fn self_collision_pairs(model: &RobotModel, bodies: &[Body], self_margin: f64, seed: u64) -> SelfPairs {
    let group = rigid_groups(model);
    // The group each group hangs from through its one movable parent joint.
    let mut parent_group: Vec<Option<usize>> = vec![None; model.links.len()];
    for j in model.joints.iter().filter(|j| j.kind.is_movable()) {
        parent_group[group[j.child_link]] = Some(group[j.parent_link]);
    }
    let adjacent = |ga: usize, gb: usize| parent_group[ga] == Some(gb) || parent_group[gb] == Some(ga);
    // Link bodies sorted by link, so each link pair's body pairs come out together.
    let mut order: Vec<(usize, usize)> = bodies.iter().enumerate().filter_map(|(i, b)| Some((b.link()?, i))).collect();
    order.sort_unstable();
    let mut spans: Vec<(usize, std::ops::Range<usize>)> = Vec::new();
    for (n, &(l, _)) in order.iter().enumerate() {
        match spans.last_mut() {
            Some((last, r)) if *last == l => r.end = n + 1,
            _ => spans.push((l, n..n + 1)),
        }
    }
    let mut out = SelfPairs::default();
    let mut body_pairs: Vec<(usize, usize)> = Vec::new();
    let mut candidates: Vec<Candidate> = Vec::new();
    for (s, (la, ra)) in spans.iter().enumerate() {
        for (lb, rb) in &spans[s + 1..] {
            let links = (*la, *lb);
            let excluded = if group[*la] == group[*lb] {
                Some(PairExclusion::SameRigidBody)
            } else if adjacent(group[*la], group[*lb]) {
                Some(PairExclusion::Adjacent)
            } else {
                let start = body_pairs.len();
                for &(_, i) in &order[ra.clone()] {
                    for &(_, k) in &order[rb.clone()] {
                        body_pairs.push((i.min(k), i.max(k)));
                    }
                }
                candidates.push(Candidate { links, range: start..body_pairs.len() });
                None
            };
            if excluded.is_some() {
                out.verdicts.push(LinkPairVerdict { links, excluded });
            }
        }
    }
    if candidates.is_empty() {
        return out;
    }
    let mut kin = Kinematics::new(model);
    let mut x = vec![0.0; model.variable_count()];
    for (v, xv) in x.iter_mut().enumerate().skip(ROOT_VARS) {
        let (lo, hi) = model.variable_limits(v);
        *xv = 0.0f64.clamp(lo, hi);
    }
    kin.update(model, &x);
    let mut placed: Vec<Placed> = bodies.iter().map(|b| b.place(&kin)).collect();
    let (at_home, mut open): (Vec<Candidate>, Vec<Candidate>) =
        candidates.into_iter().partition(|c| body_pairs[c.range.clone()].iter().any(|&p| closer_than(bodies, &placed, p, self_margin)));
    out.verdicts.extend(at_home.iter().map(|c| LinkPairVerdict { links: c.links, excluded: Some(PairExclusion::CloseAtHome) }));
    // Per open candidate: samples in which it touched, and in which it did not.
    let mut counts = vec![(0usize, 0usize); open.len()];
    let mut decided: Vec<(Candidate, bool)> = Vec::with_capacity(open.len());
    let mut rng = SplitMix64::new(seed ^ 0x5E1F_C011_1DE5);
    for _ in 0..SAMPLES {
        if open.is_empty() {
            break;
        }
        for (v, value) in x.iter_mut().enumerate().skip(ROOT_VARS) {
            let (lo, hi) = model.variable_limits(v);
            let (lo, hi) = if lo.is_finite() && hi.is_finite() { (lo, hi) } else { (-std::f64::consts::PI, std::f64::consts::PI) };
            *value = rng.range(lo, hi);
        }
        kin.update(model, &x);
        for (p, b) in placed.iter_mut().zip(bodies) {
            *p = b.place(&kin);
        }
        let mut c = 0;
        while c < open.len() {
            let hit = body_pairs[open[c].range.clone()].iter().any(|&p| touch(bodies, &placed, p));
            let (yes, no) = &mut counts[c];
            if hit {
                *yes += 1;
            } else {
                *no += 1;
            }
            // At least half touching excludes; more than half not touching keeps.
            let verdict = if *yes * 2 >= SAMPLES {
                Some(true)
            } else if *no * 2 > SAMPLES {
                Some(false)
            } else {
                None
            };
            match verdict {
                Some(always) => {
                    decided.push((open.swap_remove(c), always));
                    counts.swap_remove(c);
                }
                None => c += 1,
            }
        }
    }
    decided.sort_by_key(|(c, _)| c.range.start);
    for (c, always) in decided {
        if always {
            out.verdicts.push(LinkPairVerdict { links: c.links, excluded: Some(PairExclusion::AlwaysTouching) });
        } else {
            out.verdicts.push(LinkPairVerdict { links: c.links, excluded: None });
            out.checked.extend_from_slice(&body_pairs[c.range]);
        }
    }
    out.checked.sort_unstable();
    out.verdicts.sort_unstable_by_key(|v| v.links);
    out
}
