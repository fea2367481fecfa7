"""Read macromd run directories from Python (pure Python on numpy; docs/python.md).

    import macromd
    run = macromd.open_run("runs/quickstart")
    run.thermo["temperature"]          # numpy array, one value per thermo row
    run.thermo.frame()                 # the same as a pandas DataFrame (when pandas is installed)
    w = run.fields()[-1]               # the last averaging window of [[output.field]]
    w.grid("density"), w.coordinates   # cell values indexed [ix, iy(, iz)], cell centres
    run.manifest["status"]
    for frame in run.trajectory(): frame.positions

    run = macromd.run({"simulation": {...}, ...}, out="runs/x", **{"stage.main.steps": 100})

Partly written runs read too: a file still named `NAME.part` (the run is going on, or stopped)
is read in its place, up to its last whole line, and `Run.complete` says whether the run ended.
"""

from macromd.run_dir import (FieldWindow, Frame, Run, Table, open_run)  # noqa: F401
from macromd.runner import MacromdError, run, scenario_text  # noqa: F401

__all__ = ["open_run", "run", "Run", "Table", "FieldWindow", "Frame", "MacromdError",
           "scenario_text"]
