// Lowering (glsl/lower*.c): GLSL sources compiled by the front end, lowered
// through lower_harness.h's test linker and run over 64 lanes (and one lane
// with sgl_ir_run_single), each result checked against a value computed by
// hand from the source.
#include "lower_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

using lower_harness::Exec;
using lower_harness::Single;
using lower_harness::Stage;

const int L = SGL_IR_LANES;
const uint32_t R = SGL_FS_OUT_COLOR, G = SGL_FS_OUT_COLOR + 1, B = SGL_FS_OUT_COLOR + 2, A = SGL_FS_OUT_COLOR + 3;

// A fragment program over varyings v (float) per lane.
struct Frag {
    Stage s{SGL_GLSL_STAGE_FRAGMENT};
    bool ok;
    explicit Frag(const std::string &src) : ok(s.build({src})) {}
};

TEST(Lower, ConstantColor)
{
    Frag f("void main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Exec x(f.s);
    x.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(x.out_at(R, l), 0.25f);
        EXPECT_EQ(x.out_at(G, l), 0.5f);
        EXPECT_EQ(x.out_at(B, l), 0.75f);
        EXPECT_EQ(x.out_at(A, l), 1.0f);
    }
}

TEST(Lower, VaryingArithmeticAndSwizzle)
{
    Frag f("varying vec2 v; uniform float k;\n"
           "void main() { vec3 t = vec3(v, 1.0) * k; gl_FragColor.zyx = t; gl_FragColor.w = t.x - t.y; }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Exec x(f.s);
    x.uniform("k", {2.0f});
    x.input_var("v", 0, [](int l) { return float(l); });
    x.input_var("v", 1, [](int l) { return float(l) * 0.5f; });
    x.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(x.out_at(B, l), 2.0f * l);
        EXPECT_EQ(x.out_at(G, l), 1.0f * l);
        EXPECT_EQ(x.out_at(R, l), 2.0f);
        EXPECT_EQ(x.out_at(A, l), 2.0f * l - 1.0f * l);
    }
}

