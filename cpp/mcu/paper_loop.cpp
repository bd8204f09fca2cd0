// The paper scenario of section IV on a bare Cortex-M7: the nominal arm, the
// 1 kg payload over 10-20 s, joint 2's actuator failing at 25 s, 30 s at 1 ms;
// the simulated plant and the controller both on the target, in the loop the
// C++ tests run (anmpc/paper_loop.hpp). Prints the calls per mode and the flag times, which
// .ci/mcu compares with the host's. Built once per chain (cmake/mcu.cmake).
#include "anmpc/paper_loop.hpp"
#include "semihosting.hpp"

namespace {

using namespace anmpc;

constexpr long steps = 30000, fault_at = 25000;

ControllerConfig chain_config() {
#if defined(ANMPC_MCU_CHAIN_PAPER)
  ControllerConfig config;
  config.paper.mode_filter.method = ModeMethod::grid;  // the storage this build keeps
  return config;
#else
  return momentum_chain_config();
#endif
}

// In .bss, not on the stack: the controller holds its windows.
anmpc::PaperLoop loop(chain_config(), fault_at);

void report(const char* label, long value) {
  mcu::write(label);
  mcu::write_int(value);
}

}  // namespace

extern "C" int application() {
  const Controller& controller = loop.controller;
  if (controller.mode() == Mode::safe_stop) {
    mcu::write("invalid config for this build\n");
    return 1;
  }
  long calls[3] = {0, 0, 0};
  long flagged[2] = {-1, -1};
  for (long k = 0; k < steps; ++k) {
    loop.step();
    const StepInfo& info = controller.info();
    ++calls[static_cast<int>(info.mode)];
    for (int j = 0; j < 2; ++j) {
      if (info.fault[static_cast<unsigned>(j)] && flagged[j] < 0) flagged[j] = k;
    }
  }
#if defined(ANMPC_MCU_CHAIN_PAPER)
  mcu::write("chain paper");
#else
  mcu::write("chain momentum");
#endif
#if defined(ANMPC_SINGLE_PRECISION)
  mcu::write(" (single precision)");
#endif
  report(": steps ", steps);
  report(", ANMPC ", calls[0]);
  report(", EXCITATION ", calls[1]);
  report(", SAFE_STOP ", calls[2]);
  report(", joint 1 flagged at step ", flagged[0]);
  report(", joint 2 flagged at step ", flagged[1]);
  mcu::write(", final mode ");
  mcu::write(mode_names[static_cast<int>(controller.mode())]);
  mcu::write(", reason ");
  mcu::write(stop_reason_names[static_cast<int>(controller.reason())]);
  mcu::write("\n");
  return 0;
}
