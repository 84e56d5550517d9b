//! The control laws linear in the size on a robot too large for the
//! quadratic ones: the 120-joint tree (109 DoF, mimic joints, random axes
//! and rpy origins), above `MAX_DOF_QUADRATIC`, with `clik_transpose`,
//! `clik`, `clik2` and `computed_torque` unrolled, against the same laws
//! evaluated numerically on the reference's quantities
//! (`kinodyn::control::reference`).

use kinodyn::control::reference::{self as law, TaskState};
use kinodyn::control::{Conditioning, Gains, JointGains, JointTarget, Target};
use kinodyn::nalgebra::{DMatrix, DVector};
use kinodyn::{Reference, Rng, Robot, Samples};

#[kinodyn::derive_robot(
    "fixtures/looped/tree120.urdf",
    ee = "ee_mount0",
    functions = [fk],
    control = [clik_transpose, clik, clik2, computed_torque]
)]
struct Tree;

const N: usize = Tree::DOF;

fn task(reference: &mut Reference, ee: usize, q: &[f64; N], qd: &[f64; N]) -> TaskState {
    let x = reference.frame_transform(q, ee);
    TaskState {
        position: x.translation,
        rotation: x.rotation,
        constraints: Vec::new(),
        jacobian: DMatrix::from_column_slice(6, N, reference.compute_jacobian(q, ee).as_slice()),
        jdot_qd: DVector::from_column_slice(reference.compute_jdot_qd(q, qd, ee).as_slice()),
        task_rows: 6,
        scales: Tree::TASK_SCALES.to_vec(),
    }
}

fn gains(rng: &mut Rng) -> Gains<0> {
    Gains {
        kp: std::array::from_fn(|_| rng.uniform(1.0, 20.0)),
        kd: std::array::from_fn(|_| rng.uniform(1.0, 10.0)),
        kp_constraints: [],
        kd_constraints: [],
        null_space: rng.uniform(0.0, 2.0),
        damping: rng.uniform(0.0, 0.1),
        threshold: rng.uniform(0.0, 0.2),
        constraint_damping: rng.uniform(0.0, 0.1),
        constraint_threshold: rng.uniform(0.0, 0.3),
    }
}

/// The worst `|got − want| / max(1, |want|)`, asserted within `tol`.
fn close(what: &str, got: &[f64], want: &[f64], tol: f64) -> f64 {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    let mut worst = 0.0_f64;
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        if g == w {
            continue; // the same value, or both +∞ (no constraints to condition)
        }
        let e = (g - w).abs() / w.abs().max(1.0);
        assert!(
            e <= tol,
            "{what}[{i}]: generated {g}, reference {w} ({e:e})"
        );
        worst = worst.max(e);
    }
    worst
}

fn report(c: &Conditioning) -> [f64; 4] {
    [
        c.manipulability,
        c.singular_value,
        c.damping,
        c.constraint_conditioning,
    ]
}

#[test]
fn linear_laws_match_the_reference_laws_at_109_dof() {
    assert_eq!(N, 109);
    let model = <Tree as Robot<N>>::model();
    let ee = model
        .frame_index(Tree::END_EFFECTOR)
        .expect("the end effector");
    let mut reference = Reference::new(&model);
    let samples = Samples::random::<Tree>(100, 12);
    let mut rng = Rng::new(13);
    let mut worst = [0.0_f64; 4];
    for k in 0..samples.len() {
        let (q, qd) = (&samples.q[k], &samples.qd[k]);
        let s = task(&mut reference, ee, q, qd);
        let (p, r, c) = Tree::task(&samples.q[(k + 1) % samples.len()]);
        let mut t = Target::at(p, r, c);
        t.velocity = std::array::from_fn(|_| rng.uniform(-0.2, 0.2));
        t.acceleration = std::array::from_fn(|_| rng.uniform(-0.5, 0.5));
        let g = gains(&mut rng);
        let both =
            |what: &str, got: (&[f64], &Conditioning), want: (&DVector<f64>, &Conditioning)| {
                let e = close(what, got.0, want.0.as_slice(), 1e-9);
                close(what, &report(got.1), &report(want.1), 1e-9);
                e
            };

        let got = Tree::clik_transpose(q, &t, &g);
        let (want, c) = law::clik_transpose(&s, &t, &g);
        worst[0] = worst[0].max(both(
            "clik_transpose",
            (&got.value, &got.conditioning),
            (&want, &c),
        ));

        let got = Tree::clik(q, &t, &g);
        let (want, c) = law::clik(&s, &t, &g);
        worst[1] = worst[1].max(both("clik", (&got.value, &got.conditioning), (&want, &c)));

        let got = Tree::clik2(q, qd, &t, &g);
        let (want, c) = law::clik2(&s, &DVector::from_column_slice(qd), &t, &g);
        worst[2] = worst[2].max(both("clik2", (&got.value, &got.conditioning), (&want, &c)));

        let jt = JointTarget {
            q: samples.q[(k + 2) % samples.len()],
            qd: samples.qd[(k + 2) % samples.len()],
            qdd: samples.qdd[k],
        };
        let jg = JointGains {
            kp: [100.0; N],
            kd: [20.0; N],
        };
        let want = law::computed_torque(q, qd, &jt, &jg, |u| reference.inverse_dynamics(q, qd, u));
        let got = Tree::computed_torque(q, qd, &jt, &jg);
        worst[3] = worst[3].max(close("computed_torque", &got, want.as_slice(), 1e-9));
    }
    println!(
        "worst relative error: clik_transpose {:.1e}, clik {:.1e}, clik2 {:.1e}, computed_torque {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
}
