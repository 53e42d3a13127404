/* Vertex specification (GL 2.1 spec 2.6–2.7): glBegin/glEnd, glVertex,
 * the current colour/normal/texture coordinates/edge flag, glRect.
 * Integer colour components convert as spec table 2.9 says: unsigned c ->
 * c / (2^b - 1), signed c -> (2c + 1) / (2^b - 1). */
#include "api/vertex_attrib.h"
#include "api/framebuffer_object.h"
#include "api/shader_object.h"
#include "api/dlist_wrap.h"
#include "geom/geom.h"
#include "geom/light.h"


/* ---- glBegin / glEnd ---- */

SGL_API(glBegin)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode > GL_POLYGON) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not a primitive type");
        return;
    }
    if (!sgl_fbo_check_draw(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    if (!sgl_program_check_draw(ctx)) return;
    sgl_geom_begin(ctx, mode);
}

SGL_API(glEnd)(void)
{
    SGL_GET_CONTEXT(ctx);
    if (!ctx->assembly.inside) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "glEnd without glBegin");
        return;
    }
    sgl_geom_end(ctx);
}

/* ---- glVertex ---- */

void sgl_attrib_vertex(sgl_context *ctx, float x, float y, float z, float w)
{
    /* Outside glBegin/glEnd a vertex has no effect (spec 2.6.3 leaves it
     * undefined; nothing is drawn and no state changes). */
    if (!ctx->assembly.inside) return;
    float obj[4] = {x, y, z, w};
    sgl_geom_vertex(ctx, obj);
}

#define VERTEX_FUNCS(suffix, type)                                                                         \
    SGL_API(glVertex2##suffix)(type x, type y)                                           \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)x, (float)y, 0.0f, 1.0f);                                            \
    }                                                                                                      \
    SGL_API(glVertex3##suffix)(type x, type y, type z)                                   \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)x, (float)y, (float)z, 1.0f);                                        \
    }                                                                                                      \
    SGL_API(glVertex4##suffix)(type x, type y, type z, type w)                           \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)x, (float)y, (float)z, (float)w);                                    \
    }                                                                                                      \
    SGL_API(glVertex2##suffix##v)(const type *v)                                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)v[0], (float)v[1], 0.0f, 1.0f);                                      \
    }                                                                                                      \
    SGL_API(glVertex3##suffix##v)(const type *v)                                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)v[0], (float)v[1], (float)v[2], 1.0f);                               \
    }                                                                                                      \
    SGL_API(glVertex4##suffix##v)(const type *v)                                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_vertex(ctx, (float)v[0], (float)v[1], (float)v[2], (float)v[3]);                        \
    }

VERTEX_FUNCS(s, GLshort)
VERTEX_FUNCS(i, GLint)
VERTEX_FUNCS(f, GLfloat)
VERTEX_FUNCS(d, GLdouble)

/* ---- glColor ---- */

void sgl_attrib_color(sgl_context *ctx, float r, float g, float b, float a)
{
    float *c = ctx->current.color;
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = a;
    if (ctx->lighting.color_material) sgl_lighting_track_color(ctx, c);
}

#define COLOR_FUNCS(suffix, type, CONV)                                                                    \
    SGL_API(glColor3##suffix)(type r, type g, type b)                                    \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_color(ctx, CONV(r), CONV(g), CONV(b), 1.0f);                                            \
    }                                                                                                      \
    SGL_API(glColor4##suffix)(type r, type g, type b, type a)                            \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_color(ctx, CONV(r), CONV(g), CONV(b), CONV(a));                                         \
    }                                                                                                      \
    SGL_API(glColor3##suffix##v)(const type *v)                                          \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_color(ctx, CONV(v[0]), CONV(v[1]), CONV(v[2]), 1.0f);                                   \
    }                                                                                                      \
    SGL_API(glColor4##suffix##v)(const type *v)                                          \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_color(ctx, CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3]));                             \
    }

COLOR_FUNCS(b, GLbyte, B_TO_F)
COLOR_FUNCS(s, GLshort, S_TO_F)
COLOR_FUNCS(i, GLint, I_TO_F)
COLOR_FUNCS(f, GLfloat, F_TO_F)
COLOR_FUNCS(d, GLdouble, F_TO_F)
COLOR_FUNCS(ub, GLubyte, UB_TO_F)
COLOR_FUNCS(us, GLushort, US_TO_F)
COLOR_FUNCS(ui, GLuint, UI_TO_F)

