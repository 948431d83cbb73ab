// Renders a compiled style (stylc --target essl300) with three.js in headless Chromium
// (SwiftShader's WebGL2) and writes the image as a PNG, like stylgl does with OpenGL:
//
//   node render.mjs --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
//
// MESH.gltf and VIEW.json: `stylrun STYLE.yaml --export-mesh MESH.gltf --export-view VIEW.json`.
// The page is served on 127.0.0.1 only, on a port the system picks, and the server answers only
// for the page's own files, three's modules and the three files named on the command line (the
// manifest's folder for its shaders and atlas); anything else is 404. Exit status 1 on errors.
import { createServer } from "node:http";
import { readFile, writeFile } from "node:fs/promises";
import { existsSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (i % 2 ? pairs : [...pairs, [a, all[i + 1]]]), []));
const [width, height] = (args["--size"] || "512x512").split("x").map(Number);
for (const k of ["--manifest", "--mesh", "--view", "-o"])
  if (!args[k]) { console.error(`usage: node render.mjs --manifest M --mesh G --view V [--size WxH] -o OUT.png (missing ${k})`); process.exit(2); }
if (!(width > 0 && height > 0 && width <= 4096 && height <= 4096)) { console.error("render.mjs: bad --size"); process.exit(2); }

const manifestDir = path.dirname(path.resolve(args["--manifest"]));
const roots = {
  "/page/": path.join(here, "page"),
  "/three/": path.join(here, "node_modules", "three"),
  "/style/": manifestDir,
};
const singles = { "/mesh.gltf": path.resolve(args["--mesh"]), "/view.json": path.resolve(args["--view"]) };
const types = { ".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".png": "image/png",
                ".gltf": "model/gltf+json" };

// Only files under the roots (no "..", no symlink games: the resolved path must stay inside).
function resolve(url) {
  const p = decodeURIComponent(new URL(url, "http://127.0.0.1").pathname);
  if (singles[p]) return singles[p];
  for (const [prefix, dir] of Object.entries(roots)) {
    if (!p.startsWith(prefix)) continue;
    const file = path.resolve(dir, "." + p.slice(prefix.length - 1));
    if (file.startsWith(dir + path.sep)) return file;
  }
  return null;
}

const server = createServer(async (req, res) => {
  const file = req.method === "GET" ? resolve(req.url) : null;
  if (!file || !existsSync(file)) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { "content-type": types[path.extname(file)] || "application/octet-stream" });
  res.end(await readFile(file));
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--ignore-gpu-blocklist"],
});
let status = 0;
try {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") console.error("page:", m.text()); });
  const styleFile = path.basename(args["--manifest"]);
  const query = new URLSearchParams({ manifest: `/style/${styleFile}`, mesh: "/mesh.gltf", view: "/view.json", width, height });
  await page.goto(`${origin}/page/index.html?${query}`);
  const result = await page.evaluate(() => window.stylcRender, null, { timeout: 120000 });
  if (result.error) throw new Error(result.error);
  // WebGL's row 0 is the bottom one; PNG's the top.
  const png = new PNG({ width, height });
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width * 4; ++x) {
      const v = result.pixels[(height - 1 - y) * width * 4 + x];
      png.data[y * width * 4 + x] = Math.round(Math.min(Math.max(v, 0), 1) * 255);
    }
  await writeFile(args["-o"], PNG.sync.write(png));
} catch (e) {
  console.error("render.mjs: error:", e.message);
  status = 1;
} finally {
  await browser.close();
  server.close();
}
process.exit(status);
