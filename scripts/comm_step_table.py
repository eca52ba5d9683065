#!/usr/bin/env python3
"""Accuracy and cost of `curvebridge cosim` on the shipped system against the
communication step (docs/cosim.md, "Any communication step").

    python3 scripts/comm_step_table.py BIN FMU_DIR [--steps 1,2,5,10,20] [--masters 0,1,2,3] [--runs 1]

FMU_DIR is what `curvebridge fmu --out FMU_DIR` wrote (system.ssp, bridge.fmu). The
reference is `curvebridge simulate` of the same case (`--bridge` the bridge FMU's default
bridge, R400, 80 km/h, FRA class 5, seed 1, dt 1 ms).
For every step and master (Jacobi with quadratic, linear and no input extrapolation, the
iterative master) it prints the worst deviation of the bridge's peak
displacements and the train's safety peaks from simulate's, of the bridge's peak deck
accelerations from those of the iterative master at 1 ms (simulate filters them with a
zero-phase low-pass after the run, the FMU with a causal one while running), and the
best wall and CPU time (user + sys of the child) of `--runs` runs of the whole command.
"""

import argparse
import csv
import json
import resource
import subprocess
import time
import zipfile
from pathlib import Path


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return r.stdout, wall, cpu


def packed_bridge(fmu_dir):
    """The bridge FMU's default bridge: R400, or the inventory bridge `fmu --bridge` packed."""
    with zipfile.ZipFile(fmu_dir / "bridge.fmu") as z:
        return json.loads(z.read("resources/interface.json"))["bridge_id"]


def reference_peaks(sim):
    """simulate's peaks under the cosim column names, in SI units, by group."""
    disp, acc = {}, {}
    for s in sim["spans"]:
        i = s["index"]
        disp[f"bridge.span[{i}].midspan_lateral_disp_peak"] = 1e-3 * max(
            abs(s["midspan_lateral_disp_max_mm"]), abs(s["midspan_lateral_disp_min_mm"]))
        disp[f"bridge.span[{i}].midspan_vertical_disp_peak"] = 1e-3 * s["midspan_vertical_disp_max_abs_mm"]
        acc[f"bridge.span[{i}].midspan_lateral_acc_peak"] = s["midspan_lateral_acc_max_abs_m_per_s2"]
        acc[f"bridge.span[{i}].midspan_vertical_acc_peak"] = s["midspan_vertical_acc_max_abs_m_per_s2"]
    for p in sim["piers"]:
        i = p["index"]
        disp[f"bridge.pier[{i}].top_lateral_disp_peak"] = 1e-3 * max(
            abs(p["top_lateral_disp_max_mm"]), abs(p["top_lateral_disp_min_mm"]))
    s = sim["safety"]
    safety = {
        "train.train.derailment_coefficient_peak": s["derailment_coefficient"],
        "train.train.wheel_unloading_peak": s["wheel_unloading_ratio"],
        "train.train.wheelset_lateral_force_peak": 1e3 * s["wheelset_lateral_force_kn"],
        "train.train.carbody_lateral_acc_peak": s["carbody_lateral_acc_m_per_s2"],
        "train.train.carbody_vertical_acc_peak": s["carbody_vertical_acc_m_per_s2"],
    }
    return {"disp": disp, "acc": acc, "safety": safety}


MASTERS = {
    "jacobi, input derivatives (order 2)": ["--algorithm", "jacobi"],
    "jacobi, input derivatives (order 1)": ["--algorithm", "jacobi", "--extrapolation", "1"],
    "jacobi, held inputs (order 0)": ["--algorithm", "jacobi", "--extrapolation", "0"],
    "iterative (order 1, tol 1e-4)": ["--algorithm", "iterative"],
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("fmu_dir", type=Path)
    ap.add_argument("--steps", default="1,2,5,10,20")
    ap.add_argument("--masters", default=",".join(str(i) for i in range(len(MASTERS))))
    ap.add_argument("--runs", type=int, default=1)
    a = ap.parse_args()
    sim_cmd = [a.bin, "simulate", "--bridge", packed_bridge(a.fmu_dir), "--speed", "80",
               "--irregularity-class", "5", "--seed", "1", "--dt", "0.001", "--json"]
    out, sw, sc = timed(sim_cmd)
    ref = reference_peaks(json.loads(out))
    print(f"simulate: {sw:.2f} s wall, {sc:.2f} s CPU")
    # simulate filters the deck accelerations with a zero-phase low-pass after the run, the
    # bridge FMU's running peaks with the causal one: the acceleration reference is the
    # FMU pair run as simulate couples it (the iterative master at 1 ms).
    out, _, _ = timed([a.bin, "cosim", str(a.fmu_dir / "system.ssp"), "--step", "0.001", "--json",
                       "--output-interval", "1000", *MASTERS["iterative (order 1, tol 1e-4)"]])
    it = {e["name"]: e["last"] for e in json.loads(out)["extremes"]}
    ref["acc"] = {k: it[k] for k in ref["acc"]}
    names = list(MASTERS)
    print("| step (ms) | master | worst peak displacement | worst peak acceleration | worst safety peak | passes per step | wall (s) | CPU (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for step in [float(x) for x in a.steps.split(",")]:
        for m in [names[int(i)] for i in a.masters.split(",")]:
            cmd = [a.bin, "cosim", str(a.fmu_dir / "system.ssp"), "--step", repr(step * 1e-3),
                   "--json", "--output-interval", "1000", *MASTERS[m]]
            best = (1e9, 1e9)
            for _ in range(a.runs):
                try:
                    out, w, c = timed(cmd)
                except RuntimeError as e:
                    out, best = None, str(e).strip().splitlines()[-1][-160:]
                    break
                best = (min(best[0], w), min(best[1], c))
            if out is None:
                print(f"| {step:g} | {m} | failed: {best} | | | | | |", flush=True)
                continue
            rep = json.loads(out)
            last = {e["name"]: e["last"] for e in rep["extremes"]}
            worst = {}
            for group, want in ref.items():
                dev = [(abs(last[k] - v) / abs(v), k) for k, v in want.items() if v != 0]
                worst[group] = max(dev)
            cells = [f"{100 * worst[g][0]:.3g} % ({worst[g][1].split('.', 1)[1]})" for g in ("disp", "acc", "safety")]
            passes = rep["iterations_total"] / rep["steps"]
            print(f"| {step:g} | {m} | {' | '.join(cells)} | {passes:.2f} | {best[0]:.2f} | {best[1]:.2f} |", flush=True)


if __name__ == "__main__":
    main()
