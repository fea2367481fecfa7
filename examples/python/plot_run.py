#!/usr/bin/python3
"""Plots a thermo column and a field map of a macromd run with matplotlib.

    PYTHONPATH=python examples/python/plot_run.py [--run RUN_DIR | --scenario FILE]
        [--column temperature] [--field number_density] [--out FOLDER] [--binary macromd]

Without --run it first runs --scenario (default: small_press.toml next to this script).
Writes FOLDER/thermo_<column>.png and FOLDER/field_<field>.png (default FOLDER: the run).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))  # the package, without installing

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import macromd  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", help="an existing run directory")
    ap.add_argument("--scenario", default=os.path.join(HERE, "small_press.toml"))
    ap.add_argument("--column", default="temperature")
    ap.add_argument("--field", default="number_density")
    ap.add_argument("--out")
    ap.add_argument("--binary")
    args = ap.parse_args()

    if args.run:
        run = macromd.open_run(args.run)
    else:
        target = os.path.join(args.out, "run") if args.out else None
        run = macromd.run(args.scenario, out=target, binary=args.binary)
    out = args.out or run.path
    os.makedirs(out, exist_ok=True)

    t = run.thermo
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t["time"], t[args.column])
    ax.set_xlabel("time (tau)")
    ax.set_ylabel(args.column)
    ax.set_title(run.manifest.get("name", ""))
    thermo_png = os.path.join(out, f"thermo_{args.column}.png")
    fig.savefig(thermo_png, dpi=100)
    plt.close(fig)

    window = run.fields()[-1]
    x, y = window.coordinates[0], window.coordinates[1]
    values = window.grid(args.field)
    if window.dimension == 3:  # the middle z slice
        k = values.shape[2] // 2
        x, y, values = x[:, :, k], y[:, :, k], values[:, :, k]
    fig, ax = plt.subplots(figsize=(6, 4))
    mesh = ax.pcolormesh(x, y, values, shading="nearest")
    fig.colorbar(mesh, ax=ax, label=args.field)
    ax.set_aspect("equal")
    ax.set_title(f"{args.field}, step {window.step}")
    field_png = os.path.join(out, f"field_{args.field}.png")
    fig.savefig(field_png, dpi=100)
    plt.close(fig)
    print(thermo_png)
    print(field_png)


if __name__ == "__main__":
    main()
