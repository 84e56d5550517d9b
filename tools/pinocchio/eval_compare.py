#!/usr/bin/env python3
"""Check `kinodyn eval` against a Pinocchio fixture (standard library only).

    eval_compare.py to-input FIXTURE.json [-o INPUT.json] [--no-tau] [--urdf-out ROBOT.urdf]
        Write the `kinodyn eval --input` file for the fixture's samples:
        {"joint_names": [...], "gravity": [x, y, z],
         "samples": [{"q": [...], "qd": [...], "qdd": [...], "tau": [...]}]}
        (q is the joint angle/displacement, also for continuous joints). --urdf-out
        writes the URDF text the fixture was made from (content_locked when present).

    eval_compare.py compare FIXTURE.json OUTPUT.json [--tol 1e-9] [--atol 1e-12]
        OUTPUT is what `kinodyn eval URDF --ee LINK --input INPUT.json` printed:
        {"joint_names": [...], "samples": [{"ee_pos", "ee_rot", "jacobian", "jdot_qd",
         "H", "C", "g", "tau", "fd_qdd"}]}. Prints the worst absolute and relative error
        per quantity. Joint order is mapped by name. fd_qdd is compared with the
        fixture's qdd (the input tau is the fixture's tau = rnea(q, qd, qdd)).
        Relative error of a sample = max |out - ref| / max |ref| over that quantity
        (norm-wise, so tiny entries do not blow it up). Exit 1 when a quantity has
        abs > atol and rel > tol, or is missing; exit 2 on unusable input.

    eval_compare.py as-output FIXTURE.json [-o OUTPUT.json] [--order reverse|NAME,NAME,...]
        Write the fixture's own numbers in the eval *output* format (optionally in
        another joint order): a perfect answer, to try `compare` or a consumer.
"""

import argparse
import json
import math
import sys

DERIVATIVES = ["dtau_dq", "dtau_dqd", "dg_dq", "dqdd_dq", "dqdd_dqd", "dqdd_dtau"]
QUANTITIES = ["ee_pos", "ee_rot", "jacobian", "jdot_qd", "H", "C", "g", "tau", "fd_qdd"] + DERIVATIVES


class BadInput(Exception):
    pass


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise BadInput("cannot read %s: %s" % (path, e))


def to_input(fx, with_tau=True):
    samples = []
    for s in fx["samples"]:
        d = {"q": s["q"], "qd": s["qd"], "qdd": s["qdd"]}
        if with_tau:
            d["tau"] = s["tau"]
        samples.append(d)
    return {"joint_names": fx["joint_names"], "gravity": fx["gravity"], "samples": samples}


def urdf_text(fx):
    return fx["urdf"]["content_locked"] or fx["urdf"]["content"]


def shapes(n):
    return {"ee_pos": (1, 3), "ee_rot": (3, 3), "jacobian": (6, n), "jdot_qd": (1, 6),
            "H": (n, n), "C": (n, n), "g": (1, n), "tau": (1, n), "fd_qdd": (1, n),
            **{k: (n, n) for k in DERIVATIVES}}


# which axes of each quantity are joint-indexed: (rows, columns)
JOINT_AXES = {"ee_pos": (False, False), "ee_rot": (False, False), "jacobian": (False, True),
              "jdot_qd": (False, False), "H": (True, True), "C": (True, True),
              "g": (False, True), "tau": (False, True), "fd_qdd": (False, True),
              **{k: (True, True) for k in DERIVATIVES}}


def reindex(k, flat, n, perm):
    """Row-major `flat` of quantity k; return it with joint axes picked by perm
    (new[i] = old[perm[i]])."""
    rows, cols = shapes(n)[k]
    if len(flat) != rows * cols:
        raise BadInput("%s has %d numbers, expected %d" % (k, len(flat), rows * cols))
    jr, jc = JOINT_AXES[k]
    ri = perm if jr else list(range(rows))
    ci = perm if jc else list(range(cols))
    return [float(flat[r * cols + c]) for r in ri for c in ci]


def reference_quantities(fx, s):
    """Fixture sample as flat row-major lists shaped like the eval output (fd_qdd = qdd)."""
    d = {k: [float(x) for x in s[k]] for k in QUANTITIES if k != "fd_qdd"}
    d["fd_qdd"] = [float(x) for x in s["qdd"]]
    return d


def permutation(fixture_names, other_names):
    """perm[i] = index in other_names of fixture joint i."""
    if other_names is None:
        return list(range(len(fixture_names)))
    if sorted(other_names) != sorted(fixture_names) or len(set(other_names)) != len(other_names):
        raise BadInput("joint_names differ: fixture %s, output %s" % (fixture_names, other_names))
    pos = {n: i for i, n in enumerate(other_names)}
    return [pos[n] for n in fixture_names]


