/* Per-vertex lighting on a random but reproducible state (argv[1] = seed):
 * prints the lit primary colour of NV vertices, one "r g b a" line each.
 *
 * Built twice from this one file (tests/light/CMakeLists.txt):
 *  - light_fb_mesa (-DUSE_MESA): plain OSMesa client of the system Mesa;
 *    the colours come from feedback mode (GL_3D_COLOR), i.e. Mesa's own
 *    vertex lighting, with no rasterization involved.
 *  - light_fb_sgl: the same state set through softgl's gl* entry points and
 *    the vertices lit with sgl_eye_normal + sgl_light_vertex.
 * light_feedback_test runs both (Mesa with LD_LIBRARY_PATH unset, so no
 * softgl drop-in can stand in for it) and compares the numbers.
 *
 * Excluded on purpose: shininess 0 together with a light that is attenuated
 * or a spot light, where Mesa 22.3 (llvmpipe) computes (n.VP)^(n.VP) instead
 * of (n.h)^0 = 1 for the specular factor; docs/LIGHTING.md. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef USE_MESA
#include <GL/gl.h>
#include <GL/osmesa.h>
#else
#include "geom/light.h"
#include "math/mat4.h"
#include "state/context.h"
#endif

static uint64_t rs;
static uint64_t rnext(void)
{
    uint64_t z = (rs += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static float rf(float lo, float hi) { return lo + (hi - lo) * (float)(rnext() >> 40) * (1.0f / 16777216.0f); }
static int ri(int n) { return (int)(rnext() % (uint64_t)n); }

#define NV 400

#ifdef USE_MESA
/* The library really mapped for OSMesa must be the system's (decided by
 * file names, tests/ref/sgl_maps.c). */
#include "sgl_maps.h"
static int system_osmesa_loaded(void)
{
    char lib[1024];
    return sgl_mapped_osmesa(lib, sizeof lib) == 1 && !strstr(strrchr(lib, '/'), "libsoftgl");
}
#endif

