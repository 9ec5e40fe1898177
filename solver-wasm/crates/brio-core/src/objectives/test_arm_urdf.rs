//! The test arm: revolute, prismatic, continuous, fixed and chained mimic joints, with one URDF
//! collision primitive of each kind. The tests use it, and so does the wasm facade's warm-up (every
//! code path of the solver, run once at load so the engine compiles it before the first real frame).

/// An arm with revolute, prismatic, continuous, fixed and chained mimic joints.
pub const TEST_ARM_URDF: &str = r#"<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"><inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision></link>
  <link name="upper"><inertial><origin xyz="0 0 0.15"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><capsule radius="0.04" length="0.2"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.05 0.05"/></geometry></collision></link>
  <link name="carriage"/>
  <link name="hand"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="knuckle"/>
  <link name="finger"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1.57" upper="1.57" velocity="2" effort="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="fore"/><child link="carriage"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.2" velocity="0.5" effort="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="carriage"/><child link="hand"/>
    <origin xyz="0.05 0 0" rpy="0 1.0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="knuckle_joint" type="revolute"><parent link="hand"/><child link="knuckle"/>
    <origin xyz="0 0 0.05"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="shoulder" multiplier="0.5" offset="0.1"/></joint>
  <joint name="finger_joint" type="revolute"><parent link="knuckle"/><child link="finger"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="knuckle_joint" multiplier="2"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="finger"/><child link="tip"/><origin xyz="0 0 0.04"/></joint>
</robot>"#;
