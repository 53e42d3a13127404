// Hidden-surface removal inside the pipeline (GL_SOFTGL_hidden_surface,
// raster/hsr.h): depth sort and scan-line against the z-buffer on the same
// scenes, counting the pixels where they differ and why; the fallbacks
// for state that cannot be ordered; the API, extension string, environment
// and SOFTGL_DEBUG line.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <strings.h>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "offscreen.h"
#include "hsr_diff.h"
#include "hsr_scenes.h"

#include <softgl/softgl.h>

extern "C" {
#include "raster/hsr.h"
}

namespace {

struct Frame {
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
    std::vector<uint32_t> depth; // 24-bit depth values
    sgl_hsr_counts counts{};
};

// Draws the scene with the method into a fresh context and reads colour
// and depth back (glReadPixels is a flush point but not a frame end, so
// the frame's counts are still there to read).
Frame render(GLenum method, int w, int h, const std::function<void()> &scene)
{
    Offscreen o(w, h);
    EXPECT_TRUE(o.ok());
    softglHiddenSurface(method);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    scene();
    Frame f;
    f.w = w;
    f.h = h;
    f.rgba.resize(size_t(w) * h * 4);
    f.depth.resize(size_t(w) * h);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, f.rgba.data());
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f.depth.data());
    for (auto &d : f.depth) d >>= 8; // GL_UNSIGNED_INT replicates the 24 bits into 32
    f.counts = sgl_hsr_frame_counts(sgl_current_context());
    return f;
}

// Pixels whose colour differs from the z-buffer's, split by how far apart
// the depths written there are (hsr_diff.h).
using Diff = hsr_diff;

Diff compare(const Frame &zb, const Frame &m, uint32_t near)
{
    return hsr_compare(zb.rgba.data(), zb.depth.data(), m.rgba.data(), m.depth.data(), zb.depth.size(), near, nullptr);
}

void report(const char *scene, const char *method, const Frame &f, const Diff &d)
{
    std::printf("%s %s: %ld polygons, %ld splits, %ld swaps, %ld unresolved, %ld spans, %ld fallbacks; %d pixels differ from the "
                "z-buffer (%d at equal depth, %d within a few units, %d further; worst %u units)\n",
                scene, method, f.counts.polygons, f.counts.splits, f.counts.swaps, f.counts.unresolved, f.counts.spans, f.counts.fallbacks,
                d.colour, d.equal, d.near, d.wrong, d.worst);
}

// Scenes without intersections: the images are the z-buffer's except at
// equal depth. The bound on `near` pixels is the measured one (see
// docs/HIDDEN_SURFACE.md).
void expect_like_zbuffer(const char *name, int w, int h, const std::function<void()> &scene, int max_colour,
                         int max_near, bool expect_splits)
{
    Frame zb = render(GL_ZBUFFER_SOFTGL, w, h, scene);
    for (GLenum m : {GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL}) {
        const char *mn = m == GL_DEPTH_SORT_SOFTGL ? "depth_sort" : "scanline";
        Frame f = render(m, w, h, scene);
        Diff d = compare(zb, f, 16);
        report(name, mn, f, d);
        EXPECT_GT(f.counts.polygons, 0) << name << " " << mn;
        EXPECT_EQ(f.counts.fallbacks, 0) << name << " " << mn;
        EXPECT_EQ(d.wrong, 0) << name << " " << mn;
        EXPECT_LE(d.near, max_near) << name << " " << mn;
        EXPECT_LE(d.colour, max_colour) << name << " " << mn;
        if (m == GL_DEPTH_SORT_SOFTGL && expect_splits) {
            EXPECT_GT(f.counts.splits, 0) << name;
        }
        if (m == GL_SCANLINE_SOFTGL) {
            EXPECT_GT(f.counts.spans, 0) << name;
        }
        // the depth buffer ends as the z-buffer's wherever the colours agree
        int depth_off = 0;
        for (size_t i = 0; i < zb.depth.size(); i++)
            depth_off += !memcmp(&zb.rgba[4 * i], &f.rgba[4 * i], 3) && zb.depth[i] != f.depth[i];
        EXPECT_EQ(depth_off, 0) << name << " " << mn;
    }
}

TEST(HsrPipeline, SolidsLikeZbuffer)
{
    expect_like_zbuffer("solids", 320, 240, [] { hsr_scene_solids(320, 240, 24); }, 0, 0, false);
}

