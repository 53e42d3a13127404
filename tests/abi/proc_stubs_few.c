/* The "few" variant of the proc-table test library: softgl as it is early
 * on, defining only a couple of entry points. No GL header is included, so
 * the placeholder type void(void) clashes with nothing. */
static int sgl_test_clear_calls;

__attribute__((visibility("default"))) void glClear(void) { sgl_test_clear_calls++; }

/* The core function behind glActiveTextureARB (GL_ARB_multitexture), which
 * this library does not define under its extension name. */
__attribute__((visibility("default"))) void glActiveTexture(void) {}

__attribute__((visibility("default"))) int softgl_test_clear_calls(void)
{
    return sgl_test_clear_calls;
}
