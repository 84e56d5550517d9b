"""Independent re-derivation of kinematics and dynamics straight from URDF text.

Plain numpy, no Pinocchio: the URDF is parsed with xml.etree, the tree is walked
from the root link, and the classical recursive Newton-Euler algorithm is run in
world coordinates with every link kept (fixed joints are zero-DoF joints, so no
inertia merging is needed). <mimic> is applied as q = multiplier * q_src + offset
when ``mimic=True`` (and ignored otherwise, like Pinocchio's ``mimic=False``).

make_fixture.py uses it to cross-check Pinocchio's parsing and algorithms
(frame pose, Jacobian, H, C qd, g, tau). It is a check, so it is written for
clarity, not speed.
"""

import math
import xml.etree.ElementTree as ET

import numpy as np


def _vec(text, default):
    if text is None:
        return np.array(default, dtype=float)
    vals = [float(t) for t in text.split()]
    if len(vals) != 3:
        raise ValueError("expected 3 numbers, got %r" % text)
    return np.array(vals, dtype=float)


def rpy_to_matrix(rpy):
    r, p, y = rpy
    cr, sr = math.cos(r), math.sin(r)
    cp, sp = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis, angle):
    """Rodrigues rotation about a unit axis."""
    k = np.array(axis, dtype=float)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * (kx @ kx)


def _origin(el):
    o = el.find("origin")
    if o is None:
        return np.zeros(3), np.eye(3)
    return _vec(o.get("xyz"), [0, 0, 0]), rpy_to_matrix(_vec(o.get("rpy"), [0, 0, 0]))


