// The built-in page as a user meets it: Debian's Chromium, headless, driven by Playwright
// (playwright-core; no browser download), opens the page of a live view and touches
// OUT_DIR/ready once it has subscribed; when the run comes, waits until the page has rendered
// frames of the arm posed by the run's link frames and takes a screenshot (live.png). Then,
// once RECORDING.done exists, opens RECORDING through the page's file input, seeks, plays and
// pauses it, and takes a second one (replay.png). Writes what the page reported
// (window.subtaskView) to OUT_DIR/page.json; tests/page_test.sh checks it and the pixels.
//   usage: node page_check.mjs URL OUT_DIR RECORDING.mcap
import { chromium } from "playwright-core";
import fs from "node:fs";

const [url, outDir, recording] = process.argv.slice(2);
const report = { console: [] };
const save = () => fs.writeFileSync(`${outDir}/page.json`, JSON.stringify(report, null, 1));
const stats = (page) => page.evaluate(() => {
  const v = window.subtaskView;
  return { framesRendered: v.framesRendered, mode: v.mode, loaded: v.loaded, counts: v.counts, cursor: v.cursor, end: v.end, armBox: v.armBox,
           error: v.error, peaks: v.peaks };
});

// Resolves after `n` of the page's animation frames (the page renders only what changed).
const animationFrames = (page, n) => page.evaluate((count) => new Promise((resolve) => {
  const next = (left) => (left === 0 ? resolve() : requestAnimationFrame(() => next(left - 1)));
  next(count);
}), n);

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  // WebGL on the CPU (SwiftShader); no network of Chromium's own on a closed machine.
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  timeout: 60000,
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 700 } });
  page.on("console", (m) => report.console.push(`${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => report.console.push(`pageerror: ${e.message}`));
  await page.goto(url, { timeout: 60000 });
  await page.waitForFunction(() => window.subtaskView.subscribed >= 5, null, { timeout: 60000, polling: 100 });
  fs.writeFileSync(`${outDir}/ready`, "");
  // Live: the arm posed by a few hundred link frames, then drawn (the page renders on change,
  // at its next animation frame).
  await page.waitForFunction(() => window.subtaskView.armBox && (window.subtaskView.counts.frame_transforms ?? 0) >= 200,
                             null, { timeout: 120000, polling: 100 });
  await animationFrames(page, 2);
  report.live = await stats(page);
  await page.screenshot({ path: `${outDir}/live.png` });
  report.live.boxAtScreenshot = (await stats(page)).armBox;
  for (const deadline = Date.now() + 600000; !fs.existsSync(`${recording}.done`);) {
    if (Date.now() > deadline) throw new Error(`${recording}.done did not come`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  await page.setInputFiles("#open", recording);
  await page.waitForFunction(() => window.subtaskView.loaded || window.subtaskView.error, null, { timeout: 120000, polling: 100 });
  report.replay = await stats(page);
  // Seek to the middle, as a user drags the slider.
  const middle = Math.round(report.replay.end * 500) / 1000; // on the slider's 1 ms steps
  await page.$eval("#seek", (e, t) => { e.value = String(t); e.dispatchEvent(new Event("input")); }, middle);
  await page.waitForFunction((t) => Math.abs(window.subtaskView.cursor - t) < 1e-6, middle, { timeout: 30000 });
  report.seek = { asked: middle, ...(await stats(page)) };
  await page.click("#play");
  await page.waitForFunction((t) => window.subtaskView.cursor > t + 0.2, middle, { timeout: 60000, polling: 50 });
  await page.click("#play"); // pause
  const paused = (await stats(page)).cursor;
  await animationFrames(page, 10); // the page's own clock goes on; its time must not
  report.pause = { paused, later: (await stats(page)).cursor };
  await page.screenshot({ path: `${outDir}/replay.png` });
  report.replay.boxAtScreenshot = (await stats(page)).armBox;
} catch (e) {
  report.failure = String(e);
} finally {
  save();
  await browser.close();
}
process.exit(report.failure ? 1 : 0);
