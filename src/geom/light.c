/* The OpenGL 2.1 lighting equation (spec section 2.14.1), evaluated per
 * vertex in eye coordinates, plus normal transformation (2.11.3), colour
 * material tracking (2.14.3) and fog (3.10).
 *
 * For light i, with V the vertex, P_pli the light position, n the normal:
 *
 *   c = e_cm + a_cm*a_cs
 *     + sum_i att_i * spot_i * [ a_cm*a_cli + (n (.) VP_pli) d_cm*d_cli
 *                                + f_i (n (.) h_i)^s_rm s_cm*s_cli ]
 *
 * where x (.) y = max(x . y, 0), VP_pli is the unit vector from V to the
 * light (the normalised position itself for a directional light),
 * f_i = 1 if n (.) VP_pli != 0 else 0, h_i = VP_pli + VP_e normalised
 * (VP_e = (0,0,1) for an infinite viewer, the unit vector from V to the eye
 * for GL_LIGHT_MODEL_LOCAL_VIEWER), att_i = 1/(k0 + k1 d + k2 d^2) for a
 * positional light (d = |V P_pli|), 1 for a directional one.
 *
 * Spot factor. The course notes (Part I, "GL_SPOT_EXPONENT", formula (4))
 * summarise e_spot as <N, L>^e, zero when "the angle between N and L" exceeds
 * the cutoff. The specification instead uses the angle between the
 * light-to-vertex direction P_pli->V and the spot direction s_dli:
 *   spot_i = (P_pliV (.) s^_dli)^s_rli  if cutoff != 180 and P_pliV . s^_dli >= cos(cutoff)
 *          = 0                          if cutoff != 180 and outside that cone
 *          = 1                          if cutoff == 180.
 * We follow the specification (and so match Mesa); the normal does not enter
 * the spot factor. The spec applies the cone to directional lights too (with
 * P_pliV = -VP_pli); we do the same. */
#include "geom/light.h"

#include <math.h>
#include <string.h>

#define SGL_PI 3.14159265358979323846

static inline float dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Normalise in place; a zero vector stays zero. */
static inline void normalize3(float v[3])
{
    float len2 = dot3(v, v);
    if (len2 > 0.0f) {
        float inv = 1.0f / sqrtf(len2);
        v[0] *= inv;
        v[1] *= inv;
        v[2] *= inv;
    }
}

static void derive(const sgl_light *l, sgl_light_derived *d)
{
    d->valid = true;
    d->positional = l->position[3] != 0.0f;
    if (d->positional) {
        float inv_w = 1.0f / l->position[3];
        for (int k = 0; k < 3; k++) d->pos[k] = l->position[k] * inv_w;
        memset(d->vp_inf, 0, sizeof(d->vp_inf));
        memset(d->h_inf, 0, sizeof(d->h_inf));
    } else {
        memset(d->pos, 0, sizeof(d->pos));
        memcpy(d->vp_inf, l->position, sizeof(d->vp_inf));
        normalize3(d->vp_inf);
        d->h_inf[0] = d->vp_inf[0];
        d->h_inf[1] = d->vp_inf[1];
        d->h_inf[2] = d->vp_inf[2] + 1.0f;
        normalize3(d->h_inf);
    }
    d->attenuated = d->positional && !(l->constant_attenuation == 1.0f && l->linear_attenuation == 0.0f &&
                                       l->quadratic_attenuation == 0.0f);
    d->spot = l->spot_cutoff != 180.0f;
    memcpy(d->spot_dir, l->spot_direction, sizeof(d->spot_dir));
    normalize3(d->spot_dir);
    if (l->spot_cutoff == 90.0f) {
        /* cos(pi/2) is not exactly 0 in floating point; make a vertex at
         * exactly 90 degrees lie on the cone, whichever way it rounds. */
        d->cos_cutoff = 0.0f;
    } else if (d->spot) {
        d->cos_cutoff = (float)cos((double)l->spot_cutoff * (SGL_PI / 180.0));
    } else {
        d->cos_cutoff = -1.0f;
    }
}

void sgl_light_derive(sgl_light *light) { derive(light, &light->d); }

