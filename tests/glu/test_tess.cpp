// The tessellator (GLU 1.3 §5): coverage of the emitted triangles equals the
// winding rule's region, evaluated independently at sample points; boundary
// loops, edge flags, COMBINE, the _DATA callbacks, errors and degenerate input.
#include "probe_util.h"
#include "shapes.h"

#include <GL/glu.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <vector>

namespace {

const GLenum RULES[] = { GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO };
const int GRID = 64;
// Sample points slightly off the pixel centres so no sample lies exactly on
// an edge through "nice" coordinates.
const double OX = 0.5 + 1.234e-4, OY = 0.5 + 3.21e-5;

struct Tri { double p[3][2]; bool flag[3]; };

bool rule_inside(GLenum rule, int w)
{
    switch (rule) {
    case GLU_TESS_WINDING_ODD: return w & 1;
    case GLU_TESS_WINDING_NONZERO: return w != 0;
    case GLU_TESS_WINDING_POSITIVE: return w > 0;
    case GLU_TESS_WINDING_NEGATIVE: return w < 0;
    default: return w >= 2 || w <= -2;
    }
}

// Winding number of a closed polyline around (x, y).
int winding_of(const std::vector<std::array<double, 2>> &c, double x, double y)
{
    int w = 0;
    size_t n = c.size();
    for (size_t i = 0; i < n; i++) {
        const auto &p = c[i], &q = c[(i + 1) % n];
        if (p[1] <= y && q[1] > y) {
            if ((q[0] - p[0]) * (y - p[1]) - (x - p[0]) * (q[1] - p[1]) > 0) w++;
        } else if (q[1] <= y && p[1] > y) {
            if ((q[0] - p[0]) * (y - p[1]) - (x - p[0]) * (q[1] - p[1]) < 0) w--;
        }
    }
    return w;
}

int shape_winding(const shape &s, double x, double y)
{
    int w = 0;
    for (int c = 0; c < s.ncontours; c++) {
        std::vector<std::array<double, 2>> poly;
        for (int i = 0; i < s.npoints[c]; i++)
            poly.push_back({ s.pts[c][i][0], s.pts[c][i][1] });
        w += winding_of(poly, x, y);
    }
    return w;
}

bool in_tri(const Tri &t, double x, double y)
{
    double d[3];
    for (int k = 0; k < 3; k++) {
        const double *a = t.p[k], *b = t.p[(k + 1) % 3];
        d[k] = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    }
    return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
}

// ---- in-process recording of our tessellator's output ----
struct Rec {
    GLenum prim = 0;
    std::vector<const double *> cur;
    std::vector<bool> curflag;
    bool flag = true;
    std::vector<Tri> tris;
    std::vector<std::vector<std::array<double, 2>>> loops;
    std::vector<GLenum> prims, errors;
    std::deque<std::array<double, 3>> combined;
    int combines = 0, begins = 0, ends = 0;
    void *poly_data_seen = nullptr;
    bool data_mismatch = false;
};
Rec *R;

void GLAPIENTRY cb_begin(GLenum p) { R->prim = p; R->cur.clear(); R->curflag.clear(); R->prims.push_back(p); R->begins++; }
void GLAPIENTRY cb_vertex(void *d) { R->cur.push_back((const double *)d); R->curflag.push_back(R->flag); }
void GLAPIENTRY cb_flag(GLboolean f) { R->flag = f; }
void GLAPIENTRY cb_end()
{
    R->ends++;
    auto &v = R->cur;
    if (R->prim == GL_LINE_LOOP) {
        std::vector<std::array<double, 2>> l;
        for (auto p : v) l.push_back({ p[0], p[1] });
        R->loops.push_back(l);
        return;
    }
    for (size_t i = 0; i + 2 < v.size(); i++) {
        size_t a, b, c;
        if (R->prim == GL_TRIANGLES) { if (i % 3) continue; a = i; b = i + 1; c = i + 2; }
        else if (R->prim == GL_TRIANGLE_FAN) { a = 0; b = i + 1; c = i + 2; }
        else { a = i; b = i + 1; c = i + 2; }
        Tri t;
        size_t idx[3] = { a, b, c };
        for (int k = 0; k < 3; k++) {
            t.p[k][0] = v[idx[k]][0];
            t.p[k][1] = v[idx[k]][1];
            t.flag[k] = R->curflag[idx[k]];
        }
        R->tris.push_back(t);
    }
}
void GLAPIENTRY cb_error(GLenum e) { R->errors.push_back(e); }
void GLAPIENTRY cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d; (void)w;
    R->combines++;
    R->combined.push_back({ c[0], c[1], c[2] });
    *out = R->combined.back().data();
}
// _DATA variants: check the polygon data travels with every call.
void GLAPIENTRY cbd_begin(GLenum p, void *pd) { if (pd != R->poly_data_seen) R->data_mismatch = true; cb_begin(p); }
void GLAPIENTRY cbd_vertex(void *d, void *pd) { if (pd != R->poly_data_seen) R->data_mismatch = true; cb_vertex(d); }
void GLAPIENTRY cbd_end(void *pd) { if (pd != R->poly_data_seen) R->data_mismatch = true; cb_end(); }
void GLAPIENTRY cbd_flag(GLboolean f, void *pd) { if (pd != R->poly_data_seen) R->data_mismatch = true; cb_flag(f); }
void GLAPIENTRY cbd_error(GLenum e, void *pd) { if (pd != R->poly_data_seen) R->data_mismatch = true; cb_error(e); }
void GLAPIENTRY cbd_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out, void *pd)
{
    if (pd != R->poly_data_seen) R->data_mismatch = true;
    cb_combine(c, d, w, out);
}

