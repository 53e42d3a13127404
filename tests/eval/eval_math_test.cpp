// Bezier evaluation (GL 2.1 spec 5.1, equations 5.1-5.3) against the
// Bernstein sums written out in double precision.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

extern "C" {
#include "geom/eval.h"
}

namespace {

double binom(int n, int i)
{
    double r = 1;
    for (int k = 1; k <= i; k++) r = r * (n - i + k) / k;
    return r;
}
// B_i^n(t) = C(n,i) t^i (1-t)^(n-i)
double bern(int n, int i, double t) { return binom(n, i) * std::pow(t, i) * std::pow(1 - t, n - i); }

TEST(EvalMath, CurveIsTheBernsteinSum)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> d(-1, 1);
    for (int order = 1; order <= SGL_MAX_EVAL_ORDER; order++)
        for (int k = 1; k <= 4; k++) {
            std::vector<float> cp(order * 5);
            for (float &x : cp) x = d(rng);
            for (float t : {0.0f, 0.1f, 0.37f, 0.5f, 0.81f, 1.0f, -0.2f, 1.3f}) {
                float out[4], der[4];
                sgl_eval_bezier(cp.data(), order, k, 5, t, out, der);
                int n = order - 1;
                for (int c = 0; c < k; c++) {
                    double p = 0, dp = 0;
                    for (int i = 0; i <= n; i++) p += bern(n, i, t) * cp[i * 5 + c];
                    // p'(t) = n sum_i (P_{i+1} - P_i) B_i^{n-1}(t)
                    for (int i = 0; i < n; i++) dp += n * (cp[(i + 1) * 5 + c] - cp[i * 5 + c]) * bern(n - 1, i, t);
                    double tol = (t < 0 || t > 1) ? 1e-3 * std::pow(2.0, n * 0.5) : 2e-5;
                    EXPECT_NEAR(out[c], p, tol) << "order " << order << " t " << t;
                    EXPECT_NEAR(der[c], dp, tol * (n + 1) * 4) << "order " << order << " t " << t;
                }
            }
        }
}

TEST(EvalMath, CurveInterpolatesItsEndPointsExactly)
{
    float cp[4 * 3] = {0.3f, -2, 7, 1.5f, 4, 0.25f, -3, 8, 1, 9.5f, -0.125f, 6};
    float out[3];
    sgl_eval_bezier(cp, 4, 3, 3, 0.0f, out, nullptr);
    EXPECT_EQ(out[0], 0.3f);
    EXPECT_EQ(out[1], -2.0f);
    EXPECT_EQ(out[2], 7.0f);
    sgl_eval_bezier(cp, 4, 3, 3, 1.0f, out, nullptr);
    EXPECT_EQ(out[0], 9.5f);
    EXPECT_EQ(out[1], -0.125f);
    EXPECT_EQ(out[2], 6.0f);
}

TEST(EvalMath, QuadraticByHand)
{
    // P0 = 0, P1 = 2, P2 = 1: p(t) = 2*2t(1-t) + t^2 = 4t - 3t^2, p' = 4 - 6t.
    float cp[3] = {0, 2, 1}, out, der;
    sgl_eval_bezier(cp, 3, 1, 1, 0.5f, &out, &der);
    EXPECT_FLOAT_EQ(out, 1.25f);
    EXPECT_FLOAT_EQ(der, 1.0f);
    sgl_eval_bezier(cp, 3, 1, 1, 0.25f, &out, &der);
    EXPECT_FLOAT_EQ(out, 0.8125f);
    EXPECT_FLOAT_EQ(der, 2.5f);
}

TEST(EvalMath, OrderOneIsConstant)
{
    float cp[4] = {0.5f, 0.25f, -1, 2}, out[4], der[4];
    sgl_eval_bezier(cp, 1, 4, 4, 0.7f, out, der);
    for (int c = 0; c < 4; c++) {
        EXPECT_EQ(out[c], cp[c]);
        EXPECT_EQ(der[c], 0.0f);
    }
}

TEST(EvalMath, SurfaceIsTheTensorProductSum)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> d(-1, 1);
    for (int uo = 1; uo <= 6; uo++)
        for (int vo = 1; vo <= 6; vo++) {
            const int k = 3;
            std::vector<float> cp(uo * vo * k);
            for (float &x : cp) x = d(rng);
            for (float s : {0.0f, 0.3f, 0.77f, 1.0f})
                for (float t : {0.0f, 0.45f, 0.9f, 1.0f}) {
                    float out[4], du[4], dv[4];
                    sgl_eval_bezier_surface(cp.data(), uo, vo, k, s, t, out, du, dv);
                    int n = uo - 1, m = vo - 1;
                    for (int c = 0; c < k; c++) {
                        double p = 0, pu = 0, pv = 0;
                        for (int i = 0; i <= n; i++)
                            for (int j = 0; j <= m; j++) {
                                double r = cp[(i * vo + j) * k + c];
                                p += bern(n, i, s) * bern(m, j, t) * r;
                                if (i < n) pu += n * (cp[((i + 1) * vo + j) * k + c] - r) * bern(n - 1, i, s) * bern(m, j, t);
                                if (j < m) pv += m * (cp[(i * vo + j + 1) * k + c] - r) * bern(n, i, s) * bern(m - 1, j, t);
                            }
                        EXPECT_NEAR(out[c], p, 2e-5);
                        EXPECT_NEAR(du[c], pu, 2e-4);
                        EXPECT_NEAR(dv[c], pv, 2e-4);
                    }
                }
        }
}

TEST(EvalMath, TargetsAndComponents)
{
    EXPECT_EQ(sgl_eval_map1_index(GL_MAP1_COLOR_4), 0);
    EXPECT_EQ(sgl_eval_map1_index(GL_MAP1_VERTEX_4), 8);
    EXPECT_EQ(sgl_eval_map1_index(GL_MAP2_VERTEX_3), -1);
    EXPECT_EQ(sgl_eval_map2_index(GL_MAP2_NORMAL), 2);
    EXPECT_EQ(sgl_eval_map2_index(GL_MAP1_NORMAL), -1);
    const GLenum t[] = {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
                        GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
                        GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4};
    const int k[] = {4, 1, 3, 1, 2, 3, 4, 3, 4}; // spec table 5.1
    for (int i = 0; i < 9; i++) EXPECT_EQ(sgl_eval_map_components(sgl_eval_map1_index(t[i])), k[i]);
}

} // namespace