void sgl_eye_normal(const sgl_context *ctx, const float obj_normal[3], float out[3])
{
    /* n' = n M^-1 as a row vector (spec 2.11.3) = (M^-1)^T n as a column
     * vector; normal_matrix holds (M^-1)^T, column-major. */
    const float *m = ctx->normal_matrix.m;
    float x = obj_normal[0], y = obj_normal[1], z = obj_normal[2];
    float n0 = m[0] * x + m[4] * y + m[8] * z;
    float n1 = m[1] * x + m[5] * y + m[9] * z;
    float n2 = m[2] * x + m[6] * y + m[10] * z;
    if (ctx->transform.normalize) {
        /* Normalising makes a preceding rescale irrelevant. */
        float len2 = n0 * n0 + n1 * n1 + n2 * n2;
        if (len2 > 0.0f) {
            float inv = 1.0f / sqrtf(len2);
            n0 *= inv;
            n1 *= inv;
            n2 *= inv;
        }
    } else if (ctx->transform.rescale_normal) {
        /* f = 1/sqrt(m31^2 + m32^2 + m33^2), m3j the third row of M^-1's
         * upper 3x3 = the third column of (M^-1)^T = m[8], m[9], m[10]. */
        float s2 = m[8] * m[8] + m[9] * m[9] + m[10] * m[10];
        if (s2 > 0.0f) {
            float f = 1.0f / sqrtf(s2);
            n0 *= f;
            n1 *= f;
            n2 *= f;
        }
    }
    out[0] = n0;
    out[1] = n1;
    out[2] = n2;
}

/* The material of one face with GL_COLOR_MATERIAL applied: pointers into the
 * material, or to the vertex colour for the tracked property. */
typedef struct face_material {
    const float *ambient, *diffuse, *specular, *emission;
    float shininess;
} face_material;

static bool face_tracked(GLenum tracked_face, int face)
{
    return tracked_face == GL_FRONT_AND_BACK || (face == 0 ? tracked_face == GL_FRONT : tracked_face == GL_BACK);
}

static void face_setup(const sgl_lighting_state *L, int face, const float color[4], face_material *fm)
{
    const sgl_material *m = &L->material[face];
    fm->ambient = m->ambient;
    fm->diffuse = m->diffuse;
    fm->specular = m->specular;
    fm->emission = m->emission;
    fm->shininess = m->shininess;
    if (L->color_material && color && face_tracked(L->color_material_face, face)) {
        switch (L->color_material_mode) {
        case GL_EMISSION: fm->emission = color; break;
        case GL_AMBIENT: fm->ambient = color; break;
        case GL_DIFFUSE: fm->diffuse = color; break;
        case GL_SPECULAR: fm->specular = color; break;
        case GL_AMBIENT_AND_DIFFUSE:
            fm->ambient = color;
            fm->diffuse = color;
            break;
        default: break;
        }
    }
}

/* (n (.) h)^s with the spec's clamp n (.) h = max(n . h, 0); 0^0 = 1, so
 * with shininess 0 every vertex the light reaches (f_i = 1) gets the full
 * specular term, as Mesa does too. */
static inline float spec_power(float nh, float s)
{
    if (nh <= 0.0f) return s == 0.0f ? 1.0f : 0.0f;
    if (s == 0.0f) return 1.0f;
    if (s == 1.0f) return nh;
    return powf(nh, s);
}

/* The equation; `terms` (the inspector's, trace/) also receives each light's
 * factors and contributions. Inlined twice: with terms NULL (every vertex),
 * where the compiler drops those stores, and for sgl_light_vertex_terms. */
