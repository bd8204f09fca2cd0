#include "anmpc/validation.hpp"

#if defined(__cpp_exceptions)
#include <stdexcept>

#include "anmpc/validation_messages.hpp"
#endif

namespace anmpc {

bool refused(const Issue& issue) {
  if (!issue) return false;
#if defined(__cpp_exceptions)
  throw std::invalid_argument(message(issue));
#else
  return true;
#endif
}

}  // namespace anmpc
