// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib
// (GL 2.1 spec 6.1.14). The test states, independently of the
// implementation, which attribute group every state variable belongs to
// (the "Attribute" column of tables 6.5-6.41), changes every variable after
// a push and checks that a pop restores exactly the pushed groups.
#include "api_test.h"

#include <string>

namespace {

enum FType { T_BOOL, T_INT, T_UINT, T_ENUM, T_FLOAT, T_DOUBLE, T_UBYTE, T_USHORT, T_PTR };

struct Field {
    std::string name;
    GLbitfield groups;  // the attribute groups that save this variable
    size_t offset;      // into sgl_context
    FType type;
    int count;
    bool client;        // client attribute group (glPushClientAttrib)
};

size_t type_size(FType t)
{
    switch (t) {
    case T_BOOL: return sizeof(bool);
    case T_INT: return sizeof(GLint);
    case T_UINT: return sizeof(GLuint);
    case T_ENUM: return sizeof(GLenum);
    case T_FLOAT: return sizeof(float);
    case T_DOUBLE: return sizeof(double);
    case T_UBYTE: return 1;
    case T_USHORT: return sizeof(GLushort);
    case T_PTR: return sizeof(void *);
    }
    return 0;
}

class FieldList {
public:
    explicit FieldList(sgl_context *ctx) : ctx_(ctx) {}
    void add(const std::string &name, GLbitfield groups, const void *p, FType t, int n = 1,
             bool client = false)
    {
        size_t off = (size_t)((const unsigned char *)p - (const unsigned char *)ctx_);
        fields.push_back({name, groups, off, t, n, client});
    }
    std::vector<Field> fields;

private:
    sgl_context *ctx_;
};

#define ADD(groups, field, type, n) list.add(#field, groups, &ctx->field, type, n)
#define ADDC(groups, field, type, n) list.add(#field, groups, &ctx->field, type, n, true)

std::vector<Field> all_fields(sgl_context *ctx)
{
    FieldList list(ctx);
    const GLbitfield E = GL_ENABLE_BIT;
    // Table 6.5: current values.
    ADD(GL_CURRENT_BIT, current.color, T_FLOAT, 4);
    ADD(GL_CURRENT_BIT, current.secondary, T_FLOAT, 4);
    ADD(GL_CURRENT_BIT, current.normal, T_FLOAT, 3);
    ADD(GL_CURRENT_BIT, current.tex, T_FLOAT, 4 * SGL_MAX_TEXTURE_UNITS);
    ADD(GL_CURRENT_BIT, current.fogcoord, T_FLOAT, 1);
    ADD(GL_CURRENT_BIT, current.index, T_FLOAT, 1);
    ADD(GL_CURRENT_BIT, current.edge, T_BOOL, 1);
    // Table 6.9: transformation (the matrices themselves are not attributes).
    ADD(GL_VIEWPORT_BIT, transform.viewport, T_INT, 4);
    ADD(GL_VIEWPORT_BIT, transform.depth_range, T_DOUBLE, 2);
    ADD(GL_TRANSFORM_BIT, transform.matrix_mode, T_ENUM, 1);
    ADD(GL_TRANSFORM_BIT | E, transform.normalize, T_BOOL, 1);
    ADD(GL_TRANSFORM_BIT | E, transform.rescale_normal, T_BOOL, 1);
    ADD(GL_TRANSFORM_BIT | E, transform.clip_plane_enabled, T_BOOL, SGL_MAX_CLIP_PLANES);
    ADD(GL_TRANSFORM_BIT, transform.clip_plane, T_DOUBLE, 4 * SGL_MAX_CLIP_PLANES);
    // Tables 6.10-6.12: colouring, lighting.
    ADD(GL_FOG_BIT | E, fog.enabled, T_BOOL, 1);
    ADD(GL_FOG_BIT, fog.mode, T_ENUM, 1);
    ADD(GL_FOG_BIT, fog.density, T_FLOAT, 1);
    ADD(GL_FOG_BIT, fog.start, T_FLOAT, 1);
    ADD(GL_FOG_BIT, fog.end, T_FLOAT, 1);
    ADD(GL_FOG_BIT, fog.index, T_FLOAT, 1);
    ADD(GL_FOG_BIT, fog.color, T_FLOAT, 4);
    ADD(GL_FOG_BIT, fog.coord_src, T_ENUM, 1);
    ADD(GL_LIGHTING_BIT, raster.shade_model, T_ENUM, 1);
    ADD(GL_LIGHTING_BIT | E, lighting.enabled, T_BOOL, 1);
    ADD(GL_LIGHTING_BIT | E, lighting.color_material, T_BOOL, 1);
    ADD(GL_LIGHTING_BIT, lighting.color_material_face, T_ENUM, 1);
    ADD(GL_LIGHTING_BIT, lighting.color_material_mode, T_ENUM, 1);
    ADD(GL_LIGHTING_BIT, lighting.model_ambient, T_FLOAT, 4);
    ADD(GL_LIGHTING_BIT, lighting.local_viewer, T_BOOL, 1);
    ADD(GL_LIGHTING_BIT, lighting.two_side, T_BOOL, 1);
    ADD(GL_LIGHTING_BIT, lighting.color_control, T_ENUM, 1);
    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        const std::string l = "light" + std::to_string(i) + ".";
        sgl_light *li = &ctx->lighting.light[i];
        list.add(l + "enabled", GL_LIGHTING_BIT | E, &li->enabled, T_BOOL);
        list.add(l + "ambient", GL_LIGHTING_BIT, li->ambient, T_FLOAT, 4);
        list.add(l + "diffuse", GL_LIGHTING_BIT, li->diffuse, T_FLOAT, 4);
        list.add(l + "specular", GL_LIGHTING_BIT, li->specular, T_FLOAT, 4);
        list.add(l + "position", GL_LIGHTING_BIT, li->position, T_FLOAT, 4);
        list.add(l + "spot_direction", GL_LIGHTING_BIT, li->spot_direction, T_FLOAT, 3);
        list.add(l + "spot_exponent", GL_LIGHTING_BIT, &li->spot_exponent, T_FLOAT);
        list.add(l + "spot_cutoff", GL_LIGHTING_BIT, &li->spot_cutoff, T_FLOAT);
        list.add(l + "constant_attenuation", GL_LIGHTING_BIT, &li->constant_attenuation, T_FLOAT);
        list.add(l + "linear_attenuation", GL_LIGHTING_BIT, &li->linear_attenuation, T_FLOAT);
        list.add(l + "quadratic_attenuation", GL_LIGHTING_BIT, &li->quadratic_attenuation, T_FLOAT);
    }
    for (int f = 0; f < 2; f++) {
        const std::string m = std::string(f ? "back" : "front") + "_material.";
        sgl_material *mt = &ctx->lighting.material[f];
        list.add(m + "ambient", GL_LIGHTING_BIT, mt->ambient, T_FLOAT, 4);
        list.add(m + "diffuse", GL_LIGHTING_BIT, mt->diffuse, T_FLOAT, 4);
        list.add(m + "specular", GL_LIGHTING_BIT, mt->specular, T_FLOAT, 4);
        list.add(m + "emission", GL_LIGHTING_BIT, mt->emission, T_FLOAT, 4);
        list.add(m + "shininess", GL_LIGHTING_BIT, &mt->shininess, T_FLOAT);
        list.add(m + "color_indexes", GL_LIGHTING_BIT, mt->color_indexes, T_FLOAT, 3);
    }
    // Tables 6.13-6.15: rasterization.
    ADD(GL_POINT_BIT, raster.point_size, T_FLOAT, 1);
    ADD(GL_POINT_BIT | E, raster.point_smooth, T_BOOL, 1);
    ADD(GL_LINE_BIT, raster.line_width, T_FLOAT, 1);
    ADD(GL_LINE_BIT | E, raster.line_smooth, T_BOOL, 1);
    ADD(GL_LINE_BIT | E, raster.line_stipple, T_BOOL, 1);
    ADD(GL_LINE_BIT, raster.line_stipple_factor, T_INT, 1);
    ADD(GL_LINE_BIT, raster.line_stipple_pattern, T_USHORT, 1);
    ADD(GL_POLYGON_BIT | E, raster.cull_face, T_BOOL, 1);
    ADD(GL_POLYGON_BIT, raster.cull_face_mode, T_ENUM, 1);
    ADD(GL_POLYGON_BIT, raster.front_face, T_ENUM, 1);
    ADD(GL_POLYGON_BIT, raster.polygon_mode, T_ENUM, 2);
    ADD(GL_POLYGON_BIT | E, raster.polygon_smooth, T_BOOL, 1);
    ADD(GL_POLYGON_BIT | E, raster.polygon_stipple, T_BOOL, 1);
    ADD(GL_POLYGON_BIT | E, raster.offset_fill, T_BOOL, 1);
    ADD(GL_POLYGON_BIT | E, raster.offset_line, T_BOOL, 1);
    ADD(GL_POLYGON_BIT | E, raster.offset_point, T_BOOL, 1);
    ADD(GL_POLYGON_BIT, raster.offset_factor, T_FLOAT, 1);
    ADD(GL_POLYGON_BIT, raster.offset_units, T_FLOAT, 1);
    ADD(GL_POLYGON_STIPPLE_BIT, raster.polygon_stipple_pattern, T_UBYTE, 128);
    // Table 6.19: texture units.
    ADD(GL_TEXTURE_BIT, active_texture, T_INT, 1);
    ADD(GL_TEXTURE_BIT | E, texture_enabled, T_BOOL, 3 * SGL_MAX_TEXTURE_UNITS);
    // Table 6.20: pixel operations.
    ADD(GL_SCISSOR_BIT | E, fragment.scissor_test, T_BOOL, 1);
    ADD(GL_SCISSOR_BIT, fragment.scissor, T_INT, 4);
    ADD(GL_COLOR_BUFFER_BIT | E, fragment.alpha_test, T_BOOL, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.alpha_func, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.alpha_ref, T_FLOAT, 1);
    ADD(GL_STENCIL_BUFFER_BIT | E, fragment.stencil_test, T_BOOL, 1);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_func, T_ENUM, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_ref, T_INT, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_value_mask, T_UINT, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_writemask, T_UINT, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_fail, T_ENUM, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_zfail, T_ENUM, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.stencil_zpass, T_ENUM, 2);
    ADD(GL_STENCIL_BUFFER_BIT, fragment.clear_stencil, T_INT, 1);
    ADD(GL_DEPTH_BUFFER_BIT | E, fragment.depth_test, T_BOOL, 1);
    ADD(GL_DEPTH_BUFFER_BIT, fragment.depth_func, T_ENUM, 1);
    ADD(GL_DEPTH_BUFFER_BIT, fragment.depth_mask, T_BOOL, 1);
    ADD(GL_DEPTH_BUFFER_BIT, fragment.clear_depth, T_DOUBLE, 1);
    ADD(GL_COLOR_BUFFER_BIT | E, fragment.blend, T_BOOL, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_src_rgb, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_dst_rgb, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_src_alpha, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_dst_alpha, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_eq_rgb, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_eq_alpha, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.blend_color, T_FLOAT, 4);
    ADD(GL_COLOR_BUFFER_BIT | E, fragment.dither, T_BOOL, 1);
    ADD(GL_COLOR_BUFFER_BIT | E, fragment.color_logic_op, T_BOOL, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.logic_op, T_ENUM, 1);
    // Table 6.21: framebuffer control.
    ADD(GL_COLOR_BUFFER_BIT, fragment.draw_buffer, T_ENUM, 1);
    ADD(GL_COLOR_BUFFER_BIT, fragment.color_mask, T_BOOL, 4);
    ADD(GL_COLOR_BUFFER_BIT, fragment.clear_color, T_FLOAT, 4);
    ADD(GL_ACCUM_BUFFER_BIT, fragment.clear_accum, T_FLOAT, 4);
    // Table 6.27: the read buffer is pixel-mode state.
    ADD(GL_PIXEL_MODE_BIT, fragment.read_buffer, T_ENUM, 1);
    // Table 6.29: hints.
    ADD(GL_HINT_BIT, hints.perspective_correction, T_ENUM, 1);
    ADD(GL_HINT_BIT, hints.point_smooth, T_ENUM, 1);
    ADD(GL_HINT_BIT, hints.line_smooth, T_ENUM, 1);
    ADD(GL_HINT_BIT, hints.polygon_smooth, T_ENUM, 1);
    ADD(GL_HINT_BIT, hints.fog, T_ENUM, 1);
    ADD(GL_HINT_BIT, hints.generate_mipmap, T_ENUM, 1);

    // Client state: table 6.22 pixel storage, tables 6.6-6.8 vertex arrays.
    const GLbitfield PS = GL_CLIENT_PIXEL_STORE_BIT, VA = GL_CLIENT_VERTEX_ARRAY_BIT;
    for (sgl_pixel_store *p : {&ctx->pack, &ctx->unpack}) {
        const std::string s = p == &ctx->pack ? "pack." : "unpack.";
        list.add(s + "alignment", PS, &p->alignment, T_INT, 1, true);
        list.add(s + "row_length", PS, &p->row_length, T_INT, 1, true);
        list.add(s + "skip_pixels", PS, &p->skip_pixels, T_INT, 1, true);
        list.add(s + "skip_rows", PS, &p->skip_rows, T_INT, 1, true);
        list.add(s + "image_height", PS, &p->image_height, T_INT, 1, true);
        list.add(s + "skip_images", PS, &p->skip_images, T_INT, 1, true);
        list.add(s + "swap_bytes", PS, &p->swap_bytes, T_BOOL, 1, true);
        list.add(s + "lsb_first", PS, &p->lsb_first, T_BOOL, 1, true);
    }
    sgl_array_state *a = &ctx->arrays;
    std::vector<std::pair<std::string, sgl_array *>> arrays = {
        {"vertex", &a->vertex}, {"normal", &a->normal}, {"color", &a->color},
        {"secondary", &a->secondary}, {"fogcoord", &a->fogcoord}, {"index", &a->index},
        {"edgeflag", &a->edgeflag}};
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        arrays.push_back({"texcoord" + std::to_string(u), &a->texcoord[u]});
    for (auto &arr : arrays) {
        list.add(arr.first + ".enabled", VA, &arr.second->enabled, T_BOOL, 1, true);
        list.add(arr.first + ".size", VA, &arr.second->size, T_INT, 1, true);
        list.add(arr.first + ".type", VA, &arr.second->type, T_ENUM, 1, true);
        list.add(arr.first + ".stride", VA, &arr.second->stride, T_INT, 1, true);
        list.add(arr.first + ".pointer", VA, &arr.second->pointer, T_PTR, 1, true);
    }
    ADDC(VA, arrays.client_active_texture, T_INT, 1);
    return list.fields;
}
#undef ADD
#undef ADDC

