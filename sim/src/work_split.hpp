// Contiguous ranges of particles of about equal work, one per thread, for the engine's loops
// (force_loop.hpp, dem_impl.hpp). Private to peptkit_sim.
//
// With cost(i) >= 0 the work of particle i and W the total, thread t of T gets the particles
// [b_t, b_(t+1)) with b_t the first index whose prefix sum of costs reaches t W / T (b_0 = 0,
// b_T = n). An equal count of particles per thread (a static schedule) is not equal work: the
// rows of the neighbour list are longer where the bed is dense and shorter at its free surface,
// and only particles near a wall query it, so the thread holding the bottom of a settled bed
// waited for the other in the pair pass. Which thread computes a particle changes nothing in
// its result (every sum is taken in an order fixed by the list), so any split gives the same
// forces bit for bit.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace peptkit::sim {

class WorkSplit {
  public:
    // Splits n particles among `threads` by cost(i).
    template <class Cost>
    void plan(std::ptrdiff_t n, int threads, Cost cost) {
        bound_.assign(static_cast<std::size_t>(threads) + 1, n);
        bound_[0] = 0;
        double total = 0.0;
        for (std::ptrdiff_t i = 0; i < n; ++i) total += cost(i);
        double sum = 0.0;
        int t = 1;
        for (std::ptrdiff_t i = 0; i < n && t < threads; ++i) {
            while (t < threads && sum >= total * t / threads)
                bound_[static_cast<std::size_t>(t++)] = i;
            sum += cost(i);
        }
    }

    int threads() const { return static_cast<int>(bound_.size()) - 1; }
    // The particles of thread t, [first, second).
    std::pair<std::ptrdiff_t, std::ptrdiff_t> range(int t) const {
        return {bound_[static_cast<std::size_t>(t)], bound_[static_cast<std::size_t>(t) + 1]};
    }

  private:
    std::vector<std::ptrdiff_t> bound_;
};

}  // namespace peptkit::sim
