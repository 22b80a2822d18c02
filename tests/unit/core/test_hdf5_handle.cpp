// Owning HDF5 identifiers (hdf5/handle.hpp): a handle closes its identifier once, with its own
// closer, when it goes or is reset; a move hands the identifier over (the moved-from one closes
// nothing); close() says whether closing worked. After a failed HDF5 call, the innermost cause
// of HDF5's error stack is recovered (and the stack cleared).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <utility>

#include "peptkit/core/hdf5/handle.hpp"
#include "temp_dir.hpp"

using peptkit::core::h5::Handle;

namespace {

int closed = 0;
hid_t last_closed = H5I_INVALID_HID;
herr_t count_close(hid_t id) {
    ++closed;
    last_closed = id;
    return id == 13 ? -1 : 0;  // identifier 13 fails to close
}

}  // namespace

TEST(Hdf5Handle, AnIdentifierIsClosedOnceByWhoeverOwnsIt) {
    closed = 0;
    {
        Handle a(7, count_close);
        EXPECT_TRUE(a.valid());
        EXPECT_EQ(a.get(), 7);
        Handle b(std::move(a));
        EXPECT_FALSE(a.valid());  // NOLINT(bugprone-use-after-move): what a move leaves
        Handle c;
        c = std::move(b);
        EXPECT_EQ(closed, 0);
        EXPECT_EQ(static_cast<hid_t>(c), 7);
    }
    EXPECT_EQ(closed, 1);
    EXPECT_EQ(last_closed, 7);
    Handle d(8, count_close);
    d = Handle(9, count_close);  // the old one closed on assignment
    EXPECT_EQ(closed, 2);
    EXPECT_EQ(last_closed, 8);
    d.reset();
    d.reset();  // once only
    EXPECT_EQ(closed, 3);
    EXPECT_FALSE(d.valid());
}

TEST(Hdf5Handle, CloseReportsWhetherClosingWorked) {
    Handle ok(12, count_close), bad(13, count_close);
    EXPECT_TRUE(ok.close());
    EXPECT_FALSE(bad.close());
    EXPECT_FALSE(ok.valid());
    EXPECT_FALSE(bad.valid());
}

TEST(Hdf5Handle, TheCauseOfAFailedCallIsRecovered) {
    const peptkit::testing::TempDir dir;
    peptkit::core::h5::silence_errors();
    const std::string missing = dir.file("missing.h5");
    const hid_t f = H5Fopen(missing.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_LT(f, 0);
    const std::string cause = peptkit::core::h5::error_stack_message();
    EXPECT_NE(cause.find("No such file or directory"), std::string::npos) << cause;
    EXPECT_EQ(peptkit::core::h5::error_stack_message(), "");  // the stack was cleared
    EXPECT_EQ(peptkit::core::h5::error_cause(), "");
}
