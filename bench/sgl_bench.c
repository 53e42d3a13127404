/* sgl_bench: ms/frame of fixed scenes on whichever libOSMesa the dynamic
 * loader picks (LD_LIBRARY_PATH), like the reference clients: linked by
 * soname, no rpath. Not a test; bench/run.sh compares implementations.
 *
 *   sgl_bench [--size WxH] [--frames N | --time MS] [--runs N] [--list]
 *             [--callgrind] [scene...]
 *
 * A frame is one call of the scene followed by glFinish, so deferred
 * rasterization is always inside the timed region. A run renders --frames
 * frames, or as many as fit in --time milliseconds (at least one); the
 * printed time is the median over --runs runs, divided by the frames.
 * --callgrind renders the warm-up frames, then exactly one frame between
 * callgrind's zero-stats and dump-stats client requests (all threads
 * counted), for bench/run.sh --callgrind.
 *
 * One line per scene (after '#' comment lines):
 *   name  ms/frame  fragments/frame  primitives/frame  unit  target
 * fragments: GL_SAMPLES_PASSED over the first warm-up frame (pixels written for
 * the clear scene), -1 when the implementation has no occlusion query;
 * unit: what a per-item rate means for the scene ("px" or the primitive);
 * target: the speed ratio issue 14 asks for (llvmpipe-2t time / softgl time). */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "sgl_maps.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define SGL_HAVE_CALLGRIND 1
#endif
#endif

static int W = 1024, H = 768;

static uint64_t rng_s = 12345;
static float rnd(void) /* splitmix64, 24 bits in [0, 1) */
{
    uint64_t z = (rng_s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (float)((z ^ (z >> 31)) >> 40) / 16777216.0f;
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "sgl_bench: out of memory\n");
        exit(1);
    }
    return p;
}

