/* SPDX-License-Identifier: MIT */
/*
 * A navigation app in C (docs/embedding.md): a car route between two points, then a drive along
 * it replayed as a phone's GPS would report it (a fix a second, a few metres of noise), with
 * the follow camera course up and the next maneuver announced as it changes. SDL2 owns the
 * window and the GL ES 3 context.
 *
 *   loamap-follow PACK.loapack LAT,LON LAT,LON                 in a window, in real time
 *   loamap-follow PACK.loapack LAT,LON LAT,LON --out FILE.png  headless and fast: a frame per
 *                                                              second of the drive, the last
 *                                                              written to FILE.png
 */
#include "sdl_gles.h"

#include <loamap/loamap.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char *what, const char *why) {
    return exampleFail("loamap-follow", what, why);
}

/* The point `d` metres along the polyline xy (n points), and the direction there. */
static void along(const double *xy, size_t n, double d, double *x, double *y, double *headingDeg) {
    for (size_t i = 0; i + 1 < n; ++i) {
        const double dx = xy[2 * i + 2] - xy[2 * i], dy = xy[2 * i + 3] - xy[2 * i + 1];
        const double len = sqrt(dx * dx + dy * dy);
        if (d <= len || i + 2 == n) {
            const double t = len > 0.0 ? fmin(d / len, 1.0) : 0.0;
            *x = xy[2 * i] + t * dx, *y = xy[2 * i + 1] + t * dy;
            *headingDeg = fmod(atan2(dx, dy) * 180.0 / 3.14159265358979 + 360.0, 360.0);
            return;
        }
        d -= len;
    }
    *x = xy[0], *y = xy[1], *headingDeg = NAN;
}

int main(int argc, char **argv) {
    double from[2], to[2];
    if ((argc != 4 && !(argc == 6 && strcmp(argv[4], "--out") == 0)) ||
        sscanf(argv[2], "%lf,%lf", &from[0], &from[1]) != 2 ||
        sscanf(argv[3], "%lf,%lf", &to[0], &to[1]) != 2) {
        fprintf(stderr, "usage: loamap-follow PACK.loapack LAT,LON LAT,LON [--out FILE.png]\n");
        return 2;
    }
    const char *out = argc == 6 ? argv[5] : NULL;
    SDL_GLContext gl = NULL;
    SDL_Window *window = openGlesWindow("loamap-follow", 480, 640, 0, &gl);
    if (!window) return fail("no GL ES 3 window", SDL_GetError());

    loamap_pack *pack = NULL;
    loamap_renderer *map = NULL;
    if (loamap_pack_open(argv[1], &pack) != LOAMAP_OK) return fail(argv[1], loamap_last_error());
    if (loamap_renderer_create(pack, &map) != LOAMAP_OK)
        return fail("renderer", loamap_last_error());
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window, &w, &h);
    loamap_resize(map, w, h, 1.0);
    double length = 0.0;
    if (loamap_route_between(map, from[0], from[1], to[0], to[1], 0, &length) != LOAMAP_OK)
        return fail("route", loamap_last_error());
    size_t n = 0;
    loamap_get_route(map, NULL, 0, &n);
    double *xy = malloc(n * 2 * sizeof(double));
    if (!xy) return fail("route", "out of memory");
    loamap_get_route(map, xy, n, &n);
    printf("route: %.0f m, %zu maneuvers\n", length, loamap_maneuver_count(map));
    loamap_set_follow(map, LOAMAP_FOLLOW_COURSE_UP, 350.0, 55.0, 0.75);

    const double speed = 12.0, dt = 1.0 / 30.0; /* m/s; frames of the replay */
    int announced = -1, frame = 0, complete = 0;
    unsigned noise = 12345u;
    for (double t = 0.0; t <= length / speed + 2.0; t += dt, ++frame) {
        if (frame % 30 == 0) { /* a fix a second, within about 3 m of the truth */
            double x, y, heading;
            along(xy, n, speed * t, &x, &y, &heading);
            noise = noise * 1103515245u + 12345u;
            const double nx = ((noise >> 16) % 601) / 100.0 - 3.0;
            noise = noise * 1103515245u + 12345u;
            const double ny = ((noise >> 16) % 601) / 100.0 - 3.0;
            loamap_set_location_enu(map, x + nx, y + ny, heading, speed, 5.0, NAN);
            loamap_progress p;
            loamap_route_progress(map, &p);
            if (p.valid && p.next_maneuver != announced && p.next_maneuver >= 0) {
                loamap_maneuver m;
                loamap_get_maneuver(map, (size_t)p.next_maneuver, &m);
                const int onto = *m.street && strcmp(m.type, "arrive") != 0;
                printf("in %4.0f m: %s%s%s%s%s\n", p.to_next_m, m.type, *m.modifier ? " " : "",
                       m.modifier, onto ? " onto " : "", onto ? m.street : "");
                announced = p.next_maneuver;
            }
        }
        const int due = loamap_update(map, dt);
        if (out && frame % 30 != 29) continue; /* headless: a frame per second of the drive */
        if (due || out) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            if (loamap_render_frame(map, &complete) != LOAMAP_OK)
                return fail("render", loamap_last_error());
            if (!out) SDL_GL_SwapWindow(window);
        }
        SDL_Event e;
        while (SDL_PollEvent(&e))
            if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE))
                t = 1e9;
        if (!out) SDL_Delay(33);
    }
    loamap_progress p;
    loamap_route_progress(map, &p);
    printf("arrived: %.0f m travelled, %.0f m left\n", p.travelled_m, p.remaining_m);
    if (out) {
        for (int k = 0; k < 100 && !complete; ++k) /* the last tiles in */
            loamap_render_frame(map, &complete);
        if (!savePng(out, w, h)) return fail(out, "cannot write the picture");
    }
    free(xy);
    loamap_renderer_destroy(map);
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return p.remaining_m < 50.0 ? 0 : fail("drive", "did not reach the end of the route");
}
