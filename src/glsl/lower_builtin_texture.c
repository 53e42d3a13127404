/* GLSL 1.20 §8.7 texture lookup functions (and ARB_texture_rectangle's) as
 * SGL_IR_TEX instructions (glsl/ir.h, sgl_ir_tex).
 *
 * A function's name is <base>[Proj][Lod]:
 *   - the base names the target and the coordinates it reads (s; s, t;
 *     s, t, r; the shadow targets' depth reference is always the third
 *     component, §8.7 "the 3rd component of coord is used as the depth
 *     reference");
 *   - Proj: the last component of coord is q, and the lookup uses the
 *     others divided by it (texture1DProj and texture2DProj also take a
 *     vec4, whose q is .w and whose unused components are ignored);
 *   - Lod (vertex stage): the last argument is the level of detail; the
 *     fragment stage's optional last argument is instead a bias; without
 *     either the level is implicit (the quad's derivatives in the fragment
 *     stage, level 0 in the vertex stage).
 * The rectangle lookups are the 2D and shadow 2D targets: which texture
 * they read, and that their coordinates are not normalized, is the
 * sampler's (sgl_glsl_program.samplers[i].dim is SGL_GLSL_SAMPLER_2D_RECT
 * or _2D_RECT_SHADOW for their sampler index). */
#include <string.h>

#include "glsl/lower_builtin_impl.h"
#include "glsl/types.h"

static const struct {
    const char *name;
    sgl_ir_tex_target target;
    sgl_glsl_sampler_dim dim;
    int ncoord; /* components of coord without Proj */
} bases[] = {
    {"texture1D", SGL_IR_TEX_1D, SGL_GLSL_SAMPLER_1D, 1},
    {"texture2D", SGL_IR_TEX_2D, SGL_GLSL_SAMPLER_2D, 2},
    {"texture3D", SGL_IR_TEX_3D, SGL_GLSL_SAMPLER_3D, 3},
    {"textureCube", SGL_IR_TEX_CUBE, SGL_GLSL_SAMPLER_CUBE, 3},
    {"shadow1D", SGL_IR_TEX_SHADOW1D, SGL_GLSL_SAMPLER_1D_SHADOW, 3},
    {"shadow2D", SGL_IR_TEX_SHADOW2D, SGL_GLSL_SAMPLER_2D_SHADOW, 3},
    {"texture2DRect", SGL_IR_TEX_2D, SGL_GLSL_SAMPLER_2D_RECT, 2},
    {"shadow2DRect", SGL_IR_TEX_SHADOW2D, SGL_GLSL_SAMPLER_2D_RECT_SHADOW, 3},
};

/* Strips `suffix` from the end of name[0..*len); true if it was there. */
static bool strip(const char *name, size_t *len, const char *suffix)
{
    size_t n = strlen(suffix);
    if (*len <= n || memcmp(name + *len - n, suffix, n))
        return false;
    *len -= n;
    return true;
}

bool sgl_lower_builtin_texture(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                               sgl_lower_value *result)
{
    size_t len = strlen(fn->name);
    bool lod = strip(fn->name, &len, "Lod");
    bool proj = strip(fn->name, &len, "Proj");
    int k = -1;
    for (int i = 0; i < (int)(sizeof(bases) / sizeof(bases[0])); i++)
        if (strlen(bases[i].name) == len && !memcmp(fn->name, bases[i].name, len))
            k = i;
    if (k < 0 || (proj && bases[k].target == SGL_IR_TEX_CUBE))
        return false;
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;

    /* sampler, coord[, bias or lod] */
    bool has_lod_arg = nargs == 3;
    const sgl_lower_value *s = nargs >= 1 ? &args[0] : NULL, *c = nargs >= 2 ? &args[1] : NULL;
    uint32_t plain = (uint32_t)bases[k].ncoord;
    bool ok = (nargs == 2 && !lod) || nargs == 3;
    ok = ok && result->n == 4 && s->type && s->type->base == SGL_GLSL_SAMPLER && s->type->sampler == bases[k].dim &&
         s->sampler >= 0;
    ok = ok && c->type && c->type->base == SGL_GLSL_FLOAT && c->reg &&
         (proj ? c->n == plain + 1 || c->n == 4 : c->n == plain);
    ok = ok && (!has_lod_arg || (args[2].type && args[2].type->base == SGL_GLSL_FLOAT && args[2].n == 1 && args[2].reg));
    if (!ok)
        return sgl_lower_builtin_bad_args(L, fn, result);

    sgl_ir_reg coord[3];
    for (uint32_t i = 0; i < 3; i++)
        coord[i] = i < c->n ? c->reg[i] : SGL_IR_NOREG;
    sgl_ir_lod_kind kind = lod ? SGL_IR_LOD_EXPLICIT : has_lod_arg ? SGL_IR_LOD_BIAS : SGL_IR_LOD_IMPLICIT;
    sgl_ir_builder *b = sgl_lower_builder(L);
    sgl_ir_reg q = proj ? c->reg[c->n - 1] : SGL_IR_NOREG, l = has_lod_arg ? args[2].reg[0] : SGL_IR_NOREG;
    if (s->sampler_count < 2) {
        sgl_ir_tex(b, (uint32_t)s->sampler, bases[k].target, kind, coord, q, l, result->reg);
        return true;
    }
    /* a sampler array indexed at run time: every element's lookup, the
     * indexed one selected (element 0 out of range) */
    sgl_ir_tex(b, (uint32_t)s->samplers[0], bases[k].target, kind, coord, q, l, result->reg);
    for (uint32_t j = 1; j < s->sampler_count; j++) {
        sgl_ir_reg texel[4];
        sgl_ir_tex(b, (uint32_t)s->samplers[j], bases[k].target, kind, coord, q, l, texel);
        sgl_ir_reg pick = sgl_ir_op2(b, SGL_IR_IEQ, s->sampler_index, sgl_ir_const_i(b, (int32_t)j));
        for (int ch = 0; ch < 4; ch++)
            result->reg[ch] = sgl_ir_op3(b, SGL_IR_SELECT, pick, texel[ch], result->reg[ch]);
    }
    return true;
}
