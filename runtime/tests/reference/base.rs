//! Floating and planar bases: the conventions pinned on cases with known
//! answers (a free body, the weight, the total momentum, the base origin's
//! acceleration, a planar base as a floating one held in its plane) and the
//! fixed-base property tests repeated on random trees on moving bases with
//! random placements (finite differences taken along
//! `configuration::integrate`, the manifold's own motion).

use kinodyn::configuration::{BaseKind, integrate_into};
use kinodyn::model::{Base, Frame, Model, Pose};
use kinodyn::nalgebra::{DMatrix, DVector, Vector3, Vector6};
use kinodyn::reference::{Force, SpatialInertia, quaternion_rotation};
use kinodyn::{Reference, Rng};

use crate::common::*;

const MOVING: [BaseKind; 2] = [BaseKind::Floating, BaseKind::Planar];

/// `model` on a `kind` base at a random placement, with a random base body
/// and a frame on the base body (the last frame) at a random placement.
fn on_base(mut model: Model, kind: BaseKind, rng: &mut Rng) -> Model {
    model.base = Base {
        kind,
        placement: random_pose(rng),
        ..Base::FIXED
    };
    model.base_inertia = random_inertia(rng);
    model.frames.push(Frame {
        name: "on_base".into(),
        body: None,
        placement: random_pose(rng),
    });
    model
}

/// Random moving-base trees (every fourth with mimic joints), both kinds.
fn moving_models(salt: u64) -> impl Iterator<Item = (u64, Model)> {
    models(salt).map(move |(seed, model)| {
        let mut rng = Rng::new(seed ^ 0x5eed);
        let kind = MOVING[(seed % 2) as usize];
        (seed, on_base(model, kind, &mut rng))
    })
}

/// A random configuration: base position in ±1, a random unit quaternion or
/// angle, joints in ±π.
fn configuration(rng: &mut Rng, model: &Model) -> Vec<f64> {
    let pi = std::f64::consts::PI;
    let mut q = match model.base.kind {
        BaseKind::Fixed => vec![],
        BaseKind::Floating => {
            let mut q = rng.vector(3, -1.0, 1.0);
            let quat = rng.vector(4, -1.0, 1.0);
            let n = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
            q.extend(quat.iter().map(|x| x / n));
            q
        }
        BaseKind::Planar => vec![
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-pi, pi),
        ],
    };
    q.extend(rng.vector(model.dof(), -pi, pi));
    q
}

/// `q ⊕ t v`.
fn moved(kind: BaseKind, q: &[f64], v: &[f64], t: f64) -> Vec<f64> {
    let mut out = vec![0.0; q.len()];
    integrate_into(kind, q, v, t, &mut out).unwrap();
    out
}

#[test]
fn a_free_body_has_its_spatial_inertia_as_mass_matrix() {
    let mut rng = Rng::new(1601);
    for kind in MOVING {
        let mut model = random_model(
            &mut rng,
            Shape {
                joints: 1,
                mimics: 0,
            },
        );
        model.joints.clear();
        model.dofs.clear();
        model.frames.retain(|f| f.body.is_none());
        let model = on_base(model, kind, &mut rng);
        let mut r = Reference::new(&model);
        let q = configuration(&mut rng, &model);
        let inertia = SpatialInertia::from_model(&model.base_inertia).matrix();
        let rows: &[usize] = match kind {
            BaseKind::Floating => &[0, 1, 2, 3, 4, 5],
            _ => &[0, 1, 5],
        };
        let expected = DMatrix::from_fn(rows.len(), rows.len(), |a, b| inertia[(rows[a], rows[b])]);
        assert_close(
            &r.mass_matrix(&q),
            &expected,
            1e-14,
            &format!("{kind:?}: H"),
        );
        // Free fall of a free flyer: no wrench, every point accelerates by g
        // and ω̇ = 0, so v̇ = [Rᵀ g; 0] (base axes).
        if kind == BaseKind::Floating {
            let v = vec![0.0; 6];
            let a = r.forward_dynamics(&q, &v, &v);
            let rotation = r.frame_transform(&q, 0).rotation;
            let fall = rotation.transpose() * Vector3::from(model.gravity);
            let expected = [fall.x, fall.y, fall.z, 0.0, 0.0, 0.0];
            assert_close(&col(&a), &vec_col(&expected), 1e-12, "free fall");
        }
    }
}

