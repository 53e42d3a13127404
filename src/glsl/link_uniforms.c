/* The uniforms of a program (GL 2.1 §2.15.3 "Uniform Variables"; GLSL 1.20
 * §4.3.5): one uniform per name across both stages (they must agree in
 * type and initializer), laid out one after another in the uniform block
 * (glsl/program.h), the active ones -- statically used by either stage --
 * listed leaf by leaf as glGetActiveUniform names them ("a[0]" for an
 * array of a basic type, "s.f", "l[1].c"), each element of a user
 * uniform its own location. Samplers get one sampler index per stage
 * that uses them; built-in state uniforms are recorded for the pipeline
 * (geom/shader_state.c) to fill. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/link_internal.h"

GLenum sgl_link_gl_type(const sgl_glsl_type *t)
{
    static const GLenum vec[3][4] = {
        {GL_FLOAT, GL_FLOAT_VEC2, GL_FLOAT_VEC3, GL_FLOAT_VEC4},
        {GL_INT, GL_INT_VEC2, GL_INT_VEC3, GL_INT_VEC4},
        {GL_BOOL, GL_BOOL_VEC2, GL_BOOL_VEC3, GL_BOOL_VEC4},
    };
    /* [cols - 2][rows - 2] (GL 2.1 adds the non-square ones: mat2x3 is 2 columns of 3) */
    static const GLenum mat[3][3] = {
        {GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4},
        {GL_FLOAT_MAT3x2, GL_FLOAT_MAT3, GL_FLOAT_MAT3x4},
        {GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3, GL_FLOAT_MAT4},
    };
    static const GLenum samplers[] = {
        GL_SAMPLER_1D, GL_SAMPLER_2D, GL_SAMPLER_3D, GL_SAMPLER_CUBE, GL_SAMPLER_1D_SHADOW, GL_SAMPLER_2D_SHADOW,
        GL_SAMPLER_2D_RECT_ARB, GL_SAMPLER_2D_RECT_SHADOW_ARB,
    };
    switch (t->base) {
    case SGL_GLSL_FLOAT:
        if (t->cols > 1)
            return mat[t->cols - 2][t->rows - 2];
        return vec[0][t->rows - 1];
    case SGL_GLSL_INT: return vec[1][t->rows - 1];
    case SGL_GLSL_BOOL: return vec[2][t->rows - 1];
    case SGL_GLSL_SAMPLER: return samplers[t->sampler];
    default: return GL_NONE;
    }
}

/* The program keeps the types of its state uniforms (the shaders' trees may
 * go before it does): a copy in its arena. */
static const sgl_glsl_type *keep_type(sgl_glsl_arena *a, const sgl_glsl_type *t)
{
    if (t->base == SGL_GLSL_ARRAY)
        return sgl_glsl_type_array(a, keep_type(a, t->elem), t->length);
    if (t->base != SGL_GLSL_STRUCT)
        return t; /* basic types are static */
    sgl_glsl_type *s = sgl_glsl_alloc(a, sizeof *s);
    *s = *t;
    s->name = sgl_glsl_strdup(a, t->name, strlen(t->name));
    sgl_glsl_field *f = sgl_glsl_alloc(a, (size_t)(t->field_count ? t->field_count : 1) * sizeof *f);
    for (int i = 0; i < t->field_count; i++) {
        f[i].name = sgl_glsl_strdup(a, t->fields[i].name, strlen(t->fields[i].name));
        f[i].type = keep_type(a, t->fields[i].type);
    }
    s->fields = f;
    return s;
}

/* The state uniforms of GLSL 1.20 §7.5 (glsl/builtin_vars.c declares them),
 * so sgl_glsl_state_uniform names are static. */
static const char *const state_names[] = {
    "gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix", "gl_TextureMatrix",
    "gl_NormalMatrix", "gl_ModelViewMatrixInverse", "gl_ProjectionMatrixInverse",
    "gl_ModelViewProjectionMatrixInverse", "gl_TextureMatrixInverse", "gl_ModelViewMatrixTranspose",
    "gl_ProjectionMatrixTranspose", "gl_ModelViewProjectionMatrixTranspose", "gl_TextureMatrixTranspose",
    "gl_ModelViewMatrixInverseTranspose", "gl_ProjectionMatrixInverseTranspose",
    "gl_ModelViewProjectionMatrixInverseTranspose", "gl_TextureMatrixInverseTranspose", "gl_NormalScale",
    "gl_DepthRange", "gl_ClipPlane", "gl_Point", "gl_FrontMaterial", "gl_BackMaterial", "gl_LightSource",
    "gl_LightModel", "gl_FrontLightModelProduct", "gl_BackLightModelProduct", "gl_FrontLightProduct",
    "gl_BackLightProduct", "gl_TextureEnvColor", "gl_EyePlaneS", "gl_EyePlaneT", "gl_EyePlaneR", "gl_EyePlaneQ",
    "gl_ObjectPlaneS", "gl_ObjectPlaneT", "gl_ObjectPlaneR", "gl_ObjectPlaneQ", "gl_Fog",
};

