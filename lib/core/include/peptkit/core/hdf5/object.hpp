// An open HDF5 object (file, group or dataset) that knows where it is, for messages, and
// carries attributes.
//
// Attributes: strings are written as variable-length UTF-8 scalars (h5py reads them as str);
// numbers as 1-D arrays of a fixed little-endian type. Strings are read whether fixed or
// variable length. Every call is checked: a failure while writing throws OutputError, while
// reading InputError, each naming the file and the object ("run.h5: /lors: ...").
#pragma once

#include <span>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/handle.hpp"
#include "peptkit/core/hdf5/types.hpp"

namespace peptkit::core::h5 {

class Object {
  public:
    hid_t id() const { return handle_.get(); }
    operator hid_t() const { return handle_.get(); }
    bool valid() const { return handle_.valid(); }
    // Closes the object now, checked (a dataset's last writes reach the file's buffers).
    void close();
    // The file's name as the user knows it (the final name of an output being written).
    const std::string& file_name() const { return file_; }
    // The object's path in the file ("/" for the file itself).
    const std::string& path() const { return path_; }

    bool has_attribute(const std::string& name) const;
    void set_attribute(const std::string& name, const std::string& value);
    void set_attribute(const std::string& name, const char* value) {
        set_attribute(name, std::string(value));
    }
    // A 1-D array of variable-length UTF-8 strings.
    void set_attribute(const std::string& name, const std::vector<std::string>& values);
    template <Element T>
    void set_attribute(const std::string& name, std::span<const T> values) {
        write_numeric(name, values.data(), values.size(), TypeOf<T>::file(), TypeOf<T>::memory());
    }
    template <Element T>
    void set_attribute(const std::string& name, const std::vector<T>& values) {
        set_attribute(name, std::span<const T>(values));
    }
    // A string attribute (fixed or variable length); empty if absent or not a string.
    std::string string_attribute(const std::string& name) const;
    // A numeric attribute converted to T; empty if absent.
    template <Element T>
    std::vector<T> numeric_attribute(const std::string& name) const {
        std::vector<T> out(numeric_size(name));
        if (!out.empty()) read_numeric(name, out.data(), TypeOf<T>::memory());
        return out;
    }

  protected:
    Object() = default;
    Object(Handle h, std::string file, std::string path, bool writable)
        : handle_(std::move(h)),
          file_(std::move(file)),
          path_(std::move(path)),
          writable_(writable) {}
    // "FILE: PATH: WHAT (CAUSE)" as an OutputError when writing, else an InputError.
    [[noreturn]] void fail(const std::string& what) const;
    bool writable() const { return writable_; }

    Handle handle_;

  private:
    void write_numeric(const std::string& name, const void* data, std::size_t n, hid_t file_type,
                       hid_t mem_type);
    std::size_t numeric_size(const std::string& name) const;
    void read_numeric(const std::string& name, void* out, hid_t mem_type) const;

    std::string file_;
    std::string path_;
    bool writable_ = false;
};

// A group in a file.
class Group : public Object {
  public:
    Group() = default;

  private:
    friend class File;
    using Object::Object;
};

}  // namespace peptkit::core::h5
