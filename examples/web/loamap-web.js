// SPDX-License-Identifier: MIT
// loamap in a web page (docs/web.md): the WebAssembly runtime (loamap.js + loamap.wasm, built by
// tools/build-web.sh) drawing a .loapack into a WebGL 2 canvas through the C API, with the
// camera controller's gestures on pointer events.
//
//   import { LoamapView } from './loamap-web.js';
//   const view = await LoamapView.create(canvas, { pack: 'monaco.loapack' });
//
// Everything the C API offers is there as view.api (cwrap'd functions) and view.renderer.
import createLoamap from './loamap.js';

const OK = 0;
const ERROR_IO = 6; // LOAMAP_ERROR_IO

// A pack read by HTTP range requests (loamap_web_pack_open_stream): the header and manifest are
// fetched first, so the runtime's reads of them are answered at once (a page cannot wait);
// each tile the frames want is fetched when wanted, at most a few at once (the runtime's
// TileCache asks for 8), its bytes checked by the runtime against the manifest's size and CRC.
class PackStream {
    /** The stream, or null when the server sends no ranges (the page then fetches the whole
     *  pack). */
    static async open(url) {
        const head = await PackStream.range(url, 0, 64);
        if (!head) return null;
        const v = new DataView(head.buffer, head.byteOffset, 64);
        const end = Number(v.getBigUint64(24, true)) + Number(v.getBigUint64(32, true));
        if (!(end > 64 && end < 256 * 1024 * 1024)) return null; // not a pack: the open says why
        const rest = await PackStream.range(url, 64, end - 64);
        if (!rest) return null;
        const prefix = new Uint8Array(end);
        prefix.set(head, 0);
        prefix.set(rest, 64);
        return new PackStream(url, prefix);
    }

    /** `length` bytes at `offset`, or null when the server answered without that range. */
    static async range(url, offset, length) {
        const r = await fetch(url, { headers: { Range: `bytes=${offset}-${offset + length - 1}` } });
        if (r.status !== 206) {
            r.body?.cancel();
            return null;
        }
        const bytes = new Uint8Array(await r.arrayBuffer());
        return bytes.length === length ? bytes : null;
    }

    constructor(url, prefix) {
        this.url = url;
        this.prefix = prefix;
        this.pending = new Set(); // reads not answered yet (answered before the renderer goes)
        this.fetched = 0;
    }

    /** The runtime's read (Module.loamapRead): answered now from the prefix, else when the
     *  range's fetch ends. */
    read(m, offset, length, read) {
        if (offset + length <= this.prefix.length)
            return this.answer(m, read, this.prefix.subarray(offset, offset + length));
        this.pending.add(read);
        ++this.fetched;
        PackStream.range(this.url, offset, length).then(
            (bytes) => this.answer(m, read, bytes, bytes ? '' : 'the server sent no such range'),
            (e) => this.answer(m, read, null, String(e)));
    }

    answer(m, read, bytes, why = '') {
        if (this.closed) return;
        this.pending.delete(read);
        if (!bytes) {
            const message = `${this.url}: ${why}`, size = 4 * message.length + 1;
            const text = m._malloc(size);
            m.stringToUTF8(message, text, size);
            m._loamap_read_done(read, ERROR_IO, 0, 0, text);
            m._free(text);
            return;
        }
        const at = m._malloc(Math.max(bytes.length, 1));
        m.HEAPU8.set(bytes, at);
        m._loamap_read_done(read, OK, at, bytes.length, 0);
        m._free(at);
    }

    /** Answers every read still out (the renderer waits for them when destroyed). */
    close(m) {
        for (const read of this.pending) m._loamap_read_done(read, ERROR_IO, 0, 0, 0);
        this.pending.clear();
        this.closed = true;
    }
}

export class LoamapView {
    /** Fetches `options.pack` (a URL), opens it and starts drawing into `canvas`. */
    static async create(canvas, options = {}) {
        const view = new LoamapView(canvas, options);
        await view.init();
        return view;
    }

