#pragma once
// Whether this translation unit is built with a sanitizer (ASan, TSan, MSan). Their shadow
// memory reserves terabytes of address space, so an address-space limit (RLIMIT_AS) cannot
// be applied under them.

namespace vtp {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace vtp
