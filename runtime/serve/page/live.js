// stylrun --serve's page: draws the frames the server renders (RGBA8, row 0 at the top), asks
// for a new one when the camera or a light moves (one request in flight; the latest view wins),
// and long-polls /state so that a saved edit shows at once: the new image, or the located
// diagnostics over the last good one. window.stylcLive is what the tests and the latency
// benchmark read.
"use strict";

const live = window.stylcLive = { version: -1, drawn: 0, drawnAt: {}, state: null, camera: { azimuth: 30, elevation: 20 },
                                  lights: {}, selected: null, error: null, panelsVersion: -1, panelsDrawn: 0, probe: null };
const canvas = document.getElementById("canvas");
const context = canvas.getContext("2d");
const diagnostics = document.getElementById("diagnostics");
const statusLine = document.getElementById("status");

let inFlight = false, wanted = false;
// A new state is announced to edit.js and paint.js (the "stylc-state" event) once its image is on
// the canvas, or at once when there is no image to wait for: the image comes first.
let announce = null, announced = () => {};
function announceState() {
  if (!announce) return;
  const s = announce;
  announce = null;
  document.dispatchEvent(new CustomEvent("stylc-state", { detail: s }));
  announced();
}

function query() {
  const q = new URLSearchParams({ az: live.camera.azimuth.toFixed(3), el: live.camera.elevation.toFixed(3) });
  for (const [name, l] of Object.entries(live.lights)) q.set("light." + name, lightDirection(l).map((v) => v.toFixed(6)).join(","));
  return q;
}

