/// @file assert.hpp
/// Internal precondition checks (a broken invariant inside the library, not bad user input).
#pragma once

#include <cstdio>
#include <cstdlib>

/// Aborts with file, line and message when an internal invariant is broken. Active unless
/// IGMP_DISABLE_ASSERTS is defined; the checks are cheap and sit outside hot loops.
#ifndef IGMP_DISABLE_ASSERTS
#define IGMP_ASSERT(condition, message)                                                     \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::fprintf(stderr, "igmp: internal assertion failed at %s:%d: %s (%s)\n", __FILE__, \
                   __LINE__, #condition, message);                                          \
      std::abort();                                                                         \
    }                                                                                       \
  } while (false)
#else
#define IGMP_ASSERT(condition, message) ((void)0)
#endif
