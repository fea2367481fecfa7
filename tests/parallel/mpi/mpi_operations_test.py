#!/usr/bin/env python3
"""Step operations and bonds on several ranks against the serial run (docs/engine.md,
Distributed runs), through the real binary under mpirun, on 2 and 4 ranks:

- the quickstart example (a fixed base, a kinematic tool held in a thermostatted first stage,
  then pressing), shortened: the tool's and the base's books, the rescaling thermostat;
- walls2d: an LJ floor that moves, a moving reflecting piston, a rescaling thermostat and a
  thermal and a radial explosion;
- sheet2d: a bonded sheet across a periodic face, torn by an explosion (bonds break);
- sheet3d: a small Fig. 9, a bonded sheet falling on a fixed ball.

Each must have the serial thermo.csv header and steps, every value within 1e-10 relative of
the serial one (absolute floor 1e-12), integer columns such as bonds_broken exactly; the
trajectory the serial frames, ids and order, positions within 1e-7. The largest differences
seen are printed (docs/engine.md quotes them).
"""
import argparse
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpi_runs_test as base  # noqa: E402

COUNTS = {"step", "lost", "neighbor_rebuilds", "bonds_broken", "particles"}  # exactly
QUICKSTART_SETS = ["--set", "stage.settle.steps=40", "--set", "stage.press.steps=160",
                   "--set", "body.tool.velocity=[0,-2]", "--set", "output.thermo=10"]


def compare(serial_dir, ranked_dir, label):
    head_s, rows_s = base.read_thermo(os.path.join(serial_dir, "thermo.csv"))
    head_r, rows_r = base.read_thermo(os.path.join(ranked_dir, "thermo.csv"))
    base.check(head_s == head_r, f"{label}: thermo header differs: {head_r} vs {head_s}")
    base.check(len(rows_s) == len(rows_r),
               f"{label}: {len(rows_r)} thermo rows, serial {len(rows_s)}")
    worst, worst_at = 0.0, ""
    for rs, rr in zip(rows_s, rows_r):
        for name, a, b in zip(head_s, rs, rr):
            try:
                x, y = float(a), float(b)
            except ValueError:
                base.check(a == b, f"{label}: column {name}: {b} vs {a}")
                continue
            if name in COUNTS:
                base.check(a == b, f"{label}: step {rs[0]} column {name}: {b} vs serial {a}")
            elif not base.close(x, y):
                base.check(False, f"{label}: step {rs[0]} column {name}: {y!r} vs serial {x!r}")
            elif max(abs(x), abs(y)) > 1e-6:
                rel = abs(x - y) / max(abs(x), abs(y))
                if rel > worst:
                    worst, worst_at = rel, f"{name} at step {rs[0]}"
    position = None
    traj_s = os.path.join(serial_dir, "trajectory.extxyz")
    if os.path.exists(traj_s):
        fs = base.read_extxyz_ids(traj_s)
        fr = base.read_extxyz_ids(os.path.join(ranked_dir, "trajectory.extxyz"))
        base.check(len(fs) == len(fr), f"{label}: {len(fr)} frames, serial {len(fs)}")
        position = 0.0
        for k, ((ids_s, pos_s), (ids_r, pos_r)) in enumerate(zip(fs, fr)):
            base.check(ids_s == ids_r, f"{label}: frame {k} ids or their order differ")
            if ids_s == ids_r:
                d = max(abs(a - b) for ps, pr in zip(pos_s, pos_r) for a, b in zip(ps, pr))
                position = max(position, d)
        base.check(position < 1e-7, f"{label}: positions differ by {position}")
    where = f" ({worst_at})" if worst_at else ""
    traj = f"; positions within {position:.3g}" if position is not None else ""
    print(f"{label}: {len(rows_r)} thermo rows agree; largest relative difference "
          f"{worst:.3g}{where}{traj}")


def column(run_dir, name):
    head, rows = base.read_thermo(os.path.join(run_dir, "thermo.csv"))
    k = head.index(name)
    return [float(r[k]) for r in rows]


def read_csv(path):
    with open(path) as f:
        rows = [line.strip().split(",") for line in f if line.strip()]
    return rows[0], [dict(zip(rows[0], r)) for r in rows[1:]]


