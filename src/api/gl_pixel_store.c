/* glPixelStore (GL 2.1 spec 3.6.1, table 3.1; 4.3.2 for the pack modes). */
#include "state/context.h"

static void pixel_store(GLenum pname, double value)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_pixel_store *ps;
    switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_PIXELS: case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_IMAGES: case GL_PACK_ALIGNMENT:
        ps = &ctx->pack;
        break;
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_IMAGES: case GL_UNPACK_ALIGNMENT:
        ps = &ctx->unpack;
        break;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a pixel storage parameter");
        return;
    }
    /* Integer parameters are rounded to nearest (spec 3.6.1). */
    GLint iv = (GLint)(value >= 0 ? value + 0.5 : value - 0.5);
    switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: ps->swap_bytes = value != 0.0; return;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: ps->lsb_first = value != 0.0; return;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
        if (iv != 1 && iv != 2 && iv != 4 && iv != 8) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the alignment is not 1, 2, 4 or 8");
            return;
        }
        ps->alignment = iv;
        return;
    default:
        break;
    }
    if (iv < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "the value is negative");
        return;
    }
    switch (pname) {
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: ps->row_length = iv; break;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: ps->image_height = iv; break;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: ps->skip_pixels = iv; break;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: ps->skip_rows = iv; break;
    default: ps->skip_images = iv; break;
    }
}

SGL_EXPORT void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { pixel_store(pname, param); }
SGL_EXPORT void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { pixel_store(pname, param); }
