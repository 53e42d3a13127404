// SOFTGL_EXPORT in-process (export/export.h): pages written at glFinish and
// OSMesaGetColorBuffer on an OSMesa context of the static library, read
// back as text. The order of the paths in an SVG is the painting order.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <algorithm>
#include <vector>
#include <dirent.h>
#include <sys/stat.h>

#include "offscreen.h"

#include <softgl/softgl.h>

namespace {

std::string dir()
{
    static std::string d;
    if (d.empty()) {
        char tmpl[] = "/tmp/softgl_export_test.XXXXXX";
        const char *p = mkdtemp(tmpl);
        d = p ? p : "/tmp";
    }
    return d;
}

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

bool exists(const std::string &path) { return access(path.c_str(), F_OK) == 0; }

// Contexts read SOFTGL_EXPORT when they are created.
struct ExportTo {
    explicit ExportTo(const std::string &path) { setenv("SOFTGL_EXPORT", path.c_str(), 1); }
    ~ExportTo() { unsetenv("SOFTGL_EXPORT"); }
};

void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

const char *kRed = "fill:rgb(100%,0%,0%)";
const char *kBlue = "fill:rgb(0%,0%,100%)";

size_t count(const std::string &s, const std::string &what)
{
    size_t n = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) n++;
    return n;
}

} // namespace

// glOrtho(-1, 1) in depth: z = 0.5 is nearer than z = -0.5.
TEST(Export, DepthTestedPolygonsArePaintedFarthestFirst)
{
    std::string path = dir() + "/order.svg";
    ExportTo e(path);
    Offscreen o(64, 64);
    ASSERT_TRUE(o.ok());
    glEnable(GL_DEPTH_TEST);
    glColor3f(0, 0, 1);
    quad(8, 8, 40, 40, 0.5f); // near, submitted first
    glColor3f(1, 0, 0);
    quad(24, 24, 56, 56, -0.5f); // far, submitted second
    glFinish();
    ASSERT_TRUE(o.at(32, 32)[2] == 255 && o.at(32, 32)[0] == 0); // the raster: blue in front
    std::string svg = slurp(path);
    size_t red = svg.find(kRed), blue = svg.find(kBlue);
    ASSERT_NE(red, std::string::npos);
    ASSERT_NE(blue, std::string::npos);
    EXPECT_LT(red, blue) << "the far red quad must be painted before the near blue one";
    EXPECT_NE(svg.find("width=\"64px\" height=\"64px\""), std::string::npos) << "the viewport is the page";
}

TEST(Export, WithoutTheDepthTestSubmissionOrderIsKept)
{
    std::string path = dir() + "/nodepth.svg";
    ExportTo e(path);
    Offscreen o(64, 64);
    ASSERT_TRUE(o.ok());
    glColor3f(0, 0, 1);
    quad(8, 8, 40, 40, 0.5f);
    glColor3f(1, 0, 0);
    quad(24, 24, 56, 56, -0.5f);
    glFinish();
    std::string svg = slurp(path);
    size_t red = svg.find(kRed), blue = svg.find(kBlue);
    ASSERT_NE(red, std::string::npos);
    ASSERT_NE(blue, std::string::npos);
    EXPECT_LT(blue, red);
}

TEST(Export, PiercingPolygonsAreCutIntoPieces)
{
    std::string path = dir() + "/pierce.svg";
    ExportTo e(path);
    Offscreen o(64, 64);
    ASSERT_TRUE(o.ok());
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); // leans from far (left) to near (right)
    glVertex3f(4, 10, -0.8f);
    glVertex3f(60, 10, 0.8f);
    glVertex3f(32, 60, 0.0f);
    glColor3f(0, 0, 1); // the other way
    glVertex3f(4, 54, 0.8f);
    glVertex3f(32, 4, 0.0f);
    glVertex3f(60, 54, -0.8f);
    glEnd();
    glFinish();
    std::string svg = slurp(path);
    // each triangle is one path unless the depth sort cut it
    EXPECT_GT(count(svg, kRed) + count(svg, kBlue), 2u);
    EXPECT_GE(count(svg, kRed), 1u);
    EXPECT_GE(count(svg, kBlue), 1u);
}

