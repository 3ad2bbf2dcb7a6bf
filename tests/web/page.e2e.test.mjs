// End to end: the real server (`graincal serve`) serving the built page (web/dist) to a
// headless Chromium. It submits a refused spec and checks the message sits next to the field,
// then a small biaxial run and checks, once it has finished, that the q–ε1 plot is drawn and
// the parameter table reports a finite peak friction angle.
//
// Needs: the graincal binary (GRAINCAL_BIN, default build/service/graincal), the page built
// (npm run build in web/), Debian's chromium (CHROMIUM, default /usr/bin/chromium) and
// playwright-core from web/node_modules. GRAINCAL_E2E_SCREENSHOTS=<dir> keeps screenshots.

import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import path from "node:path";
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { fileURLToPath } from "node:url";

const repoRoot = path.resolve(
  path.dirname(fileURLToPath(import.meta.url)),
  "../..",
);
const graincal = path.resolve(
  repoRoot,
  process.env.GRAINCAL_BIN ?? "build/service/graincal",
);
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const webDist = path.join(repoRoot, "web/dist");
const screenshots = process.env.GRAINCAL_E2E_SCREENSHOTS;
const { chromium } = createRequire(path.join(repoRoot, "web/package.json"))(
  "playwright-core",
);

// The machine's network is closed: nothing may try to reach outside.
const CHROMIUM_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

let scratch;
let server;
let serverLog = "";
let baseUrl;
let context;
let page;
const pageErrors = [];

function checkPrerequisites() {
  assert.ok(
    existsSync(graincal),
    `no graincal binary at ${graincal}: build it (cmake --build build --target graincal)`,
  );
  // An unknown subcommand still gets the command's general help (and status 0): look for
  // serve's own options instead.
  const help = spawnSync(graincal, ["serve", "--help"], { encoding: "utf8" });
  assert.ok(
    help.status === 0 && /--web/.test(help.stdout),
    `${graincal} has no serve subcommand with --web:\n${help.stdout}${help.stderr}`,
  );
  assert.ok(
    existsSync(path.join(webDist, "index.html")),
    "web/dist is not built: run npm run build in web/",
  );
  assert.ok(
    existsSync(chromiumPath),
    `no Chromium at ${chromiumPath}: apt-get install chromium`,
  );
}

/** Starts the server on a free port and resolves to its URL once it says it is serving. */
function startServer() {
  server = spawn(
    graincal,
    [
      "serve",
      "--port",
      "0",
      "--db",
      path.join(scratch, "runs.sqlite"),
      "--web",
      webDist,
    ],
    {
      stdio: ["ignore", "pipe", "pipe"],
    },
  );
  return new Promise((resolve, reject) => {
    const timer = setTimeout(
      () => reject(new Error(`graincal serve did not start:\n${serverLog}`)),
      20000,
    );
    const read = (chunk) => {
      serverLog += chunk;
      const match = /serving on (http:\/\/\S+)/.exec(serverLog);
      if (match) {
        clearTimeout(timer);
        resolve(match[1].replace(/\/$/, ""));
      }
    };
    server.stdout.setEncoding("utf8").on("data", read);
    server.stderr.setEncoding("utf8").on("data", read);
    server.on("exit", (code) =>
      reject(new Error(`graincal serve exited (${code}):\n${serverLog}`)),
    );
  });
}

async function stopServer() {
  if (!server || server.exitCode !== null) return;
  const exited = new Promise((resolve) => server.once("exit", resolve));
  server.kill("SIGTERM");
  const timer = setTimeout(() => server.kill("SIGKILL"), 10000);
  await exited;
  clearTimeout(timer);
}

async function shot(name) {
  if (!screenshots) return;
  mkdirSync(screenshots, { recursive: true });
  await page.screenshot({
    path: path.join(screenshots, `${name}.png`),
    fullPage: true,
  });
}

