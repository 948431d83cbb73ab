// stylrun --serve's edits (docs/live.md): the layer stack's controls (enabled, blend, opacity,
// order) and each map's stops (drag a stop; click it for its colour or value). Each change is one
// POST /edit naming the text it was made on (`base`); the server writes it into STYLE.yaml or
// refuses it, and the page then shows the new image through the same loop as an editor's save.
// window.stylcEdit is what the tests read.
"use strict";

// written: edits written; lastBase: the text the last one left; loaded: the text the controls show.
const edit = window.stylcEdit = { source: null, written: 0, lastBase: null, loaded: null, refused: null, error: null, loading: null };
const editor = document.getElementById("editor");
const editStatus = document.getElementById("edit-status");
const kBlends = ["normal", "multiply", "screen", "overlay", "add"];
const kTrack = 256;  // a map's strip, in CSS pixels

async function send(change) {
  if (!edit.source) return;
  try {
    const res = await fetch("/edit", { method: "POST", headers: { "Content-Type": "application/json" },
                                       body: JSON.stringify({ base: edit.source.base, ...change }) });
    const answer = await res.json();
    if (res.ok) {
      edit.source.base = answer.base;
      edit.lastBase = answer.base;
      edit.written += 1;
      edit.refused = null;
      editStatus.textContent = "written into the file";
      loadSource();  // the controls of the text just written (a load begun before it is dropped)
    } else {
      edit.refused = answer.error;
      editStatus.textContent = "not written: " + answer.error;
      loadSource();
    }
  } catch (e) {
    edit.error = String(e);
    editStatus.textContent = "edit: " + edit.error;
  }
}

function element(tag, props = {}, ...children) {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

function layerRow(l, i, count) {
  const path = ["layers", i];
  const enabled = element("input", { type: "checkbox", checked: l.enabled !== false, title: "enabled" });
  enabled.className = "enabled";
  enabled.onchange = () => send({ op: "set", path: [...path, "enabled"], value: { boolean: enabled.checked } });
  const blend = element("select", { className: "blend" }, ...kBlends.map((b) => element("option", { value: b, textContent: b })));
  blend.value = l.blend;
  blend.onchange = () => send({ op: "set", path: [...path, "blend"], value: { word: blend.value } });
  const opacity = element("input", { type: "range", className: "opacity", min: 0, max: 1, step: 0.01, value: l.opacity ?? 1 });
  opacity.onchange = () => send({ op: "set", path: [...path, "opacity"], value: { number: Number(opacity.value) } });
  const up = element("button", { className: "up", textContent: "\u25b2", disabled: i === 0, title: "move up (drawn earlier)" });
  up.onclick = () => send({ op: "move", path: ["layers"], from: i, to: i - 1 });
  const down = element("button", { className: "down", textContent: "\u25bc", disabled: i + 1 === count, title: "move down" });
  down.onclick = () => send({ op: "move", path: ["layers"], from: i, to: i + 1 });
  return element("div", { className: "row layer-edit" }, enabled, element("span", { textContent: l.name }), blend, opacity, up, down);
}

const hex2 = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, "0");
const cssColor = (v) => "#" + hex2(v[0]) + hex2(v[1]) + hex2(v[2]);

// A map's stops as handles on a track: drag one between its neighbours to move it; click it to
// choose its colour (a colour map) or type its value (a value map).
function mapEditor(m) {
  const track = element("div", { className: "track" });
  track.dataset.map = m.name;
  const pick = element("span", { className: "pick" });
  m.stops.forEach((s, k) => {
    if (s.position === null) return;
    const handle = element("div", { className: "stop", title: `stop ${k}` });
    handle.style.left = s.position * kTrack + "px";
    if (s.color && s.value.every((v) => v !== null)) handle.style.background = cssColor(s.value);
    const lo = k > 0 && m.stops[k - 1].position !== null ? m.stops[k - 1].position : 0;
    const hi = k + 1 < m.stops.length && m.stops[k + 1].position !== null ? m.stops[k + 1].position : 1;
    handle.onpointerdown = (e) => {
      e.preventDefault();
      handle.setPointerCapture(e.pointerId);
      const x0 = e.clientX, p0 = s.position;
      let p = p0;
      handle.onpointermove = (m2) => {
        p = Math.min(hi, Math.max(lo, p0 + (m2.clientX - x0) / kTrack));
        handle.style.left = p * kTrack + "px";
      };
      handle.onpointerup = () => {
        handle.onpointermove = handle.onpointerup = null;
        const rounded = Math.round(p * 1000) / 1000;
        if (rounded !== p0) send({ op: "set", path: ["maps", m.name, "stops", k, 0], value: { number: rounded } });
        else choose(k);
      };
    };
    track.append(handle);
  });
  // The chosen stop's value: a colour input keeps the stop's alpha; a number input for a value map.
  function choose(k) {
    const s = m.stops[k];
    const path = ["maps", m.name, "stops", k, 1];
    let input;
    if (s.color) {
      input = element("input", { type: "color", className: "stop-color", value: s.value.every((v) => v !== null) ? cssColor(s.value) : "#000000" });
      input.onchange = () => {
        const alpha = s.value[3] === null || s.value[3] >= 1 ? "" : hex2(s.value[3]);
        send({ op: "set", path, value: { color: input.value + alpha } });
      };
    } else {
      input = element("input", { type: "number", className: "stop-value", min: 0, max: 1, step: 0.01, value: s.value[0] ?? 0 });
      input.onchange = () => send({ op: "set", path, value: { number: Number(input.value) } });
    }
    pick.replaceChildren(`stop ${k} `, input);
  }
  return element("div", { className: "row map-edit" }, element("span", { textContent: m.name }), track, pick);
}

function render(source) {
  const rows = [element("h3", { textContent: "Edit (written into the file)" })];
  source.layers.forEach((l, i) => rows.push(layerRow(l, i, source.layers.length)));
  for (const m of source.maps) if (!m.image && m.stops.length) rows.push(mapEditor(m));
  editor.replaceChildren(...rows);
}

// The file as written now; loaded on every new version (an edit, or a save in an editor).
async function loadSource() {
  const writes = edit.written;
  const loading = edit.loading = (async () => {
    const res = await fetch("/source", { cache: "no-store" });
    const source = await res.json();
    // A newer load started, or an edit was written meanwhile (this text may be from before it;
    // send() starts a load of its own after each write).
    if (loading !== edit.loading || writes !== edit.written) return;
    if (!res.ok) {
      edit.source = edit.loaded = null;
      editStatus.textContent = "no edits until the file parses: " + source.error;
      editor.replaceChildren();
      return;
    }
    edit.source = source;
    // The same text as the controls show: kept as they are (a stop's open colour picker too).
    if (source.base === edit.loaded) return;
    edit.loaded = source.base;
    render(source);
  })();
  try {
    await loading;
  } catch (e) {
    edit.error = String(e);
  }
}

document.addEventListener("stylc-state", loadSource);
