// The page's file server (render.mjs): 127.0.0.1 only, a port the system picks, and exactly these
// files: the page's own, three's module folder (library code), the manifest with the shaders and
// atlas it names, the mesh and the view. Paths are compared after realpath, so a symlink cannot
// lead out; a request naming another Host is refused (DNS rebinding); anything else is 404, and a
// malformed request never ends the process. serve_test.mjs checks each refusal.
import { createServer } from "node:http";
import { readFile, realpath, stat } from "node:fs/promises";
import path from "node:path";

const types = { ".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".png": "image/png",
                ".gltf": "model/gltf+json" };

export async function serve({ manifest, mesh, view, page, three }) {
  const manifestDir = path.dirname(manifest);
  const m = JSON.parse(await readFile(manifest, "utf8"));
  const named = new Map([["/mesh.gltf", mesh], ["/view.json", view], [`/style/${path.basename(manifest)}`, manifest]]);
  for (const p of m.passes) named.set(`/style/${p.shader}`, path.resolve(manifestDir, p.shader));
  if (m.atlas) named.set(`/style/${m.atlas.file}`, path.resolve(manifestDir, m.atlas.file));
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
