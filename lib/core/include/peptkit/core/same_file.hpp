// Whether two names are the same file: compared by device and inode, so another spelling of the
// path, a symbolic or a hard link are recognised too.
#pragma once

#include <string>
#include <vector>

namespace peptkit::core {

// True if both paths exist and are one file.
bool same_file(const std::string& a, const std::string& b);

// Throws ParameterError if an output would be written over an input: "OUT is the input IN:
// writing it would destroy the input"; the whole rule of output_plan.hpp (special files, outputs
// written twice) for these paths.
void refuse_outputs_over_inputs(const std::vector<std::string>& inputs,
                                const std::vector<std::string>& outputs);

// Throws ParameterError if a file is given twice among `inputs` (as the same file).
void refuse_repeated_inputs(const std::vector<std::string>& inputs);

}  // namespace peptkit::core
