// SPDX-License-Identifier: MIT
// Drives tools/bench/maplibre/page.html in Debian's Chromium (puppeteer-core, no browser of its
// own), drawn through ANGLE on the system's OpenGL (llvmpipe here), and prints the frame times
// of one orbit as JSON. Arguments: URL FRAMES WIDTH HEIGHT [SCREENSHOT.png].
import puppeteer from 'puppeteer-core';

const [url, frames, width, height, shot] = process.argv.slice(2);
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
    await page.waitForFunction('window.ready === true', {timeout: 20000});
    const r = await page.evaluate((n) => window.orbit(n), Number(frames));
    if (shot) await page.screenshot({path: shot});
    const t = [...r.times].sort((a, b) => a - b);
    console.log(JSON.stringify({renderer: r.renderer, frames: t.length,
                                median_ms: t[Math.floor(t.length / 2)],
                                p95_ms: t[Math.floor(t.length * 0.95)]}));
} finally {
    await browser.close();
}
