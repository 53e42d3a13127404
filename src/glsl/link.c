/* The GLSL program linker (OpenGL 2.1 §2.15.2 "Program Objects", GLSL 1.20
 * §4.3 and §6.1): the compiled shaders of a program become one
 * sgl_glsl_program (glsl/program.h).
 *
 *   1. Shaders are grouped by stage; a stage without shaders is done by
 *      fixed function.
 *   2. Per stage: exactly one main; every function called from main is
 *      defined in some shader of the stage (a prototype resolves to the
 *      definition of the same name and parameter types); no recursion.
 *   3. Per stage, the global variables of its shaders are merged by name
 *      (link_vars.c); then the uniforms of both stages (link_uniforms.c),
 *      the attributes, varyings and outputs (link_inout.c) are laid out.
 *   4. Lowering (glsl/lower.c) turns each stage into IR, asking where the
 *      variables live and which definition a prototype names.
 * Errors go to the log as "error: ..." lines (Mesa's link log format);
 * any error fails the link. */
#include <stdlib.h>
#include <string.h>

#include "glsl/link_internal.h"

/* The program and the arena holding the types it keeps. */
typedef struct linked_program {
    sgl_glsl_program pub;
    sgl_glsl_arena arena;
} linked_program;

static void program_free(sgl_glsl_program *p)
{
    for (int i = 0; i < 2; i++)
        sgl_ir_program_free(p->ir[i]);
    free(p->block);
    for (int i = 0; i < p->uniform_count; i++)
        free(p->uniforms[i].name);
    free(p->uniforms);
    free(p->locations);
    free(p->state);
    free(p->samplers);
    for (int i = 0; i < p->attribute_count; i++)
        free(p->attributes[i].name);
    free(p->attributes);
    linked_program *lp = (linked_program *)p;
    sgl_glsl_arena_free(&lp->arena);
    free(lp);
}

sgl_glsl_program *sgl_glsl_program_ref(sgl_glsl_program *p)
{
    if (p)
        __atomic_add_fetch(&p->refcount, 1, __ATOMIC_ACQ_REL);
    return p;
}

void sgl_glsl_program_unref(sgl_glsl_program *p)
{
    if (p && __atomic_sub_fetch(&p->refcount, 1, __ATOMIC_ACQ_REL) == 0)
        program_free(p);
}

/* ---- functions (GLSL 1.20 §6.1) ---- */

typedef struct fn_table {
    const sgl_glsl_function **fn;
    int count;
} fn_table;

static bool same_signature(const sgl_glsl_function *a, const sgl_glsl_function *b)
{
    if (strcmp(a->name, b->name) || a->param_count != b->param_count)
        return false;
    for (int i = 0; i < a->param_count; i++)
        if (!sgl_link_types_match(a->params[i]->type, b->params[i]->type))
            return false;
    return true;
}

static const sgl_glsl_function *resolve_in(const sgl_link_stage *s, const sgl_glsl_function *fn)
{
    if (fn->defined)
        return fn;
    for (int k = 0; k < s->count; k++) {
        const sgl_glsl_unit *u = s->shaders[k]->unit;
        for (int i = 0; i < u->function_count; i++) {
            const sgl_glsl_function *f = u->functions[i];
            if (f->defined && same_signature(f, fn))
                return f;
        }
    }
    return NULL;
}

static const sgl_glsl_function *resolve(void *user, const sgl_glsl_function *fn)
{
    return resolve_in(user, fn);
}

static int index_of(const fn_table *t, const sgl_glsl_function *f)
{
    for (int i = 0; i < t->count; i++)
        if (t->fn[i] == f)
            return i;
    return -1;
}

/* From main, depth first over the resolved call graph with an explicit
 * path (fuzzed shaders cannot overflow the stack): undefined callees and
 * cycles are errors. reached[i] is set for the functions main reaches. */
