/* Lighting, fog and user clip plane scenes for issue 3 (GL 2.1 section
 * 2.14 "Colors and Coloring", 3.10 "Fog", 2.12 "Clipping").
 * Objects are tessellated by scene_mesh.c and seen in perspective. */
#include "scene.h"
#include <math.h>
#include <stddef.h>

static void light_view(sgl_env *e, float r, float g, float b)
{
    sgl_perspective(e, 40, 1, 20);
    glClearColor(r, g, b, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
}

static void lightv(GLenum l, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = { a, b, c, d };
    glLightfv(l, p, v);
}

static void matv(GLenum face, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = { a, b, c, d };
    glMaterialfv(face, p, v);
}

/* four spheres in a row at eye z = -8 */
static void four_spheres(void)
{
    for (int i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-2.4f + 1.6f * (float)i, 0, -8);
        glRotatef(30.0f * (float)i, 0, 1, 0);
        sgl_draw_sphere(0.7f, 32, 16);
        glPopMatrix();
    }
}

void scene_light_directional(sgl_env *e)
{
    light_view(e, 0.1f, 0.1f, 0.15f);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0); /* directional, in eye space */
    matv(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 1);
    matv(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.3f, 1);
    glPushMatrix();
    glTranslatef(-1, 0.3f, -7);
    sgl_draw_sphere(1.2f, 40, 20);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.6f, -0.6f, -6);
    glRotatef(-70, 1, 0, 0);
    sgl_draw_cone(0.8f, 1.6f, 32, 6);
    glPopMatrix();
}

void scene_light_specular_shininess(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, -1, 1, 2, 0);
    lightv(GL_LIGHT0, GL_SPECULAR, 1, 1, 0.9f, 1);
    matv(GL_FRONT, GL_DIFFUSE, 0.2f, 0.4f, 0.8f, 1);
    matv(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    static const float shin[4] = { 1, 10, 50, 128 };
    for (int i = 0; i < 4; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        glPushMatrix();
        glTranslatef(-2.4f + 1.6f * (float)i, (i & 1) ? 0.8f : -0.8f, -8);
        sgl_draw_sphere(0.75f, 40, 20);
        glPopMatrix();
    }
}

static void positional(sgl_env *e, float c, float l, float q)
{
    light_view(e, 0.05f, 0.05f, 0.05f);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0, 1.5f, -5, 1); /* positional, between the objects */
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, c);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, l);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, q);
    lightv(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    matv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    matv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.3f, 1);
    four_spheres();
    glPushMatrix();
    glTranslatef(0, -1, -7);
    glRotatef(-80, 1, 0, 0);
    matv(GL_FRONT, GL_DIFFUSE, 0.5f, 0.8f, 0.5f, 1);
    sgl_draw_plane(4, 24);
    glPopMatrix();
}

void scene_light_positional_const(sgl_env *e) { positional(e, 0.5f, 0, 0); }
void scene_light_positional_linear(sgl_env *e) { positional(e, 0.2f, 0.35f, 0); }
void scene_light_positional_quadratic(sgl_env *e) { positional(e, 0.1f, 0.05f, 0.12f); }

/* a spot light onto a finely tessellated floor (per-vertex lighting needs
 * vertices inside the cone) */
static void spot_floor(sgl_env *e, float exponent, float cutoff, int atten_spec)
{
    light_view(e, 0, 0, 0.1f);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0.5f, 2.5f, -5, 1);
    lightv(GL_LIGHT0, GL_SPOT_DIRECTION, -0.2f, -1, -0.4f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    if (atten_spec) {
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
        matv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 64);
    }
    matv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
    glPushMatrix();
    glTranslatef(0, -1.2f, -7);
    glRotatef(-75, 1, 0, 0);
    sgl_draw_plane(4, 60);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.3f, -0.3f, -6.5f);
    sgl_draw_sphere(0.6f, 32, 16);
    glPopMatrix();
}

