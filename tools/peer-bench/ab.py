#!/usr/bin/env python3
"""Side-by-side timings of several builds of the peer-bench binary.

    tools/peer-bench/ab.py [--rounds 3] [--filter 'panda/.*/generated'] NAME=BINARY...

Each BINARY is a criterion executable of `rust/benches/peers.rs` (from
`cargo bench --no-run`, one per variant: flags, generator revision). The
binaries run one after another, round after round (A B C, A B C, ...), so
that load from other processes falls on every variant alike; each one runs
in its own scratch folder (its criterion state never mixes with another's).
Prints, per benchmark id, each variant's best median over the rounds and its
ratio to the first variant (below 1: faster than the first), and the load
average before each round.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

TIME = re.compile(r"^(\S+)\s*\n?\s*time:\s+\[\S+ \S+ (\S+) (\S+) ", re.M)
UNIT = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6, "s": 1e9}


def parse(text):
    out = {}
    for m in TIME.finditer(text):
        out[m.group(1)] = float(m.group(2)) * UNIT[m.group(3)]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--filter", default="panda/.*/generated")
    ap.add_argument("--measure-ms", default="1000")
    ap.add_argument("variants", nargs="+", help="NAME=BINARY")
    args = ap.parse_args()
    variants = [v.split("=", 1) for v in args.variants]
    best = {name: {} for name, _ in variants}
    env = dict(os.environ, PEER_BENCH_MEASURE_MS=args.measure_ms)
    for r in range(args.rounds):
        for name, binary in variants:
            load = open("/proc/loadavg").read().split()[0]
            print(f"round {r + 1}, {name}: load {load}", file=sys.stderr)
            with tempfile.TemporaryDirectory() as scratch:
                run = subprocess.run(
                    [os.path.abspath(binary), "--bench", "--noplot", args.filter],
                    cwd=scratch, env=env, capture_output=True, text=True, check=True)
            for key, ns in parse(run.stdout).items():
                best[name][key] = min(ns, best[name].get(key, float("inf")))
    names = [n for n, _ in variants]
    keys = sorted(set().union(*[set(b) for b in best.values()]),
                  key=lambda k: list(best[names[0]]).index(k) if k in best[names[0]] else 1e9)
    head = "| benchmark | " + " | ".join(names) + " | " + " | ".join(f"{n}/{names[0]}" for n in names[1:]) + " |"
    print(head)
    print("|---" * (1 + 2 * len(names) - 1) + "|")
    for k in keys:
        ts = [best[n].get(k) for n in names]
        cells = [f"{t:.1f}" if t is not None else "—" for t in ts]
        ratios = [f"{t / ts[0]:.3f}" if t and ts[0] else "—" for t in ts[1:]]
        print(f"| `{k}` | " + " | ".join(cells) + " | " + " | ".join(ratios) + " |")


if __name__ == "__main__":
    main()
