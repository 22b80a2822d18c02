#include "peptkit/core/hdf5_output.hpp"

namespace peptkit::core {

Hdf5Output::Hdf5Output(const std::string& final_path)
    : atomic_(final_path), file_(h5::File::create(atomic_.temp_path(), final_path)) {}

void Hdf5Output::commit() {
    file_.close();
    atomic_.commit();
}

}  // namespace peptkit::core
