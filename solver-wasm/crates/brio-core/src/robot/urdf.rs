//! URDF text → [`RobotModel`]. Every way a URDF can be wrong becomes a [`SolverError`].

use std::collections::HashMap;

use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

use super::model::{CollisionGeometry, Joint, JointDrive, JointKind, Link, LinkCollision, RobotModel, ROOT_VARS};
use super::xml_scan::{scan, Scan};
use crate::error::Num;
use crate::limits::{MAX_COORDINATE, MAX_JOINT_LIMIT, MAX_MASS, MAX_MIMIC_MULTIPLIER, MAX_NAME_CHARS};
use crate::SolverError;

fn bad(reason: impl Into<String>) -> SolverError {
    SolverError::InvalidUrdf { reason: reason.into() }
}

fn pose(what: &str, p: &urdf_rs::Pose) -> Result<Isometry3<f64>, SolverError> {
    for v in p.xyz.0.iter().chain(p.rpy.0.iter()) {
        if !v.is_finite() || v.abs() > MAX_COORDINATE {
            return Err(bad(format!("{what} has an out-of-range origin value {}", Num(*v))));
        }
    }
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    Ok(Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(r, pi, ya)))
}

fn positive(what: &str, v: f64) -> Result<f64, SolverError> {
    if v.is_finite() && v > 0.0 && v <= MAX_COORDINATE {
        Ok(v)
    } else {
        Err(bad(format!("{what} must be a positive size, got {}", Num(v))))
    }
}

fn geometry(link: &str, g: &urdf_rs::Geometry) -> Result<CollisionGeometry, SolverError> {
    let what = format!("collision of link '{link}'");
    Ok(match g {
        urdf_rs::Geometry::Box { size } => {
            let [x, y, z] = size.0;
            CollisionGeometry::Box { size: [positive(&what, x)?, positive(&what, y)?, positive(&what, z)?] }
        }
        urdf_rs::Geometry::Sphere { radius } => CollisionGeometry::Sphere { radius: positive(&what, *radius)? },
        urdf_rs::Geometry::Cylinder { radius, length } => CollisionGeometry::Cylinder { radius: positive(&what, *radius)?, length: positive(&what, *length)? },
        urdf_rs::Geometry::Capsule { radius, length } => CollisionGeometry::Capsule { radius: positive(&what, *radius)?, length: positive(&what, *length)? },
        urdf_rs::Geometry::Mesh { filename, .. } => CollisionGeometry::Mesh { filename: filename.clone() },
    })
}

fn kind(j: &urdf_rs::Joint) -> Result<JointKind, SolverError> {
    Ok(match j.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        ref other => return Err(SolverError::UnsupportedJoint { joint: j.name.clone(), joint_type: format!("{other:?}").to_lowercase() }),
    })
}

impl RobotModel {
    /// Parses URDF text into a model. Fails with a specific error for malformed XML, missing or
    /// duplicated links, cycles, several roots, unsupported joint types, bad numbers and bad mimics.
    // Long on purpose: one pass of checks in the order their errors are reported (links, tree, root,
    // cycles, joints, mimics, chains), each building the index tables the next ones read.
    pub fn from_urdf_str(text: &str) -> Result<RobotModel, SolverError> {
        if text.trim().is_empty() {
            return Err(bad("the URDF text is empty"));
        }
        let scanned = scan(text)?;
        check_joint_tags(&scanned)?;
        let urdf = urdf_rs::read_from_string(text).map_err(|e| bad(super::urdf_errors::describe(&e.to_string(), text)))?;
        let at = |joint: &str| scanned.joint_line(joint).map_or(String::new(), |l| format!("line {l}: "));
        if urdf.links.is_empty() {
            return Err(SolverError::EmptyRobot);
        }
        let mut link_index: HashMap<&str, usize> = HashMap::new();
        for (i, l) in urdf.links.iter().enumerate() {
            if l.name.is_empty() || l.name.chars().count() > MAX_NAME_CHARS {
                return Err(bad(format!("link {} has an empty or over-long name (1 to {MAX_NAME_CHARS} characters)", i + 1)));
            }
            if link_index.insert(l.name.as_str(), i).is_some() {
                return Err(bad(format!("link '{}' is defined twice", l.name)));
            }
        }
        let find_link =
            |name: &str, joint: &str| link_index.get(name).copied().ok_or_else(|| bad(format!("joint '{joint}' names link '{name}', which does not exist")));

        // Parent joint of every link; a link with two parents means the URDF is not a tree.
        let mut parent_of: Vec<Option<usize>> = vec![None; urdf.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); urdf.links.len()];
        for (ji, j) in urdf.joints.iter().enumerate() {
            let p = find_link(&j.parent.link, &j.name)?;
            let c = find_link(&j.child.link, &j.name)?;
            if let Some(prev) = parent_of[c] {
                return Err(bad(format!("link '{}' is the child of two joints ('{}' and '{}')", j.child.link, urdf.joints[prev].name, j.name)));
            }
            parent_of[c] = Some(ji);
            children[p].push(ji);
        }
        let roots: Vec<usize> = (0..urdf.links.len()).filter(|&i| parent_of[i].is_none()).collect();
        let root = match roots.as_slice() {
            [r] => *r,
            [] => return Err(bad("the joints form a cycle: no link is the root")),
            many => {
                let names: Vec<&str> = many.iter().map(|&i| urdf.links[i].name.as_str()).collect();
                return Err(bad(format!("the robot has several root links: {}", names.join(", "))));
            }
        };

