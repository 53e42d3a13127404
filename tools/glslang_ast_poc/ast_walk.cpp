// Proof of concept for docs/GLSL_FRONTEND.md (issue 9): can softgl take a
// GLSL 1.20 shader that uses the compatibility built-ins through Debian's
// glslang (12.0, static libraries, C++ API) and walk the resulting
// intermediate tree itself?  Not part of the library build; see build.sh.
//
// It parses one shader per file argument (stage from the extension), links
// the stages given together, prints every node of every stage's tree with
// its kind, operator number, type and (for symbols) name and storage
// qualifier, and prints the linked program's active uniforms/attributes
// from glslang's reflection.  Exit status 0 only if all compiled and linked.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

class Printer : public glslang::TIntermTraverser {
public:
    Printer() : glslang::TIntermTraverser(true, false, false) {}

    void visitSymbol(glslang::TIntermSymbol* n) override {
        line(n, "symbol");
        std::printf(" %s [%s]\n", n->getName().c_str(),
                    n->getType().getStorageQualifierString());
    }
    void visitConstantUnion(glslang::TIntermConstantUnion* n) override {
        line(n, "constant");
        const glslang::TConstUnionArray& c = n->getConstArray();
        std::printf(" =");
        for (int i = 0; i < c.size() && i < 4; ++i)
            // glslang keeps float constants as double (EbtDouble).
            std::printf(" %g", c[i].getType() == glslang::EbtDouble ? c[i].getDConst()
                              : c[i].getType() == glslang::EbtInt    ? (double)c[i].getIConst()
                              : (double)c[i].getBConst());
        std::printf("\n");
    }
    bool visitBinary(glslang::TVisit, glslang::TIntermBinary* n) override {
        return op(n, "binary");
    }
    bool visitUnary(glslang::TVisit, glslang::TIntermUnary* n) override {
        return op(n, "unary");
    }
    bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* n) override {
        line(n, "aggregate");
        std::printf(" op=%d %s\n", (int)n->getOp(), n->getName().c_str());
        return true;
    }
    bool visitSelection(glslang::TVisit, glslang::TIntermSelection* n) override {
        line(n, "selection");
        std::printf("\n");
        return true;
    }
    bool visitLoop(glslang::TVisit, glslang::TIntermLoop* n) override {
        line(n, "loop");
        std::printf(" test-first=%d\n", (int)n->testFirst());
        return true;
    }
    bool visitBranch(glslang::TVisit, glslang::TIntermBranch* n) override {
        line(n, "branch");
        std::printf(" op=%d\n", (int)n->getFlowOp());
        return true;
    }

private:
    void line(TIntermNode* n, const char* kind) {
        std::printf("%*s%-9s line %d", 2 * depth, "", kind, n->getLoc().line);
        if (glslang::TIntermTyped* t = n->getAsTyped())
            std::printf(" : %s", t->getType().getCompleteString().c_str());
    }
    bool op(glslang::TIntermOperator* n, const char* kind) {
        line(n, kind);
        std::printf(" op=%d\n", (int)n->getOp());
        return true;
    }
};

EShLanguage stage_of(const std::string& path) {
    std::string ext = path.substr(path.find_last_of('.') + 1);
    if (ext == "vert") return EShLangVertex;
    if (ext == "frag") return EShLangFragment;
    return EShLangGeometry;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s shader.vert [shader.frag ...]\n", argv[0]);
        return 2;
    }
    glslang::InitializeProcess();
    int status = 0;
    {
        std::vector<std::unique_ptr<glslang::TShader>> shaders;
        std::vector<std::string> sources;
        glslang::TProgram program;
        // No SPIR-V client: plain OpenGL GLSL semantics.  Default version
        // 110 without #version (GLSL 1.20 section 3.3); with no profile
        // below 1.50, glslang provides the compatibility built-ins.
        const EShMessages msgs = EShMsgDefault;
        for (int i = 1; i < argc; ++i) {
            std::ifstream in(argv[i]);
            std::stringstream ss;
            ss << in.rdbuf();
            sources.push_back(ss.str());
            const char* text = sources.back().c_str();
            shaders.emplace_back(new glslang::TShader(stage_of(argv[i])));
            glslang::TShader& sh = *shaders.back();
            sh.setStrings(&text, 1);
            if (!sh.parse(GetDefaultResources(), 110, ENoProfile, false, false, msgs)) {
                std::printf("%s: compile failed:\n%s", argv[i], sh.getInfoLog());
                status = 1;
                continue;
            }
            std::printf("== %s: tree\n", argv[i]);
            Printer p;
            sh.getIntermediate()->getTreeRoot()->traverse(&p);
            program.addShader(&sh);
        }
        if (status == 0) {
            if (!program.link(msgs)) {
                std::printf("link failed:\n%s", program.getInfoLog());
                status = 1;
            } else if (program.buildReflection()) {
                std::printf("== reflection\n");
                for (int i = 0; i < program.getNumUniformVariables(); ++i)
                    std::printf("uniform %s type 0x%x\n",
                                program.getUniformName(i), program.getUniformType(i));
                for (int i = 0; i < program.getNumPipeInputs(); ++i)
                    std::printf("input %s type 0x%x\n",
                                program.getPipeInput(i).name.c_str(),
                                program.getPipeInput(i).glDefineType);
            }
        }
    }
    glslang::FinalizeProcess();
    return status;
}
