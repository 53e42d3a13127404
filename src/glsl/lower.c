/* Lowering (glsl/program.h's sgl_glsl_lower): the typed tree of one stage
 * into an sgl_ir_program. This file holds the state, the storage of
 * variables (bound through the linker's callbacks), errors and the entry:
 * global initializers of every shader in order, then main. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/lower_internal.h"

/* ---- memory and the pointer map ---- */

void *sgl_lower_alloc(sgl_lower *L, size_t size)
{
    return sgl_glsl_alloc(&L->arena, size ? size : 1);
}

sgl_ir_reg *sgl_lower_regs(sgl_lower *L, uint32_t n)
{
    sgl_ir_reg *r = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *r);
    for (uint32_t i = 0; i < n; i++)
        r[i] = SGL_IR_NOREG;
    return r;
}

static uint32_t hash_ptr(const void *p)
{
    uint64_t x = (uint64_t)(uintptr_t)p;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    return (uint32_t)x;
}

void *sgl_lower_map_get(const sgl_lower_map *m, const void *key)
{
    if (!m->cap)
        return NULL;
    for (uint32_t i = hash_ptr(key) & (m->cap - 1);; i = (i + 1) & (m->cap - 1)) {
        if (!m->e[i].key)
            return NULL;
        if (m->e[i].key == key)
            return m->e[i].value;
    }
}

void sgl_lower_map_put(sgl_lower *L, sgl_lower_map *m, const void *key, void *value)
{
    if ((m->used + 1) * 2 > m->cap) {
        uint32_t cap = m->cap ? m->cap * 2 : 64;
        sgl_lower_map_entry *e = sgl_lower_alloc(L, cap * sizeof *e);
        for (uint32_t k = 0; k < m->cap; k++)
            if (m->e[k].key)
                for (uint32_t i = hash_ptr(m->e[k].key) & (cap - 1);; i = (i + 1) & (cap - 1))
                    if (!e[i].key) {
                        e[i] = m->e[k];
                        break;
                    }
        m->e = e;
        m->cap = cap;
    }
    for (uint32_t i = hash_ptr(key) & (m->cap - 1);; i = (i + 1) & (m->cap - 1)) {
        if (m->e[i].key == key) {
            m->e[i].value = value;
            return;
        }
        if (!m->e[i].key) {
            m->e[i].key = key;
            m->e[i].value = value;
            m->used++;
            return;
        }
    }
}

/* ---- errors and the builder ---- */

void sgl_lower_error(sgl_lower *L, const char *fmt, ...)
{
    if (L->errors++ == 0) {
        char msg[512];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, sizeof msg, fmt, ap);
        va_end(ap);
        sgl_glsl_log_plain(L->log, "%s", msg);
    }
}

bool sgl_lower_failed(const sgl_lower *L)
{
    return L->errors || L->builder_failed || L->arena.failed;
}

sgl_ir_reg sgl_lower_check(sgl_lower *L, sgl_ir_reg r)
{
    if (r == SGL_IR_NOREG)
        L->builder_failed = true;
    return r;
}

sgl_ir_reg sgl_lower_op1(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a)
{
    return sgl_lower_check(L, sgl_ir_op1(L->b, op, a));
}
sgl_ir_reg sgl_lower_op2(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg b)
{
    return sgl_lower_check(L, sgl_ir_op2(L->b, op, a, b));
}
sgl_ir_reg sgl_lower_op3(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg b, sgl_ir_reg c)
{
    return sgl_lower_check(L, sgl_ir_op3(L->b, op, a, b, c));
}
sgl_ir_reg sgl_lower_temp(sgl_lower *L, sgl_ir_type t)
{
    return sgl_lower_check(L, sgl_ir_temp(L->b, t));
}

sgl_ir_builder *sgl_lower_builder(sgl_lower *L) { return L->b; }
sgl_glsl_stage sgl_lower_stage(const sgl_lower *L) { return L->rq->stage; }

/* ---- types and values ---- */

