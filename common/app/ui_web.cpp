// The UI layer of the browser build. There is no ImGui to draw with: the panel is the page's
// (HTML, made from the parameter registry), and nothing is drawn over the image yet. The
// labels and plots that some chapters draw over it (and compare mode's) stop the run with a
// message naming what is missing, rather than leave a picture without them.
#include "common/app/ui.hpp"

#include <stdexcept>

namespace water {
namespace {

[[noreturn]] void notInTheBrowser(const std::string& what) {
    throw std::logic_error(what + " over the image is not drawn in the browser build yet");
}

}  // namespace

UiLayer::UiLayer(GLFWwindow* window) {
    (void)window;
}

UiLayer::~UiLayer() = default;

void UiLayer::beginFrame(int width, int height, bool overrideDisplaySize) const {
    (void)width;
    (void)height;
    (void)overrideDisplaySize;
}

void UiLayer::endFrame() const {}

void UiLayer::discardFrame() const {}

// The page's own controls take the mouse and the keys before the canvas sees them.
bool UiLayer::wantsMouse() const {
    return false;
}
bool UiLayer::wantsKeyboard() const {
    return false;
}

void drawScreenLabel(float x, float y, const std::string& text) {
    (void)x;
    (void)y;
    notInTheBrowser("the label \"" + text + "\"");
}

void drawLinePlot(const PlotFrame& frame, const std::vector<PlotSeries>& series,
                  const std::string& title) {
    (void)frame;
    (void)series;
    notInTheBrowser("the plot \"" + title + "\"");
}

void pushLabelClip(float left, float right) {
    (void)left;
    (void)right;
}

void popLabelClip() {}

bool panelOverImage() {
    return false;
}

bool drawChapterPanel(const PanelInfo& info, Params& params, const GpuTimer& timer,
                      const std::function<void()>& chapterWidgets) {
    (void)params;
    (void)timer;
    (void)chapterWidgets;
    notInTheBrowser("the ImGui panel of " + info.title);
}

}  // namespace water
