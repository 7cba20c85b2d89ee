// The UI layer of the browser build. There is no ImGui to draw with: the panel is the page's
// (HTML, web/panel.js, made from the parameter registry), and the labels and plots over the image
// are drawn here as ImGui lays them out on the desktop, in another font: the 5x7 bitmap font
// (common/core/bitmap_font.hpp), twice as tall, so that a line of it is about as wide and as
// tall as ImGui's 13-pixel font.
#include "common/app/ui.hpp"

#include "common/core/bitmap_font.hpp"
#include "common/core/image.hpp"
#include "common/gl/frame.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace water {
namespace {

constexpr int kRowScale = 2;  // 5x14 glyphs, 6 pixels apart (ImGui's are 13 high, 7 apart)
constexpr int kTextHeight = kGlyphHeight * kRowScale;

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// What is drawn over the image, in the order it was asked for, each within the columns
// [clipLeft, clipRight): a filled box, a box's outline, a line or a text.
struct Shape {
    enum class Kind { Fill, Outline, Line, Text } kind = Kind::Fill;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    Rgba colour;
    std::string text;
    int clipLeft = 0;
    int clipRight = 0;
};

// The shapes of one frame, drawn over it in endFrame(): rasterised on the CPU, in display
// colours, into an image of the target's size, uploaded, and blended over the frame's target
// (kFrameColorFormat) by one draw. ImGui lays them out the same way (its background list).
class LabelOverlay {
  public:
    explicit LabelOverlay(ShaderLibrary& shaders)
        : program_(&shaders.load("common/fullscreen.vert", "common/overlay.frag")) {}

    void begin(int width, int height) {
        width_ = width;
        height_ = height;
        shapes_.clear();
        clips_.clear();
    }
    void add(Shape shape) {
        const auto [left, right] = clips_.empty() ? std::pair<int, int>{0, width_} : clips_.back();
        shape.clipLeft = left;
        shape.clipRight = right;
        shapes_.push_back(std::move(shape));
    }
    void pushClip(float left, float right) {
        clips_.emplace_back(static_cast<int>(left), static_cast<int>(right));
    }
    void popClip() {
        if (!clips_.empty()) {
            clips_.pop_back();
        }
    }
    void draw();

  private:
    Image rasterise() const;

    const Program* program_;
    FullscreenTriangle triangle_;
    std::optional<Texture> texture_;
    int textureWidth_ = 0;
    int textureHeight_ = 0;
    Framebuffer under_{kFrameColorFormat};  // the target's bytes, read while it is written
    int width_ = 1;
    int height_ = 1;
    std::vector<Shape> shapes_;
    std::vector<std::pair<int, int>> clips_;
};

std::size_t pixelOffset(const Image& image, int x, int y) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(x)) *
           4;
}

// `colour` over the pixel (x, y), if it lies in the image and in the shape's columns.
void blendOver(Image& image, const Shape& shape, int x, int y, Rgba colour) {
    if (x < std::max(shape.clipLeft, 0) || x >= std::min(shape.clipRight, image.width) || y < 0 ||
        y >= image.height) {
        return;
    }
    std::uint8_t* p = &image.pixels[pixelOffset(image, x, y)];
    const float a = static_cast<float>(colour.a) / 255.0f;
    const float under = static_cast<float>(p[3]) / 255.0f * (1.0f - a);
    const float out = a + under;
    const auto mix = [&](std::uint8_t top, std::uint8_t below) {
        return static_cast<std::uint8_t>(
            std::lround((static_cast<float>(top) * a + static_cast<float>(below) * under) / out));
    };
    p[0] = mix(colour.r, p[0]);
    p[1] = mix(colour.g, p[1]);
    p[2] = mix(colour.b, p[2]);
    p[3] = static_cast<std::uint8_t>(std::lround(out * 255.0f));
}

int pixel(float v) {
    return static_cast<int>(std::floor(v));
}

