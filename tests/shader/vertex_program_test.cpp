// Vertex programs in the pipeline (GL 2.1 spec 2.15, geom/vertex_program.c)
// with hand-built IR (glsl/ir.h's builder) put into a hand-made linked
// program as ctx->program.executable: the IR runs over the vertices of
// immediate mode and of draws, its outputs are the vertices' position,
// colours, texture coordinates, point size and clip vertex, user varyings
// are clipped with the vertex, VERTEX_PROGRAM_TWO_SIDE and _POINT_SIZE
// apply, and glRasterPos and feedback take the program's outputs.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

// geom/geom.h's inline code is C11 (_Static_assert is static_assert in C++)
#define _Static_assert static_assert
extern "C" {
#include "geom/clip.h"
#include "geom/geom.h"
#include "geom/shader_state.h"
#include "geom/vertex_program.h"
#include "texture/texture_state.h"
#include "glsl/ir.h"
#include "glsl/program.h"
#include "state/context.h"
}

#include "offscreen.h"
#include "vertex_scene.h"

namespace {

constexpr int W = 64, H = 64;

// A linked program of one vertex stage whose uniform block starts with
// gl_ModelViewProjectionMatrix (words 0..15), written by the pipeline
// from the fixed-function state (geom/shader_state.c).
struct HandProgram {
    sgl_glsl_program p{};
    std::vector<uint32_t> block = std::vector<uint32_t>(64, 0);
    // + gl_FrontMaterial at words 16..32
    sgl_glsl_state_uniform state[2] = {{"gl_ModelViewProjectionMatrix", nullptr, 0, 16},
                                       {"gl_FrontMaterial", nullptr, 16, 17}};
    explicit HandProgram(sgl_ir_program *vs, int varyings = 0)
    {
        p.refcount = 1;
        p.ir[SGL_GLSL_STAGE_VERTEX] = vs;
        p.block = block.data();
        p.block_words = (uint32_t)block.size();
        p.state = state;
        p.state_count = 2;
        p.user_varying_floats = varyings;
    }
    ~HandProgram()
    {
        sgl_ir_program_free(p.ir[SGL_GLSL_STAGE_VERTEX]);
    }
};

// gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex, in the order
// fixed function transforms (sgl_mat4_transform: row by row, x y z w).
void emit_ftransform(sgl_ir_builder *b)
{
    sgl_ir_reg v[4];
    for (uint32_t c = 0; c < 4; c++) v[c] = sgl_ir_input(b, SGL_IR_FLOAT, SGL_VS_IN_GENERIC0 + c);
    for (uint32_t r = 0; r < 4; r++) {
        sgl_ir_reg acc = sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_uniform(b, SGL_IR_FLOAT, r), v[0]);
        for (uint32_t c = 1; c < 4; c++) {
            sgl_ir_reg t = sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_uniform(b, SGL_IR_FLOAT, 4 * c + r), v[c]);
            acc = sgl_ir_op2(b, SGL_IR_FADD, acc, t);
        }
        sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_VARY_POSITION + r), acc);
    }
}

void emit_copy(sgl_ir_builder *b, uint32_t out_slot, uint32_t in_slot, int n, const int *swizzle = nullptr)
{
    for (int c = 0; c < n; c++)
        sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, out_slot + (uint32_t)c),
                   sgl_ir_input(b, SGL_IR_FLOAT, in_slot + (uint32_t)(swizzle ? swizzle[c] : c)));
}

void emit_const(sgl_ir_builder *b, uint32_t out_slot, const float *v, int n)
{
    for (int c = 0; c < n; c++) sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, out_slot + (uint32_t)c), sgl_ir_const_f(b, v[c]));
}

sgl_ir_program *finish(sgl_ir_builder *b)
{
    const char *err = nullptr;
    sgl_ir_program *p = sgl_ir_finish(b, &err);
    EXPECT_NE(p, nullptr) << (err ? err : "");
    return p;
}