// Give every element of a field a new value of its type (always different
// from the old one). Indices stay in range: active_texture/client unit
// only ever grow by one per mutation and the tests mutate at most twice.
void mutate(sgl_context *ctx, const Field &f)
{
    unsigned char *p = (unsigned char *)ctx + f.offset;
    for (int i = 0; i < f.count; i++) {
        switch (f.type) {
        case T_BOOL: ((bool *)p)[i] = !((bool *)p)[i]; break;
        case T_INT: ((GLint *)p)[i] += 1; break;
        case T_UINT: ((GLuint *)p)[i] += 1; break;
        case T_ENUM: ((GLenum *)p)[i] += 1; break;
        case T_FLOAT: ((float *)p)[i] += 0.5f; break;
        case T_DOUBLE: ((double *)p)[i] += 0.25; break;
        case T_UBYTE: p[i] ^= 0x5a; break;
        case T_USHORT: ((GLushort *)p)[i] ^= 0x1234; break;
        case T_PTR: ((const char **)p)[i] += 8; break;
        }
    }
}

std::vector<unsigned char> bytes_of(const sgl_context *ctx, const Field &f)
{
    const unsigned char *p = (const unsigned char *)ctx + f.offset;
    return std::vector<unsigned char>(p, p + type_size(f.type) * f.count);
}

}  // namespace