    constructor(canvas, options) {
        this.canvas = canvas;
        this.options = options;
        this.frames = 0;
        this.frameMs = [];
        this.onPick = options.onPick || null;
        this.listeners = [];
    }

    async init() {
        const m = await createLoamap({ print: (t) => console.log(t), printErr: (t) => console.warn(t) });
        this.m = m;
        const c = (name, ret, args) => m.cwrap(name, ret, args);
        this.api = {
            context: c('loamap_web_context', 'number', ['string', 'number']),
            lastError: c('loamap_last_error', 'string', []),
            packOpen: c('loamap_pack_open', 'number', ['string', 'number']),
            packOpenStream: c('loamap_web_pack_open_stream', 'number', ['number', 'string', 'number']),
            packInfo: c('loamap_pack_info', 'number', ['number', 'number', 'number', 'number']),
            create: c('loamap_renderer_create', 'number', ['number', 'number']),
            destroy: c('loamap_renderer_destroy', null, ['number']),
            packDestroy: c('loamap_pack_destroy', null, ['number']),
            setOptionsJson: c('loamap_set_options_json', 'number', ['number', 'string', 'number', 'number']),
            resize: c('loamap_resize', 'number', ['number', 'number', 'number', 'number']),
            lookAt: c('loamap_set_camera_look_at', 'number', ['number', 'number', 'number', 'number', 'number', 'number']),
            update: c('loamap_update', 'number', ['number', 'number']),
            needsFrame: c('loamap_needs_frame', 'number', ['number']),
            renderFrame: c('loamap_render_frame', 'number', ['number', 'number']),
            render: c('loamap_render', 'number', ['number', 'number', 'number', 'number']),
            panBegin: c('loamap_pan_begin', 'number', ['number', 'number', 'number']),
            panMove: c('loamap_pan_move', 'number', ['number', 'number', 'number']),
            panEnd: c('loamap_pan_end', 'number', ['number']),
            zoomAt: c('loamap_zoom_at', 'number', ['number', 'number', 'number', 'number']),
            rotate: c('loamap_rotate', 'number', ['number', 'number']),
            tilt: c('loamap_tilt', 'number', ['number', 'number']),
            groundAt: c('loamap_ground_at', 'number', ['number', 'number', 'number', 'number', 'number', 'number']),
            pick: c('loamap_pick', 'number', ['number', 'number', 'number', 'number', 'number', 'number']),
            featureInfo: c('loamap_feature_info', 'number', ['number', 'number', 'number']),
            setRouteEnu: c('loamap_set_route_enu', 'number', ['number', 'number', 'number']),
            routeBetween: c('loamap_route_between', 'number', ['number', 'number', 'number', 'number', 'number', 'number', 'number']),
            clearRoute: c('loamap_clear_route', 'number', ['number']),
            flyTo: c('loamap_fly_to', 'number', ['number', 'number', 'number', 'number', 'number', 'number', 'number']),
            contextLost: c('loamap_context_lost', 'number', ['number']),
            contextRestored: c('loamap_context_restored', 'number', ['number']),
            trimMemory: c('loamap_trim_memory', 'number', ['number', 'number']),
        };
        const rc = this.api.context('#' + this.canvas.id, this.options.preserveDrawingBuffer ? 1 : 0);
        if (rc !== OK) throw new Error(`loamap: no WebGL 2 context on #${this.canvas.id} (${rc})`);
        this.gl = this.canvas.getContext('webgl2'); // the context Emscripten made (for queries)

        const out = m._malloc(64);
        this.scratch = out;
        // Tiles by HTTP range where the server sends ranges (stream: false fetches the whole
        // pack); otherwise the whole pack into the in-memory file system.
        this.stream = this.options.stream === false ? null : await PackStream.open(this.options.pack);
        if (this.stream) {
            m.loamapRead = (id, offset, length, read) => this.stream.read(m, offset, length, read);
            this.check(this.api.packOpenStream(1, this.options.pack, out), 'open the pack');
        } else {
            const response = await fetch(this.options.pack);
            if (!response.ok) throw new Error(`loamap: ${this.options.pack}: HTTP ${response.status}`);
            m.FS.writeFile('/map.loapack', new Uint8Array(await response.arrayBuffer()));
            this.check(this.api.packOpen('/map.loapack', out), 'open the pack');
        }
        this.pack = m.getValue(out, 'i32');
        // The pack's origin: local metres <-> degrees for routes (loamap_pack_info).
        this.check(this.api.packInfo(this.pack, out + 16, out + 24, out + 32), 'read the pack');
        this.originLat = m.getValue(out + 24, 'double');
        this.originLon = m.getValue(out + 32, 'double');
        this.check(this.api.create(this.pack, out), 'create the renderer');
        this.renderer = m.getValue(out, 'i32');
        if (this.options.optionsJson) this.setOptions(this.options.optionsJson);
        this.resize(this.canvas.width, this.canvas.height);
        const o = this.options;
        if (o.lookAt || o.distance || o.pitch !== undefined || o.heading !== undefined) {
            const [x, y] = o.lookAt || [0, 0];
            this.check(this.api.lookAt(this.renderer, x, y, o.distance || 1000, o.pitch ?? 45,
                                       o.heading ?? 0), 'set the camera');
        }
        // The browser may take the context (a GPU reset, too many contexts): the renderer forgets
        // its GL objects and, once the context is back, makes them again; frames pause between.
        this.canvas.addEventListener('webglcontextlost', (e) => {
            e.preventDefault(); // asks for the context back
            this.check(this.api.contextLost(this.renderer), 'forget the lost context');
        });
        this.canvas.addEventListener('webglcontextrestored', () => {
            this.check(this.api.contextRestored(this.renderer), 'restore the context');
        });
        this.attachGestures();
        this.last = performance.now();
        this.idleSince = this.last;
        const loop = (now) => {
            this.raf = requestAnimationFrame(loop);
            this.tick(now);
        };
        this.raf = requestAnimationFrame(loop);
    }