// ftransform + gl_FrontColor = gl_Color (+ the back colour too).
sgl_ir_program *pass_through(const int *color_swizzle = nullptr)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_copy(b, SGL_VARY_FRONT_COLOR, SGL_VS_IN_COLOR, 4, color_swizzle);
    return finish(b);
}

struct VertexProgram : ::testing::Test {
    Offscreen canvas{W, H};
    sgl_context *ctx = sgl_current_context();

    void SetUp() override { ASSERT_TRUE(canvas.ok()); }
    void TearDown() override { use(nullptr); }
    void use(HandProgram *hp) { ctx->program.executable = hp ? &hp->p : nullptr; }
    std::vector<uint8_t> read()
    {
        std::vector<uint8_t> out(size_t(W) * H * 4);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
        return out;
    }
    void clear() { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
    // A pixel of the canvas once drawing has finished.
    const uint8_t *at(int x, int y)
    {
        glFinish();
        return canvas.at(x, y);
    }
};

TEST_F(VertexProgram, PassThroughGivesTheFixedFunctionImage)
{
    draw_scene();
    std::vector<uint8_t> fixed = read();
    int lit = 0;
    for (size_t i = 0; i < fixed.size(); i += 4) lit += fixed[i] || fixed[i + 1] || fixed[i + 2];
    ASSERT_GT(lit, W * H / 16);

    HandProgram hp(pass_through());
    clear();
    use(&hp);
    draw_scene();
    std::vector<uint8_t> shaded = read();
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(VertexProgram, OutputsReplaceFixedFunctionColouring)
{
    static const int bgra[4] = {2, 1, 0, 3};
    HandProgram hp(pass_through(bgra));
    use(&hp);
    // Lighting and texturing are fixed-function vertex work the program replaces.
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(2, 2);
    glVertex2f(30, 2);
    glVertex2f(2, 30);
    glEnd();
    const uint8_t *p = at(5, 5);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[1], 128);
    EXPECT_EQ(p[2], 255);
}

TEST_F(VertexProgram, BuiltInStateIsConstantWithinAPrimitive)
{
    // gl_FrontColor = gl_FrontMaterial.diffuse (words 16 + 8..11): a
    // uniform, constant across a glBegin/glEnd (GLSL 1.20 §4.3.5), so a
    // glMaterial between glBegin and glEnd reaches the program at the
    // next glBegin (piglit gl-2.0-shader-materials, as Mesa).
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    for (uint32_t c = 0; c < 4; c++)
        sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_VARY_FRONT_COLOR + c),
                   sgl_ir_uniform(b, SGL_IR_FLOAT, 16 + 8 + c));
    HandProgram hp(finish(b));
    use(&hp);
    const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2);
    glVertex2f(20, 2);
    glVertex2f(2, 20);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glVertex2f(40, 40);
    glVertex2f(60, 40);
    glVertex2f(40, 60);
    glEnd();
    EXPECT_EQ(at(4, 4)[0], 255);
    EXPECT_EQ(at(42, 42)[0], 255);
    EXPECT_EQ(at(42, 42)[1], 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(40, 2);
    glVertex2f(60, 2);
    glVertex2f(40, 20);
    glEnd();
    EXPECT_EQ(at(42, 4)[0], 0);
    EXPECT_EQ(at(42, 4)[1], 255);
}

TEST_F(VertexProgram, GenericAttributesFromCurrentValuesAndArrays)
{
    // gl_FrontColor = generic attribute 3
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_copy(b, SGL_VARY_FRONT_COLOR, SGL_VS_IN_GENERIC0 + 4 * 3, 4);
    HandProgram hp(finish(b));
    hp.p.generic_attribs_read = 1u << 0 | 1u << 3;
    use(&hp);
    glVertexAttrib4f(3, 0.0f, 1.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertexAttrib2f(0, 2, 2);
    glVertexAttrib2f(0, 20, 2);
    glVertexAttrib2f(0, 2, 20);
    glEnd();
    EXPECT_EQ(at(4, 4)[1], 255);
    EXPECT_EQ(at(4, 4)[0], 0);

    // From generic arrays: attribute 0 the position, 3 the colour (normalised bytes).
    const float pos[] = {40, 40, 60, 40, 40, 60};
    const GLubyte col[] = {0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255};
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, pos);
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, col);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(3);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(3);
    EXPECT_EQ(at(42, 42)[2], 255);
    EXPECT_EQ(at(42, 42)[1], 0);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Front red, back green.
