#!/usr/bin/env python3
"""Checks the folder layering of src/macromd/ against docs/architecture.md.

docs/architecture.md has a table under "## Layers" whose rows read
    | `folder` | `lower`, `other` | job |
naming, per folder, the folders it may include directly. A folder may include what those may
include (the transitive closure), and nothing else. This script reads every #include
"macromd/<folder>/..." of every file under src/macromd/<folder>/ and fails on
  - an include of a folder the table does not allow (an arrow against the order),
  - a cycle among folders (which the table, being acyclic, also rules out),
  - a folder under src/macromd/ that the table does not list,
  - a table that has a cycle itself or names a folder it does not list.

Usage: check_layering.py SOURCE_DIR   (the repository root: src/macromd/ and docs/ under it)
Exit status 0 when the layering holds, 1 with one line per violation otherwise.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]macromd/([A-Za-z0-9_]+)/([^">]+)[">]')
ROW = re.compile(r'^\|\s*`([a-z0-9_]+)/?`\s*\|([^|]*)\|')


def read_layers(doc_path):
    """Folder -> set of folders it may include directly, from the "## Layers" table."""
    layers = {}
    in_section = False
    with open(doc_path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("## "):
                in_section = line.strip() == "## Layers"
                continue
            if not in_section:
                continue
            m = ROW.match(line)
            if m:
                layers[m.group(1)] = set(re.findall(r"`([a-z0-9_]+)/?`", m.group(2)))
    return layers


def closure(layers):
    """Folder -> every folder reachable through the table, or raises on a cycle."""
    done, active, reach = set(), set(), {}

    def visit(folder, path):
        if folder in done:
            return
        if folder in active:
            cycle = path[path.index(folder):] + [folder]
            raise ValueError("docs/architecture.md's layers have a cycle: " + " -> ".join(cycle))
        active.add(folder)
        out = set()
        for lower in layers.get(folder, ()):
            visit(lower, path + [folder])
            out |= {lower} | reach[lower]
        active.discard(folder)
        done.add(folder)
        reach[folder] = out

    for folder in sorted(layers):
        visit(folder, [])
    return reach


def read_includes(src):
    """(folder, included folder) -> ["file:line -> included path", ...] for cross-folder includes."""
    edges = {}
    for folder in sorted(os.listdir(src)):
        root = os.path.join(src, folder)
        if not os.path.isdir(root):
            continue
        for dirpath, _, files in os.walk(root):
            for name in sorted(files):
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if m and m.group(1) != folder:
                            where = f"{os.path.relpath(path, src)}:{number}"
                            edges.setdefault((folder, m.group(1)), []).append(
                                f"{where} includes macromd/{m.group(1)}/{m.group(2)}")
    return edges


def folder_cycles(edges):
    """Strongly connected components with more than one folder (Tarjan)."""
    graph = {}
    for a, b in edges:
        graph.setdefault(a, set()).add(b)
        graph.setdefault(b, set())
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def strong(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            strong(v)
    return out


def check(source_dir):
    """The list of violations (empty when the layering holds)."""
    src = os.path.join(source_dir, "src", "macromd")
    doc = os.path.join(source_dir, "docs", "architecture.md")
    layers = read_layers(doc)
    problems = []
    if not layers:
        return [f"{doc}: no '## Layers' table of `folder` | `may include` rows"]
    for folder, lower in sorted(layers.items()):
        for name in sorted(lower - layers.keys()):
            problems.append(f"{doc}: `{folder}` may include `{name}`, which the table does not list")
    try:
        reach = closure(layers)
    except ValueError as e:
        return problems + [f"{doc}: {e}"]
    folders = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))
    for folder in folders:
        if folder not in layers:
            problems.append(f"src/macromd/{folder}/ is not in docs/architecture.md's layers table")
    edges = read_includes(src)
    for component in folder_cycles(edges):
        problems.append("folder cycle: " + " <-> ".join(component))
    for (a, b), sites in sorted(edges.items()):
        if a in layers and b not in reach[a]:
            allowed = ", ".join(sorted(reach[a])) or "nothing"
            for site in sites:
                problems.append(f"src/macromd/{site}: {a}/ may include only {allowed}")
    return problems


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering violation(s); see docs/architecture.md, ## Layers")
        return 1
    print("layering holds")
    return 0


if __name__ == "__main__":
    sys.exit(main())