        // Breadth-first from the root gives the joint order; unreached joints sit on a cycle.
        let mut order = Vec::with_capacity(urdf.joints.len());
        let mut queue = vec![root];
        while let Some(l) = queue.pop() {
            for &ji in &children[l] {
                order.push(ji);
                queue.push(link_index[urdf.joints[ji].child.link.as_str()]);
            }
        }
        if order.len() != urdf.joints.len() {
            return Err(bad("the joints form a cycle"));
        }

        let mut joints = Vec::with_capacity(order.len());
        let mut actuated = Vec::new();
        let mut new_index_of = vec![0usize; urdf.joints.len()];
        for (new_i, &ji) in order.iter().enumerate() {
            let j = &urdf.joints[ji];
            new_index_of[ji] = new_i;
            let kind = kind(j)?;
            let axis = Vector3::from(j.axis.xyz.0);
            if kind.is_movable() && !(axis.norm().is_finite() && axis.norm() > 1e-9) {
                return Err(bad(format!("{}joint '{}' has a zero or invalid axis", at(&j.name), j.name)));
            }
            let axis = Unit::new_normalize(if axis.norm() > 1e-9 { axis } else { Vector3::x() });
            let (lower, upper) = match kind {
                JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
                JointKind::Fixed => (0.0, 0.0),
                _ => {
                    let (lo, hi) = (j.limit.lower, j.limit.upper);
                    let in_range = |v: f64| v.is_finite() && v.abs() <= MAX_JOINT_LIMIT;
                    if !in_range(lo) || !in_range(hi) || lo > hi {
                        return Err(bad(format!(
                            "{}joint '{}' has limits [{}, {}]; they must be finite, lower ≤ upper, within ±{}",
                            at(&j.name),
                            j.name,
                            Num(lo),
                            Num(hi),
                            Num(MAX_JOINT_LIMIT)
                        )));
                    }
                    (lo, hi)
                }
            };
            let v = j.limit.velocity;
            let max_velocity = if v.is_finite() && v > 0.0 { v } else { f64::INFINITY };
            // Fixed joints have no drive; mimics get theirs below, once every actuated joint has its variable.
            let drive = if !kind.is_movable() || j.mimic.is_some() {
                JointDrive::None
            } else {
                actuated.push(new_i);
                JointDrive::Variable { var: ROOT_VARS + actuated.len() - 1 }
            };
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                parent_link: link_index[j.parent.link.as_str()],
                child_link: link_index[j.child.link.as_str()],
                origin: pose(&format!("joint '{}'", j.name), &j.origin)?,
                axis,
                lower,
                upper,
                max_velocity,
                drive,
            });
        }
        resolve_mimics(&urdf, &order, &new_index_of, &mut joints)?;

        let mut links: Vec<Link> = Vec::with_capacity(urdf.links.len());
        for (i, l) in urdf.links.iter().enumerate() {
            let mass = l.inertial.mass.value;
            if mass.is_nan() || mass.abs() > MAX_MASS {
                return Err(bad(format!("link '{}' has mass {} kg; it must be between 0 and {}", l.name, Num(mass), Num(MAX_MASS))));
            }
            let mass = if mass > 0.0 { mass } else { 0.0 };
            let com = pose(&format!("inertial of link '{}'", l.name), &l.inertial.origin)?.translation.vector;
            let mut collisions = Vec::new();
            for c in &l.collision {
                collisions
                    .push(LinkCollision { origin: pose(&format!("collision of link '{}'", l.name), &c.origin)?, geometry: geometry(&l.name, &c.geometry)? });
            }
            links.push(Link {
                name: l.name.clone(),
                parent_joint: parent_of[i].map(|ji| new_index_of[ji]),
                chain: Vec::new(),
                mass,
                center_of_mass: Point3::from(com),
                collisions,
            });
        }
        // Chains, in joint order (parents first).
        for j in 0..joints.len() {
            let parent = joints[j].parent_link;
            let mut chain = links[parent].chain.clone();
            if joints[j].kind.is_movable() {
                chain.push(j);
            }
            links[joints[j].child_link].chain = chain;
        }
        Ok(RobotModel { name: urdf.name.clone(), links, joints, root_link: root, actuated })
    }
}