// Pages are numbered in one sequence for the whole process (every context's).
TEST(Export, FramesAreNumberedAndEmptyFramesSkipped)
{
    std::string sub = dir() + "/numbered";
    mkdir(sub.c_str(), 0777);
    ExportTo e(sub + "/frame%d.svg");
    Offscreen o(32, 32);
    ASSERT_TRUE(o.ok());
    glColor3f(1, 0, 0);
    quad(0, 0, 16, 16, 0);
    glFinish(); // frame n
    glColor3f(0, 0, 1);
    quad(16, 16, 32, 32, 0);
    glFinish(); // frame n + 1: only what was drawn since frame n (no clear)
    glFinish(); // nothing drawn: no frame
    std::vector<long> numbers;
    DIR *d = opendir(sub.c_str());
    ASSERT_NE(d, nullptr);
    while (struct dirent *ent = readdir(d)) {
        long n;
        char tail[16];
        if (std::sscanf(ent->d_name, "frame%ld.%15s", &n, tail) == 2) {
            EXPECT_STREQ(tail, "svg") << ent->d_name; // no .svg.part left
            numbers.push_back(n);
        }
    }
    closedir(d);
    std::sort(numbers.begin(), numbers.end());
    ASSERT_EQ(numbers.size(), 2u);
    EXPECT_EQ(numbers[1], numbers[0] + 1);
    std::string f0 = slurp(sub + "/frame" + std::to_string(numbers[0]) + ".svg");
    std::string f1 = slurp(sub + "/frame" + std::to_string(numbers[1]) + ".svg");
    EXPECT_NE(f0.find(kRed), std::string::npos);
    EXPECT_NE(f1.find(kBlue), std::string::npos);
    EXPECT_EQ(f1.find(kRed), std::string::npos);
}

TEST(Export, OSMesaGetColorBufferEndsTheFrame)
{
    std::string path = dir() + "/osmesa.pdf";
    ExportTo e(path);
    Offscreen o(32, 32);
    ASSERT_TRUE(o.ok());
    glBegin(GL_TRIANGLES); // smooth: a mesh pattern in the PDF
    glColor3f(1, 0, 0);
    glVertex2f(2, 2);
    glColor3f(0, 1, 0);
    glVertex2f(30, 2);
    glColor3f(0, 0, 1);
    glVertex2f(16, 30);
    glEnd();
    EXPECT_FALSE(exists(path));
    GLint w, h, format;
    void *buf;
    ASSERT_TRUE(OSMesaGetColorBuffer(o.ctx, &w, &h, &format, &buf));
    std::string pdf = slurp(path);
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_NE(pdf.find("/ShadingType"), std::string::npos) << "a Gouraud mesh, not flat pieces";
}

TEST(Export, SmoothSvgIsCutWithinTheTolerance)
{
    std::string path = dir() + "/smooth.svg";
    ExportTo e(path);
    Offscreen o(64, 64);
    ASSERT_TRUE(o.ok());
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 0);
    glVertex2f(0, 0);
    glColor3f(1, 0, 0);
    glVertex2f(64, 0);
    glColor3f(0, 0, 0);
    glVertex2f(0, 64);
    glEnd();
    glFinish();
    std::string svg = slurp(path);
    // red from 0 to 255: every piece's red spans at most 1.5 x 4/255, so at
    // least 255 / 6 pieces; their fill colours step through the range
    std::regex fill("fill:rgb\\(([0-9.]+)%,0%,0%\\)");
    int pieces = 0;
    double lo = 100, hi = 0;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), fill); it != std::sregex_iterator(); ++it) {
        double r = std::stod((*it)[1]);
        lo = std::min(lo, r), hi = std::max(hi, r);
        pieces++;
    }
    EXPECT_GE(pieces, 255 / 6);
    EXPECT_LT(lo, 5.0);
    EXPECT_GT(hi, 95.0);
}

