// LORs from HDF5: dataset /lors, (N, 7) numbers, columns t,x1,y1,z1,x2,y2,z2 (ms, mm).
//
// Rows are read in pieces of 8192 (458 KiB, which stay in the second-level cache) into a
// row-major buffer and spread straight into the caller's columns (read_into: the streaming
// driver's buffers), in blocks of 256 rows that stay in the first-level cache: no copy per LOR
// besides that one. The checks of LorStreamCheck run over the columns.
#include <algorithm>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/lor_reader.hpp"

namespace peptkit::core {

namespace {

class Hdf5LorReader final : public LorReader {
  public:
    Hdf5LorReader(const std::string& path, const LorReaderOptions& options)
        : path_(path), check_(path, options.max_coordinate) {
        file_ = h5::File::open(path);
        table_ = h5::Dataset::open(file_, "/lors");
        if (table_.rank() != 2 || table_.shape()[1] != 7) {
            throw InputError::in_file(path,
                                      "/lors must have shape (N, 7), found " + table_.shape_text());
        }
        const H5T_class_t c = table_.type_class();
        if (c != H5T_FLOAT && c != H5T_INTEGER) {
            throw InputError::in_file(path, "/lors must hold numbers");
        }
    }

    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        const std::size_t from = out.size();
        const auto n = static_cast<std::size_t>(std::min<hsize_t>(max_lors, table_.rows() - next_));
        out.resize(from + n);
        return read_into(out.span(from, n));
    }
    std::size_t read_into(const LorSpan& out) override {
        const hsize_t n = std::min<hsize_t>(out.size, table_.rows() - next_);
        if (n == 0) return 0;
        buffer_.resize(std::min(n, piece_) * 7);
        const auto columns = out.columns();
        for (hsize_t done = 0; done < n;) {
            const hsize_t m = std::min(piece_, n - done);
            table_.read_rows(next_ + done, m, buffer_.data());
            // Into the columns in blocks whose rows stay in the first-level cache.
            for (hsize_t b0 = 0; b0 < m; b0 += 256) {
                const hsize_t b1 = std::min<hsize_t>(b0 + 256, m);
                for (std::size_t k = 0; k < 7; ++k) {
                    double* c = columns[k] + done;
                    const double* b = buffer_.data() + k;
                    for (hsize_t i = b0; i < b1; ++i) c[i] = b[i * 7];
                }
            }
            done += m;
        }
        check_.check_columns(out.sub(0, n).view(), "/lors row", next_);
        next_ += n;
        return static_cast<std::size_t>(n);
    }
    std::uint64_t bytes_done() const override { return next_ * 56; }
    std::uint64_t bytes_total() const override { return table_.rows() * 56; }

  private:
    std::string path_;
    LorStreamCheck check_;
    h5::File file_;
    h5::Dataset table_;
    hsize_t next_ = 0;
    static constexpr hsize_t piece_ = 8192;
    std::vector<double> buffer_;
};

}  // namespace

std::unique_ptr<LorReader> make_hdf5_lor_reader(const std::string& path,
                                                const LorReaderOptions& options) {
    return std::make_unique<Hdf5LorReader>(path, options);
}

}  // namespace peptkit::core
