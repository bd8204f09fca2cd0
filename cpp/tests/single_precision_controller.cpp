// The single-precision side of chain_controller.hpp: compiled with
// ANMPC_SINGLE_PRECISION, beside the single-precision core (CMakeLists.txt).
#include "chain_controller.hpp"

static_assert(sizeof(anmpc::Real) == sizeof(float), "build this file with ANMPC_SINGLE_PRECISION");

namespace anmpc_test {

std::unique_ptr<ChainController> make_single_precision_controller(Chain chain) {
  return std::make_unique<PrecisionController>(chain);
}

}  // namespace anmpc_test
