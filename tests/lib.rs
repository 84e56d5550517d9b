//! Shared helpers for kinodyn's cross-crate tests.

pub mod fixtures {
    //! The Pinocchio truth fixtures in `tests/fixtures/pinocchio/*.json`
    //! (format: `tests/fixtures/pinocchio/README.md`): loading, the model they
    //! describe, and the map between their joint order and the model's.

    use std::path::{Path, PathBuf};

    use kinodyn_model::Model;
    use serde::Deserialize;

    /// The URDF a fixture was computed from.
    #[derive(Clone, Debug, Deserialize)]
    pub struct Urdf {
        /// Where it came from inside its package.
        pub path: String,
        /// The URDF text.
        pub content: String,
        /// The text with some joints turned fixed (the fixture's model), when any were locked.
        pub content_locked: Option<String>,
    }

    /// One sample: inputs and Pinocchio's outputs, vectors in `joint_names`
    /// order, matrices row-major.
    #[derive(Clone, Debug, Deserialize)]
    pub struct Sample {
        /// Joint positions.
        pub q: Vec<f64>,
        /// Joint velocities.
        pub qd: Vec<f64>,
        /// Joint accelerations.
        pub qdd: Vec<f64>,
        /// End-effector position (world).
        pub ee_pos: Vec<f64>,
        /// End-effector rotation world ← ee, row-major.
        pub ee_rot: Vec<f64>,
        /// 6 x n Jacobian, `LOCAL_WORLD_ALIGNED`, row-major.
        pub jacobian: Vec<f64>,
        /// Classical acceleration at q̈ = 0.
        pub jdot_qd: Vec<f64>,
        /// Mass matrix.
        #[serde(rename = "H")]
        pub h: Vec<f64>,
        /// Coriolis matrix.
        #[serde(rename = "C")]
        pub c: Vec<f64>,
        /// Gravity torques.
        pub g: Vec<f64>,
        /// Inverse dynamics of (q, qd, qdd).
        pub tau: Vec<f64>,
        /// Forward dynamics of (q, qd, tau).
        pub aba_qdd: Vec<f64>,
        /// ∂τ/∂q at (q, qd, qdd), row-major (absent from fixtures made
        /// before the derivative fields existed).
        #[serde(default)]
        pub dtau_dq: Option<Vec<f64>>,
        /// ∂τ/∂q̇ at (q, qd, qdd).
        #[serde(default)]
        pub dtau_dqd: Option<Vec<f64>>,
        /// ∂g/∂q at q.
        #[serde(default)]
        pub dg_dq: Option<Vec<f64>>,
        /// ∂q̈/∂q of forward dynamics at (q, qd, tau).
        #[serde(default)]
        pub dqdd_dq: Option<Vec<f64>>,
        /// ∂q̈/∂q̇ at (q, qd, tau).
        #[serde(default)]
        pub dqdd_dqd: Option<Vec<f64>>,
        /// ∂q̈/∂τ = H⁻¹ at q.
        #[serde(default)]
        pub dqdd_dtau: Option<Vec<f64>>,
        /// The joint torque regressor at (q, qd, qdd), n x 10·(blocks),
        /// row-major, column block `b` = the body of
        /// [`Fixture::regressor_joints`]`[b]` (absent from fixtures made
        /// before the regressor fields existed).
        #[serde(default)]
        pub regressor: Option<Vec<f64>>,
    }