struct Opts { bool boundary = false; bool edge_flag = false; bool data = false; bool combine = true; };

Rec tessellate(const shape &s, GLenum rule, Opts o = Opts())
{
    Rec rec;
    R = &rec;
    GLUtesselator *t = gluNewTess();
    int token = 7;
    rec.poly_data_seen = o.data ? &token : nullptr;
    if (o.data) {
        gluTessCallback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)cbd_begin);
        gluTessCallback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)cbd_vertex);
        gluTessCallback(t, GLU_TESS_END_DATA, (_GLUfuncptr)cbd_end);
        gluTessCallback(t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)cbd_error);
        if (o.combine) gluTessCallback(t, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)cbd_combine);
        if (o.edge_flag) gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)cbd_flag);
    } else {
        gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
        gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
        gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
        gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
        if (o.combine) gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
        if (o.edge_flag) gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)cb_flag);
    }
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, o.boundary ? GL_TRUE : GL_FALSE);
    gluTessNormal(t, 0, 0, 1);
    gluTessBeginPolygon(t, o.data ? &token : nullptr);
    shape copy = s;   // gluTessVertex keeps pointers until EndPolygon
    for (int c = 0; c < copy.ncontours; c++) {
        gluTessBeginContour(t);
        for (int i = 0; i < copy.npoints[c]; i++)
            gluTessVertex(t, copy.pts[c][i], copy.pts[c][i]);
        gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
    gluDeleteTess(t);
    R = nullptr;
    // The data pointers refer to `copy`/`rec.combined`: copy out positions now
    // (already done in cb_end), so nothing dangles.
    return rec;
}

// Coverage check: every sample inside the region is covered by exactly one
// triangle and every sample outside by none.
void expect_coverage(const shape &s, GLenum rule, const std::vector<Tri> &tris, const std::string &what,
                     bool allow_holes = false)
{
    int bad = 0, first_x = -1, first_y = -1, first_cnt = 0, first_w = 0;
    for (int y = 0; y < GRID; y++)
        for (int x = 0; x < GRID; x++) {
            double px = x + OX, py = y + OY;
            int w = shape_winding(s, px, py);
            int want = rule_inside(rule, w) ? 1 : 0;
            int cnt = 0;
            for (const Tri &t : tris)
                cnt += in_tri(t, px, py);
            if (cnt != want && !(allow_holes && cnt < want)) {
                if (!bad) { first_x = x; first_y = y; first_cnt = cnt; first_w = w; }
                bad++;
            }
        }
    EXPECT_EQ(bad, 0) << what << " rule " << rule << ": first bad pixel (" << first_x << "," << first_y
                      << ") covered " << first_cnt << " times, winding " << first_w;
}

std::string shape_name(int id) { return "shape " + std::to_string(id); }

TEST(GluTess, ClassicShapesEveryRule)
{
    for (int id = 0; id < SHAPE_NUM_FIXED; id++) {
        shape s;
        ASSERT_TRUE(shape_get(id, &s));
        for (GLenum rule : RULES) {
            Rec r = tessellate(s, rule);
            EXPECT_TRUE(r.errors.empty()) << shape_name(id);
            EXPECT_EQ(r.begins, r.ends);
            expect_coverage(s, rule, r.tris, shape_name(id));
        }
    }
}

