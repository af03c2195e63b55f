// Real-browser test of the HTML pipeline stepper (a page written by fixpipe's trace writer, or the
// template filled with a fixture by fill_template.mjs):
//
//   node stepper_test.mjs PAGE.html SCREENSHOT.png
//
// It opens the page in headless Chromium, reads the trace embedded in the page itself
// (<script id="trace-data">) to know the expected values, and checks what the page shows.
// Exit codes: 0 all checks passed, 1 a check failed (the message says which), 77 skipped because
// /usr/bin/chromium or node_modules/playwright-core is missing (run `npm ci` in this folder).
import { existsSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const CHROMIUM = '/usr/bin/chromium';

class CheckFailed extends Error {}
function check(condition, message) {
  if (!condition) throw new CheckFailed(message);
}

// The page's number format (see fmtNum in stepper_template.html): integers as they are, others
// with at most 4 decimals and no trailing zeros, exponent form below 1e-4 or from 1e6.
function fmtNum(v) {
  if (Number.isInteger(v)) return String(v);
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-4) return v.toExponential(3).replace(/\.?0+e/, 'e');
  let s = v.toFixed(4).replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s;
}
const fmtVec = (v) => '(' + v.map(fmtNum).join(', ') + ')';
const sameRgb = (a, b) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

