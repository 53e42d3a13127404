// Framebuffer objects on the internal library (api/gl_framebuffer.c):
// initial state, names and bindings, completeness (EXT_framebuffer_object
// 4.4.4), errors (each leaves the bindings as they were), deleting bound
// objects, and drawing/clearing/reading/blitting through attachments.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
extern "C" {
#include "api/framebuffer_object.h"
#include "state/context.h"
#include <GL/glext.h>
}

namespace {

class FboTest : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;
    // A window-system framebuffer, double-buffered, 32x24, RGBA8 + depth.
    sgl_framebuffer win{};
    std::vector<uint8_t> front, back;

    void SetUp() override
    {
        ctx = sgl_context_create();
        ASSERT_NE(ctx, nullptr);
        sgl_set_current_context(ctx);
        front.assign(32 * 24 * 4, 0);
        back.assign(32 * 24 * 4, 0);
        sgl_colorbuf_init(&win.color[SGL_FB_FRONT], front.data(), 32, 24, 32 * 4, SGL_FMT_RGBA8, true);
        sgl_colorbuf_init(&win.color[SGL_FB_BACK], back.data(), 32, 24, 32 * 4, SGL_FMT_RGBA8, true);
        win.double_buffered = true;
        win.red_bits = win.green_bits = win.blue_bits = win.alpha_bits = 8;
        ASSERT_TRUE(sgl_framebuffer_alloc_ancillary(&win, 32, 24, 24, 8, 0));
        sgl_context_bind_framebuffer(ctx, &win, &win);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    void TearDown() override
    {
        sgl_set_current_context(nullptr);
        sgl_context_destroy(ctx);
        sgl_framebuffer_free_ancillary(&win);
    }
    GLint geti(GLenum pname)
    {
        GLint v = -12345;
        glGetIntegerv(pname, &v);
        return v;
    }
    GLuint make_rb(GLenum format, int w, int h)
    {
        GLuint rb;
        glGenRenderbuffersEXT(1, &rb);
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
        glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, format, w, h);
        return rb;
    }
    GLuint make_tex(GLenum internal, int w, int h)
    {
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        return t;
    }
    GLuint make_fbo()
    {
        GLuint f;
        glGenFramebuffersEXT(1, &f);
        glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f);
        return f;
    }
    GLenum status() { return glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT); }
};

TEST_F(FboTest, InitialState)
{
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), 0);
    EXPECT_EQ(geti(GL_RENDERBUFFER_BINDING_EXT), 0);
    EXPECT_EQ(geti(GL_READ_FRAMEBUFFER_BINDING_EXT), 0);
    EXPECT_EQ(geti(GL_MAX_COLOR_ATTACHMENTS_EXT), 8);
    EXPECT_EQ(geti(GL_MAX_RENDERBUFFER_SIZE_EXT), SGL_MAX_RENDERBUFFER_SIZE);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT); // framebuffer 0
    EXPECT_EQ(ctx->draw_fb, &win);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FboTest, NamesAndBinding)
{
    GLuint f[2];
    glGenFramebuffersEXT(2, f);
    EXPECT_NE(f[0], 0u);
    EXPECT_NE(f[0], f[1]);
    // A generated name is not an object until bound (fbo 4.4.1).
    EXPECT_FALSE(glIsFramebufferEXT(f[0]));
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f[0]);
    EXPECT_TRUE(glIsFramebufferEXT(f[0]));
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), (GLint)f[0]);
    // An unused name becomes an object when bound.
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 777);
    EXPECT_TRUE(glIsFramebufferEXT(777));
    EXPECT_FALSE(glIsFramebufferEXT(0));
    // Gen does not hand out a name in use.
    GLuint g;
    glGenFramebuffersEXT(1, &g);
    EXPECT_NE(g, f[0]);
    EXPECT_NE(g, f[1]);
    EXPECT_NE(g, 777u);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), 0);
    EXPECT_EQ(ctx->draw_fb, &win);

    GLuint rb;
    glGenRenderbuffersEXT(1, &rb);
    EXPECT_FALSE(glIsRenderbufferEXT(rb));
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
    EXPECT_TRUE(glIsRenderbufferEXT(rb));
    EXPECT_EQ(geti(GL_RENDERBUFFER_BINDING_EXT), (GLint)rb);
    GLint v = -1;
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_INTERNAL_FORMAT_EXT, &v);
    EXPECT_EQ(v, GL_RGBA); // table 6.32 initial value
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_WIDTH_EXT, &v);
    EXPECT_EQ(v, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FboTest, BindingKeepsViewportAndSwapsDrawBuffer)
{
    glViewport(1, 2, 3, 4);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_BACK);
    GLuint f = make_fbo();
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[0], 1);
    EXPECT_EQ(vp[3], 4);
    // A framebuffer object's draw and read buffers start at
    // COLOR_ATTACHMENT0 (fbo 4.2.1, 4.3.2) and are its own state.
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_COLOR_ATTACHMENT0_EXT);
    EXPECT_EQ(geti(GL_READ_BUFFER), GL_COLOR_ATTACHMENT0_EXT);
    glDrawBuffer(GL_NONE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glDrawBuffer(GL_BACK); // a window-system buffer name with an FBO bound
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_BACK);
    glDrawBuffer(GL_COLOR_ATTACHMENT0_EXT); // not a buffer of framebuffer 0
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_NONE);
    glDrawBuffer(GL_TEXTURE_2D); // not a buffer name at all
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
}

