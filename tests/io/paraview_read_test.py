"""ParaView itself reads what macromd writes for it (ctest `ParaView.ReadsTrajectoryAndFieldSeries`,
registered when `pvpython` is installed; Debian's `paraview`): a small run writes a VTU
trajectory (trajectory.pvd), an extended XYZ trajectory of the same frames, and a field output
as CSV and VTI windows (fields/maps.pvd). Under pvpython, paraview.simple's PVDReader must
offer every frame's time and give, at each time step, the frame's points and arrays, equal to
the extended XYZ frame (parsed here by hand) to 1e-12; and the VTI series's time steps and cell
arrays must equal the CSV windows (also parsed by hand). Nothing is rendered, so no display is
needed.

    pvpython paraview_read_test.py MACROMD_BINARY SCRATCH_DIR
"""
import os
import shutil
import subprocess
import sys

from paraview import servermanager
from paraview.simple import PVDReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

BINARY, SCRATCH = sys.argv[1], sys.argv[2]

SCENARIO = """
[simulation]
name = "paraview"
dimension = 2
seed = 5
timestep = 0.005

[[stage]]
steps = 60

[box]
lo = [0, 0]
hi = [16.8, 14]
boundary = ["periodic", "reflecting"]

[[species]]
name = "material"

[[species]]
name = "steel"
mass = 5.0

[[body]]
name = "slab"
species = "material"
shape = { type = "rectangle", lo = [0, 1], hi = [16.8, 7] }
lattice = { type = "hex", spacing = 1.12 }
temperature = 0.2

[[body]]
name = "tool"
species = "steel"
role = "tool"
velocity = [0, -0.5]
shape = { type = "rectangle", lo = [5, 8.5], hi = [11, 10.5] }
lattice = { type = "hex", spacing = 1.12 }

[output]
thermo = 20

[[output.trajectory]]
format = "vtu"
every = 20
columns = ["id", "species", "group", "position", "velocity", "potential_energy"]

[[output.trajectory]]
format = "extxyz"
every = 20
columns = ["id", "species", "group", "position", "velocity", "potential_energy"]

[[output.field]]
name = "maps"
every = 10
samples = 2
cell_size = 2.0
"""

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def extxyz_frames(path):
    """[(time, {column: array})] of an extended XYZ file written by macromd."""
    with open(path) as f:
        lines = f.read().split("\n")
    frames, at = [], 0
    while at < len(lines) and lines[at].strip():
        n = int(lines[at])
        comment = lines[at + 1]
        info = dict(w.split("=", 1) for w in comment.split() if "=" in w)
        props = info["Properties"].split(":")
        rows = [lines[at + 2 + i].split() for i in range(n)]
        columns, offset = {}, 0
        for k in range(0, len(props), 3):
            name, kind, width = props[k], props[k + 1], int(props[k + 2])
            cells = [r[offset:offset + width] for r in rows]
            columns[name] = (np.array(cells, dtype=float) if kind in "RI"
                             else np.array(cells, dtype=object))
            offset += width
        frames.append((float(info["Time"].strip('"')), columns))
        at += n + 2
    return frames


def csv_window(path):
    """(time, {column: array}) of a field CSV window."""
    meta, header, rows = {}, None, []
    with open(path) as f:
        for line in f.read().splitlines():
            if line.startswith("#"):
                key, _, value = line[1:].partition("=")
                meta[key.strip()] = value.strip()
            elif header is None:
                header = line.split(",")
            elif line:
                rows.append([float(v) for v in line.split(",")])
    data = np.array(rows)
    return float(meta["time"]), {name: data[:, k] for k, name in enumerate(header)}


def fetch(reader, time):
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    # A PVD of one part may come back as a multiblock of one block.
    while data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


def main():
    run = os.path.join(SCRATCH, "run")
    shutil.rmtree(SCRATCH, ignore_errors=True)
    os.makedirs(SCRATCH)
    scenario = os.path.join(SCRATCH, "paraview.toml")
    with open(scenario, "w") as f:
        f.write(SCENARIO)
    subprocess.run([BINARY, "run", scenario, "--out", run, "--quiet", "--threads", "1"],
                   check=True)

    # The trajectory: every frame's time, points and arrays.
    frames = extxyz_frames(os.path.join(run, "trajectory.extxyz"))
    reader = PVDReader(FileName=os.path.join(run, "trajectory.pvd"))
    times = list(reader.TimestepValues)
    check(len(times) == len(frames) == 4, f"PVD time steps {times} for {len(frames)} frames")
    check(np.allclose(times, [t for t, _ in frames], rtol=0, atol=1e-12), "PVD times are the frames'")
    for t, columns in frames:
        grid = fetch(reader, t)
        n = len(columns["id"])
        check(grid.GetNumberOfPoints() == n, f"t = {t}: {grid.GetNumberOfPoints()} points, {n} in the frame")
        points = vtk_to_numpy(grid.GetPoints().GetData())
        order = np.argsort(vtk_to_numpy(grid.GetPointData().GetArray("id")))
        mine = np.argsort(columns["id"][:, 0])
        check(np.array_equal(vtk_to_numpy(grid.GetPointData().GetArray("id"))[order],
                             columns["id"][mine, 0].astype(np.int64)), f"t = {t}: ids")
        check(np.allclose(points[order, :2], columns["pos"][mine, :2], rtol=0, atol=1e-12),
              f"t = {t}: positions equal the extended XYZ frame's to 1e-12")
        velocity = vtk_to_numpy(grid.GetPointData().GetArray("velocity"))
        check(np.allclose(velocity[order, :2], columns["velo"][mine, :2], rtol=0, atol=1e-12),
              f"t = {t}: velocities")
        pe = vtk_to_numpy(grid.GetPointData().GetArray("potential_energy"))
        check(np.allclose(pe[order], columns["potential_energy"][mine, 0], rtol=0, atol=1e-12),
              f"t = {t}: potential energies")
        names = [grid.GetPointData().GetArrayName(k)
                 for k in range(grid.GetPointData().GetNumberOfArrays())]
        check(set(names) >= {"id", "species", "group", "velocity", "potential_energy"},
              f"t = {t}: point arrays {names}")

    # The field series: the VTI windows' time steps and cell arrays against the CSV windows.
    folder = os.path.join(run, "fields", "maps")
    windows = sorted(p for p in os.listdir(folder) if p.endswith(".csv"))
    csv = [csv_window(os.path.join(folder, p)) for p in windows]
    fields = PVDReader(FileName=os.path.join(run, "fields", "maps.pvd"))
    ftimes = list(fields.TimestepValues)
    check(len(ftimes) == len(csv) == 3, f"field time steps {ftimes} for {len(csv)} CSV windows")
    check(np.allclose(ftimes, [t for t, _ in csv], rtol=0, atol=1e-12), "field times are the windows'")
    for t, columns in csv:
        image = fetch(fields, t)
        cells = image.GetNumberOfCells()
        check(cells == len(columns["number_density"]), f"t = {t}: {cells} cells")
        for name in ("number_density", "temperature", "velocity_x", "pressure"):
            array = image.GetCellData().GetArray(name)
            check(array is not None, f"t = {t}: cell array {name}")
            if array is not None:
                values = vtk_to_numpy(array)
                check(np.allclose(values, columns[name], rtol=0, atol=1e-12, equal_nan=True),
                      f"t = {t}: {name} equals the CSV window's")
    shutil.rmtree(SCRATCH, ignore_errors=True)
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


main()
