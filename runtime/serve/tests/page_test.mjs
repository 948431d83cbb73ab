// stylrun --serve's page in a real browser (node --test; headless Chromium with SwiftShader,
// driven by playwright-core from examples/three's lockfile): the canvas shows the server's frame
// of the page's view, which is stylrun -o's PNG of it; dragging orbits the camera and shift-dragging moves the light, each drawing
// a new frame; saving an edit draws the new version; a broken file shows its located diagnostic
// over the last good image. Traffic: the page and this test talk to 127.0.0.1 only, a bounded
// number of requests, every wait with a limit.
//   STYLRUN=build/bin/stylrun STYLC_SOURCE_DIR=. node --test runtime/serve/tests/page_test.mjs
import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdtemp, readFile, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { execFile } from "node:child_process";
import { promisify } from "node:util";
import { launchBrowser, save, startServer, stylrun } from "../tools/live_session.mjs";

const toon = `stylc: 1
lights: { key: { azimuth: 40, elevation: 35 } }
maps:
  bands: { stops: [[0, '#203050'], [0.55, '#6080c0'], [0.8, '#f0e0c0']], interpolation: constant }
layers:
  - behavior: diffuse(key)
    color_map: bands
`;

async function until(page, fn, arg, what) {
  try {
    await page.waitForFunction(fn, arg, { timeout: 30000, polling: 20 });
  } catch {
    throw new Error("timed out waiting for " + what);
  }
}

// Drags stop k of a map's strip by dx CSS pixels with the mouse.
async function dragStop(page, map, k, dx) {
  const box = await page.locator(`.track[data-map="${map}"] .stop`).nth(k).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y, { steps: 4 });
  await page.mouse.up();
}

// `fn(page, style)` with the page of `stylrun --serve` on a file NAME holding `text` (160x128 on
// the knot); fails on any error the page throws; cleans up whatever happens.
async function withPage(name, text, fn) {
  const dir = await mkdtemp(path.join(os.tmpdir(), "stylc-page-"));
  const style = path.join(dir, name);
  await save(style, text);
  const server = startServer(style, ["--mesh", "builtin:knot", "--size", "160x128"]);
  const browser = await launchBrowser();
  try {
    const url = await server.url;
    assert.match(url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
    const page = await browser.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url);
    await fn(page, style);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    server.child.kill("SIGTERM");
    await rm(dir, { recursive: true, force: true });
  }
}