sgl_ir_type sgl_lower_ir_type(sgl_glsl_base base)
{
    return base == SGL_GLSL_INT ? SGL_IR_INT : base == SGL_GLSL_BOOL ? SGL_IR_BOOL : SGL_IR_FLOAT;
}

static void flatten_into(const sgl_glsl_type *t, uint8_t *out, uint32_t *k)
{
    switch (t->base) {
    case SGL_GLSL_FLOAT:
    case SGL_GLSL_INT:
    case SGL_GLSL_BOOL:
        for (int i = 0; i < t->cols * t->rows; i++)
            out[(*k)++] = (uint8_t)sgl_lower_ir_type(t->base);
        break;
    case SGL_GLSL_SAMPLER:
        out[(*k)++] = SGL_LOWER_SAMPLER;
        break;
    case SGL_GLSL_ARRAY:
        for (int i = 0; i < t->length; i++)
            flatten_into(t->elem, out, k);
        break;
    case SGL_GLSL_STRUCT:
        for (int i = 0; i < t->field_count; i++)
            flatten_into(t->fields[i].type, out, k);
        break;
    default:
        break;
    }
}

uint8_t *sgl_lower_flatten(sgl_lower *L, const sgl_glsl_type *t, uint32_t *n)
{
    *n = (uint32_t)sgl_glsl_type_components(t);
    uint8_t *c = sgl_lower_alloc(L, *n);
    uint32_t k = 0;
    flatten_into(t, c, &k);
    return c;
}

void sgl_lower_value_init(sgl_lower *L, sgl_lower_value *v, const sgl_glsl_type *t)
{
    v->type = t;
    v->n = (uint32_t)sgl_glsl_type_components(t);
    v->reg = sgl_lower_regs(L, v->n);
    v->sampler = -1;
    v->samplers = NULL;
    v->sampler_count = 0;
    v->sampler_index = SGL_IR_NOREG;
}

void sgl_lower_const(sgl_lower *L, const sgl_glsl_const *c, sgl_lower_value *out)
{
    sgl_lower_value_init(L, out, c->type);
    uint32_t n;
    uint8_t *ct = sgl_lower_flatten(L, c->type, &n);
    for (uint32_t k = 0; k < n; k++) {
        switch (ct[k]) {
        case SGL_IR_FLOAT: out->reg[k] = sgl_ir_const_f(L->b, c->v[k].f); break;
        case SGL_IR_INT: out->reg[k] = sgl_ir_const_i(L->b, c->v[k].i); break;
        case SGL_IR_BOOL: out->reg[k] = sgl_ir_const_b(L->b, c->v[k].b); break;
        default: out->reg[k] = (sgl_ir_reg)c->v[k].i; break; /* a sampler: never folded, kept whole */
        }
        if (ct[k] != SGL_LOWER_SAMPLER)
            sgl_lower_check(L, out->reg[k]);
    }
}

void sgl_lower_copy(sgl_lower *L, const sgl_lower_value *v, sgl_lower_value *out)
{
    sgl_lower_value_init(L, out, v->type);
    out->sampler = v->sampler;
    out->samplers = v->samplers;
    out->sampler_count = v->sampler_count;
    out->sampler_index = v->sampler_index;
    uint32_t n;
    uint8_t *ct = sgl_lower_flatten(L, v->type, &n);
    for (uint32_t k = 0; k < n && k < v->n; k++) {
        if (ct[k] == SGL_LOWER_SAMPLER) {
            out->reg[k] = v->reg[k];
            continue;
        }
        out->reg[k] = sgl_lower_temp(L, (sgl_ir_type)ct[k]);
        sgl_ir_mov(L->b, out->reg[k], v->reg[k]);
    }
}

/* ---- variables ---- */

/* The size a use of an unsized array gives it (-1: none). */
static int used_size(const sgl_glsl_var *v)
{
    if (v->type->base != SGL_GLSL_ARRAY)
        return -1;
    return v->type->length ? v->type->length : v->max_index + 1;
}

