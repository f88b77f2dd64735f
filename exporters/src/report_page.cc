// The report page, written by hand: no Debian package renders such an inventory report.
#include "report_page.h"

namespace aerial_lift {
namespace {

const char* const kStyle = R"CSS(
:root { --ink: #1d2433; --muted: #5b6577; --line: #dde2ea; --card: #ffffff; --page: #f3f5f9;
        --accent: #2f6fb3; }
* { box-sizing: border-box; }
body { margin: 0; padding: 24px 32px 40px; background: var(--page); color: var(--ink);
       font: 14px/1.45 "DejaVu Sans", "Liberation Sans", system-ui, sans-serif; }
header h1 { margin: 0 0 4px; font-size: 24px; }
header .meta { color: var(--muted); font-size: 13px; }
header .meta span + span::before { content: "\00b7"; margin: 0 8px; }
h2 { font-size: 16px; margin: 0 0 12px; }
.card { background: var(--card); border: 1px solid var(--line); border-radius: 8px; padding: 16px 18px;
        margin-top: 18px; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(150px, 1fr)); gap: 12px; }
.figure { border-left: 3px solid var(--accent); padding: 2px 0 2px 10px; }
.figure .value { font-size: 20px; font-weight: bold; }
.figure .value.long { font-size: 15px; padding-top: 4px; }
.figure .label { color: var(--muted); font-size: 12px; }
.metrics h3 { font-size: 14px; margin: 14px 0 6px; }
.metrics h3:first-child { margin-top: 0; }
.metrics .table-wrap { max-height: none; }
.metrics table { width: auto; min-width: 60%; }
.metrics td.label, .metrics th.label { text-align: left; }
.metrics details { margin-top: 14px; }
.metrics details td { white-space: normal; overflow-wrap: anywhere; }
.metrics summary { cursor: pointer; color: var(--muted); }
.toggle { display: inline-flex; gap: 0; margin-left: 12px; vertical-align: 1px; }
.toggle button { font: inherit; font-size: 12px; padding: 2px 10px; border: 1px solid var(--line);
                 background: #fff; color: var(--ink); cursor: pointer; }
.toggle button:first-child { border-radius: 4px 0 0 4px; }
.toggle button:last-child { border-radius: 0 4px 4px 0; border-left: none; }
.toggle button[aria-pressed="true"] { background: var(--accent); border-color: var(--accent); color: #fff; }
path.survey-area { fill: none; stroke: #2f6fb3; stroke-width: 1.5; stroke-dasharray: 6 4; pointer-events: none; }
td a { color: var(--accent); }
.row { display: grid; grid-template-columns: minmax(0, 3fr) minmax(0, 2fr); gap: 18px; }
.row .card { margin-top: 18px; }
svg text { font-family: inherit; fill: var(--ink); }
#footprint-map { width: 100%; height: auto; display: block; background: #fafbfd;
                 border: 1px solid var(--line); border-radius: 4px; }
path.footprint { stroke: #1d2433; stroke-width: 0.8; fill-rule: evenodd; cursor: pointer; }
path.footprint:hover, path.footprint.selected { stroke: #e4572e; stroke-width: 2.5; }
.note { color: var(--muted); font-size: 12px; margin-top: 6px; }
.histogram { width: 100%; height: auto; display: block; }
.histogram rect.bar { fill: var(--accent); }
.histogram .axis { stroke: var(--muted); stroke-width: 1; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; font-size: 13px; }
th, td { padding: 5px 8px; border-bottom: 1px solid var(--line); text-align: right; white-space: nowrap; }
th.text, td.text { text-align: left; }
th { position: sticky; top: 0; background: #e9eef5; cursor: pointer; user-select: none; }
th:hover { background: #dce5f0; }
th[aria-sort="ascending"]::after { content: " \25b2"; font-size: 10px; }
th[aria-sort="descending"]::after { content: " \25bc"; font-size: 10px; }
tbody tr:hover, tbody tr.selected { background: #fff3d6; }
.swatch { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin-right: 6px;
          border: 1px solid rgba(0,0,0,0.3); vertical-align: -1px; }
.table-wrap { overflow-x: auto; max-height: 720px; overflow-y: auto; }
.empty { color: var(--muted); font-style: italic; }
)CSS";

const char* const kScript = R"JS(
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('inventory-data').textContent);
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const buildings = data.buildings;

  function element(tag, attributes, text) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attributes || {})) node.setAttribute(key, value);
    if (text !== undefined) node.textContent = text;
    return node;
  }
  function svgElement(tag, attributes, text) {
    const node = document.createElementNS(SVG_NS, tag);
    for (const [key, value] of Object.entries(attributes || {})) node.setAttribute(key, value);
    if (text !== undefined) node.textContent = text;
    return node;
  }
  const finite = (v) => typeof v === 'number' && isFinite(v);
  const sum = (values) => values.reduce((a, b) => a + b, 0);
  function median(values) {
    const s = values.slice().sort((a, b) => a - b);
    const m = Math.floor(s.length / 2);
    return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
  }
  function number(value, decimals) {
    return value.toLocaleString('en-US', { minimumFractionDigits: decimals, maximumFractionDigits: decimals });
  }

  // Viridis, sampled at five stops.
  const RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  function rampColor(t) {
    const x = Math.min(1, Math.max(0, t)) * (RAMP.length - 1);
    const i = Math.min(RAMP.length - 2, Math.floor(x));
    const f = x - i;
    const c = RAMP[i].map((v, k) => Math.round(v + f * (RAMP[i + 1][k] - v)));
    return 'rgb(' + c.join(',') + ')';
  }
  const heights = buildings.map((b) => b.attributes.height).filter(finite);
  const heightMin = heights.length ? Math.min(...heights) : 0;
  const heightMax = heights.length ? Math.max(...heights) : 1;
  function heightColor(h) {
    if (!finite(h)) return '#c4c9d2';
    return rampColor(heightMax > heightMin ? (h - heightMin) / (heightMax - heightMin) : 0.5);
  }
  const QUALITY_COLORS = { complete: '#2e9e5b', partial: '#f0a030', unreliable: '#d64545' };
  let colourBy = 'height';
  function buildingColor(b) {
    if (colourBy === 'quality') return QUALITY_COLORS[b.attributes.quality] || '#c4c9d2';
    return heightColor(b.attributes.height);
  }
  const swatches = new Map();

  function formatCell(value, column) {
    if (value === null || value === undefined) return '\u2014';
    if (column.type === 'text') return String(value);
    if (column.type === 'integer') return number(value, 0);
    if (column.name === 'centroid_lat' || column.name === 'centroid_lon') return value.toFixed(7);
    return number(value, 2);
  }

  function renderHeader() {
    const meta = document.getElementById('meta');
    const parts = [];
    if (data.run_id) parts.push('Run ' + data.run_id);
    parts.push(data.crs.code + (data.crs.name ? ' (' + data.crs.name + ')' : ''));
    if (data.software) parts.push(data.software);
    parts.push('generated ' + data.generated);
    for (const part of parts) meta.appendChild(element('span', {}, part));
  }

  function renderSummary() {
    const container = document.getElementById('summary');
    const values = (name) => buildings.map((b) => b.attributes[name]).filter(finite);
    const roofTypes = {};
    for (const b of buildings) {
      const t = b.attributes.roof_type || 'unknown';
      roofTypes[t] = (roofTypes[t] || 0) + 1;
    }
    const grades = { complete: 0, partial: 0, unreliable: 0 };
    for (const b of buildings) if (b.attributes.quality in grades) grades[b.attributes.quality] += 1;
    const figures = [
      ['Buildings', number(buildings.length, 0)],
      ['Complete', number(grades.complete, 0)],
      ['Partial', number(grades.partial, 0)],
      ['Unreliable', number(grades.unreliable, 0)],
      ['Footprint area', number(sum(values('footprint_area_m2')), 0) + ' m\u00b2'],
      ['Roof area', number(sum(values('roof_area_m2')), 0) + ' m\u00b2'],
      ['Volume', number(sum(values('volume_m3')), 0) + ' m\u00b3'],
      ['Median height', heights.length ? number(median(heights), 1) + ' m' : '\u2014'],
      ['Max height', heights.length ? number(heightMax, 1) + ' m' : '\u2014'],
      ['LoD 2.2 models', number(buildings.filter((b) => b.lod22).length, 0)],
      ['Points', number(sum(values('n_points')), 0)],
      ['Roof types', Object.entries(roofTypes).map(([k, v]) => k + ' ' + v).join(', ') || '\u2014'],
    ];
    if (data.survey && data.survey.area.length)
      figures.push(['Left out at the survey edge', number(data.survey.left_out, 0)]);
    for (const [label, value] of figures) {
      const figure = element('div', { class: 'figure' });
      figure.appendChild(element('div', { class: value.length > 12 ? 'value long' : 'value' }, value));
      figure.appendChild(element('div', { class: 'label' }, label));
      container.appendChild(figure);
    }
  }

  // The evaluation as the paper's tables: semantic IoU per class, panoptic quality with its parts,
  // the inventory against the true buildings, the radiance field; every other figure in a list.
  const CLASS_ORDER = ['building', 'ground', 'tree', 'car'];
  const SEMANTIC_ROWS = [
    ['Raw labels (test views)', 'raw_labels.semantic_test_views'],
    ['Fused labels (test views)', 'fused_labels.semantic_test_views'],
    ['Semantic field (test views)', 'fields.semantic'],
    ['Dense points (3-D)', 'points.semantic'],
  ];
  const PANOPTIC_ROWS = [
    ['Raw SAM masks (test views)', 'raw_labels.sam_pq_test_views'],
    ['Grouped masks (all views)', 'grouped_labels.groups'],
    ['Instance field (test views)', 'fields.instance_pq'],
    ['Dense points, buildings (3-D)', 'points.building_pq'],
  ];
  const BUILDING_ROWS = [
    ['True buildings in the survey area', 'buildings.true_buildings_in_survey_area', 0],
    ['of them present (half the footprint listed)', 'buildings.true_buildings_present', 0],
    ['of them matched by their points (IoU > 0.5)', 'buildings.matched', 0],
    ['Buildings in the inventory', 'buildings.inventory_buildings', 0],
    ['Left out at the survey edge', 'buildings.inventory_left_out_at_the_survey_edge', 0],
    ['Median footprint IoU', 'buildings.median_footprint_iou', 3],
    ['Median |height error| (m)', 'buildings.median_abs_height_error_m', 2],
    ['Median |area error| (%)', 'buildings.median_abs_area_error_pct', 1],
    ['Median |volume error| (%)', 'buildings.median_abs_volume_error_pct', 1],
  ];
  const FIELD_ROWS = [
    ['PSNR, test views (dB)', 'fields.psnr', 2],
    ['SSIM, test views', 'fields.ssim', 3],
    ['Median |depth error| (m)', 'fields.depth_median_abs_error_m', 2],
  ];
  function lookup(path) {
    let value = data.metrics;
    for (const key of path.split('.')) {
      if (value === null || typeof value !== 'object' || !(key in value)) return undefined;
      value = value[key];
    }
    return value;
  }
  const shown = new Set();
  function take(path) {
    const value = lookup(path);
    if (value === undefined) return undefined;
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
      for (const [key] of flatten(value, path, [])) shown.add(key);
    } else {
      shown.add(path);
    }
    return value;
  }
  function flatten(object, prefix, rows) {
    for (const [key, value] of Object.entries(object)) {
      const name = prefix ? prefix + '.' + key : key;
      if (value !== null && typeof value === 'object' && !Array.isArray(value)) flatten(value, name, rows);
      else rows.push([name, value]);
    }
    return rows;
  }
  const figureText = (value, decimals) => finite(value) ? number(value, decimals) : '\u2014';
  function metricsTable(container, title, headings, rows) {
    if (!rows.length) return;
    container.appendChild(element('h3', {}, title));
    const wrap = element('div', { class: 'table-wrap' });
    const table = element('table', { class: 'metrics-table' });
    const head = element('tr');
    headings.forEach((h, i) => head.appendChild(element('th', { class: i ? '' : 'label' }, h)));
    table.appendChild(head);
    for (const cells of rows) {
      const row = element('tr');
      cells.forEach((c, i) => row.appendChild(element('td', { class: i ? '' : 'label' }, c)));
      table.appendChild(row);
    }
    wrap.appendChild(table);
    container.appendChild(wrap);
  }
  function renderMetrics() {
    if (!flatten(data.metrics || {}, '', []).length) return;
    document.getElementById('metrics-card').hidden = false;
    const container = document.getElementById('metrics');
    const semantic = SEMANTIC_ROWS.map(([label, path]) => [label, take(path)]).filter(([, v]) => v && typeof v === 'object');
    const classes = CLASS_ORDER.slice();
    for (const [, v] of semantic)
      for (const name of Object.keys(v.class_iou || {})) if (!classes.includes(name)) classes.push(name);
    const usedClasses = classes.filter((c) => semantic.some(([, v]) => v.class_iou && c in v.class_iou));
    metricsTable(container, 'Semantic segmentation: IoU per class (%)', ['', ...usedClasses, 'mIoU', 'accuracy'],
                 semantic.map(([label, v]) => [label, ...usedClasses.map((c) => figureText((v.class_iou || {})[c], 1)),
                                                figureText(v.miou, 1), figureText(v.accuracy, 1)]));
    const panoptic = PANOPTIC_ROWS.map(([label, path]) => [label, take(path)]).filter(([, v]) => v && typeof v === 'object');
    metricsTable(container, 'Building instances: panoptic quality (%)', ['', 'PQ', 'SQ', 'RQ', 'TP', 'FP', 'FN'],
                 panoptic.map(([label, v]) => [label, figureText(v.pq, 1), figureText(v.sq, 1), figureText(v.rq, 1),
                                                figureText(v.true_positives, 0), figureText(v.false_positives, 0),
                                                figureText(v.false_negatives, 0)]));
    const single = (rows) => rows.map(([label, path, decimals]) => [label, take(path), decimals])
                                 .filter(([, v]) => v !== undefined)
                                 .map(([label, v, decimals]) => [label, figureText(v, decimals)]);
    metricsTable(container, 'Inventory against the true buildings', ['', 'value'], single(BUILDING_ROWS));
    metricsTable(container, 'Radiance field', ['', 'value'], single(FIELD_ROWS));
    const rest = flatten(data.metrics, '', []).filter(([key]) => !shown.has(key));
    if (!rest.length) return;
    const details = element('details');
    details.appendChild(element('summary', {}, 'All other figures (' + rest.length + ')'));
    const table = element('table', { class: 'metrics-table' });
    for (const [key, value] of rest) {
      const row = element('tr');
      row.appendChild(element('td', { class: 'label' }, key));
      const text = finite(value) ? (Number.isInteger(value) ? String(value) : value.toPrecision(4))
                                 : Array.isArray(value) ? value.join(', ') : String(value);
      row.appendChild(element('td', {}, text));
      table.appendChild(row);
    }
    details.appendChild(table);
    container.appendChild(details);
  }

  // The number of evaluation cells whose text does not fit their box, and of tables wider than their
  // card, as body[data-metrics-overflow] (read by the tests).
  function checkMetricsLayout() {
    const card = document.getElementById('metrics-card');
    let overflowing = 0;
    if (!card.hidden) {
      for (const details of card.querySelectorAll('details')) details.open = true;
      for (const cell of card.querySelectorAll('td, th')) if (cell.scrollWidth > cell.clientWidth + 1) ++overflowing;
      for (const table of card.querySelectorAll('table'))
        if (table.getBoundingClientRect().right > card.getBoundingClientRect().right + 1) ++overflowing;
      for (const details of card.querySelectorAll('details')) details.open = false;
    }
    document.body.dataset.metricsOverflow = String(overflowing);
  }

  function renderSkippedFootprints() {
    const skipped = data.skipped_footprints || [];
    if (!skipped.length) return;
    document.getElementById('skipped-card').hidden = false;
    const table = document.getElementById('skipped-table');
    const head = element('tr');
    for (const name of ['footprint_id', 'building points', 'why']) head.appendChild(element('th', {}, name));
    table.appendChild(head);
    for (const s of skipped) {
      const row = element('tr', { 'data-footprint-id': s.footprint_id });
      for (const value of [s.footprint_id, String(s.points), s.reason]) row.appendChild(element('td', {}, value));
      table.appendChild(row);
    }
  }

  const mapPaths = new Map();
  const tableRows = new Map();
  function select(id, scroll) {
    for (const node of document.querySelectorAll('.selected')) node.classList.remove('selected');
    const path = mapPaths.get(id), row = tableRows.get(id);
    if (path) path.classList.add('selected');
    if (row) {
      row.classList.add('selected');
      if (scroll) row.scrollIntoView({ block: 'nearest' });
    }
  }

  function niceLength(target) {
    const power = Math.pow(10, Math.floor(Math.log10(target)));
    for (const step of [5, 2, 1]) if (step * power <= target) return step * power;
    return power;
  }

  function renderMap() {
    const container = document.getElementById('map');
    if (!buildings.length) {
      container.appendChild(element('p', { class: 'empty' }, 'No buildings.'));
      return;
    }
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    const surveyArea = data.survey ? data.survey.area : [];
    for (const polygons of [...buildings.map((b) => b.footprint), surveyArea])
      for (const polygon of polygons)
        for (const [x, y] of polygon[0]) {
          minX = Math.min(minX, x); maxX = Math.max(maxX, x);
          minY = Math.min(minY, y); maxY = Math.max(maxY, y);
        }
    const width = 760, pad = 28;
    const spanX = Math.max(maxX - minX, 1e-6), spanY = Math.max(maxY - minY, 1e-6);
    const scale = Math.min((width - 2 * pad) / spanX, (560 - 2 * pad) / spanY);
    const height = Math.round(spanY * scale + 2 * pad + 24);
    const offsetX = (width - spanX * scale) / 2;
    const sx = (x) => (offsetX + (x - minX) * scale).toFixed(2);
    const sy = (y) => (pad + (maxY - y) * scale).toFixed(2);
    const svg = svgElement('svg', { id: 'footprint-map', viewBox: '0 0 ' + width + ' ' + height,
                                    role: 'img', 'aria-label': 'Map of the building footprints' });
    for (const b of buildings) {
      const id = b.attributes.building_id;
      let d = '';
      for (const polygon of b.footprint)
        for (const ring of polygon)
          d += 'M' + ring.map(([x, y]) => sx(x) + ' ' + sy(y)).join('L') + 'Z';
      const path = svgElement('path', { class: 'footprint', d, fill: buildingColor(b),
                                        'data-building-id': String(id) });
      const h = b.attributes.height;
      path.appendChild(svgElement('title', {}, 'Building ' + id + (finite(h) ? ': ' + h.toFixed(1) + ' m' : '') +
                                               (b.attributes.quality ? ', ' + b.attributes.quality : '')));
      path.addEventListener('click', () => select(id, true));
      mapPaths.set(id, path);
      svg.appendChild(path);
    }
    if (surveyArea.length) {
      let d = '';
      for (const polygon of surveyArea)
        for (const ring of polygon) d += 'M' + ring.map(([x, y]) => sx(x) + ' ' + sy(y)).join('L') + 'Z';
      const outline = svgElement('path', { class: 'survey-area', d });
      outline.appendChild(svgElement('title', {}, 'Survey area'));
      svg.appendChild(outline);
    }
    // Scale bar, bottom left; grid north, top right.
    const bar = niceLength(spanX / 4);
    const barY = height - 16, barX = pad;
    svg.appendChild(svgElement('rect', { x: barX, y: barY - 6, width: (bar * scale).toFixed(2), height: 6,
                                         fill: '#1d2433' }));
    svg.appendChild(svgElement('text', { x: barX + bar * scale + 8, y: barY, 'font-size': 12 }, bar + ' m'));
    const arrow = svgElement('g', { transform: 'translate(' + (width - 24) + ',' + 14 + ')' });
    arrow.appendChild(svgElement('path', { d: 'M0 0 L7 20 L0 15 L-7 20 Z', fill: '#1d2433' }));
    arrow.appendChild(svgElement('text', { x: 0, y: 34, 'font-size': 11, 'text-anchor': 'middle' }, 'N'));
    svg.appendChild(arrow);
    container.appendChild(svg);
    renderToggle();
    renderLegend();
  }

  // Colour by height or by quality: the map, the table's swatches and the legend follow.
  function renderToggle() {
    const toggle = document.getElementById('colour-toggle');
    for (const [mode, label] of [['height', 'Height'], ['quality', 'Quality']]) {
      const button = element('button', { type: 'button', 'data-colour-by': mode,
                                         'aria-pressed': String(mode === colourBy) }, label);
      button.addEventListener('click', () => {
        colourBy = mode;
        for (const other of toggle.children) other.setAttribute('aria-pressed', String(other === button));
        for (const b of buildings) {
          const id = b.attributes.building_id;
          if (mapPaths.has(id)) mapPaths.get(id).setAttribute('fill', buildingColor(b));
          if (swatches.has(id)) swatches.get(id).style.background = buildingColor(b);
        }
        document.getElementById('map-title').textContent = 'Footprints by ' + mode;
        renderLegend();
      });
      toggle.appendChild(button);
    }
  }

  function renderLegend() {
    const container = document.getElementById('legend');
    container.replaceChildren();
    if (colourBy === 'quality') {
      const svg = svgElement('svg', { id: 'quality-legend', viewBox: '0 0 420 24', width: 420, height: 24 });
      let x = 0;
      for (const [grade, colour] of Object.entries(QUALITY_COLORS)) {
        svg.appendChild(svgElement('rect', { x, y: 5, width: 14, height: 14, fill: colour, stroke: '#5b6577', 'stroke-width': 0.5 }));
        svg.appendChild(svgElement('text', { x: x + 20, y: 17, 'font-size': 12 }, grade));
        x += 110;
      }
      container.appendChild(svg);
      return;
    }
    const width = 420, barWidth = 300;
    const svg = svgElement('svg', { id: 'height-legend', viewBox: '0 0 ' + width + ' 46', width: width,
                                    height: 46 });
    const gradient = svgElement('linearGradient', { id: 'height-ramp' });
    for (let i = 0; i <= 10; ++i)
      gradient.appendChild(svgElement('stop', { offset: i * 10 + '%', 'stop-color': rampColor(i / 10) }));
    const defs = svgElement('defs');
    defs.appendChild(gradient);
    svg.appendChild(defs);
    svg.appendChild(svgElement('text', { x: 0, y: 16, 'font-size': 12 }, 'Height (m)'));
    svg.appendChild(svgElement('rect', { x: 80, y: 4, width: barWidth, height: 14, fill: 'url(#height-ramp)',
                                         stroke: '#5b6577', 'stroke-width': 0.5 }));
    for (let i = 0; i <= 4; ++i) {
      const x = 80 + (barWidth * i) / 4;
      const value = heightMin + ((heightMax - heightMin) * i) / 4;
      svg.appendChild(svgElement('line', { x1: x, x2: x, y1: 18, y2: 23, stroke: '#5b6577' }));
      svg.appendChild(svgElement('text', { x, y: 36, 'font-size': 11, 'text-anchor': 'middle' }, value.toFixed(1)));
    }
    container.appendChild(svg);
  }

  function renderHistogram(containerId, name, label) {
    const container = document.getElementById(containerId);
    const values = buildings.map((b) => b.attributes[name]).filter(finite);
    container.appendChild(element('h2', {}, label));
    if (!values.length) {
      container.appendChild(element('p', { class: 'empty' }, 'No values.'));
      return;
    }
    const bins = Math.min(20, Math.max(1, Math.ceil(Math.log2(values.length)) + 1));
    const low = Math.min(...values), high = Math.max(...values);
    const step = high > low ? (high - low) / bins : 1;
    const counts = new Array(bins).fill(0);
    for (const v of values) counts[Math.min(bins - 1, Math.floor((v - low) / step))] += 1;
    const width = 460, height = 200, left = 36, bottom = 34, top = 10, right = 26;
    const plotW = width - left - right, plotH = height - top - bottom;
    const maxCount = Math.max(...counts);
    const svg = svgElement('svg', { class: 'histogram', viewBox: '0 0 ' + width + ' ' + height,
                                    'data-attribute': name });
    counts.forEach((count, i) => {
      const h = (count / maxCount) * plotH;
      const bar = svgElement('rect', { class: 'bar', x: (left + (i * plotW) / bins + 1).toFixed(2),
                                       y: (top + plotH - h).toFixed(2), width: Math.max(1, plotW / bins - 2).toFixed(2),
                                       height: h.toFixed(2) });
      bar.appendChild(svgElement('title', {}, (low + i * step).toFixed(1) + ' \u2013 ' +
                                               (low + (i + 1) * step).toFixed(1) + ': ' + count));
      svg.appendChild(bar);
    });
    svg.appendChild(svgElement('line', { class: 'axis', x1: left, x2: left + plotW, y1: top + plotH, y2: top + plotH }));
    svg.appendChild(svgElement('line', { class: 'axis', x1: left, x2: left, y1: top, y2: top + plotH }));
    svg.appendChild(svgElement('text', { x: left - 6, y: top + 10, 'font-size': 11, 'text-anchor': 'end' }, String(maxCount)));
    svg.appendChild(svgElement('text', { x: left - 6, y: top + plotH, 'font-size': 11, 'text-anchor': 'end' }, '0'));
    const ticks = Math.min(bins, 5);
    for (let i = 0; i <= ticks; ++i) {
      const x = left + (i * plotW) / ticks;
      svg.appendChild(svgElement('text', { x, y: top + plotH + 15, 'font-size': 11, 'text-anchor': 'middle' },
                                 (low + ((high > low ? high - low : bins) * i) / ticks).toFixed(1)));
    }
    svg.appendChild(svgElement('text', { x: left + plotW / 2, y: height - 2, 'font-size': 11,
                                         'text-anchor': 'middle' }, 'buildings per bin'));
    container.appendChild(svg);
  }

  function renderTable() {
    const table = document.getElementById('inventory-table');
    const head = element('thead'), body = element('tbody');
    const headRow = element('tr');
    const columns = data.columns;
    let sortColumn = null, ascending = true;
    for (const column of columns) {
      const th = element('th', { 'data-column': column.name, title: column.description,
                                 class: column.type === 'text' ? 'text' : '' }, column.name);
      th.addEventListener('click', () => {
        ascending = sortColumn === column.name ? !ascending : true;
        sortColumn = column.name;
        for (const other of headRow.children) other.removeAttribute('aria-sort');
        th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
        fill();
      });
      headRow.appendChild(th);
    }
    head.appendChild(headRow);
    table.appendChild(head);
    table.appendChild(body);

    function compare(a, b) {
      const va = a.attributes[sortColumn], vb = b.attributes[sortColumn];
      const missingA = va === null || va === undefined, missingB = vb === null || vb === undefined;
      if (missingA || missingB) return missingA === missingB ? 0 : missingA ? 1 : -1;
      const order = typeof va === 'number' && typeof vb === 'number' ? va - vb : String(va).localeCompare(String(vb));
      return ascending ? order : -order;
    }
    function fill() {
      const sorted = sortColumn ? buildings.slice().sort(compare) : buildings;
      body.replaceChildren();
      for (const b of sorted) {
        const id = b.attributes.building_id;
        let row = tableRows.get(id);
        if (!row) {
          row = element('tr', { 'data-building-id': String(id) });
          for (const column of columns) {
            const cell = element('td', { class: column.type === 'text' ? 'text' : '' });
            const text = document.createTextNode(formatCell(b.attributes[column.name], column));
            if (column.name === 'building_id') {
              const swatch = element('span', { class: 'swatch' });
              swatch.style.background = buildingColor(b);
              swatches.set(id, swatch);
              cell.appendChild(swatch);
            }
            if (column.name === 'building_id' && b.mesh) {
              const link = element('a', { href: b.mesh, title: 'Mesh of building ' + id });
              link.appendChild(text);
              cell.appendChild(link);
            } else {
              cell.appendChild(text);
            }
            row.appendChild(cell);
          }
          row.addEventListener('mouseenter', () => select(id, false));
          tableRows.set(id, row);
        }
        body.appendChild(row);
      }
    }
    fill();
    if (!buildings.length) {
      const row = element('tr');
      row.appendChild(element('td', { colspan: String(columns.length), class: 'text empty' }, 'No buildings.'));
      body.appendChild(row);
    }
  }

  renderHeader();
  renderSummary();
  renderMetrics();
  renderMap();
  renderHistogram('height-histogram', 'height', 'Height (m)');
  renderHistogram('area-histogram', 'footprint_area_m2', 'Footprint area (m\u00b2)');
  renderTable();
  renderSkippedFootprints();
  checkMetricsLayout();
})();
)JS";

