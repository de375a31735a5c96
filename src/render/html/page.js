'use strict';
// page.js: the page itself — the history read from the embedded data, the selected version and
// part, the view's scenes (the step's changes on the model; §6's blend from one version to the
// next), the slider and play button, the blame beside the view, and window.meshlog for tests.

function decodeBase64(text) {
  const s = atob(text), bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
  return bytes.buffer;
}

function rgb(hex) {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

function mix(a, b, t) { return a.map((v, i) => v + (b[i] - v) * t); }

const kGrey = [0.8, 0.81, 0.83];
const kMoveOps = new Set(['translated', 'rotated']);

// The embedded log (the --format=json document) and page data, with the look-ups the page needs.
class History {
  constructor(data) {
    const log = data.log, page = data.page;
    Object.assign(this, { log, page, frames: log.frames, events: log.events, flows: log.flows });
    this.keyOfFrame = new Map(page.keyframes.map((f, k) => [f, k]));
    this.versions = [];
    page.keyframes.forEach((f, k) => {
      if (!log.frames[f].context) this.versions.push({ k, frame: this.frameInfo(f) });
    });
    this.versionOfKey = new Map(this.versions.map((v, i) => [v.k, i]));
    // Per keyframe: component -> flow id, and flow id -> component.
    this.flowOf = page.parts.map(parts => parts.map(() => 0));
    this.componentOf = page.parts.map(() => new Map());
    for (const flow of log.flows)
      for (const [frame, c] of flow.components) {
        const k = this.keyOfFrame.get(frame);
        if (k === undefined || c >= this.flowOf[k].length) continue;
        this.flowOf[k][c] = flow.id;
        this.componentOf[k].set(flow.id, c);
      }
    this.stepEventsOf = page.keyframes.map(() => []);
    for (const e of log.events) {
      const k = this.keyOfFrame.get(e.frame);
      if (k !== undefined) this.stepEventsOf[k].push(e);
    }
    // The page draws in a unit of its own: the model's box centred at 0, its diagonal 1.
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (const s of page.surfaces)
      for (let a = 0; a < 3; ++a) {
        lo[a] = Math.min(lo[a], s.min[a]);
        hi[a] = Math.max(hi[a], s.min[a] + s.size[a]);
      }
    if (!page.surfaces.length) lo = hi = [0, 0, 0];
    this.centre = Vec3.scale(Vec3.add(lo, hi), 0.5);
    this.unit = Math.hypot(...Vec3.sub(hi, lo)) || 1;
  }

  frameInfo(f) {
    const fr = this.frames[f];
    return { index: f, name: fr.name, short: fr.commit ? fr.commit.slice(0, 7) : fr.name,
      subject: fr.subject || '', author: (fr.author || '').replace(/ <.*>$/, ''),
      date: (fr.date || '').slice(0, 10) };
  }

  toWorld(p) { return Vec3.scale(Vec3.sub(p, this.centre), 1 / this.unit); }
  flowColour(id) { const c = this.page.colours.flows; return c[id % c.length]; }
  opColour(op) { return this.page.colours.ops[op] || '#808080'; }
  glyph(op) { return this.page.colours.glyphs[op] || '?'; }
  partLabel(id) {
    const f = this.flows[id - 1];
    return `part ${id}` + (f && f.name ? ` "${f.name}"` : '');
  }
  flowsIn(k) { return new Set(this.componentOf[k].keys()); }
  versionOfFrame(frame) {
    const k = this.keyOfFrame.get(frame);
    return k === undefined || !this.versionOfKey.has(k) ? -1 : this.versionOfKey.get(k);
  }
  // The keyframe the step into keyframe k is computed against, -1 for none.
  stepFrom(k) {
    const from = this.frames[this.page.keyframes[k]].step_from;
    return from === null || from === undefined ? -1 : this.keyOfFrame.get(from) ?? -1;
  }
}

// The view's content: each surface uploaded once; scenes are lists of draws (viewer.js).
class Scenes {
  constructor(history, viewer) {
    this.h = history;
    this.viewer = viewer;
    const I = Mat4.identity();
    this.identity = I;
    this.surfaces = history.page.surfaces.map(s => {
      const q = new Uint16Array(decodeBase64(s.points)), p = new Float32Array(q.length);
      const lo = history.toWorld(s.min), k = 1 / history.unit;
      for (let i = 0; i < q.length; ++i) p[i] = lo[i % 3] + q[i] / 65535 * s.size[i % 3] * k;
      const bytes = decodeBase64(s.triangles);
      const t = s.wide ? new Uint32Array(bytes) : new Uint16Array(bytes);
      return { mesh: viewer.upload(p, t), lo, hi: history.toWorld(Vec3.add(s.min, s.size)) };
    });
  }

  part(k, c) { return this.h.page.parts[k][c]; }
  surfaceOf(k, c) { return this.surfaces[this.part(k, c).surface]; }
  centroid(k, c) { return this.h.toWorld(this.part(k, c).centroid); }

  solid(k, c, colour, alpha = 1, matrix = this.identity, pick = 0) {
    return { mesh: this.surfaceOf(k, c).mesh, matrix, colour: [...colour, alpha], lines: false, pick };
  }

  partBox(k, c, hex) {
    const s = this.surfaceOf(k, c), pad = 0.004;
    return this.viewer.boxDraw(Vec3.add(s.lo, [-pad, -pad, -pad]), Vec3.add(s.hi, [pad, pad, pad]),
      [...rgb(hex), 1]);
  }

  flowColour(id, selected) {
    const c = rgb(this.h.flowColour(id));
    return selected && selected !== id ? mix(c, kGrey, 0.8) : c;
  }

  // Version k with the changes of the step into it: added and copied parts boxed in their op's
  // colour, deleted ones as a red ghost of the version before, moved and turned ones with a
  // ghost at the old place, reshaped regions boxed.
  version(k, selected, changes = true) {
    const h = this.h, draws = [];
    h.flowOf[k].forEach((f, c) => draws.push(this.solid(k, c, this.flowColour(f, selected), 1,
      this.identity, f)));
    if (!changes) return draws;
    const old = h.stepFrom(k);
    for (const e of h.stepEventsOf[k]) {
      const c = h.componentOf[k].get(e.flow), oc = old >= 0 ? h.componentOf[old].get(e.flow) : undefined;
      const colour = h.opColour(e.op);
      if (e.op === 'deleted' && oc !== undefined) {
        draws.push(this.solid(old, oc, rgb(colour), 0.3), this.partBox(old, oc, colour));
      } else if (kMoveOps.has(e.op) && oc !== undefined && c !== undefined) {
        draws.push(this.solid(old, oc, this.flowColour(e.flow, selected), 0.28),
          this.partBox(old, oc, colour), this.partBox(k, c, colour));
      } else if ((e.regions || []).length) {
        for (const r of e.regions)
          draws.push(this.viewer.boxDraw(h.toWorld(r.box[0]), h.toWorld(r.box[1]), [...rgb(colour), 1]));
      } else if (c !== undefined && e.op !== 'translated' && e.op !== 'model_transformed') {
        draws.push(this.partBox(k, c, colour));
      }
    }
    return draws;
  }

  // The old side of a step for side by side: the parts that the step deletes, moves or changes
  // boxed in their op's colour.
  before(k, selected) {
    const h = this.h, old = h.stepFrom(k);
    if (old < 0) return [];
    const draws = this.version(old, selected, false);
    for (const e of h.stepEventsOf[k]) {
      const oc = h.componentOf[old].get(e.flow);
      if (oc !== undefined && e.op !== 'model_transformed') draws.push(this.partBox(old, oc, h.opColour(e.op)));
    }
    return draws;
  }

  // §6's playback: keyframe k's step from its base at time t in [0, 1] — moved and turned parts
  // carried along, added ones fading in, deleted ones out, other changes cross-faded.
  blend(k, t, selected) {
    const h = this.h, old = h.stepFrom(k), draws = [];
    if (old < 0) return this.version(k, selected, false).map(d => ({ ...d, colour: [...d.colour.slice(0, 3), t] }));
    const byFlow = new Map();
    for (const e of h.stepEventsOf[k]) {
      if (!byFlow.has(e.flow)) byFlow.set(e.flow, []);
      byFlow.get(e.flow).push(e);
    }
    h.flowOf[k].forEach((f, c) => {
      const colour = this.flowColour(f, selected), oc = h.componentOf[old].get(f);
      if (oc === undefined) return draws.push(this.solid(k, c, colour, t));
      if (this.part(old, oc).surface === this.part(k, c).surface) return draws.push(this.solid(k, c, colour, 1, this.identity, f));
      const events = byFlow.get(f) || [], moves = events.filter(e => kMoveOps.has(e.op));
      if (!moves.length) return draws.push(this.solid(old, oc, colour, 1 - t), this.solid(k, c, colour, t));
      const from = this.centroid(old, oc), to = this.centroid(k, c);
      let m = Mat4.translation(Vec3.scale(from, -1));
      const turn = moves.find(e => e.op === 'rotated');
      if (turn) m = Mat4.multiply(Mat4.rotation(turn.rotation.axis, t * turn.rotation.degrees * Math.PI / 180), m);
      m = Mat4.multiply(Mat4.translation(Vec3.lerp(from, to, t)), m);
      if (moves.length === events.length) return draws.push(this.solid(old, oc, colour, 1, m, f));
      draws.push(this.solid(old, oc, colour, 1 - t, m), this.solid(k, c, colour, t));
    });
    h.flowOf[old].forEach((f, oc) => {
      if (!h.componentOf[k].has(f)) draws.push(this.solid(old, oc, this.flowColour(f, selected), 1 - t));
    });
    return draws;
  }
}

function element(name, text, parent, className) {
  const e = document.createElement(name);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  if (parent) parent.appendChild(e);
  return e;
}

function swatch(hex, parent) {
  const s = element('span', undefined, parent, 'swatch');
  s.style.background = hex;
  return s;
}

function commitText(f) {
  return [f.short, f.subject, f.author && `(${f.author}${f.date ? ', ' + f.date : ''})`].filter(Boolean).join(' ');
}

const kOpWords = {
  added: 'added', deleted: 'deleted', duplicated: 'duplicated', instanced: 'instanced',
  repeated_copy: 'repeated copy', translated: 'moved', rotated: 'turned',
  polycount_increased: 'refined', polycount_decreased: 'coarsened', size_increased: 'grown',
  size_decreased: 'shrunk', reshaped: 'reshaped', model_transformed: 'model transformed',
};

function main() {
  const data = JSON.parse(document.getElementById('meshlog-data').textContent);
  const h = new History(data), page = data.page;
  document.getElementById('title').textContent = page.title || 'git meshlog';
  document.title = (page.title || 'git meshlog') + ' — git meshlog';
  const note = [`${h.versions.length} version${h.versions.length === 1 ? '' : 's'}`, `${h.flows.length} parts`];
  // Versions that could not be read are in the log's frames but not on the slider: say so.
  const unread = h.frames.filter(f => f.status !== 'ok' && f.status !== 'deleted' && !f.context);
  if (unread.length)
    note.push(`not shown, not readable: ${unread.map(f => `${f.commit ? f.commit.slice(0, 7) : f.name} (${f.status})`).join(', ')}`);
  if (page.decimated)
    note.push(`display copy decimated: ${page.triangles.toLocaleString('en')} of ${page.source_triangles.toLocaleString('en')} distinct triangles shown`);
  document.getElementById('note').textContent = note.join(' · ');
  const legend = document.getElementById('legend');
  for (const op of ['added', 'deleted', 'duplicated', 'translated', 'rotated', 'size_increased', 'reshaped', 'polycount_increased']) {
    const s = element('span', `${h.glyph(op)} ${kOpWords[op]}`, legend);
    s.style.color = h.opColour(op);
  }

  const canvas = document.getElementById('view');
  const viewer = new Viewer(canvas);
  viewer.camera.up = page.up;
  const scenes = new Scenes(h, viewer);
  viewer.fit([0, 0, 0], 0.5);
  const state = { version: h.versions.length - 1, flow: 0, t: 0, playing: false,
    layout: page.diff ? 'overlay' : 'single', expanded: !page.compress };
  const slider = document.getElementById('slider');
  slider.max = Math.max(0, h.versions.length - 1);

  function currentScenes() {
    if (!h.versions.length) return [[]];
    const k = h.versions[state.version].k;
    if (state.t > 0 && state.version + 1 < h.versions.length)
      return [scenes.blend(h.versions[state.version + 1].k, state.t, state.flow)];
    if (state.layout === 'side') return [scenes.before(k, state.flow), scenes.version(k, state.flow, false)];
    return [scenes.version(k, state.flow)];
  }

  let timeline = null;
  function drawRows() {
    let rows = page.rows, summary = '';
    if (state.expanded && page.compress) {
      rows = h.flows.map(f => ({ flow: f.id, folded: [],
        events: h.events.map((e, i) => e.flow === f.id ? i : -1).filter(i => i >= 0) }));
    } else if (!state.expanded) {
      // Unchanged parts are summed up in one line, except a template a shown copy came from.
      const templates = new Set();
      for (const r of rows) for (const i of r.events) if (h.events[i].template_flow) templates.add(h.events[i].template_flow);
      const shown = rows.filter(r => r.events.length || templates.has(r.flow));
      const hidden = rows.length - shown.length;
      if (hidden) summary = `(${hidden} part${hidden === 1 ? '' : 's'} unchanged throughout)`;
      rows = shown;
    }
    const expand = document.getElementById('expand');
    expand.textContent = state.expanded ? 'compress rows' : 'all rows';
    expand.hidden = !page.compress && !state.expanded ? true : false;
    timeline = drawTimeline(document.getElementById('timeline'), h, rows, summary,
      v => selectVersion(v), f => selectFlow(f));
    timeline.select(state.version, state.flow);
  }

  function showVersion() {
    const box = document.getElementById('version-info');
    box.textContent = '';
    if (!h.versions.length) return;
    const v = h.versions[state.version];
    element('div', commitText(v.frame), box);
    const ops = element('div', undefined, box, 'ops');
    // As the log counts them: a copy's `translated` is its offset from the template, no move.
    const counts = new Map(), copies = new Set();
    for (const e of h.stepEventsOf[v.k]) if (kCopyOps.has(e.op)) copies.add(e.flow);
    for (const e of h.stepEventsOf[v.k])
      if (!(e.op === 'translated' && copies.has(e.flow)))
        counts.set(e.op, (counts.get(e.op) || 0) + 1);
    if (h.stepFrom(v.k) < 0) element('span', 'first version', ops);
    else if (!counts.size) element('span', 'no part changed', ops);
    for (const [op, n] of counts) {
      const s = element('span', `${h.glyph(op)} ${n} ${kOpWords[op]}`, ops);
      s.style.color = h.opColour(op);
    }
    document.getElementById('slider-label').textContent = `${state.version + 1}/${h.versions.length} ${v.frame.short}`;
  }

  function showPart() {
    const box = document.getElementById('part-info');
    box.textContent = '';
    if (!state.flow) {
      element('p', 'Click a part in the view or a row of the timeline.', box, 'hint');
      return;
    }
    const f = state.flow, heading = element('h2', undefined, box);
    swatch(h.flowColour(f), heading);
    heading.appendChild(document.createTextNode(h.partLabel(f)));
    const dl = element('dl', undefined, box), b = page.blame[f];
    if (b) {
      element('dt', 'came in', dl);
      let how = commitText(h.frameInfo(b.added));
      if (b.template) how += ` as ${b.op === 'repeated_copy' ? 'a repeated copy' : b.op === 'instanced' ? 'an instance' : 'a duplicate'} of part ${b.template}`;
      element('dd', how, dl);
      element('dt', 'last changed', dl);
      element('dd', b.changed === null ? 'never changed' : `${commitText(h.frameInfo(b.changed))}: ${b.ops.map(o => kOpWords[o]).join(', ')}`, dl);
    }
    const life = h.flows[f - 1] && h.flows[f - 1].life_span;
    if (life) {
      element('dt', 'in versions', dl);
      element('dd', `${h.frameInfo(life[0]).short} … ${h.frameInfo(life[1]).short}`, dl);
    }
    if (h.versions.length) {
      const k = h.versions[state.version].k;
      const mine = h.stepEventsOf[k].filter(e => e.flow === f);
      const copied = mine.some(e => kCopyOps.has(e.op));
      const ops = mine.filter(e => !(copied && e.op === 'translated')).map(e => kOpWords[e.op]);
      element('dt', 'in this step', dl);
      element('dd', !h.componentOf[k].has(f) && !ops.length ? 'not in this version' : ops.length ? ops.join(', ') : 'unchanged', dl);
    }
  }

  function render() {
    viewer.draw(currentScenes());
  }
  function update() {
    slider.value = state.version;
    showVersion();
    showPart();
    if (timeline) timeline.select(state.version, state.flow);
    render();
  }
  function selectVersion(v) {
    state.version = Math.max(0, Math.min(h.versions.length - 1, v));
    state.t = 0;
    update();
  }
  function selectFlow(f) {
    state.flow = state.flow === f ? 0 : f;
    update();
  }

  let last = 0;
  function frame(now) {
    if (!state.playing) return;
    state.t += Math.min(0.1, (now - last) / 1000) / 1.2;  // 1.2 s per step
    last = now;
    if (state.t >= 1) {
      state.t = 0;
      state.version += 1;
      if (state.version >= h.versions.length - 1) {
        state.version = h.versions.length - 1;
        return stop();
      }
      update();
    } else {
      render();
    }
    requestAnimationFrame(frame);
  }
  function stop() {
    state.playing = false;
    state.t = 0;
    document.getElementById('play').textContent = '▶';
    update();
  }
  function play() {
    if (state.playing) return stop();
    if (h.versions.length < 2) return;
    if (state.version >= h.versions.length - 1) state.version = 0;
    state.playing = true;
    document.getElementById('play').textContent = '❚❚';
    update();
    last = performance.now();
    requestAnimationFrame(frame);
  }

  slider.addEventListener('input', () => {
    if (state.playing) stop();
    selectVersion(Number(slider.value));
  });
  document.getElementById('play').addEventListener('click', play);
  document.getElementById('fit').addEventListener('click', fit);
  function fit() {
    // The shown version's parts, or the whole history when it has none.
    const k = h.versions.length ? h.versions[state.version].k : -1;
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    if (k >= 0) h.page.parts[k].forEach((_, c) => {
      const s = scenes.surfaceOf(k, c);
      for (let a = 0; a < 3; ++a) { lo[a] = Math.min(lo[a], s.lo[a]); hi[a] = Math.max(hi[a], s.hi[a]); }
    });
    if (!(lo[0] <= hi[0])) viewer.fit([0, 0, 0], 0.5);
    else viewer.fit(Vec3.scale(Vec3.add(lo, hi), 0.5), Math.hypot(...Vec3.sub(hi, lo)) / 2);
    render();
  }
  const upButton = document.getElementById('up');
  const showUp = () => { upButton.textContent = viewer.camera.up === 'z' ? 'y up' : 'z up'; };
  showUp();
  upButton.addEventListener('click', () => {
    viewer.camera.up = viewer.camera.up === 'z' ? 'y' : 'z';
    showUp();
    render();
  });
  const layout = document.getElementById('layout');
  layout.hidden = !page.diff;
  layout.addEventListener('click', () => {
    state.layout = state.layout === 'side' ? 'overlay' : 'side';
    layout.textContent = state.layout === 'side' ? 'overlay' : 'side by side';
    render();
  });
  document.getElementById('expand').addEventListener('click', () => {
    state.expanded = !state.expanded;
    drawRows();
  });
  document.addEventListener('keydown', e => {
    if (e.target.tagName === 'INPUT' && e.key !== ' ') return;
    if (e.key === ' ') { e.preventDefault(); play(); }
    else if (e.key === 'ArrowLeft') selectVersion(state.version - 1);
    else if (e.key === 'ArrowRight') selectVersion(state.version + 1);
    else if (e.key === 'f' || e.key === 'F') fit();
  });
  viewer.attachControls(render, (x, y) => {
    const id = viewer.pick(currentScenes(), x, y);
    if (id) selectFlow(id);
    else if (state.flow) selectFlow(state.flow);  // a click on nothing clears the selection
  });
  window.addEventListener('resize', render);
  drawRows();
  update();

  // For tests and the curious: the state, and where a point of the model (file units) is drawn.
  window.meshlog = { state, history: h, viewer, selectVersion, selectFlow, play,
    project: (p, side = 0) => viewer.project(h.toWorld(p), side, currentScenes().length),
    pick: (x, y) => viewer.pick(currentScenes(), x, y), ready: true };
}

try {
  main();
} catch (e) {
  document.getElementById('note').textContent = 'cannot show the model: ' + e.message;
  console.error(e);
}
