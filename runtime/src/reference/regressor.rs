//! The dynamics regressor: τ = Y(q, q̇, q̈) π, linear in the inertial
//! parameters π, and the Slotine–Li (adaptive-control) regressor
//! Y(q, q̇, q̇_r, q̈_r) π = H q̈_r + C(q, q̇) q̇_r + g.
//!
//! # Parameter layout
//!
//! Ten parameters per body, in Pinocchio's order
//! (`Inertia::toDynamicParameters`), with the body's inertia about the body
//! frame *origin*, in body axes:
//!
//! `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz`
//!
//! The body of moving joint `i` is its URDF child link plus every link fixed
//! to it ([`crate::model::Joint::body`]), in the joint's frame. Block `k < n`
//! holds the body of the joint owning DoF `k` (`model.dofs[k].joint`, so a
//! permuted joint order permutes the blocks with the DoFs); then one block
//! for each joint that owns no DoF (the `<mimic>` joints), in
//! [`crate::model::Model::joints`] order. Y is n × 10·(number of moving joints).
//!
//! # Algorithm
//!
//! Pinocchio's `computeJointTorqueRegressor`, in one pass over the bodies,
//! root first (a body's ancestors are done when it is reached), all in body
//! frames:
//!
//! * body velocities for two velocity vectors u and w,
//!   `vᵢ(u) = ⁱX_parent v_parent(u) + Sᵢ u[dᵢ]`, and the acceleration
//!   `aᵢ = ⁱX_parent a_parent + Sᵢ q̈[dᵢ] + ½ (vᵢ(u) × Sᵢ w[dᵢ] + vᵢ(w) × Sᵢ u[dᵢ])`
//!   from `a₀ = −g`;
//! * the body regressor, the 6 × 10 matrix with
//!   `Y_b π_b = Iᵢ aᵢ + ½ (vᵢ(u) ×* Iᵢ vᵢ(w) + vᵢ(w) ×* Iᵢ vᵢ(u))`;
//! * its columns are forces: carried to every ancestor `j` (and `i` itself)
//!   with the force transforms and projected on `Sⱼ` (which carries the
//!   mimic multiplier), into row `dⱼ` and block `i`.
//!
//! With u = w = q̇ this is RNEA with the inertia left as a free factor, so
//! Y π = τ. Every velocity-quadratic term appears in its symmetric
//! (polarised) bilinear form, so with u = q̇, w = q̇_r the result is
//! `H q̈ + B(q̇, q̇_r) + g` where `B(q̇, q̇) = C q̇`: since the Christoffel
//! symbols Γᵢⱼₖ are symmetric in j, k, `B(u, w) = C(q, u) w` for the
//! Christoffel-consistent C of [`Reference::coriolis`].

use nalgebra::{DMatrix, DVector, Matrix3x6, SMatrix, Vector3};

use super::kinematics::kinematics_step;
use super::spatial::{Motion, SpatialInertia, skew};
use super::{Reference, check_len};
use crate::model::Model;

/// Number of inertial parameters per body.
pub const PARAMETERS_PER_BODY: usize = 10;

/// The names of one body's parameters, in layout order (Pinocchio's).
pub const BODY_PARAMETER_NAMES: [&str; PARAMETERS_PER_BODY] = [
    "m", "mc_x", "mc_y", "mc_z", "I_xx", "I_xy", "I_yy", "I_xz", "I_yz", "I_zz",
];

/// A body regressor: 6 rows (linear first), one column per parameter.
type BodyRegressor = SMatrix<f64, 6, PARAMETERS_PER_BODY>;

/// The model joint index of each parameter block, in block order: the
/// joint owning each DoF in DoF order, then every joint owning no DoF (the
/// mimic joints) in [`Model::joints`] order.
pub fn parameter_bodies(model: &Model) -> Vec<usize> {
    let mut bodies: Vec<usize> = model.dofs.iter().map(|d| d.joint).collect();
    let owners = bodies.clone();
    bodies.extend((0..model.joints.len()).filter(|j| !owners.contains(j)));
    bodies
}

/// The name of every parameter, in layout order: `"m(link)"`,
/// `"mc_x(link)"`, …, `"I_zz(link)"` with the body's URDF child link
/// ([`BODY_PARAMETER_NAMES`]).
pub fn parameter_names(model: &Model) -> Vec<String> {
    parameter_bodies(model)
        .into_iter()
        .filter_map(|j| model.joints.get(j))
        .flat_map(|joint| {
            BODY_PARAMETER_NAMES
                .iter()
                .map(move |p| format!("{p}({})", joint.child_link))
        })
        .collect()
}

