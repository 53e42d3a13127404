/* The typed tree of a compiled shader: what the front end hands to the
 * linker and to lowering into the IR. Every expression carries its checked
 * type (and, when it is a constant expression, GLSL 1.20 §4.3.3, its value);
 * every name is resolved to its variable or function. Implicit conversions
 * (1.20 §4.1.10) are explicit SGL_GLSL_EXPR_CONVERT nodes. All of it lives
 * in the shader's arena. */
#ifndef SGL_GLSL_AST_H
#define SGL_GLSL_AST_H

#include <stdbool.h>

#include "common.h"
#include "glsl/arena.h"
#include "glsl/const_value.h"
#include "glsl/info_log.h"
#include "glsl/types.h"

typedef enum sgl_glsl_storage {
    SGL_GLSL_STORAGE_NONE,      /* temporaries; the writable built-in outputs (gl_Position) */
    SGL_GLSL_STORAGE_CONST,
    SGL_GLSL_STORAGE_ATTRIBUTE,
    SGL_GLSL_STORAGE_UNIFORM,
    SGL_GLSL_STORAGE_VARYING,   /* vertex: out, fragment: in */
    SGL_GLSL_STORAGE_IN,        /* parameters */
    SGL_GLSL_STORAGE_OUT,
    SGL_GLSL_STORAGE_INOUT,
    SGL_GLSL_STORAGE_CONST_IN,  /* const in parameter */
    SGL_GLSL_STORAGE_FRAG_OUT,  /* a fragment shader's "out" (ARB_explicit_attrib_location) */
} sgl_glsl_storage;

typedef struct sgl_glsl_var {
    const char *name;
    const sgl_glsl_type *type;    /* an unsized array's length grows with use */
    sgl_glsl_storage storage;
    bool centroid, invariant;
    bool builtin;                 /* gl_* */
    bool global;
    bool read;                    /* referenced anywhere (statically used: active) */
    bool written;                 /* assigned, or passed as out/inout */
    int max_index;                /* largest constant index used, -1 none (implicit size) */
    int size_limit;               /* unsized built-in arrays: the most they may hold (gl_TexCoord) */
    int used_elements;            /* sized built-in arrays: 1 + the largest index used (the length for a
                                   * run-time one); 0 unknown. The uniform list names only these. */
    int location;                 /* layout(location = N) of ARB_explicit_attrib_location, -1 none */
    const sgl_glsl_const *value;  /* const variables with a constant initializer */
    sgl_glsl_loc loc;
} sgl_glsl_var;

typedef enum sgl_glsl_expr_kind {
    SGL_GLSL_EXPR_CONST,      /* literal or folded constant: value */
    SGL_GLSL_EXPR_VAR,        /* var */
    SGL_GLSL_EXPR_FIELD,      /* args[0].fields[field] */
    SGL_GLSL_EXPR_SWIZZLE,    /* args[0].swizzle[0..swizzle_count) */
    SGL_GLSL_EXPR_INDEX,      /* args[0][args[1]] */
    SGL_GLSL_EXPR_CALL,       /* fn(args): user function or built-in (fn->builtin) */
    SGL_GLSL_EXPR_CONSTRUCT,  /* type(args), §5.4; arrays too (1.20 §5.4.4) */
    SGL_GLSL_EXPR_CONVERT,    /* implicit int -> float of args[0] (1.20 §4.1.10) */
    SGL_GLSL_EXPR_UNARY,      /* op args[0] */
    SGL_GLSL_EXPR_BINARY,     /* args[0] op args[1] */
    SGL_GLSL_EXPR_ASSIGN,     /* args[0] (op)= args[1] */
    SGL_GLSL_EXPR_COND,       /* args[0] ? args[1] : args[2] */
    SGL_GLSL_EXPR_COMMA,      /* args[0], args[1] */
    SGL_GLSL_EXPR_LENGTH,     /* args[0].length() (1.20): always folded, kept for the tree */
} sgl_glsl_expr_kind;

