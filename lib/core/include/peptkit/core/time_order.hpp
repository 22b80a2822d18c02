// The check every reader makes as rows arrive: times are finite and never go backwards.
#pragma once

#include <cmath>
#include <string>

namespace peptkit::core {

class TimeOrder {
  public:
    // Empty if `t` may follow the times before it; otherwise what is wrong with it.
    std::string check(double t) {
        if (!std::isfinite(t)) return "time is not a finite number";
        if (any_ && t < last_) return describe_backwards(t);
        last_ = t;
        any_ = true;
        return {};
    }

  private:
    std::string describe_backwards(double t) const;
    double last_ = 0.0;
    bool any_ = false;
};

}  // namespace peptkit::core