    check(status, what) {
        if (status !== OK) throw new Error(`loamap: ${what}: ${this.api.lastError()}`);
    }

    setOptions(json) {
        const text = typeof json === 'string' ? json : JSON.stringify(json);
        this.check(this.api.setOptionsJson(this.renderer, text, 0, 0), 'set options');
    }

    resize(width, height) {
        this.canvas.width = width;
        this.canvas.height = height;
        this.check(this.api.resize(this.renderer, width, height, 1.0), 'resize');
    }

    // One animation frame: the clock advances, a frame is drawn only when one is needed.
    tick(now) {
        const dt = Math.min(0.25, Math.max(0, (now - this.last) / 1000));
        this.last = now;
        if (this.options.idleTourSeconds && now - this.idleSince > this.options.idleTourSeconds * 1000)
            this.api.rotate(this.renderer, 6 * dt); // the kiosk's idle tour: a slow turn
        if (!this.api.update(this.renderer, dt)) return;
        const t0 = performance.now();
        this.check(this.api.renderFrame(this.renderer, this.scratch), 'render');
        const complete = this.m.getValue(this.scratch, 'i32') !== 0;
        if (this.options.checkGlErrors) {
            const e = this.gl.getError();
            if (e !== this.gl.NO_ERROR) console.error(`loamap: WebGL error 0x${e.toString(16)}`);
        }
        this.frames++;
        this.frameMs.push(performance.now() - t0);
        if (complete && !this.api.needsFrame(this.renderer) && this.onReady) {
            const ready = this.onReady;
            this.onReady = null;
            ready(this.stats());
        }
    }