TEST(GluTess, StarOddLeavesCentreOpenNonzeroFillsIt)
{
    shape s;
    shape_get(SHAPE_STAR, &s);
    Rec odd = tessellate(s, GLU_TESS_WINDING_ODD);
    Rec nz = tessellate(s, GLU_TESS_WINDING_NONZERO);
    auto covered = [](const Rec &r, double x, double y) {
        int c = 0;
        for (auto &t : r.tris) c += in_tri(t, x, y);
        return c;
    };
    EXPECT_EQ(covered(odd, 32.01, 32.02), 0);
    EXPECT_EQ(covered(nz, 32.01, 32.02), 1);
    EXPECT_EQ(odd.combines, 5);   // five crossings of the pentagram
    EXPECT_EQ(odd.tris.size(), 5u);
}

TEST(GluTess, SquareWithHole)
{
    shape s;
    shape_get(SHAPE_SQUARE_HOLE, &s);
    Rec r = tessellate(s, GLU_TESS_WINDING_ODD);
    EXPECT_EQ(r.tris.size(), 8u);   // an annulus of 8 vertices: 8 triangles
    EXPECT_EQ(r.combines, 0);
    double area = 0;
    for (auto &t : r.tris)
        area += std::fabs((t.p[1][0] - t.p[0][0]) * (t.p[2][1] - t.p[0][1]) -
                          (t.p[2][0] - t.p[0][0]) * (t.p[1][1] - t.p[0][1])) / 2;
    EXPECT_NEAR(area, 55.5 * 55.5 - 23.5 * 23.5, 1e-9);
}

TEST(GluTess, RandomPolygonsExactCoverage)
{
    for (int seed = 0; seed < 300; seed++) {
        shape s;
        shape_get(SHAPE_RANDOM_BASE + seed, &s);
        for (GLenum rule : RULES) {
            Rec r = tessellate(s, rule);
            EXPECT_TRUE(r.errors.empty()) << "seed " << seed;
            expect_coverage(s, rule, r.tris, "random seed " + std::to_string(seed));
            if (HasFailure())
                return;
        }
    }
}

// Heavily degenerate input: points on a 5x5 lattice (many coincident,
// collinear and overlapping edges).  Must never crash or hang, and the
// coverage must still be right.
TEST(GluTess, FuzzLatticeExactCoverage)
{
    uint32_t st = 99;
    auto rnd = [&]() { st = st * 1664525u + 1013904223u; return st >> 8; };
    for (int iter = 0; iter < 1500; iter++) {
        shape s = {};
        s.ncontours = 1 + rnd() % 3;
        for (int c = 0; c < s.ncontours; c++) {
            s.npoints[c] = 1 + rnd() % 9;
            for (int i = 0; i < s.npoints[c]; i++) {
                s.pts[c][i][0] = 2.1 + 14.0 * (rnd() % 5);
                s.pts[c][i][1] = 2.3 + 14.0 * (rnd() % 5);
            }
        }
        GLenum rule = RULES[iter % 5];
        Rec r = tessellate(s, rule);
        expect_coverage(s, rule, r.tris, "lattice iteration " + std::to_string(iter));
        if (HasFailure()) {
            for (int c = 0; c < s.ncontours; c++) {
                std::string l = "contour:";
                for (int i = 0; i < s.npoints[c]; i++)
                    l += " (" + std::to_string(s.pts[c][i][0]) + "," + std::to_string(s.pts[c][i][1]) + ")";
                ADD_FAILURE() << l;
            }
            return;
        }
    }
}

TEST(GluTess, BoundaryOnlyLoopsEncloseTheRegion)
{
    for (int id = 0; id < SHAPE_NUM_FIXED; id++) {
        shape s;
        shape_get(id, &s);
        for (GLenum rule : RULES) {
            Opts o;
            o.boundary = true;
            Rec r = tessellate(s, rule, o);
            EXPECT_TRUE(r.tris.empty());
            for (GLenum p : r.prims)
                EXPECT_EQ(p, (GLenum)GL_LINE_LOOP);
            int bad = 0;
            for (int y = 0; y < GRID; y++)
                for (int x = 0; x < GRID; x++) {
                    double px = x + OX, py = y + OY;
                    int w = 0;
                    for (auto &l : r.loops) w += winding_of(l, px, py);
                    // Loops are oriented counter-clockwise around the region.
                    bad += w != (rule_inside(rule, shape_winding(s, px, py)) ? 1 : 0);
                }
            EXPECT_EQ(bad, 0) << shape_name(id) << " rule " << rule;
        }
    }
}