#[test]
fn gravity_of_a_floating_base_is_minus_the_weight() {
    for (seed, model) in moving_models(61).filter(|(_, m)| m.base.kind == BaseKind::Floating) {
        let mut r = Reference::new(&model);
        let mut rng = Rng::new(seed);
        let q = configuration(&mut rng, &model);
        let g = r.gravity(&q);
        let mass = model.base_inertia.mass + model.joints.iter().map(|j| j.body.mass).sum::<f64>();
        // Frame 0 is the base link itself (identity placement).
        let base = r.frame_transform(&q, 0);
        // The wrench holding the robot still: −M g on the centre of mass, in base axes.
        let force = base.rotation.transpose() * Vector3::from(model.gravity) * -mass;
        let com = base.inverse().transform_point(&r.center_of_mass(&q));
        let moment = com.cross(&force);
        let expected = DVector::from_column_slice(&[
            force[0], force[1], force[2], moment[0], moment[1], moment[2],
        ]);
        assert_close(
            &col(&DVector::from_column_slice(&g.as_slice()[..6])),
            &col(&expected),
            1e-12,
            &format!("seed {seed}: g of the base"),
        );
    }
}

#[test]
fn centroidal_momentum_is_the_total_momentum() {
    for (seed, model) in moving_models(62).chain(models(63)) {
        let mut r = Reference::new(&model);
        let mut rng = Rng::new(seed);
        let q = configuration(&mut rng, &model);
        let v = rng.vector(model.nv(), -2.0, 2.0);
        let h = r.centroidal_map(&q) * DVector::from_column_slice(&v);
        let com = r.center_of_mass(&q);
        // Σ of every body's momentum, about the world origin, world axes.
        r.kinetic_energy(&q, &v);
        let (data, spatial) = (r.data(), r.spatial());
        let mut total = Force::zero();
        for (i, body) in spatial.bodies.iter().enumerate() {
            total += data.world_from_body[i].act_force(&body.inertia.apply(&data.v[i]));
        }
        if spatial.base.is_moving() {
            total += data
                .base
                .world_from_base
                .act_force(&spatial.base.inertia.apply(&data.base.v));
        }
        let about_com = total.angular - com.cross(&total.linear);
        let expected = Vector6::new(
            total.linear.x,
            total.linear.y,
            total.linear.z,
            about_com.x,
            about_com.y,
            about_com.z,
        );
        assert!(
            (h.fixed_rows::<6>(0) - expected).amax() < 1e-12 * expected.amax().max(1.0),
            "seed {seed}: A_g v {h} vs {expected}"
        );
        // Linear momentum = moving mass × centre-of-mass velocity.
        let e = 1e-6;
        let kind = model.base.kind;
        let dc = (r.center_of_mass(&moved(kind, &q, &v, e))
            - r.center_of_mass(&moved(kind, &q, &v, -e)))
            / (2.0 * e);
        let mass = model.joints.iter().map(|j| j.body.mass).sum::<f64>()
            + if kind.is_moving() {
                model.base_inertia.mass
            } else {
                0.0
            };
        assert!(
            (dc * mass - total.linear).amax() < 1e-7 * total.linear.amax().max(1.0),
            "seed {seed}: M ċ {} vs {}",
            dc * mass,
            total.linear
        );
    }
}

