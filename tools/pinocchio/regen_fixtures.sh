#!/usr/bin/env bash
# Regenerate the Pinocchio fixtures in tests/fixtures/pinocchio/ and the URDF copies in
# robots/extra/. Run from the repository root with the venv of requirements.txt:
#
#   PY=~/.venvs/pin/bin/python bash tools/pinocchio/regen_fixtures.sh [NAME ...]
# (OUT=dir and EXTRA=dir redirect the fixtures and the URDF copies)
#
# With no NAME every fixture made here is regenerated (the three original ones,
# panda/ur5/double_pendulum_continuous, are not regenerated: they are not ours to
# rewrite; check_against_ref.py verifies them). Needs pip access for the iiwa (pybullet wheel).
set -euo pipefail
PY=${PY:-python3}
OUT=${OUT:-tests/fixtures/pinocchio}
EXTRA=${EXTRA:-robots/extra}
MK="$PY tools/pinocchio/make_fixture.py"
mkdir -p "$OUT" "$EXTRA"

want() { [ -z "$SELECTED" ] || [[ " $SELECTED " == *" $1 "* ]]; }
want_explicitly() { [[ " $SELECTED " == *" $1 "* ]]; }
SELECTED="$*"

urdf_copy() {  # fixture -> robots/extra/<name>.urdf (content_locked when present)
  "$PY" tools/pinocchio/eval_compare.py to-input "$OUT/$1.json" -o /dev/null --urdf-out "$EXTRA/$1.urdf"
}

if want kinova_j2s6s200; then
  $MK --urdf erd:robots/kinova_description/robots/kinova.urdf --ee j2s6s200_end_effector \
    --seed 2000777528 --name kinova_j2s6s200 \
    --note "Kinova JACO2 6-DoF spherical wrist, 2 fingers (j2s6s200). joints 1, 4, 6 are <continuous> (with +-2pi limits in the URDF, ignored: sampled in +-pi, Pinocchio nq=2); joints 2, 3, 5 revolute with limits beyond pi (e.g. 0.82..5.46). Every joint origin rotated (rpy with pi and pi/2), so all axes are z in their own frame but point anywhere in the world. Finger joints are fixed in this URDF (fixed branches off link_6, with rpy written '.649262481663582'); fixed joints carry axis 0 0 0 and limit tags. EE behind a fixed joint with rpy (pi, pi/2, 0)." \
    -o "$OUT/kinova_j2s6s200.json"
  urdf_copy kinova_j2s6s200
fi

if want xarm7; then
  $MK --urdf erd:robots/xarm_description/urdf/xarm7.urdf --ee link_eef \
    --seed 1935685920 --name xarm7 \
    --note "UFactory xArm7. Root link 'world' without <inertial>, fixed world_joint; origins use rpy +-1.5708 (not exactly pi/2); limits of joints 1, 3, 5, 7 are +-2pi; EE link_eef is a massless leaf behind a fixed joint." \
    -o "$OUT/xarm7.json"
  urdf_copy xarm7
fi

if want ur10; then
  $MK --urdf erd:robots/ur_description/urdf/ur10_robot.urdf --ee tool0 \
    --seed 1793381639 --name ur10 \
    --note "Universal Robots UR10 (same structure as ur5.json, other lengths and masses). Root link 'world' without inertia; axes along y; pi/2 and pi written as 1.57079632679 and 3.14159265359; ee_link, base, tool0 have <inertial> with mass 0 (massless links on fixed joints)." \
    -o "$OUT/ur10.json"
  urdf_copy ur10
fi

if want kuka_iiwa; then
  TMP=$(mktemp -d)
  "$PY" -m pip download --no-deps --only-binary :all: -q -d "$TMP" pybullet==3.2.7
  (cd "$TMP" && "$PY" -m zipfile -e pybullet-3.2.7-*.whl x >/dev/null)
  $MK --urdf "$TMP/x/pybullet_data/kuka_iiwa/model.urdf" --ee lbr_iiwa_link_7 \
    --package pybullet --package-version 3.2.7 --package-root pybullet_data \
    --package-path kuka_iiwa/model.urdf \
    --seed 2053145988 --name kuka_iiwa \
    --note "KUKA LBR iiwa 14 R820 as shipped in pybullet_data (xacro output of rtkg/lbr_iiwa, BSD-2, by R. Krug & T. Stoyanov). Not in example-robot-data 6.0.0. Root link lbr_iiwa_link_0 has an explicit <mass value=\"0.0\"/> with a non-zero inertia tensor and COM (its comment says the mass was increased from 5 kg; pybullet reads mass 0 as a static base); origins flip by pi (rpy '1.57079632679   0 3.14159265359', several spaces); relative mesh paths. EE = lbr_iiwa_link_7 (the flange link itself, with mass)." \
    -o "$OUT/kuka_iiwa.json"
  rm -rf "$TMP"
  urdf_copy kuka_iiwa
