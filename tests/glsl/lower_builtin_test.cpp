// The built-in function library of lowering (src/glsl/lower_builtin*.c,
// GLSL 1.20 §8), end to end from GLSL source: each shader is compiled by
// the front end, lowered by sgl_glsl_lower (glsl/program.h) with the
// lowering tests' test linker (lower_harness.h), and run over a block of 64
// lanes with per-lane inputs. Every result is compared bit for bit with
// glsl/builtin_math.h's scalar functions, and with what the front end's
// constant folder makes of the same call on constant arguments (the
// folder runs through the same functions, so they must agree). Texture
// lookups go to a fake sampler that records each request.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

extern "C" {
#include "glsl/builtin_math.h"
#include "glsl/glsl.h"
#include "glsl/ir.h"
#include "glsl/program.h"
#include "glsl/types.h"
#include "math/mat4.h"
}

#include "lower_harness.h"

namespace {

const int L = SGL_IR_LANES;
typedef std::array<float, 4> V;

uint32_t bits(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}
// bit for bit, except that any NaN equals any NaN
bool same(float a, float b) { return bits(a) == bits(b) || (std::isnan(a) && std::isnan(b)); }

// One shader through the shared test linker (lower_harness.h), with the
// vec4-per-lane helpers these tests use.
struct Shader {
    lower_harness::Stage st;
    std::unique_ptr<lower_harness::Exec> x;
    sgl_ir_program *p = nullptr;
    sgl_ir_exec *e = nullptr;

    Shader(sgl_glsl_stage stage, const std::string &src) : st(stage)
    {
        if (!st.build({src})) {
            ADD_FAILURE() << st.log << "\n" << src;
            return;
        }
        x.reset(new lower_harness::Exec(st));
        p = st.ir;
        e = x->e;
    }
    bool ok() const { return e != nullptr; }
    bool has(const std::string &name) const { return st.bound.count(name) != 0; }
    int sampler(const std::string &name) const { return st.binding(name).sampler; }
    // a varying / attribute vec4 with per-lane values v[lane]
    void input(const std::string &name, const std::vector<V> &v)
    {
        for (uint32_t c = 0; c < 4; c++) x->input_var(name, c, [&](int l) { return v[l][c]; });
    }
    void input_if_used(const char *name, const std::vector<V> &v)
    {
        if (has(name)) input(name, v);
    }
    void uniform(const std::string &name, const float *v, int n) { x->uniform(name, std::vector<float>(v, v + n)); }
    uint64_t run() { return x->run(); }
    V out(uint32_t slot, int lane) const
    {
        V r;
        for (uint32_t c = 0; c < 4; c++) {
            const float *o = x->out(slot + c);
            r[c] = o ? o[lane] : NAN;
        }
        return r;
    }
    bool uses(sgl_ir_op op) const
    {
        for (uint32_t i = 0; i < p->ncode; i++)
            if (p->code[i].op == op) return true;
        return false;
    }
};

// Per-lane inputs: small values, wider ones, positives and special values.
std::vector<V> lane_values(unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> small(-1.0f, 1.0f), wide(-6.0f, 6.0f), pos(0.0f, 20.0f);
    static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, 3.0f,
                                    1e-3f, -1e-3f, 1e6f, -1e6f, 0.25f, 100.0f, 7.5f, -2.5f};
    std::vector<V> v(L);
    for (int l = 0; l < L; l++)
        for (int c = 0; c < 4; c++) {
            int k = l / 16;
            v[l][c] = k == 0 ? small(rng) : k == 1 ? wide(rng) : k == 2 ? pos(rng) : special[(l + c * 5 + seed) % 16];
        }
    return v;
}

// A float literal that reads back as f (%.9g), always with a point or an
// exponent so that -0 stays a float (-0.0), not the int 0.
std::string float_literal(float f)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.9g", f);
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}
std::string vec4_literal(const V &v)
{
    return "vec4(" + float_literal(v[0]) + ", " + float_literal(v[1]) + ", " + float_literal(v[2]) + ", " +
           float_literal(v[3]) + ")";
}

typedef std::function<V(const V &, const V &, const V &)> Ref;

V map1(float (*f)(float), const V &x) { return V{f(x[0]), f(x[1]), f(x[2]), f(x[3])}; }
V map2(float (*f)(float, float), const V &x, const V &y)
{
    return V{f(x[0], y[0]), f(x[1], y[1]), f(x[2], y[2]), f(x[3], y[3])};
}
V map3(float (*f)(float, float, float), const V &x, const V &y, const V &z)
{
    return V{f(x[0], y[0], z[0]), f(x[1], y[1], z[1]), f(x[2], y[2], z[2]), f(x[3], y[3], z[3])};
}
V splat(float f) { return V{f, f, f, f}; }

float radians_(float x) { return sgl_glsl_radians(x); }
float degrees_(float x) { return sgl_glsl_degrees(x); }
float sqrt_(float x) { return sgl_glsl_sqrt(x); }
float inversesqrt_(float x) { return sgl_glsl_inversesqrt(x); }
float abs_(float x) { return sgl_glsl_abs(x); }
float sign_(float x) { return sgl_glsl_sign(x); }
float floor_(float x) { return sgl_glsl_floor(x); }
float ceil_(float x) { return sgl_glsl_ceil(x); }
float fract_(float x) { return sgl_glsl_fract(x); }
float mod_(float x, float y) { return sgl_glsl_mod(x, y); }
float min_(float x, float y) { return sgl_glsl_min(x, y); }
float max_(float x, float y) { return sgl_glsl_max(x, y); }
float step_(float e, float x) { return sgl_glsl_step(e, x); }
float clamp_(float x, float a, float b) { return sgl_glsl_clamp(x, a, b); }
float mix_(float x, float y, float a) { return sgl_glsl_mix(x, y, a); }
float smoothstep_(float a, float b, float x) { return sgl_glsl_smoothstep(a, b, x); }

struct Case {
    const char *expr; // a vec4 expression of vec4 x, y, z
    Ref ref;
};

