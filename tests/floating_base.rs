//! `base = floating` compiled: a UR5 on a free-flyer base, its generated
//! functions against `kinodyn::Reference` on the same model
//! (`Model::with_base(Floating)`), on random states with unit quaternions.

use kinodyn::Reference;
use kinodyn::Rng;
use kinodyn::model::{BaseKind, Model};

#[kinodyn::derive_robot(
    "../robots/ur5.urdf",
    ee = "tool0",
    base = floating,
    functions = [kinematics, dynamics, centroidal]
)]
struct FloatingUr5;

const NQ: usize = FloatingUr5::NQ;
const NV: usize = FloatingUr5::NV;

/// Worst |generated − reference| / max(1, |reference|) must stay below this.
const TOLERANCE: f64 = 1e-10;

fn reference() -> (Reference, usize) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf");
    let model = Model::from_urdf_file(path)
        .expect("the UR5 loads")
        .with_base(BaseKind::Floating)
        .expect("the UR5's root is fixed");
    let ee = model.frame_index("tool0").expect("tool0 is a frame");
    (Reference::new(&model), ee)
}

/// A configuration: base position in a 2 m box, a unit quaternion, joint
/// angles in (−π, π).
fn configuration(rng: &mut Rng) -> [f64; NQ] {
    let mut q = [0.0; NQ];
    for x in &mut q[..3] {
        *x = rng.uniform(-1.0, 1.0);
    }
    let quaternion: [f64; 4] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
    let norm = quaternion
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt()
        .max(1e-3);
    for (x, y) in q[3..7].iter_mut().zip(quaternion) {
        *x = y / norm;
    }
    for x in &mut q[7..] {
        *x = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    }
    q
}

fn velocity(rng: &mut Rng) -> [f64; NV] {
    std::array::from_fn(|_| rng.uniform(-2.0, 2.0))
}

/// Asserts every entry within [`TOLERANCE`]; returns the worst error.
fn close(what: &str, generated: &[f64], reference: &[f64]) -> f64 {
    assert_eq!(generated.len(), reference.len(), "{what}: lengths");
    let mut worst = 0.0_f64;
    for (i, (a, b)) in generated.iter().zip(reference).enumerate() {
        let error = (a - b).abs() / b.abs().max(1.0);
        assert!(
            error <= TOLERANCE,
            "{what}[{i}]: generated {a}, reference {b} (relative error {error:e})"
        );
        worst = worst.max(error);
    }
    worst
}

/// Row-major entries of an R × C matrix (the reference's are its
/// transpose's column-major slice).
fn rows<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

#[test]
fn the_sizes_are_the_floating_bases() {
    assert_eq!((NQ, NV, FloatingUr5::DOF), (13, 12, 6));
    assert_eq!(FloatingUr5::BASE, "floating");
    let (reference, _) = reference();
    let model = reference.model();
    assert_eq!(
        FloatingUr5::CONFIGURATION_NAMES.to_vec(),
        model.configuration_names()
    );
    assert_eq!(FloatingUr5::VELOCITY_NAMES.to_vec(), model.velocity_names());
}

#[test]
fn floating_ur5_matches_the_reference_on_50_random_states() {
    let (mut reference, ee) = reference();
    let mut rng = Rng::new(16);
    let names = [
        "inverse_dynamics",
        "mass_matrix",
        "coriolis",
        "jacobian",
        "centroidal_map",
    ];
    let mut worst = [0.0_f64; 5];
    for sample in 0..50 {
        let (q, v, a) = (
            configuration(&mut rng),
            velocity(&mut rng),
            velocity(&mut rng),
        );
        let at = |what: &str| format!("sample {sample}: {what}");
        let errors = [
            close(
                &at(names[0]),
                &FloatingUr5::inverse_dynamics(&q, &v, &a),
                reference.inverse_dynamics(&q, &v, &a).as_slice(),
            ),
            close(
                &at(names[1]),
                &rows(&FloatingUr5::mass_matrix(&q)),
                reference.mass_matrix(&q).transpose().as_slice(),
            ),
            close(
                &at(names[2]),
                &rows(&FloatingUr5::coriolis(&q, &v)),
                reference.coriolis(&q, &v).transpose().as_slice(),
            ),
            close(
                &at(names[3]),
                &rows(&FloatingUr5::jacobian(&q)),
                reference.jacobian(&q, ee).transpose().as_slice(),
            ),
            close(
                &at(names[4]),
                &rows(&FloatingUr5::centroidal_map(&q)),
                reference.centroidal_map(&q).transpose().as_slice(),
            ),
        ];
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
    }
    for (name, w) in names.iter().zip(worst) {
        println!("{name}: worst relative error {w:.1e}");
    }
}
