/* SPDX-License-Identifier: MIT */
/*
 * The smallest app that embeds loamap through its C API only (docs/embedding.md): SDL2 owns the
 * window and the GL ES 3 context, loamap draws into it. Drag pans, the wheel zooms about the
 * cursor, right-drag turns, Esc quits. The loop draws only when loamap_update asks for a frame.
 *
 *   loamap-embed PACK.loapack                 a window
 *   loamap-embed PACK.loapack --out FILE.png  no input: a scripted pan, then FILE.png (CI runs
 *                                             it with SDL_VIDEODRIVER=offscreen)
 */
#include "sdl_gles.h"

#include <loamap/loamap.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char *what, const char *why) {
    return exampleFail("loamap-embed", what, why);
}

int main(int argc, char **argv) {
    if (argc != 2 && !(argc == 4 && strcmp(argv[2], "--out") == 0)) {
        fprintf(stderr, "usage: loamap-embed PACK.loapack [--out FILE.png]\n");
        return 2;
    }
    const char *out = argc == 4 ? argv[3] : NULL;
    SDL_GLContext gl = NULL;
    SDL_Window *window =
        openGlesWindow("loamap", 640, 480, SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI, &gl);
    if (!window) return fail("no GL ES 3 window", SDL_GetError());

    /* The pack and the renderer: on the thread whose context is current. */
    loamap_pack *pack = NULL;
    loamap_renderer *map = NULL;
    if (loamap_pack_open(argv[1], &pack) != LOAMAP_OK) return fail(argv[1], loamap_last_error());
    if (loamap_renderer_create(pack, &map) != LOAMAP_OK)
        return fail("renderer", loamap_last_error());
    loamap_set_camera_limits(map, 50.0, 20000.0, 10.0, 90.0);

    int w = 0, h = 0, winW = 0, winH = 0;
    SDL_GL_GetDrawableSize(window, &w, &h);
    SDL_GetWindowSize(window, &winW, &winH);
    double ratio = winW > 0 ? (double)w / winW : 1.0; /* window points -> framebuffer pixels */
    loamap_resize(map, w, h, ratio);

    int frames = 0, step = 0, running = 1, complete = 0;
    Uint64 last = SDL_GetPerformanceCounter();
    while (running) {
        const Uint64 now = SDL_GetPerformanceCounter();
        double dt = (double)(now - last) / (double)SDL_GetPerformanceFrequency();
        last = now;
        if (out) {
            dt = 1.0 / 60.0; /* scripted: a steady clock, a pan, then wait for rest */
            if (step == 30) loamap_pan_begin(map, w * 0.5, h * 0.5);
            if (step > 30 && step <= 50) loamap_pan_move(map, w * 0.5 - 4.0 * (step - 30), h * 0.5);
            if (step == 50) loamap_pan_end(map);
            step++;
        }
        if (loamap_update(map, dt)) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            if (loamap_render_frame(map, &complete) != LOAMAP_OK)
                return fail("render", loamap_last_error());
            frames++;
            if (out && step > 50 && complete && !loamap_update(map, 0.0)) break; /* at rest */
            SDL_GL_SwapWindow(window);
        } else if (out && step > 50) {
            break; /* nothing left to draw: the last frame is still in the back buffer */
        }
        if (out && step > 2000) return fail(out, "the map never came to rest");
        SDL_Event e;
        /* Render on demand: an idle map sleeps here instead of drawing. */
        int got =
            out || loamap_needs_frame(map) ? SDL_PollEvent(&e) : SDL_WaitEventTimeout(&e, 250);
        for (; got; got = SDL_PollEvent(&e)) {
            if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE))
                running = 0;
            else if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
                SDL_GL_GetDrawableSize(window, &w, &h);
                loamap_resize(map, w, h, ratio);
            } else if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT)
                loamap_pan_begin(map, e.button.x * ratio, e.button.y * ratio);
            else if (e.type == SDL_MOUSEMOTION && (e.motion.state & SDL_BUTTON_LMASK))
                loamap_pan_move(map, e.motion.x * ratio, e.motion.y * ratio);
            else if (e.type == SDL_MOUSEMOTION && (e.motion.state & SDL_BUTTON_RMASK)) {
                loamap_rotate(map, e.motion.xrel * 0.3);
                loamap_tilt(map, e.motion.yrel * 0.2);
            } else if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT)
                loamap_pan_end(map);
            else if (e.type == SDL_MOUSEWHEEL) {
                int x = 0, y = 0;
                SDL_GetMouseState(&x, &y);
                loamap_zoom_at(map, x * ratio, y * ratio, e.wheel.y > 0 ? 1.2 : 1.0 / 1.2);
            }
        }
    }
    if (out) {
        if (!savePng(out, w, h)) return fail(out, "cannot write the picture");
        printf("loamap-embed: %d frames drawn, at rest; wrote %s\n", frames, out);
    }
    loamap_renderer_destroy(map);
    loamap_pack_destroy(pack);
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return 0;
}
