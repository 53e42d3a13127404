#!/bin/sh
# Builds the glslang AST proof of concept (not part of softgl's build).
# Needs Debian's glslang-dev (static libraries only in Debian 12).
set -e
cd "$(dirname "$0")"
g++ -std=c++17 -O1 -Wall -Wextra -o ast_walk ast_walk.cpp \
    -lglslang -lMachineIndependent -lGenericCodeGen -lOSDependent \
    -lOGLCompiler -lglslang-default-resource-limits -lpthread
