#include "peptkit/core/hdf5/handle.hpp"

namespace peptkit::core::h5 {

namespace {

// HDF5 closes the files still open at exit from a handler of its own. A file whose close failed
// (a full disk) stays open, and that handler then crashes inside HDF5 (H5F__close_cb) after our
// error message. Every file is closed by its owner here, and an output whose close failed is
// removed anyway, so the handler is not installed: this must come before any other HDF5 call,
// hence a static initialiser.
const bool no_exit_handler = [] {
    H5dont_atexit();
    return true;
}();

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        reset();
        id_ = o.id_;
        closer_ = o.closer_;
        o.id_ = H5I_INVALID_HID;
    }
    return *this;
}

void Handle::reset() {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = H5I_INVALID_HID;
}

bool Handle::close() {
    bool ok = true;
    if (id_ >= 0 && closer_ != nullptr) ok = closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
}

Handle utf8_string_type() {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    if (type.valid() &&
        (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0)) {
        type.reset();
    }
    return type;
}

bool library_is_threadsafe() {
    hbool_t safe = 0;
    return H5is_library_threadsafe(&safe) >= 0 && safe > 0;
}

void silence_errors() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

namespace {

// Keeps the description of the innermost entry that has one (the walk goes from the
// innermost outwards: the first non-empty one is the cause).
herr_t keep_innermost(unsigned, const H5E_error2_t* e, void* data) {
    auto* out = static_cast<std::string*>(data);
    if (out->empty() && e->desc != nullptr && e->desc[0] != '\0') *out = e->desc;
    return 0;
}

}  // namespace

std::string error_stack_message() {
    std::string message;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &message);
    H5Eclear2(H5E_DEFAULT);
    // System errors read "..., errno = 28, error message = 'No space left on device', ...":
    // the quoted part is the cause a user understands.
    const std::string key = "error message = '";
    if (auto at = message.find(key); at != std::string::npos) {
        const auto from = at + key.size();
        const auto to = message.find('\'', from);
        if (to != std::string::npos) return message.substr(from, to - from);
    }
    return message;
}

std::string error_cause() {
    const std::string m = error_stack_message();
    return m.empty() ? std::string() : " (" + m + ")";
}

}  // namespace peptkit::core::h5
