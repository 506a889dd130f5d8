#pragma once
/// \file
/// Per-thread caches. The hypervolume kernels (2-D, 3-D, 4-D sweeps and the WFG recursion),
/// knn_entropy's workspace and the rover episode buffers keep scratch memory per thread, grown to
/// the largest input the thread has seen, so repeated calls do not allocate. A long-lived process
/// (a study runner, a server) can give that memory back between runs.

namespace moshape {

/// Frees the calling thread's caches: every kind above, and those of any library that registered
/// a release function (the rover library does when it is loaded). Results of later calls are
/// unchanged; they only allocate again. Safe between runs and between any two calls on this
/// thread; other threads' caches are untouched (call it on each worker thread to trim them all).
void release_thread_caches();

/// Adds `release`, a function freeing the calling thread's caches of one library, to those
/// release_thread_caches() calls (once each, however often it is registered). Thread-safe. Only
/// for code that stays loaded: a plug-in that may be unloaded must not register.
void register_thread_cache_release(void (*release)());

}  // namespace moshape
