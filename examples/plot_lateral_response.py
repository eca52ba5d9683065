#!/usr/bin/env python3
"""Run the case of the shipped system.ssp with fmpy (examples/fmpy_cosim.py: FMU2Slave,
Gauss–Seidel at h = 1 ms) and plot the bridge's lateral response against time: the
midspan lateral displacement of every span and the lateral displacement of every pier
top, in mm. The shipped case is the seed's: bridge R400 (3 × 32 m on 20 m piers, on the
R = 400 m arc), 80 km/h, FRA class 5.

    cargo build --release --workspace
    target/release/curvebridge fmu --out build/fmu
    python examples/plot_lateral_response.py build/fmu --out docs/figures/lateral_response.png
"""

import argparse
import importlib.util
import sys
from pathlib import Path

import numpy as np


def load_fmpy_cosim():
    here = Path(__file__).resolve().parent
    spec = importlib.util.spec_from_file_location("fmpy_cosim", here / "fmpy_cosim.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("fmu_dir", help="directory of bridge.fmu, train.fmu and system.ssp")
    p.add_argument("--out", default="lateral_response.png", help="PNG (or SVG, PDF) to write")
    p.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    a = p.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fmpy import read_model_description

    d = Path(a.fmu_dir)
    cosim = load_fmpy_cosim()
    settings, stop = cosim.ssp_case(str(d / "system.ssp"))
    names = [v.name for v in read_model_description(str(d / "bridge.fmu")).modelVariables
             if v.causality == "output" and (v.name.endswith("midspan_lateral_disp")
                                             or v.name.endswith("top_lateral_disp"))]
    _, stats, hist = cosim.run(str(d / "bridge.fmu"), str(d / "train.fmu"), stop, a.step,
                               settings, algorithm="gauss-seidel", record=names)
    t = a.step * np.arange(1, stats["steps"] + 1)
    case = dict(settings)
    # The interface has slots for more spans and piers than this bridge has: skip the
    # outputs that stay exactly zero.
    names = [n for n in names if np.any(hist[n] != 0.0)]
    fig, ax = plt.subplots(figsize=(9, 4.2), dpi=120)
    for n in names:
        y = 1e3 * hist[n]
        ax.plot(t, y, lw=0.9, label=f"{n}  (peak {np.abs(y).max():.3f} mm)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("lateral displacement (mm)")
    ax.set_title(f"bridge {case.get('bridge.bridge_id', '?')} on the R 400 m arc, "
                 f"{float(case.get('bridge.speed_kmh', 'nan')):.0f} km/h, FRA class "
                 f"{case.get('bridge.irregularity_class', '?')}: fmpy, bridge.fmu + train.fmu")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out)
    for n in names:
        print(f"{n:40s} peak {1e3 * np.abs(hist[n]).max():.4f} mm")
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
