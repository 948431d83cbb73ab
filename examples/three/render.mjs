// Renders a compiled style (stylc --target essl300) with three.js in headless Chromium
// (SwiftShader's WebGL2) and writes the image as a PNG, like stylgl does with OpenGL:
//
//   node render.mjs --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
//
// MESH.gltf and VIEW.json: `stylrun STYLE.yaml --export-mesh MESH.gltf --export-view VIEW.json`.
// The page is served on 127.0.0.1 only, on a port the system picks, and the server answers only
// for the page's own files, three's modules, the manifest with the shaders and atlas it names, and
// the mesh and view; anything else is 404. Exit status 1 on errors, 2 on usage errors.
import { createServer } from "node:http";
import { readFile, realpath, stat, writeFile } from "node:fs/promises";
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

// Exactly these files: the page's own, three's module folder (read-only library code), the
// manifest and the shaders and atlas it names, the mesh and the view. Paths are compared after
// realpath, so a symlink cannot lead out; requests naming another Host are refused (DNS rebinding).
const manifestPath = path.resolve(args["--manifest"]);
const manifestDir = path.dirname(manifestPath);
const manifest = JSON.parse(await readFile(manifestPath, "utf8"));
const named = new Map([["/mesh.gltf", path.resolve(args["--mesh"])], ["/view.json", path.resolve(args["--view"])],
                       [`/style/${path.basename(manifestPath)}`, manifestPath]]);
for (const p of manifest.passes) named.set(`/style/${p.shader}`, path.resolve(manifestDir, p.shader));
if (manifest.atlas) named.set(`/style/${manifest.atlas.file}`, path.resolve(manifestDir, manifest.atlas.file));
const roots = { "/page/": await realpath(path.join(here, "page")), "/three/": await realpath(path.join(here, "node_modules", "three")) };
const types = { ".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".png": "image/png",
                ".gltf": "model/gltf+json" };

async function resolve(url) {
  const p = decodeURIComponent(new URL(url, "http://127.0.0.1").pathname);
  if (named.has(p)) return named.get(p);
  for (const [prefix, dir] of Object.entries(roots)) {
    if (!p.startsWith(prefix)) continue;
    const file = await realpath(path.resolve(dir, "." + p.slice(prefix.length - 1)));
    if (file.startsWith(dir + path.sep)) return file;
  }
  return null;
}

let port = 0;
const server = createServer(async (req, res) => {
  try {
    if (req.method !== "GET" || req.headers.host !== `127.0.0.1:${port}`) throw new Error("refused");
    const file = await resolve(req.url);
    if (!file || !(await stat(file)).isFile()) throw new Error("not found");
    const body = await readFile(file);
    res.writeHead(200, { "content-type": types[path.extname(file)] || "application/octet-stream" });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
port = server.address().port;
const origin = `http://127.0.0.1:${port}`;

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
  // A page that never settles would wait for ctest's limit: two minutes at most here.
  const result = await Promise.race([page.evaluate(() => window.stylcRender),
                                     new Promise((_, fail) => setTimeout(() => fail(new Error("the page took over 120 s")), 120000))]);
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
