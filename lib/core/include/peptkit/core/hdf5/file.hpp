// An HDF5 file opened for reading or created for writing.
//
//   auto f = h5::File::create(atomic.temp_path(), "out.h5");   // messages name "out.h5"
//   auto lors = h5::Dataset::create_rows<double>(f, "/lors", {7}, 8192);
//   lors.append(rows);   ...   f.close();                      // every step checked
//
// Paths are absolute in the file ("/truth/kind"); groups on the way are created as needed.
#pragma once

#include <string>

#include "peptkit/core/hdf5/object.hpp"

namespace peptkit::core::h5 {

class File : public Object {
  public:
    File() = default;
    // Creates (or truncates) `path` for writing; messages name `display_name` (default: path).
    // Throws OutputError.
    static File create(const std::string& path, const std::string& display_name = {});
    // Opens `path` read-only. Throws InputError if it is not a readable HDF5 file.
    static File open(const std::string& path);

    // Whether an object exists at `path` (every level of it).
    bool has(const std::string& path) const;
    Group create_group(const std::string& path);
    // Throws InputError naming the file if there is no such group.
    Group open_group(const std::string& path) const;
    // Flushes and closes the file: throws OutputError if the data did not reach the disk. Every
    // object opened from it must be closed (destroyed) first.
    void close();
    // Closes without checking (error paths).
    void abandon() { handle_.reset(); }

  private:
    using Object::Object;
};

}  // namespace peptkit::core::h5
