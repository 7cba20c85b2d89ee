// OpenGL errors, from KHR_debug where the driver has it and from glGetError after every frame.
// No OpenGL error is allowed in any frame: the run loop stops headless runs at the first one.
#pragma once

#include <string>

namespace water {

struct GlDiagnostics {
    int errors = 0;
    std::string first;  // the first error's message, for the console and the panel
};

// Sends the driver's debug messages to `diagnostics` and stderr (where the context has
// KHR_debug). `diagnostics` must outlive the context's use of it.
void enableDebugOutput(GlDiagnostics& diagnostics);

// Drains glGetError; counts each error, and keeps the first one with its frame index.
void checkGlErrors(GlDiagnostics& diagnostics, long frame);

}  // namespace water