void scene_light_spot_exponent(sgl_env *e) { spot_floor(e, 20, 180, 0); }
void scene_light_spot_cutoff(sgl_env *e) { spot_floor(e, 2, 30, 0); }
void scene_light_spot_atten_specular(sgl_env *e) { spot_floor(e, 8, 45, 1); }

void scene_light_eight_lights(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    static const float col[8][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 },
                                     { 0, 1, 1 }, { 1, 0, 1 }, { 0.5f, 0.5f, 0.5f }, { 1, 0.5f, 0 } };
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        glEnable(l);
        float a = (float)i * 0.785398f;
        lightv(l, GL_DIFFUSE, col[i][0] * 0.5f, col[i][1] * 0.5f, col[i][2] * 0.5f, 1);
        lightv(l, GL_SPECULAR, col[i][0] * 0.4f, col[i][1] * 0.4f, col[i][2] * 0.4f, 1);
        lightv(l, GL_AMBIENT, 0.02f, 0.02f, 0.02f, 1);
        if (i & 1)
            lightv(l, GL_POSITION, 3 * cosf(a), 3 * sinf(a), -4, 1);
        else
            lightv(l, GL_POSITION, cosf(a), sinf(a), 0.7f, 0);
        if (i == 3) {
            lightv(l, GL_SPOT_DIRECTION, -cosf(a), -sinf(a), -3, 0);
            glLightf(l, GL_SPOT_CUTOFF, 40);
            glLightf(l, GL_SPOT_EXPONENT, 5);
        }
        if (i == 5)
            glLightf(l, GL_LINEAR_ATTENUATION, 0.3f);
    }
    matv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
    matv(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glPushMatrix();
    glTranslatef(0, 0, -6);
    sgl_draw_sphere(1.4f, 48, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(2, 1.3f, -7);
    glRotatef(40, 1, 1, 0);
    sgl_draw_torus(0.25f, 0.6f, 16, 24);
    glPopMatrix();
}

void scene_light_local_viewer(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    matv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    matv(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glPushMatrix();
    glTranslatef(0, -1, -6);
    glRotatef(-70, 1, 0, 0);
    sgl_draw_plane(3, 40);
    glPopMatrix();
    four_spheres();
}

/* back faces visible: the inside of a sphere cut open by a clip plane, and a
 * plane turned away from the viewer; different back material */
void scene_light_two_side(sgl_env *e)
{
    light_view(e, 0.1f, 0.1f, 0.1f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1, 0);
    matv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.2f, 0.2f, 1);
    matv(GL_BACK, GL_DIFFUSE, 0.2f, 0.9f, 0.3f, 1);
    matv(GL_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 16);
    glPushMatrix();
    glTranslatef(-1, 0, -6);
    GLdouble plane[4] = { -0.3, 0.2, -1, 0.1 }; /* keep the far half: see inside */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRotatef(20, 0, 1, 0);
    sgl_draw_sphere(1.2f, 40, 20);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.5f, 0, -6);
    glRotatef(140, 0, 1, 0); /* its front faces away */
    sgl_draw_plane(1, 12);
    glPopMatrix();
}

void scene_light_separate_specular(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    matv(GL_FRONT, GL_DIFFUSE, 0.8f, 0.1f, 0.1f, 1);
    matv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 25);
    four_spheres();
}

void scene_light_color_material(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    matv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    glEnable(GL_COLOR_MATERIAL);
    static const GLenum modes[5] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE };
    for (int i = 0; i < 5; i++) {
        glColorMaterial(GL_FRONT, modes[i]);
        glPushMatrix();
        glTranslatef(-2.4f + 1.2f * (float)i, (i & 1) ? 0.7f : -0.7f, -8);
        glColor3f(0.2f + 0.15f * (float)i, 0.8f - 0.1f * (float)i, 0.4f);
        sgl_draw_sphere(0.6f, 32, 16);
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    /* the tracked values stay in the material after disabling */
    glPushMatrix();
    glTranslatef(0, -1.8f, -8);
    sgl_draw_sphere(0.5f, 24, 12);
    glPopMatrix();
}

