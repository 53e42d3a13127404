/* The strings glGetString returns (GL 2.1 spec 6.1.11). They must be
 * honest (issue 2, "State queries and errors"): an application that reads
 * GL_VERSION or GL_EXTENSIONS decides what to call from them, so nothing is
 * advertised that softgl does not implement. */
#ifndef SGL_API_VERSION_H
#define SGL_API_VERSION_H

#define SGL_GL_VENDOR_STRING "softgl"
#define SGL_GL_RENDERER_STRING "softgl (software rasterizer)"

/* "<major>.<minor> <vendor-specific>" (spec 6.1.11). Everything of GL 1.2
 * is implemented (3D textures, BGRA and packed pixels, rescale normal,
 * separate specular colour, edge clamp, LOD control, DrawRangeElements)
 * except antialiased points, lines and polygons (GL_*_SMOOTH are accepted
 * and ignored), which the vendor part says. 1.3 needs cube maps and the
 * compressed-texture API, so the number stays at 1.2. GL 2.0 is not
 * reported, so GL_SHADING_LANGUAGE_VERSION is not a valid glGetString name
 * (it is GL 2.0 state). */
#define SGL_GL_VERSION_STRING "1.2 softgl 0.1 (no antialiasing yet)"
#define SGL_GL_VERSION_MAJOR 1
#define SGL_GL_VERSION_MINOR 2

/* The one extension table: X(name) for every extension softgl implements
 * completely. Keep it honest: add a line only when every entry point and
 * enum of the extension works (and drop one that stops working). What each
 * one needs:
 *   GL_ARB_transpose_matrix          glLoadTransposeMatrix{f,d}, glMultTransposeMatrix{f,d},
 *                                    GL_TRANSPOSE_*_MATRIX queries
 *   GL_EXT_bgra                      GL_BGR/GL_BGRA as pixel formats
 *   GL_EXT_abgr                      GL_ABGR_EXT as a pixel format
 *   GL_EXT_packed_pixels             the packed GL_UNSIGNED_BYTE_3_3_2 ... _10_10_10_2 types
 *   GL_EXT_rescale_normal            GL_RESCALE_NORMAL
 *   GL_EXT_separate_specular_color   GL_LIGHT_MODEL_COLOR_CONTROL
 *   GL_EXT_multi_draw_arrays         glMultiDrawArraysEXT, glMultiDrawElementsEXT
 *   GL_EXT_fog_coord                 glFogCoord*EXT, glFogCoordPointerEXT, GL_FOG_COORDINATE_SOURCE_EXT
 *   GL_ARB/EXT_texture_cube_map      GL_TEXTURE_CUBE_MAP and its face/proxy targets, NORMAL_MAP and
 *                                    REFLECTION_MAP texgen (texture/, tests/texture)
 *   GL_ARB_depth_texture             DEPTH_COMPONENT{16,24,32} textures, GL_DEPTH_TEXTURE_MODE,
 *                                    GL_TEXTURE_DEPTH_SIZE, copies from the depth buffer
 *   GL_ARB_shadow, GL_EXT_shadow_funcs  GL_TEXTURE_COMPARE_MODE/FUNC (all eight functions)
 *   GL_EXT_blend_color               glBlendColor{,EXT}, the four CONSTANT factors, GL_BLEND_COLOR
 *   GL_EXT_stencil_wrap              GL_INCR_WRAP/GL_DECR_WRAP (fragment/, tests/fragment, scene stencil_wrap)
 *   GL_ARB_window_pos                glWindowPos{2,3}{s,i,f,d}{,v}{,ARB}
 * Implemented but not listed until the generated proc table has their
 * suffixed names (tools/gen_headers.py GL_EXTENSIONS): GL_EXT_blend_minmax and
 * GL_EXT_blend_subtract (glBlendEquation{,EXT}; complete, but piglit's
 * gl-1.0-blend-func on a GL < 2.0 context then tests separate alpha
 * equations through glBlendEquation unless GL_EXT_blend_equation_separate
 * is there too, so the three go in together), GL_EXT_blend_func_separate
 * (glBlendFuncSeparateEXT), GL_EXT_blend_equation_separate
 * (glBlendEquationSeparateEXT), GL_ARB/EXT_point_parameters
 * (glPointParameterf{,v}{ARB,EXT}), GL_MESA_window_pos (glWindowPos*MESA).
 * Implemented, not listed until the proc table has the ARB names
 * (glCompressedTex{Sub}Image{1,2,3}DARB, glGetCompressedTexImageARB; tools/
 * gen_headers.py GL_EXTENSIONS): GL_ARB_texture_compression (generic formats,
 * S3TC as the specific ones) and GL_EXT_texture_compression_s3tc, which needs it.
 * Not listed yet, although asked for at the start: GL_EXT_abgr (glReadPixels
 * does not take GL_ABGR_EXT) and GL_EXT_fog_coord (no glFogCoordPointerEXT
 * entry point). Add each back when what it needs exists. */
#define SGL_EXTENSION_LIST(X)             \
    X("GL_ARB_transpose_matrix")          \
    X("GL_EXT_bgra")                      \
    X("GL_EXT_packed_pixels")             \
    X("GL_EXT_rescale_normal")            \
    X("GL_EXT_separate_specular_color")   \
    X("GL_EXT_multi_draw_arrays")         \
    /* Per-fragment operations and raster position (fragment/, tests/fragment): */ \
    X("GL_EXT_blend_color")               \
    X("GL_EXT_stencil_wrap")              \
    X("GL_ARB_window_pos")                \
    /* Framebuffer objects (api/gl_framebuffer.c; tests/fbo, vs Mesa): */ \
    X("GL_EXT_framebuffer_object")        \
    X("GL_EXT_framebuffer_blit")          \
    /* Texturing (texture/, api/gl_texture*.c; tests/texture vs Mesa): */ \
    X("GL_ARB_multitexture")              \
    X("GL_ARB_texture_env_add")           \
    X("GL_EXT_texture_env_add")           \
    X("GL_ARB_texture_env_combine")       \
    X("GL_EXT_texture_env_combine")       \
    X("GL_ARB_texture_env_crossbar")      \
    X("GL_ARB_texture_env_dot3")          \
    X("GL_SGIS_texture_edge_clamp")       \
    X("GL_EXT_texture_edge_clamp")        \
    X("GL_ARB_texture_border_clamp")      \
    X("GL_ARB_texture_mirrored_repeat")   \
    X("GL_SGIS_generate_mipmap")          \
    X("GL_EXT_texture_lod_bias")          \
    X("GL_SGIS_texture_lod")              \
    X("GL_ARB_texture_cube_map")          \
    X("GL_EXT_texture_cube_map")          \
    X("GL_ARB_depth_texture")             \
    X("GL_ARB_shadow")                    \
    X("GL_EXT_shadow_funcs")

/* The GL_EXTENSIONS string: the names separated by single spaces (spec
 * 6.1.11), built from the one table at compile time. */
#define SGL_EXTENSION_STRING_ITEM(name) name " "
#define SGL_GL_EXTENSIONS_STRING SGL_EXTENSION_LIST(SGL_EXTENSION_STRING_ITEM)

#endif
