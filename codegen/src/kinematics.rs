//! Symbolic kinematics on the graph: joint transforms, forward kinematics,
//! the frame Jacobian and the drift `J̇q̇`, all in root (world) coordinates.
//!
//! World-frame recursions over the canonical bodies of [`crate::canonical`]:
//! `R₀ᵢ = R₀ₚ·Pᵢ·Rz(θᵢ)`, `p₀ᵢ = p₀ₚ + R₀ₚ·tᵢ`. Joint `i`'s world axis is
//! the third column of `R₀ₚ·Pᵢ`.

use crate::algebra::Algebra;
use crate::canonical::{Body, Canonical, FramePlacement};
use crate::expr::{Graph, Id};
use crate::vec3::{self, M3, Transform, V3};
use kinodyn_model::JointKind;

/// The symbolic joint values of every body: `θᵢ = mᵢ·q[dofᵢ] + oᵢ` and its
/// derivatives, with `sin θᵢ`, `cos θᵢ` for rotational joints.
#[derive(Clone, Debug)]
pub struct JointValues {
    /// Joint positions, per body.
    pub pos: Vec<Id>,
    /// Joint velocities, per body.
    pub vel: Vec<Id>,
    /// Joint accelerations, per body.
    pub acc: Vec<Id>,
}

impl JointValues {
    /// Joint values from per-DoF inputs.
    pub fn new(g: &mut Graph, canon: &Canonical, q: &[Id], qd: &[Id], qdd: &[Id]) -> JointValues {
        let map = |g: &mut Graph, b: &Body, x: &[Id], offset: f64| {
            g.linear(offset, &[(x[b.dof], b.multiplier)])
        };
        JointValues {
            pos: canon
                .bodies
                .iter()
                .map(|b| map(g, b, q, b.offset))
                .collect(),
            vel: canon.bodies.iter().map(|b| map(g, b, qd, 0.0)).collect(),
            acc: canon.bodies.iter().map(|b| map(g, b, qdd, 0.0)).collect(),
        }
    }
}

/// Rotation parent ← body and body origin in the parent frame at joint value
/// `theta` (generic over the algebra).
pub fn local_transform<A: Algebra>(g: &mut A, body: &Body, theta: A::S) -> Transform<A::S> {
    let p = vec3::m_const_unit(g, body.rotation);
    let t = vec3::v_const(g, body.translation);
    match body.kind {
        JointKind::Revolute | JointKind::Continuous => {
            let rz = vec3::rot_z(g, theta);
            (vec3::m_m(g, &p, &rz), t)
        }
        JointKind::Prismatic => {
            let axis = vec3::column(&p, 2);
            let shift = vec3::v_mul(g, theta, axis);
            (p, vec3::v_add(g, t, shift))
        }
    }
}

