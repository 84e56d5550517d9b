//! Plain-array 3D vectors, rotations and rigid poses used to describe a model.
//!
//! The model stores numbers, not a linear-algebra library's types, so that
//! the generator and the reference each bring their own math. What is here
//! is only what building the tree needs: `rpy` → matrix, composition and the
//! parallel-axis shift when fixed links are lumped.

/// A 3-vector.
pub type Vec3 = [f64; 3];
/// A row-major 3x3 matrix: `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// The 3x3 identity.
pub const IDENTITY3: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A rigid transform `x_parent = rotation * x_child + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation parent ← child (columns are the child axes in parent coordinates).
    pub rotation: Mat3,
    /// Origin of the child frame in parent coordinates.
    pub translation: Vec3,
}

impl Default for Pose {
    fn default() -> Self {
        Pose::IDENTITY
    }
}

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose {
        rotation: IDENTITY3,
        translation: [0.0; 3],
    };

    /// The pose of a URDF `<origin xyz=".." rpy="..">`: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub fn from_xyz_rpy(xyz: Vec3, rpy: Vec3) -> Pose {
        Pose {
            rotation: rpy_to_matrix(rpy),
            translation: xyz,
        }
    }

    /// `self * other`: first `other`, then `self` (parent ← self ← other).
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            rotation: mat_mul(&self.rotation, &other.rotation),
            translation: add(self.transform_vector(other.translation), self.translation),
        }
    }

    /// Applies the rotation only.
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        mat_vec(&self.rotation, v)
    }

    /// Applies the full transform to a point.
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        add(self.transform_vector(p), self.translation)
    }
}

/// `Rz(yaw) * Ry(pitch) * Rx(roll)`, the URDF convention for `rpy`.
pub fn rpy_to_matrix([roll, pitch, yaw]: Vec3) -> Mat3 {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// `a * b`.
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// `aᵀ`.
pub fn transpose(a: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[j][i];
        }
    }
    m
}

/// `m * v`.
pub fn mat_vec(m: &Mat3, v: Vec3) -> Vec3 {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// `a + b`.
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b`.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s * a`.
pub fn scale(s: f64, a: Vec3) -> Vec3 {
    [s * a[0], s * a[1], s * a[2]]
}

/// Euclidean norm.
pub fn norm(a: Vec3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// `a + b`, entrywise.
pub fn mat_add(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = *a;
    for (row, brow) in m.iter_mut().zip(b) {
        for (x, y) in row.iter_mut().zip(brow) {
            *x += y;
        }
    }
    m
}

/// `R I Rᵀ`: a tensor given in the axes of a frame rotated by `r`, re-expressed
/// in the outer axes.
pub fn rotate_tensor(r: &Mat3, tensor: &Mat3) -> Mat3 {
    mat_mul(&mat_mul(r, tensor), &transpose(r))
}

/// The parallel-axis (Steiner) term `m (|d|² E − d dᵀ)`: add it to the
/// inertia about the centre of mass to get the inertia about a point at `-d`
/// from it.
pub fn parallel_axis(mass: f64, d: Vec3) -> Mat3 {
    let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let delta = if i == j { d2 } else { 0.0 };
            *x = mass * (delta - d[i] * d[j]);
        }
    }
    m
}

/// Eigenvalues of the symmetric part of `m`, ascending (cyclic Jacobi
/// rotations on a copy scaled to unit magnitude, so huge or tiny entries
/// neither overflow nor underflow). Non-finite input gives NaN eigenvalues.
pub fn symmetric_eigenvalues(m: &Mat3) -> [f64; 3] {
    let scale = m.iter().flatten().fold(0.0_f64, |s, x| s.max(x.abs()));
    if scale == 0.0 {
        return [0.0; 3];
    }
    if !scale.is_finite() {
        return [f64::NAN; 3];
    }
    let mut a = [[0.0; 3]; 3];
    for (i, row) in a.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = 0.5 * (m[i][j] + m[j][i]) / scale;
        }
    }
    for _sweep in 0..64 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if off < 1e-36 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // Rotation angle that zeroes a[p][q] (Golub & Van Loan, sym. Schur).
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // a <- Jᵀ a J with J the Givens rotation in the (p, q) plane.
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (row_p, row_q) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * row_p[k] - s * row_q[k];
                a[q][k] = s * row_p[k] + c * row_q[k];
            }
        }
    }
    let mut e = [a[0][0] * scale, a[1][1] * scale, a[2][2] * scale];
    e.sort_by(f64::total_cmp);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_a_rotated_diagonal() {
        let r = rpy_to_matrix([0.3, -1.1, 2.0]);
        let d = [[3.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]];
        let e = symmetric_eigenvalues(&rotate_tensor(&r, &d));
        for (x, y) in e.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - y).abs() < 1e-14, "{e:?}");
        }
        let e = symmetric_eigenvalues(&[[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 0.0]]);
        for (x, y) in e.iter().zip([-1.0, 0.0, 3.0]) {
            assert!((x - y).abs() < 1e-14, "{e:?}");
        }
        assert_eq!(symmetric_eigenvalues(&[[0.0; 3]; 3]), [0.0; 3]);
        let huge = [[1e300, 1e300, 0.0], [1e300, 1e300, 0.0], [0.0, 0.0, 1e300]];
        assert!(symmetric_eigenvalues(&huge).iter().all(|x| x.is_finite()));
    }

    #[test]
    fn parallel_axis_of_a_point_on_x() {
        let p = parallel_axis(2.0, [3.0, 0.0, 0.0]);
        assert_eq!(p, [[0.0, 0.0, 0.0], [0.0, 18.0, 0.0], [0.0, 0.0, 18.0]]);
    }
}
