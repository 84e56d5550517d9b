#!/usr/bin/env python3
"""Generate C for one robot with CasADi through casadi_kin_dyn (Pinocchio 2.6 on SX).

    generate.py --urdf URDF --inputs INPUTS.txt -o DIR

Writes DIR/casadi_gen.c and DIR/casadi_gen.h with fourteen functions, every one in
kinodyn's joint order and in kinodyn's conventions, arrays row-major:

    fk(q) -> (ee_pos[3], ee_rot[9])          casadi_kin_dyn fk
    jacobian(q) -> J[6n]                     jacobian(LOCAL_WORLD_ALIGNED)
    fk_jacobian(q) -> (ee_pos, ee_rot, J)    both in one function (shared subexpressions)
    jdot_qd(q, qd) -> [6]                    frameAcceleration(q, qd, 0) + [w x v; 0] (LOCAL_WORLD_ALIGNED)
    mass_matrix(q) -> H[n*n]                 crba (upper triangle mirrored)
    coriolis(q, qd) -> C[n*n]                Christoffel symbols of crba by CasADi AD
                                             (casadi_kin_dyn has no Coriolis matrix)
    gravity(q) -> g[n]                       rnea(q, 0, 0), zeros folded by CasADi
    inverse_dynamics(q, qd, qdd) -> tau[n]   rnea
    nonlinear_effects(q, qd) -> [n]          rnea(q, qd, 0)
    forward_dynamics(q, qd, tau) -> qdd[n]   aba

and the derivatives, by CasADi's AD (`jacobian` of the SX expressions above,
matrices row-major, entry [row * n + col] = d out_row / d in_col):

    gravity_derivatives(q) -> dg_dq           jacobian(rnea(q, 0, 0), q)
    inverse_dynamics_derivatives(q, qd, qdd)  jacobian(rnea, q), jacobian(rnea, qd)
        -> (dtau_dq, dtau_dqd)                (one function: shared subexpressions)
    inverse_mass_matrix(q) -> Minv            jacobian(aba(q, 0, tau), tau)
                                              (casadi_kin_dyn has no computeMinverse;
                                              aba is linear in tau, so no tau is left)
    forward_dynamics_derivatives(q, qd, tau)  jacobian(aba, q), jacobian(aba, qd),
        -> (dqdd_dq, dqdd_dqd, dqdd_dtau)     jacobian(aba, tau) in one function

The joint names and the end-effector link are read from the inputs file written
by `kinodyn-peer-bench export` (first two lines). A continuous joint (Pinocchio
nq = 2) is fed (cos q, sin q) inside the generated function, so every function
takes plain joint angles, as kinodyn's do.
"""
import argparse
import json
import os
import sys