    /// A fixture file.
    #[derive(Clone, Debug, Deserialize)]
    pub struct Fixture {
        /// Robot name.
        pub robot: String,
        /// The URDF.
        pub urdf: Urdf,
        /// The end-effector link.
        pub ee_frame: String,
        /// Pinocchio's DoF order: the order of every vector and matrix index.
        pub joint_names: Vec<String>,
        /// Gravity in the root frame.
        pub gravity: [f64; 3],
        /// The joint of each column block of [`Sample::regressor`], in
        /// Pinocchio's joint order (mimic joints included).
        #[serde(default)]
        pub regressor_joints: Option<Vec<String>>,
        /// Pinocchio's `toDynamicParameters` of each of those joints' bodies,
        /// concatenated: `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz,
        /// I_yz, I_zz` (inertia about the joint frame origin).
        #[serde(default)]
        pub dynamic_parameters: Option<Vec<f64>>,
        /// Joints of `urdf.content` held fixed at these values in the fixture's model.
        #[serde(default)]
        pub locked_joints: std::collections::BTreeMap<String, f64>,
        /// The samples.
        pub samples: Vec<Sample>,
    }

    impl Fixture {
        /// The URDF text the fixture's model was built from
        /// (`content_locked` when present).
        pub fn urdf_text(&self) -> &str {
            self.urdf
                .content_locked
                .as_deref()
                .unwrap_or(&self.urdf.content)
        }

        /// The kinodyn model of the fixture, with the fixture's gravity
        /// (the error is the parser's message).
        pub fn model(&self) -> Result<Model, String> {
            let mut model = Model::from_urdf_str(self.urdf_text(), &self.urdf.path)
                .map_err(|e| e.to_string())?;
            model.gravity = self.gravity;
            Ok(model)
        }

        /// The model of the full `urdf.content` (locked joints free again),
        /// with the fixture's gravity.
        pub fn unlocked_model(&self) -> Result<Model, String> {
            let mut model = Model::from_urdf_str(&self.urdf.content, &self.urdf.path)
                .map_err(|e| e.to_string())?;
            model.gravity = self.gravity;
            Ok(model)
        }

        /// `order[k]` = the model's index of the fixture's DoF `k` (matched by name).
        pub fn dof_order(&self, model: &Model) -> Result<Vec<usize>, String> {
            self.joint_names
                .iter()
                .map(|name| model.dof_index(name).map_err(|e| e.to_string()))
                .collect()
        }
    }

    /// The folder holding the fixtures.
    pub fn dir() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/pinocchio")
    }

    /// Every `*.json` in [`dir`], sorted by file name, parsed.
    ///
    /// # Panics
    /// If the folder cannot be read or a file is not a valid fixture.
    pub fn load_all() -> Vec<(String, Fixture)> {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(dir())
            .expect("fixtures/pinocchio must be readable")
            .map(|e| e.expect("directory entry").path())
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        paths.sort();
        paths
            .into_iter()
            .map(|path| {
                let name = path.file_name().unwrap().to_string_lossy().into_owned();
                let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
                let fixture = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
                (name, fixture)
            })
            .collect()
    }

    /// Reorders a model-order vector into fixture order.
    pub fn vector_to_fixture(order: &[usize], v: &[f64]) -> Vec<f64> {
        order.iter().map(|&m| v[m]).collect()
    }

    /// Reorders a fixture-order vector into model order.
    pub fn vector_to_model(order: &[usize], v: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; v.len()];
        for (k, &m) in order.iter().enumerate() {
            out[m] = v[k];
        }
        out
    }
}

/// Fails unless every function of `R::FUNCTIONS` has a row in `report`: a
/// function without a reference would otherwise pass unchecked.
pub fn assert_every_function_compared<R: kinodyn::Robot<N, NQ>, const N: usize, const NQ: usize>(
    name: &str,
    report: &kinodyn::Report,
) {
    for f in R::FUNCTIONS {
        let prefix = format!("{}.", f.name);
        assert!(
            report
                .quantities
                .iter()
                .any(|q| q.name == f.name || q.name.starts_with(&prefix)),
            "{name}: {} was not compared",
            f.name
        );
    }
}

/// Median ns per call of `f(k)` over `runs` runs of `calls` calls each
/// (`k` = 0, 1, …, `calls` − 1 in every run): the timing tests' measure.
pub fn median_ns(runs: usize, calls: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = std::time::Instant::now();
            for k in 0..calls {
                f(k);
            }
            t.elapsed().as_nanos() as f64 / calls as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}
