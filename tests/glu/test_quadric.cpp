// Quadrics (GLU 1.3 §6) on the recording GL layer: primitive and vertex
// counts, unit normals pointing outward (inward with GLU_INSIDE), texture
// coordinates in [0, 1]; and the same-renderer comparison: lit quadrics drawn
// on softgl by the system's GLU and by ours give identical images.
#include "probe_util.h"
#include "record.h"

#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

struct Vtx { float p[3]; float n[3]; float t[2]; bool has_n, has_t, fresh_n; };
struct Prim { GLenum mode; std::vector<Vtx> v; };

// The recorded stream as primitives, each vertex with the normal and texture
// coordinate current when it was issued.
std::vector<Prim> prims()
{
    std::vector<Prim> out;
    float n[3] = { 0, 0, 1 }, t[2] = { 0, 0 };
    bool hn = false, ht = false, fresh = false;
    for (size_t i = 0; i < rec_nevents; i++) {
        const rec_event &e = rec_events[i];
        switch (e.kind) {
        case REC_BEGIN: out.push_back({ e.prim, {} }); break;
        case REC_NORMAL: for (int k = 0; k < 3; k++) n[k] = e.v[k]; hn = fresh = true; break;
        case REC_TEXCOORD: t[0] = e.v[0]; t[1] = e.v[1]; ht = true; break;
        case REC_VERTEX:
            if (!out.empty())
                out.back().v.push_back({ { e.v[0], e.v[1], e.v[2] }, { n[0], n[1], n[2] }, { t[0], t[1] }, hn, ht, fresh });
            fresh = false;
            break;
        default: break;
        }
    }
    return out;
}

size_t count_vertices(const std::vector<Prim> &ps)
{
    size_t n = 0;
    for (auto &p : ps) n += p.v.size();
    return n;
}

GLUquadric *make(GLenum style, GLenum normals, GLenum orient, bool tex)
{
    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, style);
    gluQuadricNormals(q, normals);
    gluQuadricOrientation(q, orient);
    gluQuadricTexture(q, tex);
    rec_reset();
    return q;
}

const GLenum ORIENTS[] = { GLU_OUTSIDE, GLU_INSIDE };
const GLenum NORMALS[] = { GLU_SMOOTH, GLU_FLAT };

void expect_unit(const Vtx &v, const char *what)
{
    double l = std::sqrt(v.n[0] * v.n[0] + v.n[1] * v.n[1] + v.n[2] * v.n[2]);
    EXPECT_NEAR(l, 1.0, 1e-5) << what;
}

void expect_tex_range(const Vtx &v, const char *what)
{
    ASSERT_TRUE(v.has_t) << what;
    EXPECT_GE(v.t[0], 0.0f) << what;
    EXPECT_LE(v.t[0], 1.0f) << what;
    EXPECT_GE(v.t[1], 0.0f) << what;
    EXPECT_LE(v.t[1], 1.0f) << what;
}

} // namespace

