// ADAC Forte list-mode decoder, with the semantics of the `pept` library's reader.
//
// Source of the format: the `pept` library (uob-positron-imaging-centre/pept),
// pept/scanners/parallel_screens/extensions/binary_converter_ext.c (read_adac_binary,
// calculate_time_cache, update_event_cache; bit layout from Dr. T. Leadbeater's decoder, clock
// calibration by D. M. Hampel) and pept/scanners/parallel_screens/adac_forte.py (the y flip and
// the joining of files). docs/formats.md describes the layout byte by byte; in short:
//
// - Header (1008 bytes, little-endian): int32 head separation (mm), int32 gantry angle, 1000
//   bytes of text. Then uint32 words, little-endian.
// - 0xFACEFACE opens a buffer; the word after it is the computer clock (ms). Every other word
//   (all words but these two kinds) is an event word, and its top byte is a tag of the
//   acquisition clock: ticks grow by (tag - previous event word's tag) mod 256, unless that step
//   is 130 or more. Marker and clock words carry no tag and leave the previous tag in place.
// - Calibration (first pass): the first word after the header must be a marker; its clock time
//   is the origin. The first event word after it only sets the previous tag (pept reads it
//   apart). At every later marker the point (clock - origin as int32, ticks so far) is added to
//   a least-squares fit; the slope is the rate in ticks per ms. The first buffer's own point is
//   not in the fit (as in pept).
// - Decoding (second pass): the previous tag starts at 0, ticks at 0 (pept resets them so; the
//   first event word's tag therefore counts as a step if it is below 130, which shifts all times
//   by the same amount); an LOR's time is the ticks at its last word divided by the rate.
//   Ticks never decrease and the rate is checked to be positive, so times never go backwards.
// - Event words, masked with 0xFFFFFFA0: bit 7 clear = X word, bit 9 clear = Y word (both may be
//   clear), bit 23 set = head A, clear = head B, bit 22 set on an X word = second half of a pair;
//   an X word without it starts a new event and forgets the coordinates seen so far. The
//   coordinate channel is (16383 - S) >> 4 with S the 14-bit permutation of bytes 1 and 2 below.
//   Head A: x1 = 0.59 c, y1 = 0.59 c; head B: x2 = 0.59 c, y2 = 0.59 (1024 - c). An LOR is
//   complete once x and y of both heads and both pair halves are seen: z1 = -10,
//   z2 = separation + 10, y1 = 600 - y1, y2 = 600 - y2.
//
// Differences from pept, on malformed input only: pept silently ignores a cut-off last word and
// returns nothing for a file it cannot calibrate; this reader reports both (InputError naming
// the byte offset), and also rejects a head separation that is not positive. pept accumulates
// the time as a running sum of step / rate per word; this reader divides the integer tick count
// by the rate, which is the same number up to rounding (relative 1e-12 or better).
#include "peptkit/core/adac_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/input_head.hpp"