static const char *static_state_name(sgl_glsl_arena *a, const char *name)
{
    for (size_t i = 0; i < sizeof state_names / sizeof *state_names; i++)
        if (!strcmp(state_names[i], name))
            return state_names[i];
    return sgl_glsl_strdup(a, name, strlen(name));
}

static void *grow(sgl_linker *L, void *v, int *cap, int need, size_t size)
{
    if (need <= *cap)
        return v;
    int c = *cap ? *cap : 8;
    while (c < need)
        c *= 2;
    void *g = realloc(v, (size_t)c * size);
    if (!g) {
        L->oom = true;
        return NULL;
    }
    *cap = c;
    return g;
}

/* One uniform list for the program: the stages' UNIFORM variables merged
 * by name, user uniforms first (vertex stage first, declaration order),
 * then the built-in state. */
static void collect(sgl_linker *L)
{
    for (int pass = 0; pass < 2; pass++) {
        for (int st = 0; st < 2; st++) {
            sgl_link_stage *s = &L->stage[st];
            for (int i = 0; i < s->var_count; i++) {
                sgl_link_var *v = &s->vars[i];
                if (v->storage != SGL_GLSL_STORAGE_UNIFORM || v->builtin != (pass == 1))
                    continue;
                int k = 0;
                while (k < L->uniform_count && strcmp(L->uniforms[k].name, v->name))
                    k++;
                if (k == L->uniform_count) {
                    sgl_link_uniform *g = grow(L, L->uniforms, &L->uniform_cap, k + 1, sizeof *g);
                    if (!g)
                        return;
                    L->uniforms = g;
                    memset(&g[k], 0, sizeof g[k]);
                    g[k].name = v->name;
                    g[k].type = v->type;
                    g[k].builtin = v->builtin;
                    g[k].init = v->init;
                    g[k].sampler_base[0] = g[k].sampler_base[1] = -1;
                    L->uniform_count++;
                } else {
                    sgl_link_uniform *g = &L->uniforms[k];
                    char a[96], b[96];
                    /* GL 2.1 §2.15.3: a uniform both stages declare is one uniform. */
                    if (!sgl_link_types_match(g->type, v->type))
                        sgl_glsl_log_plain(L->log, "uniform `%s' declared as type `%s' and type `%s'", v->name,
                                           sgl_glsl_type_name(g->type, a, sizeof a),
                                           sgl_glsl_type_name(v->type, b, sizeof b));
                    else if (g->init && v->init && !sgl_glsl_const_equal(g->init, v->init))
                        sgl_glsl_log_plain(L->log, "initializers for uniform `%s' have differing values", v->name);
                    if (!g->init)
                        g->init = v->init;
                }
                /* A uniform with an initializer stays active unused, as
                 * Mesa keeps it: glGetUniformLocation finds it and the API
                 * can set it (piglit uniform-initializer *-set-by-api). */
                L->uniforms[k].read[st] |= v->read || v->init != NULL;
                if (v->read && v->used_elements > L->uniforms[k].used_elements)
                    L->uniforms[k].used_elements = v->used_elements;
                v->uniform = k;
            }
        }
    }
}

/* ---- the active uniform table ---- */

static void add_entry(sgl_linker *L, const char *name, const sgl_glsl_type *t, int size, uint32_t offset,
                      bool builtin)
{
    sgl_glsl_program *p = L->prog;
    int cap = p->uniform_count; /* grown one by one below: the table is small */
    sgl_glsl_uniform *u = realloc(p->uniforms, (size_t)(cap + 1) * sizeof *u);
    char *copy = strdup(name);
    if (!u || !copy) {
        if (u)
            p->uniforms = u;
        free(copy);
        L->oom = true;
        return;
    }
    p->uniforms = u;
    sgl_glsl_uniform *e = &u[p->uniform_count++];
    e->name = copy;
    e->gl_type = sgl_link_gl_type(t);
    e->size = size;
    e->offset = offset;
    e->elem_words = (uint32_t)sgl_glsl_type_components(t);
    e->location = -1;
    e->sampler = -1;
    e->builtin = builtin;
    if (builtin)
        return;
    void *loc = realloc(p->locations, (size_t)(p->location_count + size) * sizeof *p->locations);
    if (!loc) {
        L->oom = true;
        return;
    }
    p->locations = loc;
    e->location = p->location_count;
    for (int i = 0; i < size; i++) {
        p->locations[p->location_count + i].uniform = p->uniform_count - 1;
        p->locations[p->location_count + i].element = i;
    }
    p->location_count += size;
}

