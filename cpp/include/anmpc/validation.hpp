// A refused value, as plain data: what the real-time core reports without
// strings or exceptions. Host code turns it into a message and an exception
// (validation_messages.hpp); microcontroller builds read the fields.
#pragma once

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

struct Issue {
  const char* field = nullptr;  // as Python names it, e.g. "mode_bins"; nullptr: no issue
  const char* rule = nullptr;   // e.g. "must be in [1, 1024]"
  Real got = 0.0;

  explicit operator bool() const noexcept { return field != nullptr; }
};

// Where a call's argument is refused: host builds (with exceptions) throw
// std::invalid_argument("field: rule (got value)"); builds without exceptions
// return true, and the caller keeps a safe state instead (documented where used).
bool refused(const Issue& issue);

ANMPC_NAMESPACE_END