namespace peptkit::core {

namespace {

constexpr std::uint64_t header_bytes = 1008;  // int32 + int32 + 1000 bytes of text
constexpr std::uint32_t buffer_marker = 0xFACEFACEu;
constexpr std::uint32_t event_mask = 0xFFFFFFA0u;
constexpr std::uint32_t tag_ignored_from = 130;  // tag steps of this or more are not counted
constexpr double mm_per_channel = 0.59;
constexpr double y_flip_mm = 600.0;
constexpr double crystal_depth_mm = 10.0;  // z1 = -depth, z2 = separation + depth

std::uint32_t load_u32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::string hex32(std::uint32_t w) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", static_cast<unsigned>(w));
    return text;
}

// ---- the coordinate bit permutation ------------------------------------------------------

// Bit i of the 14-bit coordinate S comes from bit `bit` of byte `byte` (0 = least significant)
// of the event word.
struct CoordinateBit {
    int byte;
    int bit;
};
// clang-format off
constexpr std::array<CoordinateBit, 14> coordinate_bits{{
    // S bit:  0       1       2       3       4       5       6
              {2, 4}, {2, 6}, {2, 1}, {1, 7}, {1, 5}, {1, 3}, {2, 2},
    // S bit:  7       8       9       10      11      12      13
              {2, 3}, {2, 5}, {2, 0}, {1, 6}, {1, 4}, {1, 2}, {1, 0}}};
// clang-format on

// The bits of S that one byte of the word supplies, for every value of that byte.
constexpr std::array<std::uint16_t, 256> coordinate_part(int byte) {
    std::array<std::uint16_t, 256> part{};
    for (unsigned v = 0; v < 256; ++v) {
        unsigned s = 0;
        for (std::size_t i = 0; i < coordinate_bits.size(); ++i) {
            if (coordinate_bits[i].byte == byte && ((v >> coordinate_bits[i].bit) & 1u) != 0) {
                s |= 1u << i;
            }
        }
        part[v] = static_cast<std::uint16_t>(s);
    }
    return part;
}
constexpr std::array<std::uint16_t, 256> coordinate_from_byte1 = coordinate_part(1);
constexpr std::array<std::uint16_t, 256> coordinate_from_byte2 = coordinate_part(2);

// The detector channel (0..1023) an event word encodes.
unsigned channel_of(std::uint32_t masked) {
    unsigned s = coordinate_from_byte1[(masked >> 8) & 0xFFu] |
                 coordinate_from_byte2[(masked >> 16) & 0xFFu];
    return (16383u - s) >> 4;
}

// Millimetres for every channel, in the order of operations pept uses (numpy's `600 - y` after
// the C code's `c * 0.59`, each rounded). Tables evaluated at compile time, so that no compiler
// flag can fuse the multiplication and the subtraction and change the last bit.
struct ChannelMillimetres {
    std::array<double, 1024> x{};         // x1 and x2: 0.59 c
    std::array<double, 1024> y_head_a{};  // y1: 600 - 0.59 c
    std::array<double, 1024> y_head_b{};  // y2: 600 - 0.59 (1024 - c)
};
constexpr ChannelMillimetres channel_millimetres() {
    ChannelMillimetres t;
    for (unsigned c = 0; c < 1024; ++c) {
        const double along = static_cast<double>(c) * mm_per_channel;
        const double across_b = static_cast<double>(1024u - c) * mm_per_channel;
        t.x[c] = along;
        t.y_head_a[c] = y_flip_mm - along;
        t.y_head_b[c] = y_flip_mm - across_b;
    }
    return t;
}
constexpr ChannelMillimetres channel_mm = channel_millimetres();

// ---- acquisition clock ---------------------------------------------------------------------

// Ticks of the acquisition clock, accumulated from the event words' tags.
class TagClock {
  public:
    explicit TagClock(std::uint32_t previous_tag = 0) : previous_(previous_tag) {}
    void add(std::uint32_t word) {
        std::uint32_t tag = word >> 24;
        std::uint32_t step = (tag - previous_) & 0xFFu;
        if (step < tag_ignored_from) ticks_ += step;
        previous_ = tag;
    }
    std::uint64_t ticks() const { return ticks_; }

  private:
    std::uint32_t previous_;
    std::uint64_t ticks_ = 0;
};

// ---- where the bytes come from --------------------------------------------------------------

// Random access to the bytes of a list-mode file, one chunk at a time.
class ByteSource {
  public:
    virtual ~ByteSource() = default;
    virtual std::uint64_t size() const = 0;
    // Bytes [offset, offset + n) with n = min(max_bytes, size - offset); valid until the next
    // call. Throws InputError if they cannot be read.
    virtual std::span<const std::uint8_t> chunk(std::uint64_t offset, std::size_t max_bytes) = 0;
};

class MemoryBytes final : public ByteSource {
  public:
    explicit MemoryBytes(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    std::uint64_t size() const override { return bytes_.size(); }
    std::span<const std::uint8_t> chunk(std::uint64_t offset, std::size_t max_bytes) override {
        if (offset >= bytes_.size()) return {};
        std::size_t begin = static_cast<std::size_t>(offset);
        return bytes_.subspan(begin, std::min(max_bytes, bytes_.size() - begin));
    }

  private:
    std::span<const std::uint8_t> bytes_;
};

class FileBytes final : public ByteSource {
  public:
    explicit FileBytes(const std::string& path) : name_(path) {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) {
            throw InputError::in_file(path, "is a directory, not a file");
        }
        // A pipe whose first bytes were read for its format comes back as that stream (it is
        // refused below: a pipe cannot be read twice); a second open() of a FIFO could wait
        // for ever.
        file_ = open_input(path);
        if (file_ == nullptr) {
            throw InputError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
        }
        if (std::fseek(file_, 0, SEEK_END) != 0) {
            int err = errno;
            std::fclose(file_);
            throw InputError::in_file(path, std::string("cannot seek (an ADAC Forte file is read "
                                                        "twice, so it must be a regular file): ") +
                                                std::strerror(err));
        }
        long end = std::ftell(file_);
        if (end < 0 || std::fseek(file_, 0, SEEK_SET) != 0) {
            int err = errno;
            std::fclose(file_);
            throw InputError::in_file(
                path, std::string("cannot find the file size: ") + std::strerror(err));
        }
        size_ = static_cast<std::uint64_t>(end);
    }
    ~FileBytes() override { std::fclose(file_); }
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;

