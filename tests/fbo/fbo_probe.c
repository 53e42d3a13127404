/* Rendering through framebuffer objects (EXT_framebuffer_object,
 * EXT_packed_depth_stencil, EXT_framebuffer_blit) via OSMesa: built against
 * the system headers, linked with -l:libOSMesa.so.8, run with
 * LD_LIBRARY_PATH at softgl's build (softgl) or unset (Mesa llvmpipe).
 * argv[1] = output file: "lib ..." then for every scene "scene <name>\n"
 * and W*H*4 bytes of RGBA, then "state <name> <value>" lines.
 * fbo_ref_test compares the two outputs. */
#include "sgl_maps.h"
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96

static unsigned char buf[W * H * 4];
static FILE *out;

static PFNGLGENFRAMEBUFFERSEXTPROC GenFramebuffers;
static PFNGLBINDFRAMEBUFFEREXTPROC BindFramebuffer;
static PFNGLDELETEFRAMEBUFFERSEXTPROC DeleteFramebuffers;
static PFNGLFRAMEBUFFERTEXTURE2DEXTPROC FramebufferTexture2D;
static PFNGLFRAMEBUFFERTEXTURE3DEXTPROC FramebufferTexture3D;
static PFNGLFRAMEBUFFERRENDERBUFFEREXTPROC FramebufferRenderbuffer;
static PFNGLGENRENDERBUFFERSEXTPROC GenRenderbuffers;
static PFNGLBINDRENDERBUFFEREXTPROC BindRenderbuffer;
static PFNGLRENDERBUFFERSTORAGEEXTPROC RenderbufferStorage;
static PFNGLCHECKFRAMEBUFFERSTATUSEXTPROC CheckFramebufferStatus;
static PFNGLGENERATEMIPMAPEXTPROC GenerateMipmap;
static PFNGLBLITFRAMEBUFFEREXTPROC BlitFramebuffer;
static PFNGLGETRENDERBUFFERPARAMETERIVEXTPROC GetRenderbufferParameteriv;
static PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVEXTPROC GetFramebufferAttachmentParameteriv;

static void *proc(const char *name)
{
    void *p = (void *)OSMesaGetProcAddress(name);
    if (!p) {
        fprintf(stderr, "fbo_probe: no %s\n", name);
        exit(4);
    }
    return p;
}

static void emit_pixels(const char *name, const unsigned char *px)
{
    fprintf(out, "scene %s\n", name);
    fwrite(px, 1, W * H * 4, out);
    /* The error flag after each scene, so a difference is found where it is. */
    fprintf(out, "state error_after_%s %d\n", name, (int)glGetError());
}

static void emit(const char *name)
{
    glFinish();
    emit_pixels(name, buf);
}

static void state_i(const char *name, GLint v) { fprintf(out, "state %s %d\n", name, v); }

static void ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Two intersecting smooth-shaded triangles at different depths. */
static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex3f(-0.9f, -0.8f, -0.5f);
    glColor4f(0, 1, 0, 0.5f); glVertex3f(0.8f, -0.6f, 0.5f);
    glColor4f(0, 0, 1, 1); glVertex3f(-0.1f, 0.9f, 0.0f);
    glColor4f(1, 1, 0, 1); glVertex3f(-0.8f, 0.7f, 0.6f);
    glColor4f(0, 1, 1, 1); glVertex3f(0.9f, 0.8f, -0.6f);
    glColor4f(1, 0, 1, 0.25f); glVertex3f(0.2f, -0.9f, 0.1f);
    glEnd();
}

