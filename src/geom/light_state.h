/* Lighting, material and fog state (GL 2.1 spec 2.14, 3.10; state tables
 * 6.11–6.12). Plain data; the equation lives in geom/light.c. */
#ifndef SGL_LIGHT_STATE_H
#define SGL_LIGHT_STATE_H

#include "common.h"

#define SGL_MAX_LIGHTS 8

/* Per-light values derived from the parameters below, filled by
 * sgl_light_derive() (geom/light.c) whenever glLight changes the light. They
 * live inside sgl_light so that copying a light (glPushAttrib/glPopAttrib)
 * keeps them consistent. valid == false (the zeroed state after calloc)
 * makes the vertex stage derive them on the fly, so a light written
 * directly, without sgl_light_derive(), is still lit correctly (slower). */
typedef struct sgl_light_derived {
    bool valid;
    bool positional;           /* position w != 0 */
    bool spot;                 /* spot cutoff != 180 */
    bool attenuated;           /* attenuation is not (1, 0, 0) */
    float pos[3];              /* positional: position / w (eye coordinates) */
    float vp_inf[3];           /* directional: unit vector towards the light */
    float h_inf[3];            /* directional, non-local viewer: unit half vector */
    float spot_dir[3];         /* unit spot direction */
    float cos_cutoff;          /* cos(spot cutoff) */
} sgl_light_derived;

typedef struct sgl_light {
    bool enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];         /* eye coordinates (transformed at glLight time) */
    float spot_direction[3];   /* eye coordinates */
    float spot_exponent;
    float spot_cutoff;         /* degrees, [0,90] or 180 */
    float constant_attenuation, linear_attenuation, quadratic_attenuation;
    sgl_light_derived d;       /* see sgl_light_derived */
} sgl_light;

typedef struct sgl_material {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
    float color_indexes[3];
} sgl_material;

typedef struct sgl_lighting_state {
    bool enabled;              /* GL_LIGHTING */
    sgl_light light[SGL_MAX_LIGHTS];
    sgl_material material[2];  /* front [0], back [1] */
    float model_ambient[4];
    bool local_viewer;
    bool two_side;
    GLenum color_control;      /* GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR */
    bool color_material;       /* GL_COLOR_MATERIAL enable */
    GLenum color_material_face;
    GLenum color_material_mode;
} sgl_lighting_state;

typedef struct sgl_fog_state {
    bool enabled;
    GLenum mode;               /* GL_LINEAR, GL_EXP, GL_EXP2 */
    float density, start, end, index;
    float color[4];
    GLenum coord_src;          /* GL_FRAGMENT_DEPTH or GL_FOG_COORD */
    /* GL_COLOR_SUM (GL 2.1 spec 3.9; EXT_secondary_color): the secondary
     * colour is added without lighting too. Table 6.14 puts it in the
     * fog group (and the enable group). */
    bool color_sum;
} sgl_fog_state;

#endif
