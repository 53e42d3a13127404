/* The inspector's matrix compositions: for each matrix stack level, the
 * factors applied since its last load, named from the matrices themselves
 * (course notes Part I, "Order of transformations": C = I·T·R·S, the factor
 * written last applied to vertices first). Followed while SOFTGL_TRACE is
 * set, from api/gl_matrix.c's load_current/mult_current and glPushMatrix. */
#include "trace/trace.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define HISTORY_STACKS 32 /* stacks followed at once (6 per context) */
#define HISTORY_TEXT 256

typedef struct stack_history {
    const sgl_matrix_stack *stack; /* key; NULL: free */
    char text[SGL_MAX_MODELVIEW_STACK][HISTORY_TEXT];
    bool known[SGL_MAX_MODELVIEW_STACK];
    /* The level's matrix after the last recorded factor: a text is only
     * shown while the stack still holds it (not, say, for a new context's
     * stack at a freed one's address). */
    sgl_mat4 after[SGL_MAX_MODELVIEW_STACK];
} stack_history;

static stack_history histories[HISTORY_STACKS];
static int next_victim;
static pthread_mutex_t history_lock = PTHREAD_MUTEX_INITIALIZER;

static bool near(float a, float b) { return fabsf(a - b) <= 1e-5f * (1.0f + fabsf(b)); }

/* Shortest text that reads back as v to about 6 digits. */
static void number(char *out, size_t size, float v)
{
    if (fabsf(v) < 5e-7f) v = 0.0f;
    snprintf(out, size, "%.6g", (double)v);
}

static bool upper3_identity(const sgl_mat4 *m)
{
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            if (!near(m->m[c * 4 + r], r == c ? 1.0f : 0.0f)) return false;
    return true;
}

static bool affine(const sgl_mat4 *m)
{
    return near(m->m[3], 0) && near(m->m[7], 0) && near(m->m[11], 0) && near(m->m[15], 1);
}

static bool no_translation(const sgl_mat4 *m) { return near(m->m[12], 0) && near(m->m[13], 0) && near(m->m[14], 0); }

/* A rotation: orthonormal columns, determinant +1. Its angle from the
 * trace (1 + 2 cos a) and axis from the antisymmetric part. */
static bool rotation(const sgl_mat4 *m, float *angle, float axis[3])
{
    const float *a = m->m;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            float d = a[i * 4] * a[j * 4] + a[i * 4 + 1] * a[j * 4 + 1] + a[i * 4 + 2] * a[j * 4 + 2];
            if (!near(d, i == j ? 1.0f : 0.0f)) return false;
        }
    float det = a[0] * (a[5] * a[10] - a[9] * a[6]) - a[4] * (a[1] * a[10] - a[9] * a[2]) +
                a[8] * (a[1] * a[6] - a[5] * a[2]);
    if (!near(det, 1.0f)) return false;
    double c = (a[0] + a[5] + a[10] - 1.0) * 0.5;
    c = c > 1 ? 1 : c < -1 ? -1 : c;
    double ang = acos(c);
    double x = a[6] - a[9], y = a[8] - a[2], z = a[1] - a[4];
    double len = sqrt(x * x + y * y + z * z);
    if (len < 1e-6) {
        /* 180 degrees: the axis from the diagonal of (R + I)/2 = uu^T. */
        x = sqrt(fmax(0.0, (a[0] + 1) * 0.5));
        y = sqrt(fmax(0.0, (a[5] + 1) * 0.5));
        z = sqrt(fmax(0.0, (a[10] + 1) * 0.5));
        if (a[1] < 0) y = -y;
        if (a[2] < 0) z = -z;
        len = sqrt(x * x + y * y + z * z);
        if (len < 1e-6) return false;
    }
    /* R(a, u) = R(360 - a, -u): the axis whose largest component is
     * positive, so the course's R(210, 0,1,0) reads as written. */
    double big = fabs(x) >= fabs(y) && fabs(x) >= fabs(z) ? x : fabs(y) >= fabs(z) ? y : z;
    if (big < 0) {
        x = -x, y = -y, z = -z;
        ang = 2.0 * M_PI - ang;
    }
    *angle = (float)(ang * 180.0 / M_PI);
    axis[0] = (float)(x / len);
    axis[1] = (float)(y / len);
    axis[2] = (float)(z / len);
    return true;
}