/// World poses of the bodies (rotation world ← body, origin), for the bodies
/// flagged in `needed` and their ancestors; the others are `None`.
pub fn body_poses(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    needed: &[bool],
) -> Vec<Option<(M3, V3)>> {
    let n = canon.bodies.len();
    let mut wanted = needed.to_vec();
    for i in (0..n).rev() {
        if let (true, Some(p)) = (wanted[i], canon.bodies[i].parent) {
            wanted[p] = true;
        }
    }
    let mut poses: Vec<Option<(M3, V3)>> = vec![None; n];
    // Runs of parallel revolute joints: the world rotation of a body in a run
    // is `B·Rz(Θ)` with `Θ` the sum of the run's angles (and constant
    // offsets), so consecutive parallel axes cost one sin/cos of an angle sum
    // instead of a matrix product (UR shoulders: c23 = cos(q2 + q3)).
    let mut runs: Vec<Option<(M3, Id)>> = vec![None; n];
    for i in 0..n {
        if !wanted[i] {
            continue;
        }
        let body = &canon.bodies[i];
        let (r, t) = local_transform(g, body, jv.pos[i]);
        let rotational = body.kind != JointKind::Prismatic;
        let Some((rp, pp)) = body.parent.and_then(|p| poses[p]) else {
            if rotational {
                runs[i] = Some((g.m_const_unit(body.rotation), jv.pos[i]));
            }
            poses[i] = Some((r, t));
            continue;
        };
        let parent_run = body.parent.and_then(|p| runs[p]);
        let rotation = match (rotational, z_rotation(&body.rotation), parent_run) {
            // The joint turns about the parent's joint axis: extend the run.
            (true, Some(phi), Some((base, angle))) => {
                let sum = g.linear(phi, &[(angle, 1.0), (jv.pos[i], 1.0)]);
                runs[i] = Some((base, sum));
                let rz = vec3::rot_z(g, sum);
                g.m_m(&base, &rz)
            }
            _ => {
                if rotational {
                    let p = g.m_const_unit(body.rotation);
                    runs[i] = Some((g.m_m(&rp, &p), jv.pos[i]));
                }
                g.m_m(&rp, &r)
            }
        };
        let tw = g.m_v(&rp, t);
        poses[i] = Some((rotation, g.v_add(pp, tw)));
    }
    poses
}

/// `φ` when `m` is (exactly) a rotation about z by `φ`.
fn z_rotation(m: &[[f64; 3]; 3]) -> Option<f64> {
    let about_z =
        m[2][2] == 1.0 && m[0][2] == 0.0 && m[1][2] == 0.0 && m[2][0] == 0.0 && m[2][1] == 0.0;
    about_z.then(|| m[1][0].atan2(m[0][0]))
}

/// The bodies on the path from `frame` to the root.
pub fn path_to_root(canon: &Canonical, body: Option<usize>) -> Vec<bool> {
    let mut on = vec![false; canon.bodies.len()];
    let mut b = body;
    while let Some(i) = b {
        on[i] = true;
        b = canon.bodies[i].parent;
    }
    on
}

/// World pose of a frame fixed to a body.
pub fn frame_pose(g: &mut Graph, frame: &FramePlacement, poses: &[Option<(M3, V3)>]) -> (M3, V3) {
    let r = g.m_const_unit(frame.rotation);
    let t = g.v_const(frame.translation);
    match frame.body.and_then(|b| poses[b]) {
        None => (r, t),
        Some((rb, pb)) => {
            let rw = g.m_m(&rb, &r);
            let tw = g.m_v(&rb, t);
            (rw, g.v_add(pb, tw))
        }
    }
}

/// World axis of joint `i` (third column of `R₀ₚ·Pᵢ`).
fn joint_axis(g: &mut Graph, canon: &Canonical, poses: &[Option<(M3, V3)>], i: usize) -> V3 {
    let p = g.m_const_unit(canon.bodies[i].rotation);
    let local = Graph::column(&p, 2);
    match canon.bodies[i].parent.and_then(|b| poses[b]) {
        None => local,
        Some((rp, _)) => g.m_v(&rp, local),
    }
}

/// Geometric Jacobian of a frame: one 6-vector column per DoF, rows linear
/// velocity of the frame origin then angular velocity, in world coordinates.
pub fn jacobian(
    g: &mut Graph,
    canon: &Canonical,
    poses: &[Option<(M3, V3)>],
    frame_origin: V3,
    frame_body: Option<usize>,
) -> Vec<[Id; 6]> {
    let zero = g.constant(0.0);
    let mut columns = vec![[zero; 6]; canon.dof];
    let mut b = frame_body;
    while let Some(i) = b {
        let body = &canon.bodies[i];
        let axis = joint_axis(g, canon, poses, i);
        let column: [Id; 6] = match body.kind {
            JointKind::Prismatic => [axis[0], axis[1], axis[2], zero, zero, zero],
            _ => {
                let (_, origin) = poses[i].expect("pose of an ancestor of the frame");
                let r = g.v_sub(frame_origin, origin);
                let v = g.cross(axis, r);
                [v[0], v[1], v[2], axis[0], axis[1], axis[2]]
            }
        };
        let target = &mut columns[body.dof];
        let m = body.multiplier;
        for k in 0..6 {
            target[k] = g.linear(0.0, &[(target[k], 1.0), (column[k], m)]);
        }
        b = body.parent;
    }
    columns
}

