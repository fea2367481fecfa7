"""A run directory (docs/file-formats.md) as numpy arrays: thermo, fields, profiles, probes,
trajectory frames, the manifest and the resolved scenario."""

import glob
import json
import os
import re

import numpy as np


def _existing(path):
    """`path`, or `path + '.part'` while the run writes it; None when neither exists."""
    if os.path.exists(path):
        return path
    if os.path.exists(path + ".part"):
        return path + ".part"
    return None


def _read_csv(path):
    """(metadata, header, rows) of a macromd CSV file: `# key = value` lines first, then a header
    row and numeric rows. A last line without its newline (a file being written) is dropped, and
    so is a row with the wrong number of fields."""
    with open(path, "r", encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    if not text.endswith("\n"):
        lines = lines[:-1]  # the line the writer has not finished
    meta, header, rows = {}, None, []
    for line in lines:
        if not line:
            continue
        if line.startswith("#"):
            key, sep, value = line[1:].partition("=")
            if sep:
                meta[key.strip()] = value.strip()
            continue
        fields = line.split(",")
        if header is None:
            header = fields
        elif len(fields) == len(header):
            rows.append(fields)
    if header is None:
        raise ValueError(f"{path}: no header row")
    return meta, header, rows


class Table:
    """Named numeric columns of equal length, like a small data frame: `t["step"]` is a numpy
    array (int64 for integer columns, float64 otherwise)."""

    def __init__(self, columns, path=None):
        self.columns = dict(columns)
        self.path = path

    @classmethod
    def from_csv(cls, path):
        meta, header, rows = _read_csv(path)
        columns = {}
        for k, name in enumerate(header):
            values = [r[k] for r in rows]
            try:
                columns[name] = np.array([int(v) for v in values], dtype=np.int64)
            except ValueError:
                columns[name] = np.array([float(v) for v in values], dtype=np.float64)
        table = cls(columns, path)
        table.meta = meta
        return table

    def __getitem__(self, name):
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column '{name}' (columns: {', '.join(self.columns)})") from None

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def keys(self):
        return self.columns.keys()

    def frame(self):
        """The columns as a pandas DataFrame; needs pandas."""
        import pandas  # optional: only this method needs it
        return pandas.DataFrame(self.columns)

    def __repr__(self):
        return f"Table({len(self)} rows: {', '.join(self.columns)})"


def _numbers(text):
    return [float(v) for v in text.replace(",", " ").split()]


class FieldWindow:
    """One averaging window of a field output (fields/<name>/window_<step>.csv): every column
    as a flat array over the cells (x fastest), `grid(name)` as an array indexed [ix, iy(, iz)],
    and the cell centres in `coordinates` (one array per axis, same shape as grid)."""

    def __init__(self, path):
        meta, header, rows = _read_csv(path)
        self.path = path
        self.meta = meta
        self.step = int(meta.get("step", "0"))
        self.time = float(meta.get("time", "nan"))
        self.cells = [int(v) for v in _numbers(meta["cells"])] if "cells" in meta else None
        self.lo = _numbers(meta["lo"]) if "lo" in meta else None
        self.hi = _numbers(meta["hi"]) if "hi" in meta else None
        data = np.array([[float(v) for v in r] for r in rows], dtype=np.float64)
        if data.size == 0:
            data = np.zeros((0, len(header)))
        self.columns = {name: data[:, k] for k, name in enumerate(header)}
        axes = [a for a in ("x", "y", "z") if a in self.columns]
        self.dimension = len(axes)
        self.coordinates = [self.grid(a) for a in axes] if self.cells else []

    def names(self):
        return list(self.columns)

    def __getitem__(self, name):
        return self.columns[name]

    def grid(self, name):
        """Column `name` reshaped to the grid, indexed [ix, iy(, iz)]."""
        if not self.cells:
            raise ValueError(f"{self.path}: no 'cells' metadata to shape the grid")
        # Rows run x fastest: C order over (z, y, x), transposed to (x, y, z).
        return self.columns[name].reshape(tuple(reversed(self.cells))).T

    def __repr__(self):
        return f"FieldWindow(step {self.step}, cells {self.cells}, {len(self.columns)} columns)"


class Frame:
    """One trajectory frame: step, time, and per particle `ids`, `species`, `positions` [N, D],
    and `velocities` when written, in the writer's order (ascending id)."""

    def __init__(self, step, time, ids, species, positions, velocities=None, box=None):
        self.step, self.time = step, time
        self.ids, self.species = ids, species
        self.positions, self.velocities = positions, velocities
        self.box = box

    def __repr__(self):
        return f"Frame(step {self.step}, {len(self.ids)} particles)"


def _step_of(path):
    m = re.search(r"_(\d+)\.[a-z]+(\.part)?$", os.path.basename(path))
    return int(m.group(1)) if m else -1


class Run:
    """A run directory written by `macromd run`."""

    def __init__(self, path):
        if not os.path.isdir(path):
            raise FileNotFoundError(f"{path}: not a run directory")
        self.path = path
        manifest = os.path.join(path, "manifest.json")
        if not os.path.exists(manifest):
            raise FileNotFoundError(f"{path}: no manifest.json, so not a macromd run directory")
        with open(manifest, "r", encoding="utf-8") as f:
            self.manifest = json.load(f)
        self._thermo = None

    def file(self, *parts):
        return os.path.join(self.path, *parts)

    @property
    def complete(self):
        """Whether the run finished and wrote every file under its final name."""
        return self.manifest.get("status") == "completed"

    @property
    def thermo(self):
        """thermo.csv (or thermo.csv.part while the run is going) as a Table."""
        if self._thermo is None:
            path = _existing(self.file("thermo.csv"))
            if path is None:
                raise FileNotFoundError(f"{self.path}: no thermo.csv")
            self._thermo = Table.from_csv(path)
        return self._thermo

    @property
    def scenario(self):
        """scenario.resolved.toml as a dict (needs Python 3.11's tomllib)."""
        import tomllib
        with open(self.file("scenario.resolved.toml"), "rb") as f:
            return tomllib.load(f)

    def _windows(self, kind, name):
        paths = sorted(glob.glob(self.file(kind, name, "window_*.csv")), key=_step_of)
        return paths

    def field_names(self, kind="fields"):
        folder = self.file(kind)
        if not os.path.isdir(folder):
            return []
        return sorted(d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d)))

    def fields(self, name=None):
        """Every window of field output `name` (default: the only one), in step order."""
        return [FieldWindow(p) for p in self._windows("fields", self._one("fields", name))]

    def profiles(self, name=None):
        """Every window of profile output `name`, each a FieldWindow (columns by name:
        distance, x, y, ..., the fields)."""
        return [FieldWindow(p) for p in self._windows("profiles", self._one("profiles", name))]

    def probes(self, name=None):
        """Probe output `name` (probes/<name>.csv, or .part) as a Table."""
        if name is None:
            found = sorted(glob.glob(self.file("probes", "*.csv")) +
                           glob.glob(self.file("probes", "*.csv.part")))
            names = sorted({os.path.basename(p).split(".csv")[0] for p in found})
            if len(names) != 1:
                raise ValueError(f"{self.path}: name one of the probe outputs {names}")
            name = names[0]
        path = _existing(self.file("probes", name + ".csv"))
        if path is None:
            raise FileNotFoundError(f"{self.path}: no probes/{name}.csv")
        return Table.from_csv(path)

    def _one(self, kind, name):
        if name is not None:
            return name
        names = self.field_names(kind)
        if len(names) != 1:
            raise ValueError(f"{self.path}: name one of the {kind} outputs {names}")
        return names[0]

    def trajectory(self, path=None):
        """The trajectory's frames: H5MD through h5py (trajectory.h5), else extended XYZ
        through ASE (trajectory.extxyz). `path` picks a file; `.part` files are read too."""
        h5 = _existing(self.file("trajectory.h5")) if path is None else None
        if path is None and h5 is None:
            path = _existing(self.file("trajectory.extxyz"))
            if path is None:
                raise FileNotFoundError(f"{self.path}: no trajectory.h5 or trajectory.extxyz")
        if h5 is not None or (path is not None and path.split(".part")[0].endswith(".h5")):
            return _h5md_frames(h5 or path)
        return _extxyz_frames(path)

    def __repr__(self):
        return f"Run({self.path!r}, {self.manifest.get('status')})"