TEST_F(FboTest, Completeness)
{
    GLuint f = make_fbo();
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT);
    EXPECT_EQ(ctx->draw_fb, nullptr); // incomplete: nothing is drawn
    // A texture without an image.
    GLuint t0;
    glGenTextures(1, &t0);
    glBindTexture(GL_TEXTURE_2D, t0);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t0, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT);
    // Giving it an image makes the framebuffer complete.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    ASSERT_NE(ctx->draw_fb, nullptr);
    EXPECT_EQ(ctx->draw_fb->width, 16);
    EXPECT_EQ(geti(GL_RED_BITS), 8);
    EXPECT_EQ(geti(GL_DEPTH_BITS), 0);
    EXPECT_EQ(geti(GL_DOUBLEBUFFER), 0);
    // A depth image at a colour attachment point.
    GLuint d = make_rb(GL_DEPTH_COMPONENT24, 16, 16);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT1_EXT, GL_RENDERBUFFER_EXT, d);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT1_EXT, GL_RENDERBUFFER_EXT, 0);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, d);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_DEPTH_BITS), 24);
    // Sizes differ: ARB_framebuffer_object's rules (as Mesa applies them to
    // the EXT names too) make it as large as the smallest image.
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT16, 8, 16);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    ASSERT_NE(ctx->draw_fb, nullptr);
    EXPECT_EQ(ctx->draw_fb->width, 8);
    // A depth image wider than the smallest image: drawn through a copy.
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT16, 32, 16);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(ctx->draw_fb->width, 16);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT16, 16, 16);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_DEPTH_BITS), 16);
    // Colour formats differ: complete under ARB rules.
    GLuint c1 = make_rb(GL_RGB8, 16, 16);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT1_EXT, GL_RENDERBUFFER_EXT, c1);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    // ALPHA/LUMINANCE/INTENSITY renderbuffers are accepted, and UNSUPPORTED.
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_LUMINANCE8, 16, 16);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_UNSUPPORTED_EXT);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 16, 16);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    // Draw buffer naming an empty attachment point (GL 3.0 keeps these two
    // rules; only ARB_ES2_compatibility drops them).
    glDrawBuffer(GL_COLOR_ATTACHMENT2_EXT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT);
    glDrawBuffer(GL_COLOR_ATTACHMENT1_EXT);
    glReadBuffer(GL_COLOR_ATTACHMENT3_EXT);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER_EXT);
    glReadBuffer(GL_COLOR_ATTACHMENT0_EXT);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    // A luminance texture is colour-renderable (ARB_framebuffer_object), but
    // not drawable by softgl: UNSUPPORTED.
    GLuint tl;
    glGenTextures(1, &tl);
    glBindTexture(GL_TEXTURE_2D, tl);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tl, 0);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_UNSUPPORTED_EXT);
    (void)f;
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FboTest, DepthOnlyNeedsDrawAndReadBufferNone)
{
    make_fbo();
    GLuint d = make_rb(GL_DEPTH_COMPONENT24, 8, 8);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, d);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT);
    glDrawBuffer(GL_NONE);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER_EXT);
    glReadBuffer(GL_NONE); // accepted with a framebuffer object bound
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    // Depth clears and reads work; there is no colour buffer to write.
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    GLuint z = 0;
    glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR((double)z / 4294967295.0, 0.25, 1e-6);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &z);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // read buffer NONE
}

