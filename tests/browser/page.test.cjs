// `git meshlog --html` and `git meshlog diff --html` in a real browser: a history of three
// boxes whose places the test chose, opened offline; the view's pixels, the slider, the
// timeline's columns and rows, picking in the view, playback and the diff page's layouts.
'use strict';
const fs = require('node:fs');
const path = require('node:path');
const t = require('./support.cjs');

const A = { centre: [-3, 0, 0] }, B = { centre: [0, 0, 0] }, C = { centre: [3, 0, 0] };
const B2 = { centre: [0, 1.5, 0] };
// v1: A and B; v2: C added on the right; v3: B moved up. In every file A comes first, then B,
// then C, so component c of a version is the c-th box.
const repo = t.makeRepository([
  { subject: 'two boxes', boxes: [A, B] },
  { subject: 'add box C', boxes: [A, B, C] },
  { subject: 'move box B up', boxes: [A, B2, C] },
]);

(async () => {
  const file = path.join(t.work, 'history.html');
  t.meshlog(repo.dir, [`--html=${file}`, 'model.obj']);
  const log = JSON.parse(t.meshlog(repo.dir, ['--format=json', 'model.obj']));
  // The flow of the c-th box of the newest version, from the log's own JSON.
  const newest = log.frames.length - 1;
  const flowOfBox = c => log.flows.find(f => f.components.some(([fr, k]) => fr === newest && k === c)).id;
  const [fa, fb, fc] = [0, 1, 2].map(flowOfBox);
  t.check(new Set([fa, fb, fc]).size === 3, 'the three boxes are three flows', [fa, fb, fc]);

  const browser = await t.launch();
  try {
    const { page, problems } = await t.openPage(browser, file);
    // Each flow's colour as the terminal draws it: the 256-colour entry of its row label in
    // `--timeline --color=always`, turned into RGB as xterm does.
    const terminal = t.meshlog(repo.dir, ['--timeline', '--no-compress', '--color=always', 'model.obj']);
    const level = [0, 95, 135, 175, 215, 255], hex = v => v.toString(16).padStart(2, '0');
    const termColour = new Map();
    for (const [, n, f] of terminal.matchAll(/\x1b\[38;5;(\d+)mpart (\d+)/g)) {
      const i = Number(n) - 16;
      termColour.set(Number(f), '#' + [level[Math.floor(i / 36)], level[Math.floor(i / 6) % 6], level[i % 6]].map(hex).join(''));
    }
    const [ca, cb, cc] = [fa, fb, fc].map(f => termColour.get(f));
    t.check(new Set([ca, cb, cc]).size === 3 && !!ca, 'the three flows have three colours in the terminal', [ca, cb, cc]);
    // A box's pixel: the middle of its top face (seen from above; the corner nearest the camera,
    // which the middle of the box projects onto, is where the change boxes draw their lines).
    const top = box => [box.centre[0], box.centre[1] + 0.5, box.centre[2]];
    const at = async box => t.pixel(page, await page.evaluate(p => window.meshlog.project(p), top(box)));

    // The default view: the newest version, each box in its flow's colour, background around.
    t.check(await page.evaluate(() => window.meshlog.state.version) === 2, 'the newest version is shown first');
    for (const [name, box, hex] of [['A', A, ca], ['B', B2, cb], ['C', C, cc]]) {
      const p = await at(box);
      t.check(t.shadeOf(p, hex), `box ${name} is drawn in its flow's colour`, { pixel: p, expected: hex });
    }
    const size = await page.evaluate(() => [document.getElementById('view').clientWidth,
      document.getElementById('view').clientHeight]);
    const corner = await t.pixel(page, [size[0] - 4, size[1] / 2]);
    t.check(corner.every((v, i) => Math.abs(v - [250, 251, 252][i]) <= 2), 'the view is background beside the model', corner);
    await page.screenshot({ path: path.join(t.work, 'history.png') });

    // The slider: the first version has no box C.
    await page.$eval('#slider', s => { s.value = 0; s.dispatchEvent(new Event('input')); });
    let p = await at(C);
    t.check(p.every(v => v >= 245), 'at the first version box C is not drawn', p);
    t.check(t.shadeOf(await at(A), ca), 'at the first version box A still is');
    t.check(await page.$eval('.column[data-version="0"]', g => g.classList.contains('selected')),
      'the slider selects the timeline column');

    // A click on a column's commit: version 2 (box C there, B at its old place).
    const header = await (await page.$('.column[data-version="1"] rect')).boundingBox();
    await page.mouse.click(header.x + header.width / 2, header.y + 20);
    t.check(await page.evaluate(() => window.meshlog.state.version) === 1, 'a click on a column selects its version');
    t.check(t.shadeOf(await at(C), cc), 'and the view shows box C again');
    t.check(t.shadeOf(await at(B), cb), 'with box B where it was then');

    // A click on box C in the view highlights its flow in the timeline and in the view.
    const [cx, cy] = await page.evaluate(p => window.meshlog.project(p), top(C));
    const box = await (await page.$('#view')).boundingBox();
    await page.mouse.click(box.x + cx, box.y + cy);
    t.check(await page.evaluate(() => window.meshlog.state.flow) === fc, 'a click on box C selects its flow');
    t.check(await page.$eval(`.row[data-flow="${fc}"]`, g => g.classList.contains('selected')),
      "box C's row is highlighted in the timeline");
    t.check((await page.$eval('#part-info h2', h => h.textContent)).includes(`part ${fc}`),
      "box C's blame is shown beside the view");
    t.check((await page.$eval('#part-info', h => h.textContent)).includes('add box C'),
      'the blame names the commit that added it');
    t.check(t.shadeOf(await at(C), cc) && !t.shadeOf(await at(A), ca),
      'the view keeps box C in its colour and greys the others');

    // A click on a row selects that flow instead. Box A never changed: its row is among the
    // unchanged ones until every row is shown.
    t.check(await page.$(`.row[data-flow="${fa}"]`) === null, "box A's row is folded into the unchanged parts");
    await page.click('#expand');
    await (await page.$(`.row[data-flow="${fa}"] text`)).click();
    t.check(await page.evaluate(() => window.meshlog.state.flow) === fa, "a click on box A's row selects its flow");
    t.check(t.shadeOf(await at(A), ca) && !t.shadeOf(await at(C), cc), 'and the view highlights box A');
    t.check(await page.$eval(`.row[data-flow="${fa}"]`, g => g.classList.contains('selected')), "box A's row is highlighted");

    // Playback: from version 2 the blend runs into version 3 and stops there.
    await page.click('#play');
    // The blend takes 1.2 s: caught half way, whatever the machine's frame rate.
    await page.waitForFunction(() => window.meshlog.state.t > 0 || !window.meshlog.state.playing, { timeout: 10000 });
    const mid = await page.evaluate(() => ({ ...window.meshlog.state }));
    t.check(mid.playing && mid.t > 0 && mid.t < 1, 'playing blends between two versions', mid);
    await page.waitForFunction(() => !window.meshlog.state.playing, { timeout: 10000 });
    t.check(await page.evaluate(() => window.meshlog.state.version) === 2, 'playback stops at the newest version');
    t.check(problems.length === 0, 'no console error and no network request', problems);
    await page.close();

    // The diff page: box C added; side by side shows it on the right only.
    const diffFile = path.join(t.work, 'diff.html');
    t.meshlog(repo.dir, ['diff', `--html=${diffFile}`, 'HEAD~2:model.obj', 'HEAD~1:model.obj']);
    const d = await t.openPage(browser, diffFile);
    t.check(await d.page.$eval('#layout', b => !b.hidden), 'the diff page offers side by side');
    const atSide = async (pt, side) => t.pixel(d.page, await d.page.evaluate((p, s) => window.meshlog.project(p, s),
      [pt[0], pt[1] + 0.5, pt[2]], side));
    t.check(t.shadeOf(await atSide(C.centre, 0), cc), 'overlay: box C in the new version');
    await d.page.click('#layout');
    t.check(await d.page.evaluate(() => window.meshlog.state.layout) === 'side', 'the toggle switches to side by side');
    p = await atSide(C.centre, 0);
    t.check(p.every(v => v >= 245), 'side by side: no box C on the old side', p);
    t.check(t.shadeOf(await atSide(C.centre, 1), cc), 'side by side: box C on the new side');
    t.check(t.shadeOf(await atSide(A.centre, 0), ca) && t.shadeOf(await atSide(A.centre, 1), ca),
      'side by side: box A on both sides');
    await d.page.screenshot({ path: path.join(t.work, 'diff.png') });
    t.check(d.problems.length === 0, 'the diff page: no console error and no network request', d.problems);
  } finally {
    await browser.close();
    fs.rmSync(repo.dir, { recursive: true, force: true });
  }
  t.done();
})().catch(e => {
  console.log('not ok - ' + (e.stack || e));
  process.exit(1);
});