test("the live page draws, orbits, reloads on save and shows diagnostics", () => withPage("toon.yaml", toon, async (page, style) => {
  await until(page, () => window.stylcLive && window.stylcLive.drawn > 0, null, "the first frame");

  // The canvas holds the server's frame of the page's own view, byte for byte.
  const shown = await page.evaluate(async () => {
    const c = document.getElementById("canvas");
    const live = window.stylcLive;
    const pixels = Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data);
    const q = new URLSearchParams({ az: live.camera.azimuth.toFixed(3), el: live.camera.elevation.toFixed(3) });
    for (const [name, l] of Object.entries(live.lights)) {
      const az = l.azimuth * Math.PI / 180, el = l.elevation * Math.PI / 180;
      q.set("light." + name, [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)].map((v) => v.toFixed(6)).join(","));
    }
    const frame = Array.from(new Uint8Array(await (await fetch("/frame?" + q)).arrayBuffer()));
    return { pixels, frame, width: c.width, height: c.height };
  });
  assert.equal(shown.width, 160);
  assert.equal(shown.height, 128);
  assert.equal(shown.frame.length, 160 * 128 * 4);
  // Transparent pixels come back from a 2D canvas as 0 in every channel: compare covered ones.
  let covered = 0, differ = 0;
  for (let i = 0; i < shown.frame.length; i += 4) {
    if (shown.frame[i + 3] !== 255) continue;
    ++covered;
    for (let c = 0; c < 3; ++c) differ += Math.abs(shown.frame[i + c] - shown.pixels[i + c]) > 1;
  }
  assert.ok(covered > 160 * 128 / 10, `only ${covered} covered pixels`);
  assert.equal(differ, 0);
  // And the frame is stylrun's own image of that view: its PNG, decoded by the browser.
  const png = path.join(path.dirname(style), "stylrun.png");
  await promisify(execFile)(stylrun, [style, "--mesh", "builtin:knot", "--size", "160x128", "-o", png]);
  const decoded = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    return Array.from(g.getImageData(0, 0, img.width, img.height).data);
  }, (await readFile(png)).toString("base64"));
  assert.equal(decoded.length, shown.frame.length);
  let unlike = 0;
  for (let i = 0; i < decoded.length; i += 4)
    if (shown.frame[i + 3] === 255) for (let c = 0; c < 4; ++c) unlike += decoded[i + c] !== shown.frame[i + c];
  assert.equal(unlike, 0, "the canvas's frame against stylrun -o's PNG");

  // The panels: the layer's behavior and colour, the parametrization, the map strip.
  await until(page, () => window.stylcLive.panelsDrawn > 0, null, "the panels");
  assert.equal(await page.locator("#layers canvas").count(), 2);
  assert.match(await page.locator("#params").textContent(), /diffuse\(key\)/);
  assert.match(await page.locator("#maps").textContent(), /bands/);
  // A click (no drag) probes the pixel: the reference's colour there is the canvas's.
  const at = (shown.frame.findIndex((v, i) => i % 4 === 3 && v === 255) - 3) / 4;
  const px = at % 160, py = Math.floor(at / 160);
  const canvasBox = await page.locator("#canvas").boundingBox();
  await page.mouse.click(canvasBox.x + px + 0.5, canvasBox.y + py + 0.5);
  await until(page, () => window.stylcLive.probe !== null, null, "the probe");
  const probed = await page.evaluate(() => window.stylcLive.probe);
  assert.equal(probed.x, px);
  assert.equal(probed.y, py);
  assert.equal(probed.covered, true);
  for (let c = 0; c < 3; ++c) assert.ok(Math.abs(probed.color[c] * 255 - shown.pixels[at * 4 + c]) <= 1, `channel ${c}`);
  assert.match(await page.locator("#probe").textContent(), /diffuse\(key\)/);

  // Dragging orbits the camera; shift-dragging moves the light. Each draws a new frame.
  const box = await page.locator("#canvas").boundingBox();
  const image = () => page.evaluate(() => {
    const c = document.getElementById("canvas");
    return Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data).join(",");
  });
  const before = await image();
  const drawn = await page.evaluate(() => window.stylcLive.drawn);
  await page.mouse.move(box.x + 80, box.y + 64);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + 74, { steps: 4 });
  await page.mouse.up();
  await until(page, (n) => window.stylcLive.drawn > n, drawn, "a frame after the drag");
  const camera = await page.evaluate(() => window.stylcLive.camera);
  assert.equal(camera.azimuth, 30 - 20);    // the camera turns against the drag: 0.5 degree a pixel
  assert.equal(camera.elevation, 20 + 5);
  await page.waitForTimeout(200);  // the last requested view's frame
  const orbited = await image();
  assert.notEqual(orbited, before);
  const light = await page.evaluate(() => ({ ...window.stylcLive.lights.key }));
  await page.keyboard.down("Shift");
  await page.mouse.move(box.x + 80, box.y + 64);
  await page.mouse.down();
  await page.mouse.move(box.x + 40, box.y + 64, { steps: 4 });
  await page.mouse.up();
  await page.keyboard.up("Shift");
  const moved = await page.evaluate(() => window.stylcLive.lights.key);
  assert.equal(moved.azimuth, light.azimuth - 20);
  await page.waitForTimeout(200);
  assert.notEqual(await image(), orbited);

  // A saved edit draws the new version.
  const v0 = await page.evaluate(() => window.stylcLive.state.version);
  await save(style, toon.replace("#6080c0", "#c04020"));
  const written = Date.now();
  await until(page, (v) => window.stylcLive.version > v, v0, "the edited version's frame");
  const v1 = await page.evaluate(() => window.stylcLive.version);
  const latency = await page.evaluate((v) => window.stylcLive.drawnAt[v], v1) - written;
  console.log(`edit to new pixels: ${latency} ms (160x128; bench/live measures the goal)`);

  // A broken file: the located diagnostic over the last good image, which stays.
  const good = await image();
  await save(style, toon.replace("diffuse(key)", "diffuse(kee)"));
  await until(page, () => document.getElementById("diagnostics").textContent.includes("toon.yaml:6:"), null,
              "the diagnostic");
  assert.equal(await page.locator("#diagnostics").isVisible(), true);
  assert.equal(await image(), good);
  await save(style, toon);
  await until(page, () => document.getElementById("diagnostics").textContent === "", null, "the diagnostic to go");
}));

