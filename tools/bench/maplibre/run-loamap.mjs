// SPDX-License-Identifier: MIT
// Drives loamap's web page (examples/web, built by tools/build-web.sh) in Debian's Chromium
// as run.mjs drives the MapLibre page: the same flags, viewport and orbit, frame times as JSON.
// Arguments: URL FRAMES WIDTH HEIGHT X,Y DISTANCE PITCH HEADING [SCREENSHOT.png].
import puppeteer from 'puppeteer-core';

const [url, frames, width, height, xy, distance, pitch, heading, shot] = process.argv.slice(2);
const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=gl-egl', '--ignore-gpu-blocklist',
           '--disable-gpu-vsync', '--disable-frame-rate-limit',
           `--window-size=${width},${height}`],
});
try {
    const page = await browser.newPage();
    await page.setViewport({width: Number(width), height: Number(height), deviceScaleFactor: 1});
    page.on('pageerror', (e) => { console.error('page error: ' + e.message); process.exitCode = 1; });
    await page.goto(url, {waitUntil: 'load'});
    await page.waitForFunction('window.loamapReady === true', {timeout: 120000});
    const r = await page.evaluate((n, at, d, p, h) => window.loamapView.orbit(n, at, d, p, h),
                                  Number(frames), xy.split(',').map(Number), Number(distance),
                                  Number(pitch), Number(heading));
    if (shot) await page.screenshot({path: shot});
    const t = [...r.times].sort((a, b) => a - b);
    console.log(JSON.stringify({renderer: r.renderer, frames: t.length,
                                median_ms: t[Math.floor(t.length / 2)],
                                p95_ms: t[Math.floor(t.length * 0.95)]}));
} finally {
    await browser.close();
}
