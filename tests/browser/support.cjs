// Shared by the browser tests: throwaway repositories of box models written by code (so the
// tests know where every part is), the page opened in headless chromium with every network
// request refused and counted, and pixel checks on the view.
'use strict';
const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const puppeteer = require('puppeteer-core');

const binary = process.env.MESHLOG_BINARY;
const work = process.env.MESHLOG_WORK;

// An axis-aligned box as OBJ text: 8 points from `base` + 1, 12 triangles, outward winding.
function objBox(centre, size, base) {
  const [cx, cy, cz] = centre, h = size.map(s => s / 2);
  let out = '';
  for (let i = 0; i < 8; ++i)
    out += `v ${cx + (i & 1 ? h[0] : -h[0])} ${cy + (i & 2 ? h[1] : -h[1])} ${cz + (i & 4 ? h[2] : -h[2])}\n`;
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  for (const [a, b, c, d] of quads)
    out += `f ${base + a} ${base + b} ${base + c}\nf ${base + a} ${base + c} ${base + d}\n`;
  return out;
}

// The OBJ of boxes [{centre, size}], in this order (the order of the parts in the file).
function objModel(boxes) {
  return boxes.map((b, i) => objBox(b.centre, b.size || [1, 1, 1], 8 * i + 1)).join('');
}

// A repository under a fresh temporary folder with one commit per version of model.obj;
// returns its folder.
function makeRepository(versions) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'meshlog-browser-'));
  const env = { ...process.env, GIT_CONFIG_NOSYSTEM: '1', HOME: dir, GIT_AUTHOR_NAME: 'Test Modeller',
    GIT_AUTHOR_EMAIL: 'test@example.com', GIT_COMMITTER_NAME: 'Test Modeller',
    GIT_COMMITTER_EMAIL: 'test@example.com' };
  const git = (...args) => execFileSync('git', args, { cwd: dir, env, stdio: ['ignore', 'pipe', 'inherit'] }).toString();
  git('init', '-q', '-b', 'main');
  versions.forEach((v, i) => {
    fs.writeFileSync(path.join(dir, 'model.obj'), objModel(v.boxes));
    git('add', 'model.obj');
    const date = `@${1704067200 + i * 86400} +0000`;
    execFileSync('git', ['commit', '-q', '-m', v.subject], { cwd: dir,
      env: { ...env, GIT_AUTHOR_DATE: date, GIT_COMMITTER_DATE: date } });
  });
  return { dir, git };
}

// Runs git-meshlog in `cwd`; returns stdout.
function meshlog(cwd, args) {
  return execFileSync(binary, args, { cwd, env: { ...process.env, GIT_CONFIG_NOSYSTEM: '1', HOME: cwd },
    stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 30 }).toString();
}

async function launch() {
  return puppeteer.launch({
    executablePath: process.env.CHROMIUM || require('node:child_process').execFileSync('sh', ['-c', 'command -v chromium']).toString().trim(),
    headless: true,
    args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--no-sandbox', '--no-first-run', '--disable-gpu-sandbox', '--window-size=1200,900'],
  });
}

// Opens the page file offline; every request but the file itself is refused and recorded, as is
// every console error and uncaught exception. Resolves when window.meshlog.ready.
async function openPage(browser, file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 900 });
  const problems = [];
  const url = 'file://' + path.resolve(file);
  page.on('console', m => { if (m.type() === 'error') problems.push('console: ' + m.text()); });
  page.on('pageerror', e => problems.push('page error: ' + e.message));
  await page.setRequestInterception(true);
  page.on('request', r => {
    if (r.url() === url) return r.continue();
    problems.push('request: ' + r.url());
    r.abort();
  });
  await page.setOfflineMode(true);
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.meshlog && window.meshlog.ready, { timeout: 20000 });
  return { page, problems };
}

// The view's pixel under CSS point (x, y) of the canvas, as [r, g, b] 0..255.
async function pixel(page, [x, y]) {
  return page.evaluate((x, y) => {
    const c = document.getElementById('view'), dpr = window.devicePixelRatio || 1;
    const t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    return Array.from(g.getImageData(Math.floor(x * dpr), Math.floor(y * dpr), 1, 1).data.slice(0, 3));
  }, x, y);
}

function hexRgb(hex) {
  const n = parseInt(hex.slice(1), 16);
  return [n >> 16, (n >> 8) & 255, n & 255];
}

// Whether a pixel is `hex` as flat shading draws it: the colour times a light between 0.45 and 1.
function shadeOf(p, hex) {
  const e = hexRgb(hex), s = (p[0] * e[0] + p[1] * e[1] + p[2] * e[2]) / (e[0] ** 2 + e[1] ** 2 + e[2] ** 2);
  const off = Math.hypot(p[0] - s * e[0], p[1] - s * e[1], p[2] - s * e[2]);
  return s >= 0.4 && s <= 1.05 && off < 14;
}

let failures = 0, checks = 0;
function check(ok, what, detail) {
  ++checks;
  if (ok) {
    console.log(`ok ${checks} - ${what}`);
  } else {
    ++failures;
    console.log(`not ok ${checks} - ${what}` + (detail === undefined ? '' : `\n  ${JSON.stringify(detail)}`));
  }
}
function done() {
  console.log(failures ? `${failures} of ${checks} checks failed` : `all ${checks} checks passed`);
  process.exit(failures ? 1 : 0);
}

module.exports = { objModel, makeRepository, meshlog, launch, openPage, pixel, shadeOf, hexRgb,
  check, done, work };
