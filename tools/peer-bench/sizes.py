#!/usr/bin/env python3
"""Machine code of each generated function in a peer-bench binary.

    tools/peer-bench/sizes.py BINARY [--robot panda] [--json OUT]

Reads the symbols of `kinodyn_peer_bench::<robot>::<Robot>::<function>`
with `nm -S -C` and disassembles each with `objdump -d` (binutils; no
`cargo asm`). Prints per function: bytes of machine code, instructions, how
many of them are floating-point multiplies, adds/subtracts and fused
multiply-adds (scalar `sd` or packed `pd` forms), and how many touch the
stack (an operand based on `rsp` or `rbp`: spills, reloads and stack
arguments). Compare the bytes with the L1 instruction cache (`lscpu`).
"""

import argparse
import json
import re
import subprocess

SYMBOL = re.compile(r"^([0-9a-f]+) ([0-9a-f]+) [Tt] kinodyn_peer_bench::(\w+)::(\w+)::(\w+)$")


def functions(binary, robot):
    out = subprocess.run(["nm", "-S", "-C", binary], capture_output=True, text=True, check=True).stdout
    found = {}
    for line in out.splitlines():
        m = SYMBOL.match(line)
        if m and m.group(3) == robot:
            found[m.group(5)] = (int(m.group(1), 16), int(m.group(2), 16))
    return found


def census(binary, start, size):
    out = subprocess.run(
        ["objdump", "-d", "--no-show-raw-insn", f"--start-address={start:#x}",
         f"--stop-address={start + size:#x}", binary],
        capture_output=True, text=True, check=True).stdout
    counts = {"instructions": 0, "mul": 0, "add": 0, "fma": 0, "stack": 0}
    for line in out.splitlines():
        parts = line.split("\t")
        if len(parts) < 2 or not re.match(r"^\s*[0-9a-f]+:$", parts[0]):
            continue
        insn = parts[1].strip()
        if not insn:
            continue
        counts["instructions"] += 1
        op = insn.split()[0]
        if re.match(r"^v?fn?m(add|sub)\d+[sp][ds]$", op):
            counts["fma"] += 1
        elif re.match(r"^v?mul[sp][ds]$", op):
            counts["mul"] += 1
        elif re.match(r"^v?(add|sub)[sp][ds]$", op):
            counts["add"] += 1
        if re.search(r"\(%r[sb]p\)|\[r[sb]p", insn):
            counts["stack"] += 1
    return counts


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("--robot", default="panda")
    ap.add_argument("--json")
    args = ap.parse_args()
    rows = {}
    for name, (start, size) in sorted(functions(args.binary, args.robot).items(), key=lambda kv: kv[1][1]):
        rows[name] = dict(bytes=size, **census(args.binary, start, size))
    print("| function | bytes | instructions | mul | add/sub | fma | stack operands |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in rows.items():
        print(f"| `{name}` | {r['bytes']} | {r['instructions']} | {r['mul']} | {r['add']} | {r['fma']} | {r['stack']} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
