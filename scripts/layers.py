#!/usr/bin/env python3
"""Checks the crate's layering from its `use` lines (test modules aside):
no two modules import each other, and no module imports a higher layer.
Exits 1 and names each offending import."""
import pathlib
import re
import sys

# Lowest first; a module may import its own layer or any lower one.
LAYERS = ["math", "tick", "rng", "snapshot", "physics", "character", "script", "arena", "input", "game",
          "scenario", "render", "play", "measure", "web"]

src = pathlib.Path(__file__).resolve().parent.parent / "src"
def name(path):
    parts = list(path.relative_to(src).with_suffix("").parts)
    if parts[-1] == "mod":
        parts.pop()
    return "::".join(parts)

files = [p for p in src.rglob("*.rs") if "bin" not in p.relative_to(src).parts and p.name != "lib.rs"]
modules = {name(p): p for p in files}
deps = {}
for m, path in modules.items():
    text = re.split(r"#\[cfg\(test\)\]\s*mod tests", path.read_text())[0]
    found = set()
    for use in re.findall(r"crate::((?:[a-z_0-9]+::)*[a-z_0-9]+)", text):
        parts = use.split("::")
        for k in range(len(parts), 0, -1):
            if "::".join(parts[:k]) in modules:
                found.add("::".join(parts[:k]))
                break
    if re.search(r"use super::", text) and "::" in m:
        found.add(m.rsplit("::", 1)[0])
    found.discard(m)
    deps[m] = found

problems = []
for a, ds in sorted(deps.items()):
    for b in sorted(ds):
        if a in deps.get(b, ()) and a < b:
            problems.append(f"{a} and {b} import each other")
        ta, tb = a.split("::")[0], b.split("::")[0]
        if ta not in LAYERS or tb not in LAYERS:
            problems.append(f"{a} -> {b}: a module outside scripts/layers.py's LAYERS")
        elif LAYERS.index(tb) > LAYERS.index(ta):
            problems.append(f"{a} imports {b}, a higher layer")
for p in problems:
    print("layers:", p, file=sys.stderr)
print(f"layers: {len(modules)} modules, {sum(map(len, deps.values()))} imports, {len(problems)} problems")
sys.exit(1 if problems else 0)