class AttribTest : public ApiTest {
protected:
    // Push `mask`, change every variable, pop; check that exactly the
    // variables of the pushed groups came back.
    void round_trip(GLbitfield mask, bool client)
    {
        std::vector<Field> fields = all_fields(ctx);
        for (const Field &f : fields) mutate(ctx, f);  // away from the defaults
        std::vector<std::vector<unsigned char>> pushed, changed;
        for (const Field &f : fields) pushed.push_back(bytes_of(ctx, f));
        if (client) glPushClientAttrib(mask); else glPushAttrib(mask);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
        for (const Field &f : fields) mutate(ctx, f);
        for (const Field &f : fields) changed.push_back(bytes_of(ctx, f));
        if (client) glPopClientAttrib(); else glPopAttrib();
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
        for (size_t i = 0; i < fields.size(); i++) {
            const Field &f = fields[i];
            bool restored = f.client == client && (f.groups & mask) != 0;
            EXPECT_EQ(bytes_of(ctx, f), restored ? pushed[i] : changed[i])
                << f.name << (restored ? " should be restored" : " should keep its new value")
                << " by mask 0x" << std::hex << mask;
        }
    }
};

TEST_F(AttribTest, EachServerGroupRestoresExactlyItsOwnState)
{
    const GLbitfield groups[] = {
        GL_CURRENT_BIT, GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT, GL_POLYGON_STIPPLE_BIT,
        GL_PIXEL_MODE_BIT, GL_LIGHTING_BIT, GL_FOG_BIT, GL_DEPTH_BUFFER_BIT, GL_ACCUM_BUFFER_BIT,
        GL_STENCIL_BUFFER_BIT, GL_VIEWPORT_BIT, GL_TRANSFORM_BIT, GL_ENABLE_BIT,
        GL_COLOR_BUFFER_BIT, GL_HINT_BIT, GL_EVAL_BIT, GL_LIST_BIT, GL_TEXTURE_BIT,
        GL_SCISSOR_BIT, GL_MULTISAMPLE_BIT};
    for (GLbitfield g : groups) {
        SCOPED_TRACE(g);
        TearDown();
        SetUp();
        round_trip(g, false);
    }
}

