/* L-values and the selection of parts of values (GLSL 1.20 §5.5-§5.7):
 * variables, struct fields, constant and run-time indices into arrays,
 * matrices and vectors, swizzles. An access is a list of component
 * positions in one variable, plus the run-time indices met on the way;
 * reads and writes through it go to registers, uniform words or slots,
 * with LOAD_INDEX/STORE_INDEX/UNIFORM_INDEX where the storage is an array
 * the IR can index (the innermost index), and per-element selects where it
 * is not (outer indices, swizzled vectors, slots). */
#include "glsl/lower_internal.h"

void sgl_lower_lval_whole(sgl_lower *L, sgl_lower_var *var, sgl_lower_lval *out)
{
    out->var = var;
    out->type = var->type;
    out->n = var->n;
    out->pos = sgl_lower_alloc(L, (size_t)(var->n ? var->n : 1) * sizeof *out->pos);
    for (uint32_t k = 0; k < var->n; k++)
        out->pos[k] = k;
    out->ndyn = 0;
}

/* Components [first, first + n) of the access as a new one of type t. */
static void narrow(sgl_lower *L, sgl_lower_lval *lv, uint32_t first, const sgl_glsl_type *t)
{
    uint32_t n = (uint32_t)sgl_glsl_type_components(t);
    if (first + n > lv->n) {
        sgl_lower_error(L, "internal: selection out of its value");
        n = first < lv->n ? lv->n - first : 0;
    }
    lv->pos += first;
    lv->n = n;
    lv->type = t;
}

/* x[i] with a run-time i: `count` elements of `stride` components. */
static void index_dynamic(sgl_lower *L, sgl_lower_lval *lv, sgl_ir_reg index, uint32_t count, uint32_t stride,
                          const sgl_glsl_type *elem)
{
    if (lv->ndyn == SGL_LOWER_MAX_DYN || (uint64_t)count * stride > lv->n) {
        sgl_lower_error(L, "too many run-time indices in one access");
        return;
    }
    int32_t *off = sgl_lower_alloc(L, count * sizeof *off);
    bool linear = true;
    for (uint32_t j = 0; j < count; j++) {
        off[j] = (int32_t)lv->pos[j * stride] - (int32_t)lv->pos[0];
        for (uint32_t k = 1; k < stride; k++)
            if ((int32_t)lv->pos[j * stride + k] - (int32_t)lv->pos[k] != off[j]) {
                sgl_lower_error(L, "internal: elements of different shapes");
                return;
            }
        linear = linear && off[j] == (int32_t)j * (count > 1 ? off[1] : 1);
    }
    sgl_lower_dyn *d = &lv->dyn[lv->ndyn++];
    d->index = index;
    d->count = count;
    d->off = off;
    d->stride = count > 1 ? (uint32_t)off[1] : 1;
    d->linear = linear && d->stride > 0 && d->stride <= 0xffff;
    narrow(L, lv, 0, elem);
}

