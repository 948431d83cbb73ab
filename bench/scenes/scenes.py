#!/usr/bin/env python3
"""Frame time of stylrun --scene (docs/scenes.md, docs/accuracy-vs-time.md "Scenes"): the example
scene's breakdown, and the frame against the number of objects (1 to 64 spheres in a grid) drawn
with one style or with a style each. Prints a markdown table; lavapipe unless --device is given.

  python3 bench/scenes/scenes.py [--stylrun build/bin/stylrun] [--size 512x512] [--repeat 7]
"""
import argparse, os, re, shutil, subprocess, tempfile

def medians(out):
    """(what, median ms) of each timing line, in order (the shadow-map lines repeat their name)."""
    return [(m.group(1), float(m.group(2))) for m in re.finditer(r"^(.*?) ms: min [\d.]+ median ([\d.]+)", out, re.M)]

def run(stylrun, scene, args):
    out = subprocess.run([stylrun, "--scene", scene, *args], check=True, capture_output=True, text=True).stdout
    return medians(out)

def grid_scene(folder, n, styles, style_file):
    lines = ["objects:"]
    side = max(1, round(n ** 0.5 + 0.499))
    for k in range(n):
        x, z = k % side - (side - 1) / 2, k // side - (side - 1) / 2
        lines.append(f"  - {{ mesh: builtin:sphere, material: M{k % styles}, scale: 0.4, translation: [{x}, 0, {z}] }}")
    lines.append("materials:")
    for s in range(styles):
        copy = os.path.join(folder, f"style{s}.yaml")
        shutil.copyfile(style_file, copy)
        lines.append(f"  M{s}: style{s}.yaml")
    path = os.path.join(folder, f"grid-{n}-{styles}.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stylrun", default="build/bin/stylrun")
    ap.add_argument("--size", default="512x512")
    ap.add_argument("--repeat", default="7")
    ap.add_argument("--style", default="styles/toon.yaml")
    ap.add_argument("--device", default=None)
    a = ap.parse_args()
    common = ["--size", a.size, "--repeat", a.repeat] + (["--device", a.device] if a.device else [])
    t = run(a.stylrun, "examples/scenes/three-objects.yaml", common + ["--camera", "20,25,7.5"])
    print(f"three-objects.yaml at {a.size}, medians of {a.repeat} frames (ms):\n")
    print("| part | ms |\n|---|---|")
    for k, v in t:
        print(f"| {k.replace('  of which', '&nbsp;&nbsp;of which')} | {v:.3f} |")
    print(f"\nframe against objects ({a.style} copies, spheres in a grid) at {a.size}, median ms:\n")
    print("| objects | one style: frame | G-buffer | object pass | style passes | a style each: frame | G-buffer | object pass | style passes |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for n in (1, 4, 16, 64):
            cells = []
            for styles in (1, n):
                t = run(a.stylrun, grid_scene(folder, n, styles, a.style), common)
                d = dict(t)
                passes = sum(v for k, v in t if k.startswith("style "))
                cells += [f"{d['frame']:.2f}", f"{d['gbuffer']:.2f}", f"{d['objects']:.2f}", f"{passes:.2f}"]
            print(f"| {n} | " + " | ".join(cells) + " |")

if __name__ == "__main__":
    main()
