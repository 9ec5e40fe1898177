//! A convex hull's support function by hill climbing over its edges, for parry's GJK.
//!
//! parry's `ConvexPolyhedron` finds a support point by scanning every vertex; a fitted link hull
//! has 30–170, and GJK asks for support points a dozen times per query: profiled on Romeo's 44
//! hulls, that scan was 84 % of the solve. On a convex polytope a vertex that no neighbour beats is
//! the support point, so we start at the best of the six axis-extreme vertices and walk to a better
//! neighbour while there is one: a few dot products instead of all of them. Stateless (no warm
//! start), so every query gives the same answer whatever was asked before.

use nalgebra::{Point3, Vector3};
use parry3d_f64::shape::{ConvexPolyhedron, SupportMap};

#[derive(Debug, Clone)]
pub(crate) struct HillHull {
    points: Vec<Point3<f64>>,
    /// Neighbours of vertex `v`: `neighbours[offsets[v]..offsets[v + 1]]`.
    offsets: Vec<u32>,
    neighbours: Vec<u32>,
    /// The vertices extreme along +x, −x, +y, −y, +z, −z.
    starts: [u32; 6],
}

impl HillHull {
    pub fn new(hull: &ConvexPolyhedron) -> HillHull {
        let points = hull.points().to_vec();
        let mut lists: Vec<Vec<u32>> = vec![Vec::new(); points.len()];
        for e in hull.edges() {
            let (a, b) = (e.vertices[0], e.vertices[1]);
            lists[a as usize].push(b);
            lists[b as usize].push(a);
        }
        let mut offsets = Vec::with_capacity(points.len() + 1);
        let mut neighbours = Vec::new();
        offsets.push(0);
        for mut l in lists {
            l.sort_unstable();
            l.dedup();
            neighbours.extend(l);
            offsets.push(neighbours.len() as u32);
        }
        let extreme = |d: Vector3<f64>| (0..points.len()).max_by(|&i, &k| points[i].coords.dot(&d).total_cmp(&points[k].coords.dot(&d))).unwrap_or(0) as u32;
        let starts = [Vector3::x(), -Vector3::x(), Vector3::y(), -Vector3::y(), Vector3::z(), -Vector3::z()].map(extreme);
        HillHull { points, offsets, neighbours, starts }
    }
}

impl SupportMap for HillHull {
    fn local_support_point(&self, dir: &Vector3<f64>) -> Point3<f64> {
        let score = |v: u32| self.points[v as usize].coords.dot(dir);
        let mut best = self.starts[0];
        let mut best_score = score(best);
        for &s in &self.starts[1..] {
            let d = score(s);
            if d > best_score {
                (best, best_score) = (s, d);
            }
        }
        loop {
            let (from, to) = (self.offsets[best as usize] as usize, self.offsets[best as usize + 1] as usize);
            let mut next = best;
            for &n in &self.neighbours[from..to] {
                let d = score(n);
                if d > best_score {
                    (next, best_score) = (n, d);
                }
            }
            if next == best {
                return self.points[best as usize];
            }
            best = next;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::SplitMix64;

    /// The hill climb finds the same support value as the full scan in every direction.
    #[test]
    fn hill_climbing_finds_the_support_point() {
        let mut rng = SplitMix64::new(11);
        let cloud: Vec<Point3<f64>> = (0..300).map(|_| Point3::new(rng.range(-0.2, 0.2), rng.range(-0.1, 0.1), rng.range(-0.3, 0.3))).collect();
        let hull = ConvexPolyhedron::from_convex_hull(&cloud).unwrap();
        let hill = HillHull::new(&hull);
        for _ in 0..2000 {
            let d = Vector3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let (a, b) = (hill.local_support_point(&d), hull.local_support_point(&d));
            assert!((a.coords.dot(&d) - b.coords.dot(&d)).abs() < 1e-12, "{d:?}");
        }
    }
}