int main(int argc, char **argv)
{
    int seed = argc > 1 ? atoi(argv[1]) : 1;
    rs = (uint64_t)seed * 7919u;
#ifdef USE_MESA
    OSMesaContext om = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    if (!om || !OSMesaMakeCurrent(om, buf, GL_UNSIGNED_BYTE, 16, 16)) return 2;
    if (!system_osmesa_loaded()) {
        fprintf(stderr, "not the system libOSMesa\n");
        return 3;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1000, 1000, -1000, 1000, -1000, 1000);
    glMatrixMode(GL_MODELVIEW);
#else
    sgl_context *ctx = sgl_context_create();
    sgl_set_current_context(ctx);
#endif
    /* model-view: translation * rotation * uniform scale */
    float ang = rf(0, 360), ax = rf(-1, 1), ay = rf(-1, 1), az = rf(-1, 1);
    float tx = rf(-3, 3), ty = rf(-3, 3), tz = rf(-10, -2);
    float sc = ri(2) ? 1.0f : rf(0.5f, 2.0f);
#ifdef USE_MESA
    glLoadIdentity();
    glTranslatef(tx, ty, tz);
    glRotatef(ang, ax, ay, az);
    glScalef(sc, sc, sc);
#else
    {
        sgl_mat4 t, r, s, m;
        sgl_mat4_translation(&t, tx, ty, tz);
        sgl_mat4_rotation(&r, ang, ax, ay, az);
        sgl_mat4_scaling(&s, sc, sc, sc);
        sgl_mat4_mul(&m, &t, &r);
        sgl_mat4_mul(&ctx->transform.modelview.m[0], &m, &s);
        sgl_invalidate(ctx);
    }
#endif
    int nrm = ri(2);
    if (sc != 1.0f) glEnable(nrm ? GL_NORMALIZE : GL_RESCALE_NORMAL);
    glEnable(GL_LIGHTING);
    int nl = 1 + ri(8), any_att = 0;
    for (int i = 0; i < nl; i++) {
        GLenum L = GL_LIGHT0 + ri(8);
        glEnable(L);
        float a[4] = {rf(0, 0.3f), rf(0, 0.3f), rf(0, 0.3f), 1};
        float d[4] = {rf(0, 1), rf(0, 1), rf(0, 1), rf(0, 1)};
        float s[4] = {rf(0, 1), rf(0, 1), rf(0, 1), 1};
        glLightfv(L, GL_AMBIENT, a);
        glLightfv(L, GL_DIFFUSE, d);
        glLightfv(L, GL_SPECULAR, s);
        int positional = ri(2);
        float p[4] = {rf(-5, 5), rf(-5, 5), rf(-5, 5), positional ? 1.0f : 0.0f};
        if (positional && ri(3) == 0) {
            p[0] *= 2;
            p[1] *= 2;
            p[2] *= 2;
            p[3] = 2;
        }
        glLightfv(L, GL_POSITION, p);
        /* spots on directional lights too: the spec (and Mesa) apply the cone */
        if (ri(2)) {
            float sd[3] = {rf(-1, 1), rf(-1, 1), rf(-1, 1)};
            glLightfv(L, GL_SPOT_DIRECTION, sd);
            glLightf(L, GL_SPOT_CUTOFF, ri(8) ? rf(5, 90) : 90.0f);
            glLightf(L, GL_SPOT_EXPONENT, ri(2) ? 0 : rf(0, 128));
            any_att = 1;
        }
        if (positional && ri(2)) {
            glLightf(L, GL_CONSTANT_ATTENUATION, rf(0.2f, 2));
            glLightf(L, GL_LINEAR_ATTENUATION, rf(0, 0.5f));
            glLightf(L, GL_QUADRATIC_ATTENUATION, rf(0, 0.1f));
            any_att = 1;
        }
    }
    float ma[4] = {rf(0, 1), rf(0, 1), rf(0, 1), 1}, md[4] = {rf(0, 1), rf(0, 1), rf(0, 1), rf(0, 1)};
    float ms[4] = {rf(0, 1), rf(0, 1), rf(0, 1), 1}, me[4] = {rf(0, 0.2f), rf(0, 0.2f), rf(0, 0.2f), 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, me);
    float shin = ri(4) ? rf(1, 128) : (any_att ? 1.0f : 0.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shin);
    float gam[4] = {rf(0, 0.3f), rf(0, 0.3f), rf(0, 0.3f), 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gam);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, ri(2));
    int cm = ri(3) == 0;
    if (cm) {
        static const GLenum modes[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
        glColorMaterial(GL_FRONT_AND_BACK, modes[ri(5)]);
        glEnable(GL_COLOR_MATERIAL);
    }
#ifdef USE_MESA
    static GLfloat fb[NV * 8 + 64];
    glFeedbackBuffer(NV * 8 + 64, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
#else
    sgl_update_derived(ctx);
    static float out[NV][4];
#endif
    for (int v = 0; v < NV; v++) {
        float n[3] = {rf(-1, 1), rf(-1, 1), rf(-1, 1)};
        float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int k = 0; k < 3; k++) n[k] /= len;
        float o[4] = {rf(-2, 2), rf(-2, 2), rf(-2, 2), 1};
        float col[4] = {rf(0, 1), rf(0, 1), rf(0, 1), rf(0, 1)};
#ifdef USE_MESA
        glColor4fv(col);
        glNormal3fv(n);
        glVertex4fv(o);
#else
        /* what the vertex stage does: glColor tracks the colour material,
         * then eye coordinates, eye normal, lighting */
        if (cm) sgl_lighting_track_color(ctx, col);
        sgl_vertex vx;
        sgl_mat4_transform(vx.eye, &ctx->transform.modelview.m[0], o);
        float en[3];
        sgl_eye_normal(ctx, n, en);
        sgl_light_vertex(ctx, vx.eye, en, col, &vx);
        memcpy(out[v], vx.color[0], sizeof(out[v]));
#endif
    }
#ifdef USE_MESA
    glEnd();
    int nvals = glRenderMode(GL_RENDER);
    int v = 0;
    for (int i = 0; i + 8 <= nvals && v < NV; i += 8, v++) {
        if (fb[i] != GL_POINT_TOKEN) return 4;
        printf("%.6f %.6f %.6f %.6f\n", fb[i + 4], fb[i + 5], fb[i + 6], fb[i + 7]);
    }
    if (v != NV) return 5;
    OSMesaDestroyContext(om);
#else
    for (int v = 0; v < NV; v++) printf("%.6f %.6f %.6f %.6f\n", out[v][0], out[v][1], out[v][2], out[v][3]);
    sgl_context_destroy(ctx);
#endif
    return 0;
}