TEST_F(FboTest, ErrorsChangeNothing)
{
    GLuint t = make_tex(GL_RGBA, 8, 8);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // framebuffer 0 bound
    GLuint f = make_fbo();
    glBindFramebufferEXT(GL_TEXTURE_2D, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), (GLint)f);
    glFramebufferTexture2DEXT(GL_TEXTURE_2D, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_BACK, GL_TEXTURE_2D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT8_EXT, GL_TEXTURE_2D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // beyond MAX_COLOR_ATTACHMENTS
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, 4242, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // no such texture
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_3D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // 3D target with the 2D command
    glFramebufferTexture1DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_1D, t, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // a 2D texture
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, -1);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 13);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    GLint type = -1;
    glGetFramebufferAttachmentParameterivEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &type);
    EXPECT_EQ(type, GL_NONE); // none of the failed calls attached anything
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, 99);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);

    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 4, 4);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // renderbuffer 0 bound
    GLuint rb = make_rb(GL_RGBA8, 4, 4);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_COMPRESSED_RGB, 4, 4);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, SGL_MAX_RENDERBUFFER_SIZE + 1, 4);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 4, -1);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glRenderbufferStorageEXT(GL_TEXTURE_2D, GL_RGBA8, 4, 4);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    GLint v = -1;
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_WIDTH_EXT, &v);
    EXPECT_EQ(v, 4); // the failed calls kept the 4x4 RGBA8 storage
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glBindRenderbufferEXT(GL_FRAMEBUFFER_EXT, rb);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glGenFramebuffersEXT(-1, nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glDeleteRenderbuffersEXT(-1, nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glCheckFramebufferStatusEXT(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    // Framebuffer 0 has FRONT_LEFT, BACK_LEFT, DEPTH, STENCIL (GL 3.0 6.1.13), no attachment points.
    glGetFramebufferAttachmentParameterivEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &type);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glGenerateMipmapEXT(GL_PROXY_TEXTURE_2D);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    // Not allowed between glBegin and glEnd (spec 2.6.3).
    glBegin(GL_POINTS);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), 0);
}

TEST_F(FboTest, AttachmentQueries)
{
    make_fbo();
    GLuint t = make_tex(GL_RGBA, 16, 16);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 2);
    // Level 2 of a texture without level 1 is no mipmap chain: a level
    // above the base level needs one (Mesa's rule, GL 4.5 9.4.1).
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT); // now it is the base level
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexImage2D(GL_TEXTURE_2D, 4, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    GLuint rb = make_rb(GL_DEPTH24_STENCIL8_EXT, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb);
    GLint v = -1;
    auto q = [&](GLenum att, GLenum pname) {
        v = -1;
        glGetFramebufferAttachmentParameterivEXT(GL_FRAMEBUFFER_EXT, att, pname, &v);
        return v;
    };
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT), GL_TEXTURE);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT), (GLint)t);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT), 2);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_EXT), 0);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT), 0);
    EXPECT_EQ(q(GL_STENCIL_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT), GL_RENDERBUFFER_EXT);
    EXPECT_EQ(q(GL_DEPTH_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT), (GLint)rb);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    q(GL_DEPTH_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM); // not a texture
    q(GL_COLOR_ATTACHMENT1_EXT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // nothing attached (GL 3.0 6.1.13)
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT1_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT), 0);
    // The image's component sizes and types (ARB_framebuffer_object).
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE), 8);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 0);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE), GL_UNSIGNED_NORMALIZED);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_EXT, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING), GL_LINEAR);
    EXPECT_EQ(q(GL_DEPTH_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 24);
    EXPECT_EQ(q(GL_STENCIL_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE), 8);
    EXPECT_EQ(q(GL_STENCIL_ATTACHMENT_EXT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE), GL_INDEX);
    EXPECT_EQ(q(GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), (GLint)rb);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    q(GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(q(GL_COLOR_ATTACHMENT1_EXT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT), GL_NONE);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_STENCIL_BITS), 8);
    EXPECT_EQ(geti(GL_DEPTH_BITS), 24);
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_DEPTH_SIZE_EXT, &v);
    EXPECT_EQ(v, 24);
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_STENCIL_SIZE_EXT, &v);
    EXPECT_EQ(v, 8);
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_RED_SIZE_EXT, &v);
    EXPECT_EQ(v, 0);
    glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_INTERNAL_FORMAT_EXT, &v);
    EXPECT_EQ(v, GL_DEPTH24_STENCIL8_EXT);
}