static inline __attribute__((always_inline)) void light_vertex(const sgl_context *ctx, const float eye[4],
                                                               const float eye_normal[3], const float color[4],
                                                               sgl_vertex *out, sgl_light_term *terms)
{
    const sgl_lighting_state *L = &ctx->lighting;
    const int nfaces = L->two_side ? 2 : 1;
    face_material fm[2];
    /* Accumulators: primary (emission, ambient, diffuse, and specular unless
     * separate) and specular (secondary under separate specular). */
    float pri[2][3], spc[2][3];

    for (int f = 0; f < nfaces; f++) {
        face_setup(L, f, color, &fm[f]);
        for (int k = 0; k < 3; k++) {
            pri[f][k] = fm[f].emission[k] + fm[f].ambient[k] * L->model_ambient[k];
            spc[f][k] = 0.0f;
        }
    }

    /* The vertex as a point (eye coordinates are homogeneous). */
    float V[3] = {eye[0], eye[1], eye[2]};
    if (eye[3] != 1.0f && eye[3] != 0.0f) {
        float inv_w = 1.0f / eye[3];
        V[0] *= inv_w;
        V[1] *= inv_w;
        V[2] *= inv_w;
    }
    const bool local_viewer = L->local_viewer;
    float ve[3] = {0.0f, 0.0f, 1.0f};
    if (local_viewer) {
        /* VP_e: from the vertex to the eye at the origin. */
        ve[0] = -V[0];
        ve[1] = -V[1];
        ve[2] = -V[2];
        normalize3(ve);
    }
    const float *n = eye_normal;

    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        const sgl_light *l = &L->light[i];
        if (terms) terms[i] = (sgl_light_term){.enabled = l->enabled, .attenuation = 1.0f, .spot = 1.0f, .n_dot_h = -1.0f};
        if (!l->enabled) continue;
        sgl_light_derived tmp;
        const sgl_light_derived *d = &l->d;
        if (!d->valid) {
            derive(l, &tmp);
            d = &tmp;
        }

        float vp[3], h[3];
        float factor = 1.0f; /* att_i * spot_i */
        bool have_h = false;
        if (d->positional) {
            vp[0] = d->pos[0] - V[0];
            vp[1] = d->pos[1] - V[1];
            vp[2] = d->pos[2] - V[2];
            float d2 = dot3(vp, vp);
            float dist = sqrtf(d2);
            if (dist > 0.0f) {
                float inv = 1.0f / dist;
                vp[0] *= inv;
                vp[1] *= inv;
                vp[2] *= inv;
            }
            if (d->attenuated)
                factor = 1.0f / (l->constant_attenuation + l->linear_attenuation * dist +
                                 l->quadratic_attenuation * d2);
            if (terms) terms[i].attenuation = factor;
        } else {
            vp[0] = d->vp_inf[0];
            vp[1] = d->vp_inf[1];
            vp[2] = d->vp_inf[2];
            if (!local_viewer) {
                h[0] = d->h_inf[0];
                h[1] = d->h_inf[1];
                h[2] = d->h_inf[2];
                have_h = true;
            }
        }
        if (d->spot) {
            /* P_pli->V . s_dli = -VP_pli . s_dli (see the comment at the top). */
            float sd = -dot3(vp, d->spot_dir);
            if (sd < d->cos_cutoff) { /* outside the cone: spot_i = 0 */
                if (terms) terms[i].spot = 0.0f;
                continue;
            }
            if (sd < 0.0f) sd = 0.0f;
            if (l->spot_exponent != 0.0f) {
                float spot = powf(sd, l->spot_exponent);
                factor *= spot;
                if (terms) terms[i].spot = spot;
            }
        }
        float ndotvp = dot3(n, vp);
        if (terms) terms[i].n_dot_l = ndotvp;
        if (factor == 0.0f) continue;

        /* The face whose normal (n for front, -n for back) sees the light gets
         * diffuse and specular; f_i = 0 for the other one. */
        int lit_face = -1;
        float ndl = 0.0f;
        if (ndotvp > 0.0f) {
            lit_face = 0;
            ndl = ndotvp;
        } else if (ndotvp < 0.0f && nfaces == 2) {
            lit_face = 1;
            ndl = -ndotvp;
        }

        for (int f = 0; f < nfaces; f++) {
            const float *ma = fm[f].ambient;
            float a0 = ma[0] * l->ambient[0], a1 = ma[1] * l->ambient[1], a2 = ma[2] * l->ambient[2];
            if (f == lit_face) {
                const float *md = fm[f].diffuse;
                a0 += ndl * md[0] * l->diffuse[0];
                a1 += ndl * md[1] * l->diffuse[1];
                a2 += ndl * md[2] * l->diffuse[2];
                const float *ms = fm[f].specular;
                if (ms[0] * l->specular[0] != 0.0f || ms[1] * l->specular[1] != 0.0f ||
                    ms[2] * l->specular[2] != 0.0f) {
                    if (!have_h) {
                        h[0] = vp[0] + ve[0];
                        h[1] = vp[1] + ve[1];
                        h[2] = vp[2] + ve[2];
                        normalize3(h);
                        have_h = true;
                    }
                    float nh = dot3(n, h);
                    if (f == 1) nh = -nh;
                    float p = spec_power(nh, fm[f].shininess) * factor;
                    spc[f][0] += p * ms[0] * l->specular[0];
                    spc[f][1] += p * ms[1] * l->specular[1];
                    spc[f][2] += p * ms[2] * l->specular[2];
                    if (terms && f == 0) {
                        terms[i].n_dot_h = nh;
                        terms[i].spec_pow = p / factor;
                        for (int k = 0; k < 3; k++) terms[i].specular[k] = p * ms[k] * l->specular[k];
                    }
                }
            }
            if (terms && f == 0) {
                for (int k = 0; k < 3; k++) {
                    terms[i].ambient[k] = factor * ma[k] * l->ambient[k];
                    terms[i].diffuse[k] = f == lit_face ? factor * ndl * fm[f].diffuse[k] * l->diffuse[k] : 0.0f;
                }
            }
            pri[f][0] += factor * a0;
            pri[f][1] += factor * a1;
            pri[f][2] += factor * a2;
        }
    }

    const bool separate = L->color_control == GL_SEPARATE_SPECULAR_COLOR;
    for (int f = 0; f < nfaces; f++) {
        float *c = out->color[f];
        float *s = out->spec[f];
        if (separate) {
            for (int k = 0; k < 3; k++) {
                c[k] = sgl_clampf(pri[f][k], 0.0f, 1.0f);
                s[k] = sgl_clampf(spc[f][k], 0.0f, 1.0f);
            }
        } else {
            for (int k = 0; k < 3; k++) {
                c[k] = sgl_clampf(pri[f][k] + spc[f][k], 0.0f, 1.0f);
                s[k] = 0.0f;
            }
        }
        /* A is the alpha of d_cm; the secondary alpha is always 1 (2.14.1). */
        c[3] = sgl_clampf(fm[f].diffuse[3], 0.0f, 1.0f);
        s[3] = 1.0f;
    }
    if (nfaces == 1) {
        memcpy(out->color[1], out->color[0], sizeof(out->color[0]));
        memcpy(out->spec[1], out->spec[0], sizeof(out->spec[0]));
    }
}

