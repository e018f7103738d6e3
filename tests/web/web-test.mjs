// SPDX-License-Identifier: MIT
// The browser test (tools/test-web.sh, docs/web.md): examples/web in Debian's Chromium
// (puppeteer-core, no browser of its own; WebGL 2 through ANGLE on the system's OpenGL), the
// same cameras rendered natively by loamap-render, compared.
//   node web-test.mjs SITE_URL NATIVE_DIR OUT_DIR
// NATIVE_DIR holds NAME.png and NAME-ids.png from loamap-render for each case below, and
// cases.json (their cameras and the pixel to click). Prints one JSON line per case and fails
// (exit 1) when a picture differs beyond the tolerance, a pick disagrees, or the page logs an
// error or a WebGL error.
import puppeteer from 'puppeteer-core';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';

const [site, nativeDir, outDir] = process.argv.slice(2);
const cases = JSON.parse(fs.readFileSync(path.join(nativeDir, 'cases.json'), 'utf8'));
// Tolerance: the two GL stacks (ANGLE on GL, Mesa directly) round and rasterize edges a little
// differently, and labels are placed from the same candidates but may differ at collisions.
const kMeanTolerance = 4.0;    // mean absolute difference per channel, 0..255
const kShareTolerance = 0.06;  // share of pixels differing by more than 48 in some channel

// A minimal PNG reader (8-bit RGB or RGBA, non-interlaced): what loamap-render writes.
function readPng(file) {
    const b = fs.readFileSync(file);
    let pos = 8, width = 0, height = 0, type = 0;
    const idat = [];
    while (pos < b.length) {
        const len = b.readUInt32BE(pos), tag = b.toString('ascii', pos + 4, pos + 8);
        const data = b.subarray(pos + 8, pos + 8 + len);
        if (tag === 'IHDR') {
            width = data.readUInt32BE(0), height = data.readUInt32BE(4), type = data[9];
            if (data[8] !== 8 || (type !== 2 && type !== 6) || data[12] !== 0)
                throw new Error(`${file}: only 8-bit RGB(A) PNGs`);
        } else if (tag === 'IDAT') idat.push(data);
        pos += 12 + len;
    }
    const raw = zlib.inflateSync(Buffer.concat(idat));
    const bpp = type === 6 ? 4 : 3, stride = width * bpp;
    const out = Buffer.alloc(width * height * 4);
    let prev = Buffer.alloc(stride);
    for (let y = 0; y < height; ++y) {
        const f = raw[y * (stride + 1)], line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
        for (let x = 0; x < stride; ++x) {
            const a = x >= bpp ? line[x - bpp] : 0, up = prev[x], c = x >= bpp ? prev[x - bpp] : 0;
            let v = line[x];
            if (f === 1) v += a;
            else if (f === 2) v += up;
            else if (f === 3) v += (a + up) >> 1;
            else if (f === 4) {
                const p = a + up - c, pa = Math.abs(p - a), pb = Math.abs(p - up), pc = Math.abs(p - c);
                v += pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
            }
            line[x] = v & 255;
        }
        for (let x = 0; x < width; ++x)
            for (let k = 0; k < 4; ++k) out[(y * width + x) * 4 + k] = k < bpp ? line[x * bpp + k] : 255;
        prev = line;
    }
    return { width, height, rgba: out };
}

function compare(a, b) {
    let sum = 0, differ = 0;
    for (let i = 0; i < a.length; i += 4) {
        let most = 0;
        for (let k = 0; k < 3; ++k) {
            const d = Math.abs(a[i + k] - b[i + k]);
            sum += d;
            most = Math.max(most, d);
        }
        if (most > 48) ++differ;
    }
    const n = a.length / 4;
    return { mean: sum / (3 * n), share: differ / n };
}

