// The GLSL program linker (src/glsl/link*.c, glsl/program.h): real shader
// sources compiled by the front end and linked; the tables the API and
// the pipeline read (uniform block, active uniforms, locations, samplers,
// state uniforms, attributes, varyings) and the link errors of GL 2.1
// §2.15.2-2.15.3 and GLSL 1.20 §4.3, §4.3.6, §6.1.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

extern "C" {
#include "glsl/program.h"
}

namespace {

struct Link {
    std::vector<sgl_glsl_shader *> shaders;
    std::vector<sgl_glsl_attrib_binding> bindings;
    sgl_glsl_log log{};
    sgl_glsl_program *prog = nullptr;

    Link &vs(const std::string &src) { return add(SGL_GLSL_STAGE_VERTEX, src); }
    Link &fs(const std::string &src) { return add(SGL_GLSL_STAGE_FRAGMENT, src); }
    Link &add(sgl_glsl_stage stage, const std::string &src)
    {
        sgl_glsl_log clog{};
        const char *s = src.c_str();
        sgl_glsl_shader *sh = sgl_glsl_compile(stage, &s, nullptr, 1, nullptr, &clog);
        EXPECT_TRUE(sh && sh->compiled) << sgl_glsl_log_text(&clog) << src;
        sgl_glsl_log_free(&clog);
        shaders.push_back(sh);
        return *this;
    }
    Link &bind(const char *name, unsigned index)
    {
        bindings.push_back({name, index});
        return *this;
    }
    bool link()
    {
        prog = sgl_glsl_link(shaders.data(), (int)shaders.size(), bindings.data(), (int)bindings.size(), &log);
        return prog != nullptr;
    }
    std::string text() const { return sgl_glsl_log_text(&log); }
    ~Link()
    {
        sgl_glsl_program_unref(prog);
        for (sgl_glsl_shader *s : shaders) sgl_glsl_shader_free(s);
        sgl_glsl_log_free(&log);
    }
    const sgl_glsl_uniform *uniform(const char *name) const
    {
        for (int i = 0; i < prog->uniform_count; i++)
            if (!strcmp(prog->uniforms[i].name, name)) return &prog->uniforms[i];
        return nullptr;
    }
    const sgl_glsl_attribute *attribute(const char *name) const
    {
        for (int i = 0; i < prog->attribute_count; i++)
            if (!strcmp(prog->attributes[i].name, name)) return &prog->attributes[i];
        return nullptr;
    }
    const sgl_glsl_state_uniform *state(const char *name) const
    {
        for (int i = 0; i < prog->state_count; i++)
            if (!strcmp(prog->state[i].name, name)) return &prog->state[i];
        return nullptr;
    }
    float word_f(uint32_t w) const
    {
        float f;
        memcpy(&f, &prog->block[w], sizeof f);
        return f;
    }
};

const char *kPassFs = "void main() { gl_FragColor = vec4(1.0); }\n";
const char *kPassVs = "void main() { gl_Position = gl_Vertex; }\n";

// GL 2.1 §2.15.3: active uniforms are the statically used ones; arrays of
// a basic type are one entry "a[0]" with their size, structs one entry per
// member; each element of an array has its own location.
TEST(Link, UniformTableNamesLeavesAndLocations)
{
    Link l;
    l.vs("struct S { float f; vec3 v[2]; };\n"
         "uniform S s;\n"
         "uniform S arr[2];\n"
         "uniform vec4 a[3];\n"
         "uniform float unused;\n"
         "uniform mat3 m;\n"
         "void main() { gl_Position = gl_Vertex * s.f + a[1] + vec4(arr[1].v[0], m[0].x); }\n")
        .fs(kPassFs);
    ASSERT_TRUE(l.link()) << l.text();
    EXPECT_EQ(l.uniform("unused"), nullptr);
    const sgl_glsl_uniform *sf = l.uniform("s.f"), *sv = l.uniform("s.v[0]"), *a = l.uniform("a[0]");
    const sgl_glsl_uniform *af = l.uniform("arr[1].f"), *av = l.uniform("arr[1].v[0]"), *m = l.uniform("m");
    ASSERT_TRUE(sf && sv && a && af && av && m);
    EXPECT_NE(l.uniform("arr[0].f"), nullptr);
    EXPECT_EQ(sf->gl_type, (GLenum)GL_FLOAT);
    EXPECT_EQ(sv->gl_type, (GLenum)GL_FLOAT_VEC3);
    EXPECT_EQ(sv->size, 2);
    EXPECT_EQ(a->gl_type, (GLenum)GL_FLOAT_VEC4);
    EXPECT_EQ(a->size, 3);
    EXPECT_EQ(m->gl_type, (GLenum)GL_FLOAT_MAT3);
    EXPECT_EQ(m->elem_words, 9u);
    // the layout: s (1 + 6 words), arr (2 x 7), a (12), unused (1), m (9)
    EXPECT_EQ(sf->offset, 0u);
    EXPECT_EQ(sv->offset, 1u);
    EXPECT_EQ(af->offset, 7u + 7u);
    EXPECT_EQ(av->offset, 7u + 7u + 1u);
    EXPECT_EQ(a->offset, 21u);
    EXPECT_EQ(m->offset, 21u + 12u + 1u);
    EXPECT_EQ(l.prog->block_words, 43u);
    // locations: one per element, every location maps back to its entry
    std::vector<bool> seen(l.prog->location_count, false);
    for (int i = 0; i < l.prog->uniform_count; i++) {
        const sgl_glsl_uniform *u = &l.prog->uniforms[i];
        if (u->builtin) continue;
        for (int e = 0; e < u->size; e++) {
            ASSERT_LT(u->location + e, l.prog->location_count);
            EXPECT_FALSE(seen[u->location + e]);
            seen[u->location + e] = true;
            EXPECT_EQ(l.prog->locations[u->location + e].uniform, i);
            EXPECT_EQ(l.prog->locations[u->location + e].element, e);
        }
    }
    for (bool b : seen) EXPECT_TRUE(b);
}

// GLSL 1.20 §4.3.5: a uniform's initializer is its value at link time;
// uninitialized ones are 0.
TEST(Link, UniformInitializersFillTheBlock)
{
    Link l;
    l.vs("#version 120\nuniform vec2 v = vec2(1.5, -2.0);\nuniform int i = 7;\nuniform bool b = true;\n"
         "uniform float z;\n"
         "void main() { gl_Position = vec4(v, float(i) + z, b ? 1.0 : 0.0); }\n")
        .fs(kPassFs);
    ASSERT_TRUE(l.link()) << l.text();
    const sgl_glsl_uniform *v = l.uniform("v"), *i = l.uniform("i"), *b = l.uniform("b"), *z = l.uniform("z");
    ASSERT_TRUE(v && i && b && z);
    EXPECT_EQ(l.word_f(v->offset), 1.5f);
    EXPECT_EQ(l.word_f(v->offset + 1), -2.0f);
    EXPECT_EQ((int32_t)l.prog->block[i->offset], 7);
    EXPECT_EQ(l.prog->block[b->offset], 1u);
    EXPECT_EQ(l.prog->block[z->offset], 0u);
    EXPECT_EQ(b->gl_type, (GLenum)GL_BOOL);
}

// A uniform both stages declare is one uniform (GL 2.1 §2.15.3); their
// types and initializers must agree.
TEST(Link, UniformsSharedAcrossStagesMustAgree)
{
    Link l;
    l.vs("uniform vec4 c;\nvoid main() { gl_Position = gl_Vertex + c; }\n")
        .fs("uniform vec4 c;\nvoid main() { gl_FragColor = c; }\n");
    ASSERT_TRUE(l.link()) << l.text();
    int n = 0;
    for (int i = 0; i < l.prog->uniform_count; i++) n += !strcmp(l.prog->uniforms[i].name, "c");
    EXPECT_EQ(n, 1);

    Link bad;
    bad.vs("uniform vec4 c;\nvoid main() { gl_Position = gl_Vertex + c; }\n")
        .fs("uniform vec3 c;\nvoid main() { gl_FragColor = vec4(c, 1.0); }\n");
    EXPECT_FALSE(bad.link());
    EXPECT_NE(bad.text().find("error: uniform `c' declared as type `vec4' and type `vec3'"), std::string::npos)
        << bad.text();

    Link init;
    init.vs("#version 120\nuniform float k = 1.0;\nvoid main() { gl_Position = gl_Vertex * k; }\n")
        .fs("#version 120\nuniform float k = 2.0;\nvoid main() { gl_FragColor = vec4(k); }\n");
    EXPECT_FALSE(init.link());
    EXPECT_NE(init.text().find("initializers for uniform `k' have differing values"), std::string::npos)
        << init.text();
}

// Samplers: a block word holding the unit (0 until glUniform1i), one
// sampler entry per stage that uses it.
TEST(Link, SamplersPerStage)
{
    Link l;
    l.vs("uniform sampler2D t;\nvoid main() { gl_Position = texture2DLod(t, gl_Vertex.xy, 0.0); }\n")
        .fs("uniform sampler2D t;\nuniform samplerCube c[2];\n"
            "void main() { gl_FragColor = texture2D(t, vec2(0.5)) + textureCube(c[1], vec3(1.0)); }\n");
    ASSERT_TRUE(l.link()) << l.text();
    ASSERT_EQ(l.prog->sampler_count, 4); // t in each stage, c[0], c[1]
    const sgl_glsl_uniform *t = l.uniform("t"), *c = l.uniform("c[0]");
    ASSERT_TRUE(t && c);
    EXPECT_EQ(t->gl_type, (GLenum)GL_SAMPLER_2D);
    EXPECT_EQ(c->gl_type, (GLenum)GL_SAMPLER_CUBE);
    EXPECT_EQ(c->size, 2);
    int vertex = 0, fragment = 0;
    for (int i = 0; i < l.prog->sampler_count; i++) {
        const sgl_glsl_sampler *s = &l.prog->samplers[i];
        (s->stage == SGL_GLSL_STAGE_VERTEX ? vertex : fragment)++;
        if (s->unit_word == t->offset) {
            EXPECT_EQ(s->dim, SGL_GLSL_SAMPLER_2D);
        }
        if (s->unit_word == c->offset + 1) {
            EXPECT_EQ(s->dim, SGL_GLSL_SAMPLER_CUBE);
        }
        EXPECT_EQ(l.prog->block[s->unit_word], 0u);
    }
    EXPECT_EQ(vertex, 1);
    EXPECT_EQ(fragment, 3);
    EXPECT_GE(t->sampler, 0);
}

// Built-in state the shaders read is listed (as Mesa does, location -1)
// and recorded for the pipeline; ftransform reads the MVP matrix.
TEST(Link, StateUniformsAndFtransform)
{
    Link l;
    l.vs("uniform vec4 color;\n"
         "void main() { gl_Position = ftransform(); gl_FrontColor = color * gl_LightSource[1].diffuse; }\n")
        .fs("void main() { gl_FragColor = gl_Color * gl_Fog.color; }\n");
    ASSERT_TRUE(l.link()) << l.text();
    const sgl_glsl_state_uniform *mvp = l.state("gl_ModelViewProjectionMatrix");
    const sgl_glsl_state_uniform *light = l.state("gl_LightSource"), *fog = l.state("gl_Fog");
    ASSERT_TRUE(mvp && light && fog);
    EXPECT_EQ(mvp->words, 16u);
    EXPECT_EQ(light->type->base, SGL_GLSL_ARRAY);
    EXPECT_EQ(light->type->length, 8);
    EXPECT_EQ(light->words, (uint32_t)sgl_glsl_type_components(light->type));
    EXPECT_LE(fog->offset + fog->words, l.prog->block_words);
    const sgl_glsl_uniform *u = l.uniform("gl_ModelViewProjectionMatrix");
    ASSERT_NE(u, nullptr);
    EXPECT_TRUE(u->builtin);
    EXPECT_EQ(u->location, -1);
    EXPECT_EQ(u->gl_type, (GLenum)GL_FLOAT_MAT4);
    EXPECT_NE(l.uniform("color"), nullptr);
    // the state arrays of structs list the elements used (as Mesa does),
    // all of them for a run-time index; the block holds all eight
    EXPECT_NE(l.uniform("gl_LightSource[1].diffuse"), nullptr);
    EXPECT_NE(l.uniform("gl_LightSource[0].diffuse"), nullptr);
    EXPECT_EQ(l.uniform("gl_LightSource[2].diffuse"), nullptr);
    Link dyn;
    dyn.vs("uniform int i;\nvoid main() { gl_Position = gl_LightSource[i].position; }\n").fs(kPassFs);
    ASSERT_TRUE(dyn.link()) << dyn.text();
    EXPECT_NE(dyn.uniform("gl_LightSource[7].position"), nullptr);
    // ftransform reads gl_Vertex: generic attribute 0
    EXPECT_EQ(l.prog->generic_attribs_read & 1u, 1u);
}

// GL 2.1 §2.15.3: bound attributes keep their binding, the others take free
// generic locations from 1, a matN takes N; conventional ones are listed
// with location -1.
TEST(Link, AttributeLocations)
{
    Link l;
    l.vs("attribute vec4 pos;\nattribute mat3 m;\nattribute vec2 uv;\nattribute float unused;\n"
         "void main() { gl_Position = pos + vec4(m * vec3(uv, 1.0), 0.0) + gl_Vertex + vec4(gl_Normal, 0.0); }\n")
        .fs(kPassFs)
        .bind("uv", 2)
        .bind("unused", 9);
    ASSERT_TRUE(l.link()) << l.text();
    const sgl_glsl_attribute *pos = l.attribute("pos"), *m = l.attribute("m"), *uv = l.attribute("uv");
    ASSERT_TRUE(pos && m && uv);
    EXPECT_EQ(l.attribute("unused"), nullptr);
    EXPECT_EQ(uv->location, 2);
    EXPECT_EQ(pos->location, 1);
    EXPECT_EQ(m->location, 3); // 3, 4, 5
    EXPECT_EQ(m->gl_type, (GLenum)GL_FLOAT_MAT3);
    EXPECT_EQ(l.prog->generic_attribs_read, 0x3fu);
    const sgl_glsl_attribute *v = l.attribute("gl_Vertex"), *n = l.attribute("gl_Normal");
    ASSERT_TRUE(v && n);
    EXPECT_EQ(v->location, -1);
    EXPECT_EQ(n->gl_type, (GLenum)GL_FLOAT_VEC3);
}

TEST(Link, TooManyAttributesFail)
{
    std::string src;
    for (int i = 0; i < 4; i++) src += "attribute mat4 m" + std::to_string(i) + ";\n";
    src += "void main() { gl_Position = gl_Vertex + m0[0] + m1[0] + m2[0] + m3[0]; }\n";
    Link l;
    l.vs(src).fs(kPassFs);
    EXPECT_FALSE(l.link()); // 16 locations, 0 is gl_Vertex's
    EXPECT_NE(l.text().find("error: too many vertex attributes"), std::string::npos) << l.text();

    Link bound;
    bound.vs("attribute mat4 m;\nvoid main() { gl_Position = m[0]; }\n").fs(kPassFs).bind("m", 14);
    EXPECT_FALSE(bound.link());
    EXPECT_NE(bound.text().find("bound to location 14"), std::string::npos) << bound.text();
}

// GLSL 1.20 §4.3.6: a varying the fragment shader reads must be declared
// by the vertex shader with the same type; user varyings are packed.
TEST(Link, VaryingsMatchAndPack)
{
    Link l;
    l.vs("varying vec3 a;\nvarying float b;\nvarying vec2 unread;\n"
         "void main() { gl_Position = gl_Vertex; a = vec3(1.0); b = 2.0; unread = vec2(0.0); }\n")
        .fs("varying vec3 a;\nvarying float b;\nvoid main() { gl_FragColor = vec4(a, b); }\n");
    ASSERT_TRUE(l.link()) << l.text();
    EXPECT_EQ(l.prog->user_varying_floats, 4);

    Link missing;
    missing.vs(kPassVs).fs("varying vec4 v;\nvoid main() { gl_FragColor = v; }\n");
    EXPECT_FALSE(missing.link());
    EXPECT_NE(missing.text().find("error: fragment shader varying v not written by vertex shader"),
              std::string::npos)
        << missing.text();

    Link type;
    type.vs("varying vec4 v;\nvoid main() { gl_Position = gl_Vertex; v = gl_Vertex; }\n")
        .fs("varying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n");
    EXPECT_FALSE(type.link());
    EXPECT_NE(type.text().find("declared as type `vec4', but fragment shader input declared as type `vec3'"),
              std::string::npos)
        << type.text();

    // GLSL 1.20 §4.3.6: invariant on both sides or neither
    Link inv;
    inv.vs("#version 120\ninvariant varying vec4 v;\nvoid main() { gl_Position = gl_Vertex; v = gl_Vertex; }\n")
        .fs("#version 120\nvarying vec4 v;\nvoid main() { gl_FragColor = v; }\n");
    EXPECT_FALSE(inv.link());
    EXPECT_NE(inv.text().find("varying `v' is invariant in the vertex shader only"), std::string::npos) << inv.text();

    // §4.6.1: #pragma STDGL invariant(all) makes the vertex shader's varyings invariant
    Link pragma_all;
    pragma_all.vs("#version 120\n#pragma STDGL invariant(all)\nvarying vec4 v;\n"
                  "void main() { gl_Position = gl_Vertex; v = gl_Vertex; }\n")
        .fs("#version 120\ninvariant varying vec4 v;\nvoid main() { gl_FragColor = v; }\n");
    EXPECT_TRUE(pragma_all.link()) << pragma_all.text();
    Link pragma_fs_only;
    pragma_fs_only.vs("#version 120\n#pragma STDGL invariant(all)\nvarying vec4 v;\n"
                      "void main() { gl_Position = gl_Vertex; v = gl_Vertex; }\n")
        .fs("#version 120\nvarying vec4 v;\nvoid main() { gl_FragColor = v; }\n");
    EXPECT_FALSE(pragma_fs_only.link());
    EXPECT_NE(pragma_fs_only.text().find("varying `v' is invariant in the vertex shader only"), std::string::npos)
        << pragma_fs_only.text();

    // declared but unused by the fragment shader: no error, no slot
    Link unused;
    unused.vs(kPassVs).fs("varying vec4 v;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
    EXPECT_TRUE(unused.link()) << unused.text();
    EXPECT_EQ(unused.prog->user_varying_floats, 0);
}

TEST(Link, TooManyVaryingFloatsFail)
{
    std::string decl, write, read;
    for (int i = 0; i < 17; i++) {
        decl += "varying vec4 v" + std::to_string(i) + ";\n";
        write += " v" + std::to_string(i) + " = gl_Vertex;";
        read += " + v" + std::to_string(i);
    }
    Link l;
    l.vs(decl + "void main() { gl_Position = gl_Vertex;" + write + " }\n")
        .fs(decl + "void main() { gl_FragColor = vec4(0.0)" + read + "; }\n");
    EXPECT_FALSE(l.link());
    EXPECT_NE(l.text().find("too many varying components: 68 (at most 64)"), std::string::npos) << l.text();
}

// GL 2.1 §2.15.2: a stage may be absent (fixed function does it); one main
// per stage; calls resolve across the shader objects of a stage.
TEST(Link, StagesAndFunctionsAcrossShaders)
{
    Link only_fs;
    only_fs.fs(kPassFs);
    ASSERT_TRUE(only_fs.link()) << only_fs.text();
    EXPECT_EQ(only_fs.prog->attribute_count, 0);
    EXPECT_TRUE(only_fs.prog->fragment_data_written & (1u << 31));

    Link split;
    split.vs("vec4 f(vec4 x);\nvoid main() { gl_Position = f(gl_Vertex); }\n")
        .vs("vec4 f(vec4 x) { return x * 2.0; }\n")
        .fs(kPassFs);
    EXPECT_TRUE(split.link()) << split.text();

    Link undefined;
    undefined.vs("vec4 f(vec4 x);\nvoid main() { gl_Position = f(gl_Vertex); }\n")
        .vs("vec4 f(vec3 x) { return vec4(x, 1.0); }\n")
        .fs(kPassFs);
    EXPECT_FALSE(undefined.link());
    EXPECT_NE(undefined.text().find("error: function `f' is called but never defined"), std::string::npos)
        << undefined.text();

    // a branch a known condition never takes needs no definitions (as Mesa
    // folds it; pow(x, 0.0) is 1 for any x), one that may run does
    Link dead;
    dead.vs(kPassVs).fs("#version 120\nvoid missing();\nuniform float v;\n"
                        "void main() { gl_FragColor = vec4(1.0); if (false) missing();\n"
                        "  else if (pow(v, 0.0) != 1.0 || sqrt(4.0) != 2.0) missing(); }\n");
    EXPECT_TRUE(dead.link()) << dead.text();
    Link live;
    live.vs(kPassVs).fs("void missing();\nuniform float v;\n"
                        "void main() { gl_FragColor = vec4(1.0); if (pow(v, 1.0) != 1.0) missing(); }\n");
    EXPECT_FALSE(live.link());

    Link two_mains;
    two_mains.fs(kPassFs).fs(kPassFs);
    EXPECT_FALSE(two_mains.link());
    EXPECT_NE(two_mains.text().find("function `main' is multiply defined"), std::string::npos) << two_mains.text();

    Link no_main;
    no_main.vs("vec4 f(vec4 x) { return x; }\n").fs(kPassFs);
    EXPECT_FALSE(no_main.link());
    EXPECT_NE(no_main.text().find("error: vertex shader lacks `main'"), std::string::npos) << no_main.text();

    // recursion through two shader objects (GLSL 1.20 §6.1)
    Link cycle;
    cycle.vs("float g(float x);\nfloat f(float x) { return g(x); }\n"
             "void main() { gl_Position = vec4(f(1.0)); }\n")
        .vs("float f(float x);\nfloat g(float x) { return f(x); }\n")
        .fs(kPassFs);
    EXPECT_FALSE(cycle.link());
    EXPECT_NE(cycle.text().find("is recursive"), std::string::npos) << cycle.text();
}

// GLSL 1.20 §4.3: globals of one name in the shaders of a stage are one
// variable and must agree in type.
TEST(Link, GlobalsOfAStageAgree)
{
    Link l;
    l.fs("uniform float k;\nvoid main() { gl_FragColor = vec4(k); }\n").fs("uniform int k;\nvoid unused() {}\n");
    EXPECT_FALSE(l.link());
    EXPECT_NE(l.text().find("`k' declared as type `float' and type `int'"), std::string::npos) << l.text();

    Link structs;
    structs.vs("struct S { float a; };\nuniform S s;\nvoid main() { gl_Position = vec4(s.a); }\n")
        .fs("struct S { int a; };\nuniform S s;\nvoid main() { gl_FragColor = vec4(float(s.a)); }\n");
    EXPECT_FALSE(structs.link());
}

// What the pipeline needs to know of the outputs.
TEST(Link, OutputFlags)
{
    Link l;
    l.vs("void main() { gl_Position = gl_Vertex; gl_PointSize = 4.0; gl_ClipVertex = gl_Vertex; }\n")
        .fs("void main() { gl_FragData[0] = vec4(1.0); gl_FragDepth = 0.5; }\n");
    ASSERT_TRUE(l.link()) << l.text();
    EXPECT_TRUE(l.prog->writes_point_size);
    EXPECT_TRUE(l.prog->writes_clip_vertex);
    EXPECT_TRUE(l.prog->fragment_writes_depth);
    EXPECT_TRUE(l.prog->fragment_data_written & 1u);
    EXPECT_FALSE(l.prog->fragment_data_written & (1u << 31));

    Link both;
    both.fs("void f() { gl_FragData[0] = vec4(0.0); }\n")
        .fs("void f();\nvoid main() { f(); gl_FragColor = vec4(1.0); }\n");
    EXPECT_FALSE(both.link());
    EXPECT_NE(both.text().find("both gl_FragColor and gl_FragData"), std::string::npos) << both.text();
}

TEST(Link, ReferenceCounting)
{
    Link l;
    l.vs(kPassVs);
    ASSERT_TRUE(l.link());
    EXPECT_EQ(l.prog->refcount, 1);
    sgl_glsl_program *again = sgl_glsl_program_ref(l.prog);
    EXPECT_EQ(again, l.prog);
    EXPECT_EQ(l.prog->refcount, 2);
    sgl_glsl_program_unref(again);
    EXPECT_EQ(l.prog->refcount, 1);
}

} // namespace

namespace {

// Linked and lowered: the vertex program reads the attribute from the
// location the linker gave it and the uniform from its block word, and
// writes gl_Position and the packed varying where the fragment program
// reads it.
TEST(Link, LoweredStagesUseTheLinkersSlots)
{
    Link l;
    l.vs("uniform vec4 off;\nattribute vec4 pos;\nvarying vec2 v;\n"
         "void main() { gl_Position = pos + off; v = pos.xy * 2.0; }\n")
        .fs("varying vec2 v;\nvoid main() { gl_FragColor = vec4(v, 0.0, 1.0); }\n");
    ASSERT_TRUE(l.link()) << l.text();
    ASSERT_NE(l.prog->ir[0], nullptr);
    ASSERT_NE(l.prog->ir[1], nullptr);
    const sgl_glsl_attribute *pos = l.attribute("pos");
    const sgl_glsl_uniform *off = l.uniform("off");
    ASSERT_TRUE(pos && off);
    const float in[4] = {1, 2, 3, 4}, o[4] = {10, 20, 30, 40};
    memcpy(&l.prog->block[off->offset], o, sizeof o);
    const sgl_ir_program *vp = l.prog->ir[0];
    std::vector<uint32_t> regs(vp->nregs);
    for (int c = 0; c < 4; c++) {
        uint32_t slot = SGL_VS_IN_GENERIC0 + 4 * pos->location + c;
        ASSERT_LT(slot, vp->ninput_slots);
        ASSERT_NE(vp->input_reg[slot], SGL_IR_NOREG);
        memcpy(&regs[vp->input_reg[slot]], &in[c], 4);
    }
    ASSERT_TRUE(sgl_ir_run_single(vp, l.prog->block, l.prog->block_words, regs.data(), nullptr, nullptr, nullptr));
    auto out = [&](uint32_t slot) {
        float f;
        EXPECT_LT(slot, vp->noutput_slots);
        memcpy(&f, &regs[vp->output_reg[slot]], 4);
        return f;
    };
    EXPECT_EQ(out(SGL_VARY_POSITION + 0), 11.0f);
    EXPECT_EQ(out(SGL_VARY_POSITION + 3), 44.0f);
    EXPECT_EQ(out(SGL_VARY_USER0 + 0), 2.0f);
    EXPECT_EQ(out(SGL_VARY_USER0 + 1), 4.0f);
    const sgl_ir_program *fp = l.prog->ir[1];
    ASSERT_GT(fp->ninput_slots, (uint32_t)SGL_FS_IN_USER0 + 1);
    EXPECT_NE(fp->input_reg[SGL_FS_IN_USER0], SGL_IR_NOREG);
    EXPECT_NE(fp->input_reg[SGL_FS_IN_USER0 + 1], SGL_IR_NOREG);
}

} // namespace

namespace {

// GLSL 1.20 §4.3, §6.1: a global and a function shared by two shader
// objects of the vertex stage are one variable and one definition when
// the program runs.
TEST(Link, SharedGlobalsAndFunctionsRunAsOne)
{
    Link l;
    l.vs("vec4 g;\nuniform float k;\nvoid set_g(float x);\n"
         "void main() { set_g(k); gl_Position = g; }\n")
        .vs("vec4 g;\nvoid set_g(float x) { g = vec4(x, 2.0 * x, 0.0, 1.0); }\n");
    ASSERT_TRUE(l.link()) << l.text();
    const sgl_glsl_uniform *k = l.uniform("k");
    ASSERT_NE(k, nullptr);
    const float three = 3.0f;
    memcpy(&l.prog->block[k->offset], &three, 4);
    const sgl_ir_program *vp = l.prog->ir[0];
    ASSERT_NE(vp, nullptr);
    std::vector<uint32_t> regs(vp->nregs);
    ASSERT_TRUE(sgl_ir_run_single(vp, l.prog->block, l.prog->block_words, regs.data(), nullptr, nullptr, nullptr));
    float x, y;
    memcpy(&x, &regs[vp->output_reg[SGL_VARY_POSITION]], 4);
    memcpy(&y, &regs[vp->output_reg[SGL_VARY_POSITION + 1]], 4);
    EXPECT_EQ(x, 3.0f);
    EXPECT_EQ(y, 6.0f);
}

} // namespace