TEST(GluQuadric, SphereCountsNormalsTexcoords)
{
    const int slices = 12, stacks = 7;
    const double radius = 1.5;
    for (GLenum o : ORIENTS)
        for (GLenum nm : NORMALS)
            for (bool tex : { false, true }) {
                GLUquadric *q = make(GLU_FILL, nm, o, tex);
                gluSphere(q, radius, slices, stacks);
                auto ps = prims();
                gluDeleteQuadric(q);
                if (tex) {
                    // one quad strip per stack
                    ASSERT_EQ(ps.size(), (size_t)stacks);
                    for (auto &p : ps) {
                        EXPECT_EQ(p.mode, (GLenum)GL_QUAD_STRIP);
                        EXPECT_EQ(p.v.size(), 2u * (slices + 1));
                    }
                } else {
                    // pole fans and stacks-2 strips
                    ASSERT_EQ(ps.size(), (size_t)stacks);
                    EXPECT_EQ(ps[0].mode, (GLenum)GL_TRIANGLE_FAN);
                    EXPECT_EQ(ps[1].mode, (GLenum)GL_TRIANGLE_FAN);
                    EXPECT_EQ(ps[0].v.size(), slices + 2u);
                    EXPECT_EQ(count_vertices(ps), 2u * (slices + 2) + (stacks - 2u) * 2u * (slices + 1));
                }
                for (auto &p : ps)
                    for (auto &v : p.v) {
                        double r = std::sqrt(v.p[0] * v.p[0] + v.p[1] * v.p[1] + v.p[2] * v.p[2]);
                        EXPECT_NEAR(r, radius, 1e-5);
                        // GLU_FLAT: a facet's normal is given just before the
                        // vertex that completes it (the provoking vertex,
                        // GL 2.1 §2.14.7); only those vertices' normals count.
                        if (nm == GLU_FLAT && !v.fresh_n)
                            continue;
                        ASSERT_TRUE(v.has_n);
                        expect_unit(v, "sphere normal");
                        // outward: along the position (flat normals: facet
                        // centre, still within the facet's half-angle)
                        double d = (v.n[0] * v.p[0] + v.n[1] * v.p[1] + v.n[2] * v.p[2]) / r;
                        if (o == GLU_OUTSIDE) {
                            EXPECT_GT(d, 0.5);
                        } else {
                            EXPECT_LT(d, -0.5);
                        }
                        if (nm == GLU_SMOOTH) {
                            EXPECT_NEAR(std::fabs(d), 1.0, 1e-5);
                        }
                        if (tex) expect_tex_range(v, "sphere");
                    }
            }
}

TEST(GluQuadric, SphereTexcoordsSpanTheUnitSquare)
{
    GLUquadric *q = make(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, true);
    gluSphere(q, 1.0, 10, 5);
    gluDeleteQuadric(q);
    float smin = 2, smax = -2, tmin = 2, tmax = -2;
    for (auto &p : prims())
        for (auto &v : p.v) {
            smin = std::min(smin, v.t[0]); smax = std::max(smax, v.t[0]);
            tmin = std::min(tmin, v.t[1]); tmax = std::max(tmax, v.t[1]);
            // t runs from 0 at the south pole (z = -r) to 1 at the north pole
            EXPECT_NEAR(v.t[1], std::acos(-std::max(-1.0f, std::min(1.0f, v.p[2]))) / M_PI, 1e-5);
        }
    EXPECT_EQ(smin, 0.0f); EXPECT_EQ(smax, 1.0f);
    EXPECT_EQ(tmin, 0.0f); EXPECT_EQ(tmax, 1.0f);
}

TEST(GluQuadric, CylinderAndConeCountsNormalsTexcoords)
{
    const int slices = 9, stacks = 4;
    struct { double base, top, h; } shapes[] = { { 1.0, 1.0, 2.0 }, { 1.2, 0.3, 1.5 }, { 0.0, 0.8, 1.0 } };
    for (auto &s : shapes)
        for (GLenum o : ORIENTS)
            for (GLenum nm : NORMALS) {
                GLUquadric *q = make(GLU_FILL, nm, o, true);
                gluCylinder(q, s.base, s.top, s.h, slices, stacks);
                auto ps = prims();
                gluDeleteQuadric(q);
                ASSERT_EQ(ps.size(), (size_t)stacks);
                for (auto &p : ps) {
                    EXPECT_EQ(p.mode, (GLenum)GL_QUAD_STRIP);
                    EXPECT_EQ(p.v.size(), 2u * (slices + 1));
                    for (auto &v : p.v) {
                        EXPECT_GE(v.p[2], 0.0f);
                        EXPECT_LE(v.p[2], (float)s.h);
                        double r = std::hypot(v.p[0], v.p[1]);
                        EXPECT_NEAR(r, s.base + (s.top - s.base) * v.p[2] / s.h, 1e-5);
                        expect_unit(v, "cylinder normal");
                        expect_tex_range(v, "cylinder");
                        EXPECT_NEAR(v.t[1], v.p[2] / s.h, 1e-6);
                        // Radially outward (inward with GLU_INSIDE).  The z part
                        // is the cone's slope, and keeps its sign inside, as
                        // the reference GLU does (see glu/quadric.c).
                        if (r > 1e-6) {
                            double d = (v.n[0] * v.p[0] + v.n[1] * v.p[1]) / r;
                            if (o == GLU_OUTSIDE) {
                                EXPECT_GT(d, 0.5);
                            } else {
                                EXPECT_LT(d, -0.5);
                            }
                        }
                        double slope = (s.base - s.top) / std::hypot(s.base - s.top, s.h);
                        EXPECT_NEAR(v.n[2], slope, 1e-6);
                    }
                }
            }
}