/* Texture the window with `tex` on a slightly rotated quad. */
static void show_texture(GLuint tex, GLenum filter)
{
    BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    ortho(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glRotatef(12, 0, 0, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(1, 0); glVertex2f(0.8f, -0.8f);
    glTexCoord2f(1, 1); glVertex2f(0.8f, 0.8f);
    glTexCoord2f(0, 1); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glLoadIdentity();
}

static GLuint new_tex(GLint internal, int w, int h)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    return t;
}

static GLuint new_rb(GLenum format, int w, int h)
{
    GLuint rb;
    GenRenderbuffers(1, &rb);
    BindRenderbuffer(GL_RENDERBUFFER_EXT, rb);
    RenderbufferStorage(GL_RENDERBUFFER_EXT, format, w, h);
    return rb;
}

static GLuint new_fbo(void)
{
    GLuint f;
    GenFramebuffers(1, &f);
    BindFramebuffer(GL_FRAMEBUFFER_EXT, f);
    return f;
}

/* A framebuffer object whose colour buffer is a W x H renderbuffer of
 * `format` with a 24/8 depth-stencil renderbuffer. */
static GLuint rb_fbo(GLenum format)
{
    GLuint f = new_fbo();
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, new_rb(format, W, H));
    GLuint ds = new_rb(GL_DEPTH24_STENCIL8_EXT, W, H);
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    return f;
}

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    out = fopen(argv[1], "wb");
    if (!out) return 2;
    OSMesaContext om = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!om || !OSMesaMakeCurrent(om, buf, GL_UNSIGNED_BYTE, W, H)) return 3;
    char lib[1024];
    int nlib = sgl_mapped_osmesa(lib, sizeof lib);
    fprintf(out, "lib %d %s\n", nlib, lib);
    GenFramebuffers = (PFNGLGENFRAMEBUFFERSEXTPROC)proc("glGenFramebuffersEXT");
    BindFramebuffer = (PFNGLBINDFRAMEBUFFEREXTPROC)proc("glBindFramebufferEXT");
    DeleteFramebuffers = (PFNGLDELETEFRAMEBUFFERSEXTPROC)proc("glDeleteFramebuffersEXT");
    FramebufferTexture2D = (PFNGLFRAMEBUFFERTEXTURE2DEXTPROC)proc("glFramebufferTexture2DEXT");
    FramebufferTexture3D = (PFNGLFRAMEBUFFERTEXTURE3DEXTPROC)proc("glFramebufferTexture3DEXT");
    FramebufferRenderbuffer = (PFNGLFRAMEBUFFERRENDERBUFFEREXTPROC)proc("glFramebufferRenderbufferEXT");
    GenRenderbuffers = (PFNGLGENRENDERBUFFERSEXTPROC)proc("glGenRenderbuffersEXT");
    BindRenderbuffer = (PFNGLBINDRENDERBUFFEREXTPROC)proc("glBindRenderbufferEXT");
    RenderbufferStorage = (PFNGLRENDERBUFFERSTORAGEEXTPROC)proc("glRenderbufferStorageEXT");
    CheckFramebufferStatus = (PFNGLCHECKFRAMEBUFFERSTATUSEXTPROC)proc("glCheckFramebufferStatusEXT");
    GenerateMipmap = (PFNGLGENERATEMIPMAPEXTPROC)proc("glGenerateMipmapEXT");
    BlitFramebuffer = (PFNGLBLITFRAMEBUFFEREXTPROC)proc("glBlitFramebufferEXT");
    GetRenderbufferParameteriv = (PFNGLGETRENDERBUFFERPARAMETERIVEXTPROC)proc("glGetRenderbufferParameterivEXT");
    GetFramebufferAttachmentParameteriv =
        (PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVEXTPROC)proc("glGetFramebufferAttachmentParameterivEXT");
    static unsigned char px[W * H * 4];
    GLint v;

    /* 1. Render to a 64x64 RGBA8 texture with a depth renderbuffer, then
     * texture the window with it. */
    GLuint t64 = new_tex(GL_RGBA8, 64, 64);
    GLuint f1 = new_fbo();
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t64, 0);
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT,
                            new_rb(GL_DEPTH_COMPONENT24, 64, 64));
    state_i("rtt_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    ortho(64, 64);
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    triangles();
    glGetIntegerv(GL_FRAMEBUFFER_BINDING_EXT, &v);
    state_i("binding_is_f1", v == (GLint)f1);
    glGetIntegerv(GL_DEPTH_BITS, &v);
    state_i("rtt_depth_bits", v);
    glGetIntegerv(GL_ALPHA_BITS, &v);
    state_i("rtt_alpha_bits", v);
    show_texture(t64, GL_NEAREST);
    emit("rtt_nearest");
    show_texture(t64, GL_LINEAR);
    emit("rtt_linear");

    /* 2. The same image read back from the texture's framebuffer. */
    BindFramebuffer(GL_FRAMEBUFFER_EXT, f1);
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("rtt_readpixels", px);

    /* 3. Mipmaps generated from a rendered level, sampled at level 2. */
    GenerateMipmap(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, t64);
    GenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2);
    show_texture(t64, GL_NEAREST);
    emit("generate_mipmap_level2");
    glBindTexture(GL_TEXTURE_2D, t64);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);

    /* 4. Render into level 1 (32x32) of a texture. */
    GLuint tl = new_tex(GL_RGBA8, 64, 64);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    new_fbo();
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tl, 1);
    state_i("level1_incomplete_chain_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    glBindTexture(GL_TEXTURE_2D, tl);
    for (int l = 2, s = 16; s > 0; l++, s /= 2)
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    state_i("level1_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    state_i("level1_error", (GLint)glGetError());
    ortho(32, 32);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    triangles();
    glBindTexture(GL_TEXTURE_2D, tl);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    show_texture(tl, GL_NEAREST);
    emit("rtt_level1");

    /* 5. RGB texture: alpha reads back as 1. */
    GLuint trgb;
    glGenTextures(1, &trgb);
    glBindTexture(GL_TEXTURE_2D, trgb);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    new_fbo();
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, trgb, 0);
    ortho(64, 64);
    glClearColor(0.5f, 0.25f, 0.75f, 0.3f);
    glClear(GL_COLOR_BUFFER_BIT);
    triangles();
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("rgb_texture_readpixels", px);

    /* 6. Renderbuffers with depth and stencil: stencil-masked drawing. */
    GLuint f6 = rb_fbo(GL_RGBA8);
    state_i("rb_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    ortho(W, H);
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_DEPTH_TEST);
    triangles();
    glDisable(GL_STENCIL_TEST);
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("rb_stencil_depth", px);
    /* Its depth buffer, as bytes (the top 8 bits of each value). */
    {
        static GLuint z[W * H];
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
        for (int i = 0; i < W * H; i++) {
            px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = (unsigned char)(z[i] >> 24);
            px[4 * i + 3] = 255;
        }
        emit_pixels("rb_depth_values", px);
        unsigned char s[W * H];
        glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        for (int i = 0; i < W * H; i++) {
            px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = (unsigned char)(s[i] * 200);
            px[4 * i + 3] = 255;
        }
        emit_pixels("rb_stencil_values", px);
    }

    /* 7. Blits from that framebuffer to the window: scaled and flipped,
     * nearest and linear, with a scissor box; then depth. */
    static const struct {
        int s[4], d[4];
        GLenum filter;
        int scissor;
        const char *name;
    } blits[] = {
        {{0, 0, W, H}, {0, 0, W, H}, GL_NEAREST, 0, "blit_copy"},
        {{0, 0, W, H}, {W, 0, 0, H}, GL_NEAREST, 0, "blit_flip_x"},
        {{10, 20, 42, 52}, {0, H, W, 0}, GL_NEAREST, 0, "blit_zoom3_flip_y"},
        {{10, 20, 42, 52}, {0, 0, W, H}, GL_LINEAR, 0, "blit_zoom3_linear"},
        {{0, 0, W, H}, {8, 8, 56, 40}, GL_NEAREST, 0, "blit_shrink"},
        {{0, 0, W, H}, {0, 0, W, H}, GL_NEAREST, 1, "blit_scissor"},
        {{-20, -10, W + 20, H}, {0, 0, W, H}, GL_NEAREST, 0, "blit_src_outside"},
    };
    for (unsigned i = 0; i < sizeof blits / sizeof blits[0]; i++) {
        BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
        glClearColor(0.3f, 0.3f, 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        BindFramebuffer(GL_READ_FRAMEBUFFER_EXT, f6);
        if (blits[i].scissor) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(20, 10, 40, 50);
        }
        BlitFramebuffer(blits[i].s[0], blits[i].s[1], blits[i].s[2], blits[i].s[3], blits[i].d[0], blits[i].d[1],
                        blits[i].d[2], blits[i].d[3], GL_COLOR_BUFFER_BIT, blits[i].filter);
        glDisable(GL_SCISSOR_TEST);
        state_i(blits[i].name, (GLint)glGetError());
        BindFramebuffer(GL_READ_FRAMEBUFFER_EXT, 0);
        emit(blits[i].name);
    }
    /* Depth blit into the window, then draw where the blitted depth is
     * farther than z = 0. */
    BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    glClearColor(0, 0, 0, 1);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    BindFramebuffer(GL_READ_FRAMEBUFFER_EXT, f6);
    BlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    state_i("blit_depth_error", (GLint)glGetError());
    BindFramebuffer(GL_READ_FRAMEBUFFER_EXT, 0);
    ortho(W, H);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor4f(1, 1, 1, 1);
    glRectf(-1, -1, 1, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glDisable(GL_DEPTH_TEST);
    glColor4f(1, 0, 0, 1);
    glRectf(-1, -1, 0, 1);
    glDisable(GL_STENCIL_TEST);
    emit("blit_depth_stencil");

    /* 8. glCopyTexImage2D and glCopyPixels from a framebuffer object. */
    BindFramebuffer(GL_FRAMEBUFFER_EXT, f6);
    GLuint tc;
    glGenTextures(1, &tc);
    glBindTexture(GL_TEXTURE_2D, tc);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 64, 64, 0);
    show_texture(tc, GL_NEAREST);
    emit("copy_tex_image_from_fbo");
    BindFramebuffer(GL_FRAMEBUFFER_EXT, f6);
    ortho(W, H);
    glRasterPos2f(-1, -1);
    glCopyPixels(40, 40, 40, 40, GL_COLOR);
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("copy_pixels_in_fbo", px);

    /* 9. An RGB renderbuffer with blending against destination alpha. */
    rb_fbo(GL_RGB8);
    ortho(W, H);
    glClearColor(0.2f, 0.4f, 0.6f, 0.1f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glDisable(GL_DEPTH_TEST);
    triangles();
    glDisable(GL_BLEND);
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("rgb_rb_dst_alpha_blend", px);
    GetRenderbufferParameteriv(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_DEPTH_SIZE_EXT, &v);
    state_i("ds_depth_size", v);
    GetRenderbufferParameteriv(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_STENCIL_SIZE_EXT, &v);
    state_i("ds_stencil_size", v);
    GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &v);
    state_i("att0_type", v);
    GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT1_EXT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &v);
    state_i("att1_type", v);

    /* 10. A slice of a 3D texture as the colour buffer. */
    GLuint t3;
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 32, 32, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    new_fbo();
    FramebufferTexture3D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_3D, t3, 0, 2);
    state_i("tex3d_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    ortho(32, 32);
    glClearColor(0, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    triangles();
    memset(px, 0, sizeof px);
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px);
    emit_pixels("tex3d_slice2_readpixels", px);

    /* 11. Depth into a depth texture (a shadow map's first pass), then
     * the texture shown as luminance. */
    GLuint td;
    glGenTextures(1, &td);
    glBindTexture(GL_TEXTURE_2D, td);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 64, 64, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    GLuint fd = new_fbo();
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_TEXTURE_2D, td, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    state_i("depth_tex_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    ortho(64, 64);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    triangles();
    glDisable(GL_DEPTH_TEST);
    show_texture(td, GL_NEAREST);
    emit("depth_texture_luminance");
    /* Depth read back from the framebuffer object, as bytes. */
    BindFramebuffer(GL_FRAMEBUFFER_EXT, fd);
    {
        static GLuint z[64 * 64];
        glReadPixels(0, 0, 64, 64, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
        memset(px, 0, sizeof px);
        for (int i = 0; i < 64 * 64; i++) {
            px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = (unsigned char)(z[i] >> 24);
            px[4 * i + 3] = 255;
        }
        emit_pixels("depth_texture_readpixels", px);
    }
    BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);

    /* 12. EXT_packed_depth_stencil pixel paths on the 24/8 framebuffer of
     * scene 6: read DEPTH_STENCIL words, draw them shifted, copy them. */
    BindFramebuffer(GL_FRAMEBUFFER_EXT, f6);
    {
        static GLuint ds[W * H];
        glReadPixels(0, 0, W, H, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("ds_read_error", (GLint)glGetError());
        for (int i = 0; i < W * H; i++) {
            px[4 * i] = (unsigned char)(ds[i] >> 24);
            px[4 * i + 1] = (unsigned char)(ds[i] >> 16);
            px[4 * i + 2] = (unsigned char)((ds[i] & 0xff) * 100);
            px[4 * i + 3] = 255;
        }
        emit_pixels("ds_readpixels", px);
        /* Draw the words back shifted, then read depth and stencil. */
        ortho(W, H);
        glClearDepth(1.0);
        glClearStencil(7);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glRasterPos2f(-0.5f, -0.25f);
        glDrawPixels(W / 2, H / 2, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("ds_draw_error", (GLint)glGetError());
        glRasterPos2f(-1.0f, 0.5f);
        glCopyPixels(W / 4, H / 4, W / 3, H / 3, GL_DEPTH_STENCIL_EXT);
        state_i("ds_copy_error", (GLint)glGetError());
        memset(ds, 0, sizeof ds);
        glReadPixels(0, 0, W, H, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, ds);
        for (int i = 0; i < W * H; i++) {
            px[4 * i] = (unsigned char)(ds[i] >> 24);
            px[4 * i + 1] = (unsigned char)(ds[i] >> 16);
            px[4 * i + 2] = (unsigned char)((ds[i] & 0xff) * 30);
            px[4 * i + 3] = 255;
        }
        emit_pixels("ds_draw_copy", px);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_FLOAT, ds);
        state_i("ds_read_float_error", (GLint)glGetError());
        glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_BITMAP, ds);
        state_i("ds_read_bitmap_error", (GLint)glGetError());
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("depth_read_24_8_error", (GLint)glGetError());
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("rgba_read_24_8_error", (GLint)glGetError());
        BindFramebuffer(GL_FRAMEBUFFER_EXT, f1); /* colour + depth, no stencil */
        glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("ds_read_no_stencil_error", (GLint)glGetError());
        glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, ds);
        state_i("ds_draw_no_stencil_error", (GLint)glGetError());
        glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT);
        state_i("ds_copy_no_stencil_error", (GLint)glGetError());
        BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    }

    /* 13. Render into two faces of a cube map, then draw with it: a quad
     * whose texture coordinates point at +X on the left, -Z on the right. */
    {
        GLuint tcube;
        glGenTextures(1, &tcube);
        glBindTexture(GL_TEXTURE_CUBE_MAP, tcube);
        for (int face = 0; face < 6; face++)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         NULL);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        new_fbo();
        static const GLenum faces[2] = {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};
        for (int k = 0; k < 2; k++) {
            FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, faces[k], tcube, 0);
            state_i(k ? "cube_face_nz_status" : "cube_face_px_status",
                    (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
            ortho(32, 32);
            glClearColor(k ? 0.0f : 1.0f, 0.5f, k ? 1.0f : 0.0f, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            glRotatef(k ? 30.0f : -20.0f, 0, 0, 1);
            triangles();
            glLoadIdentity();
        }
        GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_EXT, &v);
        state_i("cube_face_query", v);
        BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
        ortho(W, H);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_TEXTURE_CUBE_MAP);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glBegin(GL_QUADS);
        /* +X: s = -z/|x|, t = -y/|x|; -Z: s = -x/|z|, t = -y/|z| */
        glTexCoord3f(1, 0.9f, 0.9f); glVertex2f(-1, -1);
        glTexCoord3f(1, 0.9f, -0.9f); glVertex2f(0, -1);
        glTexCoord3f(1, -0.9f, -0.9f); glVertex2f(0, 1);
        glTexCoord3f(1, -0.9f, 0.9f); glVertex2f(-1, 1);
        glTexCoord3f(0.9f, 0.9f, -1); glVertex2f(0, -1);
        glTexCoord3f(-0.9f, 0.9f, -1); glVertex2f(1, -1);
        glTexCoord3f(-0.9f, -0.9f, -1); glVertex2f(1, 1);
        glTexCoord3f(0.9f, -0.9f, -1); glVertex2f(0, 1);
        glEnd();
        glDisable(GL_TEXTURE_CUBE_MAP);
        emit("cube_faces_rendered");
    }

    /* 14. Completeness and errors. */
    GLuint fe = new_fbo();
    state_i("empty_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    GLuint tnone;
    glGenTextures(1, &tnone);
    glBindTexture(GL_TEXTURE_2D, tnone);
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tnone, 0);
    state_i("no_image_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT,
                            new_rb(GL_DEPTH_COMPONENT16, 8, 8));
    state_i("depth_as_color_status", (GLint)CheckFramebufferStatus(GL_FRAMEBUFFER_EXT));
    glClear(GL_COLOR_BUFFER_BIT);
    state_i("clear_incomplete_error", (GLint)glGetError());
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    state_i("read_incomplete_error", (GLint)glGetError());
    BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t64, 0);
    state_i("attach_to_zero_error", (GLint)glGetError());
    BindFramebuffer(GL_TEXTURE_2D, fe);
    state_i("bind_bad_target_error", (GLint)glGetError());
    BindFramebuffer(GL_FRAMEBUFFER_EXT, fe);
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, 31337, 0);
    state_i("attach_missing_texture_error", (GLint)glGetError());
    FramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t64, -1);
    state_i("attach_bad_level_error", (GLint)glGetError());
    FramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, 31337);
    state_i("attach_missing_rb_error", (GLint)glGetError());
    BindRenderbuffer(GL_RENDERBUFFER_EXT, 0);
    RenderbufferStorage(GL_RENDERBUFFER_EXT, GL_RGBA8, 4, 4);
    state_i("storage_no_rb_error", (GLint)glGetError());
    new_rb(GL_RGBA8, 4, 4);
    RenderbufferStorage(GL_RENDERBUFFER_EXT, GL_RGBA8, -1, 4);
    state_i("storage_negative_error", (GLint)glGetError());
    RenderbufferStorage(GL_RENDERBUFFER_EXT, GL_RGBA8, 4, 100000);
    state_i("storage_too_big_error", (GLint)glGetError());
    BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state_i("blit_incomplete_error", (GLint)glGetError());
    BindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
    state_i("blit_depth_linear_error", (GLint)glGetError());
    BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_ACCUM_BUFFER_BIT, GL_NEAREST);
    state_i("blit_bad_mask_error", (GLint)glGetError());
    BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST + 5);
    state_i("blit_bad_filter_error", (GLint)glGetError());
    BindFramebuffer(GL_FRAMEBUFFER_EXT, fe);
    DeleteFramebuffers(1, &fe);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING_EXT, &v);
    state_i("binding_after_delete", v);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS_EXT, &v);
    state_i("max_color_attachments", v);
    state_i("final_error", (GLint)glGetError());

    fclose(out);
    OSMesaDestroyContext(om);
    return 0;
}
