#pragma once
// How long a command may take to stop after SIGINT or SIGTERM in the signal tests (issue 26:
// "every command must stop within 2 s"). The commands check the stop flag at least every step
// or every 4,096 rows read, and stop in well under a second in the normal build (the
// measurements are in docs/security.md). A sanitizer build (AddressSanitizer, ThreadSanitizer:
// the test and the formsim it runs are built alike) runs the same loops several times slower
// and gets a larger allowance, so that it fails on a command that goes on working, not on a
// slow one.

#include <chrono>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FORMSIM_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define FORMSIM_TEST_SANITIZED 1
#endif
#endif

namespace formsim::test {

#ifdef FORMSIM_TEST_SANITIZED
inline constexpr std::chrono::milliseconds kStopBound{8000};
#else
inline constexpr std::chrono::milliseconds kStopBound{2000};
#endif

}  // namespace formsim::test
