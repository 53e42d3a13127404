/* Lowering's core, shared by its files (glsl/lower.c: state, variables,
 * errors and the entry; lower_access.c: l-values and reads through
 * fields, indices and swizzles; lower_expr.c: operators, constructors,
 * conversions; lower_call.c: calls; lower_stmt.c: statements). The
 * built-in library (lower_builtin.c) sees only glsl/lower.h.
 *
 * Storage. Every variable the lowering meets becomes an sgl_lower_var: the
 * flattened components of its type (glsl/types.h order) and, per
 * component, where it lives -- a register of the builder (locals, temps,
 * ordinary globals, values wrapped for selection), a uniform-block word, or
 * an input/output slot. A sampler component has no register: its entry
 * holds the sampler index instead (SGL_LOWER_SAMPLER in ctype says so). */
#ifndef SGL_GLSL_LOWER_INTERNAL_H
#define SGL_GLSL_LOWER_INTERNAL_H

#include "glsl/lower.h"

#define SGL_LOWER_SAMPLER 0xffu /* ctype of a sampler component */

typedef enum sgl_lower_var_kind {
    SGL_LOWER_VAR_REGS,    /* reg[] are builder registers (temps, constants, any value) */
    SGL_LOWER_VAR_UNIFORM, /* component k is uniform word bind.base + k */
    SGL_LOWER_VAR_SLOTS,   /* input/output slots as bind says */
} sgl_lower_var_kind;

typedef struct sgl_lower_var {
    const sgl_glsl_type *type;
    uint32_t n;
    uint8_t *ctype;          /* sgl_ir_type per component, SGL_LOWER_SAMPLER for samplers */
    sgl_lower_var_kind kind;
    sgl_ir_reg *reg;         /* REGS: the registers; UNIFORM/SLOTS: made on first use (NOREG until then) */
    bool consecutive;        /* REGS: temps reg[0] + k, so LOAD_INDEX/STORE_INDEX reach them */
    bool output;             /* SLOTS: output slots (writable) */
    sgl_glsl_binding bind;
    const char *name;        /* globals: matched by name across the stage's shaders */
    /* a sampler parameter given an array element picked at run time
     * (sgl_lower_value's samplers, sampler_count, sampler_index) */
    const int *samplers;
    uint32_t sampler_count;
    sgl_ir_reg sampler_index;
} sgl_lower_var;

/* A run-time index into an access: element j of `count` lies off[j]
 * components after element 0 (linear: off[j] = j * stride, which
 * LOAD_INDEX/STORE_INDEX/UNIFORM_INDEX can follow). */
typedef struct sgl_lower_dyn {
    sgl_ir_reg index;
    uint32_t count, stride;
    bool linear;
    const int32_t *off;
} sgl_lower_dyn;

#define SGL_LOWER_MAX_DYN 4 /* run-time indices in one access (s[i].a[j]) */

/* An l-value (or any selected part of a value): components pos[0..n) of
 * var for element 0 of every run-time index, shifted by each index's
 * element offset. */
typedef struct sgl_lower_lval {
    sgl_lower_var *var;
    const sgl_glsl_type *type;
    uint32_t n;
    uint32_t *pos;
    sgl_lower_dyn dyn[SGL_LOWER_MAX_DYN];
    int ndyn;
} sgl_lower_lval;

/* The function being lowered (main or an inlined one). */
typedef struct sgl_lower_fn {
    const sgl_glsl_function *fn;
    bool is_main;
    sgl_lower_value ret;     /* the return value's registers (inlined, non-void; reg NULL until a return) */
    bool wrapped;            /* inlined inside the one-iteration loop (returns not only at the end) */
    sgl_ir_reg returned;     /* wrapped: bool, set by a return, breaks the loops around it */
    struct sgl_lower_fn *outer;
} sgl_lower_fn;

typedef struct sgl_lower_map_entry {
    const void *key;
    void *value;
} sgl_lower_map_entry;

typedef struct sgl_lower_map {
    sgl_lower_map_entry *e;
    uint32_t cap, used;
} sgl_lower_map;

struct sgl_lower {
    const sgl_glsl_lower_request *rq;
    sgl_glsl_log *log;
    sgl_ir_builder *b;
    sgl_glsl_arena arena;    /* everything lowering allocates */
    sgl_lower_map vars;      /* sgl_glsl_var * -> sgl_lower_var * */
    sgl_lower_map dyn_indexed; /* sgl_glsl_var * indexed with a run-time index somewhere */
    sgl_lower_var **globals; /* bound globals, for matching by name */
    int global_count, global_cap;
    sgl_lower_fn *fn;
    int inline_depth;
    uint32_t inlined;        /* calls inlined so far (a bound on the program's size) */
    int errors;
    bool builder_failed;     /* a builder call returned NOREG: it has an error for finish */
};