bool sgl_lower_access(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_lval *out)
{
    switch (e->kind) {
    case SGL_GLSL_EXPR_VAR:
        sgl_lower_lval_whole(L, sgl_lower_lookup(L, e->var), out);
        return true;
    case SGL_GLSL_EXPR_FIELD:
        if (!sgl_lower_access(L, e->args[0], out))
            return false;
        narrow(L, out, (uint32_t)sgl_glsl_type_field_offset(e->args[0]->type, e->field), e->type);
        return true;
    case SGL_GLSL_EXPR_SWIZZLE: {
        if (!sgl_lower_access(L, e->args[0], out))
            return false;
        uint32_t *pos = sgl_lower_alloc(L, 4 * sizeof *pos);
        for (int k = 0; k < e->swizzle_count; k++)
            pos[k] = (uint32_t)e->swizzle[k] < out->n ? out->pos[e->swizzle[k]] : out->pos[0];
        out->pos = pos;
        out->n = (uint32_t)e->swizzle_count;
        out->type = e->type;
        return true;
    }
    case SGL_GLSL_EXPR_INDEX: {
        if (!sgl_lower_access(L, e->args[0], out))
            return false;
        const sgl_glsl_type *t = e->args[0]->type;
        uint32_t count = t->base == SGL_GLSL_ARRAY ? (uint32_t)t->length
                         : sgl_glsl_type_is_matrix(t) ? (uint32_t)t->cols
                                                      : (uint32_t)t->rows;
        uint32_t stride = (uint32_t)sgl_glsl_type_components(e->type);
        if (t->base == SGL_GLSL_ARRAY && count == 0 && stride)
            count = out->n / stride; /* an unsized built-in, sized by its uses */
        if (e->args[1]->value) {
            int i = e->args[1]->value->v[0].i;
            if (i < 0 || (uint32_t)i >= count) {
                sgl_lower_error(L, "index %d out of range", i);
                return false;
            }
            narrow(L, out, (uint32_t)i * stride, e->type);
            return true;
        }
        sgl_lower_value idx;
        sgl_lower_expr(L, e->args[1], &idx);
        if (sgl_lower_failed(L) || !count || !stride)
            return false;
        index_dynamic(L, out, idx.reg[0], count, stride, e->type);
        return true;
    }
    default: {
        /* any other value: its registers, read-only */
        sgl_lower_value v;
        sgl_lower_expr(L, e, &v);
        if (sgl_lower_failed(L))
            return false;
        sgl_lower_lval_whole(L, sgl_lower_wrap_value(L, &v), out);
        return true;
    }
    }
}

static uint32_t slot_of(const sgl_lower_var *v, uint32_t k)
{
    const sgl_glsl_type *t = v->type, *elem = t->base == SGL_GLSL_ARRAY ? t->elem : t;
    uint32_t ec = (uint32_t)sgl_glsl_type_components(elem);
    uint32_t e = ec ? k / ec : 0, r = ec ? k % ec : k;
    uint32_t rows = elem->base == SGL_GLSL_STRUCT ? ec : (uint32_t)(elem->rows ? elem->rows : 1);
    uint32_t col = r / rows, row = r % rows;
    uint32_t es = v->bind.elem_stride ? v->bind.elem_stride : ec;
    uint32_t cs = v->bind.col_stride ? v->bind.col_stride : rows;
    return v->bind.base + e * es + col * cs + row;
}

/* The register of component p of var (made on first use for uniforms and slots). */
static sgl_ir_reg var_reg(sgl_lower *L, sgl_lower_var *v, uint32_t p)
{
    if (p >= v->n) {
        sgl_lower_error(L, "internal: component out of its variable");
        return SGL_IR_NOREG;
    }
    if (v->ctype[p] == SGL_LOWER_SAMPLER || v->reg[p] != SGL_IR_NOREG || v->kind == SGL_LOWER_VAR_REGS)
        return v->reg[p];
    sgl_ir_type t = (sgl_ir_type)v->ctype[p];
    if (v->kind == SGL_LOWER_VAR_UNIFORM)
        v->reg[p] = sgl_ir_uniform(L->b, t, v->bind.base + p);
    else if (v->output)
        v->reg[p] = sgl_ir_output(L->b, t, slot_of(v, p));
    else
        v->reg[p] = sgl_ir_input(L->b, t, slot_of(v, p));
    return sgl_lower_check(L, v->reg[p]);
}

static sgl_ir_reg is_element(sgl_lower *L, sgl_ir_reg index, uint32_t j)
{
    return sgl_lower_op2(L, SGL_IR_IEQ, index, sgl_ir_const_i(L->b, (int32_t)j));
}

