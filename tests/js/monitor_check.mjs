// The live monitor in a real browser: Debian's Chromium, headless, driven by playwright-core
// (no browser download). Usage:
//   node monitor_check.mjs URL SCREENSHOT.png [CHROMIUM]
// Checks that the page loads and shows the score and the game state, that a robot's mark moves
// on the field, that a console line (`goal blue`) changes the score on the page, and that a bad
// line gets its error shown there; keeps a screenshot. Prints a JSON summary; exits 1 naming
// the first check that failed.
import { chromium } from "playwright-core";

const [url, screenshot, executable = "/usr/bin/chromium"] = process.argv.slice(2);
if (!url || !screenshot) {
  console.error("usage: node monitor_check.mjs URL SCREENSHOT.png [CHROMIUM]");
  process.exit(2);
}

const browser = await chromium.launch({
  executablePath: executable,
  headless: true,
  // As root (CI) Chromium refuses to start with its sandbox.
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const summary = {};
let failure = null;
async function check(name, body) {
  if (failure) return;
  try {
    summary[name] = await body();
  } catch (error) {
    failure = `${name}: ${error.message.split("\n")[0]}`;
  }
}
const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
const pageErrors = [];
page.on("pageerror", (error) => pageErrors.push(error.message));

await check("loads", async () => {
  await page.goto(url, { timeout: 15000 });
  await page.waitForFunction(() => /^\d+ - \d+$/.test(document.getElementById("score").textContent), null,
                             { timeout: 15000 });
  await page.waitForFunction(() => ["INITIAL", "READY", "SET", "PLAYING", "FINISHED"]
                                       .includes(document.getElementById("state").textContent), null, { timeout: 15000 });
  return {
    score: await page.textContent("#score"),
    state: await page.textContent("#state"),
    mode: await page.textContent("#mode"),
  };
});

await check("a robot moves", async () => {
  // Any robot of the match: its mark's position now, and later.
  await page.waitForSelector("g.robot[data-x]", { timeout: 15000 });
  const id = await page.getAttribute("g.robot[data-x]", "id");
  const at = async () => page.evaluate((mark) => {
    const node = document.getElementById(mark);
    return [Number(node.dataset.x), Number(node.dataset.y)];
  }, id);
  const before = await at();
  await page.waitForFunction(([mark, x, y]) => {
    const node = document.getElementById(mark);
    return Math.hypot(Number(node.dataset.x) - x, Number(node.dataset.y) - y) > 2;
  }, [id, ...before], { timeout: 30000 });
  return { robot: id, from: before, to: await at() };
});

await check("a console goal changes the score", async () => {
  const [blue] = (await page.textContent("#score")).split(" - ").map(Number);
  await page.fill("#console-input", "goal blue");
  await page.press("#console-input", "Enter");
  await page.waitForFunction((wanted) => document.getElementById("score").textContent.startsWith(`${wanted} - `),
                             blue + 1, { timeout: 15000 });
  return { before: blue, after: await page.textContent("#score") };
});

await check("a bad console line shows its error", async () => {
  await page.fill("#console-input", "gaol blue");
  await page.press("#console-input", "Enter");
  await page.waitForFunction(() => document.getElementById("console-error").textContent.includes("gaol"), null,
                             { timeout: 10000 });
  return await page.textContent("#console-error");
});

await check("believed poses are drawn", async () => {
  await page.waitForSelector("g.belief", { state: "attached", timeout: 10000 });
  return await page.locator("g.belief").count();
});

await page.screenshot({ path: screenshot });
await browser.close();
if (pageErrors.length > 0 && !failure) failure = `the page threw: ${pageErrors[0]}`;
console.log(JSON.stringify(summary));
if (failure) {
  console.error(`monitor_check: ${url}: ${failure}`);
  process.exit(1);
}
