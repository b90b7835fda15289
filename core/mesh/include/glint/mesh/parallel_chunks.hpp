#pragma once
// Loops cut into chunks that whichever worker is free takes next: OpenMP's threads, or a thread
// and the one lent to it (ThreadLoan). Include only where OpenMP is enabled.

#include <cstddef>
#include <omp.h>

#include "glint/mesh/parallel.hpp"

namespace glint {

// Workers a for_each_chunk() of up to `threads` OpenMP threads may number its chunks' results by.
inline int chunk_workers(int threads) {
  return ThreadLoan::on_this_thread() && threads < 2 ? 2 : threads;  // this one and the lent one
}

// body(chunk, worker) for every chunk in [0, count), taken in turn by whichever worker is free:
// a thread and the one lent to it (ThreadLoan::Use), or else a team of `threads` OpenMP threads.
// `worker` is below chunk_workers(threads), for results kept per worker.
template <typename Body>
void for_each_chunk(std::size_t count, int threads, Body&& body) {
  if (ThreadLoan* loan = ThreadLoan::on_this_thread()) {
    loan->run(count, body);
    return;
  }
  const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t c = 0; c < n; ++c)
    body(std::size_t(c), omp_get_thread_num());
}

}  // namespace glint
