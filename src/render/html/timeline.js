'use strict';
// timeline.js: the §6.1 timeline as SVG — one row per flow, one column per version, the op
// glyphs in their colours, each flow's life as a line in its colour, and a curve from a
// template's row to each copy made of it.

const kSvg = 'http://www.w3.org/2000/svg';

function svgElement(name, attributes, parent) {
  const e = document.createElementNS(kSvg, name);
  for (const [k, v] of Object.entries(attributes || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// What a cell shows, most telling first (as the terminal timeline ranks them): a part's birth
// or death outranks a resize, which outranks a move.
const kCellRank = ['translated', 'rotated', 'polycount_increased', 'polycount_decreased',
  'reshaped', 'size_increased', 'size_decreased', 'duplicated', 'instanced', 'repeated_copy',
  'added', 'deleted'];

const kCopyOps = new Set(['duplicated', 'instanced', 'repeated_copy']);

// history: the page's model (page.js). rows: [{flow, folded, events}], events as indices into
// history.events. Calls onVersion(v) / onFlow(id) on a click. Returns {select(v, flow)}.
function drawTimeline(container, history, rows, summary, onVersion, onFlow) {
  container.textContent = '';
  const cell = 28, rowHeight = 20, label = 200, head = 120;
  const versions = history.versions;
  const width = label + versions.length * cell + 10;
  const height = head + rows.length * rowHeight + (summary ? rowHeight : 0) + 6;
  const svg = svgElement('svg', { width, height, viewBox: `0 0 ${width} ${height}` }, container);
  const x = v => label + v * cell + cell / 2;
  const y = r => head + r * rowHeight + rowHeight / 2;

  // Columns: a click target the whole height, the commit on top, turned.
  const columns = versions.map((ver, v) => {
    const g = svgElement('g', { class: 'column', 'data-version': v }, svg);
    svgElement('rect', { x: label + v * cell, y: 0, width: cell, height }, g);
    const f = ver.frame;
    const text = svgElement('text', { x: 0, y: 0, transform: `translate(${x(v) + 4},${head - 6}) rotate(-72)` }, g);
    text.textContent = [f.short || f.name, f.subject].filter(Boolean).join(' ').slice(0, 17);
    svgElement('title', {}, g).textContent = [f.short || f.name, f.subject, f.author, f.date].filter(Boolean).join('\n');
    g.addEventListener('click', () => onVersion(v));
    return g;
  });

  const rowOf = new Map();  // flow id -> row index, folded instances on their template's row
  rows.forEach((row, r) => {
    rowOf.set(row.flow, r);
    for (const f of row.folded) rowOf.set(f, r);
  });
  const rowGroups = rows.map((row, r) => {
    const g = svgElement('g', { class: 'row', 'data-flow': row.flow }, svg);
    svgElement('rect', { x: 0, y: head + r * rowHeight, width, height: rowHeight }, g);
    const colour = history.flowColour(row.flow);
    svgElement('rect', { x: 6, y: y(r) - 5, width: 10, height: 10, rx: 2, fill: colour }, g);
    const text = svgElement('text', { x: 22, y: y(r) + 4 }, g);
    text.textContent = history.partLabel(row.flow).slice(0, 22) + (row.folded.length ? ` +${row.folded.length} inst.` : '');
    // The part's life: a line over the versions it is in.
    const present = versions.map(ver => history.flowsIn(ver.k).has(row.flow));
    for (let v = 0; v < versions.length; ++v) {
      if (!present[v]) continue;
      let end = v;
      while (end + 1 < versions.length && present[end + 1]) ++end;
      svgElement('line', { x1: x(v) - (v === end ? 3 : 0), x2: x(end) + (v === end ? 3 : 0), y1: y(r), y2: y(r),
        stroke: colour, 'stroke-width': 4, 'stroke-linecap': 'round', opacity: 0.55 }, g);
      v = end;
    }
    // A click on a cell picks that version too.
    g.addEventListener('click', e => {
      const v = Math.floor((e.clientX - svg.getBoundingClientRect().left - label) / cell);
      if (v >= 0 && v < versions.length) onVersion(v);
      onFlow(row.flow);
    });
    return g;
  });

  // Glyphs: per cell the most telling op; copies get a curve from their template's row.
  const best = new Map();
  rows.forEach((row, r) => {
    for (const i of row.events) {
      const e = history.events[i], v = history.versionOfFrame(e.frame);
      if (v < 0) continue;
      const key = r + ',' + v, rank = kCellRank.indexOf(e.op);
      if (rank < 0) continue;
      if (!best.has(key) || best.get(key).rank < rank) best.set(key, { rank, e, r, v });
      const from = rowOf.get(e.template_flow);
      if (kCopyOps.has(e.op) && from !== undefined && from !== r) {
        const x0 = x(v) - 2, y0 = y(from), y1 = y(r), bend = Math.min(cell * 0.9, 6 + Math.abs(y1 - y0) / 4);
        svgElement('path', { class: 'copy', d: `M${x0},${y0} C${x0 - bend},${y0} ${x0 - bend},${y1} ${x0},${y1}`,
          stroke: history.opColour(e.op) }, svg);
      }
    }
  });
  for (const { e, r, v } of best.values()) {
    const t = svgElement('text', { class: 'glyph', x: x(v), y: y(r), fill: history.opColour(e.op),
      'data-op': e.op }, rowGroups[r]);
    t.textContent = history.glyph(e.op);
  }
  if (summary) {
    const t = svgElement('text', { class: 'summary', x: 22, y: y(rows.length) + 4 }, svg);
    t.textContent = summary;
  }

  return {
    select(version, flow) {
      columns.forEach((g, v) => g.classList.toggle('selected', v === version));
      rowGroups.forEach((g, r) => g.classList.toggle('selected', flow !== 0 && rows[r].flow === flow));
    },
  };
}