void scene_light_emission_ambient(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    GLfloat amb[4] = { 0.3f, 0.2f, 0.1f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    matv(GL_FRONT, GL_EMISSION, 0.1f, 0.3f, 0.2f, 1);
    matv(GL_FRONT, GL_AMBIENT, 0.9f, 0.5f, 0.9f, 1);
    four_spheres(); /* no light enabled: emission + global ambient only */
    glEnable(GL_LIGHT1); /* LIGHT1: black diffuse/specular by default */
    glPushMatrix();
    glTranslatef(0, 1.6f, -8);
    sgl_draw_sphere(0.5f, 24, 12);
    glPopMatrix();
}

/* scaled modelview: normals need GL_NORMALIZE / GL_RESCALE_NORMAL */
void scene_light_normalize(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0.5f, 1, 1, 0);
    matv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (float)i, 0, -8);
        if (i == 0)
            glEnable(GL_NORMALIZE);
        else if (i == 1) {
            glDisable(GL_NORMALIZE);
            glEnable(GL_RESCALE_NORMAL);
        } else
            glDisable(GL_RESCALE_NORMAL);
        glScalef(2.5f, 2.5f, 2.5f); /* uniform: RESCALE_NORMAL is exact */
        sgl_draw_sphere(0.3f, 32, 16);
        glPopMatrix();
    }
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(0, -1.7f, -8);
    glScalef(3, 0.6f, 1); /* non-uniform */
    sgl_draw_sphere(0.5f, 32, 16);
    glPopMatrix();
}

void scene_light_flat_shading(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    matv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    four_spheres();
}

/* glMaterial between glBegin and glEnd changes the material per vertex */
void scene_light_material_in_begin(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0, 0.5f, 1, 0);
    glPushMatrix();
    glTranslatef(0, 0, -6);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 20; i++) {
        float x = -2 + 0.2f * (float)i;
        matv(GL_FRONT, GL_DIFFUSE, (float)i / 20.0f, 1 - (float)i / 20.0f, 0.5f, 1);
        glNormal3f(sinf((float)i * 0.3f) * 0.5f, 0, 1);
        glVertex3f(x, -1, 0);
        glNormal3f(0, 0.5f, 1);
        glVertex3f(x, 1, -0.5f);
    }
    glEnd();
    glPopMatrix();
}

void scene_light_cone_plane(sgl_env *e)
{
    light_view(e, 0.2f, 0.2f, 0.25f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    lightv(GL_LIGHT0, GL_POSITION, 1, 2, 1, 0);
    lightv(GL_LIGHT1, GL_POSITION, -2, 1, -4, 1);
    lightv(GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.3f, 0.8f, 1);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.2f);
    matv(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 12);
    glPushMatrix();
    glTranslatef(0, -1.2f, -7);
    glRotatef(-70, 1, 0, 0);
    sgl_draw_plane(3, 30);
    glTranslatef(-1, 0, 0);
    sgl_draw_cone(0.8f, 2, 32, 8);
    glTranslatef(2, 0.5f, 0);
    sgl_draw_cone(0.5f, 1.2f, 24, 4);
    glPopMatrix();
}

/* ---- fog ---- */

