// Renders a compiled style (stylc --target essl300) with three.js in headless Chromium
// (SwiftShader's WebGL2) and writes the image as a PNG, like stylgl does with OpenGL:
//
//   node render.mjs --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
//   node render.mjs --scene DIR/scene.json --manifest STYLE0.json --manifest STYLE1.json ... --mesh MESH.gltf ...
//
// MESH.gltf and VIEW.json: `stylrun STYLE.yaml --export-mesh MESH.gltf --export-view VIEW.json`; a
// scene's DIR: `stylrun --scene S --debug-views DIR --export-mesh MESH.gltf`, one manifest per
// style of its scene.json, in order (docs/integration.md, "Scenes").
// The page is served by serve.mjs, on 127.0.0.1 only, on a port the system picks; it answers only
// for the page's own files, three's modules, the manifest with the shaders and atlas it names, and
// the mesh and view; anything else is 404. Exit status 1 on errors, 2 on usage errors.
import { readFile, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { serve } from "./serve.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const pairs = process.argv.slice(2).reduce((out, a, i, all) => (i % 2 ? out : [...out, [a, all[i + 1]]]), []);
const args = Object.fromEntries(pairs);
const manifests = pairs.filter(([k]) => k === "--manifest").map(([, v]) => path.resolve(v));
const [width, height] = (args["--size"] || "512x512").split("x").map(Number);
const usage = "usage: node render.mjs --manifest M --mesh G --view V [--size WxH] -o OUT.png\n" +
              "       node render.mjs --scene SCENE.json --manifest M0 [--manifest M1 ...] --mesh G [--size WxH] -o OUT.png";
for (const k of ["--manifest", "--mesh", "-o", ...(args["--scene"] ? [] : ["--view"])])
  if (!args[k]) { console.error(`${usage}\n(missing ${k})`); process.exit(2); }
if (!args["--scene"] && manifests.length !== 1) { console.error(`${usage}\n(one --manifest without --scene)`); process.exit(2); }
if (!(width > 0 && height > 0 && width <= 4096 && height <= 4096)) { console.error("render.mjs: bad --size"); process.exit(2); }

// A scene: its view and each style's, beside scene.json (stylrun --debug-views).
let scene = null;
if (args["--scene"]) {
  const json = path.resolve(args["--scene"]);
  const styles = JSON.parse(await readFile(json, "utf8")).styles;
  if (styles.length !== manifests.length) { console.error(`render.mjs: the scene has ${styles.length} styles, ${manifests.length} manifests were given`); process.exit(2); }
  scene = { json, manifests, views: styles.map((s) => path.join(path.dirname(json), s.views, "view.json")) };
}
const { server, origin } = await serve({
  manifest: scene ? null : manifests[0], mesh: path.resolve(args["--mesh"]),
  view: scene ? path.join(path.dirname(scene.json), "view.json") : path.resolve(args["--view"]),
  page: path.join(here, "page"), three: path.join(here, "node_modules", "three"), scene,
});


const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--ignore-gpu-blocklist"],
});
let status = 0;
try {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") console.error("page:", m.text()); });
  const query = new URLSearchParams({ mesh: "/mesh.gltf", view: "/view.json", width, height });
  if (scene) {
    query.set("scene", "/scene.json");
    query.set("manifests", manifests.map((m, i) => `/style/${i}/${path.basename(m)}`).join(","));
  } else {
    query.set("manifest", `/style/${path.basename(manifests[0])}`);
  }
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