TEST_F(FboTest, DeleteWhileBound)
{
    GLuint f = make_fbo();
    GLuint rb = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    // Deleting the renderbuffer detaches it from the bound framebuffer
    // and unbinds it (fbo 4.4.2.1).
    glDeleteRenderbuffersEXT(1, &rb);
    EXPECT_FALSE(glIsRenderbufferEXT(rb));
    EXPECT_EQ(geti(GL_RENDERBUFFER_BINDING_EXT), 0);
    GLint type = -1;
    glGetFramebufferAttachmentParameterivEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &type);
    EXPECT_EQ(type, GL_NONE);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT);
    // A renderbuffer attached to an unbound framebuffer stays attached.
    GLuint rb2 = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb2);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glDeleteRenderbuffersEXT(1, &rb2);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT); // the orphaned storage is still there to draw into
    uint8_t px[4] = {};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[1], 255);
    // Deleting the bound framebuffer binds 0 (fbo 4.4.1).
    glDeleteFramebuffersEXT(1, &f);
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), 0);
    EXPECT_FALSE(glIsFramebufferEXT(f));
    EXPECT_EQ(ctx->draw_fb, &win);
    EXPECT_EQ(ctx->read_fb, &win);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_BACK);
    // A texture deleted while attached to an unbound framebuffer stays
    // alive for the attachment (fbo 4.4.2.3 detaches it only from the bound one).
    GLuint g = make_fbo();
    GLuint t = make_tex(GL_RGBA, 4, 4);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glDeleteTextures(1, &t);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, g);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FboTest, IncompleteFramebufferOperations)
{
    make_fbo();
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    uint8_t px[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    glBlitFramebufferEXT(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    // Every rendering and reading command (fbo 4.4.4.4).
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    EXPECT_FALSE(ctx->assembly.inside); // the glBegin was ignored
    GLfloat v[6] = {-1, -1, 1, -1, 0, 1};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    GLubyte idx[3] = {0, 1, 2};
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    glBitmap(0, 0, 0, 0, 1, 0, nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    glAccum(GL_LOAD, 1.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 0); // nothing was specified
}

TEST_F(FboTest, RenderToTextureFollowsReallocation)
{
    make_fbo();
    GLuint t = make_tex(GL_RGBA8, 8, 8);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<uint8_t> img(16 * 16 * 4, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    EXPECT_EQ(img[0], 255);
    EXPECT_EQ(img[1], 0);
    EXPECT_EQ(img[8 * 8 * 4 - 1], 255);
    // A new, larger image for the attached level: the view follows it.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    ASSERT_NE(ctx->draw_fb, nullptr);
    EXPECT_EQ(ctx->draw_fb->width, 16);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    EXPECT_EQ(img[(16 * 16 - 1) * 4 + 2], 255);
    EXPECT_EQ(img[(16 * 16 - 1) * 4 + 0], 0);
    // The window's buffers were never touched.
    for (uint8_t b : back) ASSERT_EQ(b, 0);
}

TEST_F(FboTest, RgbTextureAlphaStaysOne)
{
    make_fbo();
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_ALPHA_BITS), 0);
    glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    uint8_t px[4] = {};
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[0], 51);
    EXPECT_EQ(px[2], 153);
    EXPECT_EQ(px[3], 255);
}

TEST_F(FboTest, DepthStencilRenderbufferDraws)
{
    make_fbo();
    GLuint c = make_rb(GL_RGBA8, 16, 16);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, c);
    GLuint ds = make_rb(GL_DEPTH24_STENCIL8_EXT, 16, 16);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glViewport(0, 0, 16, 16);
    glClearColor(0, 0, 0, 0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Mark the left half in the stencil buffer, then fill where it is set.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(-1, -1, 0, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor4f(1, 1, 0, 1);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_STENCIL_TEST);
    uint8_t px[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[(8 * 16 + 2) * 4 + 0], 255);  // left half: filled
    EXPECT_EQ(px[(8 * 16 + 13) * 4 + 0], 0);   // right half: not
    uint8_t s[2] = {9, 9};
    glReadPixels(2, 8, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[0]);
    glReadPixels(13, 8, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[1]);
    EXPECT_EQ(s[0], 1);
    EXPECT_EQ(s[1], 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FboTest, BlitScalesFlipsAndScissors)
{
    GLuint a = make_fbo();
    GLuint ca = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, ca);
    // Source: column x has red = 60 * x.
    uint8_t src[4 * 4 * 4];
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            uint8_t *p = &src[(y * 4 + x) * 4];
            p[0] = (uint8_t)(60 * x);
            p[1] = (uint8_t)(60 * y);
            p[2] = 0;
            p[3] = 255;
        }
    glViewport(0, 0, 4, 4);
    glRasterPos2f(-1, -1);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, src);
    GLuint b = make_fbo();
    GLuint cb = make_rb(GL_RGBA8, 8, 8);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, cb);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, a);
    glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, b);
    EXPECT_EQ(geti(GL_READ_FRAMEBUFFER_BINDING_EXT), (GLint)a);
    EXPECT_EQ(geti(GL_DRAW_FRAMEBUFFER_BINDING_EXT), (GLint)b);
    // 2x magnification, mirrored in x.
    glBlitFramebufferEXT(0, 0, 4, 4, 8, 0, 0, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, b);
    uint8_t px[8 * 8 * 4];
    glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            EXPECT_EQ(px[(y * 8 + x) * 4 + 0], 60 * (3 - x / 2)) << x << "," << y;
            EXPECT_EQ(px[(y * 8 + x) * 4 + 1], 60 * (y / 2)) << x << "," << y;
        }
    // The scissor box limits the destination.
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, a);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 8);
    glBlitFramebufferEXT(0, 0, 4, 4, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, b);
    glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[(3 * 8 + 1) * 4 + 2], 0);   // inside: blitted
    EXPECT_EQ(px[(3 * 8 + 5) * 4 + 2], 255); // outside: the clear colour
    // Errors.
    glBlitFramebufferEXT(0, 0, 1, 1, 0, 0, 1, 1, GL_ACCUM_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glBlitFramebufferEXT(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glBlitFramebufferEXT(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_REPEAT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
}

TEST_F(FboTest, GenerateMipmapAfterRendering)
{
    make_fbo();
    GLuint t = make_tex(GL_RGBA8, 8, 8);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint w = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 1);
    uint8_t px[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[1], 255);
    EXPECT_EQ(px[0], 0);
}

TEST_F(FboTest, DepthTextureAttachment)
{
    GLuint f = make_fbo();
    GLuint c = make_rb(GL_RGBA8, 8, 8);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, c);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    std::vector<float> init(8 * 8, 0.5f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, init.data());
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_TEXTURE_2D, t, 0);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_DEPTH_BITS), 24);
    // The texture's depths are what the depth test sees.
    GLuint z = 0;
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR(z / 4294967295.0, 0.5, 1e-6);
    glViewport(0, 0, 8, 8);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor4f(1, 0, 0, 1);
    glBegin(GL_QUADS); // left half at z = -0.5 (window 0.25): passes and writes
    glVertex3f(-1, -1, -0.5f);
    glVertex3f(0, -1, -0.5f);
    glVertex3f(0, 1, -0.5f);
    glVertex3f(-1, 1, -0.5f);
    glEnd();
    glColor4f(0, 1, 0, 1);
    glBegin(GL_QUADS); // everything at z = 0.5 (window 0.75): fails everywhere
    glVertex3f(-1, -1, 0.5f);
    glVertex3f(1, -1, 0.5f);
    glVertex3f(1, 1, 0.5f);
    glVertex3f(-1, 1, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    uint8_t px[8 * 8 * 4];
    glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(px[(4 * 8 + 1) * 4 + 0], 255);
    EXPECT_EQ(px[(4 * 8 + 6) * 4 + 1], 0);
    // Unbinding stores the drawn depths into the texture.
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    std::vector<float> back(8 * 8, -1.0f);
    glBindTexture(GL_TEXTURE_2D, t);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back.data());
    EXPECT_NEAR(back[4 * 8 + 1], 0.25f, 1e-5);
    EXPECT_NEAR(back[4 * 8 + 6], 0.5f, 1e-5);
    // A texture changed while unbound is seen at the next binding.
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL_DEPTH_COMPONENT, GL_FLOAT, init.data());
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f);
    glReadPixels(1, 4, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR(z / 4294967295.0, 0.5, 1e-6);
    // Writing the texture while it is attached to the bound framebuffer:
    // what was drawn lands in it first, the framebuffer sees the new texels.
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    const float quarter = 0.25f;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &quarter);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR(z / 4294967295.0, 0.25, 1e-6);
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR(z / 4294967295.0, 0.75, 1e-6);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back.data());
    EXPECT_NEAR(back[5 * 8 + 5], 0.75f, 1e-5);
    // Deleting the framebuffer keeps what it drew in the texture.
    glClearDepth(0.125);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDeleteFramebuffersEXT(1, &f);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back.data());
    EXPECT_NEAR(back[0], 0.125f, 1e-5);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// EXT_packed_depth_stencil textures keep their stencil indices: given by
