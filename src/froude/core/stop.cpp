#include "froude/core/stop.hpp"

#include <string>

namespace froude {

namespace {
std::atomic<const std::atomic<bool>*> g_flag{nullptr};
}

void set_stop_flag(const std::atomic<bool>* flag) { g_flag.store(flag); }

bool stop_requested() {
  const std::atomic<bool>* f = g_flag.load();
  return f != nullptr && f->load();
}

void poll_stop(const char* during) {
  if (stop_requested()) throw Interrupted(std::string("interrupted during ") + during);
}

}  // namespace froude
