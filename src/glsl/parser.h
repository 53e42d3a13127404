/* The parser's shared state and the functions its parts call on each other
 * (parse_expr.c, parse_decl.c, parse_stmt.c, parse_unit.c, sema_*.c).
 * Internal to the front end.
 *
 * Parsing and checking are one pass: GLSL needs the symbol table to parse
 * (a struct name starts a declaration, an identifier an expression), so
 * each construct is checked and typed as it is reduced. A syntax error
 * ends the parse (longjmp to the top, everything is in the arena); a
 * semantic error is logged, the expression gets the error type, and the
 * parse goes on without further messages about that expression. */
#ifndef SGL_GLSL_PARSER_H
#define SGL_GLSL_PARSER_H

#include <setjmp.h>
#include <stdbool.h>

#include "common.h"
#include "glsl/ast.h"
#include "glsl/lexer.h"
#include "glsl/preprocess.h"
#include "glsl/symbols.h"

/* Deepest nesting of expressions or statements; deeper is an error, not a
 * stack overflow (fuzzed input). */
#define SGL_GLSL_MAX_NESTING 200

typedef struct sgl_glsl_parser {
    sgl_glsl_arena *a;
    sgl_glsl_log *log;
    const sgl_glsl_token *toks;
    int pos, count;
    int version;               /* 110, 120; 100 for GLSL ES 1.00 */
    int stage;                 /* sgl_glsl_stage */
    bool builtins;             /* parsing the built-in declarations: gl_ names allowed */
    sgl_glsl_symtab syms;
    jmp_buf bail;
    int nesting;
    sgl_glsl_function *fn;     /* the function whose body is parsed */
    bool fn_has_return;        /* fn's body has a return statement */
    int loop_depth;
    int dead_code;             /* inside a branch a known condition never takes: calls are not noted */
    sgl_glsl_unit *unit;
    sgl_glsl_ptrvec globals;   /* sgl_glsl_global * */
    sgl_glsl_ptrvec functions;
    sgl_glsl_ptrvec builtin_vars;
    /* fragment outputs written (GLSL 1.10 §7.2: not both) */
    sgl_glsl_loc frag_color_loc, frag_data_loc;
    bool frag_color_written, frag_data_written;
    sgl_glsl_loc frag_out_loc;   /* a user-declared fragment "out" written */
    bool frag_out_written;
    /* the shader's #extension directives (preprocessor output) */
    const sgl_glsl_extension_directive *ext;
    int ext_count;
} sgl_glsl_parser;

/* GLSL ES 1.00 §4.5 (parse_precision.c): an optional lowp/mediump/highp
 * before a type; "precision Q type;" (false if not at one). */
SGL_HIDDEN void sgl_glsl_p_skip_precision_qualifier(sgl_glsl_parser *p);
SGL_HIDDEN bool sgl_glsl_p_precision_statement(sgl_glsl_parser *p);

