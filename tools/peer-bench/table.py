#!/usr/bin/env python3
"""Collect the timings of one or more rounds and print the peer table.

    table.py OUT_DIR [--markdown FILE]

OUT_DIR holds env.json, counts_<robot>.json (operation counts of the generated
functions) and round-*/ folders, each with criterion/ (the Rust bench:
kinodyn generated, kinodyn reference, k), pinocchio_<robot>_timings.json and
optionally pinocchio-lib_<robot>_timings.json and casadi_<robot>_timings.json.
Per engine and function, the value shown is the lowest of the rounds' medians
(each round's number is a median ns per call); the spread over rounds is
printed below the table. Ratios are peer / kinodyn generated (higher = kinodyn
faster). Standard library only.
"""
import argparse
import glob
import json
import os
import sys

ROBOTS = ["panda", "ur5", "solo12", "anymal_kinova"]
# Shown in the table's robot headings (floating bases, issue #16).
ROBOT_NOTES = {
    "solo12": "Solo12 on a free flyer (nq 19, nv 18), ee FR_FOOT",
    "anymal_kinova": "ANYmal B + Kinova JACO2 on a free flyer (nq 25, nv 24), ee j2s6s200_end_effector",
}
FUNCTIONS = [
    "fk",
    "jacobian",
    "fk_jacobian",
    "jdot_qd",
    "mass_matrix",
    "coriolis",
    "gravity",
    "inverse_dynamics",
    "nonlinear_effects",
    "forward_dynamics",
    "centroidal_map",
    "gravity_derivatives",
    "inverse_dynamics_derivatives",
    "inverse_mass_matrix",
    "forward_dynamics_derivatives",
    "regressor",
    "base_regressor",
    "adaptive_regressor",
]
# engine key -> column title
ENGINES = [
    ("generated", "kinodyn generated"),
    ("pinocchio", "Pinocchio C++"),
    ("casadi", "CasADi C"),
    ("k", "k"),
    ("reference", "kinodyn reference"),
    ("pinocchio-lib", "Pinocchio (wheel .so)"),
]
RATIO_ENGINES = ["pinocchio", "casadi", "k", "reference"]


def criterion_round(path):
    """{(robot, function, engine): median ns} from a criterion folder."""
    out = {}
    for bench in glob.glob(os.path.join(path, "**", "new", "benchmark.json"), recursive=True):
        with open(bench) as f:
            b = json.load(f)
        with open(os.path.join(os.path.dirname(bench), "estimates.json")) as f:
            e = json.load(f)
        robot = b["group_id"]
        function, _, engine = b["function_id"].partition("/")
        out[(robot, function, engine)] = e["median"]["point_estimate"]
    return out


def harness_round(path):
    out = {}
    for engine in ["pinocchio", "pinocchio-lib", "casadi"]:
        for robot in ROBOTS:
            p = os.path.join(path, f"{engine}_{robot}_timings.json")
            if os.path.exists(p):
                with open(p) as f:
                    for function, t in json.load(f).items():
                        out[(robot, function, engine)] = t["median_ns"]
    return out


def fmt_ns(x):
    if x is None:
        return "—"
    if x < 10:
        return f"{x:.2f}"
    if x < 100:
        return f"{x:.1f}"
    return f"{x:.0f}"


def fmt_ratio(x):
    if x is None:
        return "—"
    if x < 10:
        return f"{x:.1f}x"
    return f"{x:.0f}x"