// The expected output of each expression, as builtin_math computes it.
std::vector<Case> arithmetic_cases()
{
    std::vector<Case> c = {
        // §8.1
        {"radians(x)", [](const V &x, const V &, const V &) { return map1(radians_, x); }},
        {"degrees(x)", [](const V &x, const V &, const V &) { return map1(degrees_, x); }},
        {"sin(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_sin, x); }},
        {"cos(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_cos, x); }},
        {"tan(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_tan, x); }},
        {"asin(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_asin, x); }},
        {"acos(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_acos, x); }},
        {"atan(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_atan, x); }},
        {"atan(x, y)", [](const V &x, const V &y, const V &) { return map2(sgl_glsl_atan2, x, y); }},
        // §8.2
        {"pow(x, y)", [](const V &x, const V &y, const V &) { return map2(sgl_glsl_pow, x, y); }},
        {"exp(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_exp, x); }},
        {"log(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_ln, x); }},
        {"exp2(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_exp2, x); }},
        {"log2(x)", [](const V &x, const V &, const V &) { return map1(sgl_glsl_log2, x); }},
        {"sqrt(x)", [](const V &x, const V &, const V &) { return map1(sqrt_, x); }},
        {"inversesqrt(x)", [](const V &x, const V &, const V &) { return map1(inversesqrt_, x); }},
        // §8.3
        {"abs(x)", [](const V &x, const V &, const V &) { return map1(abs_, x); }},
        {"sign(x)", [](const V &x, const V &, const V &) { return map1(sign_, x); }},
        {"floor(x)", [](const V &x, const V &, const V &) { return map1(floor_, x); }},
        {"ceil(x)", [](const V &x, const V &, const V &) { return map1(ceil_, x); }},
        {"fract(x)", [](const V &x, const V &, const V &) { return map1(fract_, x); }},
        {"mod(x, y)", [](const V &x, const V &y, const V &) { return map2(mod_, x, y); }},
        {"mod(x, y.w)", [](const V &x, const V &y, const V &) { return map2(mod_, x, splat(y[3])); }},
        {"min(x, y)", [](const V &x, const V &y, const V &) { return map2(min_, x, y); }},
        {"min(x, y.z)", [](const V &x, const V &y, const V &) { return map2(min_, x, splat(y[2])); }},
        {"max(x, y)", [](const V &x, const V &y, const V &) { return map2(max_, x, y); }},
        {"max(x, y.y)", [](const V &x, const V &y, const V &) { return map2(max_, x, splat(y[1])); }},
        {"clamp(x, y, z)", [](const V &x, const V &y, const V &z) { return map3(clamp_, x, y, z); }},
        {"clamp(x, y.x, z.x)",
         [](const V &x, const V &y, const V &z) { return map3(clamp_, x, splat(y[0]), splat(z[0])); }},
        {"mix(x, y, z)", [](const V &x, const V &y, const V &z) { return map3(mix_, x, y, z); }},
        {"mix(x, y, z.w)", [](const V &x, const V &y, const V &z) { return map3(mix_, x, y, splat(z[3])); }},
        {"step(x, y)", [](const V &x, const V &y, const V &) { return map2(step_, x, y); }},
        {"step(x.x, y)", [](const V &x, const V &y, const V &) { return map2(step_, splat(x[0]), y); }},
        {"smoothstep(x, y, z)", [](const V &x, const V &y, const V &z) { return map3(smoothstep_, x, y, z); }},
        {"smoothstep(x.y, y.y, z)",
         [](const V &x, const V &y, const V &z) { return map3(smoothstep_, splat(x[1]), splat(y[1]), z); }},
        // other sizes of genType
        {"vec4(sin(x.x), pow(x.yz, y.yz), 0.0)",
         [](const V &x, const V &y, const V &) {
             return V{sgl_glsl_sin(x[0]), sgl_glsl_pow(x[1], y[1]), sgl_glsl_pow(x[2], y[2]), 0.0f};
         }},
        {"vec4(mix(x.xyz, y.xyz, z.x), 1.0)",
         [](const V &x, const V &y, const V &z) {
             return V{mix_(x[0], y[0], z[0]), mix_(x[1], y[1], z[0]), mix_(x[2], y[2], z[0]), 1.0f};
         }},
        // §8.4
        {"vec4(length(x.x), length(x.xy), length(x.xyz), length(x))",
         [](const V &x, const V &, const V &) {
             return V{sgl_glsl_length(x.data(), 1), sgl_glsl_length(x.data(), 2), sgl_glsl_length(x.data(), 3),
                      sgl_glsl_length(x.data(), 4)};
         }},
        {"vec4(distance(x.x, y.x), distance(x.xy, y.xy), distance(x.xyz, y.xyz), distance(x, y))",
         [](const V &x, const V &y, const V &) {
             return V{sgl_glsl_distance(x.data(), y.data(), 1), sgl_glsl_distance(x.data(), y.data(), 2),
                      sgl_glsl_distance(x.data(), y.data(), 3), sgl_glsl_distance(x.data(), y.data(), 4)};
         }},
        {"vec4(dot(x.x, y.x), dot(x.xy, y.xy), dot(x.xyz, y.xyz), dot(x, y))",
         [](const V &x, const V &y, const V &) {
             return V{sgl_glsl_dot(x.data(), y.data(), 1), sgl_glsl_dot(x.data(), y.data(), 2),
                      sgl_glsl_dot(x.data(), y.data(), 3), sgl_glsl_dot(x.data(), y.data(), 4)};
         }},
        {"vec4(cross(x.xyz, y.xyz), 0.0)",
         [](const V &x, const V &y, const V &) {
             V r{0, 0, 0, 0};
             sgl_glsl_cross(x.data(), y.data(), r.data());
             return r;
         }},
        {"normalize(x)",
         [](const V &x, const V &, const V &) {
             V r;
             sgl_glsl_normalize(x.data(), 4, r.data());
             return r;
         }},
        {"vec4(normalize(x.xy), normalize(y.x), 0.0)",
         [](const V &x, const V &y, const V &) {
             V r{0, 0, 0, 0};
             sgl_glsl_normalize(x.data(), 2, r.data());
             sgl_glsl_normalize(y.data(), 1, r.data() + 2);
             return r;
         }},
        {"faceforward(x, y, z)",
         [](const V &x, const V &y, const V &z) {
             V r;
             sgl_glsl_faceforward(x.data(), y.data(), z.data(), 4, r.data());
             return r;
         }},
        {"vec4(faceforward(x.xyz, y.xyz, z.xyz), 0.0)",
         [](const V &x, const V &y, const V &z) {
             V r{0, 0, 0, 0};
             sgl_glsl_faceforward(x.data(), y.data(), z.data(), 3, r.data());
             return r;
         }},
        {"reflect(x, y)",
         [](const V &x, const V &y, const V &) {
             V r;
             sgl_glsl_reflect(x.data(), y.data(), 4, r.data());
             return r;
         }},
        {"vec4(reflect(x.xy, y.xy), reflect(x.z, y.z), 0.0)",
         [](const V &x, const V &y, const V &) {
             V r{0, 0, 0, 0};
             sgl_glsl_reflect(x.data(), y.data(), 2, r.data());
             sgl_glsl_reflect(x.data() + 2, y.data() + 2, 1, r.data() + 2);
             return r;
         }},
        {"refract(x, y, z.x)",
         [](const V &x, const V &y, const V &z) {
             V r;
             sgl_glsl_refract(x.data(), y.data(), z[0], 4, r.data());
             return r;
         }},
        {"vec4(refract(x.xyz, y.xyz, z.y * 0.25), 0.0)",
         [](const V &x, const V &y, const V &z) {
             V r{0, 0, 0, 0};
             sgl_glsl_refract(x.data(), y.data(), z[1] * 0.25f, 3, r.data());
             return r;
         }},
        // §8.5 (#version 120 for outerProduct and transpose)
        {"vec4(matrixCompMult(mat2(x), mat2(y))[0], matrixCompMult(mat2(x), mat2(y))[1])",
         [](const V &x, const V &y, const V &) {
             V r;
             sgl_glsl_matrix_comp_mult(x.data(), y.data(), 2, 2, r.data());
             return r;
         }},
        {"vec4(outerProduct(x.xy, y.xy)[0], outerProduct(x.xy, y.xy)[1])",
         [](const V &x, const V &y, const V &) {
             V r;
             sgl_glsl_outer_product(x.data(), 2, y.data(), 2, r.data());
             return r;
         }},
        {"vec4(outerProduct(x.xyz, y.xy)[1], outerProduct(x.xyz, y.xy)[0].z)",
         [](const V &x, const V &y, const V &) {
             float m[6];
             sgl_glsl_outer_product(x.data(), 3, y.data(), 2, m);
             return V{m[3], m[4], m[5], m[2]};
         }},
        {"vec4(transpose(mat2(x))[0], transpose(mat2(x))[1])",
         [](const V &x, const V &, const V &) {
             V r;
             sgl_glsl_transpose(x.data(), 2, 2, r.data());
             return r;
         }},
        {"vec4(transpose(mat3x2(x, y.xy))[1], transpose(mat3x2(x, y.xy))[0].y)",
         [](const V &x, const V &y, const V &) {
             // mat3x2: 3 columns of 2 rows; its transpose is 2 columns of 3
             float m[6] = {x[0], x[1], x[2], x[3], y[0], y[1]}, t[6];
             sgl_glsl_transpose(m, 3, 2, t);
             return V{t[3], t[4], t[5], t[1]};
         }},
        // §8.6 (bvec4 to vec4: 1.0 or 0.0)
        {"vec4(lessThan(x, y))",
         [](const V &x, const V &y, const V &) {
             return V{float(x[0] < y[0]), float(x[1] < y[1]), float(x[2] < y[2]), float(x[3] < y[3])};
         }},
        {"vec4(lessThanEqual(x.xyz, y.xyz), 0.5)",
         [](const V &x, const V &y, const V &) {
             return V{float(x[0] <= y[0]), float(x[1] <= y[1]), float(x[2] <= y[2]), 0.5f};
         }},
        {"vec4(greaterThan(x, y))",
         [](const V &x, const V &y, const V &) {
             return V{float(x[0] > y[0]), float(x[1] > y[1]), float(x[2] > y[2]), float(x[3] > y[3])};
         }},
        {"vec4(greaterThanEqual(x.xy, y.xy), equal(x.zw, y.zw))",
         [](const V &x, const V &y, const V &) {
             return V{float(x[0] >= y[0]), float(x[1] >= y[1]), float(x[2] == y[2]), float(x[3] == y[3])};
         }},
        {"vec4(equal(floor(x), floor(y)))",
         [](const V &x, const V &y, const V &) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float(floor_(x[i]) == floor_(y[i]));
             return r;
         }},
        {"vec4(notEqual(floor(x), floor(y)))",
         [](const V &x, const V &y, const V &) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float(floor_(x[i]) != floor_(y[i]));
             return r;
         }},
        {"vec4(lessThan(ivec4(x), ivec4(y)))",
         [](const V &x, const V &y, const V &) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float(sgl_glsl_f2i(x[i]) < sgl_glsl_f2i(y[i]));
             return r;
         }},
        {"vec4(lessThanEqual(ivec2(x.xy), ivec2(y.xy)), greaterThan(ivec2(x.zw), ivec2(y.zw)))",
         [](const V &x, const V &y, const V &) {
             return V{float(sgl_glsl_f2i(x[0]) <= sgl_glsl_f2i(y[0])), float(sgl_glsl_f2i(x[1]) <= sgl_glsl_f2i(y[1])),
                      float(sgl_glsl_f2i(x[2]) > sgl_glsl_f2i(y[2])), float(sgl_glsl_f2i(x[3]) > sgl_glsl_f2i(y[3]))};
         }},
        {"vec4(greaterThanEqual(ivec3(x.xyz), ivec3(y.xyz)), 2.0)",
         [](const V &x, const V &y, const V &) {
             return V{float(sgl_glsl_f2i(x[0]) >= sgl_glsl_f2i(y[0])), float(sgl_glsl_f2i(x[1]) >= sgl_glsl_f2i(y[1])),
                      float(sgl_glsl_f2i(x[2]) >= sgl_glsl_f2i(y[2])), 2.0f};
         }},
        {"vec4(equal(ivec4(x), ivec4(y)))",
         [](const V &x, const V &y, const V &) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float(sgl_glsl_f2i(x[i]) == sgl_glsl_f2i(y[i]));
             return r;
         }},
        {"vec4(notEqual(ivec4(x), ivec4(y)))",
         [](const V &x, const V &y, const V &) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float(sgl_glsl_f2i(x[i]) != sgl_glsl_f2i(y[i]));
             return r;
         }},
        {"vec4(equal(lessThan(x, y), lessThan(z, y)))",
         [](const V &x, const V &y, const V &z) {
             V r;
             for (int i = 0; i < 4; i++) r[i] = float((x[i] < y[i]) == (z[i] < y[i]));
             return r;
         }},
        {"vec4(notEqual(lessThan(x.xy, y.xy), lessThan(z.xy, y.xy)), not(lessThan(x.zw, z.zw)))",
         [](const V &x, const V &y, const V &z) {
             return V{float((x[0] < y[0]) != (z[0] < y[0])), float((x[1] < y[1]) != (z[1] < y[1])),
                      float(!(x[2] < z[2])), float(!(x[3] < z[3]))};
         }},
        {"vec4(float(any(lessThan(x, y))), float(all(lessThan(x, y))), float(any(lessThan(x.xy, y.xy))),"
         " float(all(lessThan(x.xyz, y.xyz))))",
         [](const V &x, const V &y, const V &) {
             bool b[4];
             for (int i = 0; i < 4; i++) b[i] = x[i] < y[i];
             return V{float(sgl_glsl_any(b, 4)), float(sgl_glsl_all(b, 4)), float(sgl_glsl_any(b, 2)),
                      float(sgl_glsl_all(b, 3))};
         }},
        // §8.9: 0 in every component (what Mesa returns)
        {"vec4(noise1(x), noise2(x.xy).y, noise3(x.x).z, noise4(y.xyz).w) + noise4(z)",
         [](const V &, const V &, const V &) { return V{0, 0, 0, 0}; }},
    };
    return c;
}

std::string fragment_source(const std::string &decls, const std::string &expr)
{
    return "#version 120\n" + decls + "void main() { gl_FragColor = vec4(" + expr + "); }\n";
}

// Every arithmetic, geometric, matrix and relational built-in on 64 lanes of
// inputs, against builtin_math.
TEST(LowerBuiltin, ComponentwiseMatchBuiltinMathPerLane)
{
    std::vector<V> X = lane_values(1), Y = lane_values(2), Z = lane_values(3);
    for (const Case &c : arithmetic_cases()) {
        SCOPED_TRACE(c.expr);
        Shader s(SGL_GLSL_STAGE_FRAGMENT, fragment_source("varying vec4 x, y, z;\n", c.expr));
        if (!s.ok()) continue;
        s.input_if_used("x", X), s.input_if_used("y", Y), s.input_if_used("z", Z);
        EXPECT_EQ(s.run(), ~0ull);
        for (int l = 0; l < L; l++) {
            V want = c.ref(X[l], Y[l], Z[l]), got = s.out(SGL_FS_OUT_COLOR, l);
            for (int k = 0; k < 4; k++)
                EXPECT_TRUE(same(got[k], want[k]))
                    << "lane " << l << " comp " << k << ": got " << got[k] << " want " << want[k] << " (x "
                    << X[l][k] << ", y " << Y[l][k] << ", z " << Z[l][k] << ")";
        }
        // one lane through sgl_ir_run_single (the interpreter's scalar path)
        for (int l : {0, 17, 38, 51, 63}) {
            lower_harness::Single one(s.st);
            for (const char *n : {"x", "y", "z"})
                if (s.has(n))
                    for (uint32_t k = 0; k < 4; k++)
                        one.input(s.st.binding(n).base + k, (n[0] == 'x' ? X : n[0] == 'y' ? Y : Z)[l][k]);
            EXPECT_TRUE(one.run());
            V wide = s.out(SGL_FS_OUT_COLOR, l);
            for (uint32_t k = 0; k < 4; k++)
                EXPECT_TRUE(same(one.out(SGL_FS_OUT_COLOR + k), wide[k])) << "single lane " << l << " comp " << k;
        }
    }
}

// The same calls on constant arguments are folded by the front end (no
// instruction but moves left); the folded value is the run-time one.
TEST(LowerBuiltin, ConstantFoldedCallsEqualRunTime)
{
    std::vector<V> X = lane_values(4), Y = lane_values(5), Z = lane_values(6);
    const int lanes[] = {3, 20, 40, 50, 57};
    for (const Case &c : arithmetic_cases()) {
        SCOPED_TRACE(c.expr);
        Shader rt(SGL_GLSL_STAGE_FRAGMENT, fragment_source("varying vec4 x, y, z;\n", c.expr));
        if (!rt.ok()) continue;
        rt.input_if_used("x", X), rt.input_if_used("y", Y), rt.input_if_used("z", Z);
        rt.run();
        for (int l : lanes) {
            std::string decls = "const vec4 x = " + vec4_literal(X[l]) + ", y = " + vec4_literal(Y[l]) +
                                ", z = " + vec4_literal(Z[l]) + ";\n";
            Shader k(SGL_GLSL_STAGE_FRAGMENT, fragment_source(decls, c.expr));
            if (!k.ok()) continue;
            k.run();
            V folded = k.out(SGL_FS_OUT_COLOR, 0), run = rt.out(SGL_FS_OUT_COLOR, l);
            for (int i = 0; i < 4; i++)
                EXPECT_TRUE(same(folded[i], run[i]))
                    << "lane " << l << " comp " << i << ": folded " << folded[i] << " run time " << run[i];
            // the folder did the work: nothing but copies of constants
            // (noise is no constant expression, Mesa does not fold it)
            for (uint32_t i = 0; i < k.p->ncode && !strstr(c.expr, "noise"); i++)
                EXPECT_TRUE(k.p->code[i].op == SGL_IR_MOV || k.p->code[i].op == SGL_IR_END)
                    << "not folded: " << sgl_ir_op_name((sgl_ir_op)k.p->code[i].op);
        }
    }
}

// Pixel (x, y) of a block's lane.
void lane_xy(int l, int *x, int *y)
{
    for (int yy = 0; yy < 8; yy++)
        for (int xx = 0; xx < 8; xx++)
            if (sgl_ir_lane(xx, yy) == l) *x = xx, *y = yy;
}

// §8.8: differences to the quad's neighbour; fwidth = |dFdx| + |dFdy|.
TEST(LowerBuiltin, DerivativesAreQuadDifferences)
{
    Shader s(SGL_GLSL_STAGE_FRAGMENT,
            "varying vec4 x;\n"
            "void main() { gl_FragData[0] = dFdx(x); gl_FragData[1] = dFdy(x);\n"
            "  gl_FragData[2] = vec4(fwidth(x.xy), dFdx(x.z * x.z), fwidth(x.w)); }\n");
    ASSERT_TRUE(s.ok());
    std::vector<V> X(L);
    for (int l = 0; l < L; l++) {
        int px = 0, py = 0;
        lane_xy(l, &px, &py);
        // not linear, so each quad has its own differences
        X[l] = V{float(px * px) * 0.5f, float(py * py * py), float(px * py), float(px) - 3.0f * float(py * py)};
    }
    s.input("x", X);
    s.run();
    for (int l = 0; l < L; l++) {
        int q = l & ~3;
        V dx, dy;
        for (int c = 0; c < 4; c++) dx[c] = X[q + 1][c] - X[q][c], dy[c] = X[q + 2][c] - X[q][c];
        V ddx = s.out(SGL_FS_OUT_DATA0, l), ddy = s.out(SGL_FS_OUT_DATA0 + 4, l), fw = s.out(SGL_FS_OUT_DATA0 + 8, l);
        for (int c = 0; c < 4; c++) {
            EXPECT_TRUE(same(ddx[c], dx[c])) << l << " " << c;
            EXPECT_TRUE(same(ddy[c], dy[c])) << l << " " << c;
        }
        EXPECT_TRUE(same(fw[0], std::fabs(dx[0]) + std::fabs(dy[0])));
        EXPECT_TRUE(same(fw[1], std::fabs(dx[1]) + std::fabs(dy[1])));
        EXPECT_TRUE(same(fw[2], X[q + 1][2] * X[q + 1][2] - X[q][2] * X[q][2]));
        EXPECT_TRUE(same(fw[3], std::fabs(dx[3]) + std::fabs(dy[3])));
    }
}

// ---- texture lookups through a recording sampler ----
struct Request {
    uint32_t sampler;
    sgl_ir_tex_target target;
    sgl_ir_lod_kind lod_kind;
    uint64_t mask;
    std::vector<float> coord[3], lod, ddx[3], ddy[3];
    bool has_coord[3], has_ddx[3];
};
struct Recorder {
    std::vector<Request> rq;
};
void record_sample(void *user, const sgl_ir_tex_request *r, float *const out[4])
{
    Recorder *rec = static_cast<Recorder *>(user);
    Request q;
    q.sampler = r->sampler;
    q.target = r->target;
    q.lod_kind = r->lod_kind;
    q.mask = r->mask;
    for (int i = 0; i < 3; i++) {
        q.has_coord[i] = r->coord[i] != nullptr;
        if (r->coord[i]) q.coord[i].assign(r->coord[i], r->coord[i] + r->lanes);
        q.has_ddx[i] = r->ddx[i] != nullptr;
        if (r->ddx[i]) q.ddx[i].assign(r->ddx[i], r->ddx[i] + r->lanes / 4);
        if (r->ddy[i]) q.ddy[i].assign(r->ddy[i], r->ddy[i] + r->lanes / 4);
    }
    if (r->lod) q.lod.assign(r->lod, r->lod + r->lanes);
    // the result: s, t, r (0 where absent) and lod (or -1), so the shader's
    // use of the four channels is checked too
    for (int l = 0; l < r->lanes; l++)
        for (int c = 0; c < 4; c++)
            out[c][l] = c < 3 ? (r->coord[c] ? r->coord[c][l] : 0.0f) : (r->lod ? r->lod[l] : -1.0f);
    rec->rq.push_back(q);
}

struct TexCase {
    const char *sampler_type;
    const char *call;  // of sampler s and vec4 x, y
    sgl_ir_tex_target target;
    sgl_ir_lod_kind kind;
    // the coordinates the pipeline must see (NAN: absent), and the lod or bias
    std::function<std::array<float, 4>(const V &x, const V &y)> want;
};

float nan_() { return NAN; }

std::vector<TexCase> fragment_tex_cases()
{
    const float N = nan_();
    return {
        {"sampler1D", "texture1D(s, x.x)", SGL_IR_TEX_1D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], N, N, N}; }},
        {"sampler1D", "texture1D(s, x.x, y.x)", SGL_IR_TEX_1D, SGL_IR_LOD_BIAS,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0], N, N, y[0]}; }},
        {"sampler1D", "texture1DProj(s, x.xy)", SGL_IR_TEX_1D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[1], N, N, N}; }},
        {"sampler1D", "texture1DProj(s, x, y.y)", SGL_IR_TEX_1D, SGL_IR_LOD_BIAS,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], N, N, y[1]}; }},
        {"sampler2D", "texture2D(s, x.xy)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], N, N}; }},
        {"sampler2D", "texture2D(s, x.zy, y.w)", SGL_IR_TEX_2D, SGL_IR_LOD_BIAS,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[2], x[1], N, y[3]}; }},
        {"sampler2D", "texture2DProj(s, x.xyz)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[2], x[1] / x[2], N, N}; }},
        {"sampler2D", "texture2DProj(s, x)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], N, N}; }},
        {"sampler2D", "texture2DProj(s, x, y.z)", SGL_IR_TEX_2D, SGL_IR_LOD_BIAS,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], N, y[2]}; }},
        {"sampler3D", "texture3D(s, x.xyz)", SGL_IR_TEX_3D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], x[2], N}; }},
        {"sampler3D", "texture3D(s, x.xyz, y.x)", SGL_IR_TEX_3D, SGL_IR_LOD_BIAS,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], x[2], y[0]}; }},
        {"sampler3D", "texture3DProj(s, x)", SGL_IR_TEX_3D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], x[2] / x[3], N}; }},
        {"samplerCube", "textureCube(s, x.xyz)", SGL_IR_TEX_CUBE, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], x[2], N}; }},
        {"samplerCube", "textureCube(s, x.xyz, y.y)", SGL_IR_TEX_CUBE, SGL_IR_LOD_BIAS,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], x[2], y[1]}; }},
        {"sampler1DShadow", "shadow1D(s, x.xyz)", SGL_IR_TEX_SHADOW1D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], N, x[2], N}; }},
        {"sampler1DShadow", "shadow1DProj(s, x, y.x)", SGL_IR_TEX_SHADOW1D, SGL_IR_LOD_BIAS,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], N, x[2] / x[3], y[0]}; }},
        {"sampler2DShadow", "shadow2D(s, x.xyz)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], x[2], N}; }},
        {"sampler2DShadow", "shadow2DProj(s, x)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], x[2] / x[3], N}; }},
        // ARB_texture_rectangle: the 2D targets; the sampler's type says rect
        {"sampler2DRect", "texture2DRect(s, x.xy)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], N, N}; }},
        {"sampler2DRect", "texture2DRectProj(s, x.xyz)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[2], x[1] / x[2], N, N}; }},
        {"sampler2DRect", "texture2DRectProj(s, x)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], N, N}; }},
        {"sampler2DRectShadow", "shadow2DRect(s, x.xyz)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], x[2], N}; }},
        {"sampler2DRectShadow", "shadow2DRectProj(s, x)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], x[2] / x[3], N}; }},
    };
}

std::vector<TexCase> vertex_tex_cases()
{
    const float N = nan_();
    return {
        {"sampler2D", "texture2D(s, x.xy)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0], x[1], N, N}; }},
        {"sampler1D", "texture1DLod(s, x.x, y.x)", SGL_IR_TEX_1D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0], N, N, y[0]}; }},
        {"sampler1D", "texture1DProjLod(s, x.xy, y.y)", SGL_IR_TEX_1D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[1], N, N, y[1]}; }},
        {"sampler1D", "texture1DProjLod(s, x, y.y)", SGL_IR_TEX_1D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], N, N, y[1]}; }},
        {"sampler2D", "texture2DLod(s, x.xy, y.z)", SGL_IR_TEX_2D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], N, y[2]}; }},
        {"sampler2D", "texture2DProjLod(s, x.xyz, y.w)", SGL_IR_TEX_2D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[2], x[1] / x[2], N, y[3]}; }},
        {"sampler2D", "texture2DProjLod(s, x, y.w)", SGL_IR_TEX_2D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], N, y[3]}; }},
        {"sampler3D", "texture3DLod(s, x.xyz, y.x)", SGL_IR_TEX_3D, SGL_IR_LOD_EXPLICIT,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], x[2], y[0]}; }},
        {"sampler3D", "texture3DProjLod(s, x, y.x)", SGL_IR_TEX_3D, SGL_IR_LOD_EXPLICIT,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], x[2] / x[3], y[0]}; }},
        {"samplerCube", "textureCubeLod(s, x.xyz, y.y)", SGL_IR_TEX_CUBE, SGL_IR_LOD_EXPLICIT,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], x[2], y[1]}; }},
        {"sampler1DShadow", "shadow1DLod(s, x.xyz, y.z)", SGL_IR_TEX_SHADOW1D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0], N, x[2], y[2]}; }},
        {"sampler2DShadow", "shadow2DLod(s, x.xyz, y.z)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_EXPLICIT,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0], x[1], x[2], y[2]}; }},
        {"sampler1DShadow", "shadow1DProjLod(s, x, y.z)", SGL_IR_TEX_SHADOW1D, SGL_IR_LOD_EXPLICIT,
         [N](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], N, x[2] / x[3], y[2]}; }},
        {"sampler2DShadow", "shadow2DProjLod(s, x, y.z)", SGL_IR_TEX_SHADOW2D, SGL_IR_LOD_EXPLICIT,
         [](const V &x, const V &y) { return std::array<float, 4>{x[0] / x[3], x[1] / x[3], x[2] / x[3], y[2]}; }},
        {"sampler2DRect", "texture2DRectProj(s, x.xyz)", SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT,
         [N](const V &x, const V &) { return std::array<float, 4>{x[0] / x[2], x[1] / x[2], N, N}; }},
    };
}