#[test]
fn the_base_origin_accelerates_by_omega_cross_v() {
    let mut rng = Rng::new(1603);
    for kind in MOVING {
        let mut model = on_base(
            random_model(
                &mut rng,
                Shape {
                    joints: 3,
                    mimics: 0,
                },
            ),
            kind,
            &mut rng,
        );
        model.base.placement = random_pose(&mut rng);
        model.frames.last_mut().unwrap().placement = Pose::IDENTITY;
        let frame = model.frames.len() - 1;
        let mut r = Reference::new(&model);
        let q = configuration(&mut rng, &model);
        let v = rng.vector(model.nv(), -2.0, 2.0);
        let x = r.frame_transform(&q, frame);
        let (lin, ang) = match kind {
            BaseKind::Floating => (
                Vector3::new(v[0], v[1], v[2]),
                Vector3::new(v[3], v[4], v[5]),
            ),
            _ => (Vector3::new(v[0], v[1], 0.0), Vector3::new(0.0, 0.0, v[2])),
        };
        let expected = x.rotation * ang.cross(&lin);
        let a = r.jdot_qd(&q, &v, frame);
        assert!(
            (a.fixed_rows::<3>(0) - expected).amax() < 1e-14,
            "{kind:?}: {a} vs {expected}"
        );
        assert!(a.fixed_rows::<3>(3).amax() < 1e-15, "{kind:?}: ω̇ {a}");
        // The Jacobian's base columns: the base velocity in world axes.
        let j = r.jacobian(&q, frame);
        let twist = j * DVector::from_column_slice(&v);
        let expected = x.rotation * lin;
        assert!(
            (twist.fixed_rows::<3>(0) - expected).amax() < 1e-14,
            "{kind:?}: J v"
        );
    }
}

#[test]
fn a_quaternion_is_normalised_before_use() {
    let mut rng = Rng::new(1604);
    let model = on_base(
        random_model(
            &mut rng,
            Shape {
                joints: 4,
                mimics: 0,
            },
        ),
        BaseKind::Floating,
        &mut rng,
    );
    let mut r = Reference::new(&model);
    let q = configuration(&mut rng, &model);
    let v = rng.vector(model.nv(), -2.0, 2.0);
    let mut scaled = q.clone();
    for x in &mut scaled[3..7] {
        *x *= 0.37;
    }
    assert_close(&r.mass_matrix(&scaled), &r.mass_matrix(&q), 1e-14, "H");
    assert_close(
        &col(&r.nonlinear_effects(&scaled, &v)),
        &col(&r.nonlinear_effects(&q, &v)),
        1e-13,
        "nle",
    );
    let rotation = quaternion_rotation(q[3], q[4], q[5], q[6]);
    assert!(
        (rotation * rotation.transpose() - kinodyn::nalgebra::Matrix3::identity()).amax() < 1e-15
    );
    assert!((rotation.determinant() - 1.0).abs() < 1e-15);
    assert!(
        quaternion_rotation(0.0, 0.0, 0.0, 0.0)
            .iter()
            .all(|x| x.is_nan())
    );
}

