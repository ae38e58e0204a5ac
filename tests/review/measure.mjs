// How fast a review page opens and scrubs (docs/manual.md, "Review pages"); a measurement, not a test.
//   node measure.mjs PAGE.html
import puppeteer from "puppeteer-core";
import { statSync } from "node:fs";
import { pathToFileURL } from "node:url";

const page_file = process.argv[2];
const browser = await puppeteer.launch({ executablePath: process.env.AEROFORM_CHROMIUM || "/usr/bin/chromium",
                                         headless: true, args: ["--no-sandbox"] });
const opens = [];
let page;
for (let i = 0; i < 3; ++i) {
  page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1000 });
  await page.goto(pathToFileURL(page_file).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.aeroformReview && window.aeroformReview.ready);
  opens.push(await page.evaluate(() => window.aeroformReview.ready_ms));
  if (i < 2) await page.close();
}
// scrub: one frame per animation frame through 120 frames, twice (the second pass from the cache)
const scrub = await page.evaluate(async () => {
  const r = window.aeroformReview;
  const pass = async (from) => {
    let setMs = 0;
    const t0 = performance.now();
    for (let k = 0; k < 120; ++k) {
      await new Promise((done) => requestAnimationFrame(done));
      const s = performance.now();
      r.setIndex(from + k);
      setMs += performance.now() - s;
    }
    return { fps: 120 / ((performance.now() - t0) / 1000), set_ms: setMs / 120 };
  };
  const first = await pass(500);
  await new Promise((done) => setTimeout(done, 1000));
  const again = await pass(500);
  return { first, again };
});
console.log(JSON.stringify({ page_bytes: statSync(page_file).size, ready_ms: opens, scrub }));
await browser.close();