/* A type whose unsized arrays (built-ins like gl_TexCoord, or `float a[];`)
 * take the size their uses gave them: for a global, the largest over the
 * stage's shaders (a declared size wins), as the linker sizes it. */
const sgl_glsl_type *sgl_lower_sized_type(sgl_lower *L, const sgl_glsl_var *v)
{
    const sgl_glsl_type *t = v->type;
    if (t->base != SGL_GLSL_ARRAY || t->length)
        return t;
    int size = used_size(v);
    for (int s = 0; v->global && s < L->rq->shader_count; s++) {
        const sgl_glsl_unit *u = L->rq->shaders[s] ? L->rq->shaders[s]->unit : NULL;
        for (int i = 0; u && i < u->global_count + u->builtin_var_count; i++) {
            const sgl_glsl_var *o = i < u->global_count ? u->globals[i].var : u->builtin_vars[i - u->global_count];
            if (!o || o == v || strcmp(o->name, v->name) || o->type->base != SGL_GLSL_ARRAY)
                continue;
            if (o->type->length) {
                size = o->type->length;
                return sgl_glsl_type_array(&L->arena, t->elem, size);
            }
            if (used_size(o) > size)
                size = used_size(o);
        }
    }
    return sgl_glsl_type_array(&L->arena, t->elem, size > 0 ? size : 1);
}

static sgl_lower_var *new_var(sgl_lower *L, const sgl_glsl_type *t, sgl_lower_var_kind kind)
{
    sgl_lower_var *v = sgl_lower_alloc(L, sizeof *v);
    v->type = t;
    v->kind = kind;
    v->ctype = sgl_lower_flatten(L, t, &v->n);
    v->reg = sgl_lower_regs(L, v->n);
    return v;
}

static bool has_sampler_comp(const sgl_lower_var *v)
{
    for (uint32_t k = 0; k < v->n; k++)
        if (v->ctype[k] == SGL_LOWER_SAMPLER)
            return true;
    return false;
}

sgl_lower_var *sgl_lower_new_local(sgl_lower *L, const sgl_glsl_type *t, bool indexed)
{
    sgl_lower_var *v = new_var(L, t, SGL_LOWER_VAR_REGS);
    bool array = indexed || sgl_glsl_type_contains_array(t);
    bool samplers = has_sampler_comp(v);
    for (uint32_t k = 0; k < v->n; k++) {
        if (v->ctype[k] == SGL_LOWER_SAMPLER)
            continue; /* filled by the parameter binding */
        /* zero-started temps for what LOAD_INDEX/STORE_INDEX reach: the
         * builder cannot follow which element a lane wrote */
        v->reg[k] = array && !samplers ? sgl_lower_check(L, sgl_ir_temp_array(L->b, (sgl_ir_type)v->ctype[k], 1))
                                       : sgl_lower_temp(L, (sgl_ir_type)v->ctype[k]);
    }
    v->consecutive = array && !samplers && !sgl_lower_failed(L);
    for (uint32_t k = 1; v->consecutive && k < v->n; k++)
        v->consecutive = v->reg[k] == v->reg[0] + k;
    return v;
}

sgl_lower_var *sgl_lower_wrap_value(sgl_lower *L, const sgl_lower_value *val)
{
    sgl_lower_var *v = new_var(L, val->type, SGL_LOWER_VAR_REGS);
    for (uint32_t k = 0; k < v->n && k < val->n; k++)
        v->reg[k] = val->reg[k];
    v->samplers = val->samplers;
    v->sampler_count = val->sampler_count;
    v->sampler_index = val->sampler_index;
    return v;
}

/* Sampler components of a uniform: the binding's first index, counted on
 * in flattened order. */
static void number_samplers(sgl_lower_var *v, int first)
{
    int next = first;
    for (uint32_t k = 0; k < v->n; k++)
        if (v->ctype[k] == SGL_LOWER_SAMPLER)
            v->reg[k] = next >= 0 ? (sgl_ir_reg)next++ : 0;
}

