#!/usr/bin/env python3
"""Make a Pinocchio reference fixture (JSON) for one robot / end-effector frame.

    python3 tools/pinocchio/make_fixture.py --urdf PATH --ee FRAME \
        [--lock JOINT=VALUE ...] [--mimic] [--samples 20] [--seed N] [--name NAME] \
        [--note TEXT] -o OUT.json

PATH may be a file, or ``erd:robots/...`` for a file inside the installed
example-robot-data package. The output has exactly the layout of the fixtures in
tests/fixtures/pinocchio/ (see README.md next to this script). Every sample is
cross-checked (rnea vs H qdd + C qd + g, aba vs qdd, Jacobian and Jdot qd vs finite
differences, C vs Christoffel symbols of a finite-differenced H, Hdot - 2C skew, an
independent numpy Newton-Euler re-derivation from the URDF text, and, where used,
locked URDF vs buildReducedModel and mimic model vs projected full model); the
script exits non-zero and writes nothing when any check is out of tolerance.
"""

import argparse
import collections
import importlib.metadata
import json
import math
import os
import secrets
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_ne  # noqa: E402

LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
GRAVITY = [0.0, 0.0, -9.81]

CONVENTIONS = {
    "q": "joint angles (rad) / displacements (m), one per DoF, in joint_names order; for continuous joints q_pinocchio holds (cos q, sin q)",
    "ee_pos": "position of ee_frame origin in the world (URDF root link) frame",
    "ee_rot": "rotation world_R_ee, row-major 3x3 (columns = ee axes in world coords)",
    "jacobian": "6 x nv row-major, pinocchio LOCAL_WORLD_ALIGNED: rows 0-2 = linear velocity of the ee_frame origin in world coordinates, rows 3-5 = angular velocity in world coordinates",
    "jdot_qd": "d/dt(J) qd for the jacobian above = classical acceleration [p_ddot; omega_dot] of the ee frame at qdd = 0 (pin.getFrameClassicalAcceleration, LOCAL_WORLD_ALIGNED)",
    "H": "joint-space mass matrix from crba (upper triangle symmetrised), row-major nv x nv",
    "C": "pin.computeCoriolisMatrix(q, qd), row-major; C qd = nonLinearEffects - g; matches the Christoffel-symbol C (see checks)",
    "g": "pin.computeGeneralizedGravity(q) with the gravity vector above",
    "tau": "pin.rnea(q, qd, qdd) = H qdd + C qd + g (no damping/friction/armature)",
    "aba_qdd": "pin.aba(q, qd, tau) (should reproduce qdd)",
    "dtau_dq": "pin.computeRNEADerivatives(q, qd, qdd)[0]: d tau / d q, row-major nv x nv, entry (r, c) = d tau_r / d q_c (tangent space: the angle for continuous joints)",
    "dtau_dqd": "pin.computeRNEADerivatives(q, qd, qdd)[1]: d tau / d qd, row-major (d tau / d qdd is H)",
    "dg_dq": "pin.computeGeneralizedGravityDerivatives(q): d g / d q, row-major",
    "dqdd_dq": "pin.computeABADerivatives(q, qd, tau)[0]: d qdd / d q of forward dynamics at the sample's tau, row-major",
    "dqdd_dqd": "pin.computeABADerivatives(q, qd, tau)[1]: d qdd / d qd, row-major",
    "dqdd_dtau": "pin.computeABADerivatives(q, qd, tau)[2] = Minv = H^-1 (Pinocchio fills the upper triangle; symmetrised from it), row-major",
    "regressor": "pin.computeJointTorqueRegressor(q, qd, qdd) (gravity included): row-major nv x 10*len(regressor_joints), rows in joint_names order, column block b (columns 10b .. 10b+9) = the parameters of the body of joint regressor_joints[b], in the layout of dynamic_parameters; regressor @ dynamic_parameters = tau (checked, and every column against pin.rnea of the model whose only inertia is that column's parameter)",
    "dynamic_parameters": "concatenated model.inertias[j].toDynamicParameters() for j = 1 .. njoints-1 (the joints of regressor_joints, Pinocchio's joint order, mimic joints included): m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz per body, c the centre of mass and I the rotational inertia about the joint frame origin, both in the joint frame (= the URDF child link frame of the joint, fixed links merged in)",
}
# Per-sample fields added after the first fixtures were made (the three original fixtures
# got them later, every earlier field unchanged): check_against_ref.py --update.
DERIVATIVE_FIELDS = ("dtau_dq", "dtau_dqd", "dg_dq", "dqdd_dq", "dqdd_dqd", "dqdd_dtau")
DERIVATIVE_CHECKS = ("rnea_derivatives_fd", "gravity_derivatives_fd", "aba_derivatives_fd",
                     "aba_derivatives_vs_minus_Minv_rnea_derivatives", "Minv_H_minus_identity")
MIMIC_DERIVATIVES_CONVENTION = (
    "Pinocchio 4.1's derivative algorithms refuse mimic joints, so: dtau_dq, dtau_dqd, dg_dq "
    "are G^T D_full G with D_full = computeRNEADerivatives / "
    "computeGeneralizedGravityDerivatives of the same URDF built with mimic=False at "
    "q_full = G q + offset, qd_full = G qd, qdd_full = G qdd (chain rule through the constant "
    "mimic map G); dqdd_dtau = inv(H) (symmetrised); dqdd_dq, dqdd_dqd = -inv(H) G^T D_full G "
    "with D_full at qdd_full = G aba_qdd (the identity computeABADerivatives satisfies, checked "
    "on every fixture without mimic joints: aba_derivatives_vs_minus_Minv_rnea_derivatives). "
    "All are checked against central differences of the mimic model's own pin.rnea, "
    "computeGeneralizedGravity and solve(H, tau - nle)"
)
# Fields added after the derivatives (check_against_ref.py --update again): per sample, per
# fixture (top level), their conventions and checks.
REGRESSOR_FIELDS = ("regressor",)
REGRESSOR_FIXTURE_FIELDS = ("regressor_joints", "dynamic_parameters")
REGRESSOR_CHECKS = ("regressor_times_dynamic_parameters_vs_rnea",
                    "regressor_columns_vs_unit_parameter_rnea",
                    "dynamic_parameters_mimic_vs_full_model")