/* ---- glSecondaryColor (GL 1.4) ---- */

void sgl_attrib_secondary(sgl_context *ctx, float r, float g, float b)
{
    float *c = ctx->current.secondary;
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = 1.0f;
}

#define SECONDARY_FUNCS(suffix, type, CONV)                                                                \
    SGL_API(glSecondaryColor3##suffix)(type r, type g, type b)                           \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_secondary(ctx, CONV(r), CONV(g), CONV(b));                                              \
    }                                                                                                      \
    SGL_API(glSecondaryColor3##suffix##v)(const type *v)                                 \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_secondary(ctx, CONV(v[0]), CONV(v[1]), CONV(v[2]));                                     \
    }

SECONDARY_FUNCS(b, GLbyte, B_TO_F)
SECONDARY_FUNCS(s, GLshort, S_TO_F)
SECONDARY_FUNCS(i, GLint, I_TO_F)
SECONDARY_FUNCS(f, GLfloat, F_TO_F)
SECONDARY_FUNCS(d, GLdouble, F_TO_F)
SECONDARY_FUNCS(ub, GLubyte, UB_TO_F)
SECONDARY_FUNCS(us, GLushort, US_TO_F)
SECONDARY_FUNCS(ui, GLuint, UI_TO_F)

/* ---- glNormal: signed integers map to [-1,1] like colours ---- */

void sgl_attrib_normal(sgl_context *ctx, float x, float y, float z)
{
    ctx->current.normal[0] = x;
    ctx->current.normal[1] = y;
    ctx->current.normal[2] = z;
}

#define NORMAL_FUNCS(suffix, type, CONV)                                                                   \
    SGL_API(glNormal3##suffix)(type x, type y, type z)                                   \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_normal(ctx, CONV(x), CONV(y), CONV(z));                                                 \
    }                                                                                                      \
    SGL_API(glNormal3##suffix##v)(const type *v)                                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_normal(ctx, CONV(v[0]), CONV(v[1]), CONV(v[2]));                                        \
    }

NORMAL_FUNCS(b, GLbyte, B_TO_F)
NORMAL_FUNCS(s, GLshort, S_TO_F)
NORMAL_FUNCS(i, GLint, I_TO_F)
NORMAL_FUNCS(f, GLfloat, F_TO_F)
NORMAL_FUNCS(d, GLdouble, F_TO_F)

/* ---- glTexCoord / glMultiTexCoord ---- */

void sgl_attrib_texcoord(sgl_context *ctx, int unit, float s, float t, float r, float q)
{
    float *tc = ctx->current.tex[unit];
    tc[0] = s;
    tc[1] = t;
    tc[2] = r;
    tc[3] = q;
}

#define TEXCOORD_FUNCS(suffix, type)                                                                       \
    SGL_API(glTexCoord1##suffix)(type s)                                                 \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)s, 0.0f, 0.0f, 1.0f);                                           \
    }                                                                                                      \
    SGL_API(glTexCoord2##suffix)(type s, type t)                                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)s, (float)t, 0.0f, 1.0f);                                       \
    }                                                                                                      \
    SGL_API(glTexCoord3##suffix)(type s, type t, type r)                                 \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)s, (float)t, (float)r, 1.0f);                                   \
    }                                                                                                      \
    SGL_API(glTexCoord4##suffix)(type s, type t, type r, type q)                         \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)s, (float)t, (float)r, (float)q);                               \
    }                                                                                                      \
    SGL_API(glTexCoord1##suffix##v)(const type *v)                                       \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)v[0], 0.0f, 0.0f, 1.0f);                                        \
    }                                                                                                      \
    SGL_API(glTexCoord2##suffix##v)(const type *v)                                       \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)v[0], (float)v[1], 0.0f, 1.0f);                                 \
    }                                                                                                      \
    SGL_API(glTexCoord3##suffix##v)(const type *v)                                       \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)v[0], (float)v[1], (float)v[2], 1.0f);                          \
    }                                                                                                      \
    SGL_API(glTexCoord4##suffix##v)(const type *v)                                       \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        sgl_attrib_texcoord(ctx, 0, (float)v[0], (float)v[1], (float)v[2], (float)v[3]);                   \
    }                                                                                                      \
    SGL_API(glMultiTexCoord1##suffix)(GLenum u, type s)                                  \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)s, 0.0f, 0.0f, 1.0f);                         \
    }                                                                                                      \
    SGL_API(glMultiTexCoord2##suffix)(GLenum u, type s, type t)                          \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)s, (float)t, 0.0f, 1.0f);                    \
    }                                                                                                      \
    SGL_API(glMultiTexCoord3##suffix)(GLenum u, type s, type t, type r)                  \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)s, (float)t, (float)r, 1.0f);                \
    }                                                                                                      \
    SGL_API(glMultiTexCoord4##suffix)(GLenum u, type s, type t, type r, type q)          \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)s, (float)t, (float)r, (float)q);            \
    }                                                                                                      \
    SGL_API(glMultiTexCoord1##suffix##v)(GLenum u, const type *v)                        \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)v[0], 0.0f, 0.0f, 1.0f);                     \
    }                                                                                                      \
    SGL_API(glMultiTexCoord2##suffix##v)(GLenum u, const type *v)                        \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)v[0], (float)v[1], 0.0f, 1.0f);              \
    }                                                                                                      \
    SGL_API(glMultiTexCoord3##suffix##v)(GLenum u, const type *v)                        \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)v[0], (float)v[1], (float)v[2], 1.0f);       \
    }                                                                                                      \
    SGL_API(glMultiTexCoord4##suffix##v)(GLenum u, const type *v)                        \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        int unit = sgl_texture_unit_index(u);                                                              \
        if (unit >= 0) sgl_attrib_texcoord(ctx, unit, (float)v[0], (float)v[1], (float)v[2], (float)v[3]); \
    }

