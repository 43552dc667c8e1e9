#pragma once
// A minimal parallel loop on std::thread (core/ uses the standard library only): [0, n)
// is cut into contiguous chunks, one per thread, the first run by the calling thread, so
// `threads` is the number of threads working (threads - 1 are started). Results must be
// written by index, so the output does not depend on the thread count.
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace mlslice {

inline unsigned resolve_threads(unsigned threads) {
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

template <class Body>
void parallel_for(std::size_t n, unsigned threads, Body body) {
  threads = std::min<unsigned>(resolve_threads(threads), static_cast<unsigned>(std::max<std::size_t>(n, 1)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) {
    const std::size_t begin = n * t / threads, end = n * (t + 1) / threads;
    pool.emplace_back([begin, end, &body] {
      for (std::size_t i = begin; i < end; ++i) body(i);
    });
  }
  for (std::size_t i = 0, end = n / threads; i < end; ++i) body(i);
  for (auto& th : pool) th.join();
}

}  // namespace mlslice