/* Pixel-exact 2D projection; depth in [-1, 1] maps to window z = (1 - z) / 2. */
static void ortho(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void clear_all(void)
{
    glClearColor(0, 0, 0, 0);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* A smooth-shaded quad over the whole window at depth z. */
static void window_quad(float z, float shade)
{
    float w = (float)W, h = (float)H;
    glColor4f(1, shade, 0, 0.5f);
    glTexCoord2f(0, 0);
    glVertex3f(0, 0, z);
    glColor4f(0, 1, shade, 0.7f);
    glTexCoord2f(3, 0);
    glVertex3f(w, 0, z);
    glColor4f(shade, 0, 1, 0.5f);
    glTexCoord2f(3, 3 * h / w);
    glVertex3f(w, h, z);
    glColor4f(1, 1, shade, 0.3f);
    glTexCoord2f(0, 3 * h / w);
    glVertex3f(0, h, z);
}

/* fill: 8 smooth window-sized quads, depth-tested (GL_LESS), each nearer
 * than the last so every fragment passes and writes colour and depth. */
#define FILL_LAYERS 8
static void scene_fill(void)
{
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < FILL_LAYERS; i++)
        window_quad(-0.9f + 0.2f * (float)i, (float)i / FILL_LAYERS);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

/* Small triangles: 200k, each about 5 pixels (an equilateral triangle of
 * circumradius 2 at a random place, angle and depth), depth-tested. The same
 * data through immediate mode and glDrawArrays. */
#define SMALL_TRIS 200000
static float *small_pos, *small_col; /* 3 vertices x 3 floats per triangle */
static void init_small(void)
{
    small_pos = xmalloc(sizeof(float) * SMALL_TRIS * 9);
    small_col = xmalloc(sizeof(float) * SMALL_TRIS * 9);
    for (int i = 0; i < SMALL_TRIS; i++) {
        float cx = rnd() * (float)W, cy = rnd() * (float)H, z = rnd() * 1.8f - 0.9f, a = rnd() * 6.2831853f;
        for (int k = 0; k < 3; k++) {
            float *p = small_pos + (i * 3 + k) * 3, *c = small_col + (i * 3 + k) * 3;
            p[0] = cx + 2.0f * cosf(a + 2.0943951f * (float)k);
            p[1] = cy + 2.0f * sinf(a + 2.0943951f * (float)k);
            p[2] = z;
            c[0] = (float)k * 0.5f;
            c[1] = 1.0f - (float)k * 0.5f;
            c[2] = 0.5f;
        }
    }
}
static void scene_small_tris(void)
{
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < SMALL_TRIS * 3; v++) {
        glColor3fv(small_col + v * 3);
        glVertex3fv(small_pos + v * 3);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
}
static void scene_small_tris_arrays(void)
{
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, small_pos);
    glColorPointer(3, GL_FLOAT, 0, small_col);
    glDrawArrays(GL_TRIANGLES, 0, SMALL_TRIS * 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_DEPTH_TEST);
}

/* small_tris_elements: a window-sized grid mesh of about 200k triangles
 * (about 4 pixels each) with shared vertices, through glDrawElements:
 * each vertex is referenced by 6 triangles, which a post-transform cache
 * can exploit. Depth varies smoothly over the mesh. */
static int grid_cols, grid_rows, grid_nidx;
static float *grid_pos, *grid_col;
static GLuint *grid_idx;
static void init_grid(void)
{
    grid_cols = (int)lround(sqrt(SMALL_TRIS / 2.0 * W / H));
    grid_rows = (SMALL_TRIS / 2 + grid_cols - 1) / grid_cols;
    int nv = (grid_cols + 1) * (grid_rows + 1);
    grid_pos = xmalloc(sizeof(float) * 3 * (size_t)nv);
    grid_col = xmalloc(sizeof(float) * 3 * (size_t)nv);
    grid_idx = xmalloc(sizeof(GLuint) * 6 * (size_t)grid_cols * (size_t)grid_rows);
    for (int j = 0; j <= grid_rows; j++)
        for (int i = 0; i <= grid_cols; i++) {
            int v = j * (grid_cols + 1) + i;
            float u = (float)i / (float)grid_cols, t = (float)j / (float)grid_rows;
            grid_pos[v * 3 + 0] = u * (float)W;
            grid_pos[v * 3 + 1] = t * (float)H;
            grid_pos[v * 3 + 2] = 0.5f * sinf(9 * u) * cosf(7 * t);
            grid_col[v * 3 + 0] = u;
            grid_col[v * 3 + 1] = t;
            grid_col[v * 3 + 2] = rnd();
        }
    grid_nidx = 0;
    for (int j = 0; j < grid_rows; j++)
        for (int i = 0; i < grid_cols; i++) {
            GLuint a = (GLuint)(j * (grid_cols + 1) + i), b = a + 1, c = a + (GLuint)grid_cols + 1, d = c + 1;
            GLuint q[6] = { a, b, c, b, d, c };
            memcpy(grid_idx + grid_nidx, q, sizeof q);
            grid_nidx += 6;
        }
}
static void scene_small_tris_elements(void)
{
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, grid_pos);
    glColorPointer(3, GL_FLOAT, 0, grid_col);
    glDrawElements(GL_TRIANGLES, grid_nidx, GL_UNSIGNED_INT, grid_idx);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_DEPTH_TEST);
}

/* lit_spheres: 4 spheres of 64x32 quads in immediate mode (normal + vertex
 * per vertex), 2 lights (one local), specular: the per-vertex lighting
 * path and depth-tested smooth fill. Geometry precomputed so the timed
 * region holds GL work only. */
#define SPH_SL 64
#define SPH_ST 32
static float sph_v[SPH_ST][SPH_SL + 1][2][3]; /* unit sphere: normal == position */
static void init_spheres(void)
{
    for (int i = 0; i < SPH_ST; i++)
        for (int j = 0; j <= SPH_SL; j++)
            for (int e = 0; e < 2; e++) {
                float t = 3.14159265f * ((float)(i + 1 - e) / SPH_ST - 0.5f), p = 6.2831853f * (float)j / SPH_SL;
                sph_v[i][j][e][0] = cosf(t) * cosf(p);
                sph_v[i][j][e][1] = cosf(t) * sinf(p);
                sph_v[i][j][e][2] = sinf(t);
            }
}
static void scene_lit_spheres(void)
{
    clear_all();
    float a = (float)W / (float)H;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-a * 0.5, a * 0.5, -0.5, 0.5, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE); /* the spheres are scaled */
    GLfloat p0[4] = { 1, 1, 1, 0 }, p1[4] = { -2, 1, -3, 1 }, spec[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, spec);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    for (int s = 0; s < 4; s++) {
        glPushMatrix();
        glTranslatef(-2.4f + 1.6f * (float)s, 0, -5);
        glScalef(0.8f, 0.8f, 0.8f);
        for (int i = 0; i < SPH_ST; i++) {
            glBegin(GL_QUAD_STRIP);
            for (int j = 0; j <= SPH_SL; j++)
                for (int e = 0; e < 2; e++) {
                    glNormal3fv(sph_v[i][j][e]);
                    glVertex3fv(sph_v[i][j][e]);
                }
            glEnd();
        }
        glPopMatrix();
    }
    glDisable(GL_NORMALIZE);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    ortho();
}

