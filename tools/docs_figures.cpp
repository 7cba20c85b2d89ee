// docs_figures OUTDIR: the pages' two drawn figures, as SVG, from the project's own math.
//
//   02_cameras.svg   chapter 02's passes seen from the side: the camera of the view "above",
//                    its mirror image below the water (mirrorPoint), view rays that meet the
//                    water and the mirrored camera's straight rays to the same points, and what
//                    each pass keeps (clipPlaneAbove and clipPlaneBelow with passes.clipOffset).
//   08_bands.svg     chapter 08's light bands against the noise value, (1 - |sin 2 pi n|)^s
//                    (lightBand), for several sharpnesses s, the course paper's s = 4 marked,
//                    with its width at half maximum (lightBandHalfMaxWidth).
//
// The same build writes the same bytes (numbers printed with fixed precision), so a test can
// check that the committed figures are current. Exit 0, 1 when a file cannot be written,
// 2 on bad usage.
#include "chapters/02_reflection_refraction/pool_scene.hpp"
#include "chapters/02_reflection_refraction/water_math.hpp"
#include "chapters/08_caustics/caustics.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// An SVG drawing with a world-to-picture mapping: world (u, y) in metres to pixels, y up.
class Svg {
  public:
    Svg(int width, int height) : width_(width), height_(height) {}

    void setWorld(float uMin, float yMax, float pixelsPerMetre, float left, float top) {
        uMin_ = uMin;
        yMax_ = yMax;
        scale_ = pixelsPerMetre;
        left_ = left;
        top_ = top;
    }
    float px(float u) const { return left_ + (u - uMin_) * scale_; }
    float py(float y) const { return top_ + (yMax_ - y) * scale_; }

    void rect(float x, float y, float w, float h, const std::string& style) {
        out_ << "<rect x=\"" << n(x) << "\" y=\"" << n(y) << "\" width=\"" << n(w) << "\" height=\""
             << n(h) << "\" " << style << "/>\n";
    }
    void line(float x0, float y0, float x1, float y1, const std::string& style) {
        out_ << "<line x1=\"" << n(x0) << "\" y1=\"" << n(y0) << "\" x2=\"" << n(x1) << "\" y2=\""
             << n(y1) << "\" " << style << "/>\n";
    }
    void polyline(const std::vector<glm::vec2>& points, const std::string& style) {
        out_ << "<polyline fill=\"none\" points=\"";
        for (const glm::vec2& p : points) {
            out_ << n(p.x) << "," << n(p.y) << " ";
        }
        out_ << "\" " << style << "/>\n";
    }
    void circle(float x, float y, float r, const std::string& style) {
        out_ << "<circle cx=\"" << n(x) << "\" cy=\"" << n(y) << "\" r=\"" << n(r) << "\" " << style
             << "/>\n";
    }
    void text(float x, float y, const std::string& words, const std::string& style = "") {
        out_ << "<text x=\"" << n(x) << "\" y=\"" << n(y) << "\" " << style << ">" << words
             << "</text>\n";
    }

    std::string str() const {
        std::ostringstream svg;
        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\""
            << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_
            << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
            << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
            << out_.str() << "</svg>\n";
        return svg.str();
    }

  private:
    static std::string n(float v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", static_cast<double>(v));
        return text;
    }
    int width_, height_;
    float uMin_ = 0.0f, yMax_ = 0.0f, scale_ = 1.0f, left_ = 0.0f, top_ = 0.0f;
    std::ostringstream out_;
};

bool save(const std::string& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary);
    file << text;
    file.close();
    if (!file) {
        std::fprintf(stderr, "docs_figures: cannot write %s\n", path.c_str());
        return false;
    }
    std::printf("wrote %s\n", path.c_str());
    return true;
}

// The vertical plane through the camera along its horizontal view direction: a point's u is its
// horizontal distance from the pool's centre along that direction.
struct SidePlane {
    glm::vec2 along;  // unit, horizontal (x, z)
    float u(glm::vec3 p) const { return glm::dot(glm::vec2(p.x, p.z), along); }
};

