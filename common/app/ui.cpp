#include "common/app/ui.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <string>

namespace water {

UiLayer::UiLayer(GLFWwindow* window, ShaderLibrary& shaders) {
    (void)shaders;  // ImGui has its own
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.92f;
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

UiLayer::~UiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void UiLayer::beginFrame(int width, int height, bool overrideDisplaySize) const {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (overrideDisplaySize) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = 1.0f / 60.0f;
    }
    ImGui::NewFrame();
}

void UiLayer::endFrame() const {
    ImGui::Render();
    // Nothing to draw (a headless frame without the panel or labels): the backend would still
    // save, set and restore the GL state around an empty list.
    ImDrawData* drawData = ImGui::GetDrawData();
    if (drawData != nullptr && drawData->TotalVtxCount > 0) {
        ImGui_ImplOpenGL3_RenderDrawData(drawData);
    }
}

void UiLayer::discardFrame() const {
    ImGui::EndFrame();
}

bool UiLayer::wantsMouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}
bool UiLayer::wantsKeyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

namespace {

bool drawParam(Param& p) {
    const char* label = p.name.c_str();
    bool changed = false;
    switch (p.type) {
        case ParamType::Float:
            changed = ImGui::SliderFloat(label, std::get<float*>(p.target),
                                         static_cast<float>(p.min), static_cast<float>(p.max));
            break;
        case ParamType::Int:
            if (p.powerOfTwo) {
                // Step through the powers of two in range.
                int* v = std::get<int*>(p.target);
                int exponent = 0;
                while ((1 << (exponent + 1)) <= *v) {
                    ++exponent;
                }
                int minExp = 0;
                while ((1 << minExp) < static_cast<int>(p.min)) {
                    ++minExp;
                }
                int maxExp = minExp;
                while ((1 << (maxExp + 1)) <= static_cast<int>(p.max)) {
                    ++maxExp;
                }
                const std::string shown = std::to_string(*v);
                if (ImGui::SliderInt(label, &exponent, minExp, maxExp, shown.c_str())) {
                    *v = 1 << exponent;
                    changed = true;
                }
            } else if (p.max - p.min > 1000.0) {  // e.g. a seed: typed, not slid
                int* v = std::get<int*>(p.target);
                if (ImGui::InputInt(label, v)) {
                    *v = std::clamp(*v, static_cast<int>(p.min), static_cast<int>(p.max));
                    changed = true;
                }
            } else {
                changed = ImGui::SliderInt(label, std::get<int*>(p.target), static_cast<int>(p.min),
                                           static_cast<int>(p.max));
            }
            break;
        case ParamType::Bool:
            changed = ImGui::Checkbox(label, std::get<bool*>(p.target));
            break;
        case ParamType::Color:
            changed = ImGui::ColorEdit3(label, glm::value_ptr(*std::get<glm::vec3*>(p.target)));
            break;
        case ParamType::Choice: {
            const ChoiceTarget& choice = std::get<ChoiceTarget>(p.target);
            const int v = choice.index();
            if (ImGui::BeginCombo(label, p.choices.at(static_cast<std::size_t>(v)).c_str())) {
                for (std::size_t i = 0; i < p.choices.size(); ++i) {
                    const bool selected = static_cast<int>(i) == v;
                    if (ImGui::Selectable(p.choices[i].c_str(), selected)) {
                        choice.select(static_cast<int>(i));
                        changed = true;
                    }
                }
                ImGui::EndCombo();
            }
            break;
        }
    }
    if (ImGui::IsItemHovered() && !p.meaning.empty()) {
        ImGui::SetTooltip("%s", p.meaning.c_str());
    }
    return changed;
}

}  // namespace

void drawScreenLabel(float x, float y, const std::string& text) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    draw->AddRectFilled(ImVec2(x - 2, y - 1), ImVec2(x + size.x + 4, y + size.y + 1),
                        IM_COL32(0, 0, 0, 170));
    draw->AddText(ImVec2(x + 1, y), IM_COL32(255, 255, 255, 255), text.c_str());
}