sgl_ir_program *two_colours()
{
    static const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_const(b, SGL_VARY_FRONT_COLOR, red, 4);
    emit_const(b, SGL_VARY_BACK_COLOR, green, 4);
    return finish(b);
}

void back_facing_triangle()
{
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2);
    glVertex2f(2, 30);
    glVertex2f(30, 2);
    glEnd();
}

TEST_F(VertexProgram, TwoSideModeSelectsTheBackColour)
{
    HandProgram hp(two_colours());
    use(&hp);
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
    // Two-sided lighting does not select with a vertex program.
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    back_facing_triangle();
    EXPECT_EQ(at(5, 5)[0], 255);
    EXPECT_EQ(at(5, 5)[1], 0);
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
    back_facing_triangle();
    EXPECT_EQ(at(5, 5)[0], 0);
    EXPECT_EQ(at(5, 5)[1], 255);
}

TEST_F(VertexProgram, PointSizeModeTakesGlPointSize)
{
    static const float white[4] = {1, 1, 1, 1}, five = 5.0f;
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_const(b, SGL_VARY_FRONT_COLOR, white, 4);
    emit_const(b, SGL_VARY_POINT_SIZE, &five, 1);
    HandProgram hp(finish(b));
    hp.p.writes_point_size = true;
    use(&hp);
    auto count = [&] {
        int n = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) n += at(x, y)[0] != 0;
        return n;
    };
    glBegin(GL_POINTS);
    glVertex2f(10.5f, 10.5f);
    glEnd();
    EXPECT_EQ(count(), 1); // GL_POINT_SIZE 1 while the mode is disabled
    clear();
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
    GLboolean on = GL_FALSE;
    glGetBooleanv(GL_VERTEX_PROGRAM_POINT_SIZE, &on);
    EXPECT_TRUE(on);
    glBegin(GL_POINTS);
    glVertex2f(10.5f, 10.5f);
    glEnd();
    EXPECT_EQ(count(), 25);
}

TEST_F(VertexProgram, EnablesArePushedAndPopped)
{
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_VERTEX_PROGRAM_POINT_SIZE);
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_PROGRAM_POINT_SIZE));
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(VertexProgram, UserClipPlanesCompareWithGlClipVertex)
{
    // gl_ClipVertex = (gl_Color.r - 0.5, 0, 0, 1): the plane x >= 0 keeps
    // the vertices whose red is above one half, whatever their position.
    static const float white[4] = {1, 1, 1, 1};
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_const(b, SGL_VARY_FRONT_COLOR, white, 4);
    sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_VARY_CLIP_VERTEX),
               sgl_ir_op2(b, SGL_IR_FSUB, sgl_ir_input(b, SGL_IR_FLOAT, SGL_VS_IN_COLOR), sgl_ir_const_f(b, 0.5f)));
    for (uint32_t c = 1; c < 4; c++)
        sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_VARY_CLIP_VERTEX + c), sgl_ir_const_f(b, c == 3 ? 1.0f : 0.0f));
    HandProgram hp(finish(b));
    hp.p.writes_clip_vertex = true;
    use(&hp);
    const double plane[4] = {1, 0, 0, 0};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    // left vertex red 0 (clip x -0.5), right vertices red 1 (0.5): cut in the middle
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 0); glVertex2f(0, 0);
    glColor3f(1, 0, 0); glVertex2f(40, 0);
    glColor3f(1, 0, 0); glVertex2f(40, 40);
    glEnd();
    EXPECT_EQ(at(30, 2)[0], 255);
    EXPECT_EQ(at(10, 2)[0], 0);
    glDisable(GL_CLIP_PLANE0);
}

