// Rows of a CSV table from its columns (csv_table_output.hpp).
#include "peptkit/core/csv_table_output.hpp"

#include <vector>

namespace peptkit::core {

CsvTableOutput::CsvTableOutput(const std::string& path, const std::string& header,
                               const std::string& provenance)
    : out_(path), provenance_(path, provenance) {
    out_.buffer() = header + "\n";
}

void CsvTableOutput::write_rows(std::span<const CsvColumn> columns, std::size_t rows) {
    std::string& buf = out_.buffer();
    const std::size_t last = columns.size() - 1;
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t k = 0; k < columns.size(); ++k) {
            columns[k].append(buf, i);
            buf.push_back(k == last ? '\n' : ',');
        }
        out_.maybe_flush();
    }
}

void CsvTableOutput::write_rows(std::span<const double* const> columns, std::size_t rows) {
    const std::vector<CsvColumn> all(columns.begin(), columns.end());
    write_rows(std::span<const CsvColumn>(all), rows);
}

void CsvTableOutput::commit() {
    provenance_.commit();
    try {
        out_.commit();
    } catch (...) {
        provenance_.withdraw();
        throw;
    }
}

}  // namespace peptkit::core