async function main() {
  const [pagePath, screenshotPath] = process.argv.slice(2);
  if (!pagePath || !screenshotPath) {
    console.error('usage: node stepper_test.mjs PAGE.html SCREENSHOT.png');
    return 1;
  }
  if (!existsSync(CHROMIUM)) {
    console.log(`SKIPPED: ${CHROMIUM} is missing (Debian package chromium; tools/dev installs it)`);
    return 77;
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (err) {
    console.log(`SKIPPED: playwright-core is not installed in ${path.dirname(new URL(import.meta.url).pathname)}/node_modules ` +
      `(run npm ci --no-audit --no-fund there; tools/dev does): ${err.code || err.message}`);
    return 77;
  }
  check(existsSync(pagePath), `the page ${pagePath} does not exist`);
  const pageUrl = pathToFileURL(path.resolve(pagePath)).href;

  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox'] });
  const problems = []; // console errors, page errors and network requests: checked at the end
  try {
    const page = await browser.newPage({ viewport: { width: 1500, height: 1000 } });
    page.setDefaultTimeout(15000);
    page.on('console', (msg) => { if (msg.type() === 'error') problems.push('console error: ' + msg.text()); });
    page.on('pageerror', (err) => problems.push('page error: ' + err.message));
    page.on('request', (req) => {
      const url = req.url();
      if (!url.startsWith('data:') && url !== pageUrl) problems.push('network request: ' + url);
    });
    await page.goto(pageUrl);
    await page.waitForSelector('body[data-ready="1"]', { state: 'attached' });

    // The frames' images stay in the page (they can be many megabytes): only their primitive numbers come here.
    // Passed back as a string: much faster than Playwright's object serialization for big traces.
    const trace = JSON.parse(await page.evaluate(() => {
      const t = JSON.parse(document.getElementById('trace-data').textContent);
      t.frames = (t.frames || []).map((f) => ({ primitive: f.primitive }));
      return JSON.stringify(t);
    }));
    const W = trace.framebuffer.width, H = trace.framebuffer.height;
    const prims = trace.draws.flatMap((d) => d.primitives.map((p) => ({ draw: d, prim: p }))).sort((a, b) => a.prim.id - b.prim.id);
    const frames = [...trace.frames].sort((a, b) => a.primitive - b.primitive);
    const N = prims.length;
    const zoom = await page.evaluate(() => document.getElementById('frame-canvas').width) / W;
    check(Number.isInteger(zoom) && zoom >= 1, `the canvas is ${zoom} times the framebuffer's width, not an integer zoom`);
    console.log(`trace: ${W}x${H}, ${trace.draws.length} draws, ${N} primitives, ${trace.pixels.length} traced pixels, ${frames.length} frames, zoom ${zoom}`);

    // Header, banner, slider range.
    const summary = await page.textContent('#summary');
    check(summary.includes(`${W} \u00d7 ${H}`) && summary.includes(`primitives ${N}`), `#summary does not give the size and primitive count: "${summary}"`);
    const bannerVisible = await page.isVisible('#capped-banner');
    check(bannerVisible === !!trace.capped, `#capped-banner is ${bannerVisible ? 'visible' : 'hidden'} but capped is ${trace.capped}`);
    if (trace.capped && trace.cap_note) check((await page.textContent('#capped-banner')).includes(trace.cap_note), '#capped-banner does not show cap_note');
    const stepVisible = await page.isVisible('#step-note');
    check(stepVisible === (trace.step !== null && trace.step !== undefined), `#step-note visible=${stepVisible} but step is ${trace.step}`);
    const sliderRange = await page.$eval('#primitive-slider', (s) => [Number(s.min), Number(s.max)]);
    check(sliderRange[0] === 0 && sliderRange[1] === Math.max(0, N - 1), `#primitive-slider range is ${sliderRange}, expected 0..${N - 1}`);

    // The colour a traced pixel must have in the frame shown for primitive k.
    const frameFor = (k) => frames.filter((f) => f.primitive <= k).pop() || null;
    function expectedColor(pixel, framePrim) {
      const h = pixel.history || [];
      if (!h.length || h.length >= trace.limit) return null; // nothing known, or the history itself was capped
      const done = h.filter((e) => e.primitive <= framePrim);
      return done.length ? done[done.length - 1].color_after : h[0].color_before;
    }
    const canvasPixel = (x, y) => page.evaluate(([cx, cy]) =>
      Array.from(document.getElementById('frame-canvas').getContext('2d').getImageData(cx, cy, 1, 1).data),
    [Math.floor((x + 0.5) * zoom), Math.floor((H - 1 - y + 0.5) * zoom)]);

    async function checkShown(index) {
      const { draw, prim } = prims[index];
      await page.waitForSelector(`#frame-canvas[data-primitive="${prim.id}"]`, { state: 'attached' });
      const label = (await page.textContent('#primitive-label')).trim();
      const want = `primitive ${prim.id} of ${N} (draw ${draw.id}, ${prim.kind})`;
      check(label === want, `#primitive-label is "${label}", expected "${want}"`);
      const table = await page.textContent('#vertex-table');
      // Every vertex, every space: the cells of row [data-vertex=i][data-space=S] are the components.
      for (const [i, v] of prim.vertices.entries()) {
        for (const space of ['object', 'eye', 'eye_normal', 'clip', 'ndc', 'window', 'window_fixed', 'color']) {
          if (!Array.isArray(v[space])) continue;
          const cells = await page.$$eval(`#vertex-table tr[data-vertex="${i}"][data-space="${space}"] > td.c`, (tds) => tds.map((td) => td.firstChild.textContent));
          const want = v[space].map(fmtNum);
          check(cells.join(' ') === want.join(' '), `#vertex-table of primitive ${prim.id}: vertex ${i} ${space} shows [${cells}], expected [${want}]`);
        }
      }
      const v0 = prim.vertices[0];
      if (Array.isArray(v0.window)) check(table.includes(fmtNum(v0.window[0])), `#vertex-table of primitive ${prim.id} does not show vertex 0's window x ${fmtNum(v0.window[0])}`);
      const blocks = await page.$$eval('#vertex-table th.section', (ths) => ths.filter((th) => th.textContent.startsWith('vertex v')).length);
      check(blocks === prim.vertices.length, `#vertex-table of primitive ${prim.id} has ${blocks} vertex blocks, not ${prim.vertices.length}`);
      const provoking = await page.$$eval('#vertex-table th.section.provoking', (ths) => ths.map((th) => th.textContent));
      check(provoking.length === 1 && provoking[0].startsWith(`vertex v${prim.provoking}`), `#vertex-table of primitive ${prim.id} marks ${provoking} as provoking, not v${prim.provoking}`);
      if (prim.culled) check(table.includes(prim.cull_reason), `#vertex-table of culled primitive ${prim.id} does not give the reason`);
      if (prim.raster && prim.raster.fragments !== undefined) check(table.includes(`${prim.raster.fragments} covered pixels`), `#vertex-table of primitive ${prim.id} does not give the fragment count`);
      for (const nv of (prim.clipping && prim.clipping.new_vertices) || []) check(table.includes(fmtNum(nv.t)), `#vertex-table of primitive ${prim.id} does not show clipping t=${fmtNum(nv.t)}`);
      // The overlay marks each vertex (a dot centred on its window position: cx = x*zoom, cy = (H-y)*zoom).
      for (const [i, v] of prim.vertices.entries()) {
        if (!Array.isArray(v.window)) continue;
        const cx = Math.round(v.window[0] * zoom), cy = Math.round((H - v.window[1]) * zoom);
        if (cx < 1 || cy < 1 || cx >= W * zoom - 1 || cy >= H * zoom - 1) continue;
        const alpha = await page.evaluate(([x, y]) => document.getElementById('overlay-canvas').getContext('2d').getImageData(x, y, 1, 1).data[3], [cx, cy]);
        check(alpha > 0, `primitive ${prim.id}: the overlay does not mark vertex ${i} at canvas (${cx}, ${cy})`);
      }
      // The frame rule and the pixels of the frame.
      const frame = frameFor(prim.id);
      const shownFrame = await page.getAttribute('#frame-canvas', 'data-frame-primitive');
      check(shownFrame === (frame ? String(frame.primitive) : 'none'), `primitive ${prim.id}: the canvas shows the frame of primitive ${shownFrame}, expected ${frame ? frame.primitive : 'none'}`);
      if (!frame) return;
      for (const pixel of trace.pixels) {
        const want = expectedColor(pixel, frame.primitive);
        if (!want) continue;
        const got = await canvasPixel(pixel.x, pixel.y);
        check(sameRgb(got, want), `primitive ${prim.id}: canvas pixel (${pixel.x}, ${pixel.y}) is ${got.slice(0, 3)}, the history says ${want.slice(0, 3)}`);
      }
    }

    if (N > 0) {
      await checkShown(0);
      // Move the slider the way a user does: set the value and fire "input".
      const sample = N <= 16 ? [...Array(N).keys()] : [...new Set([0, 1, 2, Math.floor(N / 2), N - 2, N - 1])];
      for (const index of [...sample].reverse()) {
        await page.$eval('#primitive-slider', (s, v) => { s.value = String(v); s.dispatchEvent(new Event('input', { bubbles: true })); }, index);
        await checkShown(index);
      }
      check(await page.isDisabled('#prev-button'), 'the prev button is enabled on the first primitive');
      if (N > 1) {
        await page.click('#next-button');
        await checkShown(1);
        await page.click('#prev-button');
        await checkShown(0);
        await page.keyboard.press('End');
        await checkShown(N - 1);
      }
      // On the last primitive of a complete trace the frame is the end state: "final".
      const last = prims[N - 1].prim;
      const lastFrame = frameFor(last.id);
      if (!trace.capped && lastFrame && lastFrame.primitive === last.id) {
        await showIndex(page, N - 1);
        await checkShown(N - 1);
        for (const pixel of trace.pixels) {
          const got = await canvasPixel(pixel.x, pixel.y);
          check(sameRgb(got, pixel.final), `last primitive: canvas pixel (${pixel.x}, ${pixel.y}) is ${got.slice(0, 3)}, "final" is ${pixel.final.slice(0, 3)}`);
        }
      }
    }

    // Clicking traced pixels on the canvas shows their history and final colour.
    // Mouse events carry whole CSS pixels while the canvas may start at a fractional offset (and
    // be shown smaller than W*zoom on a narrow page): click the first whole coordinate inside the
    // pixel's square, in page coordinates.
    const clickPixel = async (x, y) => {
      await page.$eval('#frame-canvas', (c) => c.scrollIntoView({ block: 'center' }));
      const r = await page.$eval('#frame-canvas', (c) => {
        const b = c.getBoundingClientRect();
        return { left: b.left + c.clientLeft, top: b.top + c.clientTop, w: c.clientWidth, h: c.clientHeight };
      });
      const sx = r.w / W, sy = r.h / H;
      await page.mouse.click(Math.ceil(r.left + x * sx), Math.ceil(r.top + (H - 1 - y) * sy));
    };
    // On the first primitive, so that the rows of later primitives must be greyed.
    if (N > 0) await showIndex(page, 0);
    const firstId = N > 0 ? prims[0].prim.id : -1;
    const firstFrame = frameFor(firstId);
    for (const pixel of trace.pixels) {
      await clickPixel(pixel.x, pixel.y);
      const info = await page.textContent('#pixel-info');
      check(info.includes(`Pixel (${pixel.x}, ${pixel.y})`), `#pixel-info does not name pixel (${pixel.x}, ${pixel.y}) after clicking it: "${info.slice(0, 120)}"`);
      const rows = await page.$$eval('#pixel-history > tbody > tr.history-row', (r) => r.length);
      check(rows === pixel.history.length, `#pixel-history of (${pixel.x}, ${pixel.y}) has ${rows} rows, the trace has ${pixel.history.length} fragments`);
      const finalText = await page.textContent('#pixel-final');
      check(finalText === fmtVec(pixel.final), `#pixel-info gives final ${finalText} for (${pixel.x}, ${pixel.y}), the trace says ${fmtVec(pixel.final)}`);
      const cells = await page.$$eval('#pixel-history > tbody > tr.history-row', (r) => r.map((tr) => tr.children[2].textContent));
      // Entries that are no fragment (e.g. {"event": "glClear", "primitive": -1}) show a dash.
      const primText = (v) => (Number.isInteger(v) && v >= 0 ? String(v) : '\u2014');
      check(cells.every((c, i) => c === primText(pixel.history[i].primitive)), `#pixel-history of (${pixel.x}, ${pixel.y}) lists primitives ${cells}, not those of the trace`);
      const rowInfo = await page.$$eval('#pixel-history > tbody > tr.history-row', (r) => r.map((tr) => ({
        future: tr.classList.contains('future'), fails: tr.querySelectorAll('.test.fail').length, written: tr.querySelector('td.written').textContent })));
      pixel.history.forEach((h, i) => {
        const failed = Object.values(h.tests || {}).some((t) => t === false || (t && typeof t === 'object' && t.pass === false));
        check(rowInfo[i].future === h.primitive > firstId, `#pixel-history of (${pixel.x}, ${pixel.y}) row ${i}: greyed=${rowInfo[i].future} on primitive ${firstId}, fragment of primitive ${h.primitive}`);
        check((rowInfo[i].fails > 0) === failed, `#pixel-history of (${pixel.x}, ${pixel.y}) row ${i}: ${rowInfo[i].fails} failed tests shown, the trace says ${failed ? 'one failed' : 'all passed'}`);
        check(rowInfo[i].written === (h.written ? 'yes' : 'no'), `#pixel-history of (${pixel.x}, ${pixel.y}) row ${i}: written "${rowInfo[i].written}"`);
      });
      const want = firstFrame && expectedColor(pixel, firstFrame.primitive);
      if (want) {
        const shown = await page.textContent('#pixel-frame-color');
        check(shown === fmtVec(want), `#pixel-info gives ${shown} as the frame colour of (${pixel.x}, ${pixel.y}) on primitive ${firstId}, the history says ${fmtVec(want)}`);
      }
    }
    const links = await page.$$eval('#traced-pixels a.traced-link', (a) => a.length);
    check(links === Math.min(500, trace.traced_pixels.length), `#traced-pixels lists ${links} links for ${trace.traced_pixels.length} traced pixels`);
    // A pixel that is not traced: the page says so and gives its colour in the frame.
    const tracedKeys = new Set(trace.traced_pixels.map(([x, y]) => x + ',' + y));
    let untraced = null;
    // Next to a traced pixel if possible (inside a primitive: not the same colour as its mirror image).
    const near = trace.pixels.flatMap((p) => [[p.x + 1, p.y], [p.x - 1, p.y], [p.x, p.y + 1], [p.x, p.y - 1]]);
    for (const [x, y] of near) if (!untraced && x >= 0 && y >= 0 && x < W && y < H && !tracedKeys.has(x + ',' + y)) untraced = [x, y];
    for (let y = 0; y < H && !untraced; y++) for (let x = 0; x < W && !untraced; x++) if (!tracedKeys.has(x + ',' + y)) untraced = [x, y];
    if (untraced) {
      await clickPixel(...untraced);
      const text = await page.textContent('#pixel-info');
      check(text.includes(`pixel (${untraced[0]}, ${untraced[1]}) is not traced; traced pixels:`), `#pixel-info for untraced (${untraced}) says "${text.slice(0, 160)}"`);
      if (frames.length && N > 0) {
        const shown = await page.textContent('#pixel-frame-color');
        const got = await canvasPixel(...untraced);
        check(shown.startsWith(fmtVec(got.slice(0, 3)).slice(0, -1)), `#pixel-info gives ${shown} for untraced (${untraced}), the canvas has ${got}`);
      }
    }

    // Stage tabs.
    const stages = Object.keys(trace.stage_images || {});
    const tabs = await page.$$eval('.stage-tab', (t) => t.map((b) => b.dataset.stage));
    check(tabs[0] === 'frames' && stages.every((s) => tabs.includes(s)) && tabs.length === stages.length + 1, `the tabs are ${tabs}, expected frames + ${stages}`);
    for (const stage of stages) {
      await page.click(`.stage-tab[data-stage="${stage}"]`);
      await page.waitForSelector('#stage-image', { state: 'visible' });
      const img = await page.$eval('#stage-image', async (i) => { await i.decode().catch(() => {}); return { src: i.src, w: i.naturalWidth }; });
      check(img.src === trace.stage_images[stage], `#stage-image of tab ${stage} is not that stage's image`);
      check(img.w > 0, `#stage-image of tab ${stage} did not load`);
      check(!(await page.isVisible('#frame-canvas')), `#frame-canvas is still visible on tab ${stage}`);
      const caption = (trace.stage_captions || {})[stage];
      if (caption) check((await page.textContent('#stage-caption')).includes(caption), `#stage-caption of ${stage} does not show its caption`);
    }
    await page.click('.stage-tab[data-stage="frames"]');
    check(await page.isVisible('#frame-canvas') && !(await page.isVisible('#stage-image')), 'the frames tab does not bring the canvas back');

    // Fields the page does not know are shown generically.
    const known = ['format', 'version', 'framebuffer', 'capped', 'cap_note', 'limit', 'step', 'traced_pixels', 'draws', 'pixels', 'frames', 'stage_images', 'stage_captions'];
    const extra = Object.keys(trace).filter((k) => !known.includes(k));
    if (extra.length) {
      await page.click('#extra-fields > summary');
      const text = await page.textContent('#extra-body');
      check(extra.every((k) => text.includes(k)), `#extra-body does not show the unknown fields ${extra}`);
    }

    // A screenshot a student would see: a clipped (else the last) primitive, the busiest traced pixel.
    if (N > 0) {
      const clippedIndex = prims.findIndex((p) => p.prim.clipping && p.prim.clipping.planes && p.prim.clipping.planes.length);
      await showIndex(page, clippedIndex >= 0 ? clippedIndex : N - 1);
    }
    const busiest = [...trace.pixels].sort((a, b) => b.history.length - a.history.length)[0];
    if (busiest) await clickPixel(busiest.x, busiest.y);
    await page.screenshot({ path: screenshotPath, fullPage: true });
    console.log(`screenshot: ${screenshotPath}`);

    check(problems.length === 0, 'the page had problems:\n  ' + problems.join('\n  '));
  } finally {
    await browser.close();
  }
  console.log('PASSED: the stepper shows what the trace holds');
  return 0;
}

async function showIndex(page, index) {
  await page.$eval('#primitive-slider', (s, v) => { s.value = String(v); s.dispatchEvent(new Event('input', { bubbles: true })); }, index);
  await page.waitForFunction((v) => document.getElementById('primitive-slider').value === String(v) &&
    document.getElementById('frame-canvas').dataset.primitive !== undefined, index);
}

main().then((code) => process.exit(code), (err) => {
  if (err instanceof CheckFailed) console.error('FAILED: ' + err.message);
  else console.error('FAILED (error while testing): ' + (err && err.stack ? err.stack : err));
  process.exit(1);
});