TEST_F(VertexProgram, RasterPositionTakesTheOutputs)
{
    static const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f}, tc[4] = {1, 2, 3, 4}, fog = 7.0f;
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_const(b, SGL_VARY_FRONT_COLOR, colour, 4);
    emit_const(b, SGL_VARY_TEXCOORD0 + 4, tc, 4);
    emit_const(b, SGL_VARY_FOG, &fog, 1);
    HandProgram hp(finish(b));
    use(&hp);
    glColor3f(1, 0, 0);
    glRasterPos2f(10, 20);
    float v[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    EXPECT_FLOAT_EQ(v[0], 10.0f);
    EXPECT_FLOAT_EQ(v[1], 20.0f);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    EXPECT_FLOAT_EQ(v[0], 0.25f);
    EXPECT_FLOAT_EQ(v[2], 0.75f);
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    glActiveTexture(GL_TEXTURE0);
    EXPECT_FLOAT_EQ(v[1], 2.0f);
    EXPECT_FLOAT_EQ(v[3], 4.0f);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    EXPECT_FLOAT_EQ(v[0], 7.0f);
    GLboolean valid = GL_FALSE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    EXPECT_TRUE(valid);
    glRasterPos2f(-10, 20); // outside the view volume
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    EXPECT_FALSE(valid);
}

TEST_F(VertexProgram, FeedbackReportsTheOutputs)
{
    static const float colour[4] = {0.0f, 0.5f, 1.0f, 1.0f};
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    emit_const(b, SGL_VARY_FRONT_COLOR, colour, 4);
    HandProgram hp(finish(b));
    use(&hp);
    float buf[64];
    glFeedbackBuffer(64, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    glColor3f(1, 0, 0);
    glBegin(GL_POINTS);
    glVertex2f(5, 6);
    glEnd();
    GLint n = glRenderMode(GL_RENDER);
    ASSERT_EQ(n, 1 + 3 + 4);
    EXPECT_EQ(buf[0], float(GL_POINT_TOKEN));
    EXPECT_FLOAT_EQ(buf[1], 5.0f);
    EXPECT_FLOAT_EQ(buf[2], 6.0f);
    EXPECT_FLOAT_EQ(buf[4], 0.0f);
    EXPECT_FLOAT_EQ(buf[5], 0.5f);
    EXPECT_FLOAT_EQ(buf[6], 1.0f);
}

TEST_F(VertexProgram, ClippingInterpolatesTheUserVaryingsInUse)
{
    ctx->program.vertex_varyings = 3;
    sgl_vertex a{}, b{};
    a.clip[3] = b.clip[3] = 1.0f;
    a.clip[2] = -2.0f; // outside the near plane z >= -w
    b.clip[2] = 0.0f;
    for (int i = 0; i < 64; i++) {
        a.vary[i] = 10.0f + float(i);
        b.vary[i] = 20.0f + float(i);
    }
    ASSERT_TRUE(sgl_clip_line(ctx, 1u << 4, &a, &b));
    // the plane cuts a-b halfway
    EXPECT_FLOAT_EQ(a.clip[2], -1.0f);
    EXPECT_FLOAT_EQ(a.vary[0], 15.0f);
    EXPECT_FLOAT_EQ(a.vary[2], 17.0f);
    EXPECT_FLOAT_EQ(b.vary[1], 21.0f);
    ctx->program.vertex_varyings = 0;
}

TEST_F(VertexProgram, UserVaryingsReachTheVertices)
{
    // vary[0..1] = gl_Color.rg * 2 (no fragment stage reads them here:
    // the vertex the program makes, as glRasterPos gets it)
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    emit_ftransform(b);
    for (uint32_t c = 0; c < 2; c++)
        sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_VARY_USER0 + c),
                   sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_input(b, SGL_IR_FLOAT, SGL_VS_IN_COLOR + c),
                              sgl_ir_const_f(b, 2.0f)));
    HandProgram hp(finish(b), 2);
    use(&hp);
    glColor3f(0.25f, 0.5f, 0);
    sgl_update_derived(ctx);
    const float obj[4] = {1, 2, 0, 1};
    sgl_vertex v{};
    ASSERT_TRUE(sgl_vertex_program_run_one(ctx, obj, &v));
    EXPECT_FLOAT_EQ(v.vary[0], 0.5f);
    EXPECT_FLOAT_EQ(v.vary[1], 1.0f);
    EXPECT_FLOAT_EQ(v.clip[0], 2.0f / W - 1.0f);
}

