// Lowering (glsl/lower*.c): GLSL sources compiled by the front end, lowered
// through lower_harness.h's test linker and run over 64 lanes (and one lane
// with sgl_ir_run_single), each result checked against a value computed by
// hand from the source.
#include "lower_harness.h"

#include <cmath>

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

} // namespace