    std::uint64_t size() const override { return size_; }
    std::span<const std::uint8_t> chunk(std::uint64_t offset, std::size_t max_bytes) override {
        if (offset >= size_) return {};
        std::size_t n =
            static_cast<std::size_t>(std::min<std::uint64_t>(max_bytes, size_ - offset));
        if (buffer_.size() < n) buffer_.resize(n);
        if (offset != position_) {
            if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) {
                throw InputError::at_byte(name_, offset,
                                          std::string("cannot seek: ") + std::strerror(errno));
            }
            position_ = offset;
        }
        std::size_t got = std::fread(buffer_.data(), 1, n, file_);
        position_ += got;
        if (got != n) {
            throw InputError::at_byte(
                name_, offset + got,
                std::ferror(file_)
                    ? std::string("read error: ") + std::strerror(errno)
                    : std::string("the file ended early: it was " + std::to_string(size_) +
                                  " bytes long when opened (did it change?)"));
        }
        return {buffer_.data(), n};
    }

  private:
    std::string name_;
    std::FILE* file_ = nullptr;
    std::uint64_t size_ = 0;
    std::uint64_t position_ = 0;
    std::vector<std::uint8_t> buffer_;
};

// The uint32 words of a source from a given offset on, fetched a chunk at a time.
class WordCursor {
  public:
    WordCursor(ByteSource& source, std::uint64_t begin, std::size_t buffer_words)
        : source_(source),
          next_(begin),
          chunk_bytes_(4 * std::clamp<std::size_t>(buffer_words, 1, std::size_t{1} << 26)),
          chunk_start_(begin) {}

    // The next word; false at the end of the source.
    bool next(std::uint32_t& word) {
        if (pos_ + 4 > chunk_.size()) {
            chunk_start_ = next_;
            chunk_ = source_.chunk(next_, chunk_bytes_);
            next_ += chunk_.size();
            pos_ = 0;
            if (chunk_.size() < 4) return false;
        }
        word = load_u32(chunk_.data() + pos_);
        pos_ += 4;
        return true;
    }
    // Byte offset of the word last returned, and of the one after it.
    std::uint64_t offset() const { return chunk_start_ + pos_ - 4; }
    std::uint64_t next_offset() const { return chunk_start_ + pos_; }

  private:
    ByteSource& source_;
    std::uint64_t next_;  // offset of the next chunk
    std::size_t chunk_bytes_;
    std::span<const std::uint8_t> chunk_;
    std::uint64_t chunk_start_ = 0;
    std::size_t pos_ = 0;
};

// ---- header and clock calibration -----------------------------------------------------------

struct AdacHeader {
    std::int32_t separation = 0;  // mm
    std::int32_t gantry_angle = 0;
};