// Azimuth from +z toward +x, elevation toward +y, as the server reports them (world space).
function lightDirection(l) {
  const az = l.azimuth * Math.PI / 180, el = l.elevation * Math.PI / 180;
  return [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
}

async function requestFrame() {
  if (inFlight) { wanted = true; return; }
  if (!live.state || !live.state.good) return;
  inFlight = true;
  wanted = false;
  try {
    const t0 = performance.now();
    const res = await fetch("/frame?deflate=1&" + query(), { cache: "no-store" });
    if (!res.ok) throw new Error(await res.text());
    const t1 = performance.now();
    const version = Number(res.headers.get("X-Stylc-Version"));
    // Deflated on the server, inflated here: a tenth of the bytes through the browser's processes.
    const body = res.headers.get("X-Stylc-Encoding") === "deflate" ? new Response(res.body.pipeThrough(new DecompressionStream("deflate"))) : res;
    const bytes = new Uint8ClampedArray(await body.arrayBuffer());
    const t2 = performance.now();
    const { width, height } = live.state;
    if (bytes.length !== width * height * 4) throw new Error("a frame of " + bytes.length + " bytes");
    context.putImageData(new ImageData(bytes, width, height), 0, 0);
    // Where the last frame's time went, in ms (the latency benchmark reports it).
    live.frameTiming = { server: Number(res.headers.get("X-Stylc-Render-Ms")), response: t1 - t0, body: t2 - t1,
                         draw: performance.now() - t2 };
    live.version = version;
    live.drawn += 1;
    live.lastDrawnAt = Date.now();
    if (!(version in live.drawnAt)) live.drawnAt[version] = Date.now();
    live.error = null;
    announceState();
  } catch (e) {
    live.error = String(e);
    statusLine.textContent = "frame: " + live.error;
  } finally {
    inFlight = false;
    if (wanted) requestFrame();
    else if (!drag) schedulePanels();
  }
}

// The side panels (RR-9225 fig. 10): each layer's behavior in grey beside its colour, each base
// parametrization, each map as a strip. Drawn when the image settles (not during a drag): each
// thumbnail is a server render of one node's debug view.
let panelTimer = null;
function schedulePanels() {
  clearTimeout(panelTimer);
  panelTimer = setTimeout(drawPanels, 150);
}

function thumbnail(bytes, width, height, size, colorize) {
  const full = document.createElement("canvas");
  full.width = width;
  full.height = height;
  const data = new Uint8ClampedArray(bytes);
  if (colorize) for (let i = 0; i < data.length; i += 4) if (data[i + 3]) colorize(data, i);
  full.getContext("2d").putImageData(new ImageData(data, width, height), 0, 0);
  const c = document.createElement("canvas");
  c.width = size;
  c.height = Math.round(size * height / width);
  c.getContext("2d").drawImage(full, 0, 0, c.width, c.height);
  return c;
}

// Abandoned as soon as a frame is wanted or a newer version came: the image comes first.
async function drawPanels() {
  if (!live.state || !live.state.good) return;
  const version = live.state.version;
  const stale = () => drag || inFlight || wanted || live.state.version !== version;
  try {
    const panels = await (await fetch("/panels", { cache: "no-store" })).json();
    let atlas = null;
    if (panels.atlas) {
      const res = await fetch("/atlas", { cache: "no-store" });
      atlas = { width: Number(res.headers.get("X-Width")), height: Number(res.headers.get("X-Height")),
                bytes: new Uint8Array(await res.arrayBuffer()) };
    }
    const rows = Object.fromEntries(panels.maps.map((m) => [m.name, m]));
    const { width, height } = live.state;
    const view = async (node) => new Uint8Array(await (await fetch(`/view?node=${node}&` + query(), { cache: "no-store" })).arrayBuffer());
    const layerBox = document.createElement("div");
    for (const l of panels.layers) {
      if (stale()) return;
      const grey = await view(l.node);
      const row = document.createElement("div");
      row.className = "row";
      const map = l.color_map !== null && atlas ? rows[l.color_map] : null;
      // The colour the layer's map gives that behavior (nearest texel), as the style pass looks it up.
      const colorize = map ? (d, i) => {
        const t = Math.min(map.resolution - 1, Math.round(d[i] / 255 * (map.resolution - 1)));
        const k = (map.row * atlas.width + t) * 4;
        for (let c = 0; c < 4; ++c) d[i + c] = atlas.bytes[k + c];
      } : null;
      const label = document.createElement("span");
      label.textContent = `${l.name}: ${l.blend}, opacity ${l.opacity}${l.enabled ? "" : ", disabled"}${l.color_map ? ", map " + l.color_map : ""}`;
      row.append(thumbnail(grey, width, height, 96), thumbnail(grey, width, height, 96, colorize), label);
      layerBox.append(row);
    }
    const paramBox = document.createElement("div");
    paramBox.className = "thumbs";
    for (const p of panels.parametrizations) {
      if (stale()) return;
      const t = document.createElement("div");
      t.className = "thumb";
      t.append(thumbnail(await view(p.node), width, height, 96), p.label);
      paramBox.append(t);
    }
    const mapBox = document.createElement("div");
    for (const m of panels.maps) {
      const row = document.createElement("div");
      row.className = "row";
      const strip = atlas.bytes.slice(m.row * atlas.width * 4, (m.row * atlas.width + m.resolution) * 4);
      const c = thumbnail(strip, m.resolution, 1, 256);
      c.height = 14;
      c.getContext("2d").drawImage(thumbnail(strip, m.resolution, 1, m.resolution), 0, 0, 256, 14);
      const label = document.createElement("span");
      label.textContent = `${m.name} (${m.kind})`;
      row.append(c, label);
      mapBox.append(row);
    }
    document.getElementById("layers").replaceChildren(...layerBox.childNodes);
    document.getElementById("params").replaceChildren(...paramBox.childNodes);
    document.getElementById("maps").replaceChildren(...mapBox.childNodes);
    live.panelsVersion = panels.version;
    live.panelsDrawn += 1;
    live.panelsAt = Date.now();
  } catch (e) {
    live.error = "panels: " + e;
  }
}

// Every node's value at the clicked pixel, from the server's CPU reference.
async function probe(x, y) {
  const res = await fetch(`/probe?x=${x}&y=${y}&` + query(), { cache: "no-store" });
  const box = document.getElementById("probe");
  if (!res.ok) { box.textContent = await res.text(); return; }
  const p = live.probe = await res.json();
  const table = document.createElement("table");
  const line = (a, b) => { const tr = table.insertRow(); tr.insertCell().textContent = a; tr.insertCell().textContent = b; };
  line("pixel", `${p.x}, ${p.y}${!p.covered ? " (background)" : p.object ? "" : " (beyond the silhouette)"}`);
  line("colour", p.color.map((v) => v.toFixed(3)).join(" "));
  for (const l of p.layers) line("layer " + l.name, l.behavior.toFixed(4));
  for (const n of p.nodes) line("%" + n.node + " " + n.label, n.value.toFixed(4));
  box.replaceChildren(table);
}

function showState(s) {
  const first = live.state === null;
  live.state = s;
  if (first || canvas.width !== s.width || canvas.height !== s.height) {
    canvas.width = s.width;
    canvas.height = s.height;
    live.camera = { azimuth: s.camera.azimuth, elevation: s.camera.elevation };
  }
  // Lights keep where the user dragged them; a light the style adds starts where it says.
  const lights = {};
  for (const l of s.lights) lights[l.name] = live.lights[l.name] || { azimuth: l.azimuth, elevation: l.elevation };
  live.lights = lights;
  if (!(live.selected in lights)) live.selected = s.lights.length ? s.lights[0].name : null;
  const box = document.getElementById("lights");
  box.textContent = "";
  for (const name of Object.keys(lights)) {
    const label = document.createElement("label");
    const radio = document.createElement("input");
    radio.type = "radio";
    radio.name = "light";
    radio.checked = name === live.selected;
    radio.onchange = () => { live.selected = name; };
    label.append(radio, " light " + name);
    box.append(label);
  }
  diagnostics.textContent = s.ok ? "" : s.diagnostics;
  statusLine.textContent = s.style + ", version " + s.version + (s.ok ? "" : s.good ? ": errors, showing the last good image" : ": errors");
  announce = s;
  if (s.good) requestFrame();
  else announceState();
}

async function poll() {
  for (;;) {
    try {
      const after = live.state ? "?after=" + live.state.version : "";
      const res = await fetch("/state" + after, { cache: "no-store" });
      if (!res.ok) throw new Error(await res.text());
      const s = await res.json();
      if (!live.state || s.version !== live.state.version) {
        // The next long poll waits for this version's image (at most a second): a request
        // beside the frame's slowed its body down in the browser.
        const drawn = new Promise((ok) => { announced = ok; setTimeout(ok, 1000); });
        showState(s);
        await drawn;
      }
    } catch (e) {
      statusLine.textContent = "disconnected: " + e;
      await new Promise((ok) => setTimeout(ok, 1000));
    }
  }
}

let drag = null;
canvas.addEventListener("contextmenu", (e) => e.preventDefault());
canvas.addEventListener("pointerdown", (e) => {
  drag = { x: e.clientX, y: e.clientY, light: (e.shiftKey || e.button === 2) && live.selected !== null, moved: false,
           px: Math.floor(e.offsetX), py: Math.floor(e.offsetY) };
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener("pointermove", (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  if (dx || dy) drag.moved = true;
  drag.x = e.clientX;
  drag.y = e.clientY;
  const target = drag.light ? live.lights[live.selected] : live.camera;
  // The camera turns against the drag (the object follows the mouse); a light with it.
  const sign = drag.light ? 1 : -1;
  target.azimuth += sign * dx * 0.5;
  target.elevation = Math.max(-89, Math.min(89, target.elevation - sign * dy * 0.5));
  requestFrame();
});
canvas.addEventListener("pointerup", () => {
  const click = drag && !drag.moved ? drag : null;
  drag = null;
  if (click) probe(click.px, click.py);
  else schedulePanels();
});

// Once every script of the page has run (edit.js and paint.js listen for each new state).
document.addEventListener("DOMContentLoaded", poll);
