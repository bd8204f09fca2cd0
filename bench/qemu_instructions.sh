#!/usr/bin/env bash
# Guest instructions of the microcontroller images' 30 s paper run under QEMU,
# counted by bench/qemu_insn_plugin.c: the total, per period = total / 30000
# (controller and plant, SAFE_STOP periods after the flag included), and the
# distribution of the periods themselves (p50, p99, p99.9, max), measured
# between successive entries of Controller::step, whose address comes from the
# image's symbols. The Cortex-M7 images run on mps2-an500, the
# single-precision Cortex-M4F image on mps2-an386.
#   bench/qemu_instructions.sh     (after .ci/mcu, or cmake --preset cortex-m7 / cortex-m4f and their builds)
set -euo pipefail
cd "$(dirname "$0")/.."
plugin=build/qemu_insn_plugin.so
gcc -shared -fPIC -O2 -o "$plugin" bench/qemu_insn_plugin.c
count() {  # label machine cpu image
  local step output total
  # anmpc::<precision>::Controller::step(Real, ...), as GCC mangles it (possibly a clone).
  step=$(arm-none-eabi-nm "build/$4" | sed -n 's/^\([0-9a-f]*\) [tT] _ZN5anmpc[0-9a-z_]*10Controller4stepE[df].*/\1/p' | head -1)
  output=$(qemu-system-arm -M "$2" -cpu "$3" -nographic -monitor none -serial none \
             -chardev stdio,id=out -semihosting-config enable=on,target=native,chardev=out \
             -plugin "$PWD/$plugin${step:+,marker=0x$step}" -d plugin -kernel "build/$4" 2>&1)
  total=$(sed -n 's/^guest instructions: //p' <<<"$output")
  echo "$1: $total guest instructions, $((total / 30000)) per closed-loop period"
  sed -n 's/^periods: /  periods (between entries of Controller::step): /p' <<<"$output"
}
count "paper chain (Cortex-M7)" mps2-an500 cortex-m7 cortex-m7/paper_loop_paper
count "momentum chain (Cortex-M7)" mps2-an500 cortex-m7 cortex-m7/paper_loop_momentum
count "momentum chain, single precision (Cortex-M4F)" mps2-an386 cortex-m4 cortex-m4f/paper_loop_momentum
