/* The built-in uniform state of GLSL 1.20 §7.5 (gl_ModelViewMatrix and
 * its inverse/transpose forms, gl_NormalMatrix, gl_NormalScale,
 * gl_DepthRange, gl_ClipPlane, gl_Point, gl_FrontMaterial/gl_BackMaterial,
 * gl_LightSource, gl_LightModel, the light and light-model products,
 * gl_TextureEnvColor, gl_EyePlane*, gl_ObjectPlane*, gl_Fog,
 * gl_TextureMatrix*) tracked from the fixed-function state: written into a
 * program's uniform block (glsl/program.h, sgl_glsl_program.state) before
 * a draw uses it. */
#ifndef SGL_GEOM_SHADER_STATE_H
#define SGL_GEOM_SHADER_STATE_H

#include "glsl/program.h"
#include "state/context.h"

/* Writes every state uniform of p from ctx into p->block, bumping
 * p->block_generation when a word changed. Called at each draw's
 * validation (sgl_geom_begin, glRasterPos, glDrawPixels/glBitmap) while p
 * is ctx->program.executable, before either stage runs. */
SGL_HIDDEN void sgl_shader_state_write(const sgl_context *ctx, sgl_glsl_program *p);

#endif