MIMIC_REGRESSOR_CONVENTION = (
    "Pinocchio 4.1's computeJointTorqueRegressor refuses mimic joints, so this is G^T Y_full "
    "with Y_full = computeJointTorqueRegressor of the same URDF built with mimic=False at "
    "q_full = G q + offset, qd_full = G qd, qdd_full = G qdd (G the constant mimic map); the "
    "full model has the same joints in the same order (checked), so the column blocks are "
    "regressor_joints as for any fixture: rows in joint_names order, block b = the body of "
    "regressor_joints[b] (layout of dynamic_parameters, which are the mimic model's own inertias, "
    "checked against the full model's); regressor @ dynamic_parameters = tau (checked), and every "
    "column against pin.rnea of the mimic model itself with only that column's parameter"
)
ABA_MIMIC_CONVENTION = (
    "pin.aba does not support mimic joints (Pinocchio 4.1), so this is "
    "numpy.linalg.solve(H, tau - pin.nonLinearEffects(q, qd)) (should reproduce qdd)"
)
MIMIC_C_CONVENTION = (
    "G^T C_full G: pin.computeCoriolisMatrix of the same URDF built with mimic=False, at "
    "q_full = G q + offset, qd_full = G qd, projected through the mimic map G (constant); "
    "C qd = nonLinearEffects - g of the mimic model; matches the Christoffel-symbol C (see "
    "checks). Pinocchio 4.1's computeCoriolisMatrix on the mimic=True model is wrong "
    "(C qd != nonLinearEffects - g) and is not used"
)
SAMPLING = (
    "q ~ U(lower, upper) per joint (U(-pi, pi) for continuous or degenerate limits), "
    "qd, qdd ~ U(-2, 2); numpy default_rng(seed)"
)
LOCKED_NOTE = (
    'content with the locked joints ({names}) changed to type="fixed" (their '
    "<mimic>/<limit>/<axis>/<dynamics> removed){origin}; Pinocchio parses it to the same "
    "model as buildReducedModel (checked). Use this text to reproduce the samples with a "
    "URDF-only tool."
)
# joint children dropped when a joint is locked (turned into a fixed joint)
DROP_ON_LOCK = ("mimic", "limit", "axis", "dynamics", "safety_controller", "calibration")

# Tolerances: |error| <= TOL * max(1, |scale|) where scale is the size of the quantity.
TOL_EXACT = 1e-9
TOL_FD = 1e-5
FD_STEP = 1e-5  # H, J along qd
FD_STEP_JACOBIAN = 1e-6


UNRECORDED = ("numpy_newton_euler_vs_pinocchio", "_pinocchio_mimic_coriolis_vs_projection")


class CheckFailed(Exception):
    pass


# ---------------------------------------------------------------------------- URDF text


def resolve_urdf(path):
    """Return (filesystem path, provenance dict without content)."""
    prov = {"package": None, "package_version": None, "package_root": None, "path": path}
    if path.startswith("erd:"):
        rel = path[4:]
        root = "cmeel.prefix/share/example-robot-data"
        dist = importlib.metadata.distribution("example-robot-data")
        full = str(dist.locate_file(os.path.join(root, rel)))
        prov.update(package="example-robot-data", package_version=dist.version,
                    package_root=root, path=rel)
        return full, prov
    norm = os.path.abspath(path).replace(os.sep, "/")
    known = [("cmeel.prefix/share/example-robot-data", "example-robot-data"),
             ("pybullet_data", "pybullet")]
    for root, pkg in known:
        marker = "/" + root + "/"
        if marker in norm:
            rel = norm.split(marker, 1)[1]
            try:
                version = importlib.metadata.version(pkg)
            except importlib.metadata.PackageNotFoundError:
                version = None
            prov.update(package=pkg, package_version=version, package_root=root, path=rel)
            break
    return path, prov


def _floats(text, default):
    if text is None:
        return list(default)
    return [float(t) for t in text.split()]


def xml_prolog(content):
    """The text before the root element: XML declaration, comments (license headers)."""
    import re

    m = re.match(r"(?:\s+|<\?.*?\?>|<!--.*?-->)*", content, re.S)
    return content[:m.end()]


def lock_urdf(content, locks, keep_prolog=False):
    """URDF text with the locked joints turned into fixed joints.

    The joint motion at the locked value is folded into <origin> (only when the value
    is non-zero, so a joint locked at 0 keeps its origin text untouched).
    """
    root = ET.fromstring(content)
    joints = {j.get("name"): j for j in root.findall("joint")}
    moved = []
    for name, value in locks.items():
        j = joints[name]
        jtype = j.get("type")
        axis_el = j.find("axis")
        axis = np.array(_floats(axis_el.get("xyz") if axis_el is not None else None, [1, 0, 0]))
        axis = axis / np.linalg.norm(axis)
        if value != 0.0:
            o = j.find("origin")
            if o is None:
                o = ET.SubElement(j, "origin")
            xyz = np.array(_floats(o.get("xyz"), [0, 0, 0]))
            rot = numpy_ne.rpy_to_matrix(_floats(o.get("rpy"), [0, 0, 0]))
            if jtype in ("revolute", "continuous"):
                rot = rot @ numpy_ne.axis_angle(axis, value)
            elif jtype == "prismatic":
                xyz = xyz + rot @ axis * value
            rpy = pin.rpy.matrixToRpy(rot)
            o.set("rpy", " ".join(repr(float(v) + 0.0) for v in rpy))  # + 0.0: no "-0.0"
            o.set("xyz", " ".join(repr(float(v) + 0.0) for v in xyz))
            moved.append(name)
        j.set("type", "fixed")
        for tag in DROP_ON_LOCK:
            for el in j.findall(tag):
                j.remove(el)
    text = ET.tostring(root, encoding="unicode")
    if keep_prolog:
        text = xml_prolog(content) + text
    return text, moved


def invalid_inertias(content):
    """Links whose inertia tensor no rigid body can have: not positive semi-definite, or
    principal moments violating the triangle inequality (I3 <= I1 + I2)."""
    root = ET.fromstring(content)
    bad = []
    for link in root.findall("link"):
        inertial = link.find("inertial")
        el = inertial.find("inertia") if inertial is not None else None
        if el is None:
            continue
        g = lambda k: float(el.get(k, "0"))  # noqa: E731
        M = np.array([[g("ixx"), g("ixy"), g("ixz")], [g("ixy"), g("iyy"), g("iyz")],
                      [g("ixz"), g("iyz"), g("izz")]])
        ev = np.sort(np.linalg.eigvalsh(M))
        scale = max(abs(ev[2]), 1e-300)
        if ev[0] < -1e-12 * scale or ev[2] > (ev[0] + ev[1]) * (1 + 1e-12):
            bad.append((link.get("name"), ev.tolist(), {k: el.get(k) for k in ("ixy", "ixz", "iyz")}))
    return bad