TEST(GluQuadric, DiskAndPartialDisk)
{
    for (GLenum o : ORIENTS) {
        GLUquadric *q = make(GLU_FILL, GLU_SMOOTH, o, true);
        gluDisk(q, 0.0, 2.0, 10, 3);
        auto ps = prims();
        // loops-1 strips and the centre fan
        ASSERT_EQ(ps.size(), 3u);
        EXPECT_EQ(ps[2].mode, (GLenum)GL_TRIANGLE_FAN);
        EXPECT_EQ(count_vertices(ps), 2u * 2 * 11 + 12);
        for (auto &p : ps)
            for (auto &v : p.v) {
                EXPECT_EQ(v.p[2], 0.0f);
                EXPECT_LE(std::hypot(v.p[0], v.p[1]), 2.0 + 1e-6);
                EXPECT_EQ(v.n[2], o == GLU_OUTSIDE ? 1.0f : -1.0f);
                expect_unit(v, "disk normal");
                expect_tex_range(v, "disk");
                // texture maps the disk's bounding square onto [0,1]^2
                EXPECT_NEAR(v.t[0], 0.5 + v.p[0] / 4.0, 1e-6);
                EXPECT_NEAR(v.t[1], 0.5 + v.p[1] / 4.0, 1e-6);
            }
        rec_reset();
        gluPartialDisk(q, 0.5, 1.5, 6, 2, 45.0, 90.0);
        ps = prims();
        ASSERT_EQ(ps.size(), 2u);
        for (auto &p : ps)
            for (auto &v : p.v) {
                double r = std::hypot(v.p[0], v.p[1]);
                EXPECT_GE(r, 0.5 - 1e-6);
                EXPECT_LE(r, 1.5 + 1e-6);
                // angles from +y towards +x: 45..135 degrees is x > 0
                double a = std::atan2(v.p[0], v.p[1]) * 180.0 / M_PI;
                EXPECT_GE(a, 45.0 - 1e-3);
                EXPECT_LE(a, 135.0 + 1e-3);
                expect_tex_range(v, "partial disk");
            }
        gluDeleteQuadric(q);
    }
}

TEST(GluQuadric, LineAndPointStylesCounts)
{
    const int slices = 8, stacks = 5;
    GLUquadric *q = make(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, false);
    gluSphere(q, 1.0, slices, stacks);
    auto ps = prims();
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_EQ(ps[0].mode, (GLenum)GL_POINTS);
    EXPECT_EQ(ps[0].v.size(), (size_t)slices * (stacks + 1));
    gluQuadricDrawStyle(q, GLU_LINE);
    rec_reset();
    gluSphere(q, 1.0, slices, stacks);
    ps = prims();
    // stacks-1 parallels and slices meridians
    ASSERT_EQ(ps.size(), (size_t)(stacks - 1 + slices));
    for (auto &p : ps) EXPECT_EQ(p.mode, (GLenum)GL_LINE_STRIP);
    rec_reset();
    gluCylinder(q, 1.0, 1.0, 1.0, slices, stacks);
    ps = prims();
    ASSERT_EQ(ps.size(), (size_t)(stacks + 1 + slices));
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    rec_reset();
    gluCylinder(q, 1.0, 1.0, 1.0, slices, stacks);
    EXPECT_EQ(prims().size(), (size_t)(2 + slices));
    rec_reset();
    gluDisk(q, 0.5, 1.0, slices, stacks);
    EXPECT_EQ(prims().size(), 2u);   // the two rims only
    gluDeleteQuadric(q);
}

