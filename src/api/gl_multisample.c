/* glSampleCoverage (GL 2.1 spec 4.1.3, ARB_multisample): the value and
 * invert flag of GL_SAMPLE_COVERAGE's mask, used by fragment/multisample.c.
 * The value is clamped to [0, 1] when specified. */
#include "api/dlist_wrap.h"
#include "state/context.h"

SGL_API(glSampleCoverage)(GLclampf value, GLboolean invert)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->fragment.sample_coverage_value = sgl_clampf(value, 0.0f, 1.0f);
    ctx->fragment.sample_coverage_invert = invert != GL_FALSE;
    sgl_invalidate(ctx);
}

SGL_API(glSampleCoverageARB)(GLclampf value, GLboolean invert) { sgl_impl_glSampleCoverage(value, invert); }