TEST(Lower, DivergentIfElse)
{
    Frag f("varying float v;\n"
           "void main() { float r; if (v < 10.0) r = 1.0; else if (v < 20.0) r = 2.0; else r = v;\n"
           "  gl_FragColor = vec4(r); }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Exec x(f.s);
    x.input_var("v", 0, [](int l) { return float(l); });
    x.run();
    for (int l = 0; l < L; l++)
        EXPECT_EQ(x.out_at(R, l), l < 10 ? 1.0f : l < 20 ? 2.0f : float(l)) << l;
}

TEST(Lower, SingleLaneAgrees)
{
    Frag f("varying float v; void main() { float s = 0.0; for (int i = 0; i < 4; i++) s += v * float(i);\n"
           "  gl_FragColor = vec4(s, s * s, -s, 1.0); }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Single one(f.s);
    one.input(f.s.binding("v").base, 3.0f);
    ASSERT_TRUE(one.run());
    EXPECT_EQ(one.out(R), 18.0f);
    EXPECT_EQ(one.out(G), 324.0f);
    EXPECT_EQ(one.out(B), -18.0f);
}


// A fragment program reading varying float v = f(lane), run on all lanes.
struct Lanes {
    Frag f;
    Exec *x = nullptr;
    Lanes(const std::string &src, const std::function<float(int)> &v) : f(src)
    {
        EXPECT_TRUE(f.ok) << f.s.log;
        if (!f.ok) return;
        x = new Exec(f.s);
        if (f.s.bound.count("v")) x->input_var("v", 0, v);
    }
    ~Lanes() { delete x; }
    uint64_t run(uint64_t lanes = ~0ull) { return x ? x->run(lanes) : 0; }
    float at(uint32_t slot, int l) const { return x ? x->out_at(slot, l) : -1.0f; }
};

TEST(Lower, LoopBreakContinueDivergent)
{
    // s sums i over 0..n-1 skipping odd i, stopping at i == 7: n = lane % 12
    Lanes t("varying float v; void main() { int n = int(v); float s = 0.0; int it = 0;\n"
            "  for (int i = 0; i < n; i++) { it++; if (i == 7) break; if (i - (i / 2) * 2 == 1) continue; s += float(i); }\n"
            "  gl_FragColor = vec4(s, float(it), 0.0, 1.0); }",
            [](int l) { return float(l % 12); });
    t.run();
    for (int l = 0; l < L; l++) {
        int n = l % 12;
        float s = 0;
        int it = 0;
        for (int i = 0; i < n; i++) {
            it++;
            if (i == 7) break;
            if (i % 2 == 1) continue;
            s += i;
        }
        EXPECT_EQ(t.at(R, l), s) << l;
        EXPECT_EQ(t.at(G, l), float(it)) << l;
    }
}

TEST(Lower, WhileAndDoWhileWithContinue)
{
    Lanes t("varying float v; void main() { int n = int(v); int a = 0; int k = 0;\n"
            "  while (k < n) { k++; if (k == 3) continue; a += k; }\n"
            "  int b = 0; int j = 0; do { j++; if (j == 2) continue; b += j; } while (j < n);\n"
            "  gl_FragColor = vec4(float(a), float(b), float(k), float(j)); }",
            [](int l) { return float(l % 7); });
    t.run();
    for (int l = 0; l < L; l++) {
        int n = l % 7, a = 0, k = 0;
        while (k < n) {
            k++;
            if (k == 3) continue;
            a += k;
        }
        int b = 0, j = 0;
        do {
            j++;
            if (j == 2) continue;
            b += j;
        } while (j < n);
        EXPECT_EQ(t.at(R, l), float(a)) << l;
        EXPECT_EQ(t.at(G, l), float(b)) << l;
        EXPECT_EQ(t.at(B, l), float(k)) << l;
        EXPECT_EQ(t.at(A, l), float(j)) << l;
    }
}

// GLSL 1.20 §6.1.1: an out argument's l-value, index included, is
// evaluated at the call; the body's write to the index variable (i is
// inout) must not move the copy-out to another element.
TEST(Lower, OutArgumentIndexReadBeforeTheBody)
{
    Lanes t("varying float v;\n"
            "void f(inout int i, out float x) { x = 4.0; i = 0; }\n"
            "void main() { vec4 c = vec4(0.0); int i = int(v) - (int(v) / 3) * 3 + 1; f(i, c[i]);\n"
            "  gl_FragColor = c; }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int i = l % 3 + 1;
        EXPECT_EQ(t.at(R, l), 0.0f) << l;
        EXPECT_EQ(t.at(G, l), i == 1 ? 4.0f : 0.0f) << l;
        EXPECT_EQ(t.at(B, l), i == 2 ? 4.0f : 0.0f) << l;
        EXPECT_EQ(t.at(A, l), i == 3 ? 4.0f : 0.0f) << l;
    }
}

TEST(Lower, FunctionsWithOutInoutAndEarlyReturn)
{
    Lanes t("varying float v;\n"
            "void split(in float x, out float whole, inout float acc) { whole = float(int(x)); acc += x - whole; }\n"
            "float firstAbove(float limit) { for (int i = 0; i < 10; i++) { if (float(i * i) > limit) return float(i); }\n"
            "  return -1.0; }\n"
            "float sgn(float x) { if (x < 20.0) return -1.0; return 1.0; }\n"
            "void main() { float w; float acc = 0.5; split(v * 0.25, w, acc);\n"
            "  gl_FragColor = vec4(w, acc, firstAbove(v), sgn(v)); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        float x = l * 0.25f, w = float(int(x));
        EXPECT_EQ(t.at(R, l), w) << l;
        EXPECT_EQ(t.at(G, l), 0.5f + (x - w)) << l;
        int fa = -1;
        for (int i = 0; i < 10; i++)
            if (float(i * i) > float(l)) {
                fa = i;
                break;
            }
        EXPECT_EQ(t.at(B, l), float(fa)) << l;
        EXPECT_EQ(t.at(A, l), l < 20 ? -1.0f : 1.0f) << l;
    }
}

TEST(Lower, StructsAndArrays)
{
    Lanes t("#version 120\nvarying float v;\n"
            "struct P { vec2 pos; float w[3]; int id; };\n"
            "void main() { P p = P(vec2(v, 2.0), float[3](1.0, 2.0, 3.0), 7);\n"
            "  p.w[1] = v * 3.0; p.pos.y += p.w[2];\n"
            "  P q = p; q.id = 8;\n"
            "  gl_FragColor = vec4(p.pos.y, p.w[1], float(q.id + p.id), (p == q) ? 1.0 : 0.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(t.at(R, l), 5.0f);
        EXPECT_EQ(t.at(G, l), 3.0f * l);
        EXPECT_EQ(t.at(B, l), 15.0f);
        EXPECT_EQ(t.at(A, l), 0.0f);
    }
}

TEST(Lower, WholeValueEquality)
{
    Lanes t("#version 120\nvarying float v;\n"
            "struct S { vec2 a; int b; };\n"
            "void main() { float x[2] = float[2](v, 1.0); float y[2] = float[2](3.0, 1.0);\n"
            "  S s = S(vec2(v, 0.0), 1); S u = S(vec2(5.0, 0.0), 1);\n"
            "  gl_FragColor = vec4(x == y ? 1.0 : 0.0, s == u ? 1.0 : 0.0, s != u ? 1.0 : 0.0,\n"
            "                      vec3(v) == vec3(4.0) ? 1.0 : 0.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(t.at(R, l), l == 3 ? 1.0f : 0.0f) << l;
        EXPECT_EQ(t.at(G, l), l == 5 ? 1.0f : 0.0f) << l;
        EXPECT_EQ(t.at(B, l), l == 5 ? 0.0f : 1.0f) << l;
        EXPECT_EQ(t.at(A, l), l == 4 ? 1.0f : 0.0f) << l;
    }
}

TEST(Lower, DynamicIndexing)
{
    Lanes t("#version 120\nvarying float v; uniform vec2 u[4]; uniform mat3 m;\n"
            "void main() { int i = int(v) - (int(v) / 4) * 4;\n"
            "  float a[4] = float[4](10.0, 20.0, 30.0, 40.0);\n"
            "  a[i] += 1.0;                       // store through a run-time index\n"
            "  vec4 c = vec4(0.0); c[3 - i] = 5.0; // into a vector\n"
            "  mat2 k = mat2(1.0, 2.0, 3.0, 4.0); k[i / 2][1] = 9.0;\n"
            "  gl_FragColor = vec4(a[i] + a[0], u[i].y, m[i - (i / 3) * 3][1] + c.x + c.w, k[1][1] + k[0][1]); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    std::vector<float> u = {0, 1, 0, 2, 0, 3, 0, 4};
    t.x->uniform("u", u);
    std::vector<float> m = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    t.x->uniform("m", m);
    t.run();
    for (int l = 0; l < L; l++) {
        int i = l % 4;
        float a[4] = {10, 20, 30, 40};
        a[i] += 1.0f;
        float c[4] = {0, 0, 0, 0};
        c[3 - i] = 5.0f;
        float k[4] = {1, 2, 3, 4};
        k[(i / 2) * 2 + 1] = 9.0f;
        EXPECT_EQ(t.at(R, l), a[i] + a[0]) << l;
        EXPECT_EQ(t.at(G, l), u[2 * i + 1]) << l;
        EXPECT_EQ(t.at(B, l), m[(i % 3) * 3 + 1] + c[0] + c[3]) << l;
        EXPECT_EQ(t.at(A, l), k[3] + k[1]) << l;
    }
}

TEST(Lower, MatrixProducts)
{
    Lanes t("#version 120\nvarying float v; uniform mat3 m; uniform mat2x3 n;\n"
            "void main() { vec3 p = vec3(v, 1.0, 2.0);\n"
            "  vec3 a = m * p; vec3 b = p * m; mat3 c = m * m; vec3 d = n * vec2(1.0, v);\n"
            "  mat3 e = m + m * 2.0;\n"
            "  gl_FragColor = vec4(a.x + a.z, b.y, c[2][1], d.z + e[1][0]); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    std::vector<float> m = {1, 2, 3, 4, 5, 6, 7, 8, 9};  // columns
    std::vector<float> n = {1, 0, 2, 3, 1, 4};           // two columns of three
    t.x->uniform("m", m);
    t.x->uniform("n", n);
    t.run();
    for (int l = 0; l < L; l++) {
        float p[3] = {float(l), 1, 2};
        auto M = [&](int c, int r) { return m[c * 3 + r]; };
        float a[3], b[3];
        for (int r = 0; r < 3; r++) a[r] = M(0, r) * p[0] + M(1, r) * p[1] + M(2, r) * p[2];
        for (int c = 0; c < 3; c++) b[c] = p[0] * M(c, 0) + p[1] * M(c, 1) + p[2] * M(c, 2);
        float c21 = M(0, 1) * M(2, 0) + M(1, 1) * M(2, 1) + M(2, 1) * M(2, 2);
        float d2 = n[2] * 1.0f + n[5] * float(l);
        float e10 = M(1, 0) + M(1, 0) * 2.0f;
        EXPECT_EQ(t.at(R, l), a[0] + a[2]) << l;
        EXPECT_EQ(t.at(G, l), b[1]) << l;
        EXPECT_EQ(t.at(B, l), c21) << l;
        EXPECT_EQ(t.at(A, l), d2 + e10) << l;
    }
}

TEST(Lower, Constructors)
{
    Lanes t("#version 120\nvarying float v;\n"
            "void main() { mat3 d = mat3(v);            // diagonal\n"
            "  mat2 s = mat2(mat3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)); // upper-left\n"
            "  mat3 g = mat3(mat2(2.0));                 // identity beyond the 2x2\n"
            "  vec4 c = vec4(vec2(v, 1.0), vec3(7.0, 8.0, 9.0).yz); // a component list\n"
            "  ivec2 iv = ivec2(vec2(v * 0.5, -v * 0.5));  // float -> int truncates\n"
            "  bvec2 bv = bvec2(v, 0.0);\n"
            "  float f = float(ivec3(3, 4, 5)) + float(bv.x) + float(true);\n"
            "  gl_FragColor = vec4(d[1][1] + d[0][1], s[1][0] + g[2][2] + g[1][1] + g[0][2], c.y + c.z + c.w,\n"
            "                      float(iv.x + iv.y) + f); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int ix = int(l * 0.5f), iy = int(-l * 0.5f);
        float f = 3.0f + (l != 0 ? 1.0f : 0.0f) + 1.0f;
        EXPECT_EQ(t.at(R, l), float(l)) << l;
        EXPECT_EQ(t.at(G, l), 4.0f + 1.0f + 2.0f + 0.0f) << l;
        EXPECT_EQ(t.at(B, l), 1.0f + 8.0f + 9.0f) << l;
        EXPECT_EQ(t.at(A, l), float(ix + iy) + f) << l;
    }
}

TEST(Lower, ShortCircuitAndConditional)
{
    // the right side of && / || and the arms of ?: run only where needed
    Lanes t("varying float v;\n"
            "void main() { int n = 0; int m = 0; int k = 0;\n"
            "  bool a = v > 10.0 && (++n > 0);\n"
            "  bool b = v > 20.0 || (m++ > 100);\n"
            "  float c = v > 30.0 ? float(k += 2) : float(k -= 1);\n"
            "  gl_FragColor = vec4(float(n) + (a ? 10.0 : 0.0), float(m) + (b ? 10.0 : 0.0), c, float(k)); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int n = 0, m = 0, k = 0;
        bool a = l > 10 && (++n > 0);
        bool b = l > 20 || (m++ > 100);
        float c = l > 30 ? float(k += 2) : float(k -= 1);
        EXPECT_EQ(t.at(R, l), float(n) + (a ? 10.0f : 0.0f)) << l;
        EXPECT_EQ(t.at(G, l), float(m) + (b ? 10.0f : 0.0f)) << l;
        EXPECT_EQ(t.at(B, l), c) << l;
        EXPECT_EQ(t.at(A, l), float(k)) << l;
    }
}

TEST(Lower, IncrementsCompoundAssignmentsComma)
{
    Lanes t("varying float v;\n"
            "void main() { int i = int(v); int a = i++; int b = ++i; int c = i--; int d = --i;\n"
            "  vec2 w = vec2(v); w *= 2.0; w.y -= 1.0; w /= vec2(2.0, 4.0);\n"
            "  float e = (i += 3, float(i) * 2.0);\n"
            "  gl_FragColor = vec4(float(a + b * 10), float(c + d * 10), w.x + w.y, e); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int i = l, a = i++, b = ++i, c = i--, d = --i;
        float wx = l * 2.0f / 2.0f, wy = (l * 2.0f - 1.0f) / 4.0f;
        i += 3;
        EXPECT_EQ(t.at(R, l), float(a + b * 10)) << l;
        EXPECT_EQ(t.at(G, l), float(c + d * 10)) << l;
        EXPECT_EQ(t.at(B, l), wx + wy) << l;
        EXPECT_EQ(t.at(A, l), float(i) * 2.0f) << l;
    }
}

TEST(Lower, DiscardLeavesLanes)
{
    Lanes t("varying float v; void main() { if (v > 40.0) discard; gl_FragColor = vec4(v); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    uint64_t live = t.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ((live >> l) & 1, l > 40 ? 0u : 1u) << l;
        if (l <= 40) {
            EXPECT_EQ(t.at(R, l), float(l));
        }
    }
}

TEST(Lower, ReturnFromMain)
{
    Lanes t("varying float v; void main() { gl_FragColor = vec4(1.0); if (v < 5.0) return; gl_FragColor = vec4(2.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) EXPECT_EQ(t.at(R, l), l < 5 ? 1.0f : 2.0f) << l;
}

TEST(Lower, GlobalInitializersAndSeveralShaders)
{
    Stage s(SGL_GLSL_STAGE_FRAGMENT);
    ASSERT_TRUE(s.build({"varying float v; float scale = 3.0; float helper(float x);\n"
                         "void main() { gl_FragColor = vec4(helper(v), scale, 0.0, 1.0); }",
                         "float offset = 0.5; float scale; float helper(float x) { return x * scale + offset; }"}))
        << s.log;
    Exec x(s);
    x.input_var("v", 0, [](int l) { return float(l); });
    x.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(x.out_at(R, l), l * 3.0f + 0.5f) << l;
        EXPECT_EQ(x.out_at(G, l), 3.0f);
    }
}

TEST(Lower, VertexStageOutputsAndAttributes)
{
    Stage s(SGL_GLSL_STAGE_VERTEX);
    ASSERT_TRUE(s.build({"attribute vec3 pos; attribute mat2 rot; uniform mat4 mvp; varying vec2 t;\n"
                         "void main() { gl_Position = mvp * vec4(pos, 1.0); t = rot * pos.xy;\n"
                         "  gl_TexCoord[1] = vec4(pos.z); }"}))
        << s.log;
    Exec x(s);
    std::vector<float> mvp = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1};
    x.uniform("mvp", mvp);
    const sgl_glsl_binding &pos = s.binding("pos"), &rot = s.binding("rot");
    for (int c = 0; c < 3; c++) x.input(pos.base + c, [c](int l) { return float(l + c); });
    // rot = mat2(1, 2, 3, 4): column k at slots base + 4 k
    for (int c = 0; c < 2; c++)
        for (int r = 0; r < 2; r++) x.input(rot.base + 4 * c + r, [c, r](int) { return float(c * 2 + r + 1); });
    x.run();
    const sgl_glsl_binding &t = s.binding("t");
    for (int l = 0; l < L; l++) {
        float px = l, py = l + 1, pz = l + 2;
        EXPECT_EQ(x.out_at(SGL_VARY_POSITION + 0, l), 2 * px + 1) << l;
        EXPECT_EQ(x.out_at(SGL_VARY_POSITION + 1, l), 3 * py + 1) << l;
        EXPECT_EQ(x.out_at(SGL_VARY_POSITION + 2, l), 4 * pz + 1) << l;
        EXPECT_EQ(x.out_at(SGL_VARY_POSITION + 3, l), 1.0f) << l;
        EXPECT_EQ(x.out_at(t.base + 0, l), 1 * px + 3 * py) << l;
        EXPECT_EQ(x.out_at(t.base + 1, l), 2 * px + 4 * py) << l;
        EXPECT_EQ(x.out_at(SGL_VARY_TEXCOORD0 + 4 + 2, l), pz) << l;
    }
}

TEST(Lower, IntDivisionAndBoolLogic)
{
    Lanes t("varying float v; void main() { int i = int(v) - 32; int q = i / 5; bool p = i > 0;\n"
            "  bool x = p ^^ (q == 2); gl_FragColor = vec4(float(q), float(x), float(!p), float(-i)); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int i = l - 32, q = i / 5;
        bool p = i > 0, xr = p != (q == 2);
        EXPECT_EQ(t.at(R, l), float(q)) << l;
        EXPECT_EQ(t.at(G, l), xr ? 1.0f : 0.0f) << l;
        EXPECT_EQ(t.at(B, l), p ? 0.0f : 1.0f) << l;
        EXPECT_EQ(t.at(A, l), float(-i)) << l;
    }
}

TEST(Lower, TooDeepNestingIsAnError)
{
    std::string src = "varying float v; void main() { float r = 0.0;\n";
    for (int i = 0; i < 70; i++) src += "if (v > " + std::to_string(i) + ".0) {\n";
    src += "r = 1.0;";
    for (int i = 0; i < 70; i++) src += "}";
    src += " gl_FragColor = vec4(r); }";
    Stage s(SGL_GLSL_STAGE_FRAGMENT);
    EXPECT_FALSE(s.build({src}));
    EXPECT_NE(s.log.find("error: "), std::string::npos) << s.log;
}


TEST(Lower, InlineExplosionIsBounded)
{
    // each level calls the next twice: 2^24 copies if inlined blindly
    std::string src = "void f24() { gl_FragColor += vec4(1.0); }\n";
    for (int i = 23; i >= 1; i--)
        src += "void f" + std::to_string(i) + "() { f" + std::to_string(i + 1) + "(); f" + std::to_string(i + 1) +
               "(); }\n";
    src += "void main() { gl_FragColor = vec4(0.0); f1(); }";
    Stage s(SGL_GLSL_STAGE_FRAGMENT);
    EXPECT_FALSE(s.build({src}));
    EXPECT_EQ(s.log.rfind("error: ", 0), 0u) << s.log;
}

TEST(Lower, ImplicitlySizedArrays)
{
    Lanes t("#version 120\nvarying float v; void main() { float a[]; a[0] = v; a[2] = 2.0 * v;\n"
            "  gl_FragColor = vec4(a[0], a[2], 0.0, 1.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(t.at(R, l), float(l));
        EXPECT_EQ(t.at(G, l), 2.0f * l);
    }
}

TEST(Lower, DynamicIndexIntoOutputsAndUniformStructs)
{
    Lanes t("#version 120\nvarying float v; struct S { float a; vec2 b; }; uniform S u[3];\n"
            "void main() { int i = int(v) - (int(v) / 3) * 3; int j = 1 - i / 2;\n"
            "  for (int k = 0; k < 3; k++) gl_FragData[k] = vec4(0.0);\n"
            "  gl_FragData[i] = vec4(u[i].a, u[i].b[j], u[i].b.y, 1.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    std::vector<float> u = {1, 10, 11, 2, 20, 21, 3, 30, 31};
    t.x->uniform("u", u);
    t.run();
    for (int l = 0; l < L; l++) {
        int i = l % 3, j = 1 - i / 2;
        for (int k = 0; k < 3; k++) {
            uint32_t base = SGL_FS_OUT_DATA0 + 4 * k;
            EXPECT_EQ(t.at(base + 0, l), k == i ? u[3 * i] : 0.0f) << l;
            EXPECT_EQ(t.at(base + 1, l), k == i ? u[3 * i + 1 + j] : 0.0f) << l;
            EXPECT_EQ(t.at(base + 2, l), k == i ? u[3 * i + 2] : 0.0f) << l;
        }
    }
}

TEST(Lower, TwoRunTimeIndicesInOneAccess)
{
    Lanes t("#version 120\nvarying float v; struct S { float w; float a[3]; };\n"
            "void main() { S s[2]; for (int k = 0; k < 2; k++) { s[k].w = -1.0; for (int m = 0; m < 3; m++)\n"
            "    s[k].a[m] = float(k * 10 + m); }\n"
            "  int i = int(v) / 3 - (int(v) / 6) * 2; int j = int(v) - (int(v) / 3) * 3;\n"
            "  gl_FragColor = vec4(s[i].a[j], s[i].w, 0.0, 1.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        int i = (l / 3) % 2, j = l % 3;
        EXPECT_EQ(t.at(R, l), float(i * 10 + j)) << l;
        EXPECT_EQ(t.at(G, l), -1.0f) << l;
    }
}

// What a texture request named: the sampler index and the s coordinate.
struct TexLog {
    std::vector<uint32_t> sampler;
    std::vector<float> s0;
};
void log_tex(void *user, const sgl_ir_tex_request *rq, float *const out[4])
{
    TexLog *t = static_cast<TexLog *>(user);
    t->sampler.push_back(rq->sampler);
    t->s0.push_back(rq->coord[0][0]);
    for (int c = 0; c < 4; c++)
        for (int l = 0; l < rq->lanes; l++) out[c][l] = float(rq->sampler * 100) + rq->coord[0][l];
}

TEST(Lower, SamplerIndicesThroughStructsArraysAndParameters)
{
    Frag f("#version 120\nvarying float v; struct T { float k; sampler2D s; }; uniform T t[2]; uniform sampler2D a;\n"
           "vec4 look(sampler2D x, float c) { return texture2D(x, vec2(c, 0.0)); }\n"
           "void main() { gl_FragColor = vec4(look(t[1].s, v).x, texture2D(a, vec2(v)).x, look(a, 2.0).x, t[1].k); }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Exec x(f.s);
    x.uniform("t", {5.0f, 0.0f, 6.0f, 0.0f});
    x.input_var("v", 0, [](int l) { return float(l); });
    TexLog log;
    sgl_ir_exec_set_sampler(x.e, log_tex, &log);
    x.run();
    int ts = f.s.binding("t").sampler, as = f.s.binding("a").sampler;
    ASSERT_EQ(log.sampler.size(), 3u);
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(x.out_at(R, l), float((ts + 1) * 100 + l)) << l;  // t[1].s: the second sampler of t
        EXPECT_EQ(x.out_at(G, l), float(as * 100 + l)) << l;
        EXPECT_EQ(x.out_at(B, l), float(as * 100) + 2.0f) << l;
        EXPECT_EQ(x.out_at(A, l), 6.0f) << l;
    }
}

// A sampler array indexed by a loop counter (or any run-time index): each
// lane gets the lookup of the sampler its index names (piglit max-samplers).
TEST(Lower, SamplerArrayIndexedAtRunTime)
{
    Frag f("#version 120\nvarying float v; uniform sampler2D s[3];\n"
           "vec4 look(sampler2D x, float c) { return texture2D(x, vec2(c, 0.0)); }\n"
           "void main() { vec4 c = vec4(0.0); int k = int(v) - (int(v) / 3) * 3;\n"
           "  for (int i = 0; i < 3; i++) if (i == k) c = texture2D(s[i], vec2(0.5, 0.0));\n"
           "  gl_FragColor = vec4(c.x + texture2D(s[2 - k], vec2(0.25, 0.0)).x, look(s[k], 0.125).x, 0.0, 1.0); }");
    ASSERT_TRUE(f.ok) << f.s.log;
    Exec x(f.s);
    x.input_var("v", 0, [](int l) { return float(l); });
    TexLog log;
    sgl_ir_exec_set_sampler(x.e, log_tex, &log);
    x.run();
    int base = f.s.binding("s").sampler;
    for (int l = 0; l < L; l++) {
        int k = l % 3;
        float want = float((base + k) * 100) + 0.5f + float((base + 2 - k) * 100) + 0.25f;
        EXPECT_EQ(x.out_at(R, l), want) << l;
        EXPECT_EQ(x.out_at(G, l), float((base + k) * 100) + 0.125f) << l; // through a parameter
    }
}

TEST(Lower, BuiltinCallsInsideInlinedLoops)
{
    Lanes t("varying float v; float steps(float x) { float s = 0.0; for (int i = 0; i < 3; i++) s += floor(x * 0.5);\n"
            "  return s; }\n"
            "void main() { gl_FragColor = vec4(steps(v), max(v, 10.0), clamp(v, 2.0, 5.0), 1.0); }",
            [](int l) { return float(l) + 0.5f; });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        float v = l + 0.5f;
        EXPECT_EQ(t.at(R, l), 3.0f * std::floor(v * 0.5f)) << l;
        EXPECT_EQ(t.at(G, l), std::max(v, 10.0f)) << l;
        EXPECT_EQ(t.at(B, l), std::min(std::max(v, 2.0f), 5.0f)) << l;
    }
}


TEST(Lower, SelfOverlappingAssignmentsAndAliasedParameters)
{
    Lanes t("varying float v; vec2 g;\n"
            "float readAfterWrite(float p) { g = vec2(100.0); return p; }\n"
            "void main() { vec3 a = vec3(v, 1.0, 2.0); a = a.zxy; a.xy = a.yx;\n"
            "  g = vec2(v, 3.0); float r = readAfterWrite(g.x);\n"
            "  gl_FragColor = vec4(a, r); gl_FragColor.xw = gl_FragColor.wx; }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        // a = (2, v, 1) -> a.xy = (v, 2): (v, 2, 1); then x and w swap with r = v
        EXPECT_EQ(t.at(R, l), float(l)) << l;
        EXPECT_EQ(t.at(G, l), 2.0f) << l;
        EXPECT_EQ(t.at(B, l), 1.0f) << l;
        EXPECT_EQ(t.at(A, l), float(l)) << l;
    }
}


TEST(Lower, UnsizedBuiltinArraySizedAcrossShaders)
{
    Stage s(SGL_GLSL_STAGE_VERTEX);
    ASSERT_TRUE(s.build({"void more(); void main() { gl_Position = vec4(0.0); gl_TexCoord[0] = vec4(1.0); more(); }",
                         "void more() { gl_TexCoord[3] = vec4(4.0); }"}))
        << s.log;
    Exec x(s);
    x.run();
    for (int l = 0; l < L; l++) {
        EXPECT_EQ(x.out_at(SGL_VARY_TEXCOORD0 + 0, l), 1.0f);
        EXPECT_EQ(x.out_at(SGL_VARY_TEXCOORD0 + 12 + 3, l), 4.0f);
    }
}


TEST(Lower, AssignmentsIntoTheirDestination)
{
    // x = a op b and declarations from arithmetic write their destination
    // directly; a right side reading other components of it must not see
    // half-written values
    Lanes t("varying float v;\n"
            "void main() { vec2 p = vec2(v, 1.0) * 2.0; vec2 q = p; p = p.yx + 1.0; q = q + q;\n"
            "  float s = v + 1.0; if (v > 30.0) s = -s; vec2 r = -p; r = r.yx * p;\n"
            "  gl_FragColor = vec4(p.x + p.y * 100.0, q.x + q.y * 100.0, s, r.x + r.y * 1000.0); }",
            [](int l) { return float(l); });
    if (!t.f.ok) return;
    t.run();
    for (int l = 0; l < L; l++) {
        float px = 2.0f * l, py = 2.0f;
        float qx = px + px, qy = py + py;
        float nx = py + 1.0f, ny = px + 1.0f;  // p = p.yx + 1
        float s = l + 1.0f;
        if (l > 30) s = -s;
        float rx = -nx, ry = -ny;
        float r2x = ry * nx, r2y = rx * ny;
        EXPECT_EQ(t.at(R, l), nx + ny * 100.0f) << l;
        EXPECT_EQ(t.at(G, l), qx + qy * 100.0f) << l;
        EXPECT_EQ(t.at(B, l), s) << l;
        EXPECT_EQ(t.at(A, l), r2x + r2y * 1000.0f) << l;
    }
}


// The same expressions over uniforms (lowered, run on 64 lanes and one)
// and over constants (folded by the front end, const_value.c): the
// results must be the same bits -- operator order in matrix products,
// constructor forms, conversions, comparisons.
struct Operand {
    const char *type, *name;
    std::vector<float> v;  // as floats; int types are converted
};

std::string literal(const Operand &o)
{
    bool is_int = o.type[0] == 'i';
    std::string s = std::string(o.type) + "(";
    for (size_t i = 0; i < o.v.size(); i++) {
        char b[64];
        if (is_int)
            std::snprintf(b, sizeof b, "%d", int(o.v[i]));
        else
            std::snprintf(b, sizeof b, "%.9g", double(o.v[i]));
        s += (i ? ", " : "") + std::string(b);
        if (!is_int && !std::strchr(b, '.') && !std::strchr(b, 'e')) s += ".0";
    }
    return s + ")";
}

TEST(Lower, FoldedAndRunTimeOperatorsAgree)
{
    const std::vector<Operand> ops = {
        {"float", "a", {1.5f}},
        {"float", "b", {-0.375f}},
        {"int", "i", {7}},
        {"int", "j", {-3}},
        {"vec2", "v2", {0.1f, -2.5f}},
        {"vec3", "v3", {1.25f, 3.0f, -0.7f}},
        {"vec3", "w3", {1.25f, 2.0f, 0.3f}},
        {"vec4", "v4", {0.3f, -1.7f, 2.9f, 0.0f}},
        {"ivec3", "k3", {2, -5, 9}},
        {"mat2", "m2", {1.1f, -0.2f, 0.35f, 4.0f}},
        {"mat3", "m3", {0.1f, 0.2f, 0.3f, -1.4f, 1.5f, 1.6f, 2.7f, -2.8f, 0.9f}},
        {"mat3", "n3", {1.3f, -0.1f, 0.7f, 0.25f, 2.5f, -1.5f, 0.6f, 0.4f, 3.3f}},
        {"mat4", "m4", {0.5f, 0.1f, 0, 0.2f, -0.3f, 1.2f, 0.4f, 0, 0.1f, 0.2f, 0.9f, 0.3f, 1, 2, 3, 1}},
        {"mat2x3", "r23", {0.5f, 1.5f, -2.5f, 3.5f, 0.25f, -0.75f}},
        {"mat3x2", "r32", {1.0f, -1.0f, 0.5f, 2.0f, 0.125f, 4.0f}},
    };
    const char *exprs[] = {
        "vec4(m3 * v3, a)",
        "vec4(v3 * m3, b)",
        "vec4((m3 * n3)[0] + (m3 * n3)[2], (n3 * m3)[1][1])",
        "m4 * v4",
        "v4 * m4",
        "(m4 * m4)[3] - (m4 * m4)[1]",
        "vec4(r23 * v2, (r32 * v3).y)",
        "vec4((r23 * r32)[2], (r32 * r23)[1][0])",
        "vec4(v2 * r32, (m2 * m2 * v2))",
        "vec4((a * m3 - n3 / b)[1], (m3 + n3)[2][0])",
        "vec4(mat3(m2)[2], mat2(m3)[1][1])",
        "vec4(mat2x3(m4)[1], mat4(r32)[2][1])",
        "vec4(mat3(a)[1], mat2(v4)[1][0])",
        "vec4(ivec4(v4 * 3.7)) + vec4(bvec4(v4)) * 10.0",
        "vec4(float(i / j), float(i * j - i), float(k3.z / k3.x), float(-k3.y / j))",
        "vec4(v3.zxy / w3.yzx, a / b)",
        "vec4(float(v3 == w3), float(a < b), float(i >= j), float(!(v2 != v2.yx)))",
        "vec4(v2, v2.yx * a) - vec4(b) + vec4(vec3(float(i)), 1.0)",
        "vec4(-v3, float(-i)) * vec4(a, b, a * b, b - a)",
        "vec4(vec2(ivec2(k3.xy)) / vec2(a), vec2(bvec2(j, 0)))",
    };
    std::string uniforms, consts;
    for (const Operand &o : ops) {
        uniforms += std::string("uniform ") + o.type + " " + o.name + ";\n";
        consts += std::string("const ") + o.type + " " + o.name + " = " + literal(o) + ";\n";
    }
    for (const char *e : exprs) {
        SCOPED_TRACE(e);
        std::string body = std::string("void main() { gl_FragColor = ") + e + "; }\n";
        Stage run(SGL_GLSL_STAGE_FRAGMENT), folded(SGL_GLSL_STAGE_FRAGMENT);
        ASSERT_TRUE(run.build({"#version 120\n" + uniforms + body})) << run.log;
        ASSERT_TRUE(folded.build({"#version 120\n" + consts + body})) << folded.log;
        Exec x(run), f(folded);
        Single one(run);
        for (const Operand &o : ops) {
            if (!run.bound.count(o.name)) continue;
            if (o.type[0] == 'i') {
                std::vector<int> iv(o.v.begin(), o.v.end());
                x.uniform_i(o.name, iv);
                for (size_t k = 0; k < iv.size(); k++) one.block.at(run.binding(o.name).base + k) = (uint32_t)iv[k];
            } else {
                x.uniform(o.name, o.v);
                one.uniform(o.name, o.v);
            }
        }
        // the constant version is folded whole: its program only moves constants
        for (uint32_t k = 0; k < folded.ir->ncode; k++)
            EXPECT_TRUE(folded.ir->code[k].op == SGL_IR_MOV || folded.ir->code[k].op == SGL_IR_END)
                << sgl_ir_op_name((sgl_ir_op)folded.ir->code[k].op);
        EXPECT_GT(run.ir->uniform_words, 0u); // and the other reads its uniforms
        x.run();
        f.run();
        ASSERT_TRUE(one.run());
        bool nonzero = false;
        for (uint32_t c = 0; c < 4; c++) nonzero = nonzero || f.out_at(SGL_FS_OUT_COLOR + c, 0) != 0.0f;
        EXPECT_TRUE(nonzero);
        for (uint32_t c = 0; c < 4; c++) {
            uint32_t want = lower_harness::fbits(f.out_at(SGL_FS_OUT_COLOR + c, 0));
            EXPECT_EQ(lower_harness::fbits(one.out(SGL_FS_OUT_COLOR + c)), want) << "component " << c;
            for (int l = 0; l < L; l++)
                EXPECT_EQ(lower_harness::fbits(x.out_at(SGL_FS_OUT_COLOR + c, l)), want) << "component " << c;
        }
    }
}

} // namespace
