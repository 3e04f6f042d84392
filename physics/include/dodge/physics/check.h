// Always-on invariant checks (error tier 2 in DESIGN.md): a broken internal invariant aborts
// loudly with file, line and the failed condition, in every build type. Bad *input* is not an
// invariant: it throws dodge::InputError instead (errors.h).
#pragma once

#include <cstdio>
#include <cstdlib>

#define DODGE_CHECK(condition, message)                                                   \
  do {                                                                                    \
    if (!(condition)) [[unlikely]] {                                                      \
      std::fprintf(stderr, "%s:%d: internal check failed: %s (%s)\n", __FILE__, __LINE__, \
                   #condition, message);                                                  \
      std::abort();                                                                       \
    }                                                                                     \
  } while (false)
