// A CSV table written atomically: a header line, then rows from columns, floating-point columns
// in their shortest round-trip form (number_format.hpp) and integer columns as exact decimal
// integers (100000, -1, 9223372036854775807; never 1e+05); its provenance beside it
// (provenance.hpp). The CSV LOR, location and synthetic-truth writers are this with their own
// header and columns.
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>

#include "peptkit/core/number_format.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/text_output.hpp"

namespace peptkit::core {

// One column of a table: a pointer to its values (doubles or any integer type), which must
// outlive the write_rows call it is given to.
class CsvColumn {
  public:
    CsvColumn(const double* values) : values_(values), append_(&append_real) {}
    template <std::integral T>
    requires(!std::same_as<T, bool>) CsvColumn(const T* values)
        : values_(values), append_(&append_integer<T>) {}

    // Appends the value of row i to `out`.
    void append(std::string& out, std::size_t i) const { append_(out, values_, i); }

  private:
    static void append_real(std::string& out, const void* values, std::size_t i) {
        append_number(out, static_cast<const double*>(values)[i]);
    }
    template <class T>
    static void append_integer(std::string& out, const void* values, std::size_t i) {
        char buf[24];  // 20 digits and a sign hold any 64-bit integer
        const auto [ptr, ec] =
            std::to_chars(buf, buf + sizeof buf, static_cast<const T*>(values)[i]);
        out.append(buf, ec == std::errc() ? ptr : buf);
    }

    const void* values_;
    void (*append_)(std::string& out, const void* values, std::size_t i);
};

class CsvTableOutput {
  public:
    // `header` without its line end ("t,x,y,z,error"); `provenance` may be empty (no file beside
    // the table).
    CsvTableOutput(const std::string& path, const std::string& header,
                   const std::string& provenance);
    // Row i holds columns[0][i], columns[1][i], ... for i < rows.
    void write_rows(std::span<const CsvColumn> columns, std::size_t rows);
    // The same, every column floating-point.
    void write_rows(std::span<const double* const> columns, std::size_t rows);
    // The provenance, then the table; if the table fails, the provenance is withdrawn.
    void commit();

  private:
    TextOutput out_;
    ProvenanceFile provenance_;
};

}  // namespace peptkit::core
