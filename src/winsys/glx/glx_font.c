/* glXUseXFont (GLX 1.4 section 3.3.10): one display list per glyph of an
 * X font, each a single glBitmap of the glyph. The glyphs are rendered by
 * the X server into a 1-bit pixmap and read back with XGetImage, so any
 * font the server has works; the bitmap's origin is the glyph origin on
 * the baseline (xorig = -lbearing, yorig = descent) and the raster
 * position advances by the glyph's width. */
#include "winsys/glx/glx_internal.h"
#include "state/context.h"

#include <stdlib.h>
#include <string.h>

/* The metrics of glyph ch, or NULL if the font has none (1- or 2-byte
 * fonts: ch = byte1 * 256 + byte2). */
static const XCharStruct *char_metrics(const XFontStruct *fs, unsigned ch)
{
    unsigned b1 = ch >> 8, b2 = ch & 0xff;
    if (b1 < fs->min_byte1 || b1 > fs->max_byte1 || b2 < fs->min_char_or_byte2 || b2 > fs->max_char_or_byte2)
        return NULL;
    if (!fs->per_char) return &fs->max_bounds;
    unsigned cols = fs->max_char_or_byte2 - fs->min_char_or_byte2 + 1;
    const XCharStruct *cs = &fs->per_char[(b1 - fs->min_byte1) * cols + (b2 - fs->min_char_or_byte2)];
    /* an all-zero entry is a missing glyph */
    if (!cs->width && !cs->lbearing && !cs->rbearing && !cs->ascent && !cs->descent) return NULL;
    return cs;
}

SGL_EXPORT void glXUseXFont(Font font, int first, int count, int listBase)
{
    sgl_context *gl = sgl_current_context();
    if (!gl || !gl->winsys || count <= 0) return;
    sgl_glx_context *c = gl->winsys;
    Display *dpy = c->dpy;
    XFontStruct *fs = XQueryFont(dpy, font);
    if (!fs) return; /* the X error (BadFont) has been reported by Xlib */
    int maxw = fs->max_bounds.rbearing - fs->min_bounds.lbearing;
    int maxh = fs->max_bounds.ascent + fs->max_bounds.descent;
    if (maxw < 1) maxw = 1;
    if (maxh < 1) maxh = 1;
    Pixmap pm = XCreatePixmap(dpy, DefaultRootWindow(dpy), (unsigned)maxw, (unsigned)maxh, 1);
    GC gc = XCreateGC(dpy, pm, 0, NULL);
    XSetFont(dpy, gc, font);
    unsigned char *bits = malloc((size_t)((maxw + 7) / 8) * (size_t)maxh);

    /* The lists are compiled with a known unpack state (restored after). */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    bool two_byte = fs->min_byte1 != 0 || fs->max_byte1 != 0;
    for (int i = 0; i < count; i++) {
        unsigned ch = (unsigned)(first + i);
        const XCharStruct *cs = char_metrics(fs, ch);
        glNewList((GLuint)(listBase + i), GL_COMPILE);
        int w = cs ? cs->rbearing - cs->lbearing : 0, h = cs ? cs->ascent + cs->descent : 0;
        if (cs && w > 0 && h > 0 && bits && w <= maxw && h <= maxh) {
            XSetForeground(dpy, gc, 0);
            XFillRectangle(dpy, pm, gc, 0, 0, (unsigned)maxw, (unsigned)maxh);
            XSetForeground(dpy, gc, 1);
            if (two_byte) {
                XChar2b c2 = {(unsigned char)(ch >> 8), (unsigned char)(ch & 0xff)};
                XDrawString16(dpy, pm, gc, -cs->lbearing, cs->ascent, &c2, 1);
            } else {
                char c1 = (char)ch;
                XDrawString(dpy, pm, gc, -cs->lbearing, cs->ascent, &c1, 1);
            }
            XImage *img = XGetImage(dpy, pm, 0, 0, (unsigned)w, (unsigned)h, 1, XYPixmap);
            size_t row = (size_t)(w + 7) / 8;
            memset(bits, 0, row * (size_t)h);
            if (img) {
                /* GL rows go bottom to top, X rows top to bottom. */
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++)
                        if (XGetPixel(img, x, h - 1 - y)) bits[(size_t)y * row + (size_t)x / 8] |= (unsigned char)(0x80 >> (x % 8));
                XDestroyImage(img);
            }
            glBitmap(w, h, (GLfloat)-cs->lbearing, (GLfloat)cs->descent, (GLfloat)cs->width, 0.0f, bits);
        } else {
            glBitmap(0, 0, 0.0f, 0.0f, cs ? (GLfloat)cs->width : 0.0f, 0.0f, NULL);
        }
        glEndList();
    }
    glPopClientAttrib();
    free(bits);
    XFreeGC(dpy, gc);
    XFreePixmap(dpy, pm);
    XFreeFontInfo(NULL, fs, 1);
}