#[test]
fn a_planar_base_is_a_floating_base_held_in_its_plane() {
    for (seed, model) in models(64) {
        let mut rng = Rng::new(seed);
        let planar = on_base(model, BaseKind::Planar, &mut rng);
        let mut floating = planar.clone();
        floating.base.kind = BaseKind::Floating;
        let (mut rp, mut rf) = (Reference::new(&planar), Reference::new(&floating));
        let qp = configuration(&mut rng, &planar);
        let vp = rng.vector(planar.nv(), -2.0, 2.0);
        let ap = rng.vector(planar.nv(), -2.0, 2.0);
        let (s, c) = (0.5 * qp[2]).sin_cos();
        let mut qf = vec![qp[0], qp[1], 0.0, 0.0, 0.0, s, c];
        qf.extend_from_slice(&qp[3..]);
        let widen = |x: &[f64]| {
            let mut out = vec![x[0], x[1], 0.0, 0.0, 0.0, x[2]];
            out.extend_from_slice(&x[3..]);
            out
        };
        let (vf, af) = (widen(&vp), widen(&ap));
        let n = planar.nv();
        let sel: Vec<usize> = [0, 1, 5].into_iter().chain(6..6 + planar.dof()).collect();
        let pick = |m: &DMatrix<f64>| DMatrix::from_fn(n, n, |a, b| m[(sel[a], sel[b])]);
        let pick_vector = |x: &DVector<f64>| col(&DVector::from_fn(n, |a, _| x[sel[a]]));
        let what = |w: &str| format!("seed {seed}: {w}");
        assert_close(
            &rp.mass_matrix(&qp),
            &pick(&rf.mass_matrix(&qf)),
            1e-12,
            &what("H"),
        );
        assert_close(
            &rp.coriolis(&qp, &vp),
            &pick(&rf.coriolis(&qf, &vf)),
            1e-12,
            &what("C"),
        );
        assert_close(
            &col(&rp.gravity(&qp)),
            &pick_vector(&rf.gravity(&qf)),
            1e-12,
            &what("g"),
        );
        assert_close(
            &col(&rp.inverse_dynamics(&qp, &vp, &ap)),
            &pick_vector(&rf.inverse_dynamics(&qf, &vf, &af)),
            1e-12,
            &what("τ"),
        );
        for frame in 0..planar.frames.len() {
            let jf = rf.jacobian(&qf, frame);
            let jf = DMatrix::from_fn(6, n, |r, c| jf[(r, sel[c])]);
            let jp = rp.jacobian(&qp, frame);
            assert_close(
                &DMatrix::from_iterator(6, n, jp.iter().copied()),
                &jf,
                1e-12,
                &what("J"),
            );
            let (a, b) = (rp.jdot_qd(&qp, &vp, frame), rf.jdot_qd(&qf, &vf, frame));
            assert!((a - b).amax() < 1e-12 * b.amax().max(1.0), "{}", what("J̇v"));
        }
        assert!((rp.kinetic_energy(&qp, &vp) - rf.kinetic_energy(&qf, &vf)).abs() < 1e-12);
        assert!((rp.potential_energy(&qp) - rf.potential_energy(&qf)).abs() < 1e-12);
    }
}

#[test]
fn the_joint_block_of_a_base_at_rest_is_the_fixed_base_s() {
    for (seed, model) in models(65) {
        let mut rng = Rng::new(seed);
        for kind in MOVING {
            let mut moving = on_base(model.clone(), kind, &mut rng);
            moving.base.placement = Pose::IDENTITY;
            let (mut rm, mut rf) = (Reference::new(&moving), Reference::new(&model));
            let (bq, bv, n) = (kind.nq(), kind.nv(), model.dof());
            let (q, qd, _) = state(&mut rng, n);
            let mut qm = vec![0.0; bq];
            if kind == BaseKind::Floating {
                qm[6] = 1.0;
            }
            qm.extend_from_slice(&q);
            let h = rm.mass_matrix(&qm);
            let block = DMatrix::from_fn(n, n, |a, b| h[(bv + a, bv + b)]);
            assert_close(
                &block,
                &rf.mass_matrix(&q),
                1e-13,
                &format!("seed {seed} {kind:?}: H"),
            );
            let g = rm.gravity(&qm);
            let tail = col(&DVector::from_column_slice(&g.as_slice()[bv..]));
            assert_close(
                &tail,
                &col(&rf.gravity(&q)),
                1e-13,
                &format!("seed {seed} {kind:?}: g"),
            );
            let mut vm = vec![0.0; bv];
            vm.extend_from_slice(&qd);
            let c = rm.coriolis(&qm, &vm);
            let block = DMatrix::from_fn(n, n, |a, b| c[(bv + a, bv + b)]);
            assert_close(
                &block,
                &rf.coriolis(&q, &qd),
                1e-12,
                &format!("seed {seed} {kind:?}: C"),
            );
        }
    }
}

