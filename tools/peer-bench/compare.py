#!/usr/bin/env python3
"""Compare two result files in `kinodyn eval` output format (plus optional "nle", "Minv", "Y", "Ag").

    compare.py KINODYN.json PEER.json [--tol 1e-9] [--label NAME] [--require Y ...]

Joint order is mapped by the files' joint_names. Error per scalar:
|peer - kinodyn| / max(1, |kinodyn|) (absolute up to 1, relative above).
Prints the worst error per quantity; exits 1 when one exceeds --tol or is
missing in one file but not the other (quantities missing in both are skipped,
and so are "nle" "Minv" "Y" and "Ag" when only one file has them, unless named by --require).
On a floating base, joint_names are the nv velocity names (the base's six,
then the joints) and every vector and matrix has nv entries per side.
Standard library only.
"""
import argparse
import json
import sys

# quantity -> shape kind: "fixed" (no joint index), "vec" (n), "rows6" (6 x n), "mat" (n x n)
QUANTITIES = {
    "ee_pos": "fixed",
    "ee_rot": "fixed",
    "jacobian": "rows6",
    "jdot_qd": "fixed",
    "H": "mat",
    "C": "mat",
    "g": "vec",
    "tau": "vec",
    "nle": "vec",
    "fd_qdd": "vec",
    # Derivatives, row-major: entry [row * n + col] = d out_row / d in_col.
    "dg_dq": "mat",
    "dtau_dq": "mat",
    "dtau_dqd": "mat",
    "Minv": "mat",
    "dqdd_dq": "mat",
    "dqdd_dqd": "mat",
    "dqdd_dtau": "mat",
    # The regressor Y (tau = Y pi): n rows, ten columns per body, the blocks in
    # joint order; reordering permutes the rows and the blocks.
    "Y": "regressor",
    # The centroidal map A_g (computeCentroidalMap), 6 x nv row-major.
    "Ag": "rows6",
}
# Not in the `kinodyn eval` contract: compared when both files have it.
OPTIONAL = {"nle", "Minv", "Y", "Ag"}
PER_BODY = 10


def reorder(values, kind, perm, n):
    """values in file B's joint order -> file A's order; perm[i] = B index of A joint i."""
    if kind == "fixed":
        return values
    if kind == "vec":
        return [values[perm[i]] for i in range(n)]
    if kind == "rows6":
        return [values[r * n + perm[i]] for r in range(6) for i in range(n)]
    if kind == "regressor":
        return [values[(perm[i] * n + perm[b]) * PER_BODY + p]
                for i in range(n) for b in range(n) for p in range(PER_BODY)]
    return [values[perm[i] * n + perm[j]] for i in range(n) for j in range(n)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kinodyn")
    ap.add_argument("peer")
    ap.add_argument("--tol", type=float, default=1e-9)
    ap.add_argument("--label", default=None)
    ap.add_argument("--require", action="append", default=[],
                    help="an optional quantity that both files must have")
    args = ap.parse_args()
    with open(args.kinodyn) as f:
        a = json.load(f)
    with open(args.peer) as f:
        b = json.load(f)
    names_a, names_b = a["joint_names"], b["joint_names"]
    if sorted(names_a) != sorted(names_b):
        print(f"error: joint names differ: {names_a} vs {names_b}", file=sys.stderr)
        return 2
    n = len(names_a)
    perm = [names_b.index(x) for x in names_a]
    if len(a["samples"]) != len(b["samples"]):
        print("error: sample counts differ", file=sys.stderr)
        return 2
    label = args.label or args.peer
    ok = True
    parts = []
    for q, kind in QUANTITIES.items():
        have_a = all(q in s for s in a["samples"])
        have_b = all(q in s for s in b["samples"])
        if not have_a and not have_b:
            continue
        if have_a != have_b and q in OPTIONAL and q not in args.require:
            parts.append(f"{q} not in both")
            continue
        if have_a != have_b:
            parts.append(f"{q} missing")
            ok = False
            continue
        worst = 0.0
        for sa, sb in zip(a["samples"], b["samples"]):
            va, vb = sa[q], reorder(sb[q], kind, perm, n)
            if len(va) != len(vb):
                print(f"error: {q} has {len(va)} vs {len(vb)} entries", file=sys.stderr)
                return 2
            for x, y in zip(va, vb):
                worst = max(worst, abs(y - x) / max(1.0, abs(x)))
        flag = "" if worst <= args.tol else " (OVER)"
        ok &= worst <= args.tol
        parts.append(f"{q} {worst:.1e}{flag}")
    verdict = "agree" if ok else "DISAGREE"
    print(f"{label}: {verdict} to {args.tol:g} on {len(a['samples'])} samples: " + ", ".join(parts))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