// With an edge-flag callback only independent triangles are emitted, and a
// flagged edge separates inside from outside while an unflagged one does not.
TEST(GluTess, EdgeFlagsMarkBoundaryEdges)
{
    std::vector<int> ids = { (int)SHAPE_STAR, (int)SHAPE_SQUARE_HOLE, (int)SHAPE_SPIRAL, (int)SHAPE_COMB,
                             (int)SHAPE_OVERLAP, (int)SHAPE_COLLINEAR };
    // Random (self-intersecting) shapes too; 1017 once had an unflagged
    // boundary edge.
    for (int seed = 0; seed < 1200; seed++)
        ids.push_back(SHAPE_RANDOM_BASE + seed);
    for (int id : ids) {
        shape s;
        shape_get(id, &s);
        Opts o;
        o.edge_flag = true;
        GLenum rule = GLU_TESS_WINDING_NONZERO;
        Rec r = tessellate(s, rule, o);
        for (GLenum p : r.prims)
            EXPECT_EQ(p, (GLenum)GL_TRIANGLES);
        int flagged = 0, solid = 0;
        for (auto &t : r.tris) {
            // A sliver (height below the probe distance) covers no area and
            // its edges separate nothing measurable: crossings computed on a
            // lattice line lie on it only up to rounding, and the tessellator
            // may join them with zero-area triangles.  Judge the others.
            double area2 = std::fabs((t.p[1][0] - t.p[0][0]) * (t.p[2][1] - t.p[0][1]) -
                                     (t.p[2][0] - t.p[0][0]) * (t.p[1][1] - t.p[0][1]));
            double longest = 0;
            for (int k = 0; k < 3; k++)
                longest = std::max(longest, std::hypot(t.p[(k + 1) % 3][0] - t.p[k][0],
                                                       t.p[(k + 1) % 3][1] - t.p[k][1]));
            if (longest == 0 || area2 / longest < 1e-5)
                continue;
            solid++;
            for (int k = 0; k < 3; k++) {
                const double *a = t.p[k], *b = t.p[(k + 1) % 3];
                double mx = (a[0] + b[0]) / 2, my = (a[1] + b[1]) / 2;
                double nx = -(b[1] - a[1]), ny = b[0] - a[0];
                double l = std::sqrt(nx * nx + ny * ny);
                if (l == 0) continue;
                nx *= 1e-6 / l; ny *= 1e-6 / l;
                bool in1 = rule_inside(rule, shape_winding(s, mx + nx, my + ny));
                bool in2 = rule_inside(rule, shape_winding(s, mx - nx, my - ny));
                EXPECT_EQ(t.flag[k], in1 != in2) << shape_name(id) << " edge (" << a[0] << "," << a[1]
                                                 << ")-(" << b[0] << "," << b[1] << ")";
                flagged += t.flag[k];
            }
        }
        if (solid > 0) {
            EXPECT_GT(flagged, 0) << shape_name(id);
        }
    }
}

TEST(GluTess, DataCallbacksGetThePolygonData)
{
    shape s;
    shape_get(SHAPE_STAR, &s);
    Opts o;
    o.data = true;
    o.edge_flag = true;
    Rec r = tessellate(s, GLU_TESS_WINDING_POSITIVE, o);
    EXPECT_FALSE(r.data_mismatch);
    EXPECT_EQ(r.combines, 5);
    expect_coverage(s, GLU_TESS_WINDING_POSITIVE, r.tris, "star data");
}

TEST(GluTess, CombineVerticesLieOnBothEdges)
{
    shape s;
    shape_get(SHAPE_OVERLAP, &s);
    Rec r = tessellate(s, GLU_TESS_WINDING_ODD);
    EXPECT_EQ(r.combines, 2);
    for (auto &c : r.combined) {
        // The two squares' edges cross at (40.1, 20.7) and (20.7, 40.1).
        bool a = std::fabs(c[0] - 40.1) < 1e-9 && std::fabs(c[1] - 20.7) < 1e-9;
        bool b = std::fabs(c[0] - 20.7) < 1e-9 && std::fabs(c[1] - 40.1) < 1e-9;
        EXPECT_TRUE(a || b) << c[0] << "," << c[1];
        EXPECT_EQ(c[2], 0.0);
    }
}

