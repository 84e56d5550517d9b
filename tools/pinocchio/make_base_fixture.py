#!/usr/bin/env python3
"""Make a Pinocchio fixture (JSON) for a robot on a floating, planar or fixed base.

    python3 tools/pinocchio/make_base_fixture.py --urdf PATH --base floating|planar|fixed \
        [--base-from option|urdf] [--frame LINK ...] [--lock JOINT=VALUE ...] \
        [--add-base-joint XYZ RPY] [--fix-inertia] [--samples 10] [--derivative-samples 4] \
        [--seed N] [--name NAME] [--note TEXT] -o OUT.json [--urdf-out COPY.urdf]

PATH may be a file or ``erd:robots/...`` (a file of the installed example-robot-data).
The layout is described in tests/fixtures/pinocchio/base/README.md. In short:

* ``--base-from option``: the URDF has no base joint; Pinocchio builds it with
  ``root_joint = JointModelFreeFlyer()`` / ``JointModelPlanar()`` (identity placement) and
  kinodyn with ``Model::with_base``.
* ``--base-from urdf``: the URDF text itself has the ``floating`` / ``planar`` joint from a
  world link (``--add-base-joint "x y z" "r p y"`` inserts one with that origin).

q and v use kinodyn's layout (docs/conventions.md): floating q = [x, y, z, qx, qy, qz, qw,
joints], planar q = [x, y, theta, joints] (Pinocchio stores cos, sin: ``q_pinocchio``),
joints in ``joint_names`` order (Pinocchio's). Every sample is cross-checked (rnea against
H vdot + C v + g, aba against vdot, C v against nle - g, Hdot = C + C^T, frame velocities
and accelerations and the gravity against finite differences along pin.integrate, the
centroidal map against computeCentroidalMomentum and the centre-of-mass velocity,
integrate/difference round trips); the first ``--derivative-samples`` samples also carry
Pinocchio's dynamics derivatives (computeRNEADerivatives, computeGeneralizedGravityDerivatives,
computeABADerivatives; tangent space along pin.integrate), checked against central differences
and against -Minv dtau at vdot = aba; the script exits non-zero and writes nothing when a
check is out of tolerance.
"""

import argparse
import collections
import importlib.metadata
import json
import math
import os
import re
import secrets
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_fixture  # noqa: E402  (resolve_urdf, lock_urdf, parse_lock)

LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
GRAVITY = [0.0, 0.0, -9.81]
TOL_EXACT = 1e-9
TOL_FD = 1e-5
FD_STEP = 1e-5