def fix_inertias(content):
    """Zero the products of inertia of every invalid inertia tensor, editing only those
    attributes in the text (everything else stays byte-identical)."""
    import re

    bad = invalid_inertias(content)
    out = content
    for name, _, _ in bad:
        m = re.search(r'<link\s+name\s*=\s*"%s"' % re.escape(name), out)
        end = out.index("</link>", m.start())
        block = out[m.start():end]
        i = re.search(r"<inertia\b[^>]*>", block)
        tag = i.group(0)
        for k in ("ixy", "ixz", "iyz"):
            tag = re.sub(r'\b%s\s*=\s*"[^"]*"' % k, '%s="0"' % k, tag)
        block = block[:i.start()] + tag + block[i.end():]
        out = out[:m.start()] + block + out[end:]
    still = invalid_inertias(out)
    if still:
        raise SystemExit("error: --fix-inertia: still invalid after zeroing products of "
                         "inertia: %s" % ", ".join(b[0] for b in still))
    return out, bad


def corner_cases(content):
    root = ET.fromstring(content)
    joints = root.findall("joint")
    types = collections.Counter(j.get("type") for j in joints)

    def nonzero_rpy(el):
        o = el.find("origin")
        return o is not None and any(v != 0.0 for v in _floats(o.get("rpy"), [0, 0, 0]))

    axes_not_z, without_axis = {}, []
    for j in joints:
        if j.get("type") == "fixed":
            continue
        a = j.find("axis")
        if a is None or a.get("xyz") is None:
            without_axis.append(j.get("name"))
        elif _floats(a.get("xyz"), [1, 0, 0]) != [0.0, 0.0, 1.0]:
            axes_not_z[j.get("name")] = a.get("xyz")
    links = root.findall("link")
    return {
        "joint_types": dict(types),
        "mimic_joints": ["%s (type=%s)" % (j.get("name"), j.get("type"))
                         for j in joints if j.find("mimic") is not None],
        "axes_not_z": axes_not_z,
        "joint_origin_rpy_nonzero": [j.get("name") for j in joints if nonzero_rpy(j)],
        "inertial_origin_rpy_nonzero": [l.get("name") for l in links
                                        if l.find("inertial") is not None
                                        and nonzero_rpy(l.find("inertial"))],
        "links_without_inertial": [l.get("name") for l in links if l.find("inertial") is None],
        "mesh_references": len(root.findall(".//mesh")),
        "joints_with_dynamics_tag": [j.get("name") for j in joints if j.find("dynamics") is not None],
        "joints_without_axis": without_axis,
    }


def tree_summary(content):
    """Facts for humans (printed, not stored): branching links, massless links, root mass."""
    root = ET.fromstring(content)
    moving = collections.Counter()
    kids = collections.defaultdict(list)
    parent_of = {}
    types = {}
    for j in root.findall("joint"):
        p, c = j.find("parent").get("link"), j.find("child").get("link")
        kids[p].append(c)
        parent_of[c] = p
        types[c] = j.get("type")
    links = {l.get("name"): l for l in root.findall("link")}
    rootname = [n for n in links if n not in parent_of][0]

    def n_moving(link):
        return sum((types[c] != "fixed") + n_moving(c) for c in kids[link])

    branching = [l for l in links if sum(1 for c in kids[l] if n_moving(c) + (types[c] != "fixed") > 0) > 1]
    massless = []
    for n, l in links.items():
        inertial = l.find("inertial")
        m = inertial.find("mass") if inertial is not None else None
        if m is None or float(m.get("value")) == 0.0:
            massless.append(n)
    return {"root": rootname, "branching_links_with_dofs_below": branching,
            "massless_links": massless}


# ---------------------------------------------------------------------------- model


def build(content, mimic):
    # No geometry is loaded, so mesh filenames never matter.
    return pin.buildModelFromXML(content, mimic=mimic)


def dof_joints(model):
    """Joint ids carrying DoFs (mimic joints have nv == 0), in model (idx_v) order."""
    ids = [i for i in range(1, model.njoints) if model.joints[i].nv > 0]
    for i in ids:
        if model.joints[i].nv != 1:
            raise SystemExit("error: joint %s has nv=%d: only 1-DoF joints are supported "
                             "(fixed base)" % (model.names[i], model.joints[i].nv))
    return sorted(ids, key=lambda i: model.joints[i].idx_v)


def q_to_pin(model, ids, q):
    """Pinocchio configuration for angles/displacements q (one per DoF, idx_v order).

    pin.integrate from the neutral configuration: identity for revolute/prismatic,
    (cos q, sin q) for continuous joints (this is how the reference fixtures were made,
    bit for bit).
    """
    assert [model.joints[i].idx_v for i in ids] == list(range(model.nv))
    return pin.integrate(model, pin.neutral(model), np.asarray(q, dtype=float))


def ee_frame_id(model, name):
    if not model.existFrame(name, pin.FrameType.BODY):
        raise SystemExit("error: no link (BODY frame) named %r in the model" % name)
    return model.getFrameId(name, pin.FrameType.BODY)


def quantities(model, data, fid, qp, qd, qdd, mimic):
    """Everything stored per sample (numpy arrays), plus extras used by the checks."""
    out = {}
    pin.framesForwardKinematics(model, data, qp)
    out["ee_pos"] = data.oMf[fid].translation.copy()
    out["ee_rot"] = data.oMf[fid].rotation.copy()
    out["jacobian"] = pin.computeFrameJacobian(model, data, qp, fid, LWA).copy()
    pin.computeJointJacobians(model, data, qp)
    pin.updateFramePlacements(model, data)
    out["_jacobian_get"] = pin.getFrameJacobian(model, data, fid, LWA).copy()
    pin.forwardKinematics(model, data, qp, qd, np.zeros(model.nv))
    out["jdot_qd"] = pin.getFrameClassicalAcceleration(model, data, fid, LWA).vector.copy()
    M = pin.crba(model, data, qp).copy()
    out["H"] = np.triu(M) + np.triu(M, 1).T
    out["C"] = pin.computeCoriolisMatrix(model, data, qp, qd).copy()
    out["g"] = pin.computeGeneralizedGravity(model, data, qp).copy()
    out["tau"] = pin.rnea(model, data, qp, qd, qdd).copy()
    out["_nle"] = pin.nonLinearEffects(model, data, qp, qd).copy()
    if mimic:
        out["aba_qdd"] = np.linalg.solve(out["H"], out["tau"] - out["_nle"])
    else:
        out["aba_qdd"] = pin.aba(model, data, qp, qd, out["tau"]).copy()
    return out