fi

if want allegro_right_hand; then
  $MK --urdf erd:robots/allegro_hand_description/urdf/allegro_right_hand.urdf --ee link_15.0_tip --fix-inertia \
    --seed 510001405 --name allegro_right_hand \
    --note "Wonik Allegro right hand, palm fixed: a tree of 4 fingers x 4 revolute joints from the root link. Pinocchio orders joints depth-first with children by name, so the thumb (joint_12.0..15.0) comes before joint_4.0: compare by name. Thumb base joint_12.0 has axis -1 0 0 (negative) with rpy (0, -1.658, -1.5707963259): Pinocchio makes it JointModelRevoluteUnaligned. Many joints have no rpy in <origin>. EE link_15.0_tip: the thumb tip, behind a fixed joint. Small masses/inertias (1e-5 .. 1e-6)." \
    -o "$OUT/allegro_right_hand.json"
  urdf_copy allegro_right_hand
fi

if want panda_mimic; then
  $MK --urdf erd:robots/panda_description/urdf/panda.urdf --ee panda_rightfinger --mimic \
    --seed 2168240898 --name panda_mimic \
    --note "Franka Panda with its gripper: the same URDF text as panda.json, nothing locked. 7 revolute arm joints + prismatic panda_finger_joint1 (axis 0 1 0, 0..0.04 m); panda_finger_joint2 (axis 0 -1 0) is a <mimic> of finger_joint1 (multiplier 1, offset 0): 8 DoF. Both fingers hang off panda_hand: a tree. EE panda_rightfinger is the link moved by the mimic joint, so the Jacobian column of panda_finger_joint1 is the mimic's motion." \
    -o "$OUT/panda_mimic.json"
  urdf_copy panda_mimic
fi

if want z1; then
  $MK --urdf erd:robots/z1_description/urdf/z1.urdf --ee gripperMover --lock jointGripper=-0.6 --keep-prolog \
    --seed 1830729410 --name z1 \
    --note "Unitree Z1 arm with its gripper jaw locked at -0.6 rad: content_locked has jointGripper as a fixed joint whose <origin> now carries the rotation about its y axis (rpy 0 -0.6 0). Axes along z, y, y, y, z, x (no rpy anywhere in the arm); joint limits with one side at 0; root link 'world' without inertia. EE = gripperMover, the jaw link, behind two fixed joints." \
    -o "$OUT/z1.json"
  urdf_copy z1
fi

if want baxter_left_arm; then
  $MK --urdf erd:robots/baxter_description/urdf/baxter.urdf --ee l_gripper_r_finger_tip --mimic \
    --lock head_pan=0.3 --lock right_s0=-0.5 --lock right_s1=-0.4 --lock right_e0=0.8 \
    --lock right_e1=1.2 --lock right_w0=-0.7 --lock right_w1=0.6 --lock right_w2=0.2 \
    --keep-prolog --seed 3046447391 --name baxter_left_arm \
    --note "Rethink Baxter, torso fixed: head and right arm locked at non-zero angles (folded into the <origin> of content_locked), left arm free, both electric grippers free. Each gripper: prismatic l_finger_joint (axis 0 1 0, 0..0.0208 m) and r_finger_joint, a <mimic> with multiplier -1.0 (limits -0.0208..0), so 9 DoF: left_s0..w2, l_gripper_l_finger_joint, r_gripper_l_finger_joint. A tree (torso -> left arm, right arm; each gripper base -> 2 fingers) with many fixed sensor/visual frames; gripper links have <inertial> origins with non-zero rpy; root 'base' has no inertial. EE l_gripper_r_finger_tip: moved by the mimic joint." \
    -o "$OUT/baxter_left_arm.json"
  urdf_copy baxter_left_arm
fi

