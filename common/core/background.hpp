// Work started now and awaited later (std::future::get): on a thread of its own on the desktop.
// The browser build has no threads, and there std::async's refused thread never returns: the
// work is done at get(), on the calling thread.
#pragma once

#include <future>
#include <type_traits>
#include <utility>

namespace water {

#ifdef __EMSCRIPTEN__
inline constexpr std::launch kBackgroundLaunch = std::launch::deferred;
#else
inline constexpr std::launch kBackgroundLaunch = std::launch::async;
#endif

template <typename Work>
std::future<std::invoke_result_t<std::decay_t<Work>>> inBackground(Work&& work) {
    return std::async(kBackgroundLaunch, std::forward<Work>(work));
}

}  // namespace water
