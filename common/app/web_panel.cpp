#include "common/app/web_panel.hpp"

#include "common/app/panel_json.hpp"

#include <emscripten/emscripten.h>

#include <string>

namespace water {
namespace {

struct WebPanel {
    Session* session = nullptr;
    const ChapterInfo* info = nullptr;
    const Params* params = nullptr;
    std::string text;  // what the last call returned: the page copies it before the next
};

WebPanel& panel() {
    static WebPanel instance;
    return instance;
}

}  // namespace

void attachWebPanel(Session* session, const ChapterInfo* info, const Params* params) {
    panel() = WebPanel{session, info, params, ""};
}

}  // namespace water

// The page's side: web/chapter.html.in calls these by name.
extern "C" {

// {"chapter": ..., "views": [...], "params": [...]} (common/app/panel_json.hpp), or "" before
// the first frame.
EMSCRIPTEN_KEEPALIVE const char* water_panel_json() {
    water::WebPanel& p = water::panel();
    p.text = p.session ? water::chapterPanelJson(*p.info, *p.params) : "";
    return p.text.c_str();
}

// "" when the value was taken, else why not (the value stays as it was).
EMSCRIPTEN_KEEPALIVE const char* water_set(const char* name, const char* value) {
    water::WebPanel& p = water::panel();
    p.text = p.session ? p.session->setParam(name, value) : "the chapter is not running";
    return p.text.c_str();
}

EMSCRIPTEN_KEEPALIVE int water_view(const char* name) {
    water::WebPanel& p = water::panel();
    return p.session && p.session->setView(name) ? 1 : 0;
}

EMSCRIPTEN_KEEPALIVE void water_pause(int paused) {
    if (water::Session* session = water::panel().session) {
        session->setPaused(paused != 0);
    }
}

EMSCRIPTEN_KEEPALIVE void water_time(double seconds) {
    if (water::Session* session = water::panel().session) {
        session->setTime(seconds);
    }
}
}
