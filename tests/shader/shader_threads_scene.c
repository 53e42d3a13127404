/* A scene for shader.threads_identical: fixed-function triangles (binned,
 * drawn by the rasterizer threads) interleaved with GLSL-shaded triangles
 * (binned too when the program samples no texture: raster/bin_shade.h;
 * with a uniform changed between draws that do not flush, gl_FrontFacing,
 * gl_FragCoord, gl_FragDepth and discard), lines and points (drawn by the
 * calling thread after the bins before them are flushed), textured and
 * blended, depth-tested. Writes the colour and depth buffers to argv[1];
 * the test renders it with SOFTGL_THREADS=1, 2, 4 and 8 and compares the
 * files byte for byte, and with argv[2] "general" (everything inside an
 * occlusion query, which keeps every fragment on fragment/'s path on the
 * calling thread) against the binned rendering. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 301
#define H 207

static uint32_t rng = 11;
static float rnd(void)
{
    rng = rng * 1664525u + 1013904223u;
    return (float)(rng >> 8) / 16777216.0f;
}

static void triangles(int n, float size)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        float cx = rnd() * W, cy = rnd() * H, z = rnd() * 1.8f - 0.9f;
        for (int k = 0; k < 3; k++) {
            glColor4f(rnd(), rnd(), rnd(), rnd());
            glTexCoord2f(rnd() * 2, rnd() * 2);
            glVertex3f(cx + (rnd() - 0.5f) * size, cy + (rnd() - 0.5f) * size, z + rnd() * 0.1f);
        }
    }
    glEnd();
}

static GLuint program(const char *fs_src)
{
    GLuint fs = glCreateShader(GL_FRAGMENT_SHADER), p = glCreateProgram();
    glShaderSource(fs, 1, &fs_src, NULL);
    glCompileShader(fs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "link: %s\n", log);
        exit(1);
    }
    return p;
}

int main(int argc, char **argv)
{
    if (argc != 2 && argc != 3) return 2;
    const int general = argc == 3 && !strcmp(argv[2], "general");
    static uint8_t px[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, W, H)) return 1;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static uint8_t texels[32 * 32 * 4];
    for (int i = 0; i < 32 * 32 * 4; i++) texels[i] = (uint8_t)(rnd() * 255.0f);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* a second texture, bound between shaded draws (which does not flush
     * the bins: the binned triangles keep the object they were drawn with) */
    GLuint tex2;
    for (int i = 0; i < 32 * 32 * 4; i++) texels[i] = (uint8_t)(rnd() * 255.0f);
    glGenTextures(1, &tex2);
    glBindTexture(GL_TEXTURE_2D, tex2);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex);
    GLuint swirl = program("uniform sampler2D s;\n"
                           "void main() {\n"
                           "    vec4 t = texture2D(s, gl_TexCoord[0].st + 0.1 * sin(gl_FragCoord.yx * 0.05));\n"
                           "    if (t.a < 0.2) discard;\n"
                           "    gl_FragColor = vec4(t.rgb * gl_Color.rgb, gl_Color.a);\n"
                           "}\n");
    GLuint plain = program("void main() { gl_FragColor = gl_Color.bgra; }");
    GLuint tinted = program("uniform vec4 tint;\n"
                            "void main() {\n"
                            "    float r = length(fract(gl_FragCoord.xy * 0.03) - 0.5);\n"
                            "    if (r > 0.45) discard;\n"
                            "    vec4 c = gl_Color * tint + vec4(gl_FrontFacing ? 0.0 : 0.3);\n"
                            "    for (int i = 0; i < 3; i++) if (c.r > 0.5) c.rg = c.gr * 0.9;\n"
                            "    gl_FragColor = c;\n"
                            "    gl_FragDepth = gl_FragCoord.z * 0.5 + r * 0.2;\n"
                            "}\n");
    GLint tint = glGetUniformLocation(tinted, "tint");
    GLuint query = 0;
    if (general) {
        glGenQueries(1, &query);
        glBeginQuery(GL_SAMPLES_PASSED, query);
    }
    glEnable(GL_DEPTH_TEST);
    for (int round = 0; round < 4; round++) {
        triangles(3000, 10); /* fixed function: binned */
        glUseProgram(round & 1 ? swirl : plain);
        triangles(300, 30);
        glBindTexture(GL_TEXTURE_2D, tex2);
        triangles(100, 30);
        glBindTexture(GL_TEXTURE_2D, tex);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        triangles(100, 50);
        glDisable(GL_BLEND);
        glBegin(GL_LINES);
        for (int i = 0; i < 50; i++) {
            glColor3f(rnd(), rnd(), rnd());
            glVertex3f(rnd() * W, rnd() * H, rnd() - 0.5f);
            glVertex3f(rnd() * W, rnd() * H, rnd() - 0.5f);
        }
        glEnd();
        glPointSize(4);
        glBegin(GL_POINTS);
        for (int i = 0; i < 50; i++) {
            glColor3f(rnd(), rnd(), rnd());
            glVertex3f(rnd() * W, rnd() * H, rnd() - 0.5f);
        }
        glEnd();
        /* one program, its uniform changed between draws: each binned
         * triangle keeps the value it was drawn with */
        glUseProgram(tinted);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        for (int k = 0; k < 4; k++) {
            glUniform4f(tint, rnd(), rnd(), rnd(), 0.5f + 0.5f * rnd());
            triangles(40, 60);
        }
        glDisable(GL_BLEND);
        glUseProgram(0);
    }
    if (general) glEndQuery(GL_SAMPLES_PASSED);
    glFinish();
    static uint32_t depth[W * H];
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    FILE *f = fopen(argv[1], "wb");
    if (!f) return 1;
    fwrite(px, 1, sizeof px, f);
    fwrite(depth, 1, sizeof depth, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    return 0;
}
