#include "anmpc/log_storage.hpp"

#include <mutex>

ANMPC_NAMESPACE_BEGIN

namespace log_storage {

namespace {

struct Block {
  void* memory;
  std::size_t bytes;
};

struct Kept {
  std::mutex lock;
  Block blocks[max_kept_blocks];
  int count = 0;
  std::size_t bytes = 0;
};

// Never destroyed: arrays that own log columns may be freed after static
// destructors have run (a Python interpreter's exit).
Kept& kept() {
  static Kept* const instance = new Kept;
  return *instance;
}

}  // namespace

void* take(std::size_t bytes) {
  Kept& k = kept();
  {
    const std::lock_guard<std::mutex> guard(k.lock);
    for (int i = k.count - 1; i >= 0; --i) {
      if (k.blocks[i].bytes != bytes) continue;
      void* memory = k.blocks[i].memory;
      k.blocks[i] = k.blocks[--k.count];
      k.bytes -= bytes;
      return memory;
    }
  }
  return ::operator new(bytes);
}

void give(void* block, std::size_t bytes) noexcept {
  if (!block) return;
  Kept& k = kept();
  {
    const std::lock_guard<std::mutex> guard(k.lock);
    if (k.count < max_kept_blocks && bytes <= max_kept_bytes - k.bytes) {
      k.blocks[k.count++] = {block, bytes};
      k.bytes += bytes;
      return;
    }
  }
  ::operator delete(block);
}

}  // namespace log_storage

ANMPC_NAMESPACE_END
