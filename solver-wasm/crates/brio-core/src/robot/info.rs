//! A plain description of a parsed robot, for pickers and validation in the UI.

use serde::Serialize;

use super::model::{JointDrive, JointKind, RobotModel};

/// One joint as the UI sees it.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct JointInfo {
    pub name: String,
    pub kind: JointKind,
    pub parent: String,
    pub child: String,
    /// Position limits (radians or metres) and velocity limit; serialised as `null` when there is
    /// none (a continuous joint's ±∞, a URDF without a velocity limit), never as ±∞.
    #[serde(serialize_with = "finite_or_null")]
    #[cfg_attr(feature = "typescript", tsify(type = "number | null"))]
    pub lower: f64,
    #[serde(serialize_with = "finite_or_null")]
    #[cfg_attr(feature = "typescript", tsify(type = "number | null"))]
    pub upper: f64,
    #[serde(serialize_with = "finite_or_null")]
    #[cfg_attr(feature = "typescript", tsify(type = "number | null"))]
    pub max_velocity: f64,
    /// True for joints that are optimisation variables (movable, not mimic).
    pub actuated: bool,
    /// For mimic joints: the actuated joint they follow.
    pub mimics: Option<String>,
}

fn finite_or_null<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

/// The robot's name, links and joints.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct RobotInfo {
    pub name: String,
    pub root_link: String,
    pub links: Vec<String>,
    pub joints: Vec<JointInfo>,
    /// Actuated joints, in the solver's variable order.
    pub joint_names: Vec<String>,
}

impl From<&RobotModel> for RobotInfo {
    fn from(m: &RobotModel) -> Self {
        let joints = m
            .joints
            .iter()
            .map(|j| JointInfo {
                name: j.name.clone(),
                kind: j.kind,
                parent: m.links[j.parent_link].name.clone(),
                child: m.links[j.child_link].name.clone(),
                lower: j.lower,
                upper: j.upper,
                max_velocity: j.max_velocity,
                actuated: matches!(j.drive, JointDrive::Variable { .. }),
                mimics: match j.drive {
                    JointDrive::Mimic { var, .. } => Some(m.joints[m.actuated[var - super::ROOT_VARS]].name.clone()),
                    _ => None,
                },
            })
            .collect();
        RobotInfo { name: m.name.clone(), root_link: m.links[m.root_link].name.clone(), links: m.link_names(), joints, joint_names: m.joint_names() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_kinds_serialise_as_lowercase_names() {
        let model = RobotModel::from_urdf_str(crate::TEST_ARM_URDF).unwrap();
        let info = serde_json::to_value(RobotInfo::from(&model)).unwrap();
        let mut kinds: Vec<&str> = info["joints"].as_array().unwrap().iter().map(|j| j["kind"].as_str().unwrap()).collect();
        kinds.sort_unstable();
        kinds.dedup();
        // The test arm has one joint of every kind.
        assert_eq!(kinds, ["continuous", "fixed", "prismatic", "revolute"]);
    }
}