CONVENTIONS = {
    "q": "kinodyn layout: floating [x, y, z, qx, qy, qz, qw, joints...] (unit quaternion world<-base after the placement), planar [x, y, theta, joints...], fixed [joints...]; joints in joint_names order, one angle/displacement each",
    "q_pinocchio": "the same configuration as Pinocchio stores it (planar: x, y, cos theta, sin theta)",
    "v": "floating [vx, vy, vz, wx, wy, wz, joint rates] (linear velocity of the base origin and angular velocity, both in the base frame: Pinocchio's free flyer), planar [vx, vy, wz, ...] (base frame), fixed [joint rates]",
    "vdot": "d v / dt in the layout of v",
    "frames[k].pos, .rot": "pose world <- frame frame_names[k] (rot row-major)",
    "frames[k].jacobian": "6 x nv row-major, pin.getFrameJacobian LOCAL_WORLD_ALIGNED: linear velocity of the frame origin, angular velocity, world axes",
    "frames[k].jdot_qd": "classical acceleration [p_ddot; omega_dot] of the frame at vdot = 0, world axes: pin.getFrameClassicalAcceleration(LOCAL_WORLD_ALIGNED) after forwardKinematics(q, v, 0)",
    "H": "pin.crba, upper triangle symmetrised, nv x nv row-major",
    "C": "pin.computeCoriolisMatrix(q, v), row-major",
    "g": "pin.computeGeneralizedGravity(q); base part = base wrench [force; moment] (base frame, about the base origin) holding the robot against gravity",
    "nle": "pin.nonLinearEffects(q, v) = C v + g",
    "tau": "pin.rnea(q, v, vdot)",
    "aba_vdot": "pin.aba(q, v, tau) (reproduces vdot)",
    "com": "pin.centerOfMass(q), world frame (a fixed base body is not counted, as Pinocchio's universe)",
    "centroidal_map": "pin.computeCentroidalMap(q): 6 x nv row-major, A_g v = [linear momentum; angular momentum about the com], world axes",
    "kinetic_energy": "pin.computeKineticEnergy(q, v)",
    "potential_energy": "pin.computePotentialEnergy(q) (zero for mass at the world origin)",
    "integrate": "q_next = pin.integrate(q, v * dt) in the layout of q (quaternion in the hemisphere of q's, as Pinocchio; planar theta = theta_q + omega dt exactly, Pinocchio's cos/sin mapped to the angle 2 pi k away closest to it)",
    "difference": "v = pin.difference(q0, q1): log map of q0^-1 q1 (rotation angle in [0, pi]; planar: relative angle wrapped to (-pi, pi]); joints q1 - q0",
    "dtau_dq": "only in the first generator.derivative_samples samples: pin.computeRNEADerivatives(q, v, vdot)[0], nv x nv row-major, entry (r, c) = d tau_r / d q along tangent direction c: column c = d/de rnea(integrate(q, e e_c), v, vdot) at e = 0 with v, vdot held fixed in their (base-frame) coordinates",
    "dtau_dqd": "pin.computeRNEADerivatives(q, v, vdot)[1]: d tau / d v, row-major (d tau / d vdot is H)",
    "dg_dq": "pin.computeGeneralizedGravityDerivatives(q): d g / d q (tangent space, as dtau_dq), row-major",
    "dqdd_dq": "pin.computeABADerivatives(q, v, tau)[0]: d vdot / d q of forward dynamics at the sample's tau (tangent space, as dtau_dq), row-major",
    "dqdd_dqd": "pin.computeABADerivatives(q, v, tau)[1]: d vdot / d v, row-major",
    "dqdd_dtau": "pin.computeABADerivatives(q, v, tau)[2] = Minv = H^-1, symmetrised from its upper triangle (Pinocchio 4.1 returns it full and symmetric), row-major",
}

DERIVATIVE_FIELDS = make_fixture.DERIVATIVE_FIELDS


def base_joint_model(kind):
    return {"floating": pin.JointModelFreeFlyer(), "planar": pin.JointModelPlanar()}[kind]


def add_base_joint(content, kind, xyz, rpy):
    """Insert a world link and a floating/planar joint from it to the root link."""
    root = ET.fromstring(content)
    links = [link.get("name") for link in root.findall("link")]
    children = {j.find("child").get("link") for j in root.findall("joint")}
    roots = [l for l in links if l not in children]
    assert len(roots) == 1, roots
    axis = '<axis xyz="0 0 1"/>' if kind == "planar" else ""
    block = ('<link name="world"/>\n  <joint name="base_%s" type="%s">\n    <parent link="world"/>\n'
             '    <child link="%s"/>\n    <origin xyz="%s" rpy="%s"/>%s\n  </joint>\n  '
             % (kind, kind, roots[0], xyz, rpy, axis))
    i = re.search(r"<link\b", re.sub(r"<!--.*?-->", lambda m: " " * len(m.group(0)), content,
                                     flags=re.S)).start()
    return content[:i] + block + content[i:]


def base_nq(kind):
    return {"floating": 7, "planar": 3, "fixed": 0}[kind]


def base_nv(kind):
    return {"floating": 6, "planar": 3, "fixed": 0}[kind]


