#!/usr/bin/env python3
"""The scaling table (issue #13) from a scaling.sh output folder.

    scaling_table.py OUT [--markdown FILE]

Reads OUT/robots.json and OUT/env.json (written by scaling.sh and
`kinodyn-scaling export`), OUT/check_<robot>.txt (the cross-checks), and per
round OUT/round-<k>/rust_<robot>_timings.json (kinodyn generated and
reference) and OUT/round-<k>/pinocchio_<robot>_timings.json. Each ns figure
is the lowest of the rounds' medians (each median: of the batches' per-call
means); each ratio is of those figures, and in parentheses the range of the
same ratio computed within each round (both engines timed side by side in
that round). For H and forward dynamics Pinocchio is timed in both of its
conventions (LOCAL, its default, and WORLD); the ratio is against the faster.
Standard library only.
"""
import argparse
import glob
import json
import os
import sys

FUNCTIONS = [
    ("fk_jacobian", "`fk_jacobian` (pose and J of `ee`)",
     "Pinocchio: `computeFrameJacobian(LOCAL_WORLD_ALIGNED)` (it leaves `oMf[frame]` too); "
     "reference: `compute_jacobian` + the frame pose from its workspace"),
    ("inverse_dynamics", "τ = `inverse_dynamics`",
     "Pinocchio: `rnea`; reference: `compute_inverse_dynamics`"),
    ("mass_matrix", "H = `mass_matrix`",
     "Pinocchio: `crba` (upper triangle only), LOCAL and WORLD conventions; "
     "reference: `compute_mass_matrix`; kinodyn writes all n² entries"),
    ("forward_dynamics", "forward dynamics",
     "Pinocchio: `aba`, LOCAL and WORLD conventions; reference: `compute_forward_dynamics`"),
]
# Pinocchio's second convention, timed as an extra row by pinocchio/scaling.cpp.
WORLD = {"mass_matrix": "mass_matrix_world", "forward_dynamics": "forward_dynamics_world"}


def ns(x):
    if x is None:
        return "—"
    if x >= 1e5:
        return f"{x / 1000:,.0f} µs"
    if x >= 1e4:
        return f"{x / 1000:.1f} µs"
    if x >= 100:
        return f"{x:,.0f}"
    return f"{x:.1f}"


def ratio(x):
    return f"{x:.2g}x" if x < 10 else f"{x:.0f}x"


