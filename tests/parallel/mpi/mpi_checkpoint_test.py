#!/usr/bin/env python3
"""Checkpoints, damage outputs and failures of runs over several MPI ranks (docs/engine.md,
Distributed runs; docs/reliability.md).

1. A checkpoint changes nothing: lj2d on 2 ranks with a checkpoint every 40 steps writes the
   thermo.csv and trajectory of the run without, byte for byte.
2. Its checkpoint of step 40 (the newer one removed, the manifest as a killed run leaves it)
   resumed on 1, 2 and 4 ranks, and on 1 and 4 ranks those of sheet2d (bonds breaking across
   rank borders), walls2d (moving walls, explosions still to come) and the quickstart (a tool
   and a fixed base with their books, in its second stage):
   the finished thermo.csv agrees with the uninterrupted run within 1e-10 relative (floor
   1e-12), counts exactly, the rows before the checkpoint byte for byte, the final positions
   (by id) within 1e-7; on as many ranks (2), thermo.csv and trajectory byte for byte. A serial
   checkpoint resumed on 2 ranks likewise.
3. SIGTERM to one rank of a 2-rank run stops every rank at the same step with status 143 and a
   checkpoint; resumed on 2 ranks, it completes byte for byte as the uninterrupted run.
4. Bad input: a checkpoint of another scenario, resumed on 2 ranks, exits 2 within the timeout
   with one message.
5. Damage, coordination and fragments (damage2d) on 2 and 4 ranks equal the serial run's: the
   fragments columns exactly, coordination and damage of every particle (by id) exactly.
6. A rank that fails mid-run: unstable on both ranks (unstable.toml) or on rank 1 alone
   (unstable_one_rank.toml), on 2 ranks, exits 3 with one message naming the rank, the manifest
   says `unstable` and last_good.extxyz holds every particle; a write refused on rank 0 (a
   file-size limit set on the running rank 0 alone, since mpirun itself cannot run under one)
   exits 1 with the manifest `failed` naming the file.
"""
import argparse
import glob
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpi_runs_test as base  # noqa: E402

TIMEOUT = 90
base.TIMEOUT = TIMEOUT  # base.run's limit: these runs checkpoint and resume, so are longer
failures = base.failures
check, run, read_thermo = base.check, base.run, base.read_thermo


def read_extxyz(path):
    """Frames as {id: {column: [values]}}."""
    frames = []
    with open(path) as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        n = int(lines[k])
        props = lines[k + 1].split("Properties=")[1].split()[0].split(":")
        names, widths = props[0::3], [int(w) for w in props[2::3]]
        frame = {}
        for line in lines[k + 2: k + 2 + n]:
            f = line.split()
            values, at = {}, 0
            for name, width in zip(names, widths):
                values[name] = f[at: at + width]
                at += width
            frame[int(values["id"][0])] = values
        frames.append(frame)
        k += n + 2
    return frames


EXACT = {"step", "neighbor_rebuilds", "lost", "bonds_broken", "fragments", "largest_fragment"}


def compare_thermo(ref_dir, other_dir, label, rel=1e-10, floor=1e-12):
    """Largest relative difference of the values above 1e-6 in magnitude."""
    head_a, rows_a = read_thermo(os.path.join(ref_dir, "thermo.csv"))
    head_b, rows_b = read_thermo(os.path.join(other_dir, "thermo.csv"))
    check(head_a == head_b, f"{label}: thermo header differs")
    check(len(rows_a) == len(rows_b), f"{label}: {len(rows_b)} thermo rows, expected {len(rows_a)}")
    worst = 0.0
    for ra, rb in zip(rows_a, rows_b):
        for name, a, b in zip(head_a, ra, rb):
            try:
                x, y = float(a), float(b)
            except ValueError:
                check(a == b, f"{label}: column {name}: {b} vs {a}")
                continue
            if name in EXACT:
                check(x == y, f"{label}: step {ra[0]} {name}: {b} vs {a}")
            elif abs(x - y) > rel * max(abs(x), abs(y)) + floor:
                check(False, f"{label}: step {ra[0]} column {name}: {y!r} vs {x!r}")
            elif max(abs(x), abs(y)) > 1e-6:
                worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return worst