// glTexImage2D, drawn through DEPTH_STENCIL_ATTACHMENT, read back by
// glGetTexImage as UNSIGNED_INT_24_8.
TEST_F(FboTest, DepthStencilTextureKeepsStencil)
{
    GLuint f = make_fbo();
    GLuint c = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, c);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    std::vector<GLuint> init(4 * 4);
    for (int i = 0; i < 16; i++) init[i] = (0x800000u << 8) | (GLuint)(10 + i); // depth 0.5, stencil 10+i
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 4, 4, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, init.data());
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint v = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &v);
    EXPECT_EQ(v, 8);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    EXPECT_EQ(geti(GL_STENCIL_BITS), 8);
    GLint type = -1;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &type);
    EXPECT_EQ(type, 8);
    // The texture's stencil is what the framebuffer holds.
    GLubyte st = 0;
    glReadPixels(1, 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st);
    EXPECT_EQ(st, 10 + 2 * 4 + 1);
    // Drawn stencil goes back into the texture when it stops being drawn to.
    glClearStencil(0x5a);
    glScissor(0, 0, 2, 4);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    std::vector<GLuint> back(16, 0);
    glBindTexture(GL_TEXTURE_2D, t);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back.data());
    EXPECT_EQ(back[0] & 0xff, 0x5au);
    EXPECT_EQ(back[3] & 0xff, 13u); // outside the scissor: kept
    EXPECT_EQ(back[3] >> 8, 0x800000u);
    // The unsized DEPTH_STENCIL format, attached to both points at once.
    GLuint u;
    glGenTextures(1, &u);
    glBindTexture(GL_TEXTURE_2D, u);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, 20, 20, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    // Deleting an attached texture detaches it from the bound framebuffer.
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, u, 0);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    glDeleteTextures(1, &u);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    // DEPTH_STENCIL data from a depth-only texture is INVALID_OPERATION (GL 3.0 6.1.4).
    GLuint d = make_tex(GL_RGBA, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back.data());
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    (void)f;
    (void)d;
}

