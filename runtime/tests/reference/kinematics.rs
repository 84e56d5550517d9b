//! Frame pose, Jacobian and J̇q̇ against finite differences of the pose.

use kinodyn::Reference;
use kinodyn::nalgebra::{DMatrix, Matrix3, Vector3};

use crate::common::*;

/// Position and rotation of a frame.
fn pose(r: &mut Reference, q: &[f64], frame: usize) -> (Vector3<f64>, Matrix3<f64>) {
    let x = r.frame_transform(q, frame);
    (x.translation, x.rotation)
}

/// World-frame velocity `[ṗ; ω]` of a frame along the path `q + t qd`, at `t`,
/// by central differences of the pose.
fn fd_velocity(
    r: &mut Reference,
    q: &[f64],
    qd: &[f64],
    frame: usize,
    t: f64,
    h: f64,
) -> DMatrix<f64> {
    let (p1, r1) = pose(r, &step(q, qd, t + h), frame);
    let (p0, r0) = pose(r, &step(q, qd, t - h), frame);
    let v = (p1 - p0) / (2.0 * h);
    let w = log(&(r1 * r0.transpose())) / (2.0 * h);
    DMatrix::from_column_slice(6, 1, &[v.x, v.y, v.z, w.x, w.y, w.z])
}

#[test]
fn jacobian_matches_finite_differences_of_the_pose() {
    for (seed, model) in models(1) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        for frame in 0..model.frames.len() {
            let (q, _, _) = state(&mut rng, n);
            let j = r.jacobian(&q, frame);
            let mut fd = DMatrix::zeros(6, n);
            for k in 0..n {
                fd.set_column(
                    k,
                    &fd_velocity(&mut r, &q, &unit(n, k), frame, 0.0, 1e-6).column(0),
                );
            }
            let j = DMatrix::from_column_slice(6, n, j.as_slice());
            assert_close(&j, &fd, 1e-7, &format!("seed {seed} frame {frame}: J"));
        }
    }
}

#[test]
fn jdot_qd_matches_finite_differences_of_the_pose() {
    for (seed, model) in models(2) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        for frame in 0..model.frames.len() {
            let (q, qd, _) = state(&mut rng, n);
            let drift = r.jdot_qd(&q, &qd, frame);
            let drift = DMatrix::from_column_slice(6, 1, drift.as_slice());
            // Second derivative along q(t) = q + t q̇ (so q̈ = 0): difference the
            // finite-difference velocities.
            let h = 1e-4;
            let fd = (fd_velocity(&mut r, &q, &qd, frame, h, 1e-5)
                - fd_velocity(&mut r, &q, &qd, frame, -h, 1e-5))
                / (2.0 * h);
            assert_close(
                &drift,
                &fd,
                1e-5,
                &format!("seed {seed} frame {frame}: J̇q̇ vs pose"),
            );
            // Tighter: the derivative of J q̇ along the same path.
            let jq = |r: &mut Reference, t: f64| {
                let j = r.jacobian(&step(&q, &qd, t), frame);
                DMatrix::from_column_slice(
                    6,
                    1,
                    (j * kinodyn::nalgebra::DVector::from_column_slice(&qd)).as_slice(),
                )
            };
            let fd = (jq(&mut r, 1e-6) - jq(&mut r, -1e-6)) / 2e-6;
            assert_close(
                &drift,
                &fd,
                1e-7,
                &format!("seed {seed} frame {frame}: J̇q̇ vs J"),
            );
        }
    }
}

#[test]
fn frame_pose_agrees_with_frame_transform_and_the_base_frame_is_fixed() {
    for (seed, model) in models(3) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, qd, _) = state(&mut rng, n);
        for frame in 0..model.frames.len() {
            let x = r.frame_transform(&q, frame);
            let iso = r.frame_pose(&q, frame);
            assert!((iso.translation.vector - x.translation).norm() < 1e-14);
            assert!((iso.rotation.to_rotation_matrix().matrix() - x.rotation).norm() < 1e-14);
            assert!((x.rotation.transpose() * x.rotation - Matrix3::identity()).norm() < 1e-13);
        }
        // Frame 0 is the root: identity, no Jacobian, no drift.
        let base = r.frame_transform(&q, 0);
        assert_eq!(base.translation, Vector3::zeros());
        assert_eq!(r.jacobian(&q, 0).amax(), 0.0);
        assert_eq!(r.jdot_qd(&q, &qd, 0).amax(), 0.0);
    }
}

#[test]
fn planar_two_link_arm_by_hand() {
    // Two unit links in the x-y plane, hinges about z: p = (c1 + c12, s1 + s12).
    use kinodyn::model::{JointKind, Pose};
    let mut rng = kinodyn::Rng::new(7);
    let mut model = random_model(
        &mut rng,
        Shape {
            joints: 2,
            mimics: 0,
        },
    );
    for (i, joint) in model.joints.iter_mut().enumerate() {
        joint.kind = JointKind::Revolute;
        joint.parent = i.checked_sub(1);
        joint.axis = [0.0, 0.0, 1.0];
        joint.placement = Pose {
            translation: [if i == 0 { 0.0 } else { 1.0 }, 0.0, 0.0],
            ..Pose::IDENTITY
        };
    }
    model.frames[3].body = Some(1);
    model.frames[3].placement = Pose {
        translation: [1.0, 0.0, 0.0],
        ..Pose::IDENTITY
    };
    let mut r = Reference::new(&model);
    let (q1, q2) = (0.4, -1.1);
    let p = r.frame_transform(&[q1, q2], 3).translation;
    let expected = Vector3::new(q1.cos() + (q1 + q2).cos(), q1.sin() + (q1 + q2).sin(), 0.0);
    assert!((p - expected).norm() < 1e-14);
    let j = r.jacobian(&[q1, q2], 3);
    let (s1, s12, c1, c12) = (q1.sin(), (q1 + q2).sin(), q1.cos(), (q1 + q2).cos());
    let expected = [
        [-s1 - s12, -s12],
        [c1 + c12, c12],
        [0.0, 0.0],
        [0.0, 0.0],
        [0.0, 0.0],
        [1.0, 1.0],
    ];
    for (row, e) in expected.iter().enumerate() {
        for (c, v) in e.iter().enumerate() {
            assert!((j[(row, c)] - v).abs() < 1e-14, "J[{row}][{c}]");
        }
    }
    // Drift at q̇ = (w1, w2): p̈ = −(c1 w1² + c12 (w1+w2)²), −(s1 w1² + s12 (w1+w2)²).
    let (w1, w2) = (0.7, 1.9);
    let d = r.jdot_qd(&[q1, q2], &[w1, w2], 3);
    let w12 = w1 + w2;
    assert!((d[0] + c1 * w1 * w1 + c12 * w12 * w12).abs() < 1e-13);
    assert!((d[1] + s1 * w1 * w1 + s12 * w12 * w12).abs() < 1e-13);
    assert!(d.rows(2, 4).amax() < 1e-14);
}