TEST_F(AttribTest, CombinedAndAllBits)
{
    round_trip(GL_LINE_BIT | GL_FOG_BIT | GL_VIEWPORT_BIT, false);
    TearDown();
    SetUp();
    round_trip(GL_ALL_ATTRIB_BITS, false);
    TearDown();
    SetUp();
    round_trip(0, false);  // nothing pushed: nothing restored, no error
}

TEST_F(AttribTest, EachClientGroupRestoresExactlyItsOwnState)
{
    for (GLbitfield g : {(GLbitfield)GL_CLIENT_PIXEL_STORE_BIT, (GLbitfield)GL_CLIENT_VERTEX_ARRAY_BIT,
                         (GLbitfield)GL_CLIENT_ALL_ATTRIB_BITS, (GLbitfield)0}) {
        SCOPED_TRACE(g);
        TearDown();
        SetUp();
        round_trip(g, true);
    }
}

TEST_F(AttribTest, EveryEnableCapIsSavedByTheEnableGroup)
{
    // Whatever glEnable accepts (scanned over the 16-bit enum space) must
    // come back from GL_ENABLE_BIT, on a non-zero texture unit too.
    for (int unit : {0, 2}) {
        ctx->active_texture = unit;
        int caps = 0;
        for (GLenum cap = 0; cap < 0x10000; cap++) {
            if (!sgl_enable_flag(ctx, cap)) continue;
            caps++;
            GLboolean was = glIsEnabled(cap);
            glPushAttrib(GL_ENABLE_BIT);
            if (was) glDisable(cap); else glEnable(cap);
            ASSERT_NE(glIsEnabled(cap), was);
            glPopAttrib();
            EXPECT_EQ(glIsEnabled(cap), was) << "cap 0x" << std::hex << cap << " unit " << unit;
        }
        EXPECT_GT(caps, 30);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
}

TEST_F(AttribTest, StacksNestAndReportTheirDepth)
{
    GLint depth;
    ctx->raster.line_width = 1;
    glPushAttrib(GL_LINE_BIT);
    ctx->raster.line_width = 2;
    glPushAttrib(GL_LINE_BIT);
    ctx->raster.line_width = 3;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 2);
    glPopAttrib();
    EXPECT_EQ(ctx->raster.line_width, 2.0f);
    glPopAttrib();
    EXPECT_EQ(ctx->raster.line_width, 1.0f);
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);

    ctx->unpack.alignment = 1;
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    ctx->unpack.alignment = 8;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    glPopClientAttrib();
    EXPECT_EQ(ctx->unpack.alignment, 1);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(AttribTest, OverflowAndUnderflowChangeNothing)
{
    GLint max_depth = 0, max_client = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max_depth);
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max_client);
    ASSERT_EQ(max_depth, 16);
    ASSERT_EQ(max_client, 16);

    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopAttrib());
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopClientAttrib());

    for (int i = 0; i < max_depth; i++) glPushAttrib(GL_ALL_ATTRIB_BITS);
    for (int i = 0; i < max_client; i++) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_OVERFLOW, glPushAttrib(GL_ALL_ATTRIB_BITS));
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_OVERFLOW, glPushAttrib(GL_LINE_BIT));
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_OVERFLOW, glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS));
    GLint depth;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, max_depth);
    for (int i = 0; i < max_depth; i++) glPopAttrib();
    for (int i = 0; i < max_client; i++) glPopClientAttrib();
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopAttrib());
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopClientAttrib());
}