void rasteriseShape(Image& image, const Shape& shape) {
    switch (shape.kind) {
        case Shape::Kind::Fill:
            for (int y = pixel(shape.y0); y < pixel(shape.y1); ++y) {
                for (int x = pixel(shape.x0); x < pixel(shape.x1); ++x) {
                    blendOver(image, shape, x, y, shape.colour);
                }
            }
            break;
        case Shape::Kind::Outline:
            for (int x = pixel(shape.x0); x < pixel(shape.x1); ++x) {
                blendOver(image, shape, x, pixel(shape.y0), shape.colour);
                blendOver(image, shape, x, pixel(shape.y1) - 1, shape.colour);
            }
            for (int y = pixel(shape.y0); y < pixel(shape.y1); ++y) {
                blendOver(image, shape, pixel(shape.x0), y, shape.colour);
                blendOver(image, shape, pixel(shape.x1) - 1, y, shape.colour);
            }
            break;
        case Shape::Kind::Line: {
            // One pixel wide and not smoothed, as on the desktop: each curve keeps its colour.
            const float dx = shape.x1 - shape.x0;
            const float dy = shape.y1 - shape.y0;
            const int steps =
                std::max(1, static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
            for (int i = 0; i <= steps; ++i) {
                const float t = static_cast<float>(i) / static_cast<float>(steps);
                blendOver(image, shape, pixel(shape.x0 + dx * t), pixel(shape.y0 + dy * t),
                          shape.colour);
            }
            break;
        }
        case Shape::Kind::Text: {
            // The text once at the font's size, then each of its rows twice.
            const int width = std::max(textWidth(shape.text, 1), 1);
            Image glyphs{
                width, kGlyphHeight, 4,
                std::vector<std::uint8_t>(static_cast<std::size_t>(width * kGlyphHeight) * 4, 0)};
            drawText(glyphs, 0, 0, shape.text, 1, Rgb{255, 255, 255}, 0, width);
            for (int y = 0; y < kTextHeight; ++y) {
                for (int x = 0; x < width; ++x) {
                    if (glyphs.pixels[pixelOffset(glyphs, x, y / kRowScale)] == 255) {
                        blendOver(image, shape, pixel(shape.x0) + x, pixel(shape.y0) + y,
                                  shape.colour);
                    }
                }
            }
            break;
        }
    }
}

Image LabelOverlay::rasterise() const {
    Image image{width_, height_, 4,
                std::vector<std::uint8_t>(static_cast<std::size_t>(width_ * height_) * 4, 0)};
    for (const Shape& shape : shapes_) {
        rasteriseShape(image, shape);
    }
    return image;
}

void LabelOverlay::draw() {
    if (shapes_.empty()) {
        return;
    }
    const Image image = rasterise();
    if (!texture_ || textureWidth_ != image.width || textureHeight_ != image.height) {
        texture_ =
            makeTexture2D(image.width, image.height, 4, image.pixels.data(), GL_UNSIGNED_BYTE);
        textureWidth_ = image.width;
        textureHeight_ = image.height;
    } else {
        glBindTexture(GL_TEXTURE_2D, texture_->id());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA,
                        GL_UNSIGNED_BYTE, image.pixels.data());
    }
    // ImGui blends display colours. An sRGB target blends linear light, so the shader blends
    // instead, over a copy of the target (a blit between two sRGB targets copies the bytes).
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    under_.resize(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(target));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, under_.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    program_->use();
    program_->setTexture("overlay", *texture_, 0);
    program_->setTexture("under", under_.color(), 1);
    triangle_.draw();
    glEnable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
}

// The overlay of the one UiLayer, as ImGui keeps its one context.
LabelOverlay*& current() {
    static LabelOverlay* overlay = nullptr;
    return overlay;
}

LabelOverlay& overlay() {
    if (current() == nullptr) {
        throw std::logic_error("a label over the image needs the run loop's UI layer");
    }
    return *current();
}

}  // namespace

UiLayer::UiLayer(GLFWwindow* window, ShaderLibrary& shaders) {
    (void)window;
    current() = new LabelOverlay(shaders);
}

UiLayer::~UiLayer() {
    delete current();
    current() = nullptr;
}

void UiLayer::beginFrame(int width, int height, bool overrideDisplaySize) const {
    (void)overrideDisplaySize;
    overlay().begin(width, height);
}

void UiLayer::endFrame() const {
    overlay().draw();
}

