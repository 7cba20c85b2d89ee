// What the browser's panel (web/panel.js) is made from, as JSON: the chapter, its views and its
// parameters ({"chapter": "08_caustics", "title": ..., "views": ["above", ...], "params":
// [common/core/params_json.hpp's list]}). `--params-json` prints it; the web build hands the
// same text to the page.
#pragma once

#include "common/app/app.hpp"
#include "common/core/params.hpp"

#include <string>

namespace water {

std::string chapterPanelJson(const ChapterInfo& info, const Params& params);

}  // namespace water