import casadi as cs
from casadi_kin_dyn import casadi_kin_dyn as ckd


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--inputs", required=True)
    ap.add_argument("-o", "--out", required=True)
    args = ap.parse_args()

    with open(args.inputs) as f:
        count, n, ee = f.readline().split()
        names = f.readline().split()
    n = int(n)
    assert len(names) == n
    with open(args.urdf) as f:
        kd = ckd.CasadiKinDyn(f.read())
    if kd.nv() != n:
        sys.exit(f"error: casadi_kin_dyn nv = {kd.nv()}, kinodyn has {n} DoFs")

    # Pinocchio's q and v indices of each kinodyn joint.
    moving = [j for j in kd.joint_names() if kd.joint_nq(j) > 0]
    moving.sort(key=kd.joint_iq)
    iv_of = {j: i for i, j in enumerate(moving)}
    iq = [kd.joint_iq(j) for j in names]
    nq = [kd.joint_nq(j) for j in names]
    iv = [iv_of[j] for j in names]

    q = cs.SX.sym("q", n)
    qd = cs.SX.sym("qd", n)
    qdd = cs.SX.sym("qdd", n)
    tau = cs.SX.sym("tau", n)

    def to_q(x):
        out = [cs.SX(0)] * kd.nq()
        for i in range(n):
            if nq[i] == 1:
                out[iq[i]] = x[i]
            elif nq[i] == 2:
                out[iq[i]] = cs.cos(x[i])
                out[iq[i] + 1] = cs.sin(x[i])
            else:
                sys.exit(f"error: joint {names[i]} has nq = {nq[i]}")
        return cs.vertcat(*out)

    def to_v(x):
        out = [cs.SX(0)] * n
        for i in range(n):
            out[iv[i]] = x[i]
        return cs.vertcat(*out)

    def from_v(x):
        return cs.vertcat(*[x[iv[i]] for i in range(n)])

    def rows(m):
        """A matrix (pinocchio v order in its columns when cols == n) row-major as a vector."""
        return cs.vertcat(*[m[r, c] for r in range(m.shape[0]) for c in range(m.shape[1])])

    def cols_to_kinodyn(m):
        return cs.horzcat(*[m[:, iv[i]] for i in range(n)])

    def square_to_kinodyn(m):
        return cs.vertcat(*[cs.horzcat(*[m[iv[i], iv[j]] for j in range(n)]) for i in range(n)])

    zero = cs.SX.zeros(n)
    Q, V = to_q(q), to_v(qd)
    lwa = ckd.CasadiKinDyn.LOCAL_WORLD_ALIGNED

    pos, rot = kd.fk(ee)(Q)
    J = cols_to_kinodyn(kd.jacobian(ee, lwa)(Q))
    # Classical acceleration at qdd = 0: the spatial frame acceleration
    # (LOCAL_WORLD_ALIGNED) plus omega x v, as Pinocchio's
    # getFrameClassicalAcceleration. (jacobianTimeVariation(q, qd) * qd of
    # casadi_kin_dyn 1.6.14 is not this quantity: it differs by up to 3.8 on UR5.)
    v_lin, v_ang = kd.frameVelocity(ee, lwa)(Q, V)
    a_lin, a_ang = kd.frameAcceleration(ee, lwa)(Q, V, zero)
    jdot_qd = cs.vertcat(a_lin + cs.cross(v_ang, v_lin), a_ang)

    B = kd.crba()(Q)
    H_pin = cs.SX.zeros(n, n)
    for a in range(n):
        for b in range(n):
            H_pin[a, b] = B[min(a, b), max(a, b)]
    H = square_to_kinodyn(H_pin)

    # C_ij = sum_k 1/2 (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) qd_k
    dH = cs.jacobian(cs.vec(H), q)  # row i + j*n (column-major vec), column k
    C = cs.SX.zeros(n, n)
    for i in range(n):
        for j in range(n):
            acc = 0
            for k in range(n):
                acc += 0.5 * (dH[i + j * n, k] + dH[i + k * n, j] - dH[j + k * n, i]) * qd[k]
            C[i, j] = acc

    rnea = kd.rnea()
    aba = kd.aba()
    g_expr = from_v(rnea(Q, zero, zero))
    tau_expr = from_v(rnea(Q, V, to_v(qdd)))
    qdd_expr = from_v(aba(Q, V, to_v(tau)))
    minv = cs.jacobian(from_v(aba(Q, zero, to_v(tau))), tau)
    if cs.depends_on(minv, tau):
        sys.exit("error: jacobian(aba(q, 0, tau), tau) still depends on tau")
    functions = [
        cs.Function("fk", [q], [pos, rows(rot)], ["q"], ["ee_pos", "ee_rot"]),
        cs.Function("jacobian", [q], [rows(J)], ["q"], ["J"]),
        cs.Function("fk_jacobian", [q], [pos, rows(rot), rows(J)], ["q"], ["ee_pos", "ee_rot", "J"]),
        cs.Function("jdot_qd", [q, qd], [jdot_qd], ["q", "qd"], ["jdot_qd"]),
        cs.Function("mass_matrix", [q], [rows(H)], ["q"], ["H"]),
        cs.Function("coriolis", [q, qd], [rows(C)], ["q", "qd"], ["C"]),
        cs.Function("gravity", [q], [from_v(rnea(Q, zero, zero))], ["q"], ["g"]),
        cs.Function("inverse_dynamics", [q, qd, qdd], [from_v(rnea(Q, V, to_v(qdd)))],
                    ["q", "qd", "qdd"], ["tau"]),
        cs.Function("nonlinear_effects", [q, qd], [from_v(rnea(Q, V, zero))], ["q", "qd"], ["nle"]),
        cs.Function("forward_dynamics", [q, qd, tau], [from_v(aba(Q, V, to_v(tau)))],
                    ["q", "qd", "tau"], ["qdd"]),
        cs.Function("gravity_derivatives", [q], [rows(cs.jacobian(g_expr, q))], ["q"], ["dg_dq"]),
        cs.Function("inverse_dynamics_derivatives", [q, qd, qdd],
                    [rows(cs.jacobian(tau_expr, q)), rows(cs.jacobian(tau_expr, qd))],
                    ["q", "qd", "qdd"], ["dtau_dq", "dtau_dqd"]),
        cs.Function("inverse_mass_matrix", [q], [rows(minv)], ["q"], ["Minv"]),
        cs.Function("forward_dynamics_derivatives", [q, qd, tau],
                    [rows(cs.jacobian(qdd_expr, x)) for x in (q, qd, tau)],
                    ["q", "qd", "tau"], ["dqdd_dq", "dqdd_dqd", "dqdd_dtau"]),
    ]
    # Dense outputs: structural zeros (e.g. a Jacobian entry) are written too,
    # as the other engines return full arrays.
    functions = [
        cs.Function(f.name(), f.sx_in(), [cs.densify(x) for x in f.call(f.sx_in())],
                    f.name_in(), f.name_out())
        for f in functions
    ]
    os.makedirs(args.out, exist_ok=True)
    cwd = os.getcwd()
    os.chdir(args.out)
    try:
        cg = cs.CodeGenerator("casadi_gen.c", {"with_header": True})
        for f in functions:
            cg.add(f)
        cg.generate()
    finally:
        os.chdir(cwd)
    stats = {f.name(): {"instructions": f.n_instructions(), "nodes": f.n_nodes()} for f in functions}
    with open(os.path.join(args.out, "casadi_stats.json"), "w") as f:
        json.dump(stats, f, indent=1)
    print(f"wrote {args.out}/casadi_gen.c (casadi {cs.__version__}): "
          + ", ".join(f"{k} {v['instructions']} instr" for k, v in stats.items()))


if __name__ == "__main__":
    main()