/* lower.c */
SGL_HIDDEN void *sgl_lower_alloc(sgl_lower *L, size_t size);
SGL_HIDDEN void *sgl_lower_map_get(const sgl_lower_map *m, const void *key);
SGL_HIDDEN void sgl_lower_map_put(sgl_lower *L, sgl_lower_map *m, const void *key, void *value);
/* Lowering stops (errors, builder failure): callers return early. */
SGL_HIDDEN bool sgl_lower_failed(const sgl_lower *L);
/* r, noting a builder failure when r is NOREG. */
SGL_HIDDEN sgl_ir_reg sgl_lower_check(sgl_lower *L, sgl_ir_reg r);
SGL_HIDDEN sgl_ir_reg sgl_lower_op1(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a);
SGL_HIDDEN sgl_ir_reg sgl_lower_op2(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg b);
SGL_HIDDEN sgl_ir_reg sgl_lower_op3(sgl_lower *L, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg b, sgl_ir_reg c);
SGL_HIDDEN sgl_ir_reg sgl_lower_temp(sgl_lower *L, sgl_ir_type t);
SGL_HIDDEN sgl_ir_type sgl_lower_ir_type(sgl_glsl_base base);
/* The IR types of t's flattened components (n = components). */
SGL_HIDDEN uint8_t *sgl_lower_flatten(sgl_lower *L, const sgl_glsl_type *t, uint32_t *n);
/* v's type, an unsized array sized by the largest constant index used
 * (GLSL 1.20 §4.1.9: the size is implicit). */
SGL_HIDDEN const sgl_glsl_type *sgl_lower_sized_type(sgl_lower *L, const sgl_glsl_var *v);
/* The storage of a variable: bound on first use (globals through the
 * request's bind, locals by their declaration). */
SGL_HIDDEN sgl_lower_var *sgl_lower_lookup(sgl_lower *L, const sgl_glsl_var *v);
/* New temps for a local of type t (consecutive and zero-started when
 * indexed at run time or holding an array). */
SGL_HIDDEN sgl_lower_var *sgl_lower_new_local(sgl_lower *L, const sgl_glsl_type *t, bool indexed);
/* A variable over the registers of a value (read-only selection). */
SGL_HIDDEN sgl_lower_var *sgl_lower_wrap_value(sgl_lower *L, const sgl_lower_value *v);
SGL_HIDDEN void sgl_lower_value_init(sgl_lower *L, sgl_lower_value *v, const sgl_glsl_type *t);
/* Fresh temps holding a copy of v. */
SGL_HIDDEN void sgl_lower_copy(sgl_lower *L, const sgl_lower_value *v, sgl_lower_value *out);
/* The value of a constant. */
SGL_HIDDEN void sgl_lower_const(sgl_lower *L, const sgl_glsl_const *c, sgl_lower_value *out);

/* lower_access.c */
SGL_HIDDEN bool sgl_lower_access(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_lval *out);
SGL_HIDDEN void sgl_lower_lval_whole(sgl_lower *L, sgl_lower_var *var, sgl_lower_lval *out);
SGL_HIDDEN void sgl_lower_read(sgl_lower *L, const sgl_lower_lval *lv, sgl_lower_value *out);
SGL_HIDDEN void sgl_lower_write(sgl_lower *L, const sgl_lower_lval *lv, const sgl_lower_value *v);
/* val reads registers of var. */
SGL_HIDDEN bool sgl_lower_overlaps(const sgl_lower_var *var, const sgl_lower_value *val);
/* The register component k of lv is written to when it is one (no
 * run-time index, writable storage), else NOREG. */
SGL_HIDDEN sgl_ir_reg sgl_lower_direct_reg(sgl_lower *L, const sgl_lower_lval *lv, uint32_t k);

/* lower_expr.c */
SGL_HIDDEN void sgl_lower_expr(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out);
/* A scalar bool condition's register. */
SGL_HIDDEN sgl_ir_reg sgl_lower_cond(sgl_lower *L, const sgl_glsl_expr *e);
/* The expression may change state (assignments, ++/--, user calls). */
SGL_HIDDEN bool sgl_lower_has_side_effects(const sgl_glsl_expr *e);
/* The expression's value is registers made for it alone (arithmetic,
 * negation, conversion, a user function's result), which a new variable
 * may take over. */
SGL_HIDDEN bool sgl_lower_fresh_value(const sgl_glsl_expr *e);
/* A component converted to another base type (§5.4.1). */
SGL_HIDDEN sgl_ir_reg sgl_lower_convert(sgl_lower *L, sgl_ir_reg r, sgl_glsl_base to);

/* An expression whose value is not used (statements, for increments,
 * the left of a comma): x++ as ++x. */
SGL_HIDDEN void sgl_lower_discard_expr(sgl_lower *L, const sgl_glsl_expr *e);

/* lower_call.c */
SGL_HIDDEN void sgl_lower_call(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out);
/* The body of main (or an inlined function) inside fn's context. */
SGL_HIDDEN void sgl_lower_function_body(sgl_lower *L, sgl_lower_fn *fn, const sgl_glsl_stmt *body);

/* lower_stmt.c */
SGL_HIDDEN void sgl_lower_stmt(sgl_lower *L, const sgl_glsl_stmt *s);
SGL_HIDDEN bool sgl_lower_stmt_has_return(const sgl_glsl_stmt *s);
/* Temps for an inlined function's return value, once. */
SGL_HIDDEN void sgl_lower_return_regs(sgl_lower *L, sgl_lower_fn *f);
/* Marks the variables indexed at run time in the statement's expressions. */
SGL_HIDDEN void sgl_lower_scan_stmt(sgl_lower *L, const sgl_glsl_stmt *s);
SGL_HIDDEN void sgl_lower_scan_expr(sgl_lower *L, const sgl_glsl_expr *e);

#endif
