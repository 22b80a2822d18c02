// The CSV table output: floating-point columns in their shortest round-trip form, integer
// columns as exact decimal integers (100000 stays 100000 where a double prints 1e+05), the
// provenance beside the table only when there is one.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "peptkit/core/csv_table_output.hpp"
#include "peptkit/core/provenance.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::core::CsvColumn;
using peptkit::core::CsvTableOutput;

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(CsvTableOutput, IntegerColumnsAreExactDecimals) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("t.csv");
    const std::int64_t big = std::numeric_limits<std::int64_t>::max();
    const std::int64_t small = std::numeric_limits<std::int64_t>::min();
    const std::vector<double> t{100000.0, 0.1, -2.5, 1e300};
    const std::vector<std::int64_t> i64{100000, -1, big, small};
    const std::vector<std::int32_t> i32{100000, -1, std::numeric_limits<std::int32_t>::max(), 0};
    const std::vector<std::int8_t> i8{0, 2, -1, 127};
    const std::vector<std::uint64_t> u64{0, 10, 12345678901234567890u,
                                         std::numeric_limits<std::uint64_t>::max()};
    {
        CsvTableOutput out(path, "t,a,b,c,d", "");
        const CsvColumn columns[5] = {t.data(), i64.data(), i32.data(), i8.data(), u64.data()};
        // In two calls: rows continue where the last call ended.
        out.write_rows(columns, 1);
        const CsvColumn rest[5] = {t.data() + 1, i64.data() + 1, i32.data() + 1, i8.data() + 1,
                                   u64.data() + 1};
        out.write_rows(rest, 3);
        out.commit();
    }
    EXPECT_EQ(contents(path),
              "t,a,b,c,d\n"
              "1e+05,100000,100000,0,0\n"
              "0.1,-1,-1,2,10\n"
              "-2.5,9223372036854775807,2147483647,-1,12345678901234567890\n"
              "1e+300,-9223372036854775808,0,127,18446744073709551615\n");
    // No provenance given: no file beside the table.
    EXPECT_FALSE(std::filesystem::exists(peptkit::core::provenance_path_for(path)));
}

TEST(CsvTableOutput, FloatingPointColumnsAsBeforeAndTheProvenanceBeside) {
    peptkit::testing::TempDir dir;
    const std::vector<double> x{1.0, 1.0 / 3.0, -0.0, 123456789.125};
    const std::vector<double> y{2.0, 1e-7, 5e-324, 100.0};
    for (int typed = 0; typed < 2; ++typed) {
        const std::string path = dir.file(typed == 1 ? "typed.csv" : "plain.csv");
        CsvTableOutput out(path, "x,y", "program: test");
        if (typed == 1) {
            const CsvColumn columns[2] = {x.data(), y.data()};
            out.write_rows(columns, x.size());
        } else {
            const double* columns[2] = {x.data(), y.data()};
            out.write_rows(columns, x.size());
        }
        out.commit();
        EXPECT_EQ(contents(path),
                  "x,y\n1,2\n0.3333333333333333,1e-07\n-0,5e-324\n123456789.125,100\n");
        EXPECT_EQ(contents(peptkit::core::provenance_path_for(path)), "program: test\n");
    }
}

}  // namespace