std::string escapeHtml(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

}  // namespace

std::string reportPage(const std::string& title, const std::string& data_json) {
  const std::string safe_title = escapeHtml(title);
  return std::string("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n") +
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         safe_title + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<header><h1>" +
         safe_title + "</h1><div class=\"meta\" id=\"meta\"></div></header>\n" +
         "<section class=\"card\"><h2>Summary</h2><div class=\"figures\" id=\"summary\"></div></section>\n" +
         "<section class=\"card\" id=\"metrics-card\" hidden><h2>Evaluation</h2>"
         "<div class=\"metrics\" id=\"metrics\"></div></section>\n" +
         "<div class=\"row\">\n<section class=\"card\"><h2><span id=\"map-title\">Footprints by height</span>"
         "<span class=\"toggle\" id=\"colour-toggle\"></span></h2><div id=\"map\"></div>"
         "<div id=\"legend\"></div><p class=\"note\">Map in the output CRS; heights above ground, "
         "areas and volumes in true ground metres; dashed: the survey area.</p></section>\n"
         "<div><section class=\"card\" id=\"height-histogram\"></section>"
         "<section class=\"card\" id=\"area-histogram\"></section></div>\n</div>\n" +
         "<section class=\"card\"><h2>Buildings</h2><p class=\"note\">Click a column to sort; "
         "ground_z and roof_z_* are heights of the CRS's vertical (ellipsoidal for UTM); a building id links "
         "to its mesh where the meshes were exported beside the report.</p>"
         "<div class=\"table-wrap\"><table id=\"inventory-table\"></table></div></section>\n" +
         "<section class=\"card\" id=\"skipped-card\" hidden><h2>Official footprints without a building</h2>"
         "<div class=\"table-wrap\"><table id=\"skipped-table\"></table></div></section>\n" +
         "<script type=\"application/json\" id=\"inventory-data\">" + data_json + "</script>\n" +
         "<script>" + kScript + "</script>\n</body>\n</html>\n";
}

}  // namespace aerial_lift
