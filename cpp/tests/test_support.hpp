// A minimal check macro for the C++ test executables: prints and counts failures.
#pragma once

#include <cstdio>

namespace anmpc_test {
inline int failures = 0;
}

#define CHECK(cond)                                                        \
  do {                                                                     \
    if (!(cond)) {                                                         \
      std::printf("%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++anmpc_test::failures;                                              \
    }                                                                      \
  } while (0)
