#!/usr/bin/env python3
"""Inflation study: the Maxxum at 60, 80, 120 and 160 kPa (both axles) on three soils, from Python with the module
acres (Docs/Sweeps.md), plotted with matplotlib: net traction ratio and tractive efficiency over the slip.

    PYTHONPATH=build/python python3 Calibration/Sweeps/inflation_study.py [--out out/inflation_study.png]

Writes the PNG and the sweep's table beside it (.csv). One sweep: 3 soils x 4 inflations x 11 slips = 132 points.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import acres  # noqa: E402

SOILS = [("loam", "firm"), ("silt_loam", "fc"), ("clay", "wet")]
INFLATIONS_KPA = [60, 80, 120, 160]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/inflation_study.png", help="PNG (the CSV goes beside it)")
    parser.add_argument("--jobs", type=int, default=2, help="threads")
    args = parser.parse_args()

    frames = []
    for cls, condition in SOILS:
        print(f"inflation study: {cls} {condition} ...", file=sys.stderr)
        frames.append(acres.sweep(vehicle="maxxum", cls=cls, condition=condition, inflation_kpa=INFLATIONS_KPA,
                                  slips="0.05:0.30:0.025", jobs=args.jobs))
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    table = __import__("pandas").concat(frames, ignore_index=True)
    table.to_csv(os.path.splitext(args.out)[0] + ".csv", index=False)

    fig, axes = plt.subplots(2, len(SOILS), figsize=(15, 8.5), sharex=True, sharey="row")
    colours = plt.cm.viridis([0.0, 0.33, 0.66, 0.95])
    for column, ((cls, condition), frame) in enumerate(zip(SOILS, frames)):
        ci = frame["cone_index_pa"].iloc[0] / 1e6
        theta = frame["soil_theta"].iloc[0]
        for colour, kpa in zip(colours, INFLATIONS_KPA):
            run = frame[frame["tyre_rear_inflation_kpa"] == kpa]
            axes[0, column].plot(run["slip"], run["net_traction_ratio"], "-o", ms=3, color=colour,
                                 label=f"{kpa} kPa")
            axes[0, column].plot(run["slip"], run["brixius_net_traction_ratio"], ":", color=colour, lw=1)
            axes[1, column].plot(run["slip"], run["tractive_efficiency"], "-o", ms=3, color=colour,
                                 label=f"{kpa} kPa")
        axes[0, column].set_title(f"{cls} {condition}: theta {theta:.3f}, CI {ci:.2f} MPa")
        axes[1, column].set_xlabel("slip of the rear wheels")
        for row in (0, 1):
            axes[row, column].grid(True, alpha=0.3)
    axes[0, 0].set_ylabel("net traction ratio  pull / weight\n(dotted: Brixius, ASABE D497.7)")
    axes[1, 0].set_ylabel("tractive efficiency")
    axes[0, 0].legend(title="inflation, both axles", loc="lower right")
    fig.suptitle("Maxxum 150 on the drawbar stand: inflation pressure on three soils (2 m/s, no ballast)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out} ({len(table)} points)")
    # The study's finding, from the table: at 15 % slip, the net traction ratio at each pressure.
    at = table[(table["slip"] - 0.15).abs() < 1e-9]
    for (cls, condition) in SOILS:
        row = at[at["class"] == cls]
        cells = ", ".join(f"{k:.0f} kPa {v:.3f}" for k, v in zip(row["tyre_rear_inflation_kpa"], row["net_traction_ratio"]))
        print(f"  {cls} {condition}, NTR at 15 % slip: {cells}")


if __name__ == "__main__":
    main()
