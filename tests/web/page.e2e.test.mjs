// End to end: the real server (`graincal serve`) serving the built page (web/dist) to a
// headless Chromium, on a small fast configuration (300-grain samples, short strains, a few
// runs). In order, on one store:
//   - a refused calibration target is explained next to its field (sent with the keyboard);
//   - a small calibration is filled in, followed while it runs (phase, runs, candidates) and
//     read when done: the answer table, the tolerance bands, the verifying runs' plots with
//     their data, the material for Yade;
//   - the history lists it and its URL reopens it;
//   - a small sweep draws its fitted peak-friction law over its points;
//   - a small soil report (two packings, three stresses) draws E50 against σ3 with each
//     packing's fit and the envelope of the peaks, and offers the PLAXIS table;
//   - a single biaxial run shows its q–ε1 plot and parameters (the run form, kept);
//   - at phone width the calibrate page fits the screen.
// A plot "carries data" when its uPlot data hold the points and its canvas has pixels in the
// colour of the first series, which axes and grid never use: an axes-only plot has none.
//
// Needs: the graincal binary (GRAINCAL_BIN, default build/app/graincal), the page built
// (npm run build in web/), Debian's chromium (CHROMIUM, default /usr/bin/chromium) and
// playwright-core from web/node_modules. GRAINCAL_E2E_SCREENSHOTS=<dir> saves a screenshot of
// each page (scripts/screenshots.sh writes docs/screenshots/ that way).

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
  process.env.GRAINCAL_BIN ?? "build/app/graincal",
);
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const webDist = path.join(repoRoot, "web/dist");
const screenshots = process.env.GRAINCAL_E2E_SCREENSHOTS
  ? path.resolve(process.env.GRAINCAL_E2E_SCREENSHOTS)
  : null;
const { chromium } = createRequire(path.join(repoRoot, "web/package.json"))(
  "playwright-core",
);

// The first series' colour (web/src/charts/lineChart.js PALETTE[0]), as RGB.
const FIRST_SERIES_RGB = [0x1f, 0x77, 0xb4];

// A small sample: about 300 grains, sheared to 5 %, so that a run takes seconds. Its density as
// a porosity, the relative density blanked (the way the form asks for it): a porosity target
// packs in fewer trials than a relative density, whose ends are measured first.
const SMALL_SAMPLE = {
  "/sample/width_mm": "15",
  "/sample/height_mm": "30",
  "/sample/relative_density": "",
  "/sample/porosity": "0.185",
  "/axial_strain_max": "0.05",
};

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
const outsideRequests = [];
let calibrationId;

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
    { stdio: ["ignore", "pipe", "pipe"] },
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

async function api(pathname) {
  const response = await fetch(`${baseUrl}${pathname}`);
  assert.equal(response.status, 200, `GET ${pathname}`);
  return response.json();
}

// Waits for the detail page's status badge to say ok or failed, and asserts ok (else the
// header's text says why).
async function expectEndedOk(timeout) {
  await page
    .locator(
      '.run-header .badge[data-status="ok"], .run-header .badge[data-status="failed"]',
    )
    .waitFor({ timeout });
  assert.equal(
    await page
      .locator(".run-header .badge[data-status]")
      .getAttribute("data-status"),
    "ok",
    await page.locator(".run-header").textContent(),
  );
}

async function fill(values, scope = page) {
  for (const [name, value] of Object.entries(values))
    await scope.locator(`[name="${name}"]`).fill(value);
}

/**
 * What a uPlot figure draws: the finite points of its series, and the canvas pixels in the first
 * series' colour (an axes-only plot has none).
 */
async function drawn(figure) {
  await figure.locator("canvas").waitFor();
  return figure.evaluate((element, rgb) => {
    const { data } = element.uplot;
    const points = data
      .slice(1)
      .reduce(
        (sum, column) =>
          sum + column.filter((v) => v !== null && Number.isFinite(v)).length,
        0,
      );
    const canvas = element.querySelector("canvas");
    const pixels = canvas
      .getContext("2d")
      .getImageData(0, 0, canvas.width, canvas.height).data;
    let coloured = 0;
    for (let k = 0; k < pixels.length; k += 4) {
      const near = [0, 1, 2].every(
        (c) => Math.abs(pixels[k + c] - rgb[c]) <= 12,
      );
      if (near && pixels[k + 3] > 200) coloured += 1;
    }
    return { points, coloured, series: data.length - 1 };
  }, FIRST_SERIES_RGB);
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
  page.on("request", (request) => {
    if (
      !request.url().startsWith(baseUrl) &&
      !request.url().startsWith("data:")
    )
      outsideRequests.push(request.url());
  });
  // Chromium logs every 4xx answer as a console error; the refused requests are on purpose.
  page.on("console", (message) => {
    if (
      message.type() === "error" &&
      !message.text().startsWith("Failed to load resource")
    )
      pageErrors.push(message.text());
  });
  await page.goto(baseUrl);
  await page
    .locator('form.calibration-form [name="/targets/friction_deg"]')
    .waitFor();
});

