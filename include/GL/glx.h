/*
 * GL/glx.h: GLX 1.0 - 1.4 and the GLX extensions softgl provides -- part of softgl.
 *
 * GENERATED FILE, do not edit: produced from the Khronos registry
 * by tools/gen_headers.py. Change the script and run it again:
 *   tools/gen_headers.py --gl-xml gl.xml --glx-xml glx.xml
 *
 * The names, values and prototypes below are facts of the specification,
 * taken from the Khronos OpenGL API Registry (the XML files gl.xml and
 * glx.xml, https://github.com/KhronosGroup/OpenGL-Registry).
 *
 * glx.xml sha256 8d41ec41571d656d810418a94aae463466ec68220dcdcec69249ee71b16e2b65
 *
 * Extension prototypes other than glXGetProcAddressARB are
 * declared only when GLX_GLXEXT_PROTOTYPES is defined.
 */
/* Same guard as the conventional glx.h, for the reason given in gl.h. */
#ifndef GLX_H
#define GLX_H

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include "gl.h"

#ifdef __cplusplus
extern "C" {
#endif

/* GLX object handles (GLX 1.4 specification, chapter 3). The struct tags
 * of the opaque pointers are the conventional ones, so these typedefs are
 * the same types as everybody else's. */
typedef XID GLXFBConfigID;
typedef struct __GLXFBConfigRec *GLXFBConfig;
typedef XID GLXContextID;
typedef struct __GLXcontextRec *GLXContext;
typedef XID GLXPixmap;
typedef XID GLXDrawable;
typedef XID GLXWindow;
typedef XID GLXPbuffer;
typedef void (*__GLXextFuncPtr)(void);

/* ---- GLX_VERSION_1_0 ---- */
#ifndef GLX_VERSION_1_0
#define GLX_VERSION_1_0 1
#define GLX_EXTENSION_NAME "GLX"
#define GLX_PbufferClobber 0
#define GLX_BufferSwapComplete 1
#define __GLX_NUMBER_EVENTS 17
#define GLX_BAD_SCREEN 1
#define GLX_BAD_ATTRIBUTE 2
#define GLX_NO_EXTENSION 3
#define GLX_BAD_VISUAL 4
#define GLX_BAD_CONTEXT 5
#define GLX_BAD_VALUE 6
#define GLX_BAD_ENUM 7
#define GLX_USE_GL 1
#define GLX_BUFFER_SIZE 2
#define GLX_LEVEL 3
#define GLX_RGBA 4
#define GLX_DOUBLEBUFFER 5
#define GLX_STEREO 6
#define GLX_AUX_BUFFERS 7
#define GLX_RED_SIZE 8
#define GLX_GREEN_SIZE 9
#define GLX_BLUE_SIZE 10
#define GLX_ALPHA_SIZE 11
#define GLX_DEPTH_SIZE 12
#define GLX_STENCIL_SIZE 13
#define GLX_ACCUM_RED_SIZE 14
#define GLX_ACCUM_GREEN_SIZE 15
#define GLX_ACCUM_BLUE_SIZE 16
#define GLX_ACCUM_ALPHA_SIZE 17
GLAPI XVisualInfo *glXChooseVisual (Display *dpy, int screen, int *attribList);
GLAPI GLXContext glXCreateContext (Display *dpy, XVisualInfo *vis, GLXContext shareList, Bool direct);
GLAPI void glXDestroyContext (Display *dpy, GLXContext ctx);
GLAPI Bool glXMakeCurrent (Display *dpy, GLXDrawable drawable, GLXContext ctx);
GLAPI void glXCopyContext (Display *dpy, GLXContext src, GLXContext dst, unsigned long mask);
GLAPI void glXSwapBuffers (Display *dpy, GLXDrawable drawable);
GLAPI GLXPixmap glXCreateGLXPixmap (Display *dpy, XVisualInfo *visual, Pixmap pixmap);
GLAPI void glXDestroyGLXPixmap (Display *dpy, GLXPixmap pixmap);
GLAPI Bool glXQueryExtension (Display *dpy, int *errorb, int *event);
GLAPI Bool glXQueryVersion (Display *dpy, int *maj, int *min);
GLAPI Bool glXIsDirect (Display *dpy, GLXContext ctx);
GLAPI int glXGetConfig (Display *dpy, XVisualInfo *visual, int attrib, int *value);
GLAPI GLXContext glXGetCurrentContext (void);
GLAPI GLXDrawable glXGetCurrentDrawable (void);
GLAPI void glXWaitGL (void);
GLAPI void glXWaitX (void);
GLAPI void glXUseXFont (Font font, int first, int count, int list);
#endif /* GLX_VERSION_1_0 */

/* ---- GLX_VERSION_1_1 ---- */
#ifndef GLX_VERSION_1_1
#define GLX_VERSION_1_1 1
#define GLX_VENDOR 0x1
#define GLX_VERSION 0x2
#define GLX_EXTENSIONS 0x3
GLAPI const char *glXQueryExtensionsString (Display *dpy, int screen);
GLAPI const char *glXQueryServerString (Display *dpy, int screen, int name);
GLAPI const char *glXGetClientString (Display *dpy, int name);
#endif /* GLX_VERSION_1_1 */

/* ---- GLX_VERSION_1_2 ---- */
#ifndef GLX_VERSION_1_2
#define GLX_VERSION_1_2 1
typedef Display *(*PFNGLXGETCURRENTDISPLAYPROC) (void);
GLAPI Display *glXGetCurrentDisplay (void);
#endif /* GLX_VERSION_1_2 */

/* ---- GLX_VERSION_1_3 ---- */
#ifndef GLX_VERSION_1_3
#define GLX_VERSION_1_3 1
#define GLX_WINDOW_BIT 0x00000001
#define GLX_PIXMAP_BIT 0x00000002
#define GLX_PBUFFER_BIT 0x00000004
#define GLX_RGBA_BIT 0x00000001
#define GLX_COLOR_INDEX_BIT 0x00000002
#define GLX_PBUFFER_CLOBBER_MASK 0x08000000
#define GLX_FRONT_LEFT_BUFFER_BIT 0x00000001
#define GLX_FRONT_RIGHT_BUFFER_BIT 0x00000002
#define GLX_BACK_LEFT_BUFFER_BIT 0x00000004
#define GLX_BACK_RIGHT_BUFFER_BIT 0x00000008
#define GLX_AUX_BUFFERS_BIT 0x00000010
#define GLX_DEPTH_BUFFER_BIT 0x00000020
#define GLX_STENCIL_BUFFER_BIT 0x00000040
#define GLX_ACCUM_BUFFER_BIT 0x00000080
#define GLX_CONFIG_CAVEAT 0x20
#define GLX_X_VISUAL_TYPE 0x22
#define GLX_TRANSPARENT_TYPE 0x23
#define GLX_TRANSPARENT_INDEX_VALUE 0x24
#define GLX_TRANSPARENT_RED_VALUE 0x25
#define GLX_TRANSPARENT_GREEN_VALUE 0x26
#define GLX_TRANSPARENT_BLUE_VALUE 0x27
#define GLX_TRANSPARENT_ALPHA_VALUE 0x28
#define GLX_DONT_CARE 0xFFFFFFFF
#define GLX_NONE 0x8000
#define GLX_SLOW_CONFIG 0x8001
#define GLX_TRUE_COLOR 0x8002
#define GLX_DIRECT_COLOR 0x8003
#define GLX_PSEUDO_COLOR 0x8004
#define GLX_STATIC_COLOR 0x8005
#define GLX_GRAY_SCALE 0x8006
#define GLX_STATIC_GRAY 0x8007
#define GLX_TRANSPARENT_RGB 0x8008
#define GLX_TRANSPARENT_INDEX 0x8009
#define GLX_VISUAL_ID 0x800B
#define GLX_SCREEN 0x800C
#define GLX_NON_CONFORMANT_CONFIG 0x800D
#define GLX_DRAWABLE_TYPE 0x8010
#define GLX_RENDER_TYPE 0x8011
#define GLX_X_RENDERABLE 0x8012
#define GLX_FBCONFIG_ID 0x8013
#define GLX_RGBA_TYPE 0x8014
#define GLX_COLOR_INDEX_TYPE 0x8015
#define GLX_MAX_PBUFFER_WIDTH 0x8016
#define GLX_MAX_PBUFFER_HEIGHT 0x8017
#define GLX_MAX_PBUFFER_PIXELS 0x8018
#define GLX_PRESERVED_CONTENTS 0x801B
#define GLX_LARGEST_PBUFFER 0x801C
#define GLX_WIDTH 0x801D
#define GLX_HEIGHT 0x801E
#define GLX_EVENT_MASK 0x801F
#define GLX_DAMAGED 0x8020
#define GLX_SAVED 0x8021
#define GLX_WINDOW 0x8022
#define GLX_PBUFFER 0x8023
#define GLX_PBUFFER_HEIGHT 0x8040
#define GLX_PBUFFER_WIDTH 0x8041
typedef GLXFBConfig *(*PFNGLXGETFBCONFIGSPROC) (Display *dpy, int screen, int *nelements);
typedef GLXFBConfig *(*PFNGLXCHOOSEFBCONFIGPROC) (Display *dpy, int screen, const int *attrib_list, int *nelements);
typedef int (*PFNGLXGETFBCONFIGATTRIBPROC) (Display *dpy, GLXFBConfig config, int attribute, int *value);
typedef XVisualInfo *(*PFNGLXGETVISUALFROMFBCONFIGPROC) (Display *dpy, GLXFBConfig config);
typedef GLXWindow (*PFNGLXCREATEWINDOWPROC) (Display *dpy, GLXFBConfig config, Window win, const int *attrib_list);
typedef void (*PFNGLXDESTROYWINDOWPROC) (Display *dpy, GLXWindow win);
typedef GLXPixmap (*PFNGLXCREATEPIXMAPPROC) (Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *attrib_list);
typedef void (*PFNGLXDESTROYPIXMAPPROC) (Display *dpy, GLXPixmap pixmap);
typedef GLXPbuffer (*PFNGLXCREATEPBUFFERPROC) (Display *dpy, GLXFBConfig config, const int *attrib_list);
typedef void (*PFNGLXDESTROYPBUFFERPROC) (Display *dpy, GLXPbuffer pbuf);
typedef void (*PFNGLXQUERYDRAWABLEPROC) (Display *dpy, GLXDrawable draw, int attribute, unsigned int *value);
typedef GLXContext (*PFNGLXCREATENEWCONTEXTPROC) (Display *dpy, GLXFBConfig config, int render_type, GLXContext share_list, Bool direct);
typedef Bool (*PFNGLXMAKECONTEXTCURRENTPROC) (Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx);
typedef GLXDrawable (*PFNGLXGETCURRENTREADDRAWABLEPROC) (void);
typedef int (*PFNGLXQUERYCONTEXTPROC) (Display *dpy, GLXContext ctx, int attribute, int *value);
typedef void (*PFNGLXSELECTEVENTPROC) (Display *dpy, GLXDrawable draw, unsigned long event_mask);
typedef void (*PFNGLXGETSELECTEDEVENTPROC) (Display *dpy, GLXDrawable draw, unsigned long *event_mask);
GLAPI GLXFBConfig *glXGetFBConfigs (Display *dpy, int screen, int *nelements);
GLAPI GLXFBConfig *glXChooseFBConfig (Display *dpy, int screen, const int *attrib_list, int *nelements);
GLAPI int glXGetFBConfigAttrib (Display *dpy, GLXFBConfig config, int attribute, int *value);
GLAPI XVisualInfo *glXGetVisualFromFBConfig (Display *dpy, GLXFBConfig config);
GLAPI GLXWindow glXCreateWindow (Display *dpy, GLXFBConfig config, Window win, const int *attrib_list);
GLAPI void glXDestroyWindow (Display *dpy, GLXWindow win);
GLAPI GLXPixmap glXCreatePixmap (Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *attrib_list);
GLAPI void glXDestroyPixmap (Display *dpy, GLXPixmap pixmap);
GLAPI GLXPbuffer glXCreatePbuffer (Display *dpy, GLXFBConfig config, const int *attrib_list);
GLAPI void glXDestroyPbuffer (Display *dpy, GLXPbuffer pbuf);
GLAPI void glXQueryDrawable (Display *dpy, GLXDrawable draw, int attribute, unsigned int *value);
GLAPI GLXContext glXCreateNewContext (Display *dpy, GLXFBConfig config, int render_type, GLXContext share_list, Bool direct);
GLAPI Bool glXMakeContextCurrent (Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx);
GLAPI GLXDrawable glXGetCurrentReadDrawable (void);
GLAPI int glXQueryContext (Display *dpy, GLXContext ctx, int attribute, int *value);
GLAPI void glXSelectEvent (Display *dpy, GLXDrawable draw, unsigned long event_mask);
GLAPI void glXGetSelectedEvent (Display *dpy, GLXDrawable draw, unsigned long *event_mask);
#endif /* GLX_VERSION_1_3 */

/* ---- GLX_VERSION_1_4 ---- */
#ifndef GLX_VERSION_1_4
#define GLX_VERSION_1_4 1
#define GLX_SAMPLE_BUFFERS 100000
#define GLX_SAMPLES 100001
typedef __GLXextFuncPtr (*PFNGLXGETPROCADDRESSPROC) (const GLubyte *procName);
GLAPI __GLXextFuncPtr glXGetProcAddress (const GLubyte *procName);
#endif /* GLX_VERSION_1_4 */

/* ---- GLX_ARB_create_context ---- */
#ifndef GLX_ARB_create_context
#define GLX_ARB_create_context 1
#define GLX_CONTEXT_DEBUG_BIT_ARB 0x00000001
#define GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB 0x00000002
#define GLX_CONTEXT_MAJOR_VERSION_ARB 0x2091
#define GLX_CONTEXT_MINOR_VERSION_ARB 0x2092
#define GLX_CONTEXT_FLAGS_ARB 0x2094
typedef GLXContext (*PFNGLXCREATECONTEXTATTRIBSARBPROC) (Display *dpy, GLXFBConfig config, GLXContext share_context, Bool direct, const int *attrib_list);
#ifdef GLX_GLXEXT_PROTOTYPES
GLAPI GLXContext glXCreateContextAttribsARB (Display *dpy, GLXFBConfig config, GLXContext share_context, Bool direct, const int *attrib_list);
#endif
#endif /* GLX_ARB_create_context */

/* ---- GLX_ARB_create_context_profile ---- */
#ifndef GLX_ARB_create_context_profile
#define GLX_ARB_create_context_profile 1
#define GLX_CONTEXT_CORE_PROFILE_BIT_ARB 0x00000001
#define GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB 0x00000002
#define GLX_CONTEXT_PROFILE_MASK_ARB 0x9126
#endif /* GLX_ARB_create_context_profile */

/* ---- GLX_ARB_get_proc_address ---- */
#ifndef GLX_ARB_get_proc_address
#define GLX_ARB_get_proc_address 1
typedef __GLXextFuncPtr (*PFNGLXGETPROCADDRESSARBPROC) (const GLubyte *procName);
GLAPI __GLXextFuncPtr glXGetProcAddressARB (const GLubyte *procName);
#endif /* GLX_ARB_get_proc_address */

/* ---- GLX_EXT_swap_control ---- */
#ifndef GLX_EXT_swap_control
#define GLX_EXT_swap_control 1
#define GLX_SWAP_INTERVAL_EXT 0x20F1
#define GLX_MAX_SWAP_INTERVAL_EXT 0x20F2
typedef void (*PFNGLXSWAPINTERVALEXTPROC) (Display *dpy, GLXDrawable drawable, int interval);
#ifdef GLX_GLXEXT_PROTOTYPES
GLAPI void glXSwapIntervalEXT (Display *dpy, GLXDrawable drawable, int interval);
#endif
#endif /* GLX_EXT_swap_control */

/* ---- GLX_MESA_swap_control ---- */
#ifndef GLX_MESA_swap_control
#define GLX_MESA_swap_control 1
typedef int (*PFNGLXGETSWAPINTERVALMESAPROC) (void);
typedef int (*PFNGLXSWAPINTERVALMESAPROC) (unsigned int interval);
#ifdef GLX_GLXEXT_PROTOTYPES
GLAPI int glXGetSwapIntervalMESA (void);
GLAPI int glXSwapIntervalMESA (unsigned int interval);
#endif
#endif /* GLX_MESA_swap_control */

/* ---- GLX_SGI_swap_control ---- */
#ifndef GLX_SGI_swap_control
#define GLX_SGI_swap_control 1
typedef int (*PFNGLXSWAPINTERVALSGIPROC) (int interval);
#ifdef GLX_GLXEXT_PROTOTYPES
GLAPI int glXSwapIntervalSGI (int interval);
#endif
#endif /* GLX_SGI_swap_control */

#ifdef __cplusplus
}
#endif

#endif /* GLX_H */
