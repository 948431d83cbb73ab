"""Reads a manifest (docs/manifest.md) and refuses what this add-on cannot draw as the contract says.

Everything a pass needs is checked here, before any GPU work, so a style is either drawn as
stylrun draws it or refused with a message naming what is missing.
"""
import json
import os

KNOWN_GBUFFER = {"normal", "depth", "position", "tangent", "back_depth", "mean_curvature"}
KNOWN_SEMANTICS = {"light", "view", "object", "viewport", "param", "shadow_matrix"}
KNOWN_RESOLUTIONS = {"full", "half", "fixed"}  # fixed: a shadow map's own `size`
# A manifest or shader larger than this is not one stylc wrote for a style.
MAX_FILE_BYTES = 16 << 20


class Refusal(Exception):
    """A style this add-on does not draw, with the reason shown in the UI."""


def _read(path):
    if os.path.getsize(path) > MAX_FILE_BYTES:
        raise Refusal("%s is over %d bytes" % (path, MAX_FILE_BYTES))
    with open(path, encoding="utf-8") as f:
        return f.read()


def load(path):
    """(manifest, {pass name: shader text without its #version line}), or Refusal."""
    m = json.loads(_read(path))
    folder = os.path.dirname(path)
    if m.get("mode", "deferred") != "deferred":
        raise Refusal("mode '%s': the add-on draws deferred styles" % m.get("mode"))
    for channel in m["gbuffer"]:
        if channel not in KNOWN_GBUFFER:
            raise Refusal("G-buffer channel '%s' is not one the add-on draws" % channel)
    shaders = {}
    for p in m["passes"]:
        # A deferred style's passes are full-screen but its shadow maps, drawn from a light.
        if p.get("kind") != ("mesh" if p.get("role") == "shadow" else "fullscreen"):
            raise Refusal(
                "pass '%s' is of kind '%s': a deferred style's passes are full-screen (a shadow map, a mesh)"
                % (p["name"], p.get("kind"))
            )
        if p.get("resolution", "full") not in KNOWN_RESOLUTIONS:
            raise Refusal(
                "pass '%s' has resolution '%s', which the add-on does not know"
                % (p["name"], p.get("resolution"))
            )
        if p.get("language") != "glsl330":
            raise Refusal("pass '%s' is in '%s', not glsl330" % (p["name"], p.get("language")))
        text = _read(os.path.join(folder, p["shader"]))
        # Blender writes its own #version line and declarations before a shader's text.
        shaders[p["name"]] = "\n".join(
            "" if line.startswith("#version") else line for line in text.splitlines()
        )
    if m.get("uniforms"):
        for member in m["uniforms"]["members"]:
            if member["semantic"] not in KNOWN_SEMANTICS:
                raise Refusal(
                    "uniform '%s' has semantic '%s', which the add-on does not know"
                    % (member["name"], member["semantic"])
                )
    for b in m["bindings"]:
        if b["type"] not in ("uniform_buffer", "combined_image_sampler"):
            raise Refusal("binding '%s' is a '%s'" % (b["name"], b["type"]))
    return m, shaders


def mesh_needs(m):
    """What the G-buffer reads from the mesh beyond positions and normals."""
    return {c for c in m["gbuffer"] if c in ("tangent", "mean_curvature")}
