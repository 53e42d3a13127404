/* The built-in functions of GLSL 1.10/1.20 §8 as declarations. The stage
 * split follows §8.7 (the Lod lookups are vertex-only; the bias forms and
 * §8.8's derivatives fragment-only) and ftransform (§8.4) is vertex-only.
 * ARB_texture_rectangle's lookups are always declared, as its types are. */
#include "glsl/builtin_text.h"

static const char *const common[] = {
    /* §8.1 angle and trigonometry */
    "$G radians($G degrees);", "$G degrees($G radians);", "$G sin($G angle);", "$G cos($G angle);",
    "$G tan($G angle);", "$G asin($G x);", "$G acos($G x);", "$G atan($G y, $G x);", "$G atan($G y_over_x);",
    /* §8.2 exponential */
    "$G pow($G x, $G y);", "$G exp($G x);", "$G log($G x);", "$G exp2($G x);", "$G log2($G x);",
    "$G sqrt($G x);", "$G inversesqrt($G x);",
    /* §8.3 common */
    "$G abs($G x);", "$G sign($G x);", "$G floor($G x);", "$G ceil($G x);", "$G fract($G x);",
    "$G mod($G x, float y);", "$G mod($G x, $G y);",
    "$G min($G x, $G y);", "$G min($G x, float y);", "$G max($G x, $G y);", "$G max($G x, float y);",
    "$G clamp($G x, $G minVal, $G maxVal);", "$G clamp($G x, float minVal, float maxVal);",
    "$G mix($G x, $G y, $G a);", "$G mix($G x, $G y, float a);",
    "$G step($G edge, $G x);", "$G step(float edge, $G x);",
    "$G smoothstep($G edge0, $G edge1, $G x);", "$G smoothstep(float edge0, float edge1, $G x);",
    /* §8.4 geometric */
    "float length($G x);", "float distance($G p0, $G p1);", "float dot($G x, $G y);",
    "vec3 cross(vec3 x, vec3 y);", "$G normalize($G x);", "$G faceforward($G N, $G I, $G Nref);",
    "$G reflect($G I, $G N);", "$G refract($G I, $G N, float eta);",
    /* §8.5 matrix */
    "$M matrixCompMult($M x, $M y);",
    /* §8.6 vector relational */
    "$B lessThan($V x, $V y);", "$B lessThan($I x, $I y);",
    "$B lessThanEqual($V x, $V y);", "$B lessThanEqual($I x, $I y);",
    "$B greaterThan($V x, $V y);", "$B greaterThan($I x, $I y);",
    "$B greaterThanEqual($V x, $V y);", "$B greaterThanEqual($I x, $I y);",
    "$B equal($V x, $V y);", "$B equal($I x, $I y);", "$B equal($B x, $B y);",
    "$B notEqual($V x, $V y);", "$B notEqual($I x, $I y);", "$B notEqual($B x, $B y);",
    "bool any($B x);", "bool all($B x);", "$B not($B x);",
    /* §8.7 texture lookup, the forms of both stages */
    "vec4 texture1D(sampler1D sampler, float coord);",
    "vec4 texture1DProj(sampler1D sampler, vec2 coord);",
    "vec4 texture1DProj(sampler1D sampler, vec4 coord);",
    "vec4 texture2D(sampler2D sampler, vec2 coord);",
    "vec4 texture2DProj(sampler2D sampler, vec3 coord);",
    "vec4 texture2DProj(sampler2D sampler, vec4 coord);",
    "vec4 texture3D(sampler3D sampler, vec3 coord);",
    "vec4 texture3DProj(sampler3D sampler, vec4 coord);",
    "vec4 textureCube(samplerCube sampler, vec3 coord);",
    "vec4 shadow1D(sampler1DShadow sampler, vec3 coord);",
    "vec4 shadow2D(sampler2DShadow sampler, vec3 coord);",
    "vec4 shadow1DProj(sampler1DShadow sampler, vec4 coord);",
    "vec4 shadow2DProj(sampler2DShadow sampler, vec4 coord);",
    /* ARB_texture_rectangle */
    "vec4 texture2DRect(sampler2DRect sampler, vec2 coord);",
    "vec4 texture2DRectProj(sampler2DRect sampler, vec3 coord);",
    "vec4 texture2DRectProj(sampler2DRect sampler, vec4 coord);",
    "vec4 shadow2DRect(sampler2DRectShadow sampler, vec3 coord);",
    "vec4 shadow2DRectProj(sampler2DRectShadow sampler, vec4 coord);",
    /* §8.9 noise */
    "float noise1($G x);", "vec2 noise2($G x);", "vec3 noise3($G x);", "vec4 noise4($G x);",
};

