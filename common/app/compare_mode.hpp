// Compare mode: the chapter beside itself with its lesson off (`--set compare=on`, or the panel's
// switch). The left half is the chapter with its declared lesson-off settings applied (it looks
// like the chapter before it), the right half as it is, pixel for pixel, with a divider and a
// label over each half.
#pragma once

#include "common/app/app.hpp"

#include <optional>
#include <string>
#include <vector>

namespace water {

// The `compare` parameter every chapter has, what it says, and its checks.
class CompareSwitch {
  public:
    explicit CompareSwitch(const ChapterInfo& info) : info_(info) {}

    void declare(Params& params);
    // Once the command line is applied: the lesson-off settings must be ones the chapter has
    // (else the chapter is wrong: std::runtime_error, status 1), and compare=on needs them (else
    // UsageError).
    void check(Params& params) const;

    bool on() const { return on_; }
    bool active() const { return on_ && info_.lessonOff.available(); }
    const std::vector<std::string>& settings() const { return info_.lessonOff.settings; }
    std::string leftLabel() const { return "lesson off, as " + previousChapter(); }
    // For --help and the panel.
    std::string note() const;

  private:
    std::string unavailableReason() const;
    std::string previousChapter() const;  // "03_noise" -> "02"

    const ChapterInfo& info_;
    bool on_ = false;
};

// The frames of compare mode, in the order the run loop draws them.
class SplitRender {
  public:
    SplitRender(Chapter& chapter, const ChapterInfo& info, Params& params,
                const CompareSwitch& compare)
        : chapter_(chapter), info_(info), params_(params), compare_(compare) {}

    // First: the chapter with its lesson-off settings applied, into an offscreen target of the
    // frame's size, its passes timed as "off:<pass>". The settings are undone exactly before the
    // normal render. deltaTime is 0 so that a simulation steps once per frame, in the normal
    // update.
    void renderLessonOff(const Frame& frame, GpuTimer& timer);
    // What renderLessonOff() drew.
    const Framebuffer& lessonOffPicture() const { return *lessonOffTarget_; }
    // After the normal render: the left columns copied over from the lesson-off render, pixel for
    // pixel, and the divider. Leaves the frame's target bound.
    void composeSplit(const Frame& frame, GpuTimer& timer) const;
    // The chapter's overlay labels once per half, clipped to it and drawn with that half's
    // settings, and a label naming what the half shows (inside a UI frame).
    void drawOverlays(const Frame& frame) const;

  private:
    Chapter& chapter_;
    const ChapterInfo& info_;
    Params& params_;
    const CompareSwitch& compare_;
    std::optional<Framebuffer> lessonOffTarget_;  // made when first needed
};

}  // namespace water