/// The ten parameters of a spatial inertia, in layout order.
pub fn inertia_parameters(inertia: &SpatialInertia) -> [f64; PARAMETERS_PER_BODY] {
    let h = &inertia.first_moment;
    let i = &inertia.rotational;
    [
        inertia.mass,
        h.x,
        h.y,
        h.z,
        i[(0, 0)],
        i[(0, 1)],
        i[(1, 1)],
        i[(0, 2)],
        i[(1, 2)],
        i[(2, 2)],
    ]
}

/// The 6 × 10 matrix `A(m)` with `A(m) π = I m` (the momentum of motion
/// `m = (l, ω)`) for every inertia `I` with parameters `π`:
/// linear `m l − h × ω = m l + [ω]× h`, angular `Ī ω + h × l = −[l]× h + L(ω) Ī`,
/// `L(ω)` acting on `(I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)`.
fn momentum_matrix(m: &Motion) -> BodyRegressor {
    let (l, w) = (&m.linear, &m.angular);
    #[rustfmt::skip]
    let rotational = Matrix3x6::new(
        w.x, w.y, 0.0, w.z, 0.0, 0.0,
        0.0, w.x, w.y, 0.0, w.z, 0.0,
        0.0, 0.0, 0.0, w.x, w.y, w.z,
    );
    let mut a = BodyRegressor::zeros();
    a.fixed_view_mut::<3, 1>(0, 0).copy_from(l);
    a.fixed_view_mut::<3, 3>(0, 1).copy_from(&skew(w));
    a.fixed_view_mut::<3, 3>(3, 1).copy_from(&-skew(l));
    a.fixed_view_mut::<3, 6>(3, 4).copy_from(&rotational);
    a
}

/// The body regressor: `Y_b π = I a + ½ (v_u ×* I v_w + v_w ×* I v_u)`.
fn body_regressor(v_u: &Motion, v_w: &Motion, a: &Motion) -> BodyRegressor {
    let velocity_product = v_u.cross_force_matrix() * momentum_matrix(v_w)
        + v_w.cross_force_matrix() * momentum_matrix(v_u);
    momentum_matrix(a) + velocity_product * 0.5
}

