#include "common/app/compare_mode.hpp"

#include "common/app/ui.hpp"
#include "common/core/lesson_off.hpp"
#include "common/core/split_view.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace water {

void CompareSwitch::declare(Params& params) {
    params
        .addBool("compare", &on_, false,
                 info_.lessonOff.available()
                     ? "split the frame: left, this chapter with its lesson off (as chapter " +
                           previousChapter() + "); right, as it is"
                     : "split the frame, lesson off and on (" + unavailableReason() + ")")
        .uniform = false;
}

void CompareSwitch::check(Params& params) const {
    if (info_.lessonOff.available()) {
        try {
            const ScopedSettings probe(params, info_.lessonOff.settings);
        } catch (const ParamError& error) {
            throw std::runtime_error(
                "chapter " + info_.id +
                " declares a lesson-off setting it cannot take: " + error.what());
        }
    } else if (on_) {
        throw UsageError("bad argument '--set compare=on': " + unavailableReason());
    }
}

std::string CompareSwitch::note() const {
    if (!info_.lessonOff.available()) {
        return "compare: " + unavailableReason();
    }
    std::string settings;
    for (const std::string& setting : info_.lessonOff.settings) {
        settings += (settings.empty() ? "" : " ") + setting;
    }
    return "compare: the left half is this chapter with its lesson off (" + settings +
           "), as chapter " + previousChapter() + " looks; the right half as it is";
}

std::string CompareSwitch::unavailableReason() const {
    const std::string& why = info_.lessonOff.unavailableBecause;
    return "no comparison in this chapter: " +
           (why.empty() ? std::string("it declares no lesson-off settings") : why);
}

std::string CompareSwitch::previousChapter() const {
    const int number = std::atoi(info_.id.substr(0, 2).c_str());
    char text[16];
    std::snprintf(text, sizeof text, "%02d", std::max(number - 1, 0));
    return text;
}

void SplitRender::renderLessonOff(const Frame& frame, GpuTimer& timer) {
    if (!lessonOffTarget_) {
        lessonOffTarget_.emplace(kFrameColorFormat);
    }
    lessonOffTarget_->resize(frame.width, frame.height);
    Frame off = frame;
    off.target = lessonOffTarget_->id();
    off.deltaTime = 0.0;
    const ScopedSettings lessonOff(params_, compare_.settings());
    timer.setPassPrefix("off:");
    chapter_.update(off);
    off.bindTarget();
    chapter_.render(off, timer);
    timer.setPassPrefix("");
}

void SplitRender::composeSplit(const Frame& frame, GpuTimer& timer) const {
    auto pass = timer.pass("split");
    const SplitView split = splitView(frame.width, frame.height);
    const GLboolean scissorWasOn = glIsEnabled(GL_SCISSOR_TEST);
    GLfloat clearColor[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor);
    glDisable(GL_SCISSOR_TEST);  // it would clip the copy
    glBindFramebuffer(GL_READ_FRAMEBUFFER, lessonOffTarget_->id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, frame.target);
    if (split.leftWidth > 0) {
        glBlitFramebuffer(0, 0, split.leftWidth, frame.height, 0, 0, split.leftWidth, frame.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    if (split.dividerWidth > 0) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(split.dividerX, 0, split.dividerWidth, frame.height);
        glClearColor(0.92f, 0.92f, 0.92f, 1.0f);  // on the encoded picture: a display grey
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glClearColor(clearColor[0], clearColor[1], clearColor[2], clearColor[3]);
    if (scissorWasOn == GL_TRUE) {
        glEnable(GL_SCISSOR_TEST);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    frame.bindTarget();
}

void SplitRender::drawOverlays(const Frame& frame) const {
    const SplitView view = splitView(frame.width, frame.height);
    const float rightStart = static_cast<float>(view.dividerX + view.dividerWidth);
    {
        const ScopedSettings lessonOff(params_, compare_.settings());
        pushLabelClip(0.0f, static_cast<float>(view.dividerX));
        chapter_.overlay(frame);
        drawScreenLabel(static_cast<float>(view.labelInset), 4.0f, compare_.leftLabel());
        popLabelClip();
    }
    pushLabelClip(rightStart, static_cast<float>(frame.width));
    chapter_.overlay(frame);
    drawScreenLabel(rightStart + static_cast<float>(view.labelInset), 4.0f, info_.title);
    popLabelClip();
}

}  // namespace water