TEXCOORD_FUNCS(s, GLshort)
TEXCOORD_FUNCS(i, GLint)
TEXCOORD_FUNCS(f, GLfloat)
TEXCOORD_FUNCS(d, GLdouble)

int sgl_texture_unit_index(GLenum unit)
{
    if (unit >= GL_TEXTURE0 && unit < GL_TEXTURE0 + SGL_MAX_TEXTURE_UNITS) return (int)(unit - GL_TEXTURE0);
    /* An out-of-range unit is undefined for glMultiTexCoord (not an error
     * the spec names): ignore it. */
    return -1;
}

/* ---- glEdgeFlag, glIndex ---- */

SGL_API(glEdgeFlag)(GLboolean flag)
{
    SGL_GET_CONTEXT(ctx);
    ctx->current.edge = flag != GL_FALSE;
}

SGL_API(glEdgeFlagv)(const GLboolean *flag)
{
    SGL_GET_CONTEXT(ctx);
    ctx->current.edge = *flag != GL_FALSE;
}

#define INDEX_FUNCS(suffix, type)                                                                          \
    SGL_API(glIndex##suffix)(type c)                                                     \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        ctx->current.index = (float)c;                                                                     \
    }                                                                                                      \
    SGL_API(glIndex##suffix##v)(const type *c)                                           \
    {                                                                                                      \
        SGL_GET_CONTEXT(ctx);                                                                              \
        ctx->current.index = (float)*c;                                                                    \
    }
INDEX_FUNCS(s, GLshort)
INDEX_FUNCS(i, GLint)
INDEX_FUNCS(f, GLfloat)
INDEX_FUNCS(d, GLdouble)
INDEX_FUNCS(ub, GLubyte)

/* ---- glRect (spec 2.10): a polygon through the four corners ---- */

static void rect(float x1, float y1, float x2, float y2)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_geom_begin(ctx, GL_POLYGON);
    sgl_attrib_vertex(ctx, x1, y1, 0.0f, 1.0f);
    sgl_attrib_vertex(ctx, x2, y1, 0.0f, 1.0f);
    sgl_attrib_vertex(ctx, x2, y2, 0.0f, 1.0f);
    sgl_attrib_vertex(ctx, x1, y2, 0.0f, 1.0f);
    sgl_geom_end(ctx);
}

#define RECT_FUNCS(suffix, type)                                                                           \
    SGL_API(glRect##suffix)(type x1, type y1, type x2, type y2)                          \
    {                                                                                                      \
        rect((float)x1, (float)y1, (float)x2, (float)y2);                                                  \
    }                                                                                                      \
    SGL_API(glRect##suffix##v)(const type *a, const type *b)                             \
    {                                                                                                      \
        rect((float)a[0], (float)a[1], (float)b[0], (float)b[1]);                                          \
    }
RECT_FUNCS(s, GLshort)
RECT_FUNCS(i, GLint)
RECT_FUNCS(f, GLfloat)
RECT_FUNCS(d, GLdouble)
