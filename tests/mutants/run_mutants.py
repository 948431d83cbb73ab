#!/usr/bin/env python3
"""The mutant run: every deliberate compiler fault of a -DSTYLC_MUTANTS=ON build, one at a time,
against the three checks, and a table of which caught it (docs/independent-checks.md).

    run_mutants.py BUILD [--only NAME ...] [--doc]

BUILD holds that build's stylc, stylrun, stylc_mutants and the independent tests. The checks:

- validate:  `stylrun STYLE --validate` on the knot for every style of the corpus (the GPU against
             the CPU evaluation of the compiler's optimized IR);
- atlas:     tests/independent/exact_atlas_test.cpp (the atlas against maps from their stops);
- reference: tests/independent/style_reference_test.cpp (images against the style evaluated from
             its file).

First the build runs without a mutant: every check must pass there, or nothing the mutants show
means anything. A mutant is caught when at least one check fails with it switched on. Exits 1
unless every mutant is caught. --doc writes the table into docs/independent-checks.md.
"""
import argparse
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CORPUS_DIRS = ["styles", "tests/golden/good", "tests/stylegen/regressions"]
# Each run of a check is bounded: a mutant that hangs a program counts as caught, and says so.
TIMEOUT_S = 600


def run(cmd, mutant, timeout=TIMEOUT_S):
    env = dict(os.environ)
    env.pop("STYLC_MUTANT", None)
    if mutant:
        env["STYLC_MUTANT"] = mutant
    try:
        p = subprocess.run(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=timeout)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        return None, "timed out after %d s" % timeout


def corpus():
    return sorted(p for d in CORPUS_DIRS for p in (ROOT / d).glob("*.yaml"))


def check_validate(build, mutant, tmp):
    """The styles whose --validate fails, each with why: 'validation' (over the tolerance) or
    'error' (stylrun or the compiler stopped: an internal error, a crash, a hang)."""
    failed = []
    for style in corpus():
        rc, out = run([str(build / "bin/stylrun"), str(style), "--mesh", "builtin:knot", "--size", "96x96",
                       "--validate", "-o", str(Path(tmp) / "out.png")], mutant, timeout=120)
        if rc == 0:
            continue
        kind = "validation" if rc == 1 and "): FAILED" in out else "error"
        failed.append((style.relative_to(ROOT).as_posix(), kind, out.strip().splitlines()[-1:] or [""]))
    return failed


def check_gtest(binary, mutant, gtest_filter=None):
    """(passed, failing test names) of one independent test program."""
    cmd = [str(binary)] + (["--gtest_filter=" + gtest_filter] if gtest_filter else [])
    rc, out = run(cmd, mutant)
    names = sorted(set(re.findall(r"^\[  FAILED  \] (\S+\.\S+?)(?:,| \(|$)", out, re.M)))
    return rc == 0, names, out


def reference_misses(out):
    """The style and mesh pairs the style reference test printed below its 99.9 % bound."""
    pairs = []
    for name, mesh, pct in re.findall(r"^(\S+\.yaml) on (\S+): ([0-9.e+-]+) % of", out, re.M):
        if float(pct) < 99.9:
            pairs.append("%s on %s (%.1f %%)" % (name, mesh.replace("builtin:", ""), float(pct)))
    return pairs


def checks(build, mutant, tmp):
    validate = check_validate(build, mutant, tmp)
    atlas_ok, atlas_failed, _ = check_gtest(build / "bin/stylc_exact_atlas_tests", mutant)
    ref_ok, _, ref_out = check_gtest(build / "bin/stylc_style_reference_tests", mutant)
    return {"validate": validate, "atlas_ok": atlas_ok, "atlas_failed": atlas_failed,
            "reference_ok": ref_ok, "reference_misses": reference_misses(ref_out),
            "reference_tail": ref_out.strip().splitlines()[-3:]}


def describe(r):
    v = r["validate"]
    if not v:
        validate = "passes"
    else:
        kinds = sorted({k for _, k, _ in v})
        validate = "fails on %d (%s): %s" % (len(v), ", ".join(kinds), ", ".join(Path(s).stem for s, _, _ in v[:3]) +
                                            (", ..." if len(v) > 3 else ""))
    atlas = "passes" if r["atlas_ok"] else "fails (%d tests)" % len(r["atlas_failed"])
    if r["reference_ok"]:
        ref = "passes"
    elif r["reference_misses"]:
        m = r["reference_misses"]
        ref = "fails on %d: %s" % (len(m), ", ".join(m[:2]) + (", ..." if len(m) > 2 else ""))
    else:
        ref = "fails"
    return validate, atlas, ref


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", type=Path)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--doc", action="store_true")
    a = ap.parse_args()
    build = a.build.resolve()
    listing = subprocess.run([str(build / "bin/stylc_mutants")], stdout=subprocess.PIPE, text=True, check=True).stdout
    mutants = [line.split("\t") for line in listing.splitlines() if line]
    if a.only:
        mutants = [m for m in mutants if m[0] in a.only]
    started = time.time()
    with tempfile.TemporaryDirectory(prefix="stylc-mutants-") as tmp:
        base = checks(build, None, tmp)
        if base["validate"] or not base["atlas_ok"] or not base["reference_ok"]:
            print("the build fails its checks without a mutant:", describe(base), base["validate"], base["reference_tail"])
            return 1
        print("without a mutant: every check passes (%d styles validated)" % len(corpus()), flush=True)
        rows, caught = [], 0
        for name, where, fault in mutants:
            t = time.time()
            r = checks(build, name, tmp)
            validate, atlas, ref = describe(r)
            hit = bool(r["validate"]) or not r["atlas_ok"] or not r["reference_ok"]
            caught += hit
            rows.append("| `%s` | `%s` | %s | %s | %s | %s | %s |" %
                        (name, where, fault, validate, atlas, ref, "**caught**" if hit else "**missed**"))
            print("%-32s %s  [validate: %s; atlas: %s; reference: %s] (%.0f s)" %
                  (name, "caught" if hit else "MISSED", validate, atlas, ref, time.time() - t), flush=True)
    mesa = subprocess.run(["bash", "-c", "dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null"],
                          stdout=subprocess.PIPE, text=True).stdout.strip()
    table = "\n".join([
        "**%d of %d caught.** Run by `make mutants` (%s, %d cores, Mesa %s, lavapipe; %.0f minutes)."
        % (caught, len(mutants), platform.machine(), os.cpu_count(), mesa or "?", (time.time() - started) / 60),
        "",
        "| mutant | hook in `compiler/src/` | fault | `--validate` (corpus, knot) | atlas check | style reference | |",
        "|---|---|---|---|---|---|---|",
    ] + rows)
    print("\n" + table)
    (build / "mutants.md").write_text(table + "\n")
    if a.doc and not a.only:
        subprocess.run([sys.executable, str(ROOT / "scripts/replace-doc-section.py"), str(ROOT / "docs/independent-checks.md"),
                        "<!-- mutants:begin -->", "<!-- mutants:end -->", table], check=True)
    return 0 if caught == len(mutants) else 1


if __name__ == "__main__":
    sys.exit(main())
