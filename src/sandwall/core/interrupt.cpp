#include "sandwall/core/interrupt.hpp"

#include <csignal>

namespace sandwall {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) { g_signal = s; }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int interrupt_signal() { return static_cast<int>(g_signal); }

}  // namespace sandwall
