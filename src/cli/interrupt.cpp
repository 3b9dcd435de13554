#include "cli/interrupt.h"

#include <signal.h>

namespace tetmesh::cli {
namespace {

volatile sig_atomic_t g_interrupted = 0;  // the one thing a signal handler may set

extern "C" void on_interrupt(int) {
  g_interrupted = 1;
  signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process
}

}  // namespace

void catch_interrupts() {
  // A process started with SIGINT ignored (nohup, a background job of a script) keeps it so.
  struct sigaction previous {};
  if (sigaction(SIGINT, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

bool interrupted() { return g_interrupted != 0; }

}  // namespace tetmesh::cli