TEST_F(VertexProgram, FragmentProgramAloneGetsTheTexCoordsItReads)
{
    // A fragment stage reading gl_TexCoord[2].s, no vertex stage: fixed
    // function computes unit 2's coordinates (texture matrix included)
    // though no target of unit 2 is enabled.
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, SGL_FS_OUT_COLOR),
               sgl_ir_input(b, SGL_IR_FLOAT, SGL_FS_IN_TEXCOORD0 + 4 * 2));
    HandProgram hp(nullptr);
    hp.p.ir[SGL_GLSL_STAGE_FRAGMENT] = finish(b);
    use(&hp);
    glActiveTexture(GL_TEXTURE2);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(2, 2, 2);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    glMultiTexCoord4f(GL_TEXTURE2, 0.25f, 0.5f, 0, 1);
    sgl_geom_begin(ctx, GL_POINTS);
    EXPECT_FALSE(ctx->program.vertex_running);
    EXPECT_EQ(ctx->program.fragment_tex_units, 1u << 2);
    const float obj[4] = {1, 1, 0, 1};
    sgl_vertex v{};
    sgl_geom_process_vertex(ctx, obj, &v);
    sgl_geom_end(ctx);
    EXPECT_FLOAT_EQ(v.tex[2][0], 0.5f);
    EXPECT_FLOAT_EQ(v.tex[2][1], 1.0f);
    sgl_ir_program_free(hp.p.ir[SGL_GLSL_STAGE_FRAGMENT]);
    hp.p.ir[SGL_GLSL_STAGE_FRAGMENT] = nullptr;
}

// ---- the built-in state uniforms (geom/shader_state.c) ----

struct StateUniforms : VertexProgram {
    std::vector<sgl_glsl_state_uniform> st;
    std::vector<uint32_t> block = std::vector<uint32_t>(2048, 0);
    sgl_glsl_program p{};
    // Lays the named uniforms out one after another.
    void declare(std::initializer_list<std::pair<const char *, uint32_t>> names)
    {
        uint32_t off = 0;
        for (auto &n : names) {
            st.push_back({n.first, nullptr, off, n.second});
            off += n.second;
        }
        p.block = block.data();
        p.block_words = (uint32_t)block.size();
        p.state = st.data();
        p.state_count = (int)st.size();
    }
    const float *value(const char *name)
    {
        for (auto &s : st)
            if (std::strcmp(s.name, name) == 0) return reinterpret_cast<const float *>(&block[s.offset]);
        return nullptr;
    }
};

