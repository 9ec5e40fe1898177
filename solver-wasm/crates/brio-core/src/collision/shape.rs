//! User collision shapes (`ShapeSpec`) and run-time updates (`ShapeUpdate`), validated into parry
//! shapes. One axis convention everywhere: cylinders and capsules run along their local Z, as in
//! URDF (parry's own cylinder runs along Y, so it is turned here, once).

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::shape::SharedShape;
use serde::{Deserialize, Serialize};

use crate::error::{finite, Num};
use crate::goals::unit_quaternion;
use crate::robot::CollisionGeometry;
use crate::state::Transform;
use crate::SolverError;

/// The frame name that attaches a shape to the world.
pub const WORLD_FRAME: &str = "world";

/// A shape's geometry. JSON: `{ "type": "Box", "size": [x, y, z] }`, …
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(tag = "type")]
pub enum ShapeGeometry {
    /// Full edge lengths.
    Box {
        size: [f64; 3],
    },
    Sphere {
        radius: f64,
    },
    /// `length`: full height along Z.
    Cylinder {
        radius: f64,
        length: f64,
    },
    /// `length`: the straight part along Z between the two hemispheres.
    Capsule {
        radius: f64,
        length: f64,
    },
    /// The convex hull of these points (shape frame); at least 4, not all in one plane.
    ConvexHull {
        points: Vec<[f64; 3]>,
    },
}

/// A named shape attached to the world (`frame: "world"`) or to a link (`frame: <link>`), placed by
/// `pose` relative to that frame. A link-attached shape counts as part of that link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
pub struct ShapeSpec {
    pub name: String,
    pub frame: String,
    pub pose: Transform,
    #[serde(flatten)]
    #[cfg_attr(feature = "typescript", tsify(type = "ShapeGeometry"))]
    pub geometry: ShapeGeometry,
}

/// A change to the collision world on a solve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(tag = "op", rename_all = "camelCase")]
pub enum ShapeUpdate {
    Add { shape: ShapeSpec },
    Move { name: String, pose: Transform },
    Delete { name: String },
}

fn size(shape: &str, what: &str, v: f64) -> Result<f64, SolverError> {
    let field = format!("{what} of shape '{shape}'");
    finite(&field, v)?;
    if v <= 0.0 {
        return Err(SolverError::InvalidNumber { field, reason: format!("{} must be > 0", Num(v)) });
    }
    Ok(v)
}

/// A validated pose: finite translation, non-zero quaternion (normalised).
pub(crate) fn pose_of(shape: &str, pose: &Transform) -> Result<Isometry3<f64>, SolverError> {
    let field = format!("pose of shape '{shape}'");
    for v in pose.translation {
        finite(&field, v)?;
    }
    let rotation = unit_quaternion(&field, pose.rotation)?;
    Ok(Isometry3::from_parts(Translation3::from(Vector3::from(pose.translation)), rotation))
}

/// Turns parry's Y-axis cylinder onto Z.
fn y_to_z() -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2))
}

/// A parry shape and the offset that puts it in the shape frame.
pub(crate) fn parry_shape(name: &str, g: &ShapeGeometry) -> Result<(SharedShape, Isometry3<f64>), SolverError> {
    let id = Isometry3::identity();
    Ok(match g {
        ShapeGeometry::Box { size: s } => {
            let [x, y, z] = [size(name, "box size x", s[0])?, size(name, "box size y", s[1])?, size(name, "box size z", s[2])?];
            (SharedShape::cuboid(x / 2.0, y / 2.0, z / 2.0), id)
        }
        ShapeGeometry::Sphere { radius } => (SharedShape::ball(size(name, "radius", *radius)?), id),
        ShapeGeometry::Cylinder { radius, length } => (SharedShape::cylinder(size(name, "length", *length)? / 2.0, size(name, "radius", *radius)?), y_to_z()),
        ShapeGeometry::Capsule { radius, length } => (SharedShape::capsule_z(size(name, "length", *length)? / 2.0, size(name, "radius", *radius)?), id),
        ShapeGeometry::ConvexHull { points } => {
            let field = format!("points of shape '{name}'");
            let mut pts = Vec::with_capacity(points.len());
            for p in points {
                for v in p {
                    finite(&field, *v)?;
                }
                pts.push(Point3::from(*p));
            }
            let degenerate = |why: &str| SolverError::invalid_input(format!("shape '{name}' is a degenerate convex hull: {why}"));
            if pts.len() < 4 {
                return Err(degenerate(&format!("{} points, at least 4 are needed", pts.len())));
            }
            let hull = SharedShape::convex_hull(&pts).ok_or_else(|| degenerate("no hull could be built from the points"))?;
            if hull.mass_properties(1.0).mass() < 1e-12 {
                return Err(degenerate("the points are (nearly) coplanar, the hull has no volume"));
            }
            (hull, id)
        }
    })
}

/// The parry shape of a URDF collision primitive, or `None` for a mesh (which the solver skips;
/// callers send a ConvexHull shape attached to the link instead).
pub(crate) fn urdf_shape(link: &str, g: &CollisionGeometry) -> Option<(SharedShape, Isometry3<f64>)> {
    let geometry = match g {
        CollisionGeometry::Box { size } => ShapeGeometry::Box { size: *size },
        CollisionGeometry::Sphere { radius } => ShapeGeometry::Sphere { radius: *radius },
        CollisionGeometry::Cylinder { radius, length } => ShapeGeometry::Cylinder { radius: *radius, length: *length },
        CollisionGeometry::Capsule { radius, length } => ShapeGeometry::Capsule { radius: *radius, length: *length },
        CollisionGeometry::Mesh { .. } => return None,
    };
    // URDF sizes were validated as positive when the URDF was parsed.
    parry_shape(link, &geometry).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(json: &str) -> ShapeSpec {
        serde_json::from_str(json).unwrap()
    }

    #[test]
    fn shapes_parse_from_json() {
        let s = spec(r#"{"name":"table","frame":"world","pose":{"translation":[0.5,0,0.2],"rotation":[0,0,0,1]},"type":"Box","size":[1,0.6,0.05]}"#);
        assert_eq!(s.geometry, ShapeGeometry::Box { size: [1.0, 0.6, 0.05] });
        let u: ShapeUpdate = serde_json::from_str(r#"{"op":"delete","name":"table"}"#).unwrap();
        assert_eq!(u, ShapeUpdate::Delete { name: "table".into() });
    }

    #[test]
    fn bad_sizes_and_degenerate_hulls_are_errors() {
        assert_eq!(parry_shape("s", &ShapeGeometry::Sphere { radius: -1.0 }).unwrap_err().kind(), "invalidNumber");
        assert_eq!(parry_shape("s", &ShapeGeometry::Box { size: [1.0, f64::NAN, 1.0] }).unwrap_err().kind(), "invalidNumber");
        let flat = ShapeGeometry::ConvexHull { points: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]] };
        let e = parry_shape("flat", &flat).unwrap_err();
        assert!(e.to_string().contains("degenerate"), "{e}");
        let few = ShapeGeometry::ConvexHull { points: vec![[0.0; 3]; 3] };
        assert!(parry_shape("few", &few).unwrap_err().to_string().contains("at least 4"));
    }

    #[test]
    fn cylinders_run_along_z() {
        let (shape, offset) = parry_shape("c", &ShapeGeometry::Cylinder { radius: 0.1, length: 1.0 }).unwrap();
        let aabb = shape.compute_aabb(&offset);
        assert!((aabb.maxs.z - 0.5).abs() < 1e-9 && (aabb.maxs.x - 0.1).abs() < 1e-9, "{aabb:?}");
    }
}
