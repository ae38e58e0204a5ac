// The review pages in a real browser: Debian's Chromium, headless, driven by puppeteer-core.
//   node review_test.mjs RUNS_DIR SHOTS_DIR   (RUNS_DIR from make_runs.sh)
// Exits 77 (ctest: skipped) only when Chromium cannot start.
import { test, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, mkdirSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import puppeteer from "puppeteer-core";

const [runs, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const chromium = process.env.AEROFORM_CHROMIUM || "/usr/bin/chromium";
let browser;
try {
  browser = await puppeteer.launch({ executablePath: chromium, headless: true, args: ["--no-sandbox"] });
} catch (e) {
  console.log(`SKIP: Chromium (${chromium}) cannot start: ${e.message.split("\n")[0]}`);
  process.exit(77);
}
after(() => browser.close());

// A page with its console watched; resolves once the page's script says it is ready.
async function open(file, width = 1400, height = 1000) {
  const page = await browser.newPage();
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") problems.push(`${m.type()}: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
  await page.setViewport({ width, height });
  await page.goto(pathToFileURL(file).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.aeroformReview && window.aeroformReview.ready, { timeout: 15000 });
  return { page, problems };
}

const review = (page, f, ...args) => page.evaluate(f, ...args);
const shown = (page) => review(page, () => window.aeroformReview.state.shown.map((s) => s && { ...s }));
const index = (page) => review(page, () => window.aeroformReview.state.index);
async function imageReady(page, k) {
  await page.waitForFunction((k) => {
    const img = document.querySelectorAll("#frames img")[k];
    return img && img.complete && img.naturalWidth > 0;
  }, { timeout: 10000 }, k);
  return review(page, () => [...document.querySelectorAll("#frames img")].map((i) => ({ src: i.getAttribute("src"), w: i.naturalWidth, h: i.naturalHeight })));
}

// The telemetry rows of a run folder, by column.
function telemetry(dir) {
  const [head, ...rows] = readFileSync(join(dir, "telemetry.csv"), "utf8").trim().split("\n");
  const names = head.split(",");
  const cells = rows.map((r) => r.split(","));
  return (name) => cells.map((c) => (c[names.indexOf(name)] === "" ? NaN : Number(c[names.indexOf(name)])));
}
const summary = (dir) => JSON.parse(readFileSync(join(dir, "summary.json"), "utf8"));

test("the slider moves the frame and every plot's cursor to that time", async () => {
  const { page, problems } = await open(join(runs, "a", "review.html"));
  const stops = await review(page, () => window.aeroformReview.stops);
  const s = summary(join(runs, "a"));
  assert.equal(stops.length, s.valid_frames);
  const want = 3000;  // s: the frame at or before it
  const k = stops.findLastIndex((t) => t <= want);
  const slider = await page.$("#slider");
  await slider.evaluate((el, k) => { el.value = String(k); el.dispatchEvent(new Event("input")); }, k);
  assert.equal(await index(page), k);
  const [img] = await imageReady(page, 0);
  assert.equal(img.src, `frames/frame_${String(k).padStart(6, "0")}.png`);
  assert.deepEqual([img.w, img.h], [480, 270]);
  const [frame] = await shown(page);
  assert.equal(frame.frame, k);
  assert.equal(frame.t_s, k * s.settings.frame_interval_steps * s.settings.step_s);
  const cursors = await review(page, () => window.aeroformReview.plotCursors());
  assert.ok(cursors.length >= 2, "the run's plot strip");
  for (const c of cursors) assert.equal(c.t_s, stops[k], c.title);
  const lefts = await review(page, () => window.aeroformReview.state.plots.map((p) => p.u.valToPos(p.cursor_t_s, "x")));
  cursors.forEach((c, i) => assert.ok(Math.abs(c.left_px - lefts[i]) < 0.5, c.title));
  const text = await page.$eval("#time", (e) => e.textContent);
  assert.match(text, /^t = 3000 s = 0\.545 orbits$/);
  assert.deepEqual(problems, []);
  await page.screenshot({ path: join(shots, "review_single.png"), fullPage: true });
});

test("the values at the cursor are the telemetry's, exactly", async () => {
  const { page } = await open(join(runs, "a", "review.html"));
  const column = telemetry(join(runs, "a"));
  const s = summary(join(runs, "a"));
  const every = s.settings.frame_interval_steps;
  for (const name of ["distance_m", "u1", "theta1_deg", "rel_x_m", "clearance_m"]) {
    const rows = column(name);
    const page_values = await review(page, (n) => window.aeroformReview.runs[0].cursor_t_s.map((_, i) => window.aeroformReview.valueAt(0, n, i)), name);
    page_values.forEach((v, i) => assert.equal(v, rows[i * every], `${name} at frame ${i}`));
  }
});

test("keys step the frame; space plays and pauses", async () => {
  const { page, problems } = await open(join(runs, "a", "review.html"));
  const last = (await review(page, () => window.aeroformReview.stops.length)) - 1;
  await review(page, () => window.aeroformReview.setIndex(20));
  await page.keyboard.press("ArrowRight");
  assert.equal(await index(page), 21);
  await page.keyboard.down("Shift");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.up("Shift");
  assert.equal(await index(page), 31);
  await page.keyboard.press("ArrowLeft");
  assert.equal(await index(page), 30);
  await page.keyboard.press("End");
  assert.equal(await index(page), last);
  await page.keyboard.press("Home");
  assert.equal(await index(page), 0);
  await page.focus("#slider");  // the slider's own arrow steps must not add to ours
  await page.keyboard.press("ArrowRight");
  assert.equal(await index(page), 1);
  await page.keyboard.press("Space");
  assert.equal(await review(page, () => window.aeroformReview.state.playing), true);
  await new Promise((r) => setTimeout(r, 600));
  await page.keyboard.press("Space");
  assert.equal(await review(page, () => window.aeroformReview.state.playing), false);
  const moved = await index(page);
  assert.ok(moved > 3, `30 frames/s for 0.6 s, got to ${moved}`);
  const [frame] = await shown(page);
  assert.equal(frame.frame, moved);
  assert.deepEqual(problems, []);
});

test("hovering a plot moves the frame to the time under the mouse", async () => {
  const { page } = await open(join(runs, "a", "review.html"));
  const box = await (await page.$(".plot .u-over")).boundingBox();
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2);
  const t = await review(page, () => { const p = window.aeroformReview.state.plots[0]; return p.u.posToVal(p.u.cursor.left, "x"); });
  const stops = await review(page, () => window.aeroformReview.stops);
  const k = stops.findLastIndex((s) => s <= t + 1e-9);
  assert.ok(k > 0);
  assert.equal(await index(page), k);
  const [frame] = await shown(page);
  assert.equal(frame.frame, k);
  for (const c of await review(page, () => window.aeroformReview.plotCursors())) assert.equal(c.t_s, stops[k]);
});

test("events are on the slider and in the table", async () => {
  const { page } = await open(join(runs, "b", "review.html"));
  const s = summary(join(runs, "b"));
  const ticks = await page.$$eval("#marks .tick", (t) => t.map((e) => e.className));
  assert.equal(ticks.filter((c) => c.includes("kind-replan")).length, s.results.replans);
  assert.ok(ticks.some((c) => c.includes("kind-start")));
  assert.ok(ticks.some((c) => c.includes("kind-tangency")));
  const rows = await page.$$eval("#event-table tr", (r) => r.length - 1);
  assert.ok(rows >= s.results.replans + 2);
  await page.click("#event-table a");  // the first event: jump to it
  const first = await page.$eval("#event-table a", (a) => Number(a.textContent));
  const t = await review(page, () => window.aeroformReview.state.t_s);
  assert.ok(t <= first && first - t < 50 * s.settings.step_s, `${t} for ${first}`);
});

test("two runs side by side follow one cursor, their summaries compared", async () => {
  const { page, problems } = await open(join(runs, "compare.html"), 1600, 1100);
  assert.equal(await page.$$eval("#frames img", (i) => i.length), 2);
  await review(page, () => window.aeroformReview.setTime(2500));
  await imageReady(page, 0);
  const imgs = await imageReady(page, 1);
  const frames = await shown(page);
  for (const [k, dir] of ["a", "b"].entries()) {
    const s = summary(join(runs, dir));
    const want = Math.floor(2500 / (s.settings.frame_interval_steps * s.settings.step_s));
    assert.equal(frames[k].frame, want);
    assert.equal(imgs[k].src, `${dir}/frames/frame_${String(want).padStart(6, "0")}.png`);
  }
  await page.keyboard.press("ArrowRight");
  const next = await shown(page);
  assert.deepEqual(next.map((f) => f.frame), frames.map((f) => f.frame + 1));
  const differs = await page.$$eval("#summary-table tr.differs td.key", (r) => r.map((e) => e.textContent));
  assert.ok(differs.includes("results.replans"), differs.join(", "));
  assert.ok(!differs.includes("settings.step_s"));
  const series = await review(page, () => window.aeroformReview.state.plots[0].u.series.slice(1).map((s) => s.label));
  assert.ok(series.some((l) => l.endsWith("· k1_avoid_linear")) && series.some((l) => l.endsWith("· k1_avoid_replan")));
  assert.deepEqual(problems, []);
  await page.screenshot({ path: join(shots, "review_compare.png") });
});

test("a run without frames gets its plots alone", async () => {
  const { page, problems } = await open(join(runs, "noframes", "review.html"));
  assert.equal(await page.$$eval("#frames img", (i) => i.length), 0);
  assert.ok((await review(page, () => window.aeroformReview.plotCursors())).length >= 2);
  await page.keyboard.press("End");
  const stops = await review(page, () => window.aeroformReview.stops);
  assert.equal(await review(page, () => window.aeroformReview.state.t_s), stops[stops.length - 1]);
  assert.deepEqual(problems, []);
});

test("a missing frame file shows a placeholder, the others still show", async () => {
  const { page, problems } = await open(join(runs, "gap", "review.html"));
  await review(page, () => window.aeroformReview.setIndex(5));
  const [frame] = await shown(page);
  assert.equal(frame.missing, true);
  assert.equal(await page.$eval("#frames figure", (f) => f.classList.contains("is-missing")), true);
  assert.match(await page.$eval("#frames .missing", (e) => e.textContent), /frame 5 is missing/);
  await page.screenshot({ path: join(shots, "review_missing.png") });
  await review(page, () => window.aeroformReview.setIndex(6));
  const [img] = await imageReady(page, 0);
  assert.equal(img.src, "frames/frame_000006.png");
  assert.equal(await page.$eval("#frames figure", (f) => f.classList.contains("is-missing")), false);
  assert.deepEqual(problems, []);
});
