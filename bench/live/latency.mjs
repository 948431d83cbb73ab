// The designer's loop, timed as the artist sees it (docs/live.md): `stylrun --serve` on a
// two-layer style at 512x512, its page in headless Chromium (SwiftShader), and each edit saved
// into the style file; the time runs from the end of the write to the moment the page has put the
// new version's pixels on its canvas. Shader edits change a constant of a behavior (a new
// shader for lavapipe to compile), map edits a colour stop (the same shader code, a new atlas).
// Camera moves are timed too: from the mouse event to the new frame on the canvas.
//
//   node bench/live/latency.mjs [--repeats N] [--out FILE.md]      (make bench-live)
//
// Everything runs on this machine: the server and the page talk over 127.0.0.1 only.
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { launchBrowser, root, save, startServer } from "../../runtime/serve/tools/live_session.mjs";

const args = process.argv.slice(2);
const opt = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const repeats = Number(opt("--repeats", "15"));
const out = opt("--out", "");
const source = await readFile(path.join(root, "bench/cost/artist-two-layer.yaml"), "utf8");

// The two kinds of edit, each a function of the edit number (every edit differs from the last).
// (The same two places as bench/cost's in-process loop: the edge behavior's "* 0.99", and the
// orange map's "#d8692a" stop.)
const shaderEdit = (k) => source.replace("* 0.99", "* 0.9" + (k % 9));
const mapEdit = (k) => source.replace("#d8692a", "#d869" + (0x10 + (k % 200)).toString(16));
for (const [name, f] of [["shader", shaderEdit], ["map", mapEdit]])
  if (f(1) === source || f(1) === f(2)) throw new Error(`latency.mjs: the ${name} edit does not change bench/cost/artist-two-layer.yaml`);

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2; };
const spread = (v) => `${median(v).toFixed(0)} (${Math.min(...v).toFixed(0)} – ${Math.max(...v).toFixed(0)})`;

const dir = await mkdtemp(path.join(os.tmpdir(), "stylc-latency-"));
const style = path.join(dir, "two-layer.yaml");
await save(style, source);
const server = startServer(style, ["--mesh", "builtin:knot", "--size", "512x512"]);
const url = await server.url;
const browser = await launchBrowser();
const results = {};
// Where each change's time went, per change kind: the frame's parts as the page timed them
// (live.frameTiming) and, for edits, the server's compile and renderer times (/state's timings).
const parts = {};
const record = async (name) => {
  const p = await page.evaluate(() => ({ ...window.stylcLive.frameTiming, ...window.stylcLive.state.timings }));
  (parts[name] ||= []).push(p);
};
let page;
try {
  page = await browser.newPage();
  await page.goto(url);
  await page.waitForFunction(() => window.stylcLive && window.stylcLive.drawn > 0, null, { timeout: 60000 });
  for (const [name, edit] of [["shader edit", shaderEdit], ["map edit", mapEdit]]) {
    const times = [];
    for (let k = 0; k <= repeats; ++k) {  // edit 0 is a warm-up
      const [v, panels] = await page.evaluate(() => [window.stylcLive.version, window.stylcLive.panelsDrawn]);
      await save(style, edit(k + 1));
      const written = Date.now();
      await page.waitForFunction((n) => window.stylcLive.version > n, v, { timeout: 30000, polling: 2 });
      const drawn = await page.evaluate(() => window.stylcLive.drawnAt[window.stylcLive.version]);
      if (k > 0) {
        times.push(drawn - written);
        await record(name);
      }
      // The artist looks before the next save: the panels of this version are drawn first.
      await page.waitForFunction((n) => window.stylcLive.panelsDrawn > n, panels, { timeout: 30000 });
    }
    results[name] = times;
  }
  // A camera move: one pointer step, to the next frame drawn.
  const box = await page.locator("#canvas").boundingBox();
  const times = [];
  for (let k = 0; k <= repeats; ++k) {
    const [n, panels] = await page.evaluate(() => [window.stylcLive.drawn, window.stylcLive.panelsDrawn]);
    await page.mouse.move(box.x + 200, box.y + 200);
    await page.mouse.down();
    const t0 = Date.now();
    await page.mouse.move(box.x + 210, box.y + 200);
    await page.waitForFunction((c) => window.stylcLive.drawn > c, n, { timeout: 30000, polling: 2 });
    // When the page drew it, as for the edits (not when this script heard of it, a round trip later).
    const t1 = await page.evaluate(() => window.stylcLive.lastDrawnAt);
    await page.mouse.up();
    await page.waitForFunction((c) => window.stylcLive.panelsDrawn > c, panels, { timeout: 30000 });
    if (k > 0) {
      times.push(t1 - t0);
      await record("camera move");
    }
  }
  results["camera move"] = times;
} finally {
  await browser.close();
  server.child.kill("SIGTERM");
  await rm(dir, { recursive: true, force: true });
}

const cpu = (await readFile("/proc/cpuinfo", "utf8")).match(/model name\s*:\s*(.*)/)?.[1] ?? "unknown CPU";
let md = `Measured by \`bench/live/latency.mjs\` (\`make bench-live\`) on ${new Date().toISOString().slice(0, 10)}: ${cpu}, ` +
         `${os.cpus().length} CPUs, load average ${os.loadavg()[0].toFixed(2)} at the end; the server on lavapipe, the page ` +
         `in headless Chromium (SwiftShader). \`bench/cost/artist-two-layer.yaml\` on \`builtin:knot\` at 512x512; ` +
         `${repeats} edits of each kind after a warm-up edit, median (min – max) in ms from the end of the file's write ` +
         `(a rename, as editors save) to the new version's pixels on the page's canvas, each edit made once the page ` +
         `had drawn the last one's panels (an edit during them waits for the thumbnail being rendered). Goal: 100 ms.\n\n`;
md += "| change | ms | goal met |\n|---|---|---|\n";
for (const [name, t] of Object.entries(results)) md += `| ${name} | ${spread(t)} | ${median(t) <= 100 ? "yes" : "no"} |\n`;
// The parts, medians in ms: compile and renderer (edits only: the last change's, from /state),
// the server's time for the frame (render, read back, encode), the rest of the wait for the
// response (the request, the queue), the 1 MiB body, and putting it on the canvas.
const m = (name, key) => median(parts[name].map((p) => p[key])).toFixed(1);
md += "\nWhere the time goes (medians, ms): the compile and the new renderer (edits; the server's own timings), " +
      "the server's time for the frame (render, read back, encode), the rest of the wait for the response, " +
      "the body's transfer, and putting it on the canvas.\n\n";
md += "| change | compile | renderer | frame on the server | rest of the response | body | canvas |\n|---|---|---|---|---|---|---|\n";
for (const name of Object.keys(results)) {
  const edit = name !== "camera move";
  const response = median(parts[name].map((p) => p.response - p.server)).toFixed(1);
  md += `| ${name} | ${edit ? m(name, "compile") : "–"} | ${edit ? m(name, "renderer") : "–"} | ${m(name, "server")} | ` +
        `${response} | ${m(name, "body")} | ${m(name, "draw")} |\n`;
}
if (out) await writeFile(out, md);
process.stdout.write(md);
