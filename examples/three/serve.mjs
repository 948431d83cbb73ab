// The page's file server (render.mjs): 127.0.0.1 only, a port the system picks, and exactly these
// files: the page's own, three's module folder (library code), the manifest with the shaders and
// atlas it names (a scene's: each style's under /style/N/), the mesh and the view (a scene's: its
// scene.json and each style's view as /views/N.json). Paths are compared after realpath, so a symlink cannot
// lead out; a request naming another Host is refused (DNS rebinding); anything else is 404, and a
// malformed request never ends the process. serve_test.mjs checks each refusal.
import { createServer } from "node:http";
import { readFile, realpath, stat } from "node:fs/promises";
import path from "node:path";

const types = { ".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".png": "image/png",
                ".gltf": "model/gltf+json" };

// A manifest and the shaders and atlas it names, under `prefix`.
async function nameStyle(named, prefix, manifest) {
  const manifestDir = path.dirname(manifest);
  const m = JSON.parse(await readFile(manifest, "utf8"));
  named.set(`${prefix}${path.basename(manifest)}`, manifest);
  for (const p of m.passes) named.set(`${prefix}${p.shader}`, path.resolve(manifestDir, p.shader));
  if (m.atlas) named.set(`${prefix}${m.atlas.file}`, path.resolve(manifestDir, m.atlas.file));
}

// `manifest` for one style; `scene` ({ json, manifests, views }) for a scene's.
export async function serve({ manifest, mesh, view, page, three, scene }) {
  const named = new Map([["/mesh.gltf", mesh], ["/view.json", view]]);
  if (manifest) await nameStyle(named, "/style/", manifest);
  if (scene) {
    named.set("/scene.json", scene.json);
    for (const [i, m] of scene.manifests.entries()) await nameStyle(named, `/style/${i}/`, m);
    for (const [i, v] of scene.views.entries()) named.set(`/views/${i}.json`, v);
  }
  const roots = { "/page/": await realpath(page), "/three/": await realpath(three) };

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
  return { server, origin: `http://127.0.0.1:${port}` };
}