def compare_positions(ref_dir, other_dir, label, tolerance=1e-7):
    fa = read_extxyz(os.path.join(ref_dir, "trajectory.extxyz"))
    fb = read_extxyz(os.path.join(other_dir, "trajectory.extxyz"))
    check(len(fa) == len(fb), f"{label}: {len(fb)} frames, expected {len(fa)}")
    if not fa or len(fa) != len(fb):
        return float("inf")
    a, b = fa[-1], fb[-1]
    check(sorted(a) == sorted(b), f"{label}: the last frame has other ids")
    worst = 0.0
    for i in a:
        if i in b:
            worst = max(worst, max(abs(float(p) - float(q))
                                   for p, q in zip(a[i]["pos"], b[i]["pos"])))
    check(worst <= tolerance, f"{label}: final positions differ by {worst}")
    return worst


def mark_killed(run_dir, keep_step):
    """Leaves only the checkpoints up to keep_step and the manifest of a killed run."""
    for path in glob.glob(os.path.join(run_dir, "checkpoints", "*.mdcp")):
        if int(os.path.basename(path).split("-")[1].split(".")[0]) > keep_step:
            os.remove(path)
    with open(os.path.join(run_dir, "manifest.json")) as f:
        manifest = json.load(f)
    manifest["status"] = "running"
    with open(os.path.join(run_dir, "manifest.json"), "w") as f:
        json.dump(manifest, f)


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def rows_before(run_dir, step):
    _, rows = read_thermo(os.path.join(run_dir, "thermo.csv"))
    return [r for r in rows if int(r[0]) <= step]


class Runner:
    def __init__(self, args):
        self.args = args
        self.mpirun = [args.mpirun, "--oversubscribe", "-np"]

    def macromd(self, ranks, *words):
        cmd = [self.args.binary, *words, "--quiet"]
        return run(cmd if ranks == 0 else self.mpirun + [str(ranks)] + cmd)

    def ok(self, r, label):
        check(r is not None and r.returncode == 0,
              f"{label}: exit {r and r.returncode}: {r and r.stderr}")
        return r is not None and r.returncode == 0


QUICKSTART_SETS = ["--set", "stage.settle.steps=40", "--set", "stage.press.steps=160",
                   "--set", "body.tool.velocity=[0,-2]", "--set", "output.thermo=10",
                   "--set", 'output.trajectory=[{format="extxyz", every=100}]']


def resumes(t, name, writer_ranks, resume_ranks, every, at_step, out, scenario=None, sets=()):
    """Runs `name` on writer_ranks with checkpoints, then from its checkpoint of at_step on each
    of resume_ranks; compares with the same run without checkpoints."""
    scenario = scenario or os.path.join(t.args.data, name + ".toml")
    sets = list(sets)
    ref = os.path.join(out, f"{name}-np{writer_ranks}")
    with_cp = ref + "-checkpointed"
    if not t.ok(t.macromd(writer_ranks, "run", scenario, "--out", ref, *sets),
                f"{name} reference"):
        return
    sets += ["--set", f"output.checkpoint.every={every}", "--set", "output.checkpoint.keep=10"]
    if not t.ok(t.macromd(writer_ranks, "run", scenario, "--out", with_cp, *sets),
                f"{name} checkpointed"):
        return
    for f in ["thermo.csv", "trajectory.extxyz"]:
        check(same_bytes(os.path.join(ref, f), os.path.join(with_cp, f)),
              f"{name} on {writer_ranks} ranks: {f} changed by writing checkpoints")
    for ranks in resume_ranks:
        label = f"{name}: {writer_ranks}-rank checkpoint of step {at_step} resumed on {ranks}"
        copy = os.path.join(out, f"{name}-np{writer_ranks}-resumed-np{ranks}")
        shutil.copytree(with_cp, copy)
        mark_killed(copy, at_step)
        if not t.ok(t.macromd(ranks if ranks > 1 else 0, "resume", copy), label):
            continue
        with open(os.path.join(copy, "manifest.json")) as f:
            manifest = json.load(f)
        check(manifest["status"] == "completed", f"{label}: status {manifest['status']}")
        check(manifest.get("resumed_at_step") == at_step or manifest.get("resumed", {}).get(
            "step", at_step) == at_step, f"{label}: manifest {manifest.get('resumed')}")
        check(rows_before(copy, at_step) == rows_before(ref, at_step),
              f"{label}: the rows before the checkpoint changed")
        thermo = compare_thermo(ref, copy, label)
        pos = compare_positions(ref, copy, label)
        bitwise = same_bytes(os.path.join(ref, "thermo.csv"), os.path.join(copy, "thermo.csv"))
        if ranks == writer_ranks:  # the layout section: the same particles, order and faces
            check(bitwise and same_bytes(os.path.join(ref, "trajectory.extxyz"),
                                         os.path.join(copy, "trajectory.extxyz")),
                  f"{label}: not bitwise the uninterrupted run")
        print(f"{label}: thermo largest relative difference {thermo:.3g}, final positions "
              f"{pos:.3g} sigma{' (thermo.csv bitwise equal)' if bitwise else ''}")