/// Classical acceleration `[p̈; ω̇]` of a frame at `q̈ = 0`, i.e. `J̇q̇`, in
/// world coordinates, by the world-frame velocity/acceleration recursion.
pub fn jdot_qd(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    poses: &[Option<(M3, V3)>],
    frame_origin: V3,
    frame_body: Option<usize>,
) -> [Id; 6] {
    let zero = g.v_zero();
    jdot_qd_from(
        g,
        canon,
        jv,
        poses,
        frame_origin,
        frame_body,
        (zero, zero, zero),
    )
}

/// [`jdot_qd`] with the root moving: `root = (ω, α, a)` of the root origin
/// in the coordinates of `poses` (a moving base's frame, see
/// [`crate::root`]); the fixed base is at rest.
pub fn jdot_qd_from(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    poses: &[Option<(M3, V3)>],
    frame_origin: V3,
    frame_body: Option<usize>,
    root: (V3, V3, V3),
) -> [Id; 6] {
    let on = path_to_root(canon, frame_body);
    let n = canon.bodies.len();
    // (ω, α, a) of each body origin on the path, world coordinates.
    let mut state: Vec<Option<(V3, V3, V3)>> = vec![None; n];
    for i in 0..n {
        if !on[i] {
            continue;
        }
        let body = &canon.bodies[i];
        let axis = joint_axis(g, canon, poses, i);
        let (_, origin) = poses[i].expect("pose on the path");
        let zero = g.v_zero();
        let (w_p, al_p, a_p, o_p) = match body.parent {
            None => (root.0, root.1, root.2, zero),
            Some(p) => {
                let (w, al, a) = state[p].expect("parent state");
                let (_, o) = poses[p].expect("parent pose");
                (w, al, a, o)
            }
        };
        let r = g.v_sub(origin, o_p);
        let a = point_acceleration(g, a_p, al_p, w_p, r);
        let rate = g.v_mul(jv.vel[i], axis);
        state[i] = Some(match body.kind {
            JointKind::Prismatic => {
                let cor = g.cross(w_p, rate);
                let cor2 = g.v_scale(2.0, cor);
                (w_p, al_p, g.v_add(a, cor2))
            }
            _ => {
                let w = g.v_add(w_p, rate);
                let extra = g.cross(w_p, rate);
                (w, g.v_add(al_p, extra), a)
            }
        });
    }
    let (a, al) = match frame_body.and_then(|b| state[b].map(|s| (b, s))) {
        None => {
            let (w, al, a) = root;
            (point_acceleration(g, a, al, w, frame_origin), al)
        }
        Some((b, (w, al, a))) => {
            let (_, o) = poses[b].expect("frame body pose");
            let r = g.v_sub(frame_origin, o);
            (point_acceleration(g, a, al, w, r), al)
        }
    };
    [a[0], a[1], a[2], al[0], al[1], al[2]]
}

/// Acceleration of a point at offset `r` on a body: `a + α × r + ω × (ω × r)`.
fn point_acceleration<A: Algebra>(
    g: &mut A,
    a: V3<A::S>,
    alpha: V3<A::S>,
    omega: V3<A::S>,
    r: V3<A::S>,
) -> V3<A::S> {
    let t1 = vec3::cross(g, alpha, r);
    let wr = vec3::cross(g, omega, r);
    let t2 = vec3::cross(g, omega, wr);
    let s = vec3::v_add(g, a, t1);
    vec3::v_add(g, s, t2)
}
