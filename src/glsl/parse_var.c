/* Variable declarations (GLSL 1.20 §4.3): storage rules, initializers,
 * array sizing and redeclaration (§4.1.9), built-in redeclarations (§7.6),
 * invariant redeclarations (§4.6.1). */
#include <stdio.h>
#include <string.h>

#include "glsl/parser.h"

/* GLSL 1.20 §4.3.4 attributes are float, vec and mat only; §4.3.6
 * varyings the same and arrays of them. */
static bool float_only(const sgl_glsl_type *t, bool arrays)
{
    if (arrays && t->base == SGL_GLSL_ARRAY)
        t = t->elem;
    return t->base == SGL_GLSL_FLOAT;
}

/* The storage a declaration's qualifiers give. ARB_explicit_attrib_location
 * brings GLSL 1.30's global "in" and "out" to 1.10/1.20, as Mesa and
 * piglit's tests of it have them: a vertex shader's in is an attribute, its
 * out a varying; a fragment shader's in is a varying, its out a fragment
 * output. */
static sgl_glsl_storage storage_of(const sgl_glsl_parser *p, const sgl_glsl_quals *q, bool global,
                                   const sgl_glsl_token *name)
{
    bool io = q->storage == SGL_GLSL_STORAGE_IN || q->storage == SGL_GLSL_STORAGE_OUT;
    if (!io || !global || p->builtins || !sgl_glsl_p_ext_enabled(p, SGL_GLSL_EXPLICIT_ATTRIB, false, name->out_line))
        return q->storage;
    if (p->stage == 0)
        return q->storage == SGL_GLSL_STORAGE_IN ? SGL_GLSL_STORAGE_ATTRIBUTE : SGL_GLSL_STORAGE_VARYING;
    return q->storage == SGL_GLSL_STORAGE_IN ? SGL_GLSL_STORAGE_VARYING : SGL_GLSL_STORAGE_FRAG_OUT;
}

/* Checks the qualifiers of a variable declaration (§4.3). */
static void check_storage(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *t,
                          const sgl_glsl_token *name, bool global)
{
    char b[96];
    if (p->builtins)
        return;
    sgl_glsl_storage s = storage_of(p, q, global, name);
    if (q->location >= 0 && !(q->storage == SGL_GLSL_STORAGE_IN && s == SGL_GLSL_STORAGE_ATTRIBUTE) &&
        s != SGL_GLSL_STORAGE_FRAG_OUT) {
        /* the extension places vertex shader inputs and fragment shader
         * outputs, declared with in/out (not "attribute") */
        sgl_glsl_p_error(p, q->loc, "layout(location) qualifies only vertex `in' and fragment `out' variables");
        return;
    }
    if (s == SGL_GLSL_STORAGE_FRAG_OUT && !float_only(t, true)) {
        sgl_glsl_p_error(p, q->loc, "fragment output `%s' must be float, vec or an array of them", name->text);
        return;
    }
    if (t->base == SGL_GLSL_VOID) {
        sgl_glsl_p_error(p, name->loc, "variable `%s' declared as void", name->text);
        return;
    }
    if (s == SGL_GLSL_STORAGE_IN || s == SGL_GLSL_STORAGE_OUT || s == SGL_GLSL_STORAGE_INOUT ||
        s == SGL_GLSL_STORAGE_CONST_IN) {
        sgl_glsl_p_error(p, q->loc, "`%s' qualifies only function parameters in GLSL %d.%02d", sgl_glsl_storage_name(s),
                         p->version / 100, p->version % 100);
        return;
    }
    if (!global && s != SGL_GLSL_STORAGE_NONE && s != SGL_GLSL_STORAGE_CONST) {
        sgl_glsl_p_error(p, q->loc, "`%s' variables must be declared at global scope", sgl_glsl_storage_name(s));
        return;
    }
    if (!global && q->invariant) {
        sgl_glsl_p_error(p, q->loc, "`invariant' qualifies only global varyings");
        return;
    }
    if ((q->centroid || q->invariant) && s != SGL_GLSL_STORAGE_VARYING) {
        sgl_glsl_p_error(p, q->loc, "`%s' qualifies only varyings", q->centroid ? "centroid" : "invariant");
        return;
    }
    if (s == SGL_GLSL_STORAGE_ATTRIBUTE) {
        if (p->stage != 0)
            sgl_glsl_p_error(p, q->loc, "attributes exist only in vertex shaders");
        else if (!float_only(t, false))
            sgl_glsl_p_error(p, q->loc, "attribute `%s' cannot be of type %s (float, vec and mat only)", name->text,
                             sgl_glsl_type_name(t, b, sizeof b));
        return;
    }
    if (s == SGL_GLSL_STORAGE_VARYING && !float_only(t, true)) {
        sgl_glsl_p_error(p, q->loc, "varying `%s' cannot be of type %s (float, vec, mat and arrays of them only)",
                         name->text, sgl_glsl_type_name(t, b, sizeof b));
        return;
    }
    if (sgl_glsl_type_contains_sampler(t) && s != SGL_GLSL_STORAGE_UNIFORM)
        /* §4.1.7: samplers are uniforms or function parameters. */
        sgl_glsl_p_error(p, name->loc, "sampler variable `%s' must be a uniform", name->text);
}

