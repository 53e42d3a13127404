// A small harness for lowering tests (glsl/lower*.c): compiles GLSL
// sources of one stage with sgl_glsl_compile, lowers them with
// sgl_glsl_lower through a test linker (bind callbacks with the fixed slot
// numbering of glsl/program.h for built-ins, uniforms at consecutive words
// in the order lowering asks, user attributes from location 1, varyings
// packed from the user base), and runs the IR over 64 lanes
// (sgl_ir_exec_*) or one lane (sgl_ir_run_single).
//
//   lower_harness::Stage s(SGL_GLSL_STAGE_FRAGMENT);
//   ASSERT_TRUE(s.build({"varying float v; void main() { gl_FragColor = vec4(v); }"})) << s.log;
//   lower_harness::Exec x(s);
//   x.input_lanes("v", [](int lane) { return float(lane); });
//   x.run();
//   x.out(SGL_FS_OUT_COLOR + 0)[lane] ...
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

extern "C" {
#include "glsl/glsl.h"
#include "glsl/ir.h"
#include "glsl/program.h"
}

namespace lower_harness {

inline uint32_t fbits(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}
inline float ffrom(uint32_t u)
{
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

struct Builtin {
    const char *name;
    sgl_glsl_binding_kind kind;
    uint32_t base, elem_stride, col_stride;
};

// The fixed slots of glsl/program.h.
inline const std::vector<Builtin> &builtins(sgl_glsl_stage stage)
{
    static const std::vector<Builtin> vs = {
        {"gl_Position", SGL_GLSL_BIND_OUTPUT, SGL_VARY_POSITION, 4, 4},
        {"gl_PointSize", SGL_GLSL_BIND_OUTPUT, SGL_VARY_POINT_SIZE, 1, 1},
        {"gl_ClipVertex", SGL_GLSL_BIND_OUTPUT, SGL_VARY_CLIP_VERTEX, 4, 4},
        {"gl_FrontColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FRONT_COLOR, 4, 4},
        {"gl_BackColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_BACK_COLOR, 4, 4},
        {"gl_FrontSecondaryColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FRONT_SECONDARY, 4, 4},
        {"gl_BackSecondaryColor", SGL_GLSL_BIND_OUTPUT, SGL_VARY_BACK_SECONDARY, 4, 4},
        {"gl_TexCoord", SGL_GLSL_BIND_OUTPUT, SGL_VARY_TEXCOORD0, 4, 4},
        {"gl_FogFragCoord", SGL_GLSL_BIND_OUTPUT, SGL_VARY_FOG, 1, 1},
        {"gl_Vertex", SGL_GLSL_BIND_INPUT, SGL_VS_IN_GENERIC0, 4, 4},
        {"gl_Normal", SGL_GLSL_BIND_INPUT, SGL_VS_IN_NORMAL, 3, 3},
        {"gl_Color", SGL_GLSL_BIND_INPUT, SGL_VS_IN_COLOR, 4, 4},
        {"gl_SecondaryColor", SGL_GLSL_BIND_INPUT, SGL_VS_IN_SECONDARY_COLOR, 4, 4},
        {"gl_FogCoord", SGL_GLSL_BIND_INPUT, SGL_VS_IN_FOG_COORD, 1, 1},
        {"gl_MultiTexCoord0", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0, 4, 4},
        {"gl_MultiTexCoord1", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 4, 4, 4},
        {"gl_MultiTexCoord2", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 8, 4, 4},
        {"gl_MultiTexCoord3", SGL_GLSL_BIND_INPUT, SGL_VS_IN_MULTI_TEXCOORD0 + 12, 4, 4},
    };
    static const std::vector<Builtin> fs = {
        {"gl_FragCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FRAG_COORD, 4, 4},
        {"gl_FrontFacing", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FRONT_FACING, 1, 1},
        {"gl_PointCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_POINT_COORD, 2, 2},
        {"gl_Color", SGL_GLSL_BIND_INPUT, SGL_FS_IN_COLOR, 4, 4},
        {"gl_SecondaryColor", SGL_GLSL_BIND_INPUT, SGL_FS_IN_SECONDARY_COLOR, 4, 4},
        {"gl_TexCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_TEXCOORD0, 4, 4},
        {"gl_FogFragCoord", SGL_GLSL_BIND_INPUT, SGL_FS_IN_FOG, 1, 1},
        {"gl_FragColor", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_COLOR, 4, 4},
        {"gl_FragData", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_DATA0, 4, 4},
        {"gl_FragDepth", SGL_GLSL_BIND_OUTPUT, SGL_FS_OUT_DEPTH, 1, 1},
    };
    return stage == SGL_GLSL_STAGE_VERTEX ? vs : fs;
}

inline int count_samplers(const sgl_glsl_type *t)
{
    switch (t->base) {
    case SGL_GLSL_SAMPLER: return 1;
    case SGL_GLSL_ARRAY: return t->length * count_samplers(t->elem);
    case SGL_GLSL_STRUCT: {
        int n = 0;
        for (int i = 0; i < t->field_count; i++) n += count_samplers(t->fields[i].type);
        return n;
    }
    default: return 0;
    }
}

// One stage: its shaders, the test linker's bindings and the lowered IR.
struct Stage {
    sgl_glsl_stage stage;
    std::vector<sgl_glsl_shader *> shaders;
    std::map<std::string, sgl_glsl_binding> bound;
    uint32_t next_word = 0, next_varying = 0;
    int next_location = 1, next_sampler = 0;
    sgl_ir_program *ir = nullptr;
    std::string log;

    explicit Stage(sgl_glsl_stage st) : stage(st) {}
    Stage(const Stage &) = delete;
    Stage &operator=(const Stage &) = delete;
    ~Stage()
    {
        sgl_ir_program_free(ir);
        for (sgl_glsl_shader *s : shaders) sgl_glsl_shader_free(s);
    }

    bool bind(const char *name, const sgl_glsl_type *type, sgl_glsl_storage storage, bool builtin,
              sgl_glsl_binding *out)
    {
        auto it = bound.find(name);
        if (it != bound.end()) {
            *out = it->second;
            return true;
        }
        sgl_glsl_binding b = {SGL_GLSL_BIND_TEMP, 0, 0, 0, -1};
        bool found = false;
        if (builtin && storage != SGL_GLSL_STORAGE_UNIFORM)
            for (const Builtin &bi : builtins(stage))
                if (!std::strcmp(bi.name, name)) {
                    b = {bi.kind, bi.base, bi.elem_stride, bi.col_stride, -1};
                    found = true;
                }
        if (!found) {
            const sgl_glsl_type *elem = type->base == SGL_GLSL_ARRAY ? type->elem : type;
            uint32_t ec = (uint32_t)sgl_glsl_type_components(elem);
            switch (storage) {
            case SGL_GLSL_STORAGE_UNIFORM:
                b.kind = SGL_GLSL_BIND_UNIFORM;
                b.base = next_word;
                next_word += (uint32_t)sgl_glsl_type_components(type);
                if (int ns = count_samplers(type)) {
                    b.sampler = next_sampler;
                    next_sampler += ns;
                }
                break;
            case SGL_GLSL_STORAGE_ATTRIBUTE:
                b.kind = SGL_GLSL_BIND_INPUT;
                b.base = SGL_VS_IN_GENERIC0 + 4 * (uint32_t)next_location;
                b.col_stride = 4;
                b.elem_stride = 4 * (uint32_t)type->cols;
                next_location += type->cols;
                break;
            case SGL_GLSL_STORAGE_VARYING:
                b.kind = stage == SGL_GLSL_STAGE_VERTEX ? SGL_GLSL_BIND_OUTPUT : SGL_GLSL_BIND_INPUT;
                b.base = (stage == SGL_GLSL_STAGE_VERTEX ? (uint32_t)SGL_VARY_USER0 : (uint32_t)SGL_FS_IN_USER0) + next_varying;
                b.elem_stride = ec;
                b.col_stride = (uint32_t)elem->rows;
                next_varying += (uint32_t)sgl_glsl_type_components(type);
                break;
            default:
                break;
            }
        }
        bound[name] = b;
        *out = b;
        return true;
    }

    static bool bind_cb(void *user, const sgl_glsl_var *var, sgl_glsl_binding *out)
    {
        return static_cast<Stage *>(user)->bind(var->name, var->type, var->storage, var->builtin, out);
    }
    static bool bind_name_cb(void *user, const char *name, sgl_glsl_binding *out, const sgl_glsl_type **type)
    {
        Stage *s = static_cast<Stage *>(user);
        if (!std::strcmp(name, "gl_ModelViewProjectionMatrix")) {
            *type = sgl_glsl_type_basic(SGL_GLSL_FLOAT, 4, 4);
            return s->bind(name, *type, SGL_GLSL_STORAGE_UNIFORM, true, out);
        }
        if (!std::strcmp(name, "gl_Vertex")) {
            *type = sgl_glsl_type_vector(SGL_GLSL_FLOAT, 4);
            return s->bind(name, *type, SGL_GLSL_STORAGE_ATTRIBUTE, true, out);
        }
        return false;
    }
    const sgl_glsl_function *resolve(const sgl_glsl_function *fn) const
    {
        for (sgl_glsl_shader *sh : shaders)
            for (int i = 0; i < sh->unit->function_count; i++) {
                const sgl_glsl_function *f = sh->unit->functions[i];
                if (!f->defined || std::strcmp(f->name, fn->name) || f->param_count != fn->param_count) continue;
                bool same = true;
                for (int k = 0; k < f->param_count && same; k++)
                    same = sgl_glsl_type_equal(f->params[k]->type, fn->params[k]->type);
                if (same) return f;
            }
        return nullptr;
    }
    static const sgl_glsl_function *resolve_cb(void *user, const sgl_glsl_function *fn)
    {
        return static_cast<Stage *>(user)->resolve(fn);
    }

    // Compiles each source as one shader of the stage and lowers them.
    bool build(const std::vector<std::string> &sources)
    {
        sgl_glsl_log clog = {};
        const sgl_glsl_function *main_fn = nullptr;
        for (const std::string &src : sources) {
            const char *str = src.c_str();
            sgl_glsl_shader *sh = sgl_glsl_compile(stage, &str, nullptr, 1, nullptr, &clog);
            if (!sh) break;
            shaders.push_back(sh);
            if (!sh->compiled) {
                log = std::string("compile: ") + sgl_glsl_log_text(&clog);
                sgl_glsl_log_free(&clog);
                return false;
            }
            for (int i = 0; i < sh->unit->function_count; i++)
                if (!std::strcmp(sh->unit->functions[i]->name, "main") && sh->unit->functions[i]->defined)
                    main_fn = sh->unit->functions[i];
        }
        sgl_glsl_log_free(&clog);
        return lower(main_fn);
    }

    bool lower(const sgl_glsl_function *main_fn)
    {
        sgl_glsl_lower_request rq = {};
        rq.stage = stage;
        rq.shaders = shaders.data();
        rq.shader_count = (int)shaders.size();
        rq.main_fn = main_fn;
        rq.bind = bind_cb;
        rq.bind_name = bind_name_cb;
        rq.resolve = resolve_cb;
        rq.user = this;
        sgl_glsl_log llog = {};
        ir = sgl_glsl_lower(&rq, &llog);
        log = sgl_glsl_log_text(&llog);
        sgl_glsl_log_free(&llog);
        return ir != nullptr;
    }

    const sgl_glsl_binding &binding(const std::string &name) const
    {
        static const sgl_glsl_binding none = {SGL_GLSL_BIND_TEMP, 0, 0, 0, -1};
        auto it = bound.find(name);
        EXPECT_NE(it, bound.end()) << "no binding for " << name;
        return it == bound.end() ? none : it->second;
    }
    std::string dump() const
    {
        if (!ir) return "(no program)";
        char *d = sgl_ir_dump(ir);
        std::string s = d ? d : "";
        free(d);
        return s;
    }
};

// A 64-lane execution of a stage's program.
struct Exec {
    const Stage &s;
    sgl_ir_exec *e = nullptr;
    std::vector<uint32_t> block;
    explicit Exec(const Stage &st) : s(st), block(st.next_word + 1, 0)
    {
        if (s.ir) e = sgl_ir_exec_create(s.ir);
        EXPECT_NE(e, nullptr);
    }
    ~Exec() { sgl_ir_exec_destroy(e); }
    Exec(const Exec &) = delete;
    Exec &operator=(const Exec &) = delete;

    void uniform(const std::string &name, const std::vector<float> &v, uint32_t offset = 0)
    {
        uint32_t base = s.binding(name).base + offset;
        for (size_t i = 0; i < v.size(); i++) block.at(base + i) = fbits(v[i]);
    }
    void uniform_i(const std::string &name, const std::vector<int> &v, uint32_t offset = 0)
    {
        uint32_t base = s.binding(name).base + offset;
        for (size_t i = 0; i < v.size(); i++) block.at(base + i) = (uint32_t)v[i];
    }
    // Fills input slot (if the program reads it) from f(lane).
    void input(uint32_t slot, const std::function<float(int)> &f)
    {
        float *in = e ? sgl_ir_exec_input(e, slot) : nullptr;
        if (!in) return;
        for (int l = 0; l < SGL_IR_LANES; l++) in[l] = f(l);
    }
    void input_i(uint32_t slot, const std::function<int(int)> &f)
    {
        float *in = e ? sgl_ir_exec_input(e, slot) : nullptr;
        if (!in) return;
        for (int l = 0; l < SGL_IR_LANES; l++) {
            int32_t v = f(l);
            std::memcpy(&in[l], &v, 4);
        }
    }
    // Component c of a named input (a varying or attribute) from f(lane).
    void input_var(const std::string &name, uint32_t c, const std::function<float(int)> &f)
    {
        input(s.binding(name).base + c, f);
    }
    uint64_t run(uint64_t lanes = ~0ull)
    {
        if (!e) return 0;
        sgl_ir_exec_set_uniforms(e, block.data(), block.size());
        return sgl_ir_exec_run(e, lanes);
    }
    // The SGL_IR_LANES values of an output slot (NULL if never written).
    const float *out(uint32_t slot) const { return e ? sgl_ir_exec_output(e, slot) : nullptr; }
    float out_at(uint32_t slot, int lane) const
    {
        const float *o = out(slot);
        EXPECT_NE(o, nullptr) << "output slot " << slot << " unused";
        return o ? o[lane] : -12345.0f;
    }
    int out_int(uint32_t slot, int lane) const
    {
        float f = out_at(slot, lane);
        int32_t v;
        std::memcpy(&v, &f, 4);
        return v;
    }
};

// One lane through sgl_ir_run_single: inputs by slot, outputs by slot.
struct Single {
    const Stage &s;
    std::vector<uint32_t> regs, block;
    explicit Single(const Stage &st) : s(st), regs(st.ir ? st.ir->nregs : 0, 0), block(st.next_word + 1, 0) {}
    void input(uint32_t slot, float v)
    {
        if (s.ir && slot < s.ir->ninput_slots && s.ir->input_reg[slot] != SGL_IR_NOREG)
            regs[s.ir->input_reg[slot]] = fbits(v);
    }
    void uniform(const std::string &name, const std::vector<float> &v)
    {
        uint32_t base = s.binding(name).base;
        for (size_t i = 0; i < v.size(); i++) block.at(base + i) = fbits(v[i]);
    }
    bool run()
    {
        // inputs survive: run_single fills only constants and uniforms
        return s.ir && sgl_ir_run_single(s.ir, block.data(), block.size(), regs.data(), nullptr, nullptr, nullptr);
    }
    float out(uint32_t slot) const
    {
        if (!s.ir || slot >= s.ir->noutput_slots || s.ir->output_reg[slot] == SGL_IR_NOREG) {
            ADD_FAILURE() << "output slot " << slot << " unused";
            return -12345.0f;
        }
        return ffrom(regs[s.ir->output_reg[slot]]);
    }
};

} // namespace lower_harness