def pose(model, data, fid, qp):
    pin.framesForwardKinematics(model, data, qp)
    return data.oMf[fid].translation.copy(), data.oMf[fid].rotation.copy()


def mass_matrix(model, data, qp):
    M = pin.crba(model, data, qp).copy()
    return np.triu(M) + np.triu(M, 1).T


def symmetrised_upper(m):
    return np.triu(m) + np.triu(m, 1).T


def derivatives(model, data, qp, qd, qdd, tau):
    """Pinocchio's dynamics derivatives at one sample (a model without mimic joints)."""
    out = {}
    dq, dv, _ = pin.computeRNEADerivatives(model, data, qp, qd, qdd)
    out["dtau_dq"], out["dtau_dqd"] = dq.copy(), dv.copy()
    out["dg_dq"] = pin.computeGeneralizedGravityDerivatives(model, data, qp).copy()
    ddq_dq, ddq_dv, minv = pin.computeABADerivatives(model, data, qp, qd, tau)
    out["dqdd_dq"], out["dqdd_dqd"] = ddq_dq.copy(), ddq_dv.copy()
    out["dqdd_dtau"] = symmetrised_upper(minv.copy())
    return out


def projected_derivatives(full, fdata, fids, G, offs, q, qd, qdd, qdd_fd, H):
    """The derivatives of a mimic model through the full model (see
    MIMIC_DERIVATIVES_CONVENTION): q, qd, qdd, qdd_fd in the mimic model's DoFs."""
    out = {}
    qpf = q_to_pin(full, fids, G @ q + offs)
    dq, dv, _ = pin.computeRNEADerivatives(full, fdata, qpf, G @ qd, G @ qdd)
    out["dtau_dq"], out["dtau_dqd"] = G.T @ dq @ G, G.T @ dv @ G
    out["dg_dq"] = G.T @ pin.computeGeneralizedGravityDerivatives(full, fdata, qpf) @ G
    dq, dv, _ = pin.computeRNEADerivatives(full, fdata, qpf, G @ qd, G @ qdd_fd)
    minv = np.linalg.inv(H)
    minv = 0.5 * (minv + minv.T)
    out["dqdd_dq"], out["dqdd_dqd"] = -minv @ (G.T @ dq @ G), -minv @ (G.T @ dv @ G)
    out["dqdd_dtau"] = minv
    return out


def forward_dynamics(model, data, qp, qd, tau, mimic):
    if mimic:
        return np.linalg.solve(mass_matrix(model, data, qp),
                               tau - pin.nonLinearEffects(model, data, qp, qd))
    return pin.aba(model, data, qp, qd, tau).copy()


def derivative_checks(ck, model, data, qp, qd, qdd, tau, out, mimic):
    """The derivatives against central differences of the model's own rnea, gravity and
    forward dynamics (step FD_STEP along q; along qd and tau the functions are quadratic and
    linear, where central differences are exact but for rounding), and, without mimic
    joints, computeABADerivatives against -Minv computeRNEADerivatives at qdd = aba."""
    nv = model.nv
    h = FD_STEP
    fd = {k: np.zeros((nv, nv)) for k in DERIVATIVE_FIELDS}
    for k in range(nv):
        e = np.zeros(nv)
        e[k] = h
        qpp, qpm = pin.integrate(model, qp, e), pin.integrate(model, qp, -e)
        fd["dtau_dq"][:, k] = (pin.rnea(model, data, qpp, qd, qdd)
                               - pin.rnea(model, data, qpm, qd, qdd)) / (2 * h)
        fd["dtau_dqd"][:, k] = (pin.rnea(model, data, qp, qd + e, qdd)
                                - pin.rnea(model, data, qp, qd - e, qdd)) / (2 * h)
        fd["dg_dq"][:, k] = (pin.computeGeneralizedGravity(model, data, qpp)
                             - pin.computeGeneralizedGravity(model, data, qpm)) / (2 * h)
        fd["dqdd_dq"][:, k] = (forward_dynamics(model, data, qpp, qd, tau, mimic)
                               - forward_dynamics(model, data, qpm, qd, tau, mimic)) / (2 * h)
        fd["dqdd_dqd"][:, k] = (forward_dynamics(model, data, qp, qd + e, tau, mimic)
                                - forward_dynamics(model, data, qp, qd - e, tau, mimic)) / (2 * h)
        fd["dqdd_dtau"][:, k] = (forward_dynamics(model, data, qp, qd, tau + e, mimic)
                                 - forward_dynamics(model, data, qp, qd, tau - e, mimic)) / (2 * h)

    def add(key, fields):
        err = max(amax(out[f] - fd[f]) / max(1.0, amax(out[f])) for f in fields)
        ck.add(key, err, 1.0, TOL_FD)

    add("rnea_derivatives_fd", ("dtau_dq", "dtau_dqd"))
    add("gravity_derivatives_fd", ("dg_dq",))
    add("aba_derivatives_fd", ("dqdd_dq", "dqdd_dqd", "dqdd_dtau"))
    if not mimic:
        qdd_fd = pin.aba(model, data, qp, qd, tau).copy()
        dq, dv, _ = pin.computeRNEADerivatives(model, data, qp, qd, qdd_fd)
        minv = out["dqdd_dtau"]
        err = max(amax(out["dqdd_dq"] + minv @ dq), amax(out["dqdd_dqd"] + minv @ dv))
        ck.add("aba_derivatives_vs_minus_Minv_rnea_derivatives", err, amax(out["dqdd_dq"]),
               TOL_EXACT)
    minv_h = out["dqdd_dtau"] @ out["H"]
    ck.add("Minv_H_minus_identity", amax(minv_h - np.eye(nv)), np.linalg.cond(out["H"]),
           TOL_EXACT)


def dynamic_parameters(model):
    """(joint names, concatenated toDynamicParameters) of joints 1 .. njoints-1."""
    names = [model.names[j] for j in range(1, model.njoints)]
    params = np.concatenate([model.inertias[j].toDynamicParameters()
                             for j in range(1, model.njoints)])
    return names, params


