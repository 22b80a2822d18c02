// What made an output, recorded with it: the program and its version, the inputs, and every
// setting that decides the result (never the thread count, nor anything else that cannot change
// a number, so that outputs stay the same bit for bit whatever they are).
//
// Where it goes: an HDF5 output carries it as the string attribute `provenance` of its main
// dataset; a CSV output, whose first line must stay its header (docs/formats.md), gets a text
// file beside it, OUT.provenance.txt for OUT.csv, written and renamed with it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "peptkit/core/text_output.hpp"

namespace peptkit::core {

// "program: pept-locate (peptkit 0.1.0)\ninput: a.csv\nsample size: 250\n...", one line each.
std::string provenance_text(const std::string& program, const std::vector<std::string>& inputs,
                            const std::vector<std::pair<std::string, std::string>>& settings);

// OUT.csv -> OUT.provenance.txt (in the same folder).
std::string provenance_path_for(const std::string& output_path);

// The text file beside a CSV output (nothing when the provenance is empty). Commit it before the
// output; if the output then fails to commit, withdraw() removes it again.
class ProvenanceFile {
  public:
    ProvenanceFile(const std::string& output_path, const std::string& provenance);
    void commit();
    void withdraw();

  private:
    std::optional<TextOutput> out_;
    std::string path_;
    bool committed_ = false;
};

}  // namespace peptkit::core
