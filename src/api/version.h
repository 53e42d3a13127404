/* The strings glGetString returns (GL 2.1 spec 6.1.11). They must be
 * honest: an application that reads
 * GL_VERSION or GL_EXTENSIONS decides what to call from them, so nothing is
 * advertised that softgl does not implement. */
#ifndef SGL_API_VERSION_H
#define SGL_API_VERSION_H

#define SGL_GL_VENDOR_STRING "softgl"
#define SGL_GL_RENDERER_STRING "softgl (software rasterizer)"

/* "<major>.<minor> <vendor-specific>" (spec 6.1.11). OpenGL 2.1: every
 * feature of GL 1.2 (3D textures, BGRA and packed pixels, rescale normal,
 * separate specular colour, edge clamp, LOD control, DrawRangeElements,
 * antialiased points, lines and polygons), 1.3 (multitexture, cube maps,
 * compressed textures, multisample with real samples, transpose matrices,
 * border clamp, combine/dot3 environments), 1.4 (window position, point
 * parameters, separate blend functions, blend colour/equations, depth
 * textures and shadows, stencil wrap, mipmap generation, secondary colour,
 * fog coordinate, LOD bias, mirrored repeat), 1.5 (buffer objects,
 * occlusion queries, shadow functions), 2.0 (GLSL programs, generic
 * attributes, multiple draw buffers, non-power-of-two textures, point
 * sprites, two-sided stencil, separate blend equations) and 2.1 (GLSL
 * 1.20, pixel buffer objects, sRGB textures). docs/ARCHITECTURE.md says
 * what each part's limits are. */
#define SGL_GL_VERSION_STRING "2.1 softgl 0.1"
#define SGL_GL_VERSION_MAJOR 2
#define SGL_GL_VERSION_MINOR 1
/* "<major>.<minor>": GLSL 1.10 and 1.20 compile, link and run (glsl/,
 * geom/ and fragment/'s programs). */