class Layout:
    """Maps kinodyn's q (one angle per joint, planar theta) to Pinocchio's and back."""

    def __init__(self, model, kind):
        self.model, self.kind = model, kind
        first = 2 if kind != "fixed" else 1
        self.joint_ids = list(range(first, model.njoints))
        if kind != "fixed":
            root = model.joints[1]
            expect = {"floating": "JointModelFreeFlyer", "planar": "JointModelPlanar"}[kind]
            if root.shortname() != expect:
                raise SystemExit("error: the root joint is %s, not %s" % (root.shortname(), expect))
        for i in self.joint_ids:
            j = model.joints[i]
            if j.nv != 1:
                raise SystemExit("error: joint %s has nv = %d" % (model.names[i], j.nv))
        self.joint_names = [model.names[i] for i in self.joint_ids]
        self.nq = base_nq(kind) + len(self.joint_ids)
        self.nv = model.nv
        assert self.nv == base_nv(kind) + len(self.joint_ids)

    def to_pin(self, q):
        model = self.model
        qp = np.zeros(model.nq)
        nb = base_nq(self.kind)
        if self.kind == "floating":
            qp[:7] = q[:7]
        elif self.kind == "planar":
            qp[:4] = [q[0], q[1], math.cos(q[2]), math.sin(q[2])]
        for k, i in enumerate(self.joint_ids):
            j = model.joints[i]
            if j.nq == 2:
                qp[j.idx_q], qp[j.idx_q + 1] = math.cos(q[nb + k]), math.sin(q[nb + k])
            else:
                qp[j.idx_q] = q[nb + k]
        return qp

    def from_pin(self, qp, near=None):
        """kinodyn's q; angles stored as (cos, sin) are taken 2 pi k from `near`'s."""
        model = self.model
        q = np.zeros(self.nq)
        nb = base_nq(self.kind)

        def angle(c, s, k):
            a = math.atan2(s, c)
            if near is not None:
                a += 2 * math.pi * round((near[k] - a) / (2 * math.pi))
            return a

        if self.kind == "floating":
            q[:7] = qp[:7]
        elif self.kind == "planar":
            q[:3] = [qp[0], qp[1], angle(qp[2], qp[3], 2)]
        for k, i in enumerate(self.joint_ids):
            j = model.joints[i]
            if j.nq == 2:
                q[nb + k] = angle(qp[j.idx_q], qp[j.idx_q + 1], nb + k)
            else:
                q[nb + k] = qp[j.idx_q]
        return q

    def random(self, rng):
        model = self.model
        q = np.zeros(self.nq)
        if self.kind == "floating":
            q[:3] = rng.uniform(-1.0, 1.0, 3)
            quat = rng.normal(size=4)
            q[3:7] = quat / np.linalg.norm(quat)
        elif self.kind == "planar":
            q[:2] = rng.uniform(-1.0, 1.0, 2)
            q[2] = rng.uniform(-math.pi, math.pi)
        nb = base_nq(self.kind)
        for k, i in enumerate(self.joint_ids):
            j = model.joints[i]
            lo = model.lowerPositionLimit[j.idx_q]
            hi = model.upperPositionLimit[j.idx_q]
            if j.nq == 2 or not (np.isfinite(lo) and np.isfinite(hi)) or lo >= hi:
                lo, hi = -math.pi, math.pi
            q[nb + k] = rng.uniform(lo, hi)
        return q


def amax(x):
    return float(np.max(np.abs(np.asarray(x)))) if np.size(x) else 0.0


class Checks:
    def __init__(self):
        self.err = collections.OrderedDict()
        self.failures = []

    def add(self, name, err, scale, tol):
        self.err[name] = max(self.err.get(name, 0.0), err)
        if err > tol * max(1.0, scale):
            self.failures.append("%s: %.3e > %.1e * max(1, %.3e)" % (name, err, tol, scale))


def log3(R):
    return pin.log3(R)


def frame_quantities(model, data, fids, qp, v):
    out = []
    pin.forwardKinematics(model, data, qp, v, np.zeros(model.nv))
    pin.updateFramePlacements(model, data)
    pin.computeJointJacobians(model, data, qp)
    for fid in fids:
        f = collections.OrderedDict()
        f["pos"] = data.oMf[fid].translation.copy()
        f["rot"] = data.oMf[fid].rotation.copy()
        f["jacobian"] = pin.getFrameJacobian(model, data, fid, LWA).copy()
        out.append(f)
    # classical accelerations after forwardKinematics(q, v, 0)
    pin.forwardKinematics(model, data, qp, v, np.zeros(model.nv))
    for f, fid in zip(out, fids):
        f["jdot_qd"] = pin.getFrameClassicalAcceleration(model, data, fid, LWA).vector.copy()
    return out


