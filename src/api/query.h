/* Occlusion queries (GL 1.5 spec 4.1.7, GL_ARB_occlusion_query). */
#ifndef SGL_API_QUERY_H
#define SGL_API_QUERY_H

#include "state/context.h"

#include <stdint.h>

typedef struct sgl_query {
    GLuint name;
    bool created;      /* made a query object by glBeginQuery (glIsQuery) */
    uint64_t samples;  /* GL_QUERY_RESULT; counts while the query is active */
} sgl_query;

/* True while a GL_SAMPLES_PASSED query counts: fragment/ then takes its
 * general path and calls sgl_query_count for each passing fragment. */
static inline bool sgl_query_counting(const sgl_context *ctx) { return ctx->query.active != NULL; }
static inline void sgl_query_count(sgl_context *ctx) { ctx->query.active->samples++; }

SGL_HIDDEN void sgl_query_context_free(sgl_context *ctx);

#endif
