#!/usr/bin/env python3
"""Regenerate fixtures with make_fixture.py and compare them with the stored ones.

    python3 tools/pinocchio/check_against_ref.py [--update] tests/fixtures/pinocchio/*.json

For each fixture the same URDF text (the embedded `urdf.content`, so the check does
not even need the package), ee frame, locked joints, mimic mode, seed and sample
count are fed back through make_fixture, and every field is compared: metadata must
be identical, sample numbers must agree to 1e-12 (and are reported as bit-identical
when they are). checks_max_abs_error is only reported (finite-difference errors
depend on the step and were not part of the reference's stated format).
Exit status 1 when any fixture does not reproduce.

A stored fixture without the fields added to the script later (ADDITIONS: the derivative
fields make_fixture.DERIVATIVE_FIELDS, then the regressor fields make_fixture.REGRESSOR_*)
does not reproduce. With --update such a file is rewritten with the regenerated fixture,
but only when the regenerated fixture with the additions the file lacks (their fields,
conventions and checks) removed is byte for byte the stored file: every earlier value
stays exactly as it was.
"""

import copy
import json
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_fixture  # noqa: E402

TOL = 1e-12


def regenerate(ref):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "robot.urdf")
        with open(path, "w", encoding="utf-8") as f:
            f.write(ref["urdf"]["content"])
        mimic = ref["conventions"]["aba_qdd"] == make_fixture.ABA_MIMIC_CONVENTION
        note = ref["note"]
        if mimic and "Built with Pinocchio mimic=True" in note:
            note = note.split("Built with Pinocchio mimic=True")[0].strip()
        locked = ref["urdf"]["content_locked"]
        keep_prolog = bool(locked) and not locked.lstrip().startswith("<robot")
        fx = make_fixture.make_fixture(
            path, ref["ee_frame"], ref["locked_joints"], len(ref["samples"]),
            ref["generator"]["seed"], ref["robot"], mimic=mimic, note=note,
            keep_prolog=keep_prolog)
    fx.pop("_unrecorded_checks")
    # provenance is not re-derivable from a temp file: take it from the reference
    for k in ("package", "package_version", "package_root", "path"):
        fx["urdf"][k] = ref["urdf"][k]
    return json.loads(make_fixture.dumps(fx))


# What make_fixture gained after the first fixtures, in order: (name, per-sample fields,
# top-level fields, checks). The conventions of the fields are part of each addition.
ADDITIONS = (
    ("derivative", make_fixture.DERIVATIVE_FIELDS, (), make_fixture.DERIVATIVE_CHECKS),
    ("regressor", make_fixture.REGRESSOR_FIELDS, make_fixture.REGRESSOR_FIXTURE_FIELDS,
     make_fixture.REGRESSOR_CHECKS),
)


def missing_additions(ref):
    """The additions a stored fixture lacks (judged by its first per-sample field)."""
    return [a for a in ADDITIONS if a[1][0] not in ref["samples"][0]]


def strip(fx, additions):
    """fx without what make_fixture added for these additions."""
    fx = copy.deepcopy(fx)
    for _, sample_fields, top_fields, checks in additions:
        for k in sample_fields + top_fields:
            fx["conventions"].pop(k, None)
            fx.pop(k, None)
            for s in fx["samples"]:
                s.pop(k, None)
        for k in checks:
            fx["checks_max_abs_error"].pop(k, None)
    return fx


def compare(ref, new):
    problems = []
    for k in ref:
        if k not in new:
            problems.append("missing field %s" % k)
    for k in new:
        if k not in ref:
            problems.append("extra field %s" % k)
    for k in ref:
        if k in ("samples", "checks_max_abs_error", "generator"):
            continue
        if ref[k] != new.get(k):
            problems.append("field %s differs" % k)
    g_ref, g_new = dict(ref["generator"]), dict(new["generator"])
    if g_ref != g_new:
        problems.append("generator differs: %r vs %r" % (g_ref, g_new))
    worst, n_exact, n_total = 0.0, 0, 0
    if len(ref["samples"]) != len(new["samples"]):
        problems.append("sample count differs")
    for a, b in zip(ref["samples"], new["samples"]):
        if list(a) != list(b):
            problems.append("sample fields differ: %r vs %r" % (list(a), list(b)))
            break
        for k in a:
            x, y = np.array(a[k], dtype=float), np.array(b[k], dtype=float)
            if x.shape != y.shape:
                problems.append("sample field %s has length %s vs %s" % (k, x.shape, y.shape))
                continue
            worst = max(worst, float(np.max(np.abs(x - y))) if x.size else 0.0)
            n_exact += int(np.sum(x == y))
            n_total += x.size
    if worst > TOL:
        problems.append("sample numbers differ by up to %.3e" % worst)
    return problems, worst, n_exact, n_total


def update(path, text, new, additions):
    """Rewrites path with new when only these additions are new; True if written."""
    names = " and ".join(a[0] for a in additions)
    if make_fixture.dumps(strip(new, additions)) != text:
        print("    not updated: without the %s fields the regenerated fixture is not byte for "
              "byte the stored file" % names)
        return False
    with open(path, "w", encoding="utf-8") as f:
        f.write(make_fixture.dumps(new))
    print("    updated: %s fields added, the stored text otherwise byte-identical" % names)
    return True


def main(args):
    do_update = "--update" in args
    paths = [a for a in args if a != "--update"]
    bad = 0
    for p in paths:
        with open(p, encoding="utf-8") as f:
            text = f.read()
        ref = json.loads(text)
        new = regenerate(ref)
        missing = missing_additions(ref)
        if do_update and missing and update(p, text, new, missing):
            ref = new
        problems, worst, n_exact, n_total = compare(ref, new)
        status = "OK" if not problems else "MISMATCH"
        print("%s %s: max |diff| %.3e, %d/%d numbers bit-identical" % (
            status, os.path.basename(p), worst, n_exact, n_total))
        ck_ref, ck_new = ref["checks_max_abs_error"], new["checks_max_abs_error"]
        for k in sorted(set(ck_ref) | set(ck_new)):
            print("    check %-40s ref %-12s new %s" % (
                k, "%.3e" % ck_ref[k] if k in ck_ref else "-",
                "%.3e" % ck_new[k] if k in ck_new else "-"))
        if json.dumps(ref, indent=1) == json.dumps(new, indent=1):
            print("    byte-identical JSON")
        for pr in problems:
            print("    " + pr)
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