TEST(HsrPipeline, GearsLikeZbuffer)
{
    for (float angle : {0.0f, 17.0f, 40.0f}) {
        std::string name = "gears@" + std::to_string(int(angle));
        expect_like_zbuffer(name.c_str(), 300, 300, [angle] { hsr_scene_gears(300, 300, angle); }, 0, 0, false);
    }
}

TEST(HsrPipeline, CourseFigureLikeZbuffer)
{
    // cyclic sticks and piercing triangles: depth sort must split
    expect_like_zbuffer("course", 360, 260, [] { hsr_scene_course(360, 260); }, 0, 0, true);
}

TEST(HsrPipeline, RandomIntersectingTriangles)
{
    for (unsigned seed : {1u, 2u, 3u})
        expect_like_zbuffer("random", 256, 256, [seed] { hsr_scene_random(256, 256, 150, seed); }, 0, 0, true);
}

// Where two surfaces lie in one plane and overlap (a decal drawn over a
// wall, z-fighting), their depths are equal at every shared pixel centre:
// the z-buffer's GL_LESS keeps the first one drawn, depth sort paints the
// later one over it, scan-line takes the later face. Those pixels, and only
// those, differ -- the exception the methods are allowed.
TEST(HsrPipeline, CoplanarOverlapDiffersOnlyAtEqualDepth)
{
    auto scene = [] {
        hsr_scene_random(128, 128, 20, 5);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0), glVertex3f(-1, -1, 0), glVertex3f(1, -1, 0), glVertex3f(0, 1, 0);
        glColor3f(0, 0, 1), glVertex3f(-1, 1, 0), glVertex3f(1, 1, 0), glVertex3f(0, -1, 0);
        glEnd();
    };
    Frame zb = render(GL_ZBUFFER_SOFTGL, 128, 128, scene);
    for (GLenum m : {GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL}) {
        Frame f = render(m, 128, 128, scene);
        Diff d = compare(zb, f, 16);
        report("coplanar", m == GL_DEPTH_SORT_SOFTGL ? "depth_sort" : "scanline", f, d);
        EXPECT_GT(d.equal, 200);      // the overlap not hidden by the other triangles: 308 pixels
        EXPECT_EQ(d.colour, d.equal); // nothing else
        EXPECT_EQ(f.counts.fallbacks, 0);
    }
}

// 400 triangles piercing each other everywhere (tests/ref's
// depth_intersecting kind): scan-line still gives the z-buffer's image;
// the course's depth sort meets cycles it cannot cut there (pieces it would
// paint unordered), so the batch is drawn by the z-buffer and counted.
TEST(HsrPipeline, WindowSpaceIntersectingTriangles)
{
    for (unsigned seed : {1u, 2u}) {
        auto scene = [seed] { hsr_scene_window_random(256, 256, 400, seed); };
        Frame zb = render(GL_ZBUFFER_SOFTGL, 256, 256, scene);
        Frame sl = render(GL_SCANLINE_SOFTGL, 256, 256, scene);
        Diff d = compare(zb, sl, 16);
        report("window_random", "scanline", sl, d);
        EXPECT_EQ(d.colour, 0);
        EXPECT_EQ(sl.counts.fallbacks, 0);
        Frame ds = render(GL_DEPTH_SORT_SOFTGL, 256, 256, scene);
        report("window_random", "depth_sort", ds, compare(zb, ds, 16));
        EXPECT_EQ(zb.rgba, ds.rgba);
        EXPECT_EQ(zb.depth, ds.depth);
        EXPECT_EQ(ds.counts.reason[SGL_HSR_FALLBACK_CYCLE], 1);
        EXPECT_GT(ds.counts.unresolved, 0);
    }
}

// State the methods cannot order is drawn by the z-buffer, bytes for bytes,
// and the reason is counted.
void expect_fallback(int reason, const std::function<void()> &scene)
{
    Frame zb = render(GL_ZBUFFER_SOFTGL, 128, 128, scene);
    for (GLenum m : {GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL}) {
        Frame f = render(m, 128, 128, scene);
        EXPECT_EQ(zb.rgba, f.rgba) << sgl_hsr_reason_name(reason);
        EXPECT_EQ(zb.depth, f.depth) << sgl_hsr_reason_name(reason);
        EXPECT_GE(f.counts.fallbacks, 1) << sgl_hsr_reason_name(reason);
        EXPECT_GE(f.counts.reason[reason], 1) << sgl_hsr_reason_name(reason);
    }
}