static sgl_lower_var *bound_var(sgl_lower *L, const sgl_glsl_type *t, const sgl_glsl_binding *bind, bool indexed)
{
    sgl_lower_var *v;
    switch (bind->kind) {
    case SGL_GLSL_BIND_UNIFORM:
        v = new_var(L, t, SGL_LOWER_VAR_UNIFORM);
        number_samplers(v, bind->sampler);
        break;
    case SGL_GLSL_BIND_INPUT:
    case SGL_GLSL_BIND_OUTPUT:
        v = new_var(L, t, SGL_LOWER_VAR_SLOTS);
        v->output = bind->kind == SGL_GLSL_BIND_OUTPUT;
        number_samplers(v, bind->sampler);
        break;
    default:
        v = sgl_lower_new_local(L, t, indexed);
        break;
    }
    v->bind = *bind;
    return v;
}

static void add_global(sgl_lower *L, sgl_lower_var *v)
{
    if (L->global_count == L->global_cap) {
        int cap = L->global_cap ? L->global_cap * 2 : 32;
        sgl_lower_var **g = sgl_lower_alloc(L, (size_t)cap * sizeof *g);
        if (L->global_count)
            memcpy(g, L->globals, (size_t)L->global_count * sizeof *g);
        L->globals = g;
        L->global_cap = cap;
    }
    L->globals[L->global_count++] = v;
}

static sgl_lower_var *global_by_name(sgl_lower *L, const char *name)
{
    for (int i = 0; i < L->global_count; i++)
        if (!strcmp(L->globals[i]->name, name))
            return L->globals[i];
    return NULL;
}

sgl_lower_var *sgl_lower_lookup(sgl_lower *L, const sgl_glsl_var *v)
{
    sgl_lower_var *lv = sgl_lower_map_get(&L->vars, v);
    if (lv)
        return lv;
    if (!v->global) {
        /* a local used before the lowering saw its declaration (cannot
         * happen in a checked tree; a constant's value stands in) */
        if (v->value) {
            sgl_lower_value c;
            sgl_lower_const(L, v->value, &c);
            lv = sgl_lower_wrap_value(L, &c);
        } else {
            lv = sgl_lower_new_local(L, sgl_lower_sized_type(L, v), false);
        }
        sgl_lower_map_put(L, &L->vars, v, lv);
        return lv;
    }
    /* The same global declared in several shaders of the stage is one
     * variable (GLSL 1.20 §4.3). */
    lv = global_by_name(L, v->name);
    if (!lv) {
        sgl_glsl_binding bind = {.kind = SGL_GLSL_BIND_TEMP, .sampler = -1};
        if (!L->rq->bind || !L->rq->bind(L->rq->user, v, &bind)) {
            sgl_lower_error(L, "no storage for the variable `%s'", v->name);
            bind.kind = SGL_GLSL_BIND_TEMP;
        }
        bool indexed = sgl_lower_map_get(&L->dyn_indexed, v) != NULL;
        if (bind.kind == SGL_GLSL_BIND_TEMP && v->storage == SGL_GLSL_STORAGE_CONST && v->value) {
            sgl_lower_value c;
            sgl_lower_const(L, v->value, &c);
            lv = sgl_lower_wrap_value(L, &c);
        } else {
            lv = bound_var(L, sgl_lower_sized_type(L, v), &bind, indexed);
        }
        lv->name = v->name;
        add_global(L, lv);
    }
    sgl_lower_map_put(L, &L->vars, v, lv);
    return lv;
}