def load_counts(out, robot):
    """The generated functions' operation counts (counts_<robot>.json), or {}."""
    path = os.path.join(out, f"counts_{robot}.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--markdown", help="also write the table to this file")
    args = ap.parse_args()

    rounds = sorted(glob.glob(os.path.join(args.out, "round-*")))
    if not rounds:
        sys.exit(f"error: no round-*/ in {args.out}")
    per_round = []
    for r in rounds:
        t = criterion_round(os.path.join(r, "criterion"))
        t.update(harness_round(r))
        per_round.append(t)
    keys = set().union(*per_round)
    best = {k: min(t[k] for t in per_round if k in t) for k in keys}
    spread = {
        k: max(t[k] for t in per_round if k in t) / best[k]
        for k in keys
        if sum(k in t for t in per_round) > 1
    }
    env = {}
    if os.path.exists(os.path.join(args.out, "env.json")):
        with open(os.path.join(args.out, "env.json")) as f:
            env = json.load(f)

    present = [(e, title) for e, title in ENGINES if any(k[2] == e for k in keys)]
    ratio_engines = [e for e in RATIO_ENGINES if any(k[2] == e for k in keys)]
    titles = dict(ENGINES)
    lines = []
    timed_robots = [r for r in ROBOTS if any(k[0] == r for k in keys)]
    for robot in timed_robots:
        counts = load_counts(args.out, robot)
        note = f" ({ROBOT_NOTES[robot]})" if robot in ROBOT_NOTES else ""
        lines.append(f"**{robot}**{note} — median ns per call (lower is better); "
                     "ratio = peer time / kinodyn generated time")
        lines.append("")
        head = ["function"] + [t for _, t in present] + [f"vs {titles[e]}" for e in ratio_engines]
        if counts:
            head.append("generated ops (add/mul/div/sqrt/sin_cos)")
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|" + "|".join(["---"] + ["---:"] * (len(head) - 1)) + "|")
        for fn in FUNCTIONS:
            if not any((robot, fn, e) in best for e, _ in present):
                continue  # not timed in this run (PEER_BENCH_ONLY)
            row = [f"`{fn}`"]
            for e, _ in present:
                row.append(fmt_ns(best.get((robot, fn, e))))
            g = best.get((robot, fn, "generated"))
            for e in ratio_engines:
                p = best.get((robot, fn, e))
                row.append(fmt_ratio(p / g) if (p is not None and g) else "—")
            if counts:
                c = counts.get(fn)
                row.append("/".join(str(c[x]) for x in ["add", "mul", "div", "sqrt", "sin_cos"]) if c else "—")
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    table = "\n".join(lines)

    # The compact form (for a top-level README): ns and, in parentheses, the
    # ratio to kinodyn generated; the wheel-library Pinocchio build left out.
    compact = []
    cols = [e for e in ["pinocchio", "casadi", "k", "reference"] if any(k[2] == e for k in keys)]
    for robot in timed_robots:
        counts = load_counts(args.out, robot)
        head = ["function", "kinodyn"] + [titles[e] for e in cols]
        if counts:
            head.append("kinodyn ops (add+mul)")
        compact.append(f"**{robot}** (ns per call; in parentheses: times slower than kinodyn)")
        compact.append("")
        compact.append("| " + " | ".join(head) + " |")
        compact.append("|" + "|".join(["---"] + ["---:"] * (len(head) - 1)) + "|")
        for fn in FUNCTIONS:
            g = best.get((robot, fn, "generated"))
            if g is None:
                continue  # not timed in this run (PEER_BENCH_ONLY)
            row = [f"`{fn}`", fmt_ns(g)]
            for e in cols:
                p = best.get((robot, fn, e))
                row.append("—" if p is None else f"{fmt_ns(p)} ({fmt_ratio(p / g)})")
            if counts:
                c = counts.get(fn)
                row.append(f"{c['add'] + c['mul']}" if c else "—")
            compact.append("| " + " | ".join(row) + " |")
        compact.append("")
    table += "\n\nCompact form:\n\n" + "\n".join(compact)

    # Per round (when there are several): kinodyn generated's median and each
    # ratio in every round, so that the spread of the ratios shows.
    if len(per_round) > 1:
        rounds_lines = []
        for robot in timed_robots:
            head = ["function", "kinodyn generated ns, per round"] + \
                [f"vs {titles[e]}, per round" for e in ratio_engines]
            rounds_lines.append(f"**{robot}**, round by round (ratios: each round's peer / that round's kinodyn)")
            rounds_lines.append("")
            rounds_lines.append("| " + " | ".join(head) + " |")
            rounds_lines.append("|" + "|".join(["---"] * len(head)) + "|")
            for fn in FUNCTIONS:
                gs = [t.get((robot, fn, "generated")) for t in per_round]
                if all(x is None for x in gs):
                    continue
                row = [f"`{fn}`", " / ".join(fmt_ns(x) for x in gs)]
                for e in ratio_engines:
                    rs = [t[(robot, fn, e)] / g for t, g in zip(per_round, gs)
                          if g and (robot, fn, e) in t]
                    row.append(" / ".join(fmt_ratio(x) for x in rs) +
                               (f" ({fmt_ratio(min(rs))}–{fmt_ratio(max(rs))})" if len(rs) > 1 else "")
                               if rs else "—")
                rounds_lines.append("| " + " | ".join(row) + " |")
            rounds_lines.append("")
        table += "\n\nRound by round:\n\n" + "\n".join(rounds_lines)

    notes = []
    if env:
        notes.append(f"CPU: {env.get('cpu', '?')} ({env.get('cores', '?')} cores); "
                     f"{env.get('date', '?')}; rounds: {len(rounds)}; "
                     f"load average during the rounds: {env.get('load', '?')}")
        notes.append(f"Compilers: {env.get('rustc', '?')}, RUSTFLAGS=\"{env.get('rustflags', '')}\"; "
                     f"{env.get('gxx', '?')} and {env.get('gcc', '?')}, -O3 -march=native")
        notes.append(f"Versions: {env.get('versions', '?')}")
        if env.get("only"):
            notes.append(f"Functions timed (PEER_BENCH_ONLY): {env['only']}")
    if spread:
        worst = max(spread.items(), key=lambda kv: kv[1])
        typical = sorted(spread.values())[len(spread) // 2]
        notes.append(f"Noise: over {len(rounds)} rounds the slowest round's median was typically "
                     f"{(typical - 1) * 100:.0f}% above the best one, at worst "
                     f"{(worst[1] - 1) * 100:.0f}% ({'/'.join(worst[0])})")
    text = table + "\n" + "\n".join(f"- {n}" for n in notes) + "\n"
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
