// A small OSMesa canvas for tests: RGBA8, row 0 at the bottom, window
// coordinates (glOrtho(0, w, 0, h, -1, 1)), cleared to 0.
#pragma once
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

struct Offscreen {
    int w, h;
    std::vector<uint8_t> px;
    OSMesaContext ctx;
    bool current; // the context was created and made current (check it: ok())
    Offscreen(int width, int height, GLenum format = OSMESA_RGBA) : w(width), h(height), px(size_t(width) * height * 4)
    {
        ctx = OSMesaCreateContextExt(format, 24, 8, 0, nullptr);
        current = ctx && OSMesaMakeCurrent(ctx, px.data(), GL_UNSIGNED_BYTE, w, h);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, w, 0, h, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    ~Offscreen() { OSMesaDestroyContext(ctx); }
    bool ok() const { return current; }
    const uint8_t *at(int x, int y) const { return &px[(size_t(y) * w + x) * 4]; }
    int count_nonzero() const
    {
        int n = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) n += at(x, y)[0] || at(x, y)[1] || at(x, y)[2];
        return n;
    }
};

// Deterministic generator for test geometry.
struct Rng {
    uint32_t s;
    explicit Rng(uint32_t seed) : s(seed) {}
    float next()
    {
        s = s * 1664525u + 1013904223u;
        return float(s >> 8) / 16777216.0f;
    }
};
