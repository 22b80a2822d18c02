// An HDF5 output file that appears only when complete: created as FINAL.part-TOKEN
// (atomic_file.hpp), closed (every write checked) and renamed by commit(). Messages name the
// final name. Writers keep it as their first member and their datasets after it, so that on an
// error path the datasets close before the file and the temporary file is then removed.
#pragma once

#include <string>

#include "peptkit/core/atomic_file.hpp"
#include "peptkit/core/hdf5/file.hpp"

namespace peptkit::core {

class Hdf5Output {
  public:
    // Throws OutputError if the file cannot be created.
    explicit Hdf5Output(const std::string& final_path);
    h5::File& file() { return file_; }
    // Closes the file (its datasets must be closed first) and moves it to its final name;
    // throws OutputError if the data did not reach the disk (nothing is then left).
    void commit();

  private:
    AtomicFile atomic_;
    h5::File file_;
};

}  // namespace peptkit::core