def _h5md_frames(path):
    import h5py
    frames = []
    with h5py.File(path, "r") as f:
        part = f["particles/all"]
        pos = part["position"]
        species = part["species"][()] if "species" in part else None
        lo = f["parameters/macromd"].attrs["box_lo"]
        edges = part["box/edges/value"][()]
        # A frame counts when every series holds it: a writer stopped mid-frame (a killed run's
        # .part) may have appended some of them only.
        series = [pos["value"], pos["step"], pos["time"], part["id/value"],
                  part["box/edges/value"]]
        if "velocity" in part:
            series.append(part["velocity/value"])
        for k in range(min(s.shape[0] for s in series)):
            velocities = part["velocity/value"][k] if "velocity" in part else None
            box = (np.array(lo), np.array(lo) + np.diag(edges[k]))
            frames.append(Frame(int(pos["step"][k]), float(pos["time"][k]),
                                part["id/value"][k], species, pos["value"][k], velocities, box))
    return frames


def _whole_extxyz_frames(text):
    """`text` up to the end of its last whole frame (a count line, a comment line and that many
    atom lines, each ended by a newline): a file being written may end inside a frame."""
    lines = text.split("\n")
    at, end = 0, 0
    while at < len(lines) - 1:  # the last element follows the last newline: never a whole line
        if not lines[at].strip():
            break
        try:
            n = int(lines[at].split()[0])
        except ValueError:
            break
        if at + 2 + n > len(lines) - 1:
            break
        at += 2 + n
        end = at
    return "".join(line + "\n" for line in lines[:end])


def _extxyz_frames(path):
    import io
    from ase.io import read
    with open(path, "r", encoding="utf-8") as f:
        text = f.read()
    if path.endswith(".part"):
        text = _whole_extxyz_frames(text)
    if not text:
        return []
    frames = []
    for k, atoms in enumerate(read(io.StringIO(text), index=":", format="extxyz")):
        info = atoms.info
        ids = atoms.arrays.get("id", np.arange(1, len(atoms) + 1))
        velocities = atoms.arrays.get("velo")
        species = atoms.arrays.get("species")
        frames.append(Frame(int(info.get("Step", k)), float(info.get("Time", "nan")), ids,
                            species, atoms.get_positions(), velocities))
    return frames


def open_run(path):
    """The run directory at `path` (written by `macromd run`, finished or not)."""
    return Run(path)