void check_tex(const TexCase &c, sgl_glsl_stage stage)
{
    SCOPED_TRACE(c.call);
    bool frag = stage == SGL_GLSL_STAGE_FRAGMENT;
    std::string decls = std::string("uniform sampler2D other;\nuniform ") + c.sampler_type + " s;\n" +
                        (frag ? "varying vec4 x, y;\n" : "attribute vec4 x, y;\n");
    // a second sampler first, so the index passed is s's own
    std::string src = "#version 120\n" + decls + "void main() { vec4 o = texture2D(other, vec2(0.5)); " +
                      (frag ? "gl_FragColor" : "gl_Position") + " = " + c.call + " + o * 0.0; }\n";
    Shader s(stage, src);
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(s.has("s"));
    ASSERT_GE(s.sampler("s"), 0);
    std::vector<V> X = lane_values(7), Y = lane_values(8);
    for (int l = 0; l < L; l++) X[l][3] = X[l][3] == 0.0f ? 2.0f : X[l][3]; // some q, avoid 0/0 noise only
    s.input("x", X);
    s.input_if_used("y", Y);
    Recorder rec;
    sgl_ir_exec_set_sampler(s.e, record_sample, &rec);
    s.run();
    ASSERT_EQ(rec.rq.size(), 2u);
    const Request *q = nullptr;
    for (const Request &r : rec.rq)
        if (r.sampler == (uint32_t)s.sampler("s")) q = &r;
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->target, c.target);
    EXPECT_EQ(q->lod_kind, c.kind);
    EXPECT_EQ(q->mask, ~0ull);
    for (int l = 0; l < L; l++) {
        std::array<float, 4> want = c.want(X[l], Y[l]);
        for (int i = 0; i < 3; i++) {
            EXPECT_EQ(q->has_coord[i], !std::isnan(want[i])) << i;
            if (q->has_coord[i] && !std::isnan(want[i])) {
                EXPECT_TRUE(same(q->coord[i][l], want[i]))
                    << "lane " << l << " coord " << i << " got " << q->coord[i][l] << " want " << want[i];
            }
        }
        EXPECT_EQ(q->lod.empty(), std::isnan(want[3]));
        if (!q->lod.empty() && !std::isnan(want[3])) {
            EXPECT_TRUE(same(q->lod[l], want[3])) << "lane " << l;
        }
        // the four channels come back in order
        V got = s.out(frag ? (uint32_t)SGL_FS_OUT_COLOR : (uint32_t)SGL_VARY_POSITION, l);
        // (+ o * 0.0 of the other lookup, which returned (0.5, 0.5, 0, -1): a
        // -0 becomes +0 in the first three channels)
        const float other[4] = {0.5f, 0.5f, 0.0f, -1.0f};
        for (int i = 0; i < 4; i++) {
            float w = std::isnan(want[i]) ? (i < 3 ? 0.0f : -1.0f) : want[i];
            EXPECT_TRUE(same(got[i], w + other[i] * 0.0f)) << "lane " << l << " channel " << i;
        }
    }
    // the implicit level: derivatives of the (projected) coordinates per quad
    // in the fragment stage, none in the vertex stage
    bool want_ddx = frag && c.kind != SGL_IR_LOD_EXPLICIT;
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(q->has_ddx[i], want_ddx && q->has_coord[i]) << i;
        if (!q->has_ddx[i]) continue;
        for (int quad = 0; quad < SGL_IR_QUADS; quad++) {
            int l = quad * 4;
            float c0 = c.want(X[l], Y[l])[i], c1 = c.want(X[l + 1], Y[l + 1])[i], c2 = c.want(X[l + 2], Y[l + 2])[i];
            EXPECT_TRUE(same(q->ddx[i][quad], c1 - c0)) << "quad " << quad << " coord " << i;
            EXPECT_TRUE(same(q->ddy[i][quad], c2 - c0)) << "quad " << quad << " coord " << i;
        }
    }
}

