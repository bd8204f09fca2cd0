// A refused value, as plain data: what the real-time core reports without
// strings or exceptions. Host code turns it into a message and an exception
// (validation_messages.hpp); microcontroller builds read the fields.
#pragma once

#include <cmath>
#include <cstddef>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

// The rules' common tests.
inline bool finite_positive(Real x) noexcept { return std::isfinite(x) && x > 0.0; }
inline bool finite_non_negative(Real x) noexcept { return std::isfinite(x) && x >= 0.0; }
inline bool positive_or_unbounded(Real x) noexcept { return x > 0.0 && !std::isnan(x); }
// An enum's value is one of its names (the array that follows the enum).
template <class Enum, std::size_t count>
constexpr bool named(Enum value, const char* const (&)[count]) noexcept {
  return static_cast<std::size_t>(value) < count;
}

struct Issue {
  const char* field = nullptr;  // as Python names it, e.g. "mode_bins"; nullptr: no issue
  const char* rule = nullptr;   // e.g. "must be in [1, 1024]"
  Real got = 0.0;

  explicit operator bool() const noexcept { return field != nullptr; }
};

// A config's rules checked in order; the first one broken is the Issue.
class Checker {
 public:
  // Records the first failed rule only. Out of line: a config's 70 rules
  // each cost a call, not a copy of this (-270 B of a microcontroller image).
  [[gnu::noinline]] void require(bool ok, const char* field, const char* rule, Real got) noexcept {
    if (!ok && !issue_) issue_ = Issue{field, rule, got};
  }
  void require_pair(bool ok0, bool ok1, const char* field, const char* rule, const Vec2& got) noexcept {
    require(ok0, field, rule, got(0));
    require(ok1, field, rule, got(1));
  }
  const Issue& issue() const noexcept { return issue_; }

 private:
  Issue issue_;
};

// Where a call's argument is refused: host builds (with exceptions) throw
// std::invalid_argument("field: rule (got value)"); builds without exceptions
// return true, and the caller keeps a safe state instead (documented where used).
bool refused(const Issue& issue);

ANMPC_NAMESPACE_END
