#include "signals.hpp"

#include <signal.h>

namespace moshape::cli {
namespace {

// A signal handler can reach only what is global; the token's atomic flag is lock-free.
CancelToken token;

extern "C" void request_cancel(int) {
  token.request();
}

}  // namespace

const CancelToken& cancel_on_signals() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = request_cancel;
    sigemptyset(&action.sa_mask);
    // Interrupted system calls restart: the runs look at the token between generations.
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  token.reset();
  return token;
}

}  // namespace moshape::cli
