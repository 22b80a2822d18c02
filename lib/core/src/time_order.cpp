#include "peptkit/core/time_order.hpp"

#include "peptkit/core/number_format.hpp"

namespace peptkit::core {

std::string TimeOrder::describe_backwards(double t) const {
    std::string s = "time goes backwards: t = ";
    append_number(s, t);
    s += " ms after t = ";
    append_number(s, last_);
    return s + " ms";
}

}  // namespace peptkit::core