// Edits made in the page land in the file as the change of that value's text only (comments and
// layout kept), and the page then shows them; an edit made on a text the file no longer holds is
// refused and the file keeps the editor's save.
const stack = `stylc: 1
lights: { key: { azimuth: 40, elevation: 35 } }   # one light
maps:
  bands: { stops: [[0, '#203050'], [0.55, '#6080c0'], [0.8, '#f0e0c0']], interpolation: constant }  # tones
  rim: { stops: [[0, '#ff800000'], [1, '#ff8000ff']] }
layers:
  # the tones
  - behavior: diffuse(key)
    color_map: bands
  - name: rim
    behavior: silhouette
    color_map: rim
`;

test("edits in the page are written into the file and shown", () => withPage("stack.yaml", stack, async (page, style) => {
  await until(page, () => window.stylcLive && window.stylcLive.drawn > 0 && window.stylcEdit.source, null, "the editor");
  const image = () => page.evaluate(() => {
    const c = document.getElementById("canvas");
    return Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data).join(",");
  });
  let expected = stack;
  // Each step: an action in the page, the file it must leave, and a new frame that differs.
  async function step(what, act, change) {
    const before = await image();
    const version = await page.evaluate(() => window.stylcLive.version);
    const written = await page.evaluate(() => window.stylcEdit.written);
    await act();
    await until(page, (n) => window.stylcEdit.written > n, written, what + " to be written");
    expected = change(expected);
    assert.equal(await readFile(style, "utf8"), expected, what);
    await until(page, (v) => window.stylcLive.version > v && window.stylcEdit.source &&
                              !document.getElementById("edit-status").textContent.startsWith("not"), version,
                what + ": the new frame");
    await page.waitForTimeout(100);
    assert.ok(await image() !== before, what + " changed nothing in the image");
    await until(page, () => window.stylcEdit.loaded === window.stylcEdit.lastBase, null, "the editor of the edited text");
  }

  await step("dragging a stop", () => dragStop(page, "bands", 1, 20), (t) => t.replace("[0.55, '#6080c0']", "[0.628, '#6080c0']"));  // 20 px of a 256 px track

  await step("a stop's colour", async () => {
    await page.locator('.track[data-map="bands"] .stop').nth(0).click();
    await page.locator(".stop-color").evaluate((input) => {
      input.value = "#a02010";
      input.dispatchEvent(new Event("change"));
    });
  }, (t) => t.replace("[[0, '#203050']", '[[0, "#a02010"]'));

  await step("a blend mode", () => page.locator(".layer-edit .blend").nth(1).selectOption("multiply"),
             (t) => t.replace("    color_map: rim\n", "    color_map: rim\n    blend: multiply\n"));

  await step("an opacity", () => page.locator(".layer-edit .opacity").nth(1).evaluate((input) => {
    input.value = "0.4";
    input.dispatchEvent(new Event("change"));
  }), (t) => t.replace("    blend: multiply\n", "    blend: multiply\n    opacity: 0.4\n"));

  await step("moving a layer up", () => page.locator(".layer-edit .up").nth(1).click(),
             (t) => t.replace("  # the tones\n  - behavior: diffuse(key)\n    color_map: bands\n", "") + 
                    "  # the tones\n  - behavior: diffuse(key)\n    color_map: bands\n");

  // The tones, now drawn over the rim, hide it: disabled, the rim alone shows.
  await step("disabling a layer", () => page.locator(".layer-edit .enabled").nth(1).uncheck(),
             (t) => t.replace("    color_map: bands\n", "    color_map: bands\n    enabled: false\n"));

  // An editor saves in between: the page's edit, made on the text before, is refused.
  const stale = await page.evaluate(() => window.stylcEdit.source.base);
  const saved = expected.replace("# one light", "# one light, saved in an editor");
  await save(style, saved);
  const refused = await page.evaluate(async (base) => {
    const res = await fetch("/edit", { method: "POST", headers: { "Content-Type": "application/json" },
                                       body: JSON.stringify({ base, op: "set", path: ["layers", 0, "opacity"], value: { number: 1 } }) });
    return { status: res.status, body: await res.json() };
  }, stale);
  assert.equal(refused.status, 409);
  assert.match(refused.body.error, /stack\.yaml changed since the page read it/);
  assert.equal(await readFile(style, "utf8"), saved);
}));