// A depth renderbuffer wider than the colour image (GL 3.0 mixed sizes):
// what is drawn lands in its corner, the rest keeps its values.
TEST_F(FboTest, WiderDepthRenderbufferIsDrawnThrough)
{
    GLuint f = make_fbo();
    GLuint c = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    GLuint d = make_rb(GL_DEPTH_COMPONENT24, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    EXPECT_EQ(ctx->draw_fb->width, 4);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    // The same renderbuffer in a framebuffer of its own size.
    GLuint g = make_fbo();
    GLuint c2 = make_rb(GL_RGBA8, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c2);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    GLuint z = 1;
    glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_NEAR(z / 4294967295.0, 0.5, 1e-6);
    glReadPixels(6, 6, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    EXPECT_EQ(z, 0u); // outside the 4 x 4 corner: the storage's initial zeros
    (void)f;
    (void)g;
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// Without a window-system framebuffer, framebuffer 0 is UNDEFINED (GL 3.0 4.4.4.2).
TEST_F(FboTest, NoDefaultFramebufferIsUndefined)
{
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    sgl_context_bind_framebuffer(ctx, nullptr, nullptr);
    EXPECT_EQ(glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER), (GLenum)GL_FRAMEBUFFER_UNDEFINED);
    EXPECT_EQ(glCheckFramebufferStatus(GL_READ_FRAMEBUFFER), (GLenum)GL_FRAMEBUFFER_UNDEFINED);
    GLuint f = make_fbo(); // an object is complete or not on its own
    GLuint c = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    (void)f;
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// Framebuffer 0's buffers answer glGetFramebufferAttachmentParameteriv as
// FRAMEBUFFER_DEFAULT images (GL 3.0 6.1.13).
TEST_F(FboTest, DefaultFramebufferAttachmentQueries)
{
    GLint v = -1;
    auto q = [&](GLenum att, GLenum pname) {
        v = -1;
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, att, pname, &v);
        return v;
    };
    EXPECT_EQ(q(GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_FRAMEBUFFER_DEFAULT);
    EXPECT_EQ(q(GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE), 8);
    EXPECT_EQ(q(GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 24);
    EXPECT_EQ(q(GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE), 8);
    EXPECT_EQ(q(GL_FRONT_RIGHT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_NONE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    q(GL_FRONT_RIGHT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
}

TEST_F(FboTest, DepthStencilPixelsRoundTripAndTransfer)
{
    make_fbo();
    GLuint c = make_rb(GL_RGBA8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, c);
    GLuint ds = make_rb(GL_DEPTH24_STENCIL8_EXT, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glViewport(0, 0, 4, 4);
    static const GLuint img[4] = {0x00000000u, 0x000000ffu, 0xffffff00u, 0x12345678u};
    glRasterPos2f(-1, -1);
    glDrawPixels(2, 2, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, img);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLuint back[4] = {};
    glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, back);
    for (int i = 0; i < 4; i++) EXPECT_EQ(back[i], img[i]) << i;
    // Depth scale/bias and the stencil map apply when reading.
    GLuint map[2] = {9, 9};
    glPixelTransferf(GL_DEPTH_SCALE, 0.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 1.0f);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, map);
    glPixelTransferi(GL_MAP_STENCIL, 1);
    glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, back);
    for (int i = 0; i < 4; i++) EXPECT_EQ(back[i], 0xffffff09u) << i;
    glPixelTransferi(GL_MAP_STENCIL, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    // glCopyPixels(GL_DEPTH_STENCIL) copies both.
    glRasterPos2f(0, 0);
    glCopyPixels(0, 0, 2, 2, GL_DEPTH_STENCIL_EXT);
    glReadPixels(2, 2, 2, 2, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, back);
    for (int i = 0; i < 4; i++) EXPECT_EQ(back[i], img[i]) << i;
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    // Errors (as Mesa): another type with DEPTH_STENCIL, the packed type
    // with another format, no stencil buffer.
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_FLOAT, back);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8_EXT, back);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, 0);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, back);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
}

TEST_F(FboTest, ArbEntryPointsLayerAndMultisample)
{
    // The unsuffixed ARB_framebuffer_object names are the same objects.
    GLuint f;
    glGenFramebuffers(1, &f);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    EXPECT_EQ(geti(GL_FRAMEBUFFER_BINDING_EXT), (GLint)f);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_3D, t);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t, 0, 3);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint v = -1;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, &v);
    EXPECT_EQ(v, 3);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<uint8_t> img(4 * 4 * 4 * 4, 0);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    EXPECT_EQ(img[(3 * 16 + 5) * 4 + 2], 255); // layer 3 cleared
    EXPECT_EQ(img[(2 * 16 + 5) * 4 + 2], 0);   // layer 2 untouched
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t2, 0, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // not a layered texture
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t, 0, -1);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, 4, 4);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    EXPECT_EQ(v, 4);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
    EXPECT_EQ(v, 0);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 5, GL_RGBA8, 8, 8);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE); // above GL_MAX_SAMPLES (4)
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    EXPECT_EQ(v, 4);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, -1, GL_RGBA8, 8, 8);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
    EXPECT_EQ(v, 4);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    EXPECT_EQ(v, 8);
}

