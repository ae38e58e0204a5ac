// A screenshot of a review page at a time, for docs/images/review.png (README):
//   node screenshot.mjs PAGE.html OUT.png T_S [WIDTH HEIGHT]
import puppeteer from "puppeteer-core";
import { pathToFileURL } from "node:url";

const [page_file, out, t_s, width = "1400", height = "1050"] = process.argv.slice(2);
const browser = await puppeteer.launch({ executablePath: process.env.AEROFORM_CHROMIUM || "/usr/bin/chromium",
                                         headless: true, args: ["--no-sandbox"] });
const page = await browser.newPage();
await page.setViewport({ width: Number(width), height: Number(height) });
await page.goto(pathToFileURL(page_file).href, { waitUntil: "load" });
await page.waitForFunction(() => window.aeroformReview && window.aeroformReview.ready);
await page.evaluate((t) => window.aeroformReview.setTime(t), Number(t_s));
await page.waitForFunction(() => [...document.querySelectorAll("#frames img")].every((i) => i.complete && i.naturalWidth > 0));
await page.screenshot({ path: out });
await browser.close();
