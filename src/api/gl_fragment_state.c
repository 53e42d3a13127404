/* Per-fragment operation state (GL 2.1 spec 4.1, 4.2.2): scissor, alpha,
 * stencil, depth, blending, logic op, masks, clear values. */
#include "state/context.h"
#include "api/dlist_wrap.h"

static bool valid_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

SGL_API(glScissor)(GLint x, GLint y, GLsizei w, GLsizei h)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (w < 0 || h < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    int *s = ctx->fragment.scissor;
    s[0] = x;
    s[1] = y;
    s[2] = w;
    s[3] = h;
}

SGL_API(glAlphaFunc)(GLenum func, GLclampf ref)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_func(func)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "func is not a comparison function");
        return;
    }
    ctx->fragment.alpha_func = func;
    ctx->fragment.alpha_ref = sgl_clampf(ref, 0.0f, 1.0f);
}

/* The stencil state sets a face argument of glStencil*Separate names
 * (GL 2.0 spec 4.1.5). */
static bool face_range(GLenum face, int *first, int *last)
{
    switch (face) {
    case GL_FRONT: *first = *last = SGL_STENCIL_FRONT; return true;
    case GL_BACK: *first = *last = SGL_STENCIL_BACK; return true;
    case GL_FRONT_AND_BACK: *first = SGL_STENCIL_FRONT; *last = SGL_STENCIL_BACK; return true;
    default: return false;
    }
}

/* The sets glStencilFunc, glStencilOp and glStencilMask write: front and
 * back (GL 2.0 spec 4.1.5), or only EXT_stencil_two_side's back set while
 * GL_ACTIVE_STENCIL_FACE_EXT is GL_BACK. */
static void active_range(const sgl_context *ctx, int *first, int *last)
{
    if (ctx->fragment.active_stencil_face == GL_BACK) {
        *first = *last = SGL_STENCIL_BACK_EXT;
    } else {
        *first = SGL_STENCIL_FRONT;
        *last = SGL_STENCIL_BACK;
    }
}

static void set_func(sgl_context *ctx, int f0, int f1, GLenum func, GLint ref, GLuint mask)
{
    for (int f = f0; f <= f1; f++) {
        ctx->fragment.stencil_func[f] = func;
        ctx->fragment.stencil_ref[f] = ref;
        ctx->fragment.stencil_value_mask[f] = mask;
    }
}

SGL_API(glStencilFuncSeparate)(GLenum face, GLenum func, GLint ref, GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int f0, f1;
    if (!face_range(face, &f0, &f1) || !valid_func(func)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face or func is not accepted");
        return;
    }
    set_func(ctx, f0, f1, func, ref, mask);
}

SGL_API(glStencilFunc)(GLenum func, GLint ref, GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_func(func)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "func is not a comparison function");
        return;
    }
    int f0, f1;
    active_range(ctx, &f0, &f1);
    set_func(ctx, f0, f1, func, ref, mask);
}

/* ATI_separate_stencil: the front and the back function in one call, one
 * reference value and mask for both (note the argument order: two
 * functions, no face). */
SGL_API(glStencilFuncSeparateATI)(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_func(frontfunc) || !valid_func(backfunc)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "frontfunc or backfunc is not a comparison function");
        return;
    }
    set_func(ctx, SGL_STENCIL_FRONT, SGL_STENCIL_FRONT, frontfunc, ref, mask);
    set_func(ctx, SGL_STENCIL_BACK, SGL_STENCIL_BACK, backfunc, ref, mask);
}

static bool valid_stencil_op(GLenum op)
{
    switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP: return true;
    default: return false;
    }
}

static bool set_op(sgl_context *ctx, int f0, int f1, GLenum sfail, GLenum zfail, GLenum zpass)
{
    if (!valid_stencil_op(sfail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass)) return false;
    for (int f = f0; f <= f1; f++) {
        ctx->fragment.stencil_fail[f] = sfail;
        ctx->fragment.stencil_zfail[f] = zfail;
        ctx->fragment.stencil_zpass[f] = zpass;
    }
    return true;
}

SGL_API(glStencilOpSeparate)(GLenum face, GLenum sfail, GLenum zfail, GLenum zpass)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int f0, f1;
    if (!face_range(face, &f0, &f1) || !set_op(ctx, f0, f1, sfail, zfail, zpass))
        sgl_error_why(ctx, GL_INVALID_ENUM, "face or a stencil operation is not accepted");
}

SGL_API(glStencilOp)(GLenum sfail, GLenum zfail, GLenum zpass)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int f0, f1;
    active_range(ctx, &f0, &f1);
    if (!set_op(ctx, f0, f1, sfail, zfail, zpass))
        sgl_error_why(ctx, GL_INVALID_ENUM, "a stencil operation is not accepted");
}

SGL_API(glStencilMaskSeparate)(GLenum face, GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int f0, f1;
    if (!face_range(face, &f0, &f1)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
        return;
    }
    for (int f = f0; f <= f1; f++) ctx->fragment.stencil_writemask[f] = mask;
}

