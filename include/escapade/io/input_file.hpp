#pragma once
// An input file read once and whole, within bounds: a regular file or a pipe (--model <(...)), up to
// a size limit; a device, a directory or a FIFO no one writes to is refused at once, never read
// without end.
#include <cstddef>
#include <string>

namespace escapade {

// The most an input file may hold: the largest checkpoint a bounded run writes fits.
inline constexpr std::size_t max_input_bytes = std::size_t(1) << 30;

// The whole content of `path`; std::invalid_argument "cannot read PATH: why" (not a regular file or
// pipe, larger than max_bytes, no data from a pipe within `wait_seconds`, a read error).
std::string read_input_file(const std::string& path, std::size_t max_bytes = max_input_bytes, double wait_seconds = 10.0);

}  // namespace escapade
