#include "peptkit/core/location_block.hpp"

namespace peptkit::core {

void LocationBlock::clear() {
    for (auto* c : columns()) c->clear();
    label.clear();
    cluster_size.clear();
}

void LocationBlock::reserve(std::size_t n) {
    for (auto* c : columns()) c->reserve(n);
    label.reserve(n);
    cluster_size.reserve(n);
}

void LocationBlock::resize(std::size_t n) {
    for (auto* c : columns()) c->resize(n);
    label.resize(n, 0);
    cluster_size.resize(n, 0);
}

void LocationBlock::push_back(double t_, double x_, double y_, double z_, double error_,
                              std::int32_t label_, std::int32_t cluster_size_) {
    t.push_back(t_);
    x.push_back(x_);
    y.push_back(y_);
    z.push_back(z_);
    error.push_back(error_);
    label.push_back(label_);
    cluster_size.push_back(cluster_size_);
}

void LocationBlock::append(const LocationBlock& other) {
    auto dst = columns();
    auto src = other.columns();
    for (std::size_t k = 0; k < columns_count; ++k) {
        dst[k]->insert(dst[k]->end(), src[k]->begin(), src[k]->end());
    }
    label.insert(label.end(), other.label.begin(), other.label.end());
    cluster_size.insert(cluster_size.end(), other.cluster_size.begin(), other.cluster_size.end());
}

std::array<std::vector<double>*, LocationBlock::columns_count> LocationBlock::columns() {
    return {&t, &x, &y, &z, &error};
}

std::array<const std::vector<double>*, LocationBlock::columns_count> LocationBlock::columns()
    const {
    return {&t, &x, &y, &z, &error};
}

}  // namespace peptkit::core
