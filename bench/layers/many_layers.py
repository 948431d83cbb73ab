#!/usr/bin/env python3
"""Compile time against the number of layers, up to the format's limit of 64 (docs/limits.md).

Writes styles of N layers, each a behavior expression of TERMS map(offset(...)) terms (70 keeps
it under the 4096-character and 64-level limits of one expression), and times `stylc` on each:
the median wall time of --runs runs, per target. Prints a Markdown table.

  bench/layers/many_layers.py build/bin/stylc [--layers 8,16,32,64] [--targets glsl,hlsl] [--runs 3]
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

BASICS = ["silhouette", "specular(kicker)", "diffuse(key)", "specular(key)", "diffuse(kicker)", "curvature"]


def style(layers, terms):
    out = ["stylc: 1", f"name: layers{layers}", "lights:", "  key: { azimuth: 35, elevation: 40 }",
           "  kicker: { azimuth: -120, elevation: 10 }", "noise:"]
    out += [f"  n{k}: {{ type: cellular, frequency: {5 + k}.5, regularity: 0.3, seed: {k} }}" for k in range(6)]
    out.append("maps:")
    for i in range(layers):
        out.append(f"  v{i}: {{ stops: [[0.0, 0.0], [0.{i % 8 + 1}, 0.2], [1.0, 1.0]] }}")
        out.append(f'  c{i}: {{ stops: [[0.0, "#{i * 3 % 256:02x}2030"], [0.5, "#80{i * 7 % 256:02x}40"], [1.0, "#ffffff"]] }}')

    # A balanced tree of multiply/screen, so that the nesting stays within the limit.
    def tree(xs, depth=0):
        if len(xs) == 1:
            return xs[0]
        h = len(xs) // 2
        return f"{'screen' if depth % 2 else 'multiply'}({tree(xs[:h], depth + 1)}, {tree(xs[h:], depth + 1)})"

    out.append("layers:")
    for i in range(layers):
        terms_i = [f"map(offset({BASICS[(i + k) % 6]}, n{(i + 2 * k + 1) % 6}, 0.{k % 9 + 1}), v{(i + k) % layers})"
                   for k in range(terms)]
        out += [f"  - name: layer{i}", f'    behavior: "{tree(terms_i)}"', f"    color_map: c{i}", "    opacity: 0.5"]
        if i:
            out.append(f"    blend: {['multiply', 'screen'][i % 2]}")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("stylc")
    ap.add_argument("--layers", default="8,16,32,64")
    ap.add_argument("--terms", type=int, default=70)
    ap.add_argument("--targets", default="glsl")
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        print("| layers | style bytes | target | wall s (median) |")
        print("|---|---|---|---|")
        for n in map(int, a.layers.split(",")):
            path = os.path.join(tmp, f"layers{n}.yaml")
            with open(path, "w") as f:
                f.write(style(n, a.terms))
            for target in a.targets.split(","):
                times = []
                for _ in range(a.runs):
                    start = time.monotonic()
                    subprocess.run([a.stylc, path, "--target", target, "-o", os.path.join(tmp, "out")], check=True)
                    times.append(time.monotonic() - start)
                print(f"| {n} | {os.path.getsize(path)} | {target} | {statistics.median(times):.2f} |", flush=True)


if __name__ == "__main__":
    main()