/// Checks every `<joint>` tag before the parser does, so that the errors name the joint's line:
/// names present and unique, a known type, and the `<limit>` the URDF format requires of revolute
/// and prismatic joints (without one, the joint would be locked at 0).
fn check_joint_tags(scan: &Scan) -> Result<(), SolverError> {
    const TYPES: [&str; 6] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"];
    let mut first_line: HashMap<&str, usize> = HashMap::new();
    for j in &scan.joints {
        let line = j.line;
        if j.name.is_empty() || j.name.chars().count() > MAX_NAME_CHARS {
            return Err(bad(format!("line {line}: a joint needs a name of 1 to {MAX_NAME_CHARS} characters")));
        }
        if let Some(first) = first_line.insert(&j.name, line) {
            return Err(bad(format!("line {line}: joint '{}' is defined twice (first on line {first})", j.name)));
        }
        if !TYPES.contains(&j.joint_type.as_str()) {
            return Err(bad(format!(
                "line {line}: joint '{}' has type '{}'; a joint's type is revolute, continuous, prismatic or fixed",
                j.name, j.joint_type
            )));
        }
        if (j.joint_type == "revolute" || j.joint_type == "prismatic") && !j.has_limit {
            return Err(bad(format!(
                "line {line}: {} joint '{}' has no <limit>; the URDF format requires one \
                 (e.g. <limit lower=\"-1.57\" upper=\"1.57\" effort=\"10\" velocity=\"1\"/>), or make it continuous",
                j.joint_type, j.name
            )));
        }
    }
    Ok(())
}

/// Gives every mimic joint its master variable, composing chains of mimics
/// (`a` mimics `b` mimics `c`: `q_a = m_a (m_b q_c + o_b) + o_a`).
fn resolve_mimics(urdf: &urdf_rs::Robot, order: &[usize], new_index_of: &[usize], joints: &mut [Joint]) -> Result<(), SolverError> {
    let by_name: HashMap<&str, usize> = order.iter().map(|&ji| (urdf.joints[ji].name.as_str(), new_index_of[ji])).collect();
    let mimic_of = |i: usize| -> Option<&urdf_rs::Mimic> { urdf.joints[order[i]].mimic.as_ref() };
    for i in 0..joints.len() {
        if !joints[i].kind.is_movable() || mimic_of(i).is_none() {
            continue;
        }
        let (mut multiplier, mut offset) = (1.0, 0.0);
        let mut current = i;
        let mut steps = 0;
        while let Some(m) = mimic_of(current) {
            let master = *by_name.get(m.joint.as_str()).ok_or_else(|| SolverError::UnknownJoint {
                name: m.joint.clone(),
                closest: crate::error::closest_names(&m.joint, by_name.keys().copied(), 3),
            })?;
            let (mm, mo) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
            if !mm.is_finite() || !mo.is_finite() {
                return Err(bad(format!("mimic joint '{}' has a non-finite multiplier or offset", joints[current].name)));
            }
            // q_current = mm * q_master + mo, and q_i = multiplier * q_current + offset.
            offset += multiplier * mo;
            multiplier *= mm;
            if multiplier.abs() > MAX_MIMIC_MULTIPLIER || offset.abs() > MAX_JOINT_LIMIT {
                return Err(bad(format!(
                    "mimic joint '{}' follows its master with multiplier {} and offset {}; they must be within ±{} and ±{}",
                    joints[i].name,
                    Num(multiplier),
                    Num(offset),
                    Num(MAX_MIMIC_MULTIPLIER),
                    Num(MAX_JOINT_LIMIT)
                )));
            }
            current = master;
            steps += 1;
            if steps > joints.len() {
                return Err(bad(format!("mimic joints form a cycle through '{}'", joints[i].name)));
            }
        }
        match joints[current].drive {
            JointDrive::Variable { var } => joints[i].drive = JointDrive::Mimic { var, multiplier, offset },
            _ => return Err(bad(format!("mimic joint '{}' follows fixed joint '{}'", joints[i].name, joints[current].name))),
        }
    }
    Ok(())
}
