// Lines of response (LORs) in structure-of-arrays form.
//
// One LOR is the line joining the two points where the photons of one annihilation were
// detected: time t (ms) and the endpoints (x1, y1, z1), (x2, y2, z2) in mm, the column order of
// the `pept` library's LineData. Each column is contiguous, so loops over many LORs vectorise and
// a sample of LORs is a window into the columns.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace peptkit::core {

// One LOR as a row: t, x1, y1, z1, x2, y2, z2.
using LorRow = std::array<double, 7>;

// A read-only window of consecutive LORs, pointing into columns owned elsewhere.
struct LorView {
    const double* t = nullptr;
    const double* x1 = nullptr;
    const double* y1 = nullptr;
    const double* z1 = nullptr;
    const double* x2 = nullptr;
    const double* y2 = nullptr;
    const double* z2 = nullptr;
    std::size_t size = 0;

    LorRow row(std::size_t i) const { return {t[i], x1[i], y1[i], z1[i], x2[i], y2[i], z2[i]}; }
    // The LORs [begin, begin + count).
    LorView sub(std::size_t begin, std::size_t count) const;
};

// A writable window of consecutive LORs in columns owned elsewhere (readers fill it in place).
struct LorSpan {
    double* t = nullptr;
    double* x1 = nullptr;
    double* y1 = nullptr;
    double* z1 = nullptr;
    double* x2 = nullptr;
    double* y2 = nullptr;
    double* z2 = nullptr;
    std::size_t size = 0;

    std::array<double*, 7> columns() const { return {t, x1, y1, z1, x2, y2, z2}; }
    LorView view() const { return {t, x1, y1, z1, x2, y2, z2, size}; }
    // The LORs [begin, begin + count).
    LorSpan sub(std::size_t begin, std::size_t count) const;
};

class LorBlock {
  public:
    std::vector<double> t, x1, y1, z1, x2, y2, z2;

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    void clear();
    void reserve(std::size_t n);
    void resize(std::size_t n);
    void push_back(const LorRow& r);
    void push_back(double t_, double x1_, double y1_, double z1_, double x2_, double y2_,
                   double z2_);
    LorRow row(std::size_t i) const { return view().row(i); }
    // Appends the LORs [begin, begin + count) of `other`.
    void append(const LorBlock& other, std::size_t begin, std::size_t count);
    void append(const LorBlock& other) { append(other, 0, other.size()); }
    // Removes the first n LORs.
    void erase_front(std::size_t n);

    LorView view() const;
    // The LORs [begin, begin + count) (within size()), to be written in place.
    LorSpan span(std::size_t begin, std::size_t count);
    // The 7 columns in file order, for generic loops.
    std::array<std::vector<double>*, 7> columns();
    std::array<const std::vector<double>*, 7> columns() const;
};

// Room for a fixed number of LORs in columns, left uninitialised until written (the streaming
// driver's buffers, filled in place by readers: no time spent zeroing memory that is about to
// be overwritten). One allocation; the columns follow one another.
class LorBuffer {
  public:
    explicit LorBuffer(std::size_t capacity)
        : capacity_(capacity), data_(std::make_unique_for_overwrite<double[]>(7 * capacity)) {}
    std::size_t capacity() const { return capacity_; }
    // The LORs [begin, begin + count) (within the capacity).
    LorSpan span(std::size_t begin, std::size_t count) const {
        double* d = data_.get() + begin;
        const std::size_t c = capacity_;
        return {d, d + c, d + 2 * c, d + 3 * c, d + 4 * c, d + 5 * c, d + 6 * c, count};
    }

  private:
    std::size_t capacity_;
    std::unique_ptr<double[]> data_;
};

}  // namespace peptkit::core
