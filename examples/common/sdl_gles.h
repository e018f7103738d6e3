/* SPDX-License-Identifier: MIT */
/*
 * What the examples share: a GL ES 3 window from SDL2 (SDL owns the window and the context,
 * loamap draws into it), errors to stderr, and the framebuffer written as PNG. Include it in
 * one file of a program (it holds stb_image_write's implementation).
 */
#pragma once

#include <GLES3/gl3.h>

#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

/* Prints "<tool>: error: <what>: <why>" and returns 1 (the exit status). */
static int exampleFail(const char *tool, const char *what, const char *why) {
    fprintf(stderr, "%s: error: %s: %s\n", tool, what, why);
    return 1;
}

/* A window with a current GL ES 3.0 context and a depth buffer; NULL (SDL_GetError says why)
 * when there is none. */
static SDL_Window *openGlesWindow(const char *title, int width, int height, Uint32 flags,
                                  SDL_GLContext *gl) {
    SDL_SetHint(SDL_HINT_OPENGL_ES_DRIVER, "1"); /* GL ES through EGL */
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return NULL;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    SDL_Window *window = SDL_CreateWindow(title, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                          width, height, SDL_WINDOW_OPENGL | flags);
    *gl = window ? SDL_GL_CreateContext(window) : NULL;
    if (!*gl && window) SDL_DestroyWindow(window);
    return *gl ? window : NULL;
}

/* Reads the bound framebuffer (rows bottom-up in GL) and writes it top-down as PNG. */
static int savePng(const char *path, int w, int h) {
    unsigned char *px = malloc((size_t)w * h * 4);
    if (!px) return 0;
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int ok = stbi_write_png(path, w, h, 4, px + (size_t)(h - 1) * w * 4, -w * 4);
    free(px);
    return ok;
}