std::string camerasFigure() {
    const water::PoolLayout pool;
    const float h = 0.0f;        // water.height's default
    const float offset = 0.05f;  // passes.clipOffset's default
    const water::CameraView above = water::poolViews()[0];
    const glm::vec3 eye = above.position;
    const glm::vec3 mirrored = water::mirrorPoint(eye, h);
    // Looking from the camera towards its target: u grows towards the camera.
    const glm::vec2 horizontal =
        glm::normalize(glm::vec2(eye.x - above.target.x, eye.z - above.target.z));
    const SidePlane side{horizontal};

    Svg svg(760, 430);
    svg.setWorld(-6.0f, 4.2f, 47.0f, 20.0f, 30.0f);
    const float uLeft = -6.0f, uRight = side.u(eye) + 1.0f;
    // What each pass keeps: the reflection pass y >= h - offset, the refraction pass
    // y <= h + offset (drawn as bands of colour across the picture).
    const glm::vec4 keepAbove = water::clipPlaneAbove(h, offset);
    const glm::vec4 keepBelow = water::clipPlaneBelow(h, offset);
    const float aboveFrom = -keepAbove.w;  // y - (h - offset) >= 0
    const float belowTo = keepBelow.w;     // (h + offset) - y >= 0
    svg.rect(svg.px(uLeft), svg.py(4.2f), svg.px(uRight) - svg.px(uLeft),
             svg.py(aboveFrom) - svg.py(4.2f), "fill=\"#fff4d6\"");
    svg.rect(svg.px(uLeft), svg.py(belowTo), svg.px(uRight) - svg.px(uLeft),
             svg.py(-2.9f) - svg.py(belowTo), "fill=\"#dcefff\" fill-opacity=\"0.8\"");
    svg.text(svg.px(uLeft) + 6, svg.py(4.2f) + 18,
             "the reflection pass keeps y &#8805; h &#8722; offset (clipPlaneAbove)",
             "fill=\"#8a6d1f\"");
    svg.text(svg.px(uLeft) + 6, svg.py(-2.9f) - 8,
             "the refraction pass keeps y &#8804; h + offset (clipPlaneBelow)", "fill=\"#2a5f8a\"");

    // The pool in section: floor, walls up to the deck, the deck.
    const float wallNear = side.u(glm::vec3(0.0f)) + pool.halfWidth;
    const float wallFar = side.u(glm::vec3(0.0f)) - pool.halfWidth;
    const std::string solid = "stroke=\"#555\" stroke-width=\"3\"";
    svg.polyline({{svg.px(uLeft), svg.py(pool.deckY)},
                  {svg.px(wallFar), svg.py(pool.deckY)},
                  {svg.px(wallFar), svg.py(pool.floorY)},
                  {svg.px(wallNear), svg.py(pool.floorY)},
                  {svg.px(wallNear), svg.py(pool.deckY)},
                  {svg.px(uRight), svg.py(pool.deckY)}},
                 solid);
    // The water plane y = h.
    svg.line(svg.px(wallFar), svg.py(h), svg.px(wallNear), svg.py(h),
             "stroke=\"#1f77b4\" stroke-width=\"2.5\"");
    svg.text(svg.px(wallNear) - 118, svg.py(h) + 18, "water plane y = h", "fill=\"#1f77b4\"");

    // Rays from the camera to points on the water, mirrored up; the mirrored camera's rays go
    // straight through the plane to the same points and on along the reflected rays.
    for (float u : {-3.0f, -1.0f, 1.5f}) {
        const glm::vec2 cam(side.u(eye), eye.y), mir(side.u(mirrored), mirrored.y);
        const glm::vec2 hit(u, h);
        // On along the mirrored ray, up to the picture's edge or 1.5 m above the water.
        const glm::vec2 up = hit - mir;
        const glm::vec2 reflected = hit + std::min((uLeft + 0.2f - hit.x) / up.x, 1.5f / up.y) * up;
        // The refraction pass sees on along the same ray (no bending in chapter 02), to the
        // floor or the far wall, whichever comes first.
        const glm::vec2 onward = hit - cam;
        const float toFloor = (pool.floorY - h) / onward.y;
        const float toWall = (wallFar - hit.x) / onward.x;
        const glm::vec2 seen = hit + std::min(toFloor, toWall) * onward;
        svg.line(svg.px(hit.x), svg.py(hit.y), svg.px(seen.x), svg.py(seen.y),
                 "stroke=\"#1f77b4\" stroke-width=\"1.5\" stroke-dasharray=\"2,3\"");
        svg.line(svg.px(cam.x), svg.py(cam.y), svg.px(hit.x), svg.py(hit.y),
                 "stroke=\"#d62728\" stroke-width=\"1.8\"");
        svg.line(svg.px(hit.x), svg.py(hit.y), svg.px(reflected.x), svg.py(reflected.y),
                 "stroke=\"#d62728\" stroke-width=\"1.8\"");
        svg.line(svg.px(mir.x), svg.py(mir.y), svg.px(hit.x), svg.py(hit.y),
                 "stroke=\"#d62728\" stroke-width=\"1.2\" stroke-dasharray=\"6,4\"");
    }
    svg.circle(svg.px(side.u(eye)), svg.py(eye.y), 7, "fill=\"#222\"");
    char eyeText[96], mirroredText[96];
    std::snprintf(eyeText, sizeof eyeText, "camera (the view above), y = %.1f m",
                  static_cast<double>(eye.y));
    std::snprintf(mirroredText, sizeof mirroredText,
                  "mirrored camera, y = 2h &#8722; %.1f m (mirrorPoint)",
                  static_cast<double>(eye.y));
    svg.text(svg.px(side.u(eye)) - 230, svg.py(eye.y) - 12, eyeText);
    svg.circle(svg.px(side.u(mirrored)), svg.py(mirrored.y), 7,
               "fill=\"white\" stroke=\"#222\" stroke-width=\"2\"");
    svg.text(svg.px(side.u(mirrored)) - 330, svg.py(mirrored.y) + 4, mirroredText);
    svg.line(svg.px(side.u(eye)), svg.py(eye.y) + 9, svg.px(side.u(mirrored)),
             svg.py(mirrored.y) - 9, "stroke=\"#888\" stroke-dasharray=\"2,3\"");
    // A legend.
    svg.line(30, 392, 60, 392, "stroke=\"#d62728\" stroke-width=\"1.8\"");
    svg.text(66, 396, "a view ray and its reflection");
    svg.line(30, 412, 60, 412, "stroke=\"#d62728\" stroke-dasharray=\"6,4\"");
    svg.text(66, 416, "the mirrored camera's ray, straight through the plane");
    svg.line(400, 392, 430, 392,
             "stroke=\"#1f77b4\" stroke-width=\"1.5\" stroke-dasharray=\"2,3\"");
    svg.text(436, 396, "the refraction pass: on along the ray");
    return svg.str();
}

