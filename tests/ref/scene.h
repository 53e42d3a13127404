/* Interface between sgl_scene's main and the scene functions.
 *
 * Compiled against the SYSTEM headers only (/usr/include/GL, see
 * CMakeLists.txt), so a softgl header cannot mask a prototype or enum
 * mismatch: the program is a plain OSMesa + GL 1.x client. */
#ifndef SGL_SCENE_H
#define SGL_SCENE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include "sgl_ref.h"

typedef struct sgl_env {
    int w, h;
    GLenum format, type;   /* OSMesa buffer format/type of this run */
    void *buf;             /* the application colour buffer */
    sgl_rng rng;           /* seeded from the scene name */
    int made_current;      /* OSMesaMakeCurrent's result */
    int y_up;              /* OSMESA_Y_UP value in force (default 1) */
    int row_length;        /* OSMESA_ROW_LENGTH in pixels, 0 = width */
} sgl_env;

typedef void (*sgl_scene_fn)(sgl_env *e);

/* Add an auxiliary result (read back pixels, query values...) to the result
 * file. tol is the allowed per-element absolute difference. */
void sgl_blob(sgl_env *e, const char *name, int elem, int w, int h, int comps,
              double tol, const void *data, size_t nbytes);
/* Add an RGBA8 image that is compared with the scene's tolerance. */
void sgl_image(sgl_env *e, const char *name, int w, int h, const unsigned char *rgba);
/* Record one integer (exact comparison). */
void sgl_info(sgl_env *e, const char *name, int value);
/* Record glGetError() under a name (exact). */
void sgl_check_error(sgl_env *e, const char *name);

/* ---- helpers shared by the scenes (scene_util.c) ---- */
/* glViewport(0,0,w,h) + glOrtho(0,w,0,h,-1,1), identity modelview: with a
 * power-of-two size every vertex transform is exact. */
void sgl_window_ortho(sgl_env *e);
/* a perspective projection (glFrustum) with a general modelview */
void sgl_perspective(sgl_env *e, float fovy_deg, float znear, float zfar);
void sgl_clear_black(void);
/* a random window coordinate on the 1/256 subpixel grid in [lo, hi] */
float sgl_grid(sgl_env *e, float lo, float hi);
/* random opaque colour, never all zero (so "covered" is well defined) */
void sgl_rand_color_ub(sgl_env *e, GLubyte c[4]);

/* tessellated shapes, drawn with normals (scene_mesh.c); not GLU */
void sgl_draw_sphere(float radius, int slices, int stacks);
void sgl_draw_cone(float base, float height, int slices, int stacks);
void sgl_draw_plane(float size, int divisions); /* in z = 0, normal +z */
void sgl_draw_torus(float r_in, float r_out, int sides, int rings);

/* every scene function, declared from the table */
#define SCENE(name, fn, w, h, fmt, type, depth, stencil, tol) void fn(sgl_env *e);
#include "scenes.def"
#undef SCENE

#endif
