// GLSL 1.20 §8 built-in functions (src/glsl/builtin_math.c): the spec's
// formulas on chosen values, and what softgl returns for the undefined
// cases, as documented in builtin_math.h.
#include <gtest/gtest.h>

#include <climits>
#include <cfloat>
#include <cmath>
#include <cstring>

extern "C" {
#include "glsl/builtin_math.h"
}

namespace {

const float kPi = 3.14159265358979f;

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(GlslBuiltinMath, AngleAndTrig)
{
    EXPECT_FLOAT_EQ(sgl_glsl_radians(180.0f), kPi);
    EXPECT_FLOAT_EQ(sgl_glsl_degrees(kPi), 180.0f);
    EXPECT_EQ(sgl_glsl_radians(90.0f), 90.0f * 0.017453292519943295f);
    EXPECT_FLOAT_EQ(sgl_glsl_sin(kPi / 2), 1.0f);
    EXPECT_FLOAT_EQ(sgl_glsl_cos(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(sgl_glsl_tan(kPi / 4), 1.0f);
    EXPECT_FLOAT_EQ(sgl_glsl_asin(1.0f), kPi / 2);
    EXPECT_FLOAT_EQ(sgl_glsl_acos(-1.0f), kPi);
    EXPECT_TRUE(std::isnan(sgl_glsl_asin(1.5f)));
    EXPECT_TRUE(std::isnan(sgl_glsl_acos(-1.5f)));
    EXPECT_FLOAT_EQ(sgl_glsl_atan(1.0f), kPi / 4);
    // atan(y, x): the quadrant from the signs (§8.1).
    EXPECT_FLOAT_EQ(sgl_glsl_atan2(1.0f, 1.0f), kPi / 4);
    EXPECT_FLOAT_EQ(sgl_glsl_atan2(1.0f, -1.0f), 3 * kPi / 4);
    EXPECT_FLOAT_EQ(sgl_glsl_atan2(-1.0f, -1.0f), -3 * kPi / 4);
    EXPECT_FLOAT_EQ(sgl_glsl_atan2(-1.0f, 1.0f), -kPi / 4);
    EXPECT_FLOAT_EQ(sgl_glsl_atan2(1.0f, 0.0f), kPi / 2);
    EXPECT_EQ(sgl_glsl_atan2(0.0f, 0.0f), 0.0f); // undefined: 0
}

TEST(GlslBuiltinMath, Exponential)
{
    EXPECT_EQ(sgl_glsl_pow(2.0f, 10.0f), 1024.0f);
    EXPECT_FLOAT_EQ(sgl_glsl_pow(4.0f, 0.5f), 2.0f);
    EXPECT_TRUE(std::isnan(sgl_glsl_pow(-2.0f, 2.0f))); // undefined: NaN, even for integral y
    EXPECT_EQ(sgl_glsl_pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(sgl_glsl_pow(0.0f, 2.0f), 0.0f);
    EXPECT_EQ(sgl_glsl_pow(0.0f, -1.0f), INFINITY);
    EXPECT_EQ(sgl_glsl_pow(2.0f, -149.0f), 0.0f); // a denormal result is flushed to 0
    EXPECT_EQ(sgl_glsl_pow(2.0f, -126.0f), FLT_MIN); // the smallest normal stays
    EXPECT_FLOAT_EQ(sgl_glsl_exp(1.0f), 2.7182818f);
    EXPECT_FLOAT_EQ(sgl_glsl_ln(2.7182818f), 1.0f);
    EXPECT_EQ(sgl_glsl_ln(0.0f), -INFINITY);
    EXPECT_TRUE(std::isnan(sgl_glsl_ln(-1.0f)));
    EXPECT_EQ(sgl_glsl_exp2(3.0f), 8.0f);
    EXPECT_EQ(sgl_glsl_log2(8.0f), 3.0f);
    EXPECT_EQ(sgl_glsl_log2(0.0f), -INFINITY);
    EXPECT_TRUE(std::isnan(sgl_glsl_log2(-1.0f)));
    EXPECT_EQ(sgl_glsl_sqrt(9.0f), 3.0f);
    EXPECT_TRUE(std::isnan(sgl_glsl_sqrt(-1.0f)));
    EXPECT_EQ(sgl_glsl_inversesqrt(4.0f), 0.5f);
    EXPECT_EQ(sgl_glsl_inversesqrt(0.0f), INFINITY);
    EXPECT_TRUE(std::isnan(sgl_glsl_inversesqrt(-4.0f)));
}

TEST(GlslBuiltinMath, Common)
{
    EXPECT_EQ(sgl_glsl_abs(-2.5f), 2.5f);
    EXPECT_EQ(sgl_glsl_sign(-3.0f), -1.0f);
    EXPECT_EQ(sgl_glsl_sign(3.0f), 1.0f);
    EXPECT_TRUE(same_bits(sgl_glsl_sign(-0.0f), 0.0f));
    EXPECT_EQ(sgl_glsl_sign(NAN), 0.0f);
    EXPECT_EQ(sgl_glsl_floor(-1.5f), -2.0f);
    EXPECT_EQ(sgl_glsl_ceil(-1.5f), -1.0f);
    EXPECT_EQ(sgl_glsl_fract(-1.25f), 0.75f);
    EXPECT_EQ(sgl_glsl_fract(2.5f), 0.5f);
    // mod(x, y) = x - y * floor(x / y): the sign of y, unlike C's fmod.
    EXPECT_EQ(sgl_glsl_mod(-1.0f, 3.0f), 2.0f);
    EXPECT_EQ(sgl_glsl_mod(5.5f, 2.0f), 1.5f);
    EXPECT_EQ(sgl_glsl_mod(1.0f, -3.0f), -2.0f);
    EXPECT_TRUE(std::isnan(sgl_glsl_mod(1.0f, 0.0f)));
    EXPECT_EQ(sgl_glsl_min(1.0f, 2.0f), 1.0f);
    EXPECT_EQ(sgl_glsl_max(1.0f, 2.0f), 2.0f);
    EXPECT_EQ(sgl_glsl_min(1.0f, NAN), 1.0f); // one NaN: the other operand
    EXPECT_EQ(sgl_glsl_max(1.0f, NAN), 1.0f);
    EXPECT_EQ(sgl_glsl_min(NAN, 1.0f), 1.0f);
    EXPECT_EQ(sgl_glsl_max(NAN, -1.0f), -1.0f);
    EXPECT_TRUE(std::isnan(sgl_glsl_max(NAN, NAN)));
    EXPECT_EQ(sgl_glsl_clamp(5.0f, 0.0f, 1.0f), 1.0f);
    EXPECT_EQ(sgl_glsl_clamp(-5.0f, 0.0f, 1.0f), 0.0f);
    EXPECT_EQ(sgl_glsl_clamp(0.5f, 2.0f, 1.0f), 1.0f); // min > max: min(max(x, lo), hi)
    EXPECT_EQ(sgl_glsl_mix(2.0f, 4.0f, 0.25f), 2.5f);
    EXPECT_EQ(sgl_glsl_mix(2.0f, 4.0f, 1.0f), 4.0f);
    EXPECT_EQ(sgl_glsl_step(1.0f, 0.5f), 0.0f);
    EXPECT_EQ(sgl_glsl_step(1.0f, 1.0f), 1.0f); // x < edge is 0, so x == edge is 1
    EXPECT_EQ(sgl_glsl_smoothstep(0.0f, 1.0f, 0.5f), 0.5f);
    EXPECT_EQ(sgl_glsl_smoothstep(0.0f, 1.0f, -1.0f), 0.0f); // t clamped
    EXPECT_EQ(sgl_glsl_smoothstep(0.0f, 1.0f, 2.0f), 1.0f);
    EXPECT_EQ(sgl_glsl_smoothstep(0.0f, 2.0f, 0.5f), 0.25f * 0.25f * 2.5f);
    EXPECT_EQ(sgl_glsl_smoothstep(1.0f, 0.0f, 0.0f), 1.0f); // edge0 > edge1: the formula's value
}

// floor and ceil are written to vectorize (builtin_math.h); they must be
// floorf and ceilf exactly, sign of zero included: every 251st bit pattern.
TEST(GlslBuiltinMath, FloorAndCeilAreExact)
{
    uint64_t checked = 0;
    for (uint64_t u = 0; u <= 0xffffffffull; u += 251) {
        uint32_t w = (uint32_t)u;
        float x;
        std::memcpy(&x, &w, 4);
        float f = sgl_glsl_floor(x), c = sgl_glsl_ceil(x), ff = std::floor(x), cc = std::ceil(x);
        if (std::isnan(x)) {
            ASSERT_TRUE(std::isnan(f) && std::isnan(c)) << std::hex << w;
            continue;
        }
        ASSERT_TRUE(same_bits(f, ff)) << std::hex << w << " floor " << f << " vs " << ff;
        ASSERT_TRUE(same_bits(c, cc)) << std::hex << w << " ceil " << c << " vs " << cc;
        checked++;
    }
    EXPECT_GT(checked, 16000000u);
    const float edge[] = {-0.0f, 0.0f, -0.5f, 0.5f, -1.0f, 8388607.5f, -8388607.5f, 8388608.0f, 4194303.75f};
    for (float x : edge) {
        EXPECT_TRUE(same_bits(sgl_glsl_floor(x), std::floor(x))) << x;
        EXPECT_TRUE(same_bits(sgl_glsl_ceil(x), std::ceil(x))) << x;
    }
}

TEST(GlslBuiltinMath, Geometric)
{
    const float a[4] = {1, 2, 3, 4}, b[4] = {5, 6, 7, 8};
    EXPECT_EQ(sgl_glsl_dot(a, b, 1), 5.0f);
    EXPECT_EQ(sgl_glsl_dot(a, b, 3), 38.0f);
    EXPECT_EQ(sgl_glsl_dot(a, b, 4), 70.0f);
    // left to right: ((1e8*1 + 1*1) - 1e8*1) is 0 in float; another order is 1
    const float c[3] = {1e8f, 1, -1e8f}, one[3] = {1, 1, 1};
    EXPECT_EQ(sgl_glsl_dot(c, one, 3), 0.0f);
    const float v34[2] = {3, 4};
    EXPECT_EQ(sgl_glsl_length(v34, 2), 5.0f);
    const float p0[3] = {1, 1, 1}, p1[3] = {1, 4, 5};
    EXPECT_EQ(sgl_glsl_distance(p0, p1, 3), 5.0f);
    float out[4];
    const float x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
    sgl_glsl_cross(x, y, out);
    EXPECT_EQ(out[0], 0.0f);
    EXPECT_EQ(out[1], 0.0f);
    EXPECT_EQ(out[2], 1.0f);
    sgl_glsl_cross(y, x, out);
    EXPECT_EQ(out[2], -1.0f);
    sgl_glsl_normalize(v34, 2, out);
    EXPECT_EQ(out[0], 0.6f);
    EXPECT_EQ(out[1], 0.8f);
    const float zero[2] = {0, 0};
    sgl_glsl_normalize(zero, 2, out);
    EXPECT_TRUE(std::isnan(out[0])); // 0 / 0
    const float N[3] = {0, 0, 1}, I[3] = {0, 0, -1}, Ipos[3] = {0, 0, 1};
    sgl_glsl_faceforward(N, I, N, 3, out); // dot(Nref, I) < 0: N
    EXPECT_EQ(out[2], 1.0f);
    sgl_glsl_faceforward(N, Ipos, N, 3, out); // otherwise -N
    EXPECT_EQ(out[2], -1.0f);
    const float I45[3] = {1, 0, -1};
    sgl_glsl_reflect(I45, N, 3, out);
    EXPECT_EQ(out[0], 1.0f);
    EXPECT_EQ(out[2], 1.0f);
    // refract: eta 1 passes straight through; a grazing ray with eta > 1 is
    // totally reflected, which §8.4 returns as 0.
    sgl_glsl_refract(I45, N, 1.0f, 3, out);
    EXPECT_FLOAT_EQ(out[0], 1.0f);
    EXPECT_FLOAT_EQ(out[2], -1.0f);
    const float graze[3] = {0.99f, 0, -0.141067f};
    sgl_glsl_refract(graze, N, 1.5f, 3, out);
    EXPECT_EQ(out[0], 0.0f);
    EXPECT_EQ(out[2], 0.0f);
    // Snell: sin(out) = eta * sin(in)
    const float in30[3] = {0.5f, 0, -0.8660254f};
    sgl_glsl_refract(in30, N, 0.5f, 3, out);
    EXPECT_FLOAT_EQ(out[0], 0.25f);
    EXPECT_FLOAT_EQ(out[0] * out[0] + out[2] * out[2], 1.0f);
    EXPECT_LT(out[2], 0.0f);
}

TEST(GlslBuiltinMath, Matrix)
{
    // a 2-column, 3-row matrix (mat2x3), column-major
    const float m[6] = {1, 2, 3, 4, 5, 6}, k[6] = {2, 2, 2, 3, 3, 3};
    float out[6];
    sgl_glsl_matrix_comp_mult(m, k, 2, 3, out);
    EXPECT_EQ(out[2], 6.0f);
    EXPECT_EQ(out[5], 18.0f);
    sgl_glsl_transpose(m, 2, 3, out); // mat3x2: column r holds m's row r
    const float t[6] = {1, 4, 2, 5, 3, 6};
    for (int i = 0; i < 6; i++) EXPECT_EQ(out[i], t[i]) << i;
    // outerProduct(vec3 c, vec2 r) is mat2x3 with column j = c * r[j]
    const float cv[3] = {1, 2, 3}, rv[2] = {10, 100};
    sgl_glsl_outer_product(cv, 3, rv, 2, out);
    const float op[6] = {10, 20, 30, 100, 200, 300};
    for (int i = 0; i < 6; i++) EXPECT_EQ(out[i], op[i]) << i;
}

TEST(GlslBuiltinMath, RelationalAndNoise)
{
    const bool v[3] = {false, true, false}, t[2] = {true, true};
    EXPECT_TRUE(sgl_glsl_any(v, 3));
    EXPECT_FALSE(sgl_glsl_all(v, 3));
    EXPECT_TRUE(sgl_glsl_all(t, 2));
    EXPECT_FALSE(sgl_glsl_any(v, 1));
    const float p[4] = {0.3f, 1.7f, -2.0f, 9.0f};
    EXPECT_EQ(sgl_glsl_noise1(p, 4), 0.0f); // as Mesa: 0
    float out[4] = {1, 1, 1, 1};
    sgl_glsl_noise_n(p, 2, 4, out);
    for (float f : out) EXPECT_EQ(f, 0.0f);
}

TEST(GlslBuiltinMath, IntegerDivisionAndConversion)
{
    EXPECT_EQ(sgl_glsl_idiv(7, 2), 3);
    EXPECT_EQ(sgl_glsl_idiv(-7, 2), -3); // toward zero
    EXPECT_EQ(sgl_glsl_idiv(7, 0), 0);
    EXPECT_EQ(sgl_glsl_idiv(INT_MIN, -1), INT_MIN);
    EXPECT_EQ(sgl_glsl_f2i(-2.9f), -2);
    EXPECT_EQ(sgl_glsl_f2i(2.9f), 2);
    EXPECT_EQ(sgl_glsl_f2i(-2147483648.0f), INT_MIN);
    EXPECT_EQ(sgl_glsl_f2i(2147483520.0f), 2147483520);
    EXPECT_EQ(sgl_glsl_f2i(2147483648.0f), INT_MIN);
    EXPECT_EQ(sgl_glsl_f2i(NAN), INT_MIN);
    EXPECT_EQ(sgl_glsl_f2i(-1e20f), INT_MIN);
}

} // namespace