static void walk_calls(sgl_linker *L, sgl_link_stage *s, const fn_table *t, char *reached)
{
    int n = t->count;
    int *stack = malloc((size_t)(n + 1) * sizeof *stack), *edge = malloc((size_t)(n + 1) * sizeof *edge);
    char *state = calloc((size_t)n + 1, 1);
    if (!stack || !edge || !state) {
        L->oom = true;
        goto out;
    }
    int top = 0, start = index_of(t, s->main_fn);
    stack[0] = start;
    edge[0] = 0;
    state[start] = 1;
    reached[start] = 1;
    while (top >= 0) {
        const sgl_glsl_function *f = t->fn[stack[top]];
        if (edge[top] >= f->callee_count) {
            state[stack[top--]] = 2;
            continue;
        }
        const sgl_glsl_function *callee = f->callees[edge[top]++];
        const sgl_glsl_function *g = resolve_in(s, callee);
        if (!g) {
            sgl_glsl_log_plain(L->log, "function `%s' is called but never defined", callee->name);
            continue;
        }
        int gi = index_of(t, g);
        if (gi < 0 || state[gi] == 2)
            continue;
        if (state[gi] == 1) {
            sgl_glsl_log_plain(L->log, "function `%s' is recursive (GLSL 1.20 §6.1)", g->name);
            break;
        }
        state[gi] = 1;
        reached[gi] = 1;
        stack[++top] = gi;
        edge[top] = 0;
    }
out:
    free(stack);
    free(edge);
    free(state);
}

/* ftransform (GLSL 1.20 §8.5) reads gl_ModelViewProjectionMatrix and
 * gl_Vertex without naming them: the linker must allot them. */
static bool expr_calls_ftransform(const sgl_glsl_expr *e)
{
    if (!e)
        return false;
    if (e->kind == SGL_GLSL_EXPR_CALL && e->fn && e->fn->builtin && !strcmp(e->fn->name, "ftransform"))
        return true;
    for (int i = 0; i < e->arg_count; i++)
        if (expr_calls_ftransform(e->args[i]))
            return true;
    return false;
}

static bool stmt_calls_ftransform(const sgl_glsl_stmt *st)
{
    if (!st)
        return false;
    if (expr_calls_ftransform(st->expr) || expr_calls_ftransform(st->cond) || expr_calls_ftransform(st->init) ||
        stmt_calls_ftransform(st->init_stmt) || stmt_calls_ftransform(st->then) ||
        stmt_calls_ftransform(st->otherwise))
        return true;
    for (int i = 0; i < st->body_count; i++)
        if (stmt_calls_ftransform(st->body[i]))
            return true;
    return false;
}

static void check_functions(sgl_linker *L, int stage)
{
    sgl_link_stage *s = &L->stage[stage];
    fn_table t = {0};
    for (int k = 0; k < s->count; k++)
        t.count += s->shaders[k]->unit->function_count;
    t.fn = malloc((size_t)(t.count ? t.count : 1) * sizeof *t.fn);
    char *reached = calloc((size_t)t.count + 1, 1);
    if (!t.fn || !reached) {
        L->oom = true;
        goto out;
    }
    t.count = 0;
    for (int k = 0; k < s->count; k++) {
        const sgl_glsl_unit *u = s->shaders[k]->unit;
        for (int i = 0; i < u->function_count; i++) {
            const sgl_glsl_function *f = u->functions[i];
            if (!f->defined)
                continue;
            /* one definition per signature in the whole stage */
            for (int j = 0; j < t.count; j++)
                if (same_signature(t.fn[j], f)) {
                    sgl_glsl_log_plain(L->log, "function `%s' is multiply defined", f->name);
                    break;
                }
            if (!strcmp(f->name, "main") && !s->main_fn)
                s->main_fn = f;
            t.fn[t.count++] = f;
        }
    }
    if (!s->main_fn) {
        sgl_glsl_log_plain(L->log, "%s shader lacks `main'", sgl_link_stage_name(stage));
        goto out;
    }
    walk_calls(L, s, &t, reached);
    if (stage == SGL_GLSL_STAGE_VERTEX) {
        for (int i = 0; i < t.count && !s->calls_ftransform; i++)
            if (reached[i])
                s->calls_ftransform = stmt_calls_ftransform(t.fn[i]->body);
        for (int k = 0; k < s->count && !s->calls_ftransform; k++) {
            const sgl_glsl_unit *u = s->shaders[k]->unit;
            for (int i = 0; i < u->global_count && !s->calls_ftransform; i++)
                s->calls_ftransform = expr_calls_ftransform(u->globals[i].init);
        }
    }
out:
    free(t.fn);
    free(reached);
}

/* ---- the link ---- */

static void bind_temps(sgl_link_stage *s)
{
    /* Ordinary globals, consts, and interface variables nothing connects:
     * the stage's own registers. base is the variable's index in the stage
     * (one per name, however many shaders declare it). */
    for (int i = 0; i < s->var_count; i++) {
        sgl_link_var *v = &s->vars[i];
        if (v->bound)
            continue;
        v->bind.kind = SGL_GLSL_BIND_TEMP;
        v->bind.base = (uint32_t)i;
        v->bind.elem_stride = v->bind.col_stride = 0;
        v->bind.sampler = -1;
        v->bound = true;
    }
}

