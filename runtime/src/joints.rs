//! Moving vectors and matrices between another tool's joint order and a
//! robot's.
//!
//! A generated robot indexes every vector and matrix by its `JOINT_NAMES`
//! (the URDF's document order unless generated with `joint_order`). Arrays
//! from elsewhere (Pinocchio, a ROS `JointState`, a log) may list the joints
//! in another order; passing them unmapped gives wrong numbers without any
//! error. A [`JointMap`] built from the two name lists permutes them, in
//! both directions, without allocating:
//!
//! ```
//! use kinodyn::JointMap;
//! // The robot's order (`Robot::JOINT_NAMES`) and the order of our data.
//! const JOINT_NAMES: [&str; 3] = ["shoulder", "elbow", "wrist"];
//! let map = JointMap::new(&["wrist", "shoulder", "elbow"], JOINT_NAMES)?;
//! let q_ours = [0.3, 0.1, 0.2]; // wrist, shoulder, elbow
//! let q = map.to_robot(&q_ours);
//! assert_eq!(q, [0.1, 0.2, 0.3]); // shoulder, elbow, wrist
//! assert_eq!(map.from_robot(&q), q_ours);
//! // A matrix over the joints (H, C, ∂τ/∂q): both indices.
//! let h = [[1.0, 2.0, 3.0], [2.0, 4.0, 5.0], [3.0, 5.0, 6.0]];
//! let h_ours = map.matrix_from_robot(&h);
//! assert_eq!(h_ours[0], [6.0, 3.0, 5.0]); // wrist row: wrist, shoulder, elbow
//! assert_eq!(map.matrix_to_robot(&h_ours), h);
//! // The Jacobian's columns (its rows are the task's).
//! let j = [[1.0, 2.0, 3.0]; 6];
//! assert_eq!(map.columns_from_robot(&j)[5], [3.0, 1.0, 2.0]);
//! // A list that does not name every joint exactly once is an error.
//! let e = JointMap::new(&["wrist", "shoulder", "elbw"], JOINT_NAMES).unwrap_err();
//! assert_eq!(
//!     e.to_string(),
//!     "joint_names[2]: no joint named \"elbw\" in the robot; did you mean \"elbow\"?"
//! );
//! # Ok::<(), kinodyn::joints::JointMapError>(())
//! ```

use std::fmt;

/// The permutation between a list of joint names and a robot's
/// `JOINT_NAMES` (`N` DoFs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct JointMap<const N: usize> {
    /// `source[i]`: the position in the other list of the robot's DoF `i`.
    source: [usize; N],
}

/// Why two name lists do not map onto each other.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum JointMapError {
    /// The list has not `N` names.
    Length {
        /// How many names it has.
        given: usize,
        /// How many DoFs the robot has.
        dof: usize,
    },
    /// A name that is not one of the robot's.
    Unknown {
        /// Its position in the list.
        entry: usize,
        /// The name.
        name: String,
        /// The robot's closest names, best first.
        suggestions: Vec<String>,
    },
    /// A name given twice.
    Repeated {
        /// Its second position in the list.
        entry: usize,
        /// Its first position.
        first: usize,
        /// The name.
        name: String,
    },
}

impl fmt::Display for JointMapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = match self {
            JointMapError::Length { given, dof } => format!(
                "joint_names has {given} name{}, but the robot has {dof} DoF{}: name each once",
                if *given == 1 { "" } else { "s" },
                if *dof == 1 { "" } else { "s" }
            ),
            JointMapError::Unknown {
                entry,
                name,
                suggestions,
            } => {
                let mut s = format!("joint_names[{entry}]: no joint named \"{name}\" in the robot");
                if !suggestions.is_empty() {
                    let quoted: Vec<String> =
                        suggestions.iter().map(|n| format!("\"{n}\"")).collect();
                    s.push_str(&format!("; did you mean {}?", quoted.join(", ")));
                }
                s
            }
            JointMapError::Repeated { entry, first, name } => {
                format!("joint_names[{entry}]: \"{name}\" is already joint_names[{first}]")
            }
        };
        f.write_str(&kinodyn_model::text::escape_hazards(&text))
    }
}

impl std::error::Error for JointMapError {}