#[test]
fn moving_bases_satisfy_the_dynamics_identities() {
    for (seed, model) in moving_models(66) {
        let mut r = Reference::new(&model);
        let mut rng = Rng::new(seed);
        let kind = model.base.kind;
        let q = configuration(&mut rng, &model);
        let v = rng.vector(model.nv(), -2.0, 2.0);
        let a = rng.vector(model.nv(), -2.0, 2.0);
        let what = |w: &str| format!("seed {seed} {kind:?}: {w}");
        let h = r.mass_matrix(&q);
        let c = r.coriolis(&q, &v);
        let g = r.gravity(&q);
        let (vv, av) = (
            DVector::from_column_slice(&v),
            DVector::from_column_slice(&a),
        );
        let tau = r.inverse_dynamics(&q, &v, &a);
        assert_close(
            &col(&tau),
            &col(&(&h * &av + &c * &vv + &g)),
            1e-11,
            &what("τ = H v̇ + C v + g"),
        );
        assert_close(
            &col(&r.nonlinear_effects(&q, &v)),
            &col(&(&c * &vv + &g)),
            1e-11,
            &what("nle"),
        );
        assert_close(
            &col(&r.forward_dynamics(&q, &v, tau.as_slice())),
            &vec_col(&a),
            1e-8,
            &what("FD"),
        );
        let t = r.kinetic_energy(&q, &v);
        assert!(
            (t - 0.5 * vv.dot(&(&h * &vv))).abs() < 1e-11 * t.abs().max(1.0),
            "{}",
            what("T")
        );
        // Ḣ = C + Cᵀ along the motion.
        let e = 1e-6;
        let (qp, qm) = (moved(kind, &q, &v, e), moved(kind, &q, &v, -e));
        let h_dot = (r.mass_matrix(&qp) - r.mass_matrix(&qm)) / (2.0 * e);
        assert_close(&h_dot, &(&c + c.transpose()), 1e-6, &what("Ḣ = C + Cᵀ"));
        // g = ∂U/∂v along each velocity direction.
        let n = model.nv();
        let grad = DVector::from_fn(n, |k, _| {
            let d = unit(n, k);
            (r.potential_energy(&moved(kind, &q, &d, e))
                - r.potential_energy(&moved(kind, &q, &d, -e)))
                / (2.0 * e)
        });
        assert_close(&col(&grad), &col(&g), 1e-6, &what("g = ∂U"));
        // Frame velocities and classical accelerations.
        for frame in 0..model.frames.len() {
            let (xp, xm) = (r.frame_transform(&qp, frame), r.frame_transform(&qm, frame));
            let velocity = r.jacobian(&q, frame) * &vv;
            let lin = (xp.translation - xm.translation) / (2.0 * e);
            let ang = log(&(xp.rotation * xm.rotation.transpose())) / (2.0 * e);
            let fd = Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z);
            assert!(
                (velocity - fd).amax() < 1e-6 * fd.amax().max(1.0),
                "{}",
                what("J v")
            );
            let jp = r.jacobian(&qp, frame) * &vv;
            let jm = r.jacobian(&qm, frame) * &vv;
            let fd = (jp - jm) / (2.0 * e);
            let a = r.jdot_qd(&q, &v, frame);
            assert!(
                (a - fd).amax() < 1e-6 * fd.amax().max(1.0),
                "{}: {a} {fd}",
                what("J̇v")
            );
        }
    }
}

/// Central differences along the tangent directions of `q`: column `k` is
/// `(f(q ⊕ h e_k) − f(q ⊕ −h e_k)) / 2h`, `⊕` = `configuration::integrate`.
fn tangent_differences(
    kind: BaseKind,
    q: &[f64],
    nv: usize,
    h: f64,
    mut f: impl FnMut(&[f64]) -> DVector<f64>,
) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(nv, nv);
    for k in 0..nv {
        let d = unit(nv, k);
        let column = (f(&moved(kind, q, &d, h)) - f(&moved(kind, q, &d, -h))) / (2.0 * h);
        out.set_column(k, &column);
    }
    out
}

