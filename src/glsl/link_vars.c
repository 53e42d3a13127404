/* The global variables of one stage, gathered over its shader objects
 * (GLSL 1.20 §4.3: globals of the same name in shaders of one stage are
 * one variable, and must agree in type and qualifiers; uniforms' and
 * consts' initializers must agree in value), and the answers to
 * lowering's "where does this variable live" (glsl/program.h,
 * sgl_glsl_binding). */
#include <stdlib.h>
#include <string.h>

#include "glsl/link_internal.h"

/* Types declared in different shaders are different objects: structs match
 * by name and members (§4.1.8 requires the same name and members across
 * shaders), arrays by element type and size. */
bool sgl_link_types_match(const sgl_glsl_type *a, const sgl_glsl_type *b)
{
    if (a == b)
        return true;
    if (a->base != b->base)
        return false;
    switch (a->base) {
    case SGL_GLSL_ARRAY:
        return a->length == b->length && sgl_link_types_match(a->elem, b->elem);
    case SGL_GLSL_STRUCT:
        if (strcmp(a->name, b->name) || a->field_count != b->field_count)
            return false;
        for (int i = 0; i < a->field_count; i++)
            if (strcmp(a->fields[i].name, b->fields[i].name) ||
                !sgl_link_types_match(a->fields[i].type, b->fields[i].type))
                return false;
        return true;
    case SGL_GLSL_SAMPLER:
        return a->sampler == b->sampler;
    default:
        return a->cols == b->cols && a->rows == b->rows;
    }
}

/* Implicitly sized arrays (§4.1.9: "float a[];" indexed by constants)
 * take their size from the largest index any shader of the stage uses. */
static bool implicitly_sized(const sgl_glsl_type *t) { return t->base == SGL_GLSL_ARRAY && t->length == 0; }

static const char *storage_name(sgl_glsl_storage s)
{
    switch (s) {
    case SGL_GLSL_STORAGE_CONST: return "const";
    case SGL_GLSL_STORAGE_ATTRIBUTE: return "attribute";
    case SGL_GLSL_STORAGE_UNIFORM: return "uniform";
    case SGL_GLSL_STORAGE_VARYING: return "varying";
    case SGL_GLSL_STORAGE_FRAG_OUT: return "out";
    default: return "global variable";
    }
}

sgl_link_var *sgl_link_find_var(sgl_link_stage *s, const char *name)
{
    for (int i = 0; i < s->var_count; i++)
        if (!strcmp(s->vars[i].name, name))
            return &s->vars[i];
    return NULL;
}

static sgl_link_var *add_var(sgl_linker *L, sgl_link_stage *s)
{
    if (s->var_count == s->var_cap) {
        int cap = s->var_cap ? 2 * s->var_cap : 16;
        sgl_link_var *v = realloc(s->vars, (size_t)cap * sizeof *v);
        if (!v) {
            L->oom = true;
            return NULL;
        }
        s->vars = v;
        s->var_cap = cap;
    }
    sgl_link_var *v = &s->vars[s->var_count++];
    memset(v, 0, sizeof *v);
    v->uniform = -1;
    v->max_index = -1;
    v->location = -1;
    return v;
}