def compare(fx, out, tol=1e-9, atol=1e-12):
    names = fx["joint_names"]
    n = len(names)
    if not isinstance(out, dict):
        raise BadInput("output is not a JSON object")
    perm = permutation(names, out.get("joint_names"))
    samples = out.get("samples")
    if not isinstance(samples, list):
        raise BadInput("output has no 'samples' list")
    if len(samples) != len(fx["samples"]):
        raise BadInput("output has %d samples, fixture %d" % (len(samples), len(fx["samples"])))
    rows = {k: {"abs": 0.0, "rel": 0.0, "where": None, "missing": 0} for k in QUANTITIES}
    for idx, (rs, os_) in enumerate(zip(fx["samples"], samples)):
        ref = reference_quantities(fx, rs)
        for k in QUANTITIES:
            r = rows[k]
            if not isinstance(os_, dict) or os_.get(k) is None:
                r["missing"] += 1
                continue
            try:
                got = reindex(k, os_[k], n, perm)
            except (TypeError, ValueError) as e:
                raise BadInput("sample %d %s: %s" % (idx, k, e))
            diff = [abs(a - b) if math.isfinite(a) else math.inf for a, b in zip(got, ref[k])]
            e = max(diff) if diff else 0.0
            scale = max((abs(b) for b in ref[k]), default=0.0)
            rel = e / scale if scale > 0 else (0.0 if e == 0 else math.inf)
            if r["where"] is None or e > r["abs"]:
                flat = diff.index(e) if diff else 0
                cols = shapes(n)[k][1]
                r["where"] = (idx, flat // cols, flat % cols)
            r["abs"] = max(r["abs"], e)
            r["rel"] = max(r["rel"], rel)
    ok = True
    for k in QUANTITIES:
        r = rows[k]
        r["ok"] = r["missing"] == 0 and (r["abs"] <= atol or r["rel"] <= tol)
        ok = ok and r["ok"]
    return ok, rows


def format_rows(rows, names):
    lines = ["%-9s %-12s %-12s %-5s %s" % ("quantity", "max_abs", "max_rel", "ok", "worst at")]
    for k in QUANTITIES:
        r = rows[k]
        if r["missing"]:
            lines.append("%-9s %-12s %-12s %-5s missing in %d samples"
                         % (k, "-", "-", "NO", r["missing"]))
            continue
        where = ""
        if r["where"] is not None:
            si, i, j = r["where"]
            jr, jc = JOINT_AXES[k]
            if jr and jc:
                label = "[%s, %s]" % (names[i], names[j])
            elif jc:
                label = "[row %d, %s]" % (i, names[j]) if k == "jacobian" else "[%s]" % names[j]
            else:
                label = "[%d]" % (i * shapes(len(names))[k][1] + j)
            where = "sample %d %s" % (si, label)
        lines.append("%-9s %-12.3e %-12.3e %-5s %s"
                     % (k, r["abs"], r["rel"], "yes" if r["ok"] else "NO", where))
    return "\n".join(lines)


def as_output(fx, order=None):
    names = fx["joint_names"]
    n = len(names)
    if order is None:
        new = list(names)
    elif order == "reverse":
        new = list(reversed(names))
    else:
        new = order.split(",")
    perm = permutation(new, names)  # perm[i] = fixture index of output joint i
    samples = []
    for s in fx["samples"]:
        ref = reference_quantities(fx, s)
        ref["fd_qdd"] = [float(x) for x in s["aba_qdd"]]
        samples.append({k: reindex(k, ref[k], n, perm) for k in QUANTITIES})
    return {"joint_names": new, "samples": samples}


def write_json(obj, path):
    text = json.dumps(obj, indent=1)
    if path in (None, "-"):
        sys.stdout.write(text + "\n")
    else:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description="Check kinodyn eval output against a Pinocchio fixture.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("to-input", help="fixture -> kinodyn eval --input file")
    p.add_argument("fixture")
    p.add_argument("-o", "--output", default="-")
    p.add_argument("--no-tau", action="store_true", help="leave tau out (no fd_qdd then)")
    p.add_argument("--urdf-out", help="also write the URDF text the fixture was made from")
    p = sub.add_parser("compare", help="fixture vs kinodyn eval output")
    p.add_argument("fixture")
    p.add_argument("eval_output")
    p.add_argument("--tol", type=float, default=1e-9, help="relative tolerance (default 1e-9)")
    p.add_argument("--atol", type=float, default=1e-12, help="absolute tolerance (default 1e-12)")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p = sub.add_parser("as-output", help="fixture's own numbers in the eval output format")
    p.add_argument("fixture")
    p.add_argument("-o", "--output", default="-")
    p.add_argument("--order", help="'reverse' or a comma-separated joint order")
    args = ap.parse_args(argv)
    try:
        fx = load_json(args.fixture)
        if args.cmd == "to-input":
            write_json(to_input(fx, with_tau=not args.no_tau), args.output)
            if args.urdf_out:
                with open(args.urdf_out, "w", encoding="utf-8") as f:
                    f.write(urdf_text(fx))
            return 0
        if args.cmd == "as-output":
            write_json(as_output(fx, args.order), args.output)
            return 0
        out = load_json(args.eval_output)
        ok, rows = compare(fx, out, args.tol, args.atol)
    except BadInput as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({"ok": ok, "quantities": rows}, indent=1))
    else:
        print("%s (ee %s, %d samples) vs %s" % (fx["robot"], fx["ee_frame"], len(fx["samples"]),
                                                args.eval_output))
        print(format_rows(rows, fx["joint_names"]))
        print("PASS" if ok else "FAIL (tol rel %g / abs %g)" % (args.tol, args.atol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