/// Central differences of `f` at `x` (a velocity-sized argument), step `h`.
fn plain_differences(x: &[f64], h: f64, mut f: impl FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let n = x.len();
    let mut out = DMatrix::zeros(n, n);
    for k in 0..n {
        let d = unit(n, k);
        let column = (f(&step(x, &d, h)) - f(&step(x, &d, -h))) / (2.0 * h);
        out.set_column(k, &column);
    }
    out
}

/// Every derivative on random trees on floating and planar bases (random
/// placements and base bodies, every fourth with mimic joints) against
/// central differences: along `q` in the tangent space
/// (`configuration::integrate(q, ±h e_k)`, v and v̇ held in base-frame
/// coordinates, Pinocchio's convention), along v, v̇ and τ plainly; ∂g/∂q
/// is ∂τ/∂q at rest, and the forward-dynamics derivatives are
/// `−H⁻¹ ∂τ/∂(q, v)` at v̇ = FD.
#[test]
fn derivatives_on_moving_bases_match_central_differences_along_integrate() {
    // Step along q; along v and τ, where τ is quadratic and v̇ quadratic
    // and linear, a longer one (exact but for rounding).
    let (h, long) = (1e-6, 1e-3);
    let mut worst = [0.0f64; 6];
    for (seed, model) in moving_models(16) {
        let mut r = Reference::new(&model);
        let mut rng = Rng::new(seed);
        let kind = model.base.kind;
        let n = model.nv();
        for s in 0..2 {
            let q = configuration(&mut rng, &model);
            let v = rng.vector(n, -2.0, 2.0);
            let a = rng.vector(n, -2.0, 2.0);
            let tau = rng.vector(n, -2.0, 2.0);
            let what = |w: &str| format!("seed {seed} {kind:?} sample {s}: {w}");
            let mut check = |k: usize, ours: &DMatrix<f64>, fd: &DMatrix<f64>, w: &str| {
                worst[k] = worst[k].max(relative_error(ours, fd));
                assert_close(ours, fd, 1e-6, &what(w));
            };
            let (dq, dv) = r.inverse_dynamics_derivatives(&q, &v, &a);
            let fd = tangent_differences(kind, &q, n, h, |x| r.inverse_dynamics(x, &v, &a));
            check(0, &dq, &fd, "∂τ/∂q");
            let fd = plain_differences(&v, long, |x| r.inverse_dynamics(&q, x, &a));
            check(1, &dv, &fd, "∂τ/∂v");
            let dg = r.gravity_derivatives(&q);
            let fd = tangent_differences(kind, &q, n, h, |x| r.gravity(x));
            check(2, &dg, &fd, "∂g/∂q");
            let zero = vec![0.0; n];
            let (rest_q, rest_v) = r.inverse_dynamics_derivatives(&q, &zero, &zero);
            assert!(
                relative_error(&dg, &rest_q) < 1e-14,
                "{}",
                what("∂g/∂q at rest")
            );
            assert_eq!(rest_v.amax(), 0.0, "{}", what("∂τ/∂v at rest"));
            let (fq, fv, ftau) = r.forward_dynamics_derivatives(&q, &v, &tau);
            let fd = tangent_differences(kind, &q, n, h, |x| r.forward_dynamics(x, &v, &tau));
            check(3, &fq, &fd, "∂v̇/∂q");
            let fd = plain_differences(&v, long, |x| r.forward_dynamics(&q, x, &tau));
            check(4, &fv, &fd, "∂v̇/∂v");
            let fd = plain_differences(&tau, long, |x| r.forward_dynamics(&q, &v, x));
            check(5, &ftau, &fd, "∂v̇/∂τ");
            assert_eq!(ftau, r.inverse_mass_matrix(&q), "{}", what("H⁻¹"));
            let h_inv_h = &ftau * r.mass_matrix(&q);
            assert_close(&h_inv_h, &DMatrix::identity(n, n), 1e-9, &what("H⁻¹ H"));
        }
    }
    eprintln!(
        "moving-base derivatives vs central differences along integrate: ∂τ/∂q {:.1e}, \
         ∂τ/∂v {:.1e}, ∂g/∂q {:.1e}, ∂v̇/∂q {:.1e}, ∂v̇/∂v {:.1e}, ∂v̇/∂τ {:.1e}",
        worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
    );
}