impl Reference {
    /// The regressor of inverse dynamics, n × 10·(number of moving joints):
    /// `Y(q, q̇, q̈) π = τ(q, q̇, q̈)` of [`Reference::inverse_dynamics`]
    /// (gravity included) with π = [`Reference::dynamic_parameters`]; the
    /// column layout is the module's ([`Reference::parameter_names`]).
    /// Allocates the result.
    ///
    /// # Panics
    /// If the base is not fixed (not implemented for moving bases) or a
    /// slice's length is not the number of DoFs.
    pub fn regressor(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DMatrix<f64> {
        self.spatial.check_fixed_base("regressor");
        let n = self.spatial.dof;
        check_len("q", q, n);
        check_len("qd", qd, n);
        check_len("qdd", qdd, n);
        self.polarised_regressor(q, qd, qd, qdd)
    }

    /// The Slotine–Li regressor for adaptive control, n × 10·(number of
    /// moving joints): `Y(q, q̇, q̇_r, q̈_r) π = H(q) q̈_r + C(q, q̇) q̇_r + g(q)`
    /// with the Christoffel-consistent C of [`Reference::coriolis`]. With
    /// `qd_r = qd`, `qdd_r = qdd` it is [`Reference::regressor`]. Allocates
    /// the result.
    ///
    /// # Panics
    /// If the base is not fixed (not implemented for moving bases) or a
    /// slice's length is not the number of DoFs.
    pub fn adaptive_regressor(
        &mut self,
        q: &[f64],
        qd: &[f64],
        qd_r: &[f64],
        qdd_r: &[f64],
    ) -> DMatrix<f64> {
        self.spatial.check_fixed_base("adaptive_regressor");
        let n = self.spatial.dof;
        check_len("q", q, n);
        check_len("qd", qd, n);
        check_len("qd_r", qd_r, n);
        check_len("qdd_r", qdd_r, n);
        self.polarised_regressor(q, qd, qd_r, qdd_r)
    }

    /// The inertial parameters π of the model, 10 per body in the layout of
    /// [`Reference::parameter_names`].
    pub fn dynamic_parameters(&self) -> DVector<f64> {
        let bodies = parameter_bodies(&self.model);
        DVector::from_iterator(
            PARAMETERS_PER_BODY * bodies.len(),
            bodies
                .iter()
                .flat_map(|&j| inertia_parameters(&self.spatial.bodies[j].inertia)),
        )
    }

    /// The model joint index (= body) of each parameter block, in block order
    /// (see [`parameter_bodies`]).
    pub fn parameter_bodies(&self) -> Vec<usize> {
        parameter_bodies(&self.model)
    }

    /// The name of every parameter, e.g. `"I_xy(panda_link3)"` (see
    /// [`parameter_names`]).
    pub fn parameter_names(&self) -> Vec<String> {
        parameter_names(&self.model)
    }

    /// The regressor of `H q̈ + B(u, w) + g`, B the polarised velocity term
    /// (`B(q̇, q̇) = C q̇`). Slice lengths already checked.
    fn polarised_regressor(
        &mut self,
        q: &[f64],
        u: &[f64],
        w: &[f64],
        qdd: &[f64],
    ) -> DMatrix<f64> {
        let bodies = parameter_bodies(&self.model);
        let Reference { spatial, data, .. } = self;
        let nb = spatial.bodies.len();
        let mut block = vec![0; nb];
        for (k, &j) in bodies.iter().enumerate() {
            block[j] = k;
        }
        let mut y = DMatrix::zeros(spatial.dof, PARAMETERS_PER_BODY * bodies.len());
        let mut v_u = vec![Motion::zero(); nb];
        let mut v_w = vec![Motion::zero(); nb];
        let mut a = vec![Motion::zero(); nb];
        let base = Motion::new(-spatial.gravity, Vector3::zeros());
        for i in 0..nb {
            kinematics_step(spatial, data, i, q);
            let body = &spatial.bodies[i];
            let x = &data.parent_from_body[i];
            let (parent_u, parent_w, parent_a) = match body.parent {
                Some(p) => (v_u[p], v_w[p], a[p]),
                None => (Motion::zero(), Motion::zero(), base),
            };
            let s_u = body.subspace * u[body.dof];
            let s_w = body.subspace * w[body.dof];
            v_u[i] = x.inv_act_motion(&parent_u) + s_u;
            v_w[i] = x.inv_act_motion(&parent_w) + s_w;
            a[i] = x.inv_act_motion(&parent_a)
                + body.subspace * qdd[body.dof]
                + (v_u[i].cross(&s_w) + v_w[i].cross(&s_u)) * 0.5;

            // The body's regressor, carried from body i towards the root.
            let mut forces = body_regressor(&v_u[i], &v_w[i], &a[i]);
            let column = PARAMETERS_PER_BODY * block[i];
            let mut j = i;
            loop {
                let carrier = &spatial.bodies[j];
                let row = carrier.subspace.to_vector().transpose() * forces;
                let mut target = y.view_mut((carrier.dof, column), (1, PARAMETERS_PER_BODY));
                target += row;
                match carrier.parent {
                    Some(p) => {
                        forces = data.parent_from_body[j].force_matrix() * forces;
                        j = p;
                    }
                    None => break,
                }
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    //! Y π = τ, the adaptive identity Y π = H q̈_r + C q̇_r + g, and — column
    //! by column, so that a wrong layout fails — every column against RNEA,
    //! CRBA and the Coriolis recursion of a model whose only inertia is that
    //! column's unit parameter; on the bundled URDFs and synthetic chains and
    //! trees with prismatic, continuous and mimic joints. Closed forms for a
    //! pendulum, the layout of π and of the names.

    use nalgebra::{DVector, Dim, Matrix, Matrix3, Vector3, storage::RawStorage};

    use super::{
        BODY_PARAMETER_NAMES, PARAMETERS_PER_BODY, inertia_parameters, momentum_matrix,
        parameter_bodies,
    };
    use crate::model::Model;
    use crate::reference::spatial::{Motion, SpatialInertia};
    use crate::{Reference, Rng};

    use crate::reference::bundled::{URDFS, bundled_models, synthetic};

    /// Every test model: the bundled robots, synthetic chains and trees with
    /// prismatic, continuous, massless and mimic joints, and the Panda with
    /// its DoFs in reverse order.
    fn models() -> Vec<(String, Model)> {
        let mut out = bundled_models();
        out.extend(synthetic(2000, 16, (7, 8), |spec| spec));
        out.push(("panda reversed".into(), reversed(&out[0].1)));
        out
    }

    /// The model with its DoFs in reverse order (bodies unchanged).
    fn reversed(model: &Model) -> Model {
        let mut names = model.dof_names();
        names.reverse();
        model.with_joint_order(&names).unwrap()
    }

    /// A random state `(q, q̇, q̈)`.
    fn state(rng: &mut Rng, n: usize) -> [Vec<f64>; 3] {
        let pi = std::f64::consts::PI;
        [
            rng.vector(n, -pi, pi),
            rng.vector(n, -2.0, 2.0),
            rng.vector(n, -2.0, 2.0),
        ]
    }

    /// `max |a − b| / max(1, max |b|)` of two matrices or vectors of one shape.
    fn error<R: Dim, C: Dim>(
        a: &Matrix<f64, R, C, impl RawStorage<f64, R, C>>,
        b: &Matrix<f64, R, C, impl RawStorage<f64, R, C>>,
    ) -> f64 {
        assert_eq!(a.shape(), b.shape());
        let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        a.iter()
            .zip(b.iter())
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / scale
    }

    /// A spatial inertia from ten parameters (any numbers, not only physical ones).
    fn from_parameters(p: &[f64]) -> SpatialInertia {
        SpatialInertia {
            mass: p[0],
            first_moment: Vector3::new(p[1], p[2], p[3]),
            rotational: Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]),
        }
    }

    /// The reference with every body's inertia replaced by the parameters
    /// `pi` (model layout).
    fn with_parameters(reference: &Reference, pi: &DVector<f64>) -> Reference {
        let mut r = reference.clone();
        for (k, j) in parameter_bodies(&r.model).into_iter().enumerate() {
            let p = pi.rows(PARAMETERS_PER_BODY * k, PARAMETERS_PER_BODY);
            r.spatial.bodies[j].inertia = from_parameters(p.as_slice());
        }
        r
    }

    #[test]
    fn regressor_times_parameters_is_inverse_dynamics() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let mut r = Reference::new(&model);
            let pi = r.dynamic_parameters();
            assert_eq!(pi.len(), PARAMETERS_PER_BODY * model.joints.len());
            let mut rng = Rng::new(11);
            for s in 0..4 {
                let [q, qd, qdd] = state(&mut rng, model.dof());
                let y = r.regressor(&q, &qd, &qdd);
                assert_eq!(y.shape(), (model.dof(), pi.len()), "{name}");
                let tau = r.inverse_dynamics(&q, &qd, &qdd);
                let e = error(&(&y * &pi), &tau);
                assert!(e < 1e-12, "{name} sample {s}: |Y π − τ| = {e:.2e}");
                worst = worst.max(e);
            }
        }
        eprintln!("Y π vs τ: worst {worst:.2e}");
    }