before(async () => {
  checkPrerequisites();
  scratch = mkdtempSync(path.join(tmpdir(), "graincal-e2e-"));
  baseUrl = await startServer();
  context = await chromium.launchPersistentContext(
    path.join(scratch, "chromium-profile"),
    {
      executablePath: chromiumPath,
      headless: true,
      args: CHROMIUM_FLAGS,
      viewport: { width: 1400, height: 1000 },
    },
  );
  page = context.pages()[0] ?? (await context.newPage());
  page.on("pageerror", (error) => pageErrors.push(error.message));
  // Chromium logs every 4xx answer as a console error; the refused spec is one on purpose.
  page.on("console", (message) => {
    if (
      message.type() === "error" &&
      !message.text().startsWith("Failed to load resource")
    )
      pageErrors.push(message.text());
  });
  await page.goto(baseUrl);
  await page.locator('form.run-form [name="/material/E_MPa"]').waitFor();
});

after(async () => {
  await context?.close();
  await stopServer();
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

test("a refused value is explained next to its field", async () => {
  const youngModulus = page.locator('[name="/material/E_MPa"]');
  await youngModulus.fill("-5");
  await page.getByRole("button", { name: "Run", exact: true }).click();

  const field = page.locator('.field[data-field="/material/E_MPa"]');
  const message = field.locator('[data-error-for="/material/E_MPa"]');
  await message
    .filter({ hasText: /outside the allowed range/ })
    .waitFor({ timeout: 10000 });
  assert.match(await message.textContent(), /-5/);
  assert.equal(await youngModulus.getAttribute("aria-invalid"), "true");
  assert.equal(
    await page.locator(".form-banner").isVisible(),
    false,
    "the message went to the field, not the banner",
  );
  await shot("refused-field");
  await youngModulus.fill("800");
  assert.equal(
    await message.textContent(),
    "",
    "editing the field clears its message",
  );
});

test("a small biaxial run finishes and shows its q–ε1 plot and parameters", async () => {
  const values = {
    "/sample/width_mm": "15",
    "/sample/height_mm": "30",
    "/sample/porosity": "0.18",
    "/confining_kPa": "100",
    "/axial_strain_max": "0.05",
  };
  for (const [name, value] of Object.entries(values))
    await page.locator(`[name="${name}"]`).fill(value);
  const spec = JSON.parse(
    await page.locator('[data-testid="spec-json"]').textContent(),
  );
  assert.deepEqual(spec.sample.width_mm, 15);
  assert.deepEqual(spec.confining_kPa, [100]);
  await page.getByRole("button", { name: "Run", exact: true }).click();

  await page.waitForURL(/#\/runs\/\d+$/, { timeout: 10000 });
  const runId = /#\/runs\/(\d+)$/.exec(page.url())[1];
  const status = page.locator(".run-header .badge");
  await page
    .locator(
      '.run-header .badge[data-status="ok"], .run-header .badge[data-status="failed"]',
    )
    .waitFor({ timeout: 90000 });
  assert.equal(
    await status.getAttribute("data-status"),
    "ok",
    `run ${runId} failed: ${await page.locator(".run-header").textContent()}`,
  );

  const plot = page.locator('figure[data-chart="q-e1"]');
  await plot.locator("canvas").waitFor();
  assert.equal(
    await plot.getAttribute("data-series-count"),
    "2",
    "measured curve and fitted model",
  );
  const inkedPixels = await plot.locator("canvas").evaluate((canvas) => {
    const { data } = canvas
      .getContext("2d")
      .getImageData(0, 0, canvas.width, canvas.height);
    let inked = 0;
    for (let k = 3; k < data.length; k += 4) if (data[k] > 0) inked += 1;
    return inked;
  });
  assert.ok(
    inkedPixels > 1000,
    `the q–ε1 plot is drawn (${inkedPixels} pixels inked)`,
  );

  const peakFriction = Number(
    await page
      .locator('[data-param="peak_friction_deg"][data-stage="0"]')
      .textContent(),
  );
  assert.ok(Number.isFinite(peakFriction), "finite peak friction angle");
  assert.ok(
    peakFriction > 5 && peakFriction < 60,
    `peak friction angle ${peakFriction}° is plausible`,
  );
  await shot("biaxial-run");

  await page.getByRole("link", { name: "← New run and all runs" }).click();
  await page
    .locator(`.runs-table tr[data-run-id="${runId}"][data-status="ok"]`)
    .waitFor({ timeout: 15000 });
  await shot("runs-list");
  assert.deepEqual(pageErrors, [], "no errors in the page's console");
});
