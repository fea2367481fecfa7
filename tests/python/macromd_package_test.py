#!/usr/bin/python3
"""Tests of the Python package `macromd` (python/macromd) on real run directories written by
the binary: a finished run, and a partly written one (a thermo.csv.part cut inside a line).

    macromd_package_test.py MACROMD_BINARY SOURCE_DIR
"""
import json
import os
import shutil
import sys
import tempfile
import unittest

BINARY, SOURCE = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SOURCE, "python"))
import numpy as np  # noqa: E402

import macromd  # noqa: E402

SCENARIO = os.path.join(SOURCE, "examples", "python", "small_press.toml")


def read_csv_by_hand(path):
    with open(path) as f:
        lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
    header = lines[0].split(",")
    return header, [[float(v) for v in l.split(",")] for l in lines[1:]]


class FinishedRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp()
        cls.rundir = macromd.run(SCENARIO, out=os.path.join(cls.scratch, "run"), binary=BINARY,
                              threads=1)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch)

    def test_manifest_and_scenario(self):
        self.assertTrue(self.rundir.complete)
        self.assertEqual(self.rundir.manifest["steps"], 200)
        self.assertEqual(self.rundir.manifest["thermo"], {"norm": "per-particle", "com": "removed"})
        self.assertEqual(self.rundir.scenario["output"]["thermo_bodies"], ["slab", "tool"])

    def test_thermo_columns_are_the_csv(self):
        header, rows = read_csv_by_hand(self.rundir.file("thermo.csv"))
        t = self.rundir.thermo
        self.assertEqual(list(t.keys()), header)
        self.assertEqual(len(t), 11)  # steps 0, 20, ..., 200
        self.assertEqual(t["step"].dtype, np.int64)
        np.testing.assert_array_equal(t["step"], np.arange(0, 201, 20))
        k = header.index("temperature")
        np.testing.assert_array_equal(t["temperature"], [r[k] for r in rows])
        # The per-term energies add up to the potential energy.
        terms = t["pair_energy"] + t["bond_energy"] + t["wall_energy"] + t["gravity_energy"]
        np.testing.assert_allclose(terms, t["potential_energy"], rtol=0, atol=1e-12)
        # The tool moves rigidly at its velocity.
        np.testing.assert_allclose(t["body.tool.vcom_y"][1:], -0.2, rtol=0, atol=1e-12)
        with self.assertRaises(KeyError):
            t["no_such_column"]

    def test_fields_have_cell_coordinates(self):
        windows = self.rundir.fields()
        self.assertEqual([w.step for w in windows], [100, 200])
        w = windows[-1]
        self.assertEqual(w.cells, [5, 4])
        rho = w.grid("number_density")
        self.assertEqual(rho.shape, (5, 4))
        x, y = w.coordinates
        # Cell centres: x grows along the first index, y along the second.
        self.assertTrue(np.all(np.diff(x[:, 0]) > 0) and np.all(np.diff(y[0, :]) > 0))
        # The slab fills the lower cells, the empty top row has (almost) nothing.
        self.assertGreater(rho[:, 0].mean(), 0.5)
        # grid() is the flat column in x-fastest order.
        np.testing.assert_array_equal(rho[:, 1], w["number_density"][5:10])

    def test_profiles_and_probes(self):
        profile = self.rundir.profiles()[-1]
        self.assertEqual(len(profile["distance"]), 8)
        probes = self.rundir.probes()
        np.testing.assert_array_equal(probes["step"], [100, 200])
        self.assertIn("p0.number_density", probes)

    def test_trajectory_frames_through_h5py_and_ase(self):
        h5 = self.rundir.trajectory()
        xyz = self.rundir.trajectory(self.rundir.file("trajectory.extxyz"))
        self.assertEqual([f.step for f in h5], [0, 100, 200])
        self.assertEqual(len(xyz), 3)
        for a, b in zip(h5, xyz):
            self.assertEqual(a.positions.shape[1], 2)
            np.testing.assert_allclose(a.positions, b.positions[:, :2], rtol=0, atol=1e-12)

    def test_pandas_when_present(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        frame = self.rundir.thermo.frame()
        self.assertEqual(list(frame.columns), list(self.rundir.thermo.keys()))
        self.assertEqual(len(frame), len(self.rundir.thermo))
        np.testing.assert_array_equal(frame["temperature"].to_numpy(),
                                      self.rundir.thermo["temperature"])


class PartlyWrittenRun(unittest.TestCase):
    def test_part_files_read_up_to_the_last_whole_line(self):
        scratch = tempfile.mkdtemp()
        try:
            full = macromd.run(SCENARIO, out=os.path.join(scratch, "run"), binary=BINARY,
                               threads=1)
            # Make it look like a run that stopped while writing thermo row 6.
            with open(full.file("thermo.csv")) as f:
                text = f.read()
            lines = text.splitlines(keepends=True)
            cut = "".join(lines[:7]) + lines[7][: len(lines[7]) // 2]
            os.remove(full.file("thermo.csv"))
            with open(full.file("thermo.csv.part"), "w") as f:
                f.write(cut)
            manifest = dict(full.manifest, status="running")
            with open(full.file("manifest.json"), "w") as f:
                json.dump(manifest, f)
            partial = macromd.open_run(full.path)
            self.assertFalse(partial.complete)
            np.testing.assert_array_equal(partial.thermo["step"], np.arange(0, 101, 20))
            # A trajectory still named .part reads too.
            os.rename(full.file("trajectory.h5"), full.file("trajectory.h5.part"))
            self.assertEqual(len(partial.trajectory()), 3)
        finally:
            shutil.rmtree(scratch)

    def test_a_run_killed_while_writing_reads_up_to_its_last_whole_row_and_frame(self):
        """A real partly written run: the binary is killed (SIGKILL, no chance to tidy up)
        while it writes thermo.csv.part, trajectory.extxyz.part and trajectory.h5.part."""
        import signal
        import subprocess
        import time
        scratch = tempfile.mkdtemp()
        try:
            with open(SCENARIO) as f:
                text = f.read()
            text = text.replace("steps = 200", "steps = 10000000").replace("every = 100",
                                                                           "every = 20")
            text = text.replace("thermo = 20", "thermo = 10")
            scenario = os.path.join(scratch, "long.toml")
            with open(scenario, "w") as f:
                f.write(text)
            out = os.path.join(scratch, "run")
            child = subprocess.Popen([BINARY, "run", scenario, "--out", out, "--quiet",
                                      "--threads", "1"])
            thermo_part = os.path.join(out, "thermo.csv.part")
            xyz_part = os.path.join(out, "trajectory.extxyz.part")
            deadline = time.time() + 120
            while time.time() < deadline and child.poll() is None:
                try:
                    with open(thermo_part) as f:
                        rows = f.read().count("\n") - 1
                except FileNotFoundError:
                    rows = 0
                if rows >= 12:
                    break
                time.sleep(0.02)
            self.assertIsNone(child.poll(), "the run ended before it could be killed")
            child.send_signal(signal.SIGKILL)
            child.wait()
            self.assertTrue(os.path.exists(thermo_part))
            self.assertTrue(os.path.exists(xyz_part))
            self.assertFalse(os.path.exists(os.path.join(out, "thermo.csv")))

            run = macromd.open_run(out)
            self.assertFalse(run.complete)
            self.assertEqual(run.manifest["status"], "running")
            t = run.thermo
            with open(thermo_part) as f:
                whole = f.read().split("\n")[1:-1]  # rows that end with a newline
            self.assertEqual(len(t), len([r for r in whole if r]))
            self.assertGreaterEqual(len(t), 12)
            np.testing.assert_array_equal(t["step"], np.arange(len(t)) * 10)
            self.assertTrue(np.all(np.isfinite(t["potential_energy"])))

            frames = run.trajectory(xyz_part)
            self.assertGreaterEqual(len(frames), 1)
            self.assertEqual([f.step for f in frames], [20 * k for k in range(len(frames))])
            for frame in frames:
                self.assertEqual(frame.positions.shape, frames[0].positions.shape)
            # The same file cut inside its last frame (as a kill can leave it): the whole
            # frames before it are read, the cut one is not.
            with open(xyz_part) as f:
                xyz = f.read()
            n = int(xyz.split("\n", 1)[0])
            frame_lines = n + 2
            lines = xyz.split("\n")
            cut_at = frame_lines * (len(frames) - 1) + 2 + n // 2
            with open(xyz_part, "w") as f:
                f.write("\n".join(lines[:cut_at]) + "\n" + lines[cut_at][:3])
            self.assertEqual(len(run.trajectory(xyz_part)), len(frames) - 1)

            # H5MD: read as far as HDF5 can (every frame the writer flushed before the kill).
            h5 = run.trajectory(os.path.join(out, "trajectory.h5.part"))
            self.assertGreaterEqual(len(h5), len(frames) - 1)
            for a, b in zip(h5, frames):
                self.assertEqual(a.step, b.step)
                np.testing.assert_allclose(a.positions, b.positions[:, :2], rtol=0, atol=1e-12)
        finally:
            shutil.rmtree(scratch)

    def test_not_a_run_directory(self):
        with self.assertRaises(FileNotFoundError):
            macromd.open_run(tempfile.gettempdir())


class RunFromDict(unittest.TestCase):
    def test_dict_scenario_with_overrides_and_bad_input(self):
        import tomllib
        with open(SCENARIO, "rb") as f:
            scenario = tomllib.load(f)
        scenario["output"] = {"thermo": 10}
        run = macromd.run(scenario, binary=BINARY, threads=1, stage__main__steps=30)
        try:
            np.testing.assert_array_equal(run.thermo["step"], [0, 10, 20, 30])
        finally:
            shutil.rmtree(os.path.dirname(run.path))
        with self.assertRaises(macromd.MacromdError) as caught:
            macromd.run(scenario, binary=BINARY, sets={"simulation.timestep": -1.0})
        self.assertEqual(caught.exception.status, 2)
        self.assertIn("timestep", caught.exception.output)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