impl<const N: usize> JointMap<N> {
    /// The map from the order of `names` to the robot's `joint_names`
    /// (`Robot::JOINT_NAMES`); `names` must hold each of them exactly once.
    pub fn new<S: AsRef<str>>(names: &[S], joint_names: [&str; N]) -> Result<Self, JointMapError> {
        let mut source = [usize::MAX; N];
        for (entry, name) in names.iter().enumerate() {
            let name = name.as_ref();
            let Some(i) = joint_names.iter().position(|&n| n == name) else {
                return Err(JointMapError::Unknown {
                    entry,
                    name: name.to_string(),
                    suggestions: kinodyn_model::model::closest(name, joint_names.into_iter()),
                });
            };
            if source[i] != usize::MAX {
                return Err(JointMapError::Repeated {
                    entry,
                    first: source[i],
                    name: name.to_string(),
                });
            }
            source[i] = entry;
        }
        // N distinct known names: every robot DoF is hit.
        if names.len() != N || source.contains(&usize::MAX) {
            return Err(JointMapError::Length {
                given: names.len(),
                dof: N,
            });
        }
        Ok(JointMap { source })
    }

    /// True when the two orders are the same.
    pub fn is_identity(&self) -> bool {
        self.source.iter().enumerate().all(|(i, &s)| i == s)
    }

    /// A vector in the other order → in the robot's order.
    pub fn to_robot<T: Copy>(&self, v: &[T; N]) -> [T; N] {
        std::array::from_fn(|i| v[self.source[i]])
    }

    /// A vector in the robot's order → in the other order.
    pub fn from_robot<T: Copy>(&self, v: &[T; N]) -> [T; N] {
        let mut out = *v;
        for (i, &s) in self.source.iter().enumerate() {
            out[s] = v[i];
        }
        out
    }

    /// A matrix over the joints (rows and columns) in the other order → in
    /// the robot's.
    pub fn matrix_to_robot<T: Copy>(&self, m: &[[T; N]; N]) -> [[T; N]; N] {
        std::array::from_fn(|r| std::array::from_fn(|c| m[self.source[r]][self.source[c]]))
    }

    /// A matrix over the joints in the robot's order (`mass_matrix`,
    /// `coriolis`, the derivatives) → in the other order.
    pub fn matrix_from_robot<T: Copy>(&self, m: &[[T; N]; N]) -> [[T; N]; N] {
        let mut out = *m;
        for (r, &sr) in self.source.iter().enumerate() {
            for (c, &sc) in self.source.iter().enumerate() {
                out[sr][sc] = m[r][c];
            }
        }
        out
    }

    /// A matrix whose columns are the joints (`jacobian`, R rows) in the
    /// robot's order → its columns in the other order.
    pub fn columns_from_robot<T: Copy, const R: usize>(&self, m: &[[T; N]; R]) -> [[T; N]; R] {
        std::array::from_fn(|r| self.from_robot(&m[r]))
    }

    /// A matrix whose columns are the joints in the other order → in the
    /// robot's.
    pub fn columns_to_robot<T: Copy, const R: usize>(&self, m: &[[T; N]; R]) -> [[T; N]; R] {
        std::array::from_fn(|r| self.to_robot(&m[r]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: [&str; 4] = ["a", "b", "c", "d"];

    #[test]
    fn both_directions_invert_each_other() {
        let map = JointMap::new(&["c", "a", "d", "b"], NAMES).unwrap();
        let ours = [3.0, 1.0, 4.0, 2.0];
        assert_eq!(map.to_robot(&ours), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(map.from_robot(&map.to_robot(&ours)), ours);
        let m: [[f64; 4]; 4] =
            std::array::from_fn(|r| std::array::from_fn(|c| (10 * r + c) as f64));
        let back = map.matrix_to_robot(&map.matrix_from_robot(&m));
        assert_eq!(back, m);
        // Entry (row a, column c) of the robot's matrix is (1, 0) of ours.
        assert_eq!(map.matrix_from_robot(&m)[1][0], m[0][2]);
        let j = [[1.0, 2.0, 3.0, 4.0]; 2];
        assert_eq!(map.columns_to_robot(&map.columns_from_robot(&j)), j);
        assert!(!map.is_identity());
        assert!(JointMap::new(&NAMES, NAMES).unwrap().is_identity());
    }

    #[test]
    fn bad_lists_are_refused_with_the_entry() {
        let e = |names: &[&str]| JointMap::new(names, NAMES).unwrap_err().to_string();
        assert_eq!(
            e(&["a", "b", "c"]),
            "joint_names has 3 names, but the robot has 4 DoFs: name each once"
        );
        assert_eq!(
            e(&["a", "b", "c", "d", "a"]),
            "joint_names[4]: \"a\" is already joint_names[0]"
        );
        assert_eq!(
            e(&["a", "b", "x\ny", "d"]),
            "joint_names[2]: no joint named \"x\\ny\" in the robot"
        );
    }
}
