"""Running macromd from Python: a scenario (dict or file) in, a Run out."""

import math
import os
import shutil
import subprocess
import tempfile

from macromd.run_dir import open_run


class MacromdError(RuntimeError):
    """macromd exited with an error; `status` is its exit status (2: bad input, 1: failed run,
    3: unstable), `output` what it printed."""

    def __init__(self, status, output):
        super().__init__(f"macromd exited with status {status}:\n{output}")
        self.status, self.output = status, output


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"{v} has no TOML scenario value")
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    try:  # numpy scalars
        return _toml_value(v.item())
    except AttributeError:
        raise TypeError(f"cannot write {type(v).__name__} to a scenario") from None


def _key(k):
    k = str(k)
    return k if k.replace("_", "").replace("-", "").isalnum() else _toml_value(k)


def scenario_text(scenario):
    """A scenario dict as TOML: top-level tables as [section], lists of tables as [[section]]."""
    out = []
    for name, value in scenario.items():
        if isinstance(value, dict):
            out.append(f"[{_key(name)}]")
            out += [f"{_key(k)} = {_toml_value(v)}" for k, v in value.items()]
        elif isinstance(value, (list, tuple)) and value and all(isinstance(t, dict) for t in value):
            for index, table in enumerate(value):
                if index:
                    out.append("")
                out.append(f"[[{_key(name)}]]")
                out += [f"{_key(k)} = {_toml_value(v)}" for k, v in table.items()]
        else:
            out.append(f"{_key(name)} = {_toml_value(value)}")
        out.append("")
    return "\n".join(out)


def _binary(binary):
    if binary:
        return binary
    return os.environ.get("MACROMD", "macromd")


def run(scenario, out=None, binary=None, threads=None, force=True, sets=None, **overrides):
    """Runs `scenario` (a path, or a dict written to a temporary TOML file) with `macromd run`
    and returns the Run (import paths in a dict must be absolute). Overrides are `--set` arguments: `sets={"stage.main.steps": 100}`, or as
    keywords with `__` for the dots (`stage__main__steps=100`). `out` defaults to `run` in a new temporary
    folder. The binary is `binary`, else $MACROMD, else `macromd` on PATH. Raises MacromdError
    when macromd fails."""
    all_sets = dict(sets or {})
    all_sets.update({k.replace("__", "."): v for k, v in overrides.items()})
    with tempfile.TemporaryDirectory() as scratch:
        if isinstance(scenario, dict):
            # Written to a scratch folder: import files of a dict scenario need absolute paths.
            path = os.path.join(scratch, "scenario.toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(scenario_text(scenario))
        else:
            path = os.fspath(scenario)
        made = None
        if out is None:
            # A folder of its own, not made yet: --force replaces only macromd's run directories.
            made = tempfile.mkdtemp(prefix="macromd-run-")
            out = os.path.join(made, "run")
        command = [_binary(binary), "run", path, "--out", os.fspath(out), "--quiet"]
        if force:
            command.append("--force")
        if threads:
            command += ["--threads", str(threads)]
        for key, value in all_sets.items():
            command += ["--set", f"{key}={_toml_value(value)}"]
        done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        if made and done.returncode == 2:  # bad input: nothing was run, nothing worth keeping
            shutil.rmtree(made, ignore_errors=True)
        raise MacromdError(done.returncode, done.stdout + done.stderr)
    return open_run(os.fspath(out))
