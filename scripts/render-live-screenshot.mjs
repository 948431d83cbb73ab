// The screenshot of the live page in docs/live.md: `stylrun --serve styles/edge-light.yaml` in
// headless Chromium, after its panels are drawn, one pixel is probed and a map's stop is picked
// for editing.
//   node scripts/render-live-screenshot.mjs [OUT.png]      (default docs/images/live-page.png)
import path from "node:path";
import { launchBrowser, root, startServer } from "../runtime/serve/tools/live_session.mjs";

const out = process.argv[2] || path.join(root, "docs/images/live-page.png");
const server = startServer(path.join(root, "styles/edge-light.yaml"), ["--mesh", "builtin:knot", "--size", "512x512"]);
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1180, height: 900 } });
  await page.goto(await server.url);
  await page.waitForFunction(() => window.stylcLive && window.stylcLive.panelsDrawn > 0, null, { timeout: 60000 });
  const box = await page.locator("#canvas").boundingBox();
  await page.mouse.click(box.x + 300, box.y + 200);
  await page.waitForFunction(() => window.stylcLive.probe !== null, null, { timeout: 60000 });
  await page.locator(".track .stop").nth(1).click();  // a click without a drag picks the stop
  await page.locator(".pick input").waitFor({ timeout: 10000 });
  await page.screenshot({ path: out, fullPage: true });
  console.log("wrote " + out);
} finally {
  await browser.close();
  server.child.kill("SIGTERM");
}