sgl_glsl_expr *sgl_glsl_check_initializer(sgl_glsl_parser *p, sgl_glsl_var *v, sgl_glsl_expr *init, sgl_glsl_loc loc)
{
    char b1[96], b2[96];
    if (init->type->base == SGL_GLSL_ERROR)
        return init;
    switch (v->storage) {
    case SGL_GLSL_STORAGE_ATTRIBUTE:
    case SGL_GLSL_STORAGE_VARYING:
    case SGL_GLSL_STORAGE_FRAG_OUT:
        sgl_glsl_p_error(p, loc, "%s `%s' cannot have an initializer", sgl_glsl_storage_name(v->storage), v->name);
        return init;
    case SGL_GLSL_STORAGE_UNIFORM:
        /* GLSL 1.20 §4.3.5 allows uniform initializers; 1.10 does not. */
        if (p->version < 120) {
            sgl_glsl_p_error(p, loc, "uniform initializers are GLSL 1.20");
            return init;
        }
        break;
    default:
        break;
    }
    const sgl_glsl_type *t = v->type;
    if (t->base == SGL_GLSL_ARRAY && p->version < 120) {
        sgl_glsl_p_error(p, loc, "arrays cannot have initializers in GLSL 1.10");
        return init;
    }
    if (t->base == SGL_GLSL_ARRAY && t->length == 0 && init->type->base == SGL_GLSL_ARRAY &&
        sgl_glsl_type_equal(t->elem, init->type->elem))
        v->type = t = init->type;  /* 1.20 §4.1.9: sized by its initializer */
    if (!sgl_glsl_can_convert(p, init->type, t) || t->base == SGL_GLSL_SAMPLER) {
        sgl_glsl_p_error(p, loc, "initializer of type %s cannot initialize `%s' of type %s",
                         sgl_glsl_type_name(init->type, b1, sizeof b1), v->name, sgl_glsl_type_name(t, b2, sizeof b2));
        return init;
    }
    init = sgl_glsl_convert(p, init, t);
    if (v->storage == SGL_GLSL_STORAGE_CONST || v->storage == SGL_GLSL_STORAGE_UNIFORM) {
        if (!init->value)
            sgl_glsl_p_error(p, loc, "initializer of %s `%s' must be a constant expression",
                             sgl_glsl_storage_name(v->storage), v->name);
        else if (v->storage == SGL_GLSL_STORAGE_CONST)
            v->value = init->value;
    }
    return init;
}

/* Redeclaration of a built-in array with a size: GLSL 1.10 §7.6 allows
 * "varying vec4 gl_TexCoord[N]" with N <= gl_MaxTextureCoords. Returns the
 * variable, or NULL after reporting an error. */
static sgl_glsl_var *redeclare_builtin(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *t,
                                       const sgl_glsl_token *name)
{
    sgl_glsl_symbol *s = sgl_glsl_symbol_find(&p->syms, name->text, SGL_GLSL_SYM_VAR);
    sgl_glsl_var *v = s ? s->ptr : NULL;
    if (!v || !v->builtin || strcmp(name->text, "gl_TexCoord")) {
        sgl_glsl_p_check_name(p, name);
        return NULL;
    }
    if (q->storage != SGL_GLSL_STORAGE_VARYING || t->base != SGL_GLSL_ARRAY ||
        t->elem != v->type->elem || q->centroid || q->invariant) {
        sgl_glsl_p_error(p, name->loc, "gl_TexCoord can only be redeclared as varying vec4 gl_TexCoord[]");
        return NULL;
    }
    if (t->length && (t->length > v->size_limit || t->length <= v->max_index)) {
        sgl_glsl_p_error(p, name->loc, "gl_TexCoord redeclared with size %d (allowed %d..%d)", t->length,
                         v->max_index + 1, v->size_limit);
        return NULL;
    }
    if (t->length)
        v->type = t;
    return v;
}

/* Declares one variable name of type t (the declarator's array suffix
 * applied) in the current scope. */
