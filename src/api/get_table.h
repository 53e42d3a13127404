/* The state-variable table behind glGetBooleanv/Integerv/Floatv/Doublev
 * (GL 2.1 spec 6.1.1-6.1.2). One lookup collects a state variable's values
 * as doubles (every GL int, uint, enum and float is exact in a double) plus
 * the kind of value it is; each glGet*v then applies only the spec's type
 * conversion, so the four commands cannot disagree. */
#ifndef SGL_API_GET_TABLE_H
#define SGL_API_GET_TABLE_H

#include "state/context.h"

/* Largest number of values any pname returns (a 4x4 matrix). */
#define SGL_GET_MAX_VALUES 16

/* How a value converts to the other query types (spec 6.1.2). */
typedef enum sgl_get_kind {
    SGL_GET_KIND_BOOL,  /* GL boolean: 1 or 0 */
    SGL_GET_KIND_INT,   /* integer or enum: exact in every type */
    SGL_GET_KIND_UINT,  /* unsigned integer (masks): wraps into GLint */
    SGL_GET_KIND_FLOAT, /* float: rounded to the nearest integer for GetIntegerv */
    SGL_GET_KIND_NORM,  /* colour, normal, depth range/clear value: [-1,1] maps
                           linearly onto the whole GLint range */
} sgl_get_kind;

typedef struct sgl_get_values {
    sgl_get_kind kind;
    int count;
    double v[SGL_GET_MAX_VALUES];
} sgl_get_values;

/* Fill out with the state variable pname; false if pname is not a state
 * variable glGet accepts (the caller raises GL_INVALID_ENUM). Reads only. */
SGL_HIDDEN bool sgl_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out);

/* The spec 6.1.2 conversions of one value, shared by the glGet*v commands
 * (and any other query returning mixed types, e.g. glGetLight). */
SGL_HIDDEN GLboolean sgl_get_to_boolean(sgl_get_kind kind, double v);
SGL_HIDDEN GLint sgl_get_to_integer(sgl_get_kind kind, double v);

#endif