static void merge(sgl_linker *L, sgl_link_stage *s, const sgl_glsl_var *var, const sgl_glsl_expr *init)
{
    const sgl_glsl_const *value = init ? init->value : NULL;
    sgl_link_var *v = sgl_link_find_var(s, var->name);
    if (!v) {
        v = add_var(L, s);
        if (!v)
            return;
        v->name = var->name;
        v->type = var->type;
        v->storage = var->storage;
        v->builtin = var->builtin;
        v->location = var->location;
        v->init = value;
    } else {
        char a[96], b[96];
        bool unsized = implicitly_sized(v->type) || implicitly_sized(var->type);
        if (unsized ? v->type->base != var->type->base || !sgl_link_types_match(v->type->elem, var->type->elem)
                    : !sgl_link_types_match(v->type, var->type)) {
            sgl_glsl_log_plain(L->log, "%s `%s' declared as type `%s' and type `%s'", storage_name(var->storage),
                               var->name, sgl_glsl_type_name(v->type, a, sizeof a),
                               sgl_glsl_type_name(var->type, b, sizeof b));
            return;
        }
        if (unsized && implicitly_sized(v->type))
            v->type = var->type; /* an explicit size wins */
        if (v->storage != var->storage) {
            sgl_glsl_log_plain(L->log, "`%s' declared as %s and as %s", var->name, storage_name(v->storage),
                               storage_name(var->storage));
            return;
        }
        if (var->location != v->location && var->location >= 0) {
            if (v->location >= 0)
                sgl_glsl_log_plain(L->log, "`%s' declared with different locations", var->name);
            v->location = var->location;
        }
        /* 1.20 §4.3.5: uniform initializers must agree; so must consts'. */
        if (value && v->init && !sgl_glsl_const_equal(value, v->init))
            sgl_glsl_log_plain(L->log, "initializers for %s `%s' have differing values", storage_name(v->storage),
                               var->name);
        if (value && !v->init)
            v->init = value;
    }
    v->read |= var->read;
    v->written |= var->written;
    v->invariant |= var->invariant;
    if (var->max_index > v->max_index)
        v->max_index = var->max_index;
    if (var->used_elements > v->used_elements)
        v->used_elements = var->used_elements;
}

void sgl_link_gather_vars(sgl_linker *L, int stage)
{
    sgl_link_stage *s = &L->stage[stage];
    for (int k = 0; k < s->count; k++) {
        const sgl_glsl_unit *u = s->shaders[k]->unit;
        for (int i = 0; i < u->global_count; i++) {
            const sgl_glsl_var *var = u->globals[i].var;
            if (!var || var->builtin)
                continue;
            merge(L, s, var, u->globals[i].init);
            /* 1.20 §4.6.1: after #pragma STDGL invariant(all) the shader's
             * outputs are invariant (the vertex shader's varyings) */
            if (u->invariant_all && stage == SGL_GLSL_STAGE_VERTEX && var->storage == SGL_GLSL_STORAGE_VARYING) {
                sgl_link_var *v = sgl_link_find_var(s, var->name);
                if (v)
                    v->invariant = true;
            }
        }
        for (int i = 0; i < u->builtin_var_count; i++)
            merge(L, s, u->builtin_vars[i], NULL);
    }
    /* Implicitly sized arrays: as large as the largest constant index. */
    for (int i = 0; i < s->var_count; i++) {
        sgl_link_var *v = &s->vars[i];
        if (implicitly_sized(v->type))
            v->type = sgl_glsl_type_array(L->arena, v->type->elem, v->max_index + 1 > 0 ? v->max_index + 1 : 1);
    }
}

/* ---- lowering's questions ---- */

bool sgl_link_bind(void *user, const sgl_glsl_var *var, sgl_glsl_binding *out)
{
    sgl_link_stage *s = user;
    sgl_link_var *v = var->global ? sgl_link_find_var(s, var->name) : NULL;
    if (!v || !v->bound)
        return false;
    *out = v->bind;
    return true;
}

bool sgl_link_bind_name(void *user, const char *name, sgl_glsl_binding *out, const sgl_glsl_type **type)
{
    sgl_link_stage *s = user;
    sgl_link_var *v = sgl_link_find_var(s, name);
    if (!v || !v->bound)
        return false;
    *out = v->bind;
    *type = v->type;
    return true;
}

/* A built-in variable a stage reads without naming it (ftransform's
 * gl_ModelViewProjectionMatrix and gl_Vertex, glsl/program.h bind_name). */
void sgl_link_add_builtin(sgl_linker *L, int stage, const char *name, const sgl_glsl_type *type,
                          sgl_glsl_storage storage)
{
    sgl_link_stage *s = &L->stage[stage];
    sgl_link_var *v = sgl_link_find_var(s, name);
    if (!v) {
        v = add_var(L, s);
        if (!v)
            return;
        v->name = name;
        v->type = type;
        v->storage = storage;
        v->builtin = true;
    }
    v->read = true;
}