#define SGL_GLSL_VERSION_STRING "1.20"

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
 *   GL_ARB/NV_texture_rectangle      GL_TEXTURE_RECTANGLE_ARB (level 0, clamps, unnormalized
 *                                    coordinates; texture/), sampler2DRect[Shadow] lookups
 *   GL_EXT_blend_color               glBlendColor{,EXT}, the four CONSTANT factors, GL_BLEND_COLOR
 *   GL_EXT_stencil_wrap              GL_INCR_WRAP/GL_DECR_WRAP (fragment/, tests/fragment, scene stencil_wrap)
 *   GL_ARB_window_pos                glWindowPos{2,3}{s,i,f,d}{,v}{,ARB}
 *   GL_EXT_blend_func_separate, _equation_separate, _minmax, _subtract
 *                                    glBlendFuncSeparate{,EXT}, glBlendEquation{,Separate}{,EXT}; the
 *                                    three equation extensions go in together (piglit gl-1.0-blend-func
 *                                    tests separate alpha equations when minmax is there on GL < 2.0)
 *   GL_ARB/EXT_point_parameters      glPointParameterf{,v}{,ARB,EXT}: size clamp and distance
 *                                    attenuation; the fade threshold only acts with multisampling
 *   GL_ARB_vertex_buffer_object      glGenBuffers..glGetBufferPointerv{,ARB}, arrays and indices from
 *                                    buffers (api/gl_buffer.c, gl_array.c; tests/api, vbo_* scenes)
 *   GL_ARB_texture_compression       glCompressedTex{Sub}Image{1,2,3}D{,ARB}, glGetCompressedTexImage
 *                                    {,ARB}, the generic formats; GL_EXT_texture_compression_s3tc: DXT1/3/5
 *                                    (texture/s3tc.c)
 *   GL_ARB_occlusion_query           glGenQueries..glGetQueryObjectuiv{,ARB}: GL_SAMPLES_PASSED counted
 *                                    by fragment/ (api/gl_query.c; tests/api/query_test.cpp)
 *   GL_EXT_texture3D, _copy_texture, _subtexture, _draw_range_elements, _secondary_color
 *                                    the GL 1.1-1.4 core commands under their EXT names
 *   GL_EXT_stencil_two_side          glActiveStencilFaceEXT, GL_STENCIL_TEST_TWO_SIDE_EXT: a third
 *                                    stencil set for back faces (state/context.h says how the
 *                                    three sets relate); GL_ATI_separate_stencil: glStencilFunc-
 *                                    SeparateATI (two functions), glStencilOpSeparateATI (tests/fragment,
 *                                    scene gl20_stencil_two_side)
 *   GL_ARB_texture_non_power_of_two  any size on every target, floor(size/2) mipmap levels, every
 *                                    wrap mode (tests/texture, scenes gl20_npot_*)
 *   GL_ARB_point_sprite              GL_POINT_SPRITE, GL_COORD_REPLACE per unit (raster/point.c, scene
 *                                    gl20_point_sprites); GL 2.0's GL_POINT_SPRITE_COORD_ORIGIN is
 *                                    rasterized and taken once GL_VERSION is 2.0
 *   GL_ARB_draw_buffers, GL_ATI_draw_buffers  glDrawBuffers{,ARB,ATI}, GL_DRAW_BUFFERi,
 *                                    GL_MAX_DRAW_BUFFERS = 8: the fixed-function colour goes to every
 *                                    listed buffer (tests/fbo, scene gl20_draw_buffers)
 *   GL_ARB/EXT_pixel_buffer_object   GL_PIXEL_PACK/UNPACK_BUFFER: every pixel command of
 *                                    softgl reads/writes the bound buffer, range, mapping and
 *                                    alignment errors, display lists, the client attribute stack
 *                                    (api/pixel_buffer.c; tests/pixels/pbo_test.cpp, pbo_pixels scene)
 *   GL_ARB_multisample               4 real samples per pixel in GLX/EGL configs with SAMPLE_BUFFERS 1
 *                                    (colour, depth, stencil per sample; coverage at the sample points;
 *                                    SAMPLE_ALPHA_TO_COVERAGE/ONE, glSampleCoverage{,ARB}; resolved on read)
 *   GL_EXT_framebuffer_multisample   glRenderbufferStorageMultisample{,EXT} (GL_MAX_SAMPLES 4),
 *                                    GL_RENDERBUFFER_SAMPLES, INCOMPLETE_MULTISAMPLE, blits resolving
 *   GL_EXT_packed_depth_stencil      DEPTH_STENCIL/UNSIGNED_INT_24_8 pixels (Draw/Read/CopyPixels, Tex
 *                                    and GetTexImage), DEPTH24_STENCIL8 renderbuffers and textures (the
 *                                    texture keeps its stencil beside the depths), GL_TEXTURE_STENCIL_SIZE
 *   GL_ARB_framebuffer_object        the unsuffixed framebuffer commands, GL 3.0 4.4 completeness (mixed
 *                                    sizes and formats; UNSUPPORTED when a depth/stencil texture or
 *                                    multisample renderbuffer is wider than the smallest image), DEPTH_STENCIL_ATTACHMENT, separate READ/DRAW
 *                                    bindings, glFramebufferTextureLayer (3D textures), the attachment's
 *                                    size/type/encoding queries, glBlitFramebuffer, glGenerateMipmap
 *   GL_EXT_texture_sRGB              the SRGB*, SLUMINANCE*, COMPRESSED_S* and sRGB S3TC formats,
 *                                    converted before filtering (texture/texture.c;
 *                                    tests/texture/texture_srgb_test.cpp, srgb_textures scene)
 *   GL_ARB_shader_objects, _vertex_shader, _fragment_shader, _shading_language_100
 *                                    every entry point under its ARB name (the GL 2.0 commands,
 *                                    glGetObjectParameter*ARB, glGetInfoLogARB, glGetHandleARB ...),
 *                                    GLSL 1.10/1.20 compiled (glsl/), linked (glsl/link*.c: uniforms,
 *                                    attributes, varyings, the limits of api/impl_limits.h) and run
 *                                    by the pipeline (geom/ vertex programs, fragment programs);
 *                                    GL_SHADING_LANGUAGE_VERSION_ARB "1.20" (tests/glsl/link_test,
 *                                    tests/api/shader_object_test)
 * The suffixed names of core commands are exported as the core functions
 * themselves (cmake/gen_alias_defsyms.cmake), for every extension that
 * tools/gen_headers.py lists. Not listed: GL_EXT_abgr (glReadPixels does
 * not take GL_ABGR_EXT), GL_EXT_texture_object (its names are not aliases
 * of the core ones in the registry), GL_MESA_window_pos (no glWindowPos4*),
 * GL_ARB_texture_rg, GL_EXT_texture_integer and the float formats (no
 * such texel storage). */