static sgl_glsl_var *declare(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *t,
                             const sgl_glsl_token *name, bool global)
{
    check_storage(p, q, t, name, global);
    if (!p->builtins && !strncmp(name->text, "gl_", 3)) {
        sgl_glsl_var *v = redeclare_builtin(p, q, t, name);
        if (v)
            return v;
    }
    sgl_glsl_symbol *old = sgl_glsl_p_clash(p, name->text, SGL_GLSL_SYM_VAR);
    if (old) {
        sgl_glsl_var *ov = old->kind == SGL_GLSL_SYM_VAR ? old->ptr : NULL;
        /* §4.1.9: an unsized array may be redeclared with a size, of the
         * same element type, larger than every index used. */
        if (ov && ov->type->base == SGL_GLSL_ARRAY && ov->type->length == 0 && t->base == SGL_GLSL_ARRAY &&
            ov->storage == q->storage && sgl_glsl_type_equal(ov->type->elem, t->elem)) {
            if (!t->length)
                return ov;   /* unsized again: nothing changes */
            if (t->length <= ov->max_index)
                sgl_glsl_p_error(p, name->loc, "array `%s' redeclared with size %d but index %d was used", name->text,
                                 t->length, ov->max_index);
            ov->type = t;
            return ov;
        }
        sgl_glsl_p_error(p, name->loc, "`%s' redeclared", name->text);
    }
    sgl_glsl_var *v = sgl_glsl_alloc(p->a, sizeof *v);
    v->name = name->text;
    v->type = t;
    v->storage = storage_of(p, q, global, name);
    v->location = q->location;
    v->centroid = q->centroid;
    v->invariant = q->invariant;
    v->builtin = p->builtins;
    v->global = global;
    v->max_index = -1;
    v->loc = name->loc;
    if (!old)
        sgl_glsl_symbol_add(&p->syms, name->text, SGL_GLSL_SYM_VAR, v);
    return v;
}

/* name [ [size] ] [= initializer] after the type; returns the variable and
 * sets *init. */
sgl_glsl_var *sgl_glsl_p_declarator(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *base, bool global,
                                sgl_glsl_expr **init)
{
    const sgl_glsl_token *name = sgl_glsl_p_expect(p, T_IDENT);
    if (!p->builtins && strncmp(name->text, "gl_", 3))
        sgl_glsl_p_check_name(p, name);
    const sgl_glsl_type *t = base;
    if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET) {
        const sgl_glsl_token *lb = sgl_glsl_p_next(p);
        if (t->base == SGL_GLSL_ARRAY)
            sgl_glsl_p_error(p, lb->loc, "arrays of arrays are not allowed");
        if (sgl_glsl_p_accept(p, T_RBRACKET)) {
            t = sgl_glsl_type_array(p->a, t->base == SGL_GLSL_ARRAY ? t->elem : t, 0);
        } else {
            int n = sgl_glsl_p_array_size(p);
            sgl_glsl_p_expect(p, T_RBRACKET);
            t = sgl_glsl_type_array(p->a, t->base == SGL_GLSL_ARRAY ? t->elem : t, n ? n : 1);
        }
        if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET)
            sgl_glsl_p_fatal(p, lb->loc, "arrays of arrays are not allowed");
    }
    if (t->base == SGL_GLSL_ARRAY && t->length == 0 && sgl_glsl_p_peek(p, 0)->kind == T_ASSIGN) {
        /* 1.20 §4.1.9: "float[] a = float[](...)" is sized by its
         * initializer, so size it before a redeclaration check. */
        const sgl_glsl_token *eq = sgl_glsl_p_next(p);
        sgl_glsl_expr *e = sgl_glsl_p_assignment(p);
        if (e->type->base == SGL_GLSL_ARRAY && e->type->length && sgl_glsl_type_equal(e->type->elem, t->elem))
            t = e->type;
        sgl_glsl_var *v = declare(p, q, t, name, global);
        *init = sgl_glsl_check_initializer(p, v, e, eq->loc);
        return v;
    }
    *init = NULL;
    if (sgl_glsl_p_peek(p, 0)->kind == T_ASSIGN) {
        const sgl_glsl_token *eq = sgl_glsl_p_next(p);
        /* The variable is in scope only after its initializer (§4.2.2 "int
         * x = x;" reads an outer x), so parse the initializer first. */
        sgl_glsl_expr *e = sgl_glsl_p_assignment(p);
        sgl_glsl_var *v = declare(p, q, t, name, global);
        *init = sgl_glsl_check_initializer(p, v, e, eq->loc);
        return v;
    }
    sgl_glsl_var *v = declare(p, q, t, name, global);
    if (v->storage == SGL_GLSL_STORAGE_CONST && !p->builtins)
        sgl_glsl_p_error(p, name->loc, "const variable `%s' must be initialized", name->text);
    return v;
}