after(async () => {
  await context?.close();
  await stopServer();
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

test("calibrate is the first page, and a refused target is explained next to its field", async () => {
  await shot("calibrate");
  const poisson = page.locator('[name="/targets/poisson"]');
  await poisson.fill("0.7");
  // Sent from the keyboard: Enter in a field submits the form.
  await poisson.press("Enter");
  const message = page.locator(
    '.field[data-field="/targets/poisson"] [data-error-for="/targets/poisson"]',
  );
  await message.filter({ hasText: /0\.7/ }).waitFor({ timeout: 10000 });
  assert.equal(await poisson.getAttribute("aria-invalid"), "true");
  assert.equal(
    await page.locator(".calibration-form .form-banner").isVisible(),
    false,
  );
  await poisson.fill("");
  assert.equal(
    await message.textContent(),
    "",
    "editing the field clears its message",
  );
  assert.equal(
    (await api("/api/calibrations?limit=0")).total,
    0,
    "nothing was recorded",
  );
});

test("a small calibration is followed while it runs and its answer is read", async () => {
  await fill({
    ...SMALL_SAMPLE,
    "/targets/friction_deg": "24",
    "/targets/E_MPa": "",
    "/tolerances/friction_deg": "3",
    "/bounds/friction_deg": "10, 40",
    "/bounds/E_MPa": "800",
    "/budget/max_runs": "5",
    "/budget/replicates": "2",
  });
  const request = JSON.parse(
    await page.locator('[data-testid="calibration-json"]').textContent(),
  );
  assert.deepEqual(request.bounds.E_MPa, [800, 800]);
  assert.equal(request.targets.friction_deg, 24);
  await page.getByRole("button", { name: "Calibrate", exact: true }).click();

  await page.waitForURL(/#\/calibrations\/\d+$/, { timeout: 10000 });
  calibrationId = Number(/#\/calibrations\/(\d+)$/.exec(page.url())[1]);
  // While it runs: the phase, the runs of the budget, then candidates on the map.
  const progress = page.locator('[data-testid="calibration-progress"]');
  await progress.waitFor({ timeout: 15000 });
  assert.match(
    await progress.locator('[data-value="runs"]').textContent(),
    /of 5/,
  );
  await page
    .locator('[data-testid="calibration-progress"] circle.candidate')
    .first()
    .waitFor({ timeout: 120000 });
  await shot("calibration-running");

  await expectEndedOk(240000);
  const calibration = await api(`/api/calibrations/${calibrationId}`);
  const { answer } = calibration;

  // The verdict and the parameters found.
  const verdict = page.locator('[data-testid="verdict"]');
  assert.equal(await verdict.getAttribute("data-outcome"), answer.status);
  assert.ok(
    (await verdict.textContent()).includes(answer.explanation.slice(0, 40)),
  );
  const friction = Number(
    await page
      .locator('.answer-parameters [data-param="friction_deg"]')
      .textContent(),
  );
  assert.ok(
    Math.abs(friction - answer.parameters.friction_deg) < 0.01,
    `φ_μ shown ${friction}`,
  );

  // The answer table: asked ± tolerance and the verified mean ± scatter.
  const row = page.locator(
    '[data-testid="answer-targets"] tr[data-target="friction_deg"]',
  );
  assert.match(
    await row.locator('[data-value="asked"]').textContent(),
    /^24\.00 ± 3\.00$/,
  );
  assert.match(
    await row.locator('[data-value="verified"]').textContent(),
    /^\d+\.\d\d ± \d+\.\d\d$/,
  );
  const verified = Number(
    (await row.locator('[data-value="verified"]').textContent()).split(" ")[0],
  );
  assert.ok(Math.abs(verified - answer.verified.friction_deg) < 0.006);

  // The tolerance band spans 24 ± 3°, and each replicate is drawn beside it.
  const band = page.locator('figure.band[data-target="friction_deg"]');
  const rect = band.locator("rect.tolerance-band");
  assert.equal(Number(await rect.getAttribute("data-lower")), 21);
  assert.equal(Number(await rect.getAttribute("data-upper")), 27);
  assert.ok(
    Number(await rect.getAttribute("width")) > 10,
    "the band has a width",
  );
  const replicates = answer.verification.filter((v) => v.ok).length;
  assert.equal(await band.locator("circle.replicate").count(), replicates);

  // The verifying runs' q–ε1 plot carries their curves: one measured line and one fit each.
  const plot = page.locator('figure[data-chart="verification-q-e1"]');
  const q = await drawn(plot);
  assert.equal(
    q.series,
    2 * replicates,
    "a measured curve and a fit per replicate",
  );
  assert.ok(q.points > 20 * replicates, `${q.points} points drawn`);
  assert.ok(
    q.coloured > 100,
    `${q.coloured} pixels in the first replicate's colour`,
  );
  const candidates = await page
    .locator('figure[data-chart="candidates"] circle.candidate')
    .count();
  assert.equal(candidates, calibration.progress.candidates.length);
  assert.equal(
    await page
      .locator("figure[data-chart=candidates] circle.candidate.answer")
      .count(),
    1,
  );

  // Every run is linked, and the material comes for Yade with the friction angle found.
  for (const id of new Set(answer.run_ids))
    assert.equal(
      await page.locator(`.run-links a[href="#/runs/${id}"]`).count(),
      1,
    );
  await page
    .locator('[data-testid="material-text"][data-format="graincal"]')
    .waitFor();
  await page.getByRole("tab", { name: "Yade" }).click();
  const yade = page.locator(
    '[data-testid="material-text"][data-format="yade"]',
  );
  await yade.waitFor();
  assert.match(
    await yade.textContent(),
    /FrictMat\(young=800000000, .*label='graincal_grains'/,
  );
  await shot("calibration-answer");
});

test("the history lists the calibration and its URL reopens it", async () => {
  await page.getByRole("link", { name: "History", exact: true }).click();
  const row = page.locator(
    `[data-testid="history-calibrations"] tr[data-calibration-id="${calibrationId}"]`,
  );
  await row.waitFor({ timeout: 10000 });
  await page.locator('input[type="search"]').fill("φ_peak 24");
  await row.waitFor();
  await shot("history");
  await page.goto(`${baseUrl}/#/calibrations/${calibrationId}`);
  await page.locator('[data-testid="verdict"]').waitFor({ timeout: 10000 });
  assert.match(
    await page.locator(".run-header h2").textContent(),
    new RegExp(`Calibration ${calibrationId}`),
  );
});

test("a small sweep draws its fitted friction law over its points", async () => {
  await page
    .getByRole("link", { name: "Sweeps & correlations", exact: true })
    .click();
  const form = page.locator("form.sweep-form");
  await fill(
    {
      "/design/friction_deg": "10, 25, 40",
      "/design/E_MPa": "800",
      "/confining_kPa": "100",
      "/axial_strain_max": "0.05",
      "/sample/width_mm": "15",
      "/sample/height_mm": "30",
      // A quick sweep names a porosity this size reaches, instead of the relative density.
      "/sample/relative_density": "",
      "/sample/porosity": "0.18",
    },
    form,
  );
  assert.match(
    await page.locator('[data-testid="sweep-count"]').textContent(),
    /^3 DEM runs/,
  );
  await page.getByRole("button", { name: "Start the sweep" }).click();
  await page.waitForURL(/#\/sweeps\/\d+$/, { timeout: 10000 });
  const figure = page.locator(
    'section[data-correlation="peak_friction"] figure[data-chart="correlation-peak_friction"]',
  );
  await figure.waitFor({ timeout: 180000 });
  const law = await drawn(figure);
  assert.equal(law.series, 2, "the points and the law");
  assert.ok(
    law.points >= 3 + 50,
    `${law.points} points: three runs and the curve`,
  );
  assert.ok(law.coloured > 10, `${law.coloured} pixels in the points' colour`);
  const r2 = Number(
    await page
      .locator('section[data-correlation="peak_friction"] [data-value="r2"]')
      .textContent(),
  );
  assert.ok(r2 <= 1, `R² ${r2}`);
  assert.match(
    await page
      .locator('section[data-correlation="peak_friction"] [data-value="range"]')
      .textContent(),
    /φ_μ 10–40°/,
  );
  await shot("sweep");
  await page.getByRole("link", { name: "← Sweeps and correlations" }).click();
  await page
    .locator('[data-testid="cached-correlations"] td', {
      hasText: "peak_friction",
    })
    .first()
    .waitFor();
});

test("a small soil report draws its fits over its points and offers its downloads", async () => {
  await page.getByRole("link", { name: "Soil report", exact: true }).click();
  const form = page.locator("form.soil-form");
  await fill(
    {
      "/confining_kPa": "50, 100, 200",
      "/replicates": "2",
      "/oedometer_stages_kPa": "25, 50, 100, 200, 400",
      "/axial_strain_max": "0.05",
      "/sample/width_mm": "15",
      "/sample/height_mm": "30",
      "/sample/relative_density": "",
      "/sample/porosity": "0.18",
    },
    form,
  );
  assert.match(
    await page.locator('[data-testid="soil-count"]').textContent(),
    /^8 DEM runs/,
  );
  await page.getByRole("button", { name: "Start the soil report" }).click();
  await page.waitForURL(/#\/soil\/\d+$/, { timeout: 10000 });
  const id = Number(/#\/soil\/(\d+)$/.exec(page.url())[1]);
  const figure = page.locator('figure[data-chart="soil-e50"]');
  await figure.waitFor({ timeout: 300000 });
  const stored = await api(`/api/soil_reports/${id}`);
  assert.equal(stored.status, "ok");
  const { packings, parameters } = stored.report;
  assert.equal(packings.length, 2);
  assert.equal(
    parameters.E50_ref_MPa.packings,
    2,
    JSON.stringify(stored.report.problems),
  );
  // What the report read, drawn: per packing its E50 points and its fitted law, and the mean
  // parameters' law; a peak circle per packing and stress, and the envelope.
  const readings = packings.flatMap((p) => p.stresses);
  const e50Points = readings.filter((r) => Number.isFinite(r.E50_MPa)).length;
  const e50 = await drawn(figure);
  assert.equal(
    e50.series,
    2 + 2 + 1,
    "two packings' points and fits, and the mean law",
  );
  assert.ok(
    e50.points >= e50Points + 3 * 50,
    `${e50.points} points: ${e50Points} and 3 curves`,
  );
  assert.ok(
    e50.coloured > 10,
    `${e50.coloured} pixels in the first packing's colour`,
  );
  const peaks = readings.filter((r) =>
    Number.isFinite(r.peak_friction_deg),
  ).length;
  const envelope = await drawn(
    page.locator('figure[data-chart="soil-envelope"]'),
  );
  assert.equal(
    envelope.series,
    peaks + 1,
    "a circle per peak, and the envelope",
  );
  assert.match(
    await page
      .locator('[data-parameter="E50_ref_MPa"] [data-value="mean"]')
      .textContent(),
    / ± /,
  );
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page
      .locator('[data-testid="soil-downloads"] button[data-format="plaxis"]')
      .click(),
  ]);
  assert.equal(download.suggestedFilename(), `soil-report-${id}-plaxis.txt`);
  await shot("soil-report");
});

test("a single biaxial run finishes and shows its q–ε1 plot and parameters", async () => {
  await page.getByRole("link", { name: "Single runs", exact: true }).click();
  const form = page.locator("form.run-form");
  await fill({ ...SMALL_SAMPLE, "/confining_kPa": "100" }, form);
  const spec = JSON.parse(
    await page.locator('[data-testid="spec-json"]').textContent(),
  );
  assert.deepEqual(spec.sample.width_mm, 15);
  assert.deepEqual(spec.confining_kPa, [100]);
  await page.getByRole("button", { name: "Run", exact: true }).click();

  await page.waitForURL(/#\/runs\/\d+$/, { timeout: 10000 });
  const runId = /#\/runs\/(\d+)$/.exec(page.url())[1];
  await expectEndedOk(90000);

  const run = await api(`/api/runs/${runId}`);
  const plot = page.locator('figure[data-chart="q-e1"]');
  const q = await drawn(plot);
  assert.equal(q.series, 2, "measured curve and fitted model");
  const recorded = run.result.stages[0].curve.q_kPa.filter(
    Number.isFinite,
  ).length;
  assert.ok(
    q.points >= recorded,
    `${q.points} points drawn, ${recorded} recorded`,
  );
  assert.ok(q.coloured > 100, `${q.coloured} pixels in the curve's colour`);

  const peakFriction = Number(
    await page
      .locator('[data-param="peak_friction_deg"][data-stage="0"]')
      .textContent(),
  );
  assert.ok(
    peakFriction > 5 && peakFriction < 60,
    `peak friction angle ${peakFriction}° is plausible`,
  );
  await shot("run");

  await page.getByRole("link", { name: "← Single runs", exact: true }).click();
  await page
    .locator(`.runs-table tr[data-run-id="${runId}"][data-status="ok"]`)
    .waitFor({ timeout: 15000 });
});

test("at phone width the calibrate page fits the screen", async () => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(`${baseUrl}/#/`);
  await page
    .locator('form.calibration-form [name="/targets/friction_deg"]')
    .waitFor();
  const overflow = await page.evaluate(
    () => document.documentElement.scrollWidth - window.innerWidth,
  );
  assert.ok(overflow <= 0, `the page is ${overflow}px wider than the screen`);
  await shot("calibrate-phone");
  await page.setViewportSize({ width: 1400, height: 1000 });
  assert.deepEqual(pageErrors, [], "no errors in the page's console");
  assert.deepEqual(
    outsideRequests,
    [],
    "no request left the machine but the API",
  );
});