/* textured: 4 window-sized smooth quads, a 256x256 RGBA texture, bilinear
 * (GL_LINEAR both ways, GL_REPEAT, about 1.3 pixels per texel), GL_MODULATE. */
#define TEX_LAYERS 4
static GLuint tex;
static void init_texture(void)
{
    unsigned char *t = xmalloc(256 * 256 * 4);
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            unsigned char *p = t + (y * 256 + x) * 4;
            int check = ((x >> 5) ^ (y >> 5)) & 1;
            p[0] = (unsigned char)(check ? 255 : x);
            p[1] = (unsigned char)(check ? y : 255 - x);
            p[2] = (unsigned char)((x * y) >> 8);
            p[3] = (unsigned char)(128 + (x ^ y) / 2);
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    free(t);
}
static void scene_textured(void)
{
    clear_all();
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < TEX_LAYERS; i++)
        window_quad(0, (float)i / TEX_LAYERS);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
}

/* blended: 4 window-sized smooth translucent quads, SRC_ALPHA/ONE_MINUS_SRC_ALPHA. */
#define BLEND_LAYERS 4
static void scene_blended(void)
{
    clear_all();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < BLEND_LAYERS; i++)
        window_quad(0, (float)i / BLEND_LAYERS);
    glEnd();
    glDisable(GL_BLEND);
}