#define SGL_EXTENSION_LIST(X)             \
    X("GL_ARB_transpose_matrix")          \
    X("GL_EXT_bgra")                      \
    X("GL_EXT_packed_pixels")             \
    X("GL_EXT_rescale_normal")            \
    X("GL_EXT_separate_specular_color")   \
    X("GL_EXT_multi_draw_arrays")         \
    X("GL_EXT_draw_range_elements")       \
    X("GL_EXT_secondary_color")           \
    X("GL_EXT_fog_coord")                 \
    X("GL_EXT_texture3D")                 \
    X("GL_EXT_copy_texture")              \
    X("GL_EXT_subtexture")                \
    X("GL_ARB_vertex_buffer_object")      \
    X("GL_ARB_occlusion_query")           \
    X("GL_ARB_pixel_buffer_object")       \
    X("GL_EXT_pixel_buffer_object")       \
    /* Per-fragment operations and raster position (fragment/, tests/fragment): */ \
    X("GL_EXT_blend_color")               \
    X("GL_EXT_blend_func_separate")       \
    X("GL_EXT_blend_equation_separate")   \
    X("GL_EXT_blend_minmax")              \
    X("GL_EXT_blend_subtract")            \
    X("GL_ARB_point_parameters")          \
    X("GL_EXT_point_parameters")          \
    X("GL_EXT_stencil_wrap")              \
    X("GL_ARB_window_pos")                \
    X("GL_EXT_stencil_two_side")          \
    X("GL_ATI_separate_stencil")          \
    X("GL_ARB_point_sprite")              \
    X("GL_ARB_draw_buffers")              \
    X("GL_ATI_draw_buffers")              \
    /* Framebuffer objects (api/gl_framebuffer.c; tests/fbo, vs Mesa): */ \
    X("GL_EXT_framebuffer_object")        \
    X("GL_EXT_framebuffer_blit")          \
    X("GL_EXT_framebuffer_multisample")   \
    X("GL_EXT_packed_depth_stencil")      \
    X("GL_ARB_framebuffer_object")        \
    /* Multisample (fb/sample_store.h, fragment/ and raster/multisample.h; tests/multisample): */ \
    X("GL_ARB_multisample")               \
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
    X("GL_EXT_shadow_funcs")              \
    X("GL_ARB_texture_compression")       \
    X("GL_EXT_texture_compression_s3tc")  \
    X("GL_ARB_texture_non_power_of_two") \
    X("GL_EXT_texture_sRGB") \
    X("GL_ARB_texture_rectangle") \
    X("GL_NV_texture_rectangle") \
    /* GLSL (glsl/, api/gl_shader.c, gl_uniform.c; tests/glsl, tests/api): */ \
    X("GL_ARB_shader_objects")            \
    X("GL_ARB_vertex_shader")             \
    X("GL_ARB_fragment_shader")           \
    X("GL_ARB_shading_language_100")      \
    /* softgl's own (include/softgl/softgl.h; raster/hsr.h, tests/hsr): */ \
    X("GL_SOFTGL_hidden_surface")

/* The GL_EXTENSIONS string: the names separated by single spaces (spec
 * 6.1.11), built from the one table at compile time. */
#define SGL_EXTENSION_STRING_ITEM(name) name " "
#define SGL_GL_EXTENSIONS_STRING SGL_EXTENSION_LIST(SGL_EXTENSION_STRING_ITEM)