/* The leaves of a uniform of type t at block word `offset`, named from
 * `name` (the buffer holds the prefix; leaves append to it). */
static void add_leaves(sgl_linker *L, char *name, size_t cap, const sgl_glsl_type *t, uint32_t offset, bool builtin,
                       int elements)
{
    size_t len = strlen(name);
    if (t->base == SGL_GLSL_STRUCT) {
        for (int i = 0; i < t->field_count; i++) {
            snprintf(name + len, cap - len, ".%s", t->fields[i].name);
            add_leaves(L, name, cap, t->fields[i].type, offset + (uint32_t)sgl_glsl_type_field_offset(t, i), builtin,
                       0);
        }
    } else if (t->base == SGL_GLSL_ARRAY && t->elem->base == SGL_GLSL_STRUCT) {
        uint32_t n = (uint32_t)sgl_glsl_type_components(t->elem);
        for (int i = 0; i < t->length && (elements <= 0 || i < elements); i++) {
            snprintf(name + len, cap - len, "[%d]", i);
            add_leaves(L, name, cap, t->elem, offset + (uint32_t)i * n, builtin, 0);
        }
    } else if (t->base == SGL_GLSL_ARRAY) {
        snprintf(name + len, cap - len, "[0]");
        add_entry(L, name, t->elem, t->length, offset, builtin);
    } else {
        add_entry(L, name, t, 1, offset, builtin);
    }
    name[len] = '\0';
}

/* ---- samplers ---- */

/* Each sampler inside a uniform of type t at `offset`, in flattened order,
 * becomes a sampler of `stage`. */
static void add_samplers(sgl_linker *L, const sgl_glsl_type *t, uint32_t offset, int stage)
{
    sgl_glsl_program *p = L->prog;
    if (t->base == SGL_GLSL_SAMPLER) {
        sgl_glsl_sampler *s = realloc(p->samplers, (size_t)(p->sampler_count + 1) * sizeof *s);
        if (!s) {
            L->oom = true;
            return;
        }
        p->samplers = s;
        s[p->sampler_count].unit_word = offset;
        s[p->sampler_count].dim = t->sampler;
        s[p->sampler_count].stage = (sgl_glsl_stage)stage;
        p->sampler_count++;
    } else if (t->base == SGL_GLSL_ARRAY) {
        uint32_t n = (uint32_t)sgl_glsl_type_components(t->elem);
        for (int i = 0; i < t->length; i++)
            add_samplers(L, t->elem, offset + (uint32_t)i * n, stage);
    } else if (t->base == SGL_GLSL_STRUCT) {
        for (int i = 0; i < t->field_count; i++)
            add_samplers(L, t->fields[i].type, offset + (uint32_t)sgl_glsl_type_field_offset(t, i), stage);
    }
}

static int count_samplers(const sgl_glsl_type *t)
{
    if (t->base == SGL_GLSL_SAMPLER)
        return 1;
    if (t->base == SGL_GLSL_ARRAY)
        return t->length * count_samplers(t->elem);
    int n = 0;
    if (t->base == SGL_GLSL_STRUCT)
        for (int i = 0; i < t->field_count; i++)
            n += count_samplers(t->fields[i].type);
    return n;
}

/* ---- initial values (GLSL 1.20 §4.3.5: the initializer, else 0) ---- */

/* The base type of each component of t in flattened order (struct
 * initializers mix floats, ints and bools). */
static void component_bases(const sgl_glsl_type *t, sgl_glsl_base *out, int *n)
{
    if (t->base == SGL_GLSL_STRUCT) {
        for (int i = 0; i < t->field_count; i++)
            component_bases(t->fields[i].type, out, n);
    } else if (t->base == SGL_GLSL_ARRAY) {
        for (int i = 0; i < t->length; i++)
            component_bases(t->elem, out, n);
    } else {
        int k = sgl_glsl_type_components(t);
        for (int i = 0; i < k; i++)
            out[(*n)++] = t->base;
    }
}

static void store_initializer(sgl_linker *L, uint32_t offset, const sgl_glsl_const *c)
{
    int n = sgl_glsl_type_components(c->type), k = 0;
    sgl_glsl_base *bases = malloc((size_t)(n ? n : 1) * sizeof *bases);
    if (!bases) {
        L->oom = true;
        return;
    }
    component_bases(c->type, bases, &k);
    for (int i = 0; i < n; i++) {
        sgl_glsl_scalar s = c->v[i];
        uint32_t w;
        if (bases[i] == SGL_GLSL_FLOAT)
            memcpy(&w, &s.f, sizeof w);
        else if (bases[i] == SGL_GLSL_BOOL)
            w = s.b ? 1u : 0u;
        else
            w = (uint32_t)s.i;
        L->prog->block[offset + (uint32_t)i] = w;
    }
    free(bases);
}