class UrdfTree:
    def __init__(self, urdf_text, mimic):
        root = ET.fromstring(urdf_text)
        self.links = {}
        for link in root.findall("link"):
            inertial = link.find("inertial")
            if inertial is None:
                self.links[link.get("name")] = (0.0, np.zeros(3), np.zeros((3, 3)))
                continue
            com, rot = _origin(inertial)
            m_el = inertial.find("mass")
            mass = float(m_el.get("value")) if m_el is not None else 0.0
            i_el = inertial.find("inertia")
            get = (lambda k: float(i_el.get(k, "0"))) if i_el is not None else (lambda k: 0.0)
            inertia = np.array(
                [
                    [get("ixx"), get("ixy"), get("ixz")],
                    [get("ixy"), get("iyy"), get("iyz")],
                    [get("ixz"), get("iyz"), get("izz")],
                ]
            )
            # inertia given about the COM in the inertial frame; express in the link frame
            self.links[link.get("name")] = (mass, com, rot @ inertia @ rot.T)
        self.joints = []  # document order
        children = set()
        for j in root.findall("joint"):
            jtype = j.get("type")
            xyz, rot = _origin(j)
            axis_el = j.find("axis")
            axis = _vec(axis_el.get("xyz") if axis_el is not None else None, [1, 0, 0])
            if jtype in ("revolute", "continuous", "prismatic"):
                nrm = np.linalg.norm(axis)
                if nrm == 0:
                    raise ValueError("joint %s has a zero axis" % j.get("name"))
                axis = axis / nrm
            elif jtype != "fixed":
                raise ValueError("joint %s: type %r not supported" % (j.get("name"), jtype))
            mim = j.find("mimic")
            mimic_of = None
            if mimic and mim is not None and jtype != "fixed":
                mimic_of = (
                    mim.get("joint"),
                    float(mim.get("multiplier", "1")),
                    float(mim.get("offset", "0")),
                )
            parent = j.find("parent").get("link")
            child = j.find("child").get("link")
            children.add(child)
            self.joints.append(
                dict(name=j.get("name"), type=jtype, parent=parent, child=child,
                     xyz=xyz, rot=rot, axis=axis, mimic=mimic_of)
            )
        roots = [name for name in self.links if name not in children]
        if len(roots) != 1:
            raise ValueError("expected exactly one root link, got %r" % roots)
        self.root = roots[0]
        by_parent = {}
        for j in self.joints:
            by_parent.setdefault(j["parent"], []).append(j)
        # depth-first, document order (any topological order works for RNEA)
        self.order = []
        stack = [self.root]
        while stack:
            link = stack.pop()
            kids = by_parent.get(link, [])
            self.order.extend(kids)
            stack.extend(reversed([k["child"] for k in kids]))
        self.joint_by_child = {j["child"]: j for j in self.joints}

    def _coords(self, joint_names, q, qd, qdd):
        """Per-URDF-joint (q, qd, qdd, list of (dof index, factor))."""
        idx = {n: i for i, n in enumerate(joint_names)}
        out = {}
        for j in self.joints:
            if j["type"] == "fixed":
                out[j["name"]] = (0.0, 0.0, 0.0, [])
            elif j["mimic"] is not None:
                src, mult, off = j["mimic"]
                if src not in idx:
                    raise ValueError("mimic source %s of %s is not a DoF" % (src, j["name"]))
                k = idx[src]
                out[j["name"]] = (mult * q[k] + off, mult * qd[k], mult * qdd[k], [(k, mult)])
            else:
                k = idx[j["name"]]
                out[j["name"]] = (q[k], qd[k], qdd[k], [(k, 1.0)])
        for n in joint_names:
            if not any(j["name"] == n for j in self.joints):
                raise ValueError("joint %s not in URDF" % n)
        return out

    def _forward(self, joint_names, q, qd, qdd, gravity):
        coords = self._coords(joint_names, q, qd, qdd)
        R = {self.root: np.eye(3)}
        p = {self.root: np.zeros(3)}
        w = {self.root: np.zeros(3)}
        wd = {self.root: np.zeros(3)}
        a = {self.root: -np.asarray(gravity, dtype=float)}  # base accelerates against gravity
        zw = {}
        for j in self.order:
            par, ch = j["parent"], j["child"]
            qi, qdi, qddi, _ = coords[j["name"]]
            R0 = R[par] @ j["rot"]  # child frame at q = 0
            o = p[par] + R[par] @ j["xyz"]
            r = o - p[par]
            a_o = a[par] + np.cross(wd[par], r) + np.cross(w[par], np.cross(w[par], r))
            z = R0 @ j["axis"]
            zw[j["name"]] = z
            if j["type"] in ("revolute", "continuous"):
                R[ch] = R0 @ axis_angle(j["axis"], qi)
                p[ch] = o
                w[ch] = w[par] + z * qdi
                wd[ch] = wd[par] + z * qddi + np.cross(w[par], z * qdi)
                a[ch] = a_o
            elif j["type"] == "prismatic":
                R[ch] = R0
                p[ch] = o + z * qi
                d = z * qi
                w[ch] = w[par]
                wd[ch] = wd[par]
                a[ch] = (a_o + np.cross(wd[par], d) + np.cross(w[par], np.cross(w[par], d))
                         + 2 * np.cross(w[par], z * qdi) + z * qddi)
            else:
                R[ch], p[ch], w[ch], wd[ch], a[ch] = R0, o, w[par], wd[par], a_o
        return coords, R, p, w, wd, a, zw

    def fk(self, joint_names, q, link):
        n = len(joint_names)
        _, R, p, *_ = self._forward(joint_names, q, np.zeros(n), np.zeros(n), np.zeros(3))
        return p[link], R[link]

    def jacobian(self, joint_names, q, link):
        n = len(joint_names)
        coords, R, p, _, _, _, zw = self._forward(joint_names, q, np.zeros(n), np.zeros(n), np.zeros(3))
        J = np.zeros((6, n))
        link_cur = link
        pe = p[link]
        while link_cur != self.root:
            j = self.joint_by_child[link_cur]
            if j["type"] != "fixed":
                z = zw[j["name"]]
                for k, f in coords[j["name"]][3]:
                    if j["type"] == "prismatic":
                        J[:3, k] += f * z
                    else:
                        J[:3, k] += f * np.cross(z, pe - p[j["child"]])
                        J[3:, k] += f * z
            link_cur = j["parent"]
        return J

    def rnea(self, joint_names, q, qd, qdd, gravity):
        n = len(joint_names)
        coords, R, p, w, wd, a, zw = self._forward(joint_names, q, qd, qdd, gravity)
        f = {}
        nmom = {}  # moment about the link frame origin
        for j in reversed(self.order):
            ch = j["child"]
            mass, com, inertia = self.links[ch]
            c = R[ch] @ com
            a_c = a[ch] + np.cross(wd[ch], c) + np.cross(w[ch], np.cross(w[ch], c))
            F = mass * a_c
            Iw = R[ch] @ inertia @ R[ch].T
            N = Iw @ wd[ch] + np.cross(w[ch], Iw @ w[ch])
            f_tot = F + f.get(ch, np.zeros(3))
            n_tot = N + np.cross(c, F) + nmom.get(ch, np.zeros(3))
            # pass to the parent, moment re-expressed about the parent's origin
            par = j["parent"]
            r = p[ch] - p[par]
            f[par] = f.get(par, np.zeros(3)) + f_tot
            nmom[par] = nmom.get(par, np.zeros(3)) + n_tot + np.cross(r, f_tot)
            f[ch], nmom[ch] = f_tot, n_tot
        tau = np.zeros(n)
        for j in self.joints:
            if j["type"] == "fixed":
                continue
            z = zw[j["name"]]
            gen = z @ f[j["child"]] if j["type"] == "prismatic" else z @ nmom[j["child"]]
            for k, fac in coords[j["name"]][3]:
                tau[k] += fac * gen
        return tau