/* An OpenGL ES 1.1 context (api/gles1.h): "OpenGL ES-CM 1.1 <vendor
 * specific>" (ES 1.1 §6.1.5: the common profile says "CM"). */
#define SGL_GLES1_VERSION_STRING "OpenGL ES-CM 1.1 softgl 0.1"

/* Its extensions, as honest as the desktop table: every one's commands and
 * enums work in an ES context (the OES names of ES 1.1 core commands are
 * aliases of them in api/proc_table.c).
 *   GL_OES_byte_coordinates, GL_OES_fixed_point, GL_OES_single_precision,
 *   GL_OES_read_format, GL_OES_point_size_array, GL_OES_point_sprite,
 *   GL_OES_compressed_paletted_texture, GL_OES_matrix_get, GL_OES_query_matrix
 *                                    ES 1.1's own (api/gles1_*.c; tests/egl/gles1_*)
 *   GL_OES_stencil_wrap, GL_OES_texture_mirrored_repeat, GL_OES_element_index_uint,
 *   GL_EXT_texture_compression_dxt1, GL_EXT_blend_minmax, GL_EXT_multi_draw_arrays,
 *   GL_EXT_texture_lod_bias          the desktop features of the same enums and commands */
#define SGL_GLES1_EXTENSION_LIST(X)            \
    X("GL_OES_byte_coordinates")              \
    X("GL_OES_fixed_point")                   \
    X("GL_OES_single_precision")              \
    X("GL_OES_read_format")                   \
    X("GL_OES_point_size_array")              \
    X("GL_OES_point_sprite")                  \
    X("GL_OES_compressed_paletted_texture")   \
    X("GL_OES_matrix_get")                    \
    X("GL_OES_query_matrix")                  \
    X("GL_OES_stencil_wrap")                  \
    X("GL_OES_texture_mirrored_repeat")       \
    X("GL_OES_element_index_uint")            \
    X("GL_EXT_texture_compression_dxt1")      \
    X("GL_EXT_blend_minmax")                  \
    X("GL_EXT_multi_draw_arrays")             \
    X("GL_EXT_texture_lod_bias")
#define SGL_GLES1_EXTENSIONS_STRING SGL_GLES1_EXTENSION_LIST(SGL_EXTENSION_STRING_ITEM)

/* An OpenGL ES 2.0 context (api/gles2.h): "OpenGL ES N.M <vendor
 * specific>" and "OpenGL ES GLSL ES N.M <vendor specific>" (ES 2.0
 * §6.1.5; Mesa says "OpenGL ES 2.0 Mesa 22.3.6", "OpenGL ES GLSL ES
 * 1.0.16"). */
#define SGL_GLES2_VERSION_STRING "OpenGL ES 2.0 softgl 0.1"
#define SGL_GLES2_GLSL_VERSION_STRING "OpenGL ES GLSL ES 1.00 softgl 0.1"

/* Its extensions: desktop features of the same enums and commands.
 *   GL_OES_element_index_uint   glDrawElements of GL_UNSIGNED_INT
 *   GL_OES_texture_npot         GL 2.0's non-power-of-two textures, every wrap and filter
 *   GL_OES_rgb8_rgba8, GL_OES_depth24   renderbuffers of GL_RGB8/GL_RGBA8, GL_DEPTH_COMPONENT24
 *   GL_EXT_blend_minmax         GL_MIN/GL_MAX
 *   GL_OES_EGL_sync             EGL fence syncs of this context (winsys/egl/egl_sync.c) */
#define SGL_GLES2_EXTENSION_LIST(X)            \
    X("GL_OES_element_index_uint")            \
    X("GL_OES_texture_npot")                  \
    X("GL_OES_rgb8_rgba8")                    \
    X("GL_OES_depth24")                       \
    X("GL_EXT_blend_minmax")                  \
    X("GL_OES_EGL_sync")
#define SGL_GLES2_EXTENSIONS_STRING SGL_GLES2_EXTENSION_LIST(SGL_EXTENSION_STRING_ITEM)

#endif
