// The Dear ImGui layer and the panel every chapter shows: title, summary, docs page,
// parameters (made from the chapter's declaration), per-pass GPU times and FPS. F1 hides it.
// Desktop: common/app/ui.cpp. Browser: common/app/ui_web.cpp (no ImGui there: labels in a
// bitmap font, no panel).
#pragma once

#include "common/core/params.hpp"
#include "common/core/plot.hpp"
#include "common/gl/gpu_timer.hpp"

#include <functional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace water {

class ShaderLibrary;

struct PanelInfo {
    std::string title;
    std::string summary;
    std::string docsPage;
    std::string shaderError;  // shown in red while a hot reload fails
    std::string glError;      // the first OpenGL error seen, if any
    double fps = 0.0;         // 0 when frames are not timed (headless: the image must not depend
    double frameMs = 0.0;     // on how fast the machine is)
    double time = 0.0;        // the frame's clock
    bool paused = false;      // the clock is paused (key P)
    std::string compareNote;  // what the `compare` switch shows, or why this chapter has none
    bool compareRefused = false;  // `compare` is on but there is nothing to compare with
    std::vector<std::string>
        warnings;  // uniforms no parameter reaches (common/gl/uniform_check.hpp)
};

class UiLayer {
  public:
    // `shaders`: the browser build draws the labels with a program of its own from them.
    UiLayer(GLFWwindow* window, ShaderLibrary& shaders);
    ~UiLayer();
    UiLayer(const UiLayer&) = delete;
    UiLayer& operator=(const UiLayer&) = delete;

    // Starts a UI frame for a target of the given size (headless targets differ from the
    // window). Returns whether the UI wants the mouse / keyboard (then the camera leaves them).
    void beginFrame(int width, int height, bool overrideDisplaySize) const;
    void endFrame() const;      // draws into the currently bound framebuffer
    void discardFrame() const;  // ends the frame without drawing it
    bool wantsMouse() const;
    bool wantsKeyboard() const;
};

// A label over the image, for a chapter's overlay(): white text on a dark box whose top-left
// corner is (x, y) in pixels from the target's top-left corner (ImGui's convention; GL counts
// from the bottom). Drawn on ImGui's background list, under the panel.
void drawScreenLabel(float x, float y, const std::string& text);

// Curves in a plot frame (common/core/plot.hpp) over the image, with a dark background, the
// zero line, and above it a title and a legend of the series' names in their colours. Lines are not
// anti-aliased, so each curve keeps its exact colour (tests read them back).
void drawLinePlot(const PlotFrame& frame, const std::vector<PlotSeries>& series,
                  const std::string& title);

// Limits the labels drawn after it (the chapter's overlay included) to the columns
// [left, right) of the target, until the matching popLabelClip(). Compare mode draws each
// half's labels inside its half.
void pushLabelClip(float left, float right);
void popLabelClip();

// Widgets of a chapter's own, for its ui() (below the parameters in the panel): a section that
// folds (whether it is open now) and a line of text.
bool panelSection(const std::string& title);
void panelText(const std::string& line);

// Whether this build draws the panel over the image: the desktop's does (ImGui); the browser's
// has no ImGui (Debian ships no sources to compile it with emcc) and leaves it to the page.
bool panelOverImage();

// The chapter panel; returns true if a parameter changed.
// `chapterWidgets`, if given, draws the chapter's own widgets at the end of the panel.
bool drawChapterPanel(const PanelInfo& info, Params& params, const GpuTimer& timer,
                      const std::function<void()>& chapterWidgets = {});

}  // namespace water