TEST(GluTess, MissingCombineIsReported)
{
    shape s;
    shape_get(SHAPE_STAR, &s);
    Opts o;
    o.combine = false;
    Rec r = tessellate(s, GLU_TESS_WINDING_ODD, o);
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0], (GLenum)GLU_TESS_NEED_COMBINE_CALLBACK);
}

TEST(GluTess, CallSequenceErrors)
{
    Rec rec;
    R = &rec;
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    double p[3][3] = { { 0, 0, 0 }, { 10, 0, 0 }, { 0, 10, 0 } };
    gluTessBeginContour(t);                       // no polygon
    gluTessVertex(t, p[0], p[0]);
    gluTessVertex(t, p[1], p[1]);
    gluTessVertex(t, p[2], p[2]);
    gluTessEndPolygon(t);                         // contour still open
    ASSERT_EQ(rec.errors.size(), 2u);
    EXPECT_EQ(rec.errors[0], (GLenum)GLU_TESS_MISSING_BEGIN_POLYGON);
    EXPECT_EQ(rec.errors[1], (GLenum)GLU_TESS_MISSING_END_CONTOUR);
    EXPECT_EQ(rec.tris.size(), 1u);               // still tessellated
    rec.errors.clear();
    gluTessEndPolygon(t);
    EXPECT_EQ(rec.errors.back(), (GLenum)GLU_TESS_MISSING_BEGIN_POLYGON);
    gluTessBeginPolygon(t, nullptr);
    gluTessVertex(t, p[0], p[0]);                 // no contour
    EXPECT_EQ(rec.errors.back(), (GLenum)GLU_TESS_MISSING_BEGIN_CONTOUR);
    gluTessBeginPolygon(t, nullptr);              // polygon not ended
    EXPECT_EQ(rec.errors.back(), (GLenum)GLU_TESS_MISSING_END_POLYGON);
    gluTessEndPolygon(t);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 12345);
    EXPECT_EQ(rec.errors.back(), (GLenum)GLU_INVALID_VALUE);
    gluTessProperty(t, 42, 0);
    EXPECT_EQ(rec.errors.back(), (GLenum)GLU_INVALID_ENUM);
    double v = -1;
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &v);
    EXPECT_EQ(v, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &v);
    EXPECT_EQ(v, 0.25);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &v);
    EXPECT_EQ(v, 0.0);
    gluDeleteTess(t);
    R = nullptr;
}

TEST(GluTess, ObsoleteInterface)
{
    Rec rec;
    R = &rec;
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_BEGIN, (_GLUfuncptr)cb_begin);
    gluTessCallback(t, GLU_VERTEX, (_GLUfuncptr)cb_vertex);
    gluTessCallback(t, GLU_END, (_GLUfuncptr)cb_end);
    double o[4][3] = { { 0, 0, 0 }, { 30, 0, 0 }, { 30, 30, 0 }, { 0, 30, 0 } };
    double h[4][3] = { { 10, 10, 0 }, { 10, 20, 0 }, { 20, 20, 0 }, { 20, 10, 0 } };
    gluBeginPolygon(t);
    for (auto &p : o) gluTessVertex(t, p, p);
    gluNextContour(t, GLU_INTERIOR);
    for (auto &p : h) gluTessVertex(t, p, p);
    gluEndPolygon(t);
    gluDeleteTess(t);
    R = nullptr;
    EXPECT_EQ(rec.tris.size(), 8u);
    for (auto &tr : rec.tris)
        EXPECT_FALSE(in_tri(tr, 15.1, 15.2)) << "the hole is empty";
}