static void lower_stage(sgl_linker *L, int stage)
{
    sgl_link_stage *s = &L->stage[stage];
    sgl_glsl_lower_request rq = {
        .stage = (sgl_glsl_stage)stage,
        .shaders = s->shaders,
        .shader_count = s->count,
        .main_fn = s->main_fn,
        .bind = sgl_link_bind,
        .bind_name = sgl_link_bind_name,
        .resolve = resolve,
        .user = s,
    };
    L->prog->ir[stage] = sgl_glsl_lower(&rq, L->log);
    if (!L->prog->ir[stage] && L->log->errors == 0)
        sgl_glsl_log_plain(L->log, "the %s shader could not be lowered", sgl_link_stage_name(stage));
}

sgl_glsl_program *sgl_glsl_link(const sgl_glsl_shader *const *shaders, int count,
                                const sgl_glsl_attrib_binding *bindings, int binding_count, sgl_glsl_log *log)
{
    sgl_linker L = {0};
    linked_program *lp = calloc(1, sizeof *lp);
    const sgl_glsl_shader **by_stage = malloc((size_t)(count > 0 ? count : 1) * sizeof *by_stage);
    if (!lp || !by_stage) {
        free(lp);
        free(by_stage);
        sgl_glsl_log_plain(log, "out of memory linking the program");
        return NULL;
    }
    lp->pub.refcount = 1;
    L.prog = &lp->pub;
    L.arena = &lp->arena;
    L.log = log;
    L.bindings = bindings;
    L.binding_count = binding_count;
    L.limits = sgl_glsl_default_limits();
    int errors = log->errors;

    /* 1. stages: vertex shaders first in by_stage, then fragment */
    int n = 0;
    for (int st = 0; st < 2; st++) {
        sgl_link_stage *s = &L.stage[st];
        s->linker = &L;
        s->index = st;
        s->shaders = by_stage + n;
        for (int i = 0; i < count; i++) {
            if ((int)shaders[i]->stage != st)
                continue;
            if (!shaders[i]->compiled || !shaders[i]->unit) {
                sgl_glsl_log_plain(log, "a %s shader is not compiled", sgl_link_stage_name(st));
                continue;
            }
            by_stage[n++] = shaders[i];
            s->count++;
        }
        s->present = s->count > 0;
    }
    if (log->errors != errors)
        goto fail;

    /* 2., 3. per stage */
    for (int st = 0; st < 2; st++) {
        if (!L.stage[st].present)
            continue;
        check_functions(&L, st);
        sgl_link_gather_vars(&L, st);
        if (L.stage[st].calls_ftransform) {
            sgl_link_add_builtin(&L, st, "gl_ModelViewProjectionMatrix", sgl_glsl_type_basic(SGL_GLSL_FLOAT, 4, 4),
                                 SGL_GLSL_STORAGE_UNIFORM);
            sgl_link_add_builtin(&L, st, "gl_Vertex", sgl_glsl_type_vector(SGL_GLSL_FLOAT, 4),
                                 SGL_GLSL_STORAGE_ATTRIBUTE);
        }
    }
    if (L.oom || log->errors != errors)
        goto fail;
    sgl_link_uniforms(&L);
    if (L.stage[SGL_GLSL_STAGE_VERTEX].present)
        sgl_link_attributes(&L);
    sgl_link_varyings(&L);
    sgl_link_fragment_outputs(&L);
    for (int st = 0; st < 2; st++)
        bind_temps(&L.stage[st]);
    if (L.oom || log->errors != errors)
        goto fail;

    /* 4. lowering */
    for (int st = 0; st < 2 && log->errors == errors && !L.oom; st++)
        if (L.stage[st].present)
            lower_stage(&L, st);
    if (L.oom || log->errors != errors || lp->arena.failed)
        goto fail;

    for (int st = 0; st < 2; st++)
        free(L.stage[st].vars);
    free(L.uniforms);
    free(by_stage);
    return &lp->pub;

fail:
    if (L.oom || lp->arena.failed)
        sgl_glsl_log_plain(log, "out of memory linking the program");
    for (int st = 0; st < 2; st++)
        free(L.stage[st].vars);
    free(L.uniforms);
    free(by_stage);
    program_free(&lp->pub);
    return NULL;
}