    #[test]
    fn every_column_is_the_dynamics_of_its_unit_parameter() {
        // Column k of Y is τ of the model whose only inertia is e_k in block
        // k / 10; of the adaptive regressor, H q̈_r + C q̇_r + g of that model.
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let n = model.dof();
            let mut r = Reference::new(&model);
            let columns = PARAMETERS_PER_BODY * model.joints.len();
            let mut rng = Rng::new(12);
            for s in 0..2 {
                let [q, qd, qdd] = state(&mut rng, n);
                let [_, qd_r, qdd_r] = state(&mut rng, n);
                let y = r.regressor(&q, &qd, &qdd);
                let y_adaptive = r.adaptive_regressor(&q, &qd, &qd_r, &qdd_r);
                for k in 0..columns {
                    let mut unit = DVector::zeros(columns);
                    unit[k] = 1.0;
                    let mut single = with_parameters(&r, &unit);
                    let tau = single.inverse_dynamics(&q, &qd, &qdd);
                    let slotine_li = single.mass_matrix(&q) * DVector::from_column_slice(&qdd_r)
                        + single.coriolis(&q, &qd) * DVector::from_column_slice(&qd_r)
                        + single.gravity(&q);
                    let what = format!("{name} sample {s} column {k}");
                    for (ours, truth, which) in [
                        (y.column(k).into_owned(), tau, "Y"),
                        (y_adaptive.column(k).into_owned(), slotine_li, "adaptive Y"),
                    ] {
                        let e = error(&ours, &truth);
                        assert!(e < 1e-12, "{what}: {which} {ours} vs {truth}");
                        worst = worst.max(e);
                    }
                }
            }
        }
        eprintln!("regressor columns vs unit-parameter dynamics: worst {worst:.2e}");
    }

    #[test]
    fn adaptive_regressor_gives_h_qdd_r_plus_c_qd_r_plus_g() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let n = model.dof();
            let mut r = Reference::new(&model);
            let pi = r.dynamic_parameters();
            let mut rng = Rng::new(13);
            for s in 0..4 {
                let [q, qd, qdd] = state(&mut rng, n);
                let [_, qd_r, qdd_r] = state(&mut rng, n);
                let y = r.adaptive_regressor(&q, &qd, &qd_r, &qdd_r);
                let truth = r.mass_matrix(&q) * DVector::from_column_slice(&qdd_r)
                    + r.coriolis(&q, &qd) * DVector::from_column_slice(&qd_r)
                    + r.gravity(&q);
                let ours = &y * &pi;
                let e = error(&ours, &truth);
                assert!(e < 1e-12, "{name} sample {s}: adaptive error {e:.2e}");
                worst = worst.max(e);
                // The polarisation of the plain regressor's velocity part:
                // Y_a(q, u, w, 0) − Y(q, 0, 0) = ¼ [Y(q, u + w, 0) − Y(q, u − w, 0)].
                let zero = vec![0.0; n];
                let plus: Vec<f64> = qd.iter().zip(&qd_r).map(|(a, b)| a + b).collect();
                let minus: Vec<f64> = qd.iter().zip(&qd_r).map(|(a, b)| a - b).collect();
                let polarised =
                    (r.regressor(&q, &plus, &zero) - r.regressor(&q, &minus, &zero)) * 0.25;
                let bilinear =
                    r.adaptive_regressor(&q, &qd, &qd_r, &zero) - r.regressor(&q, &zero, &zero);
                let e = error(&bilinear, &polarised);
                assert!(e < 1e-12, "{name} sample {s}: polarisation error {e:.2e}");
                // Symmetric in (q̇, q̇_r); the plain regressor at q̇_r = q̇, q̈_r = q̈.
                let swapped = r.adaptive_regressor(&q, &qd_r, &qd, &zero);
                assert!(error(&swapped, &r.adaptive_regressor(&q, &qd, &qd_r, &zero)) < 1e-13);
                assert_eq!(
                    r.adaptive_regressor(&q, &qd, &qd, &qdd),
                    r.regressor(&q, &qd, &qdd)
                );
            }
        }
        eprintln!("adaptive Y π vs H q̈_r + C q̇_r + g: worst {worst:.2e}");
    }

    #[test]
    fn momentum_matrix_has_the_parameter_layout() {
        // A(m) π = I m, entry by entry, for an inertia whose ten parameters
        // all differ (so swapping any two columns fails).
        let p = [2.5, 0.3, -0.7, 0.2, 1.1, 0.05, 0.9, -0.08, 0.03, 0.7];
        let inertia = from_parameters(&p);
        assert_eq!(inertia_parameters(&inertia), p);
        let m = Motion::new(Vector3::new(0.4, -1.3, 0.8), Vector3::new(-0.6, 0.2, 1.7));
        let ours = momentum_matrix(&m) * nalgebra::SVector::<f64, 10>::from(p);
        assert!((ours - inertia.apply(&m).to_vector()).amax() < 1e-15);
    }

    #[test]
    fn dynamic_parameters_are_mass_first_moment_and_inertia_about_the_origin() {
        for (name, model) in models() {
            let pi = Reference::new(&model).dynamic_parameters();
            for (k, j) in parameter_bodies(&model).into_iter().enumerate() {
                let body = &model.joints[j].body;
                let (m, c) = (body.mass, body.com);
                let i = &body.inertia;
                let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
                // I_origin = I_com + m (|c|² 1 − c cᵀ)
                let about_origin = |r: usize, s: usize| {
                    i[r][s] + m * (if r == s { cc } else { 0.0 } - c[r] * c[s])
                };
                let expected = [
                    m,
                    m * c[0],
                    m * c[1],
                    m * c[2],
                    about_origin(0, 0),
                    about_origin(0, 1),
                    about_origin(1, 1),
                    about_origin(0, 2),
                    about_origin(1, 2),
                    about_origin(2, 2),
                ];
                let ours = pi.rows(PARAMETERS_PER_BODY * k, PARAMETERS_PER_BODY);
                for (p, (a, b)) in ours.iter().zip(expected).enumerate() {
                    assert!(
                        (a - b).abs() <= 1e-15 * b.abs().max(1.0),
                        "{name} block {k} {}: {a} vs {b}",
                        BODY_PARAMETER_NAMES[p]
                    );
                }
            }
        }
    }

    #[test]
    fn blocks_follow_the_dofs_then_the_mimic_joints() {
        for (name, model) in models() {
            let r = Reference::new(&model);
            let bodies = r.parameter_bodies();
            let n = model.dof();
            assert_eq!(bodies.len(), model.joints.len(), "{name}");
            for (k, dof) in model.dofs.iter().enumerate() {
                assert_eq!(bodies[k], dof.joint, "{name}");
            }
            let mimics: Vec<usize> = (0..model.joints.len())
                .filter(|&j| model.joints[j].is_mimic())
                .collect();
            assert_eq!(bodies[n..], mimics[..], "{name}");
            let names = r.parameter_names();
            assert_eq!(names.len(), PARAMETERS_PER_BODY * bodies.len());
            for (k, &j) in bodies.iter().enumerate() {
                let link = &model.joints[j].child_link;
                assert_eq!(names[10 * k], format!("m({link})"));
                assert_eq!(names[10 * k + 5], format!("I_xy({link})"));
                assert_eq!(names[10 * k + 9], format!("I_zz({link})"));
            }
        }
        let panda = Model::from_urdf_str(URDFS[0].1, "panda").unwrap();
        let names = Reference::new(&panda).parameter_names();
        assert_eq!(
            names[20..24],
            [
                "m(panda_link3)",
                "mc_x(panda_link3)",
                "mc_y(panda_link3)",
                "mc_z(panda_link3)"
            ]
        );
    }

    #[test]
    fn a_pendulum_has_the_closed_form_columns() {
        // Hinge about x, gravity (0, 0, −g): the base accelerates upwards, in
        // the body frame (0, g sin q, g cos q), so τ = I_xx q̈ + g (h_y cos q −
        // h_z sin q) and every other column is zero.
        let text = r#"<robot name="p">
            <link name="base"/>
            <link name="arm"><inertial><mass value="2"/><origin xyz="0 0.1 -0.5"/>
              <inertia ixx="0.02" ixy="0.002" ixz="0.003" iyy="0.025" iyz="0.004" izz="0.03"/></inertial></link>
            <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="1 0 0"/></joint>
            </robot>"#;
        let model = Model::from_urdf_str(text, "p").unwrap();
        let mut r = Reference::new(&model);
        let (q, qd, qdd, g) = (0.3, 1.7, -0.4, 9.81);
        let y = r.regressor(&[q], &[qd], &[qdd]);
        let mut expected = [0.0; 10];
        expected[2] = g * q.cos();
        expected[3] = -g * q.sin();
        expected[4] = qdd;
        for k in 0..10 {
            assert!(
                (y[(0, k)] - expected[k]).abs() < 1e-14,
                "column {k}: {} vs {}",
                y[(0, k)],
                expected[k]
            );
        }
        let pi = r.dynamic_parameters();
        assert_eq!(pi[0], 2.0);
        assert!((pi[2] - 0.2).abs() < 1e-15 && (pi[3] + 1.0).abs() < 1e-15);
        // I_xx about the origin: 0.02 + 2 (0.1² + 0.5²)
        assert!((pi[4] - 0.54).abs() < 1e-15);
    }

    #[test]
    #[should_panic(expected = "qd_r has 1 entries, the model has 2 DoFs")]
    fn a_short_slice_panics_with_a_clear_message() {
        let model = Model::from_urdf_str(URDFS[3].1, "pendulum").unwrap();
        let mut r = Reference::new(&model);
        r.adaptive_regressor(&[0.0; 2], &[0.0; 2], &[0.0], &[0.0; 2]);
    }
}
