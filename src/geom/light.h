/* Per-vertex lighting (GL 2.1 spec 2.14.1), normal transformation (2.11.3),
 * colour-material tracking (2.14.3) and fog (3.10). Called by the vertex
 * stage; the API side is api/gl_light.c and api/gl_fog.c. */
#ifndef SGL_LIGHT_H
#define SGL_LIGHT_H

#include "state/context.h"

/* Eye-space normal of obj_normal: the normal matrix (inverse transpose of the
 * model-view's upper 3x3, ctx->normal_matrix, so sgl_update_derived must have
 * run), then GL_RESCALE_NORMAL, then GL_NORMALIZE (spec 2.11.3). out may
 * alias obj_normal. */
SGL_HIDDEN void sgl_eye_normal(const sgl_context *ctx, const float obj_normal[3], float out[3]);

/* The lighting equation at one vertex: eye = eye coordinates of the vertex,
 * eye_normal = the output of sgl_eye_normal, color = the vertex's current
 * colour (used for the material property tracked under GL_COLOR_MATERIAL).
 * Fills out->color[0] and out->spec[0] (front material, normal n) and
 * out->color[1], out->spec[1]: with GL_LIGHT_MODEL_TWO_SIDE the back material
 * lit with -n, otherwise copies of the front result. Colours are clamped to
 * [0,1]. spec is the secondary colour: the specular term under
 * GL_SEPARATE_SPECULAR_COLOR, (0,0,0,1) under GL_SINGLE_COLOR (spec 2.14.1:
 * the secondary alpha is always 1). */
SGL_HIDDEN void sgl_light_vertex(const sgl_context *ctx, const float eye[4], const float eye_normal[3],
                                 const float color[4], sgl_vertex *out);

/* One light's terms at one vertex, front face (the pipeline inspector,
 * trace/): att_i and spot_i, n . VP_pli (unclamped), n . h_i and
 * (n (.) h_i)^s (n_dot_h -1 when no specular term was computed), and the
 * light's ambient, diffuse and specular contributions, att_i * spot_i
 * included. A light outside its spot cone has spot 0 and nothing else. */
typedef struct sgl_light_term {
    bool enabled;
    float attenuation, spot;
    float n_dot_l, n_dot_h, spec_pow;
    float ambient[3], diffuse[3], specular[3];
} sgl_light_term;

/* sgl_light_vertex, and each light's terms into terms[]. */
SGL_HIDDEN void sgl_light_vertex_terms(const sgl_context *ctx, const float eye[4], const float eye_normal[3],
                                       const float color[4], sgl_vertex *out, sgl_light_term terms[SGL_MAX_LIGHTS]);

/* Copy color into the material properties selected by glColorMaterial, for
 * the selected faces (spec 2.14.3). Does nothing unless GL_COLOR_MATERIAL is
 * enabled. Called on every current-colour change and when tracking starts. */
SGL_HIDDEN void sgl_lighting_track_color(sgl_context *ctx, const float color[4]);

/* Recompute a light's derived values (sgl_light_derived) after any of its
 * parameters changed. */
SGL_HIDDEN void sgl_light_derive(sgl_light *light);

/* Per-vertex fog coordinate (spec 3.10): current_fogcoord under
 * GL_FOG_COORD_SRC = GL_FOG_COORD; under GL_FRAGMENT_DEPTH the eye distance,
 * approximated as |z_e| as the spec allows (and as Mesa does by default). */
SGL_HIDDEN float sgl_fog_vertex_coord(const sgl_context *ctx, const float eye[4], float current_fogcoord);

/* Per fragment: the fog factor f for coordinate coord (GL_LINEAR, GL_EXP,
 * GL_EXP2), clamped to [0,1], then C = f*Cr + (1-f)*Cf on R, G, B; alpha is
 * unchanged (spec 3.10). */
SGL_HIDDEN float sgl_fog_factor(const sgl_fog_state *fog, float coord);
SGL_HIDDEN void sgl_fog_blend(const sgl_fog_state *fog, float coord, float rgba[4]);

#endif