void sgl_trace_matrix_name(const sgl_mat4 *m, char *out, size_t size)
{
    char a[32], b[32], c[32], d[32];
    if (affine(m) && upper3_identity(m)) {
        if (no_translation(m)) {
            snprintf(out, size, "I");
            return;
        }
        number(a, sizeof a, m->m[12]), number(b, sizeof b, m->m[13]), number(c, sizeof c, m->m[14]);
        snprintf(out, size, "T(%s,%s,%s)", a, b, c);
        return;
    }
    if (affine(m) && no_translation(m)) {
        const float *e = m->m;
        if (near(e[1], 0) && near(e[2], 0) && near(e[4], 0) && near(e[6], 0) && near(e[8], 0) && near(e[9], 0)) {
            number(a, sizeof a, e[0]), number(b, sizeof b, e[5]), number(c, sizeof c, e[10]);
            snprintf(out, size, "S(%s,%s,%s)", a, b, c);
            return;
        }
        float angle, axis[3];
        if (rotation(m, &angle, axis)) {
            number(a, sizeof a, angle), number(b, sizeof b, axis[0]), number(c, sizeof c, axis[1]);
            number(d, sizeof d, axis[2]);
            snprintf(out, size, "R(%s,%s,%s,%s)", a, b, c, d);
            return;
        }
    }
    /* glFrustum/gluPerspective: w' = -z. */
    if (near(m->m[11], -1.0f) && near(m->m[15], 0.0f)) {
        snprintf(out, size, "P");
        return;
    }
    snprintf(out, size, "M");
}

static stack_history *history_of(const sgl_matrix_stack *s, bool create)
{
    for (int i = 0; i < HISTORY_STACKS; i++)
        if (histories[i].stack == s) return &histories[i];
    if (!create) return NULL;
    for (int i = 0; i < HISTORY_STACKS; i++)
        if (!histories[i].stack) {
            histories[i].stack = s;
            return &histories[i];
        }
    stack_history *h = &histories[next_victim];
    next_victim = (next_victim + 1) % HISTORY_STACKS;
    memset(h, 0, sizeof *h);
    h->stack = s;
    return h;
}

void sgl_trace_matrix_op(const sgl_matrix_stack *s, const sgl_mat4 *m, bool load)
{
    if (s->depth < 0 || s->depth >= SGL_MAX_MODELVIEW_STACK) return;
    char name[128];
    sgl_trace_matrix_name(m, name, sizeof name);
    pthread_mutex_lock(&history_lock);
    stack_history *h = history_of(s, true);
    const int d = s->depth;
    char *t = h->text[d];
    /* Called before the command changes the level. */
    bool known = h->known[d] && !memcmp(&h->after[d], &s->m[d], sizeof s->m[d]);
    if (load || !known) {
        /* A load starts over; a multiply of a level whose factors are not
         * known shows what it applies to: I, or "?". */
        char before[128];
        sgl_trace_matrix_name(&s->m[d], before, sizeof before);
        snprintf(t, HISTORY_TEXT, "%s%s%s", load ? "" : strcmp(before, "I") ? "?" : "I", load ? "" : "\u00b7", name);
        h->known[d] = true;
    } else {
        size_t len = strlen(t);
        if (len + strlen(name) + 4 < HISTORY_TEXT)
            snprintf(t + len, HISTORY_TEXT - len, "\u00b7%s", name);
        else if (len + 4 < HISTORY_TEXT && strcmp(t + len - 3, "...") != 0)
            snprintf(t + len, HISTORY_TEXT - len, "...");
    }
    if (load)
        h->after[d] = *m;
    else
        sgl_mat4_mul(&h->after[d], &s->m[d], m); /* what mult_current computes next */
    pthread_mutex_unlock(&history_lock);
}

void sgl_trace_matrix_push(const sgl_matrix_stack *s)
{
    if (s->depth < 1 || s->depth >= SGL_MAX_MODELVIEW_STACK) return;
    pthread_mutex_lock(&history_lock);
    stack_history *h = history_of(s, false);
    if (h) {
        memcpy(h->text[s->depth], h->text[s->depth - 1], HISTORY_TEXT);
        h->known[s->depth] = h->known[s->depth - 1];
        h->after[s->depth] = h->after[s->depth - 1];
    }
    pthread_mutex_unlock(&history_lock);
}

const char *sgl_trace_matrix_composition(const sgl_matrix_stack *s)
{
    /* Read while drawing on the thread that changes the matrices. */
    static _Thread_local char out[HISTORY_TEXT];
    pthread_mutex_lock(&history_lock);
    stack_history *h = history_of(s, false);
    int d = s->depth;
    bool known = h && d >= 0 && d < SGL_MAX_MODELVIEW_STACK && h->known[d] &&
                 !memcmp(&h->after[d], &s->m[d], sizeof s->m[d]);
    if (known) {
        snprintf(out, sizeof out, "%s", h->text[d]);
    } else {
        /* No recorded factors: the identity (a stack's initial value), or unknown. */
        char name[128];
        sgl_trace_matrix_name(&s->m[d], name, sizeof name);
        snprintf(out, sizeof out, "%s", strcmp(name, "I") ? "?" : "I");
    }
    pthread_mutex_unlock(&history_lock);
    return out;
}