def regressor(model, data, qp, qd, qdd, mimic_projection=None):
    """The joint torque regressor; through the full model for a mimic model.

    mimic_projection = (full, fdata, fids, G, offs, q): Pinocchio 4.1 refuses mimic joints in
    computeJointTorqueRegressor (MIMIC_REGRESSOR_CONVENTION)."""
    if mimic_projection is None:
        return pin.computeJointTorqueRegressor(model, data, qp, qd, qdd).copy()
    full, fdata, fids, G, offs, q = mimic_projection
    qpf = q_to_pin(full, fids, G @ q + offs)
    return G.T @ pin.computeJointTorqueRegressor(full, fdata, qpf, G @ qd, G @ qdd)


# Inertia a perturbed parameter is added to in the column check: 1 kg at the origin with
# unit inertia (FromDynamicParameters divides by the mass, so a unit parameter vector with
# zero mass cannot be built).
COLUMN_CHECK_BASE = np.array([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0])


def regressor_checks(ck, model, qp, qd, qdd, out, params):
    """regressor @ dynamic_parameters vs tau, and every column against pin.rnea of a copy of
    the model (the mimic model itself for mimic fixtures) whose only inertia is in that
    column's body: rnea(base + e_k) - rnea(base), rnea being linear in the parameters."""
    Y = out["regressor"]
    ck.add("regressor_times_dynamic_parameters_vs_rnea", amax(Y @ params - out["tau"]),
           amax(out["tau"]), TOL_EXACT)
    single = pin.Model(model)
    sdata = single.createData()
    zero = pin.Inertia.Zero()
    cols = np.zeros_like(Y)
    for b, j in enumerate(range(1, model.njoints)):
        for i in range(1, single.njoints):
            single.inertias[i] = zero
        single.inertias[j] = pin.Inertia.FromDynamicParameters(COLUMN_CHECK_BASE)
        base = pin.rnea(single, sdata, qp, qd, qdd).copy()
        for k in range(10):
            p = COLUMN_CHECK_BASE.copy()
            p[k] += 1.0
            single.inertias[j] = pin.Inertia.FromDynamicParameters(p)
            cols[:, 10 * b + k] = pin.rnea(single, sdata, qp, qd, qdd) - base
    ck.add("regressor_columns_vs_unit_parameter_rnea", amax(Y - cols), amax(Y), TOL_EXACT)


# ---------------------------------------------------------------------------- checks


class Checks:
    def __init__(self):
        self.err = collections.OrderedDict()
        self.failures = []

    def add(self, key, err, scale, tol):
        err = float(err)
        self.err[key] = max(self.err.get(key, 0.0), err)
        limit = tol * max(1.0, float(scale))
        if not err <= limit:  # also catches NaN
            self.failures.append("%s: error %.3e > %.1e" % (key, err, limit))


def amax(x):
    x = np.asarray(x)
    return float(np.max(np.abs(x))) if x.size else 0.0


def sample_checks(ck, model, data, fid, qp, qd, qdd, out):
    nv = model.nv
    H, C, g, tau = out["H"], out["C"], out["g"], out["tau"]
    ck.add("rnea_vs_HqddCqdg", amax(tau - (H @ qdd + C @ qd + g)), amax(tau), TOL_EXACT)
    ck.add("aba_vs_qdd", amax(out["aba_qdd"] - qdd), amax(qdd), TOL_EXACT)
    ck.add("nle_minus_g_vs_Cqd", amax(out["_nle"] - g - C @ qd), amax(out["_nle"]), TOL_EXACT)

    h = FD_STEP
    hj = FD_STEP_JACOBIAN
    J = out["jacobian"]
    Jfd = np.zeros((6, nv))
    dH = np.zeros((nv, nv, nv))  # dH[k] = dH/dq_k
    for k in range(nv):
        e = np.zeros(nv)
        e[k] = hj
        pp, Rp = pose(model, data, fid, pin.integrate(model, qp, e))
        pm, Rm = pose(model, data, fid, pin.integrate(model, qp, -e))
        Jfd[:3, k] = (pp - pm) / (2 * hj)
        Jfd[3:, k] = pin.log3(Rp @ Rm.T) / (2 * hj)  # world-frame angular velocity
        e[k] = h
        qpp, qpm = pin.integrate(model, qp, e), pin.integrate(model, qp, -e)
        dH[k] = (mass_matrix(model, data, qpp) - mass_matrix(model, data, qpm)) / (2 * h)
    ck.add("jacobian_fd", amax(J - Jfd), amax(J), TOL_FD)

    qpp, qpm = pin.integrate(model, qp, h * qd), pin.integrate(model, qp, -h * qd)
    Jp = pin.computeFrameJacobian(model, data, qpp, fid, LWA)
    Jm = pin.computeFrameJacobian(model, data, qpm, fid, LWA)
    ck.add("jdot_qd_fd", amax(out["jdot_qd"] - ((Jp - Jm) / (2 * h)) @ qd), amax(out["jdot_qd"]), TOL_FD)

    # Christoffel symbols of the first kind: C_ij = sum_k 1/2 (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) qd_k
    # C_ij = sum_k Gamma_ijk qd_k, Gamma_ijk = 1/2 (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i)
    # (plain loops: this summation order reproduces the reference fixtures' numbers)
    Cch = np.zeros((nv, nv))
    for i in range(nv):
        for j in range(nv):
            for k in range(nv):
                Cch[i, j] += 0.5 * (dH[k, i, j] + dH[j, i, k] - dH[i, j, k]) * qd[k]
    dHk = np.einsum("kij,k->ij", dH, qd)  # sum_k dH_ij/dq_k qd_k  (= Hdot)
    ck.add("coriolis_vs_christoffel_fd", amax(C - Cch), amax(C), TOL_FD)
    S = dHk - 2 * C
    ck.add("Hdot_minus_2C_skew_fd", amax(S + S.T), amax(dHk), TOL_FD)
    ck.add("jacobian_getFrameJacobian_vs_compute", amax(J - out["_jacobian_get"]), amax(J), TOL_EXACT)


