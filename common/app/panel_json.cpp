#include "common/app/panel_json.hpp"

#include "common/core/params_json.hpp"

namespace water {

std::string chapterPanelJson(const ChapterInfo& info, const Params& params) {
    std::string views;
    for (const CameraView& view : info.views) {
        views += (views.empty() ? "" : ", ") + jsonString(view.name);
    }
    return "{\"chapter\": " + jsonString(info.id) + ", \"title\": " + jsonString(info.title) +
           ", \"summary\": " + jsonString(info.summary) + ", \"views\": [" + views +
           "], \"params\": " + paramsJson(params) + "}";
}

}  // namespace water