/* tokens */
SGL_HIDDEN const sgl_glsl_token *sgl_glsl_p_peek(const sgl_glsl_parser *p, int ahead);
SGL_HIDDEN const sgl_glsl_token *sgl_glsl_p_next(sgl_glsl_parser *p);
SGL_HIDDEN bool sgl_glsl_p_accept(sgl_glsl_parser *p, sgl_glsl_tok kind);
SGL_HIDDEN const sgl_glsl_token *sgl_glsl_p_expect(sgl_glsl_parser *p, sgl_glsl_tok kind);
SGL_HIDDEN _Noreturn void sgl_glsl_p_syntax_error(sgl_glsl_parser *p, const sgl_glsl_token *t);
SGL_HIDDEN _Noreturn void sgl_glsl_p_fatal(sgl_glsl_parser *p, sgl_glsl_loc loc, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
SGL_HIDDEN void sgl_glsl_p_error(sgl_glsl_parser *p, sgl_glsl_loc loc, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
SGL_HIDDEN void sgl_glsl_p_enter(sgl_glsl_parser *p, sgl_glsl_loc loc);
SGL_HIDDEN void sgl_glsl_p_leave(sgl_glsl_parser *p);
/* A name the shader may declare (GLSL 1.20 §3.7: not gl_..., reported). */
SGL_HIDDEN void sgl_glsl_p_check_name(sgl_glsl_parser *p, const sgl_glsl_token *t);

/* expressions (parse_expr.c) */
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_p_expression(sgl_glsl_parser *p);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_p_assignment(sgl_glsl_parser *p);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_p_conditional(sgl_glsl_parser *p);
/* An array size: a constant integral expression > 0 (§4.1.9); 0 after an error. */
SGL_HIDDEN int sgl_glsl_p_array_size(sgl_glsl_parser *p);

/* qualifiers (parse_qual.c) */
#define SGL_GLSL_EXPLICIT_ATTRIB "GL_ARB_explicit_attrib_location"
typedef struct sgl_glsl_quals {
    sgl_glsl_storage storage;
    bool centroid, invariant;
    bool any;
    int location;     /* layout(location = N), -1 none */
    sgl_glsl_loc loc;
} sgl_glsl_quals;

SGL_HIDDEN bool sgl_glsl_p_ext_enabled(const sgl_glsl_parser *p, const char *name, bool on_by_default, int line);
SGL_HIDDEN bool sgl_glsl_p_is_qualifier(sgl_glsl_tok k);
SGL_HIDDEN bool sgl_glsl_p_at_layout(const sgl_glsl_parser *p);
SGL_HIDDEN sgl_glsl_quals sgl_glsl_p_qualifiers(sgl_glsl_parser *p);
SGL_HIDDEN const char *sgl_glsl_storage_name(sgl_glsl_storage s);

/* declarations (parse_type.c, parse_var.c, parse_func.c) */
/* A name already declared in the current scope that a new declaration of
 * kind clashes with (1.10: functions apart from variables). */
SGL_HIDDEN sgl_glsl_symbol *sgl_glsl_p_clash(sgl_glsl_parser *p, const char *name, sgl_glsl_sym_kind kind);
/* name [ [size] ] [= initializer] after the type of a declaration */
SGL_HIDDEN sgl_glsl_var *sgl_glsl_p_declarator(sgl_glsl_parser *p, const sgl_glsl_quals *q,
                                               const sgl_glsl_type *base, bool global, sgl_glsl_expr **init);
/* after "type name (": parameters, then ';' or a body */
SGL_HIDDEN void sgl_glsl_p_function(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *rt,
                                    const sgl_glsl_token *name);
SGL_HIDDEN void sgl_glsl_p_invariant_redeclaration(sgl_glsl_parser *p);
/* The tokens at pos start a declaration (not an expression statement). */
SGL_HIDDEN bool sgl_glsl_p_at_declaration(const sgl_glsl_parser *p);
/* The type that a name or keyword at the token names, or NULL. */
SGL_HIDDEN const sgl_glsl_type *sgl_glsl_p_type_name(const sgl_glsl_parser *p, const sgl_glsl_token *t);
/* type_specifier: a basic type, struct name or definition, and in 1.20 an
 * array suffix; *unsized set for "T[]". */
SGL_HIDDEN const sgl_glsl_type *sgl_glsl_p_type_specifier(sgl_glsl_parser *p, bool *unsized);
/* A declaration statement inside a function (ends with ';'). */
SGL_HIDDEN sgl_glsl_stmt *sgl_glsl_p_local_declaration(sgl_glsl_parser *p);
/* One external declaration (global variable, prototype, function definition). */
SGL_HIDDEN void sgl_glsl_p_external_declaration(sgl_glsl_parser *p);
/* The declaration in a while/for condition: "type name = init". */
SGL_HIDDEN sgl_glsl_stmt *sgl_glsl_p_condition_declaration(sgl_glsl_parser *p);

/* statements (parse_stmt.c) */
SGL_HIDDEN sgl_glsl_stmt *sgl_glsl_p_statement(sgl_glsl_parser *p);
/* { ... }; with new_scope false the caller pushed the scope (function bodies). */
SGL_HIDDEN sgl_glsl_stmt *sgl_glsl_p_compound(sgl_glsl_parser *p, bool new_scope);

/* semantics of expressions (sema_expr.c) */
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_new(sgl_glsl_parser *p, sgl_glsl_expr_kind kind, const sgl_glsl_type *t,
                                         sgl_glsl_loc loc, int nargs);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_const(sgl_glsl_parser *p, const sgl_glsl_const *c, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_var(sgl_glsl_parser *p, sgl_glsl_var *v, sgl_glsl_loc loc);
/* Implicit conversion (1.20 §4.1.10: int -> float, same shape) possible? */
SGL_HIDDEN bool sgl_glsl_can_convert(const sgl_glsl_parser *p, const sgl_glsl_type *from, const sgl_glsl_type *to);
/* e as type t: e itself, or a conversion node (the caller checked). */
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_convert(sgl_glsl_parser *p, sgl_glsl_expr *e, const sgl_glsl_type *t);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_unary(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *x, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_binary(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *x, sgl_glsl_expr *y,
                                            sgl_glsl_loc loc, const char *spelling);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_assign(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *l, sgl_glsl_expr *r,
                                            sgl_glsl_loc loc, const char *spelling);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_cond(sgl_glsl_parser *p, sgl_glsl_expr *c, sgl_glsl_expr *x, sgl_glsl_expr *y,
                                          sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_comma(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_expr *y, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_index(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_expr *i, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_field(sgl_glsl_parser *p, sgl_glsl_expr *x, const char *name, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_length(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_loc loc);
/* x is something a value can be stored to (§5.8); reports when not. what:
 * "assignment", "++", "out parameter". Marks written variables. */
SGL_HIDDEN bool sgl_glsl_check_lvalue(sgl_glsl_parser *p, sgl_glsl_expr *x, const char *what);

/* calls and constructors (sema_call.c) */
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_construct(sgl_glsl_parser *p, const sgl_glsl_type *t, sgl_glsl_expr **args,
                                               int n, sgl_glsl_loc loc);
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_e_call(sgl_glsl_parser *p, const char *name, sgl_glsl_expr **args, int n,
                                          sgl_glsl_loc loc);

/* Initializer check shared by globals, locals and condition declarations:
 * converts init to var's type, checks const rules, sizes unsized arrays. */
SGL_HIDDEN sgl_glsl_expr *sgl_glsl_check_initializer(sgl_glsl_parser *p, sgl_glsl_var *v, sgl_glsl_expr *init,
                                                     sgl_glsl_loc loc);

#endif