void UiLayer::discardFrame() const {
    overlay().begin(1, 1);
}

// The page's own controls take the mouse and the keys before the canvas sees them.
bool UiLayer::wantsMouse() const {
    return false;
}
bool UiLayer::wantsKeyboard() const {
    return false;
}

namespace {

Shape box(float x0, float y0, float x1, float y1, Rgba colour) {
    return {Shape::Kind::Fill, x0, y0, x1, y1, colour, "", 0, 0};
}

Shape text(float x, float y, const std::string& line, Rgba colour) {
    return {Shape::Kind::Text, x, y, 0.0f, 0.0f, colour, line, 0, 0};
}

float textWidthOf(const std::string& line) {
    return static_cast<float>(textWidth(line, 1));
}

}  // namespace

void drawScreenLabel(float x, float y, const std::string& text) {
    // The box ImGui draws: 2 pixels left of the text, 4 right, 1 above and below.
    overlay().add(box(x - 2.0f, y - 1.0f, x + textWidthOf(text) + 4.0f,
                      y + static_cast<float>(kTextHeight) + 1.0f, Rgba{0, 0, 0, 170}));
    overlay().add(water::text(x + 1.0f, y, text, Rgba{255, 255, 255, 255}));
}

void drawLinePlot(const PlotFrame& frame, const std::vector<PlotSeries>& series,
                  const std::string& title) {
    const float right = frame.left + frame.width;
    const float bottom = frame.top + frame.height;
    overlay().add(box(frame.left, frame.top, right, bottom, Rgba{0, 0, 0, 190}));
    overlay().add({Shape::Kind::Outline, frame.left, frame.top, right, bottom,
                   Rgba{255, 255, 255, 255}, "", 0, 0});
    if (frame.yMin < 0.0f && frame.yMax > 0.0f) {
        const float zero = frame.row(0.0f);
        overlay().add(
            {Shape::Kind::Line, frame.left, zero, right, zero, Rgba{110, 110, 110, 255}, "", 0, 0});
    }
    // The legend goes on the title's line, above the frame, so nothing but the curves is inside.
    float legendX = frame.left + textWidthOf(title) + 14.0f;
    const float legendY = frame.top - 17.0f;
    for (const PlotSeries& s : series) {
        const Rgba colour{s.red, s.green, s.blue, 255};
        const std::size_t n = s.values.size();
        const auto x = [&](std::size_t k) {
            return frame.column(frame.xMin + (frame.xMax - frame.xMin) * static_cast<float>(k) /
                                                 static_cast<float>(n - 1));
        };
        for (std::size_t i = 1; i < n; ++i) {
            overlay().add({Shape::Kind::Line, x(i - 1), frame.row(s.values[i - 1]), x(i),
                           frame.row(s.values[i]), colour, "", 0, 0});
        }
        const float width = textWidthOf(s.name);
        overlay().add(box(legendX - 3.0f, legendY - 1.0f, legendX + width + 3.0f,
                          legendY + static_cast<float>(kTextHeight) + 1.0f, Rgba{0, 0, 0, 170}));
        overlay().add(water::text(legendX, legendY, s.name, colour));
        legendX += width + 8.0f;
    }
    drawScreenLabel(frame.left, frame.top - 18.0f, title);
}

void pushLabelClip(float left, float right) {
    overlay().pushClip(left, right);
}

void popLabelClip() {
    overlay().popClip();
}

bool panelOverImage() {
    return false;
}

// A chapter's ui() runs inside the panel only, which the browser build does not draw.
bool panelSection(const std::string& title) {
    throw std::logic_error("the browser build has no ImGui panel for the section " + title);
}

void panelText(const std::string& line) {
    throw std::logic_error("the browser build has no ImGui panel for the line " + line);
}

bool drawChapterPanel(const PanelInfo& info, Params& params, const GpuTimer& timer,
                      const std::function<void()>& chapterWidgets) {
    (void)params;
    (void)timer;
    (void)chapterWidgets;
    throw std::logic_error("the browser build has no ImGui panel (" + info.title +
                           "): the page's panel sets the parameters");
}

}  // namespace water