// The issue's walk-through: RR-9225's toon (fig. 14a) with a rim light, built from an empty file
// with a text editor (the structure: lights, maps, layers) and the page (stops, colours, blend,
// opacity); every step shows, and the file ends as the two wrote it.
test("a style built from an empty file with an editor and the page", () => withPage("mine.yaml", "", async (page, style) => {
  await until(page, () => window.stylcLive.state && document.getElementById("diagnostics").textContent.includes("empty style file"),
              null, "the empty file's diagnostic");
  assert.equal(await page.evaluate(() => window.stylcLive.drawn), 0);
  let text = `stylc: 1
lights: { key: { azimuth: 35, elevation: 40 } }
maps:
  tones: { stops: [[0, "#4a3658"], [0.5, "#c97f6a"], [0.8, "#efb48c"], [0.95, "#fde2c4"]], interpolation: constant }
layers:
  - name: base
    behavior: diffuse(key)
    color_map: tones
`;
  await save(style, text);  // the editor: the first layer
  await until(page, () => window.stylcLive.drawn > 0 && window.stylcEdit.source, null, "the first image and its editor");
  const written = async (n, what) => {
    await until(page, (k) => window.stylcEdit.written >= k, n, what);
    await until(page, () => window.stylcEdit.loaded === window.stylcEdit.lastBase, null, "the editor of the edited text");
  };
  // The page: the terminator's band a little later, the hot spot warmer.
  await dragStop(page, "tones", 1, 8);
  await written(1, "the stop");
  await page.locator('.track[data-map="tones"] .stop').nth(3).click();
  await page.locator(".stop-color").evaluate((input) => { input.value = "#ffd8a8"; input.dispatchEvent(new Event("change")); });
  await written(2, "the colour");
  text = text.replace("[0.5, ", "[0.531, ").replace('"#fde2c4"', '"#ffd8a8"');
  assert.equal(await readFile(style, "utf8"), text);
  // The editor again: a rim layer, on the file as the page left it.
  text += "  - name: rim\n    behavior: silhouette\n    color_map: rim\n";
  text = text.replace("layers:\n", "  rim: { stops: [[0.6, \"#00000000\"], [1, \"#8fd3ff\"]] }\nlayers:\n");
  const before = await page.evaluate(() => window.stylcLive.version);
  await save(style, text);
  await until(page, (v) => window.stylcLive.version > v && window.stylcEdit.source && window.stylcEdit.source.layers.length === 2,
              before, "the rim");
  // The page: the rim screened over the tones at 60 %.
  await page.locator(".layer-edit .blend").nth(1).selectOption("screen");
  await written(3, "the blend");
  await page.locator(".layer-edit .opacity").nth(1).evaluate((input) => { input.value = "0.6"; input.dispatchEvent(new Event("change")); });
  await written(4, "the opacity");
  text += "    blend: screen\n    opacity: 0.6\n";
  assert.equal(await readFile(style, "utf8"), text);
  const last = await page.evaluate(() => window.stylcLive.version);
  await until(page, () => window.stylcLive.state.ok && window.stylcLive.version === window.stylcLive.state.version, null,
              "the last version's frame");
  assert.ok(await page.evaluate(() => window.stylcLive.version) >= last);
  assert.equal(await page.locator("#diagnostics").textContent(), "");
}));

