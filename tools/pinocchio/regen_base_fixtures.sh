#!/usr/bin/env bash
# Regenerate the moving-base Pinocchio fixtures in tests/fixtures/pinocchio/base/ and the
# URDF copies in robots/extra/base/. Run from the repository root with the venv of
# requirements.txt:
#
#   PY=~/.venvs/pin/bin/python bash tools/pinocchio/regen_base_fixtures.sh [NAME ...]
# (OUT=dir and EXTRA=dir redirect the fixtures and the URDF copies)
set -euo pipefail
PY=${PY:-python3}
OUT=${OUT:-tests/fixtures/pinocchio/base}
EXTRA=${EXTRA:-robots/extra/base}
MK="$PY tools/pinocchio/make_base_fixture.py"
mkdir -p "$OUT" "$EXTRA"
SELECTED="$*"
want() { [ -z "$SELECTED" ] || [[ " $SELECTED " == *" $1 "* ]]; }

if want solo12; then
  $MK --urdf erd:robots/solo_description/robots/solo12.urdf --base floating --base-from option \
    --frame FR_FOOT --frame base_link --seed 1612 --name solo12 \
    --note "ODRI Solo12 quadruped on a free flyer given as an option (Pinocchio root_joint = JointModelFreeFlyer(), kinodyn Model::with_base(Floating)): identity placement, 12 revolute leg joints, nv = 18. Frames: the front-right foot (behind a fixed joint) and the base link itself (body None)." \
    -o "$OUT/solo12.json" --urdf-out "$EXTRA/solo12.urdf"
fi

if want anymal_kinova; then
  $MK --urdf erd:robots/anymal_b_simple_description/robots/anymal-kinova.urdf --base floating --base-from option --fix-inertia \
    --frame j2s6s200_end_effector --frame LF_FOOT --frame base --seed 2416 --name anymal_kinova \
    --note "ANYbotics ANYmal B with a Kinova JACO2 6-DoF arm on its back, free flyer given as an option: 12 leg + 6 arm revolute joints, nv = 24; the base body lumps base_inertia and the arm mount (fixed links). The dummy inertia of link base (mass 1e-6, all six entries 1e-6: principal moments 0, 0, 3e-6, not a rigid body) has its products zeroed (--fix-inertia). Frames: the arm's end effector, the left-front foot, the base link." \
    -o "$OUT/anymal_kinova.json" --urdf-out "$EXTRA/anymal_kinova.urdf"
fi

if want g1_legs; then
  LOCKS="--lock waist_yaw_joint=0.1 --lock waist_roll_joint=0 --lock waist_pitch_joint=0.05"
  for side in left right; do
    if [ $side = left ]; then roll=0.25; else roll=-0.25; fi
    LOCKS="$LOCKS --lock ${side}_shoulder_pitch_joint=0.3 --lock ${side}_shoulder_roll_joint=$roll"
    LOCKS="$LOCKS --lock ${side}_shoulder_yaw_joint=0 --lock ${side}_elbow_joint=0.9"
    LOCKS="$LOCKS --lock ${side}_wrist_roll_joint=0 --lock ${side}_wrist_pitch_joint=0 --lock ${side}_wrist_yaw_joint=0"
  done
  # shellcheck disable=SC2086
  $MK --urdf erd:robots/g1_description/urdf/g1_29dof_rev_1_0.urdf --base floating --base-from urdf \
    --add-base-joint "0.1 -0.2 0.8" "0.05 -0.1 0.3" $LOCKS \
    --frame left_ankle_roll_link --frame right_ankle_roll_link --frame pelvis --seed 2912 --name g1_legs \
    --note "Unitree G1 humanoid, legs only: the waist and both arms locked (non-zero values folded into <origin>), 12 revolute leg joints, nv = 18. The floating base is a URDF joint (world link -> pelvis, type floating) added with a non-identity <origin>: kinodyn's Base::placement. Frames: both ankle roll links (the soles) and the pelvis (base)." \
    -o "$OUT/g1_legs.json" --urdf-out "$EXTRA/g1_legs.urdf"
fi

if want panda_planar; then
  $MK --urdf robots/panda.urdf --base planar --base-from urdf --add-base-joint "0.3 -0.1 0.2" "0.2 -0.1 0.4" \
    --frame panda_hand_tcp --frame panda_link0 --seed 1003 --name panda_planar \
    --note "The repository's robots/panda.urdf (7 revolute joints, fingers fixed) on a planar base: a URDF joint world -> panda_link0 of type planar (axis 0 0 1) with a tilted <origin> (rpy 0.2 -0.1 0.4), so the plane of motion is tilted against gravity. Pinocchio JointModelPlanar (q = x, y, cos, sin); nq = 10, nv = 10. Frames: the TCP and the base link." \
    -o "$OUT/panda_planar.json" --urdf-out "$EXTRA/panda_planar.urdf"
fi

if want panda_fixed; then
  $MK --urdf robots/panda.urdf --base fixed --frame panda_hand_tcp --frame panda_link0 --seed 1007 --name panda_fixed \
    --note "The repository's robots/panda.urdf on its fixed base: the centre of mass and centroidal map of a fixed base (the base body, panda_link0 with 0.63 kg, is left out as Pinocchio's universe inertia), integrate/difference of plain joints." \
    -o "$OUT/panda_fixed.json"
fi
