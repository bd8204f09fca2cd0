#!/usr/bin/env bash
# Guest instructions of the microcontroller images' 30 s paper run under QEMU
# (mps2-an500, Cortex-M7), counted by bench/qemu_insn_plugin.c; per period =
# total / 30000 (controller and plant, SAFE_STOP periods after the flag included).
#   bench/qemu_instructions.sh     (after cmake --preset cortex-m7 && cmake --build build/cortex-m7)
set -euo pipefail
cd "$(dirname "$0")/.."
plugin=build/qemu_insn_plugin.so
gcc -shared -fPIC -O2 -o "$plugin" bench/qemu_insn_plugin.c
for chain in paper momentum; do
  total=$(qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
            -chardev stdio,id=out -semihosting-config enable=on,target=native,chardev=out \
            -plugin "$PWD/$plugin" -d plugin -kernel "build/cortex-m7/paper_loop_$chain" 2>&1 |
          sed -n 's/^guest instructions: //p')
  echo "$chain chain: $total guest instructions, $((total / 30000)) per closed-loop period"
done
