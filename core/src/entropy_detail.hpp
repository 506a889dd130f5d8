#pragma once
// Private to moshape_core: the entropy unit's part of release_thread_caches().

namespace moshape::detail {

// Frees the calling thread's workspace of knn_entropy.
void release_entropy_workspace();

}  // namespace moshape::detail
