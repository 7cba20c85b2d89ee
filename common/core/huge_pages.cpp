#include "common/core/huge_pages.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace water {

std::optional<std::string> tunablesAskingForHugePages(const char* current,
                                                      const std::string& kernelSetting) {
    const std::string ask = "glibc.malloc.hugetlb=1";
    // The kernel marks the mode in use with brackets: "always [madvise] never".
    if (kernelSetting.find("[madvise]") == std::string::npos) {
        return std::nullopt;
    }
    if (current == nullptr || *current == '\0') {
        return ask;
    }
    const std::string tunables = current;
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) {
        return std::nullopt;
    }
    return tunables + ":" + ask;  // tunables are separated by colons
}

bool keepFreedBlocksForReuse() {
#if defined(__GLIBC__)
    return mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
#else
    return false;
#endif
}

}  // namespace water