// ---- multiple render targets: glDrawBuffers (GL 2.0 spec 4.2.1) ----

TEST_F(FboTest, DrawBuffersStateAndErrors)
{
    EXPECT_EQ(geti(GL_MAX_DRAW_BUFFERS), 8);
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_BACK); // double-buffered window
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_NONE);
    const GLenum win_bufs[2] = {GL_BACK_LEFT, GL_FRONT_LEFT};
    glDrawBuffers(2, win_bufs);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_BACK_LEFT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_BACK_LEFT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_FRONT_LEFT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER2), GL_NONE);
    // glDrawBuffer names one buffer: the others become NONE.
    glDrawBuffer(GL_FRONT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_NONE);
    glDrawBuffers(2, win_bufs); // (glDrawBuffersARB/ATI: the same command, exported by the shared library)
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_FRONT_LEFT);

    const GLenum dup[2] = {GL_BACK_LEFT, GL_BACK_LEFT};
    glDrawBuffers(2, dup);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    const GLenum nones[3] = {GL_NONE, GL_BACK_LEFT, GL_NONE}; // NONE may repeat
    glDrawBuffers(3, nones);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    const GLenum multi[1] = {GL_FRONT_AND_BACK};
    glDrawBuffers(1, multi);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM); // GL 4.0's error, llvmpipe's (gl_draw_buffer.c)
    const GLenum att[1] = {GL_COLOR_ATTACHMENT0};
    glDrawBuffers(1, att);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // not on framebuffer 0
    const GLenum aux[1] = {GL_AUX0};
    glDrawBuffers(1, aux);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // no auxiliary buffers
    const GLenum bogus[1] = {GL_TEXTURE_2D};
    glDrawBuffers(1, bogus);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    GLenum many[9] = {GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE};
    glDrawBuffers(9, many);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glDrawBuffers(-1, many);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    // The failed calls changed nothing.
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_NONE);
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_BACK_LEFT);
    // GL_COLOR_BUFFER_BIT holds the whole list.
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_FRONT);
    glPopAttrib();
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_BACK_LEFT);
}