def numpy_check(ck, tree, joint_names, ee, q, qd, qdd, out):
    """Independent numpy Newton-Euler from the URDF text vs Pinocchio."""
    n = len(joint_names)
    z = np.zeros(n)
    p, R = tree.fk(joint_names, q, ee)
    J = tree.jacobian(joint_names, q, ee)
    g = tree.rnea(joint_names, q, z, z, GRAVITY)
    tau = tree.rnea(joint_names, q, qd, qdd, GRAVITY)
    cqd = tree.rnea(joint_names, q, qd, z, [0, 0, 0])
    H = np.column_stack([tree.rnea(joint_names, q, z, np.eye(n)[k], [0, 0, 0]) for k in range(n)])
    err = max(amax(p - out["ee_pos"]), amax(R - out["ee_rot"]), amax(J - out["jacobian"]),
              amax(g - out["g"]), amax(tau - out["tau"]), amax(cqd - out["C"] @ qd),
              amax(H - out["H"]))
    ck.add("numpy_newton_euler_vs_pinocchio", err, amax(out["tau"]), TOL_EXACT)


def compare_outputs(a, b):
    # aba_qdd is left out: each model's aba is already held against qdd
    keys = ["ee_pos", "ee_rot", "jacobian", "jdot_qd", "H", "C", "g", "tau"]
    return max(amax(a[k] - b[k]) for k in keys)


# ---------------------------------------------------------------------------- main


def parse_lock(items):
    locks = collections.OrderedDict()
    for it in items or []:
        if "=" not in it:
            raise SystemExit("error: --lock expects JOINT=VALUE, got %r" % it)
        name, val = it.split("=", 1)
        try:
            locks[name] = float(val)
        except ValueError:
            raise SystemExit("error: --lock %s: %r is not a number" % (name, val))
    return locks


