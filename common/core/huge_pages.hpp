// Whether a chapter should ask glibc for transparent huge pages, as a pure decision.
//
// Most of what a chapter's start-up costs beyond chapter 01 is page faults: the first touch of
// each 4 KiB page of a new 3D texture, framebuffer or volume traps into the kernel (in a virtual
// machine, about 10 us each: 32 MiB is 8192 faults, about 90 ms). A transparent huge page maps
// 2 MiB per fault. When the kernel gives them only to memory that asks for them (the setting
// "madvise" in /sys/kernel/mm/transparent_hugepage/enabled), glibc's malloc asks for them only
// if the environment says so when the process starts: GLIBC_TUNABLES=glibc.malloc.hugetlb=1.
// The driver's textures come from malloc, so this is the one way to reach them.
//
// The second helper keeps what is freed: by default glibc maps each block of 128 KiB or more
// (a size it raises as it goes) on its own and gives it back to the kernel when it is freed,
// so the next such block is faulted in, and zeroed, anew.
#pragma once

#include <optional>
#include <string>

namespace water {

// The value GLIBC_TUNABLES should have for malloc to ask for huge pages, given its current
// value (nullptr when unset) and the text of the kernel's setting file; nothing when asking
// would change nothing: the tunable is already set (to any value: the user's choice stands),
// or the kernel gives huge pages to all memory ("[always]") or to none ("[never]", or an
// empty text when the file is missing). Other tunables already set are kept.
std::optional<std::string> tunablesAskingForHugePages(const char* current,
                                                      const std::string& kernelSetting);

// Asks malloc to serve blocks of up to 32 MiB (the most glibc allows) from its heap, so that a
// block freed is reused by the next one instead of going back to the kernel. The driver and
// its compiler allocate and free many such blocks while a chapter starts: chapter 07 started in
// 464 ms instead of 560 (median of 9 rounds taking turns), resident memory unchanged. Returns
// whether the allocator took the setting (false where it is not glibc's).
bool keepFreedBlocksForReuse();

}  // namespace water
