// Headless-browser test of `gustload report` (ctest: report_browser, report/CMakeLists.txt).
//
// Writes reports with the built CLI, opens each one from a file:// URL in Debian's Chromium
// through playwright-core (installed by the build's `npm ci`), and checks that
//   - the page loads nothing from anywhere (every request is file: or data:),
//   - the console shows no error and no script throws,
//   - every chart rendered: the expected number of charts, traces and points, a legend entry per
//     trace, and ink on its canvas,
//   - wheel zoom changes the time range and the linked time charts follow; double-click resets,
// and saves screenshots (the whole page and the Fig. 12 chart) in --work-dir.
//
// Usage: node report_browser_test.mjs --cli BIN/gustload --work-dir DIR [--node-modules DIR]
// Exit codes: 0 passed, 1 failed, 77 skipped (no Chromium installed: ctest SKIP_RETURN_CODE).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

function argument(name, fallback) {
  const i = process.argv.indexOf(name);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

const cli = argument('--cli');
const workDir = path.resolve(argument('--work-dir', 'report-browser-test'));
const nodeModules = path.resolve(argument('--node-modules', path.join(process.cwd(), 'node_modules')));
if (!cli || !existsSync(cli)) {
  console.error(`report_browser_test: --cli must name the built gustload binary (got '${cli}')`);
  process.exit(1);
}

const chromiumCandidates = [process.env.GUSTLOAD_CHROMIUM, '/usr/bin/chromium',
                            '/usr/bin/chromium-browser'].filter(Boolean);
const chromiumPath = chromiumCandidates.find((p) => existsSync(p));
if (!chromiumPath) {
  console.log('SKIPPED: no Chromium found (looked at ' + chromiumCandidates.join(', ') + '). ' +
              'Install Debian\'s chromium: GUSTLOAD_WITH_BROWSER=1 scripts/install-deps.sh');
  process.exit(77);
}

// playwright-core comes from the build's npm ci (report/package-lock.json); a missing one is a
// broken build, not a reason to skip.
const require = createRequire(path.join(nodeModules, 'noop.js'));
const { chromium } = require('playwright-core');

mkdirSync(workDir, { recursive: true });

let passed = 0;
let failed = 0;
function check(condition, what) {
  if (condition) {
    passed += 1;
  } else {
    failed += 1;
    console.log('FAIL: ' + what);
  }
}

function writeReport(name, args, stepStudy) {
  if (stepStudy) {
    // The README's main command: `gustload step-study` writes <dir>/step-study.html.
    const dir = path.join(workDir, name);
    execFileSync(cli, ['step-study', '--out-dir', dir], { stdio: ['ignore', 'pipe', 'inherit'] });
    return path.join(dir, 'step-study.html');
  }
  const out = path.join(workDir, name + '.html');
  execFileSync(cli, ['report', ...args, '--out', out], { stdio: ['ignore', 'pipe', 'inherit'] });
  return out;
}

// A flight record for the overlay case: the CLI's own model-4 loads plus a 12 rad/s wiggle (a
// synthetic stand-in for the structural mode), so the overlay and the validation table exist.
function writeFlightCase() {
  const wind = path.join(workDir, 'flight-case-wind.csv');
  const sim = path.join(workDir, 'flight-case-sim.csv');
  const flight = path.join(workDir, 'flight-case-flight.csv');
  execFileSync(cli, ['wind', 'vonkarman:6,2500', '--condition', 'R240-09', '--dt', '0.02',
                     '--duration', '100', '--out', wind], { stdio: 'ignore' });
  execFileSync(cli, ['simulate', '--condition', 'R240-09', '--model', '4', '--lag', '20',
                     '--station', 'fwd', '--station', 'cg', '--wind', 'file:' + wind,
                     '--out', sim], { stdio: 'ignore' });
  const rows = readFileSync(sim, 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).slice(1);
  const lines = ['# synthetic flight record for the browser test (model 4, L = 20, + 12 rad/s)',
                 't [s],nz_fwd [g],nz_cg [g]'];
  for (const row of rows) {
    const [t, , fwd, cg] = row.split(',').map(Number);
    const wiggle = 0.03 * Math.sin(12 * t);
    lines.push(`${t},${(fwd + wiggle).toFixed(6)},${(cg + wiggle).toFixed(6)}`);
  }
  writeFileSync(flight, lines.join('\n') + '\n');
  return { wind, flight };
}
const flightCase = writeFlightCase();

// The README's Fig. 12 command: R191-06, centre station, step of +9.84 ft/s at 0.06 s.
const cases = [
  {
    name: 'fig12',
    args: ['--condition', 'R191-06', '--model', '1', '--model', '2', '--model', '3', '--model', '4',
           '--lag', '200', '--lag', '20', '--station', 'cg', '--wind', 'step:9.84@0.06',
           '--duration', '5'],
    models: 5,
    stations: 1,
    samples: 251,          // 5 s / 0.02 s + 1
    screenshot: true,
  },
  {
    name: 'step-study',    // README's main command: Fig. 12 at cg (first chart), fwd and aft too
    stepStudy: true,
    models: 5,
    stations: 3,
    samples: 251,
    screenshot: true,
  },
  {
    name: 'three-stations-turbulence',
    args: ['--condition', 'R240-09', '--model', '1', '--model', '4', '--lag', '20',
           '--station', 'fwd', '--station', 'cg', '--station', 'aft',
           '--wind', 'vonkarman:6,2500', '--dt', '0.01', '--duration', '60', '--seed', '7'],
    models: 2,
    stations: 3,
    samples: 6001,         // 60 s / 0.01 s + 1
  },
  {
    name: 'flight-overlay',
    args: ['--condition', 'R240-09', '--model', '1', '--model', '2', '--model', '3', '--model', '4',
           '--lag', '20', '--wind', 'file:' + flightCase.wind, '--flight', flightCase.flight,
           '--channel', 'fwd=nz_fwd', '--channel', 'cg=nz_cg', '--window', '80:84'],
    models: 4,
    stations: 2,
    flightPerStation: 1,   // one channel at each of fwd and cg
    samples: 5001,         // 100 s / 0.02 s + 1
    zoomedTo: [80, 84],    // starts on the validation window, as Figs. 15-17
    screenshot: true,
  },
  {
    name: 'radar-scan',    // the scan section: the hazard map's image and its two tables
    args: ['--condition', 'R191-06', '--model', '1', '--station', 'aft', '--wind', 'step:9.84@0.06',
           '--duration', '5', '--scan',
           path.join(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'examples', 'radar',
                     'storm_scan.nc'),
           '--scan-thresholds', 'light=0.05,moderate=0.1'],
    models: 1,
    stations: 1,
    samples: 251,
    scanTables: 2,
    screenshot: true,
  },
  {
    name: 'load-spectra',  // --spectra: per station an exceedance (log count axis) and a PSD chart
    args: ['--condition', 'R240-09', '--model', '1', '--model', '4', '--lag', '20',
           '--station', 'fwd', '--station', 'cg', '--wind', 'vonkarman:6,2500', '--duration', '60',
           '--seed', '7', '--spectra'],
    models: 2,
    stations: 2,
    samples: 3001,         // 60 s / 0.02 s + 1
    spectra: true,         // von Karman: Rice's curve and the model PSD per model
    screenshot: true,
  },
];

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  for (const c of cases) {
    const file = writeReport(c.name, c.args, c.stepStudy);
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const consoleErrors = [];
    const foreignRequests = [];
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push('uncaught: ' + e.message));
    page.on('request', (r) => {
      if (!/^(file|data|blob):/.test(r.url())) foreignRequests.push(r.url());
    });
    await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.gustloadReport && window.gustloadReport.ready,
                               null, { timeout: 30000 });
    const status = await page.evaluate(() => JSON.parse(JSON.stringify(window.gustloadReport)));
    const tag = `[${c.name}] `;

    check(status.errors.length === 0, tag + 'script errors: ' + status.errors.join('; '));
    // Wind, per station load and |H| (with --spectra also exceedance and PSD), and the cabin
    // envelope (B757: aft to fwd).
    const expectedPlots = 1 + (c.spectra ? 4 : 2) * c.stations + 1;
    check(status.plots.length === expectedPlots,
          tag + `${status.plots.length} charts rendered, expected ${expectedPlots}`);
    for (const p of status.plots) {
      const expectedTraces = p.kind === 'wind' ? 1
          : p.kind === 'load' ? c.models + (c.flightPerStation || 0)
          : p.kind === 'cabin' ? 3 * c.models   // max, min, rms
          : p.kind === 'exceedance' ? 3 * c.models  // up, down, Rice
          : 2 * c.models;  // |H|: continuous and discrete; PSD: Welch and model
      check(p.traces === expectedTraces,
            tag + `${p.id}: ${p.traces} traces, expected ${expectedTraces}`);
      if (p.kind === 'wind' || p.kind === 'load') {
        check(p.points === c.samples, tag + `${p.id}: ${p.points} points, expected ${c.samples}`);
      }
      check(p.width > 300 && p.height > 200, tag + `${p.id}: size ${p.width}x${p.height}`);
    }
    check(status.plots.filter((p) => p.kind === 'load').length === c.stations,
          tag + 'one load chart per station');

    // Per chart: legend entries (one per trace plus the x value) and non-blank canvas pixels.
    const drawn = await page.evaluate(() => [...document.querySelectorAll('.plot')].map((box) => {
      const canvas = box.querySelector('canvas');
      const ctx = canvas.getContext('2d');
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      let ink = 0;
      for (let i = 3; i < data.length; i += 4) if (data[i] > 0) ink += 1;
      return { id: box.id, legendRows: box.querySelectorAll('.u-legend .u-series').length,
               ink, pixels: canvas.width * canvas.height };
    }));
    for (const d of drawn) {
      const p = status.plots.find((q) => q.id === d.id);
      check(p && d.legendRows === p.traces + 1,
            tag + `${d.id}: ${d.legendRows} legend rows, expected ${p ? p.traces + 1 : '?'}`);
      check(d.ink > 0.002 * d.pixels, tag + `${d.id}: canvas nearly blank (${d.ink} inked pixels)`);
    }
    // Table 1 values, Table 3, dimensional derivatives, Table 2 coefficients, short period, poles
    // and zeros, peaks, difference equations, the CS-25.341 turbulence and tuned-gust tables; with
    // flight data also Table 4 and the error metrics. And the cabin's worst stations.
    const expectedTables = 11 + (c.flightPerStation ? 2 : 0) + (c.scanTables || 0) +
        (c.spectra ? 1 : 0);
    check(status.tables === expectedTables,
          tag + `${status.tables} tables rendered, expected ${expectedTables}`);
    // The scan section is shown, with its map decoded (an SVG image of its own size), only with
    // --scan.
    const scan = await page.evaluate(() => {
      const img = document.querySelector('#scan img');
      return { hidden: document.getElementById('scan').hidden,
               width: img ? img.naturalWidth : 0, complete: img ? img.complete : false };
    });
    if (c.scanTables) {
      check(!scan.hidden && scan.complete && scan.width > 300,
            tag + `scan map: hidden ${scan.hidden}, complete ${scan.complete}, width ${scan.width}`);
    } else {
      check(scan.hidden, tag + 'the scan section shows without --scan');
    }
    // The spectra section is shown only with --spectra, its charts on log count (and, for the
    // PSD, log frequency) axes.
    const spectra = await page.evaluate(() => {
      const charts = window.gustloadReport.plots.filter((p) => p.kind === 'exceedance' ||
                                                              p.kind === 'psd');
      return { hidden: document.getElementById('spectra').hidden, charts: charts.length,
               logY: charts.every((p) => window.gustloadReport.yDistr(p.id) === 3),
               logPsdX: charts.filter((p) => p.kind === 'psd')
                   .every((p) => window.gustloadReport.xDistr(p.id) === 3) };
    });
    if (c.spectra) {
      check(!spectra.hidden && spectra.charts === 2 * c.stations && spectra.logY && spectra.logPsdX,
            tag + `spectra: ${JSON.stringify(spectra)}`);
    } else {
      check(spectra.hidden && spectra.charts === 0, tag + 'the spectra section shows without --spectra');
    }
    if (c.zoomedTo) {
      const range = await page.evaluate(() => window.gustloadReport.xRange('plot-load-0'));
      check(Math.abs(range[0] - c.zoomedTo[0]) < 1e-9 && Math.abs(range[1] - c.zoomedTo[1]) < 1e-9,
            tag + `initial time range ${range}, expected ${c.zoomedTo}`);
    }

    // Screenshots before the zoom test, so they show the report as it opens.
    if (c.screenshot) {
      await page.screenshot({ path: path.join(workDir, c.name + '-page.png'), fullPage: true });
      await page.locator('#plot-load-0').screenshot({ path: path.join(workDir, c.name + '-load-chart.png') });
      console.log(`screenshots: ${path.join(workDir, c.name + '-page.png')}, ` +
                  path.join(workDir, c.name + '-load-chart.png'));
      if (c.spectra) {
        await page.locator('#spectra').screenshot({ path: path.join(workDir, c.name + '-spectra.png') });
      }
    }
    // Wheel zoom on the first load chart narrows its time range; the wind chart follows (linked
    // time axes); a double-click zooms back out to the whole record.
    const load = page.locator('#plot-load-0 .u-over');
    await page.locator('#plot-wind .u-over').dblclick();  // whole record first
    await page.waitForTimeout(100);
    const before = await page.evaluate(() => window.gustloadReport.xRange('plot-wind'));
    await load.hover();
    await page.mouse.wheel(0, -300);
    await page.waitForTimeout(100);
    const zoomed = await page.evaluate(() => window.gustloadReport.xRange('plot-load-0'));
    const linked = await page.evaluate(() => window.gustloadReport.xRange('plot-wind'));
    check(zoomed[1] - zoomed[0] < 0.9 * (before[1] - before[0]),
          tag + `wheel zoom: range ${zoomed} not narrower than ${before}`);
    check(Math.abs(linked[0] - zoomed[0]) < 1e-9 && Math.abs(linked[1] - zoomed[1]) < 1e-9,
          tag + `linked time axes: wind shows ${linked}, load chart ${zoomed}`);
    await load.dblclick();
    await page.waitForTimeout(100);
    const reset = await page.evaluate(() => window.gustloadReport.xRange('plot-load-0'));
    check(Math.abs(reset[0] - before[0]) < 1e-9 && Math.abs(reset[1] - before[1]) < 1e-9,
          tag + `double-click reset: ${reset} vs ${before}`);

    check(consoleErrors.length === 0, tag + 'console errors: ' + consoleErrors.join(' | '));
    check(foreignRequests.length === 0, tag + 'requests outside the file: ' + foreignRequests.join(', '));

    await context.close();
  }
} finally {
  await browser.close();
}

console.log(`report_browser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
