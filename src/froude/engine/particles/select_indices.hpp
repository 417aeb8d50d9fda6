// The indices of the particles that pass a test, found by every thread on its own contiguous range and
// joined in index order: the same list, in the same order, whatever the thread count, so a serial pass
// over what the test picks (a coupling interface's few particles among a domain's many) gives the same
// result as the serial pass over every particle it replaces.
#pragma once
#include <omp.h>

#include <cstddef>
#include <vector>

namespace froude {

template <class Pred>
std::vector<std::size_t> select_indices(std::size_t n, Pred&& pred) {
  std::vector<std::size_t> out;
  if (n < 4096) {  // below this a team's start costs more than the pass
    for (std::size_t i = 0; i < n; ++i)
      if (pred(i)) out.push_back(i);
    return out;
  }
  std::vector<std::vector<std::size_t>> part(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel num_threads(static_cast<int>(part.size()))
  {
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    auto& mine = part[t];
    for (std::size_t i = n * t / nt, end = n * (t + 1) / nt; i < end; ++i)
      if (pred(i)) mine.push_back(i);
  }
  std::size_t total = 0;
  for (const auto& p : part) total += p.size();
  out.reserve(total);
  for (const auto& p : part) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace froude