/* Component at position p (+ the run-time indices from term t on). */
static sgl_ir_reg read_at(sgl_lower *L, const sgl_lower_lval *lv, int64_t p, int t)
{
    sgl_lower_var *v = lv->var;
    if (t >= lv->ndyn || t >= SGL_LOWER_MAX_DYN)
        return p >= 0 && p < (int64_t)v->n ? var_reg(L, v, (uint32_t)p) : var_reg(L, v, v->n);
    const sgl_lower_dyn *d = &lv->dyn[t];
    if (t == lv->ndyn - 1 && d->linear && p >= 0 && p < (int64_t)v->n) {
        if (v->kind == SGL_LOWER_VAR_REGS && v->consecutive)
            return sgl_lower_check(L, sgl_ir_load_index(L->b, v->reg[0] + (uint32_t)p, d->count, d->stride, d->index));
        if (v->kind == SGL_LOWER_VAR_UNIFORM)
            return sgl_lower_check(L, sgl_ir_uniform_index(L->b, (sgl_ir_type)v->ctype[p], v->bind.base + (uint32_t)p,
                                                           d->count, d->stride, d->index));
    }
    /* element 0 unless the index names another one */
    sgl_ir_reg r = read_at(L, lv, p + d->off[0], t + 1);
    for (uint32_t j = 1; j < d->count && !sgl_lower_failed(L); j++)
        r = sgl_lower_op3(L, SGL_IR_SELECT, is_element(L, d->index, j), read_at(L, lv, p + d->off[j], t + 1), r);
    return r;
}

/* value into position p (+ indices from term t on) in the lanes of guard
 * (NOREG: all). GLSL 1.20 §4.1.9: an index out of range writes nothing
 * defined; here it writes nothing. */
static void write_at(sgl_lower *L, const sgl_lower_lval *lv, int64_t p, int t, sgl_ir_reg guard, sgl_ir_reg value)
{
    sgl_lower_var *v = lv->var;
    if (t >= lv->ndyn || t >= SGL_LOWER_MAX_DYN) {
        sgl_ir_reg dst = p >= 0 && p < (int64_t)v->n ? var_reg(L, v, (uint32_t)p) : var_reg(L, v, v->n);
        if (guard == SGL_IR_NOREG)
            sgl_ir_mov(L->b, dst, value);
        else
            sgl_ir_emit(L->b, SGL_IR_SELECT, dst, guard, value, dst);
        return;
    }
    const sgl_lower_dyn *d = &lv->dyn[t];
    if (t == lv->ndyn - 1 && d->linear && p >= 0 && p < (int64_t)v->n && v->kind == SGL_LOWER_VAR_REGS && v->consecutive) {
        /* STORE_INDEX drops the lanes whose index is out of range: -1 outside guard */
        sgl_ir_reg index = guard == SGL_IR_NOREG
                               ? d->index
                               : sgl_lower_op3(L, SGL_IR_SELECT, guard, d->index, sgl_ir_const_i(L->b, -1));
        sgl_ir_store_index(L->b, v->reg[0] + (uint32_t)p, d->count, d->stride, index, value);
        return;
    }
    for (uint32_t j = 0; j < d->count && !sgl_lower_failed(L); j++) {
        sgl_ir_reg g = is_element(L, d->index, j);
        if (guard != SGL_IR_NOREG)
            g = sgl_lower_op2(L, SGL_IR_BAND, guard, g);
        write_at(L, lv, p + d->off[j], t + 1, g, value);
    }
}

/* The sampler at position p of an array indexed at run time (one index):
 * every element's sampler, for the lookup to choose from. */
static void dynamic_sampler(sgl_lower *L, const sgl_lower_lval *lv, uint32_t p, sgl_lower_value *out)
{
    if (lv->ndyn != 1) {
        sgl_lower_error(L, "samplers indexed by more than one run-time index");
        return;
    }
    const sgl_lower_dyn *d = &lv->dyn[0];
    int *s = sgl_lower_alloc(L, d->count * sizeof *s);
    for (uint32_t j = 0; j < d->count; j++) {
        int64_t q = (int64_t)p + d->off[j];
        s[j] = q >= 0 && q < (int64_t)lv->var->n ? (int)lv->var->reg[q] : out->sampler;
    }
    out->samplers = s;
    out->sampler_count = d->count;
    out->sampler_index = d->index;
}

