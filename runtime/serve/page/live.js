// stylrun --serve's page: draws the frames the server renders (RGBA8, row 0 at the top), asks
// for a new one when the camera or a light moves (one request in flight; the latest view wins),
// and long-polls /state so that a saved edit shows at once: the new image, or the located
// diagnostics over the last good one. window.stylcLive is what the tests and the latency
// benchmark read.
"use strict";

const live = window.stylcLive = { version: -1, drawn: 0, drawnAt: {}, state: null, camera: { azimuth: 30, elevation: 20 },
                                  lights: {}, selected: null, error: null };
const canvas = document.getElementById("canvas");
const context = canvas.getContext("2d");
const diagnostics = document.getElementById("diagnostics");
const statusLine = document.getElementById("status");

let inFlight = false, wanted = false;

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
    const res = await fetch("/frame?" + query(), { cache: "no-store" });
    if (!res.ok) throw new Error(await res.text());
    const version = Number(res.headers.get("X-Stylc-Version"));
    const bytes = new Uint8ClampedArray(await res.arrayBuffer());
    const { width, height } = live.state;
    if (bytes.length !== width * height * 4) throw new Error("a frame of " + bytes.length + " bytes");
    context.putImageData(new ImageData(bytes, width, height), 0, 0);
    live.version = version;
    live.drawn += 1;
    if (!(version in live.drawnAt)) live.drawnAt[version] = Date.now();
    live.error = null;
  } catch (e) {
    live.error = String(e);
    statusLine.textContent = "frame: " + live.error;
  } finally {
    inFlight = false;
    if (wanted) requestFrame();
  }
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
  requestFrame();
}

async function poll() {
  for (;;) {
    try {
      const after = live.state ? "?after=" + live.state.version : "";
      const res = await fetch("/state" + after, { cache: "no-store" });
      if (!res.ok) throw new Error(await res.text());
      const s = await res.json();
      if (!live.state || s.version !== live.state.version) showState(s);
    } catch (e) {
      statusLine.textContent = "disconnected: " + e;
      await new Promise((ok) => setTimeout(ok, 1000));
    }
  }
}

let drag = null;
canvas.addEventListener("contextmenu", (e) => e.preventDefault());
canvas.addEventListener("pointerdown", (e) => {
  drag = { x: e.clientX, y: e.clientY, light: (e.shiftKey || e.button === 2) && live.selected !== null };
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener("pointermove", (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX;
  drag.y = e.clientY;
  const target = drag.light ? live.lights[live.selected] : live.camera;
  // The camera turns against the drag (the object follows the mouse); a light with it.
  const sign = drag.light ? 1 : -1;
  target.azimuth += sign * dx * 0.5;
  target.elevation = Math.max(-89, Math.min(89, target.elevation - sign * dy * 0.5));
  requestFrame();
});
canvas.addEventListener("pointerup", () => { drag = null; });

poll();
