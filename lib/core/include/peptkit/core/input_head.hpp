// The first bytes of an input, looked at to recognise its format, without losing them.
//
// A regular file is opened again by its reader. A pipe (`<(...)` in a shell, a FIFO made with
// mkfifo, a terminal) can be read once only: its first bytes, once read to recognise the format,
// are gone for the reader (pept-locate read 2,837 of 4,000 LORs from `<(cat lors.csv)`), and a
// FIFO whose writer is gone makes a second open() wait for ever. So for anything but a regular
// file the head is read through the one open stream, which is kept with it; open_input() then
// hands the reader that stream, giving the kept bytes first and then the rest, and never opens
// the pipe again.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace peptkit::core {

// Up to `max_bytes` from the start of `path` (fewer if it is shorter; empty if it cannot be
// read: the reader says why). Asked again for the same path, the same bytes.
std::string input_head(const std::string& path, std::size_t max_bytes = std::size_t{64} << 10);

// Opens `path` for reading from its first byte ("rb"): a fresh open for a regular file, or the
// stream input_head() kept for a pipe (given out once). nullptr with errno set if it cannot.
std::FILE* open_input(const std::string& path);

}  // namespace peptkit::core