TEST(LowerBuiltin, FragmentTextureLookups)
{
    for (const TexCase &c : fragment_tex_cases()) check_tex(c, SGL_GLSL_STAGE_FRAGMENT);
}

TEST(LowerBuiltin, VertexTextureLookups)
{
    for (const TexCase &c : vertex_tex_cases()) check_tex(c, SGL_GLSL_STAGE_VERTEX);
}

// §8.4: ftransform() is fixed function's transform, bit for bit: the same
// sums as geom/vertex.c's sgl_mat4_transform by the same matrix.
TEST(LowerBuiltin, FtransformIsFixedFunctionTransformBitForBit)
{
    Shader s(SGL_GLSL_STAGE_VERTEX, "void main() { gl_Position = ftransform(); }\n");
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(s.has("gl_ModelViewProjectionMatrix"));
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> d(-3.0f, 3.0f);
    for (int trial = 0; trial < 4; trial++) {
        sgl_mat4 p, mv, mvp;
        sgl_mat4_frustum(&p, -1.0 - trial, 1.0, -0.75, 0.75 + trial, 0.5, 100.0);
        sgl_mat4_rotation(&mv, 33.0f + 17.0f * trial, d(rng), d(rng), 1.0f);
        mv.m[12] = d(rng), mv.m[13] = d(rng), mv.m[14] = -5.0f + d(rng);
        sgl_mat4_mul(&mvp, &p, &mv); // as sgl_update_derived makes ctx->mvp
        s.uniform("gl_ModelViewProjectionMatrix", mvp.m, 16);
        std::vector<V> vtx(L);
        for (int l = 0; l < L; l++) vtx[l] = V{d(rng) * 7.0f, d(rng) / 3.0f, d(rng) * 11.0f, l % 3 ? 1.0f : d(rng)};
        for (int c = 0; c < 4; c++) {
            float *in = sgl_ir_exec_input(s.e, SGL_VS_IN_GENERIC0 + c);
            ASSERT_NE(in, nullptr);
            for (int l = 0; l < L; l++) in[l] = vtx[l][c];
        }
        s.run();
        for (int l = 0; l < L; l++) {
            float want[4];
            sgl_mat4_transform(want, &mvp, vtx[l].data());
            V got = s.out(SGL_VARY_POSITION, l);
            for (int c = 0; c < 4; c++) EXPECT_EQ(bits(got[c]), bits(want[c])) << "trial " << trial << " lane " << l;
        }
    }
}