/* clear: colour + depth, a different colour and depth each frame. */
static void scene_clear(void)
{
    static unsigned n;
    n++;
    glClearColor((float)(n & 7) / 7, (float)(n & 3) / 3, 0.5f, 1);
    glClearDepth((n & 1) ? 1.0 : 0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* lines: 50k one-pixel lines of up to 60 pixels in x and y, colour per line. */
#define NLINES 50000
static float (*line_v)[2][2];
static void init_lines(void)
{
    line_v = xmalloc(sizeof *line_v * NLINES);
    for (int i = 0; i < NLINES; i++) {
        line_v[i][0][0] = rnd() * (float)W;
        line_v[i][0][1] = rnd() * (float)H;
        line_v[i][1][0] = line_v[i][0][0] + rnd() * 120 - 60;
        line_v[i][1][1] = line_v[i][0][1] + rnd() * 120 - 60;
    }
}
static void scene_lines(void)
{
    clear_all();
    glBegin(GL_LINES);
    for (int i = 0; i < NLINES; i++) {
        glColor3f(1, (float)(i & 255) / 255.0f, 0);
        glVertex2fv(line_v[i][0]);
        glVertex2fv(line_v[i][1]);
    }
    glEnd();
}

/* points: 500k points, half of size 1 and half of size 3. */
#define NPOINTS 500000
static float (*point_v)[2];
static void init_points(void)
{
    point_v = xmalloc(sizeof *point_v * NPOINTS);
    for (int i = 0; i < NPOINTS; i++) {
        point_v[i][0] = rnd() * (float)W;
        point_v[i][1] = rnd() * (float)H;
    }
}
static void scene_points(void)
{
    clear_all();
    for (int s = 0; s < 2; s++) {
        glPointSize(s ? 3.0f : 1.0f);
        glBegin(GL_POINTS);
        for (int i = s; i < NPOINTS; i += 2) {
            glColor3f(0, 1, (float)(i & 255) / 255.0f);
            glVertex2fv(point_v[i]);
        }
        glEnd();
    }
    glPointSize(1);
}

/* ---- GLSL programs (GL 2.0 entry points looked up at run time: the
 * system headers need not declare them). Issue 14 names no target for
 * shader scenes; theirs is parity with llvmpipe-2t (1). ---- */
typedef GLuint (*create_shader_fn)(GLenum);
typedef void (*shader_source_fn)(GLuint, GLsizei, const char *const *, const GLint *);
typedef void (*gl_uint_fn)(GLuint);
typedef void (*attach_shader_fn)(GLuint, GLuint);
typedef GLuint (*create_program_fn)(void);
typedef void (*get_iv_fn)(GLuint, GLenum, GLint *);
typedef void (*get_log_fn)(GLuint, GLsizei, GLsizei *, char *);
typedef GLint (*get_location_fn)(GLuint, const char *);
typedef void (*uniform1f_fn)(GLint, GLfloat);
static struct {
    create_shader_fn create_shader;
    shader_source_fn shader_source;
    gl_uint_fn compile_shader, link_program, use_program;
    attach_shader_fn attach_shader;
    create_program_fn create_program;
    get_iv_fn get_shader_iv, get_program_iv;
    get_log_fn get_shader_log, get_program_log;
    get_location_fn get_uniform_location;
    uniform1f_fn uniform1f;
} sh;
#define SGL_FRAGMENT_SHADER 0x8B30
#define SGL_VERTEX_SHADER 0x8B31
#define SGL_COMPILE_STATUS 0x8B81
#define SGL_LINK_STATUS 0x8B82

/* (through void (*)(void), the cast -Wcast-function-type allows) */
static int find_shader_functions(void)
{
    sh.create_shader = (create_shader_fn)(void (*)(void))OSMesaGetProcAddress("glCreateShader");
    sh.shader_source = (shader_source_fn)(void (*)(void))OSMesaGetProcAddress("glShaderSource");
    sh.compile_shader = (gl_uint_fn)(void (*)(void))OSMesaGetProcAddress("glCompileShader");
    sh.link_program = (gl_uint_fn)(void (*)(void))OSMesaGetProcAddress("glLinkProgram");
    sh.use_program = (gl_uint_fn)(void (*)(void))OSMesaGetProcAddress("glUseProgram");
    sh.attach_shader = (attach_shader_fn)(void (*)(void))OSMesaGetProcAddress("glAttachShader");
    sh.create_program = (create_program_fn)(void (*)(void))OSMesaGetProcAddress("glCreateProgram");
    sh.get_shader_iv = (get_iv_fn)(void (*)(void))OSMesaGetProcAddress("glGetShaderiv");
    sh.get_program_iv = (get_iv_fn)(void (*)(void))OSMesaGetProcAddress("glGetProgramiv");
    sh.get_shader_log = (get_log_fn)(void (*)(void))OSMesaGetProcAddress("glGetShaderInfoLog");
    sh.get_program_log = (get_log_fn)(void (*)(void))OSMesaGetProcAddress("glGetProgramInfoLog");
    sh.get_uniform_location = (get_location_fn)(void (*)(void))OSMesaGetProcAddress("glGetUniformLocation");
    sh.uniform1f = (uniform1f_fn)(void (*)(void))OSMesaGetProcAddress("glUniform1f");
    return sh.create_shader && sh.shader_source && sh.compile_shader && sh.link_program && sh.use_program &&
           sh.attach_shader && sh.create_program && sh.get_shader_iv && sh.get_program_iv && sh.get_shader_log &&
           sh.get_program_log && sh.get_uniform_location && sh.uniform1f;
}

/* A linked program of the two sources, or 0 with the reason on a '#' line
 * (the scene then draws nothing: its time says nothing either). */
static GLuint build_program(const char *scene, const char *vs, const char *fs)
{
    if (!find_shader_functions()) {
        printf("# %s: no GL 2.0 shader entry points\n", scene);
        return 0;
    }
    GLuint prog = sh.create_program();
    const char *src[2] = { vs, fs };
    const GLenum type[2] = { SGL_VERTEX_SHADER, SGL_FRAGMENT_SHADER };
    char log[1024];
    for (int i = 0; i < 2; i++) {
        GLuint s = sh.create_shader(type[i]);
        GLint ok = 0;
        sh.shader_source(s, 1, &src[i], NULL);
        sh.compile_shader(s);
        sh.get_shader_iv(s, SGL_COMPILE_STATUS, &ok);
        if (!ok) {
            sh.get_shader_log(s, sizeof log, NULL, log);
            printf("# %s: %s shader does not compile: %s\n", scene, i ? "fragment" : "vertex", log);
            return 0;
        }
        sh.attach_shader(prog, s);
    }
    GLint ok = 0;
    sh.link_program(prog);
    sh.get_program_iv(prog, SGL_LINK_STATUS, &ok);
    if (!ok) {
        sh.get_program_log(prog, sizeof log, NULL, log);
        printf("# %s: program does not link: %s\n", scene, log);
        return 0;
    }
    return prog;
}

/* shader_lit_spheres: lit_spheres' four spheres lit per pixel by a GLSL
 * program (the two lights' diffuse and Blinn-Phong specular terms from the
 * interpolated eye-space normal and position, gl_LightSource state). */
static GLuint lit_prog;
static void init_shader_spheres(void)
{
    init_spheres();
    static const char *vs =
        "varying vec3 n, e;\n"
        "void main() {\n"
        "    n = gl_NormalMatrix * gl_Normal;\n"
        "    e = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
        "    gl_Position = ftransform();\n"
        "}\n";
    static const char *fs =
        "varying vec3 n, e;\n"
        "vec3 light(int i, vec3 N, vec3 V) {\n"
        "    vec4 p = gl_LightSource[i].position;\n"
        "    vec3 L = normalize(p.xyz - e * p.w);\n"
        "    vec3 H = normalize(L + V);\n"
        "    float d = max(dot(N, L), 0.0);\n"
        "    float s = d > 0.0 ? pow(max(dot(N, H), 0.0), 30.0) : 0.0;\n"
        "    return d * gl_LightSource[i].diffuse.rgb + s * gl_LightSource[i].specular.rgb;\n"
        "}\n"
        "void main() {\n"
        "    vec3 N = normalize(n), V = normalize(-e);\n"
        "    vec3 c = vec3(0.2) * 0.2 + 0.8 * (light(0, N, V) + light(1, N, V));\n"
        "    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);\n"
        "}\n";
    lit_prog = build_program("shader_lit_spheres", vs, fs);
}
static void scene_shader_lit_spheres(void)
{
    if (!lit_prog) {
        clear_all();
        return;
    }
    sh.use_program(lit_prog);
    scene_lit_spheres(); /* the same geometry and lights; the program shades */
    sh.use_program(0);
}

/* shader_procedural: 4 window-sized quads coloured by a procedural
 * texture (bricks from floor/fract/step, a hash per brick from sin, a
 * smoothstep ring), no texture memory; depth-tested like fill. */
#define PROC_LAYERS 4
static GLuint proc_prog;
static GLint proc_scale;
static void init_shader_procedural(void)
{
    static const char *vs =
        "varying vec2 uv;\n"
        "void main() {\n"
        "    uv = gl_MultiTexCoord0.xy;\n"
        "    gl_FrontColor = gl_Color;\n"
        "    gl_Position = ftransform();\n"
        "}\n";
    static const char *fs =
        "varying vec2 uv;\n"
        "uniform float scale;\n"
        "void main() {\n"
        "    vec2 p = uv * scale;\n"
        "    p.x += step(1.0, mod(floor(p.y), 2.0)) * 0.5;\n"
        "    vec2 cell = floor(p), f = fract(p);\n"
        "    float mortar = step(0.06, f.x) * step(0.1, f.y);\n"
        "    float h = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);\n"
        "    vec3 brick = mix(vec3(0.55, 0.18, 0.1), vec3(0.8, 0.4, 0.2), h) * gl_Color.rgb;\n"
        "    float ring = smoothstep(0.25, 0.5, length(f - vec2(0.5)));\n"
        "    gl_FragColor = vec4(mix(vec3(0.8), brick * (1.0 - 0.3 * ring), mortar), gl_Color.a);\n"
        "}\n";
    proc_prog = build_program("shader_procedural", vs, fs);
    if (proc_prog) proc_scale = sh.get_uniform_location(proc_prog, "scale");
}
static void scene_shader_procedural(void)
{
    clear_all();
    if (!proc_prog)
        return;
    sh.use_program(proc_prog);
    sh.uniform1f(proc_scale, 8.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < PROC_LAYERS; i++)
        window_quad(-0.5f + 0.25f * (float)i, (float)i / PROC_LAYERS);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    sh.use_program(0);
}

static const struct scene {
    const char *name, *alias; /* alias: the name of an earlier bench version */
    void (*init)(void);
    void (*draw)(void);
    long prims;       /* primitives per frame; 0 when none */
    const char *unit; /* what the per-item rate counts */
    double target;    /* issue 14: llvmpipe-2t time / softgl time */
} scenes[] = {
    { "fill", "large_tris", NULL, scene_fill, FILL_LAYERS * 2, "px", 4 },
    { "small_tris", NULL, init_small, scene_small_tris, SMALL_TRIS, "tri", 6 },
    { "small_tris_arrays", NULL, init_small, scene_small_tris_arrays, SMALL_TRIS, "tri", 6 },
    { "small_tris_elements", NULL, init_grid, scene_small_tris_elements, -1 /* grid size */, "tri", 6 },
    { "lit_spheres", NULL, init_spheres, scene_lit_spheres, 4 * SPH_ST * SPH_SL * 2, "px", 3 },
    { "textured", NULL, init_texture, scene_textured, TEX_LAYERS * 2, "px", 3 },
    { "blended", NULL, NULL, scene_blended, BLEND_LAYERS * 2, "px", 3 },
    { "clear", NULL, NULL, scene_clear, 0, "px", 2 },
    { "lines", NULL, init_lines, scene_lines, NLINES, "line", 5 },
    { "points", NULL, init_points, scene_points, NPOINTS, "point", 5 },
    { "shader_lit_spheres", NULL, init_shader_spheres, scene_shader_lit_spheres, 4 * SPH_ST * SPH_SL * 2, "px", 1 },
    { "shader_procedural", NULL, init_shader_procedural, scene_shader_procedural, PROC_LAYERS * 2, "px", 1 },
};
#define NSCENES (sizeof scenes / sizeof scenes[0])

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* One frame; its own function so a profile can find it. */
__attribute__((noinline)) void sgl_bench_frame(const struct scene *s);
__attribute__((noinline)) void sgl_bench_frame(const struct scene *s)
{
    s->draw();
    glFinish();
}

/* GL 1.5 occlusion query (or ARB_occlusion_query), looked up at run time:
 * the system headers need not declare it. */
typedef void (*gen_queries_fn)(GLsizei, GLuint *);
typedef void (*begin_query_fn)(GLenum, GLuint);
typedef void (*end_query_fn)(GLenum);
typedef void (*get_query_uiv_fn)(GLuint, GLenum, GLuint *);
static struct {
    gen_queries_fn gen;
    begin_query_fn begin;
    end_query_fn end;
    get_query_uiv_fn get;
} q;
static void find_queries(void)
{
    const char *sfx[2] = { "", "ARB" };
    for (int i = 0; i < 2 && !q.get; i++) {
        char n[64];
        snprintf(n, sizeof n, "glGenQueries%s", sfx[i]);
        q.gen = (gen_queries_fn)OSMesaGetProcAddress(n);
        snprintf(n, sizeof n, "glBeginQuery%s", sfx[i]);
        q.begin = (begin_query_fn)OSMesaGetProcAddress(n);
        snprintf(n, sizeof n, "glEndQuery%s", sfx[i]);
        q.end = (end_query_fn)OSMesaGetProcAddress(n);
        snprintf(n, sizeof n, "glGetQueryObjectuiv%s", sfx[i]);
        q.get = (get_query_uiv_fn)OSMesaGetProcAddress(n);
        if (!q.gen || !q.begin || !q.end)
            q.get = NULL;
    }
}
#define SGL_SAMPLES_PASSED 0x8914
#define SGL_QUERY_RESULT 0x8866

/* The warm-up: one frame counting the fragments that pass (spec 4.1.7,
 * occlusion queries), then one plain frame. Both before any measurement:
 * llvmpipe JIT-compiles its shader variants on first use, and a variant
 * with occlusion counting is not the one the measured frames use. */
static long warm_up(const struct scene *s)
{
    GLuint id = 0;
    if (q.get) {
        q.gen(1, &id);
        q.begin(SGL_SAMPLES_PASSED, id);
    }
    s->draw();
    if (q.get)
        q.end(SGL_SAMPLES_PASSED);
    glFinish();
    GLuint n = 0;
    if (q.get)
        q.get(id, SGL_QUERY_RESULT, &n);
    sgl_bench_frame(s);
    if (s->draw == scene_clear)
        return (long)W * H;
    return q.get ? (long)n : -1;
}

static int usage(void)
{
    fprintf(stderr, "usage: sgl_bench [--size WxH] [--frames N | --time MS] [--runs N] [--list] [--callgrind] [scene...]\n"
                    "scenes:");
    for (unsigned s = 0; s < NSCENES; s++)
        fprintf(stderr, " %s", scenes[s].name);
    fprintf(stderr, "\n");
    return 2;
}

int main(int argc, char **argv)
{
    int frames = 0, runs = 3, list = 0, callgrind = 0;
    double time_ms = 300;
    int want[NSCENES] = { 0 }, nwant = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            /* WxH, or N for an N x N window as in earlier versions */
            char *e;
            W = H = (int)strtol(argv[++i], &e, 10);
            if (*e == 'x')
                H = (int)strtol(e + 1, &e, 10);
            if (*e)
                return usage();
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--time") && i + 1 < argc)
            time_ms = atof(argv[++i]);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--list"))
            list = 1;
        else if (!strcmp(argv[i], "--callgrind"))
            callgrind = 1;
        else {
            unsigned s = 0;
            while (s < NSCENES && strcmp(argv[i], scenes[s].name) && !(scenes[s].alias && !strcmp(argv[i], scenes[s].alias)))
                s++;
            if (s == NSCENES) {
                fprintf(stderr, "sgl_bench: unknown scene or option '%s'\n", argv[i]);
                return usage();
            }
            want[s] = 1;
            nwant++;
        }
    }
    if (runs < 1 || runs > 99 || frames < 0 || time_ms <= 0 || W < 16 || H < 16 || W > 8192 || H > 8192)
        return usage();
    if (list) {
        for (unsigned s = 0; s < NSCENES; s++)
            if (!nwant || want[s])
                printf("%s\n", scenes[s].name);
        return 0;
    }
#ifndef SGL_HAVE_CALLGRIND
    if (callgrind) {
        fprintf(stderr, "sgl_bench: built without valgrind/callgrind.h; --callgrind unavailable\n");
        return 2;
    }
#endif
    void *buf = calloc((size_t)W * (size_t)H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "sgl_bench: no OSMesa context\n");
        return 1;
    }
    find_queries();
    /* The implementation really mapped, decided by file name (tests/ref/sgl_maps.c). */
    char lib[1024];
    if (!sgl_mapped_osmesa(lib, sizeof lib))
        snprintf(lib, sizeof lib, "(none)");
    printf("# lib %s\n# renderer %s\n# version %s\n", lib, (const char *)glGetString(GL_RENDERER),
           (const char *)glGetString(GL_VERSION));
    if (callgrind)
        printf("# %dx%d, one frame under callgrind\n", W, H);
    else if (frames)
        printf("# %dx%d, %d frames a run, median of %d runs\n", W, H, frames, runs);
    else
        printf("# %dx%d, frames for %g ms a run, median of %d runs\n", W, H, time_ms, runs);
    printf("# scene ms/frame fragments/frame primitives/frame unit target\n");
    ortho();
    void (*inited[NSCENES])(void);
    unsigned ninited = 0;
    for (unsigned si = 0; si < NSCENES; si++) {
        const struct scene *s = &scenes[si];
        if (nwant && !want[si])
            continue;
        int done = 0;
        for (unsigned k = 0; k < ninited; k++)
            done |= inited[k] == s->init;
        if (s->init && !done) {
            rng_s = 12345; /* the same data whichever scenes run */
            s->init();
            inited[ninited++] = s->init;
        }
        long prims = s->prims >= 0 ? s->prims : (long)grid_nidx / 3;
        long frags = warm_up(s);
        double ms = 0;
        if (callgrind) {
#ifdef SGL_HAVE_CALLGRIND
            CALLGRIND_ZERO_STATS;
            sgl_bench_frame(s);
            CALLGRIND_DUMP_STATS_AT(s->name);
#endif
        } else {
            double t[99];
            for (int r = 0; r < runs; r++) {
                int n = 0;
                double t0 = now_ms(), el;
                do {
                    sgl_bench_frame(s);
                    n++;
                    el = now_ms() - t0;
                } while (frames ? n < frames : el < time_ms);
                t[r] = el / n;
            }
            qsort(t, (size_t)runs, sizeof t[0], cmp_d);
            ms = t[runs / 2];
        }
        /* The clear scene's colour always has blue 0.5 and alpha 1: a frame
         * that left the application's buffer unwritten would time nothing. */
        const unsigned char *px = (const unsigned char *)buf + ((size_t)(H / 2) * (size_t)W + (size_t)(W / 2)) * 4;
        if (s->draw == scene_clear && (px[2] < 126 || px[2] > 129 || px[3] != 255))
            printf("# %s: the buffer does not hold the clear colour after glFinish\n", s->name);
        GLenum err = glGetError();
        if (err != GL_NO_ERROR)
            printf("# %s: GL error 0x%x\n", s->name, err);
        printf("%-20s %10.3f %10ld %8ld %-5s %g\n", s->name, ms, frags, prims, s->unit, s->target);
        fflush(stdout);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
