/*
 * dlist_wrap.h -- part of softgl.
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
 * Display-list wrappers of every entry point (GL 2.1 spec 5.4);
 * written by tools/gen_dlist.py (see there), not by gen_headers.py.
 */

#ifndef SGL_DLIST_WRAP_H
#define SGL_DLIST_WRAP_H

#include "state/context.h"

/* An entry point with display-list semantics is written
 *     SGL_API(glFoo)(params) { ... }
 * which defines the exported glFoo (the wrapper below) and then the
 * hidden implementation sgl_impl_glFoo with the given body. Code
 * inside softgl calls sgl_impl_glFoo, never glFoo, so nothing is
 * recorded twice. */
#define SGL_API(name) SGL_WRAP_##name sgl_impl_##name

#ifndef SGL_IMPL_ATTR
#define SGL_IMPL_ATTR SGL_HIDDEN
#endif

SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glAccum(GLenum op, GLfloat value);
SGL_HIDDEN void sgl_rec_glAccum(struct sgl_context *ctx, GLenum op, GLfloat value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glActiveStencilFaceEXT(GLenum face);
SGL_HIDDEN void sgl_rec_glActiveStencilFaceEXT(struct sgl_context *ctx, GLenum face);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glActiveTexture(GLenum texture);
SGL_HIDDEN void sgl_rec_glActiveTexture(struct sgl_context *ctx, GLenum texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glActiveTextureARB(GLenum texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glAlphaFunc(GLenum func, GLfloat ref);
SGL_HIDDEN void sgl_rec_glAlphaFunc(struct sgl_context *ctx, GLenum func, GLfloat ref);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glAreTexturesResident(GLsizei n, const GLuint *textures, GLboolean *residences);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glAreTexturesResidentEXT(GLsizei n, const GLuint *textures, GLboolean *residences);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glArrayElement(GLint i);
SGL_HIDDEN void sgl_rec_glArrayElement(struct sgl_context *ctx, GLint i);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glAttachObjectARB(GLhandleARB containerObj, GLhandleARB obj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glAttachShader(GLuint program, GLuint shader);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBegin(GLenum mode);
SGL_HIDDEN void sgl_rec_glBegin(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBeginQuery(GLenum target, GLuint id);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBeginQueryARB(GLenum target, GLuint id);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindAttribLocation(GLuint program, GLuint index, const GLchar *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindAttribLocationARB(GLhandleARB programObj, GLuint index, const GLcharARB *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindBuffer(GLenum target, GLuint buffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindBufferARB(GLenum target, GLuint buffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindFramebuffer(GLenum target, GLuint framebuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindFramebufferEXT(GLenum target, GLuint framebuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindRenderbuffer(GLenum target, GLuint renderbuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindRenderbufferEXT(GLenum target, GLuint renderbuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindTexture(GLenum target, GLuint texture);
SGL_HIDDEN void sgl_rec_glBindTexture(struct sgl_context *ctx, GLenum target, GLuint texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBindTextureEXT(GLenum target, GLuint texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bitmap);
SGL_HIDDEN void sgl_rec_glBitmap(struct sgl_context *ctx, GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bitmap);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_HIDDEN void sgl_rec_glBlendColor(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendColorEXT(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendEquation(GLenum mode);
SGL_HIDDEN void sgl_rec_glBlendEquation(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendEquationEXT(GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha);
SGL_HIDDEN void sgl_rec_glBlendEquationSeparate(struct sgl_context *ctx, GLenum modeRGB, GLenum modeAlpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendEquationSeparateEXT(GLenum modeRGB, GLenum modeAlpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendFunc(GLenum sfactor, GLenum dfactor);
SGL_HIDDEN void sgl_rec_glBlendFunc(struct sgl_context *ctx, GLenum sfactor, GLenum dfactor);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha);
SGL_HIDDEN void sgl_rec_glBlendFuncSeparate(struct sgl_context *ctx, GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlendFuncSeparateEXT(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter);
SGL_HIDDEN void sgl_rec_glBlitFramebuffer(struct sgl_context *ctx, GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBlitFramebufferEXT(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter);
SGL_HIDDEN void sgl_rec_glBlitFramebufferEXT(struct sgl_context *ctx, GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBufferData(GLenum target, GLsizeiptr size, const void *data, GLenum usage);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBufferDataARB(GLenum target, GLsizeiptrARB size, const void *data, GLenum usage);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCallList(GLuint list);
SGL_HIDDEN void sgl_rec_glCallList(struct sgl_context *ctx, GLuint list);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCallLists(GLsizei n, GLenum type, const void *lists);
SGL_HIDDEN void sgl_rec_glCallLists(struct sgl_context *ctx, GLsizei n, GLenum type, const void *lists);
SGL_IMPL_ATTR GLenum GLAPIENTRY sgl_impl_glCheckFramebufferStatus(GLenum target);
SGL_IMPL_ATTR GLenum GLAPIENTRY sgl_impl_glCheckFramebufferStatusEXT(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClear(GLbitfield mask);
SGL_HIDDEN void sgl_rec_glClear(struct sgl_context *ctx, GLbitfield mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_HIDDEN void sgl_rec_glClearAccum(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClearColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_HIDDEN void sgl_rec_glClearColor(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClearDepth(GLdouble depth);
SGL_HIDDEN void sgl_rec_glClearDepth(struct sgl_context *ctx, GLdouble depth);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClearIndex(GLfloat c);
SGL_HIDDEN void sgl_rec_glClearIndex(struct sgl_context *ctx, GLfloat c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClearStencil(GLint s);
SGL_HIDDEN void sgl_rec_glClearStencil(struct sgl_context *ctx, GLint s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClientActiveTexture(GLenum texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClientActiveTextureARB(GLenum texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glClipPlane(GLenum plane, const GLdouble *equation);
SGL_HIDDEN void sgl_rec_glClipPlane(struct sgl_context *ctx, GLenum plane, const GLdouble *equation);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3b(GLbyte red, GLbyte green, GLbyte blue);
SGL_HIDDEN void sgl_rec_glColor3b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3bv(const GLbyte *v);
SGL_HIDDEN void sgl_rec_glColor3bv(struct sgl_context *ctx, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3d(GLdouble red, GLdouble green, GLdouble blue);
SGL_HIDDEN void sgl_rec_glColor3d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glColor3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3f(GLfloat red, GLfloat green, GLfloat blue);
SGL_HIDDEN void sgl_rec_glColor3f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glColor3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3i(GLint red, GLint green, GLint blue);
SGL_HIDDEN void sgl_rec_glColor3i(struct sgl_context *ctx, GLint red, GLint green, GLint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glColor3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3s(GLshort red, GLshort green, GLshort blue);
SGL_HIDDEN void sgl_rec_glColor3s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glColor3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3ub(GLubyte red, GLubyte green, GLubyte blue);
SGL_HIDDEN void sgl_rec_glColor3ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3ubv(const GLubyte *v);
SGL_HIDDEN void sgl_rec_glColor3ubv(struct sgl_context *ctx, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3ui(GLuint red, GLuint green, GLuint blue);
SGL_HIDDEN void sgl_rec_glColor3ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3uiv(const GLuint *v);
SGL_HIDDEN void sgl_rec_glColor3uiv(struct sgl_context *ctx, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3us(GLushort red, GLushort green, GLushort blue);
SGL_HIDDEN void sgl_rec_glColor3us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor3usv(const GLushort *v);
SGL_HIDDEN void sgl_rec_glColor3usv(struct sgl_context *ctx, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4b(GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha);
SGL_HIDDEN void sgl_rec_glColor4b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4bv(const GLbyte *v);
SGL_HIDDEN void sgl_rec_glColor4bv(struct sgl_context *ctx, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4d(GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha);
SGL_HIDDEN void sgl_rec_glColor4d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glColor4dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_HIDDEN void sgl_rec_glColor4f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glColor4fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4i(GLint red, GLint green, GLint blue, GLint alpha);
SGL_HIDDEN void sgl_rec_glColor4i(struct sgl_context *ctx, GLint red, GLint green, GLint blue, GLint alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glColor4iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4s(GLshort red, GLshort green, GLshort blue, GLshort alpha);
SGL_HIDDEN void sgl_rec_glColor4s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue, GLshort alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glColor4sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4ub(GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha);
SGL_HIDDEN void sgl_rec_glColor4ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4ubv(const GLubyte *v);
SGL_HIDDEN void sgl_rec_glColor4ubv(struct sgl_context *ctx, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4ui(GLuint red, GLuint green, GLuint blue, GLuint alpha);
SGL_HIDDEN void sgl_rec_glColor4ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue, GLuint alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4uiv(const GLuint *v);
SGL_HIDDEN void sgl_rec_glColor4uiv(struct sgl_context *ctx, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4us(GLushort red, GLushort green, GLushort blue, GLushort alpha);
SGL_HIDDEN void sgl_rec_glColor4us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue, GLushort alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColor4usv(const GLushort *v);
SGL_HIDDEN void sgl_rec_glColor4usv(struct sgl_context *ctx, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha);
SGL_HIDDEN void sgl_rec_glColorMask(struct sgl_context *ctx, GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorMaterial(GLenum face, GLenum mode);
SGL_HIDDEN void sgl_rec_glColorMaterial(struct sgl_context *ctx, GLenum face, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorPointer(GLint size, GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorSubTable(GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type, const void *data);
SGL_HIDDEN void sgl_rec_glColorSubTable(struct sgl_context *ctx, GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorTable(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *table);
SGL_HIDDEN void sgl_rec_glColorTable(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *table);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorTableParameterfv(GLenum target, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glColorTableParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glColorTableParameteriv(GLenum target, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glColorTableParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompileShader(GLuint shader);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompileShaderARB(GLhandleARB shaderObj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage1DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage2DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexImage3DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage1DARB(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage2DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data);
SGL_HIDDEN void sgl_rec_glCompressedTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCompressedTexSubImage3DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionFilter1D(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *image);
SGL_HIDDEN void sgl_rec_glConvolutionFilter1D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *image);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *image);
SGL_HIDDEN void sgl_rec_glConvolutionFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *image);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionParameterf(GLenum target, GLenum pname, GLfloat params);
SGL_HIDDEN void sgl_rec_glConvolutionParameterf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionParameterfv(GLenum target, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glConvolutionParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionParameteri(GLenum target, GLenum pname, GLint params);
SGL_HIDDEN void sgl_rec_glConvolutionParameteri(struct sgl_context *ctx, GLenum target, GLenum pname, GLint params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glConvolutionParameteriv(GLenum target, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glConvolutionParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyColorSubTable(GLenum target, GLsizei start, GLint x, GLint y, GLsizei width);
SGL_HIDDEN void sgl_rec_glCopyColorSubTable(struct sgl_context *ctx, GLenum target, GLsizei start, GLint x, GLint y, GLsizei width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyColorTable(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
SGL_HIDDEN void sgl_rec_glCopyColorTable(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyConvolutionFilter1D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
SGL_HIDDEN void sgl_rec_glCopyConvolutionFilter1D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyConvolutionFilter2D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_HIDDEN void sgl_rec_glCopyConvolutionFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
SGL_HIDDEN void sgl_rec_glCopyPixels(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border);
SGL_HIDDEN void sgl_rec_glCopyTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexImage1DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border);
SGL_HIDDEN void sgl_rec_glCopyTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexImage2DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width);
SGL_HIDDEN void sgl_rec_glCopyTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_HIDDEN void sgl_rec_glCopyTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_HIDDEN void sgl_rec_glCopyTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCopyTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR GLuint GLAPIENTRY sgl_impl_glCreateProgram(void);
SGL_IMPL_ATTR GLhandleARB GLAPIENTRY sgl_impl_glCreateProgramObjectARB(void);
SGL_IMPL_ATTR GLuint GLAPIENTRY sgl_impl_glCreateShader(GLenum type);
SGL_IMPL_ATTR GLhandleARB GLAPIENTRY sgl_impl_glCreateShaderObjectARB(GLenum shaderType);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glCullFace(GLenum mode);
SGL_HIDDEN void sgl_rec_glCullFace(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteBuffers(GLsizei n, const GLuint *buffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteBuffersARB(GLsizei n, const GLuint *buffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteFramebuffers(GLsizei n, const GLuint *framebuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteFramebuffersEXT(GLsizei n, const GLuint *framebuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteLists(GLuint list, GLsizei range);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteObjectARB(GLhandleARB obj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteProgram(GLuint program);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteQueries(GLsizei n, const GLuint *ids);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteQueriesARB(GLsizei n, const GLuint *ids);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteRenderbuffers(GLsizei n, const GLuint *renderbuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteRenderbuffersEXT(GLsizei n, const GLuint *renderbuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteShader(GLuint shader);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteTextures(GLsizei n, const GLuint *textures);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDeleteTexturesEXT(GLsizei n, const GLuint *textures);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDepthFunc(GLenum func);
SGL_HIDDEN void sgl_rec_glDepthFunc(struct sgl_context *ctx, GLenum func);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDepthMask(GLboolean flag);
SGL_HIDDEN void sgl_rec_glDepthMask(struct sgl_context *ctx, GLboolean flag);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDepthRange(GLdouble n, GLdouble f);
SGL_HIDDEN void sgl_rec_glDepthRange(struct sgl_context *ctx, GLdouble n, GLdouble f);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDetachObjectARB(GLhandleARB containerObj, GLhandleARB attachedObj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDetachShader(GLuint program, GLuint shader);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDisable(GLenum cap);
SGL_HIDDEN void sgl_rec_glDisable(struct sgl_context *ctx, GLenum cap);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDisableClientState(GLenum array);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDisableVertexAttribArray(GLuint index);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDisableVertexAttribArrayARB(GLuint index);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawArrays(GLenum mode, GLint first, GLsizei count);
SGL_HIDDEN void sgl_rec_glDrawArrays(struct sgl_context *ctx, GLenum mode, GLint first, GLsizei count);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawBuffer(GLenum buf);
SGL_HIDDEN void sgl_rec_glDrawBuffer(struct sgl_context *ctx, GLenum buf);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawBuffers(GLsizei n, const GLenum *bufs);
SGL_HIDDEN void sgl_rec_glDrawBuffers(struct sgl_context *ctx, GLsizei n, const GLenum *bufs);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawBuffersARB(GLsizei n, const GLenum *bufs);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawBuffersATI(GLsizei n, const GLenum *bufs);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices);
SGL_HIDDEN void sgl_rec_glDrawElements(struct sgl_context *ctx, GLenum mode, GLsizei count, GLenum type, const void *indices);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glDrawPixels(struct sgl_context *ctx, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void *indices);
SGL_HIDDEN void sgl_rec_glDrawRangeElements(struct sgl_context *ctx, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void *indices);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void *indices);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEdgeFlag(GLboolean flag);
SGL_HIDDEN void sgl_rec_glEdgeFlag(struct sgl_context *ctx, GLboolean flag);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEdgeFlagPointer(GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEdgeFlagv(const GLboolean *flag);
SGL_HIDDEN void sgl_rec_glEdgeFlagv(struct sgl_context *ctx, const GLboolean *flag);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEnable(GLenum cap);
SGL_HIDDEN void sgl_rec_glEnable(struct sgl_context *ctx, GLenum cap);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEnableClientState(GLenum array);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEnableVertexAttribArray(GLuint index);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEnableVertexAttribArrayARB(GLuint index);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEnd(void);
SGL_HIDDEN void sgl_rec_glEnd(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEndList(void);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEndQuery(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEndQueryARB(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord1d(GLdouble u);
SGL_HIDDEN void sgl_rec_glEvalCoord1d(struct sgl_context *ctx, GLdouble u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord1dv(const GLdouble *u);
SGL_HIDDEN void sgl_rec_glEvalCoord1dv(struct sgl_context *ctx, const GLdouble *u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord1f(GLfloat u);
SGL_HIDDEN void sgl_rec_glEvalCoord1f(struct sgl_context *ctx, GLfloat u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord1fv(const GLfloat *u);
SGL_HIDDEN void sgl_rec_glEvalCoord1fv(struct sgl_context *ctx, const GLfloat *u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord2d(GLdouble u, GLdouble v);
SGL_HIDDEN void sgl_rec_glEvalCoord2d(struct sgl_context *ctx, GLdouble u, GLdouble v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord2dv(const GLdouble *u);
SGL_HIDDEN void sgl_rec_glEvalCoord2dv(struct sgl_context *ctx, const GLdouble *u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord2f(GLfloat u, GLfloat v);
SGL_HIDDEN void sgl_rec_glEvalCoord2f(struct sgl_context *ctx, GLfloat u, GLfloat v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalCoord2fv(const GLfloat *u);
SGL_HIDDEN void sgl_rec_glEvalCoord2fv(struct sgl_context *ctx, const GLfloat *u);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalMesh1(GLenum mode, GLint i1, GLint i2);
SGL_HIDDEN void sgl_rec_glEvalMesh1(struct sgl_context *ctx, GLenum mode, GLint i1, GLint i2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
SGL_HIDDEN void sgl_rec_glEvalMesh2(struct sgl_context *ctx, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalPoint1(GLint i);
SGL_HIDDEN void sgl_rec_glEvalPoint1(struct sgl_context *ctx, GLint i);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glEvalPoint2(GLint i, GLint j);
SGL_HIDDEN void sgl_rec_glEvalPoint2(struct sgl_context *ctx, GLint i, GLint j);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFinish(void);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFlush(void);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordPointer(GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordPointerEXT(GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordd(GLdouble coord);
SGL_HIDDEN void sgl_rec_glFogCoordd(struct sgl_context *ctx, GLdouble coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoorddEXT(GLdouble coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoorddv(const GLdouble *coord);
SGL_HIDDEN void sgl_rec_glFogCoorddv(struct sgl_context *ctx, const GLdouble *coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoorddvEXT(const GLdouble *coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordf(GLfloat coord);
SGL_HIDDEN void sgl_rec_glFogCoordf(struct sgl_context *ctx, GLfloat coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordfEXT(GLfloat coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordfv(const GLfloat *coord);
SGL_HIDDEN void sgl_rec_glFogCoordfv(struct sgl_context *ctx, const GLfloat *coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogCoordfvEXT(const GLfloat *coord);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogf(GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glFogf(struct sgl_context *ctx, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogfv(GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glFogfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogi(GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glFogi(struct sgl_context *ctx, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFogiv(GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glFogiv(struct sgl_context *ctx, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFrontFace(GLenum mode);
SGL_HIDDEN void sgl_rec_glFrontFace(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar);
SGL_HIDDEN void sgl_rec_glFrustum(struct sgl_context *ctx, GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenBuffers(GLsizei n, GLuint *buffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenBuffersARB(GLsizei n, GLuint *buffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenFramebuffers(GLsizei n, GLuint *framebuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenFramebuffersEXT(GLsizei n, GLuint *framebuffers);
SGL_IMPL_ATTR GLuint GLAPIENTRY sgl_impl_glGenLists(GLsizei range);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenQueries(GLsizei n, GLuint *ids);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenQueriesARB(GLsizei n, GLuint *ids);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenRenderbuffers(GLsizei n, GLuint *renderbuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenRenderbuffersEXT(GLsizei n, GLuint *renderbuffers);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenTextures(GLsizei n, GLuint *textures);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenTexturesEXT(GLsizei n, GLuint *textures);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenerateMipmap(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGenerateMipmapEXT(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length, GLint *size, GLenum *type, GLchar *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetActiveAttribARB(GLhandleARB programObj, GLuint index, GLsizei maxLength, GLsizei *length, GLint *size, GLenum *type, GLcharARB *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length, GLint *size, GLenum *type, GLchar *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetActiveUniformARB(GLhandleARB programObj, GLuint index, GLsizei maxLength, GLsizei *length, GLint *size, GLenum *type, GLcharARB *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetAttachedObjectsARB(GLhandleARB containerObj, GLsizei maxCount, GLsizei *count, GLhandleARB *obj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei *count, GLuint *shaders);
SGL_IMPL_ATTR GLint GLAPIENTRY sgl_impl_glGetAttribLocation(GLuint program, const GLchar *name);
SGL_IMPL_ATTR GLint GLAPIENTRY sgl_impl_glGetAttribLocationARB(GLhandleARB programObj, const GLcharARB *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBooleanv(GLenum pname, GLboolean *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferParameterivARB(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferPointerv(GLenum target, GLenum pname, void **params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferPointervARB(GLenum target, GLenum pname, void **params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, void *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetClipPlane(GLenum plane, GLdouble *equation);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetColorTable(GLenum target, GLenum format, GLenum type, void *table);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetColorTableParameterfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetColorTableParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetCompressedTexImage(GLenum target, GLint level, void *img);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetCompressedTexImageARB(GLenum target, GLint level, void *img);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetConvolutionFilter(GLenum target, GLenum format, GLenum type, void *image);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetConvolutionParameterfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetConvolutionParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetDoublev(GLenum pname, GLdouble *data);
SGL_IMPL_ATTR GLenum GLAPIENTRY sgl_impl_glGetError(void);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetFloatv(GLenum pname, GLfloat *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname, GLint *params);
SGL_IMPL_ATTR GLhandleARB GLAPIENTRY sgl_impl_glGetHandleARB(GLenum pname);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetHistogram(GLenum target, GLboolean reset, GLenum format, GLenum type, void *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetHistogramParameterfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetHistogramParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetInfoLogARB(GLhandleARB obj, GLsizei maxLength, GLsizei *length, GLcharARB *infoLog);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetIntegerv(GLenum pname, GLint *data);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetLightfv(GLenum light, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetLightiv(GLenum light, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMapdv(GLenum target, GLenum query, GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMapfv(GLenum target, GLenum query, GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMapiv(GLenum target, GLenum query, GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMaterialiv(GLenum face, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMinmax(GLenum target, GLboolean reset, GLenum format, GLenum type, void *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMinmaxParameterfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetMinmaxParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetObjectParameterfvARB(GLhandleARB obj, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetObjectParameterivARB(GLhandleARB obj, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetPixelMapfv(GLenum map, GLfloat *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetPixelMapuiv(GLenum map, GLuint *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetPixelMapusv(GLenum map, GLushort *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetPointerv(GLenum pname, void **params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetPolygonStipple(GLubyte *mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei *length, GLchar *infoLog);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetProgramiv(GLuint program, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryObjectiv(GLuint id, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryObjectivARB(GLuint id, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryObjectuivARB(GLuint id, GLenum pname, GLuint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryiv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetQueryivARB(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetSeparableFilter(GLenum target, GLenum format, GLenum type, void *row, void *column, void *span);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *infoLog);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *source);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetShaderSourceARB(GLhandleARB obj, GLsizei maxLength, GLsizei *length, GLcharARB *source);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetShaderiv(GLuint shader, GLenum pname, GLint *params);
SGL_IMPL_ATTR const GLubyte * GLAPIENTRY sgl_impl_glGetString(GLenum name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexEnviv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexGeniv(GLenum coord, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetTexParameteriv(GLenum target, GLenum pname, GLint *params);
SGL_IMPL_ATTR GLint GLAPIENTRY sgl_impl_glGetUniformLocation(GLuint program, const GLchar *name);
SGL_IMPL_ATTR GLint GLAPIENTRY sgl_impl_glGetUniformLocationARB(GLhandleARB programObj, const GLcharARB *name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetUniformfv(GLuint program, GLint location, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetUniformfvARB(GLhandleARB programObj, GLint location, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetUniformiv(GLuint program, GLint location, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetUniformivARB(GLhandleARB programObj, GLint location, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribPointerv(GLuint index, GLenum pname, void **pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribPointervARB(GLuint index, GLenum pname, void **pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribdvARB(GLuint index, GLenum pname, GLdouble *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribfvARB(GLuint index, GLenum pname, GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribiv(GLuint index, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glGetVertexAttribivARB(GLuint index, GLenum pname, GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glHint(GLenum target, GLenum mode);
SGL_HIDDEN void sgl_rec_glHint(struct sgl_context *ctx, GLenum target, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glHistogram(GLenum target, GLsizei width, GLenum internalformat, GLboolean sink);
SGL_HIDDEN void sgl_rec_glHistogram(struct sgl_context *ctx, GLenum target, GLsizei width, GLenum internalformat, GLboolean sink);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexMask(GLuint mask);
SGL_HIDDEN void sgl_rec_glIndexMask(struct sgl_context *ctx, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexPointer(GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexd(GLdouble c);
SGL_HIDDEN void sgl_rec_glIndexd(struct sgl_context *ctx, GLdouble c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexdv(const GLdouble *c);
SGL_HIDDEN void sgl_rec_glIndexdv(struct sgl_context *ctx, const GLdouble *c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexf(GLfloat c);
SGL_HIDDEN void sgl_rec_glIndexf(struct sgl_context *ctx, GLfloat c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexfv(const GLfloat *c);
SGL_HIDDEN void sgl_rec_glIndexfv(struct sgl_context *ctx, const GLfloat *c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexi(GLint c);
SGL_HIDDEN void sgl_rec_glIndexi(struct sgl_context *ctx, GLint c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexiv(const GLint *c);
SGL_HIDDEN void sgl_rec_glIndexiv(struct sgl_context *ctx, const GLint *c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexs(GLshort c);
SGL_HIDDEN void sgl_rec_glIndexs(struct sgl_context *ctx, GLshort c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexsv(const GLshort *c);
SGL_HIDDEN void sgl_rec_glIndexsv(struct sgl_context *ctx, const GLshort *c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexub(GLubyte c);
SGL_HIDDEN void sgl_rec_glIndexub(struct sgl_context *ctx, GLubyte c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glIndexubv(const GLubyte *c);
SGL_HIDDEN void sgl_rec_glIndexubv(struct sgl_context *ctx, const GLubyte *c);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glInitNames(void);
SGL_HIDDEN void sgl_rec_glInitNames(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glInterleavedArrays(GLenum format, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsBuffer(GLuint buffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsBufferARB(GLuint buffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsEnabled(GLenum cap);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsFramebuffer(GLuint framebuffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsFramebufferEXT(GLuint framebuffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsList(GLuint list);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsProgram(GLuint program);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsQuery(GLuint id);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsQueryARB(GLuint id);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsRenderbuffer(GLuint renderbuffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsRenderbufferEXT(GLuint renderbuffer);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsShader(GLuint shader);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsTexture(GLuint texture);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glIsTextureEXT(GLuint texture);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightModelf(GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glLightModelf(struct sgl_context *ctx, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightModelfv(GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glLightModelfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightModeli(GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glLightModeli(struct sgl_context *ctx, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightModeliv(GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glLightModeliv(struct sgl_context *ctx, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightf(GLenum light, GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glLightf(struct sgl_context *ctx, GLenum light, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightfv(GLenum light, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glLightfv(struct sgl_context *ctx, GLenum light, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLighti(GLenum light, GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glLighti(struct sgl_context *ctx, GLenum light, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLightiv(GLenum light, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glLightiv(struct sgl_context *ctx, GLenum light, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLineStipple(GLint factor, GLushort pattern);
SGL_HIDDEN void sgl_rec_glLineStipple(struct sgl_context *ctx, GLint factor, GLushort pattern);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLineWidth(GLfloat width);
SGL_HIDDEN void sgl_rec_glLineWidth(struct sgl_context *ctx, GLfloat width);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLinkProgram(GLuint program);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLinkProgramARB(GLhandleARB programObj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glListBase(GLuint base);
SGL_HIDDEN void sgl_rec_glListBase(struct sgl_context *ctx, GLuint base);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadIdentity(void);
SGL_HIDDEN void sgl_rec_glLoadIdentity(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadMatrixd(const GLdouble *m);
SGL_HIDDEN void sgl_rec_glLoadMatrixd(struct sgl_context *ctx, const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadMatrixf(const GLfloat *m);
SGL_HIDDEN void sgl_rec_glLoadMatrixf(struct sgl_context *ctx, const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadName(GLuint name);
SGL_HIDDEN void sgl_rec_glLoadName(struct sgl_context *ctx, GLuint name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadTransposeMatrixd(const GLdouble *m);
SGL_HIDDEN void sgl_rec_glLoadTransposeMatrixd(struct sgl_context *ctx, const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadTransposeMatrixdARB(const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadTransposeMatrixf(const GLfloat *m);
SGL_HIDDEN void sgl_rec_glLoadTransposeMatrixf(struct sgl_context *ctx, const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLoadTransposeMatrixfARB(const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glLogicOp(GLenum opcode);
SGL_HIDDEN void sgl_rec_glLogicOp(struct sgl_context *ctx, GLenum opcode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points);
SGL_HIDDEN void sgl_rec_glMap1d(struct sgl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points);
SGL_HIDDEN void sgl_rec_glMap1f(struct sgl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points);
SGL_HIDDEN void sgl_rec_glMap2d(struct sgl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points);
SGL_HIDDEN void sgl_rec_glMap2f(struct sgl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points);
SGL_IMPL_ATTR void * GLAPIENTRY sgl_impl_glMapBuffer(GLenum target, GLenum access);
SGL_IMPL_ATTR void * GLAPIENTRY sgl_impl_glMapBufferARB(GLenum target, GLenum access);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMapGrid1d(GLint un, GLdouble u1, GLdouble u2);
SGL_HIDDEN void sgl_rec_glMapGrid1d(struct sgl_context *ctx, GLint un, GLdouble u1, GLdouble u2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMapGrid1f(GLint un, GLfloat u1, GLfloat u2);
SGL_HIDDEN void sgl_rec_glMapGrid1f(struct sgl_context *ctx, GLint un, GLfloat u1, GLfloat u2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2);
SGL_HIDDEN void sgl_rec_glMapGrid2d(struct sgl_context *ctx, GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2);
SGL_HIDDEN void sgl_rec_glMapGrid2f(struct sgl_context *ctx, GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMaterialf(GLenum face, GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glMaterialf(struct sgl_context *ctx, GLenum face, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMaterialfv(GLenum face, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glMaterialfv(struct sgl_context *ctx, GLenum face, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMateriali(GLenum face, GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glMateriali(struct sgl_context *ctx, GLenum face, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMaterialiv(GLenum face, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glMaterialiv(struct sgl_context *ctx, GLenum face, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMatrixMode(GLenum mode);
SGL_HIDDEN void sgl_rec_glMatrixMode(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMinmax(GLenum target, GLenum internalformat, GLboolean sink);
SGL_HIDDEN void sgl_rec_glMinmax(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLboolean sink);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultMatrixd(const GLdouble *m);
SGL_HIDDEN void sgl_rec_glMultMatrixd(struct sgl_context *ctx, const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultMatrixf(const GLfloat *m);
SGL_HIDDEN void sgl_rec_glMultMatrixf(struct sgl_context *ctx, const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultTransposeMatrixd(const GLdouble *m);
SGL_HIDDEN void sgl_rec_glMultTransposeMatrixd(struct sgl_context *ctx, const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultTransposeMatrixdARB(const GLdouble *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultTransposeMatrixf(const GLfloat *m);
SGL_HIDDEN void sgl_rec_glMultTransposeMatrixf(struct sgl_context *ctx, const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultTransposeMatrixfARB(const GLfloat *m);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei drawcount);
SGL_HIDDEN void sgl_rec_glMultiDrawArrays(struct sgl_context *ctx, GLenum mode, const GLint *first, const GLsizei *count, GLsizei drawcount);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiDrawArraysEXT(GLenum mode, const GLint *first, const GLsizei *count, GLsizei primcount);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type, const void *const*indices, GLsizei drawcount);
SGL_HIDDEN void sgl_rec_glMultiDrawElements(struct sgl_context *ctx, GLenum mode, const GLsizei *count, GLenum type, const void *const*indices, GLsizei drawcount);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiDrawElementsEXT(GLenum mode, const GLsizei *count, GLenum type, const void *const*indices, GLsizei primcount);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1d(GLenum target, GLdouble s);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1d(struct sgl_context *ctx, GLenum target, GLdouble s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1dARB(GLenum target, GLdouble s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1dv(GLenum target, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1dv(struct sgl_context *ctx, GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1dvARB(GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1f(GLenum target, GLfloat s);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1f(struct sgl_context *ctx, GLenum target, GLfloat s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1fARB(GLenum target, GLfloat s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1fv(GLenum target, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1fv(struct sgl_context *ctx, GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1fvARB(GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1i(GLenum target, GLint s);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1i(struct sgl_context *ctx, GLenum target, GLint s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1iARB(GLenum target, GLint s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1iv(GLenum target, const GLint *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1iv(struct sgl_context *ctx, GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1ivARB(GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1s(GLenum target, GLshort s);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1s(struct sgl_context *ctx, GLenum target, GLshort s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1sARB(GLenum target, GLshort s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1sv(GLenum target, const GLshort *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord1sv(struct sgl_context *ctx, GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord1svARB(GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2dARB(GLenum target, GLdouble s, GLdouble t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2dv(GLenum target, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2dv(struct sgl_context *ctx, GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2dvARB(GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2fARB(GLenum target, GLfloat s, GLfloat t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2fv(GLenum target, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2fv(struct sgl_context *ctx, GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2fvARB(GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2i(GLenum target, GLint s, GLint t);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2i(struct sgl_context *ctx, GLenum target, GLint s, GLint t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2iARB(GLenum target, GLint s, GLint t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2iv(GLenum target, const GLint *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2iv(struct sgl_context *ctx, GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2ivARB(GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2s(GLenum target, GLshort s, GLshort t);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2sARB(GLenum target, GLshort s, GLshort t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2sv(GLenum target, const GLshort *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord2sv(struct sgl_context *ctx, GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord2svARB(GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t, GLdouble r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3dv(GLenum target, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3dv(struct sgl_context *ctx, GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3dvARB(GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t, GLfloat r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3fv(GLenum target, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3fv(struct sgl_context *ctx, GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3fvARB(GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3i(struct sgl_context *ctx, GLenum target, GLint s, GLint t, GLint r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3iARB(GLenum target, GLint s, GLint t, GLint r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3iv(GLenum target, const GLint *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3iv(struct sgl_context *ctx, GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3ivARB(GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t, GLshort r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3sARB(GLenum target, GLshort s, GLshort t, GLshort r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3sv(GLenum target, const GLshort *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord3sv(struct sgl_context *ctx, GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord3svARB(GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4d(struct sgl_context *ctx, GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4dv(GLenum target, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4dv(struct sgl_context *ctx, GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4dvARB(GLenum target, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4f(struct sgl_context *ctx, GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4fv(GLenum target, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4fv(struct sgl_context *ctx, GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4fvARB(GLenum target, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4i(struct sgl_context *ctx, GLenum target, GLint s, GLint t, GLint r, GLint q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4iARB(GLenum target, GLint s, GLint t, GLint r, GLint q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4iv(GLenum target, const GLint *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4iv(struct sgl_context *ctx, GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4ivARB(GLenum target, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4s(struct sgl_context *ctx, GLenum target, GLshort s, GLshort t, GLshort r, GLshort q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4sARB(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4sv(GLenum target, const GLshort *v);
SGL_HIDDEN void sgl_rec_glMultiTexCoord4sv(struct sgl_context *ctx, GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glMultiTexCoord4svARB(GLenum target, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNewList(GLuint list, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz);
SGL_HIDDEN void sgl_rec_glNormal3b(struct sgl_context *ctx, GLbyte nx, GLbyte ny, GLbyte nz);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3bv(const GLbyte *v);
SGL_HIDDEN void sgl_rec_glNormal3bv(struct sgl_context *ctx, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz);
SGL_HIDDEN void sgl_rec_glNormal3d(struct sgl_context *ctx, GLdouble nx, GLdouble ny, GLdouble nz);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glNormal3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz);
SGL_HIDDEN void sgl_rec_glNormal3f(struct sgl_context *ctx, GLfloat nx, GLfloat ny, GLfloat nz);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glNormal3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3i(GLint nx, GLint ny, GLint nz);
SGL_HIDDEN void sgl_rec_glNormal3i(struct sgl_context *ctx, GLint nx, GLint ny, GLint nz);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glNormal3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3s(GLshort nx, GLshort ny, GLshort nz);
SGL_HIDDEN void sgl_rec_glNormal3s(struct sgl_context *ctx, GLshort nx, GLshort ny, GLshort nz);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormal3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glNormal3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glNormalPointer(GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar);
SGL_HIDDEN void sgl_rec_glOrtho(struct sgl_context *ctx, GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPassThrough(GLfloat token);
SGL_HIDDEN void sgl_rec_glPassThrough(struct sgl_context *ctx, GLfloat token);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values);
SGL_HIDDEN void sgl_rec_glPixelMapfv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLfloat *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint *values);
SGL_HIDDEN void sgl_rec_glPixelMapuiv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLuint *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort *values);
SGL_HIDDEN void sgl_rec_glPixelMapusv(struct sgl_context *ctx, GLenum map, GLsizei mapsize, const GLushort *values);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelStoref(GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelStorei(GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelTransferf(GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glPixelTransferf(struct sgl_context *ctx, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelTransferi(GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glPixelTransferi(struct sgl_context *ctx, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPixelZoom(GLfloat xfactor, GLfloat yfactor);
SGL_HIDDEN void sgl_rec_glPixelZoom(struct sgl_context *ctx, GLfloat xfactor, GLfloat yfactor);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterf(GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glPointParameterf(struct sgl_context *ctx, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterfARB(GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterfEXT(GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterfv(GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glPointParameterfv(struct sgl_context *ctx, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterfvARB(GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameterfvEXT(GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameteri(GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glPointParameteri(struct sgl_context *ctx, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointParameteriv(GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glPointParameteriv(struct sgl_context *ctx, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPointSize(GLfloat size);
SGL_HIDDEN void sgl_rec_glPointSize(struct sgl_context *ctx, GLfloat size);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPolygonMode(GLenum face, GLenum mode);
SGL_HIDDEN void sgl_rec_glPolygonMode(struct sgl_context *ctx, GLenum face, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPolygonOffset(GLfloat factor, GLfloat units);
SGL_HIDDEN void sgl_rec_glPolygonOffset(struct sgl_context *ctx, GLfloat factor, GLfloat units);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPolygonStipple(const GLubyte *mask);
SGL_HIDDEN void sgl_rec_glPolygonStipple(struct sgl_context *ctx, const GLubyte *mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPopAttrib(void);
SGL_HIDDEN void sgl_rec_glPopAttrib(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPopClientAttrib(void);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPopMatrix(void);
SGL_HIDDEN void sgl_rec_glPopMatrix(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPopName(void);
SGL_HIDDEN void sgl_rec_glPopName(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPrioritizeTextures(GLsizei n, const GLuint *textures, const GLfloat *priorities);
SGL_HIDDEN void sgl_rec_glPrioritizeTextures(struct sgl_context *ctx, GLsizei n, const GLuint *textures, const GLfloat *priorities);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPrioritizeTexturesEXT(GLsizei n, const GLuint *textures, const GLclampf *priorities);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPushAttrib(GLbitfield mask);
SGL_HIDDEN void sgl_rec_glPushAttrib(struct sgl_context *ctx, GLbitfield mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPushClientAttrib(GLbitfield mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPushMatrix(void);
SGL_HIDDEN void sgl_rec_glPushMatrix(struct sgl_context *ctx);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glPushName(GLuint name);
SGL_HIDDEN void sgl_rec_glPushName(struct sgl_context *ctx, GLuint name);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2d(GLdouble x, GLdouble y);
SGL_HIDDEN void sgl_rec_glRasterPos2d(struct sgl_context *ctx, GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glRasterPos2dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2f(GLfloat x, GLfloat y);
SGL_HIDDEN void sgl_rec_glRasterPos2f(struct sgl_context *ctx, GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glRasterPos2fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2i(GLint x, GLint y);
SGL_HIDDEN void sgl_rec_glRasterPos2i(struct sgl_context *ctx, GLint x, GLint y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glRasterPos2iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2s(GLshort x, GLshort y);
SGL_HIDDEN void sgl_rec_glRasterPos2s(struct sgl_context *ctx, GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos2sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glRasterPos2sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3d(GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glRasterPos3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glRasterPos3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3f(GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glRasterPos3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glRasterPos3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3i(GLint x, GLint y, GLint z);
SGL_HIDDEN void sgl_rec_glRasterPos3i(struct sgl_context *ctx, GLint x, GLint y, GLint z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glRasterPos3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3s(GLshort x, GLshort y, GLshort z);
SGL_HIDDEN void sgl_rec_glRasterPos3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glRasterPos3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_HIDDEN void sgl_rec_glRasterPos4d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glRasterPos4dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_HIDDEN void sgl_rec_glRasterPos4f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glRasterPos4fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4i(GLint x, GLint y, GLint z, GLint w);
SGL_HIDDEN void sgl_rec_glRasterPos4i(struct sgl_context *ctx, GLint x, GLint y, GLint z, GLint w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glRasterPos4iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w);
SGL_HIDDEN void sgl_rec_glRasterPos4s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z, GLshort w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRasterPos4sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glRasterPos4sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glReadBuffer(GLenum src);
SGL_HIDDEN void sgl_rec_glReadBuffer(struct sgl_context *ctx, GLenum src);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2);
SGL_HIDDEN void sgl_rec_glRectd(struct sgl_context *ctx, GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectdv(const GLdouble *v1, const GLdouble *v2);
SGL_HIDDEN void sgl_rec_glRectdv(struct sgl_context *ctx, const GLdouble *v1, const GLdouble *v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
SGL_HIDDEN void sgl_rec_glRectf(struct sgl_context *ctx, GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectfv(const GLfloat *v1, const GLfloat *v2);
SGL_HIDDEN void sgl_rec_glRectfv(struct sgl_context *ctx, const GLfloat *v1, const GLfloat *v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRecti(GLint x1, GLint y1, GLint x2, GLint y2);
SGL_HIDDEN void sgl_rec_glRecti(struct sgl_context *ctx, GLint x1, GLint y1, GLint x2, GLint y2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectiv(const GLint *v1, const GLint *v2);
SGL_HIDDEN void sgl_rec_glRectiv(struct sgl_context *ctx, const GLint *v1, const GLint *v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2);
SGL_HIDDEN void sgl_rec_glRects(struct sgl_context *ctx, GLshort x1, GLshort y1, GLshort x2, GLshort y2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRectsv(const GLshort *v1, const GLshort *v2);
SGL_HIDDEN void sgl_rec_glRectsv(struct sgl_context *ctx, const GLshort *v1, const GLshort *v2);
SGL_IMPL_ATTR GLint GLAPIENTRY sgl_impl_glRenderMode(GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRenderbufferStorageEXT(GLenum target, GLenum internalformat, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRenderbufferStorageMultisampleEXT(GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glResetHistogram(GLenum target);
SGL_HIDDEN void sgl_rec_glResetHistogram(struct sgl_context *ctx, GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glResetMinmax(GLenum target);
SGL_HIDDEN void sgl_rec_glResetMinmax(struct sgl_context *ctx, GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glRotated(struct sgl_context *ctx, GLdouble angle, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glRotatef(struct sgl_context *ctx, GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSampleCoverage(GLfloat value, GLboolean invert);
SGL_HIDDEN void sgl_rec_glSampleCoverage(struct sgl_context *ctx, GLfloat value, GLboolean invert);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSampleCoverageARB(GLfloat value, GLboolean invert);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glScaled(GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glScaled(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glScalef(GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glScalef(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glScissor(GLint x, GLint y, GLsizei width, GLsizei height);
SGL_HIDDEN void sgl_rec_glScissor(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3b(GLbyte red, GLbyte green, GLbyte blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3b(struct sgl_context *ctx, GLbyte red, GLbyte green, GLbyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3bEXT(GLbyte red, GLbyte green, GLbyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3bv(const GLbyte *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3bv(struct sgl_context *ctx, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3bvEXT(const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3d(GLdouble red, GLdouble green, GLdouble blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3d(struct sgl_context *ctx, GLdouble red, GLdouble green, GLdouble blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3dEXT(GLdouble red, GLdouble green, GLdouble blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3dvEXT(const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3f(GLfloat red, GLfloat green, GLfloat blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3f(struct sgl_context *ctx, GLfloat red, GLfloat green, GLfloat blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3fEXT(GLfloat red, GLfloat green, GLfloat blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3fvEXT(const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3i(GLint red, GLint green, GLint blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3i(struct sgl_context *ctx, GLint red, GLint green, GLint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3iEXT(GLint red, GLint green, GLint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ivEXT(const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3s(GLshort red, GLshort green, GLshort blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3s(struct sgl_context *ctx, GLshort red, GLshort green, GLshort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3sEXT(GLshort red, GLshort green, GLshort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3svEXT(const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ub(GLubyte red, GLubyte green, GLubyte blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3ub(struct sgl_context *ctx, GLubyte red, GLubyte green, GLubyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ubEXT(GLubyte red, GLubyte green, GLubyte blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ubv(const GLubyte *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3ubv(struct sgl_context *ctx, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ubvEXT(const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3ui(GLuint red, GLuint green, GLuint blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3ui(struct sgl_context *ctx, GLuint red, GLuint green, GLuint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3uiEXT(GLuint red, GLuint green, GLuint blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3uiv(const GLuint *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3uiv(struct sgl_context *ctx, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3uivEXT(const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3us(GLushort red, GLushort green, GLushort blue);
SGL_HIDDEN void sgl_rec_glSecondaryColor3us(struct sgl_context *ctx, GLushort red, GLushort green, GLushort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3usEXT(GLushort red, GLushort green, GLushort blue);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3usv(const GLushort *v);
SGL_HIDDEN void sgl_rec_glSecondaryColor3usv(struct sgl_context *ctx, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColor3usvEXT(const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSelectBuffer(GLsizei size, GLuint *buffer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glSeparableFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *row, const void *column);
SGL_HIDDEN void sgl_rec_glSeparableFilter2D(struct sgl_context *ctx, GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *row, const void *column);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glShadeModel(GLenum mode);
SGL_HIDDEN void sgl_rec_glShadeModel(struct sgl_context *ctx, GLenum mode);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glShaderSource(GLuint shader, GLsizei count, const GLchar *const*string, const GLint *length);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glShaderSourceARB(GLhandleARB shaderObj, GLsizei count, const GLcharARB **string, const GLint *length);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilFunc(GLenum func, GLint ref, GLuint mask);
SGL_HIDDEN void sgl_rec_glStencilFunc(struct sgl_context *ctx, GLenum func, GLint ref, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask);
SGL_HIDDEN void sgl_rec_glStencilFuncSeparate(struct sgl_context *ctx, GLenum face, GLenum func, GLint ref, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilFuncSeparateATI(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask);
SGL_HIDDEN void sgl_rec_glStencilFuncSeparateATI(struct sgl_context *ctx, GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilMask(GLuint mask);
SGL_HIDDEN void sgl_rec_glStencilMask(struct sgl_context *ctx, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilMaskSeparate(GLenum face, GLuint mask);
SGL_HIDDEN void sgl_rec_glStencilMaskSeparate(struct sgl_context *ctx, GLenum face, GLuint mask);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilOp(GLenum fail, GLenum zfail, GLenum zpass);
SGL_HIDDEN void sgl_rec_glStencilOp(struct sgl_context *ctx, GLenum fail, GLenum zfail, GLenum zpass);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);
SGL_HIDDEN void sgl_rec_glStencilOpSeparate(struct sgl_context *ctx, GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glStencilOpSeparateATI(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1d(GLdouble s);
SGL_HIDDEN void sgl_rec_glTexCoord1d(struct sgl_context *ctx, GLdouble s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glTexCoord1dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1f(GLfloat s);
SGL_HIDDEN void sgl_rec_glTexCoord1f(struct sgl_context *ctx, GLfloat s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glTexCoord1fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1i(GLint s);
SGL_HIDDEN void sgl_rec_glTexCoord1i(struct sgl_context *ctx, GLint s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glTexCoord1iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1s(GLshort s);
SGL_HIDDEN void sgl_rec_glTexCoord1s(struct sgl_context *ctx, GLshort s);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord1sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glTexCoord1sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2d(GLdouble s, GLdouble t);
SGL_HIDDEN void sgl_rec_glTexCoord2d(struct sgl_context *ctx, GLdouble s, GLdouble t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glTexCoord2dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2f(GLfloat s, GLfloat t);
SGL_HIDDEN void sgl_rec_glTexCoord2f(struct sgl_context *ctx, GLfloat s, GLfloat t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glTexCoord2fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2i(GLint s, GLint t);
SGL_HIDDEN void sgl_rec_glTexCoord2i(struct sgl_context *ctx, GLint s, GLint t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glTexCoord2iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2s(GLshort s, GLshort t);
SGL_HIDDEN void sgl_rec_glTexCoord2s(struct sgl_context *ctx, GLshort s, GLshort t);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord2sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glTexCoord2sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3d(GLdouble s, GLdouble t, GLdouble r);
SGL_HIDDEN void sgl_rec_glTexCoord3d(struct sgl_context *ctx, GLdouble s, GLdouble t, GLdouble r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glTexCoord3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3f(GLfloat s, GLfloat t, GLfloat r);
SGL_HIDDEN void sgl_rec_glTexCoord3f(struct sgl_context *ctx, GLfloat s, GLfloat t, GLfloat r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glTexCoord3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3i(GLint s, GLint t, GLint r);
SGL_HIDDEN void sgl_rec_glTexCoord3i(struct sgl_context *ctx, GLint s, GLint t, GLint r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glTexCoord3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3s(GLshort s, GLshort t, GLshort r);
SGL_HIDDEN void sgl_rec_glTexCoord3s(struct sgl_context *ctx, GLshort s, GLshort t, GLshort r);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glTexCoord3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q);
SGL_HIDDEN void sgl_rec_glTexCoord4d(struct sgl_context *ctx, GLdouble s, GLdouble t, GLdouble r, GLdouble q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glTexCoord4dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q);
SGL_HIDDEN void sgl_rec_glTexCoord4f(struct sgl_context *ctx, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glTexCoord4fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4i(GLint s, GLint t, GLint r, GLint q);
SGL_HIDDEN void sgl_rec_glTexCoord4i(struct sgl_context *ctx, GLint s, GLint t, GLint r, GLint q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glTexCoord4iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q);
SGL_HIDDEN void sgl_rec_glTexCoord4s(struct sgl_context *ctx, GLshort s, GLshort t, GLshort r, GLshort q);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoord4sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glTexCoord4sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexEnvf(GLenum target, GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glTexEnvf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glTexEnvfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexEnvi(GLenum target, GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glTexEnvi(struct sgl_context *ctx, GLenum target, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexEnviv(GLenum target, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glTexEnviv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGend(GLenum coord, GLenum pname, GLdouble param);
SGL_HIDDEN void sgl_rec_glTexGend(struct sgl_context *ctx, GLenum coord, GLenum pname, GLdouble param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGendv(GLenum coord, GLenum pname, const GLdouble *params);
SGL_HIDDEN void sgl_rec_glTexGendv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLdouble *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGenf(GLenum coord, GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glTexGenf(struct sgl_context *ctx, GLenum coord, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glTexGenfv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGeni(GLenum coord, GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glTexGeni(struct sgl_context *ctx, GLenum coord, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexGeniv(GLenum coord, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glTexGeniv(struct sgl_context *ctx, GLenum coord, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexImage3DEXT(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexParameterf(GLenum target, GLenum pname, GLfloat param);
SGL_HIDDEN void sgl_rec_glTexParameterf(struct sgl_context *ctx, GLenum target, GLenum pname, GLfloat param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params);
SGL_HIDDEN void sgl_rec_glTexParameterfv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLfloat *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexParameteri(GLenum target, GLenum pname, GLint param);
SGL_HIDDEN void sgl_rec_glTexParameteri(struct sgl_context *ctx, GLenum target, GLenum pname, GLint param);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexParameteriv(GLenum target, GLenum pname, const GLint *params);
SGL_HIDDEN void sgl_rec_glTexParameteriv(struct sgl_context *ctx, GLenum target, GLenum pname, const GLint *params);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexSubImage1D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexSubImage2D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels);
SGL_HIDDEN void sgl_rec_glTexSubImage3D(struct sgl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTranslated(GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glTranslated(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glTranslatef(GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glTranslatef(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1f(GLint location, GLfloat v0);
SGL_HIDDEN void sgl_rec_glUniform1f(struct sgl_context *ctx, GLint location, GLfloat v0);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1fARB(GLint location, GLfloat v0);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1fv(GLint location, GLsizei count, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniform1fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1fvARB(GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1i(GLint location, GLint v0);
SGL_HIDDEN void sgl_rec_glUniform1i(struct sgl_context *ctx, GLint location, GLint v0);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1iARB(GLint location, GLint v0);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1iv(GLint location, GLsizei count, const GLint *value);
SGL_HIDDEN void sgl_rec_glUniform1iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform1ivARB(GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2f(GLint location, GLfloat v0, GLfloat v1);
SGL_HIDDEN void sgl_rec_glUniform2f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2fARB(GLint location, GLfloat v0, GLfloat v1);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2fv(GLint location, GLsizei count, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniform2fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2fvARB(GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2i(GLint location, GLint v0, GLint v1);
SGL_HIDDEN void sgl_rec_glUniform2i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2iARB(GLint location, GLint v0, GLint v1);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2iv(GLint location, GLsizei count, const GLint *value);
SGL_HIDDEN void sgl_rec_glUniform2iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform2ivARB(GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2);
SGL_HIDDEN void sgl_rec_glUniform3f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1, GLfloat v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3fARB(GLint location, GLfloat v0, GLfloat v1, GLfloat v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3fv(GLint location, GLsizei count, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniform3fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3fvARB(GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3i(GLint location, GLint v0, GLint v1, GLint v2);
SGL_HIDDEN void sgl_rec_glUniform3i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1, GLint v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3iARB(GLint location, GLint v0, GLint v1, GLint v2);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3iv(GLint location, GLsizei count, const GLint *value);
SGL_HIDDEN void sgl_rec_glUniform3iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform3ivARB(GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3);
SGL_HIDDEN void sgl_rec_glUniform4f(struct sgl_context *ctx, GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4fARB(GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4fv(GLint location, GLsizei count, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniform4fv(struct sgl_context *ctx, GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4fvARB(GLint location, GLsizei count, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4i(GLint location, GLint v0, GLint v1, GLint v2, GLint v3);
SGL_HIDDEN void sgl_rec_glUniform4i(struct sgl_context *ctx, GLint location, GLint v0, GLint v1, GLint v2, GLint v3);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4iARB(GLint location, GLint v0, GLint v1, GLint v2, GLint v3);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4iv(GLint location, GLsizei count, const GLint *value);
SGL_HIDDEN void sgl_rec_glUniform4iv(struct sgl_context *ctx, GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniform4ivARB(GLint location, GLsizei count, const GLint *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix2fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix2x3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix2x3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix2x4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix2x4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix3fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix3x2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix3x2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix3x4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix3x4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix4fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix4fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix4x2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix4x2fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUniformMatrix4x3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_HIDDEN void sgl_rec_glUniformMatrix4x3fv(struct sgl_context *ctx, GLint location, GLsizei count, GLboolean transpose, const GLfloat *value);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glUnmapBuffer(GLenum target);
SGL_IMPL_ATTR GLboolean GLAPIENTRY sgl_impl_glUnmapBufferARB(GLenum target);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUseProgram(GLuint program);
SGL_HIDDEN void sgl_rec_glUseProgram(struct sgl_context *ctx, GLuint program);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glUseProgramObjectARB(GLhandleARB programObj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glValidateProgram(GLuint program);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glValidateProgramARB(GLhandleARB programObj);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2d(GLdouble x, GLdouble y);
SGL_HIDDEN void sgl_rec_glVertex2d(struct sgl_context *ctx, GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertex2dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2f(GLfloat x, GLfloat y);
SGL_HIDDEN void sgl_rec_glVertex2f(struct sgl_context *ctx, GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertex2fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2i(GLint x, GLint y);
SGL_HIDDEN void sgl_rec_glVertex2i(struct sgl_context *ctx, GLint x, GLint y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glVertex2iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2s(GLshort x, GLshort y);
SGL_HIDDEN void sgl_rec_glVertex2s(struct sgl_context *ctx, GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex2sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertex2sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3d(GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glVertex3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertex3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3f(GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glVertex3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertex3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3i(GLint x, GLint y, GLint z);
SGL_HIDDEN void sgl_rec_glVertex3i(struct sgl_context *ctx, GLint x, GLint y, GLint z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glVertex3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3s(GLshort x, GLshort y, GLshort z);
SGL_HIDDEN void sgl_rec_glVertex3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertex3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_HIDDEN void sgl_rec_glVertex4d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertex4dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_HIDDEN void sgl_rec_glVertex4f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertex4fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4i(GLint x, GLint y, GLint z, GLint w);
SGL_HIDDEN void sgl_rec_glVertex4i(struct sgl_context *ctx, GLint x, GLint y, GLint z, GLint w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glVertex4iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w);
SGL_HIDDEN void sgl_rec_glVertex4s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z, GLshort w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertex4sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertex4sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1d(GLuint index, GLdouble x);
SGL_HIDDEN void sgl_rec_glVertexAttrib1d(struct sgl_context *ctx, GLuint index, GLdouble x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1dARB(GLuint index, GLdouble x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1dv(GLuint index, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib1dv(struct sgl_context *ctx, GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1dvARB(GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1f(GLuint index, GLfloat x);
SGL_HIDDEN void sgl_rec_glVertexAttrib1f(struct sgl_context *ctx, GLuint index, GLfloat x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1fARB(GLuint index, GLfloat x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1fv(GLuint index, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib1fv(struct sgl_context *ctx, GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1fvARB(GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1s(GLuint index, GLshort x);
SGL_HIDDEN void sgl_rec_glVertexAttrib1s(struct sgl_context *ctx, GLuint index, GLshort x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1sARB(GLuint index, GLshort x);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1sv(GLuint index, const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib1sv(struct sgl_context *ctx, GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib1svARB(GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2d(GLuint index, GLdouble x, GLdouble y);
SGL_HIDDEN void sgl_rec_glVertexAttrib2d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2dARB(GLuint index, GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2dv(GLuint index, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib2dv(struct sgl_context *ctx, GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2dvARB(GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2f(GLuint index, GLfloat x, GLfloat y);
SGL_HIDDEN void sgl_rec_glVertexAttrib2f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2fARB(GLuint index, GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2fv(GLuint index, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib2fv(struct sgl_context *ctx, GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2fvARB(GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2s(GLuint index, GLshort x, GLshort y);
SGL_HIDDEN void sgl_rec_glVertexAttrib2s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2sARB(GLuint index, GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2sv(GLuint index, const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib2sv(struct sgl_context *ctx, GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib2svARB(GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3d(GLuint index, GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glVertexAttrib3d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3dARB(GLuint index, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3dv(GLuint index, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib3dv(struct sgl_context *ctx, GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3dvARB(GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3f(GLuint index, GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glVertexAttrib3f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3fARB(GLuint index, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3fv(GLuint index, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib3fv(struct sgl_context *ctx, GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3fvARB(GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3s(GLuint index, GLshort x, GLshort y, GLshort z);
SGL_HIDDEN void sgl_rec_glVertexAttrib3s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3sARB(GLuint index, GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3sv(GLuint index, const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib3sv(struct sgl_context *ctx, GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib3svARB(GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nbv(GLuint index, const GLbyte *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nbv(struct sgl_context *ctx, GLuint index, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NbvARB(GLuint index, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Niv(GLuint index, const GLint *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Niv(struct sgl_context *ctx, GLuint index, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NivARB(GLuint index, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nsv(GLuint index, const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nsv(struct sgl_context *ctx, GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NsvARB(GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nub(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nub(struct sgl_context *ctx, GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NubARB(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nubv(GLuint index, const GLubyte *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nubv(struct sgl_context *ctx, GLuint index, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NubvARB(GLuint index, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nuiv(GLuint index, const GLuint *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nuiv(struct sgl_context *ctx, GLuint index, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NuivARB(GLuint index, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4Nusv(GLuint index, const GLushort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4Nusv(struct sgl_context *ctx, GLuint index, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4NusvARB(GLuint index, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4bv(GLuint index, const GLbyte *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4bv(struct sgl_context *ctx, GLuint index, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4bvARB(GLuint index, const GLbyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4d(GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_HIDDEN void sgl_rec_glVertexAttrib4d(struct sgl_context *ctx, GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4dARB(GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4dv(GLuint index, const GLdouble *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4dv(struct sgl_context *ctx, GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4dvARB(GLuint index, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4f(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_HIDDEN void sgl_rec_glVertexAttrib4f(struct sgl_context *ctx, GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4fARB(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4fv(GLuint index, const GLfloat *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4fv(struct sgl_context *ctx, GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4fvARB(GLuint index, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4iv(GLuint index, const GLint *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4iv(struct sgl_context *ctx, GLuint index, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4ivARB(GLuint index, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4s(GLuint index, GLshort x, GLshort y, GLshort z, GLshort w);
SGL_HIDDEN void sgl_rec_glVertexAttrib4s(struct sgl_context *ctx, GLuint index, GLshort x, GLshort y, GLshort z, GLshort w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4sARB(GLuint index, GLshort x, GLshort y, GLshort z, GLshort w);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4sv(GLuint index, const GLshort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4sv(struct sgl_context *ctx, GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4svARB(GLuint index, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4ubv(GLuint index, const GLubyte *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4ubv(struct sgl_context *ctx, GLuint index, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4ubvARB(GLuint index, const GLubyte *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4uiv(GLuint index, const GLuint *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4uiv(struct sgl_context *ctx, GLuint index, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4uivARB(GLuint index, const GLuint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4usv(GLuint index, const GLushort *v);
SGL_HIDDEN void sgl_rec_glVertexAttrib4usv(struct sgl_context *ctx, GLuint index, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttrib4usvARB(GLuint index, const GLushort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexAttribPointerARB(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *pointer);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glViewport(GLint x, GLint y, GLsizei width, GLsizei height);
SGL_HIDDEN void sgl_rec_glViewport(struct sgl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2d(GLdouble x, GLdouble y);
SGL_HIDDEN void sgl_rec_glWindowPos2d(struct sgl_context *ctx, GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2dARB(GLdouble x, GLdouble y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glWindowPos2dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2dvARB(const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2f(GLfloat x, GLfloat y);
SGL_HIDDEN void sgl_rec_glWindowPos2f(struct sgl_context *ctx, GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2fARB(GLfloat x, GLfloat y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glWindowPos2fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2fvARB(const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2i(GLint x, GLint y);
SGL_HIDDEN void sgl_rec_glWindowPos2i(struct sgl_context *ctx, GLint x, GLint y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2iARB(GLint x, GLint y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glWindowPos2iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2ivARB(const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2s(GLshort x, GLshort y);
SGL_HIDDEN void sgl_rec_glWindowPos2s(struct sgl_context *ctx, GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2sARB(GLshort x, GLshort y);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glWindowPos2sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos2svARB(const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3d(GLdouble x, GLdouble y, GLdouble z);
SGL_HIDDEN void sgl_rec_glWindowPos3d(struct sgl_context *ctx, GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3dARB(GLdouble x, GLdouble y, GLdouble z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3dv(const GLdouble *v);
SGL_HIDDEN void sgl_rec_glWindowPos3dv(struct sgl_context *ctx, const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3dvARB(const GLdouble *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3f(GLfloat x, GLfloat y, GLfloat z);
SGL_HIDDEN void sgl_rec_glWindowPos3f(struct sgl_context *ctx, GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3fARB(GLfloat x, GLfloat y, GLfloat z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3fv(const GLfloat *v);
SGL_HIDDEN void sgl_rec_glWindowPos3fv(struct sgl_context *ctx, const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3fvARB(const GLfloat *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3i(GLint x, GLint y, GLint z);
SGL_HIDDEN void sgl_rec_glWindowPos3i(struct sgl_context *ctx, GLint x, GLint y, GLint z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3iARB(GLint x, GLint y, GLint z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3iv(const GLint *v);
SGL_HIDDEN void sgl_rec_glWindowPos3iv(struct sgl_context *ctx, const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3ivARB(const GLint *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3s(GLshort x, GLshort y, GLshort z);
SGL_HIDDEN void sgl_rec_glWindowPos3s(struct sgl_context *ctx, GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3sARB(GLshort x, GLshort y, GLshort z);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3sv(const GLshort *v);
SGL_HIDDEN void sgl_rec_glWindowPos3sv(struct sgl_context *ctx, const GLshort *v);
SGL_IMPL_ATTR void GLAPIENTRY sgl_impl_glWindowPos3svARB(const GLshort *v);

#define SGL_WRAP_glAccum \
    SGL_EXPORT void GLAPIENTRY glAccum(GLenum op, GLfloat value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glAccum(sgl_c_, op, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glAccum(op, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glActiveStencilFaceEXT \
    SGL_EXPORT void GLAPIENTRY glActiveStencilFaceEXT(GLenum face) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glActiveStencilFaceEXT(sgl_c_, face); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glActiveStencilFaceEXT(face); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glActiveTexture \
    SGL_EXPORT void GLAPIENTRY glActiveTexture(GLenum texture) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glActiveTexture(sgl_c_, texture); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glActiveTexture(texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glActiveTextureARB \
    SGL_EXPORT void GLAPIENTRY glActiveTextureARB(GLenum texture) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glActiveTexture(sgl_c_, texture); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glActiveTextureARB(texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glAlphaFunc \
    SGL_EXPORT void GLAPIENTRY glAlphaFunc(GLenum func, GLfloat ref) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glAlphaFunc(sgl_c_, func, ref); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glAlphaFunc(func, ref); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glAreTexturesResident \
    SGL_EXPORT GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint *textures, GLboolean *residences) { \
    return sgl_impl_glAreTexturesResident(n, textures, residences); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glAreTexturesResidentEXT \
    SGL_EXPORT GLboolean GLAPIENTRY glAreTexturesResidentEXT(GLsizei n, const GLuint *textures, GLboolean *residences) { \
    return sgl_impl_glAreTexturesResidentEXT(n, textures, residences); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glArrayElement \
    SGL_EXPORT void GLAPIENTRY glArrayElement(GLint i) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glArrayElement(sgl_c_, i); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glArrayElement(i); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glAttachObjectARB \
    SGL_EXPORT void GLAPIENTRY glAttachObjectARB(GLhandleARB containerObj, GLhandleARB obj) { \
    sgl_impl_glAttachObjectARB(containerObj, obj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glAttachShader \
    SGL_EXPORT void GLAPIENTRY glAttachShader(GLuint program, GLuint shader) { \
    sgl_impl_glAttachShader(program, shader); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBegin \
    SGL_EXPORT void GLAPIENTRY glBegin(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBegin(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBegin(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBeginQuery \
    SGL_EXPORT void GLAPIENTRY glBeginQuery(GLenum target, GLuint id) { \
    sgl_impl_glBeginQuery(target, id); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBeginQueryARB \
    SGL_EXPORT void GLAPIENTRY glBeginQueryARB(GLenum target, GLuint id) { \
    sgl_impl_glBeginQueryARB(target, id); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindAttribLocation \
    SGL_EXPORT void GLAPIENTRY glBindAttribLocation(GLuint program, GLuint index, const GLchar *name) { \
    sgl_impl_glBindAttribLocation(program, index, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindAttribLocationARB \
    SGL_EXPORT void GLAPIENTRY glBindAttribLocationARB(GLhandleARB programObj, GLuint index, const GLcharARB *name) { \
    sgl_impl_glBindAttribLocationARB(programObj, index, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindBuffer \
    SGL_EXPORT void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) { \
    sgl_impl_glBindBuffer(target, buffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindBufferARB \
    SGL_EXPORT void GLAPIENTRY glBindBufferARB(GLenum target, GLuint buffer) { \
    sgl_impl_glBindBufferARB(target, buffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindFramebuffer \
    SGL_EXPORT void GLAPIENTRY glBindFramebuffer(GLenum target, GLuint framebuffer) { \
    sgl_impl_glBindFramebuffer(target, framebuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindFramebufferEXT \
    SGL_EXPORT void GLAPIENTRY glBindFramebufferEXT(GLenum target, GLuint framebuffer) { \
    sgl_impl_glBindFramebufferEXT(target, framebuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindRenderbuffer \
    SGL_EXPORT void GLAPIENTRY glBindRenderbuffer(GLenum target, GLuint renderbuffer) { \
    sgl_impl_glBindRenderbuffer(target, renderbuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindRenderbufferEXT \
    SGL_EXPORT void GLAPIENTRY glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) { \
    sgl_impl_glBindRenderbufferEXT(target, renderbuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindTexture \
    SGL_EXPORT void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBindTexture(sgl_c_, target, texture); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBindTexture(target, texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBindTextureEXT \
    SGL_EXPORT void GLAPIENTRY glBindTextureEXT(GLenum target, GLuint texture) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBindTexture(sgl_c_, target, texture); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBindTextureEXT(target, texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBitmap \
    SGL_EXPORT void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bitmap) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBitmap(sgl_c_, width, height, xorig, yorig, xmove, ymove, bitmap); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendColor \
    SGL_EXPORT void GLAPIENTRY glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendColor(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendColor(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendColorEXT \
    SGL_EXPORT void GLAPIENTRY glBlendColorEXT(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendColor(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendColorEXT(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendEquation \
    SGL_EXPORT void GLAPIENTRY glBlendEquation(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendEquation(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendEquation(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendEquationEXT \
    SGL_EXPORT void GLAPIENTRY glBlendEquationEXT(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendEquation(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendEquationEXT(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendEquationSeparate \
    SGL_EXPORT void GLAPIENTRY glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendEquationSeparate(sgl_c_, modeRGB, modeAlpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendEquationSeparate(modeRGB, modeAlpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendEquationSeparateEXT \
    SGL_EXPORT void GLAPIENTRY glBlendEquationSeparateEXT(GLenum modeRGB, GLenum modeAlpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendEquationSeparate(sgl_c_, modeRGB, modeAlpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendEquationSeparateEXT(modeRGB, modeAlpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendFunc \
    SGL_EXPORT void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendFunc(sgl_c_, sfactor, dfactor); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendFunc(sfactor, dfactor); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendFuncSeparate \
    SGL_EXPORT void GLAPIENTRY glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendFuncSeparate(sgl_c_, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlendFuncSeparateEXT \
    SGL_EXPORT void GLAPIENTRY glBlendFuncSeparateEXT(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlendFuncSeparate(sgl_c_, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlendFuncSeparateEXT(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlitFramebuffer \
    SGL_EXPORT void GLAPIENTRY glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlitFramebuffer(sgl_c_, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlitFramebuffer(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBlitFramebufferEXT \
    SGL_EXPORT void GLAPIENTRY glBlitFramebufferEXT(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glBlitFramebufferEXT(sgl_c_, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glBlitFramebufferEXT(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBufferData \
    SGL_EXPORT void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const void *data, GLenum usage) { \
    sgl_impl_glBufferData(target, size, data, usage); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBufferDataARB \
    SGL_EXPORT void GLAPIENTRY glBufferDataARB(GLenum target, GLsizeiptrARB size, const void *data, GLenum usage) { \
    sgl_impl_glBufferDataARB(target, size, data, usage); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBufferSubData \
    SGL_EXPORT void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void *data) { \
    sgl_impl_glBufferSubData(target, offset, size, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glBufferSubDataARB \
    SGL_EXPORT void GLAPIENTRY glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, const void *data) { \
    sgl_impl_glBufferSubDataARB(target, offset, size, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCallList \
    SGL_EXPORT void GLAPIENTRY glCallList(GLuint list) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCallList(sgl_c_, list); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCallList(list); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCallLists \
    SGL_EXPORT void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const void *lists) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCallLists(sgl_c_, n, type, lists); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCallLists(n, type, lists); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCheckFramebufferStatus \
    SGL_EXPORT GLenum GLAPIENTRY glCheckFramebufferStatus(GLenum target) { \
    return sgl_impl_glCheckFramebufferStatus(target); } \
    SGL_HIDDEN GLenum GLAPIENTRY
#define SGL_WRAP_glCheckFramebufferStatusEXT \
    SGL_EXPORT GLenum GLAPIENTRY glCheckFramebufferStatusEXT(GLenum target) { \
    return sgl_impl_glCheckFramebufferStatusEXT(target); } \
    SGL_HIDDEN GLenum GLAPIENTRY
#define SGL_WRAP_glClear \
    SGL_EXPORT void GLAPIENTRY glClear(GLbitfield mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClear(sgl_c_, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClear(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClearAccum \
    SGL_EXPORT void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClearAccum(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClearAccum(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClearColor \
    SGL_EXPORT void GLAPIENTRY glClearColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClearColor(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClearColor(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClearDepth \
    SGL_EXPORT void GLAPIENTRY glClearDepth(GLdouble depth) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClearDepth(sgl_c_, depth); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClearDepth(depth); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClearIndex \
    SGL_EXPORT void GLAPIENTRY glClearIndex(GLfloat c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClearIndex(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClearIndex(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClearStencil \
    SGL_EXPORT void GLAPIENTRY glClearStencil(GLint s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClearStencil(sgl_c_, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClearStencil(s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClientActiveTexture \
    SGL_EXPORT void GLAPIENTRY glClientActiveTexture(GLenum texture) { \
    sgl_impl_glClientActiveTexture(texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClientActiveTextureARB \
    SGL_EXPORT void GLAPIENTRY glClientActiveTextureARB(GLenum texture) { \
    sgl_impl_glClientActiveTextureARB(texture); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glClipPlane \
    SGL_EXPORT void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble *equation) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glClipPlane(sgl_c_, plane, equation); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glClipPlane(plane, equation); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3b \
    SGL_EXPORT void GLAPIENTRY glColor3b(GLbyte red, GLbyte green, GLbyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3b(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3b(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3bv \
    SGL_EXPORT void GLAPIENTRY glColor3bv(const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3bv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3bv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3d \
    SGL_EXPORT void GLAPIENTRY glColor3d(GLdouble red, GLdouble green, GLdouble blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3d(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3d(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3dv \
    SGL_EXPORT void GLAPIENTRY glColor3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3f \
    SGL_EXPORT void GLAPIENTRY glColor3f(GLfloat red, GLfloat green, GLfloat blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3f(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3f(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3fv \
    SGL_EXPORT void GLAPIENTRY glColor3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3i \
    SGL_EXPORT void GLAPIENTRY glColor3i(GLint red, GLint green, GLint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3i(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3i(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3iv \
    SGL_EXPORT void GLAPIENTRY glColor3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3s \
    SGL_EXPORT void GLAPIENTRY glColor3s(GLshort red, GLshort green, GLshort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3s(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3s(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3sv \
    SGL_EXPORT void GLAPIENTRY glColor3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3ub \
    SGL_EXPORT void GLAPIENTRY glColor3ub(GLubyte red, GLubyte green, GLubyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3ub(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3ub(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3ubv \
    SGL_EXPORT void GLAPIENTRY glColor3ubv(const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3ubv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3ubv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3ui \
    SGL_EXPORT void GLAPIENTRY glColor3ui(GLuint red, GLuint green, GLuint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3ui(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3ui(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3uiv \
    SGL_EXPORT void GLAPIENTRY glColor3uiv(const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3uiv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3uiv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3us \
    SGL_EXPORT void GLAPIENTRY glColor3us(GLushort red, GLushort green, GLushort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3us(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3us(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor3usv \
    SGL_EXPORT void GLAPIENTRY glColor3usv(const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor3usv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor3usv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4b \
    SGL_EXPORT void GLAPIENTRY glColor4b(GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4b(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4b(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4bv \
    SGL_EXPORT void GLAPIENTRY glColor4bv(const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4bv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4bv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4d \
    SGL_EXPORT void GLAPIENTRY glColor4d(GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4d(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4d(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4dv \
    SGL_EXPORT void GLAPIENTRY glColor4dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4f \
    SGL_EXPORT void GLAPIENTRY glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4f(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4f(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4fv \
    SGL_EXPORT void GLAPIENTRY glColor4fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4i \
    SGL_EXPORT void GLAPIENTRY glColor4i(GLint red, GLint green, GLint blue, GLint alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4i(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4i(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4iv \
    SGL_EXPORT void GLAPIENTRY glColor4iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4s \
    SGL_EXPORT void GLAPIENTRY glColor4s(GLshort red, GLshort green, GLshort blue, GLshort alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4s(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4s(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4sv \
    SGL_EXPORT void GLAPIENTRY glColor4sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4ub \
    SGL_EXPORT void GLAPIENTRY glColor4ub(GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4ub(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4ub(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4ubv \
    SGL_EXPORT void GLAPIENTRY glColor4ubv(const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4ubv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4ubv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4ui \
    SGL_EXPORT void GLAPIENTRY glColor4ui(GLuint red, GLuint green, GLuint blue, GLuint alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4ui(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4ui(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4uiv \
    SGL_EXPORT void GLAPIENTRY glColor4uiv(const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4uiv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4uiv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4us \
    SGL_EXPORT void GLAPIENTRY glColor4us(GLushort red, GLushort green, GLushort blue, GLushort alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4us(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4us(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColor4usv \
    SGL_EXPORT void GLAPIENTRY glColor4usv(const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColor4usv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColor4usv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorMask \
    SGL_EXPORT void GLAPIENTRY glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColorMask(sgl_c_, red, green, blue, alpha); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorMask(red, green, blue, alpha); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorMaterial \
    SGL_EXPORT void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColorMaterial(sgl_c_, face, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorMaterial(face, mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorPointer \
    SGL_EXPORT void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glColorPointer(size, type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorSubTable \
    SGL_EXPORT void GLAPIENTRY glColorSubTable(GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColorSubTable(sgl_c_, target, start, count, format, type, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorSubTable(target, start, count, format, type, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorTable \
    SGL_EXPORT void GLAPIENTRY glColorTable(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *table) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_COLOR_TABLE || target == GL_PROXY_POST_CONVOLUTION_COLOR_TABLE || target == GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE)) { \
    sgl_rec_glColorTable(sgl_c_, target, internalformat, width, format, type, table); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorTable(target, internalformat, width, format, type, table); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorTableParameterfv \
    SGL_EXPORT void GLAPIENTRY glColorTableParameterfv(GLenum target, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColorTableParameterfv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorTableParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glColorTableParameteriv \
    SGL_EXPORT void GLAPIENTRY glColorTableParameteriv(GLenum target, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glColorTableParameteriv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glColorTableParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompileShader \
    SGL_EXPORT void GLAPIENTRY glCompileShader(GLuint shader) { \
    sgl_impl_glCompileShader(shader); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompileShaderARB \
    SGL_EXPORT void GLAPIENTRY glCompileShaderARB(GLhandleARB shaderObj) { \
    sgl_impl_glCompileShaderARB(shaderObj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage1D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_1D)) { \
    sgl_rec_glCompressedTexImage1D(sgl_c_, target, level, internalformat, width, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage1D(target, level, internalformat, width, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage1DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage1DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_1D)) { \
    sgl_rec_glCompressedTexImage1D(sgl_c_, target, level, internalformat, width, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage1DARB(target, level, internalformat, width, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage2D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP)) { \
    sgl_rec_glCompressedTexImage2D(sgl_c_, target, level, internalformat, width, height, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage2D(target, level, internalformat, width, height, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage2DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage2DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP)) { \
    sgl_rec_glCompressedTexImage2D(sgl_c_, target, level, internalformat, width, height, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage2DARB(target, level, internalformat, width, height, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage3D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_3D)) { \
    sgl_rec_glCompressedTexImage3D(sgl_c_, target, level, internalformat, width, height, depth, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage3D(target, level, internalformat, width, height, depth, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexImage3DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexImage3DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_3D)) { \
    sgl_rec_glCompressedTexImage3D(sgl_c_, target, level, internalformat, width, height, depth, border, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexImage3DARB(target, level, internalformat, width, height, depth, border, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage1D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage1D(sgl_c_, target, level, xoffset, width, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage1D(target, level, xoffset, width, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage1DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage1DARB(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage1D(sgl_c_, target, level, xoffset, width, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage1DARB(target, level, xoffset, width, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage2D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, width, height, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage2DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage2DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, width, height, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage2DARB(target, level, xoffset, yoffset, width, height, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage3D \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCompressedTexSubImage3DARB \
    SGL_EXPORT void GLAPIENTRY glCompressedTexSubImage3DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const void *data) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCompressedTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize, data); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCompressedTexSubImage3DARB(target, level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionFilter1D \
    SGL_EXPORT void GLAPIENTRY glConvolutionFilter1D(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const void *image) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionFilter1D(sgl_c_, target, internalformat, width, format, type, image); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionFilter1D(target, internalformat, width, format, type, image); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionFilter2D \
    SGL_EXPORT void GLAPIENTRY glConvolutionFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *image) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionFilter2D(sgl_c_, target, internalformat, width, height, format, type, image); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionFilter2D(target, internalformat, width, height, format, type, image); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionParameterf \
    SGL_EXPORT void GLAPIENTRY glConvolutionParameterf(GLenum target, GLenum pname, GLfloat params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionParameterf(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionParameterf(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionParameterfv \
    SGL_EXPORT void GLAPIENTRY glConvolutionParameterfv(GLenum target, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionParameterfv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionParameteri \
    SGL_EXPORT void GLAPIENTRY glConvolutionParameteri(GLenum target, GLenum pname, GLint params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionParameteri(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionParameteri(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glConvolutionParameteriv \
    SGL_EXPORT void GLAPIENTRY glConvolutionParameteriv(GLenum target, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glConvolutionParameteriv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glConvolutionParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyColorSubTable \
    SGL_EXPORT void GLAPIENTRY glCopyColorSubTable(GLenum target, GLsizei start, GLint x, GLint y, GLsizei width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyColorSubTable(sgl_c_, target, start, x, y, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyColorSubTable(target, start, x, y, width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyColorTable \
    SGL_EXPORT void GLAPIENTRY glCopyColorTable(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyColorTable(sgl_c_, target, internalformat, x, y, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyColorTable(target, internalformat, x, y, width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyConvolutionFilter1D \
    SGL_EXPORT void GLAPIENTRY glCopyConvolutionFilter1D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyConvolutionFilter1D(sgl_c_, target, internalformat, x, y, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyConvolutionFilter1D(target, internalformat, x, y, width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyConvolutionFilter2D \
    SGL_EXPORT void GLAPIENTRY glCopyConvolutionFilter2D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyConvolutionFilter2D(sgl_c_, target, internalformat, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyConvolutionFilter2D(target, internalformat, x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyPixels \
    SGL_EXPORT void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyPixels(sgl_c_, x, y, width, height, type); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyPixels(x, y, width, height, type); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexImage1D \
    SGL_EXPORT void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexImage1D(sgl_c_, target, level, internalformat, x, y, width, border); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexImage1D(target, level, internalformat, x, y, width, border); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexImage1DEXT \
    SGL_EXPORT void GLAPIENTRY glCopyTexImage1DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexImage1D(sgl_c_, target, level, internalformat, x, y, width, border); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexImage1DEXT(target, level, internalformat, x, y, width, border); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexImage2D \
    SGL_EXPORT void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexImage2D(sgl_c_, target, level, internalformat, x, y, width, height, border); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexImage2D(target, level, internalformat, x, y, width, height, border); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexImage2DEXT \
    SGL_EXPORT void GLAPIENTRY glCopyTexImage2DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexImage2D(sgl_c_, target, level, internalformat, x, y, width, height, border); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexImage2DEXT(target, level, internalformat, x, y, width, height, border); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage1D \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage1D(sgl_c_, target, level, xoffset, x, y, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage1D(target, level, xoffset, x, y, width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage1DEXT \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage1D(sgl_c_, target, level, xoffset, x, y, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage1DEXT(target, level, xoffset, x, y, width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage2D \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage2DEXT \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage2DEXT(target, level, xoffset, yoffset, x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage3D \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCopyTexSubImage3DEXT \
    SGL_EXPORT void GLAPIENTRY glCopyTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCopyTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCopyTexSubImage3DEXT(target, level, xoffset, yoffset, zoffset, x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glCreateProgram \
    SGL_EXPORT GLuint GLAPIENTRY glCreateProgram(void) { \
    return sgl_impl_glCreateProgram(); } \
    SGL_HIDDEN GLuint GLAPIENTRY
#define SGL_WRAP_glCreateProgramObjectARB \
    SGL_EXPORT GLhandleARB GLAPIENTRY glCreateProgramObjectARB(void) { \
    return sgl_impl_glCreateProgramObjectARB(); } \
    SGL_HIDDEN GLhandleARB GLAPIENTRY
#define SGL_WRAP_glCreateShader \
    SGL_EXPORT GLuint GLAPIENTRY glCreateShader(GLenum type) { \
    return sgl_impl_glCreateShader(type); } \
    SGL_HIDDEN GLuint GLAPIENTRY
#define SGL_WRAP_glCreateShaderObjectARB \
    SGL_EXPORT GLhandleARB GLAPIENTRY glCreateShaderObjectARB(GLenum shaderType) { \
    return sgl_impl_glCreateShaderObjectARB(shaderType); } \
    SGL_HIDDEN GLhandleARB GLAPIENTRY
#define SGL_WRAP_glCullFace \
    SGL_EXPORT void GLAPIENTRY glCullFace(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glCullFace(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glCullFace(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteBuffers \
    SGL_EXPORT void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint *buffers) { \
    sgl_impl_glDeleteBuffers(n, buffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteBuffersARB \
    SGL_EXPORT void GLAPIENTRY glDeleteBuffersARB(GLsizei n, const GLuint *buffers) { \
    sgl_impl_glDeleteBuffersARB(n, buffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteFramebuffers \
    SGL_EXPORT void GLAPIENTRY glDeleteFramebuffers(GLsizei n, const GLuint *framebuffers) { \
    sgl_impl_glDeleteFramebuffers(n, framebuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteFramebuffersEXT \
    SGL_EXPORT void GLAPIENTRY glDeleteFramebuffersEXT(GLsizei n, const GLuint *framebuffers) { \
    sgl_impl_glDeleteFramebuffersEXT(n, framebuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteLists \
    SGL_EXPORT void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) { \
    sgl_impl_glDeleteLists(list, range); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteObjectARB \
    SGL_EXPORT void GLAPIENTRY glDeleteObjectARB(GLhandleARB obj) { \
    sgl_impl_glDeleteObjectARB(obj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteProgram \
    SGL_EXPORT void GLAPIENTRY glDeleteProgram(GLuint program) { \
    sgl_impl_glDeleteProgram(program); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteQueries \
    SGL_EXPORT void GLAPIENTRY glDeleteQueries(GLsizei n, const GLuint *ids) { \
    sgl_impl_glDeleteQueries(n, ids); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteQueriesARB \
    SGL_EXPORT void GLAPIENTRY glDeleteQueriesARB(GLsizei n, const GLuint *ids) { \
    sgl_impl_glDeleteQueriesARB(n, ids); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteRenderbuffers \
    SGL_EXPORT void GLAPIENTRY glDeleteRenderbuffers(GLsizei n, const GLuint *renderbuffers) { \
    sgl_impl_glDeleteRenderbuffers(n, renderbuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteRenderbuffersEXT \
    SGL_EXPORT void GLAPIENTRY glDeleteRenderbuffersEXT(GLsizei n, const GLuint *renderbuffers) { \
    sgl_impl_glDeleteRenderbuffersEXT(n, renderbuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteShader \
    SGL_EXPORT void GLAPIENTRY glDeleteShader(GLuint shader) { \
    sgl_impl_glDeleteShader(shader); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteTextures \
    SGL_EXPORT void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint *textures) { \
    sgl_impl_glDeleteTextures(n, textures); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDeleteTexturesEXT \
    SGL_EXPORT void GLAPIENTRY glDeleteTexturesEXT(GLsizei n, const GLuint *textures) { \
    sgl_impl_glDeleteTexturesEXT(n, textures); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDepthFunc \
    SGL_EXPORT void GLAPIENTRY glDepthFunc(GLenum func) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDepthFunc(sgl_c_, func); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDepthFunc(func); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDepthMask \
    SGL_EXPORT void GLAPIENTRY glDepthMask(GLboolean flag) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDepthMask(sgl_c_, flag); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDepthMask(flag); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDepthRange \
    SGL_EXPORT void GLAPIENTRY glDepthRange(GLdouble n, GLdouble f) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDepthRange(sgl_c_, n, f); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDepthRange(n, f); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDetachObjectARB \
    SGL_EXPORT void GLAPIENTRY glDetachObjectARB(GLhandleARB containerObj, GLhandleARB attachedObj) { \
    sgl_impl_glDetachObjectARB(containerObj, attachedObj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDetachShader \
    SGL_EXPORT void GLAPIENTRY glDetachShader(GLuint program, GLuint shader) { \
    sgl_impl_glDetachShader(program, shader); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDisable \
    SGL_EXPORT void GLAPIENTRY glDisable(GLenum cap) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDisable(sgl_c_, cap); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDisable(cap); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDisableClientState \
    SGL_EXPORT void GLAPIENTRY glDisableClientState(GLenum array) { \
    sgl_impl_glDisableClientState(array); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDisableVertexAttribArray \
    SGL_EXPORT void GLAPIENTRY glDisableVertexAttribArray(GLuint index) { \
    sgl_impl_glDisableVertexAttribArray(index); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDisableVertexAttribArrayARB \
    SGL_EXPORT void GLAPIENTRY glDisableVertexAttribArrayARB(GLuint index) { \
    sgl_impl_glDisableVertexAttribArrayARB(index); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawArrays \
    SGL_EXPORT void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawArrays(sgl_c_, mode, first, count); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawArrays(mode, first, count); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawBuffer \
    SGL_EXPORT void GLAPIENTRY glDrawBuffer(GLenum buf) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawBuffer(sgl_c_, buf); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawBuffer(buf); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawBuffers \
    SGL_EXPORT void GLAPIENTRY glDrawBuffers(GLsizei n, const GLenum *bufs) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawBuffers(sgl_c_, n, bufs); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawBuffers(n, bufs); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawBuffersARB \
    SGL_EXPORT void GLAPIENTRY glDrawBuffersARB(GLsizei n, const GLenum *bufs) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawBuffers(sgl_c_, n, bufs); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawBuffersARB(n, bufs); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawBuffersATI \
    SGL_EXPORT void GLAPIENTRY glDrawBuffersATI(GLsizei n, const GLenum *bufs) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawBuffers(sgl_c_, n, bufs); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawBuffersATI(n, bufs); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawElements \
    SGL_EXPORT void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawElements(sgl_c_, mode, count, type, indices); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawElements(mode, count, type, indices); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawPixels \
    SGL_EXPORT void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawPixels(sgl_c_, width, height, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawPixels(width, height, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawRangeElements \
    SGL_EXPORT void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void *indices) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawRangeElements(sgl_c_, mode, start, end, count, type, indices); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawRangeElements(mode, start, end, count, type, indices); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glDrawRangeElementsEXT \
    SGL_EXPORT void GLAPIENTRY glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void *indices) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glDrawRangeElements(sgl_c_, mode, start, end, count, type, indices); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glDrawRangeElementsEXT(mode, start, end, count, type, indices); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEdgeFlag \
    SGL_EXPORT void GLAPIENTRY glEdgeFlag(GLboolean flag) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEdgeFlag(sgl_c_, flag); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEdgeFlag(flag); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEdgeFlagPointer \
    SGL_EXPORT void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const void *pointer) { \
    sgl_impl_glEdgeFlagPointer(stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEdgeFlagv \
    SGL_EXPORT void GLAPIENTRY glEdgeFlagv(const GLboolean *flag) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEdgeFlagv(sgl_c_, flag); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEdgeFlagv(flag); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEnable \
    SGL_EXPORT void GLAPIENTRY glEnable(GLenum cap) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEnable(sgl_c_, cap); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEnable(cap); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEnableClientState \
    SGL_EXPORT void GLAPIENTRY glEnableClientState(GLenum array) { \
    sgl_impl_glEnableClientState(array); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEnableVertexAttribArray \
    SGL_EXPORT void GLAPIENTRY glEnableVertexAttribArray(GLuint index) { \
    sgl_impl_glEnableVertexAttribArray(index); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEnableVertexAttribArrayARB \
    SGL_EXPORT void GLAPIENTRY glEnableVertexAttribArrayARB(GLuint index) { \
    sgl_impl_glEnableVertexAttribArrayARB(index); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEnd \
    SGL_EXPORT void GLAPIENTRY glEnd(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEnd(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEnd(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEndList \
    SGL_EXPORT void GLAPIENTRY glEndList(void) { \
    sgl_impl_glEndList(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEndQuery \
    SGL_EXPORT void GLAPIENTRY glEndQuery(GLenum target) { \
    sgl_impl_glEndQuery(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEndQueryARB \
    SGL_EXPORT void GLAPIENTRY glEndQueryARB(GLenum target) { \
    sgl_impl_glEndQueryARB(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord1d \
    SGL_EXPORT void GLAPIENTRY glEvalCoord1d(GLdouble u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord1d(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord1d(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord1dv \
    SGL_EXPORT void GLAPIENTRY glEvalCoord1dv(const GLdouble *u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord1dv(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord1dv(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord1f \
    SGL_EXPORT void GLAPIENTRY glEvalCoord1f(GLfloat u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord1f(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord1f(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord1fv \
    SGL_EXPORT void GLAPIENTRY glEvalCoord1fv(const GLfloat *u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord1fv(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord1fv(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord2d \
    SGL_EXPORT void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord2d(sgl_c_, u, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord2d(u, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord2dv \
    SGL_EXPORT void GLAPIENTRY glEvalCoord2dv(const GLdouble *u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord2dv(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord2dv(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord2f \
    SGL_EXPORT void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord2f(sgl_c_, u, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord2f(u, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalCoord2fv \
    SGL_EXPORT void GLAPIENTRY glEvalCoord2fv(const GLfloat *u) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalCoord2fv(sgl_c_, u); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalCoord2fv(u); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalMesh1 \
    SGL_EXPORT void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalMesh1(sgl_c_, mode, i1, i2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalMesh1(mode, i1, i2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalMesh2 \
    SGL_EXPORT void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalMesh2(sgl_c_, mode, i1, i2, j1, j2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalMesh2(mode, i1, i2, j1, j2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalPoint1 \
    SGL_EXPORT void GLAPIENTRY glEvalPoint1(GLint i) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalPoint1(sgl_c_, i); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalPoint1(i); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glEvalPoint2 \
    SGL_EXPORT void GLAPIENTRY glEvalPoint2(GLint i, GLint j) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glEvalPoint2(sgl_c_, i, j); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glEvalPoint2(i, j); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFeedbackBuffer \
    SGL_EXPORT void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer) { \
    sgl_impl_glFeedbackBuffer(size, type, buffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFinish \
    SGL_EXPORT void GLAPIENTRY glFinish(void) { \
    sgl_impl_glFinish(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFlush \
    SGL_EXPORT void GLAPIENTRY glFlush(void) { \
    sgl_impl_glFlush(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordPointer \
    SGL_EXPORT void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glFogCoordPointer(type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordPointerEXT \
    SGL_EXPORT void GLAPIENTRY glFogCoordPointerEXT(GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glFogCoordPointerEXT(type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordd \
    SGL_EXPORT void GLAPIENTRY glFogCoordd(GLdouble coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordd(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoordd(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoorddEXT \
    SGL_EXPORT void GLAPIENTRY glFogCoorddEXT(GLdouble coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordd(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoorddEXT(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoorddv \
    SGL_EXPORT void GLAPIENTRY glFogCoorddv(const GLdouble *coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoorddv(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoorddv(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoorddvEXT \
    SGL_EXPORT void GLAPIENTRY glFogCoorddvEXT(const GLdouble *coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoorddv(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoorddvEXT(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordf \
    SGL_EXPORT void GLAPIENTRY glFogCoordf(GLfloat coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordf(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoordf(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordfEXT \
    SGL_EXPORT void GLAPIENTRY glFogCoordfEXT(GLfloat coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordf(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoordfEXT(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordfv \
    SGL_EXPORT void GLAPIENTRY glFogCoordfv(const GLfloat *coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordfv(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoordfv(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogCoordfvEXT \
    SGL_EXPORT void GLAPIENTRY glFogCoordfvEXT(const GLfloat *coord) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogCoordfv(sgl_c_, coord); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogCoordfvEXT(coord); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogf \
    SGL_EXPORT void GLAPIENTRY glFogf(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogf(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogfv \
    SGL_EXPORT void GLAPIENTRY glFogfv(GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogfv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogfv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogi \
    SGL_EXPORT void GLAPIENTRY glFogi(GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogi(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogi(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFogiv \
    SGL_EXPORT void GLAPIENTRY glFogiv(GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFogiv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFogiv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferRenderbuffer \
    SGL_EXPORT void GLAPIENTRY glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer) { \
    sgl_impl_glFramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferRenderbufferEXT \
    SGL_EXPORT void GLAPIENTRY glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer) { \
    sgl_impl_glFramebufferRenderbufferEXT(target, attachment, renderbuffertarget, renderbuffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture1D \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) { \
    sgl_impl_glFramebufferTexture1D(target, attachment, textarget, texture, level); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture1DEXT \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) { \
    sgl_impl_glFramebufferTexture1DEXT(target, attachment, textarget, texture, level); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture2D \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) { \
    sgl_impl_glFramebufferTexture2D(target, attachment, textarget, texture, level); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture2DEXT \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) { \
    sgl_impl_glFramebufferTexture2DEXT(target, attachment, textarget, texture, level); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture3D \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset) { \
    sgl_impl_glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTexture3DEXT \
    SGL_EXPORT void GLAPIENTRY glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset) { \
    sgl_impl_glFramebufferTexture3DEXT(target, attachment, textarget, texture, level, zoffset); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFramebufferTextureLayer \
    SGL_EXPORT void GLAPIENTRY glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer) { \
    sgl_impl_glFramebufferTextureLayer(target, attachment, texture, level, layer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFrontFace \
    SGL_EXPORT void GLAPIENTRY glFrontFace(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFrontFace(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFrontFace(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glFrustum \
    SGL_EXPORT void GLAPIENTRY glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glFrustum(sgl_c_, left, right, bottom, top, zNear, zFar); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glFrustum(left, right, bottom, top, zNear, zFar); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenBuffers \
    SGL_EXPORT void GLAPIENTRY glGenBuffers(GLsizei n, GLuint *buffers) { \
    sgl_impl_glGenBuffers(n, buffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenBuffersARB \
    SGL_EXPORT void GLAPIENTRY glGenBuffersARB(GLsizei n, GLuint *buffers) { \
    sgl_impl_glGenBuffersARB(n, buffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenFramebuffers \
    SGL_EXPORT void GLAPIENTRY glGenFramebuffers(GLsizei n, GLuint *framebuffers) { \
    sgl_impl_glGenFramebuffers(n, framebuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenFramebuffersEXT \
    SGL_EXPORT void GLAPIENTRY glGenFramebuffersEXT(GLsizei n, GLuint *framebuffers) { \
    sgl_impl_glGenFramebuffersEXT(n, framebuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenLists \
    SGL_EXPORT GLuint GLAPIENTRY glGenLists(GLsizei range) { \
    return sgl_impl_glGenLists(range); } \
    SGL_HIDDEN GLuint GLAPIENTRY
#define SGL_WRAP_glGenQueries \
    SGL_EXPORT void GLAPIENTRY glGenQueries(GLsizei n, GLuint *ids) { \
    sgl_impl_glGenQueries(n, ids); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenQueriesARB \
    SGL_EXPORT void GLAPIENTRY glGenQueriesARB(GLsizei n, GLuint *ids) { \
    sgl_impl_glGenQueriesARB(n, ids); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenRenderbuffers \
    SGL_EXPORT void GLAPIENTRY glGenRenderbuffers(GLsizei n, GLuint *renderbuffers) { \
    sgl_impl_glGenRenderbuffers(n, renderbuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenRenderbuffersEXT \
    SGL_EXPORT void GLAPIENTRY glGenRenderbuffersEXT(GLsizei n, GLuint *renderbuffers) { \
    sgl_impl_glGenRenderbuffersEXT(n, renderbuffers); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenTextures \
    SGL_EXPORT void GLAPIENTRY glGenTextures(GLsizei n, GLuint *textures) { \
    sgl_impl_glGenTextures(n, textures); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenTexturesEXT \
    SGL_EXPORT void GLAPIENTRY glGenTexturesEXT(GLsizei n, GLuint *textures) { \
    sgl_impl_glGenTexturesEXT(n, textures); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenerateMipmap \
    SGL_EXPORT void GLAPIENTRY glGenerateMipmap(GLenum target) { \
    sgl_impl_glGenerateMipmap(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGenerateMipmapEXT \
    SGL_EXPORT void GLAPIENTRY glGenerateMipmapEXT(GLenum target) { \
    sgl_impl_glGenerateMipmapEXT(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetActiveAttrib \
    SGL_EXPORT void GLAPIENTRY glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length, GLint *size, GLenum *type, GLchar *name) { \
    sgl_impl_glGetActiveAttrib(program, index, bufSize, length, size, type, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetActiveAttribARB \
    SGL_EXPORT void GLAPIENTRY glGetActiveAttribARB(GLhandleARB programObj, GLuint index, GLsizei maxLength, GLsizei *length, GLint *size, GLenum *type, GLcharARB *name) { \
    sgl_impl_glGetActiveAttribARB(programObj, index, maxLength, length, size, type, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetActiveUniform \
    SGL_EXPORT void GLAPIENTRY glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length, GLint *size, GLenum *type, GLchar *name) { \
    sgl_impl_glGetActiveUniform(program, index, bufSize, length, size, type, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetActiveUniformARB \
    SGL_EXPORT void GLAPIENTRY glGetActiveUniformARB(GLhandleARB programObj, GLuint index, GLsizei maxLength, GLsizei *length, GLint *size, GLenum *type, GLcharARB *name) { \
    sgl_impl_glGetActiveUniformARB(programObj, index, maxLength, length, size, type, name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetAttachedObjectsARB \
    SGL_EXPORT void GLAPIENTRY glGetAttachedObjectsARB(GLhandleARB containerObj, GLsizei maxCount, GLsizei *count, GLhandleARB *obj) { \
    sgl_impl_glGetAttachedObjectsARB(containerObj, maxCount, count, obj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetAttachedShaders \
    SGL_EXPORT void GLAPIENTRY glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei *count, GLuint *shaders) { \
    sgl_impl_glGetAttachedShaders(program, maxCount, count, shaders); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetAttribLocation \
    SGL_EXPORT GLint GLAPIENTRY glGetAttribLocation(GLuint program, const GLchar *name) { \
    return sgl_impl_glGetAttribLocation(program, name); } \
    SGL_HIDDEN GLint GLAPIENTRY
#define SGL_WRAP_glGetAttribLocationARB \
    SGL_EXPORT GLint GLAPIENTRY glGetAttribLocationARB(GLhandleARB programObj, const GLcharARB *name) { \
    return sgl_impl_glGetAttribLocationARB(programObj, name); } \
    SGL_HIDDEN GLint GLAPIENTRY
#define SGL_WRAP_glGetBooleanv \
    SGL_EXPORT void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean *data) { \
    sgl_impl_glGetBooleanv(pname, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetBufferParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferParameterivARB \
    SGL_EXPORT void GLAPIENTRY glGetBufferParameterivARB(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetBufferParameterivARB(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferPointerv \
    SGL_EXPORT void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, void **params) { \
    sgl_impl_glGetBufferPointerv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferPointervARB \
    SGL_EXPORT void GLAPIENTRY glGetBufferPointervARB(GLenum target, GLenum pname, void **params) { \
    sgl_impl_glGetBufferPointervARB(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferSubData \
    SGL_EXPORT void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void *data) { \
    sgl_impl_glGetBufferSubData(target, offset, size, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetBufferSubDataARB \
    SGL_EXPORT void GLAPIENTRY glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, void *data) { \
    sgl_impl_glGetBufferSubDataARB(target, offset, size, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetClipPlane \
    SGL_EXPORT void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble *equation) { \
    sgl_impl_glGetClipPlane(plane, equation); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetColorTable \
    SGL_EXPORT void GLAPIENTRY glGetColorTable(GLenum target, GLenum format, GLenum type, void *table) { \
    sgl_impl_glGetColorTable(target, format, type, table); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetColorTableParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetColorTableParameterfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetColorTableParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetColorTableParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetColorTableParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetColorTableParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetCompressedTexImage \
    SGL_EXPORT void GLAPIENTRY glGetCompressedTexImage(GLenum target, GLint level, void *img) { \
    sgl_impl_glGetCompressedTexImage(target, level, img); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetCompressedTexImageARB \
    SGL_EXPORT void GLAPIENTRY glGetCompressedTexImageARB(GLenum target, GLint level, void *img) { \
    sgl_impl_glGetCompressedTexImageARB(target, level, img); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetConvolutionFilter \
    SGL_EXPORT void GLAPIENTRY glGetConvolutionFilter(GLenum target, GLenum format, GLenum type, void *image) { \
    sgl_impl_glGetConvolutionFilter(target, format, type, image); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetConvolutionParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetConvolutionParameterfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetConvolutionParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetConvolutionParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetConvolutionParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetConvolutionParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetDoublev \
    SGL_EXPORT void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble *data) { \
    sgl_impl_glGetDoublev(pname, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetError \
    SGL_EXPORT GLenum GLAPIENTRY glGetError(void) { \
    return sgl_impl_glGetError(); } \
    SGL_HIDDEN GLenum GLAPIENTRY
#define SGL_WRAP_glGetFloatv \
    SGL_EXPORT void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat *data) { \
    sgl_impl_glGetFloatv(pname, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetFramebufferAttachmentParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint *params) { \
    sgl_impl_glGetFramebufferAttachmentParameteriv(target, attachment, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetFramebufferAttachmentParameterivEXT \
    SGL_EXPORT void GLAPIENTRY glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname, GLint *params) { \
    sgl_impl_glGetFramebufferAttachmentParameterivEXT(target, attachment, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetHandleARB \
    SGL_EXPORT GLhandleARB GLAPIENTRY glGetHandleARB(GLenum pname) { \
    return sgl_impl_glGetHandleARB(pname); } \
    SGL_HIDDEN GLhandleARB GLAPIENTRY
#define SGL_WRAP_glGetHistogram \
    SGL_EXPORT void GLAPIENTRY glGetHistogram(GLenum target, GLboolean reset, GLenum format, GLenum type, void *values) { \
    sgl_impl_glGetHistogram(target, reset, format, type, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetHistogramParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetHistogramParameterfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetHistogramParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetHistogramParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetHistogramParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetHistogramParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetInfoLogARB \
    SGL_EXPORT void GLAPIENTRY glGetInfoLogARB(GLhandleARB obj, GLsizei maxLength, GLsizei *length, GLcharARB *infoLog) { \
    sgl_impl_glGetInfoLogARB(obj, maxLength, length, infoLog); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetIntegerv \
    SGL_EXPORT void GLAPIENTRY glGetIntegerv(GLenum pname, GLint *data) { \
    sgl_impl_glGetIntegerv(pname, data); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetLightfv \
    SGL_EXPORT void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetLightfv(light, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetLightiv \
    SGL_EXPORT void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint *params) { \
    sgl_impl_glGetLightiv(light, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMapdv \
    SGL_EXPORT void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble *v) { \
    sgl_impl_glGetMapdv(target, query, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMapfv \
    SGL_EXPORT void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat *v) { \
    sgl_impl_glGetMapfv(target, query, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMapiv \
    SGL_EXPORT void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint *v) { \
    sgl_impl_glGetMapiv(target, query, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMaterialfv \
    SGL_EXPORT void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetMaterialfv(face, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMaterialiv \
    SGL_EXPORT void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint *params) { \
    sgl_impl_glGetMaterialiv(face, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMinmax \
    SGL_EXPORT void GLAPIENTRY glGetMinmax(GLenum target, GLboolean reset, GLenum format, GLenum type, void *values) { \
    sgl_impl_glGetMinmax(target, reset, format, type, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMinmaxParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetMinmaxParameterfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetMinmaxParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetMinmaxParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetMinmaxParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetMinmaxParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetObjectParameterfvARB \
    SGL_EXPORT void GLAPIENTRY glGetObjectParameterfvARB(GLhandleARB obj, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetObjectParameterfvARB(obj, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetObjectParameterivARB \
    SGL_EXPORT void GLAPIENTRY glGetObjectParameterivARB(GLhandleARB obj, GLenum pname, GLint *params) { \
    sgl_impl_glGetObjectParameterivARB(obj, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetPixelMapfv \
    SGL_EXPORT void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat *values) { \
    sgl_impl_glGetPixelMapfv(map, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetPixelMapuiv \
    SGL_EXPORT void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint *values) { \
    sgl_impl_glGetPixelMapuiv(map, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetPixelMapusv \
    SGL_EXPORT void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort *values) { \
    sgl_impl_glGetPixelMapusv(map, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetPointerv \
    SGL_EXPORT void GLAPIENTRY glGetPointerv(GLenum pname, void **params) { \
    sgl_impl_glGetPointerv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetPolygonStipple \
    SGL_EXPORT void GLAPIENTRY glGetPolygonStipple(GLubyte *mask) { \
    sgl_impl_glGetPolygonStipple(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetProgramInfoLog \
    SGL_EXPORT void GLAPIENTRY glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei *length, GLchar *infoLog) { \
    sgl_impl_glGetProgramInfoLog(program, bufSize, length, infoLog); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetProgramiv \
    SGL_EXPORT void GLAPIENTRY glGetProgramiv(GLuint program, GLenum pname, GLint *params) { \
    sgl_impl_glGetProgramiv(program, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryObjectiv \
    SGL_EXPORT void GLAPIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint *params) { \
    sgl_impl_glGetQueryObjectiv(id, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryObjectivARB \
    SGL_EXPORT void GLAPIENTRY glGetQueryObjectivARB(GLuint id, GLenum pname, GLint *params) { \
    sgl_impl_glGetQueryObjectivARB(id, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryObjectuiv \
    SGL_EXPORT void GLAPIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint *params) { \
    sgl_impl_glGetQueryObjectuiv(id, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryObjectuivARB \
    SGL_EXPORT void GLAPIENTRY glGetQueryObjectuivARB(GLuint id, GLenum pname, GLuint *params) { \
    sgl_impl_glGetQueryObjectuivARB(id, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryiv \
    SGL_EXPORT void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetQueryiv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetQueryivARB \
    SGL_EXPORT void GLAPIENTRY glGetQueryivARB(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetQueryivARB(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetRenderbufferParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetRenderbufferParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetRenderbufferParameterivEXT \
    SGL_EXPORT void GLAPIENTRY glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetRenderbufferParameterivEXT(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetSeparableFilter \
    SGL_EXPORT void GLAPIENTRY glGetSeparableFilter(GLenum target, GLenum format, GLenum type, void *row, void *column, void *span) { \
    sgl_impl_glGetSeparableFilter(target, format, type, row, column, span); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetShaderInfoLog \
    SGL_EXPORT void GLAPIENTRY glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *infoLog) { \
    sgl_impl_glGetShaderInfoLog(shader, bufSize, length, infoLog); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetShaderSource \
    SGL_EXPORT void GLAPIENTRY glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *source) { \
    sgl_impl_glGetShaderSource(shader, bufSize, length, source); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetShaderSourceARB \
    SGL_EXPORT void GLAPIENTRY glGetShaderSourceARB(GLhandleARB obj, GLsizei maxLength, GLsizei *length, GLcharARB *source) { \
    sgl_impl_glGetShaderSourceARB(obj, maxLength, length, source); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetShaderiv \
    SGL_EXPORT void GLAPIENTRY glGetShaderiv(GLuint shader, GLenum pname, GLint *params) { \
    sgl_impl_glGetShaderiv(shader, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetString \
    SGL_EXPORT const GLubyte * GLAPIENTRY glGetString(GLenum name) { \
    return sgl_impl_glGetString(name); } \
    SGL_HIDDEN const GLubyte * GLAPIENTRY
#define SGL_WRAP_glGetTexEnvfv \
    SGL_EXPORT void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetTexEnvfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexEnviv \
    SGL_EXPORT void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetTexEnviv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexGendv \
    SGL_EXPORT void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params) { \
    sgl_impl_glGetTexGendv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexGenfv \
    SGL_EXPORT void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetTexGenfv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexGeniv \
    SGL_EXPORT void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint *params) { \
    sgl_impl_glGetTexGeniv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexImage \
    SGL_EXPORT void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void *pixels) { \
    sgl_impl_glGetTexImage(target, level, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexLevelParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetTexLevelParameterfv(target, level, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexLevelParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params) { \
    sgl_impl_glGetTexLevelParameteriv(target, level, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexParameterfv \
    SGL_EXPORT void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetTexParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetTexParameteriv \
    SGL_EXPORT void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint *params) { \
    sgl_impl_glGetTexParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetUniformLocation \
    SGL_EXPORT GLint GLAPIENTRY glGetUniformLocation(GLuint program, const GLchar *name) { \
    return sgl_impl_glGetUniformLocation(program, name); } \
    SGL_HIDDEN GLint GLAPIENTRY
#define SGL_WRAP_glGetUniformLocationARB \
    SGL_EXPORT GLint GLAPIENTRY glGetUniformLocationARB(GLhandleARB programObj, const GLcharARB *name) { \
    return sgl_impl_glGetUniformLocationARB(programObj, name); } \
    SGL_HIDDEN GLint GLAPIENTRY
#define SGL_WRAP_glGetUniformfv \
    SGL_EXPORT void GLAPIENTRY glGetUniformfv(GLuint program, GLint location, GLfloat *params) { \
    sgl_impl_glGetUniformfv(program, location, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetUniformfvARB \
    SGL_EXPORT void GLAPIENTRY glGetUniformfvARB(GLhandleARB programObj, GLint location, GLfloat *params) { \
    sgl_impl_glGetUniformfvARB(programObj, location, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetUniformiv \
    SGL_EXPORT void GLAPIENTRY glGetUniformiv(GLuint program, GLint location, GLint *params) { \
    sgl_impl_glGetUniformiv(program, location, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetUniformivARB \
    SGL_EXPORT void GLAPIENTRY glGetUniformivARB(GLhandleARB programObj, GLint location, GLint *params) { \
    sgl_impl_glGetUniformivARB(programObj, location, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribPointerv \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribPointerv(GLuint index, GLenum pname, void **pointer) { \
    sgl_impl_glGetVertexAttribPointerv(index, pname, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribPointervARB \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribPointervARB(GLuint index, GLenum pname, void **pointer) { \
    sgl_impl_glGetVertexAttribPointervARB(index, pname, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribdv \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble *params) { \
    sgl_impl_glGetVertexAttribdv(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribdvARB \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribdvARB(GLuint index, GLenum pname, GLdouble *params) { \
    sgl_impl_glGetVertexAttribdvARB(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribfv \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetVertexAttribfv(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribfvARB \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribfvARB(GLuint index, GLenum pname, GLfloat *params) { \
    sgl_impl_glGetVertexAttribfvARB(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribiv \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribiv(GLuint index, GLenum pname, GLint *params) { \
    sgl_impl_glGetVertexAttribiv(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glGetVertexAttribivARB \
    SGL_EXPORT void GLAPIENTRY glGetVertexAttribivARB(GLuint index, GLenum pname, GLint *params) { \
    sgl_impl_glGetVertexAttribivARB(index, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glHint \
    SGL_EXPORT void GLAPIENTRY glHint(GLenum target, GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glHint(sgl_c_, target, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glHint(target, mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glHistogram \
    SGL_EXPORT void GLAPIENTRY glHistogram(GLenum target, GLsizei width, GLenum internalformat, GLboolean sink) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_HISTOGRAM)) { \
    sgl_rec_glHistogram(sgl_c_, target, width, internalformat, sink); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glHistogram(target, width, internalformat, sink); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexMask \
    SGL_EXPORT void GLAPIENTRY glIndexMask(GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexMask(sgl_c_, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexMask(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexPointer \
    SGL_EXPORT void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glIndexPointer(type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexd \
    SGL_EXPORT void GLAPIENTRY glIndexd(GLdouble c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexd(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexd(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexdv \
    SGL_EXPORT void GLAPIENTRY glIndexdv(const GLdouble *c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexdv(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexdv(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexf \
    SGL_EXPORT void GLAPIENTRY glIndexf(GLfloat c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexf(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexf(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexfv \
    SGL_EXPORT void GLAPIENTRY glIndexfv(const GLfloat *c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexfv(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexfv(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexi \
    SGL_EXPORT void GLAPIENTRY glIndexi(GLint c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexi(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexi(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexiv \
    SGL_EXPORT void GLAPIENTRY glIndexiv(const GLint *c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexiv(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexiv(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexs \
    SGL_EXPORT void GLAPIENTRY glIndexs(GLshort c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexs(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexs(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexsv \
    SGL_EXPORT void GLAPIENTRY glIndexsv(const GLshort *c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexsv(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexsv(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexub \
    SGL_EXPORT void GLAPIENTRY glIndexub(GLubyte c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexub(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexub(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIndexubv \
    SGL_EXPORT void GLAPIENTRY glIndexubv(const GLubyte *c) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glIndexubv(sgl_c_, c); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glIndexubv(c); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glInitNames \
    SGL_EXPORT void GLAPIENTRY glInitNames(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glInitNames(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glInitNames(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glInterleavedArrays \
    SGL_EXPORT void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const void *pointer) { \
    sgl_impl_glInterleavedArrays(format, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glIsBuffer \
    SGL_EXPORT GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) { \
    return sgl_impl_glIsBuffer(buffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsBufferARB \
    SGL_EXPORT GLboolean GLAPIENTRY glIsBufferARB(GLuint buffer) { \
    return sgl_impl_glIsBufferARB(buffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsEnabled \
    SGL_EXPORT GLboolean GLAPIENTRY glIsEnabled(GLenum cap) { \
    return sgl_impl_glIsEnabled(cap); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsFramebuffer \
    SGL_EXPORT GLboolean GLAPIENTRY glIsFramebuffer(GLuint framebuffer) { \
    return sgl_impl_glIsFramebuffer(framebuffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsFramebufferEXT \
    SGL_EXPORT GLboolean GLAPIENTRY glIsFramebufferEXT(GLuint framebuffer) { \
    return sgl_impl_glIsFramebufferEXT(framebuffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsList \
    SGL_EXPORT GLboolean GLAPIENTRY glIsList(GLuint list) { \
    return sgl_impl_glIsList(list); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsProgram \
    SGL_EXPORT GLboolean GLAPIENTRY glIsProgram(GLuint program) { \
    return sgl_impl_glIsProgram(program); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsQuery \
    SGL_EXPORT GLboolean GLAPIENTRY glIsQuery(GLuint id) { \
    return sgl_impl_glIsQuery(id); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsQueryARB \
    SGL_EXPORT GLboolean GLAPIENTRY glIsQueryARB(GLuint id) { \
    return sgl_impl_glIsQueryARB(id); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsRenderbuffer \
    SGL_EXPORT GLboolean GLAPIENTRY glIsRenderbuffer(GLuint renderbuffer) { \
    return sgl_impl_glIsRenderbuffer(renderbuffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsRenderbufferEXT \
    SGL_EXPORT GLboolean GLAPIENTRY glIsRenderbufferEXT(GLuint renderbuffer) { \
    return sgl_impl_glIsRenderbufferEXT(renderbuffer); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsShader \
    SGL_EXPORT GLboolean GLAPIENTRY glIsShader(GLuint shader) { \
    return sgl_impl_glIsShader(shader); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsTexture \
    SGL_EXPORT GLboolean GLAPIENTRY glIsTexture(GLuint texture) { \
    return sgl_impl_glIsTexture(texture); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glIsTextureEXT \
    SGL_EXPORT GLboolean GLAPIENTRY glIsTextureEXT(GLuint texture) { \
    return sgl_impl_glIsTextureEXT(texture); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glLightModelf \
    SGL_EXPORT void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightModelf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightModelf(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightModelfv \
    SGL_EXPORT void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightModelfv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightModelfv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightModeli \
    SGL_EXPORT void GLAPIENTRY glLightModeli(GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightModeli(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightModeli(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightModeliv \
    SGL_EXPORT void GLAPIENTRY glLightModeliv(GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightModeliv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightModeliv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightf \
    SGL_EXPORT void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightf(sgl_c_, light, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightf(light, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightfv \
    SGL_EXPORT void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightfv(sgl_c_, light, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightfv(light, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLighti \
    SGL_EXPORT void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLighti(sgl_c_, light, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLighti(light, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLightiv \
    SGL_EXPORT void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLightiv(sgl_c_, light, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLightiv(light, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLineStipple \
    SGL_EXPORT void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLineStipple(sgl_c_, factor, pattern); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLineStipple(factor, pattern); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLineWidth \
    SGL_EXPORT void GLAPIENTRY glLineWidth(GLfloat width) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLineWidth(sgl_c_, width); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLineWidth(width); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLinkProgram \
    SGL_EXPORT void GLAPIENTRY glLinkProgram(GLuint program) { \
    sgl_impl_glLinkProgram(program); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLinkProgramARB \
    SGL_EXPORT void GLAPIENTRY glLinkProgramARB(GLhandleARB programObj) { \
    sgl_impl_glLinkProgramARB(programObj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glListBase \
    SGL_EXPORT void GLAPIENTRY glListBase(GLuint base) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glListBase(sgl_c_, base); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glListBase(base); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadIdentity \
    SGL_EXPORT void GLAPIENTRY glLoadIdentity(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadIdentity(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadIdentity(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadMatrixd \
    SGL_EXPORT void GLAPIENTRY glLoadMatrixd(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadMatrixd(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadMatrixf \
    SGL_EXPORT void GLAPIENTRY glLoadMatrixf(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadMatrixf(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadName \
    SGL_EXPORT void GLAPIENTRY glLoadName(GLuint name) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadName(sgl_c_, name); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadName(name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadTransposeMatrixd \
    SGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadTransposeMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadTransposeMatrixd(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadTransposeMatrixdARB \
    SGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixdARB(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadTransposeMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadTransposeMatrixdARB(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadTransposeMatrixf \
    SGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadTransposeMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadTransposeMatrixf(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLoadTransposeMatrixfARB \
    SGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixfARB(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLoadTransposeMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLoadTransposeMatrixfARB(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glLogicOp \
    SGL_EXPORT void GLAPIENTRY glLogicOp(GLenum opcode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glLogicOp(sgl_c_, opcode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glLogicOp(opcode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMap1d \
    SGL_EXPORT void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMap1d(sgl_c_, target, u1, u2, stride, order, points); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMap1d(target, u1, u2, stride, order, points); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMap1f \
    SGL_EXPORT void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMap1f(sgl_c_, target, u1, u2, stride, order, points); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMap1f(target, u1, u2, stride, order, points); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMap2d \
    SGL_EXPORT void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMap2d(sgl_c_, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMap2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMap2f \
    SGL_EXPORT void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMap2f(sgl_c_, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMapBuffer \
    SGL_EXPORT void * GLAPIENTRY glMapBuffer(GLenum target, GLenum access) { \
    return sgl_impl_glMapBuffer(target, access); } \
    SGL_HIDDEN void * GLAPIENTRY
#define SGL_WRAP_glMapBufferARB \
    SGL_EXPORT void * GLAPIENTRY glMapBufferARB(GLenum target, GLenum access) { \
    return sgl_impl_glMapBufferARB(target, access); } \
    SGL_HIDDEN void * GLAPIENTRY
#define SGL_WRAP_glMapGrid1d \
    SGL_EXPORT void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMapGrid1d(sgl_c_, un, u1, u2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMapGrid1d(un, u1, u2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMapGrid1f \
    SGL_EXPORT void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMapGrid1f(sgl_c_, un, u1, u2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMapGrid1f(un, u1, u2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMapGrid2d \
    SGL_EXPORT void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMapGrid2d(sgl_c_, un, u1, u2, vn, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMapGrid2d(un, u1, u2, vn, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMapGrid2f \
    SGL_EXPORT void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMapGrid2f(sgl_c_, un, u1, u2, vn, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMapGrid2f(un, u1, u2, vn, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMaterialf \
    SGL_EXPORT void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMaterialf(sgl_c_, face, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMaterialf(face, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMaterialfv \
    SGL_EXPORT void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMaterialfv(sgl_c_, face, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMaterialfv(face, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMateriali \
    SGL_EXPORT void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMateriali(sgl_c_, face, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMateriali(face, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMaterialiv \
    SGL_EXPORT void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMaterialiv(sgl_c_, face, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMaterialiv(face, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMatrixMode \
    SGL_EXPORT void GLAPIENTRY glMatrixMode(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMatrixMode(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMatrixMode(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMinmax \
    SGL_EXPORT void GLAPIENTRY glMinmax(GLenum target, GLenum internalformat, GLboolean sink) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMinmax(sgl_c_, target, internalformat, sink); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMinmax(target, internalformat, sink); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultMatrixd \
    SGL_EXPORT void GLAPIENTRY glMultMatrixd(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultMatrixd(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultMatrixf \
    SGL_EXPORT void GLAPIENTRY glMultMatrixf(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultMatrixf(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultTransposeMatrixd \
    SGL_EXPORT void GLAPIENTRY glMultTransposeMatrixd(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultTransposeMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultTransposeMatrixd(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultTransposeMatrixdARB \
    SGL_EXPORT void GLAPIENTRY glMultTransposeMatrixdARB(const GLdouble *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultTransposeMatrixd(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultTransposeMatrixdARB(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultTransposeMatrixf \
    SGL_EXPORT void GLAPIENTRY glMultTransposeMatrixf(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultTransposeMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultTransposeMatrixf(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultTransposeMatrixfARB \
    SGL_EXPORT void GLAPIENTRY glMultTransposeMatrixfARB(const GLfloat *m) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultTransposeMatrixf(sgl_c_, m); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultTransposeMatrixfARB(m); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiDrawArrays \
    SGL_EXPORT void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei drawcount) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiDrawArrays(sgl_c_, mode, first, count, drawcount); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiDrawArrays(mode, first, count, drawcount); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiDrawArraysEXT \
    SGL_EXPORT void GLAPIENTRY glMultiDrawArraysEXT(GLenum mode, const GLint *first, const GLsizei *count, GLsizei primcount) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiDrawArrays(sgl_c_, mode, first, count, primcount); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiDrawArraysEXT(mode, first, count, primcount); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiDrawElements \
    SGL_EXPORT void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type, const void *const*indices, GLsizei drawcount) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiDrawElements(sgl_c_, mode, count, type, indices, drawcount); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiDrawElements(mode, count, type, indices, drawcount); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiDrawElementsEXT \
    SGL_EXPORT void GLAPIENTRY glMultiDrawElementsEXT(GLenum mode, const GLsizei *count, GLenum type, const void *const*indices, GLsizei primcount) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiDrawElements(sgl_c_, mode, count, type, indices, primcount); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiDrawElementsEXT(mode, count, type, indices, primcount); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1d \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1d(GLenum target, GLdouble s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1d(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1d(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1dARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1dARB(GLenum target, GLdouble s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1d(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1dARB(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1dv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1dv(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1dv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1dvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1dvARB(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1dvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1f \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1f(GLenum target, GLfloat s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1f(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1f(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1fARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1fARB(GLenum target, GLfloat s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1f(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1fARB(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1fv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1fv(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1fv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1fvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1fvARB(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1fvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1i \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1i(GLenum target, GLint s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1i(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1i(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1iARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1iARB(GLenum target, GLint s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1i(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1iARB(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1iv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1iv(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1iv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1ivARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1ivARB(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1ivARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1s \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1s(GLenum target, GLshort s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1s(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1s(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1sARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1sARB(GLenum target, GLshort s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1s(sgl_c_, target, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1sARB(target, s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1sv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1sv(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1sv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord1svARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord1svARB(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord1sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord1svARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2d \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2d(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2d(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2dARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2dARB(GLenum target, GLdouble s, GLdouble t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2d(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2dARB(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2dv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2dv(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2dv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2dvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2dvARB(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2dvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2f \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2f(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2f(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2fARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2fARB(GLenum target, GLfloat s, GLfloat t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2f(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2fARB(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2fv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2fv(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2fv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2fvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2fvARB(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2fvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2i \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2i(GLenum target, GLint s, GLint t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2i(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2i(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2iARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2iARB(GLenum target, GLint s, GLint t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2i(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2iARB(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2iv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2iv(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2iv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2ivARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2ivARB(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2ivARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2s \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2s(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2s(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2sARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2sARB(GLenum target, GLshort s, GLshort t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2s(sgl_c_, target, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2sARB(target, s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2sv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2sv(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2sv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord2svARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord2svARB(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord2sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord2svARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3d \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3d(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3d(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3dARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3d(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3dARB(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3dv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3dv(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3dv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3dvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3dvARB(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3dvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3f \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3f(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3f(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3fARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3f(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3fARB(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3fv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3fv(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3fv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3fvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3fvARB(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3fvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3i \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3i(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3i(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3iARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3iARB(GLenum target, GLint s, GLint t, GLint r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3i(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3iARB(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3iv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3iv(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3iv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3ivARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3ivARB(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3ivARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3s \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3s(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3s(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3sARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3sARB(GLenum target, GLshort s, GLshort t, GLshort r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3s(sgl_c_, target, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3sARB(target, s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3sv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3sv(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3sv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord3svARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord3svARB(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord3sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord3svARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4d \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4d(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4d(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4dARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4d(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4dARB(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4dv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4dv(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4dv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4dvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4dvARB(GLenum target, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4dv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4dvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4f \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4f(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4f(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4fARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4f(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4fARB(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4fv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4fv(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4fv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4fvARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4fvARB(GLenum target, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4fv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4fvARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4i \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4i(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4i(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4iARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4iARB(GLenum target, GLint s, GLint t, GLint r, GLint q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4i(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4iARB(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4iv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4iv(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4iv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4ivARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4ivARB(GLenum target, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4iv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4ivARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4s \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4s(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4s(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4sARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4sARB(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4s(sgl_c_, target, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4sARB(target, s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4sv \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4sv(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4sv(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glMultiTexCoord4svARB \
    SGL_EXPORT void GLAPIENTRY glMultiTexCoord4svARB(GLenum target, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glMultiTexCoord4sv(sgl_c_, target, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glMultiTexCoord4svARB(target, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNewList \
    SGL_EXPORT void GLAPIENTRY glNewList(GLuint list, GLenum mode) { \
    sgl_impl_glNewList(list, mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3b \
    SGL_EXPORT void GLAPIENTRY glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3b(sgl_c_, nx, ny, nz); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3b(nx, ny, nz); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3bv \
    SGL_EXPORT void GLAPIENTRY glNormal3bv(const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3bv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3bv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3d \
    SGL_EXPORT void GLAPIENTRY glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3d(sgl_c_, nx, ny, nz); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3d(nx, ny, nz); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3dv \
    SGL_EXPORT void GLAPIENTRY glNormal3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3f \
    SGL_EXPORT void GLAPIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3f(sgl_c_, nx, ny, nz); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3f(nx, ny, nz); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3fv \
    SGL_EXPORT void GLAPIENTRY glNormal3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3i \
    SGL_EXPORT void GLAPIENTRY glNormal3i(GLint nx, GLint ny, GLint nz) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3i(sgl_c_, nx, ny, nz); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3i(nx, ny, nz); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3iv \
    SGL_EXPORT void GLAPIENTRY glNormal3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3s \
    SGL_EXPORT void GLAPIENTRY glNormal3s(GLshort nx, GLshort ny, GLshort nz) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3s(sgl_c_, nx, ny, nz); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3s(nx, ny, nz); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormal3sv \
    SGL_EXPORT void GLAPIENTRY glNormal3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glNormal3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glNormal3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glNormalPointer \
    SGL_EXPORT void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glNormalPointer(type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glOrtho \
    SGL_EXPORT void GLAPIENTRY glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glOrtho(sgl_c_, left, right, bottom, top, zNear, zFar); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glOrtho(left, right, bottom, top, zNear, zFar); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPassThrough \
    SGL_EXPORT void GLAPIENTRY glPassThrough(GLfloat token) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPassThrough(sgl_c_, token); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPassThrough(token); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelMapfv \
    SGL_EXPORT void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelMapfv(sgl_c_, map, mapsize, values); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelMapfv(map, mapsize, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelMapuiv \
    SGL_EXPORT void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint *values) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelMapuiv(sgl_c_, map, mapsize, values); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelMapuiv(map, mapsize, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelMapusv \
    SGL_EXPORT void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort *values) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelMapusv(sgl_c_, map, mapsize, values); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelMapusv(map, mapsize, values); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelStoref \
    SGL_EXPORT void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { \
    sgl_impl_glPixelStoref(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelStorei \
    SGL_EXPORT void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { \
    sgl_impl_glPixelStorei(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelTransferf \
    SGL_EXPORT void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelTransferf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelTransferf(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelTransferi \
    SGL_EXPORT void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelTransferi(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelTransferi(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPixelZoom \
    SGL_EXPORT void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPixelZoom(sgl_c_, xfactor, yfactor); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPixelZoom(xfactor, yfactor); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterf \
    SGL_EXPORT void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterf(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterfARB \
    SGL_EXPORT void GLAPIENTRY glPointParameterfARB(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterfARB(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterfEXT \
    SGL_EXPORT void GLAPIENTRY glPointParameterfEXT(GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterf(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterfEXT(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterfv \
    SGL_EXPORT void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterfv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterfv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterfvARB \
    SGL_EXPORT void GLAPIENTRY glPointParameterfvARB(GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterfv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterfvARB(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameterfvEXT \
    SGL_EXPORT void GLAPIENTRY glPointParameterfvEXT(GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameterfv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameterfvEXT(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameteri \
    SGL_EXPORT void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameteri(sgl_c_, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameteri(pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointParameteriv \
    SGL_EXPORT void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointParameteriv(sgl_c_, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointParameteriv(pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPointSize \
    SGL_EXPORT void GLAPIENTRY glPointSize(GLfloat size) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPointSize(sgl_c_, size); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPointSize(size); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPolygonMode \
    SGL_EXPORT void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPolygonMode(sgl_c_, face, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPolygonMode(face, mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPolygonOffset \
    SGL_EXPORT void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPolygonOffset(sgl_c_, factor, units); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPolygonOffset(factor, units); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPolygonStipple \
    SGL_EXPORT void GLAPIENTRY glPolygonStipple(const GLubyte *mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPolygonStipple(sgl_c_, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPolygonStipple(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPopAttrib \
    SGL_EXPORT void GLAPIENTRY glPopAttrib(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPopAttrib(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPopAttrib(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPopClientAttrib \
    SGL_EXPORT void GLAPIENTRY glPopClientAttrib(void) { \
    sgl_impl_glPopClientAttrib(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPopMatrix \
    SGL_EXPORT void GLAPIENTRY glPopMatrix(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPopMatrix(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPopMatrix(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPopName \
    SGL_EXPORT void GLAPIENTRY glPopName(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPopName(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPopName(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPrioritizeTextures \
    SGL_EXPORT void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint *textures, const GLfloat *priorities) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPrioritizeTextures(sgl_c_, n, textures, priorities); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPrioritizeTextures(n, textures, priorities); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPrioritizeTexturesEXT \
    SGL_EXPORT void GLAPIENTRY glPrioritizeTexturesEXT(GLsizei n, const GLuint *textures, const GLclampf *priorities) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPrioritizeTextures(sgl_c_, n, textures, priorities); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPrioritizeTexturesEXT(n, textures, priorities); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPushAttrib \
    SGL_EXPORT void GLAPIENTRY glPushAttrib(GLbitfield mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPushAttrib(sgl_c_, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPushAttrib(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPushClientAttrib \
    SGL_EXPORT void GLAPIENTRY glPushClientAttrib(GLbitfield mask) { \
    sgl_impl_glPushClientAttrib(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPushMatrix \
    SGL_EXPORT void GLAPIENTRY glPushMatrix(void) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPushMatrix(sgl_c_); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPushMatrix(); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glPushName \
    SGL_EXPORT void GLAPIENTRY glPushName(GLuint name) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glPushName(sgl_c_, name); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glPushName(name); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2d \
    SGL_EXPORT void GLAPIENTRY glRasterPos2d(GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2d(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2d(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2dv \
    SGL_EXPORT void GLAPIENTRY glRasterPos2dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2f \
    SGL_EXPORT void GLAPIENTRY glRasterPos2f(GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2f(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2f(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2fv \
    SGL_EXPORT void GLAPIENTRY glRasterPos2fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2i \
    SGL_EXPORT void GLAPIENTRY glRasterPos2i(GLint x, GLint y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2i(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2i(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2iv \
    SGL_EXPORT void GLAPIENTRY glRasterPos2iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2s \
    SGL_EXPORT void GLAPIENTRY glRasterPos2s(GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2s(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2s(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos2sv \
    SGL_EXPORT void GLAPIENTRY glRasterPos2sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos2sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos2sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3d \
    SGL_EXPORT void GLAPIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3d(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3d(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3dv \
    SGL_EXPORT void GLAPIENTRY glRasterPos3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3f \
    SGL_EXPORT void GLAPIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3f(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3f(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3fv \
    SGL_EXPORT void GLAPIENTRY glRasterPos3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3i \
    SGL_EXPORT void GLAPIENTRY glRasterPos3i(GLint x, GLint y, GLint z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3i(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3i(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3iv \
    SGL_EXPORT void GLAPIENTRY glRasterPos3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3s \
    SGL_EXPORT void GLAPIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3s(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3s(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos3sv \
    SGL_EXPORT void GLAPIENTRY glRasterPos3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4d \
    SGL_EXPORT void GLAPIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4d(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4d(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4dv \
    SGL_EXPORT void GLAPIENTRY glRasterPos4dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4f \
    SGL_EXPORT void GLAPIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4f(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4f(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4fv \
    SGL_EXPORT void GLAPIENTRY glRasterPos4fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4i \
    SGL_EXPORT void GLAPIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4i(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4i(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4iv \
    SGL_EXPORT void GLAPIENTRY glRasterPos4iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4s \
    SGL_EXPORT void GLAPIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4s(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4s(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRasterPos4sv \
    SGL_EXPORT void GLAPIENTRY glRasterPos4sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRasterPos4sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRasterPos4sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glReadBuffer \
    SGL_EXPORT void GLAPIENTRY glReadBuffer(GLenum src) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glReadBuffer(sgl_c_, src); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glReadBuffer(src); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glReadPixels \
    SGL_EXPORT void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void *pixels) { \
    sgl_impl_glReadPixels(x, y, width, height, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectd \
    SGL_EXPORT void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectd(sgl_c_, x1, y1, x2, y2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectd(x1, y1, x2, y2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectdv \
    SGL_EXPORT void GLAPIENTRY glRectdv(const GLdouble *v1, const GLdouble *v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectdv(sgl_c_, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectdv(v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectf \
    SGL_EXPORT void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectf(sgl_c_, x1, y1, x2, y2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectf(x1, y1, x2, y2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectfv \
    SGL_EXPORT void GLAPIENTRY glRectfv(const GLfloat *v1, const GLfloat *v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectfv(sgl_c_, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectfv(v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRecti \
    SGL_EXPORT void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRecti(sgl_c_, x1, y1, x2, y2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRecti(x1, y1, x2, y2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectiv \
    SGL_EXPORT void GLAPIENTRY glRectiv(const GLint *v1, const GLint *v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectiv(sgl_c_, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectiv(v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRects \
    SGL_EXPORT void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRects(sgl_c_, x1, y1, x2, y2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRects(x1, y1, x2, y2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRectsv \
    SGL_EXPORT void GLAPIENTRY glRectsv(const GLshort *v1, const GLshort *v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRectsv(sgl_c_, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRectsv(v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRenderMode \
    SGL_EXPORT GLint GLAPIENTRY glRenderMode(GLenum mode) { \
    return sgl_impl_glRenderMode(mode); } \
    SGL_HIDDEN GLint GLAPIENTRY
#define SGL_WRAP_glRenderbufferStorage \
    SGL_EXPORT void GLAPIENTRY glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) { \
    sgl_impl_glRenderbufferStorage(target, internalformat, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRenderbufferStorageEXT \
    SGL_EXPORT void GLAPIENTRY glRenderbufferStorageEXT(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) { \
    sgl_impl_glRenderbufferStorageEXT(target, internalformat, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRenderbufferStorageMultisample \
    SGL_EXPORT void GLAPIENTRY glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height) { \
    sgl_impl_glRenderbufferStorageMultisample(target, samples, internalformat, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRenderbufferStorageMultisampleEXT \
    SGL_EXPORT void GLAPIENTRY glRenderbufferStorageMultisampleEXT(GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height) { \
    sgl_impl_glRenderbufferStorageMultisampleEXT(target, samples, internalformat, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glResetHistogram \
    SGL_EXPORT void GLAPIENTRY glResetHistogram(GLenum target) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glResetHistogram(sgl_c_, target); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glResetHistogram(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glResetMinmax \
    SGL_EXPORT void GLAPIENTRY glResetMinmax(GLenum target) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glResetMinmax(sgl_c_, target); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glResetMinmax(target); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRotated \
    SGL_EXPORT void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRotated(sgl_c_, angle, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRotated(angle, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glRotatef \
    SGL_EXPORT void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glRotatef(sgl_c_, angle, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glRotatef(angle, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSampleCoverage \
    SGL_EXPORT void GLAPIENTRY glSampleCoverage(GLfloat value, GLboolean invert) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSampleCoverage(sgl_c_, value, invert); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSampleCoverage(value, invert); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSampleCoverageARB \
    SGL_EXPORT void GLAPIENTRY glSampleCoverageARB(GLfloat value, GLboolean invert) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSampleCoverage(sgl_c_, value, invert); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSampleCoverageARB(value, invert); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glScaled \
    SGL_EXPORT void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glScaled(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glScaled(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glScalef \
    SGL_EXPORT void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glScalef(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glScalef(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glScissor \
    SGL_EXPORT void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glScissor(sgl_c_, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glScissor(x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3b \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3b(GLbyte red, GLbyte green, GLbyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3b(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3b(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3bEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3bEXT(GLbyte red, GLbyte green, GLbyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3b(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3bEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3bv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3bv(const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3bv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3bv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3bvEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3bvEXT(const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3bv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3bvEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3d \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3d(GLdouble red, GLdouble green, GLdouble blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3d(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3d(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3dEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3dEXT(GLdouble red, GLdouble green, GLdouble blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3d(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3dEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3dv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3dvEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3dvEXT(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3dvEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3f \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3f(GLfloat red, GLfloat green, GLfloat blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3f(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3f(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3fEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3fEXT(GLfloat red, GLfloat green, GLfloat blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3f(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3fEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3fv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3fvEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3fvEXT(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3fvEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3i \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3i(GLint red, GLint green, GLint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3i(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3i(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3iEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3iEXT(GLint red, GLint green, GLint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3i(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3iEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3iv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ivEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ivEXT(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ivEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3s \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3s(GLshort red, GLshort green, GLshort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3s(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3s(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3sEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3sEXT(GLshort red, GLshort green, GLshort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3s(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3sEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3sv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3svEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3svEXT(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3svEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ub \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ub(GLubyte red, GLubyte green, GLubyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ub(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ub(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ubEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ubEXT(GLubyte red, GLubyte green, GLubyte blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ub(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ubEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ubv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ubv(const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ubv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ubv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ubvEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ubvEXT(const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ubv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ubvEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3ui \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3ui(GLuint red, GLuint green, GLuint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ui(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3ui(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3uiEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3uiEXT(GLuint red, GLuint green, GLuint blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3ui(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3uiEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3uiv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3uiv(const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3uiv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3uiv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3uivEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3uivEXT(const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3uiv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3uivEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3us \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3us(GLushort red, GLushort green, GLushort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3us(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3us(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3usEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3usEXT(GLushort red, GLushort green, GLushort blue) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3us(sgl_c_, red, green, blue); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3usEXT(red, green, blue); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3usv \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3usv(const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3usv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3usv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColor3usvEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColor3usvEXT(const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSecondaryColor3usv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSecondaryColor3usvEXT(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColorPointer \
    SGL_EXPORT void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glSecondaryColorPointer(size, type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSecondaryColorPointerEXT \
    SGL_EXPORT void GLAPIENTRY glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glSecondaryColorPointerEXT(size, type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSelectBuffer \
    SGL_EXPORT void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint *buffer) { \
    sgl_impl_glSelectBuffer(size, buffer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glSeparableFilter2D \
    SGL_EXPORT void GLAPIENTRY glSeparableFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *row, const void *column) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glSeparableFilter2D(sgl_c_, target, internalformat, width, height, format, type, row, column); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glSeparableFilter2D(target, internalformat, width, height, format, type, row, column); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glShadeModel \
    SGL_EXPORT void GLAPIENTRY glShadeModel(GLenum mode) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glShadeModel(sgl_c_, mode); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glShadeModel(mode); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glShaderSource \
    SGL_EXPORT void GLAPIENTRY glShaderSource(GLuint shader, GLsizei count, const GLchar *const*string, const GLint *length) { \
    sgl_impl_glShaderSource(shader, count, string, length); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glShaderSourceARB \
    SGL_EXPORT void GLAPIENTRY glShaderSourceARB(GLhandleARB shaderObj, GLsizei count, const GLcharARB **string, const GLint *length) { \
    sgl_impl_glShaderSourceARB(shaderObj, count, string, length); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilFunc \
    SGL_EXPORT void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilFunc(sgl_c_, func, ref, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilFunc(func, ref, mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilFuncSeparate \
    SGL_EXPORT void GLAPIENTRY glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilFuncSeparate(sgl_c_, face, func, ref, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilFuncSeparate(face, func, ref, mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilFuncSeparateATI \
    SGL_EXPORT void GLAPIENTRY glStencilFuncSeparateATI(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilFuncSeparateATI(sgl_c_, frontfunc, backfunc, ref, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilFuncSeparateATI(frontfunc, backfunc, ref, mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilMask \
    SGL_EXPORT void GLAPIENTRY glStencilMask(GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilMask(sgl_c_, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilMask(mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilMaskSeparate \
    SGL_EXPORT void GLAPIENTRY glStencilMaskSeparate(GLenum face, GLuint mask) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilMaskSeparate(sgl_c_, face, mask); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilMaskSeparate(face, mask); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilOp \
    SGL_EXPORT void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilOp(sgl_c_, fail, zfail, zpass); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilOp(fail, zfail, zpass); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilOpSeparate \
    SGL_EXPORT void GLAPIENTRY glStencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilOpSeparate(sgl_c_, face, sfail, dpfail, dppass); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilOpSeparate(face, sfail, dpfail, dppass); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glStencilOpSeparateATI \
    SGL_EXPORT void GLAPIENTRY glStencilOpSeparateATI(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glStencilOpSeparate(sgl_c_, face, sfail, dpfail, dppass); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glStencilOpSeparateATI(face, sfail, dpfail, dppass); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1d \
    SGL_EXPORT void GLAPIENTRY glTexCoord1d(GLdouble s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1d(sgl_c_, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1d(s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1dv \
    SGL_EXPORT void GLAPIENTRY glTexCoord1dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1f \
    SGL_EXPORT void GLAPIENTRY glTexCoord1f(GLfloat s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1f(sgl_c_, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1f(s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1fv \
    SGL_EXPORT void GLAPIENTRY glTexCoord1fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1i \
    SGL_EXPORT void GLAPIENTRY glTexCoord1i(GLint s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1i(sgl_c_, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1i(s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1iv \
    SGL_EXPORT void GLAPIENTRY glTexCoord1iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1s \
    SGL_EXPORT void GLAPIENTRY glTexCoord1s(GLshort s) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1s(sgl_c_, s); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1s(s); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord1sv \
    SGL_EXPORT void GLAPIENTRY glTexCoord1sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord1sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord1sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2d \
    SGL_EXPORT void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2d(sgl_c_, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2d(s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2dv \
    SGL_EXPORT void GLAPIENTRY glTexCoord2dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2f \
    SGL_EXPORT void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2f(sgl_c_, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2f(s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2fv \
    SGL_EXPORT void GLAPIENTRY glTexCoord2fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2i \
    SGL_EXPORT void GLAPIENTRY glTexCoord2i(GLint s, GLint t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2i(sgl_c_, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2i(s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2iv \
    SGL_EXPORT void GLAPIENTRY glTexCoord2iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2s \
    SGL_EXPORT void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2s(sgl_c_, s, t); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2s(s, t); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord2sv \
    SGL_EXPORT void GLAPIENTRY glTexCoord2sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord2sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord2sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3d \
    SGL_EXPORT void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3d(sgl_c_, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3d(s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3dv \
    SGL_EXPORT void GLAPIENTRY glTexCoord3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3f \
    SGL_EXPORT void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3f(sgl_c_, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3f(s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3fv \
    SGL_EXPORT void GLAPIENTRY glTexCoord3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3i \
    SGL_EXPORT void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3i(sgl_c_, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3i(s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3iv \
    SGL_EXPORT void GLAPIENTRY glTexCoord3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3s \
    SGL_EXPORT void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3s(sgl_c_, s, t, r); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3s(s, t, r); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord3sv \
    SGL_EXPORT void GLAPIENTRY glTexCoord3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4d \
    SGL_EXPORT void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4d(sgl_c_, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4d(s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4dv \
    SGL_EXPORT void GLAPIENTRY glTexCoord4dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4f \
    SGL_EXPORT void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4f(sgl_c_, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4f(s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4fv \
    SGL_EXPORT void GLAPIENTRY glTexCoord4fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4i \
    SGL_EXPORT void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4i(sgl_c_, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4i(s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4iv \
    SGL_EXPORT void GLAPIENTRY glTexCoord4iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4s \
    SGL_EXPORT void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4s(sgl_c_, s, t, r, q); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4s(s, t, r, q); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoord4sv \
    SGL_EXPORT void GLAPIENTRY glTexCoord4sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexCoord4sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexCoord4sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexCoordPointer \
    SGL_EXPORT void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glTexCoordPointer(size, type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexEnvf \
    SGL_EXPORT void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexEnvf(sgl_c_, target, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexEnvf(target, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexEnvfv \
    SGL_EXPORT void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexEnvfv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexEnvfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexEnvi \
    SGL_EXPORT void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexEnvi(sgl_c_, target, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexEnvi(target, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexEnviv \
    SGL_EXPORT void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexEnviv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexEnviv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGend \
    SGL_EXPORT void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGend(sgl_c_, coord, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGend(coord, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGendv \
    SGL_EXPORT void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGendv(sgl_c_, coord, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGendv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGenf \
    SGL_EXPORT void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGenf(sgl_c_, coord, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGenf(coord, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGenfv \
    SGL_EXPORT void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGenfv(sgl_c_, coord, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGenfv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGeni \
    SGL_EXPORT void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGeni(sgl_c_, coord, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGeni(coord, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexGeniv \
    SGL_EXPORT void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexGeniv(sgl_c_, coord, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexGeniv(coord, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexImage1D \
    SGL_EXPORT void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_1D)) { \
    sgl_rec_glTexImage1D(sgl_c_, target, level, internalformat, width, border, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexImage1D(target, level, internalformat, width, border, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexImage2D \
    SGL_EXPORT void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP)) { \
    sgl_rec_glTexImage2D(sgl_c_, target, level, internalformat, width, height, border, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexImage3D \
    SGL_EXPORT void GLAPIENTRY glTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_3D)) { \
    sgl_rec_glTexImage3D(sgl_c_, target, level, internalformat, width, height, depth, border, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexImage3DEXT \
    SGL_EXPORT void GLAPIENTRY glTexImage3DEXT(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling && !(target == GL_PROXY_TEXTURE_3D)) { \
    sgl_rec_glTexImage3D(sgl_c_, target, level, internalformat, width, height, depth, border, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexImage3DEXT(target, level, internalformat, width, height, depth, border, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexParameterf \
    SGL_EXPORT void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexParameterf(sgl_c_, target, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexParameterf(target, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexParameterfv \
    SGL_EXPORT void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexParameterfv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexParameterfv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexParameteri \
    SGL_EXPORT void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexParameteri(sgl_c_, target, pname, param); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexParameteri(target, pname, param); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexParameteriv \
    SGL_EXPORT void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint *params) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexParameteriv(sgl_c_, target, pname, params); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexParameteriv(target, pname, params); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage1D \
    SGL_EXPORT void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage1D(sgl_c_, target, level, xoffset, width, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage1D(target, level, xoffset, width, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage1DEXT \
    SGL_EXPORT void GLAPIENTRY glTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage1D(sgl_c_, target, level, xoffset, width, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage1DEXT(target, level, xoffset, width, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage2D \
    SGL_EXPORT void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, width, height, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage2DEXT \
    SGL_EXPORT void GLAPIENTRY glTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage2D(sgl_c_, target, level, xoffset, yoffset, width, height, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage2DEXT(target, level, xoffset, yoffset, width, height, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage3D \
    SGL_EXPORT void GLAPIENTRY glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTexSubImage3DEXT \
    SGL_EXPORT void GLAPIENTRY glTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *pixels) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTexSubImage3D(sgl_c_, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTexSubImage3DEXT(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTranslated \
    SGL_EXPORT void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTranslated(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTranslated(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glTranslatef \
    SGL_EXPORT void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glTranslatef(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glTranslatef(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1f \
    SGL_EXPORT void GLAPIENTRY glUniform1f(GLint location, GLfloat v0) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1f(sgl_c_, location, v0); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1f(location, v0); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1fARB \
    SGL_EXPORT void GLAPIENTRY glUniform1fARB(GLint location, GLfloat v0) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1f(sgl_c_, location, v0); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1fARB(location, v0); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1fv \
    SGL_EXPORT void GLAPIENTRY glUniform1fv(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1fv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1fvARB \
    SGL_EXPORT void GLAPIENTRY glUniform1fvARB(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1fvARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1i \
    SGL_EXPORT void GLAPIENTRY glUniform1i(GLint location, GLint v0) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1i(sgl_c_, location, v0); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1i(location, v0); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1iARB \
    SGL_EXPORT void GLAPIENTRY glUniform1iARB(GLint location, GLint v0) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1i(sgl_c_, location, v0); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1iARB(location, v0); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1iv \
    SGL_EXPORT void GLAPIENTRY glUniform1iv(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1iv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform1ivARB \
    SGL_EXPORT void GLAPIENTRY glUniform1ivARB(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform1iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform1ivARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2f \
    SGL_EXPORT void GLAPIENTRY glUniform2f(GLint location, GLfloat v0, GLfloat v1) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2f(sgl_c_, location, v0, v1); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2f(location, v0, v1); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2fARB \
    SGL_EXPORT void GLAPIENTRY glUniform2fARB(GLint location, GLfloat v0, GLfloat v1) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2f(sgl_c_, location, v0, v1); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2fARB(location, v0, v1); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2fv \
    SGL_EXPORT void GLAPIENTRY glUniform2fv(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2fv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2fvARB \
    SGL_EXPORT void GLAPIENTRY glUniform2fvARB(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2fvARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2i \
    SGL_EXPORT void GLAPIENTRY glUniform2i(GLint location, GLint v0, GLint v1) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2i(sgl_c_, location, v0, v1); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2i(location, v0, v1); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2iARB \
    SGL_EXPORT void GLAPIENTRY glUniform2iARB(GLint location, GLint v0, GLint v1) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2i(sgl_c_, location, v0, v1); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2iARB(location, v0, v1); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2iv \
    SGL_EXPORT void GLAPIENTRY glUniform2iv(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2iv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform2ivARB \
    SGL_EXPORT void GLAPIENTRY glUniform2ivARB(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform2iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform2ivARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3f \
    SGL_EXPORT void GLAPIENTRY glUniform3f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3f(sgl_c_, location, v0, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3f(location, v0, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3fARB \
    SGL_EXPORT void GLAPIENTRY glUniform3fARB(GLint location, GLfloat v0, GLfloat v1, GLfloat v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3f(sgl_c_, location, v0, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3fARB(location, v0, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3fv \
    SGL_EXPORT void GLAPIENTRY glUniform3fv(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3fv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3fvARB \
    SGL_EXPORT void GLAPIENTRY glUniform3fvARB(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3fvARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3i \
    SGL_EXPORT void GLAPIENTRY glUniform3i(GLint location, GLint v0, GLint v1, GLint v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3i(sgl_c_, location, v0, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3i(location, v0, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3iARB \
    SGL_EXPORT void GLAPIENTRY glUniform3iARB(GLint location, GLint v0, GLint v1, GLint v2) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3i(sgl_c_, location, v0, v1, v2); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3iARB(location, v0, v1, v2); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3iv \
    SGL_EXPORT void GLAPIENTRY glUniform3iv(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3iv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform3ivARB \
    SGL_EXPORT void GLAPIENTRY glUniform3ivARB(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform3iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform3ivARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4f \
    SGL_EXPORT void GLAPIENTRY glUniform4f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4f(sgl_c_, location, v0, v1, v2, v3); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4f(location, v0, v1, v2, v3); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4fARB \
    SGL_EXPORT void GLAPIENTRY glUniform4fARB(GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4f(sgl_c_, location, v0, v1, v2, v3); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4fARB(location, v0, v1, v2, v3); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4fv \
    SGL_EXPORT void GLAPIENTRY glUniform4fv(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4fv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4fvARB \
    SGL_EXPORT void GLAPIENTRY glUniform4fvARB(GLint location, GLsizei count, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4fv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4fvARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4i \
    SGL_EXPORT void GLAPIENTRY glUniform4i(GLint location, GLint v0, GLint v1, GLint v2, GLint v3) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4i(sgl_c_, location, v0, v1, v2, v3); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4i(location, v0, v1, v2, v3); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4iARB \
    SGL_EXPORT void GLAPIENTRY glUniform4iARB(GLint location, GLint v0, GLint v1, GLint v2, GLint v3) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4i(sgl_c_, location, v0, v1, v2, v3); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4iARB(location, v0, v1, v2, v3); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4iv \
    SGL_EXPORT void GLAPIENTRY glUniform4iv(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4iv(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniform4ivARB \
    SGL_EXPORT void GLAPIENTRY glUniform4ivARB(GLint location, GLsizei count, const GLint *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniform4iv(sgl_c_, location, count, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniform4ivARB(location, count, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix2fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix2fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix2fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix2fvARB \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix2fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix2fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix2fvARB(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix2x3fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix2x3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix2x3fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix2x3fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix2x4fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix2x4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix2x4fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix2x4fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix3fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix3fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix3fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix3fvARB \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix3fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix3fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix3fvARB(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix3x2fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix3x2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix3x2fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix3x2fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix3x4fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix3x4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix3x4fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix3x4fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix4fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix4fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix4fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix4fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix4fvARB \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix4fvARB(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix4fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix4fvARB(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix4x2fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix4x2fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix4x2fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix4x2fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUniformMatrix4x3fv \
    SGL_EXPORT void GLAPIENTRY glUniformMatrix4x3fv(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUniformMatrix4x3fv(sgl_c_, location, count, transpose, value); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUniformMatrix4x3fv(location, count, transpose, value); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUnmapBuffer \
    SGL_EXPORT GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) { \
    return sgl_impl_glUnmapBuffer(target); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glUnmapBufferARB \
    SGL_EXPORT GLboolean GLAPIENTRY glUnmapBufferARB(GLenum target) { \
    return sgl_impl_glUnmapBufferARB(target); } \
    SGL_HIDDEN GLboolean GLAPIENTRY
#define SGL_WRAP_glUseProgram \
    SGL_EXPORT void GLAPIENTRY glUseProgram(GLuint program) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUseProgram(sgl_c_, program); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUseProgram(program); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glUseProgramObjectARB \
    SGL_EXPORT void GLAPIENTRY glUseProgramObjectARB(GLhandleARB programObj) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glUseProgram(sgl_c_, programObj); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glUseProgramObjectARB(programObj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glValidateProgram \
    SGL_EXPORT void GLAPIENTRY glValidateProgram(GLuint program) { \
    sgl_impl_glValidateProgram(program); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glValidateProgramARB \
    SGL_EXPORT void GLAPIENTRY glValidateProgramARB(GLhandleARB programObj) { \
    sgl_impl_glValidateProgramARB(programObj); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2d \
    SGL_EXPORT void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2d(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2d(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2dv \
    SGL_EXPORT void GLAPIENTRY glVertex2dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2f \
    SGL_EXPORT void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2f(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2f(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2fv \
    SGL_EXPORT void GLAPIENTRY glVertex2fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2i \
    SGL_EXPORT void GLAPIENTRY glVertex2i(GLint x, GLint y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2i(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2i(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2iv \
    SGL_EXPORT void GLAPIENTRY glVertex2iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2s \
    SGL_EXPORT void GLAPIENTRY glVertex2s(GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2s(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2s(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex2sv \
    SGL_EXPORT void GLAPIENTRY glVertex2sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex2sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex2sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3d \
    SGL_EXPORT void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3d(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3d(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3dv \
    SGL_EXPORT void GLAPIENTRY glVertex3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3f \
    SGL_EXPORT void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3f(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3f(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3fv \
    SGL_EXPORT void GLAPIENTRY glVertex3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3i \
    SGL_EXPORT void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3i(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3i(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3iv \
    SGL_EXPORT void GLAPIENTRY glVertex3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3s \
    SGL_EXPORT void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3s(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3s(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex3sv \
    SGL_EXPORT void GLAPIENTRY glVertex3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4d \
    SGL_EXPORT void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4d(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4d(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4dv \
    SGL_EXPORT void GLAPIENTRY glVertex4dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4f \
    SGL_EXPORT void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4f(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4f(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4fv \
    SGL_EXPORT void GLAPIENTRY glVertex4fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4i \
    SGL_EXPORT void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4i(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4i(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4iv \
    SGL_EXPORT void GLAPIENTRY glVertex4iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4s \
    SGL_EXPORT void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4s(sgl_c_, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4s(x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertex4sv \
    SGL_EXPORT void GLAPIENTRY glVertex4sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertex4sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertex4sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1d \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1d(GLuint index, GLdouble x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1d(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1d(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1dARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1dARB(GLuint index, GLdouble x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1d(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1dARB(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1dv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1dv(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1dv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1dvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1dvARB(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1dvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1f \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1f(GLuint index, GLfloat x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1f(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1f(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1fARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1fARB(GLuint index, GLfloat x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1f(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1fARB(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1fv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1fv(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1fv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1fvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1fvARB(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1fvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1s \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1s(GLuint index, GLshort x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1s(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1s(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1sARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1sARB(GLuint index, GLshort x) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1s(sgl_c_, index, x); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1sARB(index, x); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1sv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1sv(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1sv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib1svARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib1svARB(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib1sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib1svARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2d \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2d(GLuint index, GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2d(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2d(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2dARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2dARB(GLuint index, GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2d(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2dARB(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2dv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2dv(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2dv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2dvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2dvARB(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2dvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2f \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2f(GLuint index, GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2f(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2f(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2fARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2fARB(GLuint index, GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2f(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2fARB(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2fv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2fv(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2fv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2fvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2fvARB(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2fvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2s \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2s(GLuint index, GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2s(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2s(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2sARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2sARB(GLuint index, GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2s(sgl_c_, index, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2sARB(index, x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2sv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2sv(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2sv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib2svARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib2svARB(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib2sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib2svARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3d \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3d(GLuint index, GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3d(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3d(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3dARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3dARB(GLuint index, GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3d(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3dARB(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3dv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3dv(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3dv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3dvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3dvARB(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3dvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3f \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3f(GLuint index, GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3f(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3f(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3fARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3fARB(GLuint index, GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3f(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3fARB(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3fv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3fv(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3fv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3fvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3fvARB(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3fvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3s \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3s(GLuint index, GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3s(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3s(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3sARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3sARB(GLuint index, GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3s(sgl_c_, index, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3sARB(index, x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3sv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3sv(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3sv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib3svARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib3svARB(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib3sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib3svARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nbv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nbv(GLuint index, const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nbv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nbv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NbvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NbvARB(GLuint index, const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nbv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NbvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Niv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Niv(GLuint index, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Niv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Niv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NivARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NivARB(GLuint index, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Niv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NivARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nsv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nsv(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nsv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nsv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NsvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NsvARB(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nsv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NsvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nub \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nub(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nub(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nub(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NubARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NubARB(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nub(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NubARB(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nubv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nubv(GLuint index, const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nubv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nubv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NubvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NubvARB(GLuint index, const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nubv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NubvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nuiv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nuiv(GLuint index, const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nuiv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nuiv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NuivARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NuivARB(GLuint index, const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nuiv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NuivARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4Nusv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4Nusv(GLuint index, const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nusv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4Nusv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4NusvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4NusvARB(GLuint index, const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4Nusv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4NusvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4bv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4bv(GLuint index, const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4bv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4bv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4bvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4bvARB(GLuint index, const GLbyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4bv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4bvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4d \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4d(GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4d(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4d(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4dARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4dARB(GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4d(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4dARB(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4dv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4dv(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4dv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4dvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4dvARB(GLuint index, const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4dv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4dvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4f \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4f(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4f(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4f(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4fARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4fARB(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4f(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4fARB(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4fv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4fv(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4fv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4fvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4fvARB(GLuint index, const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4fv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4fvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4iv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4iv(GLuint index, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4iv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4iv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4ivARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4ivARB(GLuint index, const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4iv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4ivARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4s \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4s(GLuint index, GLshort x, GLshort y, GLshort z, GLshort w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4s(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4s(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4sARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4sARB(GLuint index, GLshort x, GLshort y, GLshort z, GLshort w) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4s(sgl_c_, index, x, y, z, w); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4sARB(index, x, y, z, w); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4sv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4sv(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4sv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4svARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4svARB(GLuint index, const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4sv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4svARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4ubv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4ubv(GLuint index, const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4ubv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4ubv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4ubvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4ubvARB(GLuint index, const GLubyte *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4ubv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4ubvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4uiv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4uiv(GLuint index, const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4uiv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4uiv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4uivARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4uivARB(GLuint index, const GLuint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4uiv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4uivARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4usv \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4usv(GLuint index, const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4usv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4usv(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttrib4usvARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttrib4usvARB(GLuint index, const GLushort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glVertexAttrib4usv(sgl_c_, index, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glVertexAttrib4usvARB(index, v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttribPointer \
    SGL_EXPORT void GLAPIENTRY glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void *pointer) { \
    sgl_impl_glVertexAttribPointer(index, size, type, normalized, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexAttribPointerARB \
    SGL_EXPORT void GLAPIENTRY glVertexAttribPointerARB(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void *pointer) { \
    sgl_impl_glVertexAttribPointerARB(index, size, type, normalized, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glVertexPointer \
    SGL_EXPORT void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *pointer) { \
    sgl_impl_glVertexPointer(size, type, stride, pointer); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glViewport \
    SGL_EXPORT void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glViewport(sgl_c_, x, y, width, height); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glViewport(x, y, width, height); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2d \
    SGL_EXPORT void GLAPIENTRY glWindowPos2d(GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2d(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2d(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2dARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2dARB(GLdouble x, GLdouble y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2d(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2dARB(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2dv \
    SGL_EXPORT void GLAPIENTRY glWindowPos2dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2dvARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2dvARB(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2dvARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2f \
    SGL_EXPORT void GLAPIENTRY glWindowPos2f(GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2f(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2f(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2fARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2fARB(GLfloat x, GLfloat y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2f(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2fARB(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2fv \
    SGL_EXPORT void GLAPIENTRY glWindowPos2fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2fvARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2fvARB(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2fvARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2i \
    SGL_EXPORT void GLAPIENTRY glWindowPos2i(GLint x, GLint y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2i(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2i(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2iARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2iARB(GLint x, GLint y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2i(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2iARB(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2iv \
    SGL_EXPORT void GLAPIENTRY glWindowPos2iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2ivARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2ivARB(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2ivARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2s \
    SGL_EXPORT void GLAPIENTRY glWindowPos2s(GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2s(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2s(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2sARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2sARB(GLshort x, GLshort y) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2s(sgl_c_, x, y); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2sARB(x, y); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2sv \
    SGL_EXPORT void GLAPIENTRY glWindowPos2sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos2svARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos2svARB(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos2sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos2svARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3d \
    SGL_EXPORT void GLAPIENTRY glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3d(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3d(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3dARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3dARB(GLdouble x, GLdouble y, GLdouble z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3d(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3dARB(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3dv \
    SGL_EXPORT void GLAPIENTRY glWindowPos3dv(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3dv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3dvARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3dvARB(const GLdouble *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3dv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3dvARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3f \
    SGL_EXPORT void GLAPIENTRY glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3f(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3f(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3fARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3fARB(GLfloat x, GLfloat y, GLfloat z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3f(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3fARB(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3fv \
    SGL_EXPORT void GLAPIENTRY glWindowPos3fv(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3fv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3fvARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3fvARB(const GLfloat *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3fv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3fvARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3i \
    SGL_EXPORT void GLAPIENTRY glWindowPos3i(GLint x, GLint y, GLint z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3i(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3i(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3iARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3iARB(GLint x, GLint y, GLint z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3i(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3iARB(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3iv \
    SGL_EXPORT void GLAPIENTRY glWindowPos3iv(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3iv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3ivARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3ivARB(const GLint *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3iv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3ivARB(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3s \
    SGL_EXPORT void GLAPIENTRY glWindowPos3s(GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3s(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3s(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3sARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3sARB(GLshort x, GLshort y, GLshort z) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3s(sgl_c_, x, y, z); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3sARB(x, y, z); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3sv \
    SGL_EXPORT void GLAPIENTRY glWindowPos3sv(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3sv(v); } \
    SGL_HIDDEN void GLAPIENTRY
#define SGL_WRAP_glWindowPos3svARB \
    SGL_EXPORT void GLAPIENTRY glWindowPos3svARB(const GLshort *v) { \
    struct sgl_context *sgl_c_ = sgl_current_context(); \
    if (sgl_c_ && sgl_c_->dlist.compiling) { \
    sgl_rec_glWindowPos3sv(sgl_c_, v); \
    if (!sgl_c_->dlist.execute) return; } \
    sgl_impl_glWindowPos3svARB(v); } \
    SGL_HIDDEN void GLAPIENTRY

#endif