// normalize is length, then a division per component (builtin_math.c's
// order), not a multiplication by inversesqrt.
TEST(LowerBuiltin, GeometricCallsUseTheBuilderHelpersOperations)
{
    Shader s(SGL_GLSL_STAGE_FRAGMENT, "varying vec4 x;\nvoid main() { gl_FragColor = normalize(x); }\n");
    ASSERT_TRUE(s.ok());
    EXPECT_TRUE(s.uses(SGL_IR_FSQRT));
    EXPECT_TRUE(s.uses(SGL_IR_FDIV));
    EXPECT_FALSE(s.uses(SGL_IR_FINVSQRT));
}

} // namespace

namespace {

// Every built-in function the front end declares (glsl/builtin_funcs.c),
// for both stages, lowers: a call with uniform arguments of the declared
// parameter types, whose result is used.
struct Decl {
    std::string ret, name;
    std::vector<std::string> params;
};
std::vector<Decl> declared_functions(int stage)
{
    sgl_glsl_strbuf b = {};
    sgl_glsl_builtin_functions(&b, 120, stage);
    std::string text(b.s ? b.s : "", b.len);
    free(b.s);
    std::vector<Decl> out;
    size_t pos = 0;
    while ((pos = text.find_first_not_of(" \n", pos)) != std::string::npos) {
        size_t end = text.find(';', pos);
        std::string d = text.substr(pos, end - pos);
        pos = end + 1;
        size_t sp = d.find(' '), lp = d.find('('), rp = d.find(')');
        Decl f{d.substr(0, sp), d.substr(sp + 1, lp - sp - 1), {}};
        std::string ps = d.substr(lp + 1, rp - lp - 1);
        size_t p = 0;
        while (p < ps.size()) {
            size_t comma = ps.find(',', p);
            if (comma == std::string::npos) comma = ps.size();
            std::string one = ps.substr(ps.find_first_not_of(' ', p), comma - ps.find_first_not_of(' ', p));
            f.params.push_back(one.substr(0, one.find(' ')));
            p = comma + 1;
        }
        out.push_back(f);
    }
    return out;
}

TEST(LowerBuiltin, EveryDeclaredFunctionLowersInItsStages)
{
    for (int stage : {0, 1}) {
        std::vector<Decl> decls = declared_functions(stage);
        EXPECT_GT(decls.size(), 100u);
        for (const Decl &f : decls) {
            std::string src = "#version 120\n", call = f.name + "(";
            for (size_t i = 0; i < f.params.size(); i++) {
                src += "uniform " + f.params[i] + " p" + std::to_string(i) + ";\n";
                call += (i ? ", p" : "p") + std::to_string(i);
            }
            call += ")";
            std::string out = stage ? "gl_FragColor" : "gl_Position";
            src += "void main() { " + f.ret + " r = " + call + "; " + out + " = vec4(0.0); if (r == r) " + out +
                   " = vec4(1.0); }\n";
            SCOPED_TRACE(src);
            Shader s(stage ? SGL_GLSL_STAGE_FRAGMENT : SGL_GLSL_STAGE_VERTEX, src);
            if (!s.ok()) continue;
            bool lookup = f.name.find("texture") == 0 || f.name.find("shadow") == 0;
            EXPECT_EQ(s.uses(SGL_IR_TEX), lookup);
        }
    }
}

} // namespace