// Reads the header and checks that the size fits the layout.
AdacHeader read_header(ByteSource& source, const std::string& name) {
    const std::uint64_t size = source.size();
    if (size < header_bytes) {
        throw InputError::at_byte(
            name, size,
            "the file ends here: expected the " + std::to_string(header_bytes) +
                "-byte ADAC Forte header (int32 head separation, int32 gantry angle, 1000 bytes "
                "of text)");
    }
    if ((size - header_bytes) % 4 != 0) {
        std::uint64_t cut = header_bytes + (size - header_bytes) / 4 * 4;
        throw InputError::at_byte(name, cut,
                                  "the file ends " + std::to_string(size - cut) +
                                      " byte(s) into a word: expected whole 4-byte words after "
                                      "the " +
                                      std::to_string(header_bytes) + "-byte header");
    }
    auto head = source.chunk(0, 8);
    AdacHeader h;
    h.separation = static_cast<std::int32_t>(load_u32(head.data()));
    h.gantry_angle = static_cast<std::int32_t>(load_u32(head.data() + 4));
    if (h.separation <= 0) {
        throw InputError::at_byte(name, 0,
                                  "head separation " + std::to_string(h.separation) +
                                      " mm: expected a positive int32 (is this an ADAC Forte "
                                      "list-mode file?)");
    }
    return h;
}