TEST(HsrPipeline, FallbackDepthFunc)
{
    expect_fallback(SGL_HSR_FALLBACK_DEPTH_FUNC, [] {
        hsr_scene_random(128, 128, 40, 7); // a batch the methods draw
        glClearDepth(0.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthFunc(GL_GREATER); // and one they cannot
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0), glVertex3f(-1, -1, -0.5f), glVertex3f(1, -1, -0.5f), glVertex3f(0, 1, 0.5f);
        glColor3f(0, 1, 0), glVertex3f(-1, 1, -0.2f), glVertex3f(1, 1, 0.2f), glVertex3f(0, -1, 0.0f);
        glEnd();
    });
}

TEST(HsrPipeline, FallbackDepthWritesOff)
{
    expect_fallback(SGL_HSR_FALLBACK_DEPTH_WRITES, [] {
        hsr_scene_random(128, 128, 30, 11);
        glDepthMask(GL_FALSE);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 1), glVertex3f(-1, -1, 0), glVertex3f(1, -1, 0), glVertex3f(0, 1, 0);
        glEnd();
        glDepthMask(GL_TRUE);
    });
}

TEST(HsrPipeline, FallbackBlending)
{
    expect_fallback(SGL_HSR_FALLBACK_BLEND, [] {
        hsr_scene_random(128, 128, 30, 12);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glBegin(GL_TRIANGLES);
        glColor4f(1, 1, 1, 0.5f), glVertex3f(-1, -1, 0), glVertex3f(1, -1, 0), glVertex3f(0, 1, 0);
        glEnd();
        glDisable(GL_BLEND);
    });
}

TEST(HsrPipeline, FallbackDepthNotCleared)
{
    // a batch that starts on the depths of an earlier one (a flush between
    // them) cannot replace the depth test by order
    expect_fallback(SGL_HSR_FALLBACK_DEPTH_UNKNOWN, [] {
        hsr_scene_random(128, 128, 30, 13);
        glFlush();
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 1), glVertex3f(-1, -1, -0.2f), glVertex3f(1, -1, 0.3f), glVertex3f(0, 1, 0);
        glEnd();
    });
}

TEST(HsrPipeline, FallbackOcclusionQuery)
{
    // the samples counted are the z-buffer's: the batch drawn inside the
    // query is drawn (by the z-buffer) before glEndQuery
    GLuint samples[3] = {0, 0, 0};
    int i = 0;
    for (GLenum m : {GL_ZBUFFER_SOFTGL, GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL}) {
        Frame f = render(m, 128, 128, [&samples, i] {
            GLuint q;
            glGenQueries(1, &q);
            glBeginQuery(GL_SAMPLES_PASSED, q);
            hsr_scene_random(128, 128, 30, 14);
            glEndQuery(GL_SAMPLES_PASSED);
            glGetQueryObjectuiv(q, GL_QUERY_RESULT, &samples[i]);
            glDeleteQueries(1, &q);
        });
        if (m != GL_ZBUFFER_SOFTGL) {
            EXPECT_GE(f.counts.reason[SGL_HSR_FALLBACK_QUERY], 1);
        }
        i++;
    }
    EXPECT_GT(samples[0], 0u);
    EXPECT_EQ(samples[1], samples[0]);
    EXPECT_EQ(samples[2], samples[0]);
}

TEST(HsrPipeline, UntestedDrawingKeepsItsOrder)
{
    // a depth-test-off overlay after the sorted batch stays on top
    auto scene = [] {
        hsr_scene_random(128, 128, 40, 21);
        glDisable(GL_DEPTH_TEST);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 1), glVertex3f(-0.3f, -0.3f, 0.9f), glVertex3f(0.3f, -0.3f, 0.9f), glVertex3f(0, 0.3f, 0.9f);
        glEnd();
        glBegin(GL_LINES);
        glColor3f(1, 1, 0), glVertex3f(-1, 0, 0), glVertex3f(1, 0, 0);
        glEnd();
    };
    Frame zb = render(GL_ZBUFFER_SOFTGL, 128, 128, scene);
    Frame ds = render(GL_DEPTH_SORT_SOFTGL, 128, 128, scene);
    Diff d = compare(zb, ds, 16);
    EXPECT_EQ(d.wrong, 0);
    EXPECT_EQ(ds.counts.fallbacks, 0);
    EXPECT_EQ(ds.counts.batches, 1);
}