#include "piglit_corpus.h"

namespace {

// piglit's generated built-in function tests for GLSL 1.10 and 1.20
// (generated_tests/spec/glsl-1.{10,20}/execution/built-in-functions: each
// draw sets uniform arguments, the shader calls one built-in and colours
// the rectangle by the result, a probe says the colour) read in place from
// an installed piglit and run through lowering on one lane: every probe's
// colour, as the framebuffer would clamp it, within piglit's usual 1%.
struct PiglitRun {
    std::string vs, fs;
    std::vector<std::vector<std::string>> steps; // "uniform ..." and "draw ..." lines, split
    std::map<std::string, std::array<float, 4>> probes; // by "x y w h"
};

std::vector<std::string> split_words(std::string s)
{
    for (char &c : s)
        if (c == '(' || c == ')' || c == ',') c = ' ';
    std::istringstream in(s);
    std::vector<std::string> w;
    std::string t;
    while (in >> t) w.push_back(t);
    return w;
}

PiglitRun parse_piglit(const std::string &text)
{
    PiglitRun r;
    std::istringstream in(text);
    std::string line, section;
    while (std::getline(in, line)) {
        std::string t = piglit_corpus::trim(line);
        if (!t.empty() && t[0] == '[') {
            section = t;
            continue;
        }
        if (section == "[vertex shader]") r.vs += line + "\n";
        else if (section == "[fragment shader]") r.fs += line + "\n";
        else if (section == "[test]") {
            std::vector<std::string> w = split_words(t);
            if (w.size() >= 2 && (w[0] == "uniform" || (w[0] == "draw" && w[1] == "rect")))
                r.steps.push_back(w);
            else if (w.size() == 11 && w[0] == "probe" && w[1] == "rect" && w[2] == "rgba")
                r.probes[w[3] + " " + w[4] + " " + w[5] + " " + w[6]] = {std::stof(w[7]), std::stof(w[8]),
                                                                          std::stof(w[9]), std::stof(w[10])};
        }
    }
    return r;
}

const sgl_glsl_var *global_var(const lower_harness::Stage &s, const std::string &name)
{
    for (const sgl_glsl_shader *sh : s.shaders)
        for (int i = 0; i < sh->unit->global_count; i++)
            if (sh->unit->globals[i].var && name == sh->unit->globals[i].var->name) return sh->unit->globals[i].var;
    return nullptr;
}

TEST(LowerBuiltin, PiglitGeneratedBuiltinFunctionTests)
{
    namespace fs = std::filesystem;
    fs::path root = fs::path(piglit_corpus::dir()) / "generated_tests/spec";
    if (!fs::is_directory(root / "glsl-1.10/execution/built-in-functions"))
        GTEST_SKIP() << "piglit's generated tests are not installed under " << piglit_corpus::dir();
    int files = 0, draws = 0;
    for (const char *dir : {"glsl-1.10/execution/built-in-functions", "glsl-1.20/execution/built-in-functions"}) {
        std::vector<fs::path> paths;
        for (const auto &e : fs::directory_iterator(root / dir))
            if (e.path().extension() == ".shader_test") paths.push_back(e.path());
        std::sort(paths.begin(), paths.end());
        for (const fs::path &path : paths) {
            std::string name = path.filename().string();
            bool vertex = name.rfind("vs-", 0) == 0;
            if (!vertex && name.rfind("fs-", 0) != 0) continue;
            SCOPED_TRACE(path.string());
            PiglitRun run = parse_piglit(piglit_corpus::read(path));
            lower_harness::Stage s(vertex ? SGL_GLSL_STAGE_VERTEX : SGL_GLSL_STAGE_FRAGMENT);
            // the directory's version (shader_runner's [require] GLSL >= 1.20;
            // the sources carry no #version)
            std::string src = vertex ? run.vs : run.fs;
            if (std::string(dir).find("1.20") != std::string::npos && src.find("#version") == std::string::npos)
                src = "#version 120\n" + src;
            if (!s.build({src})) {
                ADD_FAILURE() << s.log;
                continue;
            }
            files++;
            uint32_t color = vertex ? s.binding("color").base : (uint32_t)SGL_FS_OUT_COLOR;
            std::vector<uint32_t> block(s.next_word + 1, 0);
            for (const std::vector<std::string> &w : run.steps) {
                if (w[0] == "uniform") {
                    ASSERT_GE(w.size(), 4u);
                    const sgl_glsl_var *v = global_var(s, w[2]);
                    if (!v || !s.bound.count(w[2])) continue; // not read by the program
                    uint32_t base = s.binding(w[2]).base;
                    bool is_float = w[1].find("vec") == 0 || w[1].find("mat") == 0 || w[1] == "float";
                    for (size_t i = 3; i < w.size(); i++) {
                        uint32_t word = is_float ? lower_harness::fbits(std::stof(w[i])) : (uint32_t)std::stoi(w[i]);
                        if (v->type->base == SGL_GLSL_BOOL) word = word != 0; // glUniform*i on a bool
                        block.at(base + i - 3) = word;
                    }
                    continue;
                }
                // draw rect [ortho] x y w h: one lane with the current uniforms
                std::string key = w[w.size() - 4] + " " + w[w.size() - 3] + " " + w[w.size() - 2] + " " + w.back();
                ASSERT_TRUE(run.probes.count(key)) << key;
                lower_harness::Single one(s);
                one.block = block;
                EXPECT_TRUE(one.run());
                const std::array<float, 4> &want = run.probes[key];
                for (uint32_t c = 0; c < 4; c++) {
                    float got = std::fmin(std::fmax(one.out(color + c), 0.0f), 1.0f);
                    EXPECT_NEAR(got, want[c], 0.01) << "draw " << key << " channel " << c;
                }
                draws++;
            }
        }
    }
    EXPECT_GT(files, 1400);
    EXPECT_GT(draws, 10000);
    std::printf("piglit built-in function tests: %d files, %d draws\n", files, draws);
}

} // namespace

