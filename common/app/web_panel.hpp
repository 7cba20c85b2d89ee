// The browser's panel (web/panel.js) talks to the running chapter through five functions the
// page calls (Module.ccall): the chapter's views and parameters as JSON, a parameter set as
// --set takes it, a view chosen, the clock paused or moved. The web build only.
#pragma once

#include "common/app/app.hpp"
#include "common/app/session.hpp"
#include "common/core/params.hpp"

namespace water {

// The run the page's calls reach, from its first frame on; nullptr when it has ended.
void attachWebPanel(Session* session, const ChapterInfo* info, const Params* params);

}  // namespace water