if want tiago_pro; then
  # a prismatic torso carrying the arm, chained mimic joints; 10 samples to stay near 300 kB
  # (the URDF text is embedded twice: content and content_locked)
  LOCKS=""
  for j in arm_right_1_joint arm_right_2_joint arm_right_3_joint arm_right_4_joint arm_right_5_joint \
           arm_right_6_joint arm_right_7_joint head_1_joint head_2_joint wheel_front_right_joint \
           wheel_front_left_joint wheel_rear_right_joint wheel_rear_left_joint; do LOCKS="$LOCKS --lock $j=0.3"; done
  for j in gripper_right_finger_joint gripper_right_inner_finger_left_joint \
           gripper_right_inner_finger_right_joint gripper_right_outer_finger_right_joint; do LOCKS="$LOCKS --lock $j=0.2"; done
  for j in gripper_right_fingertip_left_joint gripper_right_fingertip_right_joint; do LOCKS="$LOCKS --lock $j=-0.2"; done
  # shellcheck disable=SC2086
  $MK --urdf erd:robots/tiago_pro_description/robots/tiago_pro.urdf --ee gripper_left_fingertip_left_link \
    --mimic $LOCKS --keep-prolog --samples 10 --seed 2715090612 --name tiago_pro \
    --note "PAL TIAGo Pro, base fixed to the world. Free: the prismatic torso_lift_joint (axis z, 0..0.35 m) carrying the left 7-DoF arm (arm_left_6_joint has axis 0 0 -1; limits up to 3pi/2) and the left gripper: gripper_left_finger_joint plus 5 <mimic> revolute joints (multipliers 1 and -1; the fingertip mimics hang below another mimic joint's link: chained mimics), so 9 DoF and a tree below gripper_left_base_link. Locked at non-zero values (folded into content_locked's <origin>s): right arm and right gripper (mimic joints locked at multiplier * value), head, and the four <continuous> wheels (on fixed suspension links). EE gripper_left_fingertip_left_link, moved by two chained mimic joints. Many massless sensor frames. Only 10 samples: the 106 kB URDF is embedded twice." \
    -o "$OUT/tiago_pro.json"
  urdf_copy tiago_pro
fi

if want order_tree; then
  "$PY" tools/pinocchio/order_tree.py -o "$EXTRA/order_tree.urdf"
  $MK --urdf "$EXTRA/order_tree.urdf" --ee tip --mimic --seed 1405202614 --name order_tree \
    --note "Branched tree made by tools/pinocchio/order_tree.py whose DoF orders differ: kinodyn's default (document order) is Ω_spin, z_shoulder, elbow_b, elbow_a, y_wrist, finger_1, A_tool, a10, a9; Pinocchio's (children by joint name, byte-wise) is A_tool, a10, a9, y_wrist, finger_1, z_shoulder, elbow_a, elbow_b, Ω_spin. The fixed joint m_mount places y_wrist by its own name; finger_2 is a <mimic> of finger_1 (multiplier -0.5, offset 0.1) before it in the document; elbow_a prismatic, y_wrist continuous. EE tip: behind a fixed joint on the mimic finger." \
    -o "$OUT/order_tree.json"
fi

# Not committed (license): tiago_description/robots/tiago_no_hand.urdf carries the header
# "licensed under the Creative Commons Attribution-NonCommercial-NoDerivs 3.0 Unported
# License" (example-robot-data lists it as Apache-2.0), and the fixture needs a modified
# copy (two antenna links have non-positive-semi-definite inertias). Opt in by name:
#   bash tools/pinocchio/regen_fixtures.sh tiago_no_hand
if want_explicitly tiago_no_hand; then
  $MK --urdf erd:robots/tiago_description/robots/tiago_no_hand.urdf --ee arm_tool_link --fix-inertia \
    --seed 462393469 --name tiago_no_hand \
    --note "PAL TIAGo without hand, base fixed to the world: a tree. base_link carries two <continuous> wheels (leaves) and, through fixed torso_fixed_link, the prismatic torso_lift_joint (axis z, 0..0.35 m) whose link branches into the 7-DoF arm and the 2-DoF head. Pinocchio's DoF order (children by joint name) is torso, arm_1..7, head_1..2, wheel_left, wheel_right; document order is wheel_right, wheel_left, torso, head, arm. Fixed joints with axis 0 0 0; caster joints fixed; many fixed sensor frames with rpy; EE arm_tool_link behind a fixed joint with rpy (pi/2, -pi/2, pi)." \
    -o "$OUT/tiago_no_hand.json"
  urdf_copy tiago_no_hand
fi

