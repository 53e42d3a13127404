/* What crosses the stage boundaries: vertex attributes (GL 2.1 §2.15.3
 * "Vertex Attributes": glBindAttribLocation's bindings, the rest placed in
 * free generic locations, a matN taking N consecutive ones), varyings
 * (GLSL 1.20 §4.3.6: every varying the fragment shader uses must be
 * declared by the vertex shader with the same type; the user ones are
 * packed from SGL_VARY_USER0) and the fragment outputs, all in the fixed
 * slot numbering of glsl/program.h. */
#include <stdlib.h>
#include <string.h>

#include "glsl/link_internal.h"

typedef struct builtin_slot {
    const char *name;
    sgl_glsl_binding_kind kind;
    uint32_t base, elem_stride;
} builtin_slot;

static const builtin_slot vertex_slots[] = {
    {"gl_Vertex", SGL_GLSL_BIND_INPUT, SGL_VS_IN_GENERIC0, 0},
    {"gl_Normal", SGL_GLSL_BIND_INPUT, SGL_VS_IN_NORMAL, 0},
    {"gl_Color", SGL_GLSL_BIND_INPUT, SGL_VS_IN_COLOR, 0},
    {"gl_SecondaryColor", SGL_GLSL_BIND_INPUT, SGL_VS_IN_SECONDARY_COLOR, 0},
    {"gl_FogCoord", SGL_GLSL_BIND_INPUT, SGL_VS_IN_FOG_COORD, 0},
    {"gl_MultiTexCoord0", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 0, 0},
    {"gl_MultiTexCoord1", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 4, 0},
    {"gl_MultiTexCoord2", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 8, 0},
    {"gl_MultiTexCoord3", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 12, 0},
    {"gl_Position", SGL_GLSL_BIND_OUTPUT, SGL_VARY_POSITION, 0},
    {"gl_PointSize", SGL_GLSL_BIND_OUTPUT, SGL_VARY_POINT_SIZE, 0},
    {"gl_ClipVertex", SGL_GLSL_BIND_OUTPUT, SGL_VARY_CLIP_VERTEX, 0},
    {"gl_FrontColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FRONT_COLOR, 0},
    {"gl_BackColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_BACK_COLOR, 0},
    {"gl_FrontSecondaryColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FRONT_SECONDARY, 0},
    {"gl_BackSecondaryColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_BACK_SECONDARY, 0},
    {"gl_TexCoord", SGL_GLSL_BIND_OUTPUT, SGL_VARY_TEXCOORD0, 4},
    {"gl_FogFragCoord", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FOG, 0},
};

static const builtin_slot fragment_slots[] = {
    {"gl_FragCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FRAG_COORD, 0},
    {"gl_FrontFacing", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FRONT_FACING, 0},
    {"gl_PointCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_POINT_COORD, 0},
    {"gl_Color", SGL_GLSL_BIND_INPUT, SGL_FS_IN_COLOR, 0},
    {"gl_SecondaryColor", SGL_GLSL_BIND_INPUT, SGL_FS_IN_SECONDARY_COLOR, 0},
    {"gl_TexCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_TEXCOORD0, 4},
    {"gl_FogFragCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FOG, 0},
    {"gl_FragColor", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_COLOR, 0},
    {"gl_FragData", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_DATA0, 4},
    {"gl_FragDepth", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_DEPTH, 0},
};

/* Built-in inputs and outputs: their fixed slots. Built-ins without a
 * slot (gl_MultiTexCoord4..7: softgl has 4 texture units) are left to the
 * caller's TEMP binding: they read 0. */
static void bind_builtins(sgl_link_stage *s)
{
    const builtin_slot *slots = s->index == 0 ? vertex_slots : fragment_slots;
    size_t n = s->index == 0 ? sizeof vertex_slots / sizeof *slots : sizeof fragment_slots / sizeof *slots;
    for (int i = 0; i < s->var_count; i++) {
        sgl_link_var *v = &s->vars[i];
        if (!v->builtin || v->bound)
            continue;
        for (size_t k = 0; k < n; k++) {
            if (strcmp(slots[k].name, v->name))
                continue;
            v->bind.kind = slots[k].kind;
            v->bind.base = slots[k].base;
            v->bind.elem_stride = slots[k].elem_stride;
            v->bind.col_stride = 0;
            v->bind.sampler = -1;
            v->bound = true;
        }
    }
}

/* ---- attributes ---- */

static int attribute_slots(const sgl_glsl_type *t) { return sgl_glsl_type_is_matrix(t) ? t->cols : 1; }

static bool add_attribute(sgl_linker *L, const char *name, const sgl_glsl_type *t, GLint location)
{
    sgl_glsl_program *p = L->prog;
    sgl_glsl_attribute *a = realloc(p->attributes, (size_t)(p->attribute_count + 1) * sizeof *a);
    char *copy = strdup(name);
    if (!a || !copy) {
        if (a)
            p->attributes = a;
        free(copy);
        L->oom = true;
        return false;
    }
    p->attributes = a;
    a[p->attribute_count].name = copy;
    a[p->attribute_count].gl_type = sgl_link_gl_type(t);
    a[p->attribute_count].size = 1;
    a[p->attribute_count].location = location;
    p->attribute_count++;
    return true;
}

static int bound_location(const sgl_linker *L, const sgl_link_var *v)
{
    if (v->location >= 0)
        return v->location; /* layout(location = N) wins over glBindAttribLocation */
    for (int i = L->binding_count - 1; i >= 0; i--)
        if (!strcmp(L->bindings[i].name, v->name))
            return (int)L->bindings[i].index;
    return -1;
}

void sgl_link_attributes(sgl_linker *L)
{
    sgl_link_stage *s = &L->stage[SGL_GLSL_STAGE_VERTEX];
    sgl_glsl_program *p = L->prog;
    int max = L->limits.max_vertex_attribs;
    uint32_t full = max >= 32 ? UINT32_MAX : (1u << max) - 1;
    bind_builtins(s);
    sgl_link_var *vertex = sgl_link_find_var(s, "gl_Vertex");
    uint32_t used = vertex && vertex->read ? 1u : 0u; /* gl_Vertex is generic attribute 0 (GL 2.0 §2.7) */
    int *location = calloc((size_t)(s->var_count ? s->var_count : 1), sizeof *location);
    if (!location) {
        L->oom = true;
        return;
    }
    /* bound ones first (several names may alias one location, §2.15.3) */
    for (int i = 0; i < s->var_count; i++) {
        sgl_link_var *v = &s->vars[i];
        location[i] = -1;
        if (v->storage != SGL_GLSL_STORAGE_ATTRIBUTE || v->builtin || !v->read)
            continue;
        int n = attribute_slots(v->type), at = bound_location(L, v);
        if (at < 0)
            continue;
        if (at + n > max) {
            sgl_glsl_log_plain(L->log, "attribute `%s' bound to location %d needs locations up to %d (at most %d)",
                               v->name, at, at + n - 1, max - 1);
            continue;
        }
        location[i] = at;
        used |= ((1u << n) - 1) << at;
    }
    /* then the rest, in declaration order, each at the lowest free
     * location: 0 too when gl_Vertex is not read, as Mesa assigns it, so
     * a shader whose position is a user attribute draws from that array
     * (generic attribute 0 provokes the vertex, GL 2.0 §2.8) */
    for (int i = 0; i < s->var_count; i++) {
        sgl_link_var *v = &s->vars[i];
        if (v->storage != SGL_GLSL_STORAGE_ATTRIBUTE || v->builtin || !v->read || bound_location(L, v) >= 0)
            continue;
        int n = attribute_slots(v->type);
        uint32_t mask = (1u << n) - 1;
        int at = -1;
        for (int k = 0; k + n <= max && at < 0; k++)
            if (!(used & (mask << k)))
                at = k;
        if (at < 0) {
            sgl_glsl_log_plain(L->log, "too many vertex attributes: `%s' does not fit in the %d generic locations",
                               v->name, max);
            continue;
        }
        location[i] = at;
        used |= mask << at;
    }
    /* the table and the bindings */
    for (int i = 0; i < s->var_count && !L->oom; i++) {
        sgl_link_var *v = &s->vars[i];
        if (v->storage != SGL_GLSL_STORAGE_ATTRIBUTE || !v->read)
            continue;
        if (v->builtin) {
            add_attribute(L, v->name, v->type, -1); /* conventional: no generic location */
            continue;
        }
        if (location[i] < 0)
            continue;
        add_attribute(L, v->name, v->type, location[i]);
        v->bind.kind = SGL_GLSL_BIND_INPUT;
        v->bind.base = SGL_VS_IN_GENERIC0 + 4u * (uint32_t)location[i];
        v->bind.elem_stride = 0;
        v->bind.col_stride = 4;
        v->bind.sampler = -1;
        v->bound = true;
        p->generic_attribs_read |= ((1u << attribute_slots(v->type)) - 1) << location[i];
    }
    if (vertex && vertex->read)
        p->generic_attribs_read |= 1u;
    p->generic_attribs_read &= full;
    free(location);
}

/* ---- varyings ---- */

static void bind_packed(sgl_link_var *v, sgl_glsl_binding_kind kind, uint32_t base)
{
    const sgl_glsl_type *t = v->type->base == SGL_GLSL_ARRAY ? v->type->elem : v->type;
    v->bind.kind = kind;
    v->bind.base = base;
    v->bind.elem_stride = (uint32_t)sgl_glsl_type_components(t);
    v->bind.col_stride = sgl_glsl_type_is_matrix(t) ? (uint32_t)t->rows : 0;
    v->bind.sampler = -1;
    v->bound = true;
}

void sgl_link_varyings(sgl_linker *L)
{
    sgl_link_stage *vs = &L->stage[SGL_GLSL_STAGE_VERTEX], *fs = &L->stage[SGL_GLSL_STAGE_FRAGMENT];
    bind_builtins(fs);
    if (!vs->present || !fs->present)
        return; /* fixed function on the other side has no user varyings: they stay TEMP */
    uint32_t floats = 0;
    for (int i = 0; i < fs->var_count; i++) {
        sgl_link_var *in = &fs->vars[i];
        if (in->storage != SGL_GLSL_STORAGE_VARYING || in->builtin)
            continue;
        sgl_link_var *out = sgl_link_find_var(vs, in->name);
        if (out && out->storage != SGL_GLSL_STORAGE_VARYING)
            out = NULL;
        if (!out) {
            if (in->read)
                sgl_glsl_log_plain(L->log, "fragment shader varying %s not written by vertex shader", in->name);
            continue;
        }
        if (!sgl_link_types_match(in->type, out->type)) {
            char a[96], b[96];
            sgl_glsl_log_plain(L->log,
                               "vertex shader output `%s' declared as type `%s', but fragment shader input "
                               "declared as type `%s'",
                               in->name, sgl_glsl_type_name(out->type, a, sizeof a),
                               sgl_glsl_type_name(in->type, b, sizeof b));
            continue;
        }
        /* §4.3.6: "the presence of the invariant qualifiers ... must match" */
        if (in->invariant != out->invariant) {
            sgl_glsl_log_plain(L->log, "varying `%s' is invariant in the %s shader only", in->name,
                               out->invariant ? "vertex" : "fragment");
            continue;
        }
        if (!in->read)
            continue;
        uint32_t n = (uint32_t)sgl_glsl_type_components(in->type);
        if (floats + n <= (uint32_t)L->limits.max_varying_floats && floats + n <= SGL_GLSL_MAX_VARYING_FLOATS) {
            bind_packed(out, SGL_GLSL_BIND_OUTPUT, SGL_VARY_USER0 + floats);
            bind_packed(in, SGL_GLSL_BIND_INPUT, SGL_FS_IN_USER0 + floats);
        }
        floats += n;
    }
    if (floats > (uint32_t)L->limits.max_varying_floats)
        sgl_glsl_log_plain(L->log, "too many varying components: %u (at most %d)", floats,
                           L->limits.max_varying_floats);
    L->prog->user_varying_floats = (int)floats;
}

/* ---- what the stages write that the pipeline must know ---- */

void sgl_link_fragment_outputs(sgl_linker *L)
{
    sgl_glsl_program *p = L->prog;
    sgl_link_stage *vs = &L->stage[SGL_GLSL_STAGE_VERTEX], *fs = &L->stage[SGL_GLSL_STAGE_FRAGMENT];
    sgl_link_var *v;
    if (vs->present) {
        p->writes_point_size = (v = sgl_link_find_var(vs, "gl_PointSize")) && v->written;
        p->writes_clip_vertex = (v = sgl_link_find_var(vs, "gl_ClipVertex")) && v->written;
    }
    if (!fs->present)
        return;
    p->fragment_writes_depth = (v = sgl_link_find_var(fs, "gl_FragDepth")) && v->written;
    bool color = (v = sgl_link_find_var(fs, "gl_FragColor")) && v->written;
    if (color)
        p->fragment_data_written |= 1u << 31;
    sgl_link_var *data = sgl_link_find_var(fs, "gl_FragData");
    if (data && data->written) {
        int n = data->type->base == SGL_GLSL_ARRAY ? data->type->length : 1;
        for (int i = 0; i < n && i < SGL_GLSL_MAX_DRAW_BUFFERS; i++)
            p->fragment_data_written |= 1u << i;
    }
    /* The compiler rejects one shader writing both; shaders of one stage
     * together must not either (GLSL 1.20 §7.2). */
    if (color && data && data->written)
        sgl_glsl_log_plain(L->log, "fragment shader writes to both gl_FragColor and gl_FragData");
    for (int i = 0; i < fs->var_count; i++) {
        v = &fs->vars[i];
        if (v->storage != SGL_GLSL_STORAGE_FRAG_OUT)
            continue;
        int at = v->location > 0 ? v->location : 0;
        int n = v->type->base == SGL_GLSL_ARRAY ? v->type->length : 1;
        if (at + n > SGL_GLSL_MAX_DRAW_BUFFERS) {
            sgl_glsl_log_plain(L->log, "fragment output `%s' at location %d is past the %d draw buffers", v->name,
                               at, SGL_GLSL_MAX_DRAW_BUFFERS);
            continue;
        }
        v->bind.kind = SGL_GLSL_BIND_OUTPUT;
        v->bind.base = SGL_FS_OUT_DATA0 + 4u * (uint32_t)at;
        v->bind.elem_stride = 4;
        v->bind.col_stride = 0;
        v->bind.sampler = -1;
        v->bound = true;
        if (v->written)
            for (int k = 0; k < n; k++)
                p->fragment_data_written |= 1u << (at + k);
    }
}