/// The base rows of ∂g/∂q of a free flyer: the base wrench holding the robot
/// up is `−m ᴮR₀ g` (force) and its moment about the base origin; turning
/// the base about its own axes turns the weight in the base frame, moving it
/// along its own axes changes nothing (`∂g_B/∂x = 0`: the wrench is about
/// the base origin, which moves with it).
#[test]
fn the_weight_turns_with_the_base() {
    let mut rng = Rng::new(1616);
    let model = on_base(
        random_model(
            &mut rng,
            Shape {
                joints: 3,
                mimics: 0,
            },
        ),
        BaseKind::Floating,
        &mut rng,
    );
    let mut r = Reference::new(&model);
    let q = configuration(&mut rng, &model);
    let dg = r.gravity_derivatives(&q);
    let g = r.gravity(&q);
    // Translations of the base: no change anywhere.
    for k in 0..3 {
        assert!(dg.column(k).amax() < 1e-12, "∂g/∂x{k}: {}", dg.column(k));
    }
    // Rotation ω_k: the force part f = g[0..3] (base frame) turns as
    // δf = −e_k × f (the world's weight seen from a turned frame).
    let f = Vector3::new(g[0], g[1], g[2]);
    for k in 0..3 {
        let turned = -Vector3::ith(k, 1.0).cross(&f);
        let ours = Vector3::new(dg[(0, 3 + k)], dg[(1, 3 + k)], dg[(2, 3 + k)]);
        assert!(
            (ours - turned).amax() < 1e-12 * f.amax().max(1.0),
            "∂f/∂ω{k}: {ours} vs {turned}"
        );
    }
}

#[test]
#[should_panic(expected = "qdd has 8 entries, the model has nv = 9 (a planar base and 6 DoFs)")]
fn derivatives_on_a_moving_base_check_lengths() {
    let mut rng = Rng::new(1605);
    let model = on_base(
        random_model(
            &mut rng,
            Shape {
                joints: 6,
                mimics: 0,
            },
        ),
        BaseKind::Planar,
        &mut rng,
    );
    let mut r = Reference::new(&model);
    let q = configuration(&mut rng, &model);
    let v = vec![0.0; model.nv()];
    r.inverse_dynamics_derivatives(&q, &v, &v[1..]);
}

#[test]
#[should_panic(expected = "regressor is not implemented for a planar base")]
fn the_regressor_refuses_a_moving_base() {
    let mut rng = Rng::new(1606);
    let model = on_base(
        random_model(
            &mut rng,
            Shape {
                joints: 2,
                mimics: 0,
            },
        ),
        BaseKind::Planar,
        &mut rng,
    );
    let mut r = Reference::new(&model);
    let q = configuration(&mut rng, &model);
    let v = vec![0.0; model.nv()];
    r.regressor(&q, &v, &v);
}

#[test]
#[should_panic(expected = "q has 8 entries, the model has nq = 9 (a floating base and 2 DoFs)")]
fn a_short_configuration_panics_with_a_message() {
    let mut rng = Rng::new(1607);
    let model = on_base(
        random_model(
            &mut rng,
            Shape {
                joints: 2,
                mimics: 0,
            },
        ),
        BaseKind::Floating,
        &mut rng,
    );
    Reference::new(&model).mass_matrix(&[0.0; 8]);
}