def rank_pids(mpirun_pid):
    """{rank: pid} of the processes mpirun started."""
    ranks = {}
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            pid = int(stat.split("/")[2])
            if int(open(stat).read().rsplit(") ", 1)[1].split()[1]) != mpirun_pid:
                continue
            env = open(f"/proc/{pid}/environ", "rb").read().split(b"\0")
            for e in env:
                if e.startswith(b"OMPI_COMM_WORLD_RANK="):
                    ranks[int(e.split(b"=")[1])] = pid
        except (OSError, IndexError, ValueError):
            pass
    return ranks


def start_and_wait(t, scenario, run_dir, rows):
    """Starts a 2-rank run and waits until its thermo has `rows` rows; returns (proc, ranks)."""
    cmd = t.mpirun + ["2", t.args.binary, "run", scenario, "--out", run_dir, "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    thermo = os.path.join(run_dir, "thermo.csv.part")
    deadline = time.time() + TIMEOUT
    while time.time() < deadline and proc.poll() is None:
        if os.path.exists(thermo) and sum(1 for _ in open(thermo)) > rows:
            break
        time.sleep(0.05)
    ranks = rank_pids(proc.pid)
    check(sorted(ranks) == [0, 1] and proc.poll() is None,
          f"{run_dir}: expected 2 running ranks under mpirun, found {ranks}")
    if sorted(ranks) != [0, 1] or proc.poll() is not None:
        proc.kill()
        proc.communicate()
        return None, None
    return proc, ranks


def wait_for(proc, label):
    try:
        _, err = proc.communicate(timeout=TIMEOUT)
        return err
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        check(False, f"{label}: the run hangs")
        return None


def long_lj2d(t, out, steps, every):
    text = open(os.path.join(t.args.data, "lj2d.toml")).read()
    text = text.replace("steps = 100", f"steps = {steps}").replace("every = 50", f"every = {every}")
    scenario = os.path.join(out, f"lj2d-{steps}-{every}.toml")
    with open(scenario, "w") as f:
        f.write(text)
    return scenario


def signal_test(t, out):
    """SIGTERM to rank 1 alone: every rank stops at the same step, with a checkpoint."""
    scenario = long_lj2d(t, out, 4000, 50)
    run_dir = os.path.join(out, "signal-np2")
    proc, ranks = start_and_wait(t, scenario, run_dir, 20)
    if proc is None:
        return
    os.kill(ranks[1], signal.SIGTERM)
    err = wait_for(proc, "signal")
    if err is None:
        return
    check(proc.returncode == 143, f"signal: exit {proc.returncode}, expected 143: {err}")
    with open(os.path.join(run_dir, "manifest.json")) as f:
        manifest = json.load(f)
    check(manifest["status"] == "interrupted", f"signal: status {manifest['status']}")
    stopped = manifest.get("steps", -1)
    cps = glob.glob(os.path.join(run_dir, "checkpoints", "*.mdcp"))
    check(len(cps) == 1, f"signal: {len(cps)} checkpoints, expected the one of the signal")
    said = [line for line in err.splitlines() if line.startswith("interrupted")]
    check(len(said) == 1, f"signal: expected one line 'interrupted: ...': {err!r}")
    print(f"signal: SIGTERM to rank 1 stopped both ranks at step {stopped}, exit "
          f"{proc.returncode}: {said[0] if said else ''}")
    if not t.ok(t.macromd(2, "resume", run_dir), "signal: resume on 2 ranks"):
        return
    ref = os.path.join(out, "signal-reference-np2")
    if not t.ok(t.macromd(2, "run", scenario, "--out", ref), "signal: reference"):
        return
    check(rows_before(run_dir, stopped) == rows_before(ref, stopped),
          "signal: the rows before the signal differ from the uninterrupted run's")
    head, rows = read_thermo(os.path.join(run_dir, "thermo.csv"))
    _, rows_ref = read_thermo(os.path.join(ref, "thermo.csv"))
    check([r[0] for r in rows] == [r[0] for r in rows_ref],
          "signal: the resumed run has other thermo steps than the uninterrupted one")
    # Up to 100 steps after the resume, thermo agrees as closely as runs on other rank counts.
    worst = 0.0
    for ra, rb in zip(rows_ref, rows):
        if not stopped < int(ra[0]) <= stopped + 100:
            continue
        for name, a, b in zip(head, ra, rb):
            x, y = float(a), float(b)
            if name in EXACT:
                check(x == y, f"signal: step {ra[0]} {name}: {b} vs {a}")
            elif abs(x - y) > 1e-10 * max(abs(x), abs(y)) + 1e-12:
                check(False, f"signal: step {ra[0]} {name}: {b} vs {a}")
            elif max(abs(x), abs(y)) > 1e-6:
                worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    bitwise = all(same_bytes(os.path.join(ref, f), os.path.join(run_dir, f))
                  for f in ["thermo.csv", "trajectory.extxyz"])
    check(bitwise, "signal: resumed on as many ranks, the run is not bitwise the uninterrupted one")
    print(f"signal: resumed on 2 ranks, the 100 steps after the signal agree within {worst:.3g}; "
          f"thermo.csv and trajectory{' ' if bitwise else ' not '}bitwise equal")


def other_scenario_test(t, out):
    a = os.path.join(out, "lj2d-np2-checkpointed")
    b = os.path.join(out, "sheet2d-np2-checkpointed")
    if not (os.path.isdir(a) and os.path.isdir(b)):
        check(False, "other scenario: the checkpointed runs are missing")
        return
    mixed = os.path.join(out, "mixed")
    shutil.copytree(a, mixed)
    shutil.rmtree(os.path.join(mixed, "checkpoints"))
    shutil.copytree(os.path.join(b, "checkpoints"), os.path.join(mixed, "checkpoints"))
    mark_killed(mixed, 10 ** 9)
    r = t.macromd(2, "resume", mixed)
    if r is None:
        return
    check(r.returncode == 2, f"other scenario on 2 ranks: exit {r.returncode}, expected 2")
    check(r.stderr.count("error:") == 1 and "scenario" in r.stderr,
          f"other scenario on 2 ranks: expected one error naming the scenario: {r.stderr!r}")
    print(f"a checkpoint of another scenario on 2 ranks refused: {r.stderr.strip()}")


def damage_test(t, out):
    scenario = os.path.join(t.args.data, "damage2d.toml")
    serial = os.path.join(out, "damage2d-serial")
    if not t.ok(t.macromd(0, "run", scenario, "--out", serial), "damage2d serial"):
        return
    head, rows = read_thermo(os.path.join(serial, "thermo.csv"))
    frag = head.index("fragments")
    check(int(rows[-1][frag]) > 1, f"damage2d: the block should break, fragments {rows[-1][frag]}")
    frames_s = read_extxyz(os.path.join(serial, "trajectory.extxyz"))
    damaged = sum(1 for v in frames_s[-1].values() if float(v["damage"][0]) > 0)
    check(damaged > 10, f"damage2d: only {damaged} damaged particles")
    for ranks in [2, 4]:
        label = f"damage2d on {ranks} ranks"
        d = os.path.join(out, f"damage2d-np{ranks}")
        if not t.ok(t.macromd(ranks, "run", scenario, "--out", d), label):
            continue
        worst = compare_thermo(serial, d, label)
        frames = read_extxyz(os.path.join(d, "trajectory.extxyz"))
        check(len(frames) == len(frames_s), f"{label}: {len(frames)} frames")
        differ = 0
        for fs, fr in zip(frames_s, frames):
            check(sorted(fs) == sorted(fr), f"{label}: other ids in a frame")
            for i in fs:
                if i in fr and (fs[i]["coordination"] != fr[i]["coordination"]
                                or fs[i]["damage"] != fr[i]["damage"]):
                    differ += 1
        check(differ == 0, f"{label}: {differ} particle rows with other coordination or damage")
        print(f"{label}: fragments {rows[-1][frag]} as serial, coordination and damage of "
              f"{len(frames_s[-1])} particles in {len(frames)} frames equal ({damaged} damaged); "
              f"thermo within {worst:.3g}")


def failure_tests(t, out):
    for name, on_rank in [("unstable", ""), ("unstable_one_rank", "on rank 1 of 2: ")]:
        run_dir = os.path.join(out, f"{name}-np2")
        r = t.macromd(2, "run", os.path.join(t.args.data, name + ".toml"), "--out", run_dir)
        if r is None:
            continue
        check(r.returncode == 3, f"{name} on 2 ranks: exit {r.returncode}, expected 3")
        said = [line for line in r.stderr.splitlines() if line.startswith("error:")]
        check(len(said) == 1 and f"error: {on_rank}the run went unstable" in said[0],
              f"{name} on 2 ranks: expected one error '{on_rank}...': {r.stderr!r}")
        with open(os.path.join(run_dir, "manifest.json")) as f:
            manifest = json.load(f)
        check(manifest["status"] == "unstable", f"{name}: status {manifest['status']}")
        good = os.path.join(run_dir, "last_good.extxyz")
        check(os.path.exists(good), f"{name} on 2 ranks: no last_good.extxyz")
        if os.path.exists(good):
            frame = read_extxyz(good)[0]
            check(len(frame) == manifest["particles"],  # distinct ids
                  f"{name}: last_good.extxyz has {len(frame)} particles, the run "
                  f"{manifest['particles']}")
            print(f"{name} on 2 ranks: exit 3, manifest unstable, last_good.extxyz with "
                  f"{len(frame)} particles; {said[0] if said else ''}")

    # A file-size limit on rank 0 alone, once it runs, that the trajectory soon exceeds.
    scenario = long_lj2d(t, out, 4000, 5)
    run_dir = os.path.join(out, "write-fails-np2")
    proc, ranks = start_and_wait(t, scenario, run_dir, 2)
    if proc is None:
        return
    part = os.path.join(run_dir, "trajectory.extxyz.part")
    limit = os.path.getsize(part) + 300000
    resource.prlimit(ranks[0], resource.RLIMIT_FSIZE, (limit, limit))
    err = wait_for(proc, "write fails")
    if err is None:
        return
    check(proc.returncode == 1, f"write fails on 2 ranks: exit {proc.returncode}, expected 1")
    said = [line for line in err.splitlines() if line.startswith("error:")]
    check(len(said) == 1 and "trajectory.extxyz" in said[0],
          f"write fails on 2 ranks: expected one error naming the file: {err!r}")
    with open(os.path.join(run_dir, "manifest.json")) as f:
        manifest = json.load(f)
    check(manifest["status"] == "failed" and "trajectory.extxyz" in manifest.get("error", ""),
          f"write fails: manifest {manifest['status']}: {manifest.get('error')}")
    print(f"a write refused on rank 0 of 2: exit {proc.returncode}, manifest "
          f"{manifest['status']}: {manifest.get('error')}")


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
    t = Runner(args)
    resumes(t, "lj2d", 2, [1, 2, 4], 40, 40, args.out)
    resumes(t, "sheet2d", 2, [1, 4], 50, 50, args.out)
    resumes(t, "lj2d", 1, [2], 40, 40, args.out)
    resumes(t, "walls2d", 2, [1, 4], 60, 60, args.out)  # moving walls' books, explosions to come
    resumes(t, "quickstart", 2, [1, 4], 100, 100, args.out,  # a tool's and a fixed base's books
            os.path.join(t.args.examples, "quickstart.toml"), QUICKSTART_SETS)
    other_scenario_test(t, args.out)
    signal_test(t, args.out)
    damage_test(t, args.out)
    failure_tests(t, args.out)
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("checkpoints, damage outputs and failures on ranks behave as the serial run's")
    return 0


if __name__ == "__main__":
    sys.exit(main())
