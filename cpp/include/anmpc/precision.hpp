// The core's scalar type, and the namespace that records it.
//
// Real is double, except in a single-precision build of the real-time core
// (ANMPC_SINGLE_PRECISION defined; for microcontrollers whose FPU has single
// precision only, see docs/design.md §10). Each precision's symbols live in
// their own inline namespace: a program can hold both (the single-precision
// check does), and code compiled for one precision cannot link to the other.
#pragma once

#if defined(ANMPC_SINGLE_PRECISION)
#define ANMPC_PRECISION single_precision
#else
#define ANMPC_PRECISION double_precision
#endif
#define ANMPC_NAMESPACE_BEGIN \
  namespace anmpc {           \
  inline namespace ANMPC_PRECISION {
#define ANMPC_NAMESPACE_END \
  }                         \
  }

ANMPC_NAMESPACE_BEGIN

#if defined(ANMPC_SINGLE_PRECISION)
using Real = float;
#else
using Real = double;
#endif

ANMPC_NAMESPACE_END
