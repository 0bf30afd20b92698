// The report page (docs/report.md): reads the data that `sylva report` embedded in #sylva-data and draws
// every section into #report. Plain ES2017 with no library but three.js (inlined beside this script by the
// report, for the 3D view); charts are SVG drawn here. Directions follow docs/conventions: zenith from +z,
// azimuth clockwise from north, degrees; vza > 0 on the sun's side of the principal plane.
'use strict';

(function () {
  const SVG_NS = 'http://www.w3.org/2000/svg';
  // What a test reads back (tests/report/browser_test.py): set when the page is drawn.
  const status = {ready: false, errors: [], charts: 0, sections: [], scene: 'none'};
  window.sylva_report = status;

  // ---------------------------------------------------------------- small helpers

  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null || v === false) continue;
      if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v === true ? '' : v);
    }
    for (const c of children.flat()) if (c !== null && c !== undefined) e.append(c instanceof Node ? c : String(c));
    return e;
  }

  function svg(tag, attrs, ...children) {
    const e = document.createElementNS(SVG_NS, tag);
    for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined && v !== null) e.setAttribute(k, v);
    for (const c of children.flat()) if (c !== null && c !== undefined) e.append(c instanceof Node ? c : String(c));
    return e;
  }

  // A number for people: four significant digits, exponent notation when very large or small.
  function num(x, digits) {
    if (x === null || x === undefined || typeof x !== 'number' || !isFinite(x)) return '\u2013';
    if (x === 0) return '0';
    const a = Math.abs(x);
    if (a >= 1e6 || a < 1e-3) return x.toExponential(2);
    return String(Number(x.toPrecision(digits || 4)));
  }

  function seconds(s) {
    if (typeof s !== 'number') return '\u2013';
    if (s >= 120) return (s / 60).toFixed(1) + ' min';
    return (s >= 10 ? s.toFixed(1) : s.toFixed(3)) + ' s';
  }

  function bytes(n) {
    if (typeof n !== 'number') return '\u2013';
    const units = ['B', 'kB', 'MB', 'GB'];
    let i = 0;
    while (n >= 1000 && i < units.length - 1) { n /= 1000; ++i; }
    return (i === 0 ? n : n.toFixed(1)) + ' ' + units[i];
  }

  // A table of the data as objects by column name.
  function records(table) {
    return table.rows.map((row) => {
      const r = {};
      table.columns.forEach((c, i) => { r[c] = row[i]; });
      return r;
    });
  }

  function unique(values) { return Array.from(new Set(values)); }

  function html_table(head, rows, cls) {
    return el('table', {class: cls || 'data'},
      el('thead', {}, el('tr', {}, head.map((h) => el('th', {}, h)))),
      el('tbody', {}, rows.map((r) => el('tr', {}, r.map((c) => el('td', {}, c))))));
  }

  function key_values(pairs) {
    return el('table', {class: 'kv'}, el('tbody', {},
      pairs.filter((p) => p[1] !== undefined && p[1] !== null && p[1] !== '')
        .map(([k, v]) => el('tr', {}, el('th', {}, k), el('td', {}, v)))));
  }

  function data_table(table) {
    const rows = table.rows.map((r) => r.map((c) => (typeof c === 'number' ? num(c, 6) : (c === null ? '\u2013' : c))));
    return el('details', {class: 'table'}, el('summary', {}, table.file + ': ' + table.rows.length + ' rows'),
      html_table(table.columns, rows));
  }

  // ---------------------------------------------------------------- colours

  const PALETTE = ['#1f77b4', '#e6862a', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f',
    '#bcbd22'];
  const BAND_COLOURS = {red: '#d62728', green: '#2ca02c', blue: '#1f77b4', nir: '#8c3fb0', swir: '#8c564b'};

  function band_colour(name, index) {
    return BAND_COLOURS[String(name).toLowerCase()] || PALETTE[(index + 4) % PALETTE.length];
  }

  // One colour per band, none shared: a band's own colour when it has one (red, nir, ...), then the palette's
  // colours that are unlike those taken (grey is kept for line-style keys); past the palette, hues evenly
  // around the wheel for every band, in order.
  function band_colours(bands) {
    const rgb = (h) => [1, 3, 5].map((i) => parseInt(h.substr(i, 2), 16));
    const near = (a, b) => Math.hypot(...rgb(a).map((v, k) => v - rgb(b)[k])) < 70;
    const out = {}, taken = [];
    for (const b of bands) {
      const c = BAND_COLOURS[String(b).toLowerCase()];
      if (c && !taken.some((t) => near(t, c))) { out[b] = c; taken.push(c); }
    }
    const free = PALETTE.filter((c) => c !== '#7f7f7f' && !taken.some((t) => near(t, c)));
    const rest = bands.filter((b) => !out[b]);
    if (rest.length > free.length)
      return Object.fromEntries(bands.map((b, i) => [b, `hsl(${Math.round(360 * i / bands.length)}, 70%, ${i % 2 ? 32 : 46}%)`]));
    rest.forEach((b, i) => { out[b] = free[i]; });
    return out;
  }

  function component_colour(name, index) {
    const n = String(name).toLowerCase();
    if (/soil|ground/.test(n)) return '#9c7a54';
    if (/grass/.test(n)) return '#a8c94a';
    if (/leaf|leaves|needle/.test(n)) return '#2f8f3a';
    if (/bark|wood|stem|branch|trunk/.test(n)) return '#5a3b28';
    return PALETTE[index % PALETTE.length];
  }

  // matplotlib's viridis at 11 points, interpolated: dark blue (low) to yellow (high), readable in grey.
  const VIRIDIS = ['#440154', '#482475', '#414487', '#355f8d', '#2a788e', '#21918c', '#22a884', '#44bf70', '#7ad151',
    '#bddf26', '#fde725'].map((h) => [1, 3, 5].map((i) => parseInt(h.substr(i, 2), 16) / 255));

  function viridis(t) {
    if (!(t >= 0)) t = 0;
    if (t > 1) t = 1;
    const x = t * (VIRIDIS.length - 1), i = Math.min(Math.floor(x), VIRIDIS.length - 2), f = x - i;
    return [0, 1, 2].map((k) => VIRIDIS[i][k] * (1 - f) + VIRIDIS[i + 1][k] * f);
  }

  function css_rgb(c) { return 'rgb(' + c.map((v) => Math.round(v * 255)).join(',') + ')'; }

  // ---------------------------------------------------------------- tooltips

  const tip = el('div', {class: 'tip', role: 'tooltip'});
  function show_tip(event, text) {
    tip.textContent = text;
    tip.style.display = 'block';
    const x = event.clientX + 14, y = event.clientY + 14;
    tip.style.left = Math.min(x, window.innerWidth - tip.offsetWidth - 8) + 'px';
    tip.style.top = Math.min(y, window.innerHeight - tip.offsetHeight - 8) + 'px';
  }
  function hide_tip() { tip.style.display = 'none'; }

  // An SVG mark with a hover value: a native <title> and the page's own tooltip.
  function with_tip(node, text) {
    node.append(svg('title', {}, text));
    node.addEventListener('mousemove', (e) => show_tip(e, text));
    node.addEventListener('mouseleave', hide_tip);
    node.classList.add('hover');
    return node;
  }

  // ---------------------------------------------------------------- axes and charts

  function nice_step(range, count) {
    const raw = range / Math.max(count, 1), p = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
  }

  function ticks(lo, hi, count) {
    const step = nice_step(hi - lo, count), out = [];
    for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }

  function extent(values, pad) {
    let lo = Math.min(...values), hi = Math.max(...values);
    if (!isFinite(lo) || !isFinite(hi)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) { lo -= 0.5 * (Math.abs(lo) || 1); hi += 0.5 * (Math.abs(hi) || 1); }
    const p = (hi - lo) * (pad || 0);
    return [lo - p, hi + p];
  }

  function legend(series) {
    return el('div', {class: 'legend'}, series.map((s) => el('span', {class: 'key'},
      el('span', {class: 'swatch' + (s.dash ? ' dashed' : '') + (s.line === false ? ' dot' : ''),
        style: 'border-color:' + s.colour + ';background:' + (s.line === false ? s.colour : 'transparent')}),
      s.label)));
  }

  // A title in lines of at most `width` characters, broken between words (a word longer stays whole).
  function wrap(text, width) {
    const lines = [''];
    for (const word of String(text).split(' ')) {
      const last = lines[lines.length - 1];
      if (last && last.length + 1 + word.length > width) lines.push(word);
      else lines[lines.length - 1] = last ? last + ' ' + word : word;
    }
    return lines;
  }

  // A chart of series of points {x, y, e (1 standard error in y, optional), tip}. spec: title, x_label,
  // y_label, series [{label, colour, dash, line (false: points only)}], marker {x, label}, zero (a y = 0
  // line), diagonal (y = x), width, height; x_ticks [{x, label}] in place of numbered ticks (a categorical
  // axis: long labels are slanted, and cut at 28 characters); legend [{label, colour, dash, line}] in place
  // of the series' own.
  function line_chart(spec) {
    const slant = spec.x_ticks && spec.x_ticks.some((t) => t.label.length * 6.5 > 560 / spec.x_ticks.length);
    const longest = spec.x_ticks ? Math.min(28, Math.max(...spec.x_ticks.map((t) => t.label.length))) : 0;
    const W = spec.width || 660, title = wrap(spec.title, Math.floor((W - 70) / 7.4));
    const m = {l: 66, r: 18, t: 30 + 16 * (title.length - 1), b: slant ? 40 + Math.round(longest * 4.6) : 48};
    const H = (spec.height || 360) + m.b - 48 + m.t - 30;
    const pts = spec.series.flatMap((s) => s.points);
    const xs = pts.map((p) => p.x), ys = pts.flatMap((p) => [p.y - (p.e || 0), p.y + (p.e || 0)]);
    if (spec.zero) ys.push(0);
    if (spec.marker) xs.push(spec.marker.x);
    let [x0, x1] = extent(xs, 0.03), [y0, y1] = extent(ys, 0.06);
    if (spec.x_ticks) [x0, x1] = [Math.min(...spec.x_ticks.map((t) => t.x)) - 0.5, Math.max(...spec.x_ticks.map((t) => t.x)) + 0.5];
    if (spec.diagonal) { x0 = y0 = Math.min(x0, y0); x1 = y1 = Math.max(x1, y1); }
    const X = (x) => m.l + (x - x0) / (x1 - x0) * (W - m.l - m.r), Y = (y) => H - m.b - (y - y0) / (y1 - y0) * (H - m.t - m.b);
    const g = svg('svg', {viewBox: `0 0 ${W} ${H}`, class: 'chart', role: 'img', 'aria-label': spec.title});
    title.forEach((line, i) => g.append(svg('text', {x: m.l, y: 18 + 16 * i, class: 'title'}, line)));
    for (const t of ticks(y0, y1, 6)) {
      g.append(svg('line', {x1: m.l, x2: W - m.r, y1: Y(t), y2: Y(t), class: 'grid'}));
      g.append(svg('text', {x: m.l - 6, y: Y(t) + 4, class: 'tick', 'text-anchor': 'end'}, num(t)));
    }
    for (const t of spec.x_ticks || ticks(x0, x1, 8).map((v) => ({x: v, label: num(v)}))) {
      const label = t.label.length > 28 ? t.label.slice(0, 27) + '\u2026' : t.label, y = H - m.b + 16;
      g.append(svg('line', {x1: X(t.x), x2: X(t.x), y1: m.t, y2: H - m.b, class: 'grid'}));
      g.append(svg('text', {x: X(t.x), y: y, class: 'tick', 'text-anchor': slant ? 'end' : 'middle',
        transform: slant ? `rotate(-35 ${X(t.x)} ${y})` : null}, label, label !== t.label ? svg('title', {}, t.label) : null));
    }
    g.append(svg('rect', {x: m.l, y: m.t, width: W - m.l - m.r, height: H - m.t - m.b, class: 'frame'}));
    g.append(svg('text', {x: (m.l + W - m.r) / 2, y: H - 8, class: 'label', 'text-anchor': 'middle'}, spec.x_label));
    g.append(svg('text', {x: 14, y: (m.t + H - m.b) / 2, class: 'label', 'text-anchor': 'middle',
      transform: `rotate(-90 14 ${(m.t + H - m.b) / 2})`}, spec.y_label));
    if (spec.zero && y0 < 0 && y1 > 0) g.append(svg('line', {x1: m.l, x2: W - m.r, y1: Y(0), y2: Y(0), class: 'axis0'}));
    if (spec.diagonal) g.append(svg('line', {x1: X(x0), y1: Y(x0), x2: X(x1), y2: Y(x1), class: 'axis0'}));
    if (spec.marker) {
      g.append(svg('line', {x1: X(spec.marker.x), x2: X(spec.marker.x), y1: m.t, y2: H - m.b, class: 'marker'}));
      g.append(svg('text', {x: X(spec.marker.x) + 4, y: m.t + 12, class: 'tick'}, spec.marker.label));
    }
    for (const s of spec.series) draw_series(g, s, X, Y);
    status.charts += 1;
    return el('figure', {class: 'chart'}, g, legend(spec.legend || spec.series));
  }

  function draw_series(g, s, X, Y) {
    const pts = s.points.slice().sort((a, b) => a.x - b.x);
    if (s.line !== false && pts.length > 1)
      g.append(svg('path', {d: 'M' + pts.map((p) => X(p.x).toFixed(1) + ',' + Y(p.y).toFixed(1)).join('L'),
        class: 'series', stroke: s.colour, 'stroke-dasharray': s.dash ? '6 4' : null}));
    for (const p of pts) {
      if (p.e > 0) g.append(svg('line', {x1: X(p.x), x2: X(p.x), y1: Y(p.y - p.e), y2: Y(p.y + p.e), class: 'error', stroke: s.colour}));
      if (p.ex > 0) g.append(svg('line', {x1: X(p.x - p.ex), x2: X(p.x + p.ex), y1: Y(p.y), y2: Y(p.y), class: 'error', stroke: s.colour}));
      g.append(with_tip(svg('circle', {cx: X(p.x), cy: Y(p.y), r: 3.2, fill: s.colour, class: 'point'}), p.tip));
    }
  }

  // A horizontal colour bar for [lo, hi] in viridis, with ticks.
  function colour_bar(lo, hi, label, width) {
    const W = width || 320, H = 46, id = 'grad' + Math.random().toString(36).slice(2);
    const g = svg('svg', {viewBox: `0 0 ${W} ${H}`, class: 'colourbar', width: W, height: H});
    const grad = svg('linearGradient', {id: id});
    for (let i = 0; i <= 10; ++i) grad.append(svg('stop', {offset: i / 10, 'stop-color': css_rgb(viridis(i / 10))}));
    g.append(svg('defs', {}, grad));
    g.append(svg('rect', {x: 10, y: 4, width: W - 20, height: 14, fill: `url(#${id})`, stroke: '#9aa39e'}));
    const span = hi - lo || 1;
    for (const t of ticks(lo, hi, 5)) {
      const x = 10 + (t - lo) / span * (W - 20);
      g.append(svg('line', {x1: x, x2: x, y1: 18, y2: 22, class: 'axis0'}));
      g.append(svg('text', {x: x, y: 32, class: 'tick', 'text-anchor': 'middle'}, num(t)));
    }
    g.append(svg('text', {x: W / 2, y: 44, class: 'tick', 'text-anchor': 'middle'}, label));
    return g;
  }

  // A map of values over the hemisphere seen from above: north up, east right, zenith as the radius.
  // cells [{zenith, azimuth, value, tip}] on a grid of rings; sun {zenith, azimuth} marked.
  function polar_map(spec) {
    const S = 300, c = S / 2, R = 128;
    const zen = unique(spec.cells.map((p) => p.zenith)).sort((a, b) => a - b);
    const steps = zen.slice(1).map((z, i) => z - zen[i]).filter((d) => d > 1e-9);
    const dz = steps.length ? Math.min(...steps) : (zen[zen.length - 1] || 10);
    const outer = zen[zen.length - 1] + dz / 2, r = (z) => R * Math.max(0, z) / outer;
    const values = spec.cells.map((p) => p.value).filter((v) => typeof v === 'number');
    const [lo, hi] = [Math.min(...values), Math.max(...values)];
    const colour = (v) => css_rgb(viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5));
    const xy = (z, a) => [c + r(z) * Math.sin(a * Math.PI / 180), c - r(z) * Math.cos(a * Math.PI / 180)];
    const g = svg('svg', {viewBox: `0 0 ${S} ${S + 22}`, class: 'polar', role: 'img', 'aria-label': spec.title});
    g.append(svg('text', {x: 4, y: 14, class: 'title'}, spec.title));
    const g_cells = svg('g', {transform: 'translate(0 16)'});
    g.append(g_cells);
    for (const p of spec.cells) {
      const ring = spec.cells.filter((q) => Math.abs(q.zenith - p.zenith) < 1e-9).length;
      const cell = polar_cell(p, dz, ring, r, xy, c);
      cell.setAttribute('fill', colour(p.value));
      g_cells.append(with_tip(cell, p.tip));
    }
    for (const z of zen.filter((z) => z > 0)) {  // each ring's view zenith, along the north-east radius
      const [x, y] = xy(z, 45);
      g_cells.append(svg('text', {x: x, y: y + 4, class: 'ring-label', 'text-anchor': 'middle'}, num(z) + '\u00b0'));
    }
    for (const [a, t] of [[0, 'N'], [90, 'E'], [180, 'S'], [270, 'W']]) {
      const [x, y] = xy(outer * 1.08, a);
      g_cells.append(svg('text', {x: x, y: y + 4, class: 'tick', 'text-anchor': 'middle'}, t));
    }
    if (spec.sun) {
      const [x, y] = xy(spec.sun.zenith, spec.sun.azimuth);
      g_cells.append(with_tip(svg('circle', {cx: x, cy: y, r: 5, class: 'sun'}),
        `sun: zenith ${num(spec.sun.zenith)}\u00b0, azimuth ${num(spec.sun.azimuth)}\u00b0`));
    }
    status.charts += 1;
    return el('figure', {class: 'polar'}, g, colour_bar(lo, hi, spec.value_label, 300));
  }

  function polar_cell(p, dz, ring, r, xy, c) {
    const z0 = Math.max(0, p.zenith - dz / 2), z1 = p.zenith + dz / 2;
    if (p.zenith < 1e-9 || ring < 2)  // the nadir disc, or a ring of one view
      return svg('path', {d: circle_path(c, r(z1)) + (z0 > 0 ? circle_path(c, r(z0)) : ''), 'fill-rule': 'evenodd', class: 'cell'});
    const da = 360 / ring, a0 = p.azimuth - da / 2, a1 = p.azimuth + da / 2;
    const [p0, p1, p2, p3] = [xy(z1, a0), xy(z1, a1), xy(z0, a1), xy(z0, a0)];
    const big = da > 180 ? 1 : 0;
    return svg('path', {class: 'cell', d: `M${p0}A${r(z1)},${r(z1)} 0 ${big} 1 ${p1}L${p2}A${r(z0)},${r(z0)} 0 ${big} 0 ${p3}Z`});
  }

  function circle_path(c, rad) { return `M${c - rad},${c}a${rad},${rad} 0 1 0 ${2 * rad},0a${rad},${rad} 0 1 0 ${-2 * rad},0Z`; }

  // Stacked horizontal bars, one per row {label, parts: [{label, value, colour, tip}]}, on [0, 1].
  function stacked_bars(spec) {
    const W = 660, row = 26, m = {l: 150, r: 18, t: 30, b: 34}, H = m.t + m.b + row * spec.rows.length;
    const X = (v) => m.l + v * (W - m.l - m.r);
    const g = svg('svg', {viewBox: `0 0 ${W} ${H}`, class: 'chart', role: 'img', 'aria-label': spec.title});
    g.append(svg('text', {x: 4, y: 18, class: 'title'}, spec.title));
    for (const t of ticks(0, 1, 5)) {
      g.append(svg('line', {x1: X(t), x2: X(t), y1: m.t, y2: H - m.b, class: 'grid'}));
      g.append(svg('text', {x: X(t), y: H - m.b + 14, class: 'tick', 'text-anchor': 'middle'}, num(t)));
    }
    g.append(svg('text', {x: (m.l + W - m.r) / 2, y: H - 4, class: 'label', 'text-anchor': 'middle'}, spec.x_label));
    spec.rows.forEach((r, i) => {
      const y = m.t + i * row + 4;
      g.append(svg('text', {x: m.l - 6, y: y + row / 2, class: 'tick', 'text-anchor': 'end'}, r.label));
      let at = 0;
      for (const p of r.parts) {
        const w = Math.max(0, p.value);
        g.append(with_tip(svg('rect', {x: X(at), y: y, width: Math.max(0, X(at + w) - X(at)), height: row - 8, fill: p.colour}), p.tip));
        at += w;
      }
    });
    status.charts += 1;
    const keys = unique(spec.rows.flatMap((r) => r.parts.map((p) => p.label + '|' + p.colour)))
      .map((k) => ({label: k.split('|')[0], colour: k.split('|')[1], line: false}));
    return el('figure', {class: 'chart'}, g, legend(keys));
  }

  // ---------------------------------------------------------------- sections

  const data = JSON.parse(document.getElementById('sylva-data').textContent);
  const run = data.run || null;
  const root = document.getElementById('report');
  const tables = data.tables || {};
  const sun = run && run.light ? {zenith: run.light.sun_zenith_deg, azimuth: run.light.sun_azimuth_deg} : null;
  const reflectance = run && run.light && run.light.diffuse_fraction > 0 ? 'HDRF' : 'BRF';

  function section(id, title, ...intro) {
    const s = el('section', {id: id}, el('h2', {}, title), intro);
    s.dataset.title = title;
    return s;
  }

  // "plane" or "hemisphere": from run.json, or for older runs and nd.csv from the azimuths of the rows.
  function layout_of(table) {
    if (table === tables.brf && run && run.sensor && run.sensor.layout) return run.sensor.layout;
    return unique(records(table).map((r) => r.vaa_deg)).length > 2 ? 'hemisphere' : 'plane';
  }

  function bands_of(rows) { return unique(rows.map((r) => r.band)); }

  function band_label(rows, band) {
    const r = rows.find((x) => x.band === band);
    return r && typeof r.wavelength_nm === 'number' ? `${band} ${num(r.wavelength_nm)} nm` : band;
  }

  function experiment_section() {
    if (!run) return null;
    const x = run.experiment || {}, sc = run.scene || {}, sn = run.sensor || {}, rad = run.radiosity, ph = run.photon;
    const s = section('experiment', 'Experiment');
    const tile = sc.tile_m ? `x [${sc.tile_m[0]}, ${sc.tile_m[1]}) y [${sc.tile_m[2]}, ${sc.tile_m[3]}) m` : null;
    const area = sc.area_index ? Object.entries(sc.area_index).map(([k, v]) => `${k} ${num(v)}`).join(', ') : null;
    s.append(key_values([
      ['experiment file', x.file],
      ['written by', run.sylva ? `sylva ${run.sylva.version} (git ${run.sylva.git})` : null],
      ['seed', x.seed],
      ['solver', run.solver],
      ['threads', run.threads],
      ['scene', sc.patches !== undefined ? `${sc.patches} patches (${sc.triangles} triangles, ${sc.discs} discs)` : null],
      ['tile', tile],
      ['area index (one-sided area per ground area)', area],
      ['sun', run.light ? `zenith ${num(run.light.sun_zenith_deg)}\u00b0, azimuth ${num(run.light.sun_azimuth_deg)}\u00b0, diffuse fraction ${num(run.light.diffuse_fraction)}` : null],
      ['sensor', sn.views !== undefined ? `${sn.projection}, ${sn.views} views (${sn.layout || 'plane'}), ${sn.rays_per_view} rays per view` : null],
      ['radiosity', rad ? `${rad.iterations} orders, ${rad.converged ? 'converged' : 'NOT converged'}, largest residual ${num(Math.max(...(rad.residual || [0])))}, ${rad.rays_per_side} rays per side, form factors ${bytes(rad.form_factor_bytes)}` : null],
      ['photon tracing', ph ? `${ph.photons} photons in ${ph.batches} batches, ${ph.collisions} collisions, ${seconds(ph.seconds)}` : null],
    ]));
    if (run.timing_s) {
      const t = run.timing_s;
      s.append(el('h3', {}, 'Timings'), html_table(Object.keys(t), [Object.values(t).map(seconds)]));
    }
    if (sc.notes && sc.notes.length) s.append(el('h3', {}, 'Scene notes'), el('ul', {}, sc.notes.map((n) => el('li', {}, n))));
    if (data.sweep) s.append(el('h3', {}, 'Sweep'), ...sweep_summary());
    if (x.text) s.append(el('details', {open: true}, el('summary', {}, 'Inputs: ' + (x.file || 'experiment file')), el('pre', {class: 'inputs'}, x.text)));
    if (run.files) s.append(el('p', {class: 'note'}, 'Files the run wrote: ' + run.files.join(', ') + '.'));
    return s;
  }

  function comparison_intro() {
    if (run || !tables.nd) return null;
    return section('comparison', 'Comparison', el('p', {}, 'The output of ', el('code', {}, 'sylva compare'), ' in ',
      el('code', {}, data.folder), ': the normal difference of two runs\u2019 BRF (below).'));
  }

  function pictures_section() {
    if (!data.pictures || !data.pictures.length) return null;
    const s = section('pictures', 'Pictures of the scene');
    s.append(el('div', {class: 'pictures'}, data.pictures.map((p) => el('figure', {},
      el('img', {src: p.src, alt: p.name, width: p.width, height: p.height, class: p.width < 200 ? 'pixelated' : null}),
      el('figcaption', {}, `${p.name} (${p.width} \u00d7 ${p.height})`)))));
    return s;
  }

  function brf_points(rows, band, column, error_column, what) {
    return rows.filter((r) => r.band === band).map((r) => ({x: r.vza_deg, y: r[column], e: error_column ? r[error_column] : 0,
      tip: `${band}, view zenith ${num(r.vza_deg)}\u00b0 (azimuth ${num(r.vaa_deg)}\u00b0): ${what} ${num(r[column])}` +
        (error_column ? ` \u00b1 ${num(r[error_column])}` : '')}));
  }

  const VZA_LABEL = 'view zenith (degrees; > 0 on the sun\u2019s side)';

  function brf_plane(rows) {
    const bands = bands_of(rows), out = [];
    out.push(line_chart({title: `${reflectance} in the principal plane, \u00b11 standard error`, x_label: VZA_LABEL,
      y_label: reflectance, marker: sun ? {x: sun.zenith, label: 'sun'} : null,
      series: bands.map((b, i) => ({label: band_label(rows, b), colour: band_colour(b, i), points: brf_points(rows, b, 'brf', 'stderr', reflectance)}))}));
    const parts = [['brf', 'total', null], ['single_leaf', 'single scattering by leaves', '6 4'],
      ['single_soil', 'single scattering by the soil', '2 3'], ['multiple', 'multiple scattering', '8 3 2 3']];
    if (rows.length && rows[0].single_leaf !== undefined) {
      const grid = el('div', {class: 'small-multiples'});
      bands.forEach((b, i) => grid.append(line_chart({title: `${band_label(rows, b)}: orders of scattering`, x_label: VZA_LABEL,
        y_label: reflectance, width: 460, height: 280, zero: true,
        series: parts.map(([c, label, dash]) => ({label: label, colour: band_colour(b, i), dash: dash,
          points: brf_points(rows, b, c, null, label)}))})));
      out.push(grid);
    }
    return out;
  }

  function polar_maps(rows, column, error_column, what) {
    const grid = el('div', {class: 'polars'});
    for (const b of bands_of(rows)) {
      const cells = rows.filter((r) => r.band === b).map((r) => ({zenith: Math.abs(r.vza_deg), azimuth: r.vaa_deg, value: r[column],
        tip: `${b}, zenith ${num(Math.abs(r.vza_deg))}\u00b0, azimuth ${num(r.vaa_deg)}\u00b0: ${what} ${num(r[column])}` +
          (error_column ? ` \u00b1 ${num(r[error_column])}` : '')}));
      grid.append(polar_map({title: `${what}, ${band_label(rows, b)}`, value_label: what, cells: cells, sun: sun}));
    }
    return grid;
  }

  function fractions_chart() {
    if (!tables.fractions || layout_of(tables.brf || tables.fractions) !== 'plane') return null;
    const rows = records(tables.fractions), names = tables.fractions.columns.filter((c) => c !== 'vza_deg' && c !== 'vaa_deg');
    return line_chart({title: 'What the sensor sees: fractions of the view', x_label: VZA_LABEL, y_label: 'fraction of the view',
      marker: sun ? {x: sun.zenith, label: 'sun'} : null, zero: true,
      series: names.map((n, i) => ({label: n.replace(/_/g, ' '), colour: PALETTE[i % PALETTE.length],
        points: rows.map((r) => ({x: r.vza_deg, y: r[n], tip: `view zenith ${num(r.vza_deg)}\u00b0: ${n.replace(/_/g, ' ')} ${num(r[n])}`}))}))});
  }

  function brf_section() {
    if (!tables.brf) return null;
    if (sweep) return sweep_brf_section();
    const rows = records(tables.brf), layout = layout_of(tables.brf);
    const s = section('brf', reflectance, el('p', {}, layout === 'plane'
      ? `${reflectance} against the signed view zenith (> 0 on the sun\u2019s side, where the hotspot is), one line per band; ` +
        'bars are \u00b11 standard error of the sensor\u2019s sampling. Hover a point for its value.'
      : `${reflectance} over the hemisphere, one map per band, seen from above (north up, east right; the radius is the view zenith). ` +
        'Hover a cell for its value.'));
    if (layout === 'plane') s.append(...brf_plane(rows));
    else s.append(polar_maps(rows, 'brf', 'stderr', reflectance));
    const f = fractions_chart();
    if (f) s.append(f);
    s.append(data_table(tables.brf));
    if (tables.fractions) s.append(data_table(tables.fractions));
    return s;
  }

  function energy_components(table) {
    return table.columns.filter((c) => c.startsWith('absorbed_') && !c.endsWith('_stderr')).map((c) => c.slice(9));
  }

  function energy_rows(table, solver) {
    return records(table).map((r) => ({label: solver ? `${r.band} (${solver})` : r.band,
      parts: [{label: 'albedo (reflected to the sky)', value: r.albedo, colour: '#9bb8d3',
        tip: `${r.band}${solver ? ', ' + solver : ''}: albedo ${num(r.albedo)}` + (r.albedo_stderr !== undefined ? ` \u00b1 ${num(r.albedo_stderr)}` : '')}]
        .concat(energy_components(table).map((c, i) => ({label: 'absorbed by ' + c, value: r['absorbed_' + c],
          colour: component_colour(c, i), tip: `${r.band}${solver ? ', ' + solver : ''}: absorbed by ${c} ${num(r['absorbed_' + c])}` +
            (r[`absorbed_${c}_stderr`] !== undefined ? ` \u00b1 ${num(r[`absorbed_${c}_stderr`])}` : '')})))}));
  }

  function energy_table(table, title) {
    const comps = energy_components(table);
    const pm = (r, c) => num(r[c]) + (r[c + '_stderr'] !== undefined ? ' \u00b1 ' + num(r[c + '_stderr']) : '');
    const head = ['band', 'nm', 'incident (W)', 'albedo'].concat(comps.map((c) => 'absorbed: ' + c))
      .concat(table.columns.includes('closure') ? ['lost', 'unconverged', 'closure'] : []);
    const rows = records(table).map((r) => [r.band, num(r.wavelength_nm), num(r.incident_w), pm(r, 'albedo')]
      .concat(comps.map((c) => pm(r, 'absorbed_' + c)))
      .concat(table.columns.includes('closure') ? [num(r.lost), num(r.unconverged), num(r.closure)] : []));
    return [el('h3', {}, title), html_table(head, rows)];
  }

  function energy_section() {
    if (!tables.energy && !tables.energy_photon) return null;
    if (sweep && tables.energy) return sweep_energy_section();
    const s = section('energy', 'Energy budget', el('p', {}, 'Per band, as fractions of the flux entering the top of the ' +
      'canopy: the albedo (the part that leaves it upward) and the parts absorbed by each component, which sum with the ' +
      'albedo to 1. Lost, unconverged and closure are the remainders (fractions of the incident flux).'));
    const both = tables.energy && tables.energy_photon;
    const name = run && run.solver === 'photon' ? 'photon tracing' : 'radiosity';
    const rows = [];
    if (tables.energy) rows.push(...energy_rows(tables.energy, both ? 'radiosity' : null));
    if (tables.energy_photon) rows.push(...energy_rows(tables.energy_photon, 'photons'));
    if (both) rows.sort((a, b) => a.label.localeCompare(b.label));
    s.append(stacked_bars({title: 'Where the light goes', x_label: 'fraction of the incident flux', rows: rows}));
    if (tables.energy) s.append(...energy_table(tables.energy, both ? 'Radiosity' : 'By ' + name));
    if (tables.energy_photon) s.append(...energy_table(tables.energy_photon, 'Photon tracing (\u00b11 standard error)'));
    return s;
  }

  function solver_summary(cmp) {
    const rows = bands_of(cmp).map((b) => {
      const r = cmp.filter((x) => x.band === b);
      const sig = r.map((x) => (x.combined_stderr > 0 ? Math.abs(x.difference) / x.combined_stderr : 0));
      const rel = r.filter((x) => x.brf_photon > 0).map((x) => Math.abs(x.difference) / x.brf_photon);
      return [b, r.length, num(r.reduce((a, x) => a + x.difference, 0) / r.length),
        num(100 * rel.reduce((a, x) => a + x, 0) / Math.max(rel.length, 1)) + ' %', num(Math.max(...sig)),
        String(sig.filter((x) => x > 3).length)];
    });
    return html_table(['band', 'views', 'mean difference', 'mean |difference| / photon', 'largest |difference| / combined error',
      'views beyond 3 errors'], rows);
  }

  function solvers_section() {
    if (!tables.compare && !tables.brf_photon) return null;
    const s = section('solvers', 'Radiosity against photon tracing', el('p', {}, 'The run solved the scene twice: by radiosity ' +
      'and by Monte Carlo photon tracing (docs/photon.md). Differences are radiosity \u2212 photon; the combined error is ' +
      'the root sum of squares of the two standard errors.'));
    const cmp = tables.compare ? records(tables.compare) : [];
    if (cmp.length) s.append(solver_summary(cmp));
    const brf = tables.brf ? records(tables.brf) : [], ph = tables.brf_photon ? records(tables.brf_photon) : [];
    const plane = tables.brf ? layout_of(tables.brf) === 'plane' : true;
    if (plane && brf.length && ph.length) {
      const bands = bands_of(brf);
      s.append(line_chart({title: `${reflectance}: radiosity (solid) and photon tracing (dashed), \u00b11 standard error`,
        x_label: VZA_LABEL, y_label: reflectance, marker: sun ? {x: sun.zenith, label: 'sun'} : null,
        series: bands.flatMap((b, i) => [
          {label: band_label(brf, b) + ', radiosity', colour: band_colour(b, i), points: brf_points(brf, b, 'brf', 'stderr', 'radiosity')},
          {label: band_label(ph, b) + ', photons', colour: band_colour(b, i), dash: true, points: brf_points(ph, b, 'brf', 'stderr', 'photons')}])}));
    }
    if (plane && cmp.length) {
      s.append(line_chart({title: '(radiosity \u2212 photon) / photon, \u00b11 combined standard error', x_label: VZA_LABEL,
        y_label: 'relative difference, %', zero: true, marker: sun ? {x: sun.zenith, label: 'sun'} : null,
        series: bands_of(cmp).map((b, i) => ({label: b, colour: band_colour(b, i),
          points: cmp.filter((r) => r.band === b && r.brf_photon > 0).map((r) => ({x: r.vza_deg, y: 100 * r.difference / r.brf_photon,
            e: 100 * r.combined_stderr / r.brf_photon, tip: `${b}, view zenith ${num(r.vza_deg)}\u00b0: radiosity ${num(r.brf_radiosity)}, ` +
              `photons ${num(r.brf_photon)}, difference ${num(r.difference)} \u00b1 ${num(r.combined_stderr)}`}))}))}));
    }
    if (!plane && cmp.length) {
      s.append(line_chart({title: `${reflectance} of every view: radiosity against photon tracing`, x_label: 'photon tracing',
        y_label: 'radiosity', diagonal: true,
        series: bands_of(cmp).map((b, i) => ({label: b, colour: band_colour(b, i), line: false,
          points: cmp.filter((r) => r.band === b).map((r) => ({x: r.brf_photon, y: r.brf_radiosity, e: 0,
            tip: `${b}, view zenith ${num(r.vza_deg)}\u00b0: radiosity ${num(r.brf_radiosity)}, photons ${num(r.brf_photon)} ` +
              `(\u00b1 ${num(r.combined_stderr)} combined)`}))}))}));
    }
    if (tables.compare) s.append(data_table(tables.compare));
    if (tables.brf_photon) s.append(data_table(tables.brf_photon));
    return s;
  }

  function nd_section() {
    if (!tables.nd) return null;
    const rows = records(tables.nd), layout = layout_of(tables.nd);
    const s = section('nd', 'Normal difference', el('p', {}, 'nd = (A \u2212 B) / (A + B) of the two runs\u2019 BRF (the paper\u2019s eq. 3, ' +
      'run A taken as the brighter r_max), with \u00b11 standard error propagated from both runs.'));
    if (layout === 'plane') {
      s.append(line_chart({title: 'normal difference, \u00b11 standard error', x_label: VZA_LABEL, y_label: 'nd', zero: true,
        marker: sun ? {x: sun.zenith, label: 'sun'} : null,
        series: bands_of(rows).map((b, i) => ({label: band_label(rows, b), colour: band_colour(b, i),
          points: rows.filter((r) => r.band === b).map((r) => ({x: r.vza_deg, y: r.nd, e: r.nd_stderr,
            tip: `${b}, view zenith ${num(r.vza_deg)}\u00b0: nd ${num(r.nd)} \u00b1 ${num(r.nd_stderr)} (A ${num(r.brf_a)}, B ${num(r.brf_b)})`}))}))}));
    } else {
      s.append(polar_maps(rows, 'nd', 'nd_stderr', 'nd'));
    }
    s.append(data_table(tables.nd));
    return s;
  }

  // ---------------------------------------------------------------- sweeps

  // A sweep's folder (docs/report.md, "Sweeps"): data.sweep holds its axes (one per dimension: keys that
  // vary together are one) and each table row's index along each; the charts show a quantity against one
  // axis, at the view and the other axes' values chosen in <select> controls.
  const sweep = data.sweep || null;

  // The table's rows as records, each with its coordinates (_at) along the sweep's axes.
  function sweep_records(stem) {
    const at = sweep.rows[stem] || [];
    return records(tables[stem]).map((r, i) => Object.assign(r, {_at: at[i]}));
  }

  // Reflectance of a sweep: run.json has no light record, so the file's sky says (a swept diffuse fraction too).
  function sweep_reflectance() {
    const text = ((run.experiment || {}).text || '').split('\n').map((l) => l.replace(/#.*/, '')).join('\n');
    const fixed = /diffuse_fraction:\s*([-+0-9.eE]+)/.exec(text);
    const swept = sweep.axes.flatMap((a, i) => a.keys.filter((k) => /diffuse_fraction$/.test(k))
      .map((k) => sweep_axis_values(i, k))).flat();
    return (fixed && Number(fixed[1]) > 0) || swept.some((v) => Number(v) > 0) ? 'HDRF' : 'BRF';
  }

  function sweep_axis_values(d, key) {
    const a = sweep.axes[d], k = a.keys.indexOf(key);
    return a.values.map((v) => (a.keys.length > 1 ? v.split(', ')[k] : v));
  }

  // Where a row sits on axis d's x: its number, or its index on a categorical axis.
  function sweep_x(d, i) { return sweep.axes[d].x ? sweep.axes[d].x[i] : i; }

  function sweep_x_ticks(d) {
    const a = sweep.axes[d];
    return a.x ? null : a.values.map((v, i) => ({x: i, label: v}));
  }

  function sweep_summary() {
    const sw = run.sweep || {}, runs = run.runs || [];
    const unconverged = runs.filter((r) => r.converged === false).length;
    const rows = sweep.axes.map((a) => [a.name, a.keys.join(', '), String(a.values.length), a.values.join('; ')]);
    return [key_values([
      ['combinations', `${sweep.combinations} (${sweep.axes.map((a) => a.values.length).join(' \u00d7 ')})`],
      ['scenes built', sw.scenes_built], ['solvers made', sw.solvers_made], ['time', seconds(sw.seconds)],
      ['radiosity', runs.some((r) => r.converged !== undefined)
        ? (unconverged ? `${unconverged} of ${runs.length} runs NOT converged` : `all ${runs.length} runs converged`) : null],
    ]), el('h3', {}, 'Swept parameters'),
    html_table(['dimension', 'keys (varying together)', 'count', 'values'], rows, 'data text'),
    el('p', {class: 'note'}, 'A sweep\u2019s folder holds the tables of every combination; it has no pictures, ' +
      'scene.ply or per-run plots, so the report has no such sections.')];
  }

  // A select of the values of axis e, and one of the views; their ids are what a test switches.
  function sweep_select(id, label, options, chosen, redraw) {
    const s = el('select', {id: id, onchange: redraw}, options.map(([value, text]) => el('option', {value: value}, text)));
    s.value = chosen;
    return [s, el('label', {}, label + ' ', s)];
  }

  // A chart against axis d that redraws when a select changes: selects for the view (when `views`) and for
  // every other axis; draw(view, fixed) returns the chart.
  function sweep_block(id, d, views, draw) {
    const holder = el('div', {class: 'sweep-chart-box'}), selects = {}, controls = el('div', {class: 'controls'});
    const redraw = () => {
      const fixed = sweep.axes.map((a, e) => (e === d ? null : Number(selects[e].value)));
      holder.replaceChildren(draw(selects.view ? selects.view.value : null, fixed));
    };
    if (views) {
      const nadir = views.find((v) => v.vza === 0) || views[0];
      const [s, l] = sweep_select(`${id}-view`, 'view', views.map((v) => [v.key, v.label]), nadir.key, redraw);
      selects.view = s;
      controls.append(l);
    }
    sweep.axes.forEach((a, e) => {
      if (e === d) return;
      const [s, l] = sweep_select(`${id}-axis-${e}`, a.keys.join(', '), a.values.map((v, i) => [String(i), v]), '0', redraw);
      selects[e] = s;
      controls.append(l);
    });
    const block = el('div', {class: 'sweep-chart', id: id}, controls, holder);
    redraw();
    return block;
  }

  function at_fixed(r, fixed) { return r._at && fixed.every((v, e) => v === null || r._at[e] === v); }

  function fixed_text(fixed) {
    return fixed.map((v, e) => (v === null ? null : `${sweep.axes[e].keys.join(', ')} = ${sweep.axes[e].values[v]}`))
      .filter((t) => t).join('; ');
  }

  function sweep_brf_section() {
    const rows = sweep_records('brf'), bands = bands_of(rows), colours = band_colours(bands), what = sweep_reflectance();
    const views = unique(rows.map((r) => `${r.vza_deg}|${r.vaa_deg}`)).map((k) => {
      const [vza, vaa] = k.split('|').map(Number);
      return {key: k, vza: vza, vaa: vaa, label: `zenith ${num(vza)}\u00b0, azimuth ${num(vaa)}\u00b0`};
    });
    const s = section('brf', what, el('p', {}, `${what} against each swept parameter, one line per band, with \u00b11 ` +
      'standard error bars, at the view and the values of the other parameters chosen above each chart. Hover a point ' +
      'for its value.'));
    sweep.axes.forEach((a, d) => s.append(el('h3', {}, `${what} against ${a.keys.join(', ')}`),
      sweep_block(`sweep-brf-${d}`, d, views, (view, fixed) => {
        const chosen = rows.filter((r) => `${r.vza_deg}|${r.vaa_deg}` === view && at_fixed(r, fixed));
        const v = views.find((x) => x.key === view), others = fixed_text(fixed);
        return line_chart({title: `${what}, view ${v.label}${others ? '; ' + others : ''}`, x_label: a.label,
          y_label: what, x_ticks: sweep_x_ticks(d),
          series: bands.map((b) => ({label: band_label(rows, b), colour: colours[b],
            points: chosen.filter((r) => r.band === b).map((r) => ({x: sweep_x(d, r._at[d]), y: r.brf, e: r.stderr,
              tip: `${b}, ${a.keys.join(', ')} = ${a.values[r._at[d]]}: ${what} ${num(r.brf)} \u00b1 ${num(r.stderr)}`}))}))});
      })));
    s.append(data_table(tables.brf));
    return s;
  }

  // The canopy's absorbed fraction per row: the sum over the components that are not the ground, and the
  // root sum of squares of their standard errors when the budget has them (correlations left out).
  function canopy_absorbed(r) {
    const v = sweep.canopy.reduce((sum, c) => sum + r['absorbed_' + c], 0);
    const e = sweep.canopy.every((c) => r[`absorbed_${c}_stderr`] !== undefined)
      ? Math.sqrt(sweep.canopy.reduce((sum, c) => sum + r[`absorbed_${c}_stderr`] ** 2, 0)) : 0;
    return [v, e];
  }

  function sweep_energy_section() {
    const rows = sweep_records('energy'), bands = bands_of(rows), colours = band_colours(bands);
    const canopy = sweep.canopy.length ? sweep.canopy.join(' + ') : 'nothing';
    const s = section('energy', 'Energy budget', el('p', {}, 'Per band, as fractions of the flux entering the top of the ' +
      `canopy: the part the canopy absorbs (${canopy}: every component of energy.csv but the ground, ` +
      `${sweep.ground ? sweep.ground : 'which the table does not name: none is taken as the ground'}) and the albedo (the ` +
      'part that leaves upward), against each swept parameter at the values of the others chosen above each chart.'));
    const styles = [{label: `absorbed by the canopy (${canopy})`, colour: '#7f7f7f'},
      {label: 'albedo', colour: '#7f7f7f', dash: true}];
    sweep.axes.forEach((a, d) => s.append(el('h3', {}, `Absorbed by the canopy and albedo against ${a.keys.join(', ')}`),
      sweep_block(`sweep-energy-${d}`, d, null, (view, fixed) => {
        const chosen = rows.filter((r) => at_fixed(r, fixed)), others = fixed_text(fixed);
        const series = bands.flatMap((b) => {
          const mine = chosen.filter((r) => r.band === b), where = (r) => `${b}, ${a.keys.join(', ')} = ${a.values[r._at[d]]}`;
          return [{label: band_label(rows, b), colour: colours[b], points: mine.map((r) => {
            const [v, e] = canopy_absorbed(r);
            return {x: sweep_x(d, r._at[d]), y: v, e: e, tip: `${where(r)}: absorbed by the canopy ${num(v)}` + (e ? ` \u00b1 ${num(e)}` : '')};
          })}, {label: band_label(rows, b) + ', albedo', colour: colours[b], dash: true, points: mine.map((r) => ({
            x: sweep_x(d, r._at[d]), y: r.albedo, e: r.albedo_stderr || 0,
            tip: `${where(r)}: albedo ${num(r.albedo)}` + (r.albedo_stderr !== undefined ? ` \u00b1 ${num(r.albedo_stderr)}` : '')}))}];
        });
        return line_chart({title: `Absorbed by the canopy (solid) and albedo (dashed)${others ? ', ' + others : ''}`,
          x_label: a.label, y_label: 'fraction of the incident flux', x_ticks: sweep_x_ticks(d), zero: true, series: series,
          legend: bands.map((b) => ({label: band_label(rows, b), colour: colours[b]})).concat(styles)});
      })));
    s.append(data_table(tables.energy));
    return s;
  }

  // ---------------------------------------------------------------- the 3D view

  function decode(b64, Type) {
    const s = atob(b64), u8 = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) u8[i] = s.charCodeAt(i);
    return new Type(u8.buffer);
  }

  function webgl_available() {
    try {
      const c = document.createElement('canvas');
      return !!(window.WebGLRenderingContext && (c.getContext('webgl') || c.getContext('experimental-webgl')));
    } catch (e) {
      return false;
    }
  }

  function scene_section() {
    const sc = data.scene;
    if (!sc) return null;
    const s = section('scene', '3D view of the scene');
    const missing = sc.absent ? sc.absent
      : (data.three_missing || typeof THREE === 'undefined')
        ? `three.js was not found when the report was written (${data.three_missing || 'THREE is undefined'}; ` +
          'it comes from Debian\'s libjs-three)'
        : !webgl_available() ? 'this browser cannot draw WebGL' : null;
    if (missing) {
      s.append(el('p', {class: 'note'}, `No 3D view: ${missing}.`));
      return s;
    }
    const shown = sc.patches_shown, total = sc.patches_total;
    s.append(el('p', {class: 'decimation'}, shown === total
      ? `Showing all ${total} patches (${sc.faces_shown} faces) of scene.ply.`
      : `Showing ${shown} of ${total} patches (budget ${sc.budget}): patches of ${num(sc.keep_all_area_m2)} m\u00b2 or more are ` +
        'all shown, smaller ones with a probability in proportion to their area, evenly through the scene.'));
    const view = new SceneView(sc);
    s.append(view.panel);
    s.after_append = () => view.start();  // it sizes its canvas to the page
    return s;
  }

  // The scene as one three.js mesh per component, recoloured when the quantity or its range changes.
  class SceneView {
    constructor(sc) {
      this.sc = sc;
      this.positions = decode(sc.positions, Uint16Array);
      this.loop_sizes = decode(sc.loop_sizes, Uint8Array);
      const patch_faces = decode(sc.patch_faces, Uint32Array);
      this.face_patch = new Uint32Array(this.loop_sizes.length);
      for (let p = 0, f = 0; p < patch_faces.length; f += patch_faces[p], ++p) this.face_patch.fill(p, f, f + patch_faces[p]);
      this.patch_id = decode(sc.patch_id, Uint32Array);
      this.patch_component = decode(sc.patch_component, Uint16Array);
      this.patch_area = decode(sc.patch_area, Float32Array);
      this.quantities = sc.quantities.map((q) => Object.assign({}, q, {q: decode(q.values, Uint16Array)}));
      this.build_panel();
    }

    value(q, p) { return q.lo + q.q[p] * (q.hi - q.lo) / 65535; }

    build_panel() {
      const options = [el('option', {value: 'component'}, 'component (no quantity)')]
        .concat(this.quantities.map((q, i) => el('option', {value: String(i)}, q.label + (q.unit ? ` (${q.unit})` : ''))));
      const preferred = this.quantities.findIndex((q) => q.name.startsWith('absorbed_area_'));
      this.select = el('select', {id: 'quantity', onchange: () => this.recolour()}, options);
      this.select.value = preferred >= 0 ? String(preferred) : (this.quantities.length ? '0' : 'component');
      this.range = el('select', {id: 'range', onchange: () => this.recolour()},
        el('option', {value: 'p99'}, '1st to 99th percentile'), el('option', {value: 'full'}, 'minimum to maximum'));
      this.shading = el('input', {type: 'checkbox', id: 'shading', onchange: () => this.set_shading()});
      this.toggles = el('span', {class: 'components'});
      this.bar = el('div', {class: 'bar'});
      this.readout = el('p', {class: 'readout'}, 'Drag to rotate, scroll to zoom, right-drag to pan; click a patch for its values.');
      this.canvas_box = el('div', {class: 'canvas-box'});
      this.panel = el('div', {class: 'scene-panel'},
        el('div', {class: 'controls'},
          el('label', {}, 'colour by ', this.select), el('label', {}, ' range ', this.range),
          el('label', {}, this.shading, ' shade by orientation'),
          el('button', {type: 'button', onclick: () => this.reset_camera()}, 'reset view')),
        el('div', {class: 'controls'}, 'show: ', this.toggles),
        this.canvas_box, this.bar, this.readout);
    }

    start() {
      const sc = this.sc;
      this.lo = sc.lo; this.hi = sc.hi;
      this.centre = [0, 1, 2].map((a) => (this.lo[a] + this.hi[a]) / 2);
      this.size = Math.max(1e-6, Math.hypot(this.hi[0] - this.lo[0], this.hi[1] - this.lo[1], this.hi[2] - this.lo[2]));
      const width = Math.max(320, this.canvas_box.clientWidth || 900), height = Math.round(Math.min(620, width * 0.62));
      this.renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      this.renderer.setSize(width, height);
      this.renderer.setClearColor(0xf4f5f2, 1);
      this.canvas_box.append(this.renderer.domElement);
      this.scene = new THREE.Scene();
      this.camera = new THREE.PerspectiveCamera(40, width / height, this.size / 2000, this.size * 50);
      this.camera.up.set(0, 0, 1);
      this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
      this.controls.addEventListener('change', () => this.render());
      this.build_meshes();
      this.add_context();
      this.reset_camera();
      this.renderer.domElement.addEventListener('pointerdown', (e) => { this.down = [e.clientX, e.clientY]; });
      this.renderer.domElement.addEventListener('pointerup', (e) => this.pick(e));
      window.addEventListener('resize', () => this.resize());
      this.recolour();
      status.scene = 'drawn';
      status.view = this;  // for a console or a test: window.sylva_report.view
      status.scene_triangles = this.meshes.reduce((n, m) => n + m.tri_patch.length, 0);
    }

    // Non-indexed triangles (fans over each face's loop), grouped by component, with the patch of each.
    build_meshes() {
      const comps = this.sc.components.length ? this.sc.components : ['patches'];
      const tris = new Array(comps.length).fill(0);
      const faces = this.loop_sizes.length;
      for (let f = 0; f < faces; ++f) tris[this.component_of(this.face_patch[f], comps)] += this.loop_sizes[f] - 2;
      const parts = comps.map((name, c) => ({name: name, pos: new Float32Array(tris[c] * 9), tri_patch: new Uint32Array(tris[c]), n: 0}));
      const q = this.positions, lo = this.lo, hi = this.hi, cen = this.centre;
      const scale = [0, 1, 2].map((a) => (hi[a] - lo[a]) / 65535);
      const vertex = (i, out, at) => { for (let a = 0; a < 3; ++a) out[at + a] = lo[a] + q[3 * i + a] * scale[a] - cen[a]; };
      let v = 0;
      for (let f = 0; f < faces; ++f) {
        const n = this.loop_sizes[f], patch = this.face_patch[f], part = parts[this.component_of(patch, comps)];
        for (let k = 1; k + 1 < n; ++k) {
          const at = part.n * 9;
          vertex(v, part.pos, at); vertex(v + k, part.pos, at + 3); vertex(v + k + 1, part.pos, at + 6);
          part.tri_patch[part.n++] = patch;
        }
        v += n;
      }
      this.basic = new THREE.MeshBasicMaterial({vertexColors: THREE.VertexColors, side: THREE.DoubleSide});
      this.lambert = new THREE.MeshLambertMaterial({vertexColors: THREE.VertexColors, side: THREE.DoubleSide});
      this.meshes = parts.filter((p) => p.n > 0).map((p) => {
        const g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(p.pos, 3));
        g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(p.pos.length), 3));
        g.computeBoundingSphere();
        const mesh = new THREE.Mesh(g, this.basic);
        mesh.tri_patch = p.tri_patch;
        mesh.name = p.name;
        this.scene.add(mesh);
        const box = el('input', {type: 'checkbox', checked: true, onchange: () => { mesh.visible = box.checked; this.render(); }});
        this.toggles.append(el('label', {}, box, ` ${p.name} (${p.n} triangles) `));
        return mesh;
      });
    }

    component_of(patch, comps) { return Math.min(this.patch_component[patch], comps.length - 1); }

    // The tile's outline on the ground and the axes (x east red, y north green, z up blue) at its corner.
    add_context() {
      const cen = this.centre, z = this.lo[2] - cen[2];
      const t = this.sc.tile || [this.lo[0], this.hi[0], this.lo[1], this.hi[1]];
      const pts = [[t[0], t[2]], [t[1], t[2]], [t[1], t[3]], [t[0], t[3]]].map(([x, y]) => new THREE.Vector3(x - cen[0], y - cen[1], z));
      const g = new THREE.BufferGeometry().setFromPoints(pts);
      this.scene.add(new THREE.LineLoop(g, new THREE.LineBasicMaterial({color: 0x555555})));
      const axes = new THREE.AxesHelper(this.size * 0.12);
      axes.position.set(t[0] - cen[0], t[2] - cen[1], z);
      this.scene.add(axes);
      this.scene.add(new THREE.AmbientLight(0xffffff, 0.55));
      const light = new THREE.DirectionalLight(0xffffff, 0.65);
      const d = sun ? this.direction(sun.zenith, sun.azimuth) : [0.3, -0.4, 0.87];
      light.position.set(d[0], d[1], d[2]);
      this.scene.add(light);
    }

    // docs/conventions: toward (zenith, azimuth), azimuth clockwise from north.
    direction(zenith, azimuth) {
      const t = zenith * Math.PI / 180, p = azimuth * Math.PI / 180;
      return [Math.sin(t) * Math.sin(p), Math.sin(t) * Math.cos(p), Math.cos(t)];
    }

    // From the south-south-east, 55 degrees from the zenith, far enough that the scene nearly fills the view.
    reset_camera() {
      const fov = Math.min(this.camera.fov, this.camera.fov * this.camera.aspect) * Math.PI / 180;
      const d = this.direction(55, 160), r = 0.9 * (this.size / 2) / Math.sin(fov / 2);
      this.camera.position.set(d[0] * r, d[1] * r, d[2] * r);
      this.controls.target.set(0, 0, 0);
      this.controls.update();
      this.render();
    }

    resize() {
      const width = Math.max(320, this.canvas_box.clientWidth), height = Math.round(Math.min(620, width * 0.62));
      this.renderer.setSize(width, height);
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
      this.render();
    }

    set_shading() {
      const m = this.shading.checked ? this.lambert : this.basic;
      for (const mesh of this.meshes) {
        if (this.shading.checked && !mesh.geometry.getAttribute('normal')) mesh.geometry.computeVertexNormals();
        mesh.material = m;
      }
      this.render();
    }

    // The colour of each patch for the chosen quantity, and the colour bar.
    recolour() {
      const choice = this.select.value, comps = this.sc.components;
      let colour_of;
      this.bar.textContent = '';
      if (choice === 'component') {
        const rgb = comps.map((c, i) => new THREE.Color(component_colour(c, i)));
        if (!rgb.length) rgb.push(new THREE.Color('#2f8f3a'));
        colour_of = (p) => rgb[Math.min(this.patch_component[p], rgb.length - 1)];
        this.bar.append(legend(comps.map((c, i) => ({label: c, colour: component_colour(c, i), line: false}))));
        this.quantity = null;
      } else {
        const q = this.quantities[Number(choice)];
        const [lo, hi] = this.value_range(q);
        colour_of = (p) => { const c = viridis(hi > lo ? (this.value(q, p) - lo) / (hi - lo) : 0.5); return {r: c[0], g: c[1], b: c[2]}; };
        this.bar.append(colour_bar(lo, hi, q.label + (q.unit ? ` (${q.unit})` : ''), 420),
          el('p', {class: 'note'}, 'Values outside the range are drawn in the colour of its end. The 3D view\u2019s values are ' +
            'rounded to 1/65535 of the quantity\u2019s range.'));
        this.quantity = q;
      }
      for (const mesh of this.meshes) {
        const col = mesh.geometry.getAttribute('color'), a = col.array, tp = mesh.tri_patch;
        for (let t = 0; t < tp.length; ++t) {
          const c = colour_of(tp[t]);
          for (let k = 0; k < 3; ++k) { a[9 * t + 3 * k] = c.r; a[9 * t + 3 * k + 1] = c.g; a[9 * t + 3 * k + 2] = c.b; }
        }
        col.needsUpdate = true;
      }
      this.render();
    }

    value_range(q) {
      if (this.range.value === 'full') return [q.lo, q.hi];
      const sorted = Uint16Array.from(q.q).sort(), n = sorted.length;
      if (!n) return [q.lo, q.hi];
      const at = (f) => this.value({lo: q.lo, hi: q.hi, q: sorted}, Math.min(n - 1, Math.floor(f * (n - 1))));
      return [at(0.01), at(0.99)];
    }

    pick(e) {
      if (!this.down || Math.hypot(e.clientX - this.down[0], e.clientY - this.down[1]) > 4) return;
      const r = this.renderer.domElement.getBoundingClientRect();
      const ndc = new THREE.Vector2((e.clientX - r.left) / r.width * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
      const caster = new THREE.Raycaster();
      caster.setFromCamera(ndc, this.camera);
      const hit = caster.intersectObjects(this.meshes.filter((m) => m.visible))[0];
      if (!hit) { this.readout.textContent = 'No patch there.'; return; }
      const p = hit.object.tri_patch[hit.faceIndex], area = this.patch_area[p];
      let text = `patch ${this.patch_id[p]} (${hit.object.name}), area ${num(area)} m\u00b2`;
      for (const q of this.quantities) {
        const v = this.value(q, p);
        text += `; ${q.label} ${num(v)}${q.unit ? ' ' + q.unit : ''}`;
        if (q.name.startsWith('absorbed_area_')) text += ` (${num(v * area)} W)`;
      }
      this.readout.textContent = text;
    }

    render() { if (this.renderer) this.renderer.render(this.scene, this.camera); }
  }

  // ---------------------------------------------------------------- the page

  function header() {
    return el('header', {},
      el('h1', {}, 'sylva report: ' + data.title),
      el('p', {class: 'note'}, `Folder ${data.folder}; written ${data.written_at} by ${data.written_by}. ` +
        'This file is self-contained: it opens offline and can be shared as it is.'));
  }

  function build() {
    document.body.append(tip);
    root.append(header());
    const nav = el('nav', {}, 'Sections: ');
    root.append(nav);
    const makers = [experiment_section, comparison_intro, pictures_section, scene_section, brf_section, energy_section,
      solvers_section, nd_section];
    for (const make of makers) {
      let s = null;
      try {
        s = make();
      } catch (e) {
        status.errors.push(String(e && e.stack || e));
        console.error('sylva report: ' + make.name + ': ' + (e && e.stack || e));
        s = section(make.name, 'Section failed', el('p', {class: 'error'}, `${make.name}: ${e}`));
      }
      if (!s) continue;
      root.append(s);
      status.sections.push(s.id);
      nav.append(el('a', {href: '#' + s.id}, s.dataset.title), ' ');
      try {
        if (s.after_append) s.after_append();
      } catch (e) {
        status.errors.push(String(e && e.stack || e));
        console.error('sylva report: ' + s.id + ': ' + (e && e.stack || e));
        s.append(el('p', {class: 'error'}, `${s.id}: ${e}`));
      }
    }
    status.ready = true;
  }

  build();
})();
