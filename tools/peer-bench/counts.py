#!/usr/bin/env python3
"""Operation counts of the generated functions, from a generated file's header.

    counts.py GENERATED.rs -o counts.json

The header (written by kinodyn-codegen) has lines like
`//   fk                 50 add, 101 mul, 0 div, 0 sqrt, 7 sin_cos`.
"""
import argparse
import json
import re

LINE = re.compile(r"^//\s+(\w+)\s+(\d+) add, (\d+) mul, (\d+) div, (\d+) sqrt, (\d+) sin_cos")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("generated")
    ap.add_argument("-o", "--out", required=True)
    args = ap.parse_args()
    counts = {}
    with open(args.generated) as f:
        for line in f:
            if not line.startswith("//"):
                break
            m = LINE.match(line)
            if m:
                counts[m.group(1)] = dict(zip(["add", "mul", "div", "sqrt", "sin_cos"], map(int, m.groups()[1:])))
    if not counts:
        raise SystemExit(f"error: no operation counts in the header of {args.generated}")
    with open(args.out, "w") as f:
        json.dump(counts, f, indent=1)


if __name__ == "__main__":
    main()
