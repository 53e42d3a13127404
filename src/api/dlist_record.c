/*
 * dlist_record.c -- part of softgl.
 *
 * GENERATED FILE, do not edit: produced from the Khronos registry
 * by tools/gen_dlist.py. Change the script and run it again:
 *   tools/gen_dlist.py --gl-xml gl.xml
 *
 * The names, values and prototypes below are facts of the specification,
 * taken from the Khronos OpenGL API Registry (the XML files gl.xml and
 * glx.xml, https://github.com/KhronosGroup/OpenGL-Registry).
 *
 * gl.xml sha256 5f6729a142ec29f58967381b9efd4bd41ba90749a0f8bffb52bf457d54263461
 *
 * Recording and replay of display-list commands (GL 2.1 spec 5.4);
 * written by tools/gen_dlist.py (see there).
 */

#include <string.h>

/* Replay calls implementations through weak references: an opcode
 * exists in a list only if the wrapper of an implemented command
 * recorded it, and unimplemented commands have no wrapper. */
#define SGL_IMPL_ATTR SGL_HIDDEN __attribute__((weak))
#include "api/dlist_wrap.h"
#include "api/dlist.h"

enum {
    SGL_OP_NONE = 0,
    SGL_OP_Accum,
    SGL_OP_ActiveStencilFaceEXT,
    SGL_OP_ActiveTexture,
    SGL_OP_AlphaFunc,
    SGL_OP_Begin,
    SGL_OP_BindTexture,
    SGL_OP_Bitmap,
    SGL_OP_BlendColor,
    SGL_OP_BlendEquation,
    SGL_OP_BlendEquationSeparate,
    SGL_OP_BlendFunc,
    SGL_OP_BlendFuncSeparate,
    SGL_OP_BlitFramebuffer,
    SGL_OP_BlitFramebufferEXT,
    SGL_OP_CallList,
    SGL_OP_CallLists,
    SGL_OP_Clear,
    SGL_OP_ClearAccum,
    SGL_OP_ClearColor,
    SGL_OP_ClearDepth,
    SGL_OP_ClearIndex,
    SGL_OP_ClearStencil,
    SGL_OP_ClipPlane,
    SGL_OP_Color3b,
    SGL_OP_Color3bv,
    SGL_OP_Color3d,
    SGL_OP_Color3dv,
    SGL_OP_Color3f,
    SGL_OP_Color3fv,
    SGL_OP_Color3i,
    SGL_OP_Color3iv,
    SGL_OP_Color3s,
    SGL_OP_Color3sv,
    SGL_OP_Color3ub,
    SGL_OP_Color3ubv,
    SGL_OP_Color3ui,
    SGL_OP_Color3uiv,
    SGL_OP_Color3us,
    SGL_OP_Color3usv,
    SGL_OP_Color4b,
    SGL_OP_Color4bv,
    SGL_OP_Color4d,
    SGL_OP_Color4dv,
    SGL_OP_Color4f,
    SGL_OP_Color4fv,
    SGL_OP_Color4i,
    SGL_OP_Color4iv,
    SGL_OP_Color4s,
    SGL_OP_Color4sv,
    SGL_OP_Color4ub,
    SGL_OP_Color4ubv,
    SGL_OP_Color4ui,
    SGL_OP_Color4uiv,
    SGL_OP_Color4us,
    SGL_OP_Color4usv,
    SGL_OP_ColorMask,
    SGL_OP_ColorMaterial,
    SGL_OP_ColorSubTable,
    SGL_OP_ColorTable,
    SGL_OP_ColorTableParameterfv,
    SGL_OP_ColorTableParameteriv,
    SGL_OP_CompressedTexImage1D,
    SGL_OP_CompressedTexImage2D,
    SGL_OP_CompressedTexImage3D,
    SGL_OP_CompressedTexSubImage1D,
    SGL_OP_CompressedTexSubImage2D,
    SGL_OP_CompressedTexSubImage3D,
    SGL_OP_ConvolutionFilter1D,
    SGL_OP_ConvolutionFilter2D,
    SGL_OP_ConvolutionParameterf,
    SGL_OP_ConvolutionParameterfv,
    SGL_OP_ConvolutionParameteri,
    SGL_OP_ConvolutionParameteriv,
    SGL_OP_CopyColorSubTable,
    SGL_OP_CopyColorTable,
    SGL_OP_CopyConvolutionFilter1D,
    SGL_OP_CopyConvolutionFilter2D,
    SGL_OP_CopyPixels,
    SGL_OP_CopyTexImage1D,
    SGL_OP_CopyTexImage2D,
    SGL_OP_CopyTexSubImage1D,
    SGL_OP_CopyTexSubImage2D,
    SGL_OP_CopyTexSubImage3D,
    SGL_OP_CullFace,
    SGL_OP_DepthFunc,
    SGL_OP_DepthMask,
    SGL_OP_DepthRange,
    SGL_OP_Disable,
    SGL_OP_DrawBuffer,
    SGL_OP_DrawBuffers,
    SGL_OP_DrawPixels,
    SGL_OP_EdgeFlag,
    SGL_OP_EdgeFlagv,
    SGL_OP_Enable,
    SGL_OP_End,
    SGL_OP_EvalCoord1d,
    SGL_OP_EvalCoord1dv,
    SGL_OP_EvalCoord1f,
    SGL_OP_EvalCoord1fv,
    SGL_OP_EvalCoord2d,
    SGL_OP_EvalCoord2dv,
    SGL_OP_EvalCoord2f,
    SGL_OP_EvalCoord2fv,
    SGL_OP_EvalMesh1,
    SGL_OP_EvalMesh2,
    SGL_OP_EvalPoint1,
    SGL_OP_EvalPoint2,
    SGL_OP_FogCoordd,
    SGL_OP_FogCoorddv,
    SGL_OP_FogCoordf,
    SGL_OP_FogCoordfv,
    SGL_OP_Fogf,
    SGL_OP_Fogfv,
    SGL_OP_Fogi,
    SGL_OP_Fogiv,
    SGL_OP_FrontFace,
    SGL_OP_Frustum,
    SGL_OP_Hint,
    SGL_OP_Histogram,
    SGL_OP_IndexMask,
    SGL_OP_Indexd,
    SGL_OP_Indexdv,
    SGL_OP_Indexf,
    SGL_OP_Indexfv,
    SGL_OP_Indexi,
    SGL_OP_Indexiv,
    SGL_OP_Indexs,
    SGL_OP_Indexsv,
    SGL_OP_Indexub,
    SGL_OP_Indexubv,
    SGL_OP_InitNames,
    SGL_OP_LightModelf,
    SGL_OP_LightModelfv,
    SGL_OP_LightModeli,
    SGL_OP_LightModeliv,
    SGL_OP_Lightf,
    SGL_OP_Lightfv,
    SGL_OP_Lighti,
    SGL_OP_Lightiv,
    SGL_OP_LineStipple,
    SGL_OP_LineWidth,
    SGL_OP_ListBase,
    SGL_OP_LoadIdentity,
    SGL_OP_LoadMatrixd,
    SGL_OP_LoadMatrixf,
    SGL_OP_LoadName,
    SGL_OP_LoadTransposeMatrixd,
    SGL_OP_LoadTransposeMatrixf,
    SGL_OP_LogicOp,
    SGL_OP_Map1d,
    SGL_OP_Map1f,
    SGL_OP_Map2d,
    SGL_OP_Map2f,
    SGL_OP_MapGrid1d,
    SGL_OP_MapGrid1f,
    SGL_OP_MapGrid2d,
    SGL_OP_MapGrid2f,
    SGL_OP_Materialf,
    SGL_OP_Materialfv,
    SGL_OP_Materiali,
    SGL_OP_Materialiv,
    SGL_OP_MatrixMode,
    SGL_OP_Minmax,
    SGL_OP_MultMatrixd,
    SGL_OP_MultMatrixf,
    SGL_OP_MultTransposeMatrixd,
    SGL_OP_MultTransposeMatrixf,
    SGL_OP_MultiTexCoord1d,
    SGL_OP_MultiTexCoord1dv,
    SGL_OP_MultiTexCoord1f,
    SGL_OP_MultiTexCoord1fv,
    SGL_OP_MultiTexCoord1i,
    SGL_OP_MultiTexCoord1iv,
    SGL_OP_MultiTexCoord1s,
    SGL_OP_MultiTexCoord1sv,
    SGL_OP_MultiTexCoord2d,
    SGL_OP_MultiTexCoord2dv,
    SGL_OP_MultiTexCoord2f,
    SGL_OP_MultiTexCoord2fv,
    SGL_OP_MultiTexCoord2i,
    SGL_OP_MultiTexCoord2iv,
    SGL_OP_MultiTexCoord2s,
    SGL_OP_MultiTexCoord2sv,
    SGL_OP_MultiTexCoord3d,
    SGL_OP_MultiTexCoord3dv,
    SGL_OP_MultiTexCoord3f,
    SGL_OP_MultiTexCoord3fv,
    SGL_OP_MultiTexCoord3i,
    SGL_OP_MultiTexCoord3iv,
    SGL_OP_MultiTexCoord3s,
    SGL_OP_MultiTexCoord3sv,
    SGL_OP_MultiTexCoord4d,
    SGL_OP_MultiTexCoord4dv,
    SGL_OP_MultiTexCoord4f,
    SGL_OP_MultiTexCoord4fv,
    SGL_OP_MultiTexCoord4i,
    SGL_OP_MultiTexCoord4iv,
    SGL_OP_MultiTexCoord4s,
    SGL_OP_MultiTexCoord4sv,
    SGL_OP_Normal3b,
    SGL_OP_Normal3bv,
    SGL_OP_Normal3d,
    SGL_OP_Normal3dv,
    SGL_OP_Normal3f,
    SGL_OP_Normal3fv,
    SGL_OP_Normal3i,
    SGL_OP_Normal3iv,
    SGL_OP_Normal3s,
    SGL_OP_Normal3sv,
    SGL_OP_Ortho,
    SGL_OP_PassThrough,
    SGL_OP_PixelMapfv,
    SGL_OP_PixelMapuiv,
    SGL_OP_PixelMapusv,
    SGL_OP_PixelTransferf,
    SGL_OP_PixelTransferi,
    SGL_OP_PixelZoom,
    SGL_OP_PointParameterf,
    SGL_OP_PointParameterfv,
    SGL_OP_PointParameteri,
    SGL_OP_PointParameteriv,
    SGL_OP_PointSize,
    SGL_OP_PolygonMode,
    SGL_OP_PolygonOffset,
    SGL_OP_PolygonStipple,
    SGL_OP_PopAttrib,
    SGL_OP_PopMatrix,
    SGL_OP_PopName,
    SGL_OP_PrioritizeTextures,
    SGL_OP_PushAttrib,
    SGL_OP_PushMatrix,
    SGL_OP_PushName,
    SGL_OP_RasterPos2d,
    SGL_OP_RasterPos2dv,
    SGL_OP_RasterPos2f,
    SGL_OP_RasterPos2fv,
    SGL_OP_RasterPos2i,
    SGL_OP_RasterPos2iv,
    SGL_OP_RasterPos2s,
    SGL_OP_RasterPos2sv,
    SGL_OP_RasterPos3d,
    SGL_OP_RasterPos3dv,
    SGL_OP_RasterPos3f,
    SGL_OP_RasterPos3fv,
    SGL_OP_RasterPos3i,
    SGL_OP_RasterPos3iv,
    SGL_OP_RasterPos3s,
    SGL_OP_RasterPos3sv,
    SGL_OP_RasterPos4d,
    SGL_OP_RasterPos4dv,
    SGL_OP_RasterPos4f,
    SGL_OP_RasterPos4fv,
    SGL_OP_RasterPos4i,
    SGL_OP_RasterPos4iv,
    SGL_OP_RasterPos4s,
    SGL_OP_RasterPos4sv,
    SGL_OP_ReadBuffer,
    SGL_OP_Rectd,
    SGL_OP_Rectdv,
    SGL_OP_Rectf,
    SGL_OP_Rectfv,
    SGL_OP_Recti,
    SGL_OP_Rectiv,
    SGL_OP_Rects,
    SGL_OP_Rectsv,
    SGL_OP_ResetHistogram,
    SGL_OP_ResetMinmax,
    SGL_OP_Rotated,
    SGL_OP_Rotatef,
    SGL_OP_SampleCoverage,
    SGL_OP_Scaled,
    SGL_OP_Scalef,
    SGL_OP_Scissor,
    SGL_OP_SecondaryColor3b,
    SGL_OP_SecondaryColor3bv,
    SGL_OP_SecondaryColor3d,
    SGL_OP_SecondaryColor3dv,
    SGL_OP_SecondaryColor3f,
    SGL_OP_SecondaryColor3fv,
    SGL_OP_SecondaryColor3i,
    SGL_OP_SecondaryColor3iv,
    SGL_OP_SecondaryColor3s,
    SGL_OP_SecondaryColor3sv,
    SGL_OP_SecondaryColor3ub,
    SGL_OP_SecondaryColor3ubv,
    SGL_OP_SecondaryColor3ui,
    SGL_OP_SecondaryColor3uiv,
    SGL_OP_SecondaryColor3us,
    SGL_OP_SecondaryColor3usv,
    SGL_OP_SeparableFilter2D,
    SGL_OP_ShadeModel,
    SGL_OP_StencilFunc,
    SGL_OP_StencilFuncSeparate,
    SGL_OP_StencilFuncSeparateATI,
    SGL_OP_StencilMask,
    SGL_OP_StencilMaskSeparate,
    SGL_OP_StencilOp,
    SGL_OP_StencilOpSeparate,
    SGL_OP_TexCoord1d,
    SGL_OP_TexCoord1dv,
    SGL_OP_TexCoord1f,
    SGL_OP_TexCoord1fv,
    SGL_OP_TexCoord1i,
    SGL_OP_TexCoord1iv,
    SGL_OP_TexCoord1s,
    SGL_OP_TexCoord1sv,
    SGL_OP_TexCoord2d,
    SGL_OP_TexCoord2dv,
    SGL_OP_TexCoord2f,
    SGL_OP_TexCoord2fv,
    SGL_OP_TexCoord2i,
    SGL_OP_TexCoord2iv,
    SGL_OP_TexCoord2s,
    SGL_OP_TexCoord2sv,
    SGL_OP_TexCoord3d,
    SGL_OP_TexCoord3dv,
    SGL_OP_TexCoord3f,
    SGL_OP_TexCoord3fv,
    SGL_OP_TexCoord3i,
    SGL_OP_TexCoord3iv,
    SGL_OP_TexCoord3s,
    SGL_OP_TexCoord3sv,
    SGL_OP_TexCoord4d,
    SGL_OP_TexCoord4dv,
    SGL_OP_TexCoord4f,
    SGL_OP_TexCoord4fv,
    SGL_OP_TexCoord4i,
    SGL_OP_TexCoord4iv,
    SGL_OP_TexCoord4s,
    SGL_OP_TexCoord4sv,
    SGL_OP_TexEnvf,
    SGL_OP_TexEnvfv,
    SGL_OP_TexEnvi,
    SGL_OP_TexEnviv,
    SGL_OP_TexGend,
    SGL_OP_TexGendv,
    SGL_OP_TexGenf,
    SGL_OP_TexGenfv,
    SGL_OP_TexGeni,
    SGL_OP_TexGeniv,
    SGL_OP_TexImage1D,
    SGL_OP_TexImage2D,
    SGL_OP_TexImage3D,
    SGL_OP_TexParameterf,
    SGL_OP_TexParameterfv,
    SGL_OP_TexParameteri,
    SGL_OP_TexParameteriv,
    SGL_OP_TexSubImage1D,
    SGL_OP_TexSubImage2D,
    SGL_OP_TexSubImage3D,
    SGL_OP_Translated,
    SGL_OP_Translatef,
    SGL_OP_Uniform1f,
    SGL_OP_Uniform1fv,
    SGL_OP_Uniform1i,
    SGL_OP_Uniform1iv,
    SGL_OP_Uniform2f,
    SGL_OP_Uniform2fv,
    SGL_OP_Uniform2i,
    SGL_OP_Uniform2iv,
    SGL_OP_Uniform3f,
    SGL_OP_Uniform3fv,
    SGL_OP_Uniform3i,
    SGL_OP_Uniform3iv,
    SGL_OP_Uniform4f,
    SGL_OP_Uniform4fv,
    SGL_OP_Uniform4i,
    SGL_OP_Uniform4iv,
    SGL_OP_UniformMatrix2fv,
    SGL_OP_UniformMatrix2x3fv,
    SGL_OP_UniformMatrix2x4fv,
    SGL_OP_UniformMatrix3fv,
    SGL_OP_UniformMatrix3x2fv,
    SGL_OP_UniformMatrix3x4fv,
    SGL_OP_UniformMatrix4fv,
    SGL_OP_UniformMatrix4x2fv,
    SGL_OP_UniformMatrix4x3fv,
    SGL_OP_UseProgram,
    SGL_OP_Vertex2d,
    SGL_OP_Vertex2dv,
    SGL_OP_Vertex2f,
    SGL_OP_Vertex2fv,
    SGL_OP_Vertex2i,
    SGL_OP_Vertex2iv,
    SGL_OP_Vertex2s,
    SGL_OP_Vertex2sv,
    SGL_OP_Vertex3d,
    SGL_OP_Vertex3dv,
    SGL_OP_Vertex3f,
    SGL_OP_Vertex3fv,
    SGL_OP_Vertex3i,
    SGL_OP_Vertex3iv,
    SGL_OP_Vertex3s,
    SGL_OP_Vertex3sv,
    SGL_OP_Vertex4d,
    SGL_OP_Vertex4dv,
    SGL_OP_Vertex4f,
    SGL_OP_Vertex4fv,
    SGL_OP_Vertex4i,
    SGL_OP_Vertex4iv,
    SGL_OP_Vertex4s,
    SGL_OP_Vertex4sv,
    SGL_OP_VertexAttrib1d,
    SGL_OP_VertexAttrib1dv,
    SGL_OP_VertexAttrib1f,
    SGL_OP_VertexAttrib1fv,
    SGL_OP_VertexAttrib1s,
    SGL_OP_VertexAttrib1sv,
    SGL_OP_VertexAttrib2d,
    SGL_OP_VertexAttrib2dv,
    SGL_OP_VertexAttrib2f,
    SGL_OP_VertexAttrib2fv,
    SGL_OP_VertexAttrib2s,
    SGL_OP_VertexAttrib2sv,
    SGL_OP_VertexAttrib3d,
    SGL_OP_VertexAttrib3dv,
    SGL_OP_VertexAttrib3f,
    SGL_OP_VertexAttrib3fv,
    SGL_OP_VertexAttrib3s,
    SGL_OP_VertexAttrib3sv,
    SGL_OP_VertexAttrib4Nbv,
    SGL_OP_VertexAttrib4Niv,
    SGL_OP_VertexAttrib4Nsv,
    SGL_OP_VertexAttrib4Nub,
    SGL_OP_VertexAttrib4Nubv,
    SGL_OP_VertexAttrib4Nuiv,
    SGL_OP_VertexAttrib4Nusv,
    SGL_OP_VertexAttrib4bv,
    SGL_OP_VertexAttrib4d,
    SGL_OP_VertexAttrib4dv,
    SGL_OP_VertexAttrib4f,
    SGL_OP_VertexAttrib4fv,
    SGL_OP_VertexAttrib4iv,
    SGL_OP_VertexAttrib4s,
    SGL_OP_VertexAttrib4sv,
    SGL_OP_VertexAttrib4ubv,
    SGL_OP_VertexAttrib4uiv,
    SGL_OP_VertexAttrib4usv,
    SGL_OP_Viewport,
    SGL_OP_WindowPos2d,
    SGL_OP_WindowPos2dv,
    SGL_OP_WindowPos2f,
    SGL_OP_WindowPos2fv,
    SGL_OP_WindowPos2i,
    SGL_OP_WindowPos2iv,
    SGL_OP_WindowPos2s,
    SGL_OP_WindowPos2sv,
    SGL_OP_WindowPos3d,
    SGL_OP_WindowPos3dv,
    SGL_OP_WindowPos3f,
    SGL_OP_WindowPos3fv,
    SGL_OP_WindowPos3i,
    SGL_OP_WindowPos3iv,
    SGL_OP_WindowPos3s,
    SGL_OP_WindowPos3sv,
    SGL_OP_COUNT_
};