TEST(GluQuadric, InvalidValuesReportAnErrorAndDrawNothing)
{
    static GLenum last;
    last = 0;
    GLUquadric *q = make(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, false);
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)(void (GLAPIENTRY *)(GLenum))[](GLenum e) { last = e; });
    gluSphere(q, 1.0, 1, 5);
    EXPECT_EQ(last, (GLenum)GLU_INVALID_VALUE);
    last = 0;
    gluCylinder(q, -1.0, 1.0, 1.0, 5, 5);
    EXPECT_EQ(last, (GLenum)GLU_INVALID_VALUE);
    last = 0;
    gluDisk(q, 2.0, 1.0, 5, 5);
    EXPECT_EQ(last, (GLenum)GLU_INVALID_VALUE);
    last = 0;
    gluQuadricDrawStyle(q, GL_TRIANGLES);
    EXPECT_EQ(last, (GLenum)GLU_INVALID_ENUM);
    EXPECT_EQ(rec_nevents, 0u);
    gluDeleteQuadric(q);
}

// ---- same-renderer comparison (issue 4) ----------------------------------
// glu_render draws every case with one libGLU on softgl (separate process);
// the system GLU reaches softgl through libOpenGL.so.0 on the library path.
static std::map<std::string, std::string> render(const char *lib, bool *ok)
{
    std::string cmd = std::string(GLU_RENDER) + " " + lib;
    FILE *p = popen(cmd.c_str(), "r");
    std::map<std::string, std::string> m;
    if (!p) { *ok = false; return m; }
    char line[512];
    while (fgets(line, sizeof line, p)) {
        auto w = split_words(line);
        if (w.size() == 3)
            m[w[0]] = w[1] + " " + w[2];
    }
    *ok = pclose(p) == 0;
    return m;
}

TEST(GluQuadricReference, LitQuadricsRenderIdenticallyOnSoftgl)
{
    REQUIRE_SYSTEM_GLU();
    bool ok1 = false, ok2 = false;
    auto mesa = render(SYSTEM_LIBGLU, &ok1);
    auto ours = render(OUR_LIBGLU, &ok2);
    ASSERT_TRUE(ok1 && ok2);
    ASSERT_EQ(mesa.size(), ours.size());
    ASSERT_EQ(mesa.size(), 8u * 4 * 3 * 2 * 2);
    int compared = 0;
    for (auto &kv : mesa) {
        const std::string &name = kv.first;
        // The reference leaves the normal undefined (uninitialised memory,
        // different from run to run) for GLU_FLAT with GLU_POINT on spheres
        // and cylinders and with GLU_SILHOUETTE on their outlines, so no
        // image can equal it there.
        bool flat = name.find("/flat/") != std::string::npos;
        bool pt_or_sil = name.find("/point/") != std::string::npos ||
                         name.find("/silhouette/") != std::string::npos;
        bool round = name.rfind("sphere", 0) == 0 || name.rfind("cylinder", 0) == 0 ||
                     name.rfind("cone", 0) == 0;
        if (flat && pt_or_sil && round)
            continue;
        ASSERT_TRUE(ours.count(name)) << name;
        EXPECT_EQ(kv.second, ours[name]) << name;
        // a blank image would compare equal for the wrong reason
        EXPECT_GT(std::stoi(kv.second.substr(kv.second.find(' ') + 1)), 20) << name;
        compared++;
    }
    EXPECT_GE(compared, 340);
}
