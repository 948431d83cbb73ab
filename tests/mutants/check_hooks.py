#!/usr/bin/env python3
"""The mutant table and the hooks agree (run in make test; the mutant run itself is make mutants):
every mutant of compiler/src/mutants/mutants.cpp has a hook `mutant("NAME")` in the file its row
names and nowhere else, and every hook names a mutant of the table. Exits 1 with each mismatch."""
import re
import sys
from pathlib import Path

src = Path(__file__).resolve().parents[2] / "compiler" / "src"
table = re.findall(r'^\s*\{"([a-z0-9-]+)", "([^"]+)", "', (src / "mutants" / "mutants.cpp").read_text(), re.M)
hooks = {}
for path in src.rglob("*.cpp"):
    if path.parent.name == "mutants":
        continue
    for name in re.findall(r'\bmutant\("([^"]+)"\)', path.read_text()):
        hooks.setdefault(name, set()).add(path.relative_to(src).as_posix())
errors = []
if len(table) < 12:
    errors.append("the table has %d mutants; the run asks for at least 12" % len(table))
for name, where in table:
    if hooks.get(name) != {where}:
        errors.append("mutant '%s': the table says %s, the hooks are in %s" % (name, where, sorted(hooks.get(name, [])) or "no file"))
for name in sorted(set(hooks) - {n for n, _ in table}):
    errors.append("hook mutant(\"%s\") in %s names no mutant of the table" % (name, sorted(hooks[name])))
for e in errors:
    print("check_hooks: " + e)
print("%d mutants, each hooked in the file its row names" % len(table) if not errors else "")
sys.exit(1 if errors else 0)