void sgl_rec_glAccum(struct sgl_context *ctx, GLenum op, GLfloat value)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Accum, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = op;
    sgl_w_[2].f = value;
}
void sgl_rec_glActiveStencilFaceEXT(struct sgl_context *ctx, GLenum face)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ActiveStencilFaceEXT, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
}
void sgl_rec_glActiveTexture(struct sgl_context *ctx, GLenum texture)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ActiveTexture, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = texture;
}
void sgl_rec_glAlphaFunc(struct sgl_context *ctx, GLenum func, GLfloat ref)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_AlphaFunc, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = func;
    sgl_w_[2].f = ref;
}
void sgl_rec_glBegin(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Begin, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glBindTexture(struct sgl_context *ctx, GLenum target, GLuint texture)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BindTexture, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = texture;
}
void sgl_rec_glBitmap(struct sgl_context *ctx, GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bitmap)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, bitmap, width, height, 1, GL_COLOR_INDEX, GL_BITMAP, &sgl_s_)) return; bitmap = sgl_s_; }
    size_t sgl_b6_ = bitmap ? sgl_dlist_image_bytes(width, height, 1, GL_COLOR_INDEX, GL_BITMAP) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Bitmap, 8 + SGL_DLIST_WORDS(sgl_b6_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 8;
    sgl_w_[1].i = width;
    sgl_w_[2].i = height;
    sgl_w_[3].f = xorig;
    sgl_w_[4].f = yorig;
    sgl_w_[5].f = xmove;
    sgl_w_[6].f = ymove;
    sgl_w_[7].u = bitmap ? sgl_at_ : 0;
    if (bitmap) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], bitmap, width, height, 1, GL_COLOR_INDEX, GL_BITMAP); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
}
void sgl_rec_glBlendColor(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlendColor, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
    sgl_w_[4].f = alpha;
}
void sgl_rec_glBlendEquation(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlendEquation, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glBlendEquationSeparate(struct sgl_context *ctx, GLenum modeRGB, GLenum modeAlpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlendEquationSeparate, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = modeRGB;
    sgl_w_[2].u = modeAlpha;
}
void sgl_rec_glBlendFunc(struct sgl_context *ctx, GLenum sfactor, GLenum dfactor)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlendFunc, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = sfactor;
    sgl_w_[2].u = dfactor;
}
void sgl_rec_glBlendFuncSeparate(struct sgl_context *ctx, GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlendFuncSeparate, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = sfactorRGB;
    sgl_w_[2].u = dfactorRGB;
    sgl_w_[3].u = sfactorAlpha;
    sgl_w_[4].u = dfactorAlpha;
}
void sgl_rec_glBlitFramebuffer(struct sgl_context *ctx, GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlitFramebuffer, 11);
    if (!sgl_w_) return;
    sgl_w_[1].i = srcX0;
    sgl_w_[2].i = srcY0;
    sgl_w_[3].i = srcX1;
    sgl_w_[4].i = srcY1;
    sgl_w_[5].i = dstX0;
    sgl_w_[6].i = dstY0;
    sgl_w_[7].i = dstX1;
    sgl_w_[8].i = dstY1;
    sgl_w_[9].u = mask;
    sgl_w_[10].u = filter;
}
void sgl_rec_glBlitFramebufferEXT(struct sgl_context *ctx, GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_BlitFramebufferEXT, 11);
    if (!sgl_w_) return;
    sgl_w_[1].i = srcX0;
    sgl_w_[2].i = srcY0;
    sgl_w_[3].i = srcX1;
    sgl_w_[4].i = srcY1;
    sgl_w_[5].i = dstX0;
    sgl_w_[6].i = dstY0;
    sgl_w_[7].i = dstX1;
    sgl_w_[8].i = dstY1;
    sgl_w_[9].u = mask;
    sgl_w_[10].u = filter;
}
void sgl_rec_glCallList(struct sgl_context *ctx, GLuint list)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CallList, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = list;
}
void sgl_rec_glCallLists(struct sgl_context *ctx, GLsizei n, GLenum type, const void *lists)
{
    size_t sgl_b2_ = lists ? sgl_dlist_bytes((long long)sgl_dlist_list_names_bytes(n, type), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CallLists, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = n;
    sgl_w_[2].u = type;
    sgl_w_[3].u = lists ? sgl_at_ : 0;
    if (lists) { memcpy(&sgl_w_[sgl_at_], lists, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glClear(struct sgl_context *ctx, GLbitfield mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Clear, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mask;
}
void sgl_rec_glClearAccum(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClearAccum, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
    sgl_w_[4].f = alpha;
}
void sgl_rec_glClearColor(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClearColor, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
    sgl_w_[4].f = alpha;
}
void sgl_rec_glClearDepth(struct sgl_context *ctx, GLdouble depth)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClearDepth, 2);
    if (!sgl_w_) return;
    sgl_w_[1].d = depth;
}
void sgl_rec_glClearIndex(struct sgl_context *ctx, GLfloat c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClearIndex, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = c;
}
void sgl_rec_glClearStencil(struct sgl_context *ctx, GLint s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClearStencil, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
}
void sgl_rec_glClipPlane(struct sgl_context *ctx, GLenum plane, const GLdouble *equation)
{
    size_t sgl_b1_ = equation ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ClipPlane, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = plane;
    sgl_w_[2].u = equation ? sgl_at_ : 0;
    if (equation) { memcpy(&sgl_w_[sgl_at_], equation, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glColor3b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3b, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glColor3bv(struct sgl_context *ctx, const GLbyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3bv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = red;
    sgl_w_[2].d = green;
    sgl_w_[3].d = blue;
}
void sgl_rec_glColor3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
}
void sgl_rec_glColor3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3i(struct sgl_context *ctx, GLint red, GLint green, GLint blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glColor3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glColor3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3ub, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glColor3ubv(struct sgl_context *ctx, const GLubyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3ubv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3ui, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glColor3uiv(struct sgl_context *ctx, const GLuint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3uiv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor3us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3us, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glColor3usv(struct sgl_context *ctx, const GLushort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color3usv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4b, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
    sgl_w_[4].i = alpha;
}
void sgl_rec_glColor4bv(struct sgl_context *ctx, const GLbyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4bv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = red;
    sgl_w_[2].d = green;
    sgl_w_[3].d = blue;
    sgl_w_[4].d = alpha;
}
void sgl_rec_glColor4dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
    sgl_w_[4].f = alpha;
}
void sgl_rec_glColor4fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4i(struct sgl_context *ctx, GLint red, GLint green, GLint blue, GLint alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
    sgl_w_[4].i = alpha;
}
void sgl_rec_glColor4iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue, GLshort alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
    sgl_w_[4].i = alpha;
}
void sgl_rec_glColor4sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4ub, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
    sgl_w_[4].u = alpha;
}
void sgl_rec_glColor4ubv(struct sgl_context *ctx, const GLubyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4ubv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue, GLuint alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4ui, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
    sgl_w_[4].u = alpha;
}
void sgl_rec_glColor4uiv(struct sgl_context *ctx, const GLuint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4uiv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColor4us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue, GLushort alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4us, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
    sgl_w_[4].u = alpha;
}
void sgl_rec_glColor4usv(struct sgl_context *ctx, const GLushort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Color4usv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glColorMask(struct sgl_context *ctx, GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorMask, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
    sgl_w_[4].u = alpha;
}
void sgl_rec_glColorMaterial(struct sgl_context *ctx, GLenum face, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorMaterial, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = mode;
}
void sgl_rec_glColorSubTable(struct sgl_context *ctx, GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, data, count, 1, 1, format, type, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b5_ = data ? sgl_dlist_image_bytes(count, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorSubTable, 7 + SGL_DLIST_WORDS(sgl_b5_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 7;
    sgl_w_[1].u = target;
    sgl_w_[2].i = start;
    sgl_w_[3].i = count;
    sgl_w_[4].u = format;
    sgl_w_[5].u = type;
    sgl_w_[6].u = data ? sgl_at_ : 0;
    if (data) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], data, count, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b5_); }
}
void sgl_rec_glColorTable(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *table)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, table, width, 1, 1, format, type, &sgl_s_)) return; table = sgl_s_; }
    size_t sgl_b5_ = table ? sgl_dlist_image_bytes(width, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorTable, 7 + SGL_DLIST_WORDS(sgl_b5_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 7;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = width;
    sgl_w_[4].u = format;
    sgl_w_[5].u = type;
    sgl_w_[6].u = table ? sgl_at_ : 0;
    if (table) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], table, width, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b5_); }
}
void sgl_rec_glColorTableParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorTableParameterfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glColorTableParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ColorTableParameteriv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glCompressedTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b6_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexImage1D, 8 + SGL_DLIST_WORDS(sgl_b6_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 8;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = border;
    sgl_w_[6].i = imageSize;
    sgl_w_[7].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b6_); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
}
void sgl_rec_glCompressedTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b7_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexImage2D, 9 + SGL_DLIST_WORDS(sgl_b7_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 9;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = height;
    sgl_w_[6].i = border;
    sgl_w_[7].i = imageSize;
    sgl_w_[8].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b7_); sgl_at_ += SGL_DLIST_WORDS(sgl_b7_); }
}
void sgl_rec_glCompressedTexImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b8_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexImage3D, 10 + SGL_DLIST_WORDS(sgl_b8_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 10;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = height;
    sgl_w_[6].i = depth;
    sgl_w_[7].i = border;
    sgl_w_[8].i = imageSize;
    sgl_w_[9].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b8_); sgl_at_ += SGL_DLIST_WORDS(sgl_b8_); }
}
void sgl_rec_glCompressedTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b6_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexSubImage1D, 8 + SGL_DLIST_WORDS(sgl_b6_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 8;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = width;
    sgl_w_[5].u = format;
    sgl_w_[6].i = imageSize;
    sgl_w_[7].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b6_); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
}
void sgl_rec_glCompressedTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b8_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexSubImage2D, 10 + SGL_DLIST_WORDS(sgl_b8_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 10;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = width;
    sgl_w_[6].i = height;
    sgl_w_[7].u = format;
    sgl_w_[8].i = imageSize;
    sgl_w_[9].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b8_); sgl_at_ += SGL_DLIST_WORDS(sgl_b8_); }
}
void sgl_rec_glCompressedTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, data, sgl_dlist_bytes((long long)(imageSize), 1), 1, &sgl_s_)) return; data = sgl_s_; }
    size_t sgl_b10_ = data ? sgl_dlist_bytes((long long)(imageSize), 1) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CompressedTexSubImage3D, 12 + SGL_DLIST_WORDS(sgl_b10_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 12;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = zoffset;
    sgl_w_[6].i = width;
    sgl_w_[7].i = height;
    sgl_w_[8].i = depth;
    sgl_w_[9].u = format;
    sgl_w_[10].i = imageSize;
    sgl_w_[11].u = data ? sgl_at_ : 0;
    if (data) { memcpy(&sgl_w_[sgl_at_], data, sgl_b10_); sgl_at_ += SGL_DLIST_WORDS(sgl_b10_); }
}
void sgl_rec_glConvolutionFilter1D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *image)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, image, width, 1, 1, format, type, &sgl_s_)) return; image = sgl_s_; }
    size_t sgl_b5_ = image ? sgl_dlist_image_bytes(width, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionFilter1D, 7 + SGL_DLIST_WORDS(sgl_b5_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 7;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = width;
    sgl_w_[4].u = format;
    sgl_w_[5].u = type;
    sgl_w_[6].u = image ? sgl_at_ : 0;
    if (image) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], image, width, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b5_); }
}
void sgl_rec_glConvolutionFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *image)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, image, width, height, 1, format, type, &sgl_s_)) return; image = sgl_s_; }
    size_t sgl_b6_ = image ? sgl_dlist_image_bytes(width, height, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionFilter2D, 8 + SGL_DLIST_WORDS(sgl_b6_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 8;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = width;
    sgl_w_[4].i = height;
    sgl_w_[5].u = format;
    sgl_w_[6].u = type;
    sgl_w_[7].u = image ? sgl_at_ : 0;
    if (image) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], image, width, height, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
}
void sgl_rec_glConvolutionParameterf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat params)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionParameterf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = params;
}
void sgl_rec_glConvolutionParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionParameterfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glConvolutionParameteri(struct sgl_context *ctx, GLenum target, GLenum pname, GLint params)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionParameteri, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = params;
}
void sgl_rec_glConvolutionParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ConvolutionParameteriv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glCopyColorSubTable(struct sgl_context *ctx, GLenum target, GLsizei start, GLint x, GLint y, GLsizei width)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyColorSubTable, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = start;
    sgl_w_[3].i = x;
    sgl_w_[4].i = y;
    sgl_w_[5].i = width;
}
void sgl_rec_glCopyColorTable(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyColorTable, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = x;
    sgl_w_[4].i = y;
    sgl_w_[5].i = width;
}
void sgl_rec_glCopyConvolutionFilter1D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyConvolutionFilter1D, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = x;
    sgl_w_[4].i = y;
    sgl_w_[5].i = width;
}
void sgl_rec_glCopyConvolutionFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyConvolutionFilter2D, 7);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = x;
    sgl_w_[4].i = y;
    sgl_w_[5].i = width;
    sgl_w_[6].i = height;
}
void sgl_rec_glCopyPixels(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyPixels, 6);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = width;
    sgl_w_[4].i = height;
    sgl_w_[5].u = type;
}
void sgl_rec_glCopyTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyTexImage1D, 8);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].i = x;
    sgl_w_[5].i = y;
    sgl_w_[6].i = width;
    sgl_w_[7].i = border;
}
void sgl_rec_glCopyTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyTexImage2D, 9);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].i = x;
    sgl_w_[5].i = y;
    sgl_w_[6].i = width;
    sgl_w_[7].i = height;
    sgl_w_[8].i = border;
}
void sgl_rec_glCopyTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyTexSubImage1D, 7);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = x;
    sgl_w_[5].i = y;
    sgl_w_[6].i = width;
}
void sgl_rec_glCopyTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyTexSubImage2D, 9);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = x;
    sgl_w_[6].i = y;
    sgl_w_[7].i = width;
    sgl_w_[8].i = height;
}
void sgl_rec_glCopyTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CopyTexSubImage3D, 10);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = zoffset;
    sgl_w_[6].i = x;
    sgl_w_[7].i = y;
    sgl_w_[8].i = width;
    sgl_w_[9].i = height;
}
void sgl_rec_glCullFace(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_CullFace, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glDepthFunc(struct sgl_context *ctx, GLenum func)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DepthFunc, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = func;
}
void sgl_rec_glDepthMask(struct sgl_context *ctx, GLboolean flag)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DepthMask, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = flag;
}
void sgl_rec_glDepthRange(struct sgl_context *ctx, GLdouble n, GLdouble f)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DepthRange, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = n;
    sgl_w_[2].d = f;
}
void sgl_rec_glDisable(struct sgl_context *ctx, GLenum cap)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Disable, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = cap;
}
void sgl_rec_glDrawBuffer(struct sgl_context *ctx, GLenum buf)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DrawBuffer, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = buf;
}
void sgl_rec_glDrawBuffers(struct sgl_context *ctx, GLsizei n, const GLenum *bufs)
{
    size_t sgl_b1_ = bufs ? sgl_dlist_bytes((long long)(n), sizeof(GLenum)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DrawBuffers, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].i = n;
    sgl_w_[2].u = bufs ? sgl_at_ : 0;
    if (bufs) { memcpy(&sgl_w_[sgl_at_], bufs, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glDrawPixels(struct sgl_context *ctx, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, height, 1, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b4_ = pixels ? sgl_dlist_image_bytes(width, height, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_DrawPixels, 6 + SGL_DLIST_WORDS(sgl_b4_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 6;
    sgl_w_[1].i = width;
    sgl_w_[2].i = height;
    sgl_w_[3].u = format;
    sgl_w_[4].u = type;
    sgl_w_[5].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, height, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b4_); }
}
void sgl_rec_glEdgeFlag(struct sgl_context *ctx, GLboolean flag)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EdgeFlag, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = flag;
}
void sgl_rec_glEdgeFlagv(struct sgl_context *ctx, const GLboolean *flag)
{
    size_t sgl_b0_ = flag ? sgl_dlist_bytes((long long)(1), sizeof(GLboolean)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EdgeFlagv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = flag ? sgl_at_ : 0;
    if (flag) { memcpy(&sgl_w_[sgl_at_], flag, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glEnable(struct sgl_context *ctx, GLenum cap)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Enable, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = cap;
}
void sgl_rec_glEnd(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_End, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glEvalCoord1d(struct sgl_context *ctx, GLdouble u)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord1d, 2);
    if (!sgl_w_) return;
    sgl_w_[1].d = u;
}
void sgl_rec_glEvalCoord1dv(struct sgl_context *ctx, const GLdouble *u)
{
    size_t sgl_b0_ = u ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord1dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = u ? sgl_at_ : 0;
    if (u) { memcpy(&sgl_w_[sgl_at_], u, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glEvalCoord1f(struct sgl_context *ctx, GLfloat u)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord1f, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = u;
}
void sgl_rec_glEvalCoord1fv(struct sgl_context *ctx, const GLfloat *u)
{
    size_t sgl_b0_ = u ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord1fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = u ? sgl_at_ : 0;
    if (u) { memcpy(&sgl_w_[sgl_at_], u, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glEvalCoord2d(struct sgl_context *ctx, GLdouble u, GLdouble v)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord2d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = u;
    sgl_w_[2].d = v;
}
void sgl_rec_glEvalCoord2dv(struct sgl_context *ctx, const GLdouble *u)
{
    size_t sgl_b0_ = u ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord2dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = u ? sgl_at_ : 0;
    if (u) { memcpy(&sgl_w_[sgl_at_], u, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glEvalCoord2f(struct sgl_context *ctx, GLfloat u, GLfloat v)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord2f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = u;
    sgl_w_[2].f = v;
}
void sgl_rec_glEvalCoord2fv(struct sgl_context *ctx, const GLfloat *u)
{
    size_t sgl_b0_ = u ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalCoord2fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = u ? sgl_at_ : 0;
    if (u) { memcpy(&sgl_w_[sgl_at_], u, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glEvalMesh1(struct sgl_context *ctx, GLenum mode, GLint i1, GLint i2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalMesh1, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
    sgl_w_[2].i = i1;
    sgl_w_[3].i = i2;
}
void sgl_rec_glEvalMesh2(struct sgl_context *ctx, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalMesh2, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
    sgl_w_[2].i = i1;
    sgl_w_[3].i = i2;
    sgl_w_[4].i = j1;
    sgl_w_[5].i = j2;
}
void sgl_rec_glEvalPoint1(struct sgl_context *ctx, GLint i)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalPoint1, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = i;
}
void sgl_rec_glEvalPoint2(struct sgl_context *ctx, GLint i, GLint j)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_EvalPoint2, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = i;
    sgl_w_[2].i = j;
}
void sgl_rec_glFogCoordd(struct sgl_context *ctx, GLdouble coord)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_FogCoordd, 2);
    if (!sgl_w_) return;
    sgl_w_[1].d = coord;
}
void sgl_rec_glFogCoorddv(struct sgl_context *ctx, const GLdouble *coord)
{
    size_t sgl_b0_ = coord ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_FogCoorddv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = coord ? sgl_at_ : 0;
    if (coord) { memcpy(&sgl_w_[sgl_at_], coord, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glFogCoordf(struct sgl_context *ctx, GLfloat coord)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_FogCoordf, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = coord;
}
void sgl_rec_glFogCoordfv(struct sgl_context *ctx, const GLfloat *coord)
{
    size_t sgl_b0_ = coord ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_FogCoordfv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = coord ? sgl_at_ : 0;
    if (coord) { memcpy(&sgl_w_[sgl_at_], coord, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glFogf(struct sgl_context *ctx, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Fogf, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].f = param;
}
void sgl_rec_glFogfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Fogfv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glFogi(struct sgl_context *ctx, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Fogi, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].i = param;
}
void sgl_rec_glFogiv(struct sgl_context *ctx, GLenum pname, const GLint *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Fogiv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glFrontFace(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_FrontFace, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glFrustum(struct sgl_context *ctx, GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Frustum, 7);
    if (!sgl_w_) return;
    sgl_w_[1].d = left;
    sgl_w_[2].d = right;
    sgl_w_[3].d = bottom;
    sgl_w_[4].d = top;
    sgl_w_[5].d = zNear;
    sgl_w_[6].d = zFar;
}
void sgl_rec_glHint(struct sgl_context *ctx, GLenum target, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Hint, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = mode;
}
void sgl_rec_glHistogram(struct sgl_context *ctx, GLenum target, GLsizei width, GLenum internalformat, GLboolean sink)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Histogram, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = width;
    sgl_w_[3].u = internalformat;
    sgl_w_[4].u = sink;
}
void sgl_rec_glIndexMask(struct sgl_context *ctx, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_IndexMask, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mask;
}
void sgl_rec_glIndexd(struct sgl_context *ctx, GLdouble c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexd, 2);
    if (!sgl_w_) return;
    sgl_w_[1].d = c;
}
void sgl_rec_glIndexdv(struct sgl_context *ctx, const GLdouble *c)
{
    size_t sgl_b0_ = c ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexdv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = c ? sgl_at_ : 0;
    if (c) { memcpy(&sgl_w_[sgl_at_], c, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glIndexf(struct sgl_context *ctx, GLfloat c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexf, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = c;
}
void sgl_rec_glIndexfv(struct sgl_context *ctx, const GLfloat *c)
{
    size_t sgl_b0_ = c ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexfv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = c ? sgl_at_ : 0;
    if (c) { memcpy(&sgl_w_[sgl_at_], c, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glIndexi(struct sgl_context *ctx, GLint c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexi, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = c;
}
void sgl_rec_glIndexiv(struct sgl_context *ctx, const GLint *c)
{
    size_t sgl_b0_ = c ? sgl_dlist_bytes((long long)(1), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexiv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = c ? sgl_at_ : 0;
    if (c) { memcpy(&sgl_w_[sgl_at_], c, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glIndexs(struct sgl_context *ctx, GLshort c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexs, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = c;
}
void sgl_rec_glIndexsv(struct sgl_context *ctx, const GLshort *c)
{
    size_t sgl_b0_ = c ? sgl_dlist_bytes((long long)(1), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexsv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = c ? sgl_at_ : 0;
    if (c) { memcpy(&sgl_w_[sgl_at_], c, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glIndexub(struct sgl_context *ctx, GLubyte c)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexub, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = c;
}
void sgl_rec_glIndexubv(struct sgl_context *ctx, const GLubyte *c)
{
    size_t sgl_b0_ = c ? sgl_dlist_bytes((long long)(1), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Indexubv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = c ? sgl_at_ : 0;
    if (c) { memcpy(&sgl_w_[sgl_at_], c, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glInitNames(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_InitNames, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glLightModelf(struct sgl_context *ctx, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LightModelf, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].f = param;
}
void sgl_rec_glLightModelfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LightModelfv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glLightModeli(struct sgl_context *ctx, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LightModeli, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].i = param;
}
void sgl_rec_glLightModeliv(struct sgl_context *ctx, GLenum pname, const GLint *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LightModeliv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glLightf(struct sgl_context *ctx, GLenum light, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Lightf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = light;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = param;
}
void sgl_rec_glLightfv(struct sgl_context *ctx, GLenum light, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Lightfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = light;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glLighti(struct sgl_context *ctx, GLenum light, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Lighti, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = light;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = param;
}
void sgl_rec_glLightiv(struct sgl_context *ctx, GLenum light, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Lightiv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = light;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glLineStipple(struct sgl_context *ctx, GLint factor, GLushort pattern)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LineStipple, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = factor;
    sgl_w_[2].u = pattern;
}
void sgl_rec_glLineWidth(struct sgl_context *ctx, GLfloat width)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LineWidth, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = width;
}
void sgl_rec_glListBase(struct sgl_context *ctx, GLuint base)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ListBase, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = base;
}
void sgl_rec_glLoadIdentity(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadIdentity, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glLoadMatrixd(struct sgl_context *ctx, const GLdouble *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadMatrixd, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glLoadMatrixf(struct sgl_context *ctx, const GLfloat *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadMatrixf, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glLoadName(struct sgl_context *ctx, GLuint name)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadName, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = name;
}
void sgl_rec_glLoadTransposeMatrixd(struct sgl_context *ctx, const GLdouble *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadTransposeMatrixd, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glLoadTransposeMatrixf(struct sgl_context *ctx, const GLfloat *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LoadTransposeMatrixf, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glLogicOp(struct sgl_context *ctx, GLenum opcode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_LogicOp, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = opcode;
}
void sgl_rec_glMap1d(struct sgl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points)
{
    size_t sgl_b5_ = points ? sgl_dlist_bytes((long long)sgl_dlist_map1_count(target, stride, order), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Map1d, 7 + SGL_DLIST_WORDS(sgl_b5_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 7;
    sgl_w_[1].u = target;
    sgl_w_[2].d = u1;
    sgl_w_[3].d = u2;
    sgl_w_[4].i = stride;
    sgl_w_[5].i = order;
    sgl_w_[6].u = points ? sgl_at_ : 0;
    if (points) { memcpy(&sgl_w_[sgl_at_], points, sgl_b5_); sgl_at_ += SGL_DLIST_WORDS(sgl_b5_); }
}
void sgl_rec_glMap1f(struct sgl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{
    size_t sgl_b5_ = points ? sgl_dlist_bytes((long long)sgl_dlist_map1_count(target, stride, order), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Map1f, 7 + SGL_DLIST_WORDS(sgl_b5_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 7;
    sgl_w_[1].u = target;
    sgl_w_[2].f = u1;
    sgl_w_[3].f = u2;
    sgl_w_[4].i = stride;
    sgl_w_[5].i = order;
    sgl_w_[6].u = points ? sgl_at_ : 0;
    if (points) { memcpy(&sgl_w_[sgl_at_], points, sgl_b5_); sgl_at_ += SGL_DLIST_WORDS(sgl_b5_); }
}
void sgl_rec_glMap2d(struct sgl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{
    size_t sgl_b9_ = points ? sgl_dlist_bytes((long long)sgl_dlist_map2_count(target, ustride, uorder, vstride, vorder), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Map2d, 11 + SGL_DLIST_WORDS(sgl_b9_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 11;
    sgl_w_[1].u = target;
    sgl_w_[2].d = u1;
    sgl_w_[3].d = u2;
    sgl_w_[4].i = ustride;
    sgl_w_[5].i = uorder;
    sgl_w_[6].d = v1;
    sgl_w_[7].d = v2;
    sgl_w_[8].i = vstride;
    sgl_w_[9].i = vorder;
    sgl_w_[10].u = points ? sgl_at_ : 0;
    if (points) { memcpy(&sgl_w_[sgl_at_], points, sgl_b9_); sgl_at_ += SGL_DLIST_WORDS(sgl_b9_); }
}
void sgl_rec_glMap2f(struct sgl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{
    size_t sgl_b9_ = points ? sgl_dlist_bytes((long long)sgl_dlist_map2_count(target, ustride, uorder, vstride, vorder), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Map2f, 11 + SGL_DLIST_WORDS(sgl_b9_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 11;
    sgl_w_[1].u = target;
    sgl_w_[2].f = u1;
    sgl_w_[3].f = u2;
    sgl_w_[4].i = ustride;
    sgl_w_[5].i = uorder;
    sgl_w_[6].f = v1;
    sgl_w_[7].f = v2;
    sgl_w_[8].i = vstride;
    sgl_w_[9].i = vorder;
    sgl_w_[10].u = points ? sgl_at_ : 0;
    if (points) { memcpy(&sgl_w_[sgl_at_], points, sgl_b9_); sgl_at_ += SGL_DLIST_WORDS(sgl_b9_); }
}
void sgl_rec_glMapGrid1d(struct sgl_context *ctx, GLint un, GLdouble u1, GLdouble u2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MapGrid1d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = un;
    sgl_w_[2].d = u1;
    sgl_w_[3].d = u2;
}
void sgl_rec_glMapGrid1f(struct sgl_context *ctx, GLint un, GLfloat u1, GLfloat u2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MapGrid1f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = un;
    sgl_w_[2].f = u1;
    sgl_w_[3].f = u2;
}
void sgl_rec_glMapGrid2d(struct sgl_context *ctx, GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MapGrid2d, 7);
    if (!sgl_w_) return;
    sgl_w_[1].i = un;
    sgl_w_[2].d = u1;
    sgl_w_[3].d = u2;
    sgl_w_[4].i = vn;
    sgl_w_[5].d = v1;
    sgl_w_[6].d = v2;
}
void sgl_rec_glMapGrid2f(struct sgl_context *ctx, GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MapGrid2f, 7);
    if (!sgl_w_) return;
    sgl_w_[1].i = un;
    sgl_w_[2].f = u1;
    sgl_w_[3].f = u2;
    sgl_w_[4].i = vn;
    sgl_w_[5].f = v1;
    sgl_w_[6].f = v2;
}
void sgl_rec_glMaterialf(struct sgl_context *ctx, GLenum face, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Materialf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = param;
}
void sgl_rec_glMaterialfv(struct sgl_context *ctx, GLenum face, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Materialfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = face;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glMateriali(struct sgl_context *ctx, GLenum face, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Materiali, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = param;
}
void sgl_rec_glMaterialiv(struct sgl_context *ctx, GLenum face, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Materialiv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = face;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glMatrixMode(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MatrixMode, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glMinmax(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLboolean sink)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Minmax, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].u = sink;
}
void sgl_rec_glMultMatrixd(struct sgl_context *ctx, const GLdouble *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultMatrixd, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glMultMatrixf(struct sgl_context *ctx, const GLfloat *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultMatrixf, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glMultTransposeMatrixd(struct sgl_context *ctx, const GLdouble *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultTransposeMatrixd, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glMultTransposeMatrixf(struct sgl_context *ctx, const GLfloat *m)
{
    size_t sgl_b0_ = m ? sgl_dlist_bytes((long long)(16), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultTransposeMatrixf, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = m ? sgl_at_ : 0;
    if (m) { memcpy(&sgl_w_[sgl_at_], m, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glMultiTexCoord1d(struct sgl_context *ctx, GLenum target, GLdouble s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].d = s;
}
void sgl_rec_glMultiTexCoord1dv(struct sgl_context *ctx, GLenum target, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord1f(struct sgl_context *ctx, GLenum target, GLfloat s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].f = s;
}
void sgl_rec_glMultiTexCoord1fv(struct sgl_context *ctx, GLenum target, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord1i(struct sgl_context *ctx, GLenum target, GLint s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
}
void sgl_rec_glMultiTexCoord1iv(struct sgl_context *ctx, GLenum target, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1iv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord1s(struct sgl_context *ctx, GLenum target, GLshort s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
}
void sgl_rec_glMultiTexCoord1sv(struct sgl_context *ctx, GLenum target, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord1sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord2d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].d = s;
    sgl_w_[3].d = t;
}
void sgl_rec_glMultiTexCoord2dv(struct sgl_context *ctx, GLenum target, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord2f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].f = s;
    sgl_w_[3].f = t;
}
void sgl_rec_glMultiTexCoord2fv(struct sgl_context *ctx, GLenum target, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord2i(struct sgl_context *ctx, GLenum target, GLint s, GLint t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
}
void sgl_rec_glMultiTexCoord2iv(struct sgl_context *ctx, GLenum target, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2iv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord2s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
}
void sgl_rec_glMultiTexCoord2sv(struct sgl_context *ctx, GLenum target, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord2sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord3d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t, GLdouble r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].d = s;
    sgl_w_[3].d = t;
    sgl_w_[4].d = r;
}
void sgl_rec_glMultiTexCoord3dv(struct sgl_context *ctx, GLenum target, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord3f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t, GLfloat r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].f = s;
    sgl_w_[3].f = t;
    sgl_w_[4].f = r;
}
void sgl_rec_glMultiTexCoord3fv(struct sgl_context *ctx, GLenum target, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord3i(struct sgl_context *ctx, GLenum target, GLint s, GLint t, GLint r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
    sgl_w_[4].i = r;
}
void sgl_rec_glMultiTexCoord3iv(struct sgl_context *ctx, GLenum target, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3iv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord3s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t, GLshort r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
    sgl_w_[4].i = r;
}
void sgl_rec_glMultiTexCoord3sv(struct sgl_context *ctx, GLenum target, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord3sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord4d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4d, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].d = s;
    sgl_w_[3].d = t;
    sgl_w_[4].d = r;
    sgl_w_[5].d = q;
}
void sgl_rec_glMultiTexCoord4dv(struct sgl_context *ctx, GLenum target, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord4f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4f, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].f = s;
    sgl_w_[3].f = t;
    sgl_w_[4].f = r;
    sgl_w_[5].f = q;
}
void sgl_rec_glMultiTexCoord4fv(struct sgl_context *ctx, GLenum target, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord4i(struct sgl_context *ctx, GLenum target, GLint s, GLint t, GLint r, GLint q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4i, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
    sgl_w_[4].i = r;
    sgl_w_[5].i = q;
}
void sgl_rec_glMultiTexCoord4iv(struct sgl_context *ctx, GLenum target, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4iv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glMultiTexCoord4s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t, GLshort r, GLshort q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4s, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].i = s;
    sgl_w_[3].i = t;
    sgl_w_[4].i = r;
    sgl_w_[5].i = q;
}
void sgl_rec_glMultiTexCoord4sv(struct sgl_context *ctx, GLenum target, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_MultiTexCoord4sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = target;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glNormal3b(struct sgl_context *ctx, GLbyte nx, GLbyte ny, GLbyte nz)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3b, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = nx;
    sgl_w_[2].i = ny;
    sgl_w_[3].i = nz;
}
void sgl_rec_glNormal3bv(struct sgl_context *ctx, const GLbyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3bv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glNormal3d(struct sgl_context *ctx, GLdouble nx, GLdouble ny, GLdouble nz)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = nx;
    sgl_w_[2].d = ny;
    sgl_w_[3].d = nz;
}
void sgl_rec_glNormal3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glNormal3f(struct sgl_context *ctx, GLfloat nx, GLfloat ny, GLfloat nz)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = nx;
    sgl_w_[2].f = ny;
    sgl_w_[3].f = nz;
}
void sgl_rec_glNormal3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glNormal3i(struct sgl_context *ctx, GLint nx, GLint ny, GLint nz)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = nx;
    sgl_w_[2].i = ny;
    sgl_w_[3].i = nz;
}
void sgl_rec_glNormal3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glNormal3s(struct sgl_context *ctx, GLshort nx, GLshort ny, GLshort nz)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = nx;
    sgl_w_[2].i = ny;
    sgl_w_[3].i = nz;
}
void sgl_rec_glNormal3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Normal3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glOrtho(struct sgl_context *ctx, GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Ortho, 7);
    if (!sgl_w_) return;
    sgl_w_[1].d = left;
    sgl_w_[2].d = right;
    sgl_w_[3].d = bottom;
    sgl_w_[4].d = top;
    sgl_w_[5].d = zNear;
    sgl_w_[6].d = zFar;
}
void sgl_rec_glPassThrough(struct sgl_context *ctx, GLfloat token)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PassThrough, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = token;
}
void sgl_rec_glPixelMapfv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLfloat *values)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, values, sgl_dlist_bytes((long long)(mapsize), sizeof(GLfloat)), sizeof(GLfloat), &sgl_s_)) return; values = sgl_s_; }
    size_t sgl_b2_ = values ? sgl_dlist_bytes((long long)(mapsize), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelMapfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = map;
    sgl_w_[2].i = mapsize;
    sgl_w_[3].u = values ? sgl_at_ : 0;
    if (values) { memcpy(&sgl_w_[sgl_at_], values, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glPixelMapuiv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLuint *values)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, values, sgl_dlist_bytes((long long)(mapsize), sizeof(GLuint)), sizeof(GLuint), &sgl_s_)) return; values = sgl_s_; }
    size_t sgl_b2_ = values ? sgl_dlist_bytes((long long)(mapsize), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelMapuiv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = map;
    sgl_w_[2].i = mapsize;
    sgl_w_[3].u = values ? sgl_at_ : 0;
    if (values) { memcpy(&sgl_w_[sgl_at_], values, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glPixelMapusv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLushort *values)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, values, sgl_dlist_bytes((long long)(mapsize), sizeof(GLushort)), sizeof(GLushort), &sgl_s_)) return; values = sgl_s_; }
    size_t sgl_b2_ = values ? sgl_dlist_bytes((long long)(mapsize), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelMapusv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = map;
    sgl_w_[2].i = mapsize;
    sgl_w_[3].u = values ? sgl_at_ : 0;
    if (values) { memcpy(&sgl_w_[sgl_at_], values, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glPixelTransferf(struct sgl_context *ctx, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelTransferf, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].f = param;
}
void sgl_rec_glPixelTransferi(struct sgl_context *ctx, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelTransferi, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].i = param;
}
void sgl_rec_glPixelZoom(struct sgl_context *ctx, GLfloat xfactor, GLfloat yfactor)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PixelZoom, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = xfactor;
    sgl_w_[2].f = yfactor;
}
void sgl_rec_glPointParameterf(struct sgl_context *ctx, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PointParameterf, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].f = param;
}
void sgl_rec_glPointParameterfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PointParameterfv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glPointParameteri(struct sgl_context *ctx, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PointParameteri, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = pname;
    sgl_w_[2].i = param;
}
void sgl_rec_glPointParameteriv(struct sgl_context *ctx, GLenum pname, const GLint *params)
{
    size_t sgl_b1_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PointParameteriv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = pname;
    sgl_w_[2].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glPointSize(struct sgl_context *ctx, GLfloat size)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PointSize, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = size;
}
void sgl_rec_glPolygonMode(struct sgl_context *ctx, GLenum face, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PolygonMode, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = mode;
}
void sgl_rec_glPolygonOffset(struct sgl_context *ctx, GLfloat factor, GLfloat units)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PolygonOffset, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = factor;
    sgl_w_[2].f = units;
}
void sgl_rec_glPolygonStipple(struct sgl_context *ctx, const GLubyte *mask)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, mask, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP, &sgl_s_)) return; mask = sgl_s_; }
    size_t sgl_b0_ = mask ? sgl_dlist_image_bytes(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PolygonStipple, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = mask ? sgl_at_ : 0;
    if (mask) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], mask, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glPopAttrib(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PopAttrib, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glPopMatrix(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PopMatrix, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glPopName(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PopName, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glPrioritizeTextures(struct sgl_context *ctx, GLsizei n, const GLuint *textures, const GLfloat *priorities)
{
    size_t sgl_b1_ = textures ? sgl_dlist_bytes((long long)(n), sizeof(GLuint)) : 0;
    size_t sgl_b2_ = priorities ? sgl_dlist_bytes((long long)(n), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PrioritizeTextures, 4 + SGL_DLIST_WORDS(sgl_b1_) + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = n;
    sgl_w_[2].u = textures ? sgl_at_ : 0;
    if (textures) { memcpy(&sgl_w_[sgl_at_], textures, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
    sgl_w_[3].u = priorities ? sgl_at_ : 0;
    if (priorities) { memcpy(&sgl_w_[sgl_at_], priorities, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glPushAttrib(struct sgl_context *ctx, GLbitfield mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PushAttrib, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mask;
}
void sgl_rec_glPushMatrix(struct sgl_context *ctx)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PushMatrix, 1);
    if (!sgl_w_) return;
}
void sgl_rec_glPushName(struct sgl_context *ctx, GLuint name)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_PushName, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = name;
}
void sgl_rec_glRasterPos2d(struct sgl_context *ctx, GLdouble x, GLdouble y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
}
void sgl_rec_glRasterPos2dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos2f(struct sgl_context *ctx, GLfloat x, GLfloat y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
}
void sgl_rec_glRasterPos2fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos2i(struct sgl_context *ctx, GLint x, GLint y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glRasterPos2iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos2s(struct sgl_context *ctx, GLshort x, GLshort y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glRasterPos2sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos2sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
}
void sgl_rec_glRasterPos3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
}
void sgl_rec_glRasterPos3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos3i(struct sgl_context *ctx, GLint x, GLint y, GLint z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glRasterPos3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glRasterPos3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos4d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z, GLdouble w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
    sgl_w_[4].d = w;
}
void sgl_rec_glRasterPos4dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos4f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
    sgl_w_[4].f = w;
}
void sgl_rec_glRasterPos4fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos4i(struct sgl_context *ctx, GLint x, GLint y, GLint z, GLint w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
    sgl_w_[4].i = w;
}
void sgl_rec_glRasterPos4iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glRasterPos4s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z, GLshort w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
    sgl_w_[4].i = w;
}
void sgl_rec_glRasterPos4sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_RasterPos4sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glReadBuffer(struct sgl_context *ctx, GLenum src)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ReadBuffer, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = src;
}
void sgl_rec_glRectd(struct sgl_context *ctx, GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectd, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = x1;
    sgl_w_[2].d = y1;
    sgl_w_[3].d = x2;
    sgl_w_[4].d = y2;
}
void sgl_rec_glRectdv(struct sgl_context *ctx, const GLdouble *v1, const GLdouble *v2)
{
    size_t sgl_b0_ = v1 ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    size_t sgl_b1_ = v2 ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectdv, 3 + SGL_DLIST_WORDS(sgl_b0_) + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = v1 ? sgl_at_ : 0;
    if (v1) { memcpy(&sgl_w_[sgl_at_], v1, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
    sgl_w_[2].u = v2 ? sgl_at_ : 0;
    if (v2) { memcpy(&sgl_w_[sgl_at_], v2, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glRectf(struct sgl_context *ctx, GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectf, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = x1;
    sgl_w_[2].f = y1;
    sgl_w_[3].f = x2;
    sgl_w_[4].f = y2;
}
void sgl_rec_glRectfv(struct sgl_context *ctx, const GLfloat *v1, const GLfloat *v2)
{
    size_t sgl_b0_ = v1 ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    size_t sgl_b1_ = v2 ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectfv, 3 + SGL_DLIST_WORDS(sgl_b0_) + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = v1 ? sgl_at_ : 0;
    if (v1) { memcpy(&sgl_w_[sgl_at_], v1, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
    sgl_w_[2].u = v2 ? sgl_at_ : 0;
    if (v2) { memcpy(&sgl_w_[sgl_at_], v2, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glRecti(struct sgl_context *ctx, GLint x1, GLint y1, GLint x2, GLint y2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Recti, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x1;
    sgl_w_[2].i = y1;
    sgl_w_[3].i = x2;
    sgl_w_[4].i = y2;
}
void sgl_rec_glRectiv(struct sgl_context *ctx, const GLint *v1, const GLint *v2)
{
    size_t sgl_b0_ = v1 ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    size_t sgl_b1_ = v2 ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectiv, 3 + SGL_DLIST_WORDS(sgl_b0_) + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = v1 ? sgl_at_ : 0;
    if (v1) { memcpy(&sgl_w_[sgl_at_], v1, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
    sgl_w_[2].u = v2 ? sgl_at_ : 0;
    if (v2) { memcpy(&sgl_w_[sgl_at_], v2, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glRects(struct sgl_context *ctx, GLshort x1, GLshort y1, GLshort x2, GLshort y2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rects, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x1;
    sgl_w_[2].i = y1;
    sgl_w_[3].i = x2;
    sgl_w_[4].i = y2;
}
void sgl_rec_glRectsv(struct sgl_context *ctx, const GLshort *v1, const GLshort *v2)
{
    size_t sgl_b0_ = v1 ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    size_t sgl_b1_ = v2 ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rectsv, 3 + SGL_DLIST_WORDS(sgl_b0_) + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = v1 ? sgl_at_ : 0;
    if (v1) { memcpy(&sgl_w_[sgl_at_], v1, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
    sgl_w_[2].u = v2 ? sgl_at_ : 0;
    if (v2) { memcpy(&sgl_w_[sgl_at_], v2, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glResetHistogram(struct sgl_context *ctx, GLenum target)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ResetHistogram, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
}
void sgl_rec_glResetMinmax(struct sgl_context *ctx, GLenum target)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ResetMinmax, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
}
void sgl_rec_glRotated(struct sgl_context *ctx, GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rotated, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = angle;
    sgl_w_[2].d = x;
    sgl_w_[3].d = y;
    sgl_w_[4].d = z;
}
void sgl_rec_glRotatef(struct sgl_context *ctx, GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Rotatef, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = angle;
    sgl_w_[2].f = x;
    sgl_w_[3].f = y;
    sgl_w_[4].f = z;
}
void sgl_rec_glSampleCoverage(struct sgl_context *ctx, GLfloat value, GLboolean invert)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SampleCoverage, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = value;
    sgl_w_[2].u = invert;
}
void sgl_rec_glScaled(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Scaled, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
}
void sgl_rec_glScalef(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Scalef, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
}
void sgl_rec_glScissor(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Scissor, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = width;
    sgl_w_[4].i = height;
}
void sgl_rec_glSecondaryColor3b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3b, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glSecondaryColor3bv(struct sgl_context *ctx, const GLbyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3bv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = red;
    sgl_w_[2].d = green;
    sgl_w_[3].d = blue;
}
void sgl_rec_glSecondaryColor3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = red;
    sgl_w_[2].f = green;
    sgl_w_[3].f = blue;
}
void sgl_rec_glSecondaryColor3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3i(struct sgl_context *ctx, GLint red, GLint green, GLint blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glSecondaryColor3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = red;
    sgl_w_[2].i = green;
    sgl_w_[3].i = blue;
}
void sgl_rec_glSecondaryColor3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3ub, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glSecondaryColor3ubv(struct sgl_context *ctx, const GLubyte *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3ubv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3ui, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glSecondaryColor3uiv(struct sgl_context *ctx, const GLuint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3uiv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSecondaryColor3us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3us, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = red;
    sgl_w_[2].u = green;
    sgl_w_[3].u = blue;
}
void sgl_rec_glSecondaryColor3usv(struct sgl_context *ctx, const GLushort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SecondaryColor3usv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glSeparableFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *row, const void *column)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, row, width, 1, 1, format, type, &sgl_s_)) return; row = sgl_s_; }
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, column, height, 1, 1, format, type, &sgl_s_)) return; column = sgl_s_; }
    size_t sgl_b6_ = row ? sgl_dlist_image_bytes(width, 1, 1, format, type) : 0;
    size_t sgl_b7_ = column ? sgl_dlist_image_bytes(height, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_SeparableFilter2D, 9 + SGL_DLIST_WORDS(sgl_b6_) + SGL_DLIST_WORDS(sgl_b7_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 9;
    sgl_w_[1].u = target;
    sgl_w_[2].u = internalformat;
    sgl_w_[3].i = width;
    sgl_w_[4].i = height;
    sgl_w_[5].u = format;
    sgl_w_[6].u = type;
    sgl_w_[7].u = row ? sgl_at_ : 0;
    if (row) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], row, width, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
    sgl_w_[8].u = column ? sgl_at_ : 0;
    if (column) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], column, height, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b7_); }
}
void sgl_rec_glShadeModel(struct sgl_context *ctx, GLenum mode)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_ShadeModel, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mode;
}
void sgl_rec_glStencilFunc(struct sgl_context *ctx, GLenum func, GLint ref, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilFunc, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = func;
    sgl_w_[2].i = ref;
    sgl_w_[3].u = mask;
}
void sgl_rec_glStencilFuncSeparate(struct sgl_context *ctx, GLenum face, GLenum func, GLint ref, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilFuncSeparate, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = func;
    sgl_w_[3].i = ref;
    sgl_w_[4].u = mask;
}
void sgl_rec_glStencilFuncSeparateATI(struct sgl_context *ctx, GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilFuncSeparateATI, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = frontfunc;
    sgl_w_[2].u = backfunc;
    sgl_w_[3].i = ref;
    sgl_w_[4].u = mask;
}
void sgl_rec_glStencilMask(struct sgl_context *ctx, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilMask, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = mask;
}
void sgl_rec_glStencilMaskSeparate(struct sgl_context *ctx, GLenum face, GLuint mask)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilMaskSeparate, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = mask;
}
void sgl_rec_glStencilOp(struct sgl_context *ctx, GLenum fail, GLenum zfail, GLenum zpass)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilOp, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = fail;
    sgl_w_[2].u = zfail;
    sgl_w_[3].u = zpass;
}
void sgl_rec_glStencilOpSeparate(struct sgl_context *ctx, GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_StencilOpSeparate, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = face;
    sgl_w_[2].u = sfail;
    sgl_w_[3].u = dpfail;
    sgl_w_[4].u = dppass;
}
void sgl_rec_glTexCoord1d(struct sgl_context *ctx, GLdouble s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1d, 2);
    if (!sgl_w_) return;
    sgl_w_[1].d = s;
}
void sgl_rec_glTexCoord1dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord1f(struct sgl_context *ctx, GLfloat s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1f, 2);
    if (!sgl_w_) return;
    sgl_w_[1].f = s;
}
void sgl_rec_glTexCoord1fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord1i(struct sgl_context *ctx, GLint s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1i, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
}
void sgl_rec_glTexCoord1iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord1s(struct sgl_context *ctx, GLshort s)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1s, 2);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
}
void sgl_rec_glTexCoord1sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord1sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord2d(struct sgl_context *ctx, GLdouble s, GLdouble t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = s;
    sgl_w_[2].d = t;
}
void sgl_rec_glTexCoord2dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord2f(struct sgl_context *ctx, GLfloat s, GLfloat t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = s;
    sgl_w_[2].f = t;
}
void sgl_rec_glTexCoord2fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord2i(struct sgl_context *ctx, GLint s, GLint t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
}
void sgl_rec_glTexCoord2iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord2s(struct sgl_context *ctx, GLshort s, GLshort t)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
}
void sgl_rec_glTexCoord2sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord2sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord3d(struct sgl_context *ctx, GLdouble s, GLdouble t, GLdouble r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = s;
    sgl_w_[2].d = t;
    sgl_w_[3].d = r;
}
void sgl_rec_glTexCoord3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord3f(struct sgl_context *ctx, GLfloat s, GLfloat t, GLfloat r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = s;
    sgl_w_[2].f = t;
    sgl_w_[3].f = r;
}
void sgl_rec_glTexCoord3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord3i(struct sgl_context *ctx, GLint s, GLint t, GLint r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
    sgl_w_[3].i = r;
}
void sgl_rec_glTexCoord3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord3s(struct sgl_context *ctx, GLshort s, GLshort t, GLshort r)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
    sgl_w_[3].i = r;
}
void sgl_rec_glTexCoord3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord4d(struct sgl_context *ctx, GLdouble s, GLdouble t, GLdouble r, GLdouble q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = s;
    sgl_w_[2].d = t;
    sgl_w_[3].d = r;
    sgl_w_[4].d = q;
}
void sgl_rec_glTexCoord4dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord4f(struct sgl_context *ctx, GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = s;
    sgl_w_[2].f = t;
    sgl_w_[3].f = r;
    sgl_w_[4].f = q;
}
void sgl_rec_glTexCoord4fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord4i(struct sgl_context *ctx, GLint s, GLint t, GLint r, GLint q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
    sgl_w_[3].i = r;
    sgl_w_[4].i = q;
}
void sgl_rec_glTexCoord4iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexCoord4s(struct sgl_context *ctx, GLshort s, GLshort t, GLshort r, GLshort q)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = s;
    sgl_w_[2].i = t;
    sgl_w_[3].i = r;
    sgl_w_[4].i = q;
}
void sgl_rec_glTexCoord4sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexCoord4sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glTexEnvf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexEnvf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = param;
}
void sgl_rec_glTexEnvfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexEnvfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexEnvi(struct sgl_context *ctx, GLenum target, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexEnvi, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = param;
}
void sgl_rec_glTexEnviv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexEnviv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexGend(struct sgl_context *ctx, GLenum coord, GLenum pname, GLdouble param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGend, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].d = param;
}
void sgl_rec_glTexGendv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLdouble *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGendv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexGenf(struct sgl_context *ctx, GLenum coord, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGenf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = param;
}
void sgl_rec_glTexGenfv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGenfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexGeni(struct sgl_context *ctx, GLenum coord, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGeni, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = param;
}
void sgl_rec_glTexGeniv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexGeniv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = coord;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, 1, 1, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b7_ = pixels ? sgl_dlist_image_bytes(width, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexImage1D, 9 + SGL_DLIST_WORDS(sgl_b7_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 9;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = border;
    sgl_w_[6].u = format;
    sgl_w_[7].u = type;
    sgl_w_[8].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b7_); }
}
void sgl_rec_glTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, height, 1, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b8_ = pixels ? sgl_dlist_image_bytes(width, height, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexImage2D, 10 + SGL_DLIST_WORDS(sgl_b8_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 10;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = height;
    sgl_w_[6].i = border;
    sgl_w_[7].u = format;
    sgl_w_[8].u = type;
    sgl_w_[9].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, height, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b8_); }
}
void sgl_rec_glTexImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, height, depth, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b9_ = pixels ? sgl_dlist_image_bytes(width, height, depth, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexImage3D, 11 + SGL_DLIST_WORDS(sgl_b9_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 11;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = internalformat;
    sgl_w_[4].i = width;
    sgl_w_[5].i = height;
    sgl_w_[6].i = depth;
    sgl_w_[7].i = border;
    sgl_w_[8].u = format;
    sgl_w_[9].u = type;
    sgl_w_[10].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, height, depth, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b9_); }
}
void sgl_rec_glTexParameterf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexParameterf, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].f = param;
}
void sgl_rec_glTexParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexParameterfv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexParameteri(struct sgl_context *ctx, GLenum target, GLenum pname, GLint param)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexParameteri, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].i = param;
}
void sgl_rec_glTexParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params)
{
    size_t sgl_b2_ = params ? sgl_dlist_bytes((long long)sgl_dlist_pname_count(pname), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexParameteriv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].u = target;
    sgl_w_[2].u = pname;
    sgl_w_[3].u = params ? sgl_at_ : 0;
    if (params) { memcpy(&sgl_w_[sgl_at_], params, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, 1, 1, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b6_ = pixels ? sgl_dlist_image_bytes(width, 1, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexSubImage1D, 8 + SGL_DLIST_WORDS(sgl_b6_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 8;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = width;
    sgl_w_[5].u = format;
    sgl_w_[6].u = type;
    sgl_w_[7].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, 1, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b6_); }
}
void sgl_rec_glTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, height, 1, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b8_ = pixels ? sgl_dlist_image_bytes(width, height, 1, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexSubImage2D, 10 + SGL_DLIST_WORDS(sgl_b8_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 10;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = width;
    sgl_w_[6].i = height;
    sgl_w_[7].u = format;
    sgl_w_[8].u = type;
    sgl_w_[9].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, height, 1, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b8_); }
}
void sgl_rec_glTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels)
{
    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, pixels, width, height, depth, format, type, &sgl_s_)) return; pixels = sgl_s_; }
    size_t sgl_b10_ = pixels ? sgl_dlist_image_bytes(width, height, depth, format, type) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_TexSubImage3D, 12 + SGL_DLIST_WORDS(sgl_b10_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 12;
    sgl_w_[1].u = target;
    sgl_w_[2].i = level;
    sgl_w_[3].i = xoffset;
    sgl_w_[4].i = yoffset;
    sgl_w_[5].i = zoffset;
    sgl_w_[6].i = width;
    sgl_w_[7].i = height;
    sgl_w_[8].i = depth;
    sgl_w_[9].u = format;
    sgl_w_[10].u = type;
    sgl_w_[11].u = pixels ? sgl_at_ : 0;
    if (pixels) { sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], pixels, width, height, depth, format, type); sgl_at_ += SGL_DLIST_WORDS(sgl_b10_); }
}
void sgl_rec_glTranslated(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Translated, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
}
void sgl_rec_glTranslatef(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Translatef, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
}
void sgl_rec_glUniform1f(struct sgl_context *ctx, GLint location, GLfloat v0)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform1f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].f = v0;
}
void sgl_rec_glUniform1fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform1fv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform1i(struct sgl_context *ctx, GLint location, GLint v0)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform1i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].i = v0;
}
void sgl_rec_glUniform1iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*1), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform1iv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform2f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform2f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].f = v0;
    sgl_w_[3].f = v1;
}
void sgl_rec_glUniform2fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform2fv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform2i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform2i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].i = v0;
    sgl_w_[3].i = v1;
}
void sgl_rec_glUniform2iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform2iv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform3f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1, GLfloat v2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform3f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].f = v0;
    sgl_w_[3].f = v1;
    sgl_w_[4].f = v2;
}
void sgl_rec_glUniform3fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform3fv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform3i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1, GLint v2)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform3i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].i = v0;
    sgl_w_[3].i = v1;
    sgl_w_[4].i = v2;
}
void sgl_rec_glUniform3iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform3iv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform4f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform4f, 6);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].f = v0;
    sgl_w_[3].f = v1;
    sgl_w_[4].f = v2;
    sgl_w_[5].f = v3;
}
void sgl_rec_glUniform4fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform4fv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniform4i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1, GLint v2, GLint v3)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform4i, 6);
    if (!sgl_w_) return;
    sgl_w_[1].i = location;
    sgl_w_[2].i = v0;
    sgl_w_[3].i = v1;
    sgl_w_[4].i = v2;
    sgl_w_[5].i = v3;
}
void sgl_rec_glUniform4iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value)
{
    size_t sgl_b2_ = value ? sgl_dlist_bytes((long long)(count*4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Uniform4iv, 4 + SGL_DLIST_WORDS(sgl_b2_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 4;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b2_); sgl_at_ += SGL_DLIST_WORDS(sgl_b2_); }
}
void sgl_rec_glUniformMatrix2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix2fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix2x3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*6), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix2x3fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix2x4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*8), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix2x4fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*9), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix3fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix3x2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*6), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix3x2fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix3x4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*12), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix3x4fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*16), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix4fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix4x2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*8), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix4x2fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUniformMatrix4x3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)
{
    size_t sgl_b3_ = value ? sgl_dlist_bytes((long long)(count*12), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UniformMatrix4x3fv, 5 + SGL_DLIST_WORDS(sgl_b3_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 5;
    sgl_w_[1].i = location;
    sgl_w_[2].i = count;
    sgl_w_[3].u = transpose;
    sgl_w_[4].u = value ? sgl_at_ : 0;
    if (value) { memcpy(&sgl_w_[sgl_at_], value, sgl_b3_); sgl_at_ += SGL_DLIST_WORDS(sgl_b3_); }
}
void sgl_rec_glUseProgram(struct sgl_context *ctx, GLuint program)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_UseProgram, 2);
    if (!sgl_w_) return;
    sgl_w_[1].u = program;
}
void sgl_rec_glVertex2d(struct sgl_context *ctx, GLdouble x, GLdouble y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
}
void sgl_rec_glVertex2dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex2f(struct sgl_context *ctx, GLfloat x, GLfloat y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
}
void sgl_rec_glVertex2fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex2i(struct sgl_context *ctx, GLint x, GLint y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glVertex2iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex2s(struct sgl_context *ctx, GLshort x, GLshort y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glVertex2sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex2sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
}
void sgl_rec_glVertex3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
}
void sgl_rec_glVertex3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex3i(struct sgl_context *ctx, GLint x, GLint y, GLint z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glVertex3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glVertex3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex4d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z, GLdouble w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
    sgl_w_[4].d = w;
}
void sgl_rec_glVertex4dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex4f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
    sgl_w_[4].f = w;
}
void sgl_rec_glVertex4fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex4i(struct sgl_context *ctx, GLint x, GLint y, GLint z, GLint w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4i, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
    sgl_w_[4].i = w;
}
void sgl_rec_glVertex4iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertex4s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z, GLshort w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
    sgl_w_[4].i = w;
}
void sgl_rec_glVertex4sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Vertex4sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glVertexAttrib1d(struct sgl_context *ctx, GLuint index, GLdouble x)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].d = x;
}
void sgl_rec_glVertexAttrib1dv(struct sgl_context *ctx, GLuint index, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib1f(struct sgl_context *ctx, GLuint index, GLfloat x)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].f = x;
}
void sgl_rec_glVertexAttrib1fv(struct sgl_context *ctx, GLuint index, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib1s(struct sgl_context *ctx, GLuint index, GLshort x)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].i = x;
}
void sgl_rec_glVertexAttrib1sv(struct sgl_context *ctx, GLuint index, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(1), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib1sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib2d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].d = x;
    sgl_w_[3].d = y;
}
void sgl_rec_glVertexAttrib2dv(struct sgl_context *ctx, GLuint index, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib2f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].f = x;
    sgl_w_[3].f = y;
}
void sgl_rec_glVertexAttrib2fv(struct sgl_context *ctx, GLuint index, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib2s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].i = x;
    sgl_w_[3].i = y;
}
void sgl_rec_glVertexAttrib2sv(struct sgl_context *ctx, GLuint index, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib2sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib3d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3d, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].d = x;
    sgl_w_[3].d = y;
    sgl_w_[4].d = z;
}
void sgl_rec_glVertexAttrib3dv(struct sgl_context *ctx, GLuint index, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib3f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3f, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].f = x;
    sgl_w_[3].f = y;
    sgl_w_[4].f = z;
}
void sgl_rec_glVertexAttrib3fv(struct sgl_context *ctx, GLuint index, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib3s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y, GLshort z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3s, 5);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].i = x;
    sgl_w_[3].i = y;
    sgl_w_[4].i = z;
}
void sgl_rec_glVertexAttrib3sv(struct sgl_context *ctx, GLuint index, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib3sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Nbv(struct sgl_context *ctx, GLuint index, const GLbyte *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nbv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Niv(struct sgl_context *ctx, GLuint index, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Niv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Nsv(struct sgl_context *ctx, GLuint index, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nsv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Nub(struct sgl_context *ctx, GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nub, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].u = x;
    sgl_w_[3].u = y;
    sgl_w_[4].u = z;
    sgl_w_[5].u = w;
}
void sgl_rec_glVertexAttrib4Nubv(struct sgl_context *ctx, GLuint index, const GLubyte *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nubv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Nuiv(struct sgl_context *ctx, GLuint index, const GLuint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nuiv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4Nusv(struct sgl_context *ctx, GLuint index, const GLushort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4Nusv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4bv(struct sgl_context *ctx, GLuint index, const GLbyte *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLbyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4bv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4d, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].d = x;
    sgl_w_[3].d = y;
    sgl_w_[4].d = z;
    sgl_w_[5].d = w;
}
void sgl_rec_glVertexAttrib4dv(struct sgl_context *ctx, GLuint index, const GLdouble *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4dv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4f, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].f = x;
    sgl_w_[3].f = y;
    sgl_w_[4].f = z;
    sgl_w_[5].f = w;
}
void sgl_rec_glVertexAttrib4fv(struct sgl_context *ctx, GLuint index, const GLfloat *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4fv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4iv(struct sgl_context *ctx, GLuint index, const GLint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4iv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y, GLshort z, GLshort w)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4s, 6);
    if (!sgl_w_) return;
    sgl_w_[1].u = index;
    sgl_w_[2].i = x;
    sgl_w_[3].i = y;
    sgl_w_[4].i = z;
    sgl_w_[5].i = w;
}
void sgl_rec_glVertexAttrib4sv(struct sgl_context *ctx, GLuint index, const GLshort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4sv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4ubv(struct sgl_context *ctx, GLuint index, const GLubyte *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLubyte)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4ubv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4uiv(struct sgl_context *ctx, GLuint index, const GLuint *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLuint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4uiv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glVertexAttrib4usv(struct sgl_context *ctx, GLuint index, const GLushort *v)
{
    size_t sgl_b1_ = v ? sgl_dlist_bytes((long long)(4), sizeof(GLushort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_VertexAttrib4usv, 3 + SGL_DLIST_WORDS(sgl_b1_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 3;
    sgl_w_[1].u = index;
    sgl_w_[2].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b1_); sgl_at_ += SGL_DLIST_WORDS(sgl_b1_); }
}
void sgl_rec_glViewport(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_Viewport, 5);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = width;
    sgl_w_[4].i = height;
}
void sgl_rec_glWindowPos2d(struct sgl_context *ctx, GLdouble x, GLdouble y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2d, 3);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
}
void sgl_rec_glWindowPos2dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos2f(struct sgl_context *ctx, GLfloat x, GLfloat y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2f, 3);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
}
void sgl_rec_glWindowPos2fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos2i(struct sgl_context *ctx, GLint x, GLint y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2i, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glWindowPos2iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos2s(struct sgl_context *ctx, GLshort x, GLshort y)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2s, 3);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
}
void sgl_rec_glWindowPos2sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(2), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos2sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3d, 4);
    if (!sgl_w_) return;
    sgl_w_[1].d = x;
    sgl_w_[2].d = y;
    sgl_w_[3].d = z;
}
void sgl_rec_glWindowPos3dv(struct sgl_context *ctx, const GLdouble *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLdouble)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3dv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3f, 4);
    if (!sgl_w_) return;
    sgl_w_[1].f = x;
    sgl_w_[2].f = y;
    sgl_w_[3].f = z;
}
void sgl_rec_glWindowPos3fv(struct sgl_context *ctx, const GLfloat *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLfloat)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3fv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos3i(struct sgl_context *ctx, GLint x, GLint y, GLint z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3i, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glWindowPos3iv(struct sgl_context *ctx, const GLint *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLint)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3iv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}
void sgl_rec_glWindowPos3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z)
{
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3s, 4);
    if (!sgl_w_) return;
    sgl_w_[1].i = x;
    sgl_w_[2].i = y;
    sgl_w_[3].i = z;
}
void sgl_rec_glWindowPos3sv(struct sgl_context *ctx, const GLshort *v)
{
    size_t sgl_b0_ = v ? sgl_dlist_bytes((long long)(3), sizeof(GLshort)) : 0;
    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, SGL_OP_WindowPos3sv, 2 + SGL_DLIST_WORDS(sgl_b0_));
    if (!sgl_w_) return;
    uint32_t sgl_at_ = 2;
    sgl_w_[1].u = v ? sgl_at_ : 0;
    if (v) { memcpy(&sgl_w_[sgl_at_], v, sgl_b0_); sgl_at_ += SGL_DLIST_WORDS(sgl_b0_); }
}

