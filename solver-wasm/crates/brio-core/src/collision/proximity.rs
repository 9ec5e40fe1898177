//! Proximity reports: the closest approach of every checked pair within the report distance.

use super::body::Owner;
use crate::robot::{Kinematics, RobotModel};
use crate::state::Proximity;

impl super::CollisionWorld {
    /// Closest approach of every checked pair within the report distance, one entry per pair of
    /// names (a link with all its shapes, or a world shape), the closest of their bodies.
    pub fn proximity(&self, model: &RobotModel, kin: &Kinematics) -> Vec<Proximity> {
        let within = self.settings().report_distance;
        let mut out: Vec<((Owner, Owner), Proximity)> = Vec::new();
        let name = |o: Owner| match o {
            Owner::Link(l) => model.links[l].name.clone(),
            Owner::World(w) => self.world_names[w].clone(),
        };
        self.for_each_close(kin, within, within, |a, b, c| {
            let key = (a.owner, b.owner);
            let entry = Proximity { shape1: String::new(), shape2: String::new(), distance: c.distance, points: [c.point_a.into(), c.point_b.into()] };
            match out.iter_mut().find(|(k, _)| *k == key) {
                Some((_, p)) if p.distance <= c.distance => {}
                Some((_, p)) => *p = entry,
                None => out.push((key, entry)),
            }
        });
        out.into_iter()
            .map(|((a, b), mut p)| {
                p.shape1 = name(a);
                p.shape2 = name(b);
                p
            })
            .collect()
    }
}
