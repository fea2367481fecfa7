#!/usr/bin/env python3
"""The speed of sound of the 2D hex crystal against temperature (docs/gallery.md, continuum (a)).

Runs examples/continuum-sound-speed.toml in pairs, with and without the pulse, with the same
seed: both start from the same thermal velocities, so the difference of their x velocities is
the pulse. The difference, binned along x over the whole periodic strip and averaged over seeds,
has a front; where it falls to a third of the plateau u / 2 moves at c (a dispersing step front
is an integral of the Airy function). Each temperature is run at the cold crystal's spacing
(where heat raises the pressure) and at its own zero-pressure spacing (interpolated from two
short runs); every length of the strip is scaled with the spacing.

    examples/python/sound_speed_trend.py [--seeds 6] [--macromd build/release/macromd]

About 90 runs of 6000 particles (a few minutes on 2 cores); the runs go to runs/sound-trend/.
Prints one row per temperature: T, pressure and c at the cold spacing, the zero-pressure
spacing, its pressure and c; c with its jackknife uncertainty over the seeds.
"""
import argparse
import os
import subprocess

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "examples", "continuum-sound-speed.toml")
COLD = 1.1132  # the example's spacing: zero pressure at T = 0
U = 0.01  # the pulse body's velocity
BIN = 2.0  # sigma


def settings(a, t0, u, seed, steps, every):
    s, length, height = a / COLD, 300 * a, 20 * a * np.sqrt(3) / 2
    out = [f"box.hi=[{length!r},{height!r}]", f"simulation.seed={seed}",
           f"stage.pulse.steps={steps}", f"output.trajectory.0.every={every}",
           f"body.left.shape.hi=[{100 * s!r},{height!r}]",
           f"body.pulse.shape.lo=[{100 * s!r},0]", f"body.pulse.shape.hi=[{140 * s!r},{height!r}]",
           f"body.right.shape.lo=[{140 * s!r},0]", f"body.right.shape.hi=[{length!r},{height!r}]",
           f"body.pulse.velocity=[{u},0]"]
    for body in ("left", "pulse", "right"):
        out += [f"body.{body}.lattice.spacing={a!r}", f"body.{body}.temperature={t0}"]
    return out


def run(macromd, out, *args, **kwargs):
    command = ["nice", "-n", "10", macromd, "run", SCENARIO, "--out", out, "--force", "--quiet",
               "--threads", "1"]
    for item in settings(*args, **kwargs):
        command += ["--set", item]
    subprocess.run(command, check=True)
    return out


def late_thermo(out):
    d = np.genfromtxt(os.path.join(out, "thermo.csv"), delimiter=",", names=True)
    late = d["time"] >= 0.5 * d["time"][-1]
    return d["temperature"][late].mean(), d["pressure"][late].mean()


def frames(path):
    """(time, x, vx) per frame, rows sorted by particle id."""
    out = []
    with open(path) as f:
        while line := f.readline():
            n, info = int(line), f.readline()
            props = info.split("Properties=")[1].split()[0].split(":")
            column, k = {}, 0
            for name, width in zip(props[0::3], map(int, props[2::3])):
                column[name], k = k, k + width
            rows = [f.readline().split() for _ in range(n)]
            a = np.array([[float(r[column["id"]]), float(r[column["pos"]]),
                           float(r[column["velo"]])] for r in rows])
            a = a[np.argsort(a[:, 0])]
            out.append((float(info.split("Time=")[1].split()[0]), a[:, 1], a[:, 2]))
    return out


def difference_profiles(with_pulse, without, length):
    edges = np.arange(0.0, length, BIN)
    times, profiles = [], []
    for (t, _, va), (_, xb, vb) in zip(frames(with_pulse), frames(without)):
        k = np.minimum(np.digitize(np.mod(xb, length), edges) - 1, len(edges) - 1)
        total = np.bincount(k, va - vb, len(edges))
        profiles.append(total / np.maximum(np.bincount(k, None, len(edges)), 1))
        times.append(t)
    return np.array(times), edges + BIN / 2, np.array(profiles)


def front_speed(times, centres, profiles, start):
    level, xs = U / 6, []
    for t, p in zip(times, profiles):
        over = np.where((p > level) & (centres > start - 5) & (centres < start + 13 * t))[0]
        k = over[-1]
        xs.append(centres[k] + (p[k] - level) / (p[k] - p[k + 1]) * BIN)
    keep = (times >= 2) & (times <= 9)
    return np.polyfit(times[keep], np.array(xs)[keep], 1)[0]


def speed(macromd, work, a, t0, seeds):
    """c of the seed-averaged difference, its jackknife uncertainty, mean T and pressure."""
    length, start, per, state = 300 * a, 140 * a / COLD, [], []
    for seed in seeds:
        tag = os.path.join(work, f"a{a:.5f}_T{t0}_s{seed}")
        u = run(macromd, tag + "_u", a, t0, U, seed, 2000, 50)
        n = run(macromd, tag + "_n", a, t0, 0.0, seed, 2000, 50)
        times, centres, p = difference_profiles(os.path.join(u, "trajectory.extxyz"),
                                                os.path.join(n, "trajectory.extxyz"), length)
        per.append(p)
        state.append(late_thermo(n))
    c = front_speed(times, centres, np.mean(per, axis=0), start)
    error = 0.0
    if len(seeds) > 1:
        jk = np.array([front_speed(times, centres, np.mean(per[:i] + per[i + 1:], axis=0), start)
                       for i in range(len(seeds))])
        error = np.sqrt((len(seeds) - 1) / len(seeds) * np.sum((jk - jk.mean()) ** 2))
    return c, error, np.mean(state, axis=0)


def zero_pressure_spacing(macromd, work, t0):
    a = [COLD, COLD * 1.01]
    p = [late_thermo(run(macromd, os.path.join(work, f"p{t0}_{i}"), a[i], t0, 0.0, 21, 1000,
                         1000))[1] for i in range(2)]
    a_zero = a[0] + (a[1] - a[0]) * p[0] / (p[0] - p[1])
    p_zero = late_thermo(run(macromd, os.path.join(work, f"p{t0}_z"), a_zero, t0, 0.0, 21, 1000,
                             1000))[1]
    # One secant step more: P(a) curves at high T.
    return a_zero - (a_zero - a[1]) * p_zero / (p_zero - p[1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--macromd", default=os.path.join(ROOT, "build", "release", "macromd"))
    parser.add_argument("--out", default=os.path.join("runs", "sound-trend"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    seeds = list(range(21, 21 + args.seeds))
    c0, _, _ = speed(args.macromd, args.out, COLD, 0.0, [21])
    print(f"T 0: c {c0:.3f} sigma/tau", flush=True)
    print("T       P(cold)  c(cold)         a(P=0)   P      c(P=0)", flush=True)
    for t0 in (0.1, 0.2, 0.4):  # the bodies start at 2 T
        c, e, (temperature, pressure) = speed(args.macromd, args.out, COLD, t0, seeds)
        a = zero_pressure_spacing(args.macromd, args.out, t0)
        cz, ez, (_, pz) = speed(args.macromd, args.out, a, t0, seeds)
        print(f"{temperature:.3f}  {pressure:+.3f}   {c:.2f} +- {e:.2f}   {a:.4f}  {pz:+.3f} "
              f"{cz:.2f} +- {ez:.2f}", flush=True)


if __name__ == "__main__":
    main()