void sgl_lower_read(sgl_lower *L, const sgl_lower_lval *lv, sgl_lower_value *out)
{
    sgl_lower_value_init(L, out, lv->type);
    sgl_lower_var *v = lv->var;
    for (uint32_t k = 0; k < lv->n && k < out->n && !sgl_lower_failed(L); k++) {
        uint32_t p = lv->pos[k];
        if (p < (int64_t)v->n && v->ctype[p] == SGL_LOWER_SAMPLER) {
            /* GLSL 1.20 indexes sampler arrays with constants only */
            out->reg[k] = var_reg(L, v, p);
            if (out->sampler < 0) {
                out->sampler = (int)out->reg[k];
                if (lv->ndyn) {
                    dynamic_sampler(L, lv, p, out);
                } else if (v->sampler_count) {
                    out->samplers = v->samplers;
                    out->sampler_count = v->sampler_count;
                    out->sampler_index = v->sampler_index;
                }
            }
            continue;
        }
        out->reg[k] = read_at(L, lv, p, 0);
    }
}

static bool writable(sgl_lower *L, const sgl_lower_var *v)
{
    if (v->kind == SGL_LOWER_VAR_UNIFORM || (v->kind == SGL_LOWER_VAR_SLOTS && !v->output)) {
        sgl_lower_error(L, "internal: a write to a read-only variable");
        return false;
    }
    return true;
}

/* The value reads registers of var itself (v = v.yx, s = s.inner...):
 * writing component by component would read what it has just written. */
bool sgl_lower_overlaps(const sgl_lower_var *v, const sgl_lower_value *val)
{
    if (v->kind == SGL_LOWER_VAR_UNIFORM)
        return false;
    for (uint32_t k = 0; k < val->n; k++) {
        sgl_ir_reg r = val->reg[k];
        if (r == SGL_IR_NOREG)
            continue;
        if (v->consecutive) {
            if (r >= v->reg[0] && r - v->reg[0] < v->n)
                return true;
            continue;
        }
        for (uint32_t p = 0; p < v->n; p++)
            if (v->reg[p] == r && v->ctype[p] != SGL_LOWER_SAMPLER)
                return true;
    }
    return false;
}

void sgl_lower_write(sgl_lower *L, const sgl_lower_lval *lv, const sgl_lower_value *value)
{
    sgl_lower_var *v = lv->var;
    if (!writable(L, v) || sgl_lower_failed(L))
        return;
    sgl_lower_value copy;
    const sgl_lower_value *val = value;
    if (sgl_lower_overlaps(v, value)) {
        sgl_lower_copy(L, value, &copy);
        val = &copy;
    }
    for (uint32_t k = 0; k < lv->n && k < val->n && !sgl_lower_failed(L); k++) {
        uint32_t p = lv->pos[k];
        if (p < (int64_t)v->n && v->ctype[p] == SGL_LOWER_SAMPLER) {
            v->reg[p] = val->reg[k]; /* a sampler parameter takes its argument's index */
            v->samplers = val->samplers;
            v->sampler_count = val->sampler_count;
            v->sampler_index = val->sampler_index;
            continue;
        }
        write_at(L, lv, p, 0, SGL_IR_NOREG, val->reg[k]);
    }
}

sgl_ir_reg sgl_lower_direct_reg(sgl_lower *L, const sgl_lower_lval *lv, uint32_t k)
{
    sgl_lower_var *v = lv->var;
    if (lv->ndyn || k >= lv->n || lv->pos[k] >= v->n || v->ctype[lv->pos[k]] == SGL_LOWER_SAMPLER ||
        v->kind == SGL_LOWER_VAR_UNIFORM || (v->kind == SGL_LOWER_VAR_SLOTS && !v->output))
        return SGL_IR_NOREG;
    return var_reg(L, v, lv->pos[k]);
}