    stats() {
        const sorted = [...this.frameMs].sort((a, b) => a - b);
        const at = (q) => (sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : 0);
        const ext = this.gl.getExtension('WEBGL_debug_renderer_info');
        return {
            frames: this.frames,
            frame_ms_median: at(0.5),
            frame_ms_p95: at(0.95),
            gl_renderer: this.gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : this.gl.RENDERER),
            streamed: this.stream !== null,
            ranges_fetched: this.stream ? this.stream.fetched : 0,
        };
    }

    /** Draws frames until one is settled: every tile drawn, nothing moving. */
    async untilSettled() {
        for (let k = 0; k < 2000; ++k) {
            if (this.stream) await new Promise((r) => setTimeout(r, 1)); // the fetches answer
            this.check(this.api.render(this.renderer, this.canvas.width, this.canvas.height, this.scratch), 'render');
            if (this.m.getValue(this.scratch, 'i32') !== 0 && !this.api.needsFrame(this.renderer)) return;
            await new Promise((r) => setTimeout(r, 0));
        }
    }

    /** Draws frames until every tile they need is drawn. */
    async untilComplete() {
        for (let k = 0; k < 2000; ++k) {
            if (this.stream) await new Promise((r) => setTimeout(r, 1)); // the fetches answer
            this.check(this.api.render(this.renderer, this.canvas.width, this.canvas.height, this.scratch), 'render');
            if (this.m.getValue(this.scratch, 'i32') !== 0) return;
            await new Promise((r) => setTimeout(r, 0));
        }
    }

    /** Frame times (ms) of an orbit about `lookAt` (the heading turns once over `frames`), each
     *  frame drawn and waited for with a one-pixel read-back, as loamap-bench waits for glFinish
     *  and the MapLibre benchmark page for its canvas. Stops the page's own frame loop. */
    async orbit(frames, lookAt, distance, pitch, heading) {
        cancelAnimationFrame(this.raf);
        const gl = this.gl, pixel = new Uint8Array(4);
        const at = (h) => this.check(this.api.lookAt(this.renderer, lookAt[0], lookAt[1], distance, pitch, h), 'camera');
        for (let i = 0; i < 8; ++i) { // every tile of the orbit, loaded
            at(heading + 45 * i);
            await this.untilComplete();
        }
        const times = [];
        for (let i = -1; i < frames; ++i) {
            at(heading + (360 * Math.max(i, 0)) / frames);
            const t0 = performance.now();
            this.check(this.api.render(this.renderer, this.canvas.width, this.canvas.height, this.scratch), 'render');
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            if (i >= 0) times.push(performance.now() - t0);
            await new Promise((r) => setTimeout(r, 0));
        }
        return { times, renderer: this.stats().gl_renderer };
    }

    /** The feature id under canvas pixel (x, y) (0: none). */
    pick(x, y) {
        this.check(this.api.pick(this.renderer, Math.round(x), Math.round(y), this.canvas.width,
                                 this.canvas.height, this.scratch), 'pick');
        return this.m.getValue(this.scratch, 'i32') >>> 0;
    }

    /** The feature's name and kind (loamap_feature_info). */
    featureInfo(id) {
        const rec = this.m._malloc(128);
        try {
            if (this.api.featureInfo(this.renderer, id, rec) !== OK) return null;
            // loamap_feature_record: id, kind*, name* (wasm32: 4-byte fields).
            return { id, kind: this.m.UTF8ToString(this.m.getValue(rec + 4, 'i32')),
                     name: this.m.UTF8ToString(this.m.getValue(rec + 8, 'i32')) };
        } finally {
            this.m._free(rec);
        }
    }

    /** The ground (local metres) under canvas pixel (x, y), or null (the sky). */
    groundAt(x, y) {
        const p = this.scratch + 8;
        if (this.api.groundAt(this.renderer, x, y, p, p + 8, 0) !== OK) return null;
        return [this.m.getValue(p, 'double'), this.m.getValue(p + 8, 'double')];
    }

    /** Local metres to degrees (the pack's origin, a local tangent plane: within a city). */
    toLatLon([x, y]) {
        const lat = this.originLat + y / 111132.954;
        const lon = this.originLon + x / (111319.49 * Math.cos((this.originLat * Math.PI) / 180));
        return [lat, lon];
    }

    /** The shortest route by car between two ground points (local metres). */
    route(from, to) {
        const [la, lo] = this.toLatLon(from), [lb, lob] = this.toLatLon(to);
        this.check(this.api.routeBetween(this.renderer, la, lo, lb, lob, 0, 0), 'route');
    }

    attachGestures() {
        const c = this.canvas, r = this.renderer, api = this.api;
        const pointers = new Map();
        let moved = 0, lastPinch = null, dragButton = 0;
        const xy = (e) => {
            const b = c.getBoundingClientRect();
            return [(e.clientX - b.left) * (c.width / b.width), (e.clientY - b.top) * (c.height / b.height)];
        };
        const on = (type, fn, opts) => {
            c.addEventListener(type, fn, opts);
            this.listeners.push([type, fn]);
        };
        const pinch = () => {
            const [a, b] = [...pointers.values()];
            return { mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], d: Math.hypot(a[0] - b[0], a[1] - b[1]),
                     angle: Math.atan2(b[1] - a[1], b[0] - a[0]) };
        };
        on('pointerdown', (e) => {
            this.idleSince = performance.now();
            c.setPointerCapture(e.pointerId);
            pointers.set(e.pointerId, xy(e));
            moved = 0;
            dragButton = e.button === 2 || e.shiftKey ? 2 : 0;
            if (pointers.size === 1 && dragButton === 0) api.panBegin(r, ...xy(e));
            if (pointers.size === 2) {
                api.panEnd(r);
                lastPinch = pinch();
            }
        });
        on('pointermove', (e) => {
            if (!pointers.has(e.pointerId)) return;
            this.idleSince = performance.now();
            const [px, py] = pointers.get(e.pointerId), [x, y] = xy(e);
            pointers.set(e.pointerId, [x, y]);
            moved += Math.hypot(x - px, y - py);
            if (pointers.size === 2) { // pinch: zoom about the middle, turn with the fingers
                const p = pinch();
                if (lastPinch.d > 0) api.zoomAt(r, p.mid[0], p.mid[1], lastPinch.d / Math.max(p.d, 1));
                api.rotate(r, ((p.angle - lastPinch.angle) * 180) / Math.PI);
                lastPinch = p;
            } else if (dragButton === 2) { // right or shift drag: turn and tilt
                api.rotate(r, (x - px) * 0.3);
                api.tilt(r, (py - y) * 0.3);
            } else {
                api.panMove(r, x, y);
            }
        });
        const up = (e) => {
            if (!pointers.has(e.pointerId)) return;
            pointers.delete(e.pointerId);
            if (pointers.size === 0 && dragButton === 0) api.panEnd(r);
            if (pointers.size === 0 && moved < 4 && e.button === 0) this.click(...xy(e), e);
        };
        on('pointerup', up);
        on('pointercancel', up);
        on('wheel', (e) => {
            e.preventDefault();
            this.idleSince = performance.now();
            api.zoomAt(r, ...xy(e), Math.exp(e.deltaY * 0.002));
        }, { passive: false });
        on('contextmenu', (e) => e.preventDefault());
    }

    // A click picks (the name of what is under it); with alt, it sets the route's ends.
    click(x, y, e) {
        if (e.altKey) {
            const g = this.groundAt(x, y);
            if (!g) return;
            if (!this.routeFrom || this.routeTo) {
                this.routeFrom = g;
                this.routeTo = null;
                this.api.clearRoute(this.renderer);
            } else {
                this.routeTo = g;
                try {
                    this.route(this.routeFrom, this.routeTo);
                } catch (err) {
                    console.warn(String(err));
                }
            }
            return;
        }
        const id = this.pick(x, y);
        if (this.onPick) this.onPick(id, id ? this.featureInfo(id) : null);
    }

    destroy() {
        cancelAnimationFrame(this.raf);
        for (const [type, fn] of this.listeners) this.canvas.removeEventListener(type, fn);
        if (this.stream) this.stream.close(this.m);
        this.api.destroy(this.renderer);
        this.api.packDestroy(this.pack);
        this.m._free(this.scratch);
        this.m._loamap_web_release();
    }
}
