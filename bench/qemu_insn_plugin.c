/* A QEMU TCG plugin that counts the guest instructions executed (each
 * translated block adds its instruction count every time it runs) and prints
 * the total at exit. Given marker=ADDRESS (hex, the entry of a function called
 * once a period), it also prints the distribution of the instructions
 * between successive entries: the cost of each period, its worst included.
 * Written against the plugin API of QEMU 7.2, version 1, whose few functions
 * it declares itself: Debian's qemu-system-arm supports plugins but ships
 * neither their header nor any plugin.
 *   gcc -shared -fPIC -O2 -o build/qemu_insn_plugin.so bench/qemu_insn_plugin.c
 *   qemu-system-arm ... -plugin build/qemu_insn_plugin.so,marker=0x3fc8 -d plugin */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_info_t;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op, void *ptr,
                                              uint64_t imm);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *tb, qemu_plugin_vcpu_udata_cb_t cb,
                                          enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
void qemu_plugin_outs(const char *string);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

enum { max_periods = 1 << 20 };

static uint64_t executed;
static uint64_t marker;  /* 0: no marker */
static uint64_t at_last_marker;
static long markers_seen;
static uint32_t periods[max_periods];
static long period_count;

/* Each entry of the marker closes the period since the previous one. Whether
 * the marker's own block is already counted when this runs or not, it is so
 * in every period alike. */
static void on_marker(unsigned int vcpu_index, void *userdata) {
  (void)vcpu_index;
  (void)userdata;
  if (markers_seen++ > 0 && period_count < max_periods) {
    periods[period_count++] = (uint32_t)(executed - at_last_marker);
  }
  at_last_marker = executed;
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed, qemu_plugin_tb_n_insns(tb));
  if (marker != 0 && qemu_plugin_tb_vaddr(tb) == marker) {
    qemu_plugin_register_vcpu_tb_exec_cb(tb, on_marker, QEMU_PLUGIN_CB_NO_REGS, NULL);
  }
}

static int ascending(const void *a, const void *b) {
  const uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
  return (x > y) - (x < y);
}

static uint32_t quantile(double q) { return periods[(long)(q * (double)(period_count - 1))]; }

static void report_at_exit(qemu_plugin_id_t id, void *userdata) {
  (void)id;
  (void)userdata;
  char line[256];
  snprintf(line, sizeof line, "guest instructions: %llu\n", (unsigned long long)executed);
  qemu_plugin_outs(line);
  if (period_count == 0) return;
  qsort(periods, (size_t)period_count, sizeof periods[0], ascending);
  snprintf(line, sizeof line, "periods: %ld, instructions per period p50 %u p99 %u p99.9 %u max %u\n", period_count,
           quantile(0.5), quantile(0.99), quantile(0.999), periods[period_count - 1]);
  qemu_plugin_outs(line);
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t *info,
                                                               int argc, char **argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "marker=", 7) == 0) marker = strtoull(argv[i] + 7, NULL, 16) & ~1ull;  /* Thumb bit off */
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, report_at_exit, NULL);
  return 0;
}