void sgl_light_vertex(const sgl_context *ctx, const float eye[4], const float eye_normal[3], const float color[4],
                      sgl_vertex *out)
{
    light_vertex(ctx, eye, eye_normal, color, out, NULL);
}

void sgl_light_vertex_terms(const sgl_context *ctx, const float eye[4], const float eye_normal[3],
                            const float color[4], sgl_vertex *out, sgl_light_term terms[SGL_MAX_LIGHTS])
{
    light_vertex(ctx, eye, eye_normal, color, out, terms);
}

void sgl_lighting_track_color(sgl_context *ctx, const float color[4])
{
    sgl_lighting_state *L = &ctx->lighting;
    if (!L->color_material) return;
    for (int f = 0; f < 2; f++) {
        if (!face_tracked(L->color_material_face, f)) continue;
        sgl_material *m = &L->material[f];
        switch (L->color_material_mode) {
        case GL_EMISSION: memcpy(m->emission, color, 4 * sizeof(float)); break;
        case GL_AMBIENT: memcpy(m->ambient, color, 4 * sizeof(float)); break;
        case GL_DIFFUSE: memcpy(m->diffuse, color, 4 * sizeof(float)); break;
        case GL_SPECULAR: memcpy(m->specular, color, 4 * sizeof(float)); break;
        case GL_AMBIENT_AND_DIFFUSE:
            memcpy(m->ambient, color, 4 * sizeof(float));
            memcpy(m->diffuse, color, 4 * sizeof(float));
            break;
        default: break;
        }
    }
}

float sgl_fog_vertex_coord(const sgl_context *ctx, const float eye[4], float current_fogcoord)
{
    /* GL_FOG_COORD: the specified coordinate. Mesa (llvmpipe) uses its
     * absolute value, as it does for the eye distance; so does softgl, so a
     * negative coordinate fogs like its mirror (tests/ref fog_coord). */
    if (ctx->fog.coord_src == GL_FOG_COORD) return fabsf(current_fogcoord);
    /* Spec 3.10: c is the eye-coordinate distance from the eye to the
     * fragment, which an implementation may approximate with |z_e|. */
    return fabsf(eye[2]);
}

float sgl_fog_factor(const sgl_fog_state *fog, float c)
{
    float f;
    switch (fog->mode) {
    case GL_LINEAR: {
        /* f = (e - c)/(e - s). With e == s the quotient is undefined; like
         * Mesa we then use a scale of 1, so f = e - c (clamped). */
        float range = fog->end - fog->start;
        f = range != 0.0f ? (fog->end - c) / range : (fog->end - c);
        break;
    }
    case GL_EXP: f = expf(-fog->density * c); break;
    case GL_EXP2: {
        float t = fog->density * c;
        f = expf(-t * t);
        break;
    }
    default: f = 1.0f; break;
    }
    return sgl_clampf(f, 0.0f, 1.0f);
}

void sgl_fog_blend(const sgl_fog_state *fog, float coord, float rgba[4])
{
    float f = sgl_fog_factor(fog, coord);
    float g = 1.0f - f;
    rgba[0] = f * rgba[0] + g * fog->color[0];
    rgba[1] = f * rgba[1] + g * fog->color[1];
    rgba[2] = f * rgba[2] + g * fog->color[2];
}
