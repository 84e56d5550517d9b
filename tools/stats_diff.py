#!/usr/bin/env python3
"""Operation counts of two kinodyn binaries side by side.

    tools/stats_diff.py OLD_KINODYN NEW_KINODYN

Runs `kinodyn stats URDF --ee EE --json` with both binaries on the bundled
robots and every synthetic fixture, and prints one row per function whose
counts differ (and the functions only one of them generates), then the
totals. Exit status 1 when any function present in both got more expensive.
"""
import glob
import json
import subprocess
import sys

ROBOTS = [
    ("robots/panda.urdf", "panda_hand_tcp"),
    ("robots/ur5.urdf", "tool0"),
    ("robots/double_pendulum_continuous.urdf", "link2"),
] + [(p, "ee") for p in sorted(glob.glob("tests/fixtures/synthetic/*.urdf"))]
KEYS = ["add", "mul", "div", "sqrt", "sin_cos", "total"]


def stats(binary, urdf, ee):
    out = subprocess.run([binary, "stats", urdf, "--ee", ee, "--json"],
                         check=True, capture_output=True, text=True).stdout
    return {f["name"]: f for f in json.loads(out)["functions"]}


def main():
    old_bin, new_bin = sys.argv[1:3]
    worse = False
    totals = [0, 0]
    print("| robot | function | old (add/mul/div/sqrt/sin_cos = total) | new |")
    print("|---|---|---|---|")
    for urdf, ee in ROBOTS:
        old, new = stats(old_bin, urdf, ee), stats(new_bin, urdf, ee)
        name = urdf.split("/")[-1].removesuffix(".urdf")
        for fn in sorted(set(old) | set(new), key=lambda f: list(new).index(f) if f in new else -1):
            a, b = old.get(fn), new.get(fn)
            fmt = lambda s: "—" if s is None else "{add}/{mul}/{div}/{sqrt}/{sin_cos} = {total}".format(**s)
            if a is not None and b is not None:
                totals[0] += a["total"]
                totals[1] += b["total"]
                if b["total"] > a["total"]:
                    worse = True
            if a is None or b is None or any(a[k] != b[k] for k in KEYS):
                print(f"| {name} | {fn} | {fmt(a)} | {fmt(b)} |")
    print(f"\nTotal over the functions both generate: {totals[0]} -> {totals[1]}")
    sys.exit(1 if worse else 0)


if __name__ == "__main__":
    main()
