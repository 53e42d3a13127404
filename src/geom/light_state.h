/* Lighting, material and fog state (GL 2.1 spec 2.14, 3.10; state tables
 * 6.11–6.12). Plain data; the equation lives in geom/light.c. */
#ifndef SGL_LIGHT_STATE_H
#define SGL_LIGHT_STATE_H

#include "common.h"

#define SGL_MAX_LIGHTS 8

typedef struct sgl_light {
    bool enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];         /* eye coordinates (transformed at glLight time) */
    float spot_direction[3];   /* eye coordinates */
    float spot_exponent;
    float spot_cutoff;         /* degrees, [0,90] or 180 */
    float constant_attenuation, linear_attenuation, quadratic_attenuation;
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
} sgl_fog_state;

#endif
