// Whether the suite runs under AddressSanitizer, whose shadow memory needs terabytes of
// address space: an address-space limit (`ulimit -v`) proves "no memory needed" only
// without it.
#pragma once

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SW_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(SW_UNDER_ASAN)
inline constexpr bool kUnderAsan = true;
#else
inline constexpr bool kUnderAsan = false;
#endif
