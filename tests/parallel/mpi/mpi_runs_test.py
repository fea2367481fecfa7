#!/usr/bin/env python3
"""Whole runs of the real binary under mpirun (docs/engine.md, Distributed runs).

1. lj2d (periodic x, open y) and lj3d (periodic x, y, reflecting z) on 1, 2 and 4 ranks, and
   lj2d on a 2x2 grid given by --processors: every thermo.csv has the serial run's header and
   steps, and every value agrees with the serial run within 1e-10 relative (with an absolute
   floor of 1e-12 for quantities that are zero up to round-off, such as the momentum); the
   trajectory has the serial frames, with the same ids in the same order; the manifest says
   how many ranks ran.
2. Bad input: 4 ranks for a box that takes 3 must exit 2 within the timeout, with the message
   printed once (rank 0).
3. A run that goes unstable on 2 ranks ends every rank with status 3 within the timeout
   (more on failures, checkpoints and damage outputs: mpi_checkpoint_test.py).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

TIMEOUT = 60
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(cmd, **kwargs):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, **kwargs)
    except subprocess.TimeoutExpired:
        failures.append(f"timed out after {TIMEOUT} s (a hang): {' '.join(cmd)}")
        print("FAIL: timeout", cmd)
        return None


def read_thermo(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def read_extxyz_ids(path):
    frames = []
    with open(path) as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        n = int(lines[k])
        header = lines[k + 1]
        props = header.split("Properties=")[1].split()[0].split(":")
        names = props[0::3]
        widths = [int(w) for w in props[2::3]]
        id_col = sum(widths[: names.index("id")])
        pos_col = sum(widths[: names.index("pos")])
        ids, pos = [], []
        for line in lines[k + 2 : k + 2 + n]:
            f = line.split()
            ids.append(int(f[id_col]))
            pos.append([float(v) for v in f[pos_col : pos_col + 3]])
        frames.append((ids, pos))
        k += n + 2
    return frames


def close(a, b, rel=1e-10, floor=1e-12):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + floor


def compare_runs(serial_dir, ranked_dir, label):
    head_s, rows_s = read_thermo(os.path.join(serial_dir, "thermo.csv"))
    head_r, rows_r = read_thermo(os.path.join(ranked_dir, "thermo.csv"))
    check(head_s == head_r, f"{label}: thermo header differs: {head_r} vs {head_s}")
    check(len(rows_s) == len(rows_r), f"{label}: {len(rows_r)} thermo rows, serial {len(rows_s)}")
    worst = 0.0
    for rs, rr in zip(rows_s, rows_r):
        for name, a, b in zip(head_s, rs, rr):
            try:
                x, y = float(a), float(b)
            except ValueError:
                check(a == b, f"{label}: column {name}: {b} vs {a}")
                continue
            if not close(x, y):
                check(False, f"{label}: step {rs[0]} column {name}: {y!r} vs serial {x!r}")
            elif max(abs(x), abs(y)) > 1e-6:
                worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    print(f"{label}: {len(rows_r)} thermo rows agree; largest relative difference {worst:.3g}")
    fs = read_extxyz_ids(os.path.join(serial_dir, "trajectory.extxyz"))
    fr = read_extxyz_ids(os.path.join(ranked_dir, "trajectory.extxyz"))
    check(len(fs) == len(fr), f"{label}: {len(fr)} frames, serial {len(fs)}")
    for k, ((ids_s, pos_s), (ids_r, pos_r)) in enumerate(zip(fs, fr)):
        check(ids_s == ids_r, f"{label}: frame {k} ids or their order differ from the serial run")
        if ids_s == ids_r:
            d = max(abs(a - b) for ps, pr in zip(pos_s, pos_r) for a, b in zip(ps, pr))
            check(d < 1e-7, f"{label}: frame {k} positions differ by {d}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--mpirun", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    mpirun = [args.mpirun, "--oversubscribe", "-np"]

    for name in ["lj2d", "lj3d"]:
        scenario = os.path.join(args.data, name + ".toml")
        serial = os.path.join(args.out, name + "-serial")
        r = run([args.binary, "run", scenario, "--out", serial, "--quiet"])
        check(r is not None and r.returncode == 0, f"{name} serial: {r and r.stderr}")
        cases = [(1, []), (2, []), (4, [])]
        if name == "lj2d":
            cases.append((4, ["--processors", "2x2"]))
        for ranks, extra in cases:
            label = f"{name} on {ranks} rank(s) {' '.join(extra)}".strip()
            out = os.path.join(args.out, f"{name}-np{ranks}{'-'.join([''] + extra)}")
            r = run(mpirun + [str(ranks), args.binary, "run", scenario, "--out", out, "--quiet"]
                    + extra)
            if r is None:
                continue
            check(r.returncode == 0, f"{label}: exit {r.returncode}: {r.stderr}")
            if r.returncode != 0:
                continue
            compare_runs(serial, out, label)
            with open(os.path.join(out, "manifest.json")) as f:
                manifest = json.load(f)
            check(manifest["status"] == "completed", f"{label}: status {manifest['status']}")
            check(manifest.get("ranks", 1) == ranks, f"{label}: manifest ranks {manifest.get('ranks')}")
            if extra:
                check(manifest.get("processors") == "2x2", f"{label}: {manifest.get('processors')}")

    for scenario, expect in [("too_small.toml", "takes at most 3 ranks")]:
        out = os.path.join(args.out, "bad-" + scenario)
        r = run(mpirun + ["4", args.binary, "run", os.path.join(args.data, scenario), "--out", out,
                          "--quiet"])
        if r is None:
            continue
        check(r.returncode == 2, f"{scenario} on 4 ranks: exit {r.returncode}, expected 2")
        check(r.stderr.count("error:") == 1 and expect in r.stderr,
              f"{scenario} on 4 ranks: expected one error naming '{expect}', got: {r.stderr!r}")
        check(not os.path.exists(out), f"{scenario} on 4 ranks: a run directory was written")
        print(f"{scenario} on 4 ranks refused: {r.stderr.strip()}")

    # A rank that fails during the run ends every rank, with the serial status of the failure.
    out = os.path.join(args.out, "unstable-np2")
    r = run(mpirun + ["2", args.binary, "run", os.path.join(args.data, "unstable.toml"), "--out",
                      out, "--quiet"])
    if r is not None:
        check(r.returncode == 3, f"unstable on 2 ranks: exit {r.returncode}, expected 3")
        check(r.stderr.count("error:") == 1 and "went unstable" in r.stderr,
              f"unstable on 2 ranks: expected one error: {r.stderr!r}")
        print(f"unstable on 2 ranks ended with status {r.returncode}")

    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("all distributed runs agree with the serial ones")
    return 0


if __name__ == "__main__":
    sys.exit(main())