const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=gl-egl', '--ignore-gpu-blocklist', '--enable-unsafe-swiftshader'],
});
let failed = false;
try {
    for (const c of cases) {
        const page = await browser.newPage();
        await page.setViewport({ width: c.width, height: c.height, deviceScaleFactor: 1 });
        const errors = [];
        page.on('pageerror', (e) => errors.push('page error: ' + e.message));
        page.on('console', (m) => { if (m.type() === 'error') errors.push('console error: ' + m.text()); });
        const q = new URLSearchParams({ pack: c.pack, width: c.width, height: c.height, look_at: c.lookAt.join(','),
                                        distance: c.distance, pitch: c.pitch, heading: c.heading, view: c.view,
                                        labels: 'off', terrain: c.terrain || 'smooth', debug: '1', preserve: '1',
                                        stream: c.name === 'birdseye' ? 'off' : 'on' });
        await page.goto(`${site}/index.html?${q}`, { waitUntil: 'load' });
        await page.waitForFunction('window.loamapReady === true || document.getElementById("info").textContent',
                                   { timeout: 60000 });
        const stats = await page.evaluate(() => window.loamapStats || null);
        if (!stats) errors.push('not ready: ' + (await page.evaluate(() => document.getElementById('info').textContent)));
        // Streamed: the tiles came by HTTP range (the server answers ranges); else the whole pack.
        else if (stats.streamed !== (q.get('stream') === 'on') || (stats.streamed && !(stats.ranges_fetched > 0)))
            errors.push(`stream=${q.get('stream')} but streamed ${stats.streamed}, ${stats.ranges_fetched} ranges`);
        // The canvas as drawn (preserveDrawingBuffer), top row first.
        const dataUrl = await page.evaluate(() => document.getElementById('map').toDataURL('image/png'));
        const shot = path.join(outDir, `${c.name}-web.png`);
        fs.writeFileSync(shot, Buffer.from(dataUrl.split(',')[1], 'base64'));
        const web = readPng(shot), native = readPng(path.join(nativeDir, `${c.name}.png`));
        const d = compare(web.rgba, native.rgba);
        // A click picks what the native id pass has there.
        const webId = await page.evaluate(([x, y]) => window.loamapView.pick(x, y), c.click);
        const ids = readPng(path.join(nativeDir, `${c.name}-ids.png`));
        const i = (c.click[1] * ids.width + c.click[0]) * 4;
        const nativeId = (ids.rgba[i] << 16) | (ids.rgba[i + 1] << 8) | ids.rgba[i + 2];
        // The context taken away and given back (WEBGL_lose_context): the settled frame after the
        // restore is the one before, pixel for pixel.
        const restored = await page.evaluate(async () => {
            const v = window.loamapView, ext = v.gl.getExtension('WEBGL_lose_context');
            if (!ext) return 'no WEBGL_lose_context';
            const event = (name) => new Promise((r) => v.canvas.addEventListener(name, r, { once: true }));
            const within = (p, what) => Promise.race([p, new Promise((r) => setTimeout(() => r('no ' + what), 10000))]);
            const lost = event('webglcontextlost');
            ext.loseContext();
            if (typeof (await within(lost, 'webglcontextlost')) === 'string') return 'no webglcontextlost';
            // Restoring is allowed once the lost event's dispatch (where the page asked for the
            // context back) has ended: a task later.
            await new Promise((r) => setTimeout(r, 0));
            const back = event('webglcontextrestored');
            ext.restoreContext();
            if (typeof (await within(back, 'webglcontextrestored')) === 'string') return 'no webglcontextrestored';
            await v.untilSettled();
            return v.canvas.toDataURL('image/png');
        });
        let restoredDiffer = -1;
        if (restored.startsWith('data:')) {
            const again = path.join(outDir, `${c.name}-web-restored.png`);
            fs.writeFileSync(again, Buffer.from(restored.split(',')[1], 'base64'));
            const r = readPng(again).rgba;
            restoredDiffer = 0;
            for (let k = 0; k < r.length; k += 4)
                restoredDiffer += r[k] !== web.rgba[k] || r[k + 1] !== web.rgba[k + 1] || r[k + 2] !== web.rgba[k + 2];
        } else {
            errors.push('context loss: ' + restored);
        }
        // A scripted session of gestures: drag, wheel, right drag; then no error may have come.
        const box = { x: c.width / 2, y: c.height / 2 };
        await page.mouse.move(box.x, box.y);
        await page.mouse.down();
        await page.mouse.move(box.x + 60, box.y + 20, { steps: 5 });
        await page.mouse.up();
        await page.mouse.wheel({ deltaY: -200 });
        await page.mouse.down({ button: 'right' });
        await page.mouse.move(box.x + 100, box.y, { steps: 5 });
        await page.mouse.up({ button: 'right' });
        await new Promise((r) => setTimeout(r, 500));
        const ok = errors.length === 0 && d.mean <= kMeanTolerance && d.share <= kShareTolerance &&
                   webId === nativeId && nativeId !== 0 && restoredDiffer === 0;
        failed ||= !ok;
        console.log(JSON.stringify({ case: c.name, ok, mean_abs_diff: +d.mean.toFixed(3), share_differing: +d.share.toFixed(4),
                                     pick_web: webId, pick_native: nativeId, restored_differing_pixels: restoredDiffer,
                                     errors, stats }));
        await page.close();
    }
} finally {
    await browser.close();
}
process.exit(failed ? 1 : 0);
