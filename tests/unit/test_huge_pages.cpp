// When a chapter restarts itself to ask glibc for transparent huge pages.
#include "common/core/huge_pages.hpp"

#include <catch2/catch.hpp>

using namespace water;

TEST_CASE("huge pages are asked for only where the kernel gives them on request", "[huge_pages]") {
    const std::string onRequest = "always [madvise] never\n";
    CHECK(tunablesAskingForHugePages(nullptr, onRequest) == "glibc.malloc.hugetlb=1");
    CHECK(tunablesAskingForHugePages("", onRequest) == "glibc.malloc.hugetlb=1");
    // Other tunables stay, joined by a colon.
    CHECK(tunablesAskingForHugePages("glibc.malloc.arena_max=2", onRequest) ==
          "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
    // Already set, to 1 (the restarted process) or by the user to anything: no restart.
    CHECK_FALSE(tunablesAskingForHugePages("glibc.malloc.hugetlb=1", onRequest));
    CHECK_FALSE(tunablesAskingForHugePages("glibc.malloc.hugetlb=0", onRequest));
    // All memory gets them anyway, none does, or the kernel has no such setting.
    CHECK_FALSE(tunablesAskingForHugePages(nullptr, "[always] madvise never\n"));
    CHECK_FALSE(tunablesAskingForHugePages(nullptr, "always madvise [never]\n"));
    CHECK_FALSE(tunablesAskingForHugePages(nullptr, ""));
}

TEST_CASE("malloc takes the setting that keeps freed blocks for reuse", "[huge_pages]") {
#if defined(__GLIBC__)
    // glibc refuses a threshold above 32 MiB on 64-bit systems (mallopt returns 0).
    CHECK(keepFreedBlocksForReuse());
#else
    CHECK_FALSE(keepFreedBlocksForReuse());
#endif
}