void sgl_dlist_replay_node(struct sgl_context *ctx, const sgl_dlist_word *w)
{
    sgl_pixel_store saved;
    (void)saved;
    switch (w[0].h.op) {
    case SGL_OP_Accum:
        if (sgl_impl_glAccum) sgl_impl_glAccum((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_ActiveStencilFaceEXT:
        if (sgl_impl_glActiveStencilFaceEXT) sgl_impl_glActiveStencilFaceEXT((GLenum)w[1].u);
        break;
    case SGL_OP_ActiveTexture:
        if (sgl_impl_glActiveTexture) sgl_impl_glActiveTexture((GLenum)w[1].u);
        else if (sgl_impl_glActiveTextureARB) sgl_impl_glActiveTextureARB((GLenum)w[1].u);
        break;
    case SGL_OP_AlphaFunc:
        if (sgl_impl_glAlphaFunc) sgl_impl_glAlphaFunc((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_Begin:
        if (sgl_impl_glBegin) sgl_impl_glBegin((GLenum)w[1].u);
        break;
    case SGL_OP_BindTexture:
        if (sgl_impl_glBindTexture) sgl_impl_glBindTexture((GLenum)w[1].u, (GLuint)w[2].u);
        else if (sgl_impl_glBindTextureEXT) sgl_impl_glBindTextureEXT((GLenum)w[1].u, (GLuint)w[2].u);
        break;
    case SGL_OP_Bitmap:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glBitmap) sgl_impl_glBitmap((GLsizei)w[1].i, (GLsizei)w[2].i, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f, (GLfloat)w[6].f, (const GLubyte *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_BlendColor:
        if (sgl_impl_glBlendColor) sgl_impl_glBlendColor((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        else if (sgl_impl_glBlendColorEXT) sgl_impl_glBlendColorEXT((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_BlendEquation:
        if (sgl_impl_glBlendEquation) sgl_impl_glBlendEquation((GLenum)w[1].u);
        else if (sgl_impl_glBlendEquationEXT) sgl_impl_glBlendEquationEXT((GLenum)w[1].u);
        break;
    case SGL_OP_BlendEquationSeparate:
        if (sgl_impl_glBlendEquationSeparate) sgl_impl_glBlendEquationSeparate((GLenum)w[1].u, (GLenum)w[2].u);
        else if (sgl_impl_glBlendEquationSeparateEXT) sgl_impl_glBlendEquationSeparateEXT((GLenum)w[1].u, (GLenum)w[2].u);
        break;
    case SGL_OP_BlendFunc:
        if (sgl_impl_glBlendFunc) sgl_impl_glBlendFunc((GLenum)w[1].u, (GLenum)w[2].u);
        break;
    case SGL_OP_BlendFuncSeparate:
        if (sgl_impl_glBlendFuncSeparate) sgl_impl_glBlendFuncSeparate((GLenum)w[1].u, (GLenum)w[2].u, (GLenum)w[3].u, (GLenum)w[4].u);
        else if (sgl_impl_glBlendFuncSeparateEXT) sgl_impl_glBlendFuncSeparateEXT((GLenum)w[1].u, (GLenum)w[2].u, (GLenum)w[3].u, (GLenum)w[4].u);
        break;
    case SGL_OP_BlitFramebuffer:
        if (sgl_impl_glBlitFramebuffer) sgl_impl_glBlitFramebuffer((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLint)w[7].i, (GLint)w[8].i, (GLbitfield)w[9].u, (GLenum)w[10].u);
        break;
    case SGL_OP_BlitFramebufferEXT:
        if (sgl_impl_glBlitFramebufferEXT) sgl_impl_glBlitFramebufferEXT((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLint)w[7].i, (GLint)w[8].i, (GLbitfield)w[9].u, (GLenum)w[10].u);
        break;
    case SGL_OP_CallList:
        if (sgl_impl_glCallList) sgl_impl_glCallList((GLuint)w[1].u);
        break;
    case SGL_OP_CallLists:
        if (sgl_impl_glCallLists) sgl_impl_glCallLists((GLsizei)w[1].i, (GLenum)w[2].u, (const void *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Clear:
        if (sgl_impl_glClear) sgl_impl_glClear((GLbitfield)w[1].u);
        break;
    case SGL_OP_ClearAccum:
        if (sgl_impl_glClearAccum) sgl_impl_glClearAccum((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_ClearColor:
        if (sgl_impl_glClearColor) sgl_impl_glClearColor((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_ClearDepth:
        if (sgl_impl_glClearDepth) sgl_impl_glClearDepth((GLdouble)w[1].d);
        break;
    case SGL_OP_ClearIndex:
        if (sgl_impl_glClearIndex) sgl_impl_glClearIndex((GLfloat)w[1].f);
        break;
    case SGL_OP_ClearStencil:
        if (sgl_impl_glClearStencil) sgl_impl_glClearStencil((GLint)w[1].i);
        break;
    case SGL_OP_ClipPlane:
        if (sgl_impl_glClipPlane) sgl_impl_glClipPlane((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Color3b:
        if (sgl_impl_glColor3b) sgl_impl_glColor3b((GLbyte)w[1].i, (GLbyte)w[2].i, (GLbyte)w[3].i);
        break;
    case SGL_OP_Color3bv:
        if (sgl_impl_glColor3bv) sgl_impl_glColor3bv((const GLbyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3d:
        if (sgl_impl_glColor3d) sgl_impl_glColor3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_Color3dv:
        if (sgl_impl_glColor3dv) sgl_impl_glColor3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3f:
        if (sgl_impl_glColor3f) sgl_impl_glColor3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Color3fv:
        if (sgl_impl_glColor3fv) sgl_impl_glColor3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3i:
        if (sgl_impl_glColor3i) sgl_impl_glColor3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_Color3iv:
        if (sgl_impl_glColor3iv) sgl_impl_glColor3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3s:
        if (sgl_impl_glColor3s) sgl_impl_glColor3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_Color3sv:
        if (sgl_impl_glColor3sv) sgl_impl_glColor3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3ub:
        if (sgl_impl_glColor3ub) sgl_impl_glColor3ub((GLubyte)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u);
        break;
    case SGL_OP_Color3ubv:
        if (sgl_impl_glColor3ubv) sgl_impl_glColor3ubv((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3ui:
        if (sgl_impl_glColor3ui) sgl_impl_glColor3ui((GLuint)w[1].u, (GLuint)w[2].u, (GLuint)w[3].u);
        break;
    case SGL_OP_Color3uiv:
        if (sgl_impl_glColor3uiv) sgl_impl_glColor3uiv((const GLuint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color3us:
        if (sgl_impl_glColor3us) sgl_impl_glColor3us((GLushort)w[1].u, (GLushort)w[2].u, (GLushort)w[3].u);
        break;
    case SGL_OP_Color3usv:
        if (sgl_impl_glColor3usv) sgl_impl_glColor3usv((const GLushort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4b:
        if (sgl_impl_glColor4b) sgl_impl_glColor4b((GLbyte)w[1].i, (GLbyte)w[2].i, (GLbyte)w[3].i, (GLbyte)w[4].i);
        break;
    case SGL_OP_Color4bv:
        if (sgl_impl_glColor4bv) sgl_impl_glColor4bv((const GLbyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4d:
        if (sgl_impl_glColor4d) sgl_impl_glColor4d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_Color4dv:
        if (sgl_impl_glColor4dv) sgl_impl_glColor4dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4f:
        if (sgl_impl_glColor4f) sgl_impl_glColor4f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_Color4fv:
        if (sgl_impl_glColor4fv) sgl_impl_glColor4fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4i:
        if (sgl_impl_glColor4i) sgl_impl_glColor4i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_Color4iv:
        if (sgl_impl_glColor4iv) sgl_impl_glColor4iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4s:
        if (sgl_impl_glColor4s) sgl_impl_glColor4s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_Color4sv:
        if (sgl_impl_glColor4sv) sgl_impl_glColor4sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4ub:
        if (sgl_impl_glColor4ub) sgl_impl_glColor4ub((GLubyte)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u, (GLubyte)w[4].u);
        break;
    case SGL_OP_Color4ubv:
        if (sgl_impl_glColor4ubv) sgl_impl_glColor4ubv((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4ui:
        if (sgl_impl_glColor4ui) sgl_impl_glColor4ui((GLuint)w[1].u, (GLuint)w[2].u, (GLuint)w[3].u, (GLuint)w[4].u);
        break;
    case SGL_OP_Color4uiv:
        if (sgl_impl_glColor4uiv) sgl_impl_glColor4uiv((const GLuint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Color4us:
        if (sgl_impl_glColor4us) sgl_impl_glColor4us((GLushort)w[1].u, (GLushort)w[2].u, (GLushort)w[3].u, (GLushort)w[4].u);
        break;
    case SGL_OP_Color4usv:
        if (sgl_impl_glColor4usv) sgl_impl_glColor4usv((const GLushort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_ColorMask:
        if (sgl_impl_glColorMask) sgl_impl_glColorMask((GLboolean)w[1].u, (GLboolean)w[2].u, (GLboolean)w[3].u, (GLboolean)w[4].u);
        break;
    case SGL_OP_ColorMaterial:
        if (sgl_impl_glColorMaterial) sgl_impl_glColorMaterial((GLenum)w[1].u, (GLenum)w[2].u);
        break;
    case SGL_OP_ColorSubTable:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glColorSubTable) sgl_impl_glColorSubTable((GLenum)w[1].u, (GLsizei)w[2].i, (GLsizei)w[3].i, (GLenum)w[4].u, (GLenum)w[5].u, (const void *)(w[6].u ? (const void *)&w[w[6].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ColorTable:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glColorTable) sgl_impl_glColorTable((GLenum)w[1].u, (GLenum)w[2].u, (GLsizei)w[3].i, (GLenum)w[4].u, (GLenum)w[5].u, (const void *)(w[6].u ? (const void *)&w[w[6].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ColorTableParameterfv:
        if (sgl_impl_glColorTableParameterfv) sgl_impl_glColorTableParameterfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_ColorTableParameteriv:
        if (sgl_impl_glColorTableParameteriv) sgl_impl_glColorTableParameteriv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_CompressedTexImage1D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexImage1D) sgl_impl_glCompressedTexImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        else if (sgl_impl_glCompressedTexImage1DARB) sgl_impl_glCompressedTexImage1DARB((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_CompressedTexImage2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexImage2D) sgl_impl_glCompressedTexImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLint)w[6].i, (GLsizei)w[7].i, (const void *)(w[8].u ? (const void *)&w[w[8].u] : NULL));
        else if (sgl_impl_glCompressedTexImage2DARB) sgl_impl_glCompressedTexImage2DARB((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLint)w[6].i, (GLsizei)w[7].i, (const void *)(w[8].u ? (const void *)&w[w[8].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_CompressedTexImage3D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexImage3D) sgl_impl_glCompressedTexImage3D((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i, (GLsizei)w[8].i, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        else if (sgl_impl_glCompressedTexImage3DARB) sgl_impl_glCompressedTexImage3DARB((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i, (GLsizei)w[8].i, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_CompressedTexSubImage1D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexSubImage1D) sgl_impl_glCompressedTexSubImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLsizei)w[6].i, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        else if (sgl_impl_glCompressedTexSubImage1DARB) sgl_impl_glCompressedTexSubImage1DARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLsizei)w[6].i, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_CompressedTexSubImage2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexSubImage2D) sgl_impl_glCompressedTexSubImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLenum)w[7].u, (GLsizei)w[8].i, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        else if (sgl_impl_glCompressedTexSubImage2DARB) sgl_impl_glCompressedTexSubImage2DARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLenum)w[7].u, (GLsizei)w[8].i, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_CompressedTexSubImage3D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glCompressedTexSubImage3D) sgl_impl_glCompressedTexSubImage3D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i, (GLenum)w[9].u, (GLsizei)w[10].i, (const void *)(w[11].u ? (const void *)&w[w[11].u] : NULL));
        else if (sgl_impl_glCompressedTexSubImage3DARB) sgl_impl_glCompressedTexSubImage3DARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i, (GLenum)w[9].u, (GLsizei)w[10].i, (const void *)(w[11].u ? (const void *)&w[w[11].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ConvolutionFilter1D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glConvolutionFilter1D) sgl_impl_glConvolutionFilter1D((GLenum)w[1].u, (GLenum)w[2].u, (GLsizei)w[3].i, (GLenum)w[4].u, (GLenum)w[5].u, (const void *)(w[6].u ? (const void *)&w[w[6].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ConvolutionFilter2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glConvolutionFilter2D) sgl_impl_glConvolutionFilter2D((GLenum)w[1].u, (GLenum)w[2].u, (GLsizei)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLenum)w[6].u, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ConvolutionParameterf:
        if (sgl_impl_glConvolutionParameterf) sgl_impl_glConvolutionParameterf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_ConvolutionParameterfv:
        if (sgl_impl_glConvolutionParameterfv) sgl_impl_glConvolutionParameterfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_ConvolutionParameteri:
        if (sgl_impl_glConvolutionParameteri) sgl_impl_glConvolutionParameteri((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_ConvolutionParameteriv:
        if (sgl_impl_glConvolutionParameteriv) sgl_impl_glConvolutionParameteriv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_CopyColorSubTable:
        if (sgl_impl_glCopyColorSubTable) sgl_impl_glCopyColorSubTable((GLenum)w[1].u, (GLsizei)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i);
        break;
    case SGL_OP_CopyColorTable:
        if (sgl_impl_glCopyColorTable) sgl_impl_glCopyColorTable((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i);
        break;
    case SGL_OP_CopyConvolutionFilter1D:
        if (sgl_impl_glCopyConvolutionFilter1D) sgl_impl_glCopyConvolutionFilter1D((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i);
        break;
    case SGL_OP_CopyConvolutionFilter2D:
        if (sgl_impl_glCopyConvolutionFilter2D) sgl_impl_glCopyConvolutionFilter2D((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i);
        break;
    case SGL_OP_CopyPixels:
        if (sgl_impl_glCopyPixels) sgl_impl_glCopyPixels((GLint)w[1].i, (GLint)w[2].i, (GLsizei)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u);
        break;
    case SGL_OP_CopyTexImage1D:
        if (sgl_impl_glCopyTexImage1D) sgl_impl_glCopyTexImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i);
        else if (sgl_impl_glCopyTexImage1DEXT) sgl_impl_glCopyTexImage1DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i);
        break;
    case SGL_OP_CopyTexImage2D:
        if (sgl_impl_glCopyTexImage2D) sgl_impl_glCopyTexImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLint)w[8].i);
        else if (sgl_impl_glCopyTexImage2DEXT) sgl_impl_glCopyTexImage2DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLenum)w[3].u, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLint)w[8].i);
        break;
    case SGL_OP_CopyTexSubImage1D:
        if (sgl_impl_glCopyTexSubImage1D) sgl_impl_glCopyTexSubImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i);
        else if (sgl_impl_glCopyTexSubImage1DEXT) sgl_impl_glCopyTexSubImage1DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i);
        break;
    case SGL_OP_CopyTexSubImage2D:
        if (sgl_impl_glCopyTexSubImage2D) sgl_impl_glCopyTexSubImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i);
        else if (sgl_impl_glCopyTexSubImage2DEXT) sgl_impl_glCopyTexSubImage2DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i);
        break;
    case SGL_OP_CopyTexSubImage3D:
        if (sgl_impl_glCopyTexSubImage3D) sgl_impl_glCopyTexSubImage3D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLint)w[7].i, (GLsizei)w[8].i, (GLsizei)w[9].i);
        else if (sgl_impl_glCopyTexSubImage3DEXT) sgl_impl_glCopyTexSubImage3DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLint)w[6].i, (GLint)w[7].i, (GLsizei)w[8].i, (GLsizei)w[9].i);
        break;
    case SGL_OP_CullFace:
        if (sgl_impl_glCullFace) sgl_impl_glCullFace((GLenum)w[1].u);
        break;
    case SGL_OP_DepthFunc:
        if (sgl_impl_glDepthFunc) sgl_impl_glDepthFunc((GLenum)w[1].u);
        break;
    case SGL_OP_DepthMask:
        if (sgl_impl_glDepthMask) sgl_impl_glDepthMask((GLboolean)w[1].u);
        break;
    case SGL_OP_DepthRange:
        if (sgl_impl_glDepthRange) sgl_impl_glDepthRange((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_Disable:
        if (sgl_impl_glDisable) sgl_impl_glDisable((GLenum)w[1].u);
        break;
    case SGL_OP_DrawBuffer:
        if (sgl_impl_glDrawBuffer) sgl_impl_glDrawBuffer((GLenum)w[1].u);
        break;
    case SGL_OP_DrawBuffers:
        if (sgl_impl_glDrawBuffers) sgl_impl_glDrawBuffers((GLsizei)w[1].i, (const GLenum *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glDrawBuffersARB) sgl_impl_glDrawBuffersARB((GLsizei)w[1].i, (const GLenum *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glDrawBuffersATI) sgl_impl_glDrawBuffersATI((GLsizei)w[1].i, (const GLenum *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_DrawPixels:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glDrawPixels) sgl_impl_glDrawPixels((GLsizei)w[1].i, (GLsizei)w[2].i, (GLenum)w[3].u, (GLenum)w[4].u, (const void *)(w[5].u ? (const void *)&w[w[5].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_EdgeFlag:
        if (sgl_impl_glEdgeFlag) sgl_impl_glEdgeFlag((GLboolean)w[1].u);
        break;
    case SGL_OP_EdgeFlagv:
        if (sgl_impl_glEdgeFlagv) sgl_impl_glEdgeFlagv((const GLboolean *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Enable:
        if (sgl_impl_glEnable) sgl_impl_glEnable((GLenum)w[1].u);
        break;
    case SGL_OP_End:
        if (sgl_impl_glEnd) sgl_impl_glEnd();
        break;
    case SGL_OP_EvalCoord1d:
        if (sgl_impl_glEvalCoord1d) sgl_impl_glEvalCoord1d((GLdouble)w[1].d);
        break;
    case SGL_OP_EvalCoord1dv:
        if (sgl_impl_glEvalCoord1dv) sgl_impl_glEvalCoord1dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_EvalCoord1f:
        if (sgl_impl_glEvalCoord1f) sgl_impl_glEvalCoord1f((GLfloat)w[1].f);
        break;
    case SGL_OP_EvalCoord1fv:
        if (sgl_impl_glEvalCoord1fv) sgl_impl_glEvalCoord1fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_EvalCoord2d:
        if (sgl_impl_glEvalCoord2d) sgl_impl_glEvalCoord2d((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_EvalCoord2dv:
        if (sgl_impl_glEvalCoord2dv) sgl_impl_glEvalCoord2dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_EvalCoord2f:
        if (sgl_impl_glEvalCoord2f) sgl_impl_glEvalCoord2f((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_EvalCoord2fv:
        if (sgl_impl_glEvalCoord2fv) sgl_impl_glEvalCoord2fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_EvalMesh1:
        if (sgl_impl_glEvalMesh1) sgl_impl_glEvalMesh1((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_EvalMesh2:
        if (sgl_impl_glEvalMesh2) sgl_impl_glEvalMesh2((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i);
        break;
    case SGL_OP_EvalPoint1:
        if (sgl_impl_glEvalPoint1) sgl_impl_glEvalPoint1((GLint)w[1].i);
        break;
    case SGL_OP_EvalPoint2:
        if (sgl_impl_glEvalPoint2) sgl_impl_glEvalPoint2((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_FogCoordd:
        if (sgl_impl_glFogCoordd) sgl_impl_glFogCoordd((GLdouble)w[1].d);
        else if (sgl_impl_glFogCoorddEXT) sgl_impl_glFogCoorddEXT((GLdouble)w[1].d);
        break;
    case SGL_OP_FogCoorddv:
        if (sgl_impl_glFogCoorddv) sgl_impl_glFogCoorddv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glFogCoorddvEXT) sgl_impl_glFogCoorddvEXT((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_FogCoordf:
        if (sgl_impl_glFogCoordf) sgl_impl_glFogCoordf((GLfloat)w[1].f);
        else if (sgl_impl_glFogCoordfEXT) sgl_impl_glFogCoordfEXT((GLfloat)w[1].f);
        break;
    case SGL_OP_FogCoordfv:
        if (sgl_impl_glFogCoordfv) sgl_impl_glFogCoordfv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glFogCoordfvEXT) sgl_impl_glFogCoordfvEXT((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Fogf:
        if (sgl_impl_glFogf) sgl_impl_glFogf((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_Fogfv:
        if (sgl_impl_glFogfv) sgl_impl_glFogfv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Fogi:
        if (sgl_impl_glFogi) sgl_impl_glFogi((GLenum)w[1].u, (GLint)w[2].i);
        break;
    case SGL_OP_Fogiv:
        if (sgl_impl_glFogiv) sgl_impl_glFogiv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_FrontFace:
        if (sgl_impl_glFrontFace) sgl_impl_glFrontFace((GLenum)w[1].u);
        break;
    case SGL_OP_Frustum:
        if (sgl_impl_glFrustum) sgl_impl_glFrustum((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d, (GLdouble)w[6].d);
        break;
    case SGL_OP_Hint:
        if (sgl_impl_glHint) sgl_impl_glHint((GLenum)w[1].u, (GLenum)w[2].u);
        break;
    case SGL_OP_Histogram:
        if (sgl_impl_glHistogram) sgl_impl_glHistogram((GLenum)w[1].u, (GLsizei)w[2].i, (GLenum)w[3].u, (GLboolean)w[4].u);
        break;
    case SGL_OP_IndexMask:
        if (sgl_impl_glIndexMask) sgl_impl_glIndexMask((GLuint)w[1].u);
        break;
    case SGL_OP_Indexd:
        if (sgl_impl_glIndexd) sgl_impl_glIndexd((GLdouble)w[1].d);
        break;
    case SGL_OP_Indexdv:
        if (sgl_impl_glIndexdv) sgl_impl_glIndexdv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Indexf:
        if (sgl_impl_glIndexf) sgl_impl_glIndexf((GLfloat)w[1].f);
        break;
    case SGL_OP_Indexfv:
        if (sgl_impl_glIndexfv) sgl_impl_glIndexfv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Indexi:
        if (sgl_impl_glIndexi) sgl_impl_glIndexi((GLint)w[1].i);
        break;
    case SGL_OP_Indexiv:
        if (sgl_impl_glIndexiv) sgl_impl_glIndexiv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Indexs:
        if (sgl_impl_glIndexs) sgl_impl_glIndexs((GLshort)w[1].i);
        break;
    case SGL_OP_Indexsv:
        if (sgl_impl_glIndexsv) sgl_impl_glIndexsv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Indexub:
        if (sgl_impl_glIndexub) sgl_impl_glIndexub((GLubyte)w[1].u);
        break;
    case SGL_OP_Indexubv:
        if (sgl_impl_glIndexubv) sgl_impl_glIndexubv((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_InitNames:
        if (sgl_impl_glInitNames) sgl_impl_glInitNames();
        break;
    case SGL_OP_LightModelf:
        if (sgl_impl_glLightModelf) sgl_impl_glLightModelf((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_LightModelfv:
        if (sgl_impl_glLightModelfv) sgl_impl_glLightModelfv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_LightModeli:
        if (sgl_impl_glLightModeli) sgl_impl_glLightModeli((GLenum)w[1].u, (GLint)w[2].i);
        break;
    case SGL_OP_LightModeliv:
        if (sgl_impl_glLightModeliv) sgl_impl_glLightModeliv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Lightf:
        if (sgl_impl_glLightf) sgl_impl_glLightf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_Lightfv:
        if (sgl_impl_glLightfv) sgl_impl_glLightfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Lighti:
        if (sgl_impl_glLighti) sgl_impl_glLighti((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_Lightiv:
        if (sgl_impl_glLightiv) sgl_impl_glLightiv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_LineStipple:
        if (sgl_impl_glLineStipple) sgl_impl_glLineStipple((GLint)w[1].i, (GLushort)w[2].u);
        break;
    case SGL_OP_LineWidth:
        if (sgl_impl_glLineWidth) sgl_impl_glLineWidth((GLfloat)w[1].f);
        break;
    case SGL_OP_ListBase:
        if (sgl_impl_glListBase) sgl_impl_glListBase((GLuint)w[1].u);
        break;
    case SGL_OP_LoadIdentity:
        if (sgl_impl_glLoadIdentity) sgl_impl_glLoadIdentity();
        break;
    case SGL_OP_LoadMatrixd:
        if (sgl_impl_glLoadMatrixd) sgl_impl_glLoadMatrixd((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_LoadMatrixf:
        if (sgl_impl_glLoadMatrixf) sgl_impl_glLoadMatrixf((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_LoadName:
        if (sgl_impl_glLoadName) sgl_impl_glLoadName((GLuint)w[1].u);
        break;
    case SGL_OP_LoadTransposeMatrixd:
        if (sgl_impl_glLoadTransposeMatrixd) sgl_impl_glLoadTransposeMatrixd((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glLoadTransposeMatrixdARB) sgl_impl_glLoadTransposeMatrixdARB((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_LoadTransposeMatrixf:
        if (sgl_impl_glLoadTransposeMatrixf) sgl_impl_glLoadTransposeMatrixf((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glLoadTransposeMatrixfARB) sgl_impl_glLoadTransposeMatrixfARB((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_LogicOp:
        if (sgl_impl_glLogicOp) sgl_impl_glLogicOp((GLenum)w[1].u);
        break;
    case SGL_OP_Map1d:
        if (sgl_impl_glMap1d) sgl_impl_glMap1d((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLint)w[4].i, (GLint)w[5].i, (const GLdouble *)(w[6].u ? (const void *)&w[w[6].u] : NULL));
        break;
    case SGL_OP_Map1f:
        if (sgl_impl_glMap1f) sgl_impl_glMap1f((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLint)w[4].i, (GLint)w[5].i, (const GLfloat *)(w[6].u ? (const void *)&w[w[6].u] : NULL));
        break;
    case SGL_OP_Map2d:
        if (sgl_impl_glMap2d) sgl_impl_glMap2d((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLint)w[4].i, (GLint)w[5].i, (GLdouble)w[6].d, (GLdouble)w[7].d, (GLint)w[8].i, (GLint)w[9].i, (const GLdouble *)(w[10].u ? (const void *)&w[w[10].u] : NULL));
        break;
    case SGL_OP_Map2f:
        if (sgl_impl_glMap2f) sgl_impl_glMap2f((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLint)w[4].i, (GLint)w[5].i, (GLfloat)w[6].f, (GLfloat)w[7].f, (GLint)w[8].i, (GLint)w[9].i, (const GLfloat *)(w[10].u ? (const void *)&w[w[10].u] : NULL));
        break;
    case SGL_OP_MapGrid1d:
        if (sgl_impl_glMapGrid1d) sgl_impl_glMapGrid1d((GLint)w[1].i, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_MapGrid1f:
        if (sgl_impl_glMapGrid1f) sgl_impl_glMapGrid1f((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_MapGrid2d:
        if (sgl_impl_glMapGrid2d) sgl_impl_glMapGrid2d((GLint)w[1].i, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLint)w[4].i, (GLdouble)w[5].d, (GLdouble)w[6].d);
        break;
    case SGL_OP_MapGrid2f:
        if (sgl_impl_glMapGrid2f) sgl_impl_glMapGrid2f((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLint)w[4].i, (GLfloat)w[5].f, (GLfloat)w[6].f);
        break;
    case SGL_OP_Materialf:
        if (sgl_impl_glMaterialf) sgl_impl_glMaterialf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_Materialfv:
        if (sgl_impl_glMaterialfv) sgl_impl_glMaterialfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Materiali:
        if (sgl_impl_glMateriali) sgl_impl_glMateriali((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_Materialiv:
        if (sgl_impl_glMaterialiv) sgl_impl_glMaterialiv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_MatrixMode:
        if (sgl_impl_glMatrixMode) sgl_impl_glMatrixMode((GLenum)w[1].u);
        break;
    case SGL_OP_Minmax:
        if (sgl_impl_glMinmax) sgl_impl_glMinmax((GLenum)w[1].u, (GLenum)w[2].u, (GLboolean)w[3].u);
        break;
    case SGL_OP_MultMatrixd:
        if (sgl_impl_glMultMatrixd) sgl_impl_glMultMatrixd((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_MultMatrixf:
        if (sgl_impl_glMultMatrixf) sgl_impl_glMultMatrixf((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_MultTransposeMatrixd:
        if (sgl_impl_glMultTransposeMatrixd) sgl_impl_glMultTransposeMatrixd((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glMultTransposeMatrixdARB) sgl_impl_glMultTransposeMatrixdARB((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_MultTransposeMatrixf:
        if (sgl_impl_glMultTransposeMatrixf) sgl_impl_glMultTransposeMatrixf((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glMultTransposeMatrixfARB) sgl_impl_glMultTransposeMatrixfARB((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord1d:
        if (sgl_impl_glMultiTexCoord1d) sgl_impl_glMultiTexCoord1d((GLenum)w[1].u, (GLdouble)w[2].d);
        else if (sgl_impl_glMultiTexCoord1dARB) sgl_impl_glMultiTexCoord1dARB((GLenum)w[1].u, (GLdouble)w[2].d);
        break;
    case SGL_OP_MultiTexCoord1dv:
        if (sgl_impl_glMultiTexCoord1dv) sgl_impl_glMultiTexCoord1dv((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord1dvARB) sgl_impl_glMultiTexCoord1dvARB((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord1f:
        if (sgl_impl_glMultiTexCoord1f) sgl_impl_glMultiTexCoord1f((GLenum)w[1].u, (GLfloat)w[2].f);
        else if (sgl_impl_glMultiTexCoord1fARB) sgl_impl_glMultiTexCoord1fARB((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_MultiTexCoord1fv:
        if (sgl_impl_glMultiTexCoord1fv) sgl_impl_glMultiTexCoord1fv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord1fvARB) sgl_impl_glMultiTexCoord1fvARB((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord1i:
        if (sgl_impl_glMultiTexCoord1i) sgl_impl_glMultiTexCoord1i((GLenum)w[1].u, (GLint)w[2].i);
        else if (sgl_impl_glMultiTexCoord1iARB) sgl_impl_glMultiTexCoord1iARB((GLenum)w[1].u, (GLint)w[2].i);
        break;
    case SGL_OP_MultiTexCoord1iv:
        if (sgl_impl_glMultiTexCoord1iv) sgl_impl_glMultiTexCoord1iv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord1ivARB) sgl_impl_glMultiTexCoord1ivARB((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord1s:
        if (sgl_impl_glMultiTexCoord1s) sgl_impl_glMultiTexCoord1s((GLenum)w[1].u, (GLshort)w[2].i);
        else if (sgl_impl_glMultiTexCoord1sARB) sgl_impl_glMultiTexCoord1sARB((GLenum)w[1].u, (GLshort)w[2].i);
        break;
    case SGL_OP_MultiTexCoord1sv:
        if (sgl_impl_glMultiTexCoord1sv) sgl_impl_glMultiTexCoord1sv((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord1svARB) sgl_impl_glMultiTexCoord1svARB((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord2d:
        if (sgl_impl_glMultiTexCoord2d) sgl_impl_glMultiTexCoord2d((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d);
        else if (sgl_impl_glMultiTexCoord2dARB) sgl_impl_glMultiTexCoord2dARB((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_MultiTexCoord2dv:
        if (sgl_impl_glMultiTexCoord2dv) sgl_impl_glMultiTexCoord2dv((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord2dvARB) sgl_impl_glMultiTexCoord2dvARB((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord2f:
        if (sgl_impl_glMultiTexCoord2f) sgl_impl_glMultiTexCoord2f((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f);
        else if (sgl_impl_glMultiTexCoord2fARB) sgl_impl_glMultiTexCoord2fARB((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_MultiTexCoord2fv:
        if (sgl_impl_glMultiTexCoord2fv) sgl_impl_glMultiTexCoord2fv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord2fvARB) sgl_impl_glMultiTexCoord2fvARB((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord2i:
        if (sgl_impl_glMultiTexCoord2i) sgl_impl_glMultiTexCoord2i((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i);
        else if (sgl_impl_glMultiTexCoord2iARB) sgl_impl_glMultiTexCoord2iARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_MultiTexCoord2iv:
        if (sgl_impl_glMultiTexCoord2iv) sgl_impl_glMultiTexCoord2iv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord2ivARB) sgl_impl_glMultiTexCoord2ivARB((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord2s:
        if (sgl_impl_glMultiTexCoord2s) sgl_impl_glMultiTexCoord2s((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i);
        else if (sgl_impl_glMultiTexCoord2sARB) sgl_impl_glMultiTexCoord2sARB((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_MultiTexCoord2sv:
        if (sgl_impl_glMultiTexCoord2sv) sgl_impl_glMultiTexCoord2sv((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord2svARB) sgl_impl_glMultiTexCoord2svARB((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord3d:
        if (sgl_impl_glMultiTexCoord3d) sgl_impl_glMultiTexCoord3d((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        else if (sgl_impl_glMultiTexCoord3dARB) sgl_impl_glMultiTexCoord3dARB((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_MultiTexCoord3dv:
        if (sgl_impl_glMultiTexCoord3dv) sgl_impl_glMultiTexCoord3dv((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord3dvARB) sgl_impl_glMultiTexCoord3dvARB((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord3f:
        if (sgl_impl_glMultiTexCoord3f) sgl_impl_glMultiTexCoord3f((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        else if (sgl_impl_glMultiTexCoord3fARB) sgl_impl_glMultiTexCoord3fARB((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_MultiTexCoord3fv:
        if (sgl_impl_glMultiTexCoord3fv) sgl_impl_glMultiTexCoord3fv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord3fvARB) sgl_impl_glMultiTexCoord3fvARB((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord3i:
        if (sgl_impl_glMultiTexCoord3i) sgl_impl_glMultiTexCoord3i((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        else if (sgl_impl_glMultiTexCoord3iARB) sgl_impl_glMultiTexCoord3iARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_MultiTexCoord3iv:
        if (sgl_impl_glMultiTexCoord3iv) sgl_impl_glMultiTexCoord3iv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord3ivARB) sgl_impl_glMultiTexCoord3ivARB((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord3s:
        if (sgl_impl_glMultiTexCoord3s) sgl_impl_glMultiTexCoord3s((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        else if (sgl_impl_glMultiTexCoord3sARB) sgl_impl_glMultiTexCoord3sARB((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_MultiTexCoord3sv:
        if (sgl_impl_glMultiTexCoord3sv) sgl_impl_glMultiTexCoord3sv((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord3svARB) sgl_impl_glMultiTexCoord3svARB((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord4d:
        if (sgl_impl_glMultiTexCoord4d) sgl_impl_glMultiTexCoord4d((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d);
        else if (sgl_impl_glMultiTexCoord4dARB) sgl_impl_glMultiTexCoord4dARB((GLenum)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d);
        break;
    case SGL_OP_MultiTexCoord4dv:
        if (sgl_impl_glMultiTexCoord4dv) sgl_impl_glMultiTexCoord4dv((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord4dvARB) sgl_impl_glMultiTexCoord4dvARB((GLenum)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord4f:
        if (sgl_impl_glMultiTexCoord4f) sgl_impl_glMultiTexCoord4f((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        else if (sgl_impl_glMultiTexCoord4fARB) sgl_impl_glMultiTexCoord4fARB((GLenum)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        break;
    case SGL_OP_MultiTexCoord4fv:
        if (sgl_impl_glMultiTexCoord4fv) sgl_impl_glMultiTexCoord4fv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord4fvARB) sgl_impl_glMultiTexCoord4fvARB((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord4i:
        if (sgl_impl_glMultiTexCoord4i) sgl_impl_glMultiTexCoord4i((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i);
        else if (sgl_impl_glMultiTexCoord4iARB) sgl_impl_glMultiTexCoord4iARB((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i);
        break;
    case SGL_OP_MultiTexCoord4iv:
        if (sgl_impl_glMultiTexCoord4iv) sgl_impl_glMultiTexCoord4iv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord4ivARB) sgl_impl_glMultiTexCoord4ivARB((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_MultiTexCoord4s:
        if (sgl_impl_glMultiTexCoord4s) sgl_impl_glMultiTexCoord4s((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i, (GLshort)w[5].i);
        else if (sgl_impl_glMultiTexCoord4sARB) sgl_impl_glMultiTexCoord4sARB((GLenum)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i, (GLshort)w[5].i);
        break;
    case SGL_OP_MultiTexCoord4sv:
        if (sgl_impl_glMultiTexCoord4sv) sgl_impl_glMultiTexCoord4sv((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glMultiTexCoord4svARB) sgl_impl_glMultiTexCoord4svARB((GLenum)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Normal3b:
        if (sgl_impl_glNormal3b) sgl_impl_glNormal3b((GLbyte)w[1].i, (GLbyte)w[2].i, (GLbyte)w[3].i);
        break;
    case SGL_OP_Normal3bv:
        if (sgl_impl_glNormal3bv) sgl_impl_glNormal3bv((const GLbyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Normal3d:
        if (sgl_impl_glNormal3d) sgl_impl_glNormal3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_Normal3dv:
        if (sgl_impl_glNormal3dv) sgl_impl_glNormal3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Normal3f:
        if (sgl_impl_glNormal3f) sgl_impl_glNormal3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Normal3fv:
        if (sgl_impl_glNormal3fv) sgl_impl_glNormal3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Normal3i:
        if (sgl_impl_glNormal3i) sgl_impl_glNormal3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_Normal3iv:
        if (sgl_impl_glNormal3iv) sgl_impl_glNormal3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Normal3s:
        if (sgl_impl_glNormal3s) sgl_impl_glNormal3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_Normal3sv:
        if (sgl_impl_glNormal3sv) sgl_impl_glNormal3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Ortho:
        if (sgl_impl_glOrtho) sgl_impl_glOrtho((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d, (GLdouble)w[6].d);
        break;
    case SGL_OP_PassThrough:
        if (sgl_impl_glPassThrough) sgl_impl_glPassThrough((GLfloat)w[1].f);
        break;
    case SGL_OP_PixelMapfv:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glPixelMapfv) sgl_impl_glPixelMapfv((GLenum)w[1].u, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_PixelMapuiv:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glPixelMapuiv) sgl_impl_glPixelMapuiv((GLenum)w[1].u, (GLsizei)w[2].i, (const GLuint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_PixelMapusv:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glPixelMapusv) sgl_impl_glPixelMapusv((GLenum)w[1].u, (GLsizei)w[2].i, (const GLushort *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_PixelTransferf:
        if (sgl_impl_glPixelTransferf) sgl_impl_glPixelTransferf((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_PixelTransferi:
        if (sgl_impl_glPixelTransferi) sgl_impl_glPixelTransferi((GLenum)w[1].u, (GLint)w[2].i);
        break;
    case SGL_OP_PixelZoom:
        if (sgl_impl_glPixelZoom) sgl_impl_glPixelZoom((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_PointParameterf:
        if (sgl_impl_glPointParameterf) sgl_impl_glPointParameterf((GLenum)w[1].u, (GLfloat)w[2].f);
        else if (sgl_impl_glPointParameterfARB) sgl_impl_glPointParameterfARB((GLenum)w[1].u, (GLfloat)w[2].f);
        else if (sgl_impl_glPointParameterfEXT) sgl_impl_glPointParameterfEXT((GLenum)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_PointParameterfv:
        if (sgl_impl_glPointParameterfv) sgl_impl_glPointParameterfv((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glPointParameterfvARB) sgl_impl_glPointParameterfvARB((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glPointParameterfvEXT) sgl_impl_glPointParameterfvEXT((GLenum)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_PointParameteri:
        if (sgl_impl_glPointParameteri) sgl_impl_glPointParameteri((GLenum)w[1].u, (GLint)w[2].i);
        break;
    case SGL_OP_PointParameteriv:
        if (sgl_impl_glPointParameteriv) sgl_impl_glPointParameteriv((GLenum)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_PointSize:
        if (sgl_impl_glPointSize) sgl_impl_glPointSize((GLfloat)w[1].f);
        break;
    case SGL_OP_PolygonMode:
        if (sgl_impl_glPolygonMode) sgl_impl_glPolygonMode((GLenum)w[1].u, (GLenum)w[2].u);
        break;
    case SGL_OP_PolygonOffset:
        if (sgl_impl_glPolygonOffset) sgl_impl_glPolygonOffset((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_PolygonStipple:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glPolygonStipple) sgl_impl_glPolygonStipple((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_PopAttrib:
        if (sgl_impl_glPopAttrib) sgl_impl_glPopAttrib();
        break;
    case SGL_OP_PopMatrix:
        if (sgl_impl_glPopMatrix) sgl_impl_glPopMatrix();
        break;
    case SGL_OP_PopName:
        if (sgl_impl_glPopName) sgl_impl_glPopName();
        break;
    case SGL_OP_PrioritizeTextures:
        if (sgl_impl_glPrioritizeTextures) sgl_impl_glPrioritizeTextures((GLsizei)w[1].i, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL), (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glPrioritizeTexturesEXT) sgl_impl_glPrioritizeTexturesEXT((GLsizei)w[1].i, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL), (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_PushAttrib:
        if (sgl_impl_glPushAttrib) sgl_impl_glPushAttrib((GLbitfield)w[1].u);
        break;
    case SGL_OP_PushMatrix:
        if (sgl_impl_glPushMatrix) sgl_impl_glPushMatrix();
        break;
    case SGL_OP_PushName:
        if (sgl_impl_glPushName) sgl_impl_glPushName((GLuint)w[1].u);
        break;
    case SGL_OP_RasterPos2d:
        if (sgl_impl_glRasterPos2d) sgl_impl_glRasterPos2d((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_RasterPos2dv:
        if (sgl_impl_glRasterPos2dv) sgl_impl_glRasterPos2dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos2f:
        if (sgl_impl_glRasterPos2f) sgl_impl_glRasterPos2f((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_RasterPos2fv:
        if (sgl_impl_glRasterPos2fv) sgl_impl_glRasterPos2fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos2i:
        if (sgl_impl_glRasterPos2i) sgl_impl_glRasterPos2i((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_RasterPos2iv:
        if (sgl_impl_glRasterPos2iv) sgl_impl_glRasterPos2iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos2s:
        if (sgl_impl_glRasterPos2s) sgl_impl_glRasterPos2s((GLshort)w[1].i, (GLshort)w[2].i);
        break;
    case SGL_OP_RasterPos2sv:
        if (sgl_impl_glRasterPos2sv) sgl_impl_glRasterPos2sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos3d:
        if (sgl_impl_glRasterPos3d) sgl_impl_glRasterPos3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_RasterPos3dv:
        if (sgl_impl_glRasterPos3dv) sgl_impl_glRasterPos3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos3f:
        if (sgl_impl_glRasterPos3f) sgl_impl_glRasterPos3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_RasterPos3fv:
        if (sgl_impl_glRasterPos3fv) sgl_impl_glRasterPos3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos3i:
        if (sgl_impl_glRasterPos3i) sgl_impl_glRasterPos3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_RasterPos3iv:
        if (sgl_impl_glRasterPos3iv) sgl_impl_glRasterPos3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos3s:
        if (sgl_impl_glRasterPos3s) sgl_impl_glRasterPos3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_RasterPos3sv:
        if (sgl_impl_glRasterPos3sv) sgl_impl_glRasterPos3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos4d:
        if (sgl_impl_glRasterPos4d) sgl_impl_glRasterPos4d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_RasterPos4dv:
        if (sgl_impl_glRasterPos4dv) sgl_impl_glRasterPos4dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos4f:
        if (sgl_impl_glRasterPos4f) sgl_impl_glRasterPos4f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_RasterPos4fv:
        if (sgl_impl_glRasterPos4fv) sgl_impl_glRasterPos4fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos4i:
        if (sgl_impl_glRasterPos4i) sgl_impl_glRasterPos4i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_RasterPos4iv:
        if (sgl_impl_glRasterPos4iv) sgl_impl_glRasterPos4iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_RasterPos4s:
        if (sgl_impl_glRasterPos4s) sgl_impl_glRasterPos4s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_RasterPos4sv:
        if (sgl_impl_glRasterPos4sv) sgl_impl_glRasterPos4sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_ReadBuffer:
        if (sgl_impl_glReadBuffer) sgl_impl_glReadBuffer((GLenum)w[1].u);
        break;
    case SGL_OP_Rectd:
        if (sgl_impl_glRectd) sgl_impl_glRectd((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_Rectdv:
        if (sgl_impl_glRectdv) sgl_impl_glRectdv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL), (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Rectf:
        if (sgl_impl_glRectf) sgl_impl_glRectf((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_Rectfv:
        if (sgl_impl_glRectfv) sgl_impl_glRectfv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL), (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Recti:
        if (sgl_impl_glRecti) sgl_impl_glRecti((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_Rectiv:
        if (sgl_impl_glRectiv) sgl_impl_glRectiv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL), (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Rects:
        if (sgl_impl_glRects) sgl_impl_glRects((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_Rectsv:
        if (sgl_impl_glRectsv) sgl_impl_glRectsv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL), (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_ResetHistogram:
        if (sgl_impl_glResetHistogram) sgl_impl_glResetHistogram((GLenum)w[1].u);
        break;
    case SGL_OP_ResetMinmax:
        if (sgl_impl_glResetMinmax) sgl_impl_glResetMinmax((GLenum)w[1].u);
        break;
    case SGL_OP_Rotated:
        if (sgl_impl_glRotated) sgl_impl_glRotated((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_Rotatef:
        if (sgl_impl_glRotatef) sgl_impl_glRotatef((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_SampleCoverage:
        if (sgl_impl_glSampleCoverage) sgl_impl_glSampleCoverage((GLfloat)w[1].f, (GLboolean)w[2].u);
        else if (sgl_impl_glSampleCoverageARB) sgl_impl_glSampleCoverageARB((GLfloat)w[1].f, (GLboolean)w[2].u);
        break;
    case SGL_OP_Scaled:
        if (sgl_impl_glScaled) sgl_impl_glScaled((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_Scalef:
        if (sgl_impl_glScalef) sgl_impl_glScalef((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Scissor:
        if (sgl_impl_glScissor) sgl_impl_glScissor((GLint)w[1].i, (GLint)w[2].i, (GLsizei)w[3].i, (GLsizei)w[4].i);
        break;
    case SGL_OP_SecondaryColor3b:
        if (sgl_impl_glSecondaryColor3b) sgl_impl_glSecondaryColor3b((GLbyte)w[1].i, (GLbyte)w[2].i, (GLbyte)w[3].i);
        else if (sgl_impl_glSecondaryColor3bEXT) sgl_impl_glSecondaryColor3bEXT((GLbyte)w[1].i, (GLbyte)w[2].i, (GLbyte)w[3].i);
        break;
    case SGL_OP_SecondaryColor3bv:
        if (sgl_impl_glSecondaryColor3bv) sgl_impl_glSecondaryColor3bv((const GLbyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3bvEXT) sgl_impl_glSecondaryColor3bvEXT((const GLbyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3d:
        if (sgl_impl_glSecondaryColor3d) sgl_impl_glSecondaryColor3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        else if (sgl_impl_glSecondaryColor3dEXT) sgl_impl_glSecondaryColor3dEXT((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_SecondaryColor3dv:
        if (sgl_impl_glSecondaryColor3dv) sgl_impl_glSecondaryColor3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3dvEXT) sgl_impl_glSecondaryColor3dvEXT((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3f:
        if (sgl_impl_glSecondaryColor3f) sgl_impl_glSecondaryColor3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        else if (sgl_impl_glSecondaryColor3fEXT) sgl_impl_glSecondaryColor3fEXT((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_SecondaryColor3fv:
        if (sgl_impl_glSecondaryColor3fv) sgl_impl_glSecondaryColor3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3fvEXT) sgl_impl_glSecondaryColor3fvEXT((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3i:
        if (sgl_impl_glSecondaryColor3i) sgl_impl_glSecondaryColor3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        else if (sgl_impl_glSecondaryColor3iEXT) sgl_impl_glSecondaryColor3iEXT((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_SecondaryColor3iv:
        if (sgl_impl_glSecondaryColor3iv) sgl_impl_glSecondaryColor3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3ivEXT) sgl_impl_glSecondaryColor3ivEXT((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3s:
        if (sgl_impl_glSecondaryColor3s) sgl_impl_glSecondaryColor3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        else if (sgl_impl_glSecondaryColor3sEXT) sgl_impl_glSecondaryColor3sEXT((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_SecondaryColor3sv:
        if (sgl_impl_glSecondaryColor3sv) sgl_impl_glSecondaryColor3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3svEXT) sgl_impl_glSecondaryColor3svEXT((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3ub:
        if (sgl_impl_glSecondaryColor3ub) sgl_impl_glSecondaryColor3ub((GLubyte)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u);
        else if (sgl_impl_glSecondaryColor3ubEXT) sgl_impl_glSecondaryColor3ubEXT((GLubyte)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u);
        break;
    case SGL_OP_SecondaryColor3ubv:
        if (sgl_impl_glSecondaryColor3ubv) sgl_impl_glSecondaryColor3ubv((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3ubvEXT) sgl_impl_glSecondaryColor3ubvEXT((const GLubyte *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3ui:
        if (sgl_impl_glSecondaryColor3ui) sgl_impl_glSecondaryColor3ui((GLuint)w[1].u, (GLuint)w[2].u, (GLuint)w[3].u);
        else if (sgl_impl_glSecondaryColor3uiEXT) sgl_impl_glSecondaryColor3uiEXT((GLuint)w[1].u, (GLuint)w[2].u, (GLuint)w[3].u);
        break;
    case SGL_OP_SecondaryColor3uiv:
        if (sgl_impl_glSecondaryColor3uiv) sgl_impl_glSecondaryColor3uiv((const GLuint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3uivEXT) sgl_impl_glSecondaryColor3uivEXT((const GLuint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SecondaryColor3us:
        if (sgl_impl_glSecondaryColor3us) sgl_impl_glSecondaryColor3us((GLushort)w[1].u, (GLushort)w[2].u, (GLushort)w[3].u);
        else if (sgl_impl_glSecondaryColor3usEXT) sgl_impl_glSecondaryColor3usEXT((GLushort)w[1].u, (GLushort)w[2].u, (GLushort)w[3].u);
        break;
    case SGL_OP_SecondaryColor3usv:
        if (sgl_impl_glSecondaryColor3usv) sgl_impl_glSecondaryColor3usv((const GLushort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glSecondaryColor3usvEXT) sgl_impl_glSecondaryColor3usvEXT((const GLushort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_SeparableFilter2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glSeparableFilter2D) sgl_impl_glSeparableFilter2D((GLenum)w[1].u, (GLenum)w[2].u, (GLsizei)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLenum)w[6].u, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL), (const void *)(w[8].u ? (const void *)&w[w[8].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_ShadeModel:
        if (sgl_impl_glShadeModel) sgl_impl_glShadeModel((GLenum)w[1].u);
        break;
    case SGL_OP_StencilFunc:
        if (sgl_impl_glStencilFunc) sgl_impl_glStencilFunc((GLenum)w[1].u, (GLint)w[2].i, (GLuint)w[3].u);
        break;
    case SGL_OP_StencilFuncSeparate:
        if (sgl_impl_glStencilFuncSeparate) sgl_impl_glStencilFuncSeparate((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i, (GLuint)w[4].u);
        break;
    case SGL_OP_StencilFuncSeparateATI:
        if (sgl_impl_glStencilFuncSeparateATI) sgl_impl_glStencilFuncSeparateATI((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i, (GLuint)w[4].u);
        break;
    case SGL_OP_StencilMask:
        if (sgl_impl_glStencilMask) sgl_impl_glStencilMask((GLuint)w[1].u);
        break;
    case SGL_OP_StencilMaskSeparate:
        if (sgl_impl_glStencilMaskSeparate) sgl_impl_glStencilMaskSeparate((GLenum)w[1].u, (GLuint)w[2].u);
        break;
    case SGL_OP_StencilOp:
        if (sgl_impl_glStencilOp) sgl_impl_glStencilOp((GLenum)w[1].u, (GLenum)w[2].u, (GLenum)w[3].u);
        break;
    case SGL_OP_StencilOpSeparate:
        if (sgl_impl_glStencilOpSeparate) sgl_impl_glStencilOpSeparate((GLenum)w[1].u, (GLenum)w[2].u, (GLenum)w[3].u, (GLenum)w[4].u);
        else if (sgl_impl_glStencilOpSeparateATI) sgl_impl_glStencilOpSeparateATI((GLenum)w[1].u, (GLenum)w[2].u, (GLenum)w[3].u, (GLenum)w[4].u);
        break;
    case SGL_OP_TexCoord1d:
        if (sgl_impl_glTexCoord1d) sgl_impl_glTexCoord1d((GLdouble)w[1].d);
        break;
    case SGL_OP_TexCoord1dv:
        if (sgl_impl_glTexCoord1dv) sgl_impl_glTexCoord1dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord1f:
        if (sgl_impl_glTexCoord1f) sgl_impl_glTexCoord1f((GLfloat)w[1].f);
        break;
    case SGL_OP_TexCoord1fv:
        if (sgl_impl_glTexCoord1fv) sgl_impl_glTexCoord1fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord1i:
        if (sgl_impl_glTexCoord1i) sgl_impl_glTexCoord1i((GLint)w[1].i);
        break;
    case SGL_OP_TexCoord1iv:
        if (sgl_impl_glTexCoord1iv) sgl_impl_glTexCoord1iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord1s:
        if (sgl_impl_glTexCoord1s) sgl_impl_glTexCoord1s((GLshort)w[1].i);
        break;
    case SGL_OP_TexCoord1sv:
        if (sgl_impl_glTexCoord1sv) sgl_impl_glTexCoord1sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord2d:
        if (sgl_impl_glTexCoord2d) sgl_impl_glTexCoord2d((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_TexCoord2dv:
        if (sgl_impl_glTexCoord2dv) sgl_impl_glTexCoord2dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord2f:
        if (sgl_impl_glTexCoord2f) sgl_impl_glTexCoord2f((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_TexCoord2fv:
        if (sgl_impl_glTexCoord2fv) sgl_impl_glTexCoord2fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord2i:
        if (sgl_impl_glTexCoord2i) sgl_impl_glTexCoord2i((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_TexCoord2iv:
        if (sgl_impl_glTexCoord2iv) sgl_impl_glTexCoord2iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord2s:
        if (sgl_impl_glTexCoord2s) sgl_impl_glTexCoord2s((GLshort)w[1].i, (GLshort)w[2].i);
        break;
    case SGL_OP_TexCoord2sv:
        if (sgl_impl_glTexCoord2sv) sgl_impl_glTexCoord2sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord3d:
        if (sgl_impl_glTexCoord3d) sgl_impl_glTexCoord3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_TexCoord3dv:
        if (sgl_impl_glTexCoord3dv) sgl_impl_glTexCoord3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord3f:
        if (sgl_impl_glTexCoord3f) sgl_impl_glTexCoord3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_TexCoord3fv:
        if (sgl_impl_glTexCoord3fv) sgl_impl_glTexCoord3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord3i:
        if (sgl_impl_glTexCoord3i) sgl_impl_glTexCoord3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_TexCoord3iv:
        if (sgl_impl_glTexCoord3iv) sgl_impl_glTexCoord3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord3s:
        if (sgl_impl_glTexCoord3s) sgl_impl_glTexCoord3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_TexCoord3sv:
        if (sgl_impl_glTexCoord3sv) sgl_impl_glTexCoord3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord4d:
        if (sgl_impl_glTexCoord4d) sgl_impl_glTexCoord4d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_TexCoord4dv:
        if (sgl_impl_glTexCoord4dv) sgl_impl_glTexCoord4dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord4f:
        if (sgl_impl_glTexCoord4f) sgl_impl_glTexCoord4f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_TexCoord4fv:
        if (sgl_impl_glTexCoord4fv) sgl_impl_glTexCoord4fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord4i:
        if (sgl_impl_glTexCoord4i) sgl_impl_glTexCoord4i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_TexCoord4iv:
        if (sgl_impl_glTexCoord4iv) sgl_impl_glTexCoord4iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexCoord4s:
        if (sgl_impl_glTexCoord4s) sgl_impl_glTexCoord4s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_TexCoord4sv:
        if (sgl_impl_glTexCoord4sv) sgl_impl_glTexCoord4sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_TexEnvf:
        if (sgl_impl_glTexEnvf) sgl_impl_glTexEnvf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_TexEnvfv:
        if (sgl_impl_glTexEnvfv) sgl_impl_glTexEnvfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexEnvi:
        if (sgl_impl_glTexEnvi) sgl_impl_glTexEnvi((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_TexEnviv:
        if (sgl_impl_glTexEnviv) sgl_impl_glTexEnviv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexGend:
        if (sgl_impl_glTexGend) sgl_impl_glTexGend((GLenum)w[1].u, (GLenum)w[2].u, (GLdouble)w[3].d);
        break;
    case SGL_OP_TexGendv:
        if (sgl_impl_glTexGendv) sgl_impl_glTexGendv((GLenum)w[1].u, (GLenum)w[2].u, (const GLdouble *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexGenf:
        if (sgl_impl_glTexGenf) sgl_impl_glTexGenf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_TexGenfv:
        if (sgl_impl_glTexGenfv) sgl_impl_glTexGenfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexGeni:
        if (sgl_impl_glTexGeni) sgl_impl_glTexGeni((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_TexGeniv:
        if (sgl_impl_glTexGeniv) sgl_impl_glTexGeniv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexImage1D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexImage1D) sgl_impl_glTexImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLint)w[5].i, (GLenum)w[6].u, (GLenum)w[7].u, (const void *)(w[8].u ? (const void *)&w[w[8].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_TexImage2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexImage2D) sgl_impl_glTexImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLint)w[6].i, (GLenum)w[7].u, (GLenum)w[8].u, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_TexImage3D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexImage3D) sgl_impl_glTexImage3D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i, (GLenum)w[8].u, (GLenum)w[9].u, (const void *)(w[10].u ? (const void *)&w[w[10].u] : NULL));
        else if (sgl_impl_glTexImage3DEXT) sgl_impl_glTexImage3DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLint)w[7].i, (GLenum)w[8].u, (GLenum)w[9].u, (const void *)(w[10].u ? (const void *)&w[w[10].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_TexParameterf:
        if (sgl_impl_glTexParameterf) sgl_impl_glTexParameterf((GLenum)w[1].u, (GLenum)w[2].u, (GLfloat)w[3].f);
        break;
    case SGL_OP_TexParameterfv:
        if (sgl_impl_glTexParameterfv) sgl_impl_glTexParameterfv((GLenum)w[1].u, (GLenum)w[2].u, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexParameteri:
        if (sgl_impl_glTexParameteri) sgl_impl_glTexParameteri((GLenum)w[1].u, (GLenum)w[2].u, (GLint)w[3].i);
        break;
    case SGL_OP_TexParameteriv:
        if (sgl_impl_glTexParameteriv) sgl_impl_glTexParameteriv((GLenum)w[1].u, (GLenum)w[2].u, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_TexSubImage1D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexSubImage1D) sgl_impl_glTexSubImage1D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLenum)w[6].u, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        else if (sgl_impl_glTexSubImage1DEXT) sgl_impl_glTexSubImage1DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLsizei)w[4].i, (GLenum)w[5].u, (GLenum)w[6].u, (const void *)(w[7].u ? (const void *)&w[w[7].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_TexSubImage2D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexSubImage2D) sgl_impl_glTexSubImage2D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLenum)w[7].u, (GLenum)w[8].u, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        else if (sgl_impl_glTexSubImage2DEXT) sgl_impl_glTexSubImage2DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLsizei)w[5].i, (GLsizei)w[6].i, (GLenum)w[7].u, (GLenum)w[8].u, (const void *)(w[9].u ? (const void *)&w[w[9].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_TexSubImage3D:
        sgl_dlist_unpack_default(ctx, &saved);
        if (sgl_impl_glTexSubImage3D) sgl_impl_glTexSubImage3D((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i, (GLenum)w[9].u, (GLenum)w[10].u, (const void *)(w[11].u ? (const void *)&w[w[11].u] : NULL));
        else if (sgl_impl_glTexSubImage3DEXT) sgl_impl_glTexSubImage3DEXT((GLenum)w[1].u, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i, (GLsizei)w[6].i, (GLsizei)w[7].i, (GLsizei)w[8].i, (GLenum)w[9].u, (GLenum)w[10].u, (const void *)(w[11].u ? (const void *)&w[w[11].u] : NULL));
        sgl_dlist_unpack_restore(ctx, &saved);
        break;
    case SGL_OP_Translated:
        if (sgl_impl_glTranslated) sgl_impl_glTranslated((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_Translatef:
        if (sgl_impl_glTranslatef) sgl_impl_glTranslatef((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Uniform1f:
        if (sgl_impl_glUniform1f) sgl_impl_glUniform1f((GLint)w[1].i, (GLfloat)w[2].f);
        else if (sgl_impl_glUniform1fARB) sgl_impl_glUniform1fARB((GLint)w[1].i, (GLfloat)w[2].f);
        break;
    case SGL_OP_Uniform1fv:
        if (sgl_impl_glUniform1fv) sgl_impl_glUniform1fv((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform1fvARB) sgl_impl_glUniform1fvARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform1i:
        if (sgl_impl_glUniform1i) sgl_impl_glUniform1i((GLint)w[1].i, (GLint)w[2].i);
        else if (sgl_impl_glUniform1iARB) sgl_impl_glUniform1iARB((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_Uniform1iv:
        if (sgl_impl_glUniform1iv) sgl_impl_glUniform1iv((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform1ivARB) sgl_impl_glUniform1ivARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform2f:
        if (sgl_impl_glUniform2f) sgl_impl_glUniform2f((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f);
        else if (sgl_impl_glUniform2fARB) sgl_impl_glUniform2fARB((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Uniform2fv:
        if (sgl_impl_glUniform2fv) sgl_impl_glUniform2fv((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform2fvARB) sgl_impl_glUniform2fvARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform2i:
        if (sgl_impl_glUniform2i) sgl_impl_glUniform2i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        else if (sgl_impl_glUniform2iARB) sgl_impl_glUniform2iARB((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_Uniform2iv:
        if (sgl_impl_glUniform2iv) sgl_impl_glUniform2iv((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform2ivARB) sgl_impl_glUniform2ivARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform3f:
        if (sgl_impl_glUniform3f) sgl_impl_glUniform3f((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        else if (sgl_impl_glUniform3fARB) sgl_impl_glUniform3fARB((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_Uniform3fv:
        if (sgl_impl_glUniform3fv) sgl_impl_glUniform3fv((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform3fvARB) sgl_impl_glUniform3fvARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform3i:
        if (sgl_impl_glUniform3i) sgl_impl_glUniform3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        else if (sgl_impl_glUniform3iARB) sgl_impl_glUniform3iARB((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_Uniform3iv:
        if (sgl_impl_glUniform3iv) sgl_impl_glUniform3iv((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform3ivARB) sgl_impl_glUniform3ivARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform4f:
        if (sgl_impl_glUniform4f) sgl_impl_glUniform4f((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        else if (sgl_impl_glUniform4fARB) sgl_impl_glUniform4fARB((GLint)w[1].i, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        break;
    case SGL_OP_Uniform4fv:
        if (sgl_impl_glUniform4fv) sgl_impl_glUniform4fv((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform4fvARB) sgl_impl_glUniform4fvARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLfloat *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_Uniform4i:
        if (sgl_impl_glUniform4i) sgl_impl_glUniform4i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i);
        else if (sgl_impl_glUniform4iARB) sgl_impl_glUniform4iARB((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i, (GLint)w[5].i);
        break;
    case SGL_OP_Uniform4iv:
        if (sgl_impl_glUniform4iv) sgl_impl_glUniform4iv((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        else if (sgl_impl_glUniform4ivARB) sgl_impl_glUniform4ivARB((GLint)w[1].i, (GLsizei)w[2].i, (const GLint *)(w[3].u ? (const void *)&w[w[3].u] : NULL));
        break;
    case SGL_OP_UniformMatrix2fv:
        if (sgl_impl_glUniformMatrix2fv) sgl_impl_glUniformMatrix2fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        else if (sgl_impl_glUniformMatrix2fvARB) sgl_impl_glUniformMatrix2fvARB((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix2x3fv:
        if (sgl_impl_glUniformMatrix2x3fv) sgl_impl_glUniformMatrix2x3fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix2x4fv:
        if (sgl_impl_glUniformMatrix2x4fv) sgl_impl_glUniformMatrix2x4fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix3fv:
        if (sgl_impl_glUniformMatrix3fv) sgl_impl_glUniformMatrix3fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        else if (sgl_impl_glUniformMatrix3fvARB) sgl_impl_glUniformMatrix3fvARB((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix3x2fv:
        if (sgl_impl_glUniformMatrix3x2fv) sgl_impl_glUniformMatrix3x2fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix3x4fv:
        if (sgl_impl_glUniformMatrix3x4fv) sgl_impl_glUniformMatrix3x4fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix4fv:
        if (sgl_impl_glUniformMatrix4fv) sgl_impl_glUniformMatrix4fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        else if (sgl_impl_glUniformMatrix4fvARB) sgl_impl_glUniformMatrix4fvARB((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix4x2fv:
        if (sgl_impl_glUniformMatrix4x2fv) sgl_impl_glUniformMatrix4x2fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UniformMatrix4x3fv:
        if (sgl_impl_glUniformMatrix4x3fv) sgl_impl_glUniformMatrix4x3fv((GLint)w[1].i, (GLsizei)w[2].i, (GLboolean)w[3].u, (const GLfloat *)(w[4].u ? (const void *)&w[w[4].u] : NULL));
        break;
    case SGL_OP_UseProgram:
        if (sgl_impl_glUseProgram) sgl_impl_glUseProgram((GLuint)w[1].u);
        else if (sgl_impl_glUseProgramObjectARB) sgl_impl_glUseProgramObjectARB((GLuint)w[1].u);
        break;
    case SGL_OP_Vertex2d:
        if (sgl_impl_glVertex2d) sgl_impl_glVertex2d((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_Vertex2dv:
        if (sgl_impl_glVertex2dv) sgl_impl_glVertex2dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex2f:
        if (sgl_impl_glVertex2f) sgl_impl_glVertex2f((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_Vertex2fv:
        if (sgl_impl_glVertex2fv) sgl_impl_glVertex2fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex2i:
        if (sgl_impl_glVertex2i) sgl_impl_glVertex2i((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_Vertex2iv:
        if (sgl_impl_glVertex2iv) sgl_impl_glVertex2iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex2s:
        if (sgl_impl_glVertex2s) sgl_impl_glVertex2s((GLshort)w[1].i, (GLshort)w[2].i);
        break;
    case SGL_OP_Vertex2sv:
        if (sgl_impl_glVertex2sv) sgl_impl_glVertex2sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex3d:
        if (sgl_impl_glVertex3d) sgl_impl_glVertex3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_Vertex3dv:
        if (sgl_impl_glVertex3dv) sgl_impl_glVertex3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex3f:
        if (sgl_impl_glVertex3f) sgl_impl_glVertex3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_Vertex3fv:
        if (sgl_impl_glVertex3fv) sgl_impl_glVertex3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex3i:
        if (sgl_impl_glVertex3i) sgl_impl_glVertex3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_Vertex3iv:
        if (sgl_impl_glVertex3iv) sgl_impl_glVertex3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex3s:
        if (sgl_impl_glVertex3s) sgl_impl_glVertex3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_Vertex3sv:
        if (sgl_impl_glVertex3sv) sgl_impl_glVertex3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex4d:
        if (sgl_impl_glVertex4d) sgl_impl_glVertex4d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_Vertex4dv:
        if (sgl_impl_glVertex4dv) sgl_impl_glVertex4dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex4f:
        if (sgl_impl_glVertex4f) sgl_impl_glVertex4f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_Vertex4fv:
        if (sgl_impl_glVertex4fv) sgl_impl_glVertex4fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex4i:
        if (sgl_impl_glVertex4i) sgl_impl_glVertex4i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i, (GLint)w[4].i);
        break;
    case SGL_OP_Vertex4iv:
        if (sgl_impl_glVertex4iv) sgl_impl_glVertex4iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_Vertex4s:
        if (sgl_impl_glVertex4s) sgl_impl_glVertex4s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_Vertex4sv:
        if (sgl_impl_glVertex4sv) sgl_impl_glVertex4sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_VertexAttrib1d:
        if (sgl_impl_glVertexAttrib1d) sgl_impl_glVertexAttrib1d((GLuint)w[1].u, (GLdouble)w[2].d);
        else if (sgl_impl_glVertexAttrib1dARB) sgl_impl_glVertexAttrib1dARB((GLuint)w[1].u, (GLdouble)w[2].d);
        break;
    case SGL_OP_VertexAttrib1dv:
        if (sgl_impl_glVertexAttrib1dv) sgl_impl_glVertexAttrib1dv((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib1dvARB) sgl_impl_glVertexAttrib1dvARB((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib1f:
        if (sgl_impl_glVertexAttrib1f) sgl_impl_glVertexAttrib1f((GLuint)w[1].u, (GLfloat)w[2].f);
        else if (sgl_impl_glVertexAttrib1fARB) sgl_impl_glVertexAttrib1fARB((GLuint)w[1].u, (GLfloat)w[2].f);
        break;
    case SGL_OP_VertexAttrib1fv:
        if (sgl_impl_glVertexAttrib1fv) sgl_impl_glVertexAttrib1fv((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib1fvARB) sgl_impl_glVertexAttrib1fvARB((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib1s:
        if (sgl_impl_glVertexAttrib1s) sgl_impl_glVertexAttrib1s((GLuint)w[1].u, (GLshort)w[2].i);
        else if (sgl_impl_glVertexAttrib1sARB) sgl_impl_glVertexAttrib1sARB((GLuint)w[1].u, (GLshort)w[2].i);
        break;
    case SGL_OP_VertexAttrib1sv:
        if (sgl_impl_glVertexAttrib1sv) sgl_impl_glVertexAttrib1sv((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib1svARB) sgl_impl_glVertexAttrib1svARB((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib2d:
        if (sgl_impl_glVertexAttrib2d) sgl_impl_glVertexAttrib2d((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d);
        else if (sgl_impl_glVertexAttrib2dARB) sgl_impl_glVertexAttrib2dARB((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_VertexAttrib2dv:
        if (sgl_impl_glVertexAttrib2dv) sgl_impl_glVertexAttrib2dv((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib2dvARB) sgl_impl_glVertexAttrib2dvARB((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib2f:
        if (sgl_impl_glVertexAttrib2f) sgl_impl_glVertexAttrib2f((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f);
        else if (sgl_impl_glVertexAttrib2fARB) sgl_impl_glVertexAttrib2fARB((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_VertexAttrib2fv:
        if (sgl_impl_glVertexAttrib2fv) sgl_impl_glVertexAttrib2fv((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib2fvARB) sgl_impl_glVertexAttrib2fvARB((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib2s:
        if (sgl_impl_glVertexAttrib2s) sgl_impl_glVertexAttrib2s((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i);
        else if (sgl_impl_glVertexAttrib2sARB) sgl_impl_glVertexAttrib2sARB((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_VertexAttrib2sv:
        if (sgl_impl_glVertexAttrib2sv) sgl_impl_glVertexAttrib2sv((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib2svARB) sgl_impl_glVertexAttrib2svARB((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib3d:
        if (sgl_impl_glVertexAttrib3d) sgl_impl_glVertexAttrib3d((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        else if (sgl_impl_glVertexAttrib3dARB) sgl_impl_glVertexAttrib3dARB((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d);
        break;
    case SGL_OP_VertexAttrib3dv:
        if (sgl_impl_glVertexAttrib3dv) sgl_impl_glVertexAttrib3dv((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib3dvARB) sgl_impl_glVertexAttrib3dvARB((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib3f:
        if (sgl_impl_glVertexAttrib3f) sgl_impl_glVertexAttrib3f((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        else if (sgl_impl_glVertexAttrib3fARB) sgl_impl_glVertexAttrib3fARB((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f);
        break;
    case SGL_OP_VertexAttrib3fv:
        if (sgl_impl_glVertexAttrib3fv) sgl_impl_glVertexAttrib3fv((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib3fvARB) sgl_impl_glVertexAttrib3fvARB((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib3s:
        if (sgl_impl_glVertexAttrib3s) sgl_impl_glVertexAttrib3s((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        else if (sgl_impl_glVertexAttrib3sARB) sgl_impl_glVertexAttrib3sARB((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i);
        break;
    case SGL_OP_VertexAttrib3sv:
        if (sgl_impl_glVertexAttrib3sv) sgl_impl_glVertexAttrib3sv((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib3svARB) sgl_impl_glVertexAttrib3svARB((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Nbv:
        if (sgl_impl_glVertexAttrib4Nbv) sgl_impl_glVertexAttrib4Nbv((GLuint)w[1].u, (const GLbyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NbvARB) sgl_impl_glVertexAttrib4NbvARB((GLuint)w[1].u, (const GLbyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Niv:
        if (sgl_impl_glVertexAttrib4Niv) sgl_impl_glVertexAttrib4Niv((GLuint)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NivARB) sgl_impl_glVertexAttrib4NivARB((GLuint)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Nsv:
        if (sgl_impl_glVertexAttrib4Nsv) sgl_impl_glVertexAttrib4Nsv((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NsvARB) sgl_impl_glVertexAttrib4NsvARB((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Nub:
        if (sgl_impl_glVertexAttrib4Nub) sgl_impl_glVertexAttrib4Nub((GLuint)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u, (GLubyte)w[4].u, (GLubyte)w[5].u);
        else if (sgl_impl_glVertexAttrib4NubARB) sgl_impl_glVertexAttrib4NubARB((GLuint)w[1].u, (GLubyte)w[2].u, (GLubyte)w[3].u, (GLubyte)w[4].u, (GLubyte)w[5].u);
        break;
    case SGL_OP_VertexAttrib4Nubv:
        if (sgl_impl_glVertexAttrib4Nubv) sgl_impl_glVertexAttrib4Nubv((GLuint)w[1].u, (const GLubyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NubvARB) sgl_impl_glVertexAttrib4NubvARB((GLuint)w[1].u, (const GLubyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Nuiv:
        if (sgl_impl_glVertexAttrib4Nuiv) sgl_impl_glVertexAttrib4Nuiv((GLuint)w[1].u, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NuivARB) sgl_impl_glVertexAttrib4NuivARB((GLuint)w[1].u, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4Nusv:
        if (sgl_impl_glVertexAttrib4Nusv) sgl_impl_glVertexAttrib4Nusv((GLuint)w[1].u, (const GLushort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4NusvARB) sgl_impl_glVertexAttrib4NusvARB((GLuint)w[1].u, (const GLushort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4bv:
        if (sgl_impl_glVertexAttrib4bv) sgl_impl_glVertexAttrib4bv((GLuint)w[1].u, (const GLbyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4bvARB) sgl_impl_glVertexAttrib4bvARB((GLuint)w[1].u, (const GLbyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4d:
        if (sgl_impl_glVertexAttrib4d) sgl_impl_glVertexAttrib4d((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d);
        else if (sgl_impl_glVertexAttrib4dARB) sgl_impl_glVertexAttrib4dARB((GLuint)w[1].u, (GLdouble)w[2].d, (GLdouble)w[3].d, (GLdouble)w[4].d, (GLdouble)w[5].d);
        break;
    case SGL_OP_VertexAttrib4dv:
        if (sgl_impl_glVertexAttrib4dv) sgl_impl_glVertexAttrib4dv((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4dvARB) sgl_impl_glVertexAttrib4dvARB((GLuint)w[1].u, (const GLdouble *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4f:
        if (sgl_impl_glVertexAttrib4f) sgl_impl_glVertexAttrib4f((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        else if (sgl_impl_glVertexAttrib4fARB) sgl_impl_glVertexAttrib4fARB((GLuint)w[1].u, (GLfloat)w[2].f, (GLfloat)w[3].f, (GLfloat)w[4].f, (GLfloat)w[5].f);
        break;
    case SGL_OP_VertexAttrib4fv:
        if (sgl_impl_glVertexAttrib4fv) sgl_impl_glVertexAttrib4fv((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4fvARB) sgl_impl_glVertexAttrib4fvARB((GLuint)w[1].u, (const GLfloat *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4iv:
        if (sgl_impl_glVertexAttrib4iv) sgl_impl_glVertexAttrib4iv((GLuint)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4ivARB) sgl_impl_glVertexAttrib4ivARB((GLuint)w[1].u, (const GLint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4s:
        if (sgl_impl_glVertexAttrib4s) sgl_impl_glVertexAttrib4s((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i, (GLshort)w[5].i);
        else if (sgl_impl_glVertexAttrib4sARB) sgl_impl_glVertexAttrib4sARB((GLuint)w[1].u, (GLshort)w[2].i, (GLshort)w[3].i, (GLshort)w[4].i, (GLshort)w[5].i);
        break;
    case SGL_OP_VertexAttrib4sv:
        if (sgl_impl_glVertexAttrib4sv) sgl_impl_glVertexAttrib4sv((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4svARB) sgl_impl_glVertexAttrib4svARB((GLuint)w[1].u, (const GLshort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4ubv:
        if (sgl_impl_glVertexAttrib4ubv) sgl_impl_glVertexAttrib4ubv((GLuint)w[1].u, (const GLubyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4ubvARB) sgl_impl_glVertexAttrib4ubvARB((GLuint)w[1].u, (const GLubyte *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4uiv:
        if (sgl_impl_glVertexAttrib4uiv) sgl_impl_glVertexAttrib4uiv((GLuint)w[1].u, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4uivARB) sgl_impl_glVertexAttrib4uivARB((GLuint)w[1].u, (const GLuint *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_VertexAttrib4usv:
        if (sgl_impl_glVertexAttrib4usv) sgl_impl_glVertexAttrib4usv((GLuint)w[1].u, (const GLushort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        else if (sgl_impl_glVertexAttrib4usvARB) sgl_impl_glVertexAttrib4usvARB((GLuint)w[1].u, (const GLushort *)(w[2].u ? (const void *)&w[w[2].u] : NULL));
        break;
    case SGL_OP_Viewport:
        if (sgl_impl_glViewport) sgl_impl_glViewport((GLint)w[1].i, (GLint)w[2].i, (GLsizei)w[3].i, (GLsizei)w[4].i);
        break;
    case SGL_OP_WindowPos2d:
        if (sgl_impl_glWindowPos2d) sgl_impl_glWindowPos2d((GLdouble)w[1].d, (GLdouble)w[2].d);
        else if (sgl_impl_glWindowPos2dARB) sgl_impl_glWindowPos2dARB((GLdouble)w[1].d, (GLdouble)w[2].d);
        break;
    case SGL_OP_WindowPos2dv:
        if (sgl_impl_glWindowPos2dv) sgl_impl_glWindowPos2dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos2dvARB) sgl_impl_glWindowPos2dvARB((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos2f:
        if (sgl_impl_glWindowPos2f) sgl_impl_glWindowPos2f((GLfloat)w[1].f, (GLfloat)w[2].f);
        else if (sgl_impl_glWindowPos2fARB) sgl_impl_glWindowPos2fARB((GLfloat)w[1].f, (GLfloat)w[2].f);
        break;
    case SGL_OP_WindowPos2fv:
        if (sgl_impl_glWindowPos2fv) sgl_impl_glWindowPos2fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos2fvARB) sgl_impl_glWindowPos2fvARB((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos2i:
        if (sgl_impl_glWindowPos2i) sgl_impl_glWindowPos2i((GLint)w[1].i, (GLint)w[2].i);
        else if (sgl_impl_glWindowPos2iARB) sgl_impl_glWindowPos2iARB((GLint)w[1].i, (GLint)w[2].i);
        break;
    case SGL_OP_WindowPos2iv:
        if (sgl_impl_glWindowPos2iv) sgl_impl_glWindowPos2iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos2ivARB) sgl_impl_glWindowPos2ivARB((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos2s:
        if (sgl_impl_glWindowPos2s) sgl_impl_glWindowPos2s((GLshort)w[1].i, (GLshort)w[2].i);
        else if (sgl_impl_glWindowPos2sARB) sgl_impl_glWindowPos2sARB((GLshort)w[1].i, (GLshort)w[2].i);
        break;
    case SGL_OP_WindowPos2sv:
        if (sgl_impl_glWindowPos2sv) sgl_impl_glWindowPos2sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos2svARB) sgl_impl_glWindowPos2svARB((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos3d:
        if (sgl_impl_glWindowPos3d) sgl_impl_glWindowPos3d((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        else if (sgl_impl_glWindowPos3dARB) sgl_impl_glWindowPos3dARB((GLdouble)w[1].d, (GLdouble)w[2].d, (GLdouble)w[3].d);
        break;
    case SGL_OP_WindowPos3dv:
        if (sgl_impl_glWindowPos3dv) sgl_impl_glWindowPos3dv((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos3dvARB) sgl_impl_glWindowPos3dvARB((const GLdouble *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos3f:
        if (sgl_impl_glWindowPos3f) sgl_impl_glWindowPos3f((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        else if (sgl_impl_glWindowPos3fARB) sgl_impl_glWindowPos3fARB((GLfloat)w[1].f, (GLfloat)w[2].f, (GLfloat)w[3].f);
        break;
    case SGL_OP_WindowPos3fv:
        if (sgl_impl_glWindowPos3fv) sgl_impl_glWindowPos3fv((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos3fvARB) sgl_impl_glWindowPos3fvARB((const GLfloat *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos3i:
        if (sgl_impl_glWindowPos3i) sgl_impl_glWindowPos3i((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        else if (sgl_impl_glWindowPos3iARB) sgl_impl_glWindowPos3iARB((GLint)w[1].i, (GLint)w[2].i, (GLint)w[3].i);
        break;
    case SGL_OP_WindowPos3iv:
        if (sgl_impl_glWindowPos3iv) sgl_impl_glWindowPos3iv((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos3ivARB) sgl_impl_glWindowPos3ivARB((const GLint *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    case SGL_OP_WindowPos3s:
        if (sgl_impl_glWindowPos3s) sgl_impl_glWindowPos3s((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        else if (sgl_impl_glWindowPos3sARB) sgl_impl_glWindowPos3sARB((GLshort)w[1].i, (GLshort)w[2].i, (GLshort)w[3].i);
        break;
    case SGL_OP_WindowPos3sv:
        if (sgl_impl_glWindowPos3sv) sgl_impl_glWindowPos3sv((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        else if (sgl_impl_glWindowPos3svARB) sgl_impl_glWindowPos3svARB((const GLshort *)(w[1].u ? (const void *)&w[w[1].u] : NULL));
        break;
    default:
        break;
    }
}

sgl_dlist_node_kind sgl_dlist_node_kind_of(const sgl_dlist_word *w)
{
    switch (w[0].h.op) {
    case SGL_OP_Begin: return SGL_DLIST_NODE_BEGIN;
    case SGL_OP_End: return SGL_DLIST_NODE_END;
    default: return SGL_DLIST_NODE_OTHER;
    }
}