TEST(Export, UnknownFormatWritesNothing)
{
    std::string path = dir() + "/frame.png";
    ExportTo e(path);
    Offscreen o(16, 16);
    ASSERT_TRUE(o.ok());
    quad(0, 0, 8, 8, 0);
    glFinish();
    EXPECT_FALSE(exists(path));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(Export, UnsetMeansNoRecorder)
{
    unsetenv("SOFTGL_EXPORT");
    Offscreen o(16, 16);
    ASSERT_TRUE(o.ok());
    quad(0, 0, 8, 8, 0);
    glFinish();
    EXPECT_EQ(o.at(4, 4)[0], 255); // drawn as always
}

// With SOFTGL_HSR's methods the batch reaches the rasterizer again when it
// is drawn (sorted, or by the z-buffer as a fallback): recorded once.
TEST(Export, HiddenSurfaceBatchesAreRecordedOnce)
{
    for (bool fallback : {false, true}) {
        std::string path = dir() + (fallback ? "/hsr_fallback.svg" : "/hsr_sorted.svg");
        ExportTo e(path);
        Offscreen o(64, 64);
        ASSERT_TRUE(o.ok());
        softglHiddenSurface(GL_DEPTH_SORT_SOFTGL);
        glEnable(GL_DEPTH_TEST);
        if (fallback) {
            glEnable(GL_BLEND); // blending: drawn by the z-buffer (docs/HIDDEN_SURFACE.md)
            glBlendFunc(GL_ONE, GL_ZERO);
        }
        glColor3f(0, 0, 1);
        quad(8, 8, 40, 40, 0.5f);
        glColor3f(1, 0, 0);
        quad(24, 24, 56, 56, -0.5f);
        glFinish();
        EXPECT_EQ(o.at(32, 32)[2], 255);
        std::string svg = slurp(path);
        EXPECT_EQ(count(svg, kRed), 2u) << path; // each quad's two triangles, once
        EXPECT_EQ(count(svg, kBlue), 2u) << path;
        EXPECT_LT(svg.find(kRed), svg.find(kBlue)) << path;
    }
}

// The page is the viewport; panels drawn in several viewports share one page
// around them all.
TEST(Export, PageIsTheBoxAroundTheViewports)
{
    std::string path = dir() + "/panels.svg";
    ExportTo e(path);
    Offscreen o(100, 50);
    ASSERT_TRUE(o.ok());
    glViewport(10, 10, 20, 20);
    quad(0, 0, 100, 50, 0);
    glFinish();
    EXPECT_NE(slurp(path).find("width=\"20px\" height=\"20px\""), std::string::npos);
    glViewport(0, 0, 50, 50);
    quad(0, 0, 100, 50, 0);
    glViewport(50, 0, 50, 50);
    quad(0, 0, 100, 50, 0);
    glFinish();
    EXPECT_NE(slurp(path).find("width=\"100px\" height=\"50px\""), std::string::npos);
}

// glDrawPixels (zoomed) and glBitmap: images of the fragments they made.
TEST(Export, PixelRectanglesAreImages)
{
    std::string path = dir() + "/pixels.svg";
    ExportTo e(path);
    Offscreen o(32, 32);
    ASSERT_TRUE(o.ok());
    static const GLubyte rgb[2][3][3] = {{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}}, {{255, 255, 0}, {0, 255, 255}, {255, 0, 255}}};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 4);
    glPixelZoom(2, 2);
    glDrawPixels(3, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(1, 1);
    static const GLubyte bits[2] = {0xf0, 0x90}; // a 4x2 bitmap: rows "1001", "1111" bottom up
    glColor3f(1, 1, 1);
    glRasterPos2i(20, 20);
    glBitmap(4, 2, 0, 0, 0, 0, bits);
    glFinish();
    std::string svg = slurp(path);
    EXPECT_EQ(count(svg, "<image"), 2u);
    EXPECT_NE(svg.find("width=\"6\" height=\"4\""), std::string::npos) << "3x2 pixels zoomed twice";
    EXPECT_NE(svg.find("width=\"4\" height=\"2\""), std::string::npos) << "the bitmap's box";
}

// The pages are read by the tests above and then removed.
namespace {
struct RemovePages : ::testing::Environment {
    void TearDown() override
    {
        if (dir() != "/tmp") std::system(("rm -rf '" + dir() + "'").c_str());
    }
};
const auto *remove_pages = ::testing::AddGlobalTestEnvironment(new RemovePages);
} // namespace