bool sgl_lower_builtin_var(sgl_lower *L, const char *name, sgl_lower_value *out)
{
    sgl_lower_var *v = global_by_name(L, name);
    if (!v) {
        sgl_glsl_binding bind = {.kind = SGL_GLSL_BIND_TEMP, .sampler = -1};
        const sgl_glsl_type *type = NULL;
        if (!L->rq->bind_name || !L->rq->bind_name(L->rq->user, name, &bind, &type) || !type) {
            sgl_lower_error(L, "no storage for the built-in variable `%s'", name);
            return false;
        }
        v = bound_var(L, type, &bind, false);
        v->name = name;
        add_global(L, v);
    }
    sgl_lower_lval lv;
    sgl_lower_lval_whole(L, v, &lv);
    sgl_lower_read(L, &lv, out);
    return !sgl_lower_failed(L);
}

/* ---- the entry ---- */

static void scan_function(sgl_lower *L, const sgl_glsl_function *fn)
{
    if (fn && fn->body)
        sgl_lower_scan_stmt(L, fn->body);
}

static void global_initializers(sgl_lower *L)
{
    for (int s = 0; s < L->rq->shader_count && !sgl_lower_failed(L); s++) {
        const sgl_glsl_shader *sh = L->rq->shaders[s];
        if (!sh || !sh->unit)
            continue;
        for (int g = 0; g < sh->unit->global_count && !sgl_lower_failed(L); g++) {
            const sgl_glsl_global *gl = &sh->unit->globals[g];
            /* uniforms' initializers are the linker's (their block words) */
            if (!gl->var || !gl->init || gl->var->storage == SGL_GLSL_STORAGE_UNIFORM)
                continue;
            if (gl->var->storage == SGL_GLSL_STORAGE_CONST && gl->var->value)
                continue; /* every use is the folded value */
            sgl_lower_var *v = sgl_lower_lookup(L, gl->var);
            sgl_lower_value val;
            sgl_lower_expr(L, gl->init, &val);
            sgl_lower_lval lv;
            sgl_lower_lval_whole(L, v, &lv);
            sgl_lower_write(L, &lv, &val);
        }
    }
}

sgl_ir_program *sgl_glsl_lower(const sgl_glsl_lower_request *rq, sgl_glsl_log *log)
{
    sgl_lower L0 = {0}, *L = &L0;
    L->rq = rq;
    L->log = log;
    if (!rq->main_fn || !rq->main_fn->body) {
        sgl_glsl_log_plain(log, "the %s shader has no main()",
                           rq->stage == SGL_GLSL_STAGE_VERTEX ? "vertex" : "fragment");
        return NULL;
    }
    L->b = sgl_ir_builder_create(rq->stage);
    if (!L->b) {
        sgl_glsl_log_plain(log, "out of memory");
        return NULL;
    }
    /* which variables a run-time index reaches (they get array temps) */
    for (int s = 0; s < rq->shader_count; s++) {
        const sgl_glsl_shader *sh = rq->shaders[s];
        if (!sh || !sh->unit)
            continue;
        for (int g = 0; g < sh->unit->global_count; g++) {
            if (sh->unit->globals[g].init)
                sgl_lower_scan_expr(L, sh->unit->globals[g].init);
            scan_function(L, sh->unit->globals[g].fn);
        }
    }
    global_initializers(L);
    sgl_lower_fn main_ctx = {.fn = rq->main_fn, .is_main = true, .returned = SGL_IR_NOREG};
    if (!sgl_lower_failed(L))
        sgl_lower_function_body(L, &main_ctx, rq->main_fn->body);
    sgl_ir_program *p = NULL;
    if (!L->errors) {
        const char *err = NULL;
        p = sgl_ir_finish(L->b, &err);
        L->b = NULL;
        if (!p)
            sgl_glsl_log_plain(log, "the %s shader is too complex to run: %s",
                               rq->stage == SGL_GLSL_STAGE_VERTEX ? "vertex" : "fragment", err ? err : "?");
        else if (L->arena.failed) {
            sgl_ir_program_free(p);
            p = NULL;
            sgl_glsl_log_plain(log, "out of memory");
        }
    }
    if (L->b)
        sgl_ir_builder_destroy(L->b);
    sgl_glsl_arena_free(&L->arena);
    return p;
}