TEST_F(FboTest, DrawBuffersWindowFrontAndBackGetTheColour)
{
    const GLenum bufs[2] = {GL_FRONT_LEFT, GL_BACK_LEFT};
    glDrawBuffers(2, bufs);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(front[1], 255);
    EXPECT_EQ(back[1], 255);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 32, 0, 24, -1, 1);
    glColor3f(1, 0, 0);
    glRecti(0, 0, 4, 4);
    glFinish();
    EXPECT_EQ(front[0], 255);
    EXPECT_EQ(back[0], 255);
    EXPECT_EQ(front[1], 0);
}

TEST_F(FboTest, DrawBuffersFboEveryListedAttachment)
{
    GLuint t[4];
    for (int i = 0; i < 4; i++) t[i] = make_tex(GL_RGBA8, 8, 8);
    make_fbo();
    for (int i = 0; i < 4; i++)
        glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT + i, GL_TEXTURE_2D, t[i], 0);
    ASSERT_EQ(status(), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_COLOR_ATTACHMENT0);
    const GLenum bufs[3] = {GL_COLOR_ATTACHMENT3, GL_NONE, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(3, bufs);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 8, 0, 8, -1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.2f, 0.4f, 0.6f, 1.0f);
    glRecti(0, 0, 8, 8);
    glRecti(0, 0, 8, 8);
    glFinish();
    for (int i = 0; i < 4; i++) {
        std::vector<uint8_t> img(8 * 8 * 4, 7);
        glBindTexture(GL_TEXTURE_2D, t[i]);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
        bool drawn = i == 1 || i == 3;
        EXPECT_EQ(img[0], drawn ? 102 : 0) << i; // 2 x 51, each blended with itself
        EXPECT_EQ(img[1], drawn ? 204 : 0) << i;
    }
    // Attachment names only, and only those below MAX_COLOR_ATTACHMENTS.
    const GLenum win[1] = {GL_BACK_LEFT};
    glDrawBuffers(1, win);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    const GLenum far[1] = {GL_COLOR_ATTACHMENT8};
    glDrawBuffers(1, far);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    // A listed attachment point with no image: incomplete (GL 3.0 4.4.4.2).
    const GLenum missing[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT5};
    glDrawBuffers(2, missing);
    EXPECT_EQ(status(), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT);
    // Each framebuffer keeps its own list.
    glDrawBuffers(3, bufs);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_BACK);
    EXPECT_EQ(geti(GL_DRAW_BUFFER2), GL_NONE);
}

TEST_F(FboTest, DrawBuffersCompileIntoDisplayLists)
{
    // Not among the commands GL 2.1 spec 5.4 executes immediately.
    const GLenum bufs[2] = {GL_FRONT_LEFT, GL_BACK_LEFT};
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffers(2, bufs);
    glEndList();
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_NONE);
    glCallList(list);
    EXPECT_EQ(geti(GL_DRAW_BUFFER0), GL_FRONT_LEFT);
    EXPECT_EQ(geti(GL_DRAW_BUFFER1), GL_BACK_LEFT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

} // namespace