SGL_API(glStencilMask)(GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int f0, f1;
    active_range(ctx, &f0, &f1);
    for (int f = f0; f <= f1; f++) ctx->fragment.stencil_writemask[f] = mask;
}

/* EXT_stencil_two_side: which set glStencilFunc/Op/Mask write and the
 * non-separate stencil queries read. */
SGL_API(glActiveStencilFaceEXT)(GLenum face)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (face != GL_FRONT && face != GL_BACK) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT or GL_BACK");
        return;
    }
    ctx->fragment.active_stencil_face = face;
}

SGL_API(glDepthFunc)(GLenum func)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_func(func)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "func is not a comparison function");
        return;
    }
    ctx->fragment.depth_func = func;
}

SGL_API(glDepthMask)(GLboolean flag)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->fragment.depth_mask = flag != GL_FALSE;
}

static bool valid_blend_factor(GLenum f, bool is_dst)
{
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA: return true;
    /* GL 2.1 table 4.2: SRC_ALPHA_SATURATE is a source factor only. */
    case GL_SRC_ALPHA_SATURATE: return !is_dst;
    default: return false;
    }
}

SGL_API(glBlendFuncSeparate)(GLenum srgb, GLenum drgb, GLenum salpha, GLenum dalpha)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_blend_factor(srgb, false) || !valid_blend_factor(drgb, true) ||
        !valid_blend_factor(salpha, false) || !valid_blend_factor(dalpha, true)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "a blend factor is not accepted");
        return;
    }
    ctx->fragment.blend_src_rgb = srgb;
    ctx->fragment.blend_dst_rgb = drgb;
    ctx->fragment.blend_src_alpha = salpha;
    ctx->fragment.blend_dst_alpha = dalpha;
}

SGL_API(glBlendFunc)(GLenum sfactor, GLenum dfactor)
{
    sgl_impl_glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

static bool valid_blend_eq(GLenum e)
{
    return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT || e == GL_MIN ||
           e == GL_MAX;
}

SGL_API(glBlendEquationSeparate)(GLenum rgb, GLenum alpha)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!valid_blend_eq(rgb) || !valid_blend_eq(alpha)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not a blend equation");
        return;
    }
    ctx->fragment.blend_eq_rgb = rgb;
    ctx->fragment.blend_eq_alpha = alpha;
}

SGL_API(glBlendEquation)(GLenum mode) { sgl_impl_glBlendEquationSeparate(mode, mode); }

/* EXT_blend_minmax / EXT_blend_subtract and EXT_blend_color name the same
 * commands with an EXT suffix (the same state, errors and list opcode). */
SGL_API(glBlendEquationEXT)(GLenum mode) { sgl_impl_glBlendEquationSeparate(mode, mode); }

SGL_API(glBlendColor)(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float *c = ctx->fragment.blend_color;
    c[0] = sgl_clampf(r, 0, 1);
    c[1] = sgl_clampf(g, 0, 1);
    c[2] = sgl_clampf(b, 0, 1);
    c[3] = sgl_clampf(a, 0, 1);
}

SGL_API(glBlendColorEXT)(GLclampf r, GLclampf g, GLclampf b, GLclampf a) { sgl_impl_glBlendColor(r, g, b, a); }

SGL_API(glLogicOp)(GLenum op)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (op < GL_CLEAR || op > GL_SET) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "opcode is not a logic operation");
        return;
    }
    ctx->fragment.logic_op = op;
}

SGL_API(glColorMask)(GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool *m = ctx->fragment.color_mask;
    m[0] = r != GL_FALSE;
    m[1] = g != GL_FALSE;
    m[2] = b != GL_FALSE;
    m[3] = a != GL_FALSE;
}

SGL_API(glClearColor)(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float *c = ctx->fragment.clear_color;
    c[0] = sgl_clampf(r, 0, 1);
    c[1] = sgl_clampf(g, 0, 1);
    c[2] = sgl_clampf(b, 0, 1);
    c[3] = sgl_clampf(a, 0, 1);
}

SGL_API(glClearDepth)(GLclampd depth)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->fragment.clear_depth = depth != depth ? 0.0 : SGL_CLAMP(depth, 0.0, 1.0);
}

SGL_API(glClearStencil)(GLint s)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->fragment.clear_stencil = s;
}

SGL_API(glClearAccum)(GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float *c = ctx->fragment.clear_accum;
    c[0] = sgl_clampf(r, -1, 1);
    c[1] = sgl_clampf(g, -1, 1);
    c[2] = sgl_clampf(b, -1, 1);
    c[3] = sgl_clampf(a, -1, 1);
}

SGL_API(glClearIndex)(GLfloat c)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    (void)c; /* colour-index mode is not supported; the value has no effect in RGBA mode */
}

SGL_API(glIndexMask)(GLuint mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    (void)mask; /* as glClearIndex: no colour-index buffers, nothing for the mask to protect */
}