// The first pass: the acquisition clock's rate in ticks per ms.
double calibrate_clock(ByteSource& source, const std::string& name, std::size_t buffer_words) {
    WordCursor words(source, header_bytes, buffer_words);
    std::uint32_t word = 0;
    if (!words.next(word)) {
        throw InputError::at_byte(name, header_bytes,
                                  "the file ends after the header: expected the buffer marker "
                                  "0xFACEFACE");
    }
    if (word != buffer_marker) {
        throw InputError::at_byte(name, header_bytes,
                                  "expected the buffer marker 0xFACEFACE that opens the first "
                                  "buffer, found " +
                                      hex32(word));
    }
    if (!words.next(word)) {
        throw InputError::at_byte(name, words.next_offset(),
                                  "the file ends after the first buffer marker: expected the "
                                  "computer clock time (ms)");
    }
    const std::uint32_t clock_origin = word;
    if (!words.next(word)) {
        throw InputError::at_byte(name, words.next_offset(),
                                  "the file ends after the first buffer's clock time: expected "
                                  "event words");
    }
    TagClock clock(word >> 24);

    // Least-squares sums of (clock time since the first buffer, ticks) over the later buffers.
    double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    std::uint64_t last_marker = header_bytes;
    while (words.next(word)) {
        if (word != buffer_marker) {
            clock.add(word);
            continue;
        }
        std::uint64_t marker_at = words.offset();
        if (!words.next(word)) break;  // a marker as the last word opens nothing
        last_marker = marker_at;
        // The clock difference wraps like pept's int32 arithmetic.
        double x = static_cast<double>(static_cast<std::int32_t>(word - clock_origin));
        double y = static_cast<double>(clock.ticks());
        s += 1;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const std::uint64_t later = static_cast<std::uint64_t>(s);
    if (later < 2) {
        throw InputError::at_byte(
            name, source.size(),
            "the file ends after " + std::to_string(later + 1) +
                " buffer(s): expected at least 3 buffers (0xFACEFACE markers followed by the "
                "computer clock), because the acquisition clock is calibrated by a straight-line "
                "fit of its ticks against the clock times of the buffers after the first");
    }
    const double delta = s * sxx - sx * sx;
    const double rate = (s * sxy - sx * sy) / delta;
    if (!(delta != 0.0) || !std::isfinite(rate) || !(rate > 0.0)) {
        std::ostringstream what;
        what << "cannot calibrate the acquisition clock: the " << later
             << " buffers after the first (markers up to byte " << last_marker << ") ";
        if (!(delta != 0.0)) {
            what << "all have the same computer clock time";
        } else {
            what << "give a slope of " << rate << " ticks per ms";
        }
        what << "; expected clock times that increase with the acquisition clock's ticks";
        throw InputError::at_byte(name, header_bytes, what.str());
    }
    return rate;
}

// ---- event words ----------------------------------------------------------------------------

// The coordinates of one coincidence, gathered word by word (y already flipped to 600 - y).
class EventCache {
  public:
    // Takes one event word (already masked); true when the LOR is complete.
    bool add(std::uint32_t masked) {
        const bool is_x = (masked & 0x80u) == 0;
        const bool is_y = (masked & 0x200u) == 0;
        const bool head_a = (masked & 0x800000u) != 0;
        const bool second_half = (masked & 0x400000u) != 0;
        const unsigned c = channel_of(masked);
        if (is_x) {
            if (second_half) {
                got_second_ = true;
            } else {
                // A new event: what was seen before belongs to an incomplete one.
                got_first_ = true;
                got_xa_ = got_ya_ = got_xb_ = got_yb_ = false;
            }
            if (head_a) {
                x1_ = channel_mm.x[c];
                got_xa_ = true;
            } else {
                x2_ = channel_mm.x[c];
                got_xb_ = true;
            }
        }
        if (is_y) {
            if (head_a) {
                y1_ = channel_mm.y_head_a[c];
                got_ya_ = true;
            } else {
                y2_ = channel_mm.y_head_b[c];
                got_yb_ = true;
            }
        }
        return got_xa_ && got_xb_ && got_ya_ && got_yb_ && got_first_ && got_second_;
    }
    void reset() { got_first_ = got_second_ = got_xa_ = got_ya_ = got_xb_ = got_yb_ = false; }

    double x1() const { return x1_; }
    double y1() const { return y1_; }
    double x2() const { return x2_; }
    double y2() const { return y2_; }

  private:
    double x1_ = 0, y1_ = 0, x2_ = 0, y2_ = 0;
    bool got_first_ = false, got_second_ = false;
    bool got_xa_ = false, got_ya_ = false, got_xb_ = false, got_yb_ = false;
};

// ---- the reader -----------------------------------------------------------------------------

class AdacLorReader final : public LorReader {
  public:
    AdacLorReader(std::string name, std::unique_ptr<ByteSource> source, std::size_t buffer_words)
        : name_(std::move(name)),
          source_(std::move(source)),
          header_(read_header(*source_, name_)),
          ticks_per_ms_(calibrate_clock(*source_, name_, buffer_words)),
          words_(*source_, header_bytes, buffer_words),
          check_(name_),
          z2_(static_cast<double>(header_.separation) + crystal_depth_mm) {}

    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        std::size_t n = 0;
        std::uint32_t word = 0;
        while (n < max_lors && !done_) {
            if (!next_event_word(word)) {
                done_ = true;
                if (lors_ == 0) warn(name_ + ": no complete LOR in the file");
                break;
            }
            clock_.add(word);
            if (!event_.add(word & event_mask)) continue;
            event_.reset();
            LorRow r{static_cast<double>(clock_.ticks()) / ticks_per_ms_,
                     event_.x1(),
                     event_.y1(),
                     -crystal_depth_mm,
                     event_.x2(),
                     event_.y2(),
                     z2_};
            check_.check(r, "byte", words_.offset());
            out.push_back(r);
            ++n;
            ++lors_;
        }
        return n;
    }
    std::uint64_t bytes_done() const override {
        return done_ ? source_->size() : words_.next_offset();
    }
    std::uint64_t bytes_total() const override { return source_->size(); }

  private:
    // The next word that is neither a buffer marker nor the computer clock word after one.
    bool next_event_word(std::uint32_t& word) {
        while (words_.next(word)) {
            if (word != buffer_marker) return true;
            if (!words_.next(word)) return false;
        }
        return false;
    }

    std::string name_;
    std::unique_ptr<ByteSource> source_;
    AdacHeader header_;
    double ticks_per_ms_;
    WordCursor words_;
    LorStreamCheck check_;
    double z2_;
    TagClock clock_;  // the second pass starts from tag 0, as pept does
    EventCache event_;
    std::uint64_t lors_ = 0;
    bool done_ = false;
};

}  // namespace

std::unique_ptr<LorReader> make_adac_lor_reader(const std::string& path, std::size_t buffer_words) {
    return std::make_unique<AdacLorReader>(path, std::make_unique<FileBytes>(path), buffer_words);
}

std::unique_ptr<LorReader> make_adac_lor_reader_from_memory(std::string name,
                                                            std::span<const std::uint8_t> bytes,
                                                            std::size_t buffer_words) {
    return std::make_unique<AdacLorReader>(std::move(name), std::make_unique<MemoryBytes>(bytes),
                                           buffer_words);
}

}  // namespace peptkit::core