// Painting in the page (RR-9225 sec. 10.4 through stylfit): two strokes over the image, one in
// a lit band's colour and one in the shadow's, then "fit": the file becomes the fitted style (its
// old text kept as FILE~), and the page's new image shows each stroke's colour where it was.
test("strokes painted in the page are fitted into the style", () => withPage("toon.yaml", toon, async (page, style) => {
  await until(page, () => window.stylcLive.drawn > 0 && window.stylcEdit.source, null, "the first frame");
  const pixel = () => page.evaluate(() => {
    const c = document.getElementById("canvas");
    return Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data);
  });
  const before = await pixel();
  // A covered pixel of each of two bands, well inside it (its neighbours 4 px around the same).
  const at = (x, y) => before.slice((y * 160 + x) * 4, (y * 160 + x) * 4 + 4);
  const find = (hex) => {
    const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
    for (let y = 8; y < 120; ++y)
      for (let x = 8; x < 152; ++x)
        if ([[0, 0], [4, 0], [-4, 0], [0, 4], [0, -4]].every(([dx, dy]) => {
          const p = at(x + dx, y + dy);
          return p[3] === 255 && want.every((v, c) => Math.abs(p[c] - v) <= 2);
        })) return [x, y];
    return null;
  };
  const [light, dark] = ["#f0e0c0", "#6080c0", "#203050"].map(find).filter((p) => p !== null);
  assert.ok(light && dark, `pixels of two bands: ${light}, ${dark}`);
  await page.locator("#paint-mode").check();
  const box = await page.locator("#strokes").boundingBox();
  const stroke = async ([x, y], color) => {
    await page.locator("#paint-color").evaluate((input, c) => { input.value = c; }, color);
    await page.mouse.move(box.x + x - 3, box.y + y);
    await page.mouse.down();
    await page.mouse.move(box.x + x + 3, box.y + y, { steps: 3 });
    await page.mouse.up();
  };
  // Colours of the painter's own, not the style's: the fit must bring them back.
  await stroke(light, "#f8d070");
  await stroke(dark, "#402060");
  const version = await page.evaluate(() => window.stylcLive.version);
  await page.locator("#paint-fit").click();
  await until(page, () => window.stylcPaint.fitted > 0 || window.stylcPaint.error, null, "the fit");
  assert.equal(await page.evaluate(() => window.stylcPaint.error), null);
  assert.equal(await readFile(style + "~", "utf8"), toon);
  assert.match(await readFile(style, "utf8"), /^# Inferred by stylfit/);
  // stylfit's report names the page's strokes and view, not the fit's temporary files.
  const answer = await page.evaluate(() => window.stylcPaint.answer);
  assert.equal(answer.backup, "toon.yaml~");
  assert.match(answer.report, /`the page's view` \| `the page's strokes`/);
  assert.doesNotMatch(JSON.stringify(answer), /stylrun-fit-/);
  await until(page, (v) => window.stylcLive.version > v && window.stylcLive.state.ok, version, "the fitted style's frame");
  await page.waitForTimeout(200);
  const after = await pixel();
  const near = ([x, y], hex) => {
    const p = after.slice((y * 160 + x) * 4, (y * 160 + x) * 4 + 3);
    return [1, 3, 5].every((i, c) => Math.abs(p[c] - parseInt(hex.slice(i, i + 2), 16)) <= 12);
  };
  assert.ok(near(light, "#f8d070"), "the lit stroke's colour");
  assert.ok(near(dark, "#402060"), "the dark stroke's colour");
  assert.match(await page.locator("#fit-status").textContent(), /replaced by the fitted style/);
}));
