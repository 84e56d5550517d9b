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
    poses_from(g, canon, jv, needed, None)
}

/// [`body_poses`] relative to body `base` (`None`: the world): poses in
/// `base`'s frame of the flagged descendants of `base` and of their
/// ancestors below it.
fn poses_from(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    needed: &[bool],
    base: Option<usize>,
) -> Vec<Option<(M3, V3)>> {
    let n = canon.bodies.len();
    let parent = |i: usize| canon.bodies[i].parent.filter(|&p| Some(p) != base);
    let mut wanted = needed.to_vec();
    for i in (0..n).rev() {
        if let (true, Some(p)) = (wanted[i], parent(i)) {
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
        let Some((rp, pp)) = parent(i).and_then(|p| poses[p]) else {
            if rotational {
                runs[i] = Some((g.m_const_unit(body.rotation), jv.pos[i]));
            }
            poses[i] = Some((r, t));
            continue;
        };
        let parent_run = parent(i).and_then(|p| runs[p]);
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

/// [`frame_pose`] composed in two halves that evaluate side by side: the
/// world pose of body `k` on the frame's path (from `poses`) times the
/// frame's pose relative to `k` ([`poses_from`]). The halves' chains of
/// rotation products are shorter than the whole path's, and the relative
/// half multiplies the frame's constant offsets and rotations into sparse
/// joint rotations instead of dense world ones, which on robots with
/// general joint origins saves operations; the join costs a 3×3 product.
/// Callers compare it with [`frame_pose`] at every `k` of
/// [`split_candidates`].
pub fn frame_pose_split(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    frame: &FramePlacement,
    poses: &[Option<(M3, V3)>],
    k: usize,
) -> (M3, V3) {
    let (Some(body), Some((rk, pk))) = (frame.body, poses[k]) else {
        return frame_pose(g, frame, poses);
    };
    let mut needed = vec![false; canon.bodies.len()];
    needed[body] = true;
    let tail = poses_from(g, canon, jv, &needed, Some(k));
    let (rt, pt) = frame_pose(g, frame, &tail);
    let r = g.m_m(&rk, &rt);
    let tw = g.m_v(&rk, pt);
    (r, g.v_add(pk, tw))
}

/// The bodies [`frame_pose_split`] can split the frame's path at: those
/// strictly between the first body and the frame's, on paths of at most 16
/// bodies (longer ones would build many unused halves).
pub fn split_candidates(canon: &Canonical, frame: &FramePlacement) -> Vec<usize> {
    let on = path_to_root(canon, frame.body);
    let path: Vec<usize> = (0..canon.bodies.len()).filter(|&i| on[i]).collect();
    match path.len() {
        3..=16 => path[1..path.len() - 1].to_vec(),
        _ => Vec::new(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;
    use kinodyn_model::Model;

    /// Split at every candidate body, the frame's pose is the plain one (to
    /// rounding) at random configurations: on parallel-axis runs (UR5, the
    /// split inside a run), general joint origins (xArm7), fixed joints and
    /// prismatic joints.
    #[test]
    fn split_poses_are_the_plain_pose() {
        let root = env!("CARGO_MANIFEST_DIR");
        let robots = [
            ("robots/ur5.urdf", "tool0"),
            ("robots/panda.urdf", "panda_hand_tcp"),
            ("robots/extra/xarm7.urdf", "link_eef"),
            (
                "robots/extra/tiago_pro.urdf",
                "gripper_left_fingertip_left_link",
            ),
            ("tests/corpus/good/prismatic-axes.urdf", "plain"),
        ];
        let mut rng = 0x9e37_79b9_7f4a_7c15_u64;
        for (file, ee) in robots {
            let model = Model::from_urdf_file(format!("{root}/../{file}")).expect("robot");
            let canon = Canonical::new(&model);
            let placement = canon.frame(&model, model.frame_index(ee).expect("ee"));
            let mut g = Graph::new();
            let q: Vec<Id> = (0..canon.dof as u16).map(|i| g.var(Var::Q(i))).collect();
            let jv = JointValues::new(&mut g, &canon, &q, &q, &q);
            let on = path_to_root(&canon, placement.body);
            let poses = body_poses(&mut g, &canon, &jv, &on);
            let flat = |(r, p): (M3, V3)| -> Vec<Id> { r.concat().into_iter().chain(p).collect() };
            let plain = flat(frame_pose(&mut g, &placement, &poses));
            let candidates = split_candidates(&canon, &placement);
            assert!(candidates.len() >= 2, "{file}: {candidates:?}");
            let mut different = 0;
            for k in candidates {
                let split = flat(frame_pose_split(&mut g, &canon, &jv, &placement, &poses, k));
                different += usize::from(split != plain);
                for _ in 0..20 {
                    let values: Vec<f64> = (0..canon.dof)
                        .map(|_| {
                            rng ^= rng << 13;
                            rng ^= rng >> 7;
                            rng ^= rng << 17;
                            (rng >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
                        })
                        .collect();
                    let input = |v: Var| match v {
                        Var::Q(i) => values[i as usize],
                        _ => 0.0,
                    };
                    let (a, b) = (g.eval(&plain, &input), g.eval(&split, &input));
                    for (a, b) in a.into_iter().zip(b) {
                        assert!((a - b).abs() < 1e-13, "{file} split at {k}: {a} vs {b}");
                    }
                }
            }
            assert!(
                different >= 1,
                "{file}: no split differs from the plain nodes"
            );
        }
    }
}
