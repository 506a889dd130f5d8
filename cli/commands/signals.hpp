#pragma once
// SIGINT and SIGTERM as a cancel request: `moshape run` and `moshape study` stop between
// generations, leave their checkpoints, and exit with status 130.

#include <moshape/runs/single_run.hpp>

namespace moshape::cli {

// The token SIGINT and SIGTERM set from now on (the handlers are installed on the first call;
// the token is reset on every call, so in-process callers start afresh).
const CancelToken& cancel_on_signals();

// The exit status of a command stopped by a cancel request (128 + SIGINT, as shells report it).
inline constexpr int cancelled_status = 130;

}  // namespace moshape::cli
