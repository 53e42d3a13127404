/* The built-in variables and constants of GLSL 1.10/1.20 §7 as
 * declarations: the special variables (§7.1, §7.2), the vertex attributes
 * (§7.3), the implementation constants (§7.4) from softgl's limits, the
 * fixed-function state as uniforms (§7.5) and the built-in varyings (§7.6).
 *
 * How a shader may use each one is said by its qualifier: outputs are plain
 * globals (writable), fragment inputs such as gl_FragCoord are varyings
 * (read-only there, §4.3.6), state is uniform. gl_TexCoord is unsized, at
 * most gl_MaxTextureCoords long (§7.6). */
#include "glsl/builtin_text.h"

static void constants(sgl_glsl_strbuf *b, const sgl_glsl_limits *l)
{
    sgl_glsl_strbuf_printf(b, "const int gl_MaxLights = %d;\n", l->max_lights);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxClipPlanes = %d;\n", l->max_clip_planes);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxTextureUnits = %d;\n", l->max_texture_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxTextureCoords = %d;\n", l->max_texture_coords);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexAttribs = %d;\n", l->max_vertex_attribs);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexUniformComponents = %d;\n", l->max_vertex_uniform_components);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVaryingFloats = %d;\n", l->max_varying_floats);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexTextureImageUnits = %d;\n", l->max_vertex_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxCombinedTextureImageUnits = %d;\n",
                           l->max_combined_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxTextureImageUnits = %d;\n", l->max_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxFragmentUniformComponents = %d;\n",
                           l->max_fragment_uniform_components);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxDrawBuffers = %d;\n", l->max_draw_buffers);
}

static const char state[] =
    "uniform mat4 gl_ModelViewMatrix;\n"
    "uniform mat4 gl_ProjectionMatrix;\n"
    "uniform mat4 gl_ModelViewProjectionMatrix;\n"
    "uniform mat4 gl_TextureMatrix[gl_MaxTextureCoords];\n"
    "uniform mat3 gl_NormalMatrix;\n"
    "uniform mat4 gl_ModelViewMatrixInverse;\n"
    "uniform mat4 gl_ProjectionMatrixInverse;\n"
    "uniform mat4 gl_ModelViewProjectionMatrixInverse;\n"
    "uniform mat4 gl_TextureMatrixInverse[gl_MaxTextureCoords];\n"
    "uniform mat4 gl_ModelViewMatrixTranspose;\n"
    "uniform mat4 gl_ProjectionMatrixTranspose;\n"
    "uniform mat4 gl_ModelViewProjectionMatrixTranspose;\n"
    "uniform mat4 gl_TextureMatrixTranspose[gl_MaxTextureCoords];\n"
    "uniform mat4 gl_ModelViewMatrixInverseTranspose;\n"
    "uniform mat4 gl_ProjectionMatrixInverseTranspose;\n"
    "uniform mat4 gl_ModelViewProjectionMatrixInverseTranspose;\n"
    "uniform mat4 gl_TextureMatrixInverseTranspose[gl_MaxTextureCoords];\n"
    "uniform float gl_NormalScale;\n"
    "struct gl_DepthRangeParameters { float near; float far; float diff; };\n"
    "uniform gl_DepthRangeParameters gl_DepthRange;\n"
    "uniform vec4 gl_ClipPlane[gl_MaxClipPlanes];\n"
    "struct gl_PointParameters { float size; float sizeMin; float sizeMax; float fadeThresholdSize;\n"
    "  float distanceConstantAttenuation; float distanceLinearAttenuation;\n"
    "  float distanceQuadraticAttenuation; };\n"
    "uniform gl_PointParameters gl_Point;\n"
    "struct gl_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular;\n"
    "  float shininess; };\n"
    "uniform gl_MaterialParameters gl_FrontMaterial;\n"
    "uniform gl_MaterialParameters gl_BackMaterial;\n"
    "struct gl_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position;\n"
    "  vec4 halfVector; vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff;\n"
    "  float constantAttenuation; float linearAttenuation; float quadraticAttenuation; };\n"
    "uniform gl_LightSourceParameters gl_LightSource[gl_MaxLights];\n"
    "struct gl_LightModelParameters { vec4 ambient; };\n"
    "uniform gl_LightModelParameters gl_LightModel;\n"
    "struct gl_LightModelProducts { vec4 sceneColor; };\n"
    "uniform gl_LightModelProducts gl_FrontLightModelProduct;\n"
    "uniform gl_LightModelProducts gl_BackLightModelProduct;\n"
    "struct gl_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };\n"
    "uniform gl_LightProducts gl_FrontLightProduct[gl_MaxLights];\n"
    "uniform gl_LightProducts gl_BackLightProduct[gl_MaxLights];\n"
    "uniform vec4 gl_TextureEnvColor[gl_MaxTextureUnits];\n"
    "uniform vec4 gl_EyePlaneS[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_EyePlaneT[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_EyePlaneR[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_EyePlaneQ[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_ObjectPlaneS[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_ObjectPlaneT[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_ObjectPlaneR[gl_MaxTextureCoords];\n"
    "uniform vec4 gl_ObjectPlaneQ[gl_MaxTextureCoords];\n"
    "struct gl_FogParameters { vec4 color; float density; float start; float end; float scale; };\n"
    "uniform gl_FogParameters gl_Fog;\n";

