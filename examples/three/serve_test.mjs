// serve.mjs's refusals (node --test): only the named files and the two folders, only on
// 127.0.0.1 with its own Host, and a bad request answered, not fatal. Traffic goes to 127.0.0.1
// only: a dozen requests, each with a 5 s limit.
import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdtemp, mkdir, writeFile, symlink, rm } from "node:fs/promises";
import { request } from "node:http";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./serve.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));

function get(origin, p, host) {
  const url = new URL(origin);
  return new Promise((ok, fail) => {
    const req = request({ host: "127.0.0.1", port: url.port, path: p, headers: { host: host ?? url.host }, timeout: 5000 },
                        (res) => { res.resume(); res.on("end", () => ok(res.statusCode)); });
    req.on("timeout", () => req.destroy(new Error("timeout")));
    req.on("error", fail);
    req.end();
  });
}

test("serves what the manifest names and refuses the rest", async () => {
  const dir = await mkdtemp(path.join(os.tmpdir(), "stylc-serve-"));
  try {
    await mkdir(path.join(dir, "style"));
    await writeFile(path.join(dir, "style", "s.json"), JSON.stringify({ passes: [{ shader: "s.es.frag" }], atlas: null }));
    await writeFile(path.join(dir, "style", "s.es.frag"), "void main() {}");
    await writeFile(path.join(dir, "style", "secret.txt"), "not for the page");
    await writeFile(path.join(dir, "mesh.gltf"), "{}");
    await writeFile(path.join(dir, "view.json"), "{}");
    await symlink(path.join(dir, "style", "secret.txt"), path.join(here, "page", "link.tmp"));
    const { server, origin } = await serve({
      manifest: path.join(dir, "style", "s.json"), mesh: path.join(dir, "mesh.gltf"), view: path.join(dir, "view.json"),
      page: path.join(here, "page"), three: path.join(here, "node_modules", "three"),
    });
    try {
      assert.equal(server.address().address, "127.0.0.1");
      for (const ok of ["/style/s.json", "/style/s.es.frag", "/mesh.gltf", "/view.json", "/page/index.html",
                        "/three/build/three.module.js"])
        assert.equal(await get(origin, ok), 200, ok);
      for (const refused of ["/style/secret.txt", "/page/../render.mjs", "/page/%2e%2e/render.mjs", "/three/../../../etc/passwd",
                             "/page/link.tmp", "/three/build", "/page/%", "/", "/etc/passwd"])
        assert.equal(await get(origin, refused), 404, refused);
      assert.equal(await get(origin, "/page/index.html", "attacker.example:80"), 404, "a foreign Host");
      assert.equal(await get(origin, "/page/index.html"), 200, "still serving after the bad requests");
    } finally {
      server.close();
    }
  } finally {
    await rm(path.join(here, "page", "link.tmp"), { force: true });
    await rm(dir, { recursive: true, force: true });
  }
});

test("a scene's files: its scene.json, each style under /style/N/ and each view as /views/N.json, nothing else", async () => {
  const dir = await mkdtemp(path.join(os.tmpdir(), "stylc-serve-scene-"));
  try {
    for (const i of [0, 1]) {
      await mkdir(path.join(dir, `s${i}`));
      await writeFile(path.join(dir, `s${i}`, "s.json"), JSON.stringify({ passes: [{ shader: "s.es.frag" }], atlas: null }));
      await writeFile(path.join(dir, `s${i}`, "s.es.frag"), "void main() {}");
      await writeFile(path.join(dir, `s${i}`, "view.json"), "{}");
    }
    await writeFile(path.join(dir, "s0", "secret.txt"), "not for the page");
    for (const f of ["scene.json", "mesh.gltf", "view.json"]) await writeFile(path.join(dir, f), "{}");
    const { server, origin } = await serve({
      mesh: path.join(dir, "mesh.gltf"), view: path.join(dir, "view.json"),
      page: path.join(here, "page"), three: path.join(here, "node_modules", "three"),
      scene: { json: path.join(dir, "scene.json"), manifests: [0, 1].map((i) => path.join(dir, `s${i}`, "s.json")),
               views: [0, 1].map((i) => path.join(dir, `s${i}`, "view.json")) },
    });
    try {
      for (const ok of ["/scene.json", "/view.json", "/style/0/s.json", "/style/1/s.es.frag", "/views/0.json", "/views/1.json"])
        assert.equal(await get(origin, ok), 200, ok);
      for (const refused of ["/style/0/secret.txt", "/views/2.json", "/style/2/s.json", "/style/s.json", "/views/0.json.bak"])
        assert.equal(await get(origin, refused), 404, refused);
    } finally {
      server.close();
    }
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
});