typedef struct sgl_glsl_function sgl_glsl_function;
typedef struct sgl_glsl_expr sgl_glsl_expr;

struct sgl_glsl_expr {
    sgl_glsl_expr_kind kind;
    sgl_glsl_op op;
    const sgl_glsl_type *type;
    sgl_glsl_loc loc;
    const sgl_glsl_const *value;  /* non-NULL: a constant expression */
    sgl_glsl_expr **args;
    int arg_count;
    sgl_glsl_var *var;            /* EXPR_VAR */
    sgl_glsl_function *fn;        /* EXPR_CALL */
    int field;                    /* EXPR_FIELD */
    int swizzle[4];               /* EXPR_SWIZZLE */
    int swizzle_count;
};

typedef enum sgl_glsl_stmt_kind {
    SGL_GLSL_STMT_EXPR,       /* expr (may be NULL: an empty statement) */
    SGL_GLSL_STMT_DECL,       /* var = init (init may be NULL) */
    SGL_GLSL_STMT_BLOCK,      /* body[] (a compound statement with its scope) */
    SGL_GLSL_STMT_IF,         /* if (cond) then else otherwise */
    SGL_GLSL_STMT_WHILE,      /* while (cond) then; a declaration in cond is decl */
    SGL_GLSL_STMT_DO,         /* do then while (cond) */
    SGL_GLSL_STMT_FOR,        /* for (init; cond; expr) then */
    SGL_GLSL_STMT_BREAK,
    SGL_GLSL_STMT_CONTINUE,
    SGL_GLSL_STMT_RETURN,     /* expr may be NULL */
    SGL_GLSL_STMT_DISCARD,
} sgl_glsl_stmt_kind;

typedef struct sgl_glsl_stmt sgl_glsl_stmt;

struct sgl_glsl_stmt {
    sgl_glsl_stmt_kind kind;
    sgl_glsl_loc loc;
    sgl_glsl_expr *expr;      /* EXPR, RETURN, FOR's increment */
    sgl_glsl_expr *cond;      /* IF, WHILE, DO, FOR (NULL: for(;;)) */
    sgl_glsl_var *var;        /* DECL */
    sgl_glsl_expr *init;      /* DECL's initializer */
    sgl_glsl_stmt *init_stmt; /* FOR's init, WHILE/FOR condition declaration */
    sgl_glsl_stmt *then, *otherwise;
    sgl_glsl_stmt **body;     /* BLOCK */
    int body_count;
};

struct sgl_glsl_function {
    const char *name;
    const sgl_glsl_type *return_type;
    sgl_glsl_var **params;
    int param_count;
    bool builtin;
    bool defined;             /* has a body (user functions) */
    sgl_glsl_stmt *body;
    sgl_glsl_loc loc;
    int body_first_line, body_last_line; /* preprocessed-text lines of { ... } */
    /* User functions this one calls (recursion, undefined-call checks). */
    sgl_glsl_function **callees;
    int callee_count, callee_cap;
    sgl_glsl_loc first_call_loc;
    bool called;
    sgl_glsl_function *next_overload; /* same name, same scope */
};

/* One global declaration or function definition, in source order. */
typedef struct sgl_glsl_global {
    sgl_glsl_var *var;        /* a global variable (with its initializer) */
    sgl_glsl_expr *init;
    sgl_glsl_function *fn;    /* a function definition */
} sgl_glsl_global;

typedef struct sgl_glsl_unit {
    int version;              /* 110 or 120 */
    int stage;                /* sgl_glsl_stage */
    sgl_glsl_global *globals;
    int global_count;
    sgl_glsl_function **functions; /* every user function (declared or defined) */
    int function_count;
    sgl_glsl_var **builtin_vars;   /* the built-in variables the shader used */
    int builtin_var_count;
    bool invariant_all;       /* #pragma STDGL invariant(all) */
} sgl_glsl_unit;

#endif
