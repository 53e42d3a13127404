// Display lists (GL 2.1 spec 5.4) through the gl* entry points of the
// internal library on an OSMesa context: errors, name management, compile
// vs. compile-and-execute, commands executed immediately, copied data,
// nesting, glCallLists name types, sharing between contexts.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

struct Lists : ::testing::Test {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buf = std::vector<unsigned char>(32 * 32 * 4);
    void SetUp() override
    {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        ASSERT_TRUE(ctx);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 32, 32));
    }
    void TearDown() override { OSMesaDestroyContext(ctx); }
    static GLfloat current(GLenum pname, int i)
    {
        GLfloat v[16];
        glGetFloatv(pname, v);
        return v[i];
    }
};

TEST_F(Lists, Errors)
{
    glNewList(0, GL_COMPILE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glNewList(1, GL_RENDER);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    GLint index = 0, mode = 0;
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &mode);
    EXPECT_EQ(index, 1); // the first glNewList still holds
    EXPECT_EQ(mode, GL_COMPILE);
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glGetIntegerv(GL_LIST_INDEX, &index);
    EXPECT_EQ(index, 0);
    EXPECT_EQ(glGenLists(-1), 0u);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDeleteLists(1, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glCallLists(-1, GL_UNSIGNED_BYTE, "a");
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glCallLists(1, GL_DOUBLE, "aaaaaaaa");
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glNewList(3, GL_COMPILE);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_FALSE(glIsList(3));
    GLint nest = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &nest);
    EXPECT_EQ(nest, 64);
}

TEST_F(Lists, GenIsDelete)
{
    EXPECT_EQ(glGenLists(0), 0u);
    GLuint a = glGenLists(3);
    ASSERT_NE(a, 0u);
    for (GLuint i = 0; i < 3; i++) EXPECT_TRUE(glIsList(a + i));
    EXPECT_FALSE(glIsList(0));
    GLuint b = glGenLists(2);
    EXPECT_GE(b, a + 3); // never overlaps
    glDeleteLists(a + 1, 1);
    EXPECT_FALSE(glIsList(a + 1));
    EXPECT_TRUE(glIsList(a));
    EXPECT_EQ(glGenLists(1), a + 1); // the lowest free name again
    glDeleteLists(0, 0x7fffffff);    // huge ranges are fine
    EXPECT_FALSE(glIsList(a));
    EXPECT_FALSE(glIsList(b));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // glNewList defines a name that glGenLists never returned.
    glNewList(1000, GL_COMPILE);
    glEndList();
    EXPECT_TRUE(glIsList(1000));
}

TEST_F(Lists, CompileDoesNotExecute)
{
    glColor3f(0, 0, 1);
    glNewList(5, GL_COMPILE);
    glColor3f(1, 0, 0);
    glTranslatef(2, 0, 0);
    glEndList();
    EXPECT_EQ(current(GL_CURRENT_COLOR, 0), 0.0f);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 0.0f);
    glCallList(5);
    EXPECT_EQ(current(GL_CURRENT_COLOR, 0), 1.0f);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 2.0f);
    glCallList(5);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 4.0f);
    glCallList(12345); // undefined: nothing
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Lists, CompileAndExecute)
{
    glNewList(6, GL_COMPILE_AND_EXECUTE);
    glTranslatef(3, 0, 0);
    glEndList();
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 3.0f);
    glCallList(6);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 6.0f);
}

TEST_F(Lists, ImmediateCommandsAreNotCompiled)
{
    glNewList(7, GL_COMPILE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2); // executed now
    glEnableClientState(GL_VERTEX_ARRAY);
    GLuint inner = glGenLists(1);          // executed now
    EXPECT_TRUE(glIsList(inner));
    glEndList();
    GLint align = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    EXPECT_EQ(align, 2);
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glCallList(7); // holds none of them
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    EXPECT_EQ(align, 4);
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
}

TEST_F(Lists, ProxyTextureImagesAreExecutedImmediately)
{
    glNewList(13, GL_COMPILE);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glEndList();
    GLint w = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 8); // (spec 5.4: proxy targets are not compiled)
    // a real target is compiled, not executed
    glNewList(14, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glEndList();
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 0);
    glCallList(14);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 2);
}

TEST_F(Lists, PointerDataIsCopied)
{
    GLfloat c[4] = {0.25f, 0.5f, 0.75f, 1};
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1};
    GLfloat amb[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glNewList(8, GL_COMPILE);
    glColor4fv(c);
    glMultMatrixf(m);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glEndList();
    c[0] = m[12] = amb[2] = 99;
    glCallList(8);
    EXPECT_EQ(current(GL_CURRENT_COLOR, 0), 0.25f);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 7.0f);
    GLfloat got[4];
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, got);
    EXPECT_FLOAT_EQ(got[2], 0.3f);
    EXPECT_FLOAT_EQ(got[3], 0.4f);
}

TEST_F(Lists, RedefinitionReplacesAtEndList)
{
    glNewList(9, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glEndList();
    glNewList(9, GL_COMPILE);
    glTranslatef(10, 0, 0);
    glCallList(9); // recorded: calls whatever list 9 is when executed
    glEndList();
    glLoadIdentity();
    glNewList(10, GL_COMPILE_AND_EXECUTE);
    glCallList(9); // executes the new list 9: 10 + (nested 9 -> ... up to the nesting limit)
    glEndList();
    // list 9 calls itself: 64 levels of +10
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 640.0f);
}

