#include "peptkit/core/same_file.hpp"

#include <sys/stat.h>

#include "peptkit/core/error.hpp"
#include "peptkit/core/output_plan.hpp"

namespace peptkit::core {

bool same_file(const std::string& a, const std::string& b) {
    struct stat sa {
    }, sb{};
    if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_outputs_over_inputs(const std::vector<std::string>& inputs,
                                const std::vector<std::string>& outputs) {
    OutputPlan plan;
    plan.inputs(inputs);
    plan.outputs(outputs);
    plan.check();
}

void refuse_repeated_inputs(const std::vector<std::string>& inputs) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (same_file(inputs[i], inputs[j])) {
                throw ParameterError(inputs[i] + " is given twice (it is the same file as " +
                                     inputs[j] + "): joined, its LORs would be counted twice");
            }
        }
    }
}

}  // namespace peptkit::core
