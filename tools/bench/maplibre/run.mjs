// SPDX-License-Identifier: MIT
// Drives a benchmark page in Debian's Chromium (puppeteer-core, no browser of its own), drawn
// through ANGLE on the system's OpenGL (llvmpipe here), and prints the frame times of one orbit
// as JSON: tools/bench/maplibre/page.html (MapLibre GL JS), or, given a camera, loamap's web page
// (examples/web) at that camera. Both wait for each frame (a one-pixel read back).
// Arguments: URL FRAMES WIDTH HEIGHT SCREENSHOT.png [X,Y DISTANCE PITCH HEADING]
import puppeteer from 'puppeteer-core';

const [url, frames, width, height, shot, xy, distance, pitch, heading] = process.argv.slice(2);
const loamap = xy !== undefined;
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
    await page.waitForFunction(loamap ? 'window.loamapReady === true' : 'window.ready === true',
                               {timeout: 120000});
    const r = loamap
        ? await page.evaluate((n, at, d, p, h) => window.loamapView.orbit(n, at, d, p, h),
                              Number(frames), xy.split(',').map(Number), Number(distance),
                              Number(pitch), Number(heading))
        : await page.evaluate((n) => window.orbit(n), Number(frames));
    if (shot) await page.screenshot({path: shot});
    const t = [...r.times].sort((a, b) => a - b);
    console.log(JSON.stringify({renderer: r.renderer, frames: t.length,
                                median_ms: t[Math.floor(t.length / 2)],
                                p95_ms: t[Math.floor(t.length * 0.95)]}));
} finally {
    await browser.close();
}
