#!/usr/bin/env python3
"""The batch table of tools/peer-bench/batch.sh.

    batch_table.py OUT_DIR [--markdown FILE]

OUT_DIR holds env.json and round-*/ folders, each with criterion/ (the
groups `panda_batch_4096/<function>` of generated-example's bench `batch`)
and pinocchio.json (pinocchio/parallel.py). Every number is the lowest of
the rounds' medians, in ns per configuration (criterion's median time of one
iteration over the 4096 configurations, divided by 4096). Throughput ratios
are the scalar loop's time over the variant's (higher = faster); "2 threads
vs 1" is `par_run` on a pool of one thread over `par_run` on a pool of two.
Standard library only.
"""
import argparse
import glob
import json
import os

COUNT = 4096
FUNCTIONS = ["inverse_dynamics", "fk_jacobian", "mass_matrix", "forward_dynamics"]
PINOCCHIO = {"inverse_dynamics": "rnea", "forward_dynamics": "aba"}


def criterion_round(path):
    """{(function, variant): median ns per configuration}."""
    out = {}
    for bench in glob.glob(os.path.join(path, "**", "new", "benchmark.json"), recursive=True):
        with open(bench) as f:
            b = json.load(f)
        with open(os.path.join(os.path.dirname(bench), "estimates.json")) as f:
            e = json.load(f)
        function = b["group_id"].rpartition("/")[2]
        count = (b.get("throughput") or {}).get("Elements", COUNT)
        out[(function, b["function_id"])] = e["median"]["point_estimate"] / count
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--markdown")
    args = ap.parse_args()
    rounds = sorted(glob.glob(os.path.join(args.out, "round-*")))
    best, spread = {}, {}
    for r in rounds:
        values = criterion_round(os.path.join(r, "criterion"))
        with open(os.path.join(r, "pinocchio.json")) as f:
            pin = json.load(f)
        for key, ns in pin["ns_per_config"].items():
            values[("pinocchio", key)] = ns
        for key, ns in values.items():
            best[key] = min(best.get(key, ns), ns)
            spread.setdefault(key, []).append(ns)
    with open(os.path.join(args.out, "env.json")) as f:
        env = json.load(f)

    def ns(x):
        return f"{x:.1f}" if x < 100 else f"{x:.0f}"

    def cell(function, variant, base):
        v = best.get((function, variant))
        if v is None:
            return "—"
        return f"{ns(v)} ({base / v:.1f}x)" if base else ns(v)

    lines = [
        f"- CPU: {env['cpu']} ({env['cores']} cores); {env['date']}; rounds: {len(rounds)}; "
        f"load average during the rounds: {env['load']}",
        f"- {env['rustc']}, RUSTFLAGS=\"{env['rustflags']}\"; kinodyn {env['kinodyn']}",
        "",
        "Panda, 4096 configurations: ns per configuration, and in parentheses the "
        "throughput against the scalar loop",
        "",
        "| function | scalar loop | `run`, 4 lanes | `run`, 8 lanes | `par_run`, 8 lanes, 1 thread "
        "| `par_run`, 8 lanes, 2 threads | 2 threads vs 1 | 8 lanes, kernel only |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for function in FUNCTIONS:
        base = best.get((function, "scalar"))
        one, two = best.get((function, "batch8_par1")), best.get((function, "batch8_par2"))
        cores = f"{one / two:.2f}x" if one and two else "—"
        lines.append(
            f"| `{function}` | {cell(function, 'scalar', None)} | {cell(function, 'batch4', base)} "
            f"| {cell(function, 'batch8', base)} | {cell(function, 'batch8_par1', base)} "
            f"| {cell(function, 'batch8_par2', base)} | {cores} "
            f"| {cell(function, 'batch8_lanes_only', base)} |"
        )
    f32_rows = [f for f in FUNCTIONS if (f"{f}_f32", "scalar") in best]
    if f32_rows:
        lines += [
            "",
            "`f32` (`scalar = f32`), the same samples rounded: ns per configuration, in "
            "parentheses the throughput against the `f32` scalar loop and against the `f64` one",
            "",
            "| function | `f32` scalar loop | `run`, 8 lanes of `f32` |",
            "|---|---:|---:|",
        ]
        for function in f32_rows:
            one = best[(f"{function}_f32", "scalar")]
            eight = best.get((f"{function}_f32", "batch8"))
            f64 = best.get((function, "scalar"))
            cell8 = (
                f"{ns(eight)} ({one / eight:.1f}x; {f64 / eight:.1f}x)" if eight and f64 else "—"
            )
            lines.append(f"| `{function}` | {ns(one)} ({f64 / one:.2f}x the `f64` loop) | {cell8} |")
    lines += [
        "",
        "Pinocchio's parallel path (`ModelPool`, `rneaInParallel`/`abaInParallel`, pin "
        "wheel), same 4096-configuration batch: ns per configuration, and in parentheses "
        "how many times kinodyn's `par_run` (8 lanes) with the same number of threads is faster",
        "",
        "| Pinocchio | 1 thread | 2 threads | 2 threads vs 1 |",
        "|---|---:|---:|---:|",
    ]
    for function, algorithm in PINOCCHIO.items():
        p1, p2 = best.get(("pinocchio", f"{algorithm}/1")), best.get(("pinocchio", f"{algorithm}/2"))
        k1, k2 = best.get((function, "batch8_par1")), best.get((function, "batch8_par2"))
        if p1 is None or p2 is None:
            continue
        c1 = f"{ns(p1)} ({p1 / k1:.0f}x)" if k1 else ns(p1)
        c2 = f"{ns(p2)} ({p2 / k2:.0f}x)" if k2 else ns(p2)
        lines.append(f"| `{algorithm}InParallel` (vs `{function}`) | {c1} | {c2} | {p1 / p2:.2f}x |")
    worst = max(
        (max(v) / min(v) - 1 for v in spread.values() if len(v) > 1 and min(v) > 0), default=0.0
    )
    lines += ["", f"Noise: over the rounds the slowest median was at most {worst * 100:.0f}% above the best."]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
