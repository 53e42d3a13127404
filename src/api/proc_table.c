/*
 * proc_table.c -- part of softgl.
 *
 * GENERATED FILE, do not edit: produced by tools/gen_proc_table.py
 * from the Khronos registry (gl.xml, glx.xml; the command names are
 * facts of the specification) and from include/GL/osmesa.h.
 *
 * gl.xml sha256 5f6729a142ec29f58967381b9efd4bd41ba90749a0f8bffb52bf457d54263461
 * glx.xml sha256 8d41ec41571d656d810418a94aae463466ec68220dcdcec69249ee71b16e2b65
 */
#include <stddef.h>
#include <string.h>

#include "proc_table.h"

/*
 * Each entry points at a function through a *weak* reference, so an entry
 * is NULL until the function is defined somewhere in libsoftgl and becomes
 * its address as soon as it is: nobody has to keep a list of what is
 * implemented yet.
 *
 * The references are declared with visibility "protected", not "hidden" and
 * not default, for these reasons (ELF gABI, "Symbol Visibility"):
 *  - A weak reference with a non-default visibility must be satisfied inside
 *    the shared object being linked, or the link editor resolves it to 0.
 *    It can never bind to a function of another library (a system libGL
 *    loaded into the same process, or the application's own glFoo).
 *    A default-visibility weak reference would stay undefined in libsoftgl
 *    and the dynamic linker would fill it from any such library at run time.
 *  - The link editor gives a symbol the most constraining visibility among
 *    all its definitions and references. A hidden reference would make the
 *    defined glFoo hidden too, i.e. drop it from libsoftgl's exports.
 *    Protected keeps it exported; what it adds is that references from
 *    inside libsoftgl to glFoo bind to libsoftgl's own definition, which is
 *    what a GetProcAddress table should return anyway.
 * tests/abi/proc_table_test checks all three properties on a real link.
 *
 * The declared type void(void) is only a placeholder: this file includes no
 * GL header, so no other declaration of these names is in sight, and the
 * address is handed back as an untyped pointer for the caller to cast.
 */
#define SGL_WEAK_REF __attribute__((weak, visibility("protected")))