static const char vertex[] =
    "vec4 gl_Position;\n"
    "float gl_PointSize;\n"
    "vec4 gl_ClipVertex;\n"
    "attribute vec4 gl_Color;\n"
    "attribute vec4 gl_SecondaryColor;\n"
    "attribute vec3 gl_Normal;\n"
    "attribute vec4 gl_Vertex;\n"
    "attribute vec4 gl_MultiTexCoord0;\n"
    "attribute vec4 gl_MultiTexCoord1;\n"
    "attribute vec4 gl_MultiTexCoord2;\n"
    "attribute vec4 gl_MultiTexCoord3;\n"
    "attribute vec4 gl_MultiTexCoord4;\n"
    "attribute vec4 gl_MultiTexCoord5;\n"
    "attribute vec4 gl_MultiTexCoord6;\n"
    "attribute vec4 gl_MultiTexCoord7;\n"
    "attribute float gl_FogCoord;\n"
    "varying vec4 gl_FrontColor;\n"
    "varying vec4 gl_BackColor;\n"
    "varying vec4 gl_FrontSecondaryColor;\n"
    "varying vec4 gl_BackSecondaryColor;\n"
    "varying vec4 gl_TexCoord[];\n"
    "varying float gl_FogFragCoord;\n";

static const char fragment[] =
    "varying vec4 gl_FragCoord;\n"
    "varying bool gl_FrontFacing;\n"
    "vec4 gl_FragColor;\n"
    "vec4 gl_FragData[gl_MaxDrawBuffers];\n"
    "float gl_FragDepth;\n"
    "varying vec4 gl_Color;\n"
    "varying vec4 gl_SecondaryColor;\n"
    "varying vec4 gl_TexCoord[];\n"
    "varying float gl_FogFragCoord;\n";

void sgl_glsl_builtin_variables(sgl_glsl_strbuf *b, int version, int stage, const sgl_glsl_limits *l)
{
    if (version == 100) {
        sgl_glsl_builtin_es_variables(b, stage, l);
        return;
    }
    constants(b, l);
    sgl_glsl_strbuf_template(b, state, version);
    sgl_glsl_strbuf_template(b, stage == 0 ? vertex : fragment, version);
    /* GLSL 1.20 §7.2 adds point sprites' coordinate. */
    if (stage == 1 && version >= 120)
        sgl_glsl_strbuf_template(b, "varying vec2 gl_PointCoord;", version);
}
