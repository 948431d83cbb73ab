// What the live page's browser test, latency benchmark and screenshot share: `stylrun --serve`
// as a child process (its URL is its first line of output) and headless Chromium with
// SwiftShader, driven by playwright-core from examples/three's lockfile (scripts/install-deps.sh
// installs it). Everything talks to 127.0.0.1 only.
import { spawn } from "node:child_process";
import { rename, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

export const root = process.env.STYLC_SOURCE_DIR || path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
export const stylrun = process.env.STYLRUN || path.join(root, "build/bin/stylrun");

// Replaces the file in one rename, as editors that save atomically do.
export async function save(file, text) {
  await writeFile(file + ".tmp", text);
  await rename(file + ".tmp", file);
}

// { child, url }: url resolves to the page's address, or fails after 60 s or if stylrun exits.
export function startServer(style, args = []) {
  const child = spawn(stylrun, ["--serve", style, ...args], { stdio: ["ignore", "pipe", "inherit"] });
  const url = new Promise((ok, fail) => {
    let out = "";
    const timer = setTimeout(() => fail(new Error("no URL from stylrun --serve in 60 s")), 60000);
    child.stdout.on("data", (d) => {
      out += d;
      if (out.includes("\n")) { clearTimeout(timer); ok(out.split("\n")[0]); }
    });
    child.on("exit", (code) => { clearTimeout(timer); fail(new Error("stylrun --serve exited with " + code)); });
  });
  url.catch(() => {});  // awaited by the caller; an exit after the URL is not an error here
  return { child, url };
}

export async function launchBrowser() {
  const { chromium } = await import(pathToFileURL(path.join(root, "examples/three/node_modules/playwright-core/index.mjs")));
  return chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
}
