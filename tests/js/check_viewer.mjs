// Drives the aerial_lift viewer in headless Chromium (npm playwright-core, Debian's /usr/bin/chromium,
// WebGL through SwiftShader) and prints what it saw as JSON: the page's own counts (points drawn,
// tiles, buildings, load time, frame rate over a few seconds of orbiting and the points drawn
// while and after it), how much of each
// screenshot is not background, the building panel after a click on a building's roof, the base
// layer with the footprints alone, and the
// colouring before and after switching it from class to height (and to the raw labels where the
// run has them). Screenshots go to OUT_DIR.
// With --budgets, also the frame rate while orbiting at point budgets of 0.1, 0.3, 1 and 3 M points.
// Usage: node tests/js/check_viewer.mjs URL OUT_DIR [--budgets]
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';

// Share of pixels that differ from the page's background colour, and the mean colour of those.
async function canvasFigures(page) {
  return page.evaluate(() => {
    const source = document.querySelector('#scene canvas');
    const copy = document.createElement('canvas');
    copy.width = source.width; copy.height = source.height;
    const context = copy.getContext('2d');
    context.drawImage(source, 0, 0);
    const pixels = context.getImageData(0, 0, copy.width, copy.height).data;
    let drawn = 0; const sum = [0, 0, 0];
    for (let i = 0; i < pixels.length; i += 4) {
      const r = pixels[i], g = pixels[i + 1], b = pixels[i + 2];
      if (Math.abs(r - 0x1d) + Math.abs(g - 0x21) + Math.abs(b - 0x27) > 12) { drawn += 1; sum[0] += r; sum[1] += g; sum[2] += b; }
    }
    return { drawn_fraction: drawn / (pixels.length / 4), mean_color: sum.map((s) => (drawn ? s / drawn : 0)) };
  });
}

const frames = (page, n) => page.evaluate((count) => new Promise((resolve) => {
  let left = count; const step = () => (--left <= 0 ? resolve() : requestAnimationFrame(step)); requestAnimationFrame(step);
}), n);

async function main() {
  const [url, outDir, option] = process.argv.slice(2);
  if (!url || !outDir) throw new Error('usage: check_viewer.mjs URL OUT_DIR [--budgets]');
  fs.mkdirSync(outDir, { recursive: true });
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
  const result = { console_errors: [] };
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    page.on('console', (m) => { if (m.type() === 'error') result.console_errors.push(m.text()); });
    page.on('pageerror', (e) => result.console_errors.push(String(e)));
    const opened = Date.now();
    await page.goto(url);
    await page.waitForFunction(() => window.alViewer && (window.alViewer.stats.ready || window.alViewer.stats.error),
                               null, { timeout: 120000 });
    result.wall_load_ms = Date.now() - opened;
    await frames(page, 5);
    const stats = await page.evaluate(() => ({ ...window.alViewer.stats }));
    Object.assign(result, { error: stats.error, points_total: stats.pointsTotal, points_drawn: stats.pointsDrawn,
                            tiles_total: stats.tilesTotal, tiles_loaded: stats.tilesLoaded, buildings: stats.buildings,
                            load_ms: stats.loadMs });
    await page.screenshot({ path: path.join(outDir, 'viewer-class.png') });
    result.class_view = await canvasFigures(page);

    // Frame rate while the camera orbits (each frame re-shares the point budget), counted after a
    // second of orbiting (the first frames still draw what the still camera drew).
    const orbitingFps = (seconds) => page.evaluate((ms) => new Promise((resolve) => {
      const viewer = window.alViewer; const start = performance.now(); let count = 0, counting = null;
      const step = (now) => {
        viewer.orbit(0.01);
        if (counting === null && now - start >= 1000) counting = now;
        if (counting !== null) count += 1;
        if (counting === null || now - counting < ms) requestAnimationFrame(step); else resolve(count / ((now - counting) / 1000));
      };
      requestAnimationFrame(step);
    }), seconds * 1000);
    result.fps_orbiting = await orbitingFps(3);
    result.drawn_while_orbiting = await page.evaluate(() => window.alViewer.stats.pointsDrawn);
    await frames(page, 3);
    result.drawn_after_orbiting = await page.evaluate(() => window.alViewer.stats.pointsDrawn);
    if (option === '--budgets') {
      await page.evaluate(() => window.alViewer.setAdaptive(false));
      result.fps_by_budget = {};
      for (const budget of [100000, 300000, 1000000, 3000000]) {
        await page.evaluate((b) => window.alViewer.setBudget(b), budget);
        result.fps_by_budget[budget] = { fps: await orbitingFps(4), drawn: await page.evaluate(() => window.alViewer.stats.pointsDrawn) };
      }
      await page.evaluate(() => { window.alViewer.setBudget(3000000); window.alViewer.setAdaptive(true); });
    }

    // A click on a building's roof, seen from above, opens its inventory row.
    await page.evaluate(() => window.alViewer.lookFromAbove());
    await frames(page, 5);
    const id = await page.evaluate(() => window.alViewer.largestBuilding());
    const at = await page.evaluate((b) => window.alViewer.buildingScreenPosition(b), id);
    result.clicked_building = id;
    if (at) {
      await page.mouse.click(at.x, at.y);
      await page.waitForSelector('#info', { state: 'visible', timeout: 10000 }).catch(() => {});
      result.panel_title = await page.textContent('#info-title');
      result.panel_height = await page.evaluate(() => {
        const row = document.querySelector('#info-table tr[data-attribute="height"] td:last-child');
        return row ? row.textContent : null;
      });
      await page.screenshot({ path: path.join(outDir, 'viewer-building.png') });
    }

    // The base layer (the points from above) and the footprints alone.
    await page.uncheck('#show-points');
    await page.uncheck('#show-buildings');
    await frames(page, 5);
    await page.screenshot({ path: path.join(outDir, 'viewer-base.png') });
    result.base_view = await canvasFigures(page);
    await page.check('#show-points');
    await page.check('#show-buildings');

    await page.selectOption('#color-mode', 'height');
    await frames(page, 5);
    result.height_mode = await page.evaluate(() => window.alViewer.stats.colorMode);
    await page.screenshot({ path: path.join(outDir, 'viewer-height.png') });
    result.height_view = await canvasFigures(page);
    await page.selectOption('#color-mode', 'class');
    result.raw_available = await page.evaluate(() => !document.getElementById('raw-toggle').hidden);
    if (result.raw_available) {
      await page.check('#raw-labels');
      await frames(page, 5);
      await page.screenshot({ path: path.join(outDir, 'viewer-raw.png') });
      result.raw_view = await canvasFigures(page);
    }
  } finally {
    await browser.close();
  }
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  process.stderr.write(`${error.stack || error.message}\n`);
  process.exitCode = 2;
});
