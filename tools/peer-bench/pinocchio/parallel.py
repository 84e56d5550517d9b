"""Pinocchio's own parallel path over a batch of configurations.

    python parallel.py URDF OUT.json [--count 4096] [--threads 1,2] [--rounds 30]

Times `pinocchio.rneaInParallel` and `pinocchio.abaInParallel` (a
`ModelPool`, OpenMP inside the pin wheel's precompiled library) over COUNT
random configurations (q within the joint limits, q̇, q̈ in [-2, 2], τ in
[-10, 10], as `kinodyn::Samples::random`), once per thread count, and
writes the best of ROUNDS calls as ns per configuration. One Python call
covers the whole batch, so the interpreter's cost (a few µs) is spread over
the COUNT configurations. Before timing, the parallel results are held
against the serial `rnea`/`aba` on every configuration, |a - b| / max(1, |b|)
<= 1e-9 (`rnea` agrees to the bit, `abaInParallel` to about 1e-12; the peer
benchmark checks `rnea`/`aba` themselves against
kinodyn's generated code).
"""

import argparse
import json
import time

import numpy as np
import pinocchio as pin


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("urdf")
    ap.add_argument("out")
    ap.add_argument("--count", type=int, default=4096)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--rounds", type=int, default=30)
    args = ap.parse_args()

    model = pin.buildModelFromUrdf(args.urdf)
    if model.nq != model.nv:
        raise SystemExit("parallel.py: only joints with nq = nv (no continuous joints)")
    threads = [int(t) for t in args.threads.split(",")]
    rng = np.random.default_rng(20240607)
    n = args.count
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    q = np.asfortranarray(rng.uniform(lower[:, None], upper[:, None], (model.nq, n)))
    v = np.asfortranarray(rng.uniform(-2, 2, (model.nv, n)))
    a = np.asfortranarray(rng.uniform(-2, 2, (model.nv, n)))
    tau = np.asfortranarray(rng.uniform(-10, 10, (model.nv, n)))
    pool = pin.ModelPool(model, max(threads))

    out = np.zeros((model.nv, n), order="F")
    data = model.createData()
    algorithms = {
        "rnea": (pin.rneaInParallel, pin.rnea, (q, v, a)),
        "aba": (pin.abaInParallel, pin.aba, (q, v, tau)),
    }
    result = {"count": n, "pin": pin.__version__, "ns_per_config": {}}
    for name, (parallel, serial, inputs) in algorithms.items():
        parallel(max(threads), pool, *inputs, out)
        want = np.column_stack([serial(model, data, *(x[:, i] for x in inputs)) for i in range(n)])
        worst = float(np.max(np.abs(out - want) / np.maximum(1.0, np.abs(want))))
        if not worst <= 1e-9:
            raise SystemExit(f"parallel.py: {name}InParallel differs from {name} by {worst}")
        result[f"{name}_vs_serial"] = worst
        for t in threads:
            best = float("inf")
            for _ in range(args.rounds):
                start = time.perf_counter()
                parallel(t, pool, *inputs, out)
                best = min(best, time.perf_counter() - start)
            result["ns_per_config"][f"{name}/{t}"] = best / n * 1e9
            print(f"{name}InParallel, {t} thread(s): {best / n * 1e9:.1f} ns per configuration")
    with open(args.out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