TEST(HsrApi, EnumsQueryAndExtension)
{
    Offscreen o(16, 16);
    ASSERT_TRUE(o.ok());
    GLint m = 0;
    softglHiddenSurface(GL_DEPTH_SORT_SOFTGL);
    glGetIntegerv(GL_HIDDEN_SURFACE_SOFTGL, &m);
    EXPECT_EQ(m, GL_DEPTH_SORT_SOFTGL);
    softglHiddenSurface(GL_SCANLINE_SOFTGL);
    glGetIntegerv(GL_HIDDEN_SURFACE_SOFTGL, &m);
    EXPECT_EQ(m, GL_SCANLINE_SOFTGL);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    softglHiddenSurface(GL_LESS);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetIntegerv(GL_HIDDEN_SURFACE_SOFTGL, &m);
    EXPECT_EQ(m, GL_SCANLINE_SOFTGL);
    glBegin(GL_TRIANGLES);
    softglHiddenSurface(GL_ZBUFFER_SOFTGL);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    ASSERT_NE(ext, nullptr);
    EXPECT_NE((std::string(" ") + ext + " ").find(" GL_SOFTGL_hidden_surface "), std::string::npos);
    // found by name too, as extension functions are
    EXPECT_EQ((void *)OSMesaGetProcAddress("softglHiddenSurface"), (void *)&softglHiddenSurface);
}

// SOFTGL_HSR sets the method of new contexts; ctest runs this also with
// SOFTGL_HSR=scanline (tests/hsr/CMakeLists.txt).
TEST(HsrEnv, MethodFromEnvironment)
{
    const char *v = getenv("SOFTGL_HSR");
    GLint expect = GL_ZBUFFER_SOFTGL;
    if (v && !strcasecmp(v, "depth_sort")) expect = GL_DEPTH_SORT_SOFTGL; // any case, as env.c reads it
    if (v && !strcasecmp(v, "scanline")) expect = GL_SCANLINE_SOFTGL;
    Offscreen o(16, 16);
    ASSERT_TRUE(o.ok());
    GLint m = 0;
    glGetIntegerv(GL_HIDDEN_SURFACE_SOFTGL, &m);
    EXPECT_EQ(m, expect);
}

// SOFTGL_DEBUG=1: one line per frame naming the method and its counts.
TEST(HsrDebug, OneLinePerFrame)
{
    setenv("SOFTGL_DEBUG", "1", 1);
    testing::internal::CaptureStderr();
    {
        Offscreen o(200, 200);
        ASSERT_TRUE(o.ok());
        softglHiddenSurface(GL_DEPTH_SORT_SOFTGL);
        hsr_scene_course(200, 200);
        glFinish();
        glFinish(); // nothing drawn since the last frame: no line
        glDepthFunc(GL_GREATER);
        glBegin(GL_TRIANGLES);
        glVertex3f(0, 0, 0), glVertex3f(100, 0, 0), glVertex3f(0, 100, 0);
        glEnd();
        glFinish();
    }
    std::string err = testing::internal::GetCapturedStderr();
    unsetenv("SOFTGL_DEBUG");
    std::printf("%s", err.c_str());
    std::regex first("softgl: hsr depth_sort: 1[0-9] polygons, [1-9][0-9]* splits, 0 fallbacks\n");
    std::regex second("softgl: hsr depth_sort: 1 polygons, 0 splits, 1 fallbacks \\(1 depth func\\)\n");
    std::smatch m;
    std::vector<std::string> lines;
    size_t p = 0;
    while (p < err.size()) {
        size_t e = err.find('\n', p);
        if (e == std::string::npos) e = err.size() - 1;
        std::string line = err.substr(p, e - p + 1);
        if (line.rfind("softgl: hsr", 0) == 0) lines.push_back(line);
        p = e + 1;
    }
    ASSERT_EQ(lines.size(), 2u) << err;
    EXPECT_TRUE(std::regex_match(lines[0], first)) << lines[0];
    EXPECT_TRUE(std::regex_match(lines[1], second)) << lines[1];
}

} // namespace
