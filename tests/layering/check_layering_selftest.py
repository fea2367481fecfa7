#!/usr/bin/env python3
"""The layering check itself must fail on what it is meant to catch: an upward include, a
folder cycle, an undocumented folder and a cyclic table, each in a small made-up tree."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_layering  # noqa: E402

TABLE = """# Architecture

## Layers

| folder | may include | job |
|---|---|---|
| `core/` | | state |
| `force/` | `core` | forces |
| `engine/` | `force` | loop |
{extra}
## Next
"""


def tree(files, extra=""):
    root = tempfile.mkdtemp()
    os.makedirs(os.path.join(root, "docs"))
    with open(os.path.join(root, "docs", "architecture.md"), "w") as f:
        f.write(TABLE.format(extra=extra))
    for path, text in files.items():
        full = os.path.join(root, "src", "macromd", path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w") as f:
            f.write(text)
    return root


def expect(problems, *needles):
    text = "\n".join(problems)
    for needle in needles:
        if needle not in text:
            print(f"FAIL: expected {needle!r} in:\n{text}")
            sys.exit(1)


def main():
    good = {"core/a.hpp": "", "force/b.hpp": '#include "macromd/core/a.hpp"\n',
            "engine/c.hpp": '#include "macromd/core/a.hpp"\n#include "macromd/force/b.hpp"\n'}
    problems = check_layering.check(tree(good))
    if problems:
        print("FAIL: a good tree was refused:", problems)
        return 1
    upward = dict(good, **{"core/d.cpp": '#include "macromd/engine/c.hpp"\n'})
    expect(check_layering.check(tree(upward)),
           "core/d.cpp:1 includes macromd/engine/c.hpp: core/ may include only nothing", "folder cycle: core <-> engine <-> force")
    sideways = dict(good, **{"io/w.hpp": '#include "macromd/core/a.hpp"\n'})
    expect(check_layering.check(tree(sideways)), "src/macromd/io/ is not in")
    expect(check_layering.check(tree(good, "| `io/` | `io2` | x |\n| `io2/` | `io` | y |\n")),
           "layers have a cycle")
    expect(check_layering.check(tree(good, "| `io/` | `nowhere` | x |\n")),
           "`io` may include `nowhere`, which the table does not list")
    print("layering check catches upward includes, cycles and undocumented folders")
    return 0


if __name__ == "__main__":
    sys.exit(main())
