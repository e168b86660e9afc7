#!/usr/bin/env node
// Writes two small glint-results-1 folders (bench/harness/README.md), head and base, by running
// `glint render`, `glint reference` and `glint compare` directly, for the report's browser test:
//   node make_fixture.js --glint build/release/renderer/cli/glint --out DIR [--repetitions 2]
// DIR/head and DIR/base are results folders; DIR/references holds the 64x36 Embree reference
// (the committed references are 320x180 only, too slow for a test). Head and base differ in
// their seed, so their images differ as two commits' would; head has one configuration more.
// FLIP here is HDR-FLIP of the EXR against the reference (metrics.flip and flip_hdr both), and
// image_hash is the SHA-256 of image.exr: enough for the report, which only displays them.
'use strict';
const { execFileSync } = require('child_process');
const crypto = require('crypto');
const fs = require('fs');
const path = require('path');

function arg(name, fallback) {
  const i = process.argv.indexOf('--' + name);
  if (i < 0) {
    if (fallback === undefined) { console.error('make_fixture.js: --' + name + ' is required'); process.exit(2); }
    return fallback;
  }
  return process.argv[i + 1];
}
const glint = path.resolve(arg('glint'));
const out = path.resolve(arg('out'));
const repetitions = Number(arg('repetitions', '2'));
const width = 64, height = 36;

function run(args) {
  return execFileSync(glint, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}
function writeJson(file, value) {
  fs.writeFileSync(file + '.tmp', JSON.stringify(value, null, 1));
  fs.renameSync(file + '.tmp', file);
}

fs.rmSync(out, { recursive: true, force: true });
const refDir = path.join(out, 'references');
fs.mkdirSync(refDir, { recursive: true });
const reference = path.join(refDir, 'cornell_' + width + 'x' + height + '.exr');
run(['reference', '--scene', 'cornell', '--width', String(width), '--height', String(height), '--spp', '256', '--out', reference]);
const referencePng = path.join(refDir, 'cornell_' + width + 'x' + height + '.png');
execFileSync('oiiotool', [reference, '--ch', 'R,G,B', '--colorconvert', 'linear', 'sRGB', '-d', 'uint8', '-o', referencePng]);

const version = run(['--version']).trim();
const configs = [
  { scene: 'cornell', mode: 'pathtrace', overrides: { 'pathtrace.spp_per_frame': 1 } },
  { scene: 'cornell', mode: 'pathtrace', overrides: { 'pathtrace.spp_per_frame': 4 } },
  { scene: 'cornell', mode: 'pathtrace', overrides: { 'pathtrace.spp_per_frame': 16 }, headOnly: true },
  { scene: null, mode: 'hybrid', overrides: {} }
];

function writeResults(dir, seed, commit, side) {
  const spec = { name: 'report-fixture', width, height, frames: 2, warmup: 1, repetitions, seed };
  fs.mkdirSync(path.join(dir, 'configs'), { recursive: true });
  writeJson(path.join(dir, 'run.json'), {
    format: 'glint-results-1',
    provenance: { commit, dirty: false, build_type: 'Release', compiler: 'fixture', glint_version: version,
      device: 'llvmpipe', driver: 'Mesa', device_class: 'cpu-lavapipe', cpu: 'fixture', date: new Date().toISOString() },
    spec, spec_path: 'tests/browser/make_fixture.js', shard: '1/1'
  });
  for (const c of configs) {
    if (c.headOnly && side !== 'head') continue;
    const id = [c.scene || 'testframe', c.mode, width + 'x' + height,
      ...Object.entries(c.overrides).map(([k, v]) => k + '=' + v)].join('-');
    const cdir = path.join(dir, 'configs', id);
    fs.mkdirSync(cdir, { recursive: true });
    const frameMs = [], passMs = {};
    let timings;
    const started = Date.now();
    for (let r = 0; r < repetitions; ++r) {
      const args = ['render', '--mode', c.mode, '--width', String(width), '--height', String(height),
        '--frames', '2', '--warmup', '1', '--set', 'seed=' + seed,
        '--out', path.join(cdir, 'image.exr'), '--timings', path.join(cdir, 'timings-' + r + '.json'),
        '--trace', path.join(cdir, 'trace.json'), '--preview', path.join(cdir, 'preview.png')];
      if (c.scene) args.push('--scene', c.scene);
      for (const [k, v] of Object.entries(c.overrides)) args.push('--set', k + '=' + v);
      run(args);
      timings = JSON.parse(fs.readFileSync(path.join(cdir, 'timings-' + r + '.json'), 'utf8'));
      frameMs.push(timings.summary.median_frame_ms);
      for (const p of timings.summary.passes) (passMs[p.name] = passMs[p.name] || []).push(p.median_ms);
    }
    let metrics = null;
    if (c.scene === 'cornell') {
      const m = JSON.parse(run(['compare', reference, path.join(cdir, 'image.exr'), '--json', '--heatmap', path.join(cdir, 'flip.png')]));
      metrics = { flip: m.flip, flip_hdr: m.flip, relmse: m.relmse, psnr: m.psnr, ssim: m.ssim,
        nan: m.nan_pixels, inf: m.inf_pixels, negative: m.negative_pixels };
      fs.copyFileSync(referencePng, path.join(cdir, 'reference.png'));
    }
    writeJson(path.join(cdir, 'result.json'), {
      id, scene: c.scene, mode: c.mode, width, height, settings: timings.settings, overrides: c.overrides,
      frames: 2, warmup: 1, repetitions, exact: false,
      timing: { frame_ms: frameMs, passes: Object.entries(passMs).map(([name, ms]) => ({ name, ms })) },
      counts: {}, metrics, reference: metrics ? reference : null,
      image_hash: crypto.createHash('sha256').update(fs.readFileSync(path.join(cdir, 'image.exr'))).digest('hex'),
      wall_s: (Date.now() - started) / 1000
    });
  }
}

writeResults(path.join(out, 'base'), 1, 'b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0b0', 'base');
writeResults(path.join(out, 'head'), 2, 'f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1f1', 'head');
console.log(out);
