// Choosing the writer of a synthetic LOR file by its name; the in-memory writer.
#include "peptkit/forward/forward_writer.hpp"

#include <array>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/provenance.hpp"

namespace peptkit::forward {

std::string truth_path_for(const std::string& lor_path) {
    std::filesystem::path p(lor_path);
    return (p.parent_path() / (p.stem().string() + ".truth.csv")).string();
}

namespace {

// The formats of synthetic LOR files: those of written LOR files (lor_formats.hpp) that also
// hold the truth.
struct ForwardFormat {
    std::string_view name;
    std::string_view extensions;
    std::unique_ptr<ForwardWriter> (*open)(const std::string& lor_path,
                                           const std::string& provenance);
    bool truth_beside;  // the truth goes to a file of its own (truth_path_for)
};

constexpr std::array<ForwardFormat, 2> forward_format_table{{
    {"csv", ".csv .txt", open_csv_forward_writer, true},
    {"hdf5", ".h5 .hdf5", open_hdf5_forward_writer, false},
}};

const ForwardFormat& forward_format(const std::string& lor_path) {
    const auto table = std::span<const ForwardFormat>(forward_format_table);
    const ForwardFormat* f = core::format_by_path(table, lor_path);
    if (f == nullptr) {
        throw core::ParameterError(lor_path + ": the output name must end in " +
                                   core::format_extensions(table));
    }
    return *f;
}

}  // namespace

std::vector<std::string> forward_output_paths(const std::string& lor_path) {
    if (forward_format(lor_path).truth_beside) {
        return {lor_path, truth_path_for(lor_path), core::provenance_path_for(lor_path)};
    }
    return {lor_path};
}

std::unique_ptr<ForwardWriter> open_forward_writer(const std::string& lor_path,
                                                   const std::string& provenance) {
    return forward_format(lor_path).open(lor_path, provenance);
}

void MemoryForwardWriter::write(const core::LorView& l, const TruthBlock& t) {
    auto add = [&](std::vector<double>& dst, const double* src) {
        dst.insert(dst.end(), src, src + l.size);
    };
    add(lors.t, l.t);
    add(lors.x1, l.x1);
    add(lors.y1, l.y1);
    add(lors.z1, l.z1);
    add(lors.x2, l.x2);
    add(lors.y2, l.y2);
    add(lors.z2, l.z2);
    truth.append(t);
}

}  // namespace peptkit::forward