std::string bandsFigure() {
    Svg svg(640, 360);
    const float left = 60.0f, top = 30.0f, width = 540.0f, height = 260.0f;
    const auto column = [&](float n) { return left + n * width; };
    const auto row = [&](float v) { return top + (1.0f - v) * height; };
    // Axes, ticks and their numbers.
    svg.rect(left, top, width, height, "fill=\"none\" stroke=\"#444\"");
    for (int i = 0; i <= 4; ++i) {
        const float n = 0.25f * static_cast<float>(i);
        svg.line(column(n), top + height, column(n), top + height + 5, "stroke=\"#444\"");
        char label[16];
        std::snprintf(label, sizeof label, "%.2f", static_cast<double>(n));
        svg.text(column(n) - 14, top + height + 20, label);
        svg.line(left - 5, row(n), left, row(n), "stroke=\"#444\"");
        svg.text(left - 42, row(n) + 4, label);
    }
    svg.text(left + width / 2 - 90, top + height + 42, "noise value n (at the lookup w p)");
    svg.text(left, top - 10, "light of the bands, (1 &#8722; |sin 2&#960;n|)^s");
    const struct {
        float sharpness;
        const char* colour;
        float strokeWidth;
    } curves[] = {{1.0f, "#9ecae1", 1.5f},
                  {2.0f, "#6baed6", 1.5f},
                  {water::kPaperBandSharpness, "#d62728", 3.0f},
                  {16.0f, "#08519c", 1.5f}};
    float legendY = top + 20;
    for (const auto& curve : curves) {
        std::vector<glm::vec2> points;
        for (int i = 0; i <= 400; ++i) {
            const float n = static_cast<float>(i) / 400.0f;
            points.emplace_back(column(n), row(water::lightBand(n, curve.sharpness)));
        }
        const std::string style = std::string("stroke=\"") + curve.colour + "\" stroke-width=\"" +
                                  std::to_string(curve.strokeWidth) + "\"";
        svg.polyline(points, style);
        svg.line(column(0.6f), legendY, column(0.6f) + 24, legendY, style);
        std::string name = "s = " + std::to_string(static_cast<int>(curve.sharpness));
        if (curve.sharpness == water::kPaperBandSharpness) {
            name += " (the paper's)";
        }
        svg.text(column(0.6f) + 30, legendY + 4, name);
        legendY += 18;
    }
    // The paper's band's width at half its height, around the peak at n = 0.5.
    const float halfWidth = 0.5f * water::lightBandHalfMaxWidth(water::kPaperBandSharpness);
    svg.line(column(0.5f - halfWidth), row(0.5f), column(0.5f + halfWidth), row(0.5f),
             "stroke=\"#222\" stroke-width=\"1.5\"");
    char width_text[64];
    std::snprintf(width_text, sizeof width_text, "half-maximum width %.3f",
                  static_cast<double>(2.0f * halfWidth));
    svg.text(column(0.5f + halfWidth) + 6, row(0.5f) + 4, width_text);
    return svg.str();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: docs_figures OUTDIR\n");
        return 2;
    }
    const std::string folder = argv[1];
    const bool ok = save(folder + "/02_cameras.svg", camerasFigure()) &&
                    save(folder + "/08_bands.svg", bandsFigure());
    return ok ? 0 : 1;
}
