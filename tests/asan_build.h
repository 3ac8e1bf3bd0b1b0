// INVOC_TEST_ASAN is defined when the test is built with AddressSanitizer (gcc defines
// __SANITIZE_ADDRESS__, clang answers __has_feature): its shadow memory reserves terabytes of
// address space, keeps freed blocks back and runs the program 2-3 times slower, so tests that
// bound memory or CPU time adapt their bounds under it.
#ifndef INVOC_TESTS_ASAN_BUILD_H_
#define INVOC_TESTS_ASAN_BUILD_H_

#if defined(__SANITIZE_ADDRESS__)
#define INVOC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define INVOC_TEST_ASAN 1
#endif
#endif

#endif  // INVOC_TESTS_ASAN_BUILD_H_