TEST_F(StateUniforms, MatricesAndTheirForms)
{
    declare({{"gl_ModelViewMatrix", 16}, {"gl_ModelViewMatrixInverse", 16}, {"gl_ModelViewMatrixTranspose", 16},
             {"gl_NormalMatrix", 9}, {"gl_NormalScale", 1}, {"gl_ModelViewProjectionMatrix", 16},
             {"gl_TextureMatrixInverseTranspose", 64}, {"gl_ProjectionMatrix", 16}});
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 8, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 4, 0.5f);
    glActiveTexture(GL_TEXTURE1);
    glMatrixMode(GL_TEXTURE);
    glScalef(4, 4, 4);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_MODELVIEW);
    uint64_t gen = p.block_generation;
    sgl_shader_state_write(ctx, &p);
    EXPECT_NE(p.block_generation, gen);
    const float *mv = value("gl_ModelViewMatrix");
    EXPECT_FLOAT_EQ(mv[0], 2.0f);
    EXPECT_FLOAT_EQ(mv[5], 4.0f);
    EXPECT_FLOAT_EQ(mv[12], 1.0f); // column 3: the translation
    EXPECT_FLOAT_EQ(mv[14], 3.0f);
    const float *inv = value("gl_ModelViewMatrixInverse");
    EXPECT_FLOAT_EQ(inv[0], 0.5f);
    EXPECT_FLOAT_EQ(inv[10], 2.0f);
    EXPECT_FLOAT_EQ(inv[12], -0.5f);
    const float *tr = value("gl_ModelViewMatrixTranspose");
    EXPECT_FLOAT_EQ(tr[3], 1.0f); // row 3 of the transpose = column 3
    EXPECT_FLOAT_EQ(tr[12], 0.0f);
    const float *nm = value("gl_NormalMatrix"); // inverse transpose of the upper 3x3: diag(1/2, 1/4, 2)
    EXPECT_FLOAT_EQ(nm[0], 0.5f);
    EXPECT_FLOAT_EQ(nm[4], 0.25f);
    EXPECT_FLOAT_EQ(nm[8], 2.0f);
    EXPECT_FLOAT_EQ(nm[1], 0.0f);
    EXPECT_FLOAT_EQ(value("gl_NormalScale")[0], 0.5f); // 1 / |(0, 0, 2)|
    const float *mvp = value("gl_ModelViewProjectionMatrix");
    EXPECT_FLOAT_EQ(mvp[0], 2.0f * 2.0f / 8.0f);
    EXPECT_FLOAT_EQ(mvp[12], 2.0f / 8.0f * 1.0f - 1.0f);
    const float *tit = value("gl_TextureMatrixInverseTranspose");
    EXPECT_FLOAT_EQ(tit[0], 1.0f);       // unit 0: identity
    EXPECT_FLOAT_EQ(tit[16 + 0], 0.25f); // unit 1: scale 4
    EXPECT_FLOAT_EQ(value("gl_ProjectionMatrix")[0], 0.25f);
    // unchanged state: the same words, the same generation
    gen = p.block_generation;
    sgl_shader_state_write(ctx, &p);
    EXPECT_EQ(p.block_generation, gen);
}