def make_fixture(urdf, ee, locks, n_samples, seed, name, mimic=False, note="", provenance=None,
                 fix_inertia=False, keep_prolog=False):
    fs_path, prov = resolve_urdf(urdf)
    for k, v in (provenance or {}).items():
        if v is not None:
            prov[k] = v
    with open(fs_path, encoding="utf-8") as f:
        content = f.read()
    if fix_inertia:
        import hashlib

        upstream_sha = hashlib.sha256(content.encode("utf-8")).hexdigest()
        content, fixed = fix_inertias(content)
        if fixed:
            desc = "; ".join("%s (principal moments %s; had %s)" % (
                n, "[%s]" % ", ".join("%.4g" % v for v in ev),
                ", ".join("%s=%s" % kv for kv in prod.items())) for n, ev, prod in fixed)
            note = (note + " urdf.content is the upstream file (sha256 %s) with the products "
                    "of inertia (ixy, ixz, iyz) set to 0 for the links whose inertia tensor no "
                    "rigid body can have (not positive semi-definite, or violating the triangle "
                    "inequality): %s. Nothing else changed." % (upstream_sha, desc)).strip()
    xml_root = ET.fromstring(content)
    urdf_joints = {j.get("name"): j for j in xml_root.findall("joint")}
    if name is None:
        name = os.path.splitext(os.path.basename(fs_path))[0]
    for jn in locks:
        if jn not in urdf_joints:
            raise SystemExit("error: --lock %s: no such joint in the URDF" % jn)
        if urdf_joints[jn].get("type") not in ("revolute", "continuous", "prismatic"):
            raise SystemExit("error: --lock %s: joint type %s cannot be locked"
                             % (jn, urdf_joints[jn].get("type")))

    # mimic joints: with --mimic they follow their source; without, they would be
    # separate DoFs in Pinocchio but not in a <mimic>-aware tool: refuse that.
    mimics = {n: j.find("mimic") for n, j in urdf_joints.items()
              if j.find("mimic") is not None and j.get("type") != "fixed"}
    if mimic and mimics and all(n in locks for n in mimics):
        # every mimic joint is locked: nothing is left for mimic=True to do (and Pinocchio's
        # buildReducedModel refuses to lock the source of a mimic joint)
        print("note: all mimic joints are locked; building without mimic", file=sys.stderr)
        mimic = False
    for n, m in mimics.items():
        src = m.get("joint")
        if n in locks:
            if mimic and src not in locks:
                raise SystemExit("error: --lock %s: it mimics %s; lock %s instead (or both)"
                                 % (n, src, src))
            continue
        if not mimic:
            raise SystemExit("error: joint %s has <mimic joint=%s>: pass --mimic (Pinocchio "
                             "mimic model) or --lock it" % (n, src))
        if src in locks:
            raise SystemExit("error: --lock %s: %s mimics it, lock %s too" % (src, n, n))
    if mimic and locks and any(n in mimics for n in locks):
        # a locked mimic joint must sit where its source puts it
        for n in locks:
            if n in mimics:
                m = mimics[n]
                want = (float(m.get("multiplier", "1")) * locks[m.get("joint")]
                        + float(m.get("offset", "0")))
                if abs(want - locks[n]) > 1e-15:
                    raise SystemExit("error: --lock %s=%r, but its <mimic> gives %r"
                                     % (n, locks[n], want))

    content_locked, content_locked_note = None, None
    model_content = content
    if locks:
        content_locked, moved = lock_urdf(content, locks, keep_prolog)
        origin = ""
        if moved:
            origin = ("; for %s the joint motion at the locked value is folded into <origin>"
                      % ", ".join(moved))
        content_locked_note = LOCKED_NOTE.format(names=", ".join(locks), origin=origin)
        model_content = content_locked

    # With --lock the samples come from pin.buildReducedModel of the full model (as in
    # the reference fixtures); the model parsed from content_locked is the cross-check.
    model = build(model_content, mimic)
    locked_model = None
    if locks:
        full = build(content, mimic)
        qref = pin.neutral(full)
        lock_ids = []
        for jn, v in locks.items():
            jid = full.getJointId(jn)
            jm = full.joints[jid]
            if jm.nv == 0:
                continue  # mimic joint: follows its (locked) source
            lock_ids.append(jid)
            if jm.nq == 2:
                qref[jm.idx_q], qref[jm.idx_q + 1] = math.cos(v), math.sin(v)
            else:
                qref[jm.idx_q] = v
        try:
            reduced = pin.buildReducedModel(full, lock_ids, qref)
        except ValueError as e:
            if not mimic:
                raise
            # Pinocchio 4.1 cannot lock the source of a mimic joint ("Mimic joint index is
            # lower than its directing joint"): use the model parsed from content_locked,
            # which the numpy Newton-Euler and the mimic projection still check.
            print("note: buildReducedModel failed (%s); samples from content_locked" % e,
                  file=sys.stderr)
            content_locked_note = content_locked_note.replace(
                "Pinocchio parses it to the same model as buildReducedModel (checked)",
                "the samples are computed from this text (Pinocchio %s's buildReducedModel "
                "cannot lock the source of a mimic joint)" % pin.__version__)
            reduced = None
        if reduced is not None:
            locked_model = model
            model = reduced
    data = model.createData()
    model.gravity.linear = np.array(GRAVITY)
    fid = ee_frame_id(model, ee)
    ids = dof_joints(model)
    joint_names = [model.names[i] for i in ids]
    nv = model.nv
    assert nv == len(ids)
    if locked_model is not None:
        locked_model.gravity.linear = np.array(GRAVITY)
        ldata = locked_model.createData()
        lfid = ee_frame_id(locked_model, ee)
        lids = dof_joints(locked_model)
        if [locked_model.names[i] for i in lids] != joint_names:
            raise SystemExit("error: reduced model and locked URDF order joints differently")

    mimic_full = None
    if mimic and mimics:
        # the same URDF without <mimic> semantics: every joint a DoF; reduced = G^T full G
        full_content = content_locked if locks else content
        mimic_full = build(full_content, False)
        mimic_full.gravity.linear = np.array(GRAVITY)
        mfdata = mimic_full.createData()
        mffid = mimic_full.getFrameId(ee, pin.FrameType.BODY)
        mf_ids = dof_joints(mimic_full)
        G = np.zeros((mimic_full.nv, nv))
        offs = np.zeros(mimic_full.nv)
        for r, i in enumerate(mf_ids):
            jn = mimic_full.names[i]
            if jn in joint_names:
                G[r, joint_names.index(jn)] = 1.0
            else:
                m = mimics[jn]
                G[r, joint_names.index(m.get("joint"))] = float(m.get("multiplier", "1"))
                offs[r] = float(m.get("offset", "0"))

    kinds, joints_meta, lo, hi, degenerate = [], [], [], [], []
    for i in ids:
        jm = model.joints[i]
        jn = model.names[i]
        el = urdf_joints[jn]
        kind = el.get("type")
        lower = upper = None
        if kind != "continuous":
            lim = el.find("limit")
            if lim is not None and lim.get("lower") is not None:
                lower = float(lim.get("lower"))
            if lim is not None and lim.get("upper") is not None:
                upper = float(lim.get("upper"))
            if lower is None:
                lower = 0.0  # URDF default
            if upper is None:
                upper = 0.0
            if lower > upper:
                raise SystemExit("error: joint %s: lower limit %r > upper %r" % (jn, lower, upper))
        if kind == "continuous" or lower == upper:
            if kind != "continuous":
                degenerate.append(jn)
            lo.append(-math.pi)
            hi.append(math.pi)
        else:
            lo.append(lower)
            hi.append(upper)
        kinds.append(kind)
        parent = model.names[model.parents[i]]
        joints_meta.append(collections.OrderedDict([
            ("name", jn), ("pinocchio_type", jm.shortname()), ("kind", kind),
            ("idx_q", jm.idx_q), ("idx_v", jm.idx_v), ("nq", jm.nq), ("nv", jm.nv),
            ("parent", parent), ("lower", lower), ("upper", upper)]))

    tree = numpy_ne.UrdfTree(model_content, mimic)
    ck = Checks()
    regressor_joints, params = dynamic_parameters(model)
    if mimic_full is not None:
        full_joints, full_params = dynamic_parameters(mimic_full)
        if full_joints != regressor_joints:
            raise SystemExit("error: the mimic=False model orders its joints differently: %r vs %r"
                             % (full_joints, regressor_joints))
        ck.add("dynamic_parameters_mimic_vs_full_model", amax(params - full_params),
               amax(params), TOL_EXACT)
    rng = np.random.default_rng(seed)
    lo, hi = np.array(lo), np.array(hi)
    samples = []
    for _ in range(n_samples):
        q = rng.uniform(lo, hi)
        qd = rng.uniform(-2.0, 2.0, nv)
        qdd = rng.uniform(-2.0, 2.0, nv)
        qp = q_to_pin(model, ids, q)
        out = quantities(model, data, fid, qp, qd, qdd, mimic)
        if mimic_full is not None:
            qf = G @ q + offs
            fout = quantities(mimic_full, mfdata, mffid, q_to_pin(mimic_full, mf_ids, qf),
                              G @ qd, G @ qdd, False)
            # Pinocchio 4.1's computeCoriolisMatrix is wrong on a mimic model (C qd differs
            # from nonLinearEffects - g; the source joint's row and column are off), while
            # crba, rnea, gravity, nle, Jacobians and accelerations agree with the projection.
            # So C is the full model's C projected through the mimic map (Gdot = 0).
            C_proj = G.T @ fout["C"] @ G
            ck.add("_pinocchio_mimic_coriolis_vs_projection", amax(out["C"] - C_proj),
                   amax(C_proj), math.inf)
            out["C"] = C_proj
            err = max(amax(out["H"] - G.T @ fout["H"] @ G),
                      amax(out["g"] - G.T @ fout["g"]), amax(out["tau"] - G.T @ fout["tau"]),
                      amax(out["_nle"] - G.T @ fout["_nle"]),
                      amax(out["jacobian"] - fout["jacobian"] @ G),
                      amax(out["jdot_qd"] - fout["jdot_qd"]),
                      amax(out["ee_pos"] - fout["ee_pos"]), amax(out["ee_rot"] - fout["ee_rot"]))
            ck.add("mimic_vs_full_model_projection", err, amax(out["tau"]), TOL_EXACT)
        sample_checks(ck, model, data, fid, qp, qd, qdd, out)
        numpy_check(ck, tree, joint_names, ee, q, qd, qdd, out)
        if locked_model is not None:
            rout = quantities(locked_model, ldata, lfid, q_to_pin(locked_model, lids, q), qd, qdd,
                              mimic)
            if mimic_full is not None:
                rout["C"] = out["C"]  # see above: not Pinocchio's mimic C
            ck.add("locked_urdf_vs_reduced_model", compare_outputs(out, rout),
                   amax(out["tau"]), TOL_EXACT)
        tau_sample = np.asarray(out["tau"])
        if mimic_full is not None:
            out.update(projected_derivatives(mimic_full, mfdata, mf_ids, G, offs, q, qd, qdd,
                                             np.asarray(out["aba_qdd"]), out["H"]))
        else:
            out.update(derivatives(model, data, qp, qd, qdd, tau_sample))
        derivative_checks(ck, model, data, qp, qd, qdd, tau_sample, out, mimic)
        out["regressor"] = regressor(
            model, data, qp, qd, qdd,
            None if mimic_full is None else (mimic_full, mfdata, mf_ids, G, offs, q))
        regressor_checks(ck, model, qp, qd, qdd, out, params)
        s = collections.OrderedDict()
        s["q"] = q.tolist()
        s["q_pinocchio"] = qp.tolist()
        s["qd"] = qd.tolist()
        s["qdd"] = qdd.tolist()
        for k in ["ee_pos", "ee_rot", "jacobian", "jdot_qd", "H", "C", "g", "tau", "aba_qdd",
                  *DERIVATIVE_FIELDS, *REGRESSOR_FIELDS]:
            s[k] = np.asarray(out[k]).reshape(-1).tolist()  # row-major
        samples.append(s)

    if ck.failures:
        raise CheckFailed("cross-checks failed for %s:\n  " % name + "\n  ".join(ck.failures))

    conventions = dict(CONVENTIONS)
    if mimic:
        conventions["aba_qdd"] = ABA_MIMIC_CONVENTION
    if mimic_full is not None:
        conventions["C"] = MIMIC_C_CONVENTION
        for k in DERIVATIVE_FIELDS:
            conventions[k] = MIMIC_DERIVATIVES_CONVENTION
        conventions["regressor"] = MIMIC_REGRESSOR_CONVENTION
    if mimic and mimics:
        txt = "; ".join("%s = %s * %s + %s" % (n, m.get("multiplier", "1"), m.get("joint"),
                                                m.get("offset", "0"))
                        for n, m in mimics.items() if n not in locks)
        auto = ("Built with Pinocchio mimic=True: mimic joints have no DoF and are not in "
                "joint_names/joints (%s; URDF convention value = multiplier * q_source + "
                "offset, checked against the full model projected through the mimic map and "
                "against the numpy Newton-Euler). C is the projected full-model C, not "
                "computeCoriolisMatrix of the mimic model, which is wrong in Pinocchio %s "
                "(off by up to %.2e here; see conventions.C); aba_qdd see conventions.aba_qdd."
                % (txt, pin.__version__, ck.err["_pinocchio_mimic_coriolis_vs_projection"]))
        note = (note + " " + auto).strip()

    urdf_block = collections.OrderedDict(prov)
    urdf_block["content"] = content
    urdf_block["content_locked"] = content_locked
    urdf_block["content_locked_note"] = content_locked_note

    fixture = collections.OrderedDict()
    fixture["robot"] = name
    fixture["urdf"] = urdf_block
    fixture["ee_frame"] = ee
    fixture["joint_names"] = joint_names
    fixture["joints"] = joints_meta
    fixture["locked_joints"] = dict(locks)
    fixture["nq"] = model.nq
    fixture["nv"] = nv
    fixture["gravity"] = list(GRAVITY)
    fixture["regressor_joints"] = regressor_joints
    fixture["dynamic_parameters"] = params.tolist()
    fixture["note"] = note
    fixture["urdf_corner_cases"] = corner_cases(content)
    fixture["degenerate_limit_joints_sampled_in_pm_pi"] = degenerate
    fixture["conventions"] = conventions
    fixture["generator"] = collections.OrderedDict([
        ("pinocchio", pin.__version__), ("numpy", np.__version__), ("seed", seed),
        ("sampling", SAMPLING)])
    # The numpy Newton-Euler check is enforced but, as in the reference fixtures, not
    # recorded (it is reported on stderr); everything else is recorded.
    fixture["checks_max_abs_error"] = {k: v for k, v in ck.err.items() if k not in UNRECORDED}
    fixture["_unrecorded_checks"] = {k: v for k, v in ck.err.items() if k in UNRECORDED}
    fixture["samples"] = samples
    return fixture