static sgl_glsl_stmt *decl_stmt(sgl_glsl_parser *p, sgl_glsl_var *v, sgl_glsl_expr *init, sgl_glsl_loc loc)
{
    sgl_glsl_stmt *s = sgl_glsl_alloc(p->a, sizeof *s);
    s->kind = SGL_GLSL_STMT_DECL;
    s->loc = loc;
    s->var = v;
    s->init = init;
    return s;
}

sgl_glsl_stmt *sgl_glsl_p_local_declaration(sgl_glsl_parser *p)
{
    sgl_glsl_loc loc = sgl_glsl_p_peek(p, 0)->loc;
    sgl_glsl_quals q = sgl_glsl_p_qualifiers(p);
    bool unsized;
    const sgl_glsl_type *t = sgl_glsl_p_type_specifier(p, &unsized);
    sgl_glsl_stmt *block = sgl_glsl_alloc(p->a, sizeof *block);
    block->kind = SGL_GLSL_STMT_BLOCK;
    block->loc = loc;
    if (sgl_glsl_p_accept(p, T_SEMICOLON))
        return block;
    if (sgl_glsl_p_peek(p, 0)->kind == T_IDENT && sgl_glsl_p_peek(p, 1)->kind == T_LPAREN) {
        /* GLSL 1.10's grammar has function prototypes among the
         * declaration statements; 1.20 §6.1: "Function declarations
         * cannot occur inside of functions". */
        const sgl_glsl_token *name = sgl_glsl_p_next(p);
        if (p->version >= 120)
            sgl_glsl_p_fatal(p, name->loc, "function `%s' declared inside a function", name->text);
        sgl_glsl_p_function(p, &q, t, name);
        return block;
    }
    sgl_glsl_ptrvec body = {0};
    do {
        sgl_glsl_expr *init;
        sgl_glsl_var *v = sgl_glsl_p_declarator(p, &q, t, false, &init);
        sgl_glsl_ptrvec_push(p->a, &body, decl_stmt(p, v, init, v->loc));
    } while (sgl_glsl_p_accept(p, T_COMMA));
    sgl_glsl_p_expect(p, T_SEMICOLON);
    block->body = (sgl_glsl_stmt **)body.v;
    block->body_count = body.n;
    return block;
}

sgl_glsl_stmt *sgl_glsl_p_condition_declaration(sgl_glsl_parser *p)
{
    sgl_glsl_loc loc = sgl_glsl_p_peek(p, 0)->loc;
    sgl_glsl_quals q = sgl_glsl_p_qualifiers(p);
    bool unsized;
    const sgl_glsl_type *t = sgl_glsl_p_type_specifier(p, &unsized);
    const sgl_glsl_token *name = sgl_glsl_p_expect(p, T_IDENT);
    sgl_glsl_p_check_name(p, name);
    const sgl_glsl_token *eq = sgl_glsl_p_expect(p, T_ASSIGN);
    sgl_glsl_expr *e = sgl_glsl_p_assignment(p);
    sgl_glsl_var *v = declare(p, &q, t, name, false);
    sgl_glsl_expr *init = sgl_glsl_check_initializer(p, v, e, eq->loc);
    return decl_stmt(p, v, init, loc);
}

/* invariant name, name ...; (GLSL 1.20 §4.6.1) at global scope. */
void sgl_glsl_p_invariant_redeclaration(sgl_glsl_parser *p)
{
    const sgl_glsl_token *kw = sgl_glsl_p_next(p);
    do {
        const sgl_glsl_token *name = sgl_glsl_p_expect(p, T_IDENT);
        sgl_glsl_symbol *s = sgl_glsl_symbol_find(&p->syms, name->text, SGL_GLSL_SYM_VAR);
        sgl_glsl_var *v = s ? s->ptr : NULL;
        bool output = v && ((v->storage == SGL_GLSL_STORAGE_VARYING && !v->builtin) ||
                            (v->builtin && (v->storage == SGL_GLSL_STORAGE_VARYING ||
                                            v->storage == SGL_GLSL_STORAGE_NONE)));
        if (!v)
            sgl_glsl_p_error(p, name->loc, "`%s' undeclared", name->text);
        else if (p->version == 100 && !strcmp(name->text, "gl_FrontFacing"))
            /* GLSL ES 1.00 §4.6.4: "It is an error to declare
             * gl_FrontFacing as invariant." */
            sgl_glsl_p_error(p, name->loc, "gl_FrontFacing cannot be declared invariant");
        else if (!output)
            sgl_glsl_p_error(p, name->loc, "`%s' is not a varying and cannot be invariant", name->text);
        else if (v->read || v->written)
            sgl_glsl_p_error(p, name->loc, "`%s' must be declared invariant before it is used", name->text);
        else
            v->invariant = true;
    } while (sgl_glsl_p_accept(p, T_COMMA));
    (void)kw;
    sgl_glsl_p_expect(p, T_SEMICOLON);
}

