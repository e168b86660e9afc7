// glint report: builds the page from window.GLINT_REPORT (data.js, written by `glint report`).
// With ?selftest=1 it checks itself after everything has loaded and writes a JSON verdict into
// <pre id="glint-selftest"> for the browser test (tests/browser/).
(function () {
  'use strict';

  const R = window.GLINT_REPORT;
  const charts = [];
  const flipPanes = [];
  const viewGroups = [];
  let activeCard = null;

  // ---------- helpers ----------
  function el(tag, attrs, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === null || v === undefined || v === false) continue;
      if (k === 'class') node.className = v;
      else if (k === 'text') node.textContent = v;
      else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
      else node.setAttribute(k, v === true ? '' : v);
    }
    for (const c of children.flat(Infinity)) {
      if (c === null || c === undefined || c === false) continue;
      node.appendChild(typeof c === 'string' || typeof c === 'number' ? document.createTextNode(String(c)) : c);
    }
    return node;
  }
  // Report-relative paths with each segment URI-encoded (configuration ids hold '=' and '.').
  function url(path) { return path.split('/').map(encodeURIComponent).join('/'); }
  function isNum(v) { return typeof v === 'number' && isFinite(v); }
  function fmt(v, digits) {
    if (!isNum(v)) return v === null || v === undefined ? '–' : String(v);
    const d = digits === undefined ? (Math.abs(v) >= 100 ? 1 : Math.abs(v) >= 1 ? 3 : 5) : digits;
    return v.toFixed(d);
  }
  function fmtSigned(v, digits) { return isNum(v) ? (v > 0 ? '+' : '') + fmt(v, digits) : '–'; }
  function ms(s) { return s && isNum(s.median) ? fmt(s.median, 3) : '–'; }
  function msSpread(s) {
    if (!s || !isNum(s.median)) return '–';
    return fmt(s.median, 3) + (s.n > 1 ? ' (' + fmt(s.min, 3) + '–' + fmt(s.max, 3) + ')' : '');
  }
  function shortCommit(c) { return c ? String(c).slice(0, 10) : '?'; }
  function verdictBadge(v, big, kind) {
    return el('span', { class: 'badge ' + String(kind || v).replace(/\s+/g, '-') + (big ? ' big' : ''), text: v });
  }
  const palette = ['#3559c7', '#e8833a', '#2a9d8f', '#c6426e', '#8e6bd6', '#7a9a01', '#d4a017', '#4f6d7a',
    '#b5651d', '#1f77b4', '#9467bd', '#17becf'];
  function color(i, alpha) {
    const hex = palette[i % palette.length];
    if (alpha === undefined) return hex;
    const n = parseInt(hex.slice(1), 16);
    return 'rgba(' + (n >> 16) + ',' + ((n >> 8) & 255) + ',' + (n & 255) + ',' + alpha + ')';
  }
  function makeChart(container, config) {
    const canvas = el('canvas', { class: 'chart', role: 'img', 'aria-label': config.title || 'chart' });
    container.appendChild(canvas);
    config.options = Object.assign({ animation: false, responsive: true, maintainAspectRatio: false },
      config.options || {});
    const chart = new Chart(canvas, config);
    charts.push(chart);
    return chart;
  }
  function section(id) { return document.getElementById(id); }

  // ---------- summary ----------
  function provenanceTable() {
    const keys = ['commit', 'dirty', 'date', 'glint_version', 'build_type', 'compiler', 'device', 'driver',
      'device_class', 'cpu'];
    const sides = [['head', R.head]];
    if (R.base) sides.push([R.base_kind === 'baseline' ? 'baseline' : 'base', R.base]);
    const rows = keys.map(k => el('tr', {}, el('th', { text: k }),
      sides.map(([, s]) => el('td', { class: 'mono', text: s.provenance && s.provenance[k] !== undefined ? String(s.provenance[k]) : '–' }))));
    rows.push(el('tr', {}, el('th', { text: 'results' }), sides.map(([, s]) => el('td', { class: 'mono', text: s.path }))));
    rows.push(el('tr', {}, el('th', { text: 'sweep spec' }), sides.map(([, s]) => el('td', { class: 'mono', text: (s.spec_path || '–') + (s.shard ? '  (shard ' + s.shard + ')' : '') }))));
    rows.push(el('tr', {}, el('th', { text: 'configurations' }), sides.map(([, s]) => el('td', {},
      String(s.configs), s.unfinished && s.unfinished.length ? el('span', { class: 'worse', text: '  + ' + s.unfinished.length + ' unfinished: ' + s.unfinished.join(', ') }) : null))));
    return el('table', {}, el('thead', {}, el('tr', {}, el('th', {}), sides.map(([n]) => el('th', { text: n })))), el('tbody', {}, rows));
  }

  // The gate's report (gate.json's shape, which belongs to `glint gate`): its top-level values are
  // listed, and every array of objects in it becomes a table.
  function gateView(gate) {
    const fromFile = R.gate_source && R.gate_source.from === 'gate.json';
    const box = el('div', { class: 'sub' }, el('h4', { text: fromFile ? 'Gate verdicts (gate.json)' : 'Gate verdicts (run by glint report)' }));
    const scalars = Object.entries(gate).filter(([, v]) => v === null || typeof v !== 'object');
    if (scalars.length) box.appendChild(el('p', {}, scalars.map(([k, v]) => el('span', { class: 'mono' }, k + ': ',
      /verdict|status|result/.test(k) ? verdictBadge(String(v)) : String(v), '   '))));
    const preferred = ['verdict', 'improved', 'config', 'kind', 'metric', 'base', 'head', 'ratio', 'interval', 'p_value', 'threshold', 'note'];
    const cell = (c, v) => {
      if (/verdict|status/.test(c) && typeof v === 'string') return el('td', {}, verdictBadge(v));
      if (Array.isArray(v) && v.every(isNum)) return el('td', { class: 'num', text: '[' + v.map(x => fmt(x, 3)).join(', ') + ']' });
      return el('td', { class: isNum(v) ? 'num' : 'mono', text: v === undefined || v === null ? '' : typeof v === 'object' ? JSON.stringify(v) : isNum(v) ? fmt(v) : String(v) });
    };
    const table = (rows, cols) => el('table', {}, el('thead', {}, el('tr', {}, cols.map(c => el('th', { class: /^(base|head|ratio|p_value|threshold)$/.test(c) ? 'num' : null, text: c })))),
      el('tbody', {}, rows.map(o => el('tr', {}, cols.map(c => cell(c, o[c]))))));
    for (const [key, value] of Object.entries(gate)) {
      if (!Array.isArray(value) || !value.length || typeof value[0] !== 'object') continue;
      const keys = [...new Set(value.flatMap(o => Object.keys(o)))];
      const cols = [...preferred.filter(k => keys.includes(k)), ...keys.filter(k => !preferred.includes(k) && !/samples$/.test(k))];
      // Checks that passed are folded away; regressions and unknowns stay in view.
      const passed = value.filter(o => o.verdict === 'pass'), rest = value.filter(o => o.verdict !== 'pass');
      box.appendChild(el('h4', { text: key + ' (' + rest.length + ' not passed, ' + passed.length + ' passed)' }));
      if (rest.length) box.appendChild(table(rest, cols));
      if (passed.length) box.appendChild(el('details', {}, el('summary', { text: passed.length + ' passed checks' }), table(passed, cols)));
    }
    return box;
  }

  function renderSummary() {
    const s = section('summary');
    const counts = {};
    for (const c of R.configs) counts[c.comparison.verdict] = (counts[c.comparison.verdict] || 0) + 1;
    const gateRegressed = new Set(gateComparisons().filter(g => g.verdict === 'regression').map(g => g.config));
    const card = el('div', { class: 'card' });
    const head = R.head.provenance || {};
    card.appendChild(el('p', {}, 'Head ', el('code', { text: shortCommit(head.commit) + (head.dirty ? ' (dirty)' : '') }),
      R.base ? [' against ' + (R.base_kind === 'baseline' ? 'baseline ' : 'base '), el('code', { text: shortCommit((R.base.provenance || {}).commit) })] : ' (no base given: nothing to compare against)',
      el('span', { class: 'muted', text: '  ·  report written ' + R.generated })));
    card.appendChild(el('div', { class: 'badges' }, ['regression', 'failed', 'base failed', 'changed', 'unknown', 'improvement', 'unchanged', 'new', 'removed', 'head only']
      .filter(v => counts[v]).map(v => el('span', {}, verdictBadge(counts[v] + ' ' + (v === 'head only' ? 'head only' : v + (counts[v] > 1 && v !== 'unchanged' && v !== 'unknown' && v !== 'new' && v !== 'removed' ? 's' : '')), true, v)))));
    // What was compared: timings only within one device class (the CPU, on a CPU device).
    const timingNote = R.gate && R.gate.timings && R.gate.timings.note;
    if (timingNote) card.appendChild(el('p', { class: 'note timings-not-compared', text: timingNote + '.' }));
    if (R.gate) {
      card.appendChild(el('p', {}, 'Gate: ', verdictBadge(String(R.gate.verdict || 'unknown'), true),
        gateRegressed.size ? ' regressions in ' + [...gateRegressed].join(', ') : ''));
      if (R.gate_source.from !== 'gate.json')
        card.appendChild(el('p', { class: 'note', text: 'Verdicts of the gate run by glint report with its default options (' + R.gate_source.note + '); write gate.json with glint gate --json to show that run\'s verdicts instead.' }));
      card.appendChild(gateView(R.gate));
    }
    if (R.base) {
      card.appendChild(el('div', { class: 'sub' }, el('h4', { text: 'Head vs base, per configuration' }),
        el('p', { class: 'note', text: 'Each verdict is the gate\'s: regression, changed or unknown when any of the configuration\'s comparisons is; improvement when one improved beyond its threshold and none is worse; else unchanged.' }),
        el('table', {}, el('thead', {}, el('tr', {}, ['configuration', 'verdict', 'frame ×', 'ΔFLIP', 'ΔrelMSE', 'reasons'].map((h, i) => el('th', { class: i >= 2 && i <= 4 ? 'num' : null, text: h })))),
          el('tbody', {}, R.configs.map(c => {
            const cmp = c.comparison, frame = timeCheck(c.id, 'frame');
            return el('tr', {}, el('td', {}, el('a', { href: '#cfg-' + c.id, class: 'mono', text: c.id })),
              el('td', {}, verdictBadge(cmp.verdict)),
              el('td', { class: 'num ' + changeClass(frame), text: frame && isNum(frame.ratio) ? fmt(frame.ratio, 3) : '–' }),
              el('td', { class: 'num', text: fmtSigned(metricDelta(c, 'flip')) }), el('td', { class: 'num', text: fmtSigned(metricDelta(c, 'relmse')) }),
              el('td', { text: (cmp.reasons || []).join('; ') }));
          })))));
    }
    card.appendChild(el('div', { class: 'sub' }, el('h4', { text: 'Provenance' }), provenanceTable()));
    s.appendChild(card);
  }
  // A gate comparison's colour: worse when it regressed, better when it improved.
  function changeClass(check) { return !check ? '' : check.verdict === 'regression' ? 'worse' : check.improved ? 'better' : ''; }
  function timeCheck(id, metric) { return gateComparisons().find(g => g.config === id && g.kind === 'time' && g.metric === metric); }
  function metricDelta(c, m) {
    const h = c.head && c.head.metrics, b = c.base && c.base.metrics;
    return h && b && isNum(h[m]) && isNum(b[m]) ? h[m] - b[m] : null;
  }

  // ---------- configurations: viewers with flip, synchronised zoom and pan ----------
  function makeViewGroup() {
    const group = { s: 1, x: 0, y: 0, imgs: [] };
    viewGroups.push(group);
    group.apply = () => {
      for (const img of group.imgs) img.style.transform = 'translate(' + (group.x * 100) + '%,' + (group.y * 100) + '%) scale(' + group.s + ')';
    };
    return group;
  }
  function attachZoom(viewport, img, group) {
    group.imgs.push(img);
    viewport.addEventListener('wheel', e => {
      e.preventDefault();
      const r = viewport.getBoundingClientRect();
      const u = (e.clientX - r.left) / r.width, v = (e.clientY - r.top) / r.height;
      const s = Math.min(64, Math.max(1, group.s * Math.exp(-e.deltaY * 0.0015)));
      const px = (u - group.x) / group.s, py = (v - group.y) / group.s;
      group.s = s; group.x = u - px * s; group.y = v - py * s;
      clampGroup(group); group.apply();
    }, { passive: false });
    let drag = null;
    viewport.addEventListener('pointerdown', e => {
      drag = { x: e.clientX, y: e.clientY, moved: false };
      viewport.setPointerCapture(e.pointerId);
      viewport.classList.add('dragging');
    });
    viewport.addEventListener('pointermove', e => {
      if (!drag) return;
      const r = viewport.getBoundingClientRect();
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      group.x += dx / r.width; group.y += dy / r.height;
      drag.x = e.clientX; drag.y = e.clientY;
      clampGroup(group); group.apply();
    });
    const end = () => { viewport.classList.remove('dragging'); viewport.dragMoved = drag && drag.moved; drag = null; };
    viewport.addEventListener('pointerup', end);
    viewport.addEventListener('pointercancel', end);
    viewport.addEventListener('dblclick', () => { group.s = 1; group.x = 0; group.y = 0; group.apply(); });
  }
  function clampGroup(g) {
    g.x = Math.min(0, Math.max(1 - g.s, g.x));
    g.y = Math.min(0, Math.max(1 - g.s, g.y));
  }
  function pane(label, path, group, extra) {
    const viewport = el('div', { class: 'viewport' });
    if (path) {
      const img = el('img', { src: url(path), alt: label, draggable: 'false' });
      viewport.appendChild(img);
      attachZoom(viewport, img, group);
    } else {
      viewport.appendChild(el('div', { class: 'missing', text: 'not available' }));
    }
    return el('div', { class: 'pane' }, el('div', { class: 'label' }, el('span', { text: label }), extra || null), viewport);
  }

  function flipPane(headPath, basePath, group) {
    const state = el('span', { class: 'flipstate', text: 'head' });
    const img = el('img', { src: url(headPath), alt: 'A/B flip', draggable: 'false', 'data-flip': 'head' });
    const viewport = el('div', { class: 'viewport', title: 'click or press F to flip head / base' }, img);
    attachZoom(viewport, img, group);
    const flip = { img, state, showing: 'head', head: url(headPath), base: url(basePath) };
    flip.toggle = () => {
      flip.showing = flip.showing === 'head' ? 'base' : 'head';
      img.src = flip.showing === 'head' ? flip.head : flip.base;
      img.setAttribute('data-flip', flip.showing);
      state.textContent = flip.showing;
    };
    viewport.addEventListener('click', () => { if (!viewport.dragMoved) flip.toggle(); });
    const button = el('button', { class: 'toggle', type: 'button', title: 'flip (F)', onclick: () => flip.toggle() }, 'flip');
    flipPanes.push(flip);
    const p = el('div', { class: 'pane flip' }, el('div', { class: 'label' }, el('span', {}, 'A/B: ', state), button), viewport);
    p.flip = flip;
    return p;
  }

  function metricsTable(c) {
    const h = c.head, b = c.base;
    const rows = [];
    const row = (name, hv, bv, lowerBetter, digits, spreadText) => {
      const d = isNum(hv) && isNum(bv) ? hv - bv : null;
      let cls = '';
      if (isNum(d) && d !== 0 && lowerBetter !== null) cls = (d > 0) === lowerBetter ? 'worse' : 'better';
      rows.push(el('tr', {}, el('td', { text: name }),
        el('td', { class: 'num', text: spreadText ? spreadText[0] : fmt(hv, digits) }),
        b !== undefined ? el('td', { class: 'num', text: spreadText ? spreadText[1] : fmt(bv, digits) }) : null,
        b !== undefined ? el('td', { class: 'num ' + cls, text: fmtSigned(d, digits) }) : null,
        b !== undefined ? el('td', { class: 'num', text: isNum(hv) && isNum(bv) && bv !== 0 ? '×' + fmt(hv / bv, 3) : '' }) : null));
    };
    const hs = h || {}, bs = b || {};
    row('frame ms (median, min–max)', hs.frame_ms && hs.frame_ms.median, bs.frame_ms && bs.frame_ms.median, true, 3,
      [msSpread(hs.frame_ms), msSpread(bs.frame_ms)]);
    const passNames = [...new Set([...(hs.passes || []), ...(bs.passes || [])].map(p => p.name))];
    for (const name of passNames) {
      const hp = (hs.passes || []).find(p => p.name === name), bp = (bs.passes || []).find(p => p.name === name);
      row('  pass ' + name + ' ms', hp && hp.ms.median, bp && bp.ms.median, true, 3, [msSpread(hp && hp.ms), msSpread(bp && bp.ms)]);
    }
    const metricNames = [['flip', true], ['flip_hdr', true], ['relmse', true], ['psnr', false], ['ssim', false], ['welch_reject', true], ['nan', true], ['inf', true], ['negative', true]];
    const withinFloor = m => (hs.within_noise_floor || []).includes(m);
    for (const [m, lower] of metricNames) {
      const hv = hs.metrics ? hs.metrics[m] : undefined, bv = bs.metrics ? bs.metrics[m] : undefined;
      if (hv === undefined && bv === undefined) continue;
      row(withinFloor(m) ? m + ' (within the reference\'s noise floor)' : m, hv, bv, lower,
        m === 'nan' || m === 'inf' || m === 'negative' ? 0 : undefined);
    }
    // What the reference's own noise alone scores: a score at or below it says nothing.
    for (const m of ['flip', 'flip_hdr', 'relmse']) {
      const hf = hs.noise_floor ? hs.noise_floor[m] : undefined, bf = bs.noise_floor ? bs.noise_floor[m] : undefined;
      if (isNum(hf) || isNum(bf)) row('  reference noise floor ' + m, hf, bf, true);
    }
    const info = hs.reference_info || bs.reference_info;
    if (info) rows.push(el('tr', {}, el('td', { text: 'reference' }), el('td', { colspan: 4, class: 'mono', text:
      info.spp + ' spp, seed ' + info.seed + ', ' + (info.source === 'cache' ? 'rendered on demand: ' : 'committed: ') + info.file })));
    // Low-noise counts ({pass: {counter: [per repetition]}}): medians.
    const countMedian = (counts, pass, name) => {
      const v = counts && counts[pass] && counts[pass][name];
      const a = Array.isArray(v) ? v.filter(isNum).sort((x, y) => x - y) : isNum(v) ? [v] : [];
      return a.length ? (a.length % 2 ? a[(a.length - 1) / 2] : 0.5 * (a[a.length / 2 - 1] + a[a.length / 2])) : undefined;
    };
    for (const pass of [...new Set([...Object.keys(hs.counts || {}), ...Object.keys(bs.counts || {})])]) {
      const counters = [...new Set([...Object.keys((hs.counts || {})[pass] || {}), ...Object.keys((bs.counts || {})[pass] || {})])];
      for (const name of counters) row('count ' + pass + ' ' + name, countMedian(hs.counts, pass, name), countMedian(bs.counts, pass, name), true, 0);
    }
    if (!hs.metrics && !bs.metrics) rows.push(el('tr', {}, el('td', { colspan: 5, class: 'note', text: 'unscored (no reference for this configuration)' })));
    if (c.head_vs_base && isNum(c.head_vs_base.flip)) {
      rows.push(el('tr', {}, el('td', { text: 'head vs base image' }), el('td', { colspan: 4, class: 'mono', text:
        c.head_vs_base.identical ? 'bit-identical' : 'FLIP ' + fmt(c.head_vs_base.flip) + ', relMSE ' + fmt(c.head_vs_base.relmse) + (isNum(c.head_vs_base.psnr) ? ', PSNR ' + fmt(c.head_vs_base.psnr, 2) + ' dB' : '') })));
    }
    return el('table', {}, el('thead', {}, el('tr', {}, el('th', { text: 'metric' }), el('th', { class: 'num', text: 'head' }),
      b !== undefined ? [el('th', { class: 'num', text: 'base' }), el('th', { class: 'num', text: 'Δ head−base' }), el('th', { class: 'num', text: 'ratio' })] : null)),
    el('tbody', {}, rows));
  }

  // The gate's comparisons (gate.json from `glint gate`, or the gate run by glint report).
  function gateComparisons() {
    return R.gate && Array.isArray(R.gate.comparisons) ? R.gate.comparisons : [];
  }
  function gateFor(id) {
    const rows = gateComparisons().filter(g => g.config === id);
    if (!rows.length) return null;
    return el('p', {}, el('span', { class: 'muted', text: 'gate: ' }), rows.map(g => el('span', {}, verdictBadge(g.verdict),
      ' ' + [g.kind, g.metric].filter(Boolean).join(':') + (isNum(g.ratio) ? ' ×' + fmt(g.ratio, 3) : '') + '   ')));
  }

  function renderConfigs() {
    const s = section('configs');
    if (!R.configs.length) { s.appendChild(el('p', { class: 'note', text: 'No finished configuration in the results folder.' })); return; }
    for (const c of R.configs) {
      const group = makeViewGroup();
      const heat = makeViewGroup();
      const img = c.images || {};
      const h = c.head || {}, b = c.base || {};
      const hi = h.images || {}, bi = b.images || {};
      const overrides = c.overrides && Object.keys(c.overrides).length ? Object.entries(c.overrides).map(([k, v]) => k + '=' + v).join(' ') : 'defaults';
      const card = el('article', { class: 'card config', id: 'cfg-' + c.id, onmouseenter: () => { activeCard = card; } },
        el('div', { class: 'cfg-head' }, el('h3', { class: 'mono', text: c.id }), verdictBadge(c.comparison.verdict),
          el('span', { class: 'meta', text: [c.scene || 'test frame', c.mode, c.width ? c.width + '×' + c.height : '', 'frames ' + c.frames, overrides, c.exact ? 'exact' : ''].filter(Boolean).join(' · ') })),
        (c.comparison.reasons || []).length ? el('p', { class: c.comparison.verdict === 'improvement' ? 'better' : 'worse', text: c.comparison.reasons.join('; ') }) : null,
        gateFor(c.id));
      card.flips = [];
      const viewers = el('div', { class: 'viewers' });
      viewers.appendChild(pane('reference', img.reference, group));
      viewers.appendChild(pane('head', hi.preview, group));
      if (c.base) viewers.appendChild(pane('base', bi.preview, group));
      if (hi.preview && bi.preview) {
        const fp = flipPane(hi.preview, bi.preview, group);
        card.flips.push(fp.flip);
        viewers.appendChild(fp);
      }
      card.appendChild(viewers);
      const maps = [['FLIP head vs reference', hi.flip], ['FLIP base vs reference', bi.flip], ['relMSE head vs reference', img.relmse_head],
        ['FLIP head vs base', img.flip_head_vs_base], ['relMSE head vs base', img.relmse_head_vs_base]].filter(([, p]) => p);
      if (maps.length) {
        card.appendChild(el('div', { class: 'sub' }, el('h4', { text: 'Heat maps (FLIP: magma 0–1; relMSE: log scale, 1e-4 black to ≥1 top)' }),
          el('div', { class: 'viewers' }, maps.map(([label, p]) => pane(label, p, heat)))));
      }
      const links = [];
      if (h.trace) links.push(el('a', { href: url(h.trace), text: 'head trace.json' }));
      if (b.trace) links.push(el('a', { href: url(b.trace), text: 'base trace.json' }));
      card.appendChild(el('div', { class: 'sub' }, el('h4', { text: 'Metrics' }), metricsTable(c),
        links.length ? el('p', { class: 'muted' }, 'Perfetto traces (open in ui.perfetto.dev): ', links.map((a, i) => [i ? ' · ' : '', a])) : null));
      s.appendChild(card);
    }
  }

  // ---------- passes ----------
  // Draws each stack's frame-time spread (min–max of the repetitions' medians, tick at the median).
  const spreadPlugin = {
    id: 'glintSpread',
    afterDatasetsDraw(chart) {
      const spreads = chart.config.options.plugins.glintSpread;
      if (!spreads) return;
      const ctx = chart.ctx, y = chart.scales.y;
      ctx.save();
      ctx.strokeStyle = '#1d2330'; ctx.lineWidth = 1.5;
      for (const sp of spreads) {
        const meta = chart.getDatasetMeta(sp.dataset);
        if (!meta || meta.hidden) continue;
        sp.values.forEach((v, i) => {
          const bar = meta.data[i];
          if (!v || !bar) return;
          const x = bar.x, top = y.getPixelForValue(v.max), bottom = y.getPixelForValue(v.min), mid = y.getPixelForValue(v.median);
          ctx.beginPath();
          ctx.moveTo(x, top); ctx.lineTo(x, bottom);
          ctx.moveTo(x - 5, top); ctx.lineTo(x + 5, top);
          ctx.moveTo(x - 5, bottom); ctx.lineTo(x + 5, bottom);
          ctx.moveTo(x - 8, mid); ctx.lineTo(x + 8, mid);
          ctx.stroke();
        });
      }
      ctx.restore();
    }
  };

  function renderPasses() {
    const s = section('passes');
    const configs = R.configs.filter(c => (c.head && c.head.passes.length) || (c.base && c.base.passes.length));
    if (!configs.length) { s.appendChild(el('p', { class: 'note', text: 'No pass timings in the results.' })); return; }
    const card = el('div', { class: 'card' });
    card.appendChild(el('p', { class: 'muted', text: 'Stacked median GPU time of each pass (median over repetitions of each repetition\'s median frame)' +
      (R.base ? ', head (solid) beside base (light)' : '') + '; the whisker is the frame time: min–max over repetitions, tick at the median.' }));
    const allNames = [...new Set(configs.flatMap(c => [...((c.head || {}).passes || []), ...((c.base || {}).passes || [])].map(p => p.name)))];
    // Sub-scopes ("pass/stage") lie inside their pass: stacking them too would count them twice.
    const names = allNames.filter(n => !n.includes('/'));
    const datasets = [];
    const sides = R.base ? ['head', 'base'] : ['head'];
    for (const side of sides) {
      names.forEach((name, i) => {
        datasets.push({
          label: name + (R.base ? ' (' + side + ')' : ''), stack: side,
          backgroundColor: color(i, side === 'head' ? 0.9 : 0.4), borderColor: color(i), borderWidth: side === 'base' ? 1 : 0,
          data: configs.map(c => { const p = ((c[side] || {}).passes || []).find(q => q.name === name); return p ? p.ms.median : null; }),
          spreads: configs.map(c => { const p = ((c[side] || {}).passes || []).find(q => q.name === name); return p ? p.ms : null; })
        });
      });
    }
    const spreads = sides.map(side => ({ dataset: datasets.findIndex(d => d.stack === side), values: configs.map(c => c[side] ? c[side].frame_ms : null) }));
    const box = el('div', { class: 'chart-box' });
    card.appendChild(box);
    makeChart(box, {
      type: 'bar', title: 'GPU time per pass',
      data: { labels: configs.map(c => c.id), datasets },
      plugins: [spreadPlugin],
      options: {
        scales: { x: { stacked: true, ticks: { autoSkip: false, maxRotation: 60, minRotation: 0 } }, y: { stacked: true, beginAtZero: true, title: { display: true, text: 'ms' } } },
        plugins: {
          glintSpread: spreads,
          tooltip: { callbacks: { label: ctx => { const sp = ctx.dataset.spreads[ctx.dataIndex]; return ctx.dataset.label + ': ' + msSpread(sp) + ' ms'; } } }
        }
      }
    });
    // Table with every number and the traces.
    const rows = configs.map(c => el('tr', {}, el('td', {}, el('a', { href: '#cfg-' + c.id, class: 'mono', text: c.id })),
      allNames.map(n => {
        const hp = ((c.head || {}).passes || []).find(p => p.name === n), bp = ((c.base || {}).passes || []).find(p => p.name === n);
        const ratio = hp && bp && bp.ms.median > 0 ? hp.ms.median / bp.ms.median : null;
        return el('td', { class: 'num ' + changeClass(timeCheck(c.id, n)) }, hp ? msSpread(hp.ms) : '–', R.base ? el('div', { class: 'muted', text: 'base ' + (bp ? ms(bp.ms) : '–') + (isNum(ratio) ? ' · ×' + fmt(ratio, 3) : '') }) : null);
      }),
      el('td', { class: 'num' }, msSpread((c.head || {}).frame_ms)),
      el('td', {}, [c.head && c.head.trace ? el('a', { href: url(c.head.trace), text: 'head' }) : null, c.base && c.base.trace ? [' ', el('a', { href: url(c.base.trace), text: 'base' })] : null])));
    card.appendChild(el('div', { class: 'sub' }, el('h4', { text: 'Per pass, head median ms (min–max over repetitions)' }),
      el('table', {}, el('thead', {}, el('tr', {}, el('th', { text: 'configuration' }), allNames.map(n => el('th', { class: 'num', text: n })), el('th', { class: 'num', text: 'frame' }), el('th', { text: 'Perfetto trace' }))),
        el('tbody', {}, rows))));
    s.appendChild(card);
  }

  // ---------- quality vs cost ----------
  function renderQuality() {
    const s = section('quality');
    const card = el('div', { class: 'card' });
    card.appendChild(el('p', { class: 'muted', text: 'Error against the reference over median frame time, head results. Path-tracer configurations of one scene and resolution are joined into its reference curve (more samples: more time, less error); the dashed staircase is the Pareto frontier of each scene and resolution, the lowest error reached within each frame time; its points are ringed (computed by glint report: no other configuration is at least as fast and as good).' }));
    const grid = el('div', { class: 'charts-grid' });
    card.appendChild(grid);
    let any = false;
    for (const q of R.quality) {
      const box = el('div', { class: 'chart-box' });
      grid.appendChild(el('div', {}, el('h4', { text: q.metric === 'flip' ? 'FLIP vs frame time' : 'relMSE vs frame time' }), box));
      if (!q.points.length) { box.appendChild(el('p', { class: 'note', text: 'No scored configuration.' })); continue; }
      any = true;
      const groups = {};
      for (const p of q.points) (groups[(p.scene || 'test frame') + ' ' + p.resolution] = groups[(p.scene || 'test frame') + ' ' + p.resolution] || []).push(p);
      const datasets = [];
      let gi = 0;
      for (const [g, pts] of Object.entries(groups)) {
        const pt = pts.filter(p => p.mode === 'pathtrace').sort((a, b) => a.cost - b.cost);
        const other = pts.filter(p => p.mode !== 'pathtrace');
        if (pt.length) datasets.push({ label: 'path tracer · ' + g, data: pt.map(p => ({ x: p.cost, y: p.error, id: p.id })), showLine: true,
          borderColor: color(gi), backgroundColor: color(gi), pointStyle: 'rectRot', pointRadius: 5, borderWidth: 2 });
        if (other.length) datasets.push({ label: 'hybrid · ' + g, data: other.map(p => ({ x: p.cost, y: p.error, id: p.id })), showLine: false,
          borderColor: color(gi + 1), backgroundColor: color(gi + 1, 0.8), pointRadius: 6 });
        const front = pts.filter(p => p.frontier).sort((a, b) => a.cost - b.cost);
        if (front.length) datasets.push({ label: 'Pareto frontier · ' + g, data: front.map(p => ({ x: p.cost, y: p.error, id: p.id })), showLine: true,
          stepped: 'after', borderDash: [6, 4], borderColor: '#1d2330', backgroundColor: 'rgba(0,0,0,0)', pointRadius: 9, pointStyle: 'circle', borderWidth: 1.5 });
        gi += 2;
      }
      const costs = q.points.map(p => p.cost).filter(v => v > 0), errors = q.points.map(p => p.error).filter(v => v > 0);
      const logX = costs.length > 1 && Math.max(...costs) / Math.min(...costs) > 20;
      const logY = q.metric === 'relmse' && errors.length > 1 && Math.max(...errors) / Math.min(...errors) > 20;
      makeChart(box, {
        type: 'scatter', title: q.metric + ' vs cost', data: { datasets },
        options: {
          scales: { x: { type: logX ? 'logarithmic' : 'linear', title: { display: true, text: 'median frame time (ms)' } },
            y: { type: logY ? 'logarithmic' : 'linear', beginAtZero: !logY, title: { display: true, text: q.metric === 'flip' ? 'FLIP (lower is better)' : 'relMSE (lower is better)' } } },
          plugins: { tooltip: { callbacks: { label: ctx => ctx.raw.id + ': ' + fmt(ctx.raw.x, 3) + ' ms, ' + fmt(ctx.raw.y) } } }
        }
      });
    }
    if (!any) card.appendChild(el('p', { class: 'note', text: 'No configuration was scored against a reference, so there is no quality axis.' }));
    s.appendChild(card);
  }

  // ---------- history ----------
  function renderHistory() {
    const s = section('history');
    const h = R.history || { available: false, message: 'no history' };
    const card = el('div', { class: 'card' });
    card.appendChild(el('p', { class: h.available ? 'muted' : 'note', text: h.available ? h.message + '. Red points: worse than the median of the five before by more than 10%.' : 'History not shown: ' + h.message + '.' }));
    if (h.available) {
      const commits = h.commits || [];
      const labels = commits.map(c => shortCommit(c.commit));
      const rank = m => m === 'frame ms' ? 0 : m === 'flip' ? 1 : m === 'relmse' ? 2 : m.startsWith('pass ') ? 3 : m.startsWith('count ') ? 5 : 4;
      const metrics = [...new Set(h.series.map(x => x.metric))].sort((a, b) => rank(a) - rank(b) || a.localeCompare(b));
      const grid = el('div', { class: 'charts-grid' });
      for (const m of metrics) {
        const series = h.series.filter(x => x.metric === m);
        const box = el('div', { class: 'chart-box small' });
        grid.appendChild(el('div', {}, el('h4', { text: m }), box));
        makeChart(box, {
          type: 'line', title: 'history ' + m,
          data: {
            labels, datasets: series.map((x, i) => {
              const values = labels.map(() => null);
              const flags = labels.map(() => false);
              for (const p of x.points) { values[p.order] = p.value; flags[p.order] = p.regression; }
              return { label: x.config, data: values, spanGaps: true, borderColor: color(i), backgroundColor: color(i),
                pointRadius: flags.map(f => f ? 6 : 3), pointBackgroundColor: flags.map(f => f ? '#c62828' : color(i)),
                pointBorderColor: flags.map(f => f ? '#c62828' : color(i)) };
            })
          },
          options: { scales: { y: { title: { display: true, text: m } } }, plugins: { legend: { display: series.length <= 12 } } }
        });
      }
      card.appendChild(grid);
    }
    s.appendChild(card);
  }

  // ---------- keyboard ----------
  document.addEventListener('keydown', e => {
    if (e.key !== 'f' && e.key !== 'F') return;
    if (e.target && /INPUT|TEXTAREA|SELECT/.test(e.target.tagName)) return;
    const targets = activeCard && activeCard.flips && activeCard.flips.length ? activeCard.flips : flipPanes;
    for (const f of targets) f.toggle();
  });

  // ---------- self-test ----------
  function waitForImages() {
    return Promise.all([...document.images].map(img => img.complete ? null :
      new Promise(resolve => { img.addEventListener('load', resolve); img.addEventListener('error', resolve); })));
  }
  function blankCanvas(canvas) {
    const ctx = canvas.getContext('2d');
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    let painted = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) painted++;
    return painted;
  }
  async function selfTest() {
    const checks = [];
    const check = (name, ok, detail) => checks.push({ name, ok: !!ok, detail: detail === undefined ? '' : detail });
    await waitForImages();
    check('report data loaded', R && Array.isArray(R.configs) && R.configs.length > 0, R ? R.configs.length + ' configurations' : 'window.GLINT_REPORT missing');
    const imgs = [...document.images];
    const broken = imgs.filter(img => !(img.complete && img.naturalWidth > 0)).map(img => img.getAttribute('src'));
    check('every image loads', imgs.length > 0 && broken.length === 0, broken.length ? 'broken: ' + broken.join(', ') : imgs.length + ' images');
    if (flipPanes.length) {
      const f = flipPanes[0];
      const before = f.img.getAttribute('src');
      f.img.parentElement.click();
      const afterClick = f.img.getAttribute('src');
      document.dispatchEvent(new KeyboardEvent('keydown', { key: 'f', bubbles: true }));
      const afterKey = f.img.getAttribute('src');
      await new Promise(resolve => {
        if (f.img.complete) return resolve();
        f.img.addEventListener('load', resolve, { once: true });
        f.img.addEventListener('error', resolve, { once: true });
      });
      check('flip toggle swaps the image', before !== afterClick && afterKey === before && f.img.naturalWidth > 0,
        before + ' -> ' + afterClick + ' -> ' + afterKey);
    } else {
      check('flip toggle swaps the image', !(R && R.base), R && R.base ? 'no flip viewer although a base was given' : 'no base: no flip viewer');
    }
    const synced = viewGroups.find(g => g.imgs.length >= 2);
    if (synced) {
      const viewport = synced.imgs[0].parentElement;
      const r = viewport.getBoundingClientRect();
      viewport.dispatchEvent(new WheelEvent('wheel', { deltaY: -400, clientX: r.left + r.width / 3, clientY: r.top + r.height / 3, bubbles: true, cancelable: true }));
      const zoomed = synced.imgs.map(img => img.style.transform);
      viewport.dispatchEvent(new MouseEvent('dblclick', { bubbles: true }));
      const reset = synced.imgs.map(img => img.style.transform);
      check('zoom is synchronised across a configuration\'s viewers', synced.s === 1 && zoomed.every(t => t === zoomed[0]) && /scale\((?!1\))/.test(zoomed[0]) &&
        reset.every(t => /scale\(1\)/.test(t)), zoomed[0] + ' on ' + zoomed.length + ' viewers, then ' + reset[0]);
    } else {
      check('zoom is synchronised across a configuration\'s viewers', false, 'no configuration with two viewers');
    }
    const canvases = [...document.querySelectorAll('canvas.chart')];
    check('chart library loaded', typeof Chart === 'function', typeof Chart);
    check('charts exist', canvases.length > 0, canvases.length + ' charts');
    for (const canvas of canvases) {
      const chart = typeof Chart === 'undefined' ? null : Chart.getChart(canvas);
      const points = chart ? chart.data.datasets.reduce((n, d) => n + d.data.filter(v => v !== null && v !== undefined).length, 0) : 0;
      const drawn = chart ? chart.data.datasets.some((d, i) => chart.getDatasetMeta(i).data.length > 0) : false;
      const painted = blankCanvas(canvas);
      check('chart renders: ' + canvas.getAttribute('aria-label'), chart && points > 0 && drawn && painted > 1000, points + ' points, ' + painted + ' painted pixels');
    }
    const errors = (window.GLINT_ERRORS || []).slice();
    check('no errors on the page', errors.length === 0, errors.join(' | '));
    const ok = checks.every(c => c.ok);
    const pre = el('pre', { id: 'glint-selftest', 'data-ok': String(ok) }, JSON.stringify({ ok, checks, errors }, null, 1));
    document.body.appendChild(pre);
    document.title = (ok ? 'SELFTEST PASS ' : 'SELFTEST FAIL ') + document.title;
  }

  // ---------- main ----------
  if (!R) {
    document.querySelector('main').prepend(el('p', { class: 'worse', text: 'data.js did not load: the report is incomplete.' }));
  } else {
    document.title = 'glint report · ' + shortCommit((R.head.provenance || {}).commit) + (R.base ? ' vs ' + shortCommit((R.base.provenance || {}).commit) : '');
    // One failing section must not take the others (or the self-test) with it.
    for (const render of [renderSummary, renderConfigs, renderPasses, renderQuality, renderHistory]) {
      try { render(); } catch (e) {
        (window.GLINT_ERRORS = window.GLINT_ERRORS || []).push(render.name + ': ' + e);
        document.querySelector('main').prepend(el('p', { class: 'worse', text: 'Part of the report failed to render (' + render.name + '): ' + e }));
      }
    }
  }
  if (new URLSearchParams(location.search).has('selftest')) selfTest();
})();