void drawLinePlot(const PlotFrame& frame, const std::vector<PlotSeries>& series,
                  const std::string& title) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImDrawListFlags flags = draw->Flags;
    draw->Flags &= ~ImDrawListFlags_AntiAliasedLines;
    const ImVec2 topLeft(frame.left, frame.top);
    const ImVec2 bottomRight(frame.left + frame.width, frame.top + frame.height);
    draw->AddRectFilled(topLeft, bottomRight, IM_COL32(0, 0, 0, 190));
    draw->AddRect(topLeft, bottomRight, IM_COL32(255, 255, 255, 255));
    if (frame.yMin < 0.0f && frame.yMax > 0.0f) {
        const float zero = frame.row(0.0f);
        draw->AddLine(ImVec2(frame.left, zero), ImVec2(bottomRight.x, zero),
                      IM_COL32(110, 110, 110, 255));
    }
    // The legend goes on the title's line, above the frame, so nothing but the curves is inside.
    float legendX = frame.left + ImGui::CalcTextSize(title.c_str()).x + 14.0f;
    const float legendY = frame.top - 17.0f;
    for (const PlotSeries& s : series) {
        const ImU32 colour = IM_COL32(s.red, s.green, s.blue, 255);
        const std::size_t n = s.values.size();
        for (std::size_t i = 1; i < n; ++i) {
            const auto x = [&](std::size_t k) {
                return frame.column(frame.xMin + (frame.xMax - frame.xMin) * static_cast<float>(k) /
                                                     static_cast<float>(n - 1));
            };
            draw->AddLine(ImVec2(x(i - 1), frame.row(s.values[i - 1])),
                          ImVec2(x(i), frame.row(s.values[i])), colour);
        }
        const ImVec2 size = ImGui::CalcTextSize(s.name.c_str());
        draw->AddRectFilled(ImVec2(legendX - 3.0f, legendY - 1.0f),
                            ImVec2(legendX + size.x + 3.0f, legendY + size.y + 1.0f),
                            IM_COL32(0, 0, 0, 170));
        draw->AddText(ImVec2(legendX, legendY), colour, s.name.c_str());
        legendX += size.x + 8.0f;
    }
    draw->Flags = flags;
    drawScreenLabel(frame.left, frame.top - 18.0f, title);
}

void pushLabelClip(float left, float right) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    draw->PushClipRect(ImVec2(left, 0.0f), ImVec2(right, ImGui::GetIO().DisplaySize.y), true);
}

void popLabelClip() {
    ImGui::GetBackgroundDrawList()->PopClipRect();
}

bool panelOverImage() {
    return true;
}

bool panelSection(const std::string& title) {
    return ImGui::CollapsingHeader(title.c_str());
}

void panelText(const std::string& line) {
    ImGui::TextUnformatted(line.c_str());
}

bool drawChapterPanel(const PanelInfo& info, Params& params, const GpuTimer& timer,
                      const std::function<void()>& chapterWidgets) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
    bool changed = false;
    if (ImGui::Begin(info.title.c_str())) {
        ImGui::TextWrapped("%s", info.summary.c_str());
        ImGui::TextDisabled("Read: %s", info.docsPage.c_str());
        ImGui::TextDisabled("F1 hides this panel; Tab: orbit / fly");
        if (!info.shaderError.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
            ImGui::TextWrapped("Shader reload failed, the last good program stays:\n%s",
                               info.shaderError.c_str());
            ImGui::PopStyleColor();
        }
        for (const std::string& warning : info.warnings) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
            ImGui::TextWrapped("Warning: %s", warning.c_str());
            ImGui::PopStyleColor();
        }
        if (!info.glError.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
            ImGui::TextWrapped("%s", info.glError.c_str());
            ImGui::PopStyleColor();
        }
        ImGui::Separator();
        ImGui::PushItemWidth(170);
        // One collapsible group per name prefix ("light", "water", ...), in declaration order.
        std::string group;
        bool open = true;
        for (Param& p : params.all()) {
            const std::string prefix = p.name.substr(0, p.name.find('.'));
            if (prefix != group) {
                group = prefix;
                open = ImGui::CollapsingHeader(group.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
            }
            if (open && drawParam(p)) {
                changed = true;
                if (p.onChange) {
                    p.onChange();
                }
            }
        }
        ImGui::PopItemWidth();
        if (changed) {
            params.touch();
        }
        if (!info.compareNote.empty()) {
            if (info.compareRefused) {
                ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
                ImGui::TextWrapped("%s", info.compareNote.c_str());
                ImGui::PopStyleColor();
            } else {
                ImGui::PushTextWrapPos(0.0f);
                ImGui::TextDisabled("%s", info.compareNote.c_str());
                ImGui::PopTextWrapPos();
            }
        }
        ImGui::Separator();
        if (info.frameMs > 0.0) {
            ImGui::Text("%.1f FPS, frame %.2f ms, t = %.2f s%s", info.fps, info.frameMs, info.time,
                        info.paused ? " (paused: P runs, N steps)" : "");
        } else {
            ImGui::TextDisabled("t = %.2f s (headless frames are not timed)", info.time);
        }
        for (const GpuTimer::PassTimes& pass : timer.passes()) {
            const double ms = timer.latest(pass.name);
            if (ms >= 0.0) {
                ImGui::Text("  %-12s %7.2f ms (GPU)", pass.name.c_str(), ms);
            }
        }
        if (chapterWidgets) {
            ImGui::Separator();
            chapterWidgets();  // inside the panel, under the parameters
        }
    }
    ImGui::End();
    return changed;
}

}  // namespace water
