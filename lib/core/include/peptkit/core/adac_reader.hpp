// Reader for ADAC Forte binary list-mode files (.da01, .da02, ...).
//
// The byte layout implemented is described in docs/formats.md ("ADAC Forte list mode"); it
// follows the `pept` library's reader (pept/scanners/parallel_screens: adac_forte.py and
// extensions/binary_converter_ext.c) so both give the same LORs. In short:
//
//   header   int32 head separation (mm), int32 gantry angle, 1000 bytes of text (little-endian)
//   words    uint32; 0xFACEFACE opens a buffer and the word after it is the computer clock (ms);
//            every other word is an event word whose top byte is an acquisition-clock tag
//   clock    ticks = sum of the tag steps (mod 256, steps >= 130 ignored); the rate (ticks per
//            ms) is the least-squares slope of ticks against the buffers' clock times, found in
//            a first pass; t = ticks at an LOR's last word / rate
//   events   X/Y words of heads A and B, 14-bit permuted coordinate, 0.59 mm per channel;
//            z1 = -10, z2 = separation + 10, y -> 600 - y
//
// The reader streams: a first pass over the file calibrates the clock, a second decodes it in
// chunks of `buffer_words` words, so memory stays bounded whatever the file size. Any malformed
// input gives an InputError that names the file and the byte offset.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "peptkit/core/lor_reader.hpp"

namespace peptkit::core {

// Words read from the file at a time (each pass keeps one such buffer).
inline constexpr std::size_t adac_default_buffer_words = std::size_t{1} << 16;

std::unique_ptr<LorReader> make_adac_lor_reader(
    const std::string& path, std::size_t buffer_words = adac_default_buffer_words);
// Decodes a whole list-mode file held in memory (tests, fuzzing); `name` is used in messages.
// The bytes are not copied: they must outlive the reader.
std::unique_ptr<LorReader> make_adac_lor_reader_from_memory(
    std::string name, std::span<const std::uint8_t> bytes,
    std::size_t buffer_words = adac_default_buffer_words);

}  // namespace peptkit::core