TEST_F(AttribTest, InsideBeginEndIsInvalidOperation)
{
    EXPECT_INSIDE_BEGIN_END_REJECTED(glPushAttrib(GL_ALL_ATTRIB_BITS));
    EXPECT_INSIDE_BEGIN_END_REJECTED(glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS));
    glPushAttrib(GL_LINE_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    ctx->raster.line_width = 4;
    EXPECT_INSIDE_BEGIN_END_REJECTED(glPopAttrib());
    EXPECT_INSIDE_BEGIN_END_REJECTED(glPopClientAttrib());
    EXPECT_EQ(ctx->attrib_depth, 1);
    EXPECT_EQ(ctx->client_attrib_depth, 1);
}

// GL_TEXTURE_BIT (tables 6.16-6.22, "texture" attribute): the bindings of
// every unit, the environment, texgen and the bound objects' parameters.
TEST_F(AttribTest, TextureBitRestoresBindingsEnvironmentAndObjectParameters)
{
    GLuint tex[3];
    glGenTextures(3, tex);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    const GLfloat border[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);

    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    // Change the pushed object's parameters through another binding.
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    const GLfloat black[4] = {0, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, black);
    glDeleteTextures(1, &tex[2]);  // bound to 1D of unit 1 when pushed
    glPopAttrib();
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);

    GLint v = -1;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    EXPECT_EQ(v, GL_TEXTURE1);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ((GLuint)v, tex[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_1D, &v);
    EXPECT_EQ(v, 0) << "a name deleted while pushed comes back as the default object";
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_EQ(v, GL_NEAREST);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
    EXPECT_EQ(v, GL_CLAMP);
    GLfloat b[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, b);
    for (int i = 0; i < 4; i++) EXPECT_EQ(b[i], border[i]);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    EXPECT_EQ(v, GL_DECAL);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v);
    EXPECT_EQ(v, GL_OBJECT_LINEAR);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0);
    glActiveTexture(GL_TEXTURE2);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0) << "unit 2's binding made after the push is undone";
    glDeleteTextures(2, tex);
}

TEST_F(AttribTest, TextureBitFramesLeftOnTheStackAreReleasedWithTheContext)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPushAttrib(GL_TEXTURE_BIT);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDeleteTextures(1, &t);
    // TearDown destroys the context with two frames holding references
    // (ASan/LSan builds check nothing leaks or is freed twice).
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}
