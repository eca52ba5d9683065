#!/usr/bin/env python3
"""Decompose a study folder's responses and measure how rough its labels are (issue 12).

Usage: python3 scripts/decompose_study.py OUT_DIR [OUT_DIR ...]   (standard library only)

Reads OUT_DIR/cases/*.json and OUT_DIR/inventory.csv (what `curvebridge study` writes) and
prints Markdown tables:

1. per response and speed, the medians over the cases of max |u| and of the single
   amplitude (max - min)/2 at the governing span or pier, and of the offset share
   |max + min| / 2 / max |u|: 0 for a record symmetric about zero (purely dynamic), 1/2
   or more when it is one-sided (quasi-static curving offset; a record that starts at rest
   with offset q and dynamic amplitude d < q has max = q + d, min = 0, share 1/2);
2. per speed, the share of cases each response governs, exceedances and the mean
   evaluation value;
3. label roughness: bridges whose evaluation value never falls as the speed rises, speed
   steps of two levels or more, and the spread of ln(evaluation value) inside groups of
   identical designs (same features but the speed) at the same speed.
"""
import csv
import glob
import json
import math
import os
import statistics as st
import sys

RESP = [
    ("midspan lateral disp", "midspan_lateral_disp", "mm"),
    ("pier-top lateral disp", "pier_top_lateral_disp", "mm"),
]
ACC = [("deck lateral acc", 2), ("deck vertical acc", 3)]


def governing(peaks, key):
    return max(peaks, key=key) if peaks else None


def load(folder):
    recs = [json.load(open(f)) for f in glob.glob(os.path.join(folder, "cases", "*.json"))]
    inv = {r["id"]: r for r in csv.DictReader(open(os.path.join(folder, "inventory.csv")))}
    return recs, inv


def med(v):
    return st.median(v) if v else float("nan")


def decompose(recs):
    speeds = sorted({r["speed_kmh"] for r in recs})
    print("| response | speed (km/h) | median max abs u | median single amplitude | median offset share |")
    print("|---|---|---|---|---|")
    for label, key, unit in RESP:
        for v in speeds:
            mx, hp, share = [], [], []
            for r in (r for r in recs if r["speed_kmh"] == v):
                p = governing(r["responses"][key], lambda p: max(abs(p["max"]), abs(p["min"])))
                if p is None:
                    continue
                m = max(abs(p["max"]), abs(p["min"])) * 1e3
                mx.append(m)
                hp.append(0.5 * (p["max"] - p["min"]) * 1e3)
                share.append(abs(0.5 * (p["max"] + p["min"])) * 1e3 / m if m > 0 else 0.0)
            print(f"| {label} | {v:g} | {med(mx):.3f} {unit} | {med(hp):.3f} {unit} | {med(share):.2f} |")
    for label, k in ACC:
        for v in speeds:
            a = [r["assessment"]["ratios"][k] * (1.4 if k == 2 else 3.5) for r in recs if r["speed_kmh"] == v]
            print(f"| {label} | {v:g} | {med(a):.3f} m/s² | – | – |")


def value(r):
    lab = r.get("realisations")
    return r["assessment"]["max_ratio"] if not lab else None


def governing_table(recs):
    speeds = sorted({r["speed_kmh"] for r in recs})
    names = ["midspan_lateral_disp", "pier_top_lateral_disp", "lateral_acc", "vertical_acc"]
    print("\n| speed (km/h) | cases | over 100 % | mean evaluation value | governs: midspan / pier / lat acc / vert acc |")
    print("|---|---|---|---|---|")
    for v in speeds + [None]:
        at = [r for r in recs if v is None or r["speed_kmh"] == v]
        over = sum(r["assessment"]["max_ratio"] >= 1.0 for r in at)
        mean = 100 * st.mean(r["assessment"]["max_ratio"] for r in at)
        gov = [sum(r["assessment"]["governing"] == n for r in at) for n in names]
        share = " / ".join(f"{100 * g / len(at):.0f} %" for g in gov)
        print(f"| {'all' if v is None else f'{v:g}'} | {len(at)} | {over} | {mean:.1f} % | {share} |")


def level(x):
    return min(10, int(math.floor(10 * x + 1e-9)))


def roughness(recs, inv):
    by_bridge = {}
    for r in recs:
        by_bridge.setdefault(r["bridge_id"], []).append((r["speed_kmh"], r["assessment"]["max_ratio"]))
    mono, steps, jumps = 0, 0, 0
    for b, vals in by_bridge.items():
        vals.sort()
        ratios = [x for _, x in vals]
        if all(b2 >= a2 for a2, b2 in zip(ratios, ratios[1:])):
            mono += 1
        for a2, b2 in zip(ratios, ratios[1:]):
            steps += 1
            jumps += abs(level(b2) - level(a2)) >= 2
    print(f"\nbridges whose evaluation value never falls with speed: {mono} of {len(by_bridge)}; "
          f"speed steps of two levels or more: {jumps} of {steps}")
    groups = {}
    for r in recs:
        key = (tuple(round(f, 9) for f in r["features"][1:]), r["speed_kmh"])
        groups.setdefault(key, []).append(math.log(max(r["assessment"]["max_ratio"], 1e-12)))
    cells = [g for g in groups.values() if len(g) > 1]
    if cells:
        sd = st.mean(st.stdev(g) for g in cells)
        print(f"identical-design cells (same 21 design features, same speed): {len(cells)}; "
              f"mean σ of ln(evaluation value) inside a cell: {sd:.3f}")
    else:
        print("identical-design cells: none in this inventory")


def main():
    for folder in sys.argv[1:] or ["out/study"]:
        recs, inv = load(folder)
        print(f"\n## {folder}: {len(recs)} cases, amplitude {recs[0]['assessment']['amplitude_rule']}\n")
        decompose(recs)
        governing_table(recs)
        roughness(recs, inv)


if __name__ == "__main__":
    main()