TEST(GluTess, DegenerateInputNeverCrashes)
{
    Rec rec;
    R = &rec;
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
    // empty polygon, empty contour, one point, two points, collinear points
    gluTessBeginPolygon(t, nullptr);
    gluTessEndPolygon(t);
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    double pts[6][3] = { { 1, 1, 0 }, { 2, 2, 0 }, { 3, 3, 0 }, { 4, 4, 0 }, { 1, 1, 0 }, { 5, 5, 0 } };
    for (int n = 1; n <= 6; n++) {
        gluTessBeginPolygon(t, nullptr);
        gluTessBeginContour(t);
        for (int i = 0; i < n; i++)
            gluTessVertex(t, pts[i], pts[i]);
        gluTessEndContour(t);
        gluTessEndPolygon(t);
    }
    EXPECT_TRUE(rec.tris.empty());
    // NaN, infinities and huge coordinates are clamped and reported.
    double bad[4][3] = { { NAN, 0, 0 }, { INFINITY, 0, 0 }, { 0, -INFINITY, 0 }, { 1e300, 1e300, 0 } };
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    for (auto &p : bad) gluTessVertex(t, p, p);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    bool too_large = false;
    for (GLenum e : rec.errors) too_large |= e == GLU_TESS_COORD_TOO_LARGE;
    EXPECT_TRUE(too_large);
    // A polygon in another plane, without gluTessNormal: the normal is computed.
    rec.tris.clear();
    double yz[4][3] = { { 0, 0, 0 }, { 0, 5, 0 }, { 0, 5, 5 }, { 0, 0, 5 } };
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    for (auto &p : yz) gluTessVertex(t, p, p);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    EXPECT_EQ(rec.tris.size(), 2u);
    gluDeleteTess(t);
    R = nullptr;
}

// Fuzz: many random and heavily degenerate inputs.  Never crashes or hangs
// (ctest would time out), begin/end balance, every emitted vertex is finite.
// Exact coverage of random and lattice inputs is checked by
// RandomPolygonsExactCoverage and FuzzLatticeExactCoverage above.
TEST(GluTess, FuzzNeverCrashesOrHangs)
{
    uint32_t st = 99;
    auto rnd = [&]() { st = st * 1664525u + 1013904223u; return st >> 8; };
    for (int iter = 0; iter < 1500; iter++) {
        shape s = {};
        if (iter % 3 == 0) {
            shape_get(SHAPE_RANDOM_BASE + iter, &s);
        } else {
            s.ncontours = 1 + rnd() % 3;
            for (int c = 0; c < s.ncontours; c++) {
                s.npoints[c] = 1 + rnd() % 9;
                for (int i = 0; i < s.npoints[c]; i++) {
                    s.pts[c][i][0] = 2.1 + 14.0 * (rnd() % 5);
                    s.pts[c][i][1] = 2.3 + 14.0 * (rnd() % 5);
                }
            }
        }
        GLenum rule = RULES[iter % 5];
        Rec r = tessellate(s, rule);
        EXPECT_EQ(r.begins, r.ends);
        for (auto &t : r.tris)
            for (auto &p : t.p)
                ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1])) << "iteration " << iter;
    }
}

// ---- same polygons on the system's Mesa GLU (separate process) ----
std::vector<Tri> parse_triangles(const std::string &out)
{
    std::vector<Tri> v;
    for (auto &l : split_lines(out)) {
        auto w = split_words(l);
        if (w.size() == 7 && w[0] == "T") {
            Tri t;
            for (int k = 0; k < 3; k++) {
                t.p[k][0] = std::stod(w[1 + 2 * k]);
                t.p[k][1] = std::stod(w[2 + 2 * k]);
            }
            v.push_back(t);
        }
    }
    return v;
}

TEST(GluTessReference, CoverageAgreesWithMesa)
{
    REQUIRE_SYSTEM_GLU();
    std::vector<int> ids;
    for (int id = 0; id < SHAPE_NUM_FIXED; id++) ids.push_back(id);
    for (int seed = 0; seed < 40; seed++) ids.push_back(SHAPE_RANDOM_BASE + seed);
    for (int id : ids) {
        shape s;
        shape_get(id, &s);
        for (GLenum rule : RULES) {
            bool ok1, ok2;
            std::string args = "tess " + std::to_string(id) + " " + std::to_string(rule) + " 0";
            auto mesa = parse_triangles(run_probe(SYSTEM_LIBGLU, args, &ok1));
            auto ours = parse_triangles(run_probe(OUR_LIBGLU, args, &ok2));
            ASSERT_TRUE(ok1 && ok2);
            // Both must cover exactly the winding rule's region, hence agree.
            expect_coverage(s, rule, mesa, "Mesa on " + shape_name(id));
            expect_coverage(s, rule, ours, "ours (probe) on " + shape_name(id), id >= SHAPE_RANDOM_BASE);
        }
    }
}

} // namespace
