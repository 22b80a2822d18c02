// parse_rotation over items already split at the commas (as a command-line list gives them):
// the same matrix as the text form, bit for bit; closed-form rotations; errors name the item.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/placement.hpp"

namespace {

using peptkit::forward::parse_rotation;

Eigen::Matrix3d from_items(const std::vector<std::string>& items) {
    return parse_rotation(std::span<const std::string>(items));
}

TEST(RotationItems, SameMatrixAsTheText) {
    for (const char* text : {"x:90", "x:90,z:-30", "y:12.5, Z:-7,x:+3", "z:0"}) {
        std::vector<std::string> items;
        const std::string s = text;
        for (std::size_t start = 0;;) {
            const auto comma = s.find(',', start);
            items.push_back(s.substr(start, comma == std::string::npos ? s.npos : comma - start));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        const Eigen::Matrix3d a = parse_rotation(std::string_view(text));
        const Eigen::Matrix3d b = from_items(items);
        for (int i = 0; i < 9; ++i) EXPECT_EQ(a.data()[i], b.data()[i]) << text;
    }
}

TEST(RotationItems, ClosedForm) {
    EXPECT_EQ(from_items({}), Eigen::Matrix3d::Identity());
    // 90 degrees about y: (x, y, z) -> (z, y, -x).
    const Eigen::Vector3d p = from_items({"y:90"}) * Eigen::Vector3d(1.0, 2.0, 3.0);
    EXPECT_NEAR(p.x(), 3.0, 1e-12);
    EXPECT_NEAR(p.y(), 2.0, 1e-12);
    EXPECT_NEAR(p.z(), -1.0, 1e-12);
    // In order: first x:90 ((0,1,0) -> (0,0,1)), then z:90 leaves (0,0,1) where it is.
    const Eigen::Vector3d q = from_items({"x:90", "z:90"}) * Eigen::Vector3d::UnitY();
    EXPECT_NEAR((q - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    // The other order: z:90 ((0,1,0) -> (-1,0,0)), then x:90 leaves it.
    const Eigen::Vector3d r = from_items({"z:90", "x:90"}) * Eigen::Vector3d::UnitY();
    EXPECT_NEAR((r + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(RotationItems, ErrorsNameTheItem) {
    auto message = [](const std::vector<std::string>& items) {
        try {
            from_items(items);
        } catch (const peptkit::core::ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message({"y:90", "x90"}),
              "rotation 'x90': expected AXIS:DEGREES or axis=AXIS items with AXIS x, y or z, "
              "separated by commas (e.g. x:90,z:-30 or axis=y)");
    EXPECT_EQ(message({"q:90"}), "rotation 'q:90': unknown axis 'q' (x, y or z)");
    EXPECT_NE(message({"x:ten"}).find("rotation 'x:ten': expected AXIS:DEGREES"),
              std::string::npos);
    EXPECT_NE(message({""}).find("rotation '': expected"), std::string::npos);
    EXPECT_NE(message({"x:inf"}).find("expected"), std::string::npos);
}

}  // namespace