TEST_F(StateUniforms, LightsMaterialsAndProducts)
{
    declare({{"gl_LightSource", 8 * 29}, {"gl_FrontMaterial", 17}, {"gl_FrontLightProduct", 8 * 12},
             {"gl_FrontLightModelProduct", 4}, {"gl_LightModel", 4}});
    glLoadIdentity();
    const float pos[4] = {0, 1, 0, 0}, diffuse[4] = {0.5f, 0.25f, 1, 1};
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 3.0f);
    const float mat_diffuse[4] = {0.5f, 0.5f, 0.5f, 0.75f}, emission[4] = {0.1f, 0.2f, 0.3f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    const float model_ambient[4] = {0.5f, 0.5f, 0.5f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    sgl_shader_state_write(ctx, &p);
    const float *l1 = value("gl_LightSource") + 29;
    EXPECT_FLOAT_EQ(l1[4 + 0], 0.5f); // diffuse
    EXPECT_FLOAT_EQ(l1[12 + 1], 1.0f); // position y
    const float h = 1.0f / std::sqrt(2.0f);
    EXPECT_FLOAT_EQ(l1[16 + 1], h); // halfVector = normalize((0,1,0) + (0,0,1))
    EXPECT_FLOAT_EQ(l1[16 + 2], h);
    EXPECT_FLOAT_EQ(l1[16 + 3], 1.0f);
    EXPECT_FLOAT_EQ(l1[20 + 2], -1.0f); // spotDirection (0, 0, -1)
    EXPECT_FLOAT_EQ(l1[24], 60.0f);     // spotCutoff
    EXPECT_NEAR(l1[25], 0.5f, 1e-6f);   // spotCosCutoff
    EXPECT_FLOAT_EQ(l1[28], 3.0f);      // quadratic
    EXPECT_FLOAT_EQ(value("gl_LightSource")[25], -1.0f); // light 0: cutoff 180
    const float *m = value("gl_FrontMaterial");
    EXPECT_FLOAT_EQ(m[0 + 2], 0.3f);  // emission
    EXPECT_FLOAT_EQ(m[4 + 0], 0.2f);  // ambient default
    EXPECT_FLOAT_EQ(m[8 + 3], 0.75f); // diffuse alpha
    EXPECT_FLOAT_EQ(m[16], 12.0f);
    const float *prod = value("gl_FrontLightProduct") + 12;
    EXPECT_FLOAT_EQ(prod[4 + 0], 0.25f); // diffuse 0.5 * 0.5
    EXPECT_FLOAT_EQ(prod[4 + 2], 0.5f);
    const float *scene = value("gl_FrontLightModelProduct");
    EXPECT_FLOAT_EQ(scene[0], 0.1f + 0.2f * 0.5f);
    EXPECT_FLOAT_EQ(scene[3], 0.75f);
    EXPECT_FLOAT_EQ(value("gl_LightModel")[1], 0.5f);
}

TEST_F(StateUniforms, FogDepthRangePointClipPlanesAndTexturing)
{
    declare({{"gl_Fog", 8}, {"gl_DepthRange", 3}, {"gl_Point", 7}, {"gl_ClipPlane", 24},
             {"gl_TextureEnvColor", 16}, {"gl_EyePlaneS", 16}, {"gl_ObjectPlaneT", 16}});
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 6.0f);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glDepthRange(0.25, 0.75);
    glPointSize(3.0f);
    const float atten[3] = {1, 2, 3};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glLoadIdentity();
    glTranslatef(0, 0, -2);
    const double plane[4] = {0, 0, 1, 0}; // z >= 0 in object space = z >= -2 in eye space
    glClipPlane(GL_CLIP_PLANE2, plane);
    glLoadIdentity();
    const float env[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glActiveTexture(GL_TEXTURE3);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    const float eplane[4] = {1, 2, 3, 4}, oplane[4] = {5, 6, 7, 8};
    glTexGenfv(GL_S, GL_EYE_PLANE, eplane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, oplane);
    glActiveTexture(GL_TEXTURE0);
    sgl_shader_state_write(ctx, &p);
    const float *f = value("gl_Fog");
    EXPECT_FLOAT_EQ(f[4], 0.5f);
    EXPECT_FLOAT_EQ(f[5], 2.0f);
    EXPECT_FLOAT_EQ(f[6], 6.0f);
    EXPECT_FLOAT_EQ(f[7], 0.25f); // 1 / (end - start)
    const float *d = value("gl_DepthRange");
    EXPECT_FLOAT_EQ(d[0], 0.25f);
    EXPECT_FLOAT_EQ(d[1], 0.75f);
    EXPECT_FLOAT_EQ(d[2], 0.5f);
    const float *pt = value("gl_Point");
    EXPECT_FLOAT_EQ(pt[0], 3.0f);
    EXPECT_FLOAT_EQ(pt[5], 2.0f);
    EXPECT_FLOAT_EQ(pt[6], 3.0f);
    const float *cp = value("gl_ClipPlane") + 8;
    EXPECT_FLOAT_EQ(cp[2], 1.0f);
    EXPECT_FLOAT_EQ(cp[3], 2.0f);
    EXPECT_FLOAT_EQ(value("gl_TextureEnvColor")[12 + 3], 0.4f);
    EXPECT_FLOAT_EQ(value("gl_EyePlaneS")[12 + 1], 2.0f); // identity model-view when given
    EXPECT_FLOAT_EQ(value("gl_ObjectPlaneT")[12 + 2], 7.0f);
}

TEST_F(StateUniforms, ShorterDeclarationsTakeTheLeadingElements)
{
    // an array uniform the linker sized smaller than the state (words 32
    // of gl_TextureMatrix: units 0 and 1), and an unknown name ignored
    declare({{"gl_TextureMatrix", 32}, {"gl_NotAState", 4}, {"gl_DepthRange", 3}});
    block.assign(block.size(), 0xdeadbeefu);
    sgl_shader_state_write(ctx, &p);
    EXPECT_FLOAT_EQ(value("gl_TextureMatrix")[16], 1.0f);
    EXPECT_EQ(block[32], 0xdeadbeefu);
    EXPECT_FLOAT_EQ(value("gl_DepthRange")[1], 1.0f);
}

} // namespace
