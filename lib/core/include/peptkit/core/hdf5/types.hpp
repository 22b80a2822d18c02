// The HDF5 types of the C++ element types peptkit stores: the file type (little-endian, fixed
// size, so files are the same on every machine) and the memory type (native).
#pragma once

#include <hdf5.h>

#include <concepts>
#include <cstdint>

namespace peptkit::core::h5 {

template <class T>
struct TypeOf;

template <>
struct TypeOf<double> {
    static hid_t file() { return H5T_IEEE_F64LE; }
    static hid_t memory() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct TypeOf<float> {
    static hid_t file() { return H5T_IEEE_F32LE; }
    static hid_t memory() { return H5T_NATIVE_FLOAT; }
};
template <>
struct TypeOf<std::int8_t> {
    static hid_t file() { return H5T_STD_I8LE; }
    static hid_t memory() { return H5T_NATIVE_INT8; }
};
template <>
struct TypeOf<std::int32_t> {
    static hid_t file() { return H5T_STD_I32LE; }
    static hid_t memory() { return H5T_NATIVE_INT32; }
};
template <>
struct TypeOf<std::int64_t> {
    static hid_t file() { return H5T_STD_I64LE; }
    static hid_t memory() { return H5T_NATIVE_INT64; }
};
template <>
struct TypeOf<std::uint64_t> {
    static hid_t file() { return H5T_STD_U64LE; }
    static hid_t memory() { return H5T_NATIVE_UINT64; }
};

// The element types a dataset or attribute may hold.
template <class T>
concept Element = requires {
    { TypeOf<T>::file() } -> std::same_as<hid_t>;
    { TypeOf<T>::memory() } -> std::same_as<hid_t>;
};

}  // namespace peptkit::core::h5
