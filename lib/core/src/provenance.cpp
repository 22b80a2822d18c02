#include "peptkit/core/provenance.hpp"

#include <cstdio>
#include <filesystem>

#include "peptkit/core/version.hpp"

namespace peptkit::core {

std::string provenance_text(const std::string& program, const std::vector<std::string>& inputs,
                            const std::vector<std::pair<std::string, std::string>>& settings) {
    std::string s = "program: " + program + " (peptkit " + version_string + ")\n";
    for (const auto& in : inputs) s += "input: " + in + "\n";
    for (const auto& [name, value] : settings) s += name + ": " + value + "\n";
    return s;
}

std::string provenance_path_for(const std::string& output_path) {
    const std::filesystem::path p(output_path);
    return (p.parent_path() / (p.stem().string() + ".provenance.txt")).string();
}

ProvenanceFile::ProvenanceFile(const std::string& output_path, const std::string& provenance)
    : path_(provenance_path_for(output_path)) {
    if (provenance.empty()) return;
    out_.emplace(path_);
    out_->buffer() = provenance;
    if (provenance.back() != '\n') out_->buffer().push_back('\n');
}

void ProvenanceFile::commit() {
    if (!out_) return;
    out_->commit();
    committed_ = true;
}

void ProvenanceFile::withdraw() {
    if (committed_) std::remove(path_.c_str());
    committed_ = false;
}

}  // namespace peptkit::core