static const char *const since_120[] = {
    "$M outerProduct($C c, $R r);",
    "$T transpose($M m);",
};

static const char *const vertex_only[] = {
    "vec4 ftransform();",
    "vec4 texture1DLod(sampler1D sampler, float coord, float lod);",
    "vec4 texture1DProjLod(sampler1D sampler, vec2 coord, float lod);",
    "vec4 texture1DProjLod(sampler1D sampler, vec4 coord, float lod);",
    "vec4 texture2DLod(sampler2D sampler, vec2 coord, float lod);",
    "vec4 texture2DProjLod(sampler2D sampler, vec3 coord, float lod);",
    "vec4 texture2DProjLod(sampler2D sampler, vec4 coord, float lod);",
    "vec4 texture3DLod(sampler3D sampler, vec3 coord, float lod);",
    "vec4 texture3DProjLod(sampler3D sampler, vec4 coord, float lod);",
    "vec4 textureCubeLod(samplerCube sampler, vec3 coord, float lod);",
    "vec4 shadow1DLod(sampler1DShadow sampler, vec3 coord, float lod);",
    "vec4 shadow2DLod(sampler2DShadow sampler, vec3 coord, float lod);",
    "vec4 shadow1DProjLod(sampler1DShadow sampler, vec4 coord, float lod);",
    "vec4 shadow2DProjLod(sampler2DShadow sampler, vec4 coord, float lod);",
};

static const char *const fragment_only[] = {
    "vec4 texture1D(sampler1D sampler, float coord, float bias);",
    "vec4 texture1DProj(sampler1D sampler, vec2 coord, float bias);",
    "vec4 texture1DProj(sampler1D sampler, vec4 coord, float bias);",
    "vec4 texture2D(sampler2D sampler, vec2 coord, float bias);",
    "vec4 texture2DProj(sampler2D sampler, vec3 coord, float bias);",
    "vec4 texture2DProj(sampler2D sampler, vec4 coord, float bias);",
    "vec4 texture3D(sampler3D sampler, vec3 coord, float bias);",
    "vec4 texture3DProj(sampler3D sampler, vec4 coord, float bias);",
    "vec4 textureCube(samplerCube sampler, vec3 coord, float bias);",
    "vec4 shadow1D(sampler1DShadow sampler, vec3 coord, float bias);",
    "vec4 shadow2D(sampler2DShadow sampler, vec3 coord, float bias);",
    "vec4 shadow1DProj(sampler1DShadow sampler, vec4 coord, float bias);",
    "vec4 shadow2DProj(sampler2DShadow sampler, vec4 coord, float bias);",
    /* §8.8 fragment processing */
    "$G dFdx($G p);", "$G dFdy($G p);", "$G fwidth($G p);",
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* One declaration of the version (GLSL ES 1.00 has a subset: builtin_es.c). */
static void declare(sgl_glsl_strbuf *b, const char *decl, int version)
{
    if (version != 100 || sgl_glsl_builtin_es_has_function(decl))
        sgl_glsl_strbuf_template(b, decl, version);
}

void sgl_glsl_builtin_functions(sgl_glsl_strbuf *b, int version, int stage)
{
    for (size_t i = 0; i < COUNT(common); i++)
        declare(b, common[i], version);
    if (version >= 120)
        for (size_t i = 0; i < COUNT(since_120); i++)
            declare(b, since_120[i], version);
    if (stage == 0)
        for (size_t i = 0; i < COUNT(vertex_only); i++)
            declare(b, vertex_only[i], version);
    else
        for (size_t i = 0; i < COUNT(fragment_only); i++)
            declare(b, fragment_only[i], version);
}
