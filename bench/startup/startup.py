#!/usr/bin/env python3
"""Process start-up and per-style compile time of stylc, against glslangValidator on the same
GLSL, and stylrun's start-up and time to its first frame.

Every measurement is the wall time of a whole process (what a build system pays per style).
Rounds are interleaved: each round runs every command once, in a shuffled order, so drift in
the machine's load touches all of them alike. Reported: the median over the rounds, and for
each ratio the median of the per-round ratios with the spread of those ratios (25th to 75th
percentile).

usage: startup.py BUILD_DIR [--rounds N] [--old OLD_BUILD_DIR] [--out FILE]
  --old   also time the stylc and stylrun of another build (for example the one before a change),
          side by side in the same rounds
"""
import argparse
import os
import platform
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_once(cmd, env=None):
    start = time.perf_counter()
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    elapsed = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), r.stderr.decode(errors="replace")))
    return elapsed


def quantile(xs, q):
    xs = sorted(xs)
    i = (len(xs) - 1) * q
    lo, hi = int(i), min(int(i) + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (i - lo)


def machine():
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mesa = "?"
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "mesa-vulkan-drivers"], capture_output=True, text=True)
        mesa = out.stdout.strip() or "?"
    except OSError:
        pass
    load = os.getloadavg()
    return "%s, %d cores, Mesa %s, load %.2f %.2f %.2f" % (cpu, os.cpu_count(), mesa, *load)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--old")
    ap.add_argument("--out")
    args = ap.parse_args()
    stylc = os.path.join(args.build, "bin", "stylc")
    stylrun = os.path.join(args.build, "bin", "stylrun")
    glslang = shutil.which("glslangValidator")
    if not glslang:
        sys.exit("glslangValidator is not installed (Debian glslang-tools)")
    styles = sorted(f for f in os.listdir(os.path.join(ROOT, "styles")) if f.endswith(".yaml"))
    tmp = tempfile.mkdtemp(prefix="stylc_startup_")

    # The GLSL glslangValidator compiles: every pass stylc writes for the style.
    passes = {}
    for s in styles:
        name = s[:-5]
        out = os.path.join(tmp, "ref", name + ".glsl")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        subprocess.run([stylc, os.path.join(ROOT, "styles", s), "-o", out], check=True)
        passes[name] = sorted(os.path.join(tmp, "ref", f) for f in os.listdir(os.path.join(tmp, "ref"))
                              if f.startswith(name + ".") and f.endswith(".glsl"))

    commands = {}  # key -> list of argv (run one after the other; their times add up)
    commands["stylc --version"] = [[stylc, "--version"]]
    commands["glslangValidator --version"] = [[glslang, "--version"]]
    commands["stylrun --version"] = [[stylrun, "--version"]]
    frame = ["styles/toon.yaml", "--mesh", "builtin:sphere", "--size", "256x256"]
    commands["stylrun first frame"] = [[stylrun, *frame, "-o", os.path.join(tmp, "frame.png")]]
    if args.old:
        for tool in ("stylc", "stylrun"):
            exe = os.path.join(args.old, "bin", tool)
            commands["old " + tool + " --version"] = [[exe, "--version"]]
        commands["old stylrun first frame"] = [[os.path.join(args.old, "bin", "stylrun"), *frame, "-o",
                                                os.path.join(tmp, "old_frame.png")]]
    for name in passes:
        src = os.path.join(ROOT, "styles", name + ".yaml")
        commands["stylc glsl " + name] = [[stylc, src, "-o", os.path.join(tmp, "a", name + ".glsl")]]
        commands["stylc spirv " + name] = [[stylc, src, "--target", "spirv", "-o", os.path.join(tmp, "b", name + ".spv")]]
        commands["glslangValidator " + name] = [[glslang, "-V", "-S", "frag", p, "-o", os.path.join(tmp, "c", os.path.basename(p) + ".spv")]
                                                for p in passes[name]]
        if args.old:
            old = os.path.join(args.old, "bin", "stylc")
            commands["old stylc glsl " + name] = [[old, src, "-o", os.path.join(tmp, "d", name + ".glsl")]]
    for d in "abcd":
        os.makedirs(os.path.join(tmp, d), exist_ok=True)
    env = dict(os.environ, VK_ICD_FILENAMES="/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")

    times = {k: [] for k in commands}
    keys = list(commands)
    rng = random.Random(1)
    for k in keys:  # one warm-up round: page cache, shader caches
        for c in commands[k]:
            run_once(c, env)
    for _ in range(args.rounds):
        rng.shuffle(keys)
        for k in keys:
            times[k].append(sum(run_once(c, env) for c in commands[k]))

    def med(k):
        return statistics.median(times[k]) * 1000

    def ratio(a, b):
        rs = [x / y for x, y in zip(times[a], times[b])]
        return statistics.median(rs), quantile(rs, 0.25), quantile(rs, 0.75)

    lines = []
    lines.append("Measured by `bench/startup/startup.py` (%d interleaved rounds), %s." % (args.rounds, machine()))
    if args.old:
        lines.append("\"old\" is the build given with --old, timed in the same rounds.")
    lines.append("")
    lines.append("| process | median |")
    lines.append("|---|---|")
    for k in ["stylc --version", "glslangValidator --version", "stylrun --version", "stylrun first frame"] + (
            ["old stylc --version", "old stylrun --version", "old stylrun first frame"] if args.old else []):
        lines.append("| `%s` | %.1f ms |" % (k, med(k)))
    lines.append("")
    r = ratio("stylc --version", "glslangValidator --version")
    lines.append("`stylc --version` against `glslangValidator --version`: x%.2f (%.2f–%.2f)." % r)
    if args.old:
        r = ratio("stylrun first frame", "old stylrun first frame")
        lines.append("stylrun's first frame (toon, 256x256, lavapipe) against the old build: x%.2f (%.2f–%.2f)." % r)
    lines.append("")
    header = "| style | passes | `glslangValidator -V` | `stylc` (glsl) | ratio | `stylc --target spirv` | ratio |"
    sep = "|---|---|---|---|---|---|---|"
    if args.old:
        header += " old `stylc` (glsl) | new / old |"
        sep += "---|---|"
    lines.append(header)
    lines.append(sep)
    worst = 0
    for name in passes:
        g = "glslangValidator " + name
        a, b = ratio("stylc glsl " + name, g), ratio("stylc spirv " + name, g)
        worst = max(worst, a[0], b[0])
        row = "| %s | %d | %.1f ms | %.1f ms | x%.2f (%.2f–%.2f) | %.1f ms | x%.2f (%.2f–%.2f) |" % (
            name, len(passes[name]), med(g), med("stylc glsl " + name), *a, med("stylc spirv " + name), *b)
        if args.old:
            row += " %.1f ms | x%.2f (%.2f–%.2f) |" % (med("old stylc glsl " + name), *ratio("stylc glsl " + name, "old stylc glsl " + name))
        lines.append(row)
    lines.append("")
    lines.append("Worst per-style median ratio to glslangValidator: x%.2f (goal: at most x1.2)." % worst)
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    print(text)
    shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