TEST_F(Lists, CallListsTypesAndBase)
{
    GLuint base = glGenLists(300);
    for (GLuint i = 0; i < 300; i++) {
        glNewList(base + i, GL_COMPILE);
        glTranslatef(float(i), 0, 0);
        glEndList();
    }
    glListBase(base);
    GLint lb = 0;
    glGetIntegerv(GL_LIST_BASE, &lb);
    EXPECT_EQ(GLuint(lb), base);
    struct {
        GLenum type;
        std::vector<unsigned char> bytes;
        int n;
        float sum;
    } cases[] = {
        {GL_UNSIGNED_BYTE, {1, 2, 3}, 3, 6},
        {GL_BYTE, {5}, 1, 5},
        {GL_2_BYTES, {1, 0}, 1, 256},
        {GL_3_BYTES, {0, 1, 2}, 1, 258},
        {GL_4_BYTES, {0, 0, 0, 9}, 1, 9},
    };
    for (auto &c : cases) {
        glLoadIdentity();
        glCallLists(c.n, c.type, c.bytes.data());
        EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), c.sum) << c.type;
    }
    GLushort us[2] = {4, 7};
    GLint in[2] = {1, 2};
    GLfloat fl[2] = {10.0f, 20.0f};
    glLoadIdentity();
    glCallLists(2, GL_UNSIGNED_SHORT, us);
    glCallLists(2, GL_INT, in);
    glCallLists(2, GL_FLOAT, fl);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 44.0f);
    // glListBase itself is compiled
    glListBase(0);
    glNewList(base + 299, GL_COMPILE);
    glListBase(base + 100);
    glEndList();
    glCallList(base + 299);
    glGetIntegerv(GL_LIST_BASE, &lb);
    EXPECT_EQ(GLuint(lb), base + 100);
}

TEST_F(Lists, VertexArraysDereferencedAtCompileTime)
{
    GLfloat v[3] = {1, 2, 3};
    GLfloat c[4] = {0.5f, 0.25f, 1, 1};
    glVertexPointer(3, GL_FLOAT, 0, v);
    glColorPointer(4, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(11, GL_COMPILE);
    glDrawArrays(GL_POINTS, 0, 1);
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    c[0] = 0;
    glColor3f(0, 0, 0);
    glCallList(11); // the recorded glColor of the element sets the current colour
    EXPECT_EQ(current(GL_CURRENT_COLOR, 0), 0.5f);
    // errors of compiled draw commands in GL_COMPILE mode
    glNewList(12, GL_COMPILE);
    glDrawArrays(GL_POLYGON + 1, 0, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawArrays(GL_POINTS, 0, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glEndList();
}

TEST_F(Lists, SharedBetweenContexts)
{
    glNewList(20, GL_COMPILE);
    glTranslatef(5, 0, 0);
    glEndList();
    OSMesaContext shared = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, ctx);
    OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(shared && alone);
    std::vector<unsigned char> b2(32 * 32 * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(alone, b2.data(), GL_UNSIGNED_BYTE, 32, 32));
    EXPECT_FALSE(glIsList(20));
    ASSERT_TRUE(OSMesaMakeCurrent(shared, b2.data(), GL_UNSIGNED_BYTE, 32, 32));
    EXPECT_TRUE(glIsList(20));
    glCallList(20);
    EXPECT_EQ(current(GL_MODELVIEW_MATRIX, 12), 5.0f);
    glNewList(21, GL_COMPILE); // defined in the second context ...
    glEndList();
    OSMesaDestroyContext(alone);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 32, 32));
    OSMesaDestroyContext(shared); // ... outlives it
    EXPECT_TRUE(glIsList(21));
}

TEST_F(Lists, BitmapInListIgnoresLaterUnpackState)
{
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    GLubyte bits[2] = {0x80, 0x00}; // one pixel, MSB first, two rows with alignment 1
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(30, GL_COMPILE);
    glBitmap(1, 2, 0, 0, 3, 0, bits);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 4);
    glCallList(30);
    EXPECT_EQ(buf[(4 * 32 + 4) * 4], 255);     // the set bit
    EXPECT_EQ(buf[(5 * 32 + 4) * 4], 0);       // the clear one
    EXPECT_EQ(current(GL_CURRENT_RASTER_POSITION, 0), 7.0f); // advanced by xmove
}

} // namespace

// Spec 2.8: glDrawArrays/glDrawElements between glBegin and glEnd are
// errors, also when they were compiled into a list that is called there:
// the recorded primitive is skipped, its vertices do not join the open one
// (piglit gl-1.0-dlist-beginend). A glBegin the list holds itself only
// raises its error.
TEST_F(Lists, CompiledDrawInsideBeginEndIsAnErrorAndDrawsNothing)
{
    static const GLfloat quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(30, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glColor3f(1, 0, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glNewList(31, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4); // no vertex array enabled: draws nothing, still an error here
    glEndList();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glCallList(30);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glFinish();
    const unsigned char *mid = &buf[(16 * 32 + 16) * 4];
    EXPECT_EQ(mid[0], 0);
    EXPECT_EQ(mid[1], 255) << "the list's own quad is drawn, the compiled draw's red one is not";
    glBegin(GL_POINTS);
    glCallList(31);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCallList(31); // outside glBegin/glEnd: nothing, no error
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glBegin(GL_POINTS);
    glIndexMask(0);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}
