// Clipping in homogeneous clip space (GL 2.1 spec 2.12).
#include <gtest/gtest.h>

#include <cmath>

#include "offscreen.h"

extern "C" {
#include "geom/clip.h"
}

namespace {

sgl_vertex vert(float x, float y, float z, float w, float red)
{
    sgl_vertex v{};
    v.clip[0] = x;
    v.clip[1] = y;
    v.clip[2] = z;
    v.clip[3] = w;
    v.color[0][0] = red;
    v.edge = true;
    return v;
}

TEST(Clip, TriangleCrossingNearPlaneBecomesQuadWithInterpolatedAttributes)
{
    sgl_context *ctx = sgl_context_create();
    // z = -w is the near plane (plane 4). Vertex a is in front of it.
    sgl_vertex a = vert(0, 0, -2, 1, 0.0f), b = vert(0.5f, 0, 0, 1, 1.0f), c = vert(0, 0.5f, 0, 1, 1.0f);
    const sgl_vertex *in[3] = {&a, &b, &c};
    sgl_vertex out[SGL_CLIP_MAX_VERTS];
    int n = sgl_clip_polygon(ctx, 1u << 4, in, 3, out);
    ASSERT_EQ(n, 4);
    for (int i = 0; i < n; i++) EXPECT_GE(out[i].clip[2] + out[i].clip[3], -1e-6f);
    // New vertices on a-b and c-a at z = -1, i.e. t = 0.5: red = 0.5, x = 0.25.
    int on_plane = 0;
    for (int i = 0; i < n; i++)
        if (std::fabs(out[i].clip[2] + 1.0f) < 1e-6f) {
            on_plane++;
            EXPECT_NEAR(out[i].color[0][0], 0.5f, 1e-6f);
        }
    EXPECT_EQ(on_plane, 2);
    sgl_context_destroy(ctx);
}

TEST(Clip, NewEdgeAlongThePlaneIsABoundaryEdge)
{
    sgl_context *ctx = sgl_context_create();
    sgl_vertex a = vert(0, 0, -2, 1, 0), b = vert(0.5f, 0, 0, 1, 1), c = vert(0, 0.5f, 0, 1, 1);
    a.edge = b.edge = c.edge = false;
    const sgl_vertex *in[3] = {&a, &b, &c};
    sgl_vertex out[SGL_CLIP_MAX_VERTS];
    int n = sgl_clip_polygon(ctx, 1u << 4, in, 3, out);
    ASSERT_EQ(n, 4);
    int flagged = 0;
    for (int i = 0; i < n; i++) flagged += out[i].edge;
    EXPECT_EQ(flagged, 1);  // only the edge created on the clip plane
    sgl_context_destroy(ctx);
}

TEST(Clip, InsideUnchangedOutsideGone)
{
    sgl_context *ctx = sgl_context_create();
    sgl_vertex a = vert(0, 0, 0, 1, 0), b = vert(0.5f, 0, 0, 1, 0), c = vert(0, 0.5f, 0, 1, 0);
    const sgl_vertex *in[3] = {&a, &b, &c};
    sgl_vertex out[SGL_CLIP_MAX_VERTS];
    EXPECT_EQ(sgl_clip_polygon(ctx, 0x3f, in, 3, out), 3);
    sgl_vertex d = vert(0, 0, 5, 1, 0), e = vert(0.5f, 0, 5, 1, 0), f = vert(0, 0.5f, 5, 1, 0);
    const sgl_vertex *far_[3] = {&d, &e, &f};
    EXPECT_EQ(sgl_clip_polygon(ctx, 0x3f, far_, 3, out), 0);
    sgl_context_destroy(ctx);
}

TEST(Clip, LineClippedToTheFrustum)
{
    sgl_context *ctx = sgl_context_create();
    sgl_vertex a = vert(-3, 0, 0, 1, 0), b = vert(3, 0, 0, 1, 1);
    ASSERT_TRUE(sgl_clip_line(ctx, 0x3f, &a, &b));
    EXPECT_NEAR(a.clip[0], -1.0f, 1e-6f);
    EXPECT_NEAR(b.clip[0], 1.0f, 1e-6f);
    EXPECT_NEAR(a.color[0][0], 1.0f / 3.0f, 1e-6f);
    sgl_vertex c = vert(2, 2, 0, 1, 0), d = vert(3, 3, 0, 1, 0);
    EXPECT_FALSE(sgl_clip_line(ctx, 0x3f, &c, &d));
    sgl_context_destroy(ctx);
}

TEST(Clip, GeometryBehindTheEyeIsNotDrawn)
{
    Offscreen o(64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);  // entirely behind the eye (z > 0)
    glVertex3f(-1, -1, 5); glVertex3f(1, -1, 5); glVertex3f(0, 1, 5);
    glEnd();
    glFinish();
    EXPECT_EQ(o.count_nonzero(), 0);
    glBegin(GL_TRIANGLES);  // crossing the eye plane: the part in front is drawn
    glVertex3f(-1, -1, -3); glVertex3f(1, -1, -3); glVertex3f(0, 1, 5);
    glEnd();
    glFinish();
    EXPECT_GT(o.count_nonzero(), 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

}  // namespace