def dumps(fixture):
    return json.dumps(fixture, indent=1)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", required=True, help="URDF file, or erd:robots/... (example-robot-data)")
    ap.add_argument("--ee", required=True, help="end-effector link name")
    ap.add_argument("--lock", action="append", metavar="JOINT=VALUE",
                    help="turn a joint into a fixed joint at VALUE (repeatable)")
    ap.add_argument("--mimic", action="store_true",
                    help="build with Pinocchio mimic=True (mimic joints have no DoF)")
    ap.add_argument("--fix-inertia", action="store_true",
                    help="zero the products of inertia of physically invalid inertia tensors "
                    "(recorded in note; content is then the patched text)")
    ap.add_argument("--keep-prolog", action="store_true",
                    help="with --lock: keep the text before <robot> (XML declaration, license "
                    "comments) in content_locked (the reference fixtures drop it)")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--seed", type=int, default=None, help="default: a random 32-bit seed (recorded)")
    ap.add_argument("--name", default=None, help="robot name stored in the fixture (default: file stem)")
    ap.add_argument("--note", default="", help="free text stored in 'note'")
    ap.add_argument("--package", help="provenance: package the URDF came from (auto for "
                    "example-robot-data and pybullet_data paths)")
    ap.add_argument("--package-version")
    ap.add_argument("--package-root", help="provenance: folder inside the package that "
                    "urdf.path is relative to")
    ap.add_argument("--package-path", help="provenance: urdf.path (default: derived or as given)")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args(argv)
    seed = args.seed if args.seed is not None else secrets.randbits(32)
    try:
        fx = make_fixture(args.urdf, args.ee, parse_lock(args.lock), args.samples, seed,
                          args.name, mimic=args.mimic, note=args.note,
                          fix_inertia=args.fix_inertia, keep_prolog=args.keep_prolog,
                          provenance={"package": args.package,
                                      "package_version": args.package_version,
                                      "package_root": args.package_root,
                                      "path": args.package_path})
    except CheckFailed as e:
        print("error: " + str(e), file=sys.stderr)
        return 1
    unrecorded = fx.pop("_unrecorded_checks")
    text = dumps(fx)
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(text)
    summary = tree_summary(fx["urdf"]["content_locked"] or fx["urdf"]["content"])
    print("wrote %s: %s, nv=%d, ee=%s, seed=%d, %d bytes" % (
        args.output, fx["robot"], fx["nv"], fx["ee_frame"], seed, len(text)), file=sys.stderr)
    print("  joint order: %s" % ", ".join(fx["joint_names"]), file=sys.stderr)
    print("  tree: %s" % json.dumps(summary), file=sys.stderr)
    for k, v in list(fx["checks_max_abs_error"].items()) + list(unrecorded.items()):
        print("  check %-40s %.3e" % (k, v), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