def sample_quantities(model, data, fids, qp, v, vdot):
    out = collections.OrderedDict()
    out["frames"] = frame_quantities(model, data, fids, qp, v)
    M = pin.crba(model, data, qp).copy()
    out["H"] = np.triu(M) + np.triu(M, 1).T
    out["C"] = pin.computeCoriolisMatrix(model, data, qp, v).copy()
    out["g"] = pin.computeGeneralizedGravity(model, data, qp).copy()
    out["nle"] = pin.nonLinearEffects(model, data, qp, v).copy()
    out["tau"] = pin.rnea(model, data, qp, v, vdot).copy()
    out["aba_vdot"] = pin.aba(model, data, qp, v, out["tau"]).copy()
    out["com"] = pin.centerOfMass(model, data, qp).copy()
    out["centroidal_map"] = pin.computeCentroidalMap(model, data, qp).copy()
    out["kinetic_energy"] = float(pin.computeKineticEnergy(model, data, qp, v))
    out["potential_energy"] = float(pin.computePotentialEnergy(model, data, qp))
    return out


def checks(ck, model, data, fids, qp, v, vdot, out):
    H, C, g = out["H"], out["C"], out["g"]
    scale = amax(out["tau"])
    ck.add("rnea_vs_H_vdot_plus_C_v_plus_g", amax(out["tau"] - (H @ vdot + C @ v + g)), scale, TOL_EXACT)
    ck.add("aba_vs_vdot", amax(out["aba_vdot"] - vdot), amax(vdot), TOL_EXACT)
    ck.add("C_v_vs_nle_minus_g", amax(C @ v - (out["nle"] - g)), amax(out["nle"]), TOL_EXACT)
    ck.add("kinetic_energy_vs_half_vHv", abs(out["kinetic_energy"] - 0.5 * v @ H @ v),
           abs(out["kinetic_energy"]), TOL_EXACT)
    h = pin.computeCentroidalMomentum(model, data, qp, v).vector
    ck.add("centroidal_map_v_vs_centroidal_momentum", amax(out["centroidal_map"] @ v - h), amax(h), TOL_EXACT)
    e = FD_STEP
    qpp, qpm = pin.integrate(model, qp, v * e), pin.integrate(model, qp, -v * e)
    # Hdot = C + C^T (along the motion with velocity v)
    Hp = make_fixture.mass_matrix(model, data, qpp)
    Hm = make_fixture.mass_matrix(model, data, qpm)
    ck.add("Hdot_fd_vs_C_plus_CT", amax((Hp - Hm) / (2 * e) - (C + C.T)), amax(C), TOL_FD)
    # total mass * com velocity = linear momentum
    mass = sum(model.inertias[i].mass for i in range(1, model.njoints))
    cp = pin.centerOfMass(model, data, qpp).copy()
    cm = pin.centerOfMass(model, data, qpm).copy()
    ck.add("centroidal_linear_vs_mass_com_velocity_fd", amax(mass * (cp - cm) / (2 * e) - h[:3]),
           amax(h[:3]), TOL_FD)
    # frame velocity and classical acceleration along the motion
    fp = frame_quantities(model, data, fids, qpp, v)
    fm = frame_quantities(model, data, fids, qpm, v)
    for f, a, b in zip(out["frames"], fp, fm):
        Jv = f["jacobian"] @ v
        lin = (a["pos"] - b["pos"]) / (2 * e)
        ang = log3(a["rot"] @ b["rot"].T) / (2 * e)
        ck.add("jacobian_v_vs_fd", amax(np.concatenate([lin, ang]) - Jv), amax(Jv), TOL_FD)
        acc = (a["jacobian"] @ v - b["jacobian"] @ v) / (2 * e)
        ck.add("jdot_qd_vs_fd_of_J_v", amax(acc - f["jdot_qd"]), amax(f["jdot_qd"]), TOL_FD)
    # g = dU/dq along each tangent direction
    grad = np.zeros(model.nv)
    for k in range(model.nv):
        d = np.zeros(model.nv)
        d[k] = e
        up = pin.computePotentialEnergy(model, data, pin.integrate(model, qp, d))
        um = pin.computePotentialEnergy(model, data, pin.integrate(model, qp, -d))
        grad[k] = (up - um) / (2 * e)
    ck.add("g_vs_fd_of_potential_energy", amax(grad - g), amax(g), TOL_FD)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--base", required=True, choices=["floating", "planar", "fixed"])
    ap.add_argument("--base-from", default="option", choices=["option", "urdf"])
    ap.add_argument("--add-base-joint", nargs=2, metavar=("XYZ", "RPY"),
                    help="with --base-from urdf: insert a world link and the base joint")
    ap.add_argument("--frame", action="append", required=True, help="link whose pose, J, Jdot v are stored")
    ap.add_argument("--lock", action="append", metavar="JOINT=VALUE")
    ap.add_argument("--fix-inertia", action="store_true",
                    help="zero the products of inertia of physically invalid inertia tensors")
    ap.add_argument("--samples", type=int, default=10)
    ap.add_argument("--derivative-samples", type=int, default=4,
                    help="the first N samples also carry the dynamics derivatives")
    ap.add_argument("--steps", type=int, default=8, help="integrate and difference samples")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--name", required=True)
    ap.add_argument("--note", default="")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--urdf-out", help="also write the URDF text the fixture was made from")
    args = ap.parse_args(argv)
    seed = args.seed if args.seed is not None else secrets.randbits(32)

    path, prov = make_fixture.resolve_urdf(args.urdf)
    with open(path, encoding="utf-8") as f:
        content = f.read()
    edits = []
    if args.fix_inertia:
        content, bad = make_fixture.fix_inertias(content)
        edits.append("products of inertia set to 0 in the invalid inertia tensors of %s"
                     % ", ".join("%s (principal moments %s, products %s)" % b for b in bad))
    locks = make_fixture.parse_lock(args.lock)
    if locks:
        content, moved = make_fixture.lock_urdf(content, locks, keep_prolog=True)
        edits.append("joints %s turned into fixed joints at %s (motion folded into <origin> for %s)"
                     % (", ".join(locks), ", ".join("%s=%r" % kv for kv in locks.items()),
                        ", ".join(moved) or "none"))
    if args.add_base_joint:
        if args.base_from != "urdf" or args.base == "fixed":
            raise SystemExit("error: --add-base-joint needs --base-from urdf and a moving base")
        content = add_base_joint(content, args.base, *args.add_base_joint)
        edits.append("a world link and joint base_%s (type %s, origin xyz %s rpy %s) added before "
                     "the first link" % (args.base, args.base, *args.add_base_joint))

    if args.base == "fixed" or args.base_from == "urdf":
        model = pin.buildModelFromXML(content)
    else:
        model = pin.buildModelFromXML(content, base_joint_model(args.base))
    model.gravity.linear = np.array(GRAVITY)
    data = model.createData()
    layout = Layout(model, args.base)
    fids = []
    for name in args.frame:
        if not model.existFrame(name, pin.FrameType.BODY):
            raise SystemExit("error: no BODY frame %r" % name)
        fids.append(model.getFrameId(name, pin.FrameType.BODY))

    rng = np.random.default_rng(seed)
    ck = Checks()
    dck = Checks()  # the derivatives' checks, appended after ck's (which keep their order)
    samples = []
    for index in range(args.samples):
        q = layout.random(rng)
        qp = layout.to_pin(q)
        assert amax(layout.from_pin(qp, q) - q) < 1e-15
        v = rng.uniform(-2.0, 2.0, model.nv)
        vdot = rng.uniform(-2.0, 2.0, model.nv)
        out = sample_quantities(model, data, fids, qp, v, vdot)
        checks(ck, model, data, fids, qp, v, vdot, out)
        s = collections.OrderedDict()
        s["q"] = q.tolist()
        s["q_pinocchio"] = qp.tolist()
        s["v"] = v.tolist()
        s["vdot"] = vdot.tolist()
        s["frames"] = [collections.OrderedDict((k, np.asarray(val).reshape(-1).tolist())
                                               for k, val in f.items()) for f in out["frames"]]
        for k in ["H", "C", "g", "nle", "tau", "aba_vdot", "com", "centroidal_map"]:
            s[k] = np.asarray(out[k]).reshape(-1).tolist()
        s["kinetic_energy"] = out["kinetic_energy"]
        s["potential_energy"] = out["potential_energy"]
        if index < args.derivative_samples:
            deriv = make_fixture.derivatives(model, data, qp, v, vdot, out["tau"])
            deriv["H"] = out["H"]
            make_fixture.derivative_checks(dck, model, data, qp, v, vdot, out["tau"], deriv, False)
            for k in DERIVATIVE_FIELDS:
                s[k] = np.asarray(deriv[k]).reshape(-1).tolist()
        samples.append(s)

    integrate, difference = [], []
    for k in range(args.steps):
        q0 = layout.random(rng)
        v = rng.uniform(-2.0, 2.0, model.nv)
        dt = [0.01, 0.3, 1.0, 1.7][k % 4]
        q1p = pin.integrate(model, layout.to_pin(q0), v * dt)
        near = q0.copy()
        if args.base == "planar":
            near[2] = q0[2] + v[2] * dt
        q1 = layout.from_pin(q1p, near)
        back = pin.difference(model, layout.to_pin(q0), q1p)
        turn = {"floating": np.linalg.norm(v[3:6]) * dt, "planar": abs(v[2]) * dt,
                "fixed": 0.0}[args.base]
        if turn < math.pi - 0.1:  # beyond pi the log map gives another (shorter) rotation
            ck.add("difference_of_integrate", amax(back - v * dt), amax(v * dt), TOL_EXACT)
        integrate.append(collections.OrderedDict(
            [("q", q0.tolist()), ("v", v.tolist()), ("dt", dt), ("q_next", q1.tolist())]))
        # difference: a random pair, and a pair close together
        qa = layout.random(rng)
        qb = layout.random(rng) if k % 2 == 0 else layout.from_pin(
            pin.integrate(model, layout.to_pin(qa), rng.uniform(-1e-3, 1e-3, model.nv)), qa)
        d = pin.difference(model, layout.to_pin(qa), layout.to_pin(qb))
        again = pin.integrate(model, layout.to_pin(qa), d)
        ck.add("integrate_of_difference", amax(pin.difference(model, again, layout.to_pin(qb))),
               1.0, TOL_EXACT)
        difference.append(collections.OrderedDict(
            [("q0", qa.tolist()), ("q1", qb.tolist()), ("v", d.tolist())]))

    ck.err.update(dck.err)
    ck.failures.extend(dck.failures)
    if ck.failures:
        print("error: cross-checks failed for %s:\n  %s" % (args.name, "\n  ".join(ck.failures)),
              file=sys.stderr)
        return 1

    urdf = collections.OrderedDict(prov)
    urdf["edits"] = edits
    urdf["content"] = content
    nb = base_nq(args.base)
    names = {"floating": ["x", "y", "z", "qx", "qy", "qz", "qw"], "planar": ["x", "y", "theta"],
             "fixed": []}[args.base]
    fixture = collections.OrderedDict()
    fixture["robot"] = args.name
    fixture["urdf"] = urdf
    fixture["base"] = args.base
    fixture["base_from"] = args.base_from
    fixture["base_placement"] = (model.jointPlacements[1].homogeneous.tolist()
                                 if args.base != "fixed" else None)
    fixture["frame_names"] = list(args.frame)
    fixture["joint_names"] = layout.joint_names
    fixture["configuration_names"] = names + layout.joint_names
    fixture["nq"] = layout.nq
    fixture["nv"] = layout.nv
    fixture["nq_pinocchio"] = model.nq
    fixture["total_mass"] = sum(model.inertias[i].mass for i in range(1, model.njoints))
    fixture["gravity"] = GRAVITY
    fixture["note"] = args.note
    fixture["conventions"] = CONVENTIONS
    fixture["generator"] = collections.OrderedDict([
        ("script", "tools/pinocchio/make_base_fixture.py"), ("pinocchio", pin.__version__),
        ("numpy", np.__version__), ("seed", seed),
        ("sampling", "floating: position U(-1, 1), quaternion normal/|normal|; planar: x, y U(-1, 1), "
         "theta U(-pi, pi); joints U(lower, upper) (U(-pi, pi) without finite limits); v, vdot "
         "U(-2, 2); numpy default_rng(seed)"),
        ("derivative_samples", min(args.derivative_samples, args.samples))])
    fixture["checks_max_abs_error"] = ck.err
    fixture["samples"] = samples
    fixture["integrate"] = integrate
    fixture["difference"] = difference
    assert nb == len(names)
    text = json.dumps(fixture, indent=1)
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(text)
    if args.urdf_out:
        with open(args.urdf_out, "w", encoding="utf-8") as f:
            f.write(content)
    print("wrote %s: %s, %s base, nq=%d nv=%d, seed=%d, %d bytes" % (
        args.output, args.name, args.base, layout.nq, layout.nv, seed, len(text)), file=sys.stderr)
    for k, val in ck.err.items():
        print("  check %-45s %.3e" % (k, val), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