extern void OSMesaColorClamp(void) SGL_WEAK_REF;
extern void OSMesaCreateContext(void) SGL_WEAK_REF;
extern void OSMesaCreateContextAttribs(void) SGL_WEAK_REF;
extern void OSMesaCreateContextExt(void) SGL_WEAK_REF;
extern void OSMesaDestroyContext(void) SGL_WEAK_REF;
extern void OSMesaGetColorBuffer(void) SGL_WEAK_REF;
extern void OSMesaGetCurrentContext(void) SGL_WEAK_REF;
extern void OSMesaGetDepthBuffer(void) SGL_WEAK_REF;
extern void OSMesaGetIntegerv(void) SGL_WEAK_REF;
extern void OSMesaGetProcAddress(void) SGL_WEAK_REF;
extern void OSMesaMakeCurrent(void) SGL_WEAK_REF;
extern void OSMesaPixelStore(void) SGL_WEAK_REF;
extern void OSMesaPostprocess(void) SGL_WEAK_REF;
extern void glAccum(void) SGL_WEAK_REF;
extern void glActiveStencilFaceEXT(void) SGL_WEAK_REF;
extern void glActiveTexture(void) SGL_WEAK_REF;
extern void glActiveTextureARB(void) SGL_WEAK_REF;
extern void glAlphaFunc(void) SGL_WEAK_REF;
extern void glAlphaFuncx(void) SGL_WEAK_REF;
extern void glAlphaFuncxOES(void) SGL_WEAK_REF;
extern void glAreTexturesResident(void) SGL_WEAK_REF;
extern void glAreTexturesResidentEXT(void) SGL_WEAK_REF;
extern void glArrayElement(void) SGL_WEAK_REF;
extern void glAttachObjectARB(void) SGL_WEAK_REF;
extern void glAttachShader(void) SGL_WEAK_REF;
extern void glBegin(void) SGL_WEAK_REF;
extern void glBeginQuery(void) SGL_WEAK_REF;
extern void glBeginQueryARB(void) SGL_WEAK_REF;
extern void glBindAttribLocation(void) SGL_WEAK_REF;
extern void glBindAttribLocationARB(void) SGL_WEAK_REF;
extern void glBindBuffer(void) SGL_WEAK_REF;
extern void glBindBufferARB(void) SGL_WEAK_REF;
extern void glBindFramebuffer(void) SGL_WEAK_REF;
extern void glBindFramebufferEXT(void) SGL_WEAK_REF;
extern void glBindRenderbuffer(void) SGL_WEAK_REF;
extern void glBindRenderbufferEXT(void) SGL_WEAK_REF;
extern void glBindTexture(void) SGL_WEAK_REF;
extern void glBindTextureEXT(void) SGL_WEAK_REF;
extern void glBitmap(void) SGL_WEAK_REF;
extern void glBlendColor(void) SGL_WEAK_REF;
extern void glBlendColorEXT(void) SGL_WEAK_REF;
extern void glBlendEquation(void) SGL_WEAK_REF;
extern void glBlendEquationEXT(void) SGL_WEAK_REF;
extern void glBlendEquationSeparate(void) SGL_WEAK_REF;
extern void glBlendEquationSeparateEXT(void) SGL_WEAK_REF;
extern void glBlendFunc(void) SGL_WEAK_REF;
extern void glBlendFuncSeparate(void) SGL_WEAK_REF;
extern void glBlendFuncSeparateEXT(void) SGL_WEAK_REF;
extern void glBlitFramebuffer(void) SGL_WEAK_REF;
extern void glBlitFramebufferEXT(void) SGL_WEAK_REF;
extern void glBufferData(void) SGL_WEAK_REF;
extern void glBufferDataARB(void) SGL_WEAK_REF;
extern void glBufferSubData(void) SGL_WEAK_REF;
extern void glBufferSubDataARB(void) SGL_WEAK_REF;
extern void glCallList(void) SGL_WEAK_REF;
extern void glCallLists(void) SGL_WEAK_REF;
extern void glCheckFramebufferStatus(void) SGL_WEAK_REF;
extern void glCheckFramebufferStatusEXT(void) SGL_WEAK_REF;
extern void glClear(void) SGL_WEAK_REF;
extern void glClearAccum(void) SGL_WEAK_REF;
extern void glClearColor(void) SGL_WEAK_REF;
extern void glClearColorx(void) SGL_WEAK_REF;
extern void glClearColorxOES(void) SGL_WEAK_REF;
extern void glClearDepth(void) SGL_WEAK_REF;
extern void glClearDepthf(void) SGL_WEAK_REF;
extern void glClearDepthfOES(void) SGL_WEAK_REF;
extern void glClearDepthx(void) SGL_WEAK_REF;
extern void glClearDepthxOES(void) SGL_WEAK_REF;
extern void glClearIndex(void) SGL_WEAK_REF;
extern void glClearStencil(void) SGL_WEAK_REF;
extern void glClientActiveTexture(void) SGL_WEAK_REF;
extern void glClientActiveTextureARB(void) SGL_WEAK_REF;
extern void glClipPlane(void) SGL_WEAK_REF;
extern void glClipPlanef(void) SGL_WEAK_REF;
extern void glClipPlanefOES(void) SGL_WEAK_REF;
extern void glClipPlanex(void) SGL_WEAK_REF;
extern void glClipPlanexOES(void) SGL_WEAK_REF;
extern void glColor3b(void) SGL_WEAK_REF;
extern void glColor3bv(void) SGL_WEAK_REF;
extern void glColor3d(void) SGL_WEAK_REF;
extern void glColor3dv(void) SGL_WEAK_REF;
extern void glColor3f(void) SGL_WEAK_REF;
extern void glColor3fv(void) SGL_WEAK_REF;
extern void glColor3i(void) SGL_WEAK_REF;
extern void glColor3iv(void) SGL_WEAK_REF;
extern void glColor3s(void) SGL_WEAK_REF;
extern void glColor3sv(void) SGL_WEAK_REF;
extern void glColor3ub(void) SGL_WEAK_REF;
extern void glColor3ubv(void) SGL_WEAK_REF;
extern void glColor3ui(void) SGL_WEAK_REF;
extern void glColor3uiv(void) SGL_WEAK_REF;
extern void glColor3us(void) SGL_WEAK_REF;
extern void glColor3usv(void) SGL_WEAK_REF;
extern void glColor4b(void) SGL_WEAK_REF;
extern void glColor4bv(void) SGL_WEAK_REF;
extern void glColor4d(void) SGL_WEAK_REF;
extern void glColor4dv(void) SGL_WEAK_REF;
extern void glColor4f(void) SGL_WEAK_REF;
extern void glColor4fv(void) SGL_WEAK_REF;
extern void glColor4i(void) SGL_WEAK_REF;
extern void glColor4iv(void) SGL_WEAK_REF;
extern void glColor4s(void) SGL_WEAK_REF;
extern void glColor4sv(void) SGL_WEAK_REF;
extern void glColor4ub(void) SGL_WEAK_REF;
extern void glColor4ubv(void) SGL_WEAK_REF;
extern void glColor4ui(void) SGL_WEAK_REF;
extern void glColor4uiv(void) SGL_WEAK_REF;
extern void glColor4us(void) SGL_WEAK_REF;
extern void glColor4usv(void) SGL_WEAK_REF;
extern void glColor4x(void) SGL_WEAK_REF;
extern void glColor4xOES(void) SGL_WEAK_REF;
extern void glColorMask(void) SGL_WEAK_REF;
extern void glColorMaterial(void) SGL_WEAK_REF;
extern void glColorPointer(void) SGL_WEAK_REF;
extern void glColorSubTable(void) SGL_WEAK_REF;
extern void glColorTable(void) SGL_WEAK_REF;
extern void glColorTableParameterfv(void) SGL_WEAK_REF;
extern void glColorTableParameteriv(void) SGL_WEAK_REF;
extern void glCompileShader(void) SGL_WEAK_REF;
extern void glCompileShaderARB(void) SGL_WEAK_REF;
extern void glCompressedTexImage1D(void) SGL_WEAK_REF;
extern void glCompressedTexImage1DARB(void) SGL_WEAK_REF;
extern void glCompressedTexImage2D(void) SGL_WEAK_REF;
extern void glCompressedTexImage2DARB(void) SGL_WEAK_REF;
extern void glCompressedTexImage3D(void) SGL_WEAK_REF;
extern void glCompressedTexImage3DARB(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage1D(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage1DARB(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage2D(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage2DARB(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage3D(void) SGL_WEAK_REF;
extern void glCompressedTexSubImage3DARB(void) SGL_WEAK_REF;
extern void glConvolutionFilter1D(void) SGL_WEAK_REF;
extern void glConvolutionFilter2D(void) SGL_WEAK_REF;
extern void glConvolutionParameterf(void) SGL_WEAK_REF;
extern void glConvolutionParameterfv(void) SGL_WEAK_REF;
extern void glConvolutionParameteri(void) SGL_WEAK_REF;
extern void glConvolutionParameteriv(void) SGL_WEAK_REF;
extern void glCopyColorSubTable(void) SGL_WEAK_REF;
extern void glCopyColorTable(void) SGL_WEAK_REF;
extern void glCopyConvolutionFilter1D(void) SGL_WEAK_REF;
extern void glCopyConvolutionFilter2D(void) SGL_WEAK_REF;
extern void glCopyPixels(void) SGL_WEAK_REF;
extern void glCopyTexImage1D(void) SGL_WEAK_REF;
extern void glCopyTexImage1DEXT(void) SGL_WEAK_REF;
extern void glCopyTexImage2D(void) SGL_WEAK_REF;
extern void glCopyTexImage2DEXT(void) SGL_WEAK_REF;
extern void glCopyTexSubImage1D(void) SGL_WEAK_REF;
extern void glCopyTexSubImage1DEXT(void) SGL_WEAK_REF;
extern void glCopyTexSubImage2D(void) SGL_WEAK_REF;
extern void glCopyTexSubImage2DEXT(void) SGL_WEAK_REF;
extern void glCopyTexSubImage3D(void) SGL_WEAK_REF;
extern void glCopyTexSubImage3DEXT(void) SGL_WEAK_REF;
extern void glCreateProgram(void) SGL_WEAK_REF;
extern void glCreateProgramObjectARB(void) SGL_WEAK_REF;
extern void glCreateShader(void) SGL_WEAK_REF;
extern void glCreateShaderObjectARB(void) SGL_WEAK_REF;
extern void glCullFace(void) SGL_WEAK_REF;
extern void glDeleteBuffers(void) SGL_WEAK_REF;
extern void glDeleteBuffersARB(void) SGL_WEAK_REF;
extern void glDeleteFramebuffers(void) SGL_WEAK_REF;
extern void glDeleteFramebuffersEXT(void) SGL_WEAK_REF;
extern void glDeleteLists(void) SGL_WEAK_REF;
extern void glDeleteObjectARB(void) SGL_WEAK_REF;
extern void glDeleteProgram(void) SGL_WEAK_REF;
extern void glDeleteQueries(void) SGL_WEAK_REF;
extern void glDeleteQueriesARB(void) SGL_WEAK_REF;
extern void glDeleteRenderbuffers(void) SGL_WEAK_REF;
extern void glDeleteRenderbuffersEXT(void) SGL_WEAK_REF;
extern void glDeleteShader(void) SGL_WEAK_REF;
extern void glDeleteTextures(void) SGL_WEAK_REF;
extern void glDeleteTexturesEXT(void) SGL_WEAK_REF;
extern void glDepthFunc(void) SGL_WEAK_REF;
extern void glDepthMask(void) SGL_WEAK_REF;
extern void glDepthRange(void) SGL_WEAK_REF;
extern void glDepthRangef(void) SGL_WEAK_REF;
extern void glDepthRangefOES(void) SGL_WEAK_REF;
extern void glDepthRangex(void) SGL_WEAK_REF;
extern void glDepthRangexOES(void) SGL_WEAK_REF;
extern void glDetachObjectARB(void) SGL_WEAK_REF;
extern void glDetachShader(void) SGL_WEAK_REF;
extern void glDisable(void) SGL_WEAK_REF;
extern void glDisableClientState(void) SGL_WEAK_REF;
extern void glDisableVertexAttribArray(void) SGL_WEAK_REF;
extern void glDisableVertexAttribArrayARB(void) SGL_WEAK_REF;
extern void glDrawArrays(void) SGL_WEAK_REF;
extern void glDrawBuffer(void) SGL_WEAK_REF;
extern void glDrawBuffers(void) SGL_WEAK_REF;
extern void glDrawBuffersARB(void) SGL_WEAK_REF;
extern void glDrawBuffersATI(void) SGL_WEAK_REF;
extern void glDrawElements(void) SGL_WEAK_REF;
extern void glDrawPixels(void) SGL_WEAK_REF;
extern void glDrawRangeElements(void) SGL_WEAK_REF;
extern void glDrawRangeElementsEXT(void) SGL_WEAK_REF;
extern void glEdgeFlag(void) SGL_WEAK_REF;
extern void glEdgeFlagPointer(void) SGL_WEAK_REF;
extern void glEdgeFlagv(void) SGL_WEAK_REF;
extern void glEnable(void) SGL_WEAK_REF;
extern void glEnableClientState(void) SGL_WEAK_REF;
extern void glEnableVertexAttribArray(void) SGL_WEAK_REF;
extern void glEnableVertexAttribArrayARB(void) SGL_WEAK_REF;
extern void glEnd(void) SGL_WEAK_REF;
extern void glEndList(void) SGL_WEAK_REF;
extern void glEndQuery(void) SGL_WEAK_REF;
extern void glEndQueryARB(void) SGL_WEAK_REF;
extern void glEvalCoord1d(void) SGL_WEAK_REF;
extern void glEvalCoord1dv(void) SGL_WEAK_REF;
extern void glEvalCoord1f(void) SGL_WEAK_REF;
extern void glEvalCoord1fv(void) SGL_WEAK_REF;
extern void glEvalCoord2d(void) SGL_WEAK_REF;
extern void glEvalCoord2dv(void) SGL_WEAK_REF;
extern void glEvalCoord2f(void) SGL_WEAK_REF;
extern void glEvalCoord2fv(void) SGL_WEAK_REF;
extern void glEvalMesh1(void) SGL_WEAK_REF;
extern void glEvalMesh2(void) SGL_WEAK_REF;
extern void glEvalPoint1(void) SGL_WEAK_REF;
extern void glEvalPoint2(void) SGL_WEAK_REF;
extern void glFeedbackBuffer(void) SGL_WEAK_REF;
extern void glFinish(void) SGL_WEAK_REF;
extern void glFlush(void) SGL_WEAK_REF;
extern void glFogCoordPointer(void) SGL_WEAK_REF;
extern void glFogCoordPointerEXT(void) SGL_WEAK_REF;
extern void glFogCoordd(void) SGL_WEAK_REF;
extern void glFogCoorddEXT(void) SGL_WEAK_REF;
extern void glFogCoorddv(void) SGL_WEAK_REF;
extern void glFogCoorddvEXT(void) SGL_WEAK_REF;
extern void glFogCoordf(void) SGL_WEAK_REF;
extern void glFogCoordfEXT(void) SGL_WEAK_REF;
extern void glFogCoordfv(void) SGL_WEAK_REF;
extern void glFogCoordfvEXT(void) SGL_WEAK_REF;
extern void glFogf(void) SGL_WEAK_REF;
extern void glFogfv(void) SGL_WEAK_REF;
extern void glFogi(void) SGL_WEAK_REF;
extern void glFogiv(void) SGL_WEAK_REF;
extern void glFogx(void) SGL_WEAK_REF;
extern void glFogxOES(void) SGL_WEAK_REF;
extern void glFogxv(void) SGL_WEAK_REF;
extern void glFogxvOES(void) SGL_WEAK_REF;
extern void glFramebufferRenderbuffer(void) SGL_WEAK_REF;
extern void glFramebufferRenderbufferEXT(void) SGL_WEAK_REF;
extern void glFramebufferTexture1D(void) SGL_WEAK_REF;
extern void glFramebufferTexture1DEXT(void) SGL_WEAK_REF;
extern void glFramebufferTexture2D(void) SGL_WEAK_REF;
extern void glFramebufferTexture2DEXT(void) SGL_WEAK_REF;
extern void glFramebufferTexture3D(void) SGL_WEAK_REF;
extern void glFramebufferTexture3DEXT(void) SGL_WEAK_REF;
extern void glFramebufferTextureLayer(void) SGL_WEAK_REF;
extern void glFrontFace(void) SGL_WEAK_REF;
extern void glFrustum(void) SGL_WEAK_REF;
extern void glFrustumf(void) SGL_WEAK_REF;
extern void glFrustumfOES(void) SGL_WEAK_REF;
extern void glFrustumx(void) SGL_WEAK_REF;
extern void glFrustumxOES(void) SGL_WEAK_REF;
extern void glGenBuffers(void) SGL_WEAK_REF;
extern void glGenBuffersARB(void) SGL_WEAK_REF;
extern void glGenFramebuffers(void) SGL_WEAK_REF;
extern void glGenFramebuffersEXT(void) SGL_WEAK_REF;
extern void glGenLists(void) SGL_WEAK_REF;
extern void glGenQueries(void) SGL_WEAK_REF;
extern void glGenQueriesARB(void) SGL_WEAK_REF;
extern void glGenRenderbuffers(void) SGL_WEAK_REF;
extern void glGenRenderbuffersEXT(void) SGL_WEAK_REF;
extern void glGenTextures(void) SGL_WEAK_REF;
extern void glGenTexturesEXT(void) SGL_WEAK_REF;
extern void glGenerateMipmap(void) SGL_WEAK_REF;
extern void glGenerateMipmapEXT(void) SGL_WEAK_REF;
extern void glGetActiveAttrib(void) SGL_WEAK_REF;
extern void glGetActiveAttribARB(void) SGL_WEAK_REF;
extern void glGetActiveUniform(void) SGL_WEAK_REF;
extern void glGetActiveUniformARB(void) SGL_WEAK_REF;
extern void glGetAttachedObjectsARB(void) SGL_WEAK_REF;
extern void glGetAttachedShaders(void) SGL_WEAK_REF;
extern void glGetAttribLocation(void) SGL_WEAK_REF;
extern void glGetAttribLocationARB(void) SGL_WEAK_REF;
extern void glGetBooleanv(void) SGL_WEAK_REF;
extern void glGetBufferParameteriv(void) SGL_WEAK_REF;
extern void glGetBufferParameterivARB(void) SGL_WEAK_REF;
extern void glGetBufferPointerv(void) SGL_WEAK_REF;
extern void glGetBufferPointervARB(void) SGL_WEAK_REF;
extern void glGetBufferSubData(void) SGL_WEAK_REF;
extern void glGetBufferSubDataARB(void) SGL_WEAK_REF;
extern void glGetClipPlane(void) SGL_WEAK_REF;
extern void glGetClipPlanef(void) SGL_WEAK_REF;
extern void glGetClipPlanefOES(void) SGL_WEAK_REF;
extern void glGetClipPlanex(void) SGL_WEAK_REF;
extern void glGetClipPlanexOES(void) SGL_WEAK_REF;
extern void glGetColorTable(void) SGL_WEAK_REF;
extern void glGetColorTableParameterfv(void) SGL_WEAK_REF;
extern void glGetColorTableParameteriv(void) SGL_WEAK_REF;
extern void glGetCompressedTexImage(void) SGL_WEAK_REF;
extern void glGetCompressedTexImageARB(void) SGL_WEAK_REF;
extern void glGetConvolutionFilter(void) SGL_WEAK_REF;
extern void glGetConvolutionParameterfv(void) SGL_WEAK_REF;
extern void glGetConvolutionParameteriv(void) SGL_WEAK_REF;
extern void glGetDoublev(void) SGL_WEAK_REF;
extern void glGetError(void) SGL_WEAK_REF;
extern void glGetFixedv(void) SGL_WEAK_REF;
extern void glGetFixedvOES(void) SGL_WEAK_REF;
extern void glGetFloatv(void) SGL_WEAK_REF;
extern void glGetFramebufferAttachmentParameteriv(void) SGL_WEAK_REF;
extern void glGetFramebufferAttachmentParameterivEXT(void) SGL_WEAK_REF;
extern void glGetHandleARB(void) SGL_WEAK_REF;
extern void glGetHistogram(void) SGL_WEAK_REF;
extern void glGetHistogramParameterfv(void) SGL_WEAK_REF;
extern void glGetHistogramParameteriv(void) SGL_WEAK_REF;
extern void glGetInfoLogARB(void) SGL_WEAK_REF;
extern void glGetIntegerv(void) SGL_WEAK_REF;
extern void glGetLightfv(void) SGL_WEAK_REF;
extern void glGetLightiv(void) SGL_WEAK_REF;
extern void glGetLightxv(void) SGL_WEAK_REF;
extern void glGetLightxvOES(void) SGL_WEAK_REF;
extern void glGetMapdv(void) SGL_WEAK_REF;
extern void glGetMapfv(void) SGL_WEAK_REF;
extern void glGetMapiv(void) SGL_WEAK_REF;
extern void glGetMaterialfv(void) SGL_WEAK_REF;
extern void glGetMaterialiv(void) SGL_WEAK_REF;
extern void glGetMaterialxv(void) SGL_WEAK_REF;
extern void glGetMaterialxvOES(void) SGL_WEAK_REF;
extern void glGetMinmax(void) SGL_WEAK_REF;
extern void glGetMinmaxParameterfv(void) SGL_WEAK_REF;
extern void glGetMinmaxParameteriv(void) SGL_WEAK_REF;
extern void glGetObjectParameterfvARB(void) SGL_WEAK_REF;
extern void glGetObjectParameterivARB(void) SGL_WEAK_REF;
extern void glGetPixelMapfv(void) SGL_WEAK_REF;
extern void glGetPixelMapuiv(void) SGL_WEAK_REF;
extern void glGetPixelMapusv(void) SGL_WEAK_REF;
extern void glGetPointerv(void) SGL_WEAK_REF;
extern void glGetPolygonStipple(void) SGL_WEAK_REF;
extern void glGetProgramInfoLog(void) SGL_WEAK_REF;
extern void glGetProgramiv(void) SGL_WEAK_REF;
extern void glGetQueryObjectiv(void) SGL_WEAK_REF;
extern void glGetQueryObjectivARB(void) SGL_WEAK_REF;
extern void glGetQueryObjectuiv(void) SGL_WEAK_REF;
extern void glGetQueryObjectuivARB(void) SGL_WEAK_REF;
extern void glGetQueryiv(void) SGL_WEAK_REF;
extern void glGetQueryivARB(void) SGL_WEAK_REF;
extern void glGetRenderbufferParameteriv(void) SGL_WEAK_REF;
extern void glGetRenderbufferParameterivEXT(void) SGL_WEAK_REF;
extern void glGetSeparableFilter(void) SGL_WEAK_REF;
extern void glGetShaderInfoLog(void) SGL_WEAK_REF;
extern void glGetShaderPrecisionFormat(void) SGL_WEAK_REF;
extern void glGetShaderSource(void) SGL_WEAK_REF;
extern void glGetShaderSourceARB(void) SGL_WEAK_REF;
extern void glGetShaderiv(void) SGL_WEAK_REF;
extern void glGetString(void) SGL_WEAK_REF;
extern void glGetTexEnvfv(void) SGL_WEAK_REF;
extern void glGetTexEnviv(void) SGL_WEAK_REF;
extern void glGetTexEnvxv(void) SGL_WEAK_REF;
extern void glGetTexEnvxvOES(void) SGL_WEAK_REF;
extern void glGetTexGendv(void) SGL_WEAK_REF;
extern void glGetTexGenfv(void) SGL_WEAK_REF;
extern void glGetTexGeniv(void) SGL_WEAK_REF;
extern void glGetTexImage(void) SGL_WEAK_REF;
extern void glGetTexLevelParameterfv(void) SGL_WEAK_REF;
extern void glGetTexLevelParameteriv(void) SGL_WEAK_REF;
extern void glGetTexParameterfv(void) SGL_WEAK_REF;
extern void glGetTexParameteriv(void) SGL_WEAK_REF;
extern void glGetTexParameterxv(void) SGL_WEAK_REF;
extern void glGetTexParameterxvOES(void) SGL_WEAK_REF;
extern void glGetUniformLocation(void) SGL_WEAK_REF;
extern void glGetUniformLocationARB(void) SGL_WEAK_REF;
extern void glGetUniformfv(void) SGL_WEAK_REF;
extern void glGetUniformfvARB(void) SGL_WEAK_REF;
extern void glGetUniformiv(void) SGL_WEAK_REF;
extern void glGetUniformivARB(void) SGL_WEAK_REF;
extern void glGetVertexAttribPointerv(void) SGL_WEAK_REF;
extern void glGetVertexAttribPointervARB(void) SGL_WEAK_REF;
extern void glGetVertexAttribdv(void) SGL_WEAK_REF;
extern void glGetVertexAttribdvARB(void) SGL_WEAK_REF;
extern void glGetVertexAttribfv(void) SGL_WEAK_REF;
extern void glGetVertexAttribfvARB(void) SGL_WEAK_REF;
extern void glGetVertexAttribiv(void) SGL_WEAK_REF;
extern void glGetVertexAttribivARB(void) SGL_WEAK_REF;
extern void glHint(void) SGL_WEAK_REF;
extern void glHistogram(void) SGL_WEAK_REF;
extern void glIndexMask(void) SGL_WEAK_REF;
extern void glIndexPointer(void) SGL_WEAK_REF;
extern void glIndexd(void) SGL_WEAK_REF;
extern void glIndexdv(void) SGL_WEAK_REF;
extern void glIndexf(void) SGL_WEAK_REF;
extern void glIndexfv(void) SGL_WEAK_REF;
extern void glIndexi(void) SGL_WEAK_REF;
extern void glIndexiv(void) SGL_WEAK_REF;
extern void glIndexs(void) SGL_WEAK_REF;
extern void glIndexsv(void) SGL_WEAK_REF;
extern void glIndexub(void) SGL_WEAK_REF;
extern void glIndexubv(void) SGL_WEAK_REF;
extern void glInitNames(void) SGL_WEAK_REF;
extern void glInterleavedArrays(void) SGL_WEAK_REF;
extern void glIsBuffer(void) SGL_WEAK_REF;
extern void glIsBufferARB(void) SGL_WEAK_REF;
extern void glIsEnabled(void) SGL_WEAK_REF;
extern void glIsFramebuffer(void) SGL_WEAK_REF;
extern void glIsFramebufferEXT(void) SGL_WEAK_REF;
extern void glIsList(void) SGL_WEAK_REF;
extern void glIsProgram(void) SGL_WEAK_REF;
extern void glIsQuery(void) SGL_WEAK_REF;
extern void glIsQueryARB(void) SGL_WEAK_REF;
extern void glIsRenderbuffer(void) SGL_WEAK_REF;
extern void glIsRenderbufferEXT(void) SGL_WEAK_REF;
extern void glIsShader(void) SGL_WEAK_REF;
extern void glIsTexture(void) SGL_WEAK_REF;
extern void glIsTextureEXT(void) SGL_WEAK_REF;
extern void glLightModelf(void) SGL_WEAK_REF;
extern void glLightModelfv(void) SGL_WEAK_REF;
extern void glLightModeli(void) SGL_WEAK_REF;
extern void glLightModeliv(void) SGL_WEAK_REF;
extern void glLightModelx(void) SGL_WEAK_REF;
extern void glLightModelxOES(void) SGL_WEAK_REF;
extern void glLightModelxv(void) SGL_WEAK_REF;
extern void glLightModelxvOES(void) SGL_WEAK_REF;
extern void glLightf(void) SGL_WEAK_REF;
extern void glLightfv(void) SGL_WEAK_REF;
extern void glLighti(void) SGL_WEAK_REF;
extern void glLightiv(void) SGL_WEAK_REF;
extern void glLightx(void) SGL_WEAK_REF;
extern void glLightxOES(void) SGL_WEAK_REF;
extern void glLightxv(void) SGL_WEAK_REF;
extern void glLightxvOES(void) SGL_WEAK_REF;
extern void glLineStipple(void) SGL_WEAK_REF;
extern void glLineWidth(void) SGL_WEAK_REF;
extern void glLineWidthx(void) SGL_WEAK_REF;
extern void glLineWidthxOES(void) SGL_WEAK_REF;
extern void glLinkProgram(void) SGL_WEAK_REF;
extern void glLinkProgramARB(void) SGL_WEAK_REF;
extern void glListBase(void) SGL_WEAK_REF;
extern void glLoadIdentity(void) SGL_WEAK_REF;
extern void glLoadMatrixd(void) SGL_WEAK_REF;
extern void glLoadMatrixf(void) SGL_WEAK_REF;
extern void glLoadMatrixx(void) SGL_WEAK_REF;
extern void glLoadMatrixxOES(void) SGL_WEAK_REF;
extern void glLoadName(void) SGL_WEAK_REF;
extern void glLoadTransposeMatrixd(void) SGL_WEAK_REF;
extern void glLoadTransposeMatrixdARB(void) SGL_WEAK_REF;
extern void glLoadTransposeMatrixf(void) SGL_WEAK_REF;
extern void glLoadTransposeMatrixfARB(void) SGL_WEAK_REF;
extern void glLogicOp(void) SGL_WEAK_REF;
extern void glMap1d(void) SGL_WEAK_REF;
extern void glMap1f(void) SGL_WEAK_REF;
extern void glMap2d(void) SGL_WEAK_REF;
extern void glMap2f(void) SGL_WEAK_REF;
extern void glMapBuffer(void) SGL_WEAK_REF;
extern void glMapBufferARB(void) SGL_WEAK_REF;
extern void glMapGrid1d(void) SGL_WEAK_REF;
extern void glMapGrid1f(void) SGL_WEAK_REF;
extern void glMapGrid2d(void) SGL_WEAK_REF;
extern void glMapGrid2f(void) SGL_WEAK_REF;
extern void glMaterialf(void) SGL_WEAK_REF;
extern void glMaterialfv(void) SGL_WEAK_REF;
extern void glMateriali(void) SGL_WEAK_REF;
extern void glMaterialiv(void) SGL_WEAK_REF;
extern void glMaterialx(void) SGL_WEAK_REF;
extern void glMaterialxOES(void) SGL_WEAK_REF;
extern void glMaterialxv(void) SGL_WEAK_REF;
extern void glMaterialxvOES(void) SGL_WEAK_REF;
extern void glMatrixMode(void) SGL_WEAK_REF;
extern void glMinmax(void) SGL_WEAK_REF;
extern void glMultMatrixd(void) SGL_WEAK_REF;
extern void glMultMatrixf(void) SGL_WEAK_REF;
extern void glMultMatrixx(void) SGL_WEAK_REF;
extern void glMultMatrixxOES(void) SGL_WEAK_REF;
extern void glMultTransposeMatrixd(void) SGL_WEAK_REF;
extern void glMultTransposeMatrixdARB(void) SGL_WEAK_REF;
extern void glMultTransposeMatrixf(void) SGL_WEAK_REF;
extern void glMultTransposeMatrixfARB(void) SGL_WEAK_REF;
extern void glMultiDrawArrays(void) SGL_WEAK_REF;
extern void glMultiDrawArraysEXT(void) SGL_WEAK_REF;
extern void glMultiDrawElements(void) SGL_WEAK_REF;
extern void glMultiDrawElementsEXT(void) SGL_WEAK_REF;
extern void glMultiTexCoord1d(void) SGL_WEAK_REF;
extern void glMultiTexCoord1dARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1dv(void) SGL_WEAK_REF;
extern void glMultiTexCoord1dvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1f(void) SGL_WEAK_REF;
extern void glMultiTexCoord1fARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1fv(void) SGL_WEAK_REF;
extern void glMultiTexCoord1fvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1i(void) SGL_WEAK_REF;
extern void glMultiTexCoord1iARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1iv(void) SGL_WEAK_REF;
extern void glMultiTexCoord1ivARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1s(void) SGL_WEAK_REF;
extern void glMultiTexCoord1sARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord1sv(void) SGL_WEAK_REF;
extern void glMultiTexCoord1svARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2d(void) SGL_WEAK_REF;
extern void glMultiTexCoord2dARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2dv(void) SGL_WEAK_REF;
extern void glMultiTexCoord2dvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2f(void) SGL_WEAK_REF;
extern void glMultiTexCoord2fARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2fv(void) SGL_WEAK_REF;
extern void glMultiTexCoord2fvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2i(void) SGL_WEAK_REF;
extern void glMultiTexCoord2iARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2iv(void) SGL_WEAK_REF;
extern void glMultiTexCoord2ivARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2s(void) SGL_WEAK_REF;
extern void glMultiTexCoord2sARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord2sv(void) SGL_WEAK_REF;
extern void glMultiTexCoord2svARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3d(void) SGL_WEAK_REF;
extern void glMultiTexCoord3dARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3dv(void) SGL_WEAK_REF;
extern void glMultiTexCoord3dvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3f(void) SGL_WEAK_REF;
extern void glMultiTexCoord3fARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3fv(void) SGL_WEAK_REF;
extern void glMultiTexCoord3fvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3i(void) SGL_WEAK_REF;
extern void glMultiTexCoord3iARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3iv(void) SGL_WEAK_REF;
extern void glMultiTexCoord3ivARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3s(void) SGL_WEAK_REF;
extern void glMultiTexCoord3sARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord3sv(void) SGL_WEAK_REF;
extern void glMultiTexCoord3svARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4d(void) SGL_WEAK_REF;
extern void glMultiTexCoord4dARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4dv(void) SGL_WEAK_REF;
extern void glMultiTexCoord4dvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4f(void) SGL_WEAK_REF;
extern void glMultiTexCoord4fARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4fv(void) SGL_WEAK_REF;
extern void glMultiTexCoord4fvARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4i(void) SGL_WEAK_REF;
extern void glMultiTexCoord4iARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4iv(void) SGL_WEAK_REF;
extern void glMultiTexCoord4ivARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4s(void) SGL_WEAK_REF;
extern void glMultiTexCoord4sARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4sv(void) SGL_WEAK_REF;
extern void glMultiTexCoord4svARB(void) SGL_WEAK_REF;
extern void glMultiTexCoord4x(void) SGL_WEAK_REF;
extern void glMultiTexCoord4xOES(void) SGL_WEAK_REF;
extern void glNewList(void) SGL_WEAK_REF;
extern void glNormal3b(void) SGL_WEAK_REF;
extern void glNormal3bv(void) SGL_WEAK_REF;
extern void glNormal3d(void) SGL_WEAK_REF;
extern void glNormal3dv(void) SGL_WEAK_REF;
extern void glNormal3f(void) SGL_WEAK_REF;
extern void glNormal3fv(void) SGL_WEAK_REF;
extern void glNormal3i(void) SGL_WEAK_REF;
extern void glNormal3iv(void) SGL_WEAK_REF;
extern void glNormal3s(void) SGL_WEAK_REF;
extern void glNormal3sv(void) SGL_WEAK_REF;
extern void glNormal3x(void) SGL_WEAK_REF;
extern void glNormal3xOES(void) SGL_WEAK_REF;
extern void glNormalPointer(void) SGL_WEAK_REF;
extern void glOrtho(void) SGL_WEAK_REF;
extern void glOrthof(void) SGL_WEAK_REF;
extern void glOrthofOES(void) SGL_WEAK_REF;
extern void glOrthox(void) SGL_WEAK_REF;
extern void glOrthoxOES(void) SGL_WEAK_REF;
extern void glPassThrough(void) SGL_WEAK_REF;
extern void glPixelMapfv(void) SGL_WEAK_REF;
extern void glPixelMapuiv(void) SGL_WEAK_REF;
extern void glPixelMapusv(void) SGL_WEAK_REF;
extern void glPixelStoref(void) SGL_WEAK_REF;
extern void glPixelStorei(void) SGL_WEAK_REF;
extern void glPixelTransferf(void) SGL_WEAK_REF;
extern void glPixelTransferi(void) SGL_WEAK_REF;
extern void glPixelZoom(void) SGL_WEAK_REF;
extern void glPointParameterf(void) SGL_WEAK_REF;
extern void glPointParameterfARB(void) SGL_WEAK_REF;
extern void glPointParameterfEXT(void) SGL_WEAK_REF;
extern void glPointParameterfv(void) SGL_WEAK_REF;
extern void glPointParameterfvARB(void) SGL_WEAK_REF;
extern void glPointParameterfvEXT(void) SGL_WEAK_REF;
extern void glPointParameteri(void) SGL_WEAK_REF;
extern void glPointParameteriv(void) SGL_WEAK_REF;
extern void glPointParameterx(void) SGL_WEAK_REF;
extern void glPointParameterxOES(void) SGL_WEAK_REF;
extern void glPointParameterxv(void) SGL_WEAK_REF;
extern void glPointParameterxvOES(void) SGL_WEAK_REF;
extern void glPointSize(void) SGL_WEAK_REF;
extern void glPointSizePointerOES(void) SGL_WEAK_REF;
extern void glPointSizex(void) SGL_WEAK_REF;
extern void glPointSizexOES(void) SGL_WEAK_REF;
extern void glPolygonMode(void) SGL_WEAK_REF;
extern void glPolygonOffset(void) SGL_WEAK_REF;
extern void glPolygonOffsetx(void) SGL_WEAK_REF;
extern void glPolygonOffsetxOES(void) SGL_WEAK_REF;
extern void glPolygonStipple(void) SGL_WEAK_REF;
extern void glPopAttrib(void) SGL_WEAK_REF;
extern void glPopClientAttrib(void) SGL_WEAK_REF;
extern void glPopMatrix(void) SGL_WEAK_REF;
extern void glPopName(void) SGL_WEAK_REF;
extern void glPrioritizeTextures(void) SGL_WEAK_REF;
extern void glPrioritizeTexturesEXT(void) SGL_WEAK_REF;
extern void glPushAttrib(void) SGL_WEAK_REF;
extern void glPushClientAttrib(void) SGL_WEAK_REF;
extern void glPushMatrix(void) SGL_WEAK_REF;
extern void glPushName(void) SGL_WEAK_REF;
extern void glQueryMatrixxOES(void) SGL_WEAK_REF;
extern void glRasterPos2d(void) SGL_WEAK_REF;
extern void glRasterPos2dv(void) SGL_WEAK_REF;
extern void glRasterPos2f(void) SGL_WEAK_REF;
extern void glRasterPos2fv(void) SGL_WEAK_REF;
extern void glRasterPos2i(void) SGL_WEAK_REF;
extern void glRasterPos2iv(void) SGL_WEAK_REF;
extern void glRasterPos2s(void) SGL_WEAK_REF;
extern void glRasterPos2sv(void) SGL_WEAK_REF;
extern void glRasterPos3d(void) SGL_WEAK_REF;
extern void glRasterPos3dv(void) SGL_WEAK_REF;
extern void glRasterPos3f(void) SGL_WEAK_REF;
extern void glRasterPos3fv(void) SGL_WEAK_REF;
extern void glRasterPos3i(void) SGL_WEAK_REF;
extern void glRasterPos3iv(void) SGL_WEAK_REF;
extern void glRasterPos3s(void) SGL_WEAK_REF;
extern void glRasterPos3sv(void) SGL_WEAK_REF;
extern void glRasterPos4d(void) SGL_WEAK_REF;
extern void glRasterPos4dv(void) SGL_WEAK_REF;
extern void glRasterPos4f(void) SGL_WEAK_REF;
extern void glRasterPos4fv(void) SGL_WEAK_REF;
extern void glRasterPos4i(void) SGL_WEAK_REF;
extern void glRasterPos4iv(void) SGL_WEAK_REF;
extern void glRasterPos4s(void) SGL_WEAK_REF;
extern void glRasterPos4sv(void) SGL_WEAK_REF;
extern void glReadBuffer(void) SGL_WEAK_REF;
extern void glReadPixels(void) SGL_WEAK_REF;
extern void glRectd(void) SGL_WEAK_REF;
extern void glRectdv(void) SGL_WEAK_REF;
extern void glRectf(void) SGL_WEAK_REF;
extern void glRectfv(void) SGL_WEAK_REF;
extern void glRecti(void) SGL_WEAK_REF;
extern void glRectiv(void) SGL_WEAK_REF;
extern void glRects(void) SGL_WEAK_REF;
extern void glRectsv(void) SGL_WEAK_REF;
extern void glReleaseShaderCompiler(void) SGL_WEAK_REF;
extern void glRenderMode(void) SGL_WEAK_REF;
extern void glRenderbufferStorage(void) SGL_WEAK_REF;
extern void glRenderbufferStorageEXT(void) SGL_WEAK_REF;
extern void glRenderbufferStorageMultisample(void) SGL_WEAK_REF;
extern void glRenderbufferStorageMultisampleEXT(void) SGL_WEAK_REF;
extern void glResetHistogram(void) SGL_WEAK_REF;
extern void glResetMinmax(void) SGL_WEAK_REF;
extern void glRotated(void) SGL_WEAK_REF;
extern void glRotatef(void) SGL_WEAK_REF;
extern void glRotatex(void) SGL_WEAK_REF;
extern void glRotatexOES(void) SGL_WEAK_REF;
extern void glSampleCoverage(void) SGL_WEAK_REF;
extern void glSampleCoverageARB(void) SGL_WEAK_REF;
extern void glSampleCoveragex(void) SGL_WEAK_REF;
extern void glSampleCoveragexOES(void) SGL_WEAK_REF;
extern void glScaled(void) SGL_WEAK_REF;
extern void glScalef(void) SGL_WEAK_REF;
extern void glScalex(void) SGL_WEAK_REF;
extern void glScalexOES(void) SGL_WEAK_REF;
extern void glScissor(void) SGL_WEAK_REF;
extern void glSecondaryColor3b(void) SGL_WEAK_REF;
extern void glSecondaryColor3bEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3bv(void) SGL_WEAK_REF;
extern void glSecondaryColor3bvEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3d(void) SGL_WEAK_REF;
extern void glSecondaryColor3dEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3dv(void) SGL_WEAK_REF;
extern void glSecondaryColor3dvEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3f(void) SGL_WEAK_REF;
extern void glSecondaryColor3fEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3fv(void) SGL_WEAK_REF;
extern void glSecondaryColor3fvEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3i(void) SGL_WEAK_REF;
extern void glSecondaryColor3iEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3iv(void) SGL_WEAK_REF;
extern void glSecondaryColor3ivEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3s(void) SGL_WEAK_REF;
extern void glSecondaryColor3sEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3sv(void) SGL_WEAK_REF;
extern void glSecondaryColor3svEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3ub(void) SGL_WEAK_REF;
extern void glSecondaryColor3ubEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3ubv(void) SGL_WEAK_REF;
extern void glSecondaryColor3ubvEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3ui(void) SGL_WEAK_REF;
extern void glSecondaryColor3uiEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3uiv(void) SGL_WEAK_REF;
extern void glSecondaryColor3uivEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3us(void) SGL_WEAK_REF;
extern void glSecondaryColor3usEXT(void) SGL_WEAK_REF;
extern void glSecondaryColor3usv(void) SGL_WEAK_REF;
extern void glSecondaryColor3usvEXT(void) SGL_WEAK_REF;
extern void glSecondaryColorPointer(void) SGL_WEAK_REF;
extern void glSecondaryColorPointerEXT(void) SGL_WEAK_REF;
extern void glSelectBuffer(void) SGL_WEAK_REF;
extern void glSeparableFilter2D(void) SGL_WEAK_REF;
extern void glShadeModel(void) SGL_WEAK_REF;
extern void glShaderBinary(void) SGL_WEAK_REF;
extern void glShaderSource(void) SGL_WEAK_REF;
extern void glShaderSourceARB(void) SGL_WEAK_REF;
extern void glStencilFunc(void) SGL_WEAK_REF;
extern void glStencilFuncSeparate(void) SGL_WEAK_REF;
extern void glStencilFuncSeparateATI(void) SGL_WEAK_REF;
extern void glStencilMask(void) SGL_WEAK_REF;
extern void glStencilMaskSeparate(void) SGL_WEAK_REF;
extern void glStencilOp(void) SGL_WEAK_REF;
extern void glStencilOpSeparate(void) SGL_WEAK_REF;
extern void glStencilOpSeparateATI(void) SGL_WEAK_REF;
extern void glTexCoord1d(void) SGL_WEAK_REF;
extern void glTexCoord1dv(void) SGL_WEAK_REF;
extern void glTexCoord1f(void) SGL_WEAK_REF;
extern void glTexCoord1fv(void) SGL_WEAK_REF;
extern void glTexCoord1i(void) SGL_WEAK_REF;
extern void glTexCoord1iv(void) SGL_WEAK_REF;
extern void glTexCoord1s(void) SGL_WEAK_REF;
extern void glTexCoord1sv(void) SGL_WEAK_REF;
extern void glTexCoord2d(void) SGL_WEAK_REF;
extern void glTexCoord2dv(void) SGL_WEAK_REF;
extern void glTexCoord2f(void) SGL_WEAK_REF;
extern void glTexCoord2fv(void) SGL_WEAK_REF;
extern void glTexCoord2i(void) SGL_WEAK_REF;
extern void glTexCoord2iv(void) SGL_WEAK_REF;
extern void glTexCoord2s(void) SGL_WEAK_REF;
extern void glTexCoord2sv(void) SGL_WEAK_REF;
extern void glTexCoord3d(void) SGL_WEAK_REF;
extern void glTexCoord3dv(void) SGL_WEAK_REF;
extern void glTexCoord3f(void) SGL_WEAK_REF;
extern void glTexCoord3fv(void) SGL_WEAK_REF;
extern void glTexCoord3i(void) SGL_WEAK_REF;
extern void glTexCoord3iv(void) SGL_WEAK_REF;
extern void glTexCoord3s(void) SGL_WEAK_REF;
extern void glTexCoord3sv(void) SGL_WEAK_REF;
extern void glTexCoord4d(void) SGL_WEAK_REF;
extern void glTexCoord4dv(void) SGL_WEAK_REF;
extern void glTexCoord4f(void) SGL_WEAK_REF;
extern void glTexCoord4fv(void) SGL_WEAK_REF;
extern void glTexCoord4i(void) SGL_WEAK_REF;
extern void glTexCoord4iv(void) SGL_WEAK_REF;
extern void glTexCoord4s(void) SGL_WEAK_REF;
extern void glTexCoord4sv(void) SGL_WEAK_REF;
extern void glTexCoordPointer(void) SGL_WEAK_REF;
extern void glTexEnvf(void) SGL_WEAK_REF;
extern void glTexEnvfv(void) SGL_WEAK_REF;
extern void glTexEnvi(void) SGL_WEAK_REF;
extern void glTexEnviv(void) SGL_WEAK_REF;
extern void glTexEnvx(void) SGL_WEAK_REF;
extern void glTexEnvxOES(void) SGL_WEAK_REF;
extern void glTexEnvxv(void) SGL_WEAK_REF;
extern void glTexEnvxvOES(void) SGL_WEAK_REF;
extern void glTexGend(void) SGL_WEAK_REF;
extern void glTexGendv(void) SGL_WEAK_REF;
extern void glTexGenf(void) SGL_WEAK_REF;
extern void glTexGenfv(void) SGL_WEAK_REF;
extern void glTexGeni(void) SGL_WEAK_REF;
extern void glTexGeniv(void) SGL_WEAK_REF;
extern void glTexImage1D(void) SGL_WEAK_REF;
extern void glTexImage2D(void) SGL_WEAK_REF;
extern void glTexImage3D(void) SGL_WEAK_REF;
extern void glTexImage3DEXT(void) SGL_WEAK_REF;
extern void glTexParameterf(void) SGL_WEAK_REF;
extern void glTexParameterfv(void) SGL_WEAK_REF;
extern void glTexParameteri(void) SGL_WEAK_REF;
extern void glTexParameteriv(void) SGL_WEAK_REF;
extern void glTexParameterx(void) SGL_WEAK_REF;
extern void glTexParameterxOES(void) SGL_WEAK_REF;
extern void glTexParameterxv(void) SGL_WEAK_REF;
extern void glTexParameterxvOES(void) SGL_WEAK_REF;
extern void glTexSubImage1D(void) SGL_WEAK_REF;
extern void glTexSubImage1DEXT(void) SGL_WEAK_REF;
extern void glTexSubImage2D(void) SGL_WEAK_REF;
extern void glTexSubImage2DEXT(void) SGL_WEAK_REF;
extern void glTexSubImage3D(void) SGL_WEAK_REF;
extern void glTexSubImage3DEXT(void) SGL_WEAK_REF;
extern void glTranslated(void) SGL_WEAK_REF;
extern void glTranslatef(void) SGL_WEAK_REF;
extern void glTranslatex(void) SGL_WEAK_REF;
extern void glTranslatexOES(void) SGL_WEAK_REF;
extern void glUniform1f(void) SGL_WEAK_REF;
extern void glUniform1fARB(void) SGL_WEAK_REF;
extern void glUniform1fv(void) SGL_WEAK_REF;
extern void glUniform1fvARB(void) SGL_WEAK_REF;
extern void glUniform1i(void) SGL_WEAK_REF;
extern void glUniform1iARB(void) SGL_WEAK_REF;
extern void glUniform1iv(void) SGL_WEAK_REF;
extern void glUniform1ivARB(void) SGL_WEAK_REF;
extern void glUniform2f(void) SGL_WEAK_REF;
extern void glUniform2fARB(void) SGL_WEAK_REF;
extern void glUniform2fv(void) SGL_WEAK_REF;
extern void glUniform2fvARB(void) SGL_WEAK_REF;
extern void glUniform2i(void) SGL_WEAK_REF;
extern void glUniform2iARB(void) SGL_WEAK_REF;
extern void glUniform2iv(void) SGL_WEAK_REF;
extern void glUniform2ivARB(void) SGL_WEAK_REF;
extern void glUniform3f(void) SGL_WEAK_REF;
extern void glUniform3fARB(void) SGL_WEAK_REF;
extern void glUniform3fv(void) SGL_WEAK_REF;
extern void glUniform3fvARB(void) SGL_WEAK_REF;
extern void glUniform3i(void) SGL_WEAK_REF;
extern void glUniform3iARB(void) SGL_WEAK_REF;
extern void glUniform3iv(void) SGL_WEAK_REF;
extern void glUniform3ivARB(void) SGL_WEAK_REF;
extern void glUniform4f(void) SGL_WEAK_REF;
extern void glUniform4fARB(void) SGL_WEAK_REF;
extern void glUniform4fv(void) SGL_WEAK_REF;
extern void glUniform4fvARB(void) SGL_WEAK_REF;
extern void glUniform4i(void) SGL_WEAK_REF;
extern void glUniform4iARB(void) SGL_WEAK_REF;
extern void glUniform4iv(void) SGL_WEAK_REF;
extern void glUniform4ivARB(void) SGL_WEAK_REF;
extern void glUniformMatrix2fv(void) SGL_WEAK_REF;
extern void glUniformMatrix2fvARB(void) SGL_WEAK_REF;
extern void glUniformMatrix2x3fv(void) SGL_WEAK_REF;
extern void glUniformMatrix2x4fv(void) SGL_WEAK_REF;
extern void glUniformMatrix3fv(void) SGL_WEAK_REF;
extern void glUniformMatrix3fvARB(void) SGL_WEAK_REF;
extern void glUniformMatrix3x2fv(void) SGL_WEAK_REF;
extern void glUniformMatrix3x4fv(void) SGL_WEAK_REF;
extern void glUniformMatrix4fv(void) SGL_WEAK_REF;
extern void glUniformMatrix4fvARB(void) SGL_WEAK_REF;
extern void glUniformMatrix4x2fv(void) SGL_WEAK_REF;
extern void glUniformMatrix4x3fv(void) SGL_WEAK_REF;
extern void glUnmapBuffer(void) SGL_WEAK_REF;
extern void glUnmapBufferARB(void) SGL_WEAK_REF;
extern void glUseProgram(void) SGL_WEAK_REF;
extern void glUseProgramObjectARB(void) SGL_WEAK_REF;
extern void glValidateProgram(void) SGL_WEAK_REF;
extern void glValidateProgramARB(void) SGL_WEAK_REF;
extern void glVertex2d(void) SGL_WEAK_REF;
extern void glVertex2dv(void) SGL_WEAK_REF;
extern void glVertex2f(void) SGL_WEAK_REF;
extern void glVertex2fv(void) SGL_WEAK_REF;
extern void glVertex2i(void) SGL_WEAK_REF;
extern void glVertex2iv(void) SGL_WEAK_REF;
extern void glVertex2s(void) SGL_WEAK_REF;
extern void glVertex2sv(void) SGL_WEAK_REF;
extern void glVertex3d(void) SGL_WEAK_REF;
extern void glVertex3dv(void) SGL_WEAK_REF;
extern void glVertex3f(void) SGL_WEAK_REF;
extern void glVertex3fv(void) SGL_WEAK_REF;
extern void glVertex3i(void) SGL_WEAK_REF;
extern void glVertex3iv(void) SGL_WEAK_REF;
extern void glVertex3s(void) SGL_WEAK_REF;
extern void glVertex3sv(void) SGL_WEAK_REF;
extern void glVertex4d(void) SGL_WEAK_REF;
extern void glVertex4dv(void) SGL_WEAK_REF;
extern void glVertex4f(void) SGL_WEAK_REF;
extern void glVertex4fv(void) SGL_WEAK_REF;
extern void glVertex4i(void) SGL_WEAK_REF;
extern void glVertex4iv(void) SGL_WEAK_REF;
extern void glVertex4s(void) SGL_WEAK_REF;
extern void glVertex4sv(void) SGL_WEAK_REF;
extern void glVertexAttrib1d(void) SGL_WEAK_REF;
extern void glVertexAttrib1dARB(void) SGL_WEAK_REF;
extern void glVertexAttrib1dv(void) SGL_WEAK_REF;
extern void glVertexAttrib1dvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib1f(void) SGL_WEAK_REF;
extern void glVertexAttrib1fARB(void) SGL_WEAK_REF;
extern void glVertexAttrib1fv(void) SGL_WEAK_REF;
extern void glVertexAttrib1fvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib1s(void) SGL_WEAK_REF;
extern void glVertexAttrib1sARB(void) SGL_WEAK_REF;
extern void glVertexAttrib1sv(void) SGL_WEAK_REF;
extern void glVertexAttrib1svARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2d(void) SGL_WEAK_REF;
extern void glVertexAttrib2dARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2dv(void) SGL_WEAK_REF;
extern void glVertexAttrib2dvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2f(void) SGL_WEAK_REF;
extern void glVertexAttrib2fARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2fv(void) SGL_WEAK_REF;
extern void glVertexAttrib2fvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2s(void) SGL_WEAK_REF;
extern void glVertexAttrib2sARB(void) SGL_WEAK_REF;
extern void glVertexAttrib2sv(void) SGL_WEAK_REF;
extern void glVertexAttrib2svARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3d(void) SGL_WEAK_REF;
extern void glVertexAttrib3dARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3dv(void) SGL_WEAK_REF;
extern void glVertexAttrib3dvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3f(void) SGL_WEAK_REF;
extern void glVertexAttrib3fARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3fv(void) SGL_WEAK_REF;
extern void glVertexAttrib3fvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3s(void) SGL_WEAK_REF;
extern void glVertexAttrib3sARB(void) SGL_WEAK_REF;
extern void glVertexAttrib3sv(void) SGL_WEAK_REF;
extern void glVertexAttrib3svARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nbv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NbvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Niv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NivARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nsv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NsvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nub(void) SGL_WEAK_REF;
extern void glVertexAttrib4NubARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nubv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NubvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nuiv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NuivARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4Nusv(void) SGL_WEAK_REF;
extern void glVertexAttrib4NusvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4bv(void) SGL_WEAK_REF;
extern void glVertexAttrib4bvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4d(void) SGL_WEAK_REF;
extern void glVertexAttrib4dARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4dv(void) SGL_WEAK_REF;
extern void glVertexAttrib4dvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4f(void) SGL_WEAK_REF;
extern void glVertexAttrib4fARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4fv(void) SGL_WEAK_REF;
extern void glVertexAttrib4fvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4iv(void) SGL_WEAK_REF;
extern void glVertexAttrib4ivARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4s(void) SGL_WEAK_REF;
extern void glVertexAttrib4sARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4sv(void) SGL_WEAK_REF;
extern void glVertexAttrib4svARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4ubv(void) SGL_WEAK_REF;
extern void glVertexAttrib4ubvARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4uiv(void) SGL_WEAK_REF;
extern void glVertexAttrib4uivARB(void) SGL_WEAK_REF;
extern void glVertexAttrib4usv(void) SGL_WEAK_REF;
extern void glVertexAttrib4usvARB(void) SGL_WEAK_REF;
extern void glVertexAttribPointer(void) SGL_WEAK_REF;
extern void glVertexAttribPointerARB(void) SGL_WEAK_REF;
extern void glVertexPointer(void) SGL_WEAK_REF;
extern void glViewport(void) SGL_WEAK_REF;
extern void glWindowPos2d(void) SGL_WEAK_REF;
extern void glWindowPos2dARB(void) SGL_WEAK_REF;
extern void glWindowPos2dv(void) SGL_WEAK_REF;
extern void glWindowPos2dvARB(void) SGL_WEAK_REF;
extern void glWindowPos2f(void) SGL_WEAK_REF;
extern void glWindowPos2fARB(void) SGL_WEAK_REF;
extern void glWindowPos2fv(void) SGL_WEAK_REF;
extern void glWindowPos2fvARB(void) SGL_WEAK_REF;
extern void glWindowPos2i(void) SGL_WEAK_REF;
extern void glWindowPos2iARB(void) SGL_WEAK_REF;
extern void glWindowPos2iv(void) SGL_WEAK_REF;
extern void glWindowPos2ivARB(void) SGL_WEAK_REF;
extern void glWindowPos2s(void) SGL_WEAK_REF;
extern void glWindowPos2sARB(void) SGL_WEAK_REF;
extern void glWindowPos2sv(void) SGL_WEAK_REF;
extern void glWindowPos2svARB(void) SGL_WEAK_REF;
extern void glWindowPos3d(void) SGL_WEAK_REF;
extern void glWindowPos3dARB(void) SGL_WEAK_REF;
extern void glWindowPos3dv(void) SGL_WEAK_REF;
extern void glWindowPos3dvARB(void) SGL_WEAK_REF;
extern void glWindowPos3f(void) SGL_WEAK_REF;
extern void glWindowPos3fARB(void) SGL_WEAK_REF;
extern void glWindowPos3fv(void) SGL_WEAK_REF;
extern void glWindowPos3fvARB(void) SGL_WEAK_REF;
extern void glWindowPos3i(void) SGL_WEAK_REF;
extern void glWindowPos3iARB(void) SGL_WEAK_REF;
extern void glWindowPos3iv(void) SGL_WEAK_REF;
extern void glWindowPos3ivARB(void) SGL_WEAK_REF;
extern void glWindowPos3s(void) SGL_WEAK_REF;
extern void glWindowPos3sARB(void) SGL_WEAK_REF;
extern void glWindowPos3sv(void) SGL_WEAK_REF;
extern void glWindowPos3svARB(void) SGL_WEAK_REF;
extern void glXChooseFBConfig(void) SGL_WEAK_REF;
extern void glXChooseVisual(void) SGL_WEAK_REF;
extern void glXCopyContext(void) SGL_WEAK_REF;
extern void glXCreateContext(void) SGL_WEAK_REF;
extern void glXCreateContextAttribsARB(void) SGL_WEAK_REF;
extern void glXCreateGLXPixmap(void) SGL_WEAK_REF;
extern void glXCreateNewContext(void) SGL_WEAK_REF;
extern void glXCreatePbuffer(void) SGL_WEAK_REF;
extern void glXCreatePixmap(void) SGL_WEAK_REF;
extern void glXCreateWindow(void) SGL_WEAK_REF;
extern void glXDestroyContext(void) SGL_WEAK_REF;
extern void glXDestroyGLXPixmap(void) SGL_WEAK_REF;
extern void glXDestroyPbuffer(void) SGL_WEAK_REF;
extern void glXDestroyPixmap(void) SGL_WEAK_REF;
extern void glXDestroyWindow(void) SGL_WEAK_REF;
extern void glXGetClientString(void) SGL_WEAK_REF;
extern void glXGetConfig(void) SGL_WEAK_REF;
extern void glXGetCurrentContext(void) SGL_WEAK_REF;
extern void glXGetCurrentDisplay(void) SGL_WEAK_REF;
extern void glXGetCurrentDrawable(void) SGL_WEAK_REF;
extern void glXGetCurrentReadDrawable(void) SGL_WEAK_REF;
extern void glXGetFBConfigAttrib(void) SGL_WEAK_REF;
extern void glXGetFBConfigs(void) SGL_WEAK_REF;
extern void glXGetProcAddress(void) SGL_WEAK_REF;
extern void glXGetProcAddressARB(void) SGL_WEAK_REF;
extern void glXGetSelectedEvent(void) SGL_WEAK_REF;
extern void glXGetSwapIntervalMESA(void) SGL_WEAK_REF;
extern void glXGetVisualFromFBConfig(void) SGL_WEAK_REF;
extern void glXIsDirect(void) SGL_WEAK_REF;
extern void glXMakeContextCurrent(void) SGL_WEAK_REF;
extern void glXMakeCurrent(void) SGL_WEAK_REF;
extern void glXQueryContext(void) SGL_WEAK_REF;
extern void glXQueryDrawable(void) SGL_WEAK_REF;
extern void glXQueryExtension(void) SGL_WEAK_REF;
extern void glXQueryExtensionsString(void) SGL_WEAK_REF;
extern void glXQueryServerString(void) SGL_WEAK_REF;
extern void glXQueryVersion(void) SGL_WEAK_REF;
extern void glXSelectEvent(void) SGL_WEAK_REF;
extern void glXSwapBuffers(void) SGL_WEAK_REF;
extern void glXSwapIntervalEXT(void) SGL_WEAK_REF;
extern void glXSwapIntervalMESA(void) SGL_WEAK_REF;
extern void glXSwapIntervalSGI(void) SGL_WEAK_REF;
extern void glXUseXFont(void) SGL_WEAK_REF;
extern void glXWaitGL(void) SGL_WEAK_REF;
extern void glXWaitX(void) SGL_WEAK_REF;
extern void softglHiddenSurface(void) SGL_WEAK_REF;

struct sgl_proc {
    const char *name;
    void (*fn)(void);
    /* Extension name of a core function (glActiveTextureARB ->
     * glActiveTexture): used when softgl defines only the core one. */
    void (*core)(void);
};

/* Sorted by strcmp() for the binary search. */
static const struct sgl_proc sgl_procs[] = {
    {"OSMesaColorClamp", OSMesaColorClamp, NULL},
    {"OSMesaCreateContext", OSMesaCreateContext, NULL},
    {"OSMesaCreateContextAttribs", OSMesaCreateContextAttribs, NULL},
    {"OSMesaCreateContextExt", OSMesaCreateContextExt, NULL},
    {"OSMesaDestroyContext", OSMesaDestroyContext, NULL},
    {"OSMesaGetColorBuffer", OSMesaGetColorBuffer, NULL},
    {"OSMesaGetCurrentContext", OSMesaGetCurrentContext, NULL},
    {"OSMesaGetDepthBuffer", OSMesaGetDepthBuffer, NULL},
    {"OSMesaGetIntegerv", OSMesaGetIntegerv, NULL},
    {"OSMesaGetProcAddress", OSMesaGetProcAddress, NULL},
    {"OSMesaMakeCurrent", OSMesaMakeCurrent, NULL},
    {"OSMesaPixelStore", OSMesaPixelStore, NULL},
    {"OSMesaPostprocess", OSMesaPostprocess, NULL},
    {"glAccum", glAccum, NULL},
    {"glActiveStencilFaceEXT", glActiveStencilFaceEXT, NULL},
    {"glActiveTexture", glActiveTexture, NULL},
    {"glActiveTextureARB", glActiveTextureARB, glActiveTexture},
    {"glAlphaFunc", glAlphaFunc, NULL},
    {"glAlphaFuncx", glAlphaFuncx, NULL},
    {"glAlphaFuncxOES", glAlphaFuncxOES, glAlphaFuncx},
    {"glAreTexturesResident", glAreTexturesResident, NULL},
    {"glAreTexturesResidentEXT", glAreTexturesResidentEXT, NULL},
    {"glArrayElement", glArrayElement, NULL},
    {"glAttachObjectARB", glAttachObjectARB, glAttachShader},
    {"glAttachShader", glAttachShader, NULL},
    {"glBegin", glBegin, NULL},
    {"glBeginQuery", glBeginQuery, NULL},
    {"glBeginQueryARB", glBeginQueryARB, glBeginQuery},
    {"glBindAttribLocation", glBindAttribLocation, NULL},
    {"glBindAttribLocationARB", glBindAttribLocationARB, glBindAttribLocation},
    {"glBindBuffer", glBindBuffer, NULL},
    {"glBindBufferARB", glBindBufferARB, glBindBuffer},
    {"glBindFramebuffer", glBindFramebuffer, NULL},
    {"glBindFramebufferEXT", glBindFramebufferEXT, NULL},
    {"glBindRenderbuffer", glBindRenderbuffer, NULL},
    {"glBindRenderbufferEXT", glBindRenderbufferEXT, NULL},
    {"glBindTexture", glBindTexture, NULL},
    {"glBindTextureEXT", glBindTextureEXT, glBindTexture},
    {"glBitmap", glBitmap, NULL},
    {"glBlendColor", glBlendColor, NULL},
    {"glBlendColorEXT", glBlendColorEXT, glBlendColor},
    {"glBlendEquation", glBlendEquation, NULL},
    {"glBlendEquationEXT", glBlendEquationEXT, glBlendEquation},
    {"glBlendEquationSeparate", glBlendEquationSeparate, NULL},
    {"glBlendEquationSeparateEXT", glBlendEquationSeparateEXT, glBlendEquationSeparate},
    {"glBlendFunc", glBlendFunc, NULL},
    {"glBlendFuncSeparate", glBlendFuncSeparate, NULL},
    {"glBlendFuncSeparateEXT", glBlendFuncSeparateEXT, glBlendFuncSeparate},
    {"glBlitFramebuffer", glBlitFramebuffer, NULL},
    {"glBlitFramebufferEXT", glBlitFramebufferEXT, NULL},
    {"glBufferData", glBufferData, NULL},
    {"glBufferDataARB", glBufferDataARB, glBufferData},
    {"glBufferSubData", glBufferSubData, NULL},
    {"glBufferSubDataARB", glBufferSubDataARB, glBufferSubData},
    {"glCallList", glCallList, NULL},
    {"glCallLists", glCallLists, NULL},
    {"glCheckFramebufferStatus", glCheckFramebufferStatus, NULL},
    {"glCheckFramebufferStatusEXT", glCheckFramebufferStatusEXT, NULL},
    {"glClear", glClear, NULL},
    {"glClearAccum", glClearAccum, NULL},
    {"glClearColor", glClearColor, NULL},
    {"glClearColorx", glClearColorx, NULL},
    {"glClearColorxOES", glClearColorxOES, glClearColorx},
    {"glClearDepth", glClearDepth, NULL},
    {"glClearDepthf", glClearDepthf, NULL},
    {"glClearDepthfOES", glClearDepthfOES, glClearDepthf},
    {"glClearDepthx", glClearDepthx, NULL},
    {"glClearDepthxOES", glClearDepthxOES, glClearDepthx},
    {"glClearIndex", glClearIndex, NULL},
    {"glClearStencil", glClearStencil, NULL},
    {"glClientActiveTexture", glClientActiveTexture, NULL},
    {"glClientActiveTextureARB", glClientActiveTextureARB, glClientActiveTexture},
    {"glClipPlane", glClipPlane, NULL},
    {"glClipPlanef", glClipPlanef, NULL},
    {"glClipPlanefOES", glClipPlanefOES, glClipPlanef},
    {"glClipPlanex", glClipPlanex, NULL},
    {"glClipPlanexOES", glClipPlanexOES, glClipPlanex},
    {"glColor3b", glColor3b, NULL},
    {"glColor3bv", glColor3bv, NULL},
    {"glColor3d", glColor3d, NULL},
    {"glColor3dv", glColor3dv, NULL},
    {"glColor3f", glColor3f, NULL},
    {"glColor3fv", glColor3fv, NULL},
    {"glColor3i", glColor3i, NULL},
    {"glColor3iv", glColor3iv, NULL},
    {"glColor3s", glColor3s, NULL},
    {"glColor3sv", glColor3sv, NULL},
    {"glColor3ub", glColor3ub, NULL},
    {"glColor3ubv", glColor3ubv, NULL},
    {"glColor3ui", glColor3ui, NULL},
    {"glColor3uiv", glColor3uiv, NULL},
    {"glColor3us", glColor3us, NULL},
    {"glColor3usv", glColor3usv, NULL},
    {"glColor4b", glColor4b, NULL},
    {"glColor4bv", glColor4bv, NULL},
    {"glColor4d", glColor4d, NULL},
    {"glColor4dv", glColor4dv, NULL},
    {"glColor4f", glColor4f, NULL},
    {"glColor4fv", glColor4fv, NULL},
    {"glColor4i", glColor4i, NULL},
    {"glColor4iv", glColor4iv, NULL},
    {"glColor4s", glColor4s, NULL},
    {"glColor4sv", glColor4sv, NULL},
    {"glColor4ub", glColor4ub, NULL},
    {"glColor4ubv", glColor4ubv, NULL},
    {"glColor4ui", glColor4ui, NULL},
    {"glColor4uiv", glColor4uiv, NULL},
    {"glColor4us", glColor4us, NULL},
    {"glColor4usv", glColor4usv, NULL},
    {"glColor4x", glColor4x, NULL},
    {"glColor4xOES", glColor4xOES, glColor4x},
    {"glColorMask", glColorMask, NULL},
    {"glColorMaterial", glColorMaterial, NULL},
    {"glColorPointer", glColorPointer, NULL},
    {"glColorSubTable", glColorSubTable, NULL},
    {"glColorTable", glColorTable, NULL},
    {"glColorTableParameterfv", glColorTableParameterfv, NULL},
    {"glColorTableParameteriv", glColorTableParameteriv, NULL},
    {"glCompileShader", glCompileShader, NULL},
    {"glCompileShaderARB", glCompileShaderARB, glCompileShader},
    {"glCompressedTexImage1D", glCompressedTexImage1D, NULL},
    {"glCompressedTexImage1DARB", glCompressedTexImage1DARB, glCompressedTexImage1D},
    {"glCompressedTexImage2D", glCompressedTexImage2D, NULL},
    {"glCompressedTexImage2DARB", glCompressedTexImage2DARB, glCompressedTexImage2D},
    {"glCompressedTexImage3D", glCompressedTexImage3D, NULL},
    {"glCompressedTexImage3DARB", glCompressedTexImage3DARB, glCompressedTexImage3D},
    {"glCompressedTexSubImage1D", glCompressedTexSubImage1D, NULL},
    {"glCompressedTexSubImage1DARB", glCompressedTexSubImage1DARB, glCompressedTexSubImage1D},
    {"glCompressedTexSubImage2D", glCompressedTexSubImage2D, NULL},
    {"glCompressedTexSubImage2DARB", glCompressedTexSubImage2DARB, glCompressedTexSubImage2D},
    {"glCompressedTexSubImage3D", glCompressedTexSubImage3D, NULL},
    {"glCompressedTexSubImage3DARB", glCompressedTexSubImage3DARB, glCompressedTexSubImage3D},
    {"glConvolutionFilter1D", glConvolutionFilter1D, NULL},
    {"glConvolutionFilter2D", glConvolutionFilter2D, NULL},
    {"glConvolutionParameterf", glConvolutionParameterf, NULL},
    {"glConvolutionParameterfv", glConvolutionParameterfv, NULL},
    {"glConvolutionParameteri", glConvolutionParameteri, NULL},
    {"glConvolutionParameteriv", glConvolutionParameteriv, NULL},
    {"glCopyColorSubTable", glCopyColorSubTable, NULL},
    {"glCopyColorTable", glCopyColorTable, NULL},
    {"glCopyConvolutionFilter1D", glCopyConvolutionFilter1D, NULL},
    {"glCopyConvolutionFilter2D", glCopyConvolutionFilter2D, NULL},
    {"glCopyPixels", glCopyPixels, NULL},
    {"glCopyTexImage1D", glCopyTexImage1D, NULL},
    {"glCopyTexImage1DEXT", glCopyTexImage1DEXT, glCopyTexImage1D},
    {"glCopyTexImage2D", glCopyTexImage2D, NULL},
    {"glCopyTexImage2DEXT", glCopyTexImage2DEXT, glCopyTexImage2D},
    {"glCopyTexSubImage1D", glCopyTexSubImage1D, NULL},
    {"glCopyTexSubImage1DEXT", glCopyTexSubImage1DEXT, glCopyTexSubImage1D},
    {"glCopyTexSubImage2D", glCopyTexSubImage2D, NULL},
    {"glCopyTexSubImage2DEXT", glCopyTexSubImage2DEXT, glCopyTexSubImage2D},
    {"glCopyTexSubImage3D", glCopyTexSubImage3D, NULL},
    {"glCopyTexSubImage3DEXT", glCopyTexSubImage3DEXT, glCopyTexSubImage3D},
    {"glCreateProgram", glCreateProgram, NULL},
    {"glCreateProgramObjectARB", glCreateProgramObjectARB, glCreateProgram},
    {"glCreateShader", glCreateShader, NULL},
    {"glCreateShaderObjectARB", glCreateShaderObjectARB, glCreateShader},
    {"glCullFace", glCullFace, NULL},
    {"glDeleteBuffers", glDeleteBuffers, NULL},
    {"glDeleteBuffersARB", glDeleteBuffersARB, glDeleteBuffers},
    {"glDeleteFramebuffers", glDeleteFramebuffers, NULL},
    {"glDeleteFramebuffersEXT", glDeleteFramebuffersEXT, NULL},
    {"glDeleteLists", glDeleteLists, NULL},
    {"glDeleteObjectARB", glDeleteObjectARB, NULL},
    {"glDeleteProgram", glDeleteProgram, NULL},
    {"glDeleteQueries", glDeleteQueries, NULL},
    {"glDeleteQueriesARB", glDeleteQueriesARB, glDeleteQueries},
    {"glDeleteRenderbuffers", glDeleteRenderbuffers, NULL},
    {"glDeleteRenderbuffersEXT", glDeleteRenderbuffersEXT, NULL},
    {"glDeleteShader", glDeleteShader, NULL},
    {"glDeleteTextures", glDeleteTextures, NULL},
    {"glDeleteTexturesEXT", glDeleteTexturesEXT, NULL},
    {"glDepthFunc", glDepthFunc, NULL},
    {"glDepthMask", glDepthMask, NULL},
    {"glDepthRange", glDepthRange, NULL},
    {"glDepthRangef", glDepthRangef, NULL},
    {"glDepthRangefOES", glDepthRangefOES, glDepthRangef},
    {"glDepthRangex", glDepthRangex, NULL},
    {"glDepthRangexOES", glDepthRangexOES, glDepthRangex},
    {"glDetachObjectARB", glDetachObjectARB, glDetachShader},
    {"glDetachShader", glDetachShader, NULL},
    {"glDisable", glDisable, NULL},
    {"glDisableClientState", glDisableClientState, NULL},
    {"glDisableVertexAttribArray", glDisableVertexAttribArray, NULL},
    {"glDisableVertexAttribArrayARB", glDisableVertexAttribArrayARB, glDisableVertexAttribArray},
    {"glDrawArrays", glDrawArrays, NULL},
    {"glDrawBuffer", glDrawBuffer, NULL},
    {"glDrawBuffers", glDrawBuffers, NULL},
    {"glDrawBuffersARB", glDrawBuffersARB, glDrawBuffers},
    {"glDrawBuffersATI", glDrawBuffersATI, glDrawBuffers},
    {"glDrawElements", glDrawElements, NULL},
    {"glDrawPixels", glDrawPixels, NULL},
    {"glDrawRangeElements", glDrawRangeElements, NULL},
    {"glDrawRangeElementsEXT", glDrawRangeElementsEXT, glDrawRangeElements},
    {"glEdgeFlag", glEdgeFlag, NULL},
    {"glEdgeFlagPointer", glEdgeFlagPointer, NULL},
    {"glEdgeFlagv", glEdgeFlagv, NULL},
    {"glEnable", glEnable, NULL},
    {"glEnableClientState", glEnableClientState, NULL},
    {"glEnableVertexAttribArray", glEnableVertexAttribArray, NULL},
    {"glEnableVertexAttribArrayARB", glEnableVertexAttribArrayARB, glEnableVertexAttribArray},
    {"glEnd", glEnd, NULL},
    {"glEndList", glEndList, NULL},
    {"glEndQuery", glEndQuery, NULL},
    {"glEndQueryARB", glEndQueryARB, glEndQuery},
    {"glEvalCoord1d", glEvalCoord1d, NULL},
    {"glEvalCoord1dv", glEvalCoord1dv, NULL},
    {"glEvalCoord1f", glEvalCoord1f, NULL},
    {"glEvalCoord1fv", glEvalCoord1fv, NULL},
    {"glEvalCoord2d", glEvalCoord2d, NULL},
    {"glEvalCoord2dv", glEvalCoord2dv, NULL},
    {"glEvalCoord2f", glEvalCoord2f, NULL},
    {"glEvalCoord2fv", glEvalCoord2fv, NULL},
    {"glEvalMesh1", glEvalMesh1, NULL},
    {"glEvalMesh2", glEvalMesh2, NULL},
    {"glEvalPoint1", glEvalPoint1, NULL},
    {"glEvalPoint2", glEvalPoint2, NULL},
    {"glFeedbackBuffer", glFeedbackBuffer, NULL},
    {"glFinish", glFinish, NULL},
    {"glFlush", glFlush, NULL},
    {"glFogCoordPointer", glFogCoordPointer, NULL},
    {"glFogCoordPointerEXT", glFogCoordPointerEXT, glFogCoordPointer},
    {"glFogCoordd", glFogCoordd, NULL},
    {"glFogCoorddEXT", glFogCoorddEXT, glFogCoordd},
    {"glFogCoorddv", glFogCoorddv, NULL},
    {"glFogCoorddvEXT", glFogCoorddvEXT, glFogCoorddv},
    {"glFogCoordf", glFogCoordf, NULL},
    {"glFogCoordfEXT", glFogCoordfEXT, glFogCoordf},
    {"glFogCoordfv", glFogCoordfv, NULL},
    {"glFogCoordfvEXT", glFogCoordfvEXT, glFogCoordfv},
    {"glFogf", glFogf, NULL},
    {"glFogfv", glFogfv, NULL},
    {"glFogi", glFogi, NULL},
    {"glFogiv", glFogiv, NULL},
    {"glFogx", glFogx, NULL},
    {"glFogxOES", glFogxOES, glFogx},
    {"glFogxv", glFogxv, NULL},
    {"glFogxvOES", glFogxvOES, glFogxv},
    {"glFramebufferRenderbuffer", glFramebufferRenderbuffer, NULL},
    {"glFramebufferRenderbufferEXT", glFramebufferRenderbufferEXT, NULL},
    {"glFramebufferTexture1D", glFramebufferTexture1D, NULL},
    {"glFramebufferTexture1DEXT", glFramebufferTexture1DEXT, NULL},
    {"glFramebufferTexture2D", glFramebufferTexture2D, NULL},
    {"glFramebufferTexture2DEXT", glFramebufferTexture2DEXT, NULL},
    {"glFramebufferTexture3D", glFramebufferTexture3D, NULL},
    {"glFramebufferTexture3DEXT", glFramebufferTexture3DEXT, NULL},
    {"glFramebufferTextureLayer", glFramebufferTextureLayer, NULL},
    {"glFrontFace", glFrontFace, NULL},
    {"glFrustum", glFrustum, NULL},
    {"glFrustumf", glFrustumf, NULL},
    {"glFrustumfOES", glFrustumfOES, glFrustumf},
    {"glFrustumx", glFrustumx, NULL},
    {"glFrustumxOES", glFrustumxOES, glFrustumx},
    {"glGenBuffers", glGenBuffers, NULL},
    {"glGenBuffersARB", glGenBuffersARB, glGenBuffers},
    {"glGenFramebuffers", glGenFramebuffers, NULL},
    {"glGenFramebuffersEXT", glGenFramebuffersEXT, NULL},
    {"glGenLists", glGenLists, NULL},
    {"glGenQueries", glGenQueries, NULL},
    {"glGenQueriesARB", glGenQueriesARB, glGenQueries},
    {"glGenRenderbuffers", glGenRenderbuffers, NULL},
    {"glGenRenderbuffersEXT", glGenRenderbuffersEXT, NULL},
    {"glGenTextures", glGenTextures, NULL},
    {"glGenTexturesEXT", glGenTexturesEXT, NULL},
    {"glGenerateMipmap", glGenerateMipmap, NULL},
    {"glGenerateMipmapEXT", glGenerateMipmapEXT, NULL},
    {"glGetActiveAttrib", glGetActiveAttrib, NULL},
    {"glGetActiveAttribARB", glGetActiveAttribARB, glGetActiveAttrib},
    {"glGetActiveUniform", glGetActiveUniform, NULL},
    {"glGetActiveUniformARB", glGetActiveUniformARB, glGetActiveUniform},
    {"glGetAttachedObjectsARB", glGetAttachedObjectsARB, NULL},
    {"glGetAttachedShaders", glGetAttachedShaders, NULL},
    {"glGetAttribLocation", glGetAttribLocation, NULL},
    {"glGetAttribLocationARB", glGetAttribLocationARB, glGetAttribLocation},
    {"glGetBooleanv", glGetBooleanv, NULL},
    {"glGetBufferParameteriv", glGetBufferParameteriv, NULL},
    {"glGetBufferParameterivARB", glGetBufferParameterivARB, glGetBufferParameteriv},
    {"glGetBufferPointerv", glGetBufferPointerv, NULL},
    {"glGetBufferPointervARB", glGetBufferPointervARB, glGetBufferPointerv},
    {"glGetBufferSubData", glGetBufferSubData, NULL},
    {"glGetBufferSubDataARB", glGetBufferSubDataARB, glGetBufferSubData},
    {"glGetClipPlane", glGetClipPlane, NULL},
    {"glGetClipPlanef", glGetClipPlanef, NULL},
    {"glGetClipPlanefOES", glGetClipPlanefOES, glGetClipPlanef},
    {"glGetClipPlanex", glGetClipPlanex, NULL},
    {"glGetClipPlanexOES", glGetClipPlanexOES, glGetClipPlanex},
    {"glGetColorTable", glGetColorTable, NULL},
    {"glGetColorTableParameterfv", glGetColorTableParameterfv, NULL},
    {"glGetColorTableParameteriv", glGetColorTableParameteriv, NULL},
    {"glGetCompressedTexImage", glGetCompressedTexImage, NULL},
    {"glGetCompressedTexImageARB", glGetCompressedTexImageARB, glGetCompressedTexImage},
    {"glGetConvolutionFilter", glGetConvolutionFilter, NULL},
    {"glGetConvolutionParameterfv", glGetConvolutionParameterfv, NULL},
    {"glGetConvolutionParameteriv", glGetConvolutionParameteriv, NULL},
    {"glGetDoublev", glGetDoublev, NULL},
    {"glGetError", glGetError, NULL},
    {"glGetFixedv", glGetFixedv, NULL},
    {"glGetFixedvOES", glGetFixedvOES, glGetFixedv},
    {"glGetFloatv", glGetFloatv, NULL},
    {"glGetFramebufferAttachmentParameteriv", glGetFramebufferAttachmentParameteriv, NULL},
    {"glGetFramebufferAttachmentParameterivEXT", glGetFramebufferAttachmentParameterivEXT, NULL},
    {"glGetHandleARB", glGetHandleARB, NULL},
    {"glGetHistogram", glGetHistogram, NULL},
    {"glGetHistogramParameterfv", glGetHistogramParameterfv, NULL},
    {"glGetHistogramParameteriv", glGetHistogramParameteriv, NULL},
    {"glGetInfoLogARB", glGetInfoLogARB, NULL},
    {"glGetIntegerv", glGetIntegerv, NULL},
    {"glGetLightfv", glGetLightfv, NULL},
    {"glGetLightiv", glGetLightiv, NULL},
    {"glGetLightxv", glGetLightxv, NULL},
    {"glGetLightxvOES", glGetLightxvOES, glGetLightxv},
    {"glGetMapdv", glGetMapdv, NULL},
    {"glGetMapfv", glGetMapfv, NULL},
    {"glGetMapiv", glGetMapiv, NULL},
    {"glGetMaterialfv", glGetMaterialfv, NULL},
    {"glGetMaterialiv", glGetMaterialiv, NULL},
    {"glGetMaterialxv", glGetMaterialxv, NULL},
    {"glGetMaterialxvOES", glGetMaterialxvOES, glGetMaterialxv},
    {"glGetMinmax", glGetMinmax, NULL},
    {"glGetMinmaxParameterfv", glGetMinmaxParameterfv, NULL},
    {"glGetMinmaxParameteriv", glGetMinmaxParameteriv, NULL},
    {"glGetObjectParameterfvARB", glGetObjectParameterfvARB, NULL},
    {"glGetObjectParameterivARB", glGetObjectParameterivARB, NULL},
    {"glGetPixelMapfv", glGetPixelMapfv, NULL},
    {"glGetPixelMapuiv", glGetPixelMapuiv, NULL},
    {"glGetPixelMapusv", glGetPixelMapusv, NULL},
    {"glGetPointerv", glGetPointerv, NULL},
    {"glGetPolygonStipple", glGetPolygonStipple, NULL},
    {"glGetProgramInfoLog", glGetProgramInfoLog, NULL},
    {"glGetProgramiv", glGetProgramiv, NULL},
    {"glGetQueryObjectiv", glGetQueryObjectiv, NULL},
    {"glGetQueryObjectivARB", glGetQueryObjectivARB, glGetQueryObjectiv},
    {"glGetQueryObjectuiv", glGetQueryObjectuiv, NULL},
    {"glGetQueryObjectuivARB", glGetQueryObjectuivARB, glGetQueryObjectuiv},
    {"glGetQueryiv", glGetQueryiv, NULL},
    {"glGetQueryivARB", glGetQueryivARB, glGetQueryiv},
    {"glGetRenderbufferParameteriv", glGetRenderbufferParameteriv, NULL},
    {"glGetRenderbufferParameterivEXT", glGetRenderbufferParameterivEXT, NULL},
    {"glGetSeparableFilter", glGetSeparableFilter, NULL},
    {"glGetShaderInfoLog", glGetShaderInfoLog, NULL},
    {"glGetShaderPrecisionFormat", glGetShaderPrecisionFormat, NULL},
    {"glGetShaderSource", glGetShaderSource, NULL},
    {"glGetShaderSourceARB", glGetShaderSourceARB, glGetShaderSource},
    {"glGetShaderiv", glGetShaderiv, NULL},
    {"glGetString", glGetString, NULL},
    {"glGetTexEnvfv", glGetTexEnvfv, NULL},
    {"glGetTexEnviv", glGetTexEnviv, NULL},
    {"glGetTexEnvxv", glGetTexEnvxv, NULL},
    {"glGetTexEnvxvOES", glGetTexEnvxvOES, glGetTexEnvxv},
    {"glGetTexGendv", glGetTexGendv, NULL},
    {"glGetTexGenfv", glGetTexGenfv, NULL},
    {"glGetTexGeniv", glGetTexGeniv, NULL},
    {"glGetTexImage", glGetTexImage, NULL},
    {"glGetTexLevelParameterfv", glGetTexLevelParameterfv, NULL},
    {"glGetTexLevelParameteriv", glGetTexLevelParameteriv, NULL},
    {"glGetTexParameterfv", glGetTexParameterfv, NULL},
    {"glGetTexParameteriv", glGetTexParameteriv, NULL},
    {"glGetTexParameterxv", glGetTexParameterxv, NULL},
    {"glGetTexParameterxvOES", glGetTexParameterxvOES, glGetTexParameterxv},
    {"glGetUniformLocation", glGetUniformLocation, NULL},
    {"glGetUniformLocationARB", glGetUniformLocationARB, glGetUniformLocation},
    {"glGetUniformfv", glGetUniformfv, NULL},
    {"glGetUniformfvARB", glGetUniformfvARB, glGetUniformfv},
    {"glGetUniformiv", glGetUniformiv, NULL},
    {"glGetUniformivARB", glGetUniformivARB, glGetUniformiv},
    {"glGetVertexAttribPointerv", glGetVertexAttribPointerv, NULL},
    {"glGetVertexAttribPointervARB", glGetVertexAttribPointervARB, glGetVertexAttribPointerv},
    {"glGetVertexAttribdv", glGetVertexAttribdv, NULL},
    {"glGetVertexAttribdvARB", glGetVertexAttribdvARB, glGetVertexAttribdv},
    {"glGetVertexAttribfv", glGetVertexAttribfv, NULL},
    {"glGetVertexAttribfvARB", glGetVertexAttribfvARB, glGetVertexAttribfv},
    {"glGetVertexAttribiv", glGetVertexAttribiv, NULL},
    {"glGetVertexAttribivARB", glGetVertexAttribivARB, glGetVertexAttribiv},
    {"glHint", glHint, NULL},
    {"glHistogram", glHistogram, NULL},
    {"glIndexMask", glIndexMask, NULL},
    {"glIndexPointer", glIndexPointer, NULL},
    {"glIndexd", glIndexd, NULL},
    {"glIndexdv", glIndexdv, NULL},
    {"glIndexf", glIndexf, NULL},
    {"glIndexfv", glIndexfv, NULL},
    {"glIndexi", glIndexi, NULL},
    {"glIndexiv", glIndexiv, NULL},
    {"glIndexs", glIndexs, NULL},
    {"glIndexsv", glIndexsv, NULL},
    {"glIndexub", glIndexub, NULL},
    {"glIndexubv", glIndexubv, NULL},
    {"glInitNames", glInitNames, NULL},
    {"glInterleavedArrays", glInterleavedArrays, NULL},
    {"glIsBuffer", glIsBuffer, NULL},
    {"glIsBufferARB", glIsBufferARB, glIsBuffer},
    {"glIsEnabled", glIsEnabled, NULL},
    {"glIsFramebuffer", glIsFramebuffer, NULL},
    {"glIsFramebufferEXT", glIsFramebufferEXT, NULL},
    {"glIsList", glIsList, NULL},
    {"glIsProgram", glIsProgram, NULL},
    {"glIsQuery", glIsQuery, NULL},
    {"glIsQueryARB", glIsQueryARB, glIsQuery},
    {"glIsRenderbuffer", glIsRenderbuffer, NULL},
    {"glIsRenderbufferEXT", glIsRenderbufferEXT, NULL},
    {"glIsShader", glIsShader, NULL},
    {"glIsTexture", glIsTexture, NULL},
    {"glIsTextureEXT", glIsTextureEXT, NULL},
    {"glLightModelf", glLightModelf, NULL},
    {"glLightModelfv", glLightModelfv, NULL},
    {"glLightModeli", glLightModeli, NULL},
    {"glLightModeliv", glLightModeliv, NULL},
    {"glLightModelx", glLightModelx, NULL},
    {"glLightModelxOES", glLightModelxOES, glLightModelx},
    {"glLightModelxv", glLightModelxv, NULL},
    {"glLightModelxvOES", glLightModelxvOES, glLightModelxv},
    {"glLightf", glLightf, NULL},
    {"glLightfv", glLightfv, NULL},
    {"glLighti", glLighti, NULL},
    {"glLightiv", glLightiv, NULL},
    {"glLightx", glLightx, NULL},
    {"glLightxOES", glLightxOES, glLightx},
    {"glLightxv", glLightxv, NULL},
    {"glLightxvOES", glLightxvOES, glLightxv},
    {"glLineStipple", glLineStipple, NULL},
    {"glLineWidth", glLineWidth, NULL},
    {"glLineWidthx", glLineWidthx, NULL},
    {"glLineWidthxOES", glLineWidthxOES, glLineWidthx},
    {"glLinkProgram", glLinkProgram, NULL},
    {"glLinkProgramARB", glLinkProgramARB, glLinkProgram},
    {"glListBase", glListBase, NULL},
    {"glLoadIdentity", glLoadIdentity, NULL},
    {"glLoadMatrixd", glLoadMatrixd, NULL},
    {"glLoadMatrixf", glLoadMatrixf, NULL},
    {"glLoadMatrixx", glLoadMatrixx, NULL},
    {"glLoadMatrixxOES", glLoadMatrixxOES, glLoadMatrixx},
    {"glLoadName", glLoadName, NULL},
    {"glLoadTransposeMatrixd", glLoadTransposeMatrixd, NULL},
    {"glLoadTransposeMatrixdARB", glLoadTransposeMatrixdARB, glLoadTransposeMatrixd},
    {"glLoadTransposeMatrixf", glLoadTransposeMatrixf, NULL},
    {"glLoadTransposeMatrixfARB", glLoadTransposeMatrixfARB, glLoadTransposeMatrixf},
    {"glLogicOp", glLogicOp, NULL},
    {"glMap1d", glMap1d, NULL},
    {"glMap1f", glMap1f, NULL},
    {"glMap2d", glMap2d, NULL},
    {"glMap2f", glMap2f, NULL},
    {"glMapBuffer", glMapBuffer, NULL},
    {"glMapBufferARB", glMapBufferARB, glMapBuffer},
    {"glMapGrid1d", glMapGrid1d, NULL},
    {"glMapGrid1f", glMapGrid1f, NULL},
    {"glMapGrid2d", glMapGrid2d, NULL},
    {"glMapGrid2f", glMapGrid2f, NULL},
    {"glMaterialf", glMaterialf, NULL},
    {"glMaterialfv", glMaterialfv, NULL},
    {"glMateriali", glMateriali, NULL},
    {"glMaterialiv", glMaterialiv, NULL},
    {"glMaterialx", glMaterialx, NULL},
    {"glMaterialxOES", glMaterialxOES, glMaterialx},
    {"glMaterialxv", glMaterialxv, NULL},
    {"glMaterialxvOES", glMaterialxvOES, glMaterialxv},
    {"glMatrixMode", glMatrixMode, NULL},
    {"glMinmax", glMinmax, NULL},
    {"glMultMatrixd", glMultMatrixd, NULL},
    {"glMultMatrixf", glMultMatrixf, NULL},
    {"glMultMatrixx", glMultMatrixx, NULL},
    {"glMultMatrixxOES", glMultMatrixxOES, glMultMatrixx},
    {"glMultTransposeMatrixd", glMultTransposeMatrixd, NULL},
    {"glMultTransposeMatrixdARB", glMultTransposeMatrixdARB, glMultTransposeMatrixd},
    {"glMultTransposeMatrixf", glMultTransposeMatrixf, NULL},
    {"glMultTransposeMatrixfARB", glMultTransposeMatrixfARB, glMultTransposeMatrixf},
    {"glMultiDrawArrays", glMultiDrawArrays, NULL},
    {"glMultiDrawArraysEXT", glMultiDrawArraysEXT, glMultiDrawArrays},
    {"glMultiDrawElements", glMultiDrawElements, NULL},
    {"glMultiDrawElementsEXT", glMultiDrawElementsEXT, glMultiDrawElements},
    {"glMultiTexCoord1d", glMultiTexCoord1d, NULL},
    {"glMultiTexCoord1dARB", glMultiTexCoord1dARB, glMultiTexCoord1d},
    {"glMultiTexCoord1dv", glMultiTexCoord1dv, NULL},
    {"glMultiTexCoord1dvARB", glMultiTexCoord1dvARB, glMultiTexCoord1dv},
    {"glMultiTexCoord1f", glMultiTexCoord1f, NULL},
    {"glMultiTexCoord1fARB", glMultiTexCoord1fARB, glMultiTexCoord1f},
    {"glMultiTexCoord1fv", glMultiTexCoord1fv, NULL},
    {"glMultiTexCoord1fvARB", glMultiTexCoord1fvARB, glMultiTexCoord1fv},
    {"glMultiTexCoord1i", glMultiTexCoord1i, NULL},
    {"glMultiTexCoord1iARB", glMultiTexCoord1iARB, glMultiTexCoord1i},
    {"glMultiTexCoord1iv", glMultiTexCoord1iv, NULL},
    {"glMultiTexCoord1ivARB", glMultiTexCoord1ivARB, glMultiTexCoord1iv},
    {"glMultiTexCoord1s", glMultiTexCoord1s, NULL},
    {"glMultiTexCoord1sARB", glMultiTexCoord1sARB, glMultiTexCoord1s},
    {"glMultiTexCoord1sv", glMultiTexCoord1sv, NULL},
    {"glMultiTexCoord1svARB", glMultiTexCoord1svARB, glMultiTexCoord1sv},
    {"glMultiTexCoord2d", glMultiTexCoord2d, NULL},
    {"glMultiTexCoord2dARB", glMultiTexCoord2dARB, glMultiTexCoord2d},
    {"glMultiTexCoord2dv", glMultiTexCoord2dv, NULL},
    {"glMultiTexCoord2dvARB", glMultiTexCoord2dvARB, glMultiTexCoord2dv},
    {"glMultiTexCoord2f", glMultiTexCoord2f, NULL},
    {"glMultiTexCoord2fARB", glMultiTexCoord2fARB, glMultiTexCoord2f},
    {"glMultiTexCoord2fv", glMultiTexCoord2fv, NULL},
    {"glMultiTexCoord2fvARB", glMultiTexCoord2fvARB, glMultiTexCoord2fv},
    {"glMultiTexCoord2i", glMultiTexCoord2i, NULL},
    {"glMultiTexCoord2iARB", glMultiTexCoord2iARB, glMultiTexCoord2i},
    {"glMultiTexCoord2iv", glMultiTexCoord2iv, NULL},
    {"glMultiTexCoord2ivARB", glMultiTexCoord2ivARB, glMultiTexCoord2iv},
    {"glMultiTexCoord2s", glMultiTexCoord2s, NULL},
    {"glMultiTexCoord2sARB", glMultiTexCoord2sARB, glMultiTexCoord2s},
    {"glMultiTexCoord2sv", glMultiTexCoord2sv, NULL},
    {"glMultiTexCoord2svARB", glMultiTexCoord2svARB, glMultiTexCoord2sv},
    {"glMultiTexCoord3d", glMultiTexCoord3d, NULL},
    {"glMultiTexCoord3dARB", glMultiTexCoord3dARB, glMultiTexCoord3d},
    {"glMultiTexCoord3dv", glMultiTexCoord3dv, NULL},
    {"glMultiTexCoord3dvARB", glMultiTexCoord3dvARB, glMultiTexCoord3dv},
    {"glMultiTexCoord3f", glMultiTexCoord3f, NULL},
    {"glMultiTexCoord3fARB", glMultiTexCoord3fARB, glMultiTexCoord3f},
    {"glMultiTexCoord3fv", glMultiTexCoord3fv, NULL},
    {"glMultiTexCoord3fvARB", glMultiTexCoord3fvARB, glMultiTexCoord3fv},
    {"glMultiTexCoord3i", glMultiTexCoord3i, NULL},
    {"glMultiTexCoord3iARB", glMultiTexCoord3iARB, glMultiTexCoord3i},
    {"glMultiTexCoord3iv", glMultiTexCoord3iv, NULL},
    {"glMultiTexCoord3ivARB", glMultiTexCoord3ivARB, glMultiTexCoord3iv},
    {"glMultiTexCoord3s", glMultiTexCoord3s, NULL},
    {"glMultiTexCoord3sARB", glMultiTexCoord3sARB, glMultiTexCoord3s},
    {"glMultiTexCoord3sv", glMultiTexCoord3sv, NULL},
    {"glMultiTexCoord3svARB", glMultiTexCoord3svARB, glMultiTexCoord3sv},
    {"glMultiTexCoord4d", glMultiTexCoord4d, NULL},
    {"glMultiTexCoord4dARB", glMultiTexCoord4dARB, glMultiTexCoord4d},
    {"glMultiTexCoord4dv", glMultiTexCoord4dv, NULL},
    {"glMultiTexCoord4dvARB", glMultiTexCoord4dvARB, glMultiTexCoord4dv},
    {"glMultiTexCoord4f", glMultiTexCoord4f, NULL},
    {"glMultiTexCoord4fARB", glMultiTexCoord4fARB, glMultiTexCoord4f},
    {"glMultiTexCoord4fv", glMultiTexCoord4fv, NULL},
    {"glMultiTexCoord4fvARB", glMultiTexCoord4fvARB, glMultiTexCoord4fv},
    {"glMultiTexCoord4i", glMultiTexCoord4i, NULL},
    {"glMultiTexCoord4iARB", glMultiTexCoord4iARB, glMultiTexCoord4i},
    {"glMultiTexCoord4iv", glMultiTexCoord4iv, NULL},
    {"glMultiTexCoord4ivARB", glMultiTexCoord4ivARB, glMultiTexCoord4iv},
    {"glMultiTexCoord4s", glMultiTexCoord4s, NULL},
    {"glMultiTexCoord4sARB", glMultiTexCoord4sARB, glMultiTexCoord4s},
    {"glMultiTexCoord4sv", glMultiTexCoord4sv, NULL},
    {"glMultiTexCoord4svARB", glMultiTexCoord4svARB, glMultiTexCoord4sv},
    {"glMultiTexCoord4x", glMultiTexCoord4x, NULL},
    {"glMultiTexCoord4xOES", glMultiTexCoord4xOES, glMultiTexCoord4x},
    {"glNewList", glNewList, NULL},
    {"glNormal3b", glNormal3b, NULL},
    {"glNormal3bv", glNormal3bv, NULL},
    {"glNormal3d", glNormal3d, NULL},
    {"glNormal3dv", glNormal3dv, NULL},
    {"glNormal3f", glNormal3f, NULL},
    {"glNormal3fv", glNormal3fv, NULL},
    {"glNormal3i", glNormal3i, NULL},
    {"glNormal3iv", glNormal3iv, NULL},
    {"glNormal3s", glNormal3s, NULL},
    {"glNormal3sv", glNormal3sv, NULL},
    {"glNormal3x", glNormal3x, NULL},
    {"glNormal3xOES", glNormal3xOES, glNormal3x},
    {"glNormalPointer", glNormalPointer, NULL},
    {"glOrtho", glOrtho, NULL},
    {"glOrthof", glOrthof, NULL},
    {"glOrthofOES", glOrthofOES, glOrthof},
    {"glOrthox", glOrthox, NULL},
    {"glOrthoxOES", glOrthoxOES, glOrthox},
    {"glPassThrough", glPassThrough, NULL},
    {"glPixelMapfv", glPixelMapfv, NULL},
    {"glPixelMapuiv", glPixelMapuiv, NULL},
    {"glPixelMapusv", glPixelMapusv, NULL},
    {"glPixelStoref", glPixelStoref, NULL},
    {"glPixelStorei", glPixelStorei, NULL},
    {"glPixelTransferf", glPixelTransferf, NULL},
    {"glPixelTransferi", glPixelTransferi, NULL},
    {"glPixelZoom", glPixelZoom, NULL},
    {"glPointParameterf", glPointParameterf, NULL},
    {"glPointParameterfARB", glPointParameterfARB, glPointParameterf},
    {"glPointParameterfEXT", glPointParameterfEXT, glPointParameterf},
    {"glPointParameterfv", glPointParameterfv, NULL},
    {"glPointParameterfvARB", glPointParameterfvARB, glPointParameterfv},
    {"glPointParameterfvEXT", glPointParameterfvEXT, glPointParameterfv},
    {"glPointParameteri", glPointParameteri, NULL},
    {"glPointParameteriv", glPointParameteriv, NULL},
    {"glPointParameterx", glPointParameterx, NULL},
    {"glPointParameterxOES", glPointParameterxOES, glPointParameterx},
    {"glPointParameterxv", glPointParameterxv, NULL},
    {"glPointParameterxvOES", glPointParameterxvOES, glPointParameterxv},
    {"glPointSize", glPointSize, NULL},
    {"glPointSizePointerOES", glPointSizePointerOES, NULL},
    {"glPointSizex", glPointSizex, NULL},
    {"glPointSizexOES", glPointSizexOES, glPointSizex},
    {"glPolygonMode", glPolygonMode, NULL},
    {"glPolygonOffset", glPolygonOffset, NULL},
    {"glPolygonOffsetx", glPolygonOffsetx, NULL},
    {"glPolygonOffsetxOES", glPolygonOffsetxOES, glPolygonOffsetx},
    {"glPolygonStipple", glPolygonStipple, NULL},
    {"glPopAttrib", glPopAttrib, NULL},
    {"glPopClientAttrib", glPopClientAttrib, NULL},
    {"glPopMatrix", glPopMatrix, NULL},
    {"glPopName", glPopName, NULL},
    {"glPrioritizeTextures", glPrioritizeTextures, NULL},
    {"glPrioritizeTexturesEXT", glPrioritizeTexturesEXT, glPrioritizeTextures},
    {"glPushAttrib", glPushAttrib, NULL},
    {"glPushClientAttrib", glPushClientAttrib, NULL},
    {"glPushMatrix", glPushMatrix, NULL},
    {"glPushName", glPushName, NULL},
    {"glQueryMatrixxOES", glQueryMatrixxOES, NULL},
    {"glRasterPos2d", glRasterPos2d, NULL},
    {"glRasterPos2dv", glRasterPos2dv, NULL},
    {"glRasterPos2f", glRasterPos2f, NULL},
    {"glRasterPos2fv", glRasterPos2fv, NULL},
    {"glRasterPos2i", glRasterPos2i, NULL},
    {"glRasterPos2iv", glRasterPos2iv, NULL},
    {"glRasterPos2s", glRasterPos2s, NULL},
    {"glRasterPos2sv", glRasterPos2sv, NULL},
    {"glRasterPos3d", glRasterPos3d, NULL},
    {"glRasterPos3dv", glRasterPos3dv, NULL},
    {"glRasterPos3f", glRasterPos3f, NULL},
    {"glRasterPos3fv", glRasterPos3fv, NULL},
    {"glRasterPos3i", glRasterPos3i, NULL},
    {"glRasterPos3iv", glRasterPos3iv, NULL},
    {"glRasterPos3s", glRasterPos3s, NULL},
    {"glRasterPos3sv", glRasterPos3sv, NULL},
    {"glRasterPos4d", glRasterPos4d, NULL},
    {"glRasterPos4dv", glRasterPos4dv, NULL},
    {"glRasterPos4f", glRasterPos4f, NULL},
    {"glRasterPos4fv", glRasterPos4fv, NULL},
    {"glRasterPos4i", glRasterPos4i, NULL},
    {"glRasterPos4iv", glRasterPos4iv, NULL},
    {"glRasterPos4s", glRasterPos4s, NULL},
    {"glRasterPos4sv", glRasterPos4sv, NULL},
    {"glReadBuffer", glReadBuffer, NULL},
    {"glReadPixels", glReadPixels, NULL},
    {"glRectd", glRectd, NULL},
    {"glRectdv", glRectdv, NULL},
    {"glRectf", glRectf, NULL},
    {"glRectfv", glRectfv, NULL},
    {"glRecti", glRecti, NULL},
    {"glRectiv", glRectiv, NULL},
    {"glRects", glRects, NULL},
    {"glRectsv", glRectsv, NULL},
    {"glReleaseShaderCompiler", glReleaseShaderCompiler, NULL},
    {"glRenderMode", glRenderMode, NULL},
    {"glRenderbufferStorage", glRenderbufferStorage, NULL},
    {"glRenderbufferStorageEXT", glRenderbufferStorageEXT, NULL},
    {"glRenderbufferStorageMultisample", glRenderbufferStorageMultisample, NULL},
    {"glRenderbufferStorageMultisampleEXT", glRenderbufferStorageMultisampleEXT, NULL},
    {"glResetHistogram", glResetHistogram, NULL},
    {"glResetMinmax", glResetMinmax, NULL},
    {"glRotated", glRotated, NULL},
    {"glRotatef", glRotatef, NULL},
    {"glRotatex", glRotatex, NULL},
    {"glRotatexOES", glRotatexOES, glRotatex},
    {"glSampleCoverage", glSampleCoverage, NULL},
    {"glSampleCoverageARB", glSampleCoverageARB, glSampleCoverage},
    {"glSampleCoveragex", glSampleCoveragex, NULL},
    {"glSampleCoveragexOES", glSampleCoveragexOES, glSampleCoveragex},
    {"glScaled", glScaled, NULL},
    {"glScalef", glScalef, NULL},
    {"glScalex", glScalex, NULL},
    {"glScalexOES", glScalexOES, glScalex},
    {"glScissor", glScissor, NULL},
    {"glSecondaryColor3b", glSecondaryColor3b, NULL},
    {"glSecondaryColor3bEXT", glSecondaryColor3bEXT, glSecondaryColor3b},
    {"glSecondaryColor3bv", glSecondaryColor3bv, NULL},
    {"glSecondaryColor3bvEXT", glSecondaryColor3bvEXT, glSecondaryColor3bv},
    {"glSecondaryColor3d", glSecondaryColor3d, NULL},
    {"glSecondaryColor3dEXT", glSecondaryColor3dEXT, glSecondaryColor3d},
    {"glSecondaryColor3dv", glSecondaryColor3dv, NULL},
    {"glSecondaryColor3dvEXT", glSecondaryColor3dvEXT, glSecondaryColor3dv},
    {"glSecondaryColor3f", glSecondaryColor3f, NULL},
    {"glSecondaryColor3fEXT", glSecondaryColor3fEXT, glSecondaryColor3f},
    {"glSecondaryColor3fv", glSecondaryColor3fv, NULL},
    {"glSecondaryColor3fvEXT", glSecondaryColor3fvEXT, glSecondaryColor3fv},
    {"glSecondaryColor3i", glSecondaryColor3i, NULL},
    {"glSecondaryColor3iEXT", glSecondaryColor3iEXT, glSecondaryColor3i},
    {"glSecondaryColor3iv", glSecondaryColor3iv, NULL},
    {"glSecondaryColor3ivEXT", glSecondaryColor3ivEXT, glSecondaryColor3iv},
    {"glSecondaryColor3s", glSecondaryColor3s, NULL},
    {"glSecondaryColor3sEXT", glSecondaryColor3sEXT, glSecondaryColor3s},
    {"glSecondaryColor3sv", glSecondaryColor3sv, NULL},
    {"glSecondaryColor3svEXT", glSecondaryColor3svEXT, glSecondaryColor3sv},
    {"glSecondaryColor3ub", glSecondaryColor3ub, NULL},
    {"glSecondaryColor3ubEXT", glSecondaryColor3ubEXT, glSecondaryColor3ub},
    {"glSecondaryColor3ubv", glSecondaryColor3ubv, NULL},
    {"glSecondaryColor3ubvEXT", glSecondaryColor3ubvEXT, glSecondaryColor3ubv},
    {"glSecondaryColor3ui", glSecondaryColor3ui, NULL},
    {"glSecondaryColor3uiEXT", glSecondaryColor3uiEXT, glSecondaryColor3ui},
    {"glSecondaryColor3uiv", glSecondaryColor3uiv, NULL},
    {"glSecondaryColor3uivEXT", glSecondaryColor3uivEXT, glSecondaryColor3uiv},
    {"glSecondaryColor3us", glSecondaryColor3us, NULL},
    {"glSecondaryColor3usEXT", glSecondaryColor3usEXT, glSecondaryColor3us},
    {"glSecondaryColor3usv", glSecondaryColor3usv, NULL},
    {"glSecondaryColor3usvEXT", glSecondaryColor3usvEXT, glSecondaryColor3usv},
    {"glSecondaryColorPointer", glSecondaryColorPointer, NULL},
    {"glSecondaryColorPointerEXT", glSecondaryColorPointerEXT, glSecondaryColorPointer},
    {"glSelectBuffer", glSelectBuffer, NULL},
    {"glSeparableFilter2D", glSeparableFilter2D, NULL},
    {"glShadeModel", glShadeModel, NULL},
    {"glShaderBinary", glShaderBinary, NULL},
    {"glShaderSource", glShaderSource, NULL},
    {"glShaderSourceARB", glShaderSourceARB, glShaderSource},
    {"glStencilFunc", glStencilFunc, NULL},
    {"glStencilFuncSeparate", glStencilFuncSeparate, NULL},
    {"glStencilFuncSeparateATI", glStencilFuncSeparateATI, NULL},
    {"glStencilMask", glStencilMask, NULL},
    {"glStencilMaskSeparate", glStencilMaskSeparate, NULL},
    {"glStencilOp", glStencilOp, NULL},
    {"glStencilOpSeparate", glStencilOpSeparate, NULL},
    {"glStencilOpSeparateATI", glStencilOpSeparateATI, glStencilOpSeparate},
    {"glTexCoord1d", glTexCoord1d, NULL},
    {"glTexCoord1dv", glTexCoord1dv, NULL},
    {"glTexCoord1f", glTexCoord1f, NULL},
    {"glTexCoord1fv", glTexCoord1fv, NULL},
    {"glTexCoord1i", glTexCoord1i, NULL},
    {"glTexCoord1iv", glTexCoord1iv, NULL},
    {"glTexCoord1s", glTexCoord1s, NULL},
    {"glTexCoord1sv", glTexCoord1sv, NULL},
    {"glTexCoord2d", glTexCoord2d, NULL},
    {"glTexCoord2dv", glTexCoord2dv, NULL},
    {"glTexCoord2f", glTexCoord2f, NULL},
    {"glTexCoord2fv", glTexCoord2fv, NULL},
    {"glTexCoord2i", glTexCoord2i, NULL},
    {"glTexCoord2iv", glTexCoord2iv, NULL},
    {"glTexCoord2s", glTexCoord2s, NULL},
    {"glTexCoord2sv", glTexCoord2sv, NULL},
    {"glTexCoord3d", glTexCoord3d, NULL},
    {"glTexCoord3dv", glTexCoord3dv, NULL},
    {"glTexCoord3f", glTexCoord3f, NULL},
    {"glTexCoord3fv", glTexCoord3fv, NULL},
    {"glTexCoord3i", glTexCoord3i, NULL},
    {"glTexCoord3iv", glTexCoord3iv, NULL},
    {"glTexCoord3s", glTexCoord3s, NULL},
    {"glTexCoord3sv", glTexCoord3sv, NULL},
    {"glTexCoord4d", glTexCoord4d, NULL},
    {"glTexCoord4dv", glTexCoord4dv, NULL},
    {"glTexCoord4f", glTexCoord4f, NULL},
    {"glTexCoord4fv", glTexCoord4fv, NULL},
    {"glTexCoord4i", glTexCoord4i, NULL},
    {"glTexCoord4iv", glTexCoord4iv, NULL},
    {"glTexCoord4s", glTexCoord4s, NULL},
    {"glTexCoord4sv", glTexCoord4sv, NULL},
    {"glTexCoordPointer", glTexCoordPointer, NULL},
    {"glTexEnvf", glTexEnvf, NULL},
    {"glTexEnvfv", glTexEnvfv, NULL},
    {"glTexEnvi", glTexEnvi, NULL},
    {"glTexEnviv", glTexEnviv, NULL},
    {"glTexEnvx", glTexEnvx, NULL},
    {"glTexEnvxOES", glTexEnvxOES, glTexEnvx},
    {"glTexEnvxv", glTexEnvxv, NULL},
    {"glTexEnvxvOES", glTexEnvxvOES, glTexEnvxv},
    {"glTexGend", glTexGend, NULL},
    {"glTexGendv", glTexGendv, NULL},
    {"glTexGenf", glTexGenf, NULL},
    {"glTexGenfv", glTexGenfv, NULL},
    {"glTexGeni", glTexGeni, NULL},
    {"glTexGeniv", glTexGeniv, NULL},
    {"glTexImage1D", glTexImage1D, NULL},
    {"glTexImage2D", glTexImage2D, NULL},
    {"glTexImage3D", glTexImage3D, NULL},
    {"glTexImage3DEXT", glTexImage3DEXT, glTexImage3D},
    {"glTexParameterf", glTexParameterf, NULL},
    {"glTexParameterfv", glTexParameterfv, NULL},
    {"glTexParameteri", glTexParameteri, NULL},
    {"glTexParameteriv", glTexParameteriv, NULL},
    {"glTexParameterx", glTexParameterx, NULL},
    {"glTexParameterxOES", glTexParameterxOES, glTexParameterx},
    {"glTexParameterxv", glTexParameterxv, NULL},
    {"glTexParameterxvOES", glTexParameterxvOES, glTexParameterxv},
    {"glTexSubImage1D", glTexSubImage1D, NULL},
    {"glTexSubImage1DEXT", glTexSubImage1DEXT, glTexSubImage1D},
    {"glTexSubImage2D", glTexSubImage2D, NULL},
    {"glTexSubImage2DEXT", glTexSubImage2DEXT, glTexSubImage2D},
    {"glTexSubImage3D", glTexSubImage3D, NULL},
    {"glTexSubImage3DEXT", glTexSubImage3DEXT, glTexSubImage3D},
    {"glTranslated", glTranslated, NULL},
    {"glTranslatef", glTranslatef, NULL},
    {"glTranslatex", glTranslatex, NULL},
    {"glTranslatexOES", glTranslatexOES, glTranslatex},
    {"glUniform1f", glUniform1f, NULL},
    {"glUniform1fARB", glUniform1fARB, glUniform1f},
    {"glUniform1fv", glUniform1fv, NULL},
    {"glUniform1fvARB", glUniform1fvARB, glUniform1fv},
    {"glUniform1i", glUniform1i, NULL},
    {"glUniform1iARB", glUniform1iARB, glUniform1i},
    {"glUniform1iv", glUniform1iv, NULL},
    {"glUniform1ivARB", glUniform1ivARB, glUniform1iv},
    {"glUniform2f", glUniform2f, NULL},
    {"glUniform2fARB", glUniform2fARB, glUniform2f},
    {"glUniform2fv", glUniform2fv, NULL},
    {"glUniform2fvARB", glUniform2fvARB, glUniform2fv},
    {"glUniform2i", glUniform2i, NULL},
    {"glUniform2iARB", glUniform2iARB, glUniform2i},
    {"glUniform2iv", glUniform2iv, NULL},
    {"glUniform2ivARB", glUniform2ivARB, glUniform2iv},
    {"glUniform3f", glUniform3f, NULL},
    {"glUniform3fARB", glUniform3fARB, glUniform3f},
    {"glUniform3fv", glUniform3fv, NULL},
    {"glUniform3fvARB", glUniform3fvARB, glUniform3fv},
    {"glUniform3i", glUniform3i, NULL},
    {"glUniform3iARB", glUniform3iARB, glUniform3i},
    {"glUniform3iv", glUniform3iv, NULL},
    {"glUniform3ivARB", glUniform3ivARB, glUniform3iv},
    {"glUniform4f", glUniform4f, NULL},
    {"glUniform4fARB", glUniform4fARB, glUniform4f},
    {"glUniform4fv", glUniform4fv, NULL},
    {"glUniform4fvARB", glUniform4fvARB, glUniform4fv},
    {"glUniform4i", glUniform4i, NULL},
    {"glUniform4iARB", glUniform4iARB, glUniform4i},
    {"glUniform4iv", glUniform4iv, NULL},
    {"glUniform4ivARB", glUniform4ivARB, glUniform4iv},
    {"glUniformMatrix2fv", glUniformMatrix2fv, NULL},
    {"glUniformMatrix2fvARB", glUniformMatrix2fvARB, glUniformMatrix2fv},
    {"glUniformMatrix2x3fv", glUniformMatrix2x3fv, NULL},
    {"glUniformMatrix2x4fv", glUniformMatrix2x4fv, NULL},
    {"glUniformMatrix3fv", glUniformMatrix3fv, NULL},
    {"glUniformMatrix3fvARB", glUniformMatrix3fvARB, glUniformMatrix3fv},
    {"glUniformMatrix3x2fv", glUniformMatrix3x2fv, NULL},
    {"glUniformMatrix3x4fv", glUniformMatrix3x4fv, NULL},
    {"glUniformMatrix4fv", glUniformMatrix4fv, NULL},
    {"glUniformMatrix4fvARB", glUniformMatrix4fvARB, glUniformMatrix4fv},
    {"glUniformMatrix4x2fv", glUniformMatrix4x2fv, NULL},
    {"glUniformMatrix4x3fv", glUniformMatrix4x3fv, NULL},
    {"glUnmapBuffer", glUnmapBuffer, NULL},
    {"glUnmapBufferARB", glUnmapBufferARB, glUnmapBuffer},
    {"glUseProgram", glUseProgram, NULL},
    {"glUseProgramObjectARB", glUseProgramObjectARB, glUseProgram},
    {"glValidateProgram", glValidateProgram, NULL},
    {"glValidateProgramARB", glValidateProgramARB, glValidateProgram},
    {"glVertex2d", glVertex2d, NULL},
    {"glVertex2dv", glVertex2dv, NULL},
    {"glVertex2f", glVertex2f, NULL},
    {"glVertex2fv", glVertex2fv, NULL},
    {"glVertex2i", glVertex2i, NULL},
    {"glVertex2iv", glVertex2iv, NULL},
    {"glVertex2s", glVertex2s, NULL},
    {"glVertex2sv", glVertex2sv, NULL},
    {"glVertex3d", glVertex3d, NULL},
    {"glVertex3dv", glVertex3dv, NULL},
    {"glVertex3f", glVertex3f, NULL},
    {"glVertex3fv", glVertex3fv, NULL},
    {"glVertex3i", glVertex3i, NULL},
    {"glVertex3iv", glVertex3iv, NULL},
    {"glVertex3s", glVertex3s, NULL},
    {"glVertex3sv", glVertex3sv, NULL},
    {"glVertex4d", glVertex4d, NULL},
    {"glVertex4dv", glVertex4dv, NULL},
    {"glVertex4f", glVertex4f, NULL},
    {"glVertex4fv", glVertex4fv, NULL},
    {"glVertex4i", glVertex4i, NULL},
    {"glVertex4iv", glVertex4iv, NULL},
    {"glVertex4s", glVertex4s, NULL},
    {"glVertex4sv", glVertex4sv, NULL},
    {"glVertexAttrib1d", glVertexAttrib1d, NULL},
    {"glVertexAttrib1dARB", glVertexAttrib1dARB, glVertexAttrib1d},
    {"glVertexAttrib1dv", glVertexAttrib1dv, NULL},
    {"glVertexAttrib1dvARB", glVertexAttrib1dvARB, glVertexAttrib1dv},
    {"glVertexAttrib1f", glVertexAttrib1f, NULL},
    {"glVertexAttrib1fARB", glVertexAttrib1fARB, glVertexAttrib1f},
    {"glVertexAttrib1fv", glVertexAttrib1fv, NULL},
    {"glVertexAttrib1fvARB", glVertexAttrib1fvARB, glVertexAttrib1fv},
    {"glVertexAttrib1s", glVertexAttrib1s, NULL},
    {"glVertexAttrib1sARB", glVertexAttrib1sARB, glVertexAttrib1s},
    {"glVertexAttrib1sv", glVertexAttrib1sv, NULL},
    {"glVertexAttrib1svARB", glVertexAttrib1svARB, glVertexAttrib1sv},
    {"glVertexAttrib2d", glVertexAttrib2d, NULL},
    {"glVertexAttrib2dARB", glVertexAttrib2dARB, glVertexAttrib2d},
    {"glVertexAttrib2dv", glVertexAttrib2dv, NULL},
    {"glVertexAttrib2dvARB", glVertexAttrib2dvARB, glVertexAttrib2dv},
    {"glVertexAttrib2f", glVertexAttrib2f, NULL},
    {"glVertexAttrib2fARB", glVertexAttrib2fARB, glVertexAttrib2f},
    {"glVertexAttrib2fv", glVertexAttrib2fv, NULL},
    {"glVertexAttrib2fvARB", glVertexAttrib2fvARB, glVertexAttrib2fv},
    {"glVertexAttrib2s", glVertexAttrib2s, NULL},
    {"glVertexAttrib2sARB", glVertexAttrib2sARB, glVertexAttrib2s},
    {"glVertexAttrib2sv", glVertexAttrib2sv, NULL},
    {"glVertexAttrib2svARB", glVertexAttrib2svARB, glVertexAttrib2sv},
    {"glVertexAttrib3d", glVertexAttrib3d, NULL},
    {"glVertexAttrib3dARB", glVertexAttrib3dARB, glVertexAttrib3d},
    {"glVertexAttrib3dv", glVertexAttrib3dv, NULL},
    {"glVertexAttrib3dvARB", glVertexAttrib3dvARB, glVertexAttrib3dv},
    {"glVertexAttrib3f", glVertexAttrib3f, NULL},
    {"glVertexAttrib3fARB", glVertexAttrib3fARB, glVertexAttrib3f},
    {"glVertexAttrib3fv", glVertexAttrib3fv, NULL},
    {"glVertexAttrib3fvARB", glVertexAttrib3fvARB, glVertexAttrib3fv},
    {"glVertexAttrib3s", glVertexAttrib3s, NULL},
    {"glVertexAttrib3sARB", glVertexAttrib3sARB, glVertexAttrib3s},
    {"glVertexAttrib3sv", glVertexAttrib3sv, NULL},
    {"glVertexAttrib3svARB", glVertexAttrib3svARB, glVertexAttrib3sv},
    {"glVertexAttrib4Nbv", glVertexAttrib4Nbv, NULL},
    {"glVertexAttrib4NbvARB", glVertexAttrib4NbvARB, glVertexAttrib4Nbv},
    {"glVertexAttrib4Niv", glVertexAttrib4Niv, NULL},
    {"glVertexAttrib4NivARB", glVertexAttrib4NivARB, glVertexAttrib4Niv},
    {"glVertexAttrib4Nsv", glVertexAttrib4Nsv, NULL},
    {"glVertexAttrib4NsvARB", glVertexAttrib4NsvARB, glVertexAttrib4Nsv},
    {"glVertexAttrib4Nub", glVertexAttrib4Nub, NULL},
    {"glVertexAttrib4NubARB", glVertexAttrib4NubARB, glVertexAttrib4Nub},
    {"glVertexAttrib4Nubv", glVertexAttrib4Nubv, NULL},
    {"glVertexAttrib4NubvARB", glVertexAttrib4NubvARB, glVertexAttrib4Nubv},
    {"glVertexAttrib4Nuiv", glVertexAttrib4Nuiv, NULL},
    {"glVertexAttrib4NuivARB", glVertexAttrib4NuivARB, glVertexAttrib4Nuiv},
    {"glVertexAttrib4Nusv", glVertexAttrib4Nusv, NULL},
    {"glVertexAttrib4NusvARB", glVertexAttrib4NusvARB, glVertexAttrib4Nusv},
    {"glVertexAttrib4bv", glVertexAttrib4bv, NULL},
    {"glVertexAttrib4bvARB", glVertexAttrib4bvARB, glVertexAttrib4bv},
    {"glVertexAttrib4d", glVertexAttrib4d, NULL},
    {"glVertexAttrib4dARB", glVertexAttrib4dARB, glVertexAttrib4d},
    {"glVertexAttrib4dv", glVertexAttrib4dv, NULL},
    {"glVertexAttrib4dvARB", glVertexAttrib4dvARB, glVertexAttrib4dv},
    {"glVertexAttrib4f", glVertexAttrib4f, NULL},
    {"glVertexAttrib4fARB", glVertexAttrib4fARB, glVertexAttrib4f},
    {"glVertexAttrib4fv", glVertexAttrib4fv, NULL},
    {"glVertexAttrib4fvARB", glVertexAttrib4fvARB, glVertexAttrib4fv},
    {"glVertexAttrib4iv", glVertexAttrib4iv, NULL},
    {"glVertexAttrib4ivARB", glVertexAttrib4ivARB, glVertexAttrib4iv},
    {"glVertexAttrib4s", glVertexAttrib4s, NULL},
    {"glVertexAttrib4sARB", glVertexAttrib4sARB, glVertexAttrib4s},
    {"glVertexAttrib4sv", glVertexAttrib4sv, NULL},
    {"glVertexAttrib4svARB", glVertexAttrib4svARB, glVertexAttrib4sv},
    {"glVertexAttrib4ubv", glVertexAttrib4ubv, NULL},
    {"glVertexAttrib4ubvARB", glVertexAttrib4ubvARB, glVertexAttrib4ubv},
    {"glVertexAttrib4uiv", glVertexAttrib4uiv, NULL},
    {"glVertexAttrib4uivARB", glVertexAttrib4uivARB, glVertexAttrib4uiv},
    {"glVertexAttrib4usv", glVertexAttrib4usv, NULL},
    {"glVertexAttrib4usvARB", glVertexAttrib4usvARB, glVertexAttrib4usv},
    {"glVertexAttribPointer", glVertexAttribPointer, NULL},
    {"glVertexAttribPointerARB", glVertexAttribPointerARB, glVertexAttribPointer},
    {"glVertexPointer", glVertexPointer, NULL},
    {"glViewport", glViewport, NULL},
    {"glWindowPos2d", glWindowPos2d, NULL},
    {"glWindowPos2dARB", glWindowPos2dARB, glWindowPos2d},
    {"glWindowPos2dv", glWindowPos2dv, NULL},
    {"glWindowPos2dvARB", glWindowPos2dvARB, glWindowPos2dv},
    {"glWindowPos2f", glWindowPos2f, NULL},
    {"glWindowPos2fARB", glWindowPos2fARB, glWindowPos2f},
    {"glWindowPos2fv", glWindowPos2fv, NULL},
    {"glWindowPos2fvARB", glWindowPos2fvARB, glWindowPos2fv},
    {"glWindowPos2i", glWindowPos2i, NULL},
    {"glWindowPos2iARB", glWindowPos2iARB, glWindowPos2i},
    {"glWindowPos2iv", glWindowPos2iv, NULL},
    {"glWindowPos2ivARB", glWindowPos2ivARB, glWindowPos2iv},
    {"glWindowPos2s", glWindowPos2s, NULL},
    {"glWindowPos2sARB", glWindowPos2sARB, glWindowPos2s},
    {"glWindowPos2sv", glWindowPos2sv, NULL},
    {"glWindowPos2svARB", glWindowPos2svARB, glWindowPos2sv},
    {"glWindowPos3d", glWindowPos3d, NULL},
    {"glWindowPos3dARB", glWindowPos3dARB, glWindowPos3d},
    {"glWindowPos3dv", glWindowPos3dv, NULL},
    {"glWindowPos3dvARB", glWindowPos3dvARB, glWindowPos3dv},
    {"glWindowPos3f", glWindowPos3f, NULL},
    {"glWindowPos3fARB", glWindowPos3fARB, glWindowPos3f},
    {"glWindowPos3fv", glWindowPos3fv, NULL},
    {"glWindowPos3fvARB", glWindowPos3fvARB, glWindowPos3fv},
    {"glWindowPos3i", glWindowPos3i, NULL},
    {"glWindowPos3iARB", glWindowPos3iARB, glWindowPos3i},
    {"glWindowPos3iv", glWindowPos3iv, NULL},
    {"glWindowPos3ivARB", glWindowPos3ivARB, glWindowPos3iv},
    {"glWindowPos3s", glWindowPos3s, NULL},
    {"glWindowPos3sARB", glWindowPos3sARB, glWindowPos3s},
    {"glWindowPos3sv", glWindowPos3sv, NULL},
    {"glWindowPos3svARB", glWindowPos3svARB, glWindowPos3sv},
    {"glXChooseFBConfig", glXChooseFBConfig, NULL},
    {"glXChooseVisual", glXChooseVisual, NULL},
    {"glXCopyContext", glXCopyContext, NULL},
    {"glXCreateContext", glXCreateContext, NULL},
    {"glXCreateContextAttribsARB", glXCreateContextAttribsARB, NULL},
    {"glXCreateGLXPixmap", glXCreateGLXPixmap, NULL},
    {"glXCreateNewContext", glXCreateNewContext, NULL},
    {"glXCreatePbuffer", glXCreatePbuffer, NULL},
    {"glXCreatePixmap", glXCreatePixmap, NULL},
    {"glXCreateWindow", glXCreateWindow, NULL},
    {"glXDestroyContext", glXDestroyContext, NULL},
    {"glXDestroyGLXPixmap", glXDestroyGLXPixmap, NULL},
    {"glXDestroyPbuffer", glXDestroyPbuffer, NULL},
    {"glXDestroyPixmap", glXDestroyPixmap, NULL},
    {"glXDestroyWindow", glXDestroyWindow, NULL},
    {"glXGetClientString", glXGetClientString, NULL},
    {"glXGetConfig", glXGetConfig, NULL},
    {"glXGetCurrentContext", glXGetCurrentContext, NULL},
    {"glXGetCurrentDisplay", glXGetCurrentDisplay, NULL},
    {"glXGetCurrentDrawable", glXGetCurrentDrawable, NULL},
    {"glXGetCurrentReadDrawable", glXGetCurrentReadDrawable, NULL},
    {"glXGetFBConfigAttrib", glXGetFBConfigAttrib, NULL},
    {"glXGetFBConfigs", glXGetFBConfigs, NULL},
    {"glXGetProcAddress", glXGetProcAddress, NULL},
    {"glXGetProcAddressARB", glXGetProcAddressARB, glXGetProcAddress},
    {"glXGetSelectedEvent", glXGetSelectedEvent, NULL},
    {"glXGetSwapIntervalMESA", glXGetSwapIntervalMESA, NULL},
    {"glXGetVisualFromFBConfig", glXGetVisualFromFBConfig, NULL},
    {"glXIsDirect", glXIsDirect, NULL},
    {"glXMakeContextCurrent", glXMakeContextCurrent, NULL},
    {"glXMakeCurrent", glXMakeCurrent, NULL},
    {"glXQueryContext", glXQueryContext, NULL},
    {"glXQueryDrawable", glXQueryDrawable, NULL},
    {"glXQueryExtension", glXQueryExtension, NULL},
    {"glXQueryExtensionsString", glXQueryExtensionsString, NULL},
    {"glXQueryServerString", glXQueryServerString, NULL},
    {"glXQueryVersion", glXQueryVersion, NULL},
    {"glXSelectEvent", glXSelectEvent, NULL},
    {"glXSwapBuffers", glXSwapBuffers, NULL},
    {"glXSwapIntervalEXT", glXSwapIntervalEXT, NULL},
    {"glXSwapIntervalMESA", glXSwapIntervalMESA, NULL},
    {"glXSwapIntervalSGI", glXSwapIntervalSGI, NULL},
    {"glXUseXFont", glXUseXFont, NULL},
    {"glXWaitGL", glXWaitGL, NULL},
    {"glXWaitX", glXWaitX, NULL},
    {"softglHiddenSurface", softglHiddenSurface, NULL},
};

void *sgl_proc_lookup(const char *name)
{
    if (name == NULL)
        return NULL;
    size_t lo = 0, hi = sizeof sgl_procs / sizeof sgl_procs[0];
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        int c = strcmp(name, sgl_procs[mid].name);
        if (c == 0) {
            void (*fn)(void) = sgl_procs[mid].fn ? sgl_procs[mid].fn
                                                 : sgl_procs[mid].core;
            /* POSIX (dlsym) guarantees function and object pointers
             * convert to each other; GetProcAddress relies on it. */
            return (void *)fn;
        }
        if (c < 0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return NULL;
}
