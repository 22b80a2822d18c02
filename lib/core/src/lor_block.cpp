#include "peptkit/core/lor_block.hpp"

#include <algorithm>

namespace peptkit::core {

LorView LorView::sub(std::size_t begin, std::size_t count) const {
    return {t + begin,  x1 + begin, y1 + begin, z1 + begin,
            x2 + begin, y2 + begin, z2 + begin, count};
}

LorSpan LorSpan::sub(std::size_t begin, std::size_t count) const {
    return {t + begin,  x1 + begin, y1 + begin, z1 + begin,
            x2 + begin, y2 + begin, z2 + begin, count};
}

LorSpan LorBlock::span(std::size_t begin, std::size_t count) {
    return {t.data() + begin,  x1.data() + begin, y1.data() + begin, z1.data() + begin,
            x2.data() + begin, y2.data() + begin, z2.data() + begin, count};
}

void LorBlock::clear() {
    for (auto* c : columns()) c->clear();
}

void LorBlock::reserve(std::size_t n) {
    for (auto* c : columns()) c->reserve(n);
}

void LorBlock::resize(std::size_t n) {
    for (auto* c : columns()) c->resize(n);
}

void LorBlock::push_back(const LorRow& r) {
    auto cols = columns();
    for (std::size_t k = 0; k < 7; ++k) cols[k]->push_back(r[k]);
}

void LorBlock::push_back(double t_, double x1_, double y1_, double z1_, double x2_, double y2_,
                         double z2_) {
    push_back(LorRow{t_, x1_, y1_, z1_, x2_, y2_, z2_});
}

void LorBlock::append(const LorBlock& other, std::size_t begin, std::size_t count) {
    auto dst = columns();
    auto src = other.columns();
    for (std::size_t k = 0; k < 7; ++k) {
        auto first = src[k]->begin() + static_cast<std::ptrdiff_t>(begin);
        dst[k]->insert(dst[k]->end(), first, first + static_cast<std::ptrdiff_t>(count));
    }
}

void LorBlock::erase_front(std::size_t n) {
    n = std::min(n, size());
    for (auto* c : columns()) c->erase(c->begin(), c->begin() + static_cast<std::ptrdiff_t>(n));
}

LorView LorBlock::view() const {
    return {t.data(), x1.data(), y1.data(), z1.data(), x2.data(), y2.data(), z2.data(), size()};
}

std::array<std::vector<double>*, 7> LorBlock::columns() {
    return {&t, &x1, &y1, &z1, &x2, &y2, &z2};
}

std::array<const std::vector<double>*, 7> LorBlock::columns() const {
    return {&t, &x1, &y1, &z1, &x2, &y2, &z2};
}

}  // namespace peptkit::core
