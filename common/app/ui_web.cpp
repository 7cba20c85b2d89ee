// The UI layer of the browser build. There is no ImGui to draw with: the panel is the page's
// (HTML, made from the parameter registry; to come), and the labels over the image are drawn
// here with the 5x7 bitmap font (common/core/bitmap_font.hpp), twice as tall, so that a line of
// it is about as wide and as tall as ImGui's 13-pixel font: white on a dark box, as ImGui
// draws them on the desktop, in another font. The plots over the image
// (chapter 04) stop the run with a message naming what is missing.
#include "common/app/ui.hpp"

#include "common/core/bitmap_font.hpp"
#include "common/core/image.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace water {
namespace {

constexpr int kRowScale = 2;  // 5x14 glyphs, 6 pixels apart (ImGui's are 13 high, 7 apart)
constexpr std::uint8_t kBoxAlpha = 170;

struct Label {
    int x = 0;
    int y = 0;
    std::string text;
    int clipLeft = 0;
    int clipRight = 0;
};

// The labels of one frame, drawn over it in endFrame(): rasterised on the CPU into an image of
// the target's size, uploaded, and blended over the target by one draw.
class LabelOverlay {
  public:
    explicit LabelOverlay(ShaderLibrary& shaders)
        : program_(&shaders.load("common/fullscreen.vert", "common/overlay.frag")) {}

    void begin(int width, int height) {
        width_ = width;
        height_ = height;
        labels_.clear();
        clips_.clear();
    }
    void add(float x, float y, const std::string& text) {
        const auto [left, right] = clips_.empty() ? std::pair<int, int>{0, width_} : clips_.back();
        labels_.push_back({static_cast<int>(x), static_cast<int>(y), text, left, right});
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
    int width_ = 1;
    int height_ = 1;
    std::vector<Label> labels_;
    std::vector<std::pair<int, int>> clips_;
};

Image LabelOverlay::rasterise() const {
    Image image{width_, height_, 4,
                std::vector<std::uint8_t>(static_cast<std::size_t>(width_ * height_) * 4, 0)};
    const auto pixel = [](const Image& of, int x, int y) {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(of.width) +
                static_cast<std::size_t>(x)) *
               4;
    };
    for (const Label& label : labels_) {
        // The text once at the font's size, then each of its rows twice over the box.
        const int textWidth = water::textWidth(label.text, 1);
        Image text{std::max(textWidth, 1), kGlyphHeight, 4,
                   std::vector<std::uint8_t>(
                       static_cast<std::size_t>(std::max(textWidth, 1)) * kGlyphHeight * 4, 0)};
        drawText(text, 0, 0, label.text, 1, Rgb{255, 255, 255}, 0, text.width);
        // The box ImGui draws: 2 pixels left of the text, 4 right, 1 above and below.
        const int left = std::max({label.x - 2, label.clipLeft, 0});
        const int right = std::min({label.x + textWidth + 4, label.clipRight, width_});
        const int top = std::max(label.y - 1, 0);
        const int bottom = std::min(label.y + kGlyphHeight * kRowScale + 1, height_);
        for (int y = top; y < bottom; ++y) {
            for (int x = left; x < right; ++x) {
                const int tx = x - (label.x + 1);
                const int ty = (y - label.y) / kRowScale;
                const bool ink = tx >= 0 && tx < text.width && y >= label.y && ty < text.height &&
                                 text.pixels[pixel(text, tx, ty)] == 255;
                std::uint8_t* p = &image.pixels[pixel(image, x, y)];
                p[0] = p[1] = p[2] = ink ? 255 : 0;
                p[3] = ink ? 255 : kBoxAlpha;
            }
        }
    }
    return image;
}

void LabelOverlay::draw() {
    if (labels_.empty()) {
        return;
    }
    const Image image = rasterise();
    if (!texture_ || width_ != image.width || height_ != image.height) {
        texture_ =
            makeTexture2D(image.width, image.height, 4, image.pixels.data(), GL_UNSIGNED_BYTE);
    } else {
        glBindTexture(GL_TEXTURE_2D, texture_->id());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA,
                        GL_UNSIGNED_BYTE, image.pixels.data());
    }
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    program_->use();
    program_->setTexture("overlay", *texture_, 0);
    triangle_.draw();
    glDisable(GL_BLEND);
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

void drawScreenLabel(float x, float y, const std::string& text) {
    overlay().add(x, y, text);
}

void drawLinePlot(const PlotFrame& frame, const std::vector<PlotSeries>& series,
                  const std::string& title) {
    (void)frame;
    (void)series;
    throw std::logic_error("the plot \"" + title +
                           "\" over the image is not drawn in the browser build yet");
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

bool drawChapterPanel(const PanelInfo& info, Params& params, const GpuTimer& timer,
                      const std::function<void()>& chapterWidgets) {
    (void)params;
    (void)timer;
    (void)chapterWidgets;
    throw std::logic_error("the browser build has no ImGui panel (" + info.title +
                           "): the page's panel sets the parameters");
}

}  // namespace water
