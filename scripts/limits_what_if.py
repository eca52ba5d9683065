#!/usr/bin/env python3
"""What the amplitude reading and B of seed eq. (12) do to a study's labels, from its stored
raw responses (no re-run). Usage: python3 scripts/limits_what_if.py OUT_DIR [B_PIER_M ...]

For each amplitude reading (max |u|, single amplitude) and each pier B (the inventory's
`pier_b2_m`, then each value given, e.g. 1.8 for the bearing spacing) it prints the cases over
100 %, by speed, the levels that occur (most frequent) and the governing-response shares."""
import csv, glob, json, math, os, sys
from collections import Counter

def level(x):
    return min(10, int(math.floor(10 * x + 1e-9)))

def amp(p, rule):
    return max(abs(p["max"]), abs(p["min"])) if rule == "max_abs" else 0.5 * (p["max"] - p["min"])

def main():
    folder = sys.argv[1]
    extra = [float(b) for b in sys.argv[2:]]
    inv = {r["id"]: r for r in csv.DictReader(open(os.path.join(folder, "inventory.csv")))}
    recs = [json.load(open(f)) for f in glob.glob(os.path.join(folder, "cases", "*.json"))]
    speeds = sorted({r["speed_kmh"] for r in recs})
    print("| reading | pier B | over 100 % (by speed) | levels (most frequent) | governs midspan / pier / lat acc / vert acc |")
    print("|---|---|---|---|---|")
    for rule in ["max_abs", "half_peak_to_peak"]:
        for b in [None] + extra:
            over, lv, gov = Counter(), Counter(), Counter()
            for r in recs:
                row = inv[r["bridge_id"]]
                span, girder_b = float(row["span_m"]), float(row["girder_b2_m"])
                pb = float(row["pier_b2_m"]) if b is None else b
                dh = float(row["delta_h_m"])
                hs = [float(h) for h in row["pier_heights_m"].split(";") if h]
                res = r["responses"]
                mid = max(amp(p, rule) for p in res["midspan_lateral_disp"]) * 1e3 / (span / (7 * girder_b))
                pier = max([amp(p, rule) * 1e3 / ((hs[p["index"]] + dh) ** 2 / (100 * pb) + 0.2)
                            for p in res["pier_top_lateral_disp"]] or [0.0])
                la = max(max(abs(p["max"]), abs(p["min"])) for p in res["midspan_lateral_acc"]) / 1.4
                va = max(max(abs(p["max"]), abs(p["min"])) for p in res["midspan_vertical_acc"]) / 3.5
                ratios = [mid, pier, la, va]
                m = max(ratios)
                gov[ratios.index(m)] += 1
                lv[level(m)] += 1
                if m >= 1.0:
                    over[r["speed_kmh"]] += 1
            n = len(recs)
            occ = sorted(lv)
            print(f"| {rule} | {'inventory' if b is None else b} | {sum(over.values())} ({' / '.join(str(over[v]) for v in speeds)}) | "
                  f"{len(occ)}: {occ[0]}–{occ[-1]} ({lv.most_common(1)[0][0]}) | "
                  f"{' / '.join(f'{100 * gov[k] / n:.0f} %' for k in range(4))} |")

if __name__ == "__main__":
    main()