def balance(args, mpirun):
    """slab2d: with --balance the ranks share the particles evenly (a deterministic count, read
    from timing.csv), the results still agree with the serial run, and manifest.json tells the
    balances and the imbalance; without it two of four ranks hold everything."""
    scenario = os.path.join(args.data, "slab2d.toml")
    serial = os.path.join(args.out, "slab2d-serial")
    r = base.run([args.binary, "run", scenario, "--out", serial, "--quiet"])
    base.check(r is not None and r.returncode == 0, f"slab2d serial: {r and r.stderr}")
    if r is None or r.returncode != 0:
        return
    for ranks, extra in [(4, []), (2, ["--balance", "25"]), (4, ["--balance", "25"])]:
        label = f"slab2d on {ranks} ranks {' '.join(extra)}".strip()
        out = os.path.join(args.out, f"slab2d-np{ranks}{'-balanced' if extra else ''}")
        r = base.run(mpirun + [str(ranks), args.binary, "run", scenario, "--out", out, "--quiet"]
                     + extra)
        if r is None:
            continue
        base.check(r.returncode == 0, f"{label}: exit {r.returncode}: {r.stderr}")
        if r.returncode != 0:
            continue
        compare(serial, out, label)
        head, rows = read_csv(os.path.join(out, "timing.csv"))
        base.check(head == ["step", "balances", "work_max", "work_mean", "imbalance",
                            "particles_max", "particles_mean"], f"{label}: timing.csv {head}")
        _, thermo = base.read_thermo(os.path.join(serial, "thermo.csv"))
        base.check(len(rows) == len(thermo), f"{label}: {len(rows)} timing rows, thermo "
                                             f"{len(thermo)}")
        spread = [int(row["particles_max"]) / float(row["particles_mean"]) for row in rows]
        with open(os.path.join(out, "manifest.json")) as f:
            manifest = base.json.load(f)
        base.check("imbalance" in manifest and manifest["imbalance"] >= 1.0,
                   f"{label}: manifest imbalance {manifest.get('imbalance')}")
        if extra:
            base.check(max(spread) < 1.3, f"{label}: particles max/mean {max(spread):.3g}")
            base.check(manifest.get("balances", 0) >= 3 and manifest.get("balance_every") == 25,
                       f"{label}: manifest balances {manifest.get('balances')}")
        else:
            base.check(min(spread) > 1.9, f"slab2d unbalanced: particles max/mean {spread}")
            base.check(manifest.get("balances") == 0, f"{label}: {manifest.get('balances')}")
        print(f"{label}: particles max/mean {max(spread):.3f}, work imbalance "
              f"{manifest.get('imbalance'):.3f} over the run, balances {manifest.get('balances')}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--mpirun", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--examples", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    mpirun = [args.mpirun, "--oversubscribe", "-np"]

    # (name, scenario, --set options, rank configurations): the grids of least halo surface,
    # and 2x2 where that cuts across the walls' axis (y) too.
    grid_2x2 = [(2, []), (4, ["--processors", "2x2"])]
    cases = [("quickstart", os.path.join(args.examples, "quickstart.toml"), QUICKSTART_SETS,
              grid_2x2),
             ("walls2d", os.path.join(args.data, "walls2d.toml"), [], grid_2x2),
             ("sheet2d", os.path.join(args.data, "sheet2d.toml"), [], [(2, []), (4, [])]),
             ("sheet3d", os.path.join(args.data, "sheet3d.toml"), [], [(2, []), (4, [])])]
    for name, scenario, sets, configurations in cases:
        serial = os.path.join(args.out, name + "-serial")
        r = base.run([args.binary, "run", scenario, "--out", serial, "--quiet"] + sets)
        base.check(r is not None and r.returncode == 0, f"{name} serial: {r and r.stderr}")
        if r is None or r.returncode != 0:
            continue
        # The cases must exercise what they are meant to, or agreement proves nothing.
        if name == "quickstart":
            base.check(max(abs(v) for v in column(serial, "tool.tool.work")) > 1.0,
                       "quickstart: the tool did no work in the shortened run")
        if name == "walls2d":
            base.check(abs(column(serial, "wall.piston.work")[-1]) > 1.0 and
                       abs(column(serial, "wall.floor.work")[-1]) > 1e-3,
                       "walls2d: the walls did no work")
        if name == "sheet2d":
            base.check(column(serial, "bonds_broken")[-1] > 10, "sheet2d: no bonds broke")
        for ranks, grid in configurations:
            label = f"{name} on {ranks} ranks {' '.join(grid)}".strip()
            out = os.path.join(args.out, f"{name}-np{ranks}")
            r = base.run(mpirun + [str(ranks), args.binary, "run", scenario, "--out", out,
                                   "--quiet"] + sets + grid)
            if r is None:
                continue
            base.check(r.returncode == 0, f"{label}: exit {r.returncode}: {r.stderr}")
            if r.returncode == 0:
                compare(serial, out, label)

    balance(args, mpirun)

    if base.failures:
        print(f"{len(base.failures)} failure(s)")
        return 1
    print("tools, walls, thermostats, explosions and bonds on ranks agree with the serial runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
