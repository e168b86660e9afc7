#!/usr/bin/env node
// Opens a `glint report` folder in headless Chromium and checks it:
//   node report_browser_test.js --report DIR --artifacts DIR [--chromium /usr/bin/chromium]
//                               [--expect-history] [--expect-gate]
// 1. index.html?selftest=1: the page's own self-check (report.js) must pass: every image loads,
//    the A/B flip toggle swaps the image (click, then the F key), every chart has a Chart.js
//    instance with data and painted pixels, and no error reached window.onerror or console.error.
//    Chromium's stderr must hold no console error either.
// 2. A screenshot of the whole page is kept in the artifacts folder (report.png).
// 3. The checks can fail: a copy of the report with one image corrupted must fail 'every image
//    loads', and one without Chart.js must fail the chart checks.
// Exit 0 when all of this holds, 1 otherwise.
'use strict';
const { spawnSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

function arg(name, fallback) {
  const i = process.argv.indexOf('--' + name);
  if (i < 0) {
    if (fallback === undefined) { console.error('report_browser_test.js: --' + name + ' is required'); process.exit(2); }
    return fallback;
  }
  return process.argv[i + 1];
}
const report = path.resolve(arg('report'));
const artifacts = path.resolve(arg('artifacts'));
const chromium = arg('chromium', '/usr/bin/chromium');
const expectHistory = process.argv.includes('--expect-history');
const expectGate = process.argv.includes('--expect-gate');
fs.mkdirSync(artifacts, { recursive: true });

let failures = 0;
function expect(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures++;
}

function chrome(extra, url) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'glint-chromium-'));
  const args = ['--headless=new', '--disable-gpu', '--no-sandbox', '--allow-file-access-from-files',
    '--no-first-run', '--no-default-browser-check', '--disable-extensions', '--mute-audio',
    '--user-data-dir=' + profile, '--enable-logging=stderr', '--v=0', '--virtual-time-budget=20000',
    ...extra, url];
  const r = spawnSync(chromium, args, { encoding: 'utf8', timeout: 90000, maxBuffer: 64 << 20 });
  fs.rmSync(profile, { recursive: true, force: true });
  if (r.error) throw new Error('cannot run ' + chromium + ': ' + r.error.message);
  return r;
}

function unescapeHtml(text) {
  return text.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, '&');
}

// Runs the page's self-test; returns {verdict, consoleErrors}.
function selfTest(dir) {
  const url = 'file://' + path.join(dir, 'index.html') + '?selftest=1';
  const r = chrome(['--dump-dom'], url);
  const match = /<pre id="glint-selftest"[^>]*>([\s\S]*?)<\/pre>/.exec(r.stdout || '');
  let verdict = null;
  if (match) {
    try { verdict = JSON.parse(unescapeHtml(match[1])); } catch (e) { verdict = null; }
  }
  // Chromium logs page console messages as '...:INFO:CONSOLE:12] "message", source: ...' (older
  // versions: 'CONSOLE(12)'), at INFO whatever their level. The report logs nothing, so every
  // console message (an error, a failed resource, a library's warning) counts.
  const consoleErrors = (r.stderr || '').split('\n').filter(l => /:CONSOLE[:(]\d+\)?\]/.test(l));
  return { verdict, consoleErrors, status: r.status, stderr: r.stderr || '', dom: r.stdout || '' };
}

function checkByName(verdict, prefix) {
  return verdict ? verdict.checks.filter(c => c.name.startsWith(prefix)) : [];
}

// 1. The report itself.
const main = selfTest(report);
expect(main.verdict !== null, 'self-test verdict found in the dumped DOM' + (main.verdict ? '' : ' (chromium exit ' + main.status + ')\n' + main.stderr.slice(-2000)));
if (main.verdict) {
  for (const c of main.verdict.checks) expect(c.ok, c.name + (c.detail ? ': ' + c.detail : ''));
  expect(checkByName(main.verdict, 'chart renders').length >= 3, 'at least three charts checked (passes, FLIP and relMSE vs cost)');
  if (expectHistory) expect(checkByName(main.verdict, 'chart renders: history').length >= 2, 'history charts checked (frame time and a metric at least)');
  expect(main.verdict.ok, 'self-test passes overall');
}
if (expectGate) expect(main.dom.includes('Gate verdicts (gate.json)') && main.dom.includes('comparisons'), 'the gate\'s verdicts are shown');
expect(main.consoleErrors.length === 0, 'no console messages on chromium stderr' + (main.consoleErrors.length ? ': ' + main.consoleErrors.join(' | ') : ''));

// 2. Screenshot as the CI artifact.
const shot = path.join(artifacts, 'report.png');
fs.rmSync(shot, { force: true });
chrome(['--screenshot=' + shot, '--window-size=1400,3200', '--hide-scrollbars'], 'file://' + path.join(report, 'index.html'));
const png = fs.existsSync(shot) ? fs.readFileSync(shot) : Buffer.alloc(0);
expect(png.length > 20000 && png.slice(1, 4).toString() === 'PNG', 'screenshot written: ' + shot + ' (' + png.length + ' bytes)');

// 3. The self-test detects a broken image and missing charts.
function copyReport(name) {
  const dir = path.join(artifacts, name);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.cpSync(report, dir, { recursive: true });
  return dir;
}
const brokenImage = copyReport('broken-image');
const victim = fs.readdirSync(path.join(brokenImage, 'img'))
  .map(d => path.join(brokenImage, 'img', d, 'head.png')).find(p => fs.existsSync(p));
fs.writeFileSync(victim, 'not a png');
const broken = selfTest(brokenImage);
const imageCheck = checkByName(broken.verdict, 'every image loads')[0];
expect(broken.verdict && !broken.verdict.ok && imageCheck && !imageCheck.ok &&
  imageCheck.detail.includes(encodeURIComponent(path.basename(path.dirname(victim)))),
  'a corrupted image is detected (' + (imageCheck ? imageCheck.detail : 'no verdict') + ')');

const noCharts = copyReport('no-chartjs');
fs.rmSync(path.join(noCharts, 'lib', 'chart.min.js'));
const missing = selfTest(noCharts);
expect(missing.verdict && !missing.verdict.ok &&
  (checkByName(missing.verdict, 'chart').some(c => !c.ok) || checkByName(missing.verdict, 'no errors').some(c => !c.ok)),
  'a missing chart library is detected');
fs.rmSync(brokenImage, { recursive: true, force: true });
fs.rmSync(noCharts, { recursive: true, force: true });

console.log(failures ? failures + ' check(s) failed' : 'all browser checks passed');
process.exit(failures ? 1 : 0);
