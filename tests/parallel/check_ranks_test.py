#!/usr/bin/env python3
"""`macromd check --ranks N` (no MPI needed): the processor grid of least halo surface, one row
per rank whose particles add up to the scenario's, --processors overriding the grid, and more
ranks than the box takes refused with exit 2 and the largest count."""
import re
import subprocess
import sys

binary, data = sys.argv[1], sys.argv[2]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(*args):
    return subprocess.run([binary, "check", *args], capture_output=True, text=True, timeout=120)


r = run(f"{data}/lj2d.toml", "--ranks", "4")
check(r.returncode == 0, f"check --ranks 4: exit {r.returncode}: {r.stderr}")
check("processor grid for 4 ranks: 4x1" in r.stdout, f"grid of least surface: {r.stdout}")
rows = re.findall(r"^\s+(\d+)\s+\((\d+),(\d+)\)\s+(\d+)$", r.stdout, re.M)
check(len(rows) == 4, f"one row per rank: {rows}")
check(sum(int(row[3]) for row in rows) == 440, f"particles per rank add up to 440: {rows}")

r = run(f"{data}/lj2d.toml", "--ranks", "4", "--processors", "2x2")
check(r.returncode == 0 and "processor grid for 4 ranks: 2x2" in r.stdout, f"--processors: {r.stdout}")
rows = re.findall(r"^\s+(\d+)\s+\((\d+),(\d+)\)\s+(\d+)$", r.stdout, re.M)
check([(row[1], row[2]) for row in rows] == [("0", "0"), ("1", "0"), ("0", "1"), ("1", "1")],
      f"ranks in grid order: {rows}")

r = run(f"{data}/fragments.toml", "--ranks", "2")
check(r.returncode == 0 and "refused" not in r.stdout,
      f"fragment counts run on several ranks, and check does not refuse them: {r.stdout}")

r = run(f"{data}/too_small.toml", "--ranks", "4")
check(r.returncode == 2 and "it takes at most 3 ranks" in r.stderr, f"too many ranks: {r.stderr}")

print(f"{len(failures)} failure(s)" if failures else "check --ranks reports the decomposition")
sys.exit(1 if failures else 0)
