"""Runs stylc on a style file and keeps, per file, the last good result and the last diagnostic.

A style is compiled again when the file, or an image its depfile names, changes (polled at draw
time, as the live page does); a failed compile keeps the last good result, so the image stays.
"""
import os
import re
import shutil
import subprocess
import tempfile

from . import manifest as manifest_mod

# OpenGL 3.3 is what Blender's `gpu` module compiles (its #version line is Blender's own).
TARGET = "glsl330"
# A compile that takes longer is stopped: the style stays at its last good result.
TIMEOUT_S = 60
# The diagnostic kept for the UI: the first lines and characters of stylc's messages.
MAX_DIAGNOSTIC_LINES = 40
MAX_DIAGNOSTIC_CHARS = 8000

_LOCATED = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?:fatal )?error: (?P<message>.*)$")
# Any located line of stylc's (error or note), for the UI.
LOCATED_LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<rest>.*)$")


def find_tool(name, stylc_preference=""):
    """stylc (name "stylc") or a program of its build (stylrun): the add-on's stylc preference or
    the program beside it, $STYLC (or $STYLRUN) or the program beside it, PATH, then the build
    tree's bin folder beside the add-on's source."""
    candidates = []
    for stylc, own in (
        (stylc_preference, ""),
        (os.environ.get("STYLC", ""), os.environ.get(name.upper(), "")),
    ):
        if own:
            candidates.append(own)
        if stylc:
            candidates.append(stylc if name == "stylc" else os.path.join(os.path.dirname(stylc), name))
    candidates.append(shutil.which(name) or "")
    here = os.path.dirname(os.path.abspath(__file__))
    candidates.append(os.path.join(here, "..", "..", "build", "bin", name))
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
    return None


def find_stylc(preference=""):
    return find_tool("stylc", preference)


class Compiled:
    """One successful compile: the manifest, every pass's shader text, the files it read."""

    def __init__(self, folder, manifest, shaders, depends):
        self.folder = folder
        self.manifest = manifest
        self.shaders = shaders
        self.depends = depends
        self.generation = 0


class StyleState:
    def __init__(self, path):
        self.path = path
        self.good = None
        self.diagnostic = None  # stylc's messages (or the add-on's refusal) of the last attempt
        self.location = None  # (file, line, col) of the first located error
        self.stamp = None
        self.compiles = 0


STATES = {}
_generation = 0


def _stamp(paths):
    out = []
    for p in paths:
        try:
            st = os.stat(p)
            out.append((p, st.st_mtime_ns, st.st_size))
        except OSError:
            out.append((p, None, None))
    return tuple(out)


def _read_depfile(path):
    """The prerequisites of a Make depfile as stylc writes it (spaces escaped by a backslash)."""
    with open(path, encoding="utf-8") as f:
        text = f.read().replace("\\\n", " ")
    _, _, deps = text.partition(": ")
    names, current, escaped = [], "", False
    for ch in deps:
        if escaped:
            current += ch
            escaped = False
        elif ch == "\\":
            escaped = True
        elif ch.isspace():
            if current:
                names.append(current)
            current = ""
        else:
            current += ch
    if current:
        names.append(current)
    return names


def _clip(text):
    lines = text.strip().splitlines()
    if len(lines) > MAX_DIAGNOSTIC_LINES:
        lines = lines[:MAX_DIAGNOSTIC_LINES] + ["... (%d more lines)" % (len(lines) - MAX_DIAGNOSTIC_LINES)]
    return "\n".join(lines)[:MAX_DIAGNOSTIC_CHARS]


def _fail(state, text):
    state.diagnostic = _clip(text)
    state.location = None
    for line in state.diagnostic.splitlines():
        m = _LOCATED.match(line)
        if m:
            state.location = (m["file"], int(m["line"]), int(m["col"]))
            break


def refresh(path, stylc, cache_root=None):
    """The style's state, compiled again first if the file or an image it reads changed."""
    global _generation
    path = os.path.abspath(path)
    state = STATES.setdefault(path, StyleState(path))
    watched = [path] + (state.good.depends if state.good else [])
    stamp = _stamp(sorted(set(watched)))
    if stamp == state.stamp:
        return state
    state.stamp = stamp
    state.compiles += 1
    if not stylc:
        _fail(
            state, "stylc not found: set its path in the add-on's preferences, put it on PATH or set $STYLC"
        )
        return state
    if not os.path.isfile(path):
        _fail(state, "%s: no such style file" % path)
        return state
    folder = tempfile.mkdtemp(prefix="stylc-blender-", dir=cache_root)
    out = os.path.join(folder, "style.frag")
    command = [
        stylc,
        path,
        "--target",
        TARGET,
        "--mode",
        "deferred",
        "-o",
        out,
        "-MD",
        "-MF",
        os.path.join(folder, "style.d"),
    ]
    try:
        run = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT_S)
        ok, messages = run.returncode == 0, run.stderr + run.stdout
        if not ok and not messages.strip():
            messages = "stylc exited with status %d" % run.returncode
    except subprocess.TimeoutExpired:
        ok, messages = False, "%s: stylc took over %d s; stopped" % (path, TIMEOUT_S)
    except OSError as e:
        ok, messages = False, "cannot run %s: %s" % (stylc, e)
    if ok:
        try:
            manifest, shaders = manifest_mod.load(os.path.join(folder, "style.json"))
            depends = [
                os.path.abspath(os.path.join(os.getcwd(), d))
                for d in _read_depfile(os.path.join(folder, "style.d"))
            ]
        except manifest_mod.Refusal as e:
            ok, messages = False, "%s: %s" % (path, e)
        except (OSError, ValueError, KeyError, TypeError) as e:
            ok, messages = False, "%s: stylc's output is unreadable: %r" % (path, e)
    if not ok:
        shutil.rmtree(folder, ignore_errors=True)
        _fail(state, messages)
        return state
    if state.good:
        shutil.rmtree(state.good.folder, ignore_errors=True)
    _generation += 1
    state.good = Compiled(folder, manifest, shaders, depends)
    state.good.generation = _generation
    state.diagnostic = None
    state.location = None
    after = _stamp(sorted(set([path] + depends)))
    before = {p: (mtime, size) for p, mtime, size in stamp}
    # A file saved while stylc ran was compiled in its older version: compile again at the next draw.
    saved_meanwhile = any(p in before and before[p] != (mtime, size) for p, mtime, size in after)
    state.stamp = None if saved_meanwhile else after
    return state


def changed():
    """Whether a style file or an image one reads changed since its last compile (a poll's check)."""
    for state in list(STATES.values()):  # a render thread may add a style meanwhile
        watched = [state.path] + (state.good.depends if state.good else [])
        if _stamp(sorted(set(watched))) != state.stamp:
            return True
    return False


def forget_all():
    for state in STATES.values():
        if state.good:
            shutil.rmtree(state.good.folder, ignore_errors=True)
    STATES.clear()