extern "C" {
#include "glsl/lower.h"
#include "glsl/lower_internal.h"
}

namespace {

// Calls the front end's overload resolution never makes (arguments that do
// not fit the declaration, a sampler value without an index, ftransform
// where the linker has no gl_ModelViewProjectionMatrix) are lowering
// errors naming the function, with a result of the declared type; a name
// the library does not know is left to the core (false).
struct DirectCall {
    sgl_glsl_lower_request rq{};
    sgl_glsl_log log{};
    sgl_lower L{};
    explicit DirectCall(sgl_glsl_stage stage)
    {
        rq.stage = stage;
        L.rq = &rq;
        L.log = &log;
        L.b = sgl_ir_builder_create(stage);
    }
    ~DirectCall()
    {
        sgl_ir_builder_destroy(L.b);
        sgl_glsl_arena_free(&L.arena);
        sgl_glsl_log_free(&log);
    }
    sgl_lower_value value(const sgl_glsl_type *t, int sampler = -1)
    {
        sgl_lower_value v{t, (uint32_t)sgl_glsl_type_components(t), nullptr, sampler, nullptr, 0, {}};
        if (t->base == SGL_GLSL_SAMPLER) v.n = 0;
        v.reg = sgl_lower_regs(&L, v.n);
        for (uint32_t i = 0; i < v.n; i++) v.reg[i] = sgl_ir_temp(L.b, sgl_lower_ir_type(t->base));
        return v;
    }
    bool call(const char *name, const sgl_glsl_type *ret, std::vector<sgl_lower_value> args, sgl_lower_value *out)
    {
        sgl_glsl_function fn{};
        fn.name = name;
        fn.return_type = ret;
        fn.builtin = true;
        return sgl_lower_builtin_call(&L, &fn, args.data(), (int)args.size(), out);
    }
    std::string text() const
    {
        const char *t = sgl_glsl_log_text(&log);
        return t ? t : "";
    }
};

TEST(LowerBuiltin, MalformedCallsAreErrorsNotCrashes)
{
    const sgl_glsl_type *f = sgl_glsl_type_scalar(SGL_GLSL_FLOAT), *v2 = sgl_glsl_type_vector(SGL_GLSL_FLOAT, 2),
                        *v3 = sgl_glsl_type_vector(SGL_GLSL_FLOAT, 3), *v4 = sgl_glsl_type_vector(SGL_GLSL_FLOAT, 4),
                        *b2 = sgl_glsl_type_vector(SGL_GLSL_BOOL, 2), *i2 = sgl_glsl_type_vector(SGL_GLSL_INT, 2),
                        *s2d = sgl_glsl_type_sampler(SGL_GLSL_SAMPLER_2D),
                        *s3d = sgl_glsl_type_sampler(SGL_GLSL_SAMPLER_3D);
    struct Bad {
        const char *name;
        const sgl_glsl_type *ret;
        std::vector<const sgl_glsl_type *> args;
        int sampler;
    } bad[] = {
        {"sin", v4, {v3}, -1},                // size mismatch
        {"mix", v4, {v4, v2, f}, -1},         // neither n nor 1 components
        {"clamp", v2, {v2, f}, -1},           // one argument short
        {"cross", v3, {v2, v2}, -1},          // cross is vec3 only
        {"dot", f, {v3, v4}, -1},
        {"refract", v3, {v3, v3, v2}, -1},    // eta must be a float
        {"lessThan", b2, {b2, b2}, -1},       // ordering on bools
        {"equal", b2, {v2, i2}, -1},
        {"any", sgl_glsl_type_scalar(SGL_GLSL_BOOL), {v2}, -1},
        {"transpose", sgl_glsl_type_basic(SGL_GLSL_FLOAT, 2, 3), {sgl_glsl_type_basic(SGL_GLSL_FLOAT, 2, 3)}, -1},
        {"texture2D", v4, {s2d, v2}, -1},     // a sampler without an index
        {"texture2D", v4, {s3d, v2}, 0},      // the wrong sampler type
        {"texture2DProj", v4, {s2d, v2}, 0},  // no q
        {"texture2DLod", v4, {s2d, v2}, 0},   // no level
        {"ftransform", v4, {}, -1},           // the test linker has no gl_ModelViewProjectionMatrix
    };
    for (const Bad &c : bad) {
        SCOPED_TRACE(c.name);
        DirectCall d(SGL_GLSL_STAGE_VERTEX);
        std::vector<sgl_lower_value> args;
        for (size_t i = 0; i < c.args.size(); i++) args.push_back(d.value(c.args[i], i == 0 ? c.sampler : -1));
        sgl_lower_value out{};
        EXPECT_TRUE(d.call(c.name, c.ret, args, &out));
        EXPECT_EQ(d.L.errors, 1) << d.text();
        std::string named = strcmp(c.name, "ftransform") ? c.name : "gl_ModelViewProjectionMatrix";
        EXPECT_NE(d.text().find(named), std::string::npos) << d.text();
        // a value of the declared type, every register a constant 0
        EXPECT_EQ(out.type, c.ret);
        EXPECT_EQ(out.n, (uint32_t)sgl_glsl_type_components(c.ret));
        for (uint32_t i = 0; i < out.n; i++) EXPECT_NE(out.reg[i], SGL_IR_NOREG);
    }
    DirectCall d(SGL_GLSL_STAGE_FRAGMENT);
    sgl_lower_value out{};
    EXPECT_FALSE(d.call("texture4D", v4, {d.value(s2d, 0), d.value(v4)}, &out));
    EXPECT_FALSE(d.call("sinh", f, {d.value(f)}, &out));
    EXPECT_EQ(d.L.errors, 0);
}

} // namespace