def ratio_cell(best, per_round):
    lo, hi = min(per_round), max(per_round)
    if len(per_round) == 1:
        return ratio(best)
    return f"{ratio(best)} ({lo:.2g}–{hi:.2g})" if hi < 10 else f"{ratio(best)} ({lo:.0f}–{hi:.0f})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--markdown", default=None, help="also write the table to this file")
    args = ap.parse_args()
    robots = json.load(open(os.path.join(args.out, "robots.json")))
    env = json.load(open(os.path.join(args.out, "env.json")))
    rounds = sorted(glob.glob(os.path.join(args.out, "round-*")),
                    key=lambda d: int(d.rsplit("-", 1)[1]))
    if not rounds:
        print("error: no round-* folder", file=sys.stderr)
        return 2

    # timings[robot][engine][function] = [median per round]
    timings = {}
    for r in robots:
        name = r["name"]
        t = {"generated": {}, "looped": {}, "reference": {}, "pinocchio": {}}
        for d in rounds:
            rust = json.load(open(os.path.join(d, f"rust_{name}_timings.json")))
            pin = json.load(open(os.path.join(d, f"pinocchio_{name}_timings.json")))
            for f, _, _ in FUNCTIONS:
                for engine in ("generated", "looped", "reference"):
                    if engine in rust[f]:
                        t[engine].setdefault(f, []).append(rust[f][engine]["median_ns"])
                t["pinocchio"].setdefault(f, []).append(pin[f]["median_ns"])
                if f in WORLD:
                    t["pinocchio"].setdefault(WORLD[f], []).append(pin[WORLD[f]]["median_ns"])
        timings[name] = t

    lines = []
    w = lines.append
    w(f"- CPU: {env['cpu']} ({env['cores']} cores); {env['date']}; "
      f"{env['rounds']} rounds of {env['measure_ms']} ms per function and engine; "
      f"load average (1 min) at each round's start and at the end: {env['loads']}")
    w(f"- Rust: {env['rustc']}, RUSTFLAGS=\"{env['rustflags']}\", release; "
      f"C++: {env['gxx']}, {env['gxx_flags']}")
    w(f"- kinodyn {env['kinodyn']}, emission `{env['emission']}`; Pinocchio {env['pin']} "
      f"(algorithms compiled from the headers into the harness)")
    w(f"- Whole run: {env['elapsed_s']} s (of which cargo build {env['cargo_build_s']} s)")
    spreads = []
    for name, t in timings.items():
        for engine, fs in t.items():
            for f, v in fs.items():
                spreads.append((max(v) / min(v) - 1, f"{name}/{f}/{engine}"))
    spreads.sort()
    if len(rounds) > 1:
        w(f"- Noise: over the rounds the slowest round's median was typically "
          f"{100 * spreads[len(spreads) // 2][0]:.0f}% above the best one, at worst "
          f"{100 * spreads[-1][0]:.0f}% ({spreads[-1][1]})")
    w("")
    w("ns per call (best round's median); ratios = how many times slower than kinodyn "
      "generated (in parentheses: the range of that ratio over the rounds, each round "
      "timing both side by side). Form: how the generated function was emitted "
      "(`Emission::Auto`); looped: the same robot generated with `Emission::Looped`, "
      "timed in the same process where the form is unrolled.")
    behind = []
    for f, title, what in FUNCTIONS:
        w("")
        w(f"**{title}** — {what}")
        w("")
        world = f in WORLD
        has_looped = f != "fk_jacobian"
        head = "| robot | DoF | form | generated |"
        rule = "|---|---:|---|---:|"
        if has_looped:
            head += " looped |"
            rule += "---:|"
        head += " reference |"
        rule += "---:|"
        if world:
            head += " Pinocchio LOCAL | Pinocchio WORLD |"
            rule += "---:|---:|"
        else:
            head += " Pinocchio |"
            rule += "---:|"
        w(head + " reference / generated | Pinocchio / generated |")
        w(rule + "---:|---:|")
        for r in robots:
            name, t = r["name"], timings[r["name"]]
            g, ref, pin = t["generated"][f], t["reference"][f], t["pinocchio"][f]
            form = r["functions"][f]["form"]
            label = name
            if f == "fk_jacobian" and r["branching"] > 0:
                label += f" (ee depth {r['ee_depth']})"
            cells = [label, str(r["dof"]), form, ns(min(g))]
            if has_looped:
                lp = t["looped"].get(f)
                cells.append(ns(min(lp)) if lp else "(the same)")
            cells.append(ns(min(ref)))
            ref_cell = ratio_cell(min(ref) / min(g), [a / b for a, b in zip(ref, g)])
            if world:
                pw = t["pinocchio"][WORLD[f]]
                per_round = [min(a, b) for a, b in zip(pin, pw)]
                pin_best = min(min(pin), min(pw))
                cells += [ns(min(pin)), ns(min(pw))]
            else:
                per_round = pin
                pin_best = min(pin)
                cells.append(ns(min(pin)))
            pin_cell = ratio_cell(pin_best / min(g), [a / b for a, b in zip(per_round, g)])
            w("| " + " | ".join(cells + [ref_cell, pin_cell]) + " |")
            pin_ratio = pin_best / min(g)
            if pin_ratio <= 1.0:
                behind.append(f"{name} {f}: Pinocchio {pin_ratio:.2f}x (Pinocchio faster or equal)")
            if min(ref) / min(g) <= 1.0:
                behind.append(f"{name} {f}: reference {min(ref) / min(g):.2f}x (reference faster or equal)")
    w("")
    if behind:
        w("Where kinodyn generated is NOT ahead: " + "; ".join(behind) + ".")
    else:
        w("kinodyn generated is ahead of the reference and of Pinocchio (its faster convention) "
          "in every row.")
    w("")
    w("The robots (`kinodyn::synthetic::random_urdf`, tools/peer-bench/scaling/robots.rs): "
      "generated source size (main build / looped variant) and the cost line of each "
      "unrolled function (looped functions have none):")
    w("")
    w("| robot | DoF | ee depth | source | `fk_jacobian` | τ | H | forward dynamics |")
    w("|---|---:|---:|---:|---|---|---|---|")
    for r in robots:
        cells = [r["name"], str(r["dof"]), str(r["ee_depth"]),
                 f"{r['source_bytes'] / 1e6:.2f} MB / {r['looped_source_bytes'] / 1e6:.2f} MB"]
        for f, _, _ in FUNCTIONS:
            fn = r["functions"][f]
            cells.append(fn["form"] + (f": {fn['cost']}" if fn["cost"] else ""))
        w("| " + " | ".join(cells) + " |")
    w("")
    w("Cross-checks before timing (worst |a − b| / max(1, |b|) over the 64 inputs):")
    w("")
    w("| robot | generated vs reference (kinodyn::check) | looped variant vs reference | "
      "Pinocchio vs generated | Pinocchio vs looped variant |")
    w("|---|---:|---:|---|---|")
    for r in robots:
        name = r["name"]
        gr = max(r["check_vs_reference"].values())
        lr = max(r["looped_check_vs_reference"].values())
        checks = open(os.path.join(args.out, f"check_{name}.txt")).read().splitlines()[:2]
        pins = [c.split(": ", 2)[-1] for c in checks]
        w(f"| {name} | {gr:.1e} | {lr:.1e} | {pins[0]} | {pins[1]} |")
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
