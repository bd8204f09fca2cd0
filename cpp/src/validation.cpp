#include "anmpc/validation.hpp"

#if defined(__cpp_exceptions)
#include <stdexcept>

#include "anmpc/validation_messages.hpp"
#endif

ANMPC_NAMESPACE_BEGIN

bool refused(const Issue& issue) {
  if (!issue) return false;
#if defined(__cpp_exceptions)
  throw std::invalid_argument(message(issue));
#else
  return true;
#endif
}

ANMPC_NAMESPACE_END
