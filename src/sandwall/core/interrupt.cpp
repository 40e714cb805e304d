#include "sandwall/core/interrupt.hpp"

#include <signal.h>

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

struct InterruptScope::Saved {
  struct sigaction interrupt, terminate;
};

InterruptScope::InterruptScope() : saved_(std::make_unique<Saved>()) {
  g_signal = 0;
  struct sigaction ours {};
  ours.sa_handler = on_signal;
  sigemptyset(&ours.sa_mask);
  sigaction(SIGINT, &ours, &saved_->interrupt);
  sigaction(SIGTERM, &ours, &saved_->terminate);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &saved_->interrupt, nullptr);
  sigaction(SIGTERM, &saved_->terminate, nullptr);
  g_signal = 0;
}

}  // namespace sandwall
