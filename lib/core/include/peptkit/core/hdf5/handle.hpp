// Owning HDF5 identifiers, and HDF5's own error messages.
//
// The typed API of peptkit_core (file.hpp, dataset.hpp, attribute.hpp) is built on the HDF5 C
// library: every identifier is owned by a Handle that closes it with the matching H5?close, in
// the reverse order of opening when handles are members of one object, so that an error path
// closes everything too. HDF5 prints its error stack to stderr by default; peptkit reports
// errors itself (with the file and the dataset), so printing is turned off per thread, and
// error_stack_message() recovers the innermost cause (e.g. "No space left on device").
#pragma once

#include <hdf5.h>

#include <string>

namespace peptkit::core::h5 {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    hid_t get() const { return id_; }
    operator hid_t() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // Closes now, ignoring failure (for error paths and destructors).
    void reset();
    // Closes now and reports whether closing succeeded (for files: whether the data reached
    // the disk).
    bool close();

  private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

// The variable-length UTF-8 string type (invalid if it cannot be made).
Handle utf8_string_type();

// Whether this HDF5 library may be called from several threads at once (Debian's is built so).
bool library_is_threadsafe();

// Turns off HDF5's own error printing for this thread's calls (we report errors ourselves).
void silence_errors();

// The innermost message of this thread's HDF5 error stack (the cause, such as a system call's
// "No space left on device"), or empty; clears the stack.
std::string error_stack_message();

// " (CAUSE)" when HDF5 knows the cause of the last failure, else empty: for the end of a message.
std::string error_cause();

}  // namespace peptkit::core::h5