static void fog_scene(sgl_env *e, GLenum mode)
{
    light_view(e, 0.6f, 0.6f, 0.7f);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)mode);
    GLfloat fc[4] = { 0.6f, 0.6f, 0.7f, 1 };
    glFogfv(GL_FOG_COLOR, fc);
    glFogf(GL_FOG_START, 5);
    glFogf(GL_FOG_END, 14);
    glFogf(GL_FOG_DENSITY, mode == GL_EXP2 ? 0.12f : 0.18f);
    glHint(GL_FOG_HINT, GL_NICEST);
    matv(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 1);
    for (int i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(-2.0f + 0.9f * (float)i, -0.5f + 0.25f * (float)i, -5.0f - 2.0f * (float)i);
        sgl_draw_sphere(0.6f, 32, 16);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(0, -1.5f, -10);
    glRotatef(-85, 1, 0, 0);
    sgl_draw_plane(8, 40);
    glPopMatrix();
}

void scene_fog_linear(sgl_env *e) { fog_scene(e, GL_LINEAR); }
void scene_fog_exp(sgl_env *e) { fog_scene(e, GL_EXP); }
void scene_fog_exp2(sgl_env *e) { fog_scene(e, GL_EXP2); }

/* GL_FOG_COORD_SRC = GL_FOG_COORD with explicit glFogCoordf (GL 1.4, fetched
 * through OSMesaGetProcAddress as a GL 1.x-era client would) */
void scene_fog_coord(sgl_env *e)
{
    typedef void (*fogcoordf_fn)(GLfloat);
    fogcoordf_fn fogcoord = (fogcoordf_fn)OSMesaGetProcAddress("glFogCoordf");
    sgl_info(e, "have_glFogCoordf", fogcoord != NULL);
    sgl_window_ortho(e);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogi(0x8450 /* GL_FOG_COORD_SRC */, 0x8451 /* GL_FOG_COORD */);
    sgl_check_error(e, "fog_coord_src_err");
    GLfloat fc[4] = { 0.2f, 0.5f, 1, 1 };
    glFogfv(GL_FOG_COLOR, fc);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    if (!fogcoord)
        return;
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        float y0 = 8.0f + 30.0f * (float)i;
        glColor3f(1, 0.8f, 0.2f);
        fogcoord(0);
        glVertex2f(8, y0);
        fogcoord(10.0f * (float)i / 7.0f);
        glVertex2f(248, y0);
        fogcoord(12);
        glVertex2f(248, y0 + 24);
        fogcoord(-1);
        glVertex2f(8, y0 + 24);
    }
    glEnd();
}

/* ---- user clip planes ---- */

void scene_clip_plane_one(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    glPushMatrix();
    glTranslatef(0, 0, -6);
    glRotatef(30, 1, 0, 0);
    GLdouble p[4] = { 1, 0.5, 0.2, 0.3 }; /* specified in object space: inverse modelview applies */
    glClipPlane(GL_CLIP_PLANE0, p);
    glEnable(GL_CLIP_PLANE0);
    sgl_draw_sphere(1.5f, 48, 24);
    glPopMatrix();
    GLdouble back[4];
    glGetClipPlane(GL_CLIP_PLANE0, back);
    float bf[4] = { (float)back[0], (float)back[1], (float)back[2], (float)back[3] };
    sgl_blob(e, "clip_plane_eye", SGL_ELEM_F32, 4, 1, 1, 1e-5, bf, sizeof bf);
}

void scene_clip_plane_six(sgl_env *e)
{
    light_view(e, 0, 0, 0);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    lightv(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    matv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glTranslatef(0, 0, -6);
    glRotatef(25, 1, 1, 0);
    static const GLdouble planes[6][4] = { { 1, 0, 0, 1.1 }, { -1, 0, 0, 1.1 }, { 0, 1, 0, 1.0 },
                                           { 0, -1, 0, 0.9 }, { 0, 0, 1, 1.2 }, { 0.5, 0.5, -1, 1.0 } };
    for (int i = 0; i < 6; i++) {
        glClipPlane(GL_CLIP_PLANE0 + (GLenum)i, planes[i]);
        glEnable(GL_CLIP_PLANE0 + (GLenum)i);
    }
    sgl_draw_sphere(1.5f, 48, 24);
    for (int i = 0; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + (GLenum)i);
}