/* ---- the whole layout ---- */

void sgl_link_uniforms(sgl_linker *L)
{
    sgl_glsl_program *p = L->prog;
    collect(L);
    if (L->oom || L->log->errors)
        return;
    uint32_t words = 0;
    for (int k = 0; k < L->uniform_count; k++) {
        L->uniforms[k].offset = words;
        words += (uint32_t)sgl_glsl_type_components(L->uniforms[k].type);
    }
    p->block_words = words;
    p->block = calloc(words ? words : 1, sizeof *p->block);
    if (!p->block) {
        L->oom = true;
        return;
    }

    /* Limits per stage (GL 2.1 table 6.37): components of the uniforms
     * the stage uses, its samplers. */
    const sgl_glsl_limits *lim = &L->limits;
    const int max_components[2] = {lim->max_vertex_uniform_components, lim->max_fragment_uniform_components};
    const int max_samplers[2] = {lim->max_vertex_texture_image_units, lim->max_texture_image_units};
    int total_samplers = 0;
    for (int st = 0; st < 2; st++) {
        int comps = 0, samplers = 0;
        for (int k = 0; k < L->uniform_count; k++) {
            if (!L->uniforms[k].read[st])
                continue;
            int s = count_samplers(L->uniforms[k].type);
            samplers += s;
            comps += sgl_glsl_type_components(L->uniforms[k].type) - s;
        }
        if (comps > max_components[st])
            sgl_glsl_log_plain(L->log, "too many %s shader uniform components: %d (at most %d)",
                               sgl_link_stage_name(st), comps, max_components[st]);
        if (samplers > max_samplers[st])
            sgl_glsl_log_plain(L->log, "too many %s shader texture samplers: %d (at most %d)",
                               sgl_link_stage_name(st), samplers, max_samplers[st]);
        total_samplers += samplers;
    }
    if (total_samplers > lim->max_combined_texture_image_units)
        sgl_glsl_log_plain(L->log, "too many texture samplers in the program: %d (at most %d combined)",
                           total_samplers, lim->max_combined_texture_image_units);
    if (L->log->errors)
        return;

    char name[512];
    for (int k = 0; k < L->uniform_count && !L->oom; k++) {
        sgl_link_uniform *g = &L->uniforms[k];
        if (g->init)
            store_initializer(L, g->offset, g->init);
        if (!g->read[0] && !g->read[1])
            continue; /* not active: no location, not listed (GL 2.1 §2.15.3) */
        int first = p->uniform_count;
        snprintf(name, sizeof name, "%s", g->name);
        /* the built-in state arrays of structs (gl_LightSource...): the
         * elements used, as Mesa lists them (piglit getuniform-03) */
        add_leaves(L, name, sizeof name, g->type, g->offset, g->builtin, g->builtin ? g->used_elements : 0);
        for (int st = 0; st < 2 && !L->oom; st++) {
            if (!g->read[st] || !sgl_glsl_type_contains_sampler(g->type))
                continue;
            g->sampler_base[st] = p->sampler_count;
            add_samplers(L, g->type, g->offset, st);
        }
        /* each sampler leaf's first sampler index (the first stage's) */
        int base = g->sampler_base[0] >= 0 ? g->sampler_base[0] : g->sampler_base[1];
        for (int e = first; e < p->uniform_count && base >= 0; e++) {
            sgl_glsl_uniform *u = &p->uniforms[e];
            if (u->gl_type < GL_SAMPLER_1D || u->gl_type > GL_SAMPLER_2D_RECT_SHADOW_ARB)
                continue;
            for (int s = base; s < p->sampler_count; s++)
                if (p->samplers[s].unit_word == u->offset) {
                    u->sampler = s;
                    break;
                }
        }
        if (g->builtin) {
            sgl_glsl_state_uniform *s = realloc(p->state, (size_t)(p->state_count + 1) * sizeof *s);
            if (!s) {
                L->oom = true;
                break;
            }
            p->state = s;
            s[p->state_count].name = static_state_name(L->arena, g->name);
            s[p->state_count].type = keep_type(L->arena, g->type);
            s[p->state_count].offset = g->offset;
            s[p->state_count].words = (uint32_t)sgl_glsl_type_components(g->type);
            p->state_count++;
        }
    }

    /* lowering's bindings */
    for (int st = 0; st < 2; st++) {
        sgl_link_stage *s = &L->stage[st];
        for (int i = 0; i < s->var_count; i++) {
            sgl_link_var *v = &s->vars[i];
            if (v->uniform < 0)
                continue;
            v->bind.kind = SGL_GLSL_BIND_UNIFORM;
            v->bind.base = L->uniforms[v->uniform].offset;
            v->bind.sampler = L->uniforms[v->uniform].sampler_base[st];
            v->bound = true;
        }
    }
}
